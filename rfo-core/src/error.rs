//! The core's one error type: what a design or a state load refuses, without allocation. The FMU
//! turns it into its log message with `Display`.

use core::fmt;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A fixed message.
    Text(&'static str),
    /// The Riccati solution's residual.
    RiccatiResidual(f64),
    /// A saved state of the wrong length or with non-finite words: what, words, expected.
    StateLength { what: &'static str, words: usize, expected: usize, finite: bool },
    /// A parameter that breaks its rule.
    Parameter { name: &'static str, value: f64, rule: Rule },
    /// A static friction level below its Coulomb level.
    StaticBelowCoulomb { stiction: &'static str, stiction_value: f64, coulomb: &'static str, coulomb_value: f64 },
    /// Parameters whose 1-mass inertia or ratio is not finite.
    FarOutOfRange { inertia: f64, i_apa: f64 },
    /// T_s outside [1e-6, 1] s.
    SamplePeriod(f64),
    /// observer_model neither 1 nor 2.
    ObserverModel(f64),
    /// The torque path's dead time in samples above what the delay line holds.
    DeadTime { dead_time: f64, samples: f64, max: usize },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    Positive,
    NonNegative,
}

/// A refusal, with the gain table's entry it happened at (the rack friction slope in N s/m, and
/// whether the design was the one with the load model) where there is one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Error {
    pub kind: Kind,
    pub at_slope: Option<(f64, bool)>,
    /// What was being designed ("LQE gain"), said first.
    pub context: Option<&'static str>,
}

impl Error {
    pub const fn text(message: &'static str) -> Error {
        Error { kind: Kind::Text(message), at_slope: None, context: None }
    }

    pub const fn new(kind: Kind) -> Error {
        Error { kind, at_slope: None, context: None }
    }

    /// The same error, said to have happened in `what`.
    pub fn context(self, what: &'static str) -> Error {
        Error { context: Some(what), ..self }
    }

    /// The same error, located at the gain table's entry for `slope`.
    pub fn at_slope(self, slope: f64, load_model: bool) -> Error {
        Error { at_slope: Some((slope, load_model)), ..self }
    }
}

impl From<&'static str> for Error {
    fn from(message: &'static str) -> Error {
        Error::text(message)
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(what) = self.context {
            write!(f, "{what}: ")?;
        }
        match self.at_slope {
            Some((s, true)) => write!(f, "with the load model, at a rack friction slope of {s:.3e} N s/m: ")?,
            Some((s, false)) => write!(f, "at a rack friction slope of {s:.3e} N s/m: ")?,
            None => {}
        }
        match self.kind {
            Kind::Text(m) => f.write_str(m),
            Kind::RiccatiResidual(r) => {
                write!(f, "the Riccati solution does not satisfy the equation (residual {r:e})")
            }
            Kind::StateLength { what, words, expected, finite } => {
                write!(f, "{what}: {words} words, expected {expected}{}", if finite { " finite ones" } else { "" })
            }
            Kind::Parameter { name, value, rule: Rule::Positive } => {
                write!(f, "parameter {name} = {value} must be positive")
            }
            Kind::Parameter { name, value, rule: Rule::NonNegative } => {
                write!(f, "parameter {name} = {value} must not be negative")
            }
            Kind::StaticBelowCoulomb { stiction, stiction_value, coulomb, coulomb_value } => write!(
                f,
                "static friction {stiction} = {stiction_value} is below the Coulomb friction {coulomb} = {coulomb_value}"
            ),
            Kind::FarOutOfRange { inertia, i_apa } => write!(
                f,
                "the parameters make J_1m = {inertia} kg m^2, i_APA = {i_apa} rad/m; some value is far out of range"
            ),
            Kind::SamplePeriod(ts) => write!(f, "parameter T_s = {ts} s must lie in [1e-6, 1] s"),
            Kind::ObserverModel(m) => {
                write!(f, "parameter observer_model = {m} must be 1 (the paper's) or 2 (extended)")
            }
            Kind::DeadTime { dead_time, samples, max } => {
                write!(f, "dead time T_t = {dead_time} s is {samples} samples; at most {max} are held")
            }
        }
    }
}
