//! The variable table: the one source of truth for names, value references, types, causality,
//! variability, start values, units and descriptions. modelDescription.xml is generated from it
//! (see `model_description`), and the FMI layer checks every get and set against it.

/// FMI base type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    /// No model has String variables; the type exists so that fmi2GetString can say so.
    String,
}

/// Causality (FMI 2.0 and 3.0; `Independent` is FMI 3.0's time variable, never in a table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
    Discrete,
}

/// One scalar variable. Its value reference is its index in the model's table.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// Start value (Integer and Boolean are stored as exact small floats; Boolean 0 or 1).
    /// Ignored for calculated variables (outputs, calculated parameters).
    pub start: f64,
    /// SI unit, "" for none.
    pub unit: &'static str,
    pub description: &'static str,
    /// Lower and upper bound written to the modelDescription (NaN: none).
    pub min: f64,
    pub max: f64,
}

impl Variable {
    /// Whether the variable has `initial="calculated"` (no start value in the XML).
    pub fn is_calculated(&self) -> bool {
        matches!(self.causality, Causality::Output | Causality::CalculatedParameter | Causality::Local)
    }

    /// Whether the FMI 2.0 rules allow fmi2Set* on it before initialisation ends
    /// (variables with initial exact or approx).
    pub fn settable_before_init(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }

    /// Whether fmi2Set* is allowed on it once the instance is initialised
    /// (inputs and tunable parameters).
    pub fn settable_after_init(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// FMI 3.0 requires one independent variable; the FMI 3.0 FMUs declare `time` with this value
/// reference, outside every model's table (whose value references are 0..n-1), so the tables'
/// value references are the same in FMI 2.0 and FMI 3.0.
pub const TIME_VR: u32 = 1_000_000;

/// The independent variable of the FMI 3.0 FMUs.
pub static TIME: Variable = Variable {
    name: "time",
    ty: VarType::Real,
    causality: Causality::Independent,
    variability: Variability::Continuous,
    start: 0.0,
    unit: "s",
    description: "Simulation time (the independent variable)",
    min: f64::NAN,
    max: f64::NAN,
};

/// The current values of all variables of an instance, indexed by value reference.
/// Allocated once at instantiation; stepping never allocates.
#[derive(Clone, Debug, PartialEq)]
pub struct Values(Vec<f64>);

impl Values {
    /// The start values of a table (calculated variables start at 0 until computed).
    pub fn from_table(table: &[Variable]) -> Self {
        Values(table.iter().map(|v| if v.is_calculated() { 0.0 } else { v.start }).collect())
    }

    pub fn get(&self, vr: impl Into<usize>) -> f64 {
        self.0[vr.into()]
    }

    pub fn set(&mut self, vr: impl Into<usize>, value: f64) {
        self.0[vr.into()] = value;
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.0
    }

    pub fn as_mut_slice(&mut self) -> &mut [f64] {
        &mut self.0
    }
}

/// Declares a model's variables once: an enum `V` whose discriminants are the value
/// references, and the table `VARIABLES` in the same order.
///
/// ```ignore
/// model_variables! {
///     T_ha: Real Input Continuous = 0.0, "N.m", "driver torque";
///     model_order: Integer Parameter Fixed = 4.0, "", "number of bodies", min = 1.0, max = 4.0;
/// }
/// ```
#[macro_export]
macro_rules! model_variables {
    ($( $name:ident : $ty:ident $caus:ident $var:ident = $start:expr, $unit:expr, $desc:expr
        $(, min = $min:expr)? $(, max = $max:expr)? ;)*) => {
        /// Value references of the model's variables (discriminant = value reference).
        #[allow(non_camel_case_types, dead_code, clippy::upper_case_acronyms)]
        #[repr(u32)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum V { $($name),* }

        impl From<V> for usize {
            fn from(v: V) -> usize { v as usize }
        }

        /// The variable table, in value-reference order.
        pub static VARIABLES: &[$crate::fmi::Variable] = &[
            $( $crate::fmi::Variable {
                name: stringify!($name),
                ty: $crate::fmi::VarType::$ty,
                causality: $crate::fmi::Causality::$caus,
                variability: $crate::fmi::Variability::$var,
                start: $start,
                unit: $unit,
                description: $desc,
                min: $crate::model_variables!(@or f64::NAN $(, $min)?),
                max: $crate::model_variables!(@or f64::NAN $(, $max)?),
            } ),*
        ];
    };
    (@or $default:expr) => { $default };
    (@or $default:expr, $value:expr) => { $value };
}
