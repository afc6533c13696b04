//! The core's one error type: what a design or a state load refuses, without allocation. The FMU
//! turns it into its log message with `Display`.

use core::fmt;

/// A number in a message. With the `exact-float-text` feature (the FMU's) it is core's shortest
/// exact text; without it (an ECU's build, where core's float formatting costs about 20 kB of
/// flash) integers print exactly and the rest with four significant digits ("1.234e-3").
#[derive(Clone, Copy)]
struct Num(f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        #[cfg(feature = "exact-float-text")]
        {
            fmt::Display::fmt(&self.0, f)
        }
        #[cfg(not(feature = "exact-float-text"))]
        {
            short(self.0, f)
        }
    }
}

impl fmt::LowerExp for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        #[cfg(feature = "exact-float-text")]
        {
            fmt::LowerExp::fmt(&self.0, f)
        }
        #[cfg(not(feature = "exact-float-text"))]
        {
            short(self.0, f)
        }
    }
}

/// Four significant digits with integer formatting only, and 32-bit integers at that: u64's
/// text pulls in a 64-bit division (about 1.1 kB of an ECU's flash) and libm's `pow` another
/// 1.2 kB, so the digits come from f64 arithmetic (exact below 2^53) and the exponent from
/// scaling by ten (a rounding error of at most 1e-13 after 324 steps, far below the fourth digit).
#[cfg_attr(feature = "exact-float-text", allow(dead_code))]
fn short(x: f64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    if x.is_nan() {
        return f.write_str("NaN");
    }
    if x.is_infinite() {
        return f.write_str(if x > 0.0 { "inf" } else { "-inf" });
    }
    // Strings through write_str, never `{}`: str's Display pads, and the padding code costs an
    // ECU's library 1.5 kB of flash.
    if x.is_sign_negative() {
        f.write_str("-")?;
    }
    let a = x.abs();
    if a == libm::trunc(a) && a < 1e15 {
        // Nine digits below, at most six above: both fit a u32. The quotient may round up by
        // one; the remainder says so.
        let mut high = libm::trunc(a / 1e9);
        let mut low = a - high * 1e9;
        if low < 0.0 {
            high -= 1.0;
            low += 1e9;
        }
        return if high > 0.0 { write!(f, "{}{:09}", high as u32, low as u32) } else { write!(f, "{}", low as u32) };
    }
    let (mut m, mut e) = (a, 0i32);
    while m >= 10.0 {
        m /= 10.0;
        e += 1;
    }
    while m < 1.0 {
        m *= 10.0;
        e -= 1;
    }
    let mut digits = libm::round(m * 1000.0) as u32;
    if digits >= 10000 {
        digits /= 10;
        e += 1;
    }
    write!(f, "{}.{:03}e{e}", digits / 1000, digits % 1000)
}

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
            f.write_str(what)?;
            f.write_str(": ")?;
        }
        match self.at_slope {
            Some((s, true)) => write!(f, "with the load model, at a rack friction slope of {:.3e} N s/m: ", Num(s))?,
            Some((s, false)) => write!(f, "at a rack friction slope of {:.3e} N s/m: ", Num(s))?,
            None => {}
        }
        match self.kind {
            Kind::Text(m) => f.write_str(m),
            Kind::RiccatiResidual(r) => {
                write!(f, "the Riccati solution does not satisfy the equation (residual {:e})", Num(r))
            }
            Kind::StateLength { what, words, expected, finite } => {
                f.write_str(what)?;
                write!(f, ": {words} words, expected {expected}")?;
                f.write_str(if finite { " finite ones" } else { "" })
            }
            Kind::Parameter { name, value, rule } => {
                f.write_str("parameter ")?;
                f.write_str(name)?;
                write!(f, " = {}", Num(value))?;
                f.write_str(match rule {
                    Rule::Positive => " must be positive",
                    Rule::NonNegative => " must not be negative",
                })
            }
            Kind::StaticBelowCoulomb { stiction, stiction_value, coulomb, coulomb_value } => {
                f.write_str("static friction ")?;
                f.write_str(stiction)?;
                write!(f, " = {} is below the Coulomb friction ", Num(stiction_value))?;
                f.write_str(coulomb)?;
                write!(f, " = {}", Num(coulomb_value))
            }
            Kind::FarOutOfRange { inertia, i_apa } => write!(
                f,
                "the parameters make J_1m = {} kg m^2, i_APA = {} rad/m; some value is far out of range",
                Num(inertia),
                Num(i_apa)
            ),
            Kind::SamplePeriod(ts) => write!(f, "parameter T_s = {} s must lie in [1e-6, 1] s", Num(ts)),
            Kind::ObserverModel(m) => {
                write!(f, "parameter observer_model = {} must be 1 (the paper's) or 2 (extended)", Num(m))
            }
            Kind::DeadTime { dead_time, samples, max } => {
                write!(f, "dead time T_t = {} s is {} samples; at most {max} are held", Num(dead_time), Num(samples))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::format;

    #[test]
    fn the_short_number_text_has_four_significant_digits_and_exact_integers() {
        struct Short(f64);
        impl fmt::Display for Short {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                short(self.0, f)
            }
        }
        for (x, text) in [
            (-1.0, "-1"),
            (0.0, "0"),
            (200.0, "200"),
            (1e-3, "1.000e-3"),
            (0.0015, "1.500e-3"),
            (12.34567, "1.235e1"),
            (9.9996, "1.000e1"),
            (-3.2e7 + 0.5, "-3.200e7"),
            (123_456_789_012.0, "123456789012"),
            (999_999_999_999_999.0, "999999999999999"),
            (1e9, "1000000000"),
            (1e15, "1.000e15"),
            (1.7976931348623157e308, "1.798e308"),
            (5e-324, "4.941e-324"),
            (2.5e-300, "2.500e-300"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(format!("{}", Short(x)), text, "{x}");
        }
    }
}
