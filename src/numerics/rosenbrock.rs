//! ROS2, the two-stage L-stable Rosenbrock method of order 2 (Verwer, Spee, Blom and
//! Hundsdorfer 1999), with an embedded first-order solution for step-size control.
//!
//! ```text
//! (I - g h J) k1 = f(y)
//! (I - g h J) k2 = f(y + h k1) - 2 k1           g = 1 + 1/sqrt(2)
//! y+ = y + 3/2 h k1 + 1/2 h k2,   error estimate  y+ - (y + h k1) = h (k1 + k2) / 2
//! ```
//!
//! (Filtering the estimate through (I - g h J)^-1, as Shampine suggests for stiff problems,
//! changed neither the step count nor the accuracy on the EPS plant, so it is left out.)
//!
//! One factorisation of I - g h J and two right-hand sides per step, no Newton iteration:
//! linearly implicit, so stiff modes (belt, ball screw, friction regularisation) are damped
//! instead of limiting the step. Everything lives on the stack (nalgebra fixed-size types).

use nalgebra::{SMatrix, SVector};

use super::lu::Lu;

const GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;

/// Solves (I - g h J) x = b for the Jacobian J at the start of a step.
pub trait LinearSolve<const S: usize> {
    fn solve(&self, b: &SVector<f64, S>) -> SVector<f64, S>;
}

/// An autonomous ODE y' = f(y) with the linear algebra of its Jacobian.
pub trait StiffOde<const S: usize> {
    type Linear: LinearSolve<S>;
    fn rhs(&self, y: &SVector<f64, S>) -> SVector<f64, S>;
    /// f(y) and a solver for (I - gh J(y)) x = b (`None` when singular). An ODE with structure
    /// in J factorises a smaller matrix; [`Dense`] is the general case.
    fn linearize(&self, y: &SVector<f64, S>, gh: f64) -> (SVector<f64, S>, Option<Self::Linear>);
}

/// (I - g h J) factorised as a dense matrix.
pub struct Dense<const S: usize>(Lu<S>);

impl<const S: usize> Dense<S> {
    pub fn new(jacobian: &SMatrix<f64, S, S>, gh: f64) -> Option<Self> {
        Lu::new(&(SMatrix::<f64, S, S>::identity() - jacobian * gh)).map(Dense)
    }
}

impl<const S: usize> LinearSolve<S> for Dense<S> {
    fn solve(&self, b: &SVector<f64, S>) -> SVector<f64, S> {
        self.0.solve(b)
    }
}

/// Error-control settings: a step is accepted when
/// `rms(err_i / (atol_i + rtol |y_i|)) <= 1`.
#[derive(Clone, Copy, Debug)]
pub struct Tolerances<const S: usize> {
    pub rtol: f64,
    pub atol: SVector<f64, S>,
    /// Largest internal step (s).
    pub h_max: f64,
    /// Most accepted and rejected steps in one call; more is an error, not a hang.
    pub max_steps: u32,
}

/// Counters of one call of [`integrate`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    pub accepted: u32,
    pub rejected: u32,
}

/// Integrates `y` over `span` seconds. `h` is the step to try first and, on return, the step
/// the controller proposes next. `on_step(y_old, y_new, dt)` runs after each accepted step and
/// may replace components of `y_new` that the caller knows exactly.
pub fn integrate<const S: usize, O: StiffOde<S>>(
    ode: &O,
    y: &mut SVector<f64, S>,
    span: f64,
    h: &mut f64,
    tol: &Tolerances<S>,
    mut on_step: impl FnMut(&SVector<f64, S>, &mut SVector<f64, S>, f64),
) -> Result<Stats, String> {
    let mut stats = Stats::default();
    let mut done = 0.0;
    let h_min = 1e-14 * span.max(1e-9);
    *h = h.clamp(h_min, tol.h_max);
    while done < span {
        if stats.accepted + stats.rejected >= tol.max_steps {
            return Err(format!(
                "{} internal steps covered only {done:e} s of {span:e} s (limit per call)",
                tol.max_steps
            ));
        }
        let remaining = span - done;
        // Take the rest in one step when it is close, instead of leaving a sliver.
        let last = *h >= remaining * (1.0 - 1e-12);
        let dt = if last { remaining } else { h.min(remaining) };
        let (f0, linear) = ode.linearize(y, GAMMA * dt);
        let step = linear.map(|lu| {
            let k1 = lu.solve(&f0);
            let f1 = ode.rhs(&(*y + k1 * dt));
            let k2 = lu.solve(&(f1 - k1 * 2.0));
            (k1, k2, (k1 + k2) * (0.5 * dt))
        });
        let (err, y_new): (f64, _) = match step {
            Some((k1, k2, est)) => {
                let y_new = *y + (k1 * 1.5 + k2 * 0.5) * dt;
                let mut sum = 0.0;
                for i in 0..S {
                    let e = est[i];
                    let scale = tol.atol[i] + tol.rtol * y[i].abs().max(y_new[i].abs());
                    sum += (e / scale) * (e / scale);
                }
                ((sum / S as f64).sqrt(), y_new)
            }
            None => (f64::INFINITY, *y),
        };
        if err.is_finite() && err <= 1.0 {
            let mut y_new = y_new;
            on_step(y, &mut y_new, dt);
            *y = y_new;
            done = if last { span } else { done + dt };
            stats.accepted += 1;
            let grow: f64 = if err > 0.0 { (0.9 / err.sqrt()).clamp(0.2, 5.0) } else { 5.0 };
            // Keep the proposal of the last full step: truncating to hit `span` says nothing
            // about what the dynamics allow.
            if !last || dt >= *h {
                *h = (dt * grow).min(tol.h_max);
            }
        } else {
            stats.rejected += 1;
            let shrink: f64 = if err.is_finite() { (0.9 / err.sqrt()).clamp(0.1, 0.9) } else { 0.1 };
            *h = dt * shrink;
            if *h < h_min {
                return Err(format!("step size fell below {h_min:e} s (error estimate {err:e})"));
            }
        }
        if !y.iter().all(|v| v.is_finite()) {
            return Err("the state is no longer finite".into());
        }
    }
    Ok(stats)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Vector2};

    /// Undamped oscillator with a stiff, heavily damped second mode: y = [x, v].
    struct Oscillator {
        omega: f64,
        damping: f64,
    }

    impl StiffOde<2> for Oscillator {
        type Linear = Dense<2>;
        fn rhs(&self, y: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(y[1], -self.omega * self.omega * y[0] - self.damping * y[1])
        }
        fn linearize(&self, y: &Vector2<f64>, gh: f64) -> (Vector2<f64>, Option<Dense<2>>) {
            let j = Matrix2::new(0.0, 1.0, -self.omega * self.omega, -self.damping);
            (self.rhs(y), Dense::new(&j, gh))
        }
    }

    fn run(rtol: f64) -> f64 {
        let ode = Oscillator { omega: 2.0 * std::f64::consts::PI, damping: 0.0 };
        let mut y = Vector2::new(1.0, 0.0);
        let mut h = 1e-3;
        let tol = Tolerances { rtol, atol: Vector2::new(rtol, rtol), h_max: 0.1, max_steps: 1_000_000 };
        integrate(&ode, &mut y, 1.0, &mut h, &tol, |_, _, _| {}).unwrap();
        (y[0] - 1.0).abs() + y[1].abs()
    }

    #[test]
    fn error_follows_the_tolerance() {
        let coarse = run(1e-4);
        let fine = run(1e-8);
        assert!(coarse < 1e-2, "coarse error {coarse}");
        assert!(fine < 1e-5, "fine error {fine}");
        assert!(fine < coarse / 50.0, "tighter tolerance did not help: {coarse} -> {fine}");
    }

    /// y' = lambda y for both components, lambda very negative.
    struct Decay(f64);

    impl StiffOde<2> for Decay {
        type Linear = Dense<2>;
        fn rhs(&self, y: &Vector2<f64>) -> Vector2<f64> {
            y * self.0
        }
        fn linearize(&self, y: &Vector2<f64>, gh: f64) -> (Vector2<f64>, Option<Dense<2>>) {
            (self.rhs(y), Dense::new(&(Matrix2::identity() * self.0), gh))
        }
    }

    #[test]
    fn one_step_on_a_very_stiff_decay_is_l_stable() {
        // L-stability: the stability function R(z) = y1 / y0 vanishes as z = h lambda -> -inf.
        // For ROS2 R(z) = (1 + (1 - 2g) z + (g^2 - 2g + 1/2) z^2) / (1 - g z)^2, and the z^2 term
        // vanishes only at g = 1 + 1/sqrt(2): then |R(-1e6)| = 8.3e-7. A gamma 1 % off leaves
        // R(-inf) = (g^2 - 2g + 1/2) / g^2 = 8e-3.
        let ode = Decay(-1e9);
        let mut y = Vector2::new(1.0, -2.0);
        let mut h = 1e-3;
        let tol = Tolerances { rtol: 1e12, atol: Vector2::new(1e12, 1e12), h_max: 1e-3, max_steps: 1 };
        let stats = integrate(&ode, &mut y, 1e-3, &mut h, &tol, |_, _, _| {}).unwrap();
        assert_eq!(stats, Stats { accepted: 1, rejected: 0 });
        let g = GAMMA;
        let z = -1e6;
        let r = (1.0 + (1.0 - 2.0 * g) * z + (g * g - 2.0 * g + 0.5) * z * z) / ((1.0 - g * z) * (1.0 - g * z));
        assert!((y[0] - r).abs() < 1e-12 && (y[1] + 2.0 * r).abs() < 1e-12, "{y:?} vs R = {r}");
        assert!(y[0].abs() < 1e-6, "|R(-1e6)| = {}", y[0].abs());
        assert!((g - (1.0 + std::f64::consts::FRAC_1_SQRT_2)).abs() < 1e-15);
    }

    #[test]
    fn stiff_decay_is_damped_in_few_steps() {
        // An overdamped mode with time constant 1e-7 s: an explicit method needs 1e7 steps.
        let ode = Oscillator { omega: 1.0, damping: 1e7 };
        // On the slow manifold (v = -x / 1e7) the fast mode needs no resolving.
        let mut y = Vector2::new(1.0, -1e-7);
        let mut h = 1e-6;
        let tol = Tolerances { rtol: 1e-6, atol: Vector2::new(1e-8, 1e-8), h_max: 0.1, max_steps: 1_000_000 };
        let stats = integrate(&ode, &mut y, 1.0, &mut h, &tol, |_, _, _| {}).unwrap();
        // Slow mode: x' = -x / 1e7 (time constant 1e7 s) barely moves.
        assert!((y[0] - 1.0).abs() < 1e-5, "x = {}", y[0]);
        assert!(stats.accepted < 100, "{stats:?}");
    }
}
