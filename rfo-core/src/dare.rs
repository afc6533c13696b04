//! The discrete algebraic Riccati equation of the steady-state Kalman filter (LQE),
//!
//! ```text
//! P = A P A' - A P C' (C P C' + R)^-1 C P A' + Q,
//! ```
//!
//! solved by the structure-preserving doubling algorithm (Chu, Fan, Lin 2005), which converges
//! quadratically; the result is checked by its residual.

use nalgebra::SMatrix;

use crate::error::{Error, Kind};

/// Steady-state predictor covariance `P` of `x+ = A x + w`, `y = C x + v` with
/// `cov(w) = Q`, `cov(v) = R`.
pub fn solve_filter_dare<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    c: &SMatrix<f64, M, N>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
) -> Result<SMatrix<f64, N, N>, Error> {
    let r_inv = r.try_inverse().ok_or("the measurement-noise matrix R is singular")?;
    let identity = SMatrix::<f64, N, N>::identity();
    // Dual of the control-form doubling: A0 = A', G0 = C' R^-1 C, H0 = Q.
    let mut ak = a.transpose();
    let mut gk = c.transpose() * r_inv * c;
    let mut hk = *q;
    for _ in 0..200 {
        let inv = (identity + gk * hk).try_inverse().ok_or("doubling step: I + G H is singular")?;
        let a_next = ak * inv * ak;
        let g_next = gk + ak * inv * gk * ak.transpose();
        let h_next = hk + ak.transpose() * hk * inv * ak;
        let change = (h_next - hk).norm();
        ak = a_next;
        gk = (g_next + g_next.transpose()) * 0.5;
        hk = (h_next + h_next.transpose()) * 0.5;
        if !hk.iter().all(|x| x.is_finite()) {
            return Err("the Riccati iteration diverged (is the pair (A, C) detectable?)".into());
        }
        if change <= 1e-15 * hk.norm() {
            let residual = filter_dare_residual(a, c, q, r, &hk);
            if residual > 1e-9 * hk.norm().max(q.norm()) {
                return Err(Error::new(Kind::RiccatiResidual(residual)));
            }
            if !is_stabilising(a, c, r, &hk) {
                return Err("the Riccati solution is not stabilising: a mode that does not decay is either not seen by the measurements (the pair (A, C) is not detectable) or driven by no process noise (a weight near zero on a state that integrates)".into());
            }
            return Ok(hk);
        }
    }
    Err("the Riccati iteration did not converge in 200 doubling steps".into())
}

/// Whether the predictor A - A L C of the gain of `p` has all eigenvalues inside the unit
/// circle: its 2^16-th power, by repeated squaring, must have shrunk below 1/2.
fn is_stabilising<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    c: &SMatrix<f64, M, N>,
    r: &SMatrix<f64, M, M>,
    p: &SMatrix<f64, N, N>,
) -> bool {
    let Some(l) = filter_gain(c, r, p) else { return false };
    let mut m = a - a * l * c;
    for _ in 0..16 {
        m = m * m;
    }
    m.norm() < 0.5
}

/// Norm of `A P A' - A P C' (C P C' + R)^-1 C P A' + Q - P`.
pub fn filter_dare_residual<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    c: &SMatrix<f64, M, N>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
    p: &SMatrix<f64, N, N>,
) -> f64 {
    let s = c * p * c.transpose() + r;
    match s.try_inverse() {
        Some(s_inv) => {
            let apc = a * p * c.transpose();
            (a * p * a.transpose() - apc * s_inv * apc.transpose() + q - p).norm()
        }
        None => f64::INFINITY,
    }
}

/// Kalman gain of the filter (measurement-update) form: `L = P C' (C P C' + R)^-1`.
pub fn filter_gain<const N: usize, const M: usize>(
    c: &SMatrix<f64, M, N>,
    r: &SMatrix<f64, M, M>,
    p: &SMatrix<f64, N, N>,
) -> Option<SMatrix<f64, N, M>> {
    (c * p * c.transpose() + r).try_inverse().map(|s| p * c.transpose() * s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix1, Matrix1x2, Matrix2};

    #[test]
    fn scalar_case_matches_the_closed_form() {
        // p = a^2 p - a^2 p^2 / (p + r) + q  =>  p^2 + (r - a^2 r - q) p - q r = 0.
        let (a, q, r) = (0.9, 0.5, 2.0);
        let p = solve_filter_dare(&Matrix1::new(a), &Matrix1::new(1.0), &Matrix1::new(q), &Matrix1::new(r)).unwrap()[0];
        let b = r - a * a * r - q;
        let exact = (-b + (b * b + 4.0 * q * r).sqrt()) / 2.0;
        assert!((p - exact).abs() < 1e-12 * exact, "{p} vs {exact}");
    }

    #[test]
    fn integrator_chain_converges_with_small_residual() {
        let dt = 1e-3;
        let a = Matrix2::new(1.0, dt, 0.0, 1.0);
        let c = Matrix1x2::new(1.0, 0.0);
        let q = Matrix2::new(1e-10, 0.0, 0.0, 1e-4);
        let r = Matrix1::new(1e-6);
        let p = solve_filter_dare(&a, &c, &q, &r).unwrap();
        assert!(filter_dare_residual(&a, &c, &q, &r, &p) < 1e-12 * p.norm());
        assert!(p.symmetric_eigenvalues().iter().all(|e| *e > 0.0));
    }

    #[test]
    fn the_observers_riccati_solutions_hold_the_equation_to_machine_precision() {
        // The paper observer's discretised 1-mass model at the default, a wide and a very small
        // set of weights: the doubling runs to a relative change of 1e-15, so the residual sits at
        // rounding (measured at most 1.5e-16 of |P|). With the convergence test loosened to 1e-4
        // the small weights stop one doubling early: 1.2e-14 of |P|, which the bound catches.
        use crate::design::paper::discretise;
        use crate::ldo::OneMass;
        use nalgebra::{Matrix2x3, Matrix3};
        let (ad, _) = discretise(&OneMass { inertia: 2.6766e-4, damping: 1.1246e-4, i_apa: 2468.4 }, 1e-3);
        let c = Matrix2x3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        for (q, r) in
            [((1e-6, 1e-3, 1.0), (5e-5, 0.05)), ((1e-5, 0.02, 20.0), (2e-4, 0.3)), ((1e-9, 1e-7, 1e-4), (5e-5, 0.05))]
        {
            let qm = Matrix3::from_diagonal(&nalgebra::Vector3::new(q.0 * q.0, q.1 * q.1, q.2 * q.2));
            let rm = Matrix2::new(r.0 * r.0, 0.0, 0.0, r.1 * r.1);
            let p = solve_filter_dare(&ad, &c, &qm, &rm).unwrap();
            let residual = filter_dare_residual(&ad, &c, &qm, &rm, &p);
            assert!(residual <= 1e-15 * p.norm(), "residual {residual:e} of |P| {:e}", p.norm());
        }
    }

    #[test]
    fn undetectable_unstable_pair_is_refused() {
        // The second state grows and is not measured: no stabilising solution.
        let a = Matrix2::new(0.5, 0.0, 0.0, 1.5);
        let c = Matrix1x2::new(1.0, 0.0);
        let q = Matrix2::identity();
        assert!(solve_filter_dare(&a, &c, &q, &Matrix1::new(1.0)).is_err());
    }
}
