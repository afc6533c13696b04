//! Grip from the rack force (issue 28): how much of the front axle's friction is used, and the
//! road's friction coefficient, from the estimated rack force and the vehicle bus's signals.
//! Its design (the checks of [`crate::GripParams`]) is [`crate::design::grip()`]; docs/grip.md
//! says the same with the validation's figures.
//!
//! Per sample:
//! * the front axle's lateral force from the single-track balance of forces and moments,
//!   F_yf = (m l_r a_y + I_z r') / l, over its load F_zf = m g l_r / l: y = F_yf / F_zf
//!   ([`front_axle`]; a_y and the yaw rate through a critically damped filter whose rate is r');
//! * the aligning moment about the kingpins from the rack force,
//!   M = F_r / i_li(x_r) - k_w delta - turn_damping delta' / v_x with delta = i_li(x_r) x_r (the
//!   last term the rolling tyres' resistance to being turned; [`aligning_moment`]), delayed by the
//!   bus's latency and filtered like the bus signals;
//! * the total trail n = M / F_yf; its pneumatic part relative to the tyre's at zero slip,
//!   rho = (n / s - n_c) / n_p0, with s the trail level ([`learn_trail_level`]: the intercept of
//!   M / F_zf = a y + b y |y| at small |y|, whatever mu is);
//! * the brush model's trail over utilisation (Fiala's tyre): with theta = C tan(alpha) / (3 mu F_z)
//!   and u = 1 - theta, F_y / (mu F_z) = 1 - u^3 and n_p / n_p0 = 3 u^3 / (1 + u + u^2)
//!   ([`trail_ratio`]); so the utilisation is eta = 1 - u^3 from the trail alone
//!   ([`utilisation_from_trail`]), and mu = |y| / eta where eta and |y| are large enough to tell;
//! * the tyre's own trail at its force's peak, rho_peak: the brush's trail is 0 there, a real
//!   tyre's passes 0 before or after its peak. The trail ratio read is rho_peak + (1 - rho_peak)
//!   times the brush's ([`utilisation`]); rho_peak starts from `trail_peak_start` (0, the brush)
//!   and is learned where the axle's force falls while the driver steers further in, the one
//!   place its utilisation is known to be 1 ([`PeakTracker`]). On any road: the trail's ratio
//!   over utilisation is the tyre's, not the road's.
//!
//! Straight ahead or slowly (|y| < 0.05, v_x < 5 m/s), or while the force changes fast, the trail
//! is not read: the utilisation is |y| / mu_est, and mu_est holds (it starts from `mu_start`).

use super::{math, Real};

/// m/s^2
pub const GRAVITY: Real = 9.81;
/// Slots of the delay line (the bus's latency at the sample period; at a short period it holds
/// every `stride`-th sample).
pub const DELAY_MAX: usize = 64;
/// m/s: below, no vehicle (bench, parking, bus not connected).
pub const SPEED_MIN: Real = 5.0;
/// The bus signals' plausible ranges, |v_x| (m/s), |a_y| (m/s^2), |omega_z| (rad/s): a sample
/// outside (or not finite) is not used, and the filters hold.
pub const BUS_RANGE: [Real; 3] = [150.0, 50.0, 10.0];
/// |F_yf| / F_zf below which the trail is not read (about 0.5 m/s^2 at the front axle); it is
/// read fully from twice that.
pub const Y_MIN: Real = 0.05;
/// 1/s: the relative rate |y'| / |y| from which the trail is not read (the aligning moment and
/// the bus's force do not meet exactly in time; while the force changes fast their ratio is not
/// the trail); it is read fully below half of it.
pub const RATE_MAX: Real = 10.0;
/// The share of RATE_MAX at which mu is read from the trail while the force falls.
pub const UNLOADING_RATE: Real = 0.2;
/// The trail's utilisation from which mu is observable: the confidence ramps over this range.
pub const ETA_OBSERVABLE: [Real; 2] = [0.4, 0.6];
/// s: time constant of mu_est while observable.
pub const MU_TIME: Real = 0.03;
/// The range of mu_est.
pub const MU_RANGE: [Real; 2] = [0.1, 1.5];
/// |F_yf| / F_zf from which the trail's level is learned (fully from twice that) and up to
/// which: the range where the aligning moment is m = a y + b y |y| for any tyre on any road above
/// mu 0.3 (the brush model: a = n_c + n_p0, b = -(2/3) n_p0 / mu; a Magic Formula tyre: b near 0).
/// The intercept a is the trail's level whatever mu is.
pub const TRAIL_LEARN_Y: [Real; 2] = [0.03, 0.15];
/// |F_yf| / F_zf from which mu is read, fully from the second value on: below, a trail that
/// looks low is more likely the rack force estimate's error (tens of newtons while the
/// observer learns its gear) or a trail level not yet learned than a road below mu 0.25.
pub const MU_READ_Y: [Real; 2] = [0.12, 0.2];
/// The prior of the trail level's fit, in samples (2 s of them).
pub const TRAIL_PRIOR_SAMPLES: Real = 2000.0;
/// The range of the trail scale.
pub const TRAIL_SCALE_RANGE: [Real; 2] = [0.5, 2.0];
/// The range of the trail ratio at the force's peak (a Magic Formula tyre's: -0.1 to 0.13 over
/// the validation's tolerances).
pub const TRAIL_PEAK_RANGE: [Real; 2] = [-0.2, 0.2];
/// The share of the force's peak the axle's force must fall by, with the driver steering further
/// in, for the peak to count (the bus's noise in |F_yf| / F_zf is about 0.002).
pub const PEAK_FALL: Real = 0.03;
/// m/s: the rack's speed outwards from which the driver steers in (a ramp steer of 20 deg/s at
/// the wheel moves the rack about 3 mm/s), and the time constant (s) of its low-pass: past the
/// force's peak the estimated rack speed dips to a fifth of its mean for a few samples at a
/// time (measured on the population's limit drive, sample 18: 2.8 mm/s mean, 0.6 mm/s least), and
/// each dip ended the corner's search.
pub const PEAK_STEER_SPEED: Real = 1e-3;
pub const PEAK_STEER_TIME: Real = 0.1;
/// |F_yf| / F_zf from which a peak is taken (below, a trail that low is more likely the
/// estimate's error than the tyre's).
pub const PEAK_Y_MIN: Real = 0.2;
/// The weight of a new peak in the learned trail ratio at the peak.
pub const PEAK_GAIN: Real = 0.5;

/// The design: the car's nominal geometry and the filters, from [`crate::GripParams`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Grip {
    pub on: bool,
    /// kg, kg m^2, m, m
    pub mass: Real,
    pub yaw_inertia: Real,
    pub l_f: Real,
    pub l_r: Real,
    /// m: caster (mechanical) trail and the tyre's pneumatic trail at zero slip
    pub n_c: Real,
    pub n_p0: Real,
    /// N m/rad: the kingpin's jacking moment per wheel angle
    pub k_w: Real,
    /// N m^2/rad: the tyres' torsional damping while rolling, M = turn_damping delta' / v_x
    pub turn_damping: Real,
    /// rad/m, rad/m^3: linkage ratio i_li(x) = i_li0 + i_li2 x^2
    pub i_li0: Real,
    pub i_li2: Real,
    /// rad/s: the critically damped filter's corner, and omega T_s
    pub omega: Real,
    pub ts: Real,
    /// the delay of the rack force against the bus signals: `slots` of `stride` samples each
    pub slots: usize,
    pub stride: usize,
    /// per sample: the trail scale's learning rate (T_s / trail_memory)
    pub trail_rate: Real,
    pub mu_start: Real,
    pub trail_scale_start: Real,
    /// the tyre's trail ratio at its force's peak to start from, and whether it is learned
    pub trail_peak_start: Real,
    pub learn_peak: bool,
}

precision!(crate::grip::Grip => Grip { on, mass, yaw_inertia, l_f, l_r, n_c, n_p0, k_w, turn_damping, i_li0, i_li2, omega, ts, slots, stride, trail_rate, mu_start, trail_scale_start, trail_peak_start, learn_peak });

/// A critically damped second-order low-pass (corner omega) with its rate: what the filter of
/// a bus signal delivers, the signal and its derivative.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LowPass {
    pub x: Real,
    pub rate: Real,
}

impl LowPass {
    /// x'' = omega^2 (u - x) - 2 omega x', semi-implicit Euler (stable for omega T_s < 1).
    pub fn step(&mut self, u: Real, omega: Real, ts: Real) {
        self.rate += ts * (omega * omega * (u - self.x) - 2.0 * omega * self.rate);
        self.x += ts * self.rate;
    }
}

/// What the step reads besides the design: the observer's estimate and the bus.
#[derive(Clone, Copy, Debug, Default)]
pub struct GripInputs {
    /// N, m, m/s: the estimated rack force, rack position and rack speed
    pub f_r: Real,
    pub x_r: Real,
    pub v_r: Real,
    /// whether the estimate is valid (the observer's checks)
    pub valid: bool,
    /// m/s, m/s^2, rad/s
    pub v_x: Real,
    pub a_y: Real,
    pub omega_z: Real,
}

/// The state and what it says.
#[derive(Clone, Copy, Debug)]
pub struct GripState {
    pub ring: [Real; DELAY_MAX],
    pub head: usize,
    /// the sample within the stride (0: the next sample is written into the ring)
    pub phase: usize,
    pub a_y: LowPass,
    pub yaw: LowPass,
    pub moment: LowPass,
    pub mu: Real,
    pub trail_scale: Real,
    /// The tyre's trail ratio at its force's peak, and the search for the next peak.
    pub trail_peak: Real,
    pub peak: PeakTracker,
    /// The trail level's least squares, m = a y + b y |y| (m = M / F_zf): the sums
    /// [y^2, y^2 |y|, y^4, m y, m y |y|] with forgetting, the prior's included.
    pub fit: [Real; 5],
    /// outputs of the last sample
    pub utilisation: Real,
    pub confidence: Real,
    pub f_yf: Real,
    pub trail: Real,
}

impl Default for GripState {
    fn default() -> GripState {
        GripState {
            ring: [0.0; DELAY_MAX],
            head: 0,
            phase: 0,
            a_y: LowPass::default(),
            yaw: LowPass::default(),
            moment: LowPass::default(),
            mu: 1.0,
            trail_scale: 1.0,
            trail_peak: 0.0,
            peak: PeakTracker::default(),
            fit: [0.0; 5],
            utilisation: 0.0,
            confidence: 0.0,
            f_yf: 0.0,
            trail: 0.0,
        }
    }
}

/// Words of [`GripState::save`].
pub const WORDS: usize = DELAY_MAX + 30;

impl GripState {
    /// The state of a run that starts from the design's carried-over values.
    pub fn new(g: &Grip) -> GripState {
        // The prior: the trail level of trail_scale_start and the brush model's slope on mu 1,
        // as half its samples at |y| = 0.05 and half at 0.15 (so that it holds a and b both).
        let a = g.trail_scale_start * (g.n_c + g.n_p0);
        let b = -g.trail_scale_start * (2.0 / 3.0) * g.n_p0;
        let mut fit = [0.0; 5];
        for y in [0.05, 0.15] {
            let w = TRAIL_PRIOR_SAMPLES / 2.0;
            let (y2, y3, y4) = (y * y, y * y * y, y * y * y * y);
            let m = a * y + b * y * y;
            for (sum, x) in fit.iter_mut().zip([y2, y3, y4, m * y, m * y2]) {
                *sum += w * x;
            }
        }
        GripState {
            mu: g.mu_start,
            trail_scale: g.trail_scale_start,
            trail_peak: g.trail_peak_start,
            fit,
            ..GripState::default()
        }
    }

    pub fn save(&self, out: &mut impl Extend<Real>) {
        out.extend(self.ring.iter().copied());
        out.extend([
            self.head as Real,
            self.a_y.x,
            self.a_y.rate,
            self.yaw.x,
            self.yaw.rate,
            self.moment.x,
            self.moment.rate,
            self.mu,
            self.trail_scale,
            self.utilisation,
            self.confidence,
            self.f_yf,
            self.trail,
        ]);
        out.extend(self.fit);
        out.extend([self.phase as Real, self.trail_peak, self.peak.y_max, self.peak.readings, self.peak.phase]);
        out.extend(self.peak.mu_sums);
        out.extend([self.peak.passed, self.peak.outwards]);
    }

    /// The state of [`GripState::save`]'s words, or None for the wrong number of words or
    /// values that no run reaches.
    pub fn load(words: &[Real]) -> Option<GripState> {
        if words.len() != WORDS || !words.iter().all(|w| w.is_finite()) {
            return None;
        }
        let (ring, w) = words.split_at(DELAY_MAX);
        let head = w[0];
        if !(head >= 0.0 && head < DELAY_MAX as Real && head == (head as usize) as Real) {
            return None;
        }
        let mut s = GripState { head: head as usize, ..GripState::default() };
        s.ring.copy_from_slice(ring);
        s.a_y = LowPass { x: w[1], rate: w[2] };
        s.yaw = LowPass { x: w[3], rate: w[4] };
        s.moment = LowPass { x: w[5], rate: w[6] };
        [s.mu, s.trail_scale, s.utilisation, s.confidence, s.f_yf, s.trail] = [w[7], w[8], w[9], w[10], w[11], w[12]];
        s.fit.copy_from_slice(&w[13..18]);
        let phase = w[18];
        if !((0.0..1e9).contains(&phase) && phase == (phase as usize) as Real) {
            return None;
        }
        s.phase = phase as usize;
        let [trail_peak, y_max, readings, peak_phase, passed] = [w[19], w[20], w[21], w[22], w[28]];
        if !((TRAIL_PEAK_RANGE[0]..=TRAIL_PEAK_RANGE[1]).contains(&trail_peak)
            && y_max >= 0.0
            && readings >= 0.0
            && peak_phase >= 0.0
            && (passed == 0.0 || passed == 1.0))
        {
            return None;
        }
        s.trail_peak = trail_peak;
        let mut mu_sums = [0.0; 5];
        mu_sums.copy_from_slice(&w[23..28]);
        s.peak = PeakTracker { y_max, mu_sums, readings, phase: peak_phase, passed, outwards: w[29] };
        Some(s)
    }
}

/// N, N: the front axle's lateral force from the lateral acceleration and the yaw
/// acceleration (m a_y = F_yf + F_yr, I_z r' = l_f F_yf - l_r F_yr), and its load.
pub fn front_axle(g: &Grip, a_y: Real, yaw_acceleration: Real) -> (Real, Real) {
    let l = g.l_f + g.l_r;
    ((g.mass * g.l_r * a_y + g.yaw_inertia * yaw_acceleration) / l, g.mass * GRAVITY * g.l_r / l)
}

/// N m: the aligning moment about the kingpins that the rack force carries,
/// F_r = i_li (M_KP + M_d) with M_KP = (n_c + n_p) F_yf + k_w delta, delta = i_li(x_r) x_r, and
/// the rolling tyres' torsional damping M_d = turn_damping delta' / v_x, delta' = i_li' v_r with
/// i_li' = d(i_li x)/dx = i_li0 + 3 i_li2 x_r^2 (`v_x` at least SPEED_MIN: below, nothing is read).
pub fn aligning_moment(g: &Grip, f_r: Real, x_r: Real, v_r: Real, v_x: Real) -> Real {
    let i_li = g.i_li0 + g.i_li2 * x_r * x_r;
    let steer_rate = (g.i_li0 + 3.0 * g.i_li2 * x_r * x_r) * v_r;
    let speed = if v_x.abs() > SPEED_MIN { v_x.abs() } else { SPEED_MIN };
    f_r / i_li - g.k_w * i_li * x_r - g.turn_damping * steer_rate / speed
}

/// The brush model's pneumatic trail relative to its value at zero slip, 3 u^3 / (1 + u + u^2)
/// with u = 1 - theta in [0, 1]; the utilisation there is 1 - u^3.
pub fn trail_ratio(u: Real) -> Real {
    3.0 * u * u * u / (1.0 + u + u * u)
}

/// Below this trail ratio the utilisation is 1 (its error rho / 3 at most).
const RHO_TINY: Real = 1e-24;

/// u / rho^(1/3) at the root of the brush's cubic, over s = rho^(1/3) in [0, 1]: a polynomial
/// (least squares on a Chebyshev basis, degree 4) within 9.2e-6 of it, whose coefficients in s
/// are these (from 3^(-1/3) at s = 0 to 1 at s = 1).
// The digits are the f64 tree's; the f32 tree ([`crate::single`]) rounds them.
#[allow(clippy::excessive_precision)]
const ROOT_OVER_CBRT: [Real; 5] = [0.693_355_525, 0.160_406_222, 0.110_170_886, 0.024_753_980, 0.011_322_579];

/// The share by which the iteration's start is raised above the polynomial's value, so that it
/// bounds the root from above: the polynomial's error and the cube root's (1e-6 after its Halley
/// step) with room.
const ROOT_START_MARGIN: Real = 3e-5;

/// The brush model's utilisation 1 - u^3 at the trail ratio rho (clamped to [0, 1]): u solves
/// 3 u^3 = rho (1 + u + u^2). The start: s = rho^(1/3) (the bits' estimate and one Halley step),
/// times [`ROOT_OVER_CBRT`] raised by [`ROOT_START_MARGIN`], an upper bound of u within 6e-5
/// where the residual is convex and not negative, so that two Newton steps fall monotonically to
/// the root (within 1e-15 of the utilisation over the whole range; a fixed count: the same work,
/// and bits, on every call; three divisions).
pub fn utilisation_from_trail(rho: Real) -> Real {
    let rho = if rho > 1.0 {
        1.0
    } else if rho > RHO_TINY {
        rho
    } else {
        // NaN too: no trail left.
        return 1.0;
    };
    let s = math::cbrt_estimate(rho);
    let s3 = s * s * s;
    let s = s * (s3 + 2.0 * rho) / (2.0 * s3 + rho);
    let [c0, c1, c2, c3, c4] = ROOT_OVER_CBRT;
    let mut u = s * (c0 + s * (c1 + s * (c2 + s * (c3 + s * c4)))) * (1.0 + ROOT_START_MARGIN);
    for _ in 0..2 {
        let f = 3.0 * u * u * u - rho * (1.0 + u + u * u);
        let df = 9.0 * u * u - rho * (1.0 + 2.0 * u);
        u -= f / df;
    }
    let u = if u > 0.0 { u } else { 0.0 };
    1.0 - u * u * u
}

/// The utilisation at the trail ratio rho of a tyre whose trail ratio at its force's peak is
/// `peak`: the brush's at (rho - peak) / (1 - peak), so that rho = 1 reads 0 and rho = peak 1.
pub fn utilisation(rho: Real, peak: Real) -> Real {
    utilisation_from_trail((rho - peak) / (1.0 - peak))
}

/// The trail ratios at the force's peak that a corner's readings are weighed against.
pub const PEAK_GRID: [Real; 5] = [-0.2, -0.1, 0.0, 0.1, 0.2];
/// The brush utilisations (at trail_peak 0) of the readings a corner weighs: from where mu is
/// observable to short of the peak, where the trail says least of the tyre's shape.
pub const PEAK_ETA: [Real; 2] = [0.5, 0.95];
/// Readings a corner needs before its peak counts (0.2 s of them at 1 kHz).
pub const PEAK_READINGS: Real = 10.0;
/// Every how many samples a corner's reading is weighed (the trail changes over tenths of a
/// second; a reading costs five utilisations).
pub const PEAK_EVERY: usize = 20;
/// The grid's brush value (trail ratio 0 at the peak), whose utilisation bounds the readings.
const BRUSH: usize = 2;
const _: () = assert!(PEAK_GRID[BRUSH] == 0.0);

/// A corner's evidence of the tyre's trail at its peak. While the driver steers in, each reading
/// of the trail (utilisation `PEAK_ETA`) gives mu = y / eta for each trail ratio at the peak of
/// `PEAK_GRID`; when the axle's force has fallen `PEAK_FALL` below its largest while the driver
/// still steers in, that largest was the tyre's peak, mu itself, and the trail ratio at the peak
/// is the one whose readings' mean mu is it (interpolated on the grid). The force is the lateral
/// acceleration's part m l_r a_y / l alone: the yaw acceleration's part rises and falls with
/// every steer's onset, and its fall is no tyre's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PeakTracker {
    pub y_max: Real,
    /// the readings' sums of mu per grid value, their count and the samples since the last
    pub mu_sums: [Real; 5],
    pub readings: Real,
    pub phase: Real,
    /// 1 once this corner's peak has passed: the force falls on as the driver steers further in,
    /// no second peak, until the driver stops steering in
    pub passed: Real,
    /// m/s: the rack's speed outwards (sign(x_r) v_r) through the low-pass `PEAK_STEER_TIME`
    pub outwards: Real,
}

impl PeakTracker {
    /// Whether the driver steers in at rack position `x_r` and speed `v_r` (m, m/s): the rack's
    /// speed outwards through the low-pass `PEAK_STEER_TIME` (one update per sample of `ts` s)
    /// beyond `PEAK_STEER_SPEED`.
    pub fn steering_in(&mut self, x_r: Real, v_r: Real, ts: Real) -> bool {
        let outwards = if x_r < 0.0 { -v_r } else { v_r };
        self.outwards += (ts / PEAK_STEER_TIME) * (outwards - self.outwards);
        self.outwards > PEAK_STEER_SPEED
    }

    /// One sample at |F_yf| / F_zf `y` (for the peak: `y_lateral`, its lateral acceleration's
    /// part) and trail ratio `rho` (`read`: the trail is read), the driver steering in or not;
    /// returns the trail ratio at the peak of a corner whose peak has just passed.
    pub fn step(&mut self, y: Real, y_lateral: Real, rho: Real, read: bool, steering_in: bool) -> Option<Real> {
        if !steering_in {
            // Holding the wheel (a steady corner, a jump to a slippery road) or steering back:
            // a fall of the force there is no peak of the tyre's.
            *self = PeakTracker { outwards: self.outwards, ..PeakTracker::default() };
            return None;
        }
        if self.passed != 0.0 {
            return None;
        }
        if y_lateral > self.y_max {
            self.y_max = y_lateral;
        }
        self.phase += 1.0;
        if read && self.phase >= PEAK_EVERY as Real {
            self.phase = 0.0;
            let etas = PEAK_GRID.map(|peak| utilisation(rho, peak));
            if (PEAK_ETA[0]..=PEAK_ETA[1]).contains(&etas[BRUSH]) && etas.iter().all(|eta| *eta > 0.0) {
                for (sum, eta) in self.mu_sums.iter_mut().zip(etas) {
                    *sum += y / eta;
                }
                self.readings += 1.0;
            }
        }
        if !(self.y_max >= PEAK_Y_MIN && y_lateral < (1.0 - PEAK_FALL) * self.y_max) {
            return None;
        }
        let (mu, readings, sums) = (self.y_max, self.readings, self.mu_sums);
        *self = PeakTracker { passed: 1.0, outwards: self.outwards, ..PeakTracker::default() };
        if readings < PEAK_READINGS {
            return None;
        }
        // The readings' mean mu falls with the trail ratio at the peak (a larger one reads each
        // trail as more of the grip used): the crossing with the peak's mu, held to the grid.
        let mean = |k: usize| sums[k] / readings;
        let last = PEAK_GRID.len() - 1;
        if mu >= mean(0) {
            return Some(PEAK_GRID[0]);
        }
        for k in 0..last {
            let (a, b) = (mean(k), mean(k + 1));
            if mu >= b {
                let w = if a > b { (a - mu) / (a - b) } else { 0.0 };
                return Some(PEAK_GRID[k] + w * (PEAK_GRID[k + 1] - PEAK_GRID[k]));
            }
        }
        Some(PEAK_GRID[last])
    }
}

fn clamp01(x: Real) -> Real {
    if x > 1.0 {
        1.0
    } else if x > 0.0 {
        x
    } else {
        0.0
    }
}

fn clamp(x: Real, range: [Real; 2]) -> Real {
    if x > range[1] {
        range[1]
    } else if x > range[0] {
        x
    } else {
        range[0]
    }
}

/// The trail's level (the tyre's and the caster's trail, and the estimate's gain) as the
/// intercept a of m = a y + b y |y| by least squares with forgetting (weight `w`, memory
/// trail_memory of such samples): trail_scale = a / (n_c + n_p0).
pub fn learn_trail_level(g: &Grip, s: &mut GripState, y: Real, m: Real, w: Real) {
    let q = y * if y < 0.0 { -y } else { y };
    let keep = 1.0 - w * g.trail_rate;
    let new = [y * y, y * q, q * q, m * y, m * q];
    for (sum, x) in s.fit.iter_mut().zip(new) {
        *sum = keep * *sum + w * x;
    }
    let [syy, syq, sqq, smy, smq] = s.fit;
    let det = syy * sqq - syq * syq;
    if det > 0.0 {
        let a = (sqq * smy - syq * smq) / det;
        s.trail_scale = clamp(a / (g.n_c + g.n_p0), TRAIL_SCALE_RANGE);
    }
}

/// One sample: the filters, the trail, the utilisation and mu.
pub fn step(g: &Grip, s: &mut GripState, u: &GripInputs) {
    if !g.on {
        return;
    }
    // The rack force and angle when the bus's signals were measured: slots x stride samples ago.
    let fresh = aligning_moment(g, u.f_r, u.x_r, u.v_r, u.v_x);
    // N m: beyond any steering's aligning moment (the estimate's checks let no such force out).
    const MOMENT_MAX: Real = 1e5;
    let valid = u.valid && fresh.abs() <= MOMENT_MAX;
    let moment = if valid { fresh } else { s.ring[(s.head + DELAY_MAX - 1) % DELAY_MAX] };
    if s.phase == 0 {
        s.ring[s.head] = moment;
        s.head = (s.head + 1) % DELAY_MAX;
    }
    s.phase = if s.phase + 1 >= g.stride { 0 } else { s.phase + 1 };
    let delayed = s.ring[(s.head + 2 * DELAY_MAX - 1 - g.slots) % DELAY_MAX];
    let bus = u.v_x.abs() <= BUS_RANGE[0] && u.a_y.abs() <= BUS_RANGE[1] && u.omega_z.abs() <= BUS_RANGE[2];
    if bus {
        s.a_y.step(u.a_y, g.omega, g.ts);
        s.yaw.step(u.omega_z, g.omega, g.ts);
    }
    s.moment.step(delayed, g.omega, g.ts);

    let (f_yf, f_zf) = front_axle(g, s.a_y.x, s.yaw.rate);
    s.f_yf = f_yf;
    let moving = bus && u.v_x >= SPEED_MIN && valid;
    let y = if moving { (f_yf / f_zf).abs() } else { 0.0 };
    // How far the trail can be read: nothing below Y_MIN, fully from twice that, and not while
    // the force changes fast (its rate from a_y's: the yaw jerk is left out). The lateral
    // acceleration's part of y is m l_r a_y / l over m g l_r / l: a_y / g.
    let y_rate = (s.a_y.rate * (1.0 / GRAVITY)).abs();
    let rate_share = y_rate / (RATE_MAX * y);
    let steady = clamp01(2.0 - 2.0 * rate_share);
    // Unloading (|a_y| falling) mu is read from the trail only while the force changes
    // UNLOADING_RATE times slower: the aligning moment and F_yf_est part most there (measured on
    // the sine with dwell: mu_est fell to 0.30 on mu 0.5 through the force's reversal).
    let unloading = s.a_y.rate * s.a_y.x < 0.0;
    let unloaded = if unloading { clamp01(2.0 - 2.0 * rate_share * (1.0 / UNLOADING_RATE)) } else { 1.0 };
    let seen = if moving { clamp01((y - Y_MIN) / Y_MIN) * steady } else { 0.0 };
    let learnable =
        if moving && y < TRAIL_LEARN_Y[1] { clamp01((y - TRAIL_LEARN_Y[0]) / TRAIL_LEARN_Y[0]) * steady } else { 0.0 };
    let trail = if learnable > 0.0 || seen > 0.0 { s.moment.x / f_yf } else { g.n_c + g.n_p0 };
    s.trail = trail;
    let rho = (trail / s.trail_scale - g.n_c) / g.n_p0;
    let steering_in = s.peak.steering_in(u.x_r, u.v_r, g.ts);
    let y_lateral = if moving { (s.a_y.x * (1.0 / GRAVITY)).abs() } else { 0.0 };
    if let Some(at_peak) = s.peak.step(y, y_lateral, rho, seen > 0.0 && moving, steering_in && moving) {
        if g.learn_peak {
            s.trail_peak = clamp(s.trail_peak + PEAK_GAIN * (at_peak - s.trail_peak), TRAIL_PEAK_RANGE);
        }
    }
    let eta_trail = utilisation(rho, s.trail_peak);
    let observable = seen
        * unloaded
        * clamp01((y - MU_READ_Y[0]) / (MU_READ_Y[1] - MU_READ_Y[0]))
        * clamp01((eta_trail - ETA_OBSERVABLE[0]) / (ETA_OBSERVABLE[1] - ETA_OBSERVABLE[0]));
    s.confidence = observable;
    if observable > 0.0 {
        let mu_seen = y / eta_trail;
        s.mu += observable * (g.ts / MU_TIME) * (mu_seen - s.mu);
    }
    // The friction used is friction available.
    s.mu = clamp(if y > s.mu { y } else { s.mu }, MU_RANGE);
    if learnable > 0.0 && g.trail_rate > 0.0 {
        learn_trail_level(g, s, f_yf / f_zf, s.moment.x / f_zf, learnable);
    }
    let eta_mu = y / s.mu;
    s.utilisation = clamp01(seen * eta_trail + (1.0 - seen) * eta_mu);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn design() -> Grip {
        crate::design::grip(&crate::GripParams::NOMINAL, 1e-3, 8.6).unwrap()
    }

    #[test]
    fn the_trail_inverts_to_the_brush_models_utilisation() {
        // Over the whole slip range: theta in [0, 1] gives eta = 1 - (1 - theta)^3 and the trail
        // ratio; its inversion returns eta within 1e-9.
        for k in 0..=1000 {
            let theta = k as f64 / 1000.0;
            let u = 1.0 - theta;
            let eta = 1.0 - u * u * u;
            // The ratio as Fiala writes it.
            let rho = u * u * u / (1.0 - theta + theta * theta / 3.0);
            assert!((rho - trail_ratio(u)).abs() < 1e-12, "{theta}");
            assert!((utilisation_from_trail(rho) - eta).abs() < 1e-9, "{theta}: {}", utilisation_from_trail(rho));
        }
        assert_eq!(utilisation_from_trail(f64::NAN), 1.0);
        assert_eq!(utilisation_from_trail(2.0), 0.0);
        assert_eq!(utilisation_from_trail(-1.0), 1.0);
    }

    #[test]
    fn the_inversion_holds_over_every_decade_of_the_trail_ratio() {
        // Against bisection on the brush's trail ratio (monotone in u): from 1e-24 (below it
        // the utilisation is 1) to 1, within 1e-15 of the utilisation; the start of the Newton
        // steps is an upper bound, or two steps would not get there from the polynomial's 1e-5.
        for k in 0..=24_000 {
            let rho = if k == 24_000 { 1.0 } else { 10f64.powf(-24.0 + k as f64 / 1000.0) };
            let (mut lo, mut hi) = (0.0f64, 1.0f64);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                if trail_ratio(mid) > rho {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let eta = 1.0 - lo * lo * lo;
            assert!(
                (utilisation_from_trail(rho) - eta).abs() < 1e-15,
                "rho {rho:e}: {} against {eta}",
                utilisation_from_trail(rho)
            );
        }
        assert_eq!(utilisation_from_trail(1e-25), 1.0);
    }

    #[test]
    fn the_front_axle_force_balances_force_and_yaw_moment() {
        let g = design();
        // A steady corner: no yaw acceleration, the axles share m a_y in proportion l_r : l_f.
        let (f, fz) = front_axle(&g, 4.0, 0.0);
        assert!((f - 1550.0 * 4.0 * 1.41 / 2.81).abs() < 1e-9);
        assert!((fz - 1550.0 * 9.81 * 1.41 / 2.81).abs() < 1e-9);
        // A yaw acceleration that the front axle drives: F_yf l_f - F_yr l_r = I_z r'.
        let (f, _) = front_axle(&g, 0.0, 2.0);
        let rear = -f;
        assert!((f * 1.40 - rear * 1.41 - 2500.0 * 2.0).abs() < 1e-9);
        assert!(f > 0.0);
    }

    #[test]
    fn a_steady_corner_on_the_brush_tyre_gives_its_utilisation_and_mu() {
        // The rack force that a brush tyre on mu 0.6 makes at 70 % utilisation, steady: the
        // estimate converges to both.
        let g = design();
        let mu = 0.6;
        let eta: f64 = 0.7;
        let u = (1.0 - eta).cbrt();
        let (_, fz) = front_axle(&g, 0.0, 0.0);
        let f_yf = eta * mu * fz;
        let a_y = f_yf * (g.l_f + g.l_r) / (g.mass * g.l_r);
        let x_r = 0.01;
        let moment = (g.n_c + g.n_p0 * trail_ratio(u)) * f_yf + g.k_w * (g.i_li0 + g.i_li2 * x_r * x_r) * x_r;
        let f_r = moment * (g.i_li0 + g.i_li2 * x_r * x_r);
        let mut s = GripState::new(&g);
        let inputs = GripInputs { f_r, x_r, v_r: 0.0, valid: true, v_x: 20.0, a_y, omega_z: 0.3 };
        for _ in 0..3000 {
            step(&g, &mut s, &inputs);
        }
        assert!((s.utilisation - eta).abs() < 1e-6, "{}", s.utilisation);
        assert!((s.mu - mu).abs() < 1e-6, "{}", s.mu);
        assert_eq!(s.confidence, 1.0);
        // Standing still nothing is observable and mu is kept.
        let still = GripInputs { v_x: 0.0, ..inputs };
        step(&g, &mut s, &still);
        assert_eq!((s.confidence, s.utilisation), (0.0, 0.0));
        assert!((s.mu - mu).abs() < 1e-6);
    }

    #[test]
    fn the_tyres_damping_while_steering_is_not_read_as_trail() {
        // The corner of the test above while the wheels turn at 0.2 rad/s: the rolling tyres'
        // damping adds turn_damping delta' / v_x (18 N m at 20 m/s, a fifth of the aligning
        // moment) to the rack force. Subtracted, the utilisation and mu are the steady corner's;
        // left in (turn_damping 0), the trail looks longer and mu reads far too high.
        let mu = 0.6;
        let eta: f64 = 0.7;
        let u = (1.0 - eta).cbrt();
        let x_r = 0.01;
        let v_x = 20.0;
        let read = |turn_damping: f64| {
            let params = crate::GripParams { turn_damping, ..crate::GripParams::NOMINAL };
            let g = crate::design::grip(&params, 1e-3, 8.6).unwrap();
            let (_, fz) = front_axle(&g, 0.0, 0.0);
            let f_yf = eta * mu * fz;
            let a_y = f_yf * (g.l_f + g.l_r) / (g.mass * g.l_r);
            let i_li = g.i_li0 + g.i_li2 * x_r * x_r;
            let steer_rate = 0.2;
            let v_r = steer_rate / (g.i_li0 + 3.0 * g.i_li2 * x_r * x_r);
            let damping = crate::GripParams::NOMINAL.turn_damping * steer_rate / v_x;
            let moment = (g.n_c + g.n_p0 * trail_ratio(u)) * f_yf + g.k_w * i_li * x_r + damping;
            let inputs = GripInputs { f_r: moment * i_li, x_r, v_r, valid: true, v_x, a_y, omega_z: 0.3 };
            let mut s = GripState::new(&g);
            for _ in 0..3000 {
                step(&g, &mut s, &inputs);
            }
            (s.utilisation, s.mu)
        };
        let (utilisation, mu_est) = read(crate::GripParams::NOMINAL.turn_damping);
        assert!((utilisation - eta).abs() < 1e-6 && (mu_est - mu).abs() < 1e-6, "{utilisation} {mu_est}");
        let (utilisation, mu_est) = read(0.0);
        assert!(utilisation < eta - 0.1 && mu_est > mu + 0.1, "{utilisation} {mu_est}");
    }

    #[test]
    fn the_trail_level_is_learned_on_any_road_at_low_lateral_force() {
        // A trail 20 % above nominal, the brush tyre on mu 1.0 and on mu 0.4, the lateral force
        // swept slowly over |y| < 0.15: the learned level is the true one within 2 %, though
        // the trail falls three times as fast with y on mu 0.4 (the fit's slope, not its level).
        let g = design();
        let (_, fz) = front_axle(&g, 0.0, 0.0);
        for mu in [1.0, 0.4] {
            let mut s = GripState::new(&g);
            for k in 0..40_000 {
                let t = k as f64 * 1e-3;
                let y = 0.14 * (0.5 * t).sin();
                let u = (1.0 - y.abs() / mu).cbrt();
                let f_yf = y * fz;
                let moment = 1.2 * (g.n_c + g.n_p0 * trail_ratio(u)) * f_yf;
                let a_y = f_yf * (g.l_f + g.l_r) / (g.mass * g.l_r);
                let inputs =
                    GripInputs { f_r: moment * g.i_li0, x_r: 0.0, v_r: 0.0, valid: true, v_x: 20.0, a_y, omega_z: 0.0 };
                step(&g, &mut s, &inputs);
            }
            assert!((s.trail_scale - 1.2).abs() < 0.024, "mu {mu}: {}", s.trail_scale);
        }
    }

    #[test]
    fn the_delay_line_holds_the_bus_latency_at_any_sample_period() {
        // 25 ms at 1 ms: 25 slots of one sample; at 0.25 ms and 0.1 ms the ring holds every
        // second and fourth sample. A moment step reaches the filter's input that many samples
        // later, within one stride.
        for (ts, stride) in [(1e-3, 1), (2.5e-4, 2), (1e-4, 4)] {
            let g = crate::design::grip(&crate::GripParams::NOMINAL, ts, 8.6).unwrap();
            assert_eq!(g.stride, stride, "{ts}");
            let delay = (0.025 / ts).round() as usize;
            assert!((g.slots * g.stride).abs_diff(delay) < g.stride, "{ts}: {} x {}", g.slots, g.stride);
            let mut s = GripState::new(&g);
            let mut first = None;
            for k in 0..2 * delay {
                let inputs = GripInputs { f_r: if k >= 3 { 860.0 } else { 0.0 }, valid: true, ..Default::default() };
                step(&g, &mut s, &inputs);
                if first.is_none() && s.moment.rate != 0.0 {
                    first = Some(k);
                }
            }
            let seen = first.unwrap() - 3;
            assert!(seen.abs_diff(delay) <= g.stride, "{ts}: seen after {seen} samples, delay {delay}");
        }
    }

    /// A ramp steer past the force's peak on a tyre whose trail ratio at utilisation eta is
    /// `peak` + (1 - `peak`) times the brush's: eta = sin(1.3 atan(s)) / 1 over the slip measure s,
    /// which grows with the rack's travel (the force peaks at s = tan(pi / 2.6), then falls), the
    /// trail after the peak falling on below `peak`. The bus's a_y is `grip_delay` late, as in a
    /// car. Without `turn_in` the wheel is held at a slip short of the peak (utilisation 0.85)
    /// while mu falls from `mu` to `mu_end`. Returns the state after `seconds` and mu_est's worst
    /// error in a steady corner at 75 % on the same tyre afterwards (on `mu`).
    fn ramp_past_the_peak(
        g: &Grip,
        start: GripState,
        peak: f64,
        (mu, mu_end): (f64, f64),
        seconds: f64,
        turn_in: bool,
    ) -> (GripState, f64) {
        let (_, fz) = front_axle(g, 0.0, 0.0);
        let v_x = 20.0;
        let s_peak = (core::f64::consts::PI / 2.6).tan();
        let eta_at = |s: f64| (1.3 * s.atan()).sin();
        let rho_at = |s: f64| {
            if s <= s_peak {
                let u = (1.0 - eta_at(s)).max(0.0).cbrt();
                peak + (1.0 - peak) * trail_ratio(u)
            } else {
                peak - 0.5 * (s - s_peak)
            }
        };
        // The rack at 2 mm/s steering in: s = x_r / 4 mm (the peak at x_r = 11 mm, 3.5 % below it
        // at 25 mm).
        let v_r = if turn_in { 2e-3 } else { 0.0 };
        let x_at = |t: f64| 1e-3 + v_r * t;
        let slip = |t: f64| if turn_in { x_at(t) / 4e-3 } else { 1.0 };
        let inputs = |t: f64| {
            let x_r = x_at(t);
            let (s_now, s_bus) = (slip(t), slip((t - 0.025).max(0.0)));
            let mu_at = |t: f64| if seconds > 0.0 { mu + (mu_end - mu) * t / seconds } else { mu };
            let f_yf = eta_at(s_now) * mu_at(t) * fz;
            let i_li = g.i_li0 + g.i_li2 * x_r * x_r;
            let steer_rate = (g.i_li0 + 3.0 * g.i_li2 * x_r * x_r) * v_r;
            let moment =
                (g.n_c + g.n_p0 * rho_at(s_now)) * f_yf + g.k_w * i_li * x_r + g.turn_damping * steer_rate / v_x;
            let a_y = eta_at(s_bus) * mu_at((t - 0.025).max(0.0)) * fz * (g.l_f + g.l_r) / (g.mass * g.l_r);
            // The yaw rate held: its rate would add to F_yf_est what the tyre does not carry here.
            GripInputs { f_r: moment * i_li, x_r, v_r, valid: true, v_x, a_y, omega_z: 0.3 }
        };
        let mut st = start;
        // Straight ahead before the ramp (the wheel back at the centre: the corner before is over).
        let ahead = GripInputs { f_r: 0.0, x_r: 0.0, v_r: 0.0, valid: true, v_x, a_y: 0.0, omega_z: 0.0 };
        for _ in 0..500 {
            step(g, &mut st, &ahead);
        }
        for k in 0..(seconds * 1e3) as usize {
            step(g, &mut st, &inputs(k as f64 * 1e-3));
        }
        // A steady corner at 75 % on the same tyre.
        let s75 = ((0.75f64).asin() / 1.3).tan();
        let (f_yf, x_r) = (0.75 * mu * fz, 4e-3 * s75);
        let i_li = g.i_li0 + g.i_li2 * x_r * x_r;
        let moment = (g.n_c + g.n_p0 * rho_at(s75)) * f_yf + g.k_w * i_li * x_r;
        let a_y = f_yf * (g.l_f + g.l_r) / (g.mass * g.l_r);
        let corner = GripInputs { f_r: moment * i_li, x_r, v_r: 0.0, valid: true, v_x, a_y, omega_z: 0.3 };
        let mut c = st;
        let mut worst: f64 = 0.0;
        for k in 0..3000 {
            step(g, &mut c, &corner);
            if k >= 1000 {
                worst = worst.max((c.mu - mu).abs());
            }
        }
        (st, worst)
    }

    #[test]
    fn the_trail_at_the_force_peak_is_learned_past_the_peak_and_then_reads_mu_right() {
        // A tyre whose trail is 0.1 of its level at the force's peak (or -0.1): the brush's curve
        // (0 there) reads mu in a steady corner at 75 % about 0.05 off on mu 0.8; after one ramp
        // past the peak (on another road, mu 0.5) the learned trail ratio is the tyre's and mu
        // reads right. The trail's level is known (not learned: this tyre's trail is no brush's at
        // low utilisation either, and the level's fit would take some of that).
        let g = crate::design::grip(&crate::GripParams { trail_memory: 0.0, ..crate::GripParams::NOMINAL }, 1e-3, 8.6)
            .unwrap();
        for peak in [0.1, -0.1] {
            let (_, before) = ramp_past_the_peak(&g, GripState::new(&g), peak, (0.8, 0.8), 0.0, true);
            assert!(before > 0.04, "{peak}: the brush's curve reads mu {before} off");
            let (learned, _) = ramp_past_the_peak(&g, GripState::new(&g), peak, (0.5, 0.5), 12.0, true);
            assert!(
                (learned.trail_peak - peak / 2.0).abs() < 0.015,
                "{peak}: one peak moves the start half way: {}",
                learned.trail_peak
            );
            let mut known = learned;
            for _ in 0..4 {
                known = ramp_past_the_peak(&g, known, peak, (0.5, 0.5), 12.0, true).0;
            }
            let (_, after) = ramp_past_the_peak(&g, known, peak, (0.8, 0.8), 0.0, true);
            assert!((known.trail_peak - peak).abs() < 0.03, "{peak}: {}", known.trail_peak);
            assert!(after < 0.025 && after < before / 2.0, "{peak}: mu {after} off after learning ({before} before)");
        }
        // Not learned where learn_trail_peak is off.
        let off =
            crate::design::grip(&crate::GripParams { learn_trail_peak: 0.0, ..crate::GripParams::NOMINAL }, 1e-3, 8.6)
                .unwrap();
        let (kept, _) = ramp_past_the_peak(&off, GripState::new(&off), 0.1, (0.5, 0.5), 12.0, true);
        assert_eq!(kept.trail_peak, 0.0);
    }

    #[test]
    fn a_force_that_falls_while_the_wheel_is_held_is_no_peak() {
        // Holding the wheel in a corner at 85 % while the road gets slippery (mu 0.8 -> 0.4, as
        // in the mu jump): the force falls by half, the trail is read all along, but the driver
        // does not steer in: nothing is learned.
        let g = design();
        let (held, _) = ramp_past_the_peak(&g, GripState::new(&g), 0.1, (0.8, 0.4), 12.0, false);
        assert_eq!(held.trail_peak, 0.0);
    }

    #[test]
    fn the_state_saves_and_loads_word_for_word() {
        let g = design();
        let mut s = GripState::new(&g);
        let inputs = GripInputs { f_r: 900.0, x_r: 0.004, v_r: 0.01, valid: true, v_x: 20.0, a_y: 3.0, omega_z: 0.2 };
        for _ in 0..100 {
            step(&g, &mut s, &inputs);
        }
        let mut words = std::vec::Vec::new();
        s.save(&mut words);
        assert_eq!(words.len(), WORDS);
        let back = GripState::load(&words).unwrap();
        let mut again = std::vec::Vec::new();
        back.save(&mut again);
        assert_eq!(words, again);
        assert!(GripState::load(&words[1..]).is_none());
        words[DELAY_MAX] = 64.0;
        assert!(GripState::load(&words).is_none());
    }
}
