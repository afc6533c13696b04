//! Poles of a discrete error dynamics e+ = M e, reported as frequencies |ln z| / (2 pi T_s):
//! `frequencies(balance(&m).complex_eigenvalues().as_slice(), ts)`.

use crate::math;
use nalgebra::{Complex, SMatrix};

/// A diagonal similarity of `m` by powers of two that evens out its row and column norms
/// (Parlett and Reinsch), so that its eigenvalues come out accurately: the observers' states span
/// many orders of magnitude (m, m/s, N, N/s), and unbalanced the poles of the 6-state model came
/// out several Hz off.
pub fn balance<const N: usize>(m: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let mut b = *m;
    for _ in 0..64 {
        let mut changed = false;
        for i in 0..N {
            let (mut row, mut col) = (0.0, 0.0);
            for j in (0..N).filter(|j| *j != i) {
                row += b[(i, j)].abs();
                col += b[(j, i)].abs();
            }
            if row == 0.0 || col == 0.0 || !(row.is_finite() && col.is_finite()) {
                continue;
            }
            let mut f = 1.0;
            let total = row + col;
            let (mut r, mut c) = (row, col);
            while c < r / 2.0 {
                c *= 2.0;
                r /= 2.0;
                f *= 2.0;
            }
            while c > r * 2.0 {
                c /= 2.0;
                r *= 2.0;
                f /= 2.0;
            }
            if (r + c) < 0.95 * total {
                changed = true;
                for j in 0..N {
                    b[(i, j)] /= f;
                    b[(j, i)] *= f;
                }
            }
        }
        if !changed {
            break;
        }
    }
    b
}

/// Eigenvalues z as frequencies |ln z| / (2 pi ts) in Hz, ascending. A deadbeat pole (z = 0) is
/// reported as |ln(f64::MIN_POSITIVE)| / (2 pi ts), finite.
pub fn frequencies<const N: usize>(eigenvalues: &[Complex<f64>], ts: f64) -> [f64; N] {
    let mut out = [0.0; N];
    for (f, z) in out.iter_mut().zip(eigenvalues) {
        *f = math::sqrt(
            math::sq(math::ln(math::hypot(z.re, z.im).max(f64::MIN_POSITIVE))) + math::sq(math::atan2(z.im, z.re)),
        ) / (2.0 * core::f64::consts::PI * ts);
    }
    out.sort_unstable_by(f64::total_cmp);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    #[test]
    fn a_badly_scaled_similarity_has_the_poles_of_the_original() {
        // Block diagonal: a rotation by 0.3 rad scaled by 0.9, and a real pole at 0.5.
        let (r, a) = (0.9f64, 0.3f64);
        let m = Matrix3::new(r * a.cos(), -r * a.sin(), 0.0, r * a.sin(), r * a.cos(), 0.0, 0.0, 0.0, 0.5);
        let ts = 1e-3;
        let want = {
            let mut w = [(r.ln().powi(2) + a * a).sqrt(), (r.ln().powi(2) + a * a).sqrt(), 0.5f64.ln().abs()];
            w.iter_mut().for_each(|x| *x /= 2.0 * std::f64::consts::PI * ts);
            w.sort_by(|x, y| x.total_cmp(y));
            w
        };
        let t = Matrix3::from_diagonal(&nalgebra::Vector3::new(1e-9, 1.0, 1e4));
        let scaled = t.try_inverse().unwrap() * m * t;
        let poles = |m: &Matrix3<f64>| frequencies::<3>(balance(m).complex_eigenvalues().as_slice(), ts);
        for got in [poles(&m), poles(&scaled)] {
            for (g, w) in got.iter().zip(want) {
                assert!((g - w).abs() < 1e-9 * w, "{got:?} against {want:?}");
            }
        }
        // Deadbeat: finite.
        assert!(poles(&Matrix3::zeros()).iter().all(|f| f.is_finite()));
    }
}
