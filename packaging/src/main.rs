//! Builds the shared library and packages the FMUs: `cargo run --release -p packaging` (`make fmus`
//! runs it in the tools profile, which the Rust tests share).
//!
//! * checks that `modelDescription/<Model>.xml` (FMI 2.0) and `modelDescription/fmi3/<Model>.xml`
//!   equal what the variable table generates (`--write-model-descriptions` rewrites them instead);
//! * builds the library once per model, FMI version and platform in release mode (a cargo
//!   feature per model and per FMI version's ABI; linux64, win64 and aarch64-linux, see
//!   `platforms`) and strips it;
//! * writes `target/fmu/<Model>.fmu` (FMI 2.0) and `target/fmu/fmi3/<Model>.fmu` (FMI 3.0) with
//!   modelDescription.xml, binaries/<platform>/<Model>.<ext> and documentation/index.html;
//! * writes `target/fmu/EpsRackForceEstimation.ssp` and `target/fmu/parameter-sets/*.ssv`;
//! * writes the cross-check references under `target/cross-check/`.
//!
//! `--write-docs` rewrites the variable tables of README.md and docs/ from the models' tables
//! instead (`docs.rs`), `--platform-hosts` builds the replay host for every platform.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use eps_fmu::fmi::ModelInfo;
use eps_fmu::model_description::{model_description_xml, model_description_xml3};

mod cross_check;
mod docs;
mod documentation;
mod platforms;
mod ssp;

use platforms::{Platform, PLATFORMS};

/// The FMUs this project ships (the library may hold test-only models besides).
pub fn shipped() -> [&'static ModelInfo; 2] {
    [&eps_fmu::models::eps_plant::INFO, &eps_fmu::models::rack_force_observer::INFO]
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

/// Where `fmu/` and `cross-check/` go: `EPS_FMU_OUT` if set (a test packages into a scratch
/// folder with it), else the target folder.
fn out_dir() -> PathBuf {
    std::env::var_os("EPS_FMU_OUT").map(PathBuf::from).unwrap_or_else(target_dir)
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root().join("target"))
}

/// The FMI versions the FMUs are packaged for.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Fmi {
    V2,
    V3,
}

impl Fmi {
    /// The cargo feature of the version's C ABI.
    fn feature(self) -> &'static str {
        match self {
            Fmi::V2 => "fmi2",
            Fmi::V3 => "fmi3",
        }
    }

    fn model_description(self, info: &ModelInfo) -> String {
        match self {
            Fmi::V2 => model_description_xml(info),
            Fmi::V3 => model_description_xml3(info),
        }
    }

    /// Below `modelDescription/` and `target/fmu/`: nothing for FMI 2.0, `fmi3/` for FMI 3.0.
    fn subfolder(self) -> &'static str {
        match self {
            Fmi::V2 => "",
            Fmi::V3 => "fmi3",
        }
    }

    /// The platform's folder under `binaries/` in this version's naming.
    pub fn platform_folder(self, platform: &Platform) -> &'static str {
        match self {
            Fmi::V2 => platform.folder,
            Fmi::V3 => platform.folder3,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Fmi::V2 => "FMI 2.0",
            Fmi::V3 => "FMI 3.0",
        }
    }
}

pub const VERSIONS: [Fmi; 2] = [Fmi::V2, Fmi::V3];

/// The cargo feature that holds a model's code.
fn feature(info: &ModelInfo) -> &'static str {
    match info.model_identifier {
        "EpsPlant" => "eps-plant",
        "RackForceObserver" => "rack-force-observer",
        other => panic!("no feature for {other}"),
    }
}

/// `cargo build <args>` for `platforms` (their target triples and toolchain environments, one
/// `--target` each) in `target_dir`; `what` names the product in the error. With `targets` false
/// the host is built without `--target` (into the folder of the workspace's own builds, whose
/// dependencies the tests share); a cross platform always gets its `--target`.
fn cargo_build(
    platforms: &[&Platform],
    targets: bool,
    args: &[&str],
    target_dir: &Path,
    what: &str,
) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut command = Command::new(cargo);
    command.arg("build").args(args);
    if targets || platforms.len() > 1 || platforms.iter().any(|p| p.cross) {
        for platform in platforms {
            command.args(["--target", platform.triple]);
        }
    }
    platforms::write_linkers(platforms, &root(), &linkers_dir())?;
    command.envs(platforms::merged_env(platforms, &linkers_dir()));
    command.env("CARGO_TARGET_DIR", target_dir);
    let status = command.current_dir(root()).status().map_err(|e| format!("cannot run cargo: {e}"))?;
    let folders: Vec<&str> = platforms.iter().map(|p| p.folder).collect();
    if status.success() {
        Ok(())
    } else {
        Err(format!("cargo build of {what} for {} failed", folders.join(", ")))
    }
}

/// The folder of the FMU libraries' builds: their cache (`cache/`) and cargo's target folder
/// (`cargo/`). It is not the workspace's: each library is built with one model's and one ABI's
/// features, and cargo writes every feature set of a cdylib to the same file name, so in the
/// workspace's folder each of these builds made cargo rebuild the default-feature library that
/// this program and the tests link (about 20 s each time). Every platform builds in the same
/// folder, by one invocation per library (`build_library`).
fn library_build_dir() -> PathBuf {
    target_dir().join("fmu-build")
}

/// The cross platforms' linker scripts (`platforms::write_linkers`).
fn linkers_dir() -> PathBuf {
    library_build_dir().join("linkers")
}

/// The files a library build reads: the crate's sources and those of each path dependency it is
/// built from (the observers' core), the manifests, the lock file, the build script, the linker
/// wrapper.
fn build_inputs(root: &Path) -> Result<Vec<PathBuf>, String> {
    fn files(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), String> {
        for entry in fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))? {
            let path = entry.map_err(|e| e.to_string())?.path();
            if path.is_dir() {
                files(&path, out)?;
            } else {
                out.push(path);
            }
        }
        Ok(())
    }
    let mut inputs = Vec::new();
    files(&root.join("src"), &mut inputs)?;
    files(&root.join("rfo-core").join("src"), &mut inputs)?;
    inputs.sort();
    inputs.extend(
        ["build.rs", "Cargo.toml", "Cargo.lock", "rfo-core/Cargo.toml", "tools/link-fmi-only"].map(|f| root.join(f)),
    );
    Ok(inputs)
}

/// What a library build reads, hashed: the crate's and rfo-core's sources, manifests, lock file
/// and build script, the linker wrapper, the features, the platform's C compiler and toolchain
/// environment, the compiler's version
/// and the environment variables that change how cargo compiles. A library whose fingerprint is
/// in the cache is taken from there instead of being built again (`make fmus` with nothing changed
/// builds nothing; after a change every library is built again).
fn fingerprint(features: &str, platform: &Platform) -> Result<String, String> {
    use std::hash::{Hash, Hasher};
    let root = root();
    let inputs = build_inputs(&root)?;
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    for path in &inputs {
        path.strip_prefix(&root).unwrap_or(path).hash(&mut hasher);
        fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?.hash(&mut hasher);
    }
    (features, platform.folder, platform.cc, platform.cargo_env(&linkers_dir())).hash(&mut hasher);
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let version = Command::new(&rustc).arg("-vV").output().map_err(|e| format!("cannot run {rustc}: {e}"))?;
    version.stdout.hash(&mut hasher);
    let mut env: Vec<(String, String)> = std::env::vars()
        .filter(|(k, _)| k.contains("RUSTFLAGS") || k.starts_with("CARGO_PROFILE_") || k.starts_with("CARGO_TARGET_"))
        .filter(|(k, _)| k != "CARGO_TARGET_DIR")
        .collect();
    env.sort();
    env.hash(&mut hasher);
    Ok(format!("{:016x}", hasher.finish()))
}

/// Builds the shared library with `info`'s model and `fmi`'s ABI alone (their cargo features, no
/// default features) for each of `platforms`, so the FMU carries neither the other model's code
/// nor its variable names nor the other version's functions, and strips it (`--strip-unneeded`
/// keeps the exports: the dynamic symbol table of an ELF library, the export table of a DLL).
/// The platforms whose library is not in the cache are built by one cargo invocation (one
/// `--target` each: cargo builds them side by side and compiles the build scripts' dependencies
/// once). Returns the stripped copies, `target/fmu/lib/<fmi>/<folder>/<Model>.<ext>`, in the
/// order of `platforms`.
fn build_library(info: &ModelInfo, fmi: Fmi, platforms: &[&Platform]) -> Result<Vec<PathBuf>, String> {
    let features = format!("{},{}", feature(info), fmi.feature());
    let what = format!("the {} {} library", fmi.name(), info.model_identifier);
    let mut cached = Vec::new();
    let mut missing = Vec::new();
    for platform in platforms {
        let name = format!("{}.{}", info.model_identifier, platform.extension);
        let path = library_build_dir().join("cache").join(fingerprint(&features, platform)?).join(&name);
        if path.is_file() {
            println!("{what} for {}: up to date", platform.folder);
        } else {
            missing.push((*platform, path.clone()));
        }
        cached.push(path);
    }
    if !missing.is_empty() {
        let started = std::time::Instant::now();
        // The fmu-lib profile (Cargo.toml): fat LTO, one codegen unit, no debug info (the library is
        // stripped anyway).
        let args = [
            "--quiet",
            "--profile",
            "fmu-lib",
            "--lib",
            "-p",
            "eps-fmu",
            "--no-default-features",
            "--features",
            &features,
        ];
        let target = library_build_dir().join("cargo");
        let to_build: Vec<&Platform> = missing.iter().map(|(p, _)| *p).collect();
        // Every platform gets its own --target, the host's too (its folder beside the others).
        cargo_build(&to_build, true, &args, &target, &what)?;
        for (platform, path) in &missing {
            let built = platform.built_path(&target);
            let staging = path.with_extension("partial");
            fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
            fs::copy(&built, &staging).map_err(|e| format!("{}: {e}", built.display()))?;
            let status = Command::new(platform.strip)
                .arg("--strip-unneeded")
                .arg(&staging)
                .status()
                .map_err(|e| format!("cannot run {} (binutils): {e}", platform.strip))?;
            if !status.success() {
                return Err(format!("{} {} failed", platform.strip, staging.display()));
            }
            // Renamed into place once complete, so that an interrupted build leaves no cache entry.
            fs::rename(&staging, path).map_err(|e| e.to_string())?;
        }
        let folders: Vec<&str> = to_build.iter().map(|p| p.folder).collect();
        println!("{what} for {}: built in {:.0} s", folders.join(", "), started.elapsed().as_secs_f64());
    }
    let mut libraries = Vec::new();
    for (platform, path) in platforms.iter().zip(&cached) {
        let dir = out_dir().join("fmu").join("lib").join(fmi.feature()).join(platform.folder);
        fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
        let lib = dir.join(path.file_name().unwrap());
        fs::copy(path, &lib).map_err(|e| format!("{}: {e}", path.display()))?;
        libraries.push(lib);
    }
    Ok(libraries)
}

fn check_model_description(info: &ModelInfo, fmi: Fmi, write: bool) -> Result<String, String> {
    let xml = fmi.model_description(info);
    let path = root().join("modelDescription").join(fmi.subfolder()).join(format!("{}.xml", info.model_identifier));
    if write {
        fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
        fs::write(&path, &xml).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    } else {
        let committed = fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        if committed != xml {
            return Err(format!(
                "{} differs from the variable table; run `cargo run -p packaging -- --write-model-descriptions` and commit the result",
                path.display()
            ));
        }
    }
    Ok(xml)
}

/// Writes the FMU of `fmi` with one binary per built platform: `(platform, library)`.
fn write_fmu(info: &ModelInfo, fmi: Fmi, xml: &str, libraries: &[(&Platform, PathBuf)]) -> Result<PathBuf, String> {
    let dir = out_dir().join("fmu").join(fmi.subfolder());
    fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let path = dir.join(format!("{}.fmu", info.model_identifier));
    let mut entries = vec![("modelDescription.xml".to_string(), xml.as_bytes().to_vec())];
    for (platform, library) in libraries {
        let binary = fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
        let folder = fmi.platform_folder(platform);
        entries.push((format!("binaries/{folder}/{}.{}", info.model_identifier, platform.extension), binary));
    }
    let folders: Vec<&str> = libraries.iter().map(|(p, _)| fmi.platform_folder(p)).collect();
    entries.push(("documentation/index.html".to_string(), documentation::page(info, fmi, &folders).into_bytes()));
    zip_files(&path, &entries)?;
    Ok(path)
}

fn zip_files(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), String> {
    let file = fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

/// The SSP package and the parameter sets as separate SSV files beside it.
fn write_ssp(fmus: &[(&'static ModelInfo, PathBuf); 2]) -> Result<PathBuf, String> {
    let dir = out_dir().join("fmu");
    let models = [fmus[0].0, fmus[1].0];
    let sets_dir = dir.join("parameter-sets");
    fs::create_dir_all(&sets_dir).map_err(|e| e.to_string())?;
    let mut entries = vec![("SystemStructure.ssd".to_string(), ssp::ssd(fmus[0].0, fmus[1].0).into_bytes())];
    for (info, path) in fmus {
        entries.push((format!("resources/{}.fmu", info.model_identifier), fs::read(path).map_err(|e| e.to_string())?));
    }
    for set in ssp::PARAMETER_SETS {
        fs::create_dir_all(sets_dir.join(set.name)).map_err(|e| e.to_string())?;
        for model in models {
            let text = ssp::ssv(&models, model, set);
            let path = ssp::ssv_path(set, model);
            fs::write(sets_dir.join(&path), &text).map_err(|e| e.to_string())?;
            entries.push((format!("resources/{path}"), text.into_bytes()));
        }
    }
    let path = dir.join(format!("{}.ssp", ssp::SSP_NAME));
    zip_files(&path, &entries)?;
    Ok(path)
}

/// `--platform-hosts`: builds the replay host (`tests/replay-host`) for every platform this machine can build
/// (the tests run each under its platform: natively, Wine, qemu-aarch64) and prints where.
fn build_platform_hosts() -> Result<(), String> {
    let mut available = Vec::new();
    for platform in &PLATFORMS {
        match platform.available() {
            Ok(()) => available.push(platform),
            Err(why) => println!("skipped the {} host: {why}", platform.folder),
        }
    }
    // The tools profile (Cargo.toml): on linux64 it shares its dependencies with the Rust tests;
    // the cross platforms' hosts by one invocation, side by side.
    let args = ["--quiet", "--profile", "tools", "-p", "replay-host"];
    let (cross, host): (Vec<&Platform>, Vec<&Platform>) = available.iter().partition(|p| p.cross);
    for group in [host, cross] {
        if !group.is_empty() {
            cargo_build(&group, false, &args, &target_dir(), "the replay host")?;
        }
    }
    for platform in available {
        let dir =
            if platform.cross { target_dir().join(platform.triple).join("tools") } else { target_dir().join("tools") };
        if platform.folder == "win64" {
            build_wine_prng(&dir)?;
        }
        let exe = if platform.extension == "dll" { "replay_host.exe" } else { "replay_host" };
        println!("replay host for {}: {}", platform.folder, dir.join(exe).display());
    }
    Ok(())
}

/// The test-only stand-in for bcryptprimitives.dll beside the Windows host (see
/// `tests/wine/bcryptprimitives.c`): Wine 8 lacks that DLL, which Rust's std imports.
fn build_wine_prng(dir: &Path) -> Result<(), String> {
    let status = Command::new("x86_64-w64-mingw32-gcc")
        .args(["-shared", "-O2", "-o"])
        .arg(dir.join("bcryptprimitives.dll"))
        .arg(root().join("tests/wine/bcryptprimitives.c"))
        .arg("-ladvapi32")
        .status()
        .map_err(|e| format!("cannot run x86_64-w64-mingw32-gcc: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err("building the bcryptprimitives.dll stand-in failed".into())
    }
}

fn run() -> Result<(), String> {
    if std::env::args().any(|a| a == "--platform-hosts") {
        return build_platform_hosts();
    }
    if std::env::args().any(|a| a == "--write-docs") {
        docs::update(&root(), &shipped(), true)?;
        return Ok(());
    }
    let write = std::env::args().any(|a| a == "--write-model-descriptions");
    let mut xmls = Vec::new();
    for fmi in VERSIONS {
        for info in shipped() {
            xmls.push((fmi, info, check_model_description(info, fmi, write)?));
        }
    }
    let mut platforms = Vec::new();
    // EPS_FMU_PLATFORMS (a comma-separated list of folders, e.g. "linux64") builds only those:
    // quick rebuilds of the host's binary (make planted-bugs); the platform tests need them all.
    let only = std::env::var("EPS_FMU_PLATFORMS").ok();
    for platform in &PLATFORMS {
        if let Some(list) = &only {
            if !list.split(',').any(|f| f.trim() == platform.folder) {
                println!("skipped {}: not in EPS_FMU_PLATFORMS={list}", platform.folder);
                continue;
            }
        }
        match platform.available() {
            Ok(()) => platforms.push(platform),
            Err(why) => println!("skipped {}: {why} (`make setup` installs it on Debian)", platform.folder),
        }
    }
    // One cargo invocation per library for all platforms (`build_library`): cargo builds the
    // platforms side by side (a library's build is mostly one link with fat LTO on one core).
    let mut libraries_of = Vec::new();
    for (fmi, info, _) in &xmls {
        libraries_of.push(build_library(info, *fmi, &platforms)?);
    }
    let mut fmus = Vec::new();
    for (k, (fmi, info, xml)) in xmls.iter().enumerate() {
        let libraries: Vec<(&Platform, PathBuf)> =
            platforms.iter().zip(&libraries_of[k]).map(|(platform, lib)| (*platform, lib.clone())).collect();
        let path = write_fmu(info, *fmi, xml, &libraries)?;
        println!("packaged {}", path.display());
        fmus.push((*info, path));
    }
    // FMI 2.0 first, then FMI 3.0, each plant then observer.
    let fmus2: [(&'static ModelInfo, PathBuf); 2] = [fmus[0].clone(), fmus[1].clone()];
    let fmus3: [(&'static ModelInfo, PathBuf); 2] = [fmus[2].clone(), fmus[3].clone()];
    println!("packaged {}", write_ssp(&fmus2)?.display());
    for dir in cross_check::write(&out_dir().join("cross-check"), &fmus2, &fmus3)? {
        println!("cross-check reference in {}", dir.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("packaging: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_library_cache_sees_every_path_dependency_of_the_fmu_crate() {
        // A source of a path dependency (rfo-core) missing from the cache's fingerprint would let
        // `make fmus` package a library built from its old code.
        let root = root();
        let manifest = fs::read_to_string(root.join("Cargo.toml")).unwrap();
        let dependencies = manifest.split("[dependencies]").nth(1).unwrap().split("\n[").next().unwrap();
        let paths: Vec<&str> = dependencies
            .lines()
            .filter_map(|l| l.split("path = \"").nth(1))
            .map(|rest| rest.split('"').next().unwrap())
            .collect();
        assert!(!paths.is_empty(), "the FMU crate has no path dependency any more: update this test");
        let inputs = build_inputs(&root).unwrap();
        for path in paths {
            let dir = root.join(path);
            for needed in [dir.join("Cargo.toml"), dir.join("src").join("lib.rs")] {
                assert!(inputs.contains(&needed), "{} is not in the library cache's fingerprint", needed.display());
            }
        }
    }
}
