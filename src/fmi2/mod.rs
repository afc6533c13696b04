//! The FMI 2.0 Co-Simulation C ABI over the model-agnostic layer in [`crate::fmi`].

#[cfg(feature = "fmi2")]
pub mod abi;
