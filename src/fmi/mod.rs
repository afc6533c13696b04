//! The model-agnostic FMI layer, shared by the FMI 2.0 and FMI 3.0 C ABIs.
//!
//! Nothing here knows about steering: a model describes itself with a [`ModelInfo`] (its
//! variable table, GUID, log categories, default experiment) and implements [`Model`] (its
//! physics). This layer does the rest: the instance state machine of both standards, argument
//! and value checks, logging through the host's callback, FMU state and its serialisation.
//! The C ABIs ([`crate::fmi2::abi`], [`crate::fmi3::abi`]) only convert arguments and call in.

pub mod c_abi;
pub mod instance;
pub mod logger;
pub mod model;
pub mod state_bytes;
pub mod variables;

pub use instance::{Api, Instance, LifeCycle, Status};
pub use model::{Model, ModelInfo};
pub use variables::{Causality, Values, VarType, Variability, Variable};
