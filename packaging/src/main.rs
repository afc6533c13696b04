//! Builds the shared library and packages the FMUs: `cargo run --release -p packaging`.
//!
//! * checks that `modelDescription/<Model>.xml` equals what the variable table generates
//!   (`--write-model-descriptions` rewrites them instead);
//! * builds `libeps_fmu.so` in release mode;
//! * writes `target/fmu/<Model>.fmu` with modelDescription.xml, binaries/linux64/<Model>.so and
//!   documentation/index.html.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use eps_fmu::fmi2::ModelInfo;
use eps_fmu::model_description::model_description_xml;

mod documentation;

/// The FMUs this project ships (the library may hold test-only models besides).
pub fn shipped() -> [&'static ModelInfo; 2] {
    [&eps_fmu::models::eps_plant::INFO, &eps_fmu::models::rack_force_observer::INFO]
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root().join("target"))
}

fn build_library() -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "--lib", "-p", "eps-fmu"])
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err("cargo build of the shared library failed".into());
    }
    let lib = target_dir().join("release").join("libeps_fmu.so");
    lib.exists().then_some(lib.clone()).ok_or_else(|| format!("{} not found after the build", lib.display()))
}

fn check_model_description(info: &ModelInfo, write: bool) -> Result<String, String> {
    let xml = model_description_xml(info);
    let path = root().join("modelDescription").join(format!("{}.xml", info.model_identifier));
    if write {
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

fn write_fmu(info: &ModelInfo, xml: &str, library: &Path) -> Result<PathBuf, String> {
    let dir = target_dir().join("fmu");
    fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let path = dir.join(format!("{}.fmu", info.model_identifier));
    let file = fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let binary = fs::read(library).map_err(|e| e.to_string())?;
    let entries: [(String, Vec<u8>); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes().to_vec()),
        (format!("binaries/linux64/{}.so", info.model_identifier), binary),
        ("documentation/index.html".into(), documentation::page(info).into_bytes()),
    ];
    for (name, data) in entries {
        zip.start_file(name, options).map_err(|e| e.to_string())?;
        zip.write_all(&data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}

fn run() -> Result<(), String> {
    let write = std::env::args().any(|a| a == "--write-model-descriptions");
    let xmls = shipped().map(|info| check_model_description(info, write));
    let xmls: Vec<String> = xmls.into_iter().collect::<Result<_, _>>()?;
    let library = build_library()?;
    for (info, xml) in shipped().iter().zip(&xmls) {
        let path = write_fmu(info, xml, &library)?;
        println!("packaged {}", path.display());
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
