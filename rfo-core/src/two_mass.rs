//! The extended observer (`observer_model = 2`): a 2-mass model of the steering gear with the
//! friction of each side at the observer's own speed estimates and a disturbance model that
//! follows a changing force.
//!
//! Coordinates are the rack's (m, m/s): the rotor side x_m = phi_ro / i_APA (rotor, belt, ball
//! nut, mass M_m = (J_ro + J_ba / i_be^2) i_APA^2) and the rack side x (rack and wheels,
//! m_2 = m_r + i_li0^2 J_wh, the column seen through T_sen, eq. 6), coupled by the ball screw and
//! the belt in series (c_s = 1 / (1/c_sc + 1/(c_be i_sc^2)), damping weighted by compliance):
//!
//! ```text
//! M_m x_m'' = i_APA (T_m - T_f,m(omega_ro)) - F_s            (eq. 2c, 2d with a rigid belt)
//! m_2 x''   = F_s + i_pi T_sen - F_r - F_f,r(v)              (eq. 2b)
//! F_s       = c_s (x_m - x) + b_s (v_m - v)
//! F_r''     = -beta_dFr F_r' + w                              (Gauss-Markov rate)
//! ```
//!
//! The disturbance model is a rate state that decays (`beta_dFr`, 15 1/s by default, a
//! first-order Gauss-Markov rate; 0 gives F_r'' = w), and the force can decay too (`beta_Fr`,
//! 0 by default): (F_r)' = -beta_Fr F_r + F_r', with a small rate weight a first-order
//! Gauss-Markov force. The decay of the rate lowers the rise of the estimate's gain towards
//! the observer's bandwidth that a pure double integrator gives (docs/observer.md, frequency response).
//!
//! State [x_m, v_m, x, v, F_r, F_r'], measurements phi_ro = i_APA x_m, omega_ro = i_APA v_m. The
//! step keeps the rotor side relative to the rack, z = [x_m - x, v_m - v, x, v, F_r, F_r']: the
//! spring force c_s (x_m - x) is then a product of a small state, not a difference of two rack
//! positions, whose rounding is 0.01 N in f64's last bits but 0.1 N per sample in f32's (50 N at
//! the rack per micrometre; the tables are designed in x and transformed, z = T x).
//! T_f,m is the rotor's and the nut's friction (eq. 4) at the estimated rotor speed, F_f,r the
//! rack's (eq. 5) at the estimated rack speed. The rack's friction is stiff near zero speed (its
//! slope 2 F_s / v_96 = 1.2e6 N s/m makes a 0.13 ms time constant with m_2), so a friction force
//! held over the 1 ms sample chatters: instead it is linearised at the filtered rack speed,
//! F_f,r(v) = F_f,r(v0) + s (v - v0), and the slope s enters the exactly discretised model. The
//! matrices A_d(s), B_d(s) and the steady-state Kalman gain L(s) (discrete Riccati equation of
//! the linearised model) are tabulated at initialisation over slopes from 0 to 1e7 N s/m and
//! interpolated in log(1 + s) per sample: a linearised Kalman filter with a precomputed gain
//! schedule, no allocation and no matrix exponential per sample.
//!
//! Friction adaptation (`adapt_friction`): the friction levels are scaled by theta. When the
//! friction is wrong by (theta_true - theta), the estimate carries (theta_true - theta) F_nom,
//! F_nom the unscaled friction of rack and rotor side at the rack's estimated speed, which flips
//! sign at every reversal while F_r is continuous there. So each reversal with sliding on both
//! sides is a measurement: over a window before the rack stops (speed below 2 v_96_r) and one
//! after it slides the other way again (after a settling time), the least-squares fit
//! F_est = a + b tau + c tau^2 + d F_nom takes the smooth F_r as the quadratic and gives the
//! friction error d; theta += gain d. Reversals with a gap longer than MAX_GAP, or whose windows
//! are cut short, give no measurement, and sliding alone never moves theta.
//!
//! Learning the gear (`learn_gear`, [`super::learn`], which replaces the adaptation when on):
//! theta is the identified friction level, and with vehicle signals or on a bench the identified
//! load model's force is a third measurement of F_r (row e_F of C, noise sigma_v_load, on a bench
//! sigma_v_load_bench) at the table's entries
//! where the rack sticks (slope from `STICK_SLOPE` on); each entry also holds the share of a
//! constant load measurement in the estimate, the DC gain [(I - A (I - L C))^-1 A L]_(F, load).
//!

use super::math;
use super::Real;
use core::borrow::Borrow;

use nalgebra::{SMatrix, SVector};

use super::friction::{Friction, Shape};
use super::learn::{self, Coefficients, Learned, Learning, Vehicle};
use super::mode;
use super::smooth;
use crate::error::{Error, Kind};

pub const N: usize = 6;
/// Inputs of the discretised model: motor torque, T_sen, rack friction force, rotor-side
/// friction torque.
pub const INPUTS: usize = 4;
pub type State = SVector<Real, N>;
type Ad = SMatrix<Real, N, N>;
type Bd = SMatrix<Real, N, INPUTS>;
type Gain = SMatrix<Real, N, 2>;
/// The gain with the load model's force as a third measurement (`learn`).
type Gain3 = SMatrix<Real, N, 3>;

/// Slopes of the rack friction (N s/m) at which the model is tabulated: 0 and 21 values from
/// 1e2 to 1e7, evenly spaced in log.
pub const SLOPES: usize = 22;
/// The rack friction's slope (N s/m) from which on the load model is a measurement of F_r: the
/// rack sticks (below about half of v_96 with the nominal friction).
pub const STICK_SLOPE: Real = 1e4;

pub fn slope_grid() -> [Real; SLOPES] {
    let mut s = [0.0; SLOPES];
    for (k, v) in s.iter_mut().enumerate().skip(1) {
        *v = math::pow(10.0, 2.0 + 5.0 * (k - 1) as Real / (SLOPES - 2) as Real);
    }
    s
}

/// The physical parameters of the 2-mass model (the plant's names and units).
#[derive(Clone, Copy, Debug, Default)]
pub struct Physical {
    pub i_apa: Real,
    pub i_pi: Real,
    pub i_be: Real,
    /// M_m and m_2 (kg, rack coordinates)
    pub rotor_mass: Real,
    pub rack_mass: Real,
    /// c_s (N/m), b_s (N s/m)
    pub stiffness: Real,
    pub damping: Real,
    pub rack: Friction,
    pub nut: Friction,
    pub rotor: Friction,
}

impl Physical {
    /// The dry friction of rack and rotor side at the rack, unscaled, at rack speed v (the
    /// adaptation's and the learning's regressor).
    pub fn nominal_friction(&self, v: Real) -> Real {
        self.nominal_friction_at(&self.rack.shape(v))
    }

    /// [`Physical::nominal_friction`] at the rack speed of the rack's law already shaped there
    /// (`rack`, of `self.rack.shape(v)`): the observer's step has it from the rack's friction.
    pub fn nominal_friction_at(&self, rack: &Shape) -> Real {
        let dry = |f: &Friction, shape: &Shape| Friction { viscous: 0.0, ..*f }.at::<false>(shape).0;
        let omega = rack.speed * self.i_apa;
        let nut = omega / self.i_be;
        dry(&self.rack, rack)
            + (dry(&self.rotor, &self.rotor.shape(omega)) + dry(&self.nut, &self.nut.shape(nut)) / self.i_be)
                * self.i_apa
    }
}

/// What a sample's innovation check and its measurement update share, computed once: where
/// the rack friction's slope at the predicted rack speed sits in the gain tables and the
/// innovation of y = (phi_ro, omega_ro).
#[derive(Clone, Copy, Debug)]
pub struct Prediction {
    k: usize,
    w: Real,
    innovation: nalgebra::Vector2<Real>,
}

/// Process-noise standard deviations per sample (x_m, v_m, x, v in m and m/s at the rack, F_r in
/// N, F_r' in N/s), measurement noise (rad, rad/s), and the disturbance model's decay rates
/// (1/s) of F_r and of its rate: F_r' = -beta_F F_r + F_r', F_r'' = -beta_r F_r' + w. Both 0
/// is the rate state of the module doc; beta_r > 0 makes the rate a first-order Gauss-Markov
/// process, and beta_F > 0 with a small rate weight the force itself.
#[derive(Clone, Copy, Debug)]
pub struct Weights {
    pub process: [Real; N],
    pub measurement: [Real; 2],
    pub decay: [Real; 2],
    /// The uncertainty of the rack speed at which the rack friction is linearised (m/s): at a
    /// friction slope s the friction is uncertain by s times it, at most the static friction,
    /// and that force enters the rack's speed as process noise of the table entry for s: large
    /// where the rack sticks (s large), nothing while it slides (s = 0).
    pub stick_speed: Real,
}

/// The gain schedule: per rack friction slope of the grid ([`slope_grid`], interpolated in
/// log(1 + s)) the discretised model, the Kalman gain and the innovation covariance's inverse;
/// with learning also the gains with the load model as a third measurement and the share of a
/// constant load measurement in the estimate (the DC gain from it to F_r). Plain Real arrays in a
/// fixed order (`repr(C)`): an ECU can keep them in flash as a constant, computed on the host
/// ([`Tables::words`]).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct Tables {
    pub log_slopes: [Real; SLOPES],
    pub ad: [Ad; SLOPES],
    pub bd: [Bd; SLOPES],
    pub gain: [Gain; SLOPES],
    /// The inverse of each entry's innovation covariance S = C P C' + R (the monitor's
    /// normalised innovation squared).
    pub s_inv: [SMatrix<Real, 2, 2>; SLOPES],
    pub load_gain: [Gain3; SLOPES],
    pub load_share: [Real; SLOPES],
}

/// What the extended observer is designed from, besides the sample period: the physical model,
/// the weights, the friction adaptation and the learning (its design, the coefficients to start
/// from and the load model's noise in N).
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    pub phys: Physical,
    pub weights: Weights,
    pub adapt: Option<Adaptation>,
    pub learning: Option<(Learning, Coefficients, Real)>,
    /// The gear's own mode notched out of the estimate ([`mode`]), whether the stiffness it says
    /// is reported and the stiffness the design is for, relative to `c_sc` and `c_be`.
    pub mode: mode::Design,
    pub learn_stiffness: bool,
    pub stiffness_start: Real,
    /// The estimate smoothed where the rack stick-slips in a car ([`smooth`]).
    pub smooth: smooth::Design,
}

/// The tabulated design: the tables (owned, or a reference to a constant in an ECU's flash) and
/// the small parts.
#[derive(Clone, Debug)]
pub struct TwoMass<T = Tables> {
    pub phys: Physical,
    pub(crate) c: SMatrix<Real, 2, N>,
    pub adapt: Option<Adaptation>,
    /// Learning the gear: the design and the coefficients to start from.
    pub learning: Option<LoadPath>,
    /// The notch at the gear's own mode on the estimate ([`mode`]), and whether the stiffness it
    /// says is used.
    pub mode: mode::Design,
    pub learn_stiffness: bool,
    /// The design's stiffness relative to `c_sc` and `c_be` (`stiffness_scale_start`).
    pub stiffness_start: Real,
    /// The estimate smoothed where the rack stick-slips in a car ([`smooth`]).
    pub smooth: smooth::Design,
    pub tables: T,
}

#[derive(Clone, Copy, Debug)]
pub struct LoadPath {
    pub design: Learning,
    pub start: Coefficients,
}

#[derive(Clone, Copy, Debug)]
pub struct Adaptation {
    /// Fraction of each reversal's measured friction error applied to theta (1).
    pub gain: Real,
    /// Samples in each of the two windows (at most RING), the settling time after the rack
    /// slides again and the longest gap between the windows, in samples.
    pub window: usize,
    pub settle: usize,
    pub max_gap: usize,
    /// Bounds of theta.
    pub min: Real,
    pub max: Real,
    /// The largest residual of a fit, relative to the nominal friction's jump across a
    /// reversal, that counts as a measurement; the largest friction error one measurement
    /// applies.
    pub max_residual: Real,
    pub max_step: Real,
}

/// Length of the ring of recent samples that holds the window before a reversal.
pub const RING: usize = 64;

/// The sums of the least-squares fit over the windows: the lower triangle of sum(phi phi'),
/// sum(phi F_est) and sum(F_est^2), phi = (1, tau, tau^2, F_nom), tau in windows from the last
/// sliding sample.
const SUMS: usize = 15;

/// Observer state between samples.
#[derive(Clone, Copy, Debug)]
pub struct Estimate {
    /// Prediction for the next sample.
    pub x: State,
    /// Friction scale theta.
    pub scale: Real,
    /// The rack friction force and rotor-side friction torque of the last sample.
    pub rack_friction: Real,
    pub rotor_friction: Real,
    /// The adaptation: measurements applied so far, and where it stands (see [`Reversal`]).
    pub reversals: Real,
    pub watch: Reversal,
    /// Learning the gear ([`learn`]); the load model's force of the last sample (N) and the
    /// share of the estimate that rests on it (0 when it was not used).
    pub learned: Learned,
    pub load: Real,
    pub load_share: Real,
    /// The notch at the gear's mode; its output is the estimate the grip estimate reads.
    pub mode: mode::State,
    /// The notched estimate smoothed where the rack stick-slips in a car: the estimate the
    /// observer tells.
    pub smooth: smooth::State,
}

impl Default for Estimate {
    fn default() -> Self {
        Estimate {
            x: State::zeros(),
            scale: 1.0,
            rack_friction: 0.0,
            rotor_friction: 0.0,
            reversals: 0.0,
            watch: Reversal::default(),
            learned: Learned::default(),
            load: 0.0,
            load_share: 0.0,
            mode: mode::State::default(),
            smooth: smooth::State::default(),
        }
    }
}

/// The adaptation's watch of the rack's reversals: the recent (F_est, F_nom) samples, the phase
/// (0 waiting for sliding, 1 sliding, 2 in a gap after sliding, 3 settling after a reversal,
/// 4 in the window after it), the sliding direction, samples counted in the phase, the samples
/// from the window's origin, and the least-squares sums.
#[derive(Clone, Copy, Debug)]
pub struct Reversal {
    pub ring: [[Real; 2]; RING],
    pub head: Real,
    pub phase: Real,
    pub direction: Real,
    pub count: Real,
    pub run: Real,
    pub tau: Real,
    pub sums: [Real; SUMS],
}

impl Default for Reversal {
    fn default() -> Self {
        Reversal {
            ring: [[0.0; 2]; RING],
            head: 0.0,
            phase: 0.0,
            direction: 0.0,
            count: 0.0,
            run: 0.0,
            tau: 0.0,
            sums: [0.0; SUMS],
        }
    }
}

impl Reversal {
    const WORDS: usize = 2 * RING + 6 + SUMS;

    fn add(&mut self, tau: Real, f_est: Real, f_nom: Real) {
        let phi = [1.0, tau, tau * tau, f_nom];
        let mut k = 0;
        for i in 0..4 {
            for j in 0..=i {
                self.sums[k] += phi[i] * phi[j];
                k += 1;
            }
        }
        for (i, p) in phi.iter().enumerate() {
            self.sums[10 + i] += p * f_est;
        }
        self.sums[14] += f_est * f_est;
    }

    /// The friction error d of the fit and the RMS of its residual (N), if the windows
    /// determine it.
    fn solve(&self, samples: Real) -> Option<(Real, Real)> {
        let mut n = nalgebra::Matrix4::<Real>::zeros();
        let mut k = 0;
        for i in 0..4 {
            for j in 0..=i {
                n[(i, j)] = self.sums[k];
                n[(j, i)] = self.sums[k];
                k += 1;
            }
        }
        let r = nalgebra::Vector4::new(self.sums[10], self.sums[11], self.sums[12], self.sums[13]);
        let beta = n.cholesky()?.solve(&r);
        // At the least-squares solution the residual's sum of squares is sum(y^2) - beta' r.
        let residual = math::sqrt((self.sums[14] - beta.dot(&r)).max(0.0) / samples);
        (beta[3].is_finite() && residual.is_finite()).then_some((beta[3], residual))
    }
}

impl Tables {
    /// Words of [`Tables::words`].
    pub const WORDS: usize = SLOPES * (1 + N * N + N * INPUTS + N * 2 + 4 + N * 3 + 1);

    /// Tables of zeros, a constant (a static that nothing reads costs no RAM).
    pub const ZEROS: Tables = Tables {
        log_slopes: [0.0; SLOPES],
        ad: [SMatrix::from_array_storage(nalgebra::ArrayStorage([[0.0; N]; N])); SLOPES],
        bd: [SMatrix::from_array_storage(nalgebra::ArrayStorage([[0.0; N]; INPUTS])); SLOPES],
        gain: [SMatrix::from_array_storage(nalgebra::ArrayStorage([[0.0; N]; 2])); SLOPES],
        s_inv: [SMatrix::from_array_storage(nalgebra::ArrayStorage([[0.0; 2]; 2])); SLOPES],
        load_gain: [SMatrix::from_array_storage(nalgebra::ArrayStorage([[0.0; N]; 3])); SLOPES],
        load_share: [0.0; SLOPES],
    };

    pub fn zeros() -> Tables {
        Tables::ZEROS
    }

    /// Every number in memory order (the fields in order, each matrix by columns): what a C
    /// array of `WORDS` doubles holding the tables is.
    pub fn words(&self) -> impl Iterator<Item = Real> + '_ {
        self.log_slopes
            .iter()
            .copied()
            .chain(self.ad.iter().flat_map(|x| x.iter().copied()))
            .chain(self.bd.iter().flat_map(|x| x.iter().copied()))
            .chain(self.gain.iter().flat_map(|x| x.iter().copied()))
            .chain(self.s_inv.iter().flat_map(|x| x.iter().copied()))
            .chain(self.load_gain.iter().flat_map(|x| x.iter().copied()))
            .chain(self.load_share.iter().copied())
    }

    pub fn all_finite(&self) -> bool {
        self.words().all(Real::is_finite)
    }
}

/// phi_ro = i_APA x_m, omega_ro = i_APA v_m.
/// phi_ro = i_APA (z_0 + z_2), omega_ro = i_APA (z_1 + z_3) (the state's coordinates, module doc).
pub(crate) fn measurement(p: &Physical) -> SMatrix<Real, 2, N> {
    let mut c = SMatrix::<Real, 2, N>::zeros();
    c[(0, 0)] = p.i_apa;
    c[(0, 2)] = p.i_apa;
    c[(1, 1)] = p.i_apa;
    c[(1, 3)] = p.i_apa;
    c
}

impl TwoMass {
    /// A design of zeros, to be designed in place (an ECU's static storage).
    pub fn empty() -> TwoMass {
        TwoMass::with_tables(Tables::zeros())
    }
}

impl<T> TwoMass<T> {
    /// A design around given tables, its small parts not set yet ([`TwoMass::set_parts`]).
    pub fn with_tables(tables: T) -> TwoMass<T> {
        TwoMass {
            phys: Physical::default(),
            c: SMatrix::<Real, 2, N>::zeros(),
            adapt: None,
            learning: None,
            mode: mode::Design::default(),
            learn_stiffness: false,
            stiffness_start: 1.0,
            smooth: smooth::Design::default(),
            tables,
        }
    }

    /// The parts besides the tables (the tables must be those of `spec`, see
    /// [`Tables::design_into`]).
    pub fn set_parts(&mut self, spec: &Spec) {
        self.learning = spec.learning.map(|(design, start, _)| LoadPath { design, start });
        self.c = measurement(&spec.phys);
        self.phys = spec.phys;
        self.adapt = spec.adapt;
        self.mode = spec.mode;
        self.learn_stiffness = spec.learn_stiffness;
        self.stiffness_start = spec.stiffness_start;
        self.smooth = spec.smooth;
    }

    pub fn initial(&self, phi: Real, omega: Real) -> Estimate {
        let mut x = State::zeros();
        x[2] = phi / self.phys.i_apa;
        x[3] = omega / self.phys.i_apa;
        let mut e = match &self.learning {
            Some(l) => Estimate {
                x,
                scale: l.start[learn::FRICTION],
                learned: Learned::new(l.start, &l.design),
                ..Default::default()
            },
            None => Estimate { x, scale: 1.0, ..Default::default() },
        };
        self.mode.rest(&mut e.mode, 0.0, None);
        self.smooth.rest(&mut e.smooth, 0.0);
        e
    }
}

impl<T: Borrow<Tables>> TwoMass<T> {
    pub(crate) fn t(&self) -> &Tables {
        self.tables.borrow()
    }

    /// The sliding (slope 0) gain in the design's coordinates [x_m, v_m, x, v, F_r, F_r'] (the
    /// FMU's L2_* variables; the tables hold it for the step's, T L).
    pub fn sliding_gain(&self) -> Gain {
        let mut g = self.t().gain[0];
        for j in 0..2 {
            g[(0, j)] += g[(2, j)];
            g[(1, j)] += g[(3, j)];
        }
        g
    }

    /// Index and weight of a slope in the table (linear in log(1 + s)).
    fn locate(&self, slope: Real) -> (usize, Real) {
        let z = math::ln_1p(slope.max(0.0));
        let mut k = 0;
        while k + 2 < SLOPES && self.t().log_slopes[k + 1] < z {
            k += 1;
        }
        let w = ((z - self.t().log_slopes[k]) / (self.t().log_slopes[k + 1] - self.t().log_slopes[k])).clamp(0.0, 1.0);
        (k, w)
    }

    fn scaled(f: &Friction, scale: Real) -> Friction {
        Friction { coulomb: f.coulomb * scale, stiction: f.stiction * scale, ..*f }
    }

    /// The rotor side's inertia scale in use (1 without learning).
    /// The ball screw's and belt's stiffness relative to `c_sc` and `c_be` that the gear's own
    /// mode says (`learn_stiffness`, with the notch on): the design's scale
    /// (`stiffness_scale_start`) times what the tracked mode says of the design's model. Not
    /// used in the run (gains designed for another stiffness than the model's let the filter
    /// ring at its own frequency, which the tracking followed: measured on the worn gear's bench,
    /// the scale ran to its bound and the error from 32 to 52 %): a later run's design starts
    /// from it, as a gear's end-of-line test hands its values on.
    pub fn stiffness_scale(&self, e: &Estimate) -> Real {
        let relative = if self.learn_stiffness {
            self.mode.stiffness_scale(&e.mode, self.inertia(e), self.phys.rotor_mass / self.phys.rack_mass)
        } else {
            1.0
        };
        self.stiffness_start * relative
    }

    pub fn inertia(&self, e: &Estimate) -> Real {
        self.learning.as_ref().map_or(1.0, |l| e.learned.inertia(&l.design, l.start[learn::INERTIA]))
    }

    /// The rack friction's slope beyond its viscous part at speed v (N s/m).
    #[cfg(test)]
    fn rack_slope(&self, rack: &Friction, v: Real) -> Real {
        self.rack_slope_at(rack, &rack.shape(v))
    }

    /// The rack friction's slope beyond its viscous part at a shape of its law (N s/m).
    fn rack_slope_at(&self, rack: &Friction, shape: &Shape) -> Real {
        rack.at::<true>(shape).1 - rack.viscous
    }

    /// Friction of the rotor side at the rotor speed: the rotor's and the nut's (at omega /
    /// i_be, referred to the rotor), N m.
    fn rotor_side_friction(&self, scale: Real, omega: Real) -> Real {
        let p = &self.phys;
        Self::scaled(&p.rotor, scale).force(omega) + Self::scaled(&p.nut, scale).force(omega / p.i_be) / p.i_be
    }

    /// The unscaled dry friction (the part theta scales) of rack and rotor side at a rack speed,
    /// as a force at the rack (N): the regressor of the adaptation.
    pub fn nominal_friction(&self, v: Real) -> Real {
        self.phys.nominal_friction(v)
    }

    /// The normalised innovation squared nu' S^-1 nu of y = (phi_ro, omega_ro) against the
    /// prediction, S interpolated like the gain at the predicted rack speed's friction slope.
    pub fn nis(&self, e: &Estimate, y: [Real; 2]) -> Real {
        self.nis_of(&self.predict(e, y))
    }

    /// [`TwoMass::nis`] of a prediction.
    pub fn nis_of(&self, p: &Prediction) -> Real {
        let (k, w) = (p.k, p.w);
        let s_inv = self.t().s_inv[k] * (1.0 - w) + self.t().s_inv[k + 1] * w;
        let nu = p.innovation;
        nu.dot(&(s_inv * nu))
    }

    /// The sample's prediction of y = (phi_ro, omega_ro) from the state e (before its
    /// measurement update): shared by [`TwoMass::nis_of`] and [`TwoMass::update`].
    pub fn predict(&self, e: &Estimate, y: [Real; 2]) -> Prediction {
        let shape = self.phys.rack.shape(e.x[3]);
        let rack = Self::scaled(&self.phys.rack, e.scale);
        let (k, w) = self.locate(self.rack_slope_at(&rack, &shape));
        let innovation = nalgebra::Vector2::new(y[0], y[1]) - self.c * e.x;
        Prediction { k, w, innovation }
    }

    /// One sample: measurement update with y = (phi_ro, omega_ro) at the gain of the predicted
    /// rack speed, friction at the filtered speeds, time update with the motor torque t_m and
    /// T_sen; the friction adaptation learns from it if `learn`. Returns the filtered state.
    /// `origin`: the rack position (m) of the angle's base (the state's position is relative to it).
    #[allow(clippy::too_many_arguments)] // the sample's signals, each its own argument
    pub fn sample(
        &self,
        e: &mut Estimate,
        y: [Real; 2],
        t_m: Real,
        t_sen: Real,
        learn: bool,
        vehicle: &Vehicle,
        origin: Real,
    ) -> State {
        let p = self.predict(e, y);
        self.update(e, &p, t_m, t_sen, learn, vehicle, origin)
    }

    /// [`TwoMass::sample`] at the prediction `p` of the state e (from [`TwoMass::predict`]).
    #[allow(clippy::too_many_arguments)] // the sample's signals, each its own argument
    pub fn update(
        &self,
        e: &mut Estimate,
        p: &Prediction,
        t_m: Real,
        t_sen: Real,
        learn: bool,
        vehicle: &Vehicle,
        origin: Real,
    ) -> State {
        let rack = Self::scaled(&self.phys.rack, e.scale);
        let (k, w, innovation) = (p.k, p.w, p.innovation);
        let xf = match &self.learning {
            Some(l) => {
                let yaw_acc = l.design.yaw_acceleration(&e.learned);
                // The load model has no friction term: its regressor (the nominal friction at
                // the predicted speed, four exponentials) is not read, so it is not computed.
                let phi = learn::regressors(0.0, e.x[2] + origin, e.x[3], vehicle, yaw_acc, l.design.steer(&e.learned));
                e.load = l.design.load(&e.learned, &l.start, &phi);
                // Only where the load model is a model (vehicle signals, or a bench's static
                // load): a car without its bus, or parking, gives x and v alone.
                if l.design.load_is_a_model(vehicle) && e.learned.confidence(&l.design) >= l.design.min_confidence {
                    // The load model's force as a third measurement of F_r.
                    let gain = self.t().load_gain[k] * (1.0 - w) + self.t().load_gain[k + 1] * w;
                    e.load_share = self.t().load_share[k] * (1.0 - w) + self.t().load_share[k + 1] * w;
                    e.x + gain * nalgebra::Vector3::new(innovation[0], innovation[1], e.load - e.x[4])
                } else {
                    e.load_share = 0.0;
                    e.x + (self.t().gain[k] * (1.0 - w) + self.t().gain[k + 1] * w) * innovation
                }
            }
            None => e.x + (self.t().gain[k] * (1.0 - w) + self.t().gain[k + 1] * w) * innovation,
        };
        let v0 = xf[3];
        let shape = self.phys.rack.shape(v0);
        let (force, slope) = rack.at::<true>(&shape);
        let s = (slope - rack.viscous).max(0.0);
        let (k, w) = self.locate(s);
        let ad = self.t().ad[k] * (1.0 - w) + self.t().ad[k + 1] * w;
        let bd = self.t().bd[k] * (1.0 - w) + self.t().bd[k + 1] * w;
        // F_f,r(v) = (force - s v0) + s v: the slope is in A_d, the rest an input held over the sample.
        let held_rack = force - s * v0;
        let rotor = self.rotor_side_friction(e.scale, (xf[1] + xf[3]) * self.phys.i_apa);
        // The rotor side's mass is kappa M_m (the learned inertia scale): its acceleration is the
        // net force over kappa M_m, the model's over M_m, so 1 - 1/kappa of the net force is held
        // back as a torque beside the friction (eq. 2c).
        let kappa = self.inertia(e);
        let spring = self.phys.stiffness * xf[0] + self.phys.damping * xf[1];
        let net = self.phys.i_apa * (t_m - rotor) - spring;
        let held_rotor = rotor + (1.0 - 1.0 / kappa) * net / self.phys.i_apa;
        let u = SVector::<Real, INPUTS>::new(t_m, t_sen, held_rack, held_rotor);
        e.x = ad * xf + bd * u;
        e.rack_friction = force;
        e.rotor_friction = rotor;
        match (&self.learning, &self.adapt) {
            (Some(l), _) => {
                let nominal = self.phys.nominal_friction_at(&shape);
                let phi = learn::regressors(nominal, xf[2] + origin, xf[3], vehicle, 0.0, l.design.steer(&e.learned));
                l.design.sample(&mut e.learned, &phi, xf[4], xf[3], e.scale, kappa, &l.start, learn);
                e.scale = e.learned.scale(&l.design, l.start[learn::FRICTION]);
            }
            (None, Some(a)) if learn => self.adapt_at_reversal(e, a, &xf, self.phys.nominal_friction_at(&shape)),
            _ => {}
        }
        let notched = self.mode.step(&mut e.mode, e.x[4]);
        self.smooth.step(&mut e.smooth, notched, e.x[3], vehicle.v_x);
        xf
    }

    /// A restart after a sensor fault: the state from the measured angle and speed with the
    /// rack force `force` (N), no rate; the friction scale kept, the adaptation's watch of the
    /// reversals started again.
    pub fn restart(&self, e: &mut Estimate, phi: Real, omega: Real, force: Real) {
        let scale = e.scale;
        let reversals = e.reversals;
        let learned = e.learned;
        let kept = (e.mode.period, e.mode.evidence);
        *e = self.initial(phi, omega);
        e.x[4] = force;
        self.mode.rest(&mut e.mode, force, Some(kept));
        self.smooth.rest(&mut e.smooth, force);
        e.scale = scale;
        e.reversals = reversals;
        e.learned = Learned { run: 0.0, started: 0.0, ..learned };
    }

    /// The adaptation's step at a filtered state (module doc): follows the rack through a
    /// reversal and applies the fit's friction error once the window after it is full.
    /// `f_nom`: the nominal friction at the filtered rack speed xf[3].
    fn adapt_at_reversal(&self, e: &mut Estimate, a: &Adaptation, xf: &State, f_nom: Real) {
        let v = xf[3];
        let f_est = xf[4];
        let w = &mut e.watch;
        // Sliding from beyond 2 v_96 on, until below v_96: a speed estimate that hovers at the
        // threshold does not cut the windows.
        let keeps = matches!(w.phase as u8, 1 | 3 | 4);
        let sliding = v.abs() > if keeps { 1.0 } else { 2.0 } * self.phys.rack.speed_96;
        let direction = v.signum();
        let window = a.window.clamp(2, RING);
        let head = w.head as usize % RING;
        w.ring[head] = [f_est, f_nom];
        w.head = ((head + 1) % RING) as Real;
        let to_window = 1.0 / window as Real;
        match w.phase as u8 {
            1 if sliding && direction == w.direction => w.run += 1.0,
            1 | 2 if !sliding => {
                if w.phase == 1.0 {
                    // The rack leaves sliding: the window before ends at the last sliding sample
                    // (tau = 0), the sample before this one.
                    w.sums = [0.0; SUMS];
                    let n = (w.run as usize).min(window);
                    for i in 0..n {
                        let [f, g] = w.ring[(head + RING - 1 - i) % RING];
                        w.add(-(i as Real) * to_window, f, g);
                    }
                    w.tau = 0.0;
                    w.count = 0.0;
                    w.phase = if n == window { 2.0 } else { 0.0 };
                }
                w.tau += 1.0;
                w.count += 1.0;
                if w.count > a.max_gap as Real {
                    w.phase = 0.0;
                }
            }
            2 if direction != w.direction => {
                // Sliding the other way: a reversal.
                w.tau += 1.0;
                w.phase = 3.0;
                w.count = 1.0;
                w.direction = direction;
            }
            3 | 4 if sliding && direction == w.direction => {
                w.tau += 1.0;
                if w.phase == 3.0 {
                    w.count += 1.0;
                    if w.count > a.settle as Real {
                        w.phase = 4.0;
                        w.count = 0.0;
                    }
                }
                if w.phase == 4.0 {
                    w.add(w.tau * to_window, f_est, f_nom);
                    w.count += 1.0;
                    if w.count >= window as Real {
                        // A rack force that is not smooth over the windows (a fast sweep) shows
                        // in the residual: no measurement then.
                        let jump = self.nominal_friction(self.phys.rack.speed_96 * 4.0) * 2.0;
                        match w.solve(2.0 * window as Real) {
                            Some((d, residual)) if residual < a.max_residual * jump => {
                                e.scale = (e.scale + a.gain * d.clamp(-a.max_step, a.max_step)).clamp(a.min, a.max);
                                e.reversals += 1.0;
                            }
                            _ => {}
                        }
                        w.phase = 1.0;
                        w.run = window as Real;
                    }
                }
            }
            _ => {
                // Waiting, or a gap or window cut short: start over from sliding.
                w.phase = if sliding { 1.0 } else { 0.0 };
                w.direction = direction;
                w.run = 1.0;
            }
        }
    }
}

impl Estimate {
    pub const WORDS: usize = N + 4 + Reversal::WORDS + Learned::WORDS + 2 + mode::State::WORDS + smooth::State::WORDS;

    pub fn save(&self, out: &mut impl Extend<Real>) {
        out.extend(self.x.iter().copied());
        out.extend([self.scale, self.rack_friction, self.rotor_friction, self.reversals]);
        let w = &self.watch;
        out.extend(w.ring.iter().flatten().copied());
        out.extend([w.head, w.phase, w.direction, w.count, w.run, w.tau]);
        out.extend(w.sums);
        self.learned.save(out);
        out.extend([self.load, self.load_share]);
        self.mode.save(out);
        self.smooth.save(out);
    }

    /// The state of `words` for the mode filter `d` (its coefficients are derived from its
    /// tracked period, which must be one `d` tracks).
    pub fn load(d: &mode::Design, words: &[Real]) -> Result<Estimate, Error> {
        if words.len() != Self::WORDS || !words.iter().all(|x| x.is_finite()) {
            return Err(Error::new(Kind::StateLength {
                what: "2-mass observer state",
                words: words.len(),
                expected: Self::WORDS,
                finite: true,
            }));
        }
        let (x, rest) = words.split_at(N);
        let (head, rest) = rest.split_at(4);
        let (ring, rest) = rest.split_at(2 * RING);
        let (scalars, rest) = rest.split_at(6);
        let (sums, rest) = rest.split_at(SUMS);
        let (learned, rest) = rest.split_at(Learned::WORDS);
        let (load, rest) = rest.split_at(2);
        let (modes, smoothing) = rest.split_at(mode::State::WORDS);
        let mode =
            mode::State::load(d, modes).ok_or("2-mass observer state: the mode filter's period is out of its range")?;
        let smooth = smooth::State::load(smoothing)
            .ok_or("2-mass observer state: the smoothing's power or speed is negative")?;
        let mut watch = Reversal::default();
        for (slot, pair) in watch.ring.iter_mut().zip(ring.chunks_exact(2)) {
            *slot = [pair[0], pair[1]];
        }
        let index = scalars[0];
        if !(0.0..RING as Real).contains(&index) || math::fract(index) != 0.0 || !(0.0..=4.0).contains(&scalars[1]) {
            return Err("2-mass observer state: the adaptation's ring index or phase is out of range".into());
        }
        [watch.head, watch.phase, watch.direction, watch.count, watch.run, watch.tau] =
            [scalars[0], scalars[1], scalars[2], scalars[3], scalars[4], scalars[5]];
        watch.sums.copy_from_slice(sums);
        Ok(Estimate {
            x: State::from_column_slice(x),
            scale: head[0],
            rack_friction: head[1],
            rotor_friction: head[2],
            reversals: head[3],
            watch,
            learned: Learned::load(learned)?,
            load: load[0],
            load_share: load[1],
            mode,
            smooth,
        })
    }
}

precision!(crate::two_mass::Physical => Physical { i_apa, i_pi, i_be, rotor_mass, rack_mass, stiffness, damping, rack, nut, rotor });
precision!(crate::two_mass::Adaptation => Adaptation { gain, window, settle, max_gap, min, max, max_residual, max_step });
precision!(crate::two_mass::LoadPath => LoadPath { design, start });

impl Tables {
    /// The f64 design's tables `d` in this precision, entry by entry into `self` (no copy of
    /// the tables on the stack).
    pub fn round_from(&mut self, d: &crate::two_mass::Tables) {
        use crate::ToPrecision;
        for k in 0..SLOPES {
            self.log_slopes[k] = d.log_slopes[k].to_precision();
            self.ad[k] = d.ad[k].to_precision();
            self.bd[k] = d.bd[k].to_precision();
            self.gain[k] = d.gain[k].to_precision();
            self.s_inv[k] = d.s_inv[k].to_precision();
            self.load_gain[k] = d.load_gain[k].to_precision();
            self.load_share[k] = d.load_share[k].to_precision();
        }
    }
}

impl<T> TwoMass<T> {
    /// The small parts of the f64 design `d` in this precision, around `self`'s tables (which
    /// must be `d`'s, rounded: [`Tables::round_from`]).
    pub fn round_parts_from<U>(&mut self, d: &crate::two_mass::TwoMass<U>) {
        use crate::ToPrecision;
        self.phys = d.phys.to_precision();
        self.c = d.c.to_precision();
        self.adapt = d.adapt.to_precision();
        self.learning = d.learning.to_precision();
        self.mode = d.mode.to_precision();
        self.learn_stiffness = d.learn_stiffness;
        self.stiffness_start = d.stiffness_start.to_precision();
        self.smooth = d.smooth.to_precision();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::extended::continuous;
    use crate::poles;

    fn friction(coulomb: f64, stiction: f64, stribeck_speed: f64, speed_96: f64, viscous: f64) -> Friction {
        Friction { coulomb, stiction, stribeck_speed, speed_96, viscous }
    }

    /// The nominal 2-mass model (the FMU's defaults) with the adaptation at `gain`.
    fn observer(gain: f64) -> TwoMass {
        observer_with(Adaptation {
            gain,
            window: 50,
            settle: 20,
            max_gap: 100,
            min: 0.2,
            max: 5.0,
            max_residual: 0.015,
            max_step: 100.0,
        })
    }

    fn observer_with(adapt: Adaptation) -> TwoMass {
        design_with(0.0, Some(adapt))
    }

    /// The nominal 2-mass model with the friction linearisation's speed uncertainty `stick`.
    fn design_with(stick: f64, adapt: Option<Adaptation>) -> TwoMass {
        let i_apa = 2.75 * 897.6;
        let phys = Physical {
            i_apa,
            i_pi: 125.66,
            i_be: 2.75,
            rotor_mass: (1.5e-4 + 7e-4 / (2.75 * 2.75)) * i_apa * i_apa,
            rack_mass: 5.0 + 8.6 * 8.6 * 2.0,
            stiffness: 3.3e7,
            damping: 5e3,
            rack: friction(200.0, 300.0, 5e-3, 5e-4, 300.0),
            nut: friction(0.05, 0.07, 4.5, 0.45, 1e-4),
            rotor: friction(0.02, 0.03, 12.0, 1.2, 5e-5),
        };
        let weights = Weights {
            process: [1e-9, 1e-5, 1e-9, 1e-5, 3.0, 1e3],
            measurement: [5e-5, 0.5],
            decay: [0.0, 0.0],
            stick_speed: stick,
        };
        TwoMass::design(
            &Spec {
                phys,
                weights,
                adapt,
                learning: None,
                mode: mode::Design::default(),
                learn_stiffness: false,
                stiffness_start: 1.0,
                smooth: smooth::Design::default(),
            },
            1e-3,
        )
        .unwrap()
    }

    #[test]
    fn a_gain_between_two_grid_slopes_is_the_interpolation_of_its_neighbours() {
        // A predicted rack speed where the rack friction's slope lies between two table entries:
        // the measurement update uses their gains interpolated in log(1 + s), not either one.
        let t = design_with(5.3e-4, None);
        let grid = slope_grid();
        let rack = TwoMass::<Tables>::scaled(&t.phys.rack, 1.0);
        // The speed whose slope is the geometric mean of entries 12 and 13 (bisection on the
        // monotonic falling slope beyond the peak at 0).
        let target = (grid[12] * grid[13]).sqrt();
        let (mut lo, mut hi) = (0.0, 0.05);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if t.rack_slope(&rack, mid) > target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let mut e = t.initial(0.0, 0.0);
        e.x[3] = 0.5 * (lo + hi);
        e.x[1] = 0.0; // the rotor side as fast as the rack
        let (k, w) = t.locate(t.rack_slope(&rack, e.x[3]));
        assert_eq!(k, 12);
        assert!(w > 0.3 && w < 0.7, "{w}");
        let y = [0.01, 40.0];
        let nu = nalgebra::Vector2::new(y[0], y[1]) - t.c * e.x;
        let expected = e.x + (t.tables.gain[12] * (1.0 - w) + t.tables.gain[13] * w) * nu;
        let lower = e.x + t.tables.gain[12] * nu;
        let xf = t.sample(&mut e.clone(), y, 0.2, 0.3, false, &Vehicle::default(), 0.0);
        assert_eq!(xf, expected);
        assert!((xf - lower).norm() > 1e-6 * xf.norm(), "the neighbours' gains differ enough to tell");
    }

    #[test]
    fn the_rotor_sides_friction_is_the_law_at_the_estimated_speed_not_the_measured_one() {
        // The measured speed and the filtered estimate differ (a measurement far from the
        // prediction): the rotor side's friction torque is the law at the estimate.
        let t = design_with(5.3e-4, None);
        let mut e = t.initial(0.0, 0.0);
        e.x[3] = 0.5 / t.phys.i_apa; // 0.5 rad/s at the rotor and the rack, predicted
        let measured = 30.0; // rad/s
        let xf = t.sample(&mut e, [0.0, measured], 0.0, 0.0, false, &Vehicle::default(), 0.0);
        let omega = (xf[1] + xf[3]) * t.phys.i_apa;
        let at_estimate = t.rotor_side_friction(1.0, omega);
        let at_measurement = t.rotor_side_friction(1.0, measured);
        assert_eq!(e.rotor_friction, at_estimate);
        assert!((omega - measured).abs() > 1.0, "the estimate is not the measurement");
        assert!((at_estimate - at_measurement).abs() > 1e-3, "{at_estimate} against {at_measurement}");
    }

    #[test]
    fn a_sample_that_must_not_learn_leaves_the_adaptation_alone() {
        // While the monitor settles after a fault the filter runs but learns nothing: the same
        // samples move the adaptation's watch (and its scale, at a reversal) only with learn.
        let t = observer(1.0);
        let drive = |learn: bool| {
            let mut e = t.initial(0.0, 0.0);
            for k in 0..400 {
                let s = (k as f64 * 1e-3 * 2.0 * std::f64::consts::PI * 3.0).sin();
                t.sample(&mut e, [s * 0.5, s * 40.0], 0.3 * s, 0.5 * s, learn, &Vehicle::default(), 0.0);
            }
            e
        };
        let (quiet, learning) = (drive(false), drive(true));
        assert_eq!(quiet.watch.phase, 0.0);
        assert_eq!(quiet.watch.ring, [[0.0; 2]; RING]);
        assert_eq!((quiet.scale, quiet.reversals), (1.0, 0.0));
        assert!(learning.watch.ring != [[0.0; 2]; RING]);
        // The filter itself ran.
        assert!(quiet.x.iter().all(|x| x.is_finite()) && quiet.x[2] != 0.0);
        // The restart keeps what was learned and watches the reversals afresh.
        let mut e = learning;
        e.scale = 1.7;
        t.restart(&mut e, 0.2, 3.0, 450.0);
        assert_eq!((e.scale, e.reversals, e.x[4], e.x[5]), (1.7, learning.reversals, 450.0, 0.0));
        assert_eq!(e.watch.phase, 0.0);
        assert_eq!((e.x[0], e.x[1], e.x[2], e.x[3]), (0.0, 0.0, 0.2 / t.phys.i_apa, 3.0 / t.phys.i_apa));
    }

    #[test]
    fn the_stick_noise_leaves_sliding_alone_grows_with_the_slope_and_stops_at_the_static_friction() {
        let plain = design_with(0.0, None);
        let stick = design_with(2e-4, None);
        // Sliding (slope 0) the friction is certain: the gain is the same to the bit.
        assert_eq!(plain.tables.gain[0], stick.tables.gain[0]);
        // The noise is the slope times the speed uncertainty: 0.02 N at 100 N s/m changes the
        // gain by less than 1e-6, while near the sticking rack's slopes (1e6 N s/m and more) the
        // force row's gain changes by more than 5 %.
        let force_gain = |t: &TwoMass, k: usize| t.tables.gain[k].row(4).norm();
        let change: Vec<f64> =
            (1..SLOPES).map(|k| (force_gain(&stick, k) / force_gain(&plain, k) - 1.0).abs()).collect();
        assert!(change[0] < 1e-6, "{change:?}");
        let grid = slope_grid();
        let sticking = (1..SLOPES).filter(|&k| grid[k] >= 1e6).map(|k| change[k - 1]);
        assert!(sticking.clone().count() >= 3 && sticking.min_by(f64::total_cmp).unwrap() > 0.05, "{change:?}");
        // Beyond s sigma = F_s_r (300 N) the noise is the static friction's: a hundred times the
        // speed uncertainty changes only the entries below that slope.
        let (wide, huge) = (design_with(2e-2, None), design_with(2.0, None));
        for (k, s) in slope_grid().iter().enumerate().skip(1) {
            let capped = s * 2e-2 >= wide.phys.rack.stiction;
            assert_eq!(wide.tables.gain[k] == huge.tables.gain[k], capped, "slope {s:.3e}");
        }
    }

    /// Feeds the adaptation a rack-speed profile (m/s per sample) with the estimate
    /// F_est = quadratic(t) + d F_nom(v); returns the estimate afterwards.
    fn watch(t: &TwoMass, speeds: &[f64], d: f64) -> Estimate {
        watch_cubic(t, speeds, d, 0.0)
    }

    /// As [`watch`] with a cubic term (N/s^3) in the rack force.
    fn watch_cubic(t: &TwoMass, speeds: &[f64], d: f64, cubic: f64) -> Estimate {
        let mut e = t.initial(0.0, 0.0);
        for (k, v) in speeds.iter().enumerate() {
            step(t, &mut e, *v, force(k) + cubic * (k as f64 * 1e-3 - 0.15).powi(3) + d * t.nominal_friction(*v));
        }
        e
    }

    /// The quadratic rack force of the tests at sample k (N).
    fn force(k: usize) -> f64 {
        let tk = k as f64 * 1e-3;
        400.0 + 900.0 * tk - 1500.0 * tk * tk
    }

    /// One sample of the adaptation at a filtered rack speed and force estimate.
    fn step(t: &TwoMass, e: &mut Estimate, v: f64, f_est: f64) {
        let mut xf = State::zeros();
        xf[3] = v;
        xf[4] = f_est;
        t.adapt_at_reversal(e, &t.adapt.unwrap(), &xf, t.nominal_friction(xf[3]));
    }

    /// Sliding at +5 mm/s, through zero at `ramp` samples per mm/s, sliding at `end` mm/s.
    fn profile(before: usize, ramp: usize, end: f64, after: usize) -> Vec<f64> {
        let mut v = vec![5e-3; before];
        let steps = ((5.0 - end) * ramp as f64) as usize;
        v.extend((1..=steps).map(|k| 5e-3 - k as f64 * 1e-3 / ramp as f64));
        v.extend(std::iter::repeat_n(end * 1e-3, after));
        v
    }

    #[test]
    fn a_reversal_measures_the_friction_error_and_applies_its_gain() {
        let t = observer(0.5);
        let e = watch(&t, &profile(120, 4, -5.0, 120), 0.3);
        assert_eq!(e.reversals, 1.0);
        assert!((e.scale - (1.0 + 0.5 * 0.3)).abs() < 1e-9, "theta {}", e.scale);
        // A quadratic rack force with the friction right moves nothing.
        let e = watch(&t, &profile(120, 4, -5.0, 120), 0.0);
        assert_eq!(e.reversals, 1.0);
        assert!((e.scale - 1.0).abs() < 1e-9, "theta {}", e.scale);
    }

    #[test]
    fn a_rack_force_that_is_not_smooth_over_the_windows_is_no_measurement_and_a_step_is_bounded() {
        let t = observer(0.5);
        // The nominal friction jumps by about 2 x 300 N; 1.5 % of that is 9 N of residual. A
        // cubic of 2e5 N/s^3 over the +-75 ms of the windows leaves less, 2e6 more.
        let speeds = profile(120, 4, -5.0, 120);
        let small = watch_cubic(&t, &speeds, 0.3, 2e5);
        assert_eq!(small.reversals, 1.0);
        // (the cubic biases that measurement: 0.355 for 0.3)
        assert!((small.scale - 1.15).abs() < 0.05, "theta {}", small.scale);
        let large = watch_cubic(&t, &speeds, 0.3, 2e6);
        assert_eq!((large.reversals, large.scale), (0.0, 1.0));
        // One measurement applies at most max_step of friction error.
        let mut a = t.adapt.unwrap();
        a.gain = 1.0;
        a.max_step = 0.5;
        let e = watch(&observer_with(a), &speeds, 3.0);
        assert_eq!(e.reversals, 1.0);
        assert!((e.scale - 1.5).abs() < 1e-12, "theta {}", e.scale);
    }

    #[test]
    fn the_sliding_poles_do_not_depend_on_the_state_units() {
        // The predictor's eigenvalues are invariant under a change of units (a diagonal
        // similarity); unbalanced, the 6-state problem gave poles several Hz apart.
        let t = observer(0.5);
        let m = t.tables.ad[0] - t.tables.ad[0] * t.tables.gain[0] * t.c;
        let reported = t.sliding_poles(1e-3);
        for units in
            [[1.0, 1.0, 1.0, 1.0, 1.0, 1.0], [1e-6, 1e-3, 1e-6, 1e-3, 1.0, 1e3], [1e4, 1.0, 1e-5, 1e2, 1e-3, 1e6]]
        {
            let d = SMatrix::<f64, N, N>::from_diagonal(&SVector::from(units));
            let scaled = d.try_inverse().unwrap() * m * d;
            let got: [f64; N] = poles::frequencies(poles::balance(&scaled).complex_eigenvalues().as_slice(), 1e-3);
            for (g, r) in got.iter().zip(reported) {
                assert!((g - r).abs() < 1e-6 * r, "units {units:?}: {got:?} against {reported:?}");
            }
        }
    }

    #[test]
    fn the_regressor_is_the_dry_friction_of_both_sides_at_the_rack_and_theta_scales_the_levels() {
        let t = observer(0.5);
        // Far beyond every Stribeck speed: the Coulomb levels, the rotor side's referred by i_APA
        // (rotor) and i_APA / i_be (nut), without the viscous parts.
        let i_apa = 2.75 * 897.6;
        let coulomb = 200.0 + 0.02 * i_apa + 0.05 / 2.75 * i_apa;
        for v in [1.0, -1.0] {
            assert!((t.nominal_friction(v) - v * coulomb).abs() < 1e-9 * coulomb, "{}", t.nominal_friction(v));
        }
        assert_eq!(t.nominal_friction(0.0), 0.0);
        let f = TwoMass::<Tables>::scaled(&t.phys.rack, 1.7);
        assert_eq!((f.coulomb, f.stiction), (1.7 * 200.0, 1.7 * 300.0));
        assert_eq!((f.stribeck_speed, f.speed_96, f.viscous), (5e-3, 5e-4, 300.0));
    }

    #[test]
    fn the_disturbance_model_decays_at_its_rates() {
        let (a, _) = continuous(&observer(0.5).phys, 0.0, [2.0, 3.0]);
        assert_eq!((a[(4, 4)], a[(4, 5)], a[(5, 5)]), (-2.0, 1.0, -3.0));
        let (a, _) = continuous(&observer(0.5).phys, 0.0, [0.0, 0.0]);
        assert_eq!((a[(4, 4)], a[(5, 5)]), (0.0, 0.0));
    }

    #[test]
    fn no_reversal_no_measurement() {
        let t = observer(0.5);
        // Sliding one way only; slowing down to 2 mm/s and on the same way again.
        for speeds in [vec![5e-3; 400], profile(120, 4, 2.0, 200)] {
            let e = watch(&t, &speeds, 0.3);
            assert_eq!((e.reversals, e.scale), (0.0, 1.0));
        }
        // Stopping and sliding on the same way again.
        let mut v = profile(120, 4, 0.0, 30);
        v.extend(vec![5e-3; 200]);
        assert_eq!(watch(&t, &v, 0.3).reversals, 0.0);
    }

    #[test]
    fn a_long_gap_a_short_window_or_a_short_run_is_no_measurement() {
        let t = observer(0.5);
        // Sliding ends below 0.5 mm/s and starts again beyond 1 mm/s the other way: at 70
        // samples per mm/s a 105-sample gap (max 100); at 64, 96 samples still count.
        assert_eq!(watch(&t, &profile(120, 70, -5.0, 120), 0.3).reversals, 0.0);
        assert_eq!(watch(&t, &profile(120, 64, -5.0, 120), 0.3).reversals, 1.0);
        // Sliding back after less than settling + window (16 samples of the ramp beyond
        // 1 mm/s and 40 at 5 mm/s, of 20 + 50).
        let mut v = profile(120, 4, -5.0, 40);
        v.extend(vec![5e-3; 200]);
        let e = watch(&t, &v, 0.3);
        assert_eq!(e.reversals, 0.0, "theta {}", e.scale);
        // Too short a run before the reversal: 30 + 17 samples beyond 0.5 mm/s of 50; 36 + 17 is enough.
        assert_eq!(watch(&t, &profile(30, 4, -5.0, 120), 0.3).reversals, 0.0);
        assert_eq!(watch(&t, &profile(36, 4, -5.0, 120), 0.3).reversals, 1.0);
    }

    #[test]
    fn successive_reversals_converge_and_theta_stays_in_its_bounds() {
        let t = observer(0.5);
        let mut v = Vec::new();
        for _ in 0..6 {
            v.extend(profile(120, 4, -5.0, 120));
            v.extend(profile(0, 4, -5.0, 120).into_iter().map(|x| -x));
        }
        // d is the error against theta = 1; once adapted the estimate carries (1.3 - theta).
        let mut e = t.initial(0.0, 0.0);
        for (k, v) in v.iter().enumerate() {
            let f_est = 400.0 + 0.2 * k as f64 + (1.3 - e.scale) * t.nominal_friction(*v);
            step(&t, &mut e, *v, f_est);
        }
        assert!(e.reversals >= 8.0, "{} reversals", e.reversals);
        assert!((e.scale - 1.3).abs() < 0.3 * 0.5f64.powf(e.reversals - 1.0), "theta {}", e.scale);
        let huge = watch(&observer(1.0), &profile(120, 4, -5.0, 120), 50.0);
        assert_eq!(huge.scale, 5.0);
        let negative = watch(&observer(1.0), &profile(120, 4, -5.0, 120), -50.0);
        assert_eq!(negative.scale, 0.2);
    }

    #[test]
    fn the_state_round_trips_mid_reversal_and_a_bad_watch_is_refused() {
        let t = observer(0.5);
        let speeds = profile(120, 4, -5.0, 120);
        let mut e = watch(&t, &speeds[..150], 0.3);
        assert!(e.watch.phase >= 2.0, "phase {}", e.watch.phase);
        let mut words = Vec::new();
        e.save(&mut words);
        assert_eq!(words.len(), Estimate::WORDS);
        let back = Estimate::load(&t.mode, &words).unwrap();
        let mut again = Vec::new();
        back.save(&mut again);
        assert_eq!(words, again);
        // Continuing from the restored state ends where the uninterrupted run does.
        let mut restored = back;
        for (k, v) in speeds.iter().enumerate().skip(150) {
            let f_est = force(k) + 0.3 * t.nominal_friction(*v);
            step(&t, &mut e, *v, f_est);
            step(&t, &mut restored, *v, f_est);
        }
        assert_eq!(e.scale.to_bits(), restored.scale.to_bits());
        assert_eq!(e.reversals, 1.0);
        let head = N + 4 + 2 * RING;
        for (index, value) in [(head, RING as f64), (head, 1.5), (head, -1.0), (head + 1, 5.0)] {
            let mut bad = words.clone();
            bad[index] = value;
            assert!(Estimate::load(&t.mode, &bad).is_err(), "word {index} = {value} accepted");
        }
        assert!(Estimate::load(&t.mode, &words[1..]).is_err());
    }
}
