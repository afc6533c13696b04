//! Logging through the host's callback, with the log categories of the modelDescription.
//!
//! Errors, warnings and fatal messages always reach the host (a user needs to know why a call
//! failed); messages of the other categories only while debug logging is on for them.

use super::Status;

/// The layer's own log categories; a model may add more.
pub const LAYER_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "Errors: illegal calls, bad arguments, refused parameters, failed steps (always logged)"),
    ("logStatusWarning", "Warnings (always logged)"),
    ("logStatusFatal", "Fatal errors: the instance cannot continue (always logged)"),
    ("logCalls", "Every FMI function call with its arguments"),
];

/// Where messages go: implemented in the C-ABI module over the host's callback, and by tests.
pub trait LogSink: Send {
    fn emit(&self, status: Status, category: &str, message: &str);
}

/// Category filter and formatting in front of a [`LogSink`].
pub struct Logger {
    sink: Box<dyn LogSink>,
    categories: Vec<&'static str>,
    enabled: Vec<bool>,
}

impl Logger {
    pub fn new(
        sink: Box<dyn LogSink>,
        model_categories: &'static [(&'static str, &'static str)],
        debug_logging: bool,
    ) -> Self {
        let categories: Vec<&'static str> = LAYER_CATEGORIES.iter().chain(model_categories).map(|c| c.0).collect();
        let enabled = vec![debug_logging; categories.len()];
        Logger { sink, categories, enabled }
    }

    pub fn error(&self, message: &str) {
        self.sink.emit(Status::Error, "logStatusError", message);
    }

    pub fn warning(&self, message: &str) {
        self.sink.emit(Status::Warning, "logStatusWarning", message);
    }

    pub fn fatal(&self, message: &str) {
        self.sink.emit(Status::Fatal, "logStatusFatal", message);
    }

    /// A debug message; emitted only while its category is enabled.
    pub fn debug(&self, category: &str, message: &str) {
        if self.is_enabled(category) {
            self.sink.emit(Status::Ok, category, message);
        }
    }

    pub fn is_enabled(&self, category: &str) -> bool {
        self.categories.iter().zip(&self.enabled).any(|(c, on)| *on && *c == category)
    }

    /// fmi2SetDebugLogging: no categories means all of them. An unknown category is an error
    /// and changes nothing.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if let Some(unknown) = categories.iter().find(|c| !self.categories.contains(c)) {
            return Err(format!(
                "unknown log category \"{unknown}\"; the categories are {}",
                self.categories.join(", ")
            ));
        }
        for (name, flag) in self.categories.iter().zip(self.enabled.iter_mut()) {
            if categories.is_empty() || categories.contains(name) {
                *flag = on;
            }
        }
        Ok(())
    }
}
