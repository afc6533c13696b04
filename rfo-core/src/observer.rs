//! The observer as one object: its design from [`Params`] (the checks, the gains) and the
//! per-sample step of both observers with the plausibility checks. The FMU and an ECU call the
//! same functions; the FMU adds its time grid, its log and its variables.
//!
//! Per sample (period T_s, an ECU task):
//! 1. T_1m = T_em + (i_pi / i_APA) T_sen (eq. 7);
//! 2. friction compensation (sec. 3.2): T_f_est = T_f,1m(dz(omega_ro)), the 1-mass friction law
//!    (eq. 4 without the viscous part) at the measured speed behind a dead zone, and
//!    T_1m,c = T_1m - T_f_est. Sign convention: T_f_est has the sign of the speed, as a friction
//!    torque; subtracting it cancels the friction in eq. 9b (the paper's eq. 9a adds it with the
//!    opposite sign convention);
//! 3. the linear disturbance observer (sec. 3.3, eq. 10-15) on J_1m omega' = T_1m,c - b_1m omega
//!    - F_r / i_APA with F_r' = 0, discretised exactly, gain by LQE from the weights;
//!
//! or, with `observer_model` 2, the extended observer of [`two_mass`] (and [`learn`]).
//!
//! The T_em input is the torque the ECU commands; the motor delivers it after its dead time and
//! lag (eq. 2e). Unlike the paper, which neglects the motor dynamics, the observer applies the
//! same dead time (in whole samples) and lag to its input, with the plant's parameter names
//! `T_t` and `tau_em`; 0 for both gives the paper's observer.

use core::borrow::Borrow;

use nalgebra::Vector3;

use crate::error::{Error, Kind, Rule};
use crate::friction::Friction;
use crate::ldo::{Ldo, OneMass, Sensors, Weights};
use crate::learn::{self, Vehicle};
use crate::math;
use crate::monitor::{self, Event, Filter, Limits, Monitor, MonitorState};
use crate::motor::{self, MotorPath};
use crate::params::{Params, P};
use crate::two_mass::{self, Tables, TwoMass};

/// The start parameters of the learned coefficients, in learn.rs's order.
pub const LEARNED_START: [P; learn::K] = [
    P::friction_scale_start,
    P::load_k_x_start,
    P::load_k_x3_start,
    P::load_k_ay_start,
    P::load_k_yaw_start,
    P::load_b_start,
    P::load_k_r_start,
];

/// Parameters after checking, and what is derived from them.
#[derive(Clone, Debug)]
pub struct Design<T: Borrow<Tables> = Tables> {
    pub one_mass: OneMass,
    /// i_pi / i_APA (eq. 7)
    pub sensor_ratio: f64,
    pub friction: Friction,
    pub compensate: bool,
    pub dead_zone: f64,
    pub ts: f64,
    pub ldo: Ldo,
    pub motor: MotorPath,
    /// The plausibility checks.
    pub monitor: Monitor,
    /// The extended observer's design, in use with observer_model = 2 ([`Design::extended`]);
    /// designed in place, its 17 kB of tables never on the stack.
    two: TwoMass<T>,
    extended_on: bool,
}

/// The observer's state between samples.
#[derive(Clone, Debug, Default)]
pub struct Estimate {
    /// Prediction [phi_ro, omega_ro, F_r] for the next sample (the paper's observer).
    pub x: Vector3<f64>,
    pub t_f: f64,
    /// The torque path's delay line and lag state.
    pub motor: motor::MotorState,
    /// The extended observer's state (observer_model = 2).
    pub two: two_mass::Estimate,
    /// The plausibility checks' state, and the last sample's normalised innovation squared.
    pub mon: MonitorState,
    pub nis: f64,
}

/// One sample's signals: the ECU's [T_em, T_sen, phi_ro, omega_ro] and the vehicle bus.
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs {
    pub t_em: f64,
    pub t_sen: f64,
    pub phi_ro: f64,
    pub omega_ro: f64,
    pub vehicle: Vehicle,
}

impl Inputs {
    pub fn steering(&self) -> [f64; 4] {
        [self.t_em, self.t_sen, self.phi_ro, self.omega_ro]
    }
}

/// What the observer tells after a sample (the FMU's outputs of the same names).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// N: the estimate; held at its last valid value while the checks say not valid.
    pub f_r_est: f64,
    pub phi_ro_est: f64,
    pub omega_ro_est: f64,
    /// N m: the friction torque removed, at the rotor.
    pub t_f_est: f64,
    pub x_r_est: f64,
    pub v_r_est: f64,
    /// N: the rack friction of the extended observer (the paper's: T_f_est at the rack).
    pub f_f_est: f64,
    /// The friction scale in use, then the load model's coefficients (learn.rs's order).
    pub learned: [f64; learn::K],
    pub f_r_load: f64,
    pub learn_updates: f64,
    pub load_share: f64,
    pub learn_confidence: f64,
    pub estimate_valid: bool,
    pub fault_code: u32,
    pub nis: f64,
}

/// The standard dead zone: zero inside +-width, shifted by the width outside.
pub fn dead_zone(w: f64, width: f64) -> f64 {
    if w > width {
        w - width
    } else if w < -width {
        w + width
    } else {
        0.0
    }
}

/// Refuses the first of `ps` that breaks `rule` (NaN breaks both), with its name.
fn check(v: &Params, ps: &[P], rule: Rule) -> Result<(), Error> {
    let broken = |x: f64| match rule {
        Rule::Positive => !(x > 0.0),
        Rule::NonNegative => !(x >= 0.0),
    };
    match ps.iter().find(|&&p| broken(v.get(p))) {
        Some(&p) => Err(Error::new(Kind::Parameter { name: p.name(), value: v.get(p), rule })),
        None => Ok(()),
    }
}

fn static_not_below_coulomb(v: &Params, pairs: &[(P, P)]) -> Result<(), Error> {
    match pairs.iter().find(|(s, c)| v.get(*s) < v.get(*c)) {
        Some(&(s, c)) => Err(Error::new(Kind::StaticBelowCoulomb {
            stiction: s.name(),
            stiction_value: v.get(s),
            coulomb: c.name(),
            coulomb_value: v.get(c),
        })),
        None => Ok(()),
    }
}

impl Design {
    /// Checks the parameters and designs the observer they ask for (the gains by LQE).
    pub fn new(v: &Params) -> Result<Design, Error> {
        let mut d = Design::empty();
        d.configure(v)?;
        Ok(d)
    }

    /// A design of zeros, for [`Design::configure`] in place.
    pub fn empty() -> Design {
        Design::empty_with(Tables::zeros())
    }

    /// [`Design::new`] in place. On an error the design is not usable (configure it again).
    pub fn configure(&mut self, v: &Params) -> Result<(), Error> {
        self.configure_with::<true>(v, |two, spec, ts| two.design_into(spec, ts))
    }
}

impl<T: Borrow<Tables>> Design<T> {
    /// The extended observer's design for `v` in place, around the gain tables this design holds
    /// (computed beforehand on the host, kept in an ECU's flash): every check and the small
    /// parts, not the tables, nor the paper's observer (whose gain this design leaves zero: a
    /// program that uses only this links neither design). The tables must be those of `v`
    /// ([`Tables::design_into`]); the C API checks that by a hash of the parameters.
    pub fn configure_around_tables(&mut self, v: &Params) -> Result<(), Error> {
        if v.observer_model != 2.0 {
            self.extended_on = false;
            return Err(
                "gain tables are the extended observer's (observer_model 2); design the paper's observer on the target"
                    .into(),
            );
        }
        self.configure_with::<false>(v, |two, spec, _| {
            two.set_parts(spec);
            Ok(())
        })
    }

    /// A design of zeros around `tables`, for [`Design::configure_around_tables`] in place.
    pub fn empty_with(tables: T) -> Design<T> {
        Design {
            one_mass: OneMass::default(),
            sensor_ratio: 0.0,
            friction: Friction::default(),
            compensate: false,
            dead_zone: 0.0,
            ts: 0.0,
            ldo: Ldo::default(),
            motor: MotorPath::default(),
            monitor: Monitor::default(),
            two: TwoMass::with_tables(tables),
            extended_on: false,
        }
    }

    /// The extended observer, with observer_model = 2.
    pub fn extended(&self) -> Option<&TwoMass<T>> {
        self.extended_on.then_some(&self.two)
    }

    /// The checks and the design, `fill` completing the extended observer's; the paper's
    /// observer's gain (by LQE) with `PAPER` only.
    fn configure_with<const PAPER: bool>(
        &mut self,
        v: &Params,
        fill: impl FnOnce(&mut TwoMass<T>, &two_mass::Spec, f64) -> Result<(), Error>,
    ) -> Result<(), Error> {
        self.extended_on = false;
        let positive = [
            P::m_r,
            P::J_wh,
            P::i_li0,
            P::J_ba,
            P::i_sc,
            P::J_ro,
            P::i_be,
            P::i_pi,
            P::omega_s_1m,
            P::omega_96_1m,
            P::T_s,
            P::sigma_w_phi,
            P::sigma_w_omega,
            P::sigma_w_F,
            P::sigma_v_phi,
            P::sigma_v_omega,
        ];
        check(v, &positive, Rule::Positive)?;
        check(v, &[P::T_c_1m, P::T_s_1m, P::b_1m, P::omega_dz, P::tau_em, P::T_t], Rule::NonNegative)?;
        static_not_below_coulomb(v, &[(P::T_s_1m, P::T_c_1m)])?;
        let i_apa = v.i_be * v.i_sc; // eq. 1g
        let inertia = v.m_r / (i_apa * i_apa) + math::sq(v.i_li0 / i_apa) * v.J_wh + v.J_ro + v.J_ba / math::sq(v.i_be); // eq. 8a
        if !(inertia.is_finite() && i_apa.is_finite() && (v.i_pi / i_apa).is_finite()) {
            return Err(Error::new(Kind::FarOutOfRange { inertia, i_apa }));
        }
        let one_mass = OneMass { inertia, damping: v.b_1m, i_apa };
        let sensors = if v.angle_only != 0.0 { Sensors::AngleOnly } else { Sensors::AngleAndSpeed };
        let weights = Weights {
            process: Vector3::new(v.sigma_w_phi, v.sigma_w_omega, v.sigma_w_F),
            measurement: [v.sigma_v_phi, v.sigma_v_omega],
        };
        let ts = v.T_s;
        if !(1e-6..=1.0).contains(&ts) {
            return Err(Error::new(Kind::SamplePeriod(ts)));
        }
        let ldo = if PAPER {
            Ldo::design(&one_mass, ts, &weights, sensors).map_err(|e| e.context("LQE gain"))?
        } else {
            Ldo::default()
        };
        if !(ldo.gain.iter().chain(ldo.ad.iter()).chain(ldo.bd.iter()).all(|x| x.is_finite())) {
            return Err("the LQE design is not finite for these parameters and weights".into());
        }
        let motor = MotorPath::new(v.T_t, v.tau_em, ts)?;
        let model = v.observer_model;
        if model != 1.0 && model != 2.0 {
            return Err(Error::new(Kind::ObserverModel(model)));
        }
        if model == 2.0 {
            extended_spec(v, i_apa, ts)
                .and_then(|spec| fill(&mut self.two, &spec, ts))
                .map_err(|e| e.context("extended observer (observer_model 2)"))?;
        }
        let monitor = monitor_design(v, ts)?;
        self.one_mass = one_mass;
        self.sensor_ratio = v.i_pi / i_apa;
        self.friction = Friction {
            coulomb: v.T_c_1m,
            stiction: v.T_s_1m,
            stribeck_speed: v.omega_s_1m,
            speed_96: v.omega_96_1m,
            viscous: 0.0,
        };
        self.compensate = v.friction_compensation != 0.0;
        self.dead_zone = v.omega_dz;
        self.ts = ts;
        self.ldo = ldo;
        self.motor = motor;
        self.monitor = monitor;
        self.extended_on = model == 2.0;
        Ok(())
    }

    /// The state at the first sample: the estimate starts at the measured angle and speed (zero
    /// where they are not finite).
    pub fn initial(&self, phi: f64, omega: f64) -> Estimate {
        let (phi, omega) = if phi.is_finite() && omega.is_finite() { (phi, omega) } else { (0.0, 0.0) };
        Estimate {
            x: Vector3::new(phi, omega, 0.0),
            motor: self.motor.initial(),
            two: self.extended().map(|t| t.initial(phi, omega)).unwrap_or_default(),
            ..Default::default()
        }
    }

    /// The input checks of a new set of inputs (see [`monitor`]), `sample` its sample's index:
    /// once per set, with the first sample that sees it.
    pub fn check_inputs(&self, est: &mut Estimate, inputs: &Inputs, sample: u64) -> u32 {
        self.monitor.inputs(&mut est.mon, inputs.steering(), sample)
    }

    /// One sample with the inputs' check result `code_in`: the innovation check, the verdict,
    /// then the filter (held, run, settling or restarted). Returns the monitor's event, if any.
    pub fn sample(&self, est: &mut Estimate, inputs: &Inputs, code_in: u32) -> Option<Event> {
        let [t_em, t_sen, phi, omega] = inputs.steering();
        let t_motor = self.motor.sample(&mut est.motor, if t_em.is_finite() { t_em } else { est.mon.last_t_em });
        let y = [phi, omega];
        let mut code = code_in;
        let nis = |est: &Estimate| match self.extended() {
            Some(t) => t.nis(&est.two, y),
            None => self.ldo.nis(&est.x, y),
        };
        if code == 0 && est.mon.valid() {
            est.nis = nis(est);
            code |= self.monitor.innovation(&mut est.mon, est.nis);
        }
        let estimate = if self.extended().is_some() { est.two.x[4] } else { est.x[2] };
        let verdict = self.monitor.step(&mut est.mon, code, estimate);
        let learn = match verdict.filter {
            Filter::Hold => None,
            Filter::Run => Some(true),
            Filter::Settle => {
                est.nis = nis(est);
                Some(false)
            }
            Filter::Restart => {
                match self.extended() {
                    Some(t) => t.restart(&mut est.two, phi, omega, est.mon.held),
                    None => est.x = Vector3::new(phi, omega, est.mon.held),
                }
                Some(false)
            }
        };
        if let Some(learn) = learn {
            match self.extended() {
                Some(t) => {
                    t.sample(&mut est.two, y, t_motor, t_sen, learn, &inputs.vehicle);
                }
                None => {
                    // The compensation at this sample's measured speed (eq. 9a).
                    est.t_f =
                        if self.compensate { self.friction.eval(dead_zone(omega, self.dead_zone)).0 } else { 0.0 };
                    let t_1m = t_motor + self.sensor_ratio * t_sen; // eq. 7
                    self.ldo.sample(&mut est.x, y, t_1m - est.t_f);
                }
            }
        }
        verdict.event
    }

    /// Whether the filter's state is finite (a non-finite one is the host's error).
    pub fn finite(&self, est: &Estimate) -> bool {
        match self.extended() {
            Some(_) => est.two.x.iter().all(|x| x.is_finite()),
            None => est.x.iter().all(|x| x.is_finite()),
        }
    }

    pub fn outputs(&self, est: &Estimate) -> Outputs {
        let i_apa = self.one_mass.i_apa;
        let mut o = Outputs::default();
        if let Some(t) = self.extended() {
            let e = &est.two;
            o.phi_ro_est = e.x[0] * i_apa;
            o.omega_ro_est = e.x[1] * i_apa;
            o.f_r_est = e.x[4];
            o.t_f_est = e.rotor_friction + e.rack_friction / i_apa;
            o.x_r_est = e.x[2];
            o.v_r_est = e.x[3];
            o.f_f_est = e.rack_friction;
            let l = &e.learned;
            o.learned = core::array::from_fn(|i| l.c[i]);
            // The friction scale in use, not the fit's own.
            o.learned[learn::FRICTION] = e.scale;
            o.f_r_load = e.load;
            o.learn_updates = l.updates;
            o.load_share = e.load_share;
            o.learn_confidence = t.learning.as_ref().map_or(0.0, |p| l.confidence(&p.design));
        } else {
            o.phi_ro_est = est.x[0];
            o.omega_ro_est = est.x[1];
            o.f_r_est = est.x[2];
            o.t_f_est = est.t_f;
            o.x_r_est = est.x[0] / i_apa;
            o.v_r_est = est.x[1] / i_apa;
            o.f_f_est = est.t_f * i_apa;
            o.learned[learn::FRICTION] = 1.0;
        }
        let m = &est.mon;
        if !m.valid() {
            o.f_r_est = m.held;
        }
        o.estimate_valid = m.valid();
        o.fault_code = if m.valid() { 0 } else { m.episode };
        o.nis = est.nis;
        o
    }
}

/// The plausibility checks' limits from their parameters (see [`monitor`]).
fn monitor_design(v: &Params, ts: f64) -> Result<Monitor, Error> {
    let limits = [
        P::T_em_range,
        P::T_sen_range,
        P::omega_ro_range,
        P::consistency_bound,
        P::T_sen_rate_max,
        P::T_sen_noise_max,
        P::frozen_time,
        P::nis_max,
        P::nis_mean_max,
        P::recovery_time,
        P::fault_decay,
    ];
    check(v, &limits, Rule::NonNegative)?;
    let samples = |t: f64| math::round(t / ts).max(1.0).min(u32::MAX as f64) as u32;
    let decay = v.fault_decay;
    Ok(Monitor {
        limits: Limits {
            on: v.fault_detection != 0.0,
            t_em_range: v.T_em_range,
            t_sen_range: v.T_sen_range,
            omega_range: v.omega_ro_range,
            consistency: v.consistency_bound,
            t_sen_rate: v.T_sen_rate_max,
            t_sen_noise: v.T_sen_noise_max,
            frozen: v.frozen_time,
            nis_max: v.nis_max,
            nis_mean_max: v.nis_mean_max,
            recovery: samples(v.recovery_time),
            settle: samples(monitor::SETTLE_TIME),
            decay: if decay > 0.0 { math::exp(-ts / decay) } else { 0.0 },
        },
        ts,
    })
}

fn friction_of(v: &Params, [c, s, vs, v96, b]: [P; 5]) -> Friction {
    Friction {
        coulomb: v.get(c),
        stiction: v.get(s),
        stribeck_speed: v.get(vs),
        speed_96: v.get(v96),
        viscous: v.get(b),
    }
}

/// What the extended observer is designed from, checked, from the plant-named parameters (see
/// [`two_mass`]).
fn extended_spec(v: &Params, i_apa: f64, ts: f64) -> Result<two_mass::Spec, Error> {
    let positive = [
        P::c_sc,
        P::c_be,
        P::v_s_r,
        P::v_96_r,
        P::omega_s_ba,
        P::omega_96_ba,
        P::omega_s_ro,
        P::omega_96_ro,
        P::sigma_w_xm,
        P::sigma_w_vm,
        P::sigma_w_xr,
        P::sigma_w_vr,
        P::sigma_w_Fr,
        P::sigma_w_dFr,
        P::sigma_v_omega_2,
        P::sigma_v_phi_2,
        P::adapt_window,
    ];
    check(v, &positive, Rule::Positive)?;
    let non_negative = [
        P::b_sc,
        P::b_be,
        P::F_c_r,
        P::F_s_r,
        P::b_r,
        P::T_c_ba,
        P::T_s_ba,
        P::b_ba,
        P::T_c_ro,
        P::T_s_ro,
        P::b_ro,
        P::adapt_gain,
        P::beta_Fr,
        P::beta_dFr,
        P::sigma_v_stick,
        P::learn_settle,
    ];
    check(v, &non_negative, Rule::NonNegative)?;
    check(
        v,
        &[P::learn_memory, P::learn_residual, P::sigma_v_load, P::learn_filter, P::learn_balance_time, P::learn_speed],
        Rule::Positive,
    )?;
    static_not_below_coulomb(v, &[(P::F_s_r, P::F_c_r), (P::T_s_ba, P::T_c_ba), (P::T_s_ro, P::T_c_ro)])?;
    let (i_sc, i_be) = (v.i_sc, v.i_be);
    // Ball screw and belt in series, at the rack; dampers weighted by each spring's compliance share.
    let c_belt = v.c_be * i_sc * i_sc;
    let stiffness = 1.0 / (1.0 / v.c_sc + 1.0 / c_belt);
    let damping = v.b_sc * math::sq(stiffness / v.c_sc) + v.b_be * i_sc * i_sc * math::sq(stiffness / c_belt);
    let phys = two_mass::Physical {
        i_apa,
        i_pi: v.i_pi,
        i_be,
        rotor_mass: (v.J_ro + v.J_ba / (i_be * i_be)) * i_apa * i_apa,
        rack_mass: v.m_r + math::sq(v.i_li0) * v.J_wh,
        stiffness,
        damping,
        rack: friction_of(v, [P::F_c_r, P::F_s_r, P::v_s_r, P::v_96_r, P::b_r]),
        nut: friction_of(v, [P::T_c_ba, P::T_s_ba, P::omega_s_ba, P::omega_96_ba, P::b_ba]),
        rotor: friction_of(v, [P::T_c_ro, P::T_s_ro, P::omega_s_ro, P::omega_96_ro, P::b_ro]),
    };
    if ![phys.rotor_mass, phys.rack_mass, phys.stiffness, phys.damping].iter().all(|x| x.is_finite()) {
        return Err(
            "the parameters make the 2-mass model's masses or stiffness non-finite; some value is far out of range"
                .into(),
        );
    }
    let weights = two_mass::Weights {
        process: [v.sigma_w_xm, v.sigma_w_vm, v.sigma_w_xr, v.sigma_w_vr, v.sigma_w_Fr, v.sigma_w_dFr],
        measurement: [v.sigma_v_phi_2, v.sigma_v_omega_2],
        decay: [v.beta_Fr, v.beta_dFr],
        stick_speed: v.sigma_v_stick,
    };
    let samples = |t: f64| math::round(t / ts).max(1.0) as usize;
    let learning = v.learn_gear != 0.0;
    let adapt = (v.adapt_friction != 0.0 && !learning).then(|| two_mass::Adaptation {
        gain: v.adapt_gain,
        window: samples(v.adapt_window),
        settle: samples(0.02),
        max_gap: samples(0.1),
        min: 0.2,
        max: 5.0,
        // Measured on the bench and car sweeps (issue 11): 1.5 % of the friction's jump keeps
        // the fast force sweep's reversals out and the torque sweep's in.
        max_residual: 0.015,
        max_step: 0.5,
    });
    let learning = learning.then(|| {
        let design = learn::Learning {
            friction_level: phys.nominal_friction(4.0 * phys.rack.speed_96),
            settle: math::round(v.learn_settle / ts),
            walk: ts / v.learn_memory,
            residual: v.learn_residual,
            smoothing: (ts / learn::CONFIDENCE_TIME).min(1.0),
            filter: 1.0 - math::exp(-ts / v.learn_filter),
            ts,
            min_updates: 500.0,
            min_confidence: v.learn_confidence_min,
            sliding_speed: v.learn_speed,
            balance: (ts / v.learn_balance_time).min(1.0),
        };
        let start = learn::Coefficients::from(LEARNED_START.map(|p| v.get(p)));
        (design, start, v.sigma_v_load)
    });
    Ok(two_mass::Spec { phys, weights, adapt, learning })
}

/// An observer with its state, for a host that samples it every T_s (an ECU task): the inputs
/// are checked at every sample.
#[derive(Clone, Debug)]
pub struct Observer<T: Borrow<Tables> = Tables> {
    pub design: Design<T>,
    pub est: Estimate,
    next: u64,
    started: bool,
}

impl Observer {
    pub fn new(params: &Params) -> Result<Observer, Error> {
        let mut o = Observer::empty();
        o.configure(params)?;
        Ok(o)
    }

    /// An observer of zeros, for [`Observer::configure`] in place (an ECU's static storage).
    pub fn empty() -> Observer {
        Observer { design: Design::empty(), est: Estimate::default(), next: 0, started: false }
    }

    /// Designs the observer in place and resets its state; on an error it is not usable until
    /// configured again.
    pub fn configure(&mut self, params: &Params) -> Result<(), Error> {
        self.design.configure(params)?;
        self.reset();
        Ok(())
    }
}

impl<T: Borrow<Tables>> Observer<T> {
    /// An observer of zeros around `tables`, for [`Observer::configure_around_tables`] in place
    /// (an ECU's static storage: nothing of the observer is a value on the stack then).
    pub fn empty_with(tables: T) -> Observer<T> {
        Observer { design: Design::empty_with(tables), est: Estimate::default(), next: 0, started: false }
    }

    /// The observer for `params` in place, around the tables it holds
    /// ([`Design::configure_around_tables`]), its state reset.
    pub fn configure_around_tables(&mut self, params: &Params) -> Result<(), Error> {
        self.design.configure_around_tables(params)?;
        self.reset();
        Ok(())
    }

    fn reset(&mut self) {
        self.est = self.design.initial(0.0, 0.0);
        self.next = 0;
        self.started = false;
    }

    /// One sample: the checks, the filter, the outputs; the first sample starts the estimate at
    /// its measured angle and speed.
    pub fn step(&mut self, inputs: &Inputs) -> (Outputs, Option<Event>) {
        if !self.started {
            self.started = true;
            self.est = self.design.initial(inputs.phi_ro, inputs.omega_ro);
        }
        let code = self.design.check_inputs(&mut self.est, inputs, self.next);
        let event = self.design.sample(&mut self.est, inputs, code);
        self.next += 1;
        (self.design.outputs(&self.est), event)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dead_zone_shifts_outside_and_zeroes_inside() {
        assert_eq!(dead_zone(0.05, 0.1), 0.0);
        assert_eq!(dead_zone(-0.1, 0.1), 0.0);
        assert!((dead_zone(0.3, 0.1) - 0.2).abs() < 1e-15);
        assert!((dead_zone(-0.3, 0.1) + 0.2).abs() < 1e-15);
    }

    #[test]
    fn a_bad_parameter_is_refused_with_its_name() {
        let mut p = Params::NOMINAL;
        p.c_sc = -1.0;
        let e = Design::new(&p).unwrap_err();
        assert_eq!(std::format!("{e}"), "extended observer (observer_model 2): parameter c_sc = -1 must be positive");
        p = Params::NOMINAL;
        p.T_s = f64::NAN;
        assert!(std::format!("{}", Design::new(&p).unwrap_err()).starts_with("parameter T_s = NaN must be positive"));
    }

    #[test]
    fn the_observer_object_steps_both_observers() {
        for model in [1.0, 2.0] {
            let mut p = Params::NOMINAL;
            p.observer_model = model;
            let mut o = Observer::new(&p).unwrap();
            let mut last = Outputs::default();
            for k in 0..2000 {
                let t = k as f64 * 1e-3;
                let omega = 30.0 * (7.0 * t).sin();
                let inputs = Inputs {
                    t_em: 0.3 * (9.0 * t).sin(),
                    t_sen: 1.5 * (3.0 * t).cos(),
                    phi_ro: -30.0 / 7.0 * (7.0 * t).cos(),
                    omega_ro: omega,
                    vehicle: Default::default(),
                };
                let (out, event) = o.step(&inputs);
                assert!(event.is_none(), "model {model}, sample {k}: {event:?}");
                last = out;
            }
            assert!(last.estimate_valid && last.f_r_est.is_finite() && last.f_r_est.abs() > 1.0, "{last:?}");
        }
    }
}
