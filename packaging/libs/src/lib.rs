//! The FMUs' shared libraries: each built with one model's and one FMI version's cargo features
//! (no default features) for every platform an FMU carries (`platforms`), stripped and kept in a
//! cache under `target/fmu-build/cache/<fingerprint>/` from which packaging copies them into the
//! FMUs. A crate of its own without dependencies, so that `make fmus` starts these builds (its
//! binary, `fmu-libs`) while the packaging tool, which depends on the models, still compiles;
//! packaging builds whatever is missing itself.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

pub mod platforms;

use platforms::{Platform, PLATFORMS};

/// One shared library: a model (its FMU's model identifier and the cargo feature of its code)
/// with one FMI version's C ABI (the cargo feature, and the version's name for messages).
pub struct Library {
    pub model: &'static str,
    pub model_feature: &'static str,
    pub fmi_feature: &'static str,
    pub fmi_name: &'static str,
}

/// The libraries of the shipped FMUs: FMI 2.0 first, then FMI 3.0, each plant then observer
/// (packaging holds its models to this list).
pub const LIBRARIES: [Library; 4] = [
    Library { model: "EpsPlant", model_feature: "eps-plant", fmi_feature: "fmi2", fmi_name: "FMI 2.0" },
    Library {
        model: "RackForceObserver",
        model_feature: "rack-force-observer",
        fmi_feature: "fmi2",
        fmi_name: "FMI 2.0",
    },
    Library { model: "EpsPlant", model_feature: "eps-plant", fmi_feature: "fmi3", fmi_name: "FMI 3.0" },
    Library {
        model: "RackForceObserver",
        model_feature: "rack-force-observer",
        fmi_feature: "fmi3",
        fmi_name: "FMI 3.0",
    },
];

/// The library of `model` (an identifier) and the FMI version of `fmi_feature`.
pub fn library(model: &str, fmi_feature: &str) -> Option<&'static Library> {
    LIBRARIES.iter().find(|l| l.model == model && l.fmi_feature == fmi_feature)
}

/// The workspace's root folder.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).ancestors().nth(2).expect("workspace root").to_path_buf()
}

/// The workspace's target folder (`CARGO_TARGET_DIR` if set).
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root().join("target"))
}

/// The platforms to build for: every platform this machine can build, or those of
/// `EPS_FMU_PLATFORMS` (a comma-separated list of folders, e.g. "linux64": quick rebuilds of the
/// host's binary, make planted-bugs; the platform tests need them all). Says what it skips.
pub fn platforms_to_build() -> Vec<&'static Platform> {
    let mut platforms = Vec::new();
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
    platforms
}

/// `cargo build <args>` for `platforms` (their target triples and toolchain environments, one
/// `--target` each) in `target_dir`; `what` names the product in the error. With `targets` false
/// the host is built without `--target` (into the folder of the workspace's own builds, whose
/// dependencies the tests share); a cross platform always gets its `--target`.
pub fn cargo_build(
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
/// the packaging tool and the tests link (about 20 s each time). Every platform builds in the
/// same folder, by one invocation per library (`build`).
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
pub fn build_inputs(root: &Path) -> Result<Vec<PathBuf>, String> {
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
/// environment, the compiler's version and the environment variables that change how cargo
/// compiles. A library whose fingerprint is in the cache is taken from there instead of being
/// built again (`make fmus` with nothing changed builds nothing; after a change every library is
/// built again). What all platforms share is read and hashed once (`new`), then `of` adds a
/// platform's part.
struct Fingerprint {
    sources: std::collections::hash_map::DefaultHasher,
    rustc_version: Vec<u8>,
    env: Vec<(String, String)>,
}

impl Fingerprint {
    fn new() -> Result<Self, String> {
        use std::hash::Hash;
        let root = root();
        let mut sources = std::collections::hash_map::DefaultHasher::new();
        for path in &build_inputs(&root)? {
            path.strip_prefix(&root).unwrap_or(path).hash(&mut sources);
            fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?.hash(&mut sources);
        }
        let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
        let version = Command::new(&rustc).arg("-vV").output().map_err(|e| format!("cannot run {rustc}: {e}"))?;
        let mut env: Vec<(String, String)> = std::env::vars()
            .filter(|(k, _)| {
                k.contains("RUSTFLAGS") || k.starts_with("CARGO_PROFILE_") || k.starts_with("CARGO_TARGET_")
            })
            .filter(|(k, _)| k != "CARGO_TARGET_DIR")
            .collect();
        env.sort();
        Ok(Fingerprint { sources, rustc_version: version.stdout, env })
    }

    fn of(&self, features: &str, platform: &Platform) -> String {
        use std::hash::{Hash, Hasher};
        let mut hasher = self.sources.clone();
        (features, platform.folder, platform.cc, platform.cargo_env(&linkers_dir())).hash(&mut hasher);
        self.rustc_version.hash(&mut hasher);
        self.env.hash(&mut hasher);
        format!("{:016x}", hasher.finish())
    }
}

/// Builds `lib` for each of `platforms`, so the FMU carries neither the other model's code nor its
/// variable names nor the other version's functions, and strips it (`--strip-unneeded` keeps the
/// exports: the dynamic symbol table of an ELF library, the export table of a DLL). The
/// platforms whose library is not in the cache are built by one cargo invocation (one `--target`
/// each: cargo builds them side by side and compiles the build scripts' dependencies once).
/// Returns the cached libraries, `target/fmu-build/cache/<fingerprint>/<Model>.<ext>`, in the
/// order of `platforms`. Says what it built, and with `tell_cached` which were up to date.
pub fn build(lib: &Library, platforms: &[&Platform], tell_cached: bool) -> Result<Vec<PathBuf>, String> {
    let features = format!("{},{}", lib.model_feature, lib.fmi_feature);
    let what = format!("the {} {} library", lib.fmi_name, lib.model);
    let fingerprint = Fingerprint::new()?;
    let mut cached = Vec::new();
    let mut missing = Vec::new();
    for platform in platforms {
        let name = format!("{}.{}", lib.model, platform.extension);
        let path = library_build_dir().join("cache").join(fingerprint.of(&features, platform)).join(&name);
        if path.is_file() {
            if tell_cached {
                println!("{what} for {}: up to date", platform.folder);
            }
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
            fs::create_dir_all(path.parent().expect("cache folder")).map_err(|e| e.to_string())?;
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
    Ok(cached)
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

    #[test]
    fn every_library_names_a_feature_of_the_fmu_crate() {
        let manifest = fs::read_to_string(root().join("Cargo.toml")).unwrap();
        let features = manifest.split("[features]").nth(1).unwrap().split("\n[").next().unwrap();
        for lib in &LIBRARIES {
            for feature in [lib.model_feature, lib.fmi_feature] {
                assert!(features.lines().any(|l| l.starts_with(&format!("{feature} ="))), "no feature {feature}");
            }
        }
    }
}
