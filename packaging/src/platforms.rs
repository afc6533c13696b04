//! The platforms an FMU carries a binary for, and how each one is built here.
//!
//! * `linux64`: the host (x86-64 Linux), rustc's default linker; exports restricted by the
//!   version script of `build.rs`.
//! * `win64`: `x86_64-pc-windows-gnu` through rustup, linked by the MinGW-w64 GCC from Debian's
//!   packages through `tools/link-fmi-only`, which drops every export but `fmi2*`/`fmi3*` from the list
//!   rustc hands the linker (a `.def` file on Windows, where a version script has no effect).
//! * `aarch64-linux`: `aarch64-unknown-linux-gnu` through rustup, linked by Debian's
//!   `aarch64-linux-gnu-gcc` through the same wrapper. FMI 2.0 names only x86 platforms; since
//!   2.0.4 it says to use FMI 3.0's platform tuples for any other, hence `aarch64-linux`.
//!
//! A platform whose toolchain is missing is skipped with the reason (`make fmus` on a machine
//! without the cross toolchains still builds the host's binary); the platform tests fail then.

use std::path::{Path, PathBuf};
use std::process::Command;

pub struct Platform {
    /// The folder under `binaries/` in an FMI 2.0 FMU.
    pub folder: &'static str,
    /// The folder under `binaries/` in an FMI 3.0 FMU (the standard's platform tuple).
    pub folder3: &'static str,
    /// The rust target triple; `None` for the host.
    pub triple: Option<&'static str>,
    /// What the build writes under `target/<triple>/fmu-lib/` (the fmu-lib profile's folder).
    pub built: &'static str,
    /// The binary's extension inside the FMU.
    pub extension: &'static str,
    /// The C compiler that links (and compiles fmi-sys's logger.c) for the target.
    pub cc: &'static str,
    pub strip: &'static str,
}

pub const PLATFORMS: [Platform; 3] = [
    Platform {
        folder: "linux64",
        folder3: "x86_64-linux",
        triple: None,
        built: "libeps_fmu.so",
        extension: "so",
        cc: "cc",
        strip: "strip",
    },
    Platform {
        folder: "win64",
        folder3: "x86_64-windows",
        triple: Some("x86_64-pc-windows-gnu"),
        built: "eps_fmu.dll",
        extension: "dll",
        cc: "x86_64-w64-mingw32-gcc",
        strip: "x86_64-w64-mingw32-strip",
    },
    Platform {
        folder: "aarch64-linux",
        folder3: "aarch64-linux",
        triple: Some("aarch64-unknown-linux-gnu"),
        built: "libeps_fmu.so",
        extension: "so",
        cc: "aarch64-linux-gnu-gcc",
        strip: "aarch64-linux-gnu-strip",
    },
];

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .map(|paths| std::env::split_paths(&paths).any(|dir| dir.join(program).is_file()))
        .unwrap_or(false)
}

/// The directory of rustc's standard library for `triple`, present once `rustup target add` ran.
fn has_rust_target(triple: &str) -> bool {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let Ok(out) = Command::new(rustc).args(["--print", "sysroot"]).output() else { return false };
    let sysroot = String::from_utf8_lossy(&out.stdout).trim().to_string();
    Path::new(&sysroot).join("lib/rustlib").join(triple).join("lib").is_dir()
}

impl Platform {
    /// `Err(reason)` when this machine cannot build the platform.
    pub fn available(&self) -> Result<(), String> {
        let Some(triple) = self.triple else { return Ok(()) };
        let mut missing = Vec::new();
        if !has_rust_target(triple) {
            missing.push(format!("the rust target (rustup target add {triple})"));
        }
        for program in [self.cc, self.strip] {
            if !on_path(program) {
                missing.push(program.to_string());
            }
        }
        if missing.is_empty() {
            Ok(())
        } else {
            Err(format!("missing {}", missing.join(", ")))
        }
    }

    /// Environment for `cargo build --target <triple>`: the linker wrapper, and for Windows the
    /// MinGW GCC include folder that bindgen (through fmi-sys) needs for `mm_malloc.h`.
    pub fn cargo_env(&self, root: &Path) -> Vec<(String, String)> {
        let Some(triple) = self.triple else { return Vec::new() };
        let upper = triple.to_uppercase().replace('-', "_");
        let underscored = triple.replace('-', "_");
        let mut env = vec![
            (format!("CARGO_TARGET_{upper}_LINKER"), root.join("tools/link-fmi-only").display().to_string()),
            ("FMI_LINK_CC".into(), self.cc.into()),
            (format!("CC_{underscored}"), self.cc.into()),
        ];
        if self.folder == "win64" {
            if let Some(include) = mingw_gcc_include() {
                env.push((format!("BINDGEN_EXTRA_CLANG_ARGS_{underscored}"), format!("-I{}", include.display())));
            }
        }
        env
    }

    /// Where cargo writes the library for this platform.
    pub fn built_path(&self, target_dir: &Path) -> PathBuf {
        match self.triple {
            Some(triple) => target_dir.join(triple).join("fmu-lib").join(self.built),
            None => target_dir.join("fmu-lib").join(self.built),
        }
    }
}

/// `<gcc lib dir>/include` of the MinGW GCC, asked from the compiler itself.
fn mingw_gcc_include() -> Option<PathBuf> {
    let out = Command::new("x86_64-w64-mingw32-gcc").arg("-print-libgcc-file-name").output().ok()?;
    let libgcc = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    let include = libgcc.parent()?.join("include");
    include.join("mm_malloc.h").is_file().then_some(include)
}
