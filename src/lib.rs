//! Rack-assist electric power steering as FMI 2.0 Co-Simulation FMUs.
//!
//! One shared library serves both FMUs of the project; `fmi2Instantiate` picks the model by
//! the GUID that the host read from the FMU's modelDescription.xml.
//!
//! * [`fmi2`]: the model-agnostic FMI 2.0 layer (C ABI, instance life cycle, logging, value
//!   access, FMU state). `unsafe` lives in [`fmi2::abi`] alone.
//! * [`models`]: the physics, one folder per FMU, each with its variable table.
//! * [`numerics`]: the integrator and the Riccati solver the models share.
//! * [`model_description`]: writes modelDescription.xml from a model's variable table.

pub mod fmi2;
pub mod model_description;
pub mod models;
pub mod numerics;
