//! LU factorisation with partial pivoting of a fixed-size nalgebra matrix, in place and on the
//! stack, for any const size (nalgebra's own `lu()` needs typenum bounds that do not carry
//! through const generics).

use nalgebra::{SMatrix, SVector};

/// L (unit lower, below the diagonal) and U (on and above it) of P A, with the row pivots.
pub struct Lu<const S: usize> {
    lu: SMatrix<f64, S, S>,
    pivot: [usize; S],
}

impl<const S: usize> Lu<S> {
    /// Factorises `a`; `None` when a pivot is zero or not finite.
    pub fn new(mut a: SMatrix<f64, S, S>) -> Option<Self> {
        let mut pivot = [0usize; S];
        for k in 0..S {
            let mut p = k;
            let mut best = a[(k, k)].abs();
            for i in k + 1..S {
                if a[(i, k)].abs() > best {
                    best = a[(i, k)].abs();
                    p = i;
                }
            }
            if !(best > 0.0 && best.is_finite()) {
                return None;
            }
            pivot[k] = p;
            if p != k {
                a.swap_rows(p, k);
            }
            let inv = 1.0 / a[(k, k)];
            for i in k + 1..S {
                let l = a[(i, k)] * inv;
                a[(i, k)] = l;
                if l != 0.0 {
                    for j in k + 1..S {
                        a[(i, j)] -= l * a[(k, j)];
                    }
                }
            }
        }
        Some(Lu { lu: a, pivot })
    }

    /// Solves A x = b.
    pub fn solve(&self, b: &SVector<f64, S>) -> SVector<f64, S> {
        let mut x = *b;
        for k in 0..S {
            x.swap_rows(k, self.pivot[k]);
        }
        for i in 0..S {
            let mut s = x[i];
            for j in 0..i {
                s -= self.lu[(i, j)] * x[j];
            }
            x[i] = s;
        }
        for i in (0..S).rev() {
            let mut s = x[i];
            for j in i + 1..S {
                s -= self.lu[(i, j)] * x[j];
            }
            x[i] = s / self.lu[(i, i)];
        }
        x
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
        let got = Lu::new(a).unwrap().solve(&(a * x));
        assert!((got - x).norm() < 1e-12, "{got}");
        assert!(Lu::new(Matrix4::<f64>::zeros()).is_none());
    }
}
