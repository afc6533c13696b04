//! Learning the gear online (`learn_gear`, issue 23): the friction level the observer uses and a
//! small model of the rack load, identified together by recursive least squares.
//!
//! When the friction is wrong by (theta_true - theta) times its unscaled dry law F_nom(v) (rack
//! and rotor side at the rack, [`super::two_mass`]), the estimate carries that error:
//! F_r_est = F_r + (theta_true - theta) F_nom(v). So the sum the filter removed and the estimate,
//!
//! ```text
//! y = F_r_est + theta F_nom(v) = theta_true F_nom(v) + F_r
//! F_r ~ k_x x + k_x3 x^3 + k_ay a_y + k_r omega_z + k_yaw omega_z' + b v   (the load model)
//! ```
//!
//! is linear in theta_true and the load model's coefficients. The friction switches with the
//! sign of the rack speed; the load model is continuous in x, v and the vehicle signals, so
//! reversals tell them apart. x and v are the filtered rack position and speed, a_y and the yaw
//! rate omega_z come from the vehicle bus (absent: v_x below `MIN_SPEED_X`, then their
//! regressors are 0 and their coefficients stay as they are). The load model is no model of a
//! vehicle: x^3 is the linkage's progression, a_y and the yaw acceleration stand for the front
//! axle's side force times the trail (F_yf l = m l_r a_y + I_z omega_z'), the yaw rate the
//! front slip angle's part l_f omega_z / v_x, and b takes what of the force is in phase with
//! the rack speed (the tyre's lag and bore torque).
//!
//! The regression is filtered: y and every regressor pass the same critically damped
//! second-order low-pass (time constant `filter`), which keeps the relation (it is linear in the
//! regressors) and takes out the bus's noise and its 10 ms steps; the yaw acceleration is the
//! derivative of the yaw rate's filter. Unfiltered, the noise of a_y and of the differentiated
//! yaw rate biases the fit, and with it the friction (measured on the weave at 100 km/h: a
//! friction scale of 0.87 on the nominal gear instead of 1.00).
//!
//! The recursive least squares is a Kalman filter on the coefficients, updated only where the
//! rack slides faster than `sliding_speed` (slower, the friction is in its Stribeck range, where
//! the estimate's error is not the friction law's) for `settle` samples in one direction, where it has slid both
//! ways in the recent past (each direction at least `MIN_BALANCE` of the time over
//! `balance`: sliding one way only, as in a ramp steer, friction and load cannot be told apart)
//! and where the load is below `FORCE_RATIO` times the friction level (parking, where the tyre's
//! bore torque is a friction of its own many times the gear's). Straight ahead, at standstill
//! or with the rack stuck nothing is learned, so nothing drifts. Only the friction level walks
//! (its random walk `walk`: temperature, wear; a walk of the load's coefficients lets them
//! wander along the directions the data hardly tell apart, and the friction with them); the
//! covariance grows only while it learns and never beyond its prior. The fit is not clamped;
//! the filter uses its scale only once `min_updates` samples were learned, its standard
//! deviation is below [`MAX_SCALE_SD`] and it is within [`SCALE_MIN`, `SCALE_MAX`] (beyond, it
//! is a misfit, not a gear's friction: the start is used).
//!
//! The rotor side's inertia (rotor, belt, ball nut: M_m at the rack, most of the gear's moving
//! mass) is the eighth coefficient: with the model's mass inertia M_m where the gear's is
//! kappa M_m, the estimate carries (kappa - inertia) M_m x'', so y adds inertia M_m x'' (x'' the
//! derivative of the filtered rack speed, as the yaw acceleration) and the fit has kappa; the
//! filter holds 1 - 1/kappa of the rotor side's net force back ([`super::two_mass`]). It is
//! always fitted (it takes what of the load is in phase with the acceleration, which biased
//! the friction before) but used only where `learn_inertia` says the load has no dynamics of its
//! own (a test bench): a car's tyres put their relaxation into the rack's acceleration too.
//!
//! With vehicle signals, or on a test bench, the load model's force is a third measurement of
//! F_r where the rack sticks once the fit is good (its confidence, 1 - residual / power, at least
//! `min_confidence`; [`super::two_mass`] tabulates the gains): there the steering signals cannot
//! tell F_r from friction and the estimate rests on it (`load_share`).

use super::Real;

use super::math;
use nalgebra::{SMatrix, SVector};

use crate::error::{Error, Kind};

/// Coefficients: the friction scale, the load model's six and the rotor side's inertia scale.
pub const K: usize = 8;
/// Filtered signals: the regressors but the yaw acceleration and the inertial force (the yaw
/// rate's and the rack speed's filter derivatives), and y.
const FILTERS: usize = 7;
/// The rack speed's and the yaw rate's places among the filtered signals.
const FILTERED_SPEED: usize = 4;
const FILTERED_YAW_RATE: usize = 5;
pub type Coefficients = SVector<Real, K>;
type Cov = SMatrix<Real, K, K>;

pub const FRICTION: usize = 0;
// The friction's random walk is D_0's (the update in `Learning::sample`).
const _: () = assert!(FRICTION == 0);
pub const STIFFNESS: usize = 1;
pub const PROGRESSION: usize = 2;
pub const LATERAL: usize = 3;
pub const YAW: usize = 4;
pub const DAMPING: usize = 5;
pub const YAW_RATE: usize = 6;
pub const INERTIA: usize = 7;
/// The load model's coefficients.
const LOAD: core::ops::Range<usize> = STIFFNESS..INERTIA;

/// The load model's force (N) at coefficients `c` and regressors `phi`.
fn load_model(c: &Coefficients, phi: &Coefficients) -> Real {
    LOAD.map(|i| c[i] * phi[i]).sum()
}

/// Bounds of the friction scale.
pub const SCALE_MIN: Real = 0.3;
pub const SCALE_MAX: Real = 3.0;
/// Bounds of the rotor side's inertia scale in use.
pub const INERTIA_MIN: Real = 0.7;
pub const INERTIA_MAX: Real = 1.5;
/// The inertia scale's standard deviation below which the learned scale is used.
pub const MAX_INERTIA_SD: Real = 0.02;
/// The least share of the recent time the rack must have slid in each direction.
pub const MIN_BALANCE: Real = 0.05;
/// Time over which the fit's confidence is smoothed (s, of learned samples).
pub const CONFIDENCE_TIME: Real = 10.0;
/// The confidence from which on the learned friction is used (measured: 0.2-0.26 on the
/// bench's force sweep, whose rack force no load model of x and v describes; 0.9 and more in the
/// car and on the bench's torque sweep, from the first seconds on a worn gear).
pub const FRICTION_CONFIDENCE: Real = 0.6;
/// Sliding samples of a run before the start's load model may be checked (0.2 s).
pub const CHECK_SAMPLES: Real = 200.0;
/// How well the start's load model must explain the estimate on them before the load path uses
/// it (1 - misfit / load in power: 4.5 % RMS). A learning drive's model misses another
/// manoeuvre's load by more than that (measured 2026-12-25 on the validation's warm runs, the
/// population held out): accepted at 0.9 it took the warm weave from 0.53 to 2.78 % and the 70
/// km/h sweep from 0.74 to 1.49 %, at 0.99 the sweep still to 1.49 %; at 0.998 the nominal rows
/// within 0.05 points and the worn gear's lane change 4.76 -> 3.96 %.
pub const CHECK_CONFIDENCE: Real = 0.998;
/// The friction scale's standard deviation below which the learned scale is used.
pub const MAX_SCALE_SD: Real = 0.03;
/// Samples whose innovation exceeds GATE standard deviations of its predicted spread are not
/// learned from.
pub const GATE: Real = 4.0;
/// Nothing is learned where the load exceeds this many times the friction level.
pub const FORCE_RATIO: Real = 10.0;
/// Below this vehicle speed (m/s) the vehicle signals are absent: steering-only.
pub const MIN_SPEED_X: Real = 1.0;
/// The regressors' units: x in 10 mm, x^3 in (30 mm)^3, a_y in m/s^2, the yaw acceleration in
/// rad/s^2, v in 10 mm/s, the yaw rate in 0.1 rad/s; the friction's in its sliding level
/// `Learning::friction_level`, the inertial force's in M_m times `ACCELERATION_UNIT` (both set
/// by `Learning::units`).
const UNITS: [Real; K] = [1.0, 0.01, 2.7e-5, 1.0, 1.0, 0.01, 0.1, 1.0];
/// Prior standard deviation of the load coefficients in N per regressor unit.
const LOAD_PRIOR: Real = 1000.0;
/// Prior standard deviation of the friction scale.
const SCALE_PRIOR: Real = 0.5;
/// Prior standard deviation of the inertia scale, and the acceleration (m/s^2) of its
/// regressor's unit (the rotor side's inertial force at it, M_m times 1 m/s^2).
const INERTIA_PRIOR: Real = 0.2;
const ACCELERATION_UNIT: Real = 1.0;
/// Without the bus's a_y its regressor is the rack position through a first-order lag of
/// `STEER_LAG` (s) times `STEER_GAIN` (1/s^2): the car's lateral response to the steer, a
/// stand-in of a_y's size (the validation car at 80 km/h: 1 m/s^2 per mm of rack travel). With
/// x, x^3 and v alone the fit cannot follow a car whose response lags the steer, and friction
/// took the misfit: regressing the true rack force of a population sample's car sweep on them
/// gave a friction coefficient of -0.139 (10.6 N of misfit), with the lagged position -0.005
/// (3.6 N; 0.05 s: -0.056), on its lane change -0.031 -> +0.001.
pub const STEER_LAG: Real = 0.1;
pub const STEER_GAIN: Real = 1000.0;

/// The design: the parameters after checking.
#[derive(Clone, Copy, Debug)]
pub struct Learning {
    /// The friction's sliding level F_nom(4 v_96) (N): the friction regressor's unit.
    pub friction_level: Real,
    /// Samples sliding in one direction before a sample counts.
    pub settle: Real,
    /// Random walk of the friction's normalised coefficient per update, relative to its prior
    /// variance (T_s / learn_memory).
    pub walk: Real,
    /// Standard deviation of the fit's residual (N).
    pub residual: Real,
    /// Smoothing of the confidence per update (T_s / CONFIDENCE_TIME).
    pub smoothing: Real,
    /// The regression filter's gain per sample, 1 - exp(-T_s / filter), and T_s (s).
    pub filter: Real,
    pub ts: Real,
    /// Updates before the friction scale and the load model are used.
    pub min_updates: Real,
    pub min_confidence: Real,
    /// The rack speed beyond which it slides (m/s).
    pub sliding_speed: Real,
    /// Smoothing per sample of the share of time sliding each way (T_s / balance time).
    pub balance: Real,
    /// The rotor side's mass M_m at the rack (kg): the inertia regressor is M_m times the rack's
    /// acceleration.
    pub rotor_mass: Real,
    /// Whether the learned inertia scale is used (1) or its start (0).
    pub learn_inertia: Real,
    /// The steer lag's gain per sample, 1 - exp(-T_s / STEER_LAG).
    pub steer_filter: Real,
    /// The friction scale's standard deviation at the start (1: an earlier run's
    /// `friction_scale_sd`, carried over with its scale); 0 (or beyond the prior) starts from
    /// the prior, knowing nothing.
    pub friction_sd_start: Real,
}

/// The vehicle signals of one sample (m/s, m/s^2, rad/s).
#[derive(Clone, Copy, Debug, Default)]
pub struct Vehicle {
    pub v_x: Real,
    pub a_y: Real,
    pub omega_z: Real,
}

/// What has been learned, and the learning's state.
#[derive(Clone, Copy, Debug)]
pub struct Learned {
    /// Coefficients in physical units: scale (1), k_x (N/m), k_x3 (N/m^3), k_ay (N s^2/m),
    /// k_yaw (N s^2/rad), b (N s/m), k_r (N s/rad), the inertia scale (1).
    pub c: Coefficients,
    /// Covariance of the normalised coefficients as its factors P = U D U' (U unit upper
    /// triangular): D on the diagonal, U above it, zeros below ([`Learned::variance`]).
    pub p: Cov,
    /// Samples the rack has slid in its direction (signed: + or - direction).
    pub run: Real,
    /// Updates so far, the smoothed squared residual and squared load (N^2).
    pub updates: Real,
    pub residual: Real,
    pub power: Real,
    /// The regression filter's two states per signal (F_nom, x, x^3, a_y, v, omega_z, y) and
    /// whether it has started.
    pub filt: [[Real; 2]; FILTERS],
    pub started: Real,
    /// The recent share of time sliding in + and in - direction.
    pub sliding: [Real; 2],
    /// The rack position through the lag `STEER_LAG` (m): the stand-in of a_y without the bus.
    pub steer: Real,
    /// The start's load model checked against the estimate before the run's own fit counts
    /// ([`Learned::confidence`]): the smoothed squared misfit and squared load (N^2) over the
    /// sliding samples so far, and how many.
    pub check_residual: Real,
    pub check_power: Real,
    pub check_count: Real,
}

impl Default for Learned {
    fn default() -> Self {
        Learned {
            c: Coefficients::zeros(),
            p: Cov::zeros(),
            run: 0.0,
            updates: 0.0,
            residual: 0.0,
            power: 0.0,
            filt: [[0.0; 2]; FILTERS],
            started: 0.0,
            sliding: [0.0; 2],
            steer: 0.0,
            check_residual: 0.0,
            check_power: 0.0,
            check_count: 0.0,
        }
    }
}

impl Learned {
    pub const WORDS: usize = K + K * K + 11 + 2 * FILTERS;

    /// The start: the given coefficients with the prior's covariance, the friction's that of
    /// the design's `friction_sd_start` where one is given. The load model's coefficients start
    /// from their prior in every run (they are the road's and the manoeuvre's as much as the
    /// car's), the friction scale from what the gear's last run knew of it: started from the
    /// prior, a lane change's few seconds of slow sliding, where the load model is least right,
    /// moved a warm scale from 1.195 to 1.127 and the estimate by 26 N (population sample 79,
    /// 3.5 % against 1.0 % with its learning drive's certainty carried over).
    pub fn new(start: Coefficients, design: &Learning) -> Learned {
        let mut p = Cov::zeros();
        for i in 0..K {
            p[(i, i)] = math::powi(prior(design, i), 2);
        }
        let carried = design.friction_sd_start * design.friction_level;
        if carried > 0.0 && carried < prior(design, FRICTION) {
            p[(FRICTION, FRICTION)] = carried * carried;
        }
        Learned { c: start, p, ..Learned::default() }
    }

    /// The fit's friction scale's standard deviation (1): what a later run starts from
    /// (`friction_sd_start`).
    pub fn friction_sd(&self, d: &Learning) -> Real {
        math::sqrt(self.variance(FRICTION)) / d.friction_level
    }

    pub fn save(&self, out: &mut impl Extend<Real>) {
        out.extend(self.c.iter().copied());
        out.extend(self.p.iter().copied());
        out.extend([
            self.run,
            self.updates,
            self.residual,
            self.power,
            self.started,
            self.sliding[0],
            self.sliding[1],
            self.steer,
            self.check_residual,
            self.check_power,
            self.check_count,
        ]);
        out.extend(self.filt.iter().flatten().copied());
    }

    pub fn load(words: &[Real]) -> Result<Learned, Error> {
        if words.len() != Self::WORDS || !words.iter().all(|x| x.is_finite()) {
            return Err(Error::new(Kind::StateLength {
                what: "learning state",
                words: words.len(),
                expected: Self::WORDS,
                finite: true,
            }));
        }
        let (c, rest) = words.split_at(K);
        let (p, rest) = rest.split_at(K * K);
        let (s, filt) = rest.split_at(11);
        let p = Cov::from_column_slice(p);
        if (0..K).any(|i| p[(i, i)] < 0.0) || [1, 2, 3, 8, 9, 10].iter().any(|&i| s[i] < 0.0) {
            return Err("learning state: a negative variance or squared force".into());
        }
        let mut l = Learned {
            c: Coefficients::from_column_slice(c),
            p,
            run: s[0],
            updates: s[1],
            residual: s[2],
            power: s[3],
            started: s[4],
            sliding: [s[5], s[6]],
            steer: s[7],
            check_residual: s[8],
            check_power: s[9],
            check_count: s[10],
            filt: [[0.0; 2]; FILTERS],
        };
        for (slot, pair) in l.filt.iter_mut().zip(filt.chunks_exact(2)) {
            *slot = [pair[0], pair[1]];
        }
        Ok(l)
    }

    /// The variance of normalised coefficient i: (U D U')_ii = sum over k >= i of U_ik^2 D_k.
    pub fn variance(&self, i: usize) -> Real {
        let mut v = self.p[(i, i)];
        for k in i + 1..K {
            v += self.p[(i, k)] * self.p[(i, k)] * self.p[(k, k)];
        }
        v
    }

    /// True until the run's own fit has `min_updates` samples: before, it has not spoken.
    fn before_fit(&self, d: &Learning) -> bool {
        self.updates < d.min_updates
    }

    /// 1 - residual / power of the fit over the memory. Before `min_updates` the run's fit has
    /// not spoken yet: then it is the start's load model checked against the estimate on the
    /// run's sliding samples (at least [`CHECK_SAMPLES`] of them), where it explains the load
    /// to [`CHECK_CONFIDENCE`], else 0 ([`Learning::load`] gives the start's model then).
    pub fn confidence(&self, d: &Learning) -> Real {
        if self.before_fit(d) {
            if self.check_count >= CHECK_SAMPLES && self.check_power > 0.0 {
                let checked = 1.0 - self.check_residual / self.check_power;
                return if checked >= CHECK_CONFIDENCE { checked } else { 0.0 };
            }
            return 0.0;
        }
        if !(self.power > 0.0) {
            return 0.0;
        }
        (1.0 - self.residual / self.power).clamp(0.0, 1.0)
    }

    /// Coefficient `i` of the fit where it may be used: once `min_updates` samples were
    /// learned, its standard deviation is at most `sd_max`, the fit explains the load (its
    /// confidence at least `FRICTION_CONFIDENCE`: where the load model cannot describe the rack
    /// force, as on a force sweep, its misfit would pass for friction) and it is within
    /// `bounds`: a gear's friction is not a tenth of its calibration nor ten times it, a misfit
    /// can be (measured: the bench's force sweep, nominal gear, fitted 0.3 and below with a
    /// confidence of 0.65-0.8 from its fifth second to its ninth, and the estimate 200-270 N off
    /// while the clamped scale was used). None otherwise.
    fn known(&self, d: &Learning, i: usize, sd_max: Real, bounds: [Real; 2]) -> Option<Real> {
        let c = self.c[i];
        if self.before_fit(d)
            || math::sqrt(self.variance(i)) > sd_max
            || self.confidence(d) < FRICTION_CONFIDENCE
            || !(bounds[0]..=bounds[1]).contains(&c)
        {
            None
        } else {
            Some(c)
        }
    }

    /// The friction scale in use: the fit where it is known ([`Learned::known`]: its standard
    /// deviation below `MAX_SCALE_SD`, within [`SCALE_MIN`, `SCALE_MAX`]), else the start.
    pub fn scale(&self, d: &Learning, start: Real) -> Real {
        self.known(d, FRICTION, MAX_SCALE_SD * d.friction_level, [SCALE_MIN, SCALE_MAX]).unwrap_or(start)
    }

    /// The rotor side's inertia scale in use: where the design learns it (`learn_inertia`), the
    /// fit where it is known ([`Learned::known`]: to `MAX_INERTIA_SD`, within [`INERTIA_MIN`,
    /// `INERTIA_MAX`]); else the start, held to those bounds. In a car the rack's acceleration
    /// is also the tyres' (their relaxation): the fit's coefficient takes that part too
    /// (measured: the nominal gear's inertia at 0.87 over the car's learning drive with the
    /// bus's signals, 1.29 steering-only), so it is learned where the load has no dynamics of
    /// its own, on a test bench (the end of the line), and carried over.
    pub fn inertia(&self, d: &Learning, start: Real) -> Real {
        let known = if d.on_bench() {
            self.known(d, INERTIA, MAX_INERTIA_SD * d.inertia_unit(), [INERTIA_MIN, INERTIA_MAX])
        } else {
            None
        };
        known.unwrap_or(start).clamp(INERTIA_MIN, INERTIA_MAX)
    }
}

/// For the factors U D U' of a covariance P packed in `p` ([`Learned::p`]) and a regressor z:
/// f = U' z, g = D f and the innovation's variance z' P z + r2 = f' g + r2.
fn projected(p: &Cov, z: &Coefficients, r2: Real) -> (Coefficients, Coefficients, Real) {
    let mut f = *z;
    for j in (0..K).rev() {
        for i in 0..j {
            f[j] += p[(i, j)] * z[i];
        }
    }
    let g = Coefficients::from_fn(|j, _| p[(j, j)] * f[j]);
    (f, g, f.dot(&g) + r2)
}

/// Bierman's measurement update of the factors in `p` by a scalar measurement of noise variance
/// r2 (f, g from [`projected`]): afterwards U D U' = P - P z z' P / (z' P z + r2). Returns
/// P z (b) and z' P z + r2 (alpha): the gain is b / alpha.
fn bierman(p: &mut Cov, f: &Coefficients, g: &Coefficients, r2: Real) -> (Coefficients, Real) {
    let mut b = *g;
    let mut alpha = r2;
    for j in 0..K {
        let before = alpha;
        alpha += f[j] * g[j];
        p[(j, j)] *= before / alpha;
        let lambda = -f[j] / before;
        for i in 0..j {
            let u = p[(i, j)];
            p[(i, j)] = u + b[i] * lambda;
            b[i] += u * g[j];
        }
    }
    (b, alpha)
}

/// Prior standard deviation of normalised coefficient i (N).
fn prior(d: &Learning, i: usize) -> Real {
    match i {
        FRICTION => SCALE_PRIOR * d.friction_level,
        INERTIA => INERTIA_PRIOR * d.inertia_unit(),
        _ => LOAD_PRIOR,
    }
}

/// The regressors in physical units: F_nom (N), x, x^3, a_y, omega_z', v, omega_z and the
/// inertial force (0 here: [`Learning::sample`] takes it from its filter); without vehicle
/// signals the yaw's are 0 and a_y's is the stand-in of the lagged rack position `steer` (m,
/// [`Learned::steer`]): `STEER_GAIN` times it.
pub fn regressors(f_nom: Real, x: Real, v: Real, vehicle: &Vehicle, yaw_acc: Real, steer: Real) -> Coefficients {
    let (a_y, yaw_acc, yaw) =
        if present(vehicle) { (vehicle.a_y, yaw_acc, vehicle.omega_z) } else { (STEER_GAIN * steer, 0.0, 0.0) };
    Coefficients::from([f_nom, x, x * x * x, a_y, yaw_acc, v, yaw, 0.0])
}

/// Whether the sample carries vehicle signals.
pub fn present(vehicle: &Vehicle) -> bool {
    vehicle.v_x >= MIN_SPEED_X && vehicle.a_y.is_finite() && vehicle.omega_z.is_finite()
}

impl Learning {
    /// The normalisation of each coefficient: normalised = physical times it.
    fn units(&self) -> Coefficients {
        let mut u = Coefficients::from(UNITS);
        u[FRICTION] = self.friction_level;
        u[INERTIA] = self.inertia_unit();
        u
    }

    /// The inertia regressor's unit (N): M_m times `ACCELERATION_UNIT`.
    fn inertia_unit(&self) -> Real {
        self.rotor_mass * ACCELERATION_UNIT
    }

    /// The derivative of filtered signal i's output (its unit per second).
    fn rate(&self, s: &Learned, i: usize) -> Real {
        let [a, b] = s.filt[i];
        (a - b) * self.filter / (1.0 - self.filter) / self.ts
    }

    /// The lagged rack position that stands in for a_y without the bus (m): in a car, where
    /// the load has dynamics of its own; 0 on a bench (`learn_inertia` on, the load static),
    /// where it only doubled the spring's x (measured: bench torque sweep cold 2.95 -> 4.33 %,
    /// warm 3.67 -> 4.11 on the population's worst, with it).
    pub fn steer(&self, s: &Learned) -> Real {
        if !self.on_bench() {
            s.steer
        } else {
            0.0
        }
    }

    /// Whether the observer runs on a test bench (`learn_inertia` on): a load without dynamics
    /// of its own, where the rotor side's inertia is learned and used, a_y has no stand-in and
    /// the load model is the bench's load.
    pub fn on_bench(&self) -> bool {
        self.learn_inertia != 0.0
    }

    /// Whether the load model is a model of the rack force, so that its force can be a
    /// measurement of F_r where the rack sticks: with vehicle signals, or on a test bench
    /// (`learn_inertia` on: the load is static, a spring and a damper of x and v, which the load
    /// model's x, x^3 and v terms are). A car without its bus is neither: x and v alone are no
    /// model of its rack force.
    pub fn load_is_a_model(&self, vehicle: &Vehicle) -> bool {
        present(vehicle) || self.on_bench()
    }

    /// The yaw acceleration of the regression filter (rad/s^2): the derivative of its yaw rate.
    pub fn yaw_acceleration(&self, s: &Learned) -> Real {
        self.rate(s, FILTERED_YAW_RATE)
    }

    /// One step of the regression filter over the signals `u`; returns the filtered ones.
    fn filter(&self, s: &mut Learned, u: &[Real; FILTERS]) -> [Real; FILTERS] {
        if s.started == 0.0 {
            s.started = 1.0;
            for (f, x) in s.filt.iter_mut().zip(u) {
                *f = [*x, *x];
            }
        }
        let a = self.filter;
        let mut out = [0.0; FILTERS];
        for ((f, x), o) in s.filt.iter_mut().zip(u).zip(out.iter_mut()) {
            f[0] += a * (x - f[0]);
            f[1] += a * (f[0] - f[1]);
            *o = f[1];
        }
        out
    }

    /// The load model's force at the regressors (N): the estimate of F_r of the vehicle path.
    /// Until the run's own fit has `min_updates`, the start's coefficients (`start`: the carried
    /// ones, which [`Learned::confidence`] checks): the run's first updates, from the prior's
    /// covariance, move the coefficients far before they settle.
    pub fn load(&self, s: &Learned, start: &Coefficients, phi: &Coefficients) -> Real {
        load_model(if s.before_fit(self) { start } else { &s.c }, phi)
    }

    /// One sample of the rack at the filtered state: filters y = F_r_est + theta F_nom and the
    /// regressors `phi` (the yaw acceleration is the filter's own), counts the sliding run and,
    /// where the rack has slid `settle` samples in one direction and `learn` allows, updates
    /// the fit. `scale` and `inertia` are the friction and inertia scales the filter used: with
    /// the rotor side's mass taken as inertia M_m where it is kappa M_m, the estimate carries
    /// (kappa - inertia) M_m a as well, so y adds inertia M_m a (a the filtered rack speed's
    /// derivative) and the fit has kappa.
    #[allow(clippy::too_many_arguments)] // the sample's signals, each its own argument
    pub fn sample(
        &self,
        s: &mut Learned,
        phi: &Coefficients,
        f_est: Real,
        v: Real,
        scale: Real,
        inertia: Real,
        start: &Coefficients,
        learn: bool,
    ) {
        // The steer's lag (a_y's stand-in without the bus), from the first sample's position on.
        s.steer =
            if s.started == 0.0 { phi[STIFFNESS] } else { s.steer + self.steer_filter * (phi[STIFFNESS] - s.steer) };
        let y = f_est + scale * phi[FRICTION];
        let signals = [phi[FRICTION], phi[STIFFNESS], phi[PROGRESSION], phi[LATERAL], phi[DAMPING], phi[YAW_RATE], y];
        let f = self.filter(s, &signals);
        // The unfiltered sample as the fit sees it: its misfit is the confidence's measure (the
        // filtered one misses whatever the filter takes out, such as a fast force sweep). The
        // derivatives are the filter's in both.
        let inertial = self.rotor_mass * self.rate(s, FILTERED_SPEED);
        let mut raw = *phi;
        raw[YAW] = self.yaw_acceleration(s);
        raw[INERTIA] = inertial;
        let raw_y = y + inertia * inertial;
        let mut phi = Coefficients::from([f[0], f[1], f[2], f[3], 0.0, f[4], f[5], inertial]);
        phi[YAW] = raw[YAW];
        let y = f[6] + inertia * inertial;
        let sliding = v.abs() > self.sliding_speed;
        if sliding && v.signum() * s.run >= 0.0 {
            s.run += v.signum();
        } else {
            s.run = if sliding { v.signum() } else { 0.0 };
        }
        let ways = [(sliding && v > 0.0) as u8 as Real, (sliding && v < 0.0) as u8 as Real];
        for (share, way) in s.sliding.iter_mut().zip(ways) {
            *share += self.balance * (way - *share);
        }
        let balanced = s.sliding.iter().all(|share| *share >= MIN_BALANCE);
        let bounded =
            (y - s.c[FRICTION] * phi[FRICTION] - s.c[INERTIA] * phi[INERTIA]).abs() < FORCE_RATIO * self.friction_level;
        if learn && s.run.abs() > self.settle && bounded && s.before_fit(self) {
            // The start's load model against the estimate (y less the friction and the inertia
            // in use), on every sliding sample: a ramp or a lane change slides one way or too
            // briefly for the run's own fit, not for this check.
            let load = raw_y - scale * raw[FRICTION] - inertia * raw[INERTIA];
            let misfit = load - load_model(start, &raw);
            s.check_residual += self.smoothing * (misfit * misfit - s.check_residual);
            s.check_power += self.smoothing * (load * load - s.check_power);
            s.check_count += 1.0;
        }
        if !learn || s.run.abs() <= self.settle || !balanced || !bounded {
            return;
        }
        let units = self.units();
        let z = phi.component_div(&units);
        // Kalman update of the normalised coefficients theta_n = c .* units, on the covariance's
        // U D U' factors ([`Learned::p`]): after an hour of the car the variances span six
        // orders of magnitude (a direction the data hardly tell apart keeps 5e5 N^2 of its
        // prior of 1e6, the friction's falls to 1.8) and D seven and a half, a condition near
        // 1 / f32's epsilon, which the plain update P - K z' P cannot hold in f32: its rounding
        // drifted the friction scale by 0.024 over that hour against f64's.
        // Only the friction level walks (temperature, wear): a walk of the load model's
        // coefficients lets them wander along the directions the data hardly tell apart (the
        // rack position and a_y rise together), and the friction with them. FRICTION is the
        // first coefficient, so its walk is D_0's: U e_0 = e_0.
        s.p[(FRICTION, FRICTION)] += self.walk * math::powi(prior(self, FRICTION), 2);
        let theta = s.c.component_mul(&units);
        let predicted = z.dot(&theta);
        let innovation = y - predicted;
        let (f, g, variance) = projected(&s.p, &z, self.residual * self.residual);
        if innovation * innovation > GATE * GATE * variance {
            // Far beyond what the fit and its uncertainty allow: a load the model cannot
            // describe (a force sweep's inertial forces), not a measurement of the friction.
            return;
        }
        let (b, alpha) = bierman(&mut s.p, &f, &g, self.residual * self.residual);
        let theta = theta + b * (innovation / alpha);
        // Never beyond the prior: a direction nothing excites keeps what it had (P scaled as
        // S P S, S = diag(f): U_ij f_i / f_j, D_i f_i^2).
        let mut shrink = [1.0; K];
        for (i, f) in shrink.iter_mut().enumerate() {
            let cap = math::powi(prior(self, i), 2);
            let var = s.variance(i);
            if var > cap {
                *f = math::sqrt(cap / var);
            }
        }
        if shrink.iter().any(|f| *f != 1.0) {
            for i in 0..K {
                s.p[(i, i)] *= shrink[i] * shrink[i];
                for j in i + 1..K {
                    s.p[(i, j)] *= shrink[i] / shrink[j];
                }
            }
        }
        let c = theta.component_div(&units);
        // The fit itself is not bounded (a clamped coefficient the covariance still believes it
        // moves drags the others along); the scale the filter uses is.
        if c.iter().all(|x| x.is_finite()) {
            s.c = c;
        }
        let misfit = raw_y - s.c.dot(&raw);
        let load = raw_y - s.c[FRICTION] * raw[FRICTION] - s.c[INERTIA] * raw[INERTIA];
        s.residual += self.smoothing * (misfit * misfit - s.residual);
        s.power += self.smoothing * (load * load - s.power);
        s.updates += 1.0;
    }
}

precision!(crate::learn::Learning => Learning { friction_level, settle, walk, residual, smoothing, filter, ts, min_updates, min_confidence, sliding_speed, balance, rotor_mass, learn_inertia, steer_filter, friction_sd_start });

#[cfg(test)]
mod tests {
    use super::*;

    const TS: f64 = 1e-3;

    /// The start of most tests: the nominal friction and inertia, no load model.
    fn nominal_start() -> Coefficients {
        Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
    }

    fn design() -> Learning {
        Learning {
            friction_level: 300.0,
            settle: 30.0,
            walk: TS / 3600.0,
            residual: 20.0,
            smoothing: TS / CONFIDENCE_TIME,
            filter: 1.0 - (-TS / 0.1f64).exp(),
            ts: TS,
            min_updates: 500.0,
            min_confidence: 0.9,
            sliding_speed: 1.5e-3,
            balance: TS / 5.0,
            rotor_mass: 900.0,
            learn_inertia: 1.0,
            steer_filter: 1.0 - (-TS / STEER_LAG).exp(),
            friction_sd_start: 0.0,
        }
    }

    /// A dry friction law like the gear's: 300 N sliding, switching within 1 mm/s.
    fn f_nom(v: f64) -> f64 {
        300.0 * (2.0 * v / 5e-4).tanh()
    }

    /// The rack moving as x = a sin(2 pi f t) under a load k x + b v; the estimate carries the
    /// friction error (theta_true - scale) F_nom(v) (module doc). Returns the learner after `n`
    /// samples with the filter's scale held at `scale`.
    fn drive(d: &Learning, s: &mut Learned, n: usize, amplitude: f64, theta_true: f64, scale: f64) {
        let (k, b) = (9.0e4, 2.9e3);
        for i in 0..n {
            let t = i as f64 * TS;
            let w = 2.0 * std::f64::consts::PI * 0.7;
            let (x, v) = (amplitude * (w * t).sin(), amplitude * w * (w * t).cos());
            let load = k * x + b * v;
            let f_est = load + (theta_true - scale) * f_nom(v);
            let phi = regressors(f_nom(v), x, v, &Vehicle::default(), 0.0, 0.0);
            d.sample(s, &phi, f_est, v, scale, 1.0, &nominal_start(), true);
        }
    }

    /// The rack on two sines (0.4 and 2.3 Hz: the acceleration is no multiple of x) under the
    /// same load, the rotor side's mass `kappa_true` M_m and the filter's `inertia` M_m: the
    /// estimate also carries (kappa_true - inertia) M_m x''.
    fn drive_two_sines(d: &Learning, s: &mut Learned, n: usize, theta_true: f64, kappa_true: f64, inertia: f64) {
        let (k, b) = (9.0e4, 2.9e3);
        let tau = 2.0 * std::f64::consts::PI;
        let parts = [(0.008, tau * 0.4), (0.002, tau * 2.3)];
        for i in 0..n {
            let t = i as f64 * TS;
            let (mut x, mut v, mut a) = (0.0, 0.0, 0.0);
            for (amp, w) in parts {
                x += amp * (w * t).sin();
                v += amp * w * (w * t).cos();
                a -= amp * w * w * (w * t).sin();
            }
            let f_est = k * x + b * v + (theta_true - 1.0) * f_nom(v) + (kappa_true - inertia) * d.rotor_mass * a;
            let phi = regressors(f_nom(v), x, v, &Vehicle::default(), 0.0, 0.0);
            d.sample(s, &phi, f_est, v, 1.0, inertia, &nominal_start(), true);
        }
    }

    #[test]
    fn the_rotor_sides_inertia_is_learned_where_the_acceleration_is_no_multiple_of_the_position() {
        let d = design();
        for (kappa_true, inertia) in [(1.1, 1.0), (0.9, 1.0), (1.1, 1.2)] {
            let mut s = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
            drive_two_sines(&d, &mut s, 30_000, 1.3, kappa_true, inertia);
            assert!((s.c[INERTIA] - kappa_true).abs() < 0.01, "{kappa_true} with {inertia}: {}", s.c[INERTIA]);
            assert!((s.c[FRICTION] - 1.3).abs() < 0.013, "friction {}", s.c[FRICTION]);
            assert!((s.inertia(&d, 1.0) - kappa_true).abs() < 0.01);
        }
        // Not yet known: the start, and always within the bounds.
        let s = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        assert_eq!(s.inertia(&d, 1.05), 1.05);
        assert_eq!(s.inertia(&d, 9.0), INERTIA_MAX);
        // Learned but not to be used (`learn_inertia` 0, a car): the start.
        let mut s = s;
        drive_two_sines(&d, &mut s, 30_000, 1.3, 1.1, 1.0);
        let car = Learning { learn_inertia: 0.0, ..d };
        assert_eq!(s.inertia(&car, 1.05), 1.05);
        assert!((s.inertia(&d, 1.05) - 1.1).abs() < 0.01);
    }

    #[test]
    fn the_friction_level_and_the_load_are_learned_where_the_rack_slides_both_ways() {
        let d = design();
        let mut s = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        drive(&d, &mut s, 20_000, 0.01, 1.6, 1.0);
        assert!((s.c[FRICTION] - 1.6).abs() < 0.01 * 1.6, "scale {}", s.c[FRICTION]);
        assert!((s.c[STIFFNESS] - 9.0e4).abs() < 0.02 * 9.0e4, "k_x {}", s.c[STIFFNESS]);
        assert!((s.c[DAMPING] - 2.9e3).abs() < 0.05 * 2.9e3, "b {}", s.c[DAMPING]);
        assert!(s.confidence(&d) > 0.99, "confidence {}", s.confidence(&d));
        assert!((s.scale(&d, 1.0) - 1.6).abs() < 0.016);
        // A scale the filter already uses is part of y: the same truth is learned.
        let mut t = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        drive(&d, &mut t, 20_000, 0.01, 1.6, 1.3);
        assert!((t.c[FRICTION] - 1.6).abs() < 0.016, "scale {}", t.c[FRICTION]);
    }

    #[test]
    fn a_carried_certainty_weighs_the_start_against_the_runs_evidence() {
        // The run's own evidence: a short drive on a gear of scale 1.3, from the prior.
        let d = design();
        let cold = |d: &Learning| {
            let mut s = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), d);
            drive(d, &mut s, 3_000, 0.01, 1.3, 1.0);
            s
        };
        let evidence = cold(&d);
        let (seen, sd_seen) = (evidence.c[FRICTION], evidence.friction_sd(&d));
        assert!((seen - 1.3).abs() < 0.02 && sd_seen < 0.05, "the drive alone: {seen} +- {sd_seen}");
        // Started from 1.0 known as well as the drive knows 1.3: the two weighed equally (the
        // precision-weighted mean of a linear Gaussian fit), the certainty of both together.
        let carried = Learning { friction_sd_start: sd_seen, ..d };
        let mut s = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &carried);
        assert!((s.friction_sd(&carried) - sd_seen).abs() < 1e-12 * sd_seen, "the start's sd is the carried one");
        drive(&carried, &mut s, 3_000, 0.01, 1.3, 1.0);
        let want = 0.5 * (1.0 + seen);
        assert!((s.c[FRICTION] - want).abs() < 0.1 * (seen - 1.0), "{} against {want}", s.c[FRICTION]);
        let sd_want = sd_seen / 2f64.sqrt();
        assert!((s.friction_sd(&carried) / sd_want - 1.0).abs() < 0.1, "{} against {sd_want}", s.friction_sd(&carried));
        // Known ten times better than the drive knows its own: the start holds (1 % of the way
        // by the weights; without the friction's walk, of which 3 s at this test's one-hour
        // memory add some 70 times the firm start's variance).
        let firm = Learning { friction_sd_start: 0.1 * sd_seen, walk: 0.0, ..d };
        let mut s = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &firm);
        drive(&firm, &mut s, 3_000, 0.01, 1.3, 1.0);
        assert!(s.c[FRICTION] - 1.0 < 0.03 * (seen - 1.0), "a firm start moved to {}", s.c[FRICTION]);
        // 0, or an sd beyond the prior's: the prior, bit for bit the cold start.
        for sd in [0.0, SCALE_PRIOR, 10.0] {
            let s = cold(&Learning { friction_sd_start: sd, ..d });
            assert_eq!((s.c, s.p), (evidence.c, evidence.p), "sd {sd}");
        }
    }

    #[test]
    fn a_learned_scale_is_used_only_when_it_is_known_and_within_its_bounds() {
        let d = design();
        let s = Learned::new(Coefficients::from([1.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        assert_eq!(s.scale(&d, 1.2), 1.2, "nothing learned yet: the start");
        // A gear with twice the friction: the fit, within the bounds, is used.
        let mut s = s;
        drive(&d, &mut s, 20_000, 0.01, 2.0, 1.0);
        assert!((s.scale(&d, 1.2) - 2.0).abs() < 0.05, "{}", s.scale(&d, 1.2));
        // Five times: the fit itself is not clamped, and beyond the bounds it is no gear's
        // friction but a misfit; the start is used.
        let mut s = Learned::new(Coefficients::from([1.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        drive(&d, &mut s, 20_000, 0.01, 5.0, 1.0);
        assert!(s.c[FRICTION] > SCALE_MAX, "the fit itself is not clamped: {}", s.c[FRICTION]);
        assert_eq!(s.scale(&d, 1.2), 1.2);
    }

    #[test]
    fn nothing_is_learned_while_the_rack_sticks_or_slides_one_way_only() {
        let d = design();
        // Stuck right after sliding both ways (the recent past is balanced): below the sliding
        // speed, with an estimate that says anything.
        let mut slid = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        drive(&d, &mut slid, 10_000, 0.01, 1.3, 1.0);
        let mut s = slid;
        for i in 0..3_000 {
            let v = 1e-3 * ((i as f64) * 0.01).sin();
            let phi = regressors(f_nom(v), 0.002, v, &Vehicle::default(), 0.0, 0.0);
            d.sample(&mut s, &phi, 500.0 * ((i as f64) * 0.37).sin(), v, 1.0, 1.0, &nominal_start(), true);
        }
        assert!(s.sliding.iter().all(|share| *share > MIN_BALANCE), "still balanced: {:?}", s.sliding);
        assert_eq!((s.updates, s.c, s.p), (slid.updates, slid.c, slid.p));
        let start = Learned::new(Coefficients::from([1.0, 1.0e4, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        let mut s = start;
        for i in 0..20_000 {
            let v = 1e-3 * ((i as f64) * 0.01).sin();
            let phi = regressors(f_nom(v), 0.002, v, &Vehicle::default(), 0.0, 0.0);
            d.sample(&mut s, &phi, 500.0 * ((i as f64) * 0.37).sin(), v, 1.0, 1.0, &nominal_start(), true);
        }
        assert_eq!(s.updates, 0.0);
        assert_eq!(s.c, start.c);
        assert_eq!(s.p, start.p);
        // A ramp: sliding one way for 20 s.
        let mut s = start;
        for i in 0..20_000 {
            let v = 0.01;
            let x = v * i as f64 * TS;
            let phi = regressors(f_nom(v), x, v, &Vehicle::default(), 0.0, 0.0);
            d.sample(&mut s, &phi, 9.0e4 * x + 300.0, v, 1.0, 1.0, &nominal_start(), true);
        }
        assert_eq!(s.updates, 0.0, "sliding one way only");
        assert_eq!(s.c, start.c);
        // Sliding both ways, but `learn` false (the monitor's verdict).
        let mut s = start;
        for i in 0..20_000 {
            let v = 0.01 * (i as f64 * 0.005).sin();
            let phi = regressors(f_nom(v), 0.0, v, &Vehicle::default(), 0.0, 0.0);
            d.sample(&mut s, &phi, 100.0, v, 1.0, 1.0, &nominal_start(), false);
        }
        assert_eq!((s.updates, s.c, s.p), (0.0, start.c, start.p));
    }

    #[test]
    fn a_carried_load_model_serves_before_the_runs_fit_only_where_it_explains_the_estimate() {
        // A ramp: the rack slides one way, so the run's own fit never speaks (no updates), and
        // the start's load model (carried: the spring k_x) is checked against the estimate.
        let d = design();
        let carried = Coefficients::from([1.0, 9.0e4, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        let ramp = |samples: usize, offset: f64| {
            let mut s = Learned::new(carried, &d);
            let mut load = (0.0, 0.0);
            for i in 0..samples {
                let v = 0.01;
                let x = 0.001 + v * i as f64 * TS;
                let phi = regressors(f_nom(v), x, v, &Vehicle::default(), 0.0, 0.0);
                d.sample(&mut s, &phi, 9.0e4 * x + offset, v, 1.0, 1.0, &carried, true);
                load = (d.load(&s, &carried, &phi), 9.0e4 * x);
            }
            (s, load)
        };
        // The estimate is the carried spring's force: its model serves, as it is.
        let (right, (load, spring)) = ramp(2_000, 0.0);
        assert_eq!(right.updates, 0.0, "one way only");
        assert!(right.check_count > CHECK_SAMPLES);
        assert!(right.confidence(&d) >= CHECK_CONFIDENCE, "{}", right.confidence(&d));
        assert!((load - spring).abs() < 1e-9 * spring, "{load} against {spring}");
        // 150 N the carried model does not explain (about 14 % of the load): not used.
        let (wrong, _) = ramp(2_000, 150.0);
        assert_eq!(wrong.confidence(&d), 0.0);
        assert!(1.0 - wrong.check_residual / wrong.check_power < CHECK_CONFIDENCE);
        // Too few sliding samples to tell (the first settle samples and then fewer than
        // CHECK_SAMPLES): nothing yet.
        let (early, _) = ramp(150, 0.0);
        assert!(early.check_count < CHECK_SAMPLES);
        assert_eq!(early.confidence(&d), 0.0);
        // While the rack sticks nothing is checked.
        let mut stuck = Learned::new(carried, &d);
        for _ in 0..2_000 {
            let phi = regressors(f_nom(0.0), 0.004, 0.0, &Vehicle::default(), 0.0, 0.0);
            d.sample(&mut stuck, &phi, 0.0, 0.0, 1.0, 1.0, &carried, true);
        }
        assert_eq!((stuck.check_count, stuck.confidence(&d)), (0.0, 0.0));
    }

    #[test]
    fn a_frozen_learner_keeps_what_it_learned_and_its_covariance_to_the_bit() {
        let d = design();
        let mut s = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        drive(&d, &mut s, 10_000, 0.01, 1.3, 1.0);
        let (c, p) = (s.c, s.p);
        // Ten minutes at rest: the rack creeps with sensor noise, never sliding.
        let mut seed = 1u64;
        for _ in 0..600_000 {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let noise = (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            let v = 4e-4 * noise;
            let phi = regressors(f_nom(v), 1e-4 * noise, v, &Vehicle::default(), 0.0, 0.0);
            let scale = s.scale(&d, 1.0);
            d.sample(&mut s, &phi, 50.0 * noise, v, scale, 1.0, &nominal_start(), true);
        }
        assert_eq!(s.c, c);
        assert_eq!(s.p, p);
    }

    #[test]
    fn without_vehicle_signals_a_y_is_the_lagged_steer_and_the_yaw_regressors_are_zero() {
        let at_rest = Vehicle { v_x: 0.5, a_y: 3.0, omega_z: 0.2 };
        let phi = regressors(100.0, 0.01, 0.02, &at_rest, 1.5, 0.002);
        assert_eq!([phi[LATERAL], phi[YAW], phi[YAW_RATE]], [STEER_GAIN * 0.002, 0.0, 0.0]);
        let driving = Vehicle { v_x: 20.0, ..at_rest };
        let phi = regressors(100.0, 0.01, 0.02, &driving, 1.5, 0.002);
        assert_eq!([phi[LATERAL], phi[YAW], phi[YAW_RATE]], [3.0, 1.5, 0.2]);
        assert!(!present(&Vehicle { a_y: f64::NAN, ..driving }));
        // The lag: from the first sample's position, then first order with STEER_LAG.
        let d = design();
        let mut s = Learned::new(Coefficients::zeros(), &d);
        let step = |s: &mut Learned, x: f64| {
            d.sample(s, &regressors(0.0, x, 0.0, &at_rest, 0.0, s.steer), 0.0, 0.0, 1.0, 1.0, &nominal_start(), true)
        };
        step(&mut s, 0.004);
        assert_eq!(s.steer, 0.004);
        for _ in 0..(STEER_LAG / TS) as usize {
            step(&mut s, 0.0);
        }
        let e = 0.004 * (-1.0f64).exp();
        assert!((s.steer - e).abs() < 0.01 * e, "{} after one lag, not {e}", s.steer);
        // In a car (learn_inertia off) the stand-in is the lag; on a bench none.
        assert_eq!(Learning { learn_inertia: 0.0, ..d }.steer(&s), s.steer);
        assert_eq!(Learning { learn_inertia: 1.0, ..d }.steer(&s), 0.0);
    }

    #[test]
    fn the_filters_yaw_acceleration_is_the_derivative_of_a_yaw_rate_ramp() {
        let d = design();
        let mut s = Learned::new(Coefficients::zeros(), &d);
        let driving = Vehicle { v_x: 20.0, a_y: 0.0, omega_z: 0.0 };
        for i in 0..3000 {
            let omega = 0.5 * i as f64 * TS; // 0.5 rad/s^2
            let phi = regressors(0.0, 0.0, 0.0, &Vehicle { omega_z: omega, ..driving }, 0.0, 0.0);
            d.sample(&mut s, &phi, 0.0, 0.0, 1.0, 1.0, &nominal_start(), true);
        }
        assert!((d.yaw_acceleration(&s) - 0.5).abs() < 1e-3, "{}", d.yaw_acceleration(&s));
    }

    #[test]
    fn the_state_round_trips_and_a_damaged_one_is_refused() {
        let d = design();
        let mut s = Learned::new(Coefficients::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), &d);
        drive(&d, &mut s, 3000, 0.01, 1.3, 1.0);
        assert!(s.check_count > 0.0 && s.check_power > 0.0, "the carried model's check is in the state too");
        let mut words = Vec::new();
        s.save(&mut words);
        assert_eq!(words.len(), Learned::WORDS);
        let back = Learned::load(&words).unwrap();
        let mut again = Vec::new();
        back.save(&mut again);
        assert_eq!(words, again);
        let mut bad = words.clone();
        bad[K] = -1.0; // a negative variance
        assert!(Learned::load(&bad).is_err());
        bad = words.clone();
        bad[K + K * K + 9] = -1.0; // a negative squared load of the check
        assert!(Learned::load(&bad).is_err());
        bad = words.clone();
        bad[3] = f64::NAN;
        assert!(Learned::load(&bad).is_err());
        assert!(Learned::load(&words[1..]).is_err());
    }

    /// U and D of a symmetric positive definite P (P = U D U', U unit upper triangular), packed.
    fn factor(p: &Cov) -> Cov {
        let mut ud = Cov::zeros();
        for j in (0..K).rev() {
            let mut d = p[(j, j)];
            for k in j + 1..K {
                d -= ud[(j, k)] * ud[(j, k)] * ud[(k, k)];
            }
            ud[(j, j)] = d;
            for i in 0..j {
                let mut u = p[(i, j)];
                for k in j + 1..K {
                    u -= ud[(i, k)] * ud[(j, k)] * ud[(k, k)];
                }
                ud[(i, j)] = u / d;
            }
        }
        ud
    }

    fn unfactor(ud: &Cov) -> Cov {
        let u = Cov::from_fn(|i, j| {
            if i == j {
                1.0
            } else if i < j {
                ud[(i, j)]
            } else {
                0.0
            }
        });
        u * Cov::from_diagonal(&ud.diagonal()) * u.transpose()
    }

    #[test]
    fn the_factored_update_is_the_kalman_covariance_update() {
        // A covariance of the kind the learning holds (correlated, variances from about 1e-2 to 6e9),
        // updated by regressors of every scale: Bierman's factors against P - P z z' P / (z' P z + r2).
        let mut seed = 7u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let a = Cov::from_fn(|i, _j| next() * 10f64.powi(i as i32 - 1));
        let mut p = a * a.transpose() + Cov::from_diagonal(&Coefficients::from_fn(|i, _| 1e-2 * (i + 1) as f64));
        let mut ud = factor(&p);
        assert!((unfactor(&ud) - p).norm() <= 1e-12 * p.norm());
        for _ in 0..50 {
            let z = Coefficients::from_fn(|i, _| next() * 10f64.powi(2 - i as i32 / 2));
            let r2 = 400.0;
            let pz = p * z;
            let expected = p - pz * pz.transpose() / (z.dot(&pz) + r2);
            let (f, g, variance) = projected(&ud, &z, r2);
            assert!((variance - (z.dot(&pz) + r2)).abs() <= 1e-10 * variance);
            let (b, alpha) = bierman(&mut ud, &f, &g, r2);
            assert!((b - pz).norm() <= 1e-9 * pz.norm(), "{b} vs {pz}");
            assert!((alpha - variance).abs() <= 1e-12 * variance);
            let got = unfactor(&ud);
            assert!((got - expected).norm() <= 1e-9 * expected.norm(), "{got} vs {expected}");
            p = expected;
        }
    }

    #[test]
    fn the_load_model_reads_neither_the_friction_nor_the_inertia_regressor() {
        // The observer's step leaves the friction regressor of the load's prediction at 0
        // instead of computing it (two_mass.rs): the load must not read it.
        let d = design();
        let s = Learned::new(Coefficients::from([1.1, 9.0e4, -1.0e8, 30.0, -20.0, 2.9e3, -100.0, 1.2]), &d);
        let phi = regressors(250.0, 0.01, 0.02, &Vehicle { v_x: 20.0, a_y: 2.0, omega_z: 0.1 }, 1.5, 0.0);
        let mut other = phi;
        other[FRICTION] = 0.0;
        other[INERTIA] = 7.0;
        assert_eq!(d.load(&s, &s.c, &phi).to_bits(), d.load(&s, &s.c, &other).to_bits());
        assert_ne!(d.load(&s, &s.c, &phi), 0.0);
    }
}
