//! The matrix exponential of the zero-order-hold discretisations (nalgebra's needs std): scaling
//! and squaring with the [13/13] Pade approximant (Higham, SIAM J. Matrix Anal. Appl. 26, 2005).

use nalgebra::SMatrix;

/// The approximant's coefficients b_0..b_13.
const B: [f64; 14] = [
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
];

/// The largest 1-norm at which [13/13] is accurate to the unit roundoff without scaling.
const THETA_13: f64 = 5.371920351148152;

/// exp(M), or None when M is not finite or the approximant's denominator is singular.
pub fn expm<const N: usize>(m: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
    let norm = (0..N).map(|j| m.column(j).iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max);
    if !m.iter().all(|x| x.is_finite()) {
        return None;
    }
    let mut squarings = 0;
    let mut scale = 1.0;
    while norm * scale > THETA_13 {
        scale *= 0.5;
        squarings += 1;
    }
    let i = SMatrix::<f64, N, N>::identity();
    let a = m * scale;
    let a2 = a * a;
    let a4 = a2 * a2;
    let a6 = a4 * a2;
    let u = a * (a6 * (a6 * B[13] + a4 * B[11] + a2 * B[9]) + a6 * B[7] + a4 * B[5] + a2 * B[3] + i * B[1]);
    let v = a6 * (a6 * B[12] + a4 * B[10] + a2 * B[8]) + a6 * B[6] + a4 * B[4] + a2 * B[2] + i * B[0];
    let mut e = (v - u).try_inverse()? * (v + u);
    for _ in 0..squarings {
        e = e * e;
    }
    Some(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix3};

    #[test]
    fn a_rotation_and_a_decay_are_exact() {
        let w = 3.0;
        let e = expm(&Matrix2::new(0.0, -w, w, 0.0)).unwrap();
        let want = Matrix2::new(w.cos(), -w.sin(), w.sin(), w.cos());
        assert!((e - want).abs().max() < 1e-14, "{e} vs {want}");
        let d = expm(&Matrix3::from_diagonal(&nalgebra::Vector3::new(-1.0, -50.0, 2.0))).unwrap();
        for (got, want) in d.diagonal().iter().zip([(-1.0f64).exp(), (-50.0f64).exp(), 2.0f64.exp()]) {
            assert!((got - want).abs() <= 1e-14 * want, "{got} vs {want}");
        }
        assert!(expm(&Matrix2::new(f64::NAN, 0.0, 0.0, 1.0)).is_none());
    }

    #[test]
    fn it_agrees_with_nalgebra_s_on_a_stiff_block() {
        // A stiff 3 x 3 block of the kind the discretisations see (a fast pole and a nilpotent part).
        let m = Matrix3::new(0.0, 1e-3, 0.0, -90.0, -2.0, 1e-3, 0.0, 0.0, 0.0);
        let ours = expm(&m).unwrap();
        let theirs = m.exp();
        assert!((ours - theirs).abs().max() <= 1e-14 * theirs.abs().max(), "{ours} vs {theirs}");
    }
}
