//! RackForceObserver: the rack force estimator of sec. 3 of the seed paper.
//!
//! Per sample (period T_s, an ECU task):
//! 1. T_1m = T_em + (i_pi / i_APA) T_sen (eq. 7);
//! 2. friction compensation (sec. 3.2): T_f_est = T_f,1m(dz(omega_ro)), the 1-mass friction law
//!    (eq. 4 without the viscous part) at the measured speed behind a dead zone, and
//!    T_1m,c = T_1m - T_f_est. Sign convention: T_f_est has the sign of the speed, as a friction
//!    torque; subtracting it cancels the friction in eq. 9b (the paper's eq. 9a adds it with the
//!    opposite sign convention);
//! 3. the linear disturbance observer (sec. 3.3, eq. 10-15) on J_1m omega' = T_1m,c - b_1m omega
//!    - F_r / i_APA with F_r' = 0, discretised exactly, gain by LQE from the weights.
//!
//! The T_em input is the torque the ECU commands; the motor delivers it after its dead time and
//! lag (eq. 2e). Unlike the paper, which neglects the motor dynamics, the observer applies the
//! same dead time (in whole samples) and lag to its input, with the plant's parameter names
//! `T_t` and `tau_em`; 0 for both gives the paper's observer.
//!
//! * [`variables`]: the variable table; [`ldo`]: discretisation, gain, update;
//!   [`motor`]: the torque path.

// NaN-aware checks: `!(x > 0.0)` also refuses NaN, which `x <= 0.0` would let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod ldo;
pub mod learn;
pub mod monitor;
pub mod motor;
pub mod two_mass;
pub mod variables;

use nalgebra::Vector3;

use crate::fmi::{Model, ModelInfo, Values};
use crate::models::friction::Friction;
use ldo::{Ldo, OneMass, Sensors, Weights};
use monitor::{Event, Filter, Limits, Monitor, MonitorState};
use motor::MotorPath;
use two_mass::TwoMass;
use variables::{V, VARIABLES};

pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "RackForceObserver",
    model_name: "RackForceObserver",
    guid: "{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2002}",
    description: "Rack force observer for rack-assist EPS: friction compensation with dead zone and a linear disturbance observer on the 1-mass model, gain by LQE (Fankem, Weiskircher, Mueller, sec. 3)",
    variables: VARIABLES,
    log_categories: &[],
    default_experiment: (0.0, 10.0, 1e-6, 1e-3),
    create: || Box::new(RackForceObserver::default()),
    model_exchange: None,
    non_finite_inputs: &[V::T_em as u32, V::T_sen as u32, V::phi_ro as u32, V::omega_ro as u32],
};

/// The learned coefficients in learn.rs's order: the parameter a run starts from and the output
/// that reports it (carry the one over into the other).
const LEARNED: [(V, V); learn::K] = [
    (V::friction_scale_start, V::friction_scale),
    (V::load_k_x_start, V::load_k_x),
    (V::load_k_x3_start, V::load_k_x3),
    (V::load_k_ay_start, V::load_k_ay),
    (V::load_k_yaw_start, V::load_k_yaw),
    (V::load_b_start, V::load_b),
    (V::load_k_r_start, V::load_k_r),
];

/// Most samples one fmi2DoStep processes (a communication step of 1e8 T_s is an error).
const MAX_SAMPLES_PER_STEP: f64 = 1e8;

/// Parameters after checking, and what is derived from them.
#[derive(Clone, Debug)]
struct Design {
    one_mass: OneMass,
    /// i_pi / i_APA (eq. 7)
    sensor_ratio: f64,
    friction: Friction,
    compensate: bool,
    dead_zone: f64,
    ts: f64,
    ldo: Ldo,
    motor: MotorPath,
    /// observer_model = 2
    extended: Option<TwoMass>,
    /// The plausibility checks.
    monitor: Monitor,
}

/// Events of one step for the log, with the sample's time and inputs (T_em, T_sen, phi_ro,
/// omega_ro); a step with more than fit keeps the first ones and counts the rest.
#[derive(Clone, Copy, Debug, Default)]
struct Pending {
    events: [Option<(Event, f64, [f64; 4])>; 4],
    dropped: u32,
}

impl Pending {
    fn push(&mut self, event: Event, t: f64, inputs: [f64; 4]) {
        match self.events.iter_mut().find(|e| e.is_none()) {
            Some(slot) => *slot = Some((event, t, inputs)),
            None => self.dropped += 1,
        }
    }
}

/// Observer state between samples.
#[derive(Clone, Debug, Default)]
struct Estimate {
    /// Prediction [phi_ro, omega_ro, F_r] for the next sample.
    x: Vector3<f64>,
    t_f: f64,
    /// The torque path's delay line and lag state.
    motor: motor::MotorState,
    /// The extended observer's state (observer_model = 2).
    two: two_mass::Estimate,
    /// Time of sample 0 and the index of the next sample.
    t0: f64,
    next: u64,
    started: bool,
    /// The plausibility checks' state, and the last sample's normalised innovation squared.
    mon: MonitorState,
    nis: f64,
    /// What the log has not been told yet (empty between steps: not part of the FMU state).
    pending: Pending,
}

#[derive(Default)]
pub struct RackForceObserver {
    design: Option<Design>,
    est: Estimate,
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

/// Refuses the first of `vrs` that is not positive (NaN included), with its name.
fn positive_parameters(v: &Values, vrs: &[V]) -> Result<(), String> {
    match vrs.iter().find(|&&vr| !(v.get(vr) > 0.0)) {
        Some(&vr) => Err(format!("parameter {vr:?} = {} must be positive", v.get(vr))),
        None => Ok(()),
    }
}

/// Refuses the first of `vrs` that is negative (or NaN), with its name.
fn non_negative_parameters(v: &Values, vrs: &[V]) -> Result<(), String> {
    match vrs.iter().find(|&&vr| !(v.get(vr) >= 0.0)) {
        Some(&vr) => Err(format!("parameter {vr:?} = {} must not be negative", v.get(vr))),
        None => Ok(()),
    }
}

fn design(v: &Values) -> Result<Design, String> {
    let positive = [
        V::m_r,
        V::J_wh,
        V::i_li0,
        V::J_ba,
        V::i_sc,
        V::J_ro,
        V::i_be,
        V::i_pi,
        V::omega_s_1m,
        V::omega_96_1m,
        V::T_s,
        V::sigma_w_phi,
        V::sigma_w_omega,
        V::sigma_w_F,
        V::sigma_v_phi,
        V::sigma_v_omega,
    ];
    positive_parameters(v, &positive)?;
    non_negative_parameters(v, &[V::T_c_1m, V::T_s_1m, V::b_1m, V::omega_dz, V::tau_em, V::T_t])?;
    if v.get(V::T_s_1m) < v.get(V::T_c_1m) {
        return Err(format!(
            "static friction T_s_1m = {} is below the Coulomb friction T_c_1m = {}",
            v.get(V::T_s_1m),
            v.get(V::T_c_1m)
        ));
    }
    let i_apa = v.get(V::i_be) * v.get(V::i_sc); // eq. 1g
    let inertia = v.get(V::m_r) / (i_apa * i_apa)
        + (v.get(V::i_li0) / i_apa).powi(2) * v.get(V::J_wh)
        + v.get(V::J_ro)
        + v.get(V::J_ba) / v.get(V::i_be).powi(2); // eq. 8a
    if !(inertia.is_finite() && i_apa.is_finite() && (v.get(V::i_pi) / i_apa).is_finite()) {
        return Err(format!(
            "the parameters make J_1m = {inertia} kg m^2, i_APA = {i_apa} rad/m; some value is far out of range"
        ));
    }
    let one_mass = OneMass { inertia, damping: v.get(V::b_1m), i_apa };
    let sensors = if v.get(V::angle_only) != 0.0 { Sensors::AngleOnly } else { Sensors::AngleAndSpeed };
    let weights = Weights {
        process: Vector3::new(v.get(V::sigma_w_phi), v.get(V::sigma_w_omega), v.get(V::sigma_w_F)),
        measurement: [v.get(V::sigma_v_phi), v.get(V::sigma_v_omega)],
    };
    let ts = v.get(V::T_s);
    if !(1e-6..=1.0).contains(&ts) {
        return Err(format!("parameter T_s = {ts} s must lie in [1e-6, 1] s"));
    }
    let ldo = Ldo::design(&one_mass, ts, &weights, sensors).map_err(|e| format!("LQE gain: {e}"))?;
    if !(ldo.gain.iter().chain(ldo.ad.iter()).chain(ldo.bd.iter()).all(|x| x.is_finite())) {
        return Err("the LQE design is not finite for these parameters and weights".into());
    }
    let motor = MotorPath::new(v.get(V::T_t), v.get(V::tau_em), ts)?;
    let model = v.get(V::observer_model);
    if model != 1.0 && model != 2.0 {
        return Err(format!("parameter observer_model = {model} must be 1 (the paper's) or 2 (extended)"));
    }
    let extended = if model == 2.0 { Some(extended_design(v, i_apa, ts)?) } else { None };
    let monitor = monitor_design(v, ts)?;
    Ok(Design {
        one_mass,
        sensor_ratio: v.get(V::i_pi) / i_apa,
        friction: Friction {
            coulomb: v.get(V::T_c_1m),
            stiction: v.get(V::T_s_1m),
            stribeck_speed: v.get(V::omega_s_1m),
            speed_96: v.get(V::omega_96_1m),
            viscous: 0.0,
        },
        compensate: v.get(V::friction_compensation) != 0.0,
        dead_zone: v.get(V::omega_dz),
        ts,
        ldo,
        motor,
        extended,
        monitor,
    })
}

/// The plausibility checks' limits from their parameters (see [`monitor`]).
fn monitor_design(v: &Values, ts: f64) -> Result<Monitor, String> {
    let limits = [
        V::T_em_range,
        V::T_sen_range,
        V::omega_ro_range,
        V::consistency_bound,
        V::T_sen_rate_max,
        V::T_sen_noise_max,
        V::frozen_time,
        V::nis_max,
        V::nis_mean_max,
        V::recovery_time,
        V::fault_decay,
    ];
    non_negative_parameters(v, &limits)?;
    let samples = |t: f64| (t / ts).round().max(1.0).min(u32::MAX as f64) as u32;
    let decay = v.get(V::fault_decay);
    Ok(Monitor {
        limits: Limits {
            on: v.get(V::fault_detection) != 0.0,
            t_em_range: v.get(V::T_em_range),
            t_sen_range: v.get(V::T_sen_range),
            omega_range: v.get(V::omega_ro_range),
            consistency: v.get(V::consistency_bound),
            t_sen_rate: v.get(V::T_sen_rate_max),
            t_sen_noise: v.get(V::T_sen_noise_max),
            frozen: v.get(V::frozen_time),
            nis_max: v.get(V::nis_max),
            nis_mean_max: v.get(V::nis_mean_max),
            recovery: samples(v.get(V::recovery_time)),
            settle: samples(monitor::SETTLE_TIME),
            decay: if decay > 0.0 { (-ts / decay).exp() } else { 0.0 },
        },
        ts,
    })
}

/// The extended observer's design from the plant-named parameters (see [`two_mass`]).
fn extended_design(v: &Values, i_apa: f64, ts: f64) -> Result<TwoMass, String> {
    let positive = [
        V::c_sc,
        V::c_be,
        V::v_s_r,
        V::v_96_r,
        V::omega_s_ba,
        V::omega_96_ba,
        V::omega_s_ro,
        V::omega_96_ro,
        V::sigma_w_xm,
        V::sigma_w_vm,
        V::sigma_w_xr,
        V::sigma_w_vr,
        V::sigma_w_Fr,
        V::sigma_w_dFr,
        V::sigma_v_omega_2,
        V::sigma_v_phi_2,
        V::adapt_window,
    ];
    positive_parameters(v, &positive)?;
    let non_negative = [
        V::b_sc,
        V::b_be,
        V::F_c_r,
        V::F_s_r,
        V::b_r,
        V::T_c_ba,
        V::T_s_ba,
        V::b_ba,
        V::T_c_ro,
        V::T_s_ro,
        V::b_ro,
        V::adapt_gain,
        V::beta_Fr,
        V::beta_dFr,
        V::sigma_v_stick,
        V::learn_settle,
    ];
    non_negative_parameters(v, &non_negative)?;
    positive_parameters(
        v,
        &[V::learn_memory, V::learn_residual, V::sigma_v_load, V::learn_filter, V::learn_balance_time, V::learn_speed],
    )?;
    for (s, c) in [(V::F_s_r, V::F_c_r), (V::T_s_ba, V::T_c_ba), (V::T_s_ro, V::T_c_ro)] {
        if v.get(s) < v.get(c) {
            return Err(format!(
                "static friction {s:?} = {} is below the Coulomb friction {c:?} = {}",
                v.get(s),
                v.get(c)
            ));
        }
    }
    let friction = |c, s, vs, v96, b| Friction::from_values(v, [c, s, vs, v96, b]);
    let (i_sc, i_be) = (v.get(V::i_sc), v.get(V::i_be));
    // Ball screw and belt in series, at the rack; dampers weighted by each spring's compliance share.
    let c_belt = v.get(V::c_be) * i_sc * i_sc;
    let stiffness = 1.0 / (1.0 / v.get(V::c_sc) + 1.0 / c_belt);
    let damping = v.get(V::b_sc) * (stiffness / v.get(V::c_sc)).powi(2)
        + v.get(V::b_be) * i_sc * i_sc * (stiffness / c_belt).powi(2);
    let phys = two_mass::Physical {
        i_apa,
        i_pi: v.get(V::i_pi),
        i_be,
        rotor_mass: (v.get(V::J_ro) + v.get(V::J_ba) / (i_be * i_be)) * i_apa * i_apa,
        rack_mass: v.get(V::m_r) + v.get(V::i_li0).powi(2) * v.get(V::J_wh),
        stiffness,
        damping,
        rack: friction(V::F_c_r, V::F_s_r, V::v_s_r, V::v_96_r, V::b_r),
        nut: friction(V::T_c_ba, V::T_s_ba, V::omega_s_ba, V::omega_96_ba, V::b_ba),
        rotor: friction(V::T_c_ro, V::T_s_ro, V::omega_s_ro, V::omega_96_ro, V::b_ro),
    };
    if ![phys.rotor_mass, phys.rack_mass, phys.stiffness, phys.damping].iter().all(|x| x.is_finite()) {
        return Err(
            "the parameters make the 2-mass model's masses or stiffness non-finite; some value is far out of range"
                .into(),
        );
    }
    let weights = two_mass::Weights {
        process: [
            v.get(V::sigma_w_xm),
            v.get(V::sigma_w_vm),
            v.get(V::sigma_w_xr),
            v.get(V::sigma_w_vr),
            v.get(V::sigma_w_Fr),
            v.get(V::sigma_w_dFr),
        ],
        measurement: [v.get(V::sigma_v_phi_2), v.get(V::sigma_v_omega_2)],
        decay: [v.get(V::beta_Fr), v.get(V::beta_dFr)],
        stick_speed: v.get(V::sigma_v_stick),
    };
    let samples = |t: f64| (t / ts).round().max(1.0) as usize;
    let learning = v.get(V::learn_gear) != 0.0;
    let adapt = (v.get(V::adapt_friction) != 0.0 && !learning).then(|| two_mass::Adaptation {
        gain: v.get(V::adapt_gain),
        window: samples(v.get(V::adapt_window)),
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
            friction_level: two_mass::TwoMass::nominal_friction_of(&phys, 4.0 * phys.rack.speed_96),
            settle: (v.get(V::learn_settle) / ts).round(),
            walk: ts / v.get(V::learn_memory),
            residual: v.get(V::learn_residual),
            smoothing: (ts / learn::CONFIDENCE_TIME).min(1.0),
            filter: 1.0 - (-ts / v.get(V::learn_filter)).exp(),
            ts,
            min_updates: 500.0,
            min_confidence: v.get(V::learn_confidence_min),
            sliding_speed: v.get(V::learn_speed),
            balance: (ts / v.get(V::learn_balance_time)).min(1.0),
        };
        let start = learn::Coefficients::from(LEARNED.map(|(start, _)| v.get(start)));
        (design, start, v.get(V::sigma_v_load))
    });
    TwoMass::design(phys, ts, &weights, adapt, learning)
        .map_err(|e| format!("extended observer (observer_model 2): {e}"))
}

impl RackForceObserver {
    fn write_outputs(&self, v: &mut Values) {
        let Some(d) = &self.design else { return };
        let i_apa = d.one_mass.i_apa;
        if d.extended.is_some() {
            let e = &self.est.two;
            v.set(V::phi_ro_est, e.x[0] * i_apa);
            v.set(V::omega_ro_est, e.x[1] * i_apa);
            v.set(V::F_r_est, e.x[4]);
            v.set(V::T_f_est, e.rotor_friction + e.rack_friction / i_apa);
            v.set(V::x_r_est, e.x[2]);
            v.set(V::v_r_est, e.x[3]);
            v.set(V::F_f_est, e.rack_friction);
            v.set(V::friction_scale, e.scale);
            let l = &e.learned;
            // The friction scale in use (above), not the fit's own.
            for ((_, output), c) in LEARNED.iter().zip(l.c.iter()).skip(1) {
                v.set(*output, *c);
            }
            v.set(V::F_r_load, e.load);
            v.set(V::learn_updates, l.updates);
            v.set(V::load_share, e.load_share);
            let confidence =
                d.extended.as_ref().and_then(|t| t.learning.as_ref()).map_or(0.0, |p| l.confidence(&p.design));
            v.set(V::learn_confidence, confidence);
        } else {
            v.set(V::phi_ro_est, self.est.x[0]);
            v.set(V::omega_ro_est, self.est.x[1]);
            v.set(V::F_r_est, self.est.x[2]);
            v.set(V::T_f_est, self.est.t_f);
            v.set(V::x_r_est, self.est.x[0] / i_apa);
            v.set(V::v_r_est, self.est.x[1] / i_apa);
            v.set(V::F_f_est, self.est.t_f * i_apa);
            v.set(V::friction_scale, 1.0);
        }
        let m = &self.est.mon;
        if !m.valid() {
            v.set(V::F_r_est, m.held);
        }
        v.set(V::estimate_valid, m.valid() as u8 as f64);
        v.set(V::fault_code, if m.valid() { 0.0 } else { m.episode as f64 });
        v.set(V::nis, self.est.nis);
    }
}

impl Model for RackForceObserver {
    fn configure(&mut self, values: &Values) -> Result<(), String> {
        self.design = Some(design(values)?);
        Ok(())
    }

    fn initialize(&mut self, v: &mut Values) {
        let Some(d) = &self.design else { return };
        self.est = Estimate {
            x: Vector3::new(v.get(V::phi_ro), v.get(V::omega_ro), 0.0),
            motor: d.motor.initial(),
            two: d.extended.as_ref().map(|t| t.initial(v.get(V::phi_ro), v.get(V::omega_ro))).unwrap_or_default(),
            ..Default::default()
        };
        v.set(V::J_1m, d.one_mass.inertia);
        v.set(V::i_APA, d.one_mass.i_apa);
        let g = d.ldo.gain;
        let gains = [
            (V::L_phi_phi, g[(0, 0)]),
            (V::L_omega_phi, g[(1, 0)]),
            (V::L_F_phi, g[(2, 0)]),
            (V::L_phi_omega, g[(0, 1)]),
            (V::L_omega_omega, g[(1, 1)]),
            (V::L_F_omega, g[(2, 1)]),
        ];
        for (vr, x) in gains {
            v.set(vr, x);
        }
        let poles = d.ldo.pole_frequencies(d.ts);
        v.set(V::pole_1, poles[0]);
        v.set(V::pole_2, poles[1]);
        v.set(V::pole_3, poles[2]);
        if let Some(t) = &d.extended {
            let g = t.sliding_gain();
            let rows = [
                [V::L2_xm_phi, V::L2_xm_omega],
                [V::L2_vm_phi, V::L2_vm_omega],
                [V::L2_xr_phi, V::L2_xr_omega],
                [V::L2_vr_phi, V::L2_vr_omega],
                [V::L2_F_phi, V::L2_F_omega],
                [V::L2_dF_phi, V::L2_dF_omega],
            ];
            for (i, row) in rows.iter().enumerate() {
                v.set(row[0], g[(i, 0)]);
                v.set(row[1], g[(i, 1)]);
            }
            let poles = t.sliding_poles(d.ts);
            for (vr, p) in
                [V::pole2_1, V::pole2_2, V::pole2_3, V::pole2_4, V::pole2_5, V::pole2_6].into_iter().zip(poles)
            {
                v.set(vr, p);
            }
        }
        self.write_outputs(v);
    }

    /// Processes every sample instant t0 + k T_s in [t, t + h) with the inputs held over the
    /// step; the outputs hold the latest estimate (predicted to the next sample instant). The
    /// monitor checks each new set of inputs and every sample's innovations; while it is not
    /// valid the filter holds (see [`monitor`]).
    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), String> {
        let d = self.design.as_ref().ok_or("not initialised")?;
        let est = &mut self.est;
        let inputs = [v.get(V::T_em), v.get(V::T_sen), v.get(V::phi_ro), v.get(V::omega_ro)];
        let [t_em, t_sen, phi, omega] = inputs;
        let vehicle = learn::Vehicle { v_x: v.get(V::v_x), a_y: v.get(V::a_y), omega_z: v.get(V::omega_z) };
        if !est.started {
            // Sample 0 is at the first step; the estimate starts at the measured angle and speed.
            est.started = true;
            est.t0 = t;
            est.next = 0;
            let (phi0, omega0) = if phi.is_finite() && omega.is_finite() { (phi, omega) } else { (0.0, 0.0) };
            est.x[0] = phi0;
            est.x[1] = omega0;
            if let Some(t) = &d.extended {
                est.two = t.initial(phi0, omega0);
            }
        }
        let end = t + h;
        if h / d.ts > MAX_SAMPLES_PER_STEP {
            return Err(format!(
                "a step of {h} s holds more than {MAX_SAMPLES_PER_STEP:e} samples of T_s = {} s",
                d.ts
            ));
        }
        // A sample instant within a millionth of a sample of the step's end belongs to the next
        // step: the host's clock (a running sum of steps) drifts from t0 + k T_s by rounding.
        let eps = 1e-6 * d.ts;
        let mut input_code = None;
        while est.t0 + est.next as f64 * d.ts < end - eps {
            // The inputs are checked once per step, with the first sample that sees them.
            let code_in = *input_code.get_or_insert_with(|| d.monitor.inputs(&mut est.mon, inputs, est.next));
            let t_motor = d.motor.sample(&mut est.motor, if t_em.is_finite() { t_em } else { est.mon.last_t_em });
            let y = [phi, omega];
            let mut code = code_in;
            let nis = |est: &Estimate| match &d.extended {
                Some(t) => t.nis(&est.two, y),
                None => d.ldo.nis(&est.x, y),
            };
            if code == 0 && est.mon.valid() {
                est.nis = nis(est);
                code |= d.monitor.innovation(&mut est.mon, est.nis);
            }
            let estimate = if d.extended.is_some() { est.two.x[4] } else { est.x[2] };
            let verdict = d.monitor.step(&mut est.mon, code, estimate);
            let learn = match verdict.filter {
                Filter::Hold => None,
                Filter::Run => Some(true),
                Filter::Settle => {
                    est.nis = nis(est);
                    Some(false)
                }
                Filter::Restart => {
                    match &d.extended {
                        Some(t) => t.restart(&mut est.two, phi, omega, est.mon.held),
                        None => est.x = Vector3::new(phi, omega, est.mon.held),
                    }
                    Some(false)
                }
            };
            if let Some(learn) = learn {
                match &d.extended {
                    Some(t) => {
                        t.sample(&mut est.two, y, t_motor, t_sen, learn, &vehicle);
                    }
                    None => {
                        // The compensation at this sample's measured speed (eq. 9a).
                        est.t_f = if d.compensate { d.friction.eval(dead_zone(omega, d.dead_zone)).0 } else { 0.0 };
                        let t_1m = t_motor + d.sensor_ratio * t_sen; // eq. 7
                        d.ldo.sample(&mut est.x, y, t_1m - est.t_f);
                    }
                }
            }
            if let Some(event) = verdict.event {
                est.pending.push(event, est.t0 + est.next as f64 * d.ts, inputs);
            }
            est.next += 1;
        }
        let finite = match &d.extended {
            Some(_) => est.two.x.iter().all(|x| x.is_finite()),
            None => est.x.iter().all(|x| x.is_finite()),
        };
        if !finite {
            return Err("the estimate is no longer finite".into());
        }
        self.write_outputs(v);
        Ok(())
    }

    fn messages(&mut self, emit: &mut dyn FnMut(crate::fmi::Status, &str)) {
        use std::fmt::Write;
        let pending = std::mem::take(&mut self.est.pending);
        let ts = self.design.as_ref().map_or(1e-3, |d| d.ts);
        for (event, t, u) in pending.events.into_iter().flatten() {
            let mut text = String::new();
            let checks = |code: u32, text: &mut String| {
                let _ = monitor::describe(code, text);
                let _ = write!(text, " (fault_code {code})");
            };
            match event {
                Event::Fault { code } => {
                    let _ = write!(text, "estimate not valid from t = {t:.4} s: ");
                    checks(code, &mut text);
                    let _ = write!(
                        text,
                        "; inputs T_em = {}, T_sen = {}, phi_ro = {}, omega_ro = {}; F_r_est is held at {:.1} N and \
                         decays until the sensors agree again",
                        u[0], u[1], u[2], u[3], self.est.mon.held
                    );
                }
                Event::Recovered { code, samples } => {
                    let _ = write!(
                        text,
                        "estimate valid again at t = {t:.4} s, {:.4} s after the fault began: ",
                        samples as f64 * ts
                    );
                    checks(code, &mut text);
                }
            }
            emit(crate::fmi::Status::Warning, &text);
        }
        if pending.dropped > 0 {
            emit(
                crate::fmi::Status::Warning,
                &format!("{} more fault or recovery events in the same step (not described)", pending.dropped),
            );
        }
    }

    fn save_state(&self, out: &mut Vec<f64>) {
        let e = &self.est;
        out.extend([e.x[0], e.x[1], e.x[2], e.t_f, e.t0, e.next as f64, e.started as u8 as f64, e.nis]);
        e.mon.save(out);
        e.motor.save(out);
        e.two.save(out);
    }

    fn load_state(&mut self, data: &[f64]) -> Result<(), String> {
        let (head, rest) = data.split_at(data.len().min(8));
        let [x0, x1, x2, t_f, t0, next, started, nis] = head else {
            return Err(format!("observer state: {} words, expected at least 8", data.len()));
        };
        let (mon_words, motor_words) = rest.split_at(rest.len().min(MonitorState::WORDS));
        let mon = MonitorState::load(mon_words).map_err(|e| format!("observer state: {e}"))?;
        let d = self.design.as_ref().ok_or("not configured")?;
        let split = motor_words.len().saturating_sub(two_mass::Estimate::WORDS);
        let (motor_words, two_words) = motor_words.split_at(split);
        let motor = d.motor.load(motor_words)?;
        let two = two_mass::Estimate::load(two_words)?;
        if !(next.fract() == 0.0 && *next >= 0.0 && [x0, x1, x2, t_f, t0].iter().all(|x| x.is_finite())) {
            return Err("observer state: invalid values".into());
        }
        self.est = Estimate {
            x: Vector3::new(*x0, *x1, *x2),
            t_f: *t_f,
            motor,
            two,
            t0: *t0,
            next: *next as u64,
            started: *started != 0.0,
            mon,
            nis: *nis,
            pending: Pending::default(),
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_restarted_observer_learns_nothing_while_it_settles() {
        // The extended observer with the friction adaptation: a NaN speed for 5 samples, then
        // plausible signals again. Through the recovery and the settling after the restart the
        // adaptation's watch of the reversals stays empty: it learns from no flagged sample and
        // from none of the restarted filter's first ones.
        let mut v = Values::from_table(VARIABLES);
        v.set(V::adapt_friction, 1.0);
        v.set(V::learn_gear, 0.0);
        let mut o = RackForceObserver::default();
        o.configure(&v).unwrap();
        o.initialize(&mut v);
        let h = 1e-3;
        let mut settled = 0;
        for k in 0..600 {
            let t = k as f64 * h;
            let u =
                [0.3 * (9.0 * t).sin(), 1.5 * (3.0 * t).cos(), -30.0 / 7.0 * (7.0 * t).cos(), 30.0 * (7.0 * t).sin()];
            for (vr, x) in [V::T_em, V::T_sen, V::phi_ro, V::omega_ro].into_iter().zip(u) {
                v.set(vr, x);
            }
            if (300..305).contains(&k) {
                v.set(V::omega_ro, f64::NAN);
            }
            o.do_step(&mut v, t, h).unwrap();
            match o.est.mon.phase {
                monitor::Phase::Settling { .. } => {
                    settled += 1;
                    assert_eq!(o.est.two.watch.ring, [[0.0; 2]; two_mass::RING], "sample {k}");
                }
                // Before the fault it watched the samples.
                monitor::Phase::Valid if k == 299 => assert!(o.est.two.watch.ring != [[0.0; 2]; two_mass::RING]),
                _ => {}
            }
        }
        assert_eq!(settled, 20);
        assert!(o.est.mon.valid());
    }

    #[test]
    fn an_observer_started_from_learned_values_uses_them_from_its_first_sample() {
        let starts = [
            (V::friction_scale_start, V::friction_scale, 1.7),
            (V::load_k_x_start, V::load_k_x, 2.5e5),
            (V::load_k_x3_start, V::load_k_x3, -3.0e7),
            (V::load_k_ay_start, V::load_k_ay, 310.0),
            (V::load_k_yaw_start, V::load_k_yaw, 180.0),
            (V::load_b_start, V::load_b, 4.0e3),
            (V::load_k_r_start, V::load_k_r, 900.0),
        ];
        let mut v = Values::from_table(VARIABLES);
        for (start, _, x) in starts {
            v.set(start, x);
        }
        let mut o = RackForceObserver::default();
        o.configure(&v).unwrap();
        o.initialize(&mut v);
        for k in 0..10 {
            o.do_step(&mut v, k as f64 * 1e-3, 1e-3).unwrap();
        }
        for (_, output, x) in starts {
            assert_eq!(v.get(output), x, "{output:?}");
        }
        // The friction level the filter uses is the carried one.
        assert_eq!(o.est.two.scale, 1.7);
    }

    #[test]
    fn dead_zone_shifts_outside_and_zeroes_inside() {
        assert_eq!(dead_zone(0.05, 0.1), 0.0);
        assert_eq!(dead_zone(-0.1, 0.1), 0.0);
        assert!((dead_zone(0.3, 0.1) - 0.2).abs() < 1e-15);
        assert!((dead_zone(-0.3, 0.1) + 0.2).abs() < 1e-15);
    }
}
