//! The model-agnostic FMI 2.0 Co-Simulation layer.
//!
//! Nothing here knows about steering: a model describes itself with a [`ModelInfo`] (its
//! variable table, GUID, log categories, default experiment) and implements [`Model`] (its
//! physics). This layer does the rest: the instance state machine, argument and value checks,
//! logging through the host's callback, FMU state and its serialisation, and the C ABI.

pub mod abi;
pub mod instance;
pub mod logger;
pub mod model;
pub mod state_bytes;
pub mod variables;

pub use instance::{Instance, LifeCycle, Status};
pub use model::{Model, ModelInfo};
pub use variables::{Causality, Values, VarType, Variability, Variable};
