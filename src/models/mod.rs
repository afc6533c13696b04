//! The models this library implements; fmi2Instantiate picks one by GUID.
//!
//! Each model is a cargo feature (`eps-plant`, `rack-force-observer`, both by default): the
//! packaged FMUs are built with one feature each, so an FMU's binary carries its own model's code
//! and variable names only.

#[cfg(feature = "eps-plant")]
pub mod eps_plant;
pub mod friction;
#[cfg(feature = "panic-probe")]
pub mod panic_probe;
#[cfg(feature = "rack-force-observer")]
pub mod rack_force_observer;

use crate::fmi::ModelInfo;

/// Every model of this build of the library (the panic probe only in its test-only build).
pub static ALL: &[&ModelInfo] = &[
    #[cfg(feature = "eps-plant")]
    &eps_plant::INFO,
    #[cfg(feature = "rack-force-observer")]
    &rack_force_observer::INFO,
    #[cfg(feature = "panic-probe")]
    &panic_probe::INFO,
];

pub fn by_guid(guid: &str) -> Option<&'static ModelInfo> {
    ALL.iter().copied().find(|m| m.guid == guid)
}

/// The model of a GUID (FMI 2.0) or instantiation token (FMI 3.0; the same string), or a message
/// that names the tokens this library knows; `what` is the argument's name in the standard.
pub fn find(guid: &str, what: &str) -> Result<&'static ModelInfo, String> {
    by_guid(guid).ok_or_else(|| {
        format!(
            "unknown {what} {guid}; this library implements {}",
            ALL.iter().map(|m| format!("{} {}", m.model_identifier, m.guid)).collect::<Vec<_>>().join(", ")
        )
    })
}
