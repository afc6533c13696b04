//! Linearly implicit Rosenbrock methods with embedded error estimates, in the form of Hairer and
//! Wanner (Solving ODEs II, sec. IV.7) for an autonomous y' = f(y):
//!
//! ```text
//! (I - g h J) K_i = g h f(y + sum_j a_ij K_j) + g sum_j c_ij K_j      (j < i)
//! y+ = y + sum_j m_j K_j,   error estimate  sum_j e_j K_j
//! ```
//!
//! One factorisation of I - g h J per step and one solve per stage, no Newton iteration, so stiff
//! modes (belt, ball screw, friction regularisation) are damped instead of limiting the step.
//! Three methods, all L-stable:
//!
//! * [`ROS2`]: two stages, order 2, embedded order 1 (Verwer, Spee, Blom and Hundsdorfer 1999):
//!   (I - g h J) k1 = f(y), (I - g h J) k2 = f(y + h k1) - 2 k1, y+ = y + h (3 k1 + k2) / 2,
//!   error h (k1 + k2) / 2, g = 1 + 1/sqrt(2); here with K = g h k.
//! * [`RODAS3`]: four stages (three evaluations of f), order 3, stiffly accurate, embedded order 2
//!   (Sandu, Verwer, Blom, Spee, Carmichael and Potra 1997).
//! * [`RODAS4`]: six stages, order 4, stiffly accurate, embedded order 3 (Hairer and Wanner 1996).
//!
//! (Filtering the estimate through (I - g h J)^-1, as Shampine suggests for stiff problems,
//! changed neither the step count nor the accuracy of ROS2 on the EPS plant, so it is left out.)
//! Everything lives on the stack (nalgebra fixed-size types).

use nalgebra::{SMatrix, SVector};

use super::lu::Lu;

/// Most stages of the methods here.
const MAX_STAGES: usize = 6;

/// The coefficients of one method (strictly lower triangular `a` and `c`).
#[derive(Debug)]
pub struct Method {
    pub name: &'static str,
    pub stages: usize,
    pub gamma: f64,
    pub a: [[f64; MAX_STAGES]; MAX_STAGES],
    pub c: [[f64; MAX_STAGES]; MAX_STAGES],
    pub m: [f64; MAX_STAGES],
    pub e: [f64; MAX_STAGES],
    /// Whether stage i evaluates f anew (false: its argument equals the previous stage's).
    pub new_f: [bool; MAX_STAGES],
    /// Stage times t + alpha_i h, and gamma_i = sum_j gamma_ij, the weights of h df/dt.
    pub alpha: [f64; MAX_STAGES],
    pub gamma_sum: [f64; MAX_STAGES],
    /// The local order of the error estimate (embedded order + 1): the controller's exponent.
    pub error_order: f64,
}

const G2: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;
const Z: [f64; MAX_STAGES] = [0.0; MAX_STAGES];

pub const ROS2: Method = Method {
    name: "ROS2",
    stages: 2,
    gamma: G2,
    a: [Z, [1.0 / G2, 0.0, 0.0, 0.0, 0.0, 0.0], Z, Z, Z, Z],
    c: [Z, [-2.0 / G2, 0.0, 0.0, 0.0, 0.0, 0.0], Z, Z, Z, Z],
    m: [1.5 / G2, 0.5 / G2, 0.0, 0.0, 0.0, 0.0],
    e: [0.5 / G2, 0.5 / G2, 0.0, 0.0, 0.0, 0.0],
    new_f: [true, true, false, false, false, false],
    alpha: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
    gamma_sum: [G2, -G2, 0.0, 0.0, 0.0, 0.0],
    error_order: 2.0,
};

pub const RODAS3: Method = Method {
    name: "RODAS3",
    stages: 4,
    gamma: 0.5,
    a: [Z, Z, [2.0, 0.0, 0.0, 0.0, 0.0, 0.0], [2.0, 0.0, 1.0, 0.0, 0.0, 0.0], Z, Z],
    c: [
        Z,
        [4.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [1.0, -1.0, 0.0, 0.0, 0.0, 0.0],
        [1.0, -1.0, -8.0 / 3.0, 0.0, 0.0, 0.0],
        Z,
        Z,
    ],
    m: [2.0, 0.0, 1.0, 1.0, 0.0, 0.0],
    e: [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
    new_f: [true, false, true, true, false, false],
    alpha: [0.0, 0.0, 1.0, 1.0, 0.0, 0.0],
    gamma_sum: [0.5, 1.5, 0.0, 0.0, 0.0, 0.0],
    error_order: 3.0,
};

const R4A: [f64; 10] = [
    1.544,
    0.9466785280815826,
    0.2557011698983284,
    3.314825187068521,
    2.896124015972201,
    0.9986419139977817,
    1.221224509226641,
    6.019134481288629,
    12.53708332932087,
    -0.687886036105895,
];

pub const RODAS4: Method = Method {
    name: "RODAS4",
    stages: 6,
    gamma: 0.25,
    a: [
        Z,
        [R4A[0], 0.0, 0.0, 0.0, 0.0, 0.0],
        [R4A[1], R4A[2], 0.0, 0.0, 0.0, 0.0],
        [R4A[3], R4A[4], R4A[5], 0.0, 0.0, 0.0],
        [R4A[6], R4A[7], R4A[8], R4A[9], 0.0, 0.0],
        [R4A[6], R4A[7], R4A[8], R4A[9], 1.0, 0.0],
    ],
    c: [
        Z,
        [-5.6688, 0.0, 0.0, 0.0, 0.0, 0.0],
        [-2.430093356833875, -0.2063599157091915, 0.0, 0.0, 0.0, 0.0],
        [-0.1073529058151375, -9.594562251023355, -20.47028614809616, 0.0, 0.0, 0.0],
        [7.496443313967647, -10.24680431464352, -33.99990352819905, 11.7089089320616, 0.0, 0.0],
        [8.083246795921522, -7.981132988064893, -31.52159432874371, 16.31930543123136, -6.058818238834054, 0.0],
    ],
    m: [R4A[6], R4A[7], R4A[8], R4A[9], 1.0, 1.0],
    e: [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
    new_f: [true; MAX_STAGES],
    alpha: [0.0, 0.386, 0.210, 0.630, 1.0, 1.0],
    gamma_sum: [0.25, -0.1043, 0.1035, -0.0362, 0.0, 0.0],
    error_order: 4.0,
};

/// The methods by their number in the EpsPlant's `solver` parameter (1, 2, 3).
pub const METHODS: [&Method; 3] = [&ROS2, &RODAS3, &RODAS4];

/// Solves (I - g h J) x = b for the Jacobian J at the start of a step.
pub trait LinearSolve<const S: usize> {
    fn solve(&self, b: &SVector<f64, S>) -> SVector<f64, S>;
}

/// An ODE y' = f(t, y), t counted from the start of the span of [`integrate`], with the linear
/// algebra of its Jacobian.
pub trait StiffOde<const S: usize> {
    type Linear: LinearSolve<S>;
    fn rhs(&self, t: f64, y: &SVector<f64, S>) -> SVector<f64, S>;
    /// f(t, y), df/dt (t, y) and a solver for (I - gh J(t, y)) x = b (`None` when singular).
    /// An ODE with structure in J factorises a smaller matrix; [`Dense`] is the general case.
    #[allow(clippy::type_complexity)] // the three results of one evaluation
    fn linearize(
        &self,
        t: f64,
        y: &SVector<f64, S>,
        gh: f64,
    ) -> (SVector<f64, S>, SVector<f64, S>, Option<Self::Linear>);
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
    pub method: &'static Method,
}

/// Counters of one call of [`integrate`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    pub accepted: u32,
    pub rejected: u32,
}

/// One step of `method` from y at t over dt: (y+, error estimate), or `None` when I - g h J is
/// singular. The stage equations, with the time derivative of a non-autonomous f:
/// (I - g h J) K_i = g h f(t + alpha_i h, y + sum a_ij K_j) + g sum c_ij K_j + g gamma_i h^2 df/dt.
fn attempt<const S: usize, O: StiffOde<S>>(
    ode: &O,
    method: &Method,
    t: f64,
    y: &SVector<f64, S>,
    dt: f64,
) -> Option<(SVector<f64, S>, SVector<f64, S>)> {
    let gh = method.gamma * dt;
    let (f0, ft, linear) = ode.linearize(t, y, gh);
    let lu = linear?;
    let mut k = [SVector::<f64, S>::zeros(); MAX_STAGES];
    let mut f = f0;
    for i in 0..method.stages {
        if i > 0 && method.new_f[i] {
            let mut arg = *y;
            for (j, kj) in k.iter().enumerate().take(i) {
                if method.a[i][j] != 0.0 {
                    arg += kj * method.a[i][j];
                }
            }
            f = ode.rhs(t + method.alpha[i] * dt, &arg);
        }
        let mut b = f * gh;
        if method.gamma_sum[i] != 0.0 {
            b += ft * (gh * method.gamma_sum[i] * dt);
        }
        for (j, kj) in k.iter().enumerate().take(i) {
            if method.c[i][j] != 0.0 {
                b += kj * (method.gamma * method.c[i][j]);
            }
        }
        k[i] = lu.solve(&b);
    }
    let (mut y_new, mut err) = (*y, SVector::<f64, S>::zeros());
    for (i, ki) in k.iter().enumerate().take(method.stages) {
        if method.m[i] != 0.0 {
            y_new += ki * method.m[i];
        }
        if method.e[i] != 0.0 {
            err += ki * method.e[i];
        }
    }
    Some((y_new, err))
}

/// err^(-1/order), the controller's step ratio before its safety factor and clamps, for an
/// error norm `err` > 0. The callers clamp the result to [0.1, 5.6], which `err` outside
/// [1e-3, 1e3] cannot reach, so `err` is clamped to that range first. Orders 2 and 4 take square
/// roots; order 3 (RODAS3, one root per step, where the step is cheap enough for libm's `cbrt`
/// and `powf` to show in the profile) an inverse cube root by Newton's iteration from an
/// exponent-thirding guess (7 % off at worst); four iterations leave rounding (a test holds it).
pub fn step_factor(err: f64, order: f64) -> f64 {
    let e = err.clamp(1e-3, 1e3);
    if order == 2.0 {
        1.0 / e.sqrt()
    } else if order == 4.0 {
        1.0 / e.sqrt().sqrt()
    } else if order == 3.0 {
        // The bit pattern of a positive double is nearly affine in its logarithm.
        const ONE_AND_A_THIRD: u64 = 0x5540_0000_0000_0000; // 4/3 of the bits of 1.0
        let mut y = f64::from_bits(ONE_AND_A_THIRD - e.to_bits() / 3);
        let e_third = e * (1.0 / 3.0);
        for _ in 0..4 {
            // y (4 - e y^3) / 3, arranged for a short dependency chain.
            let y2 = y * y;
            y = y * (4.0 / 3.0) - e_third * y * y2 * y;
        }
        y
    } else {
        e.powf(-1.0 / order)
    }
}

/// Integrates `y` over `span` seconds with `tol.method`. `h` is the step to try first and, on
/// return, the step the controller proposes next. `on_step(t_end, y_old, y_new, dt)` runs after each
/// accepted step and may replace components of `y_new` that the caller knows exactly.
pub fn integrate<const S: usize, O: StiffOde<S>>(
    ode: &O,
    y: &mut SVector<f64, S>,
    span: f64,
    h: &mut f64,
    tol: &Tolerances<S>,
    mut on_step: impl FnMut(f64, &SVector<f64, S>, &mut SVector<f64, S>, f64),
) -> Result<Stats, String> {
    let mut stats = Stats::default();
    let mut done = 0.0;
    let h_min = 1e-14 * span.max(1e-9);
    let factor = |err: f64| step_factor(err, tol.method.error_order);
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
        let (err, y_new): (f64, _) = match attempt(ode, tol.method, done, y, dt) {
            Some((y_new, est)) => {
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
            // t_end as the stage times are formed (t + alpha h with alpha = 1).
            on_step(done + dt, y, &mut y_new, dt);
            *y = y_new;
            done = if last { span } else { done + dt };
            stats.accepted += 1;
            let grow: f64 = if err > 0.0 { (0.9 * factor(err)).clamp(0.2, 5.0) } else { 5.0 };
            // Keep the proposal of the last full step: truncating to hit `span` says nothing
            // about what the dynamics allow.
            if !last || dt >= *h {
                *h = (dt * grow).min(tol.h_max);
            }
        } else {
            stats.rejected += 1;
            let shrink: f64 = if err.is_finite() { (0.9 * factor(err)).clamp(0.1, 0.9) } else { 0.1 };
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

/// Integrates `y` over `span` seconds in exactly `n` steps of span / n with `method`, without
/// error control: the fixed-cost integration of a real-time rig (the same work whatever the
/// solution does). `on_step` as for [`integrate`]. An L-stable method keeps the stiff modes
/// damped at any step; the accuracy is whatever the step gives.
pub fn fixed<const S: usize, O: StiffOde<S>>(
    ode: &O,
    y: &mut SVector<f64, S>,
    span: f64,
    n: u32,
    method: &Method,
    mut on_step: impl FnMut(f64, &SVector<f64, S>, &mut SVector<f64, S>, f64),
) -> Result<Stats, String> {
    let dt = span / n as f64;
    for k in 0..n {
        let t = k as f64 * dt;
        // The last step ends exactly at `span`.
        let step = if k + 1 == n { span - t } else { dt };
        let Some((mut y_new, _)) = attempt(ode, method, t, y, step) else {
            return Err("a fixed step met a singular stage matrix I - gamma h J".into());
        };
        on_step(t + step, y, &mut y_new, step);
        *y = y_new;
        if !y.iter().all(|v| v.is_finite()) {
            return Err("the state is no longer finite".into());
        }
    }
    Ok(Stats { accepted: n, rejected: 0 })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

    /// Undamped oscillator with a stiff, heavily damped second mode: y = [x, v].
    struct Oscillator {
        omega: f64,
        damping: f64,
    }

    impl StiffOde<2> for Oscillator {
        type Linear = Dense<2>;
        fn rhs(&self, _t: f64, y: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(y[1], -self.omega * self.omega * y[0] - self.damping * y[1])
        }
        fn linearize(&self, t: f64, y: &Vector2<f64>, gh: f64) -> (Vector2<f64>, Vector2<f64>, Option<Dense<2>>) {
            let j = Matrix2::new(0.0, 1.0, -self.omega * self.omega, -self.damping);
            (self.rhs(t, y), Vector2::zeros(), Dense::new(&j, gh))
        }
    }

    fn run(rtol: f64) -> f64 {
        let ode = Oscillator { omega: 2.0 * std::f64::consts::PI, damping: 0.0 };
        let mut y = Vector2::new(1.0, 0.0);
        let mut h = 1e-3;
        let tol = Tolerances { rtol, atol: Vector2::new(rtol, rtol), h_max: 0.1, max_steps: 1_000_000, method: &ROS2 };
        integrate(&ode, &mut y, 1.0, &mut h, &tol, |_, _, _, _| {}).unwrap();
        (y[0] - 1.0).abs() + y[1].abs()
    }

    #[test]
    fn the_step_factor_is_the_root_of_the_error_where_the_clamps_let_it_act() {
        let mut err: f64 = 1e-3;
        while err <= 1e3 {
            for order in [2.0, 3.0, 4.0, 5.0] {
                let want = err.powf(-1.0 / order);
                let got = step_factor(err, order);
                assert!((got / want - 1.0).abs() < 1e-12, "order {order}, err {err}: {got} vs {want}");
            }
            err *= 1.01;
        }
        // Outside [1e-3, 1e3] the clamped factor is what the callers' clamps give anyway.
        assert_eq!(step_factor(1e-9, 3.0), step_factor(1e-3, 3.0));
        assert!(0.9 * step_factor(1e-9, 3.0) >= 5.0 && 0.9 * step_factor(1e9, 3.0) <= 0.1);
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
        fn rhs(&self, _t: f64, y: &Vector2<f64>) -> Vector2<f64> {
            y * self.0
        }
        fn linearize(&self, t: f64, y: &Vector2<f64>, gh: f64) -> (Vector2<f64>, Vector2<f64>, Option<Dense<2>>) {
            (self.rhs(t, y), Vector2::zeros(), Dense::new(&(Matrix2::identity() * self.0), gh))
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
        let tol = Tolerances { rtol: 1e12, atol: Vector2::new(1e12, 1e12), h_max: 1e-3, max_steps: 1, method: &ROS2 };
        let stats = integrate(&ode, &mut y, 1e-3, &mut h, &tol, |_, _, _, _| {}).unwrap();
        assert_eq!(stats, Stats { accepted: 1, rejected: 0 });
        let g = ROS2.gamma;
        let z = -1e6;
        let r = (1.0 + (1.0 - 2.0 * g) * z + (g * g - 2.0 * g + 0.5) * z * z) / ((1.0 - g * z) * (1.0 - g * z));
        assert!((y[0] - r).abs() < 1e-12 && (y[1] + 2.0 * r).abs() < 1e-12, "{y:?} vs R = {r}");
        assert!(y[0].abs() < 1e-6, "|R(-1e6)| = {}", y[0].abs());
        assert!((g - (1.0 + std::f64::consts::FRAC_1_SQRT_2)).abs() < 1e-15);
        assert!((y[0] - r).abs() < 1e-12);
    }

    /// A nonlinear pendulum with a damped second mode coupled in, y = [x, v, z], driven by a
    /// force sin(3 (t0 + t)) (mild, so the classical order shows; stiff problems reduce it,
    /// Prothero-Robinson). The time counts from the start of each call, as in `integrate`.
    struct Pendulum {
        t0: f64,
    }

    impl StiffOde<3> for Pendulum {
        type Linear = Dense<3>;
        fn rhs(&self, t: f64, y: &Vector3<f64>) -> Vector3<f64> {
            let force = (3.0 * (self.t0 + t)).sin();
            Vector3::new(y[1], -y[0].sin() - 0.1 * y[1] + 0.5 * y[2] + force, -5.0 * (y[2] - y[0] * y[0]))
        }
        fn linearize(&self, t: f64, y: &Vector3<f64>, gh: f64) -> (Vector3<f64>, Vector3<f64>, Option<Dense<3>>) {
            let j = Matrix3::new(0.0, 1.0, 0.0, -y[0].cos(), -0.1, 0.5, 10.0 * y[0], 0.0, -5.0);
            let ft = Vector3::new(0.0, 3.0 * (3.0 * (self.t0 + t)).cos(), 0.0);
            (self.rhs(t, y), ft, Dense::new(&j, gh))
        }
    }

    /// Error at t = 1 s with `n` fixed steps (every step accepted, none shortened).
    fn fixed_step_error(method: &'static Method, n: u32) -> f64 {
        let fixed = |n: u32| {
            let mut y = Vector3::new(1.0, 0.0, 1.0);
            let dt = 1.0 / n as f64;
            let tol = Tolerances { rtol: 1e30, atol: Vector3::repeat(1e30), h_max: dt, max_steps: 10 * n, method };
            for k in 0..n {
                let mut h = dt;
                let ode = Pendulum { t0: k as f64 * dt };
                let stats = integrate(&ode, &mut y, dt, &mut h, &tol, |_, _, _, _| {}).unwrap();
                assert_eq!(stats.accepted, 1);
            }
            y
        };
        (fixed(n) - fixed(8192)).norm()
    }

    #[test]
    fn each_method_converges_with_its_order_also_when_f_depends_on_time() {
        // Halving the step divides the global error by 2^order: 4, 8 and 16. A wrong coefficient
        // in any tableau (also the stage times alpha and the df/dt weights gamma_i) drops the order.
        for (method, order) in [(&ROS2, 2.0), (&RODAS3, 3.0), (&RODAS4, 4.0)] {
            let (e1, e2) = (fixed_step_error(method, 64), fixed_step_error(method, 128));
            let observed = (e1 / e2).log2();
            assert!((observed - order).abs() < 0.35, "{}: observed order {observed} ({e1:e} -> {e2:e})", method.name);
        }
    }

    /// x' = 1, v' = 0: the time an integration covers, read off the state.
    struct Clock;

    impl StiffOde<2> for Clock {
        type Linear = Dense<2>;
        fn rhs(&self, _t: f64, _y: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(1.0, 0.0)
        }
        fn linearize(&self, t: f64, y: &Vector2<f64>, gh: f64) -> (Vector2<f64>, Vector2<f64>, Option<Dense<2>>) {
            (self.rhs(t, y), Vector2::zeros(), Dense::new(&Matrix2::zeros(), gh))
        }
    }

    #[test]
    fn the_controller_meets_the_tolerance_with_steps_that_scale_as_its_order_says() {
        // Tolerance proportionality on the forced pendulum over 1 s: the global error stays
        // within a small multiple of rel_tol, and tightening rel_tol 1000-fold multiplies the
        // accepted steps by about 1000^(1/error_order): ROS2 31.6, RODAS3 10, RODAS4 5.6, within
        // a factor 2.
        let reference = {
            let mut y = Vector3::new(1.0, 0.0, 1.0);
            let tol = Tolerances {
                rtol: 1e-12,
                atol: Vector3::repeat(1e-14),
                h_max: 0.1,
                max_steps: 1_000_000,
                method: &RODAS4,
            };
            integrate(&Pendulum { t0: 0.0 }, &mut y, 1.0, &mut 1e-3, &tol, |_, _, _, _| {}).unwrap();
            y
        };
        for method in METHODS {
            let run = |rtol: f64| {
                let mut y = Vector3::new(1.0, 0.0, 1.0);
                let tol = Tolerances { rtol, atol: Vector3::repeat(rtol), h_max: 0.1, max_steps: 1_000_000, method };
                let stats = integrate(&Pendulum { t0: 0.0 }, &mut y, 1.0, &mut 1e-3, &tol, |_, _, _, _| {}).unwrap();
                ((y - reference).norm(), stats.accepted as f64)
            };
            let ((e1, n1), (e2, n2)) = (run(1e-4), run(1e-7));
            assert!(e1 < 50.0 * 1e-4 && e2 < 50.0 * 1e-7, "{}: errors {e1:e}, {e2:e}", method.name);
            let expected = 1000f64.powf(1.0 / method.error_order);
            let ratio = n2 / n1;
            assert!(
                ratio > expected / 2.0 && ratio < expected * 2.0,
                "{}: steps x{ratio}, expected x{expected}",
                method.name
            );
        }
    }

    #[test]
    fn the_span_is_covered_exactly_and_failures_are_errors() {
        for method in METHODS {
            // Steps limited to 1 ms over 0.3705 s: the last one is cut to land on the span.
            let tol = Tolerances { rtol: 1e-6, atol: Vector2::repeat(1e-6), h_max: 1e-3, max_steps: 10_000, method };
            let mut y = Vector2::zeros();
            let mut h = 1e-3;
            let stats = integrate(&Clock, &mut y, 0.3705, &mut h, &tol, |_, _, _, _| {}).unwrap();
            assert!((y[0] - 0.3705).abs() < 1e-14, "{}: covered {}", method.name, y[0]);
            assert_eq!(stats, Stats { accepted: 371, rejected: 0 }, "{}", method.name);
            assert_eq!(h, 1e-3, "{}: the proposal after a cut last step", method.name);
            // Too few steps allowed: an error that says so, not a hang.
            let short = Tolerances { max_steps: 10, ..tol };
            let e = integrate(&Clock, &mut Vector2::zeros(), 0.3705, &mut 1e-3, &short, |_, _, _, _| {}).unwrap_err();
            assert!(e.contains("10 internal steps covered only"), "{e}");
            // A state that turns non-finite is refused.
            let e = integrate(&Decay(f64::NAN), &mut Vector2::new(1.0, 1.0), 1e-3, &mut 1e-4, &tol, |_, _, _, _| {});
            assert!(e.is_err(), "{}: NaN accepted", method.name);
        }
    }

    #[test]
    fn an_oscillation_the_tolerance_cannot_resolve_shrinks_the_step_to_an_error() {
        // Every step is rejected (the estimate stays above the tolerance at any step the
        // controller may try): the step falls below its floor and the call says so.
        let ode = Oscillator { omega: 2.0 * std::f64::consts::PI * 1e9, damping: 0.0 };
        let tol = Tolerances {
            rtol: 1e-300,
            atol: Vector2::repeat(1e-300),
            h_max: 1e-3,
            max_steps: 100_000,
            method: &RODAS3,
        };
        let mut h = 1e-3;
        let e = integrate(&ode, &mut Vector2::new(1.0, 0.0), 1e-3, &mut h, &tol, |_, _, _, _| {}).unwrap_err();
        assert!(e.contains("step size fell below"), "{e}");
    }

    #[test]
    fn each_error_estimate_has_the_local_order_the_controller_assumes() {
        // One step from the same state with h and h/2: the embedded estimate scales as
        // h^error_order on a smooth problem (the controller's exponent relies on it); a wrong
        // weight of the embedded solution leaves an O(h) or O(h^2) term.
        let y = Vector3::new(1.0, 0.0, 1.0);
        for method in METHODS {
            let est = |dt: f64| attempt(&Pendulum { t0: 0.0 }, method, 0.0, &y, dt).unwrap().1.norm();
            let observed = (est(0.02) / est(0.01)).log2();
            assert!(
                (observed - method.error_order).abs() < 0.3,
                "{}: the estimate falls with order {observed}, expected {}",
                method.name,
                method.error_order
            );
        }
    }

    #[test]
    fn each_method_is_l_stable_and_its_estimate_vanishes_on_a_very_stiff_decay() {
        for method in METHODS {
            let ode = Decay(-1e9);
            let mut y = Vector2::new(1.0, -2.0);
            let mut h = 1e-3;
            let tol = Tolerances { rtol: 1e12, atol: Vector2::new(1e12, 1e12), h_max: 1e-3, max_steps: 1, method };
            integrate(&ode, &mut y, 1e-3, &mut h, &tol, |_, _, _, _| {}).unwrap();
            // |R(z)| = O(1/z) for these: below 1e-4 at z = -1e6 (an A-stable method that is not
            // L-stable keeps |R(-inf)| of order 0.01 to 1).
            assert!(y.norm() < 1e-4, "{}: |R(-1e6)| = {}", method.name, y[0].abs());
            // The RODAS methods are stiffly accurate with a stiffly accurate embedded solution, so
            // their estimate vanishes too; ROS2's embedded first-order solution y + h k1 is not
            // L-stable, and its estimate stays at (1 - 1/g) / 2 ... of y: it asks for small steps
            // wherever a stiff mode is excited.
            let (_, est) = attempt(&ode, method, 0.0, &Vector2::new(1.0, -2.0), 1e-3).unwrap();
            if method.name == "ROS2" {
                assert!(est.norm() > 0.1, "ROS2's estimate {est:?}");
            } else {
                assert!(est.norm() < 1e-4, "{}: error estimate {est:?} on a decayed mode", method.name);
            }
        }
    }

    #[test]
    fn stiff_decay_is_damped_in_few_steps() {
        // An overdamped mode with time constant 1e-7 s: an explicit method needs 1e7 steps.
        let ode = Oscillator { omega: 1.0, damping: 1e7 };
        // On the slow manifold (v = -x / 1e7) the fast mode needs no resolving.
        let mut y = Vector2::new(1.0, -1e-7);
        let mut h = 1e-6;
        let tol =
            Tolerances { rtol: 1e-6, atol: Vector2::new(1e-8, 1e-8), h_max: 0.1, max_steps: 1_000_000, method: &ROS2 };
        let stats = integrate(&ode, &mut y, 1.0, &mut h, &tol, |_, _, _, _| {}).unwrap();
        // Slow mode: x' = -x / 1e7 (time constant 1e7 s) barely moves.
        assert!((y[0] - 1.0).abs() < 1e-5, "x = {}", y[0]);
        assert!(stats.accepted < 100, "{stats:?}");
    }

    #[test]
    fn fixed_steps_are_exactly_n_damp_a_stiff_mode_and_converge_at_the_methods_order() {
        // The real-time mode's integration: n equal steps that end exactly at the span, every
        // step reported once, a stiff decay damped in one step (L-stable), and on the oscillator
        // the error falls by 2^order when n doubles.
        for (method, order) in [(&ROS2, 2.0), (&RODAS3, 3.0), (&RODAS4, 4.0)] {
            let mut y = Vector2::new(1.0, -2.0);
            let mut ends = Vec::new();
            let stats = fixed(&Decay(-1e9), &mut y, 1e-3, 3, method, |t, _, _, dt| ends.push((t, dt))).unwrap();
            assert_eq!(stats, Stats { accepted: 3, rejected: 0 });
            assert_eq!(ends.len(), 3);
            assert_eq!(ends[2].0, 1e-3, "{}: the last step ends at the span", method.name);
            assert!(y.amax() < 1e-6, "{}: {y}", method.name);
            let error = |n: u32| {
                let ode = Oscillator { omega: 2.0 * std::f64::consts::PI, damping: 0.0 };
                let mut y = Vector2::new(1.0, 0.0);
                fixed(&ode, &mut y, 1.0, n, method, |_, _, _, _| {}).unwrap();
                (y[0] - 1.0).abs() + y[1].abs()
            };
            let observed = (error(200) / error(400)).log2();
            assert!((observed - order).abs() < 0.35, "{}: observed order {observed}", method.name);
        }
    }
}
