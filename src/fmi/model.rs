//! What a model gives the FMI layer: a description and its physics.

use super::variables::{Values, Variable};

/// Static description of a model: everything the modelDescription and the FMI layer need.
pub struct ModelInfo {
    /// modelIdentifier, also the name of the shared library inside the FMU.
    pub model_identifier: &'static str,
    pub model_name: &'static str,
    /// GUID as in the modelDescription; fmi2Instantiate picks the model by it.
    pub guid: &'static str,
    pub description: &'static str,
    pub variables: &'static [Variable],
    /// Log categories beyond the layer's own (see [`crate::fmi::logger::LAYER_CATEGORIES`]).
    pub log_categories: &'static [(&'static str, &'static str)],
    /// DefaultExperiment: start, stop, tolerance, step size.
    pub default_experiment: (f64, f64, f64, f64),
    /// A fresh model with default (not yet configured) contents.
    pub create: fn() -> Box<dyn Model>,
}

impl ModelInfo {
    pub fn variable(&self, vr: u32) -> Option<&'static Variable> {
        self.variables.get(vr as usize)
    }
}

/// The physics of an FMU. All methods run behind the FMI layer's checks: value references are
/// valid, inputs are finite, and the call sequence is legal.
pub trait Model: Send {
    /// Checks the parameters in `values` and derives whatever the model needs from them
    /// (ratios, matrices, gains). Called at fmi2ExitInitializationMode and after a state is
    /// restored. An error names the parameter and its value.
    fn configure(&mut self, values: &Values) -> Result<(), String>;

    /// Sets the initial state from the configured parameters and writes the outputs and the
    /// calculated parameters into `values`.
    fn initialize(&mut self, values: &mut Values);

    /// Advances from `t` by `h` with the inputs in `values`, then writes the outputs.
    /// Must not allocate. An error leaves the model in an undefined state.
    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), String>;

    /// Appends the model's internal state (everything not in `values`) to `out`.
    fn save_state(&self, out: &mut Vec<f64>);

    /// Restores what [`Model::save_state`] wrote; the model is configured already.
    fn load_state(&mut self, data: &[f64]) -> Result<(), String>;
}
