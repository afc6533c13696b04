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
    }
}
