//! The models this library implements; fmi2Instantiate picks one by GUID.

pub mod eps_plant;
#[cfg(feature = "panic-probe")]
pub mod panic_probe;
pub mod rack_force_observer;

use crate::fmi2::ModelInfo;

/// Every model of the library (the panic probe only in its test-only build).
pub static ALL: &[&ModelInfo] = &[
    &eps_plant::INFO,
    &rack_force_observer::INFO,
    #[cfg(feature = "panic-probe")]
    &panic_probe::INFO,
];

pub fn by_guid(guid: &str) -> Option<&'static ModelInfo> {
    ALL.iter().copied().find(|m| m.guid == guid)
}
