//! Restricts what the shared library exports to the FMI 2.0 functions on Linux: a linker version
//! script keeps `fmi2*` global and makes every other symbol local.
//!
//! rustc passes its own version script that exports every `#[no_mangle]` function of every
//! crate; the fmi-sys crate has one (`callback_log`, for its importer side). An explicit name
//! in our `local:` list overrides that, a wildcard would not, so such names are listed here.
//! Windows has no version scripts: there rustc's `.def` file lists the exports, and packaging
//! links through `tools/link-fmi2-only`, which keeps the `fmi2*` names of that list.
//! The tests `tests/c_abi_host.rs` (linux64) and `tests/python/test_platforms.py` (every platform) fail if anything but
//! `fmi2*` is exported.
use std::{env, fs, path::PathBuf};

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if env::var("CARGO_CFG_TARGET_OS").as_deref() != Ok("linux") {
        return;
    }
    let out = PathBuf::from(env::var("OUT_DIR").expect("OUT_DIR"));
    let script = out.join("fmi2_exports.map");
    fs::write(&script, "{\n  global: fmi2*;\n  local: callback_log; *;\n};\n").expect("write version script");
    println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", script.display());
}
