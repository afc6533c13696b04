//! The elementary functions of the observers, from libm: the same bits on the host and on an ECU
//! (std's would be the host's C library's). Square roots are IEEE's, exact everywhere. In the
//! f32 step ([`crate::single`]) libm's f32 functions.

use super::Real;
use crate::Elementary;

#[inline]
pub fn exp(x: Real) -> Real {
    <Real as Elementary>::exp(x)
}

#[inline]
pub fn exp_m1(x: Real) -> Real {
    <Real as Elementary>::exp_m1(x)
}

#[inline]
pub fn ln(x: Real) -> Real {
    <Real as Elementary>::ln(x)
}

#[inline]
pub fn ln_1p(x: Real) -> Real {
    <Real as Elementary>::ln_1p(x)
}

#[inline]
pub fn sqrt(x: Real) -> Real {
    <Real as Elementary>::sqrt(x)
}

#[inline]
pub fn pow(x: Real, y: Real) -> Real {
    <Real as Elementary>::pow(x, y)
}

#[inline]
pub fn round(x: Real) -> Real {
    <Real as Elementary>::round(x)
}

/// The fractional part, x - trunc(x) (NaN for an infinite x, as std's `fract`).
#[inline]
pub fn fract(x: Real) -> Real {
    x - <Real as Elementary>::trunc(x)
}

/// |re + i im| without overflow (what `Complex::norm` computes).
#[inline]
pub fn hypot(x: Real, y: Real) -> Real {
    <Real as Elementary>::hypot(x, y)
}

#[inline]
pub fn atan2(y: Real, x: Real) -> Real {
    <Real as Elementary>::atan2(y, x)
}

/// A cube root within 3.2 % for a positive normal x ([`Elementary::cbrt_estimate`]).
#[inline]
pub fn cbrt_estimate(x: Real) -> Real {
    <Real as Elementary>::cbrt_estimate(x)
}

/// x^2 (what std's `powi(2)` computes: one product).
#[inline]
pub fn sq(x: Real) -> Real {
    x * x
}

/// x^n by squaring (what std's `powi` computes for the small constant powers used here).
#[inline]
pub fn powi(mut x: Real, n: i32) -> Real {
    let mut k = n.unsigned_abs();
    let mut r = 1.0;
    loop {
        if k & 1 == 1 {
            r *= x;
        }
        k >>= 1;
        if k == 0 {
            break;
        }
        x *= x;
    }
    if n < 0 {
        1.0 / r
    } else {
        r
    }
}
