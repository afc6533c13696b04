//! The platforms an FMU carries a binary for, and how each one is built here.
//!
//! * `linux64`: the host (x86-64 Linux), rustc's default linker; exports restricted by the
//!   version script of `build.rs`.
//! * `win64`: `x86_64-pc-windows-gnu` through rustup, linked by the MinGW-w64 GCC from Debian's
//!   packages through `tools/link-fmi-only`, which drops every export but `fmi2*`/`fmi3*` from the list
//!   rustc hands the linker (a `.def` file on Windows, where a version script has no effect).
//! * `aarch64-linux`: `aarch64-unknown-linux-gnu` through rustup, linked by Debian's
//!   `aarch64-linux-gnu-gcc` through the same wrapper (GNU ld refuses rustc's version script
//!   beside `build.rs`'s; rust-lld, the host's linker, takes both). FMI 2.0 names only x86
//!   platforms; since 2.0.4 it says to use FMI 3.0's platform tuples for any other, hence
//!   `aarch64-linux`.
//!
//! The libraries of all platforms are built by one cargo invocation per feature set
//! (`cargo build --target A --target B ...`), so the build scripts' own dependencies (bindgen,
//! through fmi-sys) are compiled once for all of them; hence each platform's toolchain
//! environment is made of per-target variables (`Platform::cargo_env`), and each cross target's
//! linker is a script of its own that runs the wrapper with its C compiler (`write_linkers`).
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
    /// The rust target triple.
    pub triple: &'static str,
    /// Built by a cross toolchain (rustup's target, a cross linker), not the host's.
    pub cross: bool,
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
        triple: "x86_64-unknown-linux-gnu",
        cross: false,
        built: "libeps_fmu.so",
        extension: "so",
        cc: "cc",
        strip: "strip",
    },
    Platform {
        folder: "win64",
        folder3: "x86_64-windows",
        triple: "x86_64-pc-windows-gnu",
        cross: true,
        built: "eps_fmu.dll",
        extension: "dll",
        cc: "x86_64-w64-mingw32-gcc",
        strip: "x86_64-w64-mingw32-strip",
    },
    Platform {
        folder: "aarch64-linux",
        folder3: "aarch64-linux",
        triple: "aarch64-unknown-linux-gnu",
        cross: true,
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
        if !self.cross {
            return Ok(());
        }
        let triple = self.triple;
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

    /// Environment for `cargo build --target <triple>`: the linker (this target's script in
    /// `linkers`, see `write_linkers`), the C compiler of fmi-sys's logger, and for Windows the
    /// MinGW GCC include folder that bindgen (through fmi-sys) needs for `mm_malloc.h`. Every
    /// name is the target's own, so that one invocation can build several targets.
    pub fn cargo_env(&self, linkers: &Path) -> Vec<(String, String)> {
        if !self.cross {
            return Vec::new();
        }
        let triple = self.triple;
        let upper = triple.to_uppercase().replace('-', "_");
        let underscored = triple.replace('-', "_");
        let mut env = vec![
            (format!("CARGO_TARGET_{upper}_LINKER"), linkers.join(triple).display().to_string()),
            (format!("CC_{underscored}"), self.cc.into()),
        ];
        if self.folder == "win64" {
            if let Some(include) = mingw_gcc_include() {
                env.push((format!("BINDGEN_EXTRA_CLANG_ARGS_{underscored}"), format!("-I{}", include.display())));
            }
        }
        env
    }

    /// Where cargo writes the library for this platform (built with `--target`).
    pub fn built_path(&self, target_dir: &Path) -> PathBuf {
        target_dir.join(self.triple).join("fmu-lib").join(self.built)
    }
}

/// The linker of each cross platform in `linkers/<triple>`: a shell script that runs
/// `tools/link-fmi-only` with the platform's C compiler driver in `FMI_LINK_CC` (cargo takes a
/// linker as a program without arguments). Rewritten only when its text changes.
pub fn write_linkers(platforms: &[&Platform], root: &Path, linkers: &Path) -> Result<(), String> {
    std::fs::create_dir_all(linkers).map_err(|e| format!("{}: {e}", linkers.display()))?;
    for platform in platforms.iter().filter(|p| p.cross) {
        let path = linkers.join(platform.triple);
        let text = format!(
            "#!/bin/sh\n# Written by packaging (platforms.rs): the linker of {}.\nFMI_LINK_CC={} exec '{}' \"$@\"\n",
            platform.folder,
            platform.cc,
            root.join("tools/link-fmi-only").display()
        );
        if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
            std::fs::write(&path, &text).map_err(|e| format!("{}: {e}", path.display()))?;
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755))
                .map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    Ok(())
}

/// The environment of one cargo invocation for `platforms`: the union of their `cargo_env`.
pub fn merged_env(platforms: &[&Platform], linkers: &Path) -> Vec<(String, String)> {
    platforms.iter().flat_map(|p| p.cargo_env(linkers)).collect()
}
/// `<gcc lib dir>/include` of the MinGW GCC, asked from the compiler itself.
fn mingw_gcc_include() -> Option<PathBuf> {
    let out = Command::new("x86_64-w64-mingw32-gcc").arg("-print-libgcc-file-name").output().ok()?;
    let libgcc = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    let include = libgcc.parent()?.join("include");
    include.join("mm_malloc.h").is_file().then_some(include)
}
