//! Rack-assist electric power steering as FMI 2.0 and FMI 3.0 Co-Simulation FMUs.
//!
//! One crate serves every FMU of the project; `fmi2Instantiate` and `fmi3InstantiateCoSimulation`
//! pick the model by the GUID (instantiation token) that the host read from the modelDescription.
//! Packaging builds each FMU's library with one model and one FMI version (cargo features).
//!
//! * [`fmi`]: the model-agnostic layer (instance life cycle of both standards, logging, value
//!   access, FMU state).
//! * [`fmi2`], [`fmi3`]: the C ABIs, the only modules with `unsafe`.
//! * [`models`]: the physics, one folder per FMU, each with its variable table.
//! * [`numerics`]: the integrator and the Riccati solver the models share.
//! * [`model_description`]: writes modelDescription.xml from a model's variable table.

pub mod fmi;
pub mod fmi2;
pub mod fmi3;
pub mod model_description;
pub mod models;
pub mod numerics;
