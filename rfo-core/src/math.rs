//! The elementary functions of the observers, from libm: the same bits on the host and on an ECU
//! (std's would be the host's C library's). Square roots are IEEE's, exact everywhere.

#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

#[inline]
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

#[inline]
pub fn ln_1p(x: f64) -> f64 {
    libm::log1p(x)
}

#[inline]
pub fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

#[inline]
pub fn round(x: f64) -> f64 {
    libm::round(x)
}

/// The fractional part, x - trunc(x) (NaN for an infinite x, as std's `fract`).
#[inline]
pub fn fract(x: f64) -> f64 {
    x - libm::trunc(x)
}

/// |re + i im| without overflow (what `Complex::norm` computes).
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// x^2 (what std's `powi(2)` computes: one product).
#[inline]
pub fn sq(x: f64) -> f64 {
    x * x
}

/// x^n by squaring (what std's `powi` computes for the small constant powers used here).
#[inline]
pub fn powi(mut x: f64, n: i32) -> f64 {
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
