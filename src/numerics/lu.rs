//! LU factorisation with partial pivoting of a fixed-size nalgebra matrix, on the stack, for
//! any const size (nalgebra's own `lu()` needs typenum bounds that do not carry through const
//! generics). The factors are kept row-major in plain arrays, which keeps the hot loops of the
//! integrator free of index checks.

use nalgebra::{SMatrix, SVector};

/// L (unit lower, below the diagonal) and U (on and above it) of P A, with the row order.
pub struct Lu<const S: usize> {
    rows: [[f64; S]; S],
    order: [usize; S],
    /// 1 / U_ii: the back substitution multiplies (a division is several times slower).
    inv_diag: [f64; S],
}

impl<const S: usize> Lu<S> {
    /// Factorises `a`; `None` when a pivot is zero or not finite.
    pub fn new(a: &SMatrix<f64, S, S>) -> Option<Self> {
        let mut rows = [[0.0; S]; S];
        for (i, row) in rows.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = a[(i, j)];
            }
        }
        let mut order = [0usize; S];
        for (i, o) in order.iter_mut().enumerate() {
            *o = i;
        }
        for k in 0..S {
            let mut p = k;
            let mut best = rows[k][k].abs();
            for (i, row) in rows.iter().enumerate().skip(k + 1) {
                if row[k].abs() > best {
                    best = row[k].abs();
                    p = i;
                }
            }
            if !(best > 0.0 && best.is_finite()) {
                return None;
            }
            rows.swap(p, k);
            order.swap(p, k);
            let pivot_row = rows[k];
            let inv = 1.0 / pivot_row[k];
            for row in rows.iter_mut().skip(k + 1) {
                let l = row[k] * inv;
                row[k] = l;
                if l != 0.0 {
                    for j in k + 1..S {
                        row[j] -= l * pivot_row[j];
                    }
                }
            }
        }
        let mut inv_diag = [0.0; S];
        for (i, d) in inv_diag.iter_mut().enumerate() {
            *d = 1.0 / rows[i][i];
        }
        Some(Lu { rows, order, inv_diag })
    }

    /// Solves A x = b.
    // The triangular solves read row i of the factors and x by the same index j; an iterator
    // over one of them would hide the textbook form.
    #[allow(clippy::needless_range_loop)]
    pub fn solve(&self, b: &SVector<f64, S>) -> SVector<f64, S> {
        let mut x = [0.0; S];
        for i in 0..S {
            let mut s = b[self.order[i]];
            for j in 0..i {
                s -= self.rows[i][j] * x[j];
            }
            x[i] = s;
        }
        for i in (0..S).rev() {
            let mut s = x[i];
            for j in i + 1..S {
                s -= self.rows[i][j] * x[j];
            }
            x[i] = s * self.inv_diag[i];
        }
        SVector::from(x)
    }

    /// A^-1, column by column. The columns' solves are independent of one another, so they
    /// overlap in the processor, while a chain of solves (a Rosenbrock method's stages) waits on
    /// each substitution's dependency chain; a product with the inverse has none.
    pub fn inverse(&self) -> SMatrix<f64, S, S> {
        let mut inv = SMatrix::<f64, S, S>::zeros();
        for j in 0..S {
            let mut e = SVector::<f64, S>::zeros();
            e[j] = 1.0;
            inv.set_column(j, &self.solve(&e));
        }
        inv
    }
}

/// The inverse of a 4 x 4 matrix by Laplace expansion in complementary 2 x 2 minors (the
/// adjugate over the determinant), `None` when the determinant is zero or not finite. No
/// pivot search and no substitution chain: the terms are independent products, which is what
/// makes it the fastest route for the 4-mass plant's Schur matrix, which is I plus small terms
/// and far from singular; [`Lu::inverse`] serves the other sizes.
pub fn inverse4(m: &nalgebra::Matrix4<f64>) -> Option<nalgebra::Matrix4<f64>> {
    let a = |i: usize, j: usize| m[(i, j)];
    // 2 x 2 minors of rows 0-1 (s) and of rows 2-3 (c), by their column pairs.
    let s0 = a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1);
    let s1 = a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2);
    let s2 = a(0, 0) * a(1, 3) - a(1, 0) * a(0, 3);
    let s3 = a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2);
    let s4 = a(0, 1) * a(1, 3) - a(1, 1) * a(0, 3);
    let s5 = a(0, 2) * a(1, 3) - a(1, 2) * a(0, 3);
    let c5 = a(2, 2) * a(3, 3) - a(3, 2) * a(2, 3);
    let c4 = a(2, 1) * a(3, 3) - a(3, 1) * a(2, 3);
    let c3 = a(2, 1) * a(3, 2) - a(3, 1) * a(2, 2);
    let c2 = a(2, 0) * a(3, 3) - a(3, 0) * a(2, 3);
    let c1 = a(2, 0) * a(3, 2) - a(3, 0) * a(2, 2);
    let c0 = a(2, 0) * a(3, 1) - a(3, 0) * a(2, 1);
    let det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
    if !(det != 0.0 && det.is_finite()) {
        return None;
    }
    let d = 1.0 / det;
    let mut inv = nalgebra::Matrix4::zeros();
    inv[(0, 0)] = (a(1, 1) * c5 - a(1, 2) * c4 + a(1, 3) * c3) * d;
    inv[(0, 1)] = (-a(0, 1) * c5 + a(0, 2) * c4 - a(0, 3) * c3) * d;
    inv[(0, 2)] = (a(3, 1) * s5 - a(3, 2) * s4 + a(3, 3) * s3) * d;
    inv[(0, 3)] = (-a(2, 1) * s5 + a(2, 2) * s4 - a(2, 3) * s3) * d;
    inv[(1, 0)] = (-a(1, 0) * c5 + a(1, 2) * c2 - a(1, 3) * c1) * d;
    inv[(1, 1)] = (a(0, 0) * c5 - a(0, 2) * c2 + a(0, 3) * c1) * d;
    inv[(1, 2)] = (-a(3, 0) * s5 + a(3, 2) * s2 - a(3, 3) * s1) * d;
    inv[(1, 3)] = (a(2, 0) * s5 - a(2, 2) * s2 + a(2, 3) * s1) * d;
    inv[(2, 0)] = (a(1, 0) * c4 - a(1, 1) * c2 + a(1, 3) * c0) * d;
    inv[(2, 1)] = (-a(0, 0) * c4 + a(0, 1) * c2 - a(0, 3) * c0) * d;
    inv[(2, 2)] = (a(3, 0) * s4 - a(3, 1) * s2 + a(3, 3) * s0) * d;
    inv[(2, 3)] = (-a(2, 0) * s4 + a(2, 1) * s2 - a(2, 3) * s0) * d;
    inv[(3, 0)] = (-a(1, 0) * c3 + a(1, 1) * c1 - a(1, 2) * c0) * d;
    inv[(3, 1)] = (a(0, 0) * c3 - a(0, 1) * c1 + a(0, 2) * c0) * d;
    inv[(3, 2)] = (-a(3, 0) * s3 + a(3, 1) * s1 - a(3, 2) * s0) * d;
    inv[(3, 3)] = (a(2, 0) * s3 - a(2, 1) * s1 + a(2, 2) * s0) * d;
    if inv.iter().all(|x| x.is_finite()) {
        Some(inv)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix4, Vector4};

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        let a = Matrix4::new(0.0, 2.0, 1.0, 0.0, 1.0, 1.0, 0.0, 3.0, 4.0, 0.0, 1.0, 1.0, 0.0, 5.0, 2.0, 1.0);
        let x = Vector4::new(1.0, -2.0, 0.5, 3.0);
        let got = Lu::new(&a).unwrap().solve(&(a * x));
        assert!((got - x).norm() < 1e-12, "{got}");
        assert!(Lu::new(&Matrix4::<f64>::zeros()).is_none());
        let inv = Lu::new(&a).unwrap().inverse();
        assert!((inv * a - Matrix4::identity()).norm() < 1e-14, "{inv}");
    }

    #[test]
    fn the_4x4_adjugate_inverse_equals_the_lu_inverse() {
        // Dense, with pivoting needed, and a Schur matrix like the plant's (I plus small terms).
        let a = Matrix4::new(0.0, 2.0, 1.0, 0.0, 1.0, 1.0, 0.0, 3.0, 4.0, 0.0, 1.0, 1.0, 0.0, 5.0, 2.0, 1.0);
        let b = Matrix4::from_fn(|i, j| if i == j { 1.0 } else { 0.0 } + 0.3 * ((i * 4 + j) as f64).sin());
        for m in [a, b, a.transpose() * 7.0] {
            let want = Lu::new(&m).unwrap().inverse();
            let got = inverse4(&m).unwrap();
            assert!((got - want).norm() < 1e-13 * want.norm(), "{got} vs {want}");
            assert!((got * m - Matrix4::identity()).norm() < 1e-13);
        }
        assert!(inverse4(&Matrix4::zeros()).is_none());
        let mut rank3 = a;
        rank3.set_row(3, &(a.row(0) + a.row(1)));
        assert!(inverse4(&rank3).is_none_or(|i| i.norm() > 1e12));
        assert!(inverse4(&Matrix4::from_element(f64::NAN)).is_none());
    }
}
