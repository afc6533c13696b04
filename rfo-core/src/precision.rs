//! The two precisions of the per-sample code. The step modules ([`crate::math`],
//! [`crate::friction`], [`crate::motor`], [`crate::monitor`], [`crate::learn`],
//! [`crate::two_mass`], [`crate::ldo`], [`crate::observer`]) are written once in terms of `Real`:
//! compiled at the crate's root with `Real = f64` (the FMU, the f64 ECU library) and again in
//! [`crate::single`] with `Real = f32`. Every design ([`crate::design`]) is f64; the f32 step runs
//! on it rounded to f32 ([`ToPrecision`]).

use nalgebra::{SMatrix, Scalar};

/// The elementary functions of one precision, from libm (`exp` or `expf`, ...). Called as
/// `<Real as Elementary>::exp(x)`, never as a method: std's inherent methods would win on a
/// host and compute other bits.
pub trait Elementary: Copy {
    fn exp(x: Self) -> Self;
    fn exp_m1(x: Self) -> Self;
    fn ln(x: Self) -> Self;
    fn ln_1p(x: Self) -> Self;
    fn sqrt(x: Self) -> Self;
    fn pow(x: Self, y: Self) -> Self;
    fn round(x: Self) -> Self;
    fn trunc(x: Self) -> Self;
    fn hypot(x: Self, y: Self) -> Self;
    fn atan2(y: Self, x: Self) -> Self;
    /// A cube root within 3.2 % for a positive normal x, from the bits: the exponent (and the
    /// mantissa with it) divided by three, less the bias that centres the error (the start of
    /// [`crate::grip::utilisation_from_trail`]'s iteration, no libm call).
    fn cbrt_estimate(x: Self) -> Self;
}

macro_rules! elementary {
    ($t:ty, $cbrt_bias:literal: $exp:ident $exp_m1:ident $ln:ident $ln_1p:ident $sqrt:ident $pow:ident $round:ident $trunc:ident $hypot:ident $atan2:ident) => {
        impl Elementary for $t {
            #[inline]
            fn exp(x: $t) -> $t {
                libm::$exp(x)
            }
            #[inline]
            fn exp_m1(x: $t) -> $t {
                libm::$exp_m1(x)
            }
            #[inline]
            fn ln(x: $t) -> $t {
                libm::$ln(x)
            }
            #[inline]
            fn ln_1p(x: $t) -> $t {
                libm::$ln_1p(x)
            }
            #[inline]
            fn sqrt(x: $t) -> $t {
                libm::$sqrt(x)
            }
            #[inline]
            fn pow(x: $t, y: $t) -> $t {
                libm::$pow(x, y)
            }
            #[inline]
            fn round(x: $t) -> $t {
                libm::$round(x)
            }
            #[inline]
            fn trunc(x: $t) -> $t {
                libm::$trunc(x)
            }
            #[inline]
            fn hypot(x: $t, y: $t) -> $t {
                libm::$hypot(x, y)
            }
            #[inline]
            fn atan2(y: $t, x: $t) -> $t {
                libm::$atan2(y, x)
            }
            #[inline]
            fn cbrt_estimate(x: $t) -> $t {
                <$t>::from_bits(x.to_bits() / 3 + $cbrt_bias)
            }
        }
    };
}

// The cube root's bias: two thirds of 1.0's bits less the offset that makes the error's extremes
// over a mantissa's range [1, 8) equal and opposite (+-3.16 %, found by a search over the offset).
elementary!(f64, 0x2A9F_7625_273B_E817: exp expm1 log log1p sqrt pow round trunc hypot atan2);
elementary!(f32, 0x2A51_067F: expf expm1f logf log1pf sqrtf powf roundf truncf hypotf atan2f);

/// A designed value in the step's precision: the identity for f64, rounding to nearest for f32.
/// Implemented for the numbers, arrays, matrices and options the designs hold, and for each
/// design type by [`precision!`] in its module.
pub trait ToPrecision<T> {
    fn to_precision(&self) -> T;
}

impl ToPrecision<f64> for f64 {
    fn to_precision(&self) -> f64 {
        *self
    }
}

impl ToPrecision<f32> for f64 {
    fn to_precision(&self) -> f32 {
        *self as f32
    }
}

macro_rules! identity {
    ($($t:ty)*) => {$(
        impl ToPrecision<$t> for $t {
            fn to_precision(&self) -> $t {
                *self
            }
        }
    )*};
}

identity!(bool usize u32);

impl<A: ToPrecision<B>, B, const K: usize> ToPrecision<[B; K]> for [A; K] {
    fn to_precision(&self) -> [B; K] {
        core::array::from_fn(|i| self[i].to_precision())
    }
}

impl<A: ToPrecision<B>, B> ToPrecision<Option<B>> for Option<A> {
    fn to_precision(&self) -> Option<B> {
        self.as_ref().map(ToPrecision::to_precision)
    }
}

impl<A: ToPrecision<B> + Scalar, B: Scalar, const R: usize, const C: usize> ToPrecision<SMatrix<B, R, C>>
    for SMatrix<A, R, C>
{
    fn to_precision(&self) -> SMatrix<B, R, C> {
        self.map(|x| x.to_precision())
    }
}

/// `ToPrecision` for a struct of the step modules, field by field, from its f64 twin at the
/// crate's root: `precision!(crate::friction::Friction => Friction { coulomb, stiction, ... })`.
macro_rules! precision {
    ($from:path => $to:ident { $($field:ident),* $(,)? }) => {
        impl $crate::ToPrecision<$to> for $from {
            fn to_precision(&self) -> $to {
                $to { $($field: $crate::ToPrecision::to_precision(&self.$field)),* }
            }
        }
    };
}
