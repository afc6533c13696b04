//! Friction of one body (eq. 4 and 5): the law lives in the observer's core ([`rfo_core::friction`]),
//! which the plant shares; here, reading one body's law from a model's values.

pub use rfo_core::friction::{tanh, Friction};

/// The law read from a model's values by the value references of its Coulomb level, static level,
/// Stribeck speed, speed at 96 % and viscous coefficient (one body's parameters).
pub fn from_values<R: Into<usize> + Copy>(values: &crate::fmi::Values, [c, s, vs, v96, b]: [R; 5]) -> Friction {
    Friction {
        coulomb: values.get(c),
        stiction: values.get(s),
        stribeck_speed: values.get(vs),
        speed_96: values.get(v96),
        viscous: values.get(b),
    }
}
