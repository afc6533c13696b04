//! The design of the paper's observer (sec. 3.3): the exact discretisation of the compensated
//! 1-mass model (eq. 13, 14) and the gain by LQE (eq. 15), in f64 whatever the step's precision.

use nalgebra::{Matrix1x3, Matrix2x3, Matrix3, Matrix3x2, SMatrix, Vector3};

use crate::dare::{filter_gain, solve_filter_dare};
use crate::error::Error;
use crate::ldo::{Ldo, OneMass, Sensors, Weights};
use crate::{math, poles};

/// Zero-order-hold discretisation x+ = A_d x + B_d u of [`OneMass`] over `ts` seconds, exact:
/// with a = b/J, e = exp(-a T), g1 = (1 - e)/a and g2 = (T - g1)/a,
/// A_d = [[1, g1, -g2/(i J)], [0, e, -g1/(i J)], [0, 0, 1]], B_d = [g2, g1, 0] / J.
pub fn discretise(m: &OneMass, ts: f64) -> (Matrix3<f64>, Vector3<f64>) {
    let a = m.damping / m.inertia;
    let x = a * ts;
    let e = math::exp(-x);
    let (g1, g2) = if x.abs() < 1e-2 {
        // Series of the same expressions; truncation below 1e-16 relative for |a T| < 0.01.
        let g1 = ts
            * (1.0 - x / 2.0 + x * x / 6.0 - math::powi(x, 3) / 24.0 + math::powi(x, 4) / 120.0
                - math::powi(x, 5) / 720.0);
        let g2 = ts
            * ts
            * (0.5 - x / 6.0 + x * x / 24.0 - math::powi(x, 3) / 120.0 + math::powi(x, 4) / 720.0
                - math::powi(x, 5) / 5040.0);
        (g1, g2)
    } else {
        let one_minus_e = -math::exp_m1(-x);
        (one_minus_e / a, (x - one_minus_e) / (a * a))
    };
    let ij = m.i_apa * m.inertia;
    let ad = Matrix3::new(1.0, g1, -g2 / ij, 0.0, e, -g1 / ij, 0.0, 0.0, 1.0);
    let bd = Vector3::new(g2, g1, 0.0) / m.inertia;
    (ad, bd)
}

impl Ldo {
    /// The observer of `m` at the sample period `ts` with the LQE weights `w`.
    pub fn design(m: &OneMass, ts: f64, w: &Weights, sensors: Sensors) -> Result<Ldo, Error> {
        let (ad, bd) = discretise(m, ts);
        let q = Matrix3::from_diagonal(&w.process.map(|s| s * s));
        let singular = "C P C' + R is singular";
        let (gain, s_inv) = match sensors {
            Sensors::AngleAndSpeed => {
                let c = Matrix2x3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
                let r = SMatrix::<f64, 2, 2>::new(
                    math::powi(w.measurement[0], 2),
                    0.0,
                    0.0,
                    math::powi(w.measurement[1], 2),
                );
                let p = solve_filter_dare(&ad, &c, &q, &r)?;
                let s_inv = (c * p * c.transpose() + r).try_inverse().ok_or(singular)?;
                (filter_gain(&c, &r, &p).ok_or(singular)?, s_inv)
            }
            Sensors::AngleOnly => {
                let c = Matrix1x3::new(1.0, 0.0, 0.0);
                let r = SMatrix::<f64, 1, 1>::new(math::powi(w.measurement[0], 2));
                let p = solve_filter_dare(&ad, &c, &q, &r)?;
                let l = filter_gain(&c, &r, &p).ok_or(singular)?;
                let s = (c * p * c.transpose() + r)[(0, 0)];
                let s_inv = nalgebra::Matrix2::new(1.0 / s, 0.0, 0.0, 0.0);
                (Matrix3x2::from_columns(&[l.column(0).into_owned(), Vector3::zeros()]), s_inv)
            }
        };
        Ok(Ldo { ad, bd, gain, sensors, s_inv })
    }

    /// Error dynamics of the predictor, e+ = (A_d - A_d L C) e: its poles as
    /// frequencies |ln z| / (2 pi T_s) in Hz, ascending.
    pub fn pole_frequencies(&self, ts: f64) -> [f64; 3] {
        let m = self.ad - self.ad * self.gain * self.c();
        poles::frequencies(poles::balance(&m).complex_eigenvalues().as_slice(), ts)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The continuous model with its input as a fourth, constant state: exp(A T) holds A_d and B_d.
    fn augmented(m: &OneMass) -> SMatrix<f64, 4, 4> {
        let mut a = SMatrix::<f64, 4, 4>::zeros();
        a[(0, 1)] = 1.0;
        a[(1, 1)] = -m.damping / m.inertia;
        a[(1, 2)] = -1.0 / (m.i_apa * m.inertia);
        a[(1, 3)] = 1.0 / m.inertia;
        a
    }

    #[test]
    fn discretisation_matches_the_matrix_exponential() {
        let m = OneMass { inertia: 2.68e-4, damping: 1.12e-4, i_apa: 2468.4 };
        let ts = 1e-3;
        let e = (augmented(&m) * ts).exp();
        let (ad, bd) = discretise(&m, ts);
        for i in 0..3 {
            for j in 0..3 {
                assert!((ad[(i, j)] - e[(i, j)]).abs() <= 1e-12 * e[(i, j)].abs().max(1.0), "A_d[{i},{j}]");
            }
            assert!(
                (bd[i] - e[(i, 3)]).abs() <= 1e-10 * e[(i, 3)].abs().max(1e-12),
                "B_d[{i}]: {} vs {}",
                bd[i],
                e[(i, 3)]
            );
        }
        // a T tiny: the series branch; a T large: the closed form.
        let slow = OneMass { damping: 1e-12, ..m };
        let (ad2, _) = discretise(&slow, ts);
        assert!((ad2[(0, 1)] - ts).abs() < 1e-14);
        let fast = OneMass { damping: 0.1, ..m };
        let e2 = (augmented(&fast) * ts).exp();
        let (ad3, bd3) = discretise(&fast, ts);
        assert!((ad3[(1, 1)] - e2[(1, 1)]).abs() < 1e-12);
        assert!((bd3[0] - e2[(0, 3)]).abs() <= 1e-10 * e2[(0, 3)].abs());
    }

    #[test]
    fn the_series_branch_is_exact_up_to_its_edge() {
        // a T = 0.009, just inside the series branch: g1 and g2 to 1e-14 of the matrix
        // exponential's, where each term of the series counts (the fourth-order one is 7e-11
        // of g1, which the nominal a T of 4e-4 leaves below rounding).
        let inertia = 2.68e-4;
        let m = OneMass { inertia, damping: 9.0 * inertia, i_apa: 2468.4 };
        let ts = 1e-3;
        let e = (augmented(&m) * ts).exp();
        let (ad, bd) = discretise(&m, ts);
        let g1 = e[(1, 3)] * inertia;
        let g2 = e[(0, 3)] * inertia;
        assert!((ad[(0, 1)] / g1 - 1.0).abs() < 1e-14, "g1 {} vs {g1}", ad[(0, 1)]);
        assert!((bd[0] * inertia / g2 - 1.0).abs() < 1e-14, "g2 {} vs {g2}", bd[0] * inertia);
    }
}
