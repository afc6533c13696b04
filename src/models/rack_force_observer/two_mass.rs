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
//! F_r''     = w                                               (rate state)
//! ```
//!
//! State [x_m, v_m, x, v, F_r, F_r']; measurements phi_ro = i_APA x_m, omega_ro = i_APA v_m.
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
//! friction is wrong by (theta_true - theta), the estimate carries (theta_true - theta)
//! F_f,nom(v), the friction of rack and rotor side at the rack's estimated speed. F_nom flips
//! sign at every reversal of the rack while F_r is smooth there, so after a high-pass (corner
//! `adapt_high_pass`) the estimate's part that correlates with F_nom is friction error. A
//! normalised gradient law drives that correlation to zero:
//! theta += rate T_s HP(F_nom) HP(F_est) / P, with P the running mean of HP(F_nom)^2 (1 s).
//! Sliding alone (F_nom constant) leaves theta unchanged: the reversals carry the information.

use nalgebra::{SMatrix, SVector};

use crate::models::friction::Friction;
use crate::numerics::dare::{filter_gain, solve_filter_dare};

pub const N: usize = 6;
/// Inputs of the discretised model: motor torque, T_sen, rack friction force, rotor-side
/// friction torque.
pub const INPUTS: usize = 4;
pub type State = SVector<f64, N>;
type Ad = SMatrix<f64, N, N>;
type Bd = SMatrix<f64, N, INPUTS>;
type Gain = SMatrix<f64, N, 2>;

/// Slopes of the rack friction (N s/m) at which the model is tabulated: 0 and 21 values from
/// 1e2 to 1e7, evenly spaced in log.
pub const SLOPES: usize = 22;

pub fn slope_grid() -> [f64; SLOPES] {
    let mut s = [0.0; SLOPES];
    for (k, v) in s.iter_mut().enumerate().skip(1) {
        *v = 10f64.powf(2.0 + 5.0 * (k - 1) as f64 / (SLOPES - 2) as f64);
    }
    s
}

/// The physical parameters of the 2-mass model (the plant's names and units).
#[derive(Clone, Copy, Debug)]
pub struct Physical {
    pub i_apa: f64,
    pub i_pi: f64,
    pub i_be: f64,
    /// M_m and m_2 (kg, rack coordinates)
    pub rotor_mass: f64,
    pub rack_mass: f64,
    /// c_s (N/m), b_s (N s/m)
    pub stiffness: f64,
    pub damping: f64,
    pub rack: Friction,
    pub nut: Friction,
    pub rotor: Friction,
}

/// Process-noise standard deviations per sample (x_m, v_m, x, v in m and m/s at the rack, F_r in
/// N, F_r' in N/s) and measurement noise (rad, rad/s).
#[derive(Clone, Copy, Debug)]
pub struct Weights {
    pub process: [f64; N],
    pub measurement: [f64; 2],
}

/// The tabulated design.
#[derive(Clone, Debug)]
pub struct TwoMass {
    pub phys: Physical,
    log_slopes: [f64; SLOPES],
    ad: Box<[Ad; SLOPES]>,
    bd: Box<[Bd; SLOPES]>,
    gain: Box<[Gain; SLOPES]>,
    c: SMatrix<f64, 2, N>,
    pub adapt: Option<Adaptation>,
}

#[derive(Clone, Copy, Debug)]
pub struct Adaptation {
    /// Adaptation rate (1/s).
    pub rate: f64,
    /// High-pass corner (Hz) and the sample period (s).
    pub high_pass: f64,
    pub ts: f64,
    pub min: f64,
    pub max: f64,
}

/// Observer state between samples.
#[derive(Clone, Copy, Debug, Default)]
pub struct Estimate {
    /// Prediction for the next sample.
    pub x: State,
    /// The adaptation's filters: last F_nom and F_est, their high-passed values, and the running
    /// power of HP(F_nom).
    pub adapt: [f64; 5],
    /// Friction scale theta.
    pub scale: f64,
    /// The rack friction force and rotor-side friction torque of the last sample.
    pub rack_friction: f64,
    pub rotor_friction: f64,
    /// 1 once the adaptation's filters have started.
    pub reversals: f64,
}

/// The continuous model of the module doc at a rack-friction slope s: (A, B).
fn continuous(p: &Physical, slope: f64) -> (Ad, Bd) {
    let (mm, m2, c, b) = (p.rotor_mass, p.rack_mass, p.stiffness, p.damping);
    let mut a = Ad::zeros();
    a[(0, 1)] = 1.0;
    a[(2, 3)] = 1.0;
    a[(1, 0)] = -c / mm;
    a[(1, 1)] = -b / mm;
    a[(1, 2)] = c / mm;
    a[(1, 3)] = b / mm;
    a[(3, 0)] = c / m2;
    a[(3, 1)] = b / m2;
    a[(3, 2)] = -c / m2;
    a[(3, 3)] = -(b + slope) / m2;
    a[(3, 4)] = -1.0 / m2;
    a[(4, 5)] = 1.0;
    let mut bm = Bd::zeros();
    bm[(1, 0)] = p.i_apa / mm;
    bm[(1, 3)] = -p.i_apa / mm;
    bm[(3, 1)] = p.i_pi / m2;
    bm[(3, 2)] = -1.0 / m2;
    (a, bm)
}

/// Zero-order-hold discretisation over ts by the exponential of the augmented matrix.
fn discretise(a: &Ad, b: &Bd, ts: f64) -> (Ad, Bd) {
    let mut m = SMatrix::<f64, { N + INPUTS }, { N + INPUTS }>::zeros();
    m.fixed_view_mut::<N, N>(0, 0).copy_from(&(a * ts));
    m.fixed_view_mut::<N, INPUTS>(0, N).copy_from(&(b * ts));
    let e = m.exp();
    (e.fixed_view::<N, N>(0, 0).into_owned(), e.fixed_view::<N, INPUTS>(0, N).into_owned())
}

impl TwoMass {
    pub fn design(p: Physical, ts: f64, w: &Weights, adapt: Option<Adaptation>) -> Result<TwoMass, String> {
        let grid = slope_grid();
        let mut c = SMatrix::<f64, 2, N>::zeros();
        c[(0, 0)] = p.i_apa;
        c[(1, 1)] = p.i_apa;
        let q = SMatrix::<f64, N, N>::from_diagonal(&SVector::from_fn(|i, _| w.process[i] * w.process[i]));
        let r = SMatrix::<f64, 2, 2>::new(w.measurement[0].powi(2), 0.0, 0.0, w.measurement[1].powi(2));
        let mut ad = Box::new([Ad::zeros(); SLOPES]);
        let mut bd = Box::new([Bd::zeros(); SLOPES]);
        let mut gain = Box::new([Gain::zeros(); SLOPES]);
        for (k, s) in grid.iter().enumerate() {
            let (a, b) = continuous(&p, *s);
            let (a_d, b_d) = discretise(&a, &b, ts);
            let pr = solve_filter_dare(&a_d, &c, &q, &r)
                .map_err(|e| format!("at a rack friction slope of {s:.3e} N s/m: {e}"))?;
            gain[k] = filter_gain(&c, &r, &pr).ok_or("C P C' + R is singular")?;
            ad[k] = a_d;
            bd[k] = b_d;
        }
        let ok = ad.iter().all(|m| m.iter().all(|x| x.is_finite()))
            && bd.iter().all(|m| m.iter().all(|x| x.is_finite()))
            && gain.iter().all(|m| m.iter().all(|x| x.is_finite()));
        if !ok {
            return Err("the 2-mass design is not finite for these parameters and weights".into());
        }
        Ok(TwoMass { phys: p, log_slopes: grid.map(f64::ln_1p), ad, bd, gain, c, adapt })
    }

    /// The sliding (slope 0) gain and the poles of the predictor A_d - A_d L C there, for the
    /// calculated parameters.
    pub fn sliding_gain(&self) -> Gain {
        self.gain[0]
    }

    pub fn sliding_poles(&self, ts: f64) -> [f64; N] {
        let m = self.ad[0] - self.ad[0] * self.gain[0] * self.c;
        let mut f = [0.0; N];
        for (k, z) in m.complex_eigenvalues().iter().enumerate() {
            f[k] = (z.norm().max(f64::MIN_POSITIVE).ln().powi(2) + z.arg().powi(2)).sqrt()
                / (2.0 * std::f64::consts::PI * ts);
        }
        f.sort_by(|a, b| a.total_cmp(b));
        f
    }

    /// Index and weight of a slope in the table (linear in log(1 + s)).
    fn locate(&self, slope: f64) -> (usize, f64) {
        let z = slope.max(0.0).ln_1p();
        let mut k = 0;
        while k + 2 < SLOPES && self.log_slopes[k + 1] < z {
            k += 1;
        }
        let w = ((z - self.log_slopes[k]) / (self.log_slopes[k + 1] - self.log_slopes[k])).clamp(0.0, 1.0);
        (k, w)
    }

    fn scaled(f: &Friction, scale: f64) -> Friction {
        Friction { coulomb: f.coulomb * scale, stiction: f.stiction * scale, ..*f }
    }

    /// The rack friction's slope beyond its viscous part at speed v (N s/m).
    fn rack_slope(&self, rack: &Friction, v: f64) -> f64 {
        rack.eval(v).1 - rack.viscous
    }

    /// Friction of the rotor side at the rotor speed: the rotor's and the nut's (at omega /
    /// i_be, referred to the rotor), N m.
    fn rotor_side_friction(&self, scale: f64, omega: f64) -> f64 {
        let p = &self.phys;
        Self::scaled(&p.rotor, scale).eval(omega).0 + Self::scaled(&p.nut, scale).eval(omega / p.i_be).0 / p.i_be
    }

    /// The unscaled friction of rack and rotor side at a rack speed, as a force at the rack (N):
    /// the regressor of the adaptation.
    fn nominal_friction(&self, v: f64) -> f64 {
        self.phys.rack.eval(v).0 + self.rotor_side_friction(1.0, v * self.phys.i_apa) * self.phys.i_apa
    }

    pub fn initial(&self, phi: f64, omega: f64) -> Estimate {
        let mut x = State::zeros();
        x[0] = phi / self.phys.i_apa;
        x[2] = x[0];
        x[1] = omega / self.phys.i_apa;
        x[3] = x[1];
        Estimate { x, scale: 1.0, ..Default::default() }
    }

    /// One sample: measurement update with y = (phi_ro, omega_ro) at the gain of the predicted
    /// rack speed, friction at the filtered speeds, time update with the motor torque t_m and
    /// T_sen. Returns the filtered state.
    pub fn sample(&self, e: &mut Estimate, y: [f64; 2], t_m: f64, t_sen: f64) -> State {
        let rack = Self::scaled(&self.phys.rack, e.scale);
        let (k, w) = self.locate(self.rack_slope(&rack, e.x[3]));
        let gain = self.gain[k] * (1.0 - w) + self.gain[k + 1] * w;
        let innovation = nalgebra::Vector2::new(y[0], y[1]) - self.c * e.x;
        let xf = e.x + gain * innovation;
        let v0 = xf[3];
        let (force, slope) = rack.eval(v0);
        let s = (slope - rack.viscous).max(0.0);
        let (k, w) = self.locate(s);
        let ad = self.ad[k] * (1.0 - w) + self.ad[k + 1] * w;
        let bd = self.bd[k] * (1.0 - w) + self.bd[k + 1] * w;
        // F_f,r(v) = (force - s v0) + s v: the slope is in A_d, the rest an input held over the sample.
        let held_rack = force - s * v0;
        let rotor = self.rotor_side_friction(e.scale, xf[1] * self.phys.i_apa);
        let u = SVector::<f64, INPUTS>::new(t_m, t_sen, held_rack, rotor);
        e.x = ad * xf + bd * u;
        e.rack_friction = force;
        e.rotor_friction = rotor;
        if let Some(a) = &self.adapt {
            self.adapt_at_reversal(e, a, &xf);
        }
        xf
    }

    fn adapt_at_reversal(&self, e: &mut Estimate, a: &Adaptation, xf: &State) {
        let [f_nom_last, f_est_last, hp_nom, hp_est, power] = e.adapt;
        let f_nom = self.nominal_friction(xf[3]);
        let f_est = xf[4];
        let alpha = 1.0 / (1.0 + 2.0 * std::f64::consts::PI * a.high_pass * a.ts);
        let (hp_nom, hp_est) = if e.reversals == 0.0 {
            (0.0, 0.0) // the first sample only starts the filters
        } else {
            (alpha * (hp_nom + f_nom - f_nom_last), alpha * (hp_est + f_est - f_est_last))
        };
        let power = power + (a.ts / 1.0) * (hp_nom * hp_nom - power);
        if power > 1.0 {
            e.scale = (e.scale + a.rate * a.ts * hp_nom * hp_est / power).clamp(a.min, a.max);
        }
        e.adapt = [f_nom, f_est, hp_nom, hp_est, power];
        e.reversals = 1.0;
    }
}

impl Estimate {
    pub const WORDS: usize = N + 5 + 4;

    pub fn save(&self, out: &mut Vec<f64>) {
        out.extend(self.x.iter());
        out.extend(self.adapt);
        out.extend([self.scale, self.rack_friction, self.rotor_friction, self.reversals]);
    }

    pub fn load(words: &[f64]) -> Result<Estimate, String> {
        if words.len() != Self::WORDS || !words.iter().all(|x| x.is_finite()) {
            return Err(format!("2-mass observer state: {} words, expected {} finite ones", words.len(), Self::WORDS));
        }
        Ok(Estimate {
            x: State::from_column_slice(&words[..N]),
            adapt: [words[N], words[N + 1], words[N + 2], words[N + 3], words[N + 4]],
            scale: words[N + 5],
            rack_friction: words[N + 6],
            rotor_friction: words[N + 7],
            reversals: words[N + 8],
        })
    }
}
