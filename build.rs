//! Restricts what the shared library exports to the standard's functions on Linux: a linker
//! version script keeps `fmi2*` (feature `fmi2`) and `fmi3*` (feature `fmi3`) global and makes
//! every other symbol local. Packaging builds each FMU's library with one of the two features.
//!
//! rustc passes its own version script that exports every `#[no_mangle]` function of every
//! crate; the fmi-sys crate has one (`callback_log`, for its importer side). An explicit name
//! in our `local:` list overrides that, a wildcard would not, so such names are listed here.
//! Windows has no version scripts: there rustc's `.def` file lists the exports, and packaging
//! links through `tools/link-fmi-only`, which keeps the `fmi2*`/`fmi3*` names of that list.
//! The tests `tests/c_abi_host.rs` (linux64), `tests/fmi3_host.rs` and
//! `tests/python/test_platforms.py` (every platform) fail if anything else is exported.
use std::{env, fs, path::PathBuf};

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if env::var("CARGO_CFG_TARGET_OS").as_deref() != Ok("linux") {
        return;
    }
    let globals: String = ["fmi2", "fmi3"]
        .iter()
        .filter(|v| env::var_os(format!("CARGO_FEATURE_{}", v.to_uppercase())).is_some())
        .map(|v| format!("{v}*; "))
        .collect();
    let out = PathBuf::from(env::var("OUT_DIR").expect("OUT_DIR"));
    let script = out.join("fmi_exports.map");
    fs::write(&script, format!("{{\n  global: {globals}\n  local: callback_log; *;\n}};\n"))
        .expect("write version script");
    println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", script.display());
}
