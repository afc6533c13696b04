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
mod ssp;

use fmu_libs::platforms::{Platform, PLATFORMS};

/// The FMUs this project ships (the library may hold test-only models besides).
pub fn shipped() -> [&'static ModelInfo; 2] {
    [&eps_fmu::models::eps_plant::INFO, &eps_fmu::models::rack_force_observer::INFO]
}

fn root() -> PathBuf {
    fmu_libs::root()
}

/// Where `fmu/` and `cross-check/` go: `EPS_FMU_OUT` if set (a test packages into a scratch
/// folder with it), else the target folder.
fn out_dir() -> PathBuf {
    std::env::var_os("EPS_FMU_OUT").map(PathBuf::from).unwrap_or_else(target_dir)
}

fn target_dir() -> PathBuf {
    fmu_libs::target_dir()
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

/// Builds (or takes from the cache) `info`'s library with `fmi`'s ABI for each of `platforms`
/// (`fmu_libs::build`) and copies it to `<out>/fmu/lib/<fmi>/<folder>/<Model>.<ext>`; returns
/// the copies in the order of `platforms`.
fn build_library(info: &ModelInfo, fmi: Fmi, platforms: &[&Platform]) -> Result<Vec<PathBuf>, String> {
    let lib = fmu_libs::library(info.model_identifier, fmi.feature())
        .ok_or_else(|| format!("fmu-libs has no {} library of {}", fmi.name(), info.model_identifier))?;
    let cached = fmu_libs::build(lib, platforms, true)?;
    let mut libraries = Vec::new();
    for (platform, path) in platforms.iter().zip(&cached) {
        let dir = out_dir().join("fmu").join("lib").join(fmi.feature()).join(platform.folder);
        fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
        let lib = dir.join(path.file_name().expect("library file"));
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
            fmu_libs::cargo_build(&group, false, &args, &target_dir(), "the replay host")?;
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
    let platforms = fmu_libs::platforms_to_build();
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
    fn fmu_libs_builds_a_library_for_every_fmu_packaged() {
        // The shipped models and FMI versions, each with its library in fmu-libs' list, in the
        // order make fmus builds them; and nothing in that list packaging does not ship.
        let mut packaged = Vec::new();
        for fmi in VERSIONS {
            for info in shipped() {
                let lib = fmu_libs::library(info.model_identifier, fmi.feature()).expect("a library");
                assert_eq!(lib.fmi_name, fmi.name());
                packaged.push((lib.model, lib.fmi_feature));
            }
        }
        let listed: Vec<_> = fmu_libs::LIBRARIES.iter().map(|l| (l.model, l.fmi_feature)).collect();
        assert_eq!(packaged, listed);
    }
}
