//! The FMI 3.0 Co-Simulation C ABI over the model-agnostic layer in [`crate::fmi`].

#[cfg(feature = "fmi3")]
pub mod abi;
