//! RackForceObserver: the rack force estimator of sec. 3 of the seed paper, and the extended,
//! learning one, as an FMU.
//!
//! The observers themselves (design, per-sample step, state) are the no_std core
//! [`rfo_core`], the code an ECU links; this module is the FMU's side of it: the variables
//! ([`variables`]), the parameters copied into the core's [`Params`] (same names), the time grid
//! of a communication step, the log messages and the FMU state.

pub mod variables;

use rfo_core::grip::{self, Grip, GripInputs, GripState};
use rfo_core::observer::{self as core_observer, Design, Inputs};
pub use rfo_core::{ldo, learn, monitor, motor, two_mass};
use rfo_core::{GripParams, Params, G, P};

use crate::fmi::{Model, ModelInfo, Values};
use monitor::{Event, MonitorState};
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

/// The outputs that report the learned coefficients, in learn.rs's order (the start parameters
/// are the core's [`LEARNED_START`]; carry the one over into the other).
const LEARNED_OUTPUTS: [V; learn::K] = [
    V::friction_scale,
    V::load_k_x,
    V::load_k_x3,
    V::load_k_ay,
    V::load_k_yaw,
    V::load_b,
    V::load_k_r,
    V::inertia_scale,
];

/// Most samples one fmi2DoStep processes (a communication step of 1e8 T_s is an error).
const MAX_SAMPLES_PER_STEP: f64 = 1e8;

/// Events of one step for the log, with the sample's time and inputs (T_em, T_sen, phi_ro,
/// omega_ro); a step with more than fit keeps the first ones and counts the rest.
#[derive(Clone, Copy, Debug, Default)]
struct Pending {
    events: [Option<(Event, f64, [f64; 4])>; 4],
    dropped: u32,
}

impl Pending {
    /// No event in this step (slots fill from the first): most steps.
    fn is_empty(&self) -> bool {
        self.events[0].is_none() && self.dropped == 0
    }

    fn push(&mut self, event: Event, t: f64, inputs: [f64; 4]) {
        match self.events.iter_mut().find(|e| e.is_none()) {
            Some(slot) => *slot = Some((event, t, inputs)),
            None => self.dropped += 1,
        }
    }
}

/// The core's state and the FMU's time grid between steps.
#[derive(Clone, Debug, Default)]
struct Estimate {
    core: core_observer::Estimate,
    /// Time from the communication point to the next sample instant (s, in [0, T_s) between
    /// steps when the steps are whole samples) and the index of the next sample. The phase, not
    /// an absolute time: a host's clock that sums its steps (t += h) drifts from t0 + k T_s by
    /// more than any fixed tolerance over a long run, while the phase is a small number whose
    /// rounding stays below 1e-12 s over hours of steps.
    lead: f64,
    next: u64,
    started: bool,
    /// The grip estimate's state (rfo-core's grip.rs).
    grip: GripState,
    /// What the log has not been told yet (empty between steps: not part of the FMU state).
    pending: Pending,
}

#[derive(Default)]
pub struct RackForceObserver {
    design: Option<Design>,
    grip: Grip,
    est: Estimate,
}

/// The variable of each of the core's parameters (the same name); None for a name the table
/// lacks (a test proves there is none).
fn variable_of(name: &str) -> Option<usize> {
    VARIABLES.iter().position(|var| var.name == name)
}

/// Copies each parameter of `all` (named by `name`) from its variable of the same name.
fn copy_parameters<E: Copy + std::fmt::Debug>(
    v: &Values,
    all: &[E],
    name: fn(E) -> &'static str,
    mut set: impl FnMut(E, f64),
) -> Result<(), String> {
    for &p in all {
        let vr = variable_of(name(p)).ok_or_else(|| format!("internal: no variable for the parameter {p:?}"))?;
        set(p, v.get(vr));
    }
    Ok(())
}

/// The parameter values in the core's struct.
pub fn params(v: &Values) -> Result<Params, String> {
    let mut params = Params::NOMINAL;
    copy_parameters(v, P::ALL, P::name, |p, x| params.set(p, x))?;
    Ok(params)
}

/// The grip estimate's parameter values in the core's struct.
pub fn grip_params(v: &Values) -> Result<GripParams, String> {
    let mut params = GripParams::NOMINAL;
    copy_parameters(v, G::ALL, G::name, |p, x| params.set(p, x))?;
    Ok(params)
}

impl RackForceObserver {
    fn write_outputs(&self, v: &mut Values) {
        let Some(d) = &self.design else { return };
        let o = d.outputs(&self.est.core);
        v.set(V::phi_ro_est, o.phi_ro_est);
        v.set(V::omega_ro_est, o.omega_ro_est);
        v.set(V::F_r_est, o.f_r_est);
        v.set(V::T_f_est, o.t_f_est);
        v.set(V::x_r_est, o.x_r_est);
        v.set(V::v_r_est, o.v_r_est);
        v.set(V::F_f_est, o.f_f_est);
        // The paper's observer's are the core's too: scales 1, no load model.
        for (output, c) in LEARNED_OUTPUTS.iter().zip(o.learned) {
            v.set(*output, c);
        }
        if d.extended().is_some() {
            v.set(V::F_r_load, o.f_r_load);
            v.set(V::learn_updates, o.learn_updates);
            v.set(V::load_share, o.load_share);
            v.set(V::learn_confidence, o.learn_confidence);
        }
        v.set(V::mode_frequency, o.mode_frequency);
        v.set(V::stiffness_scale, o.stiffness_scale);
        v.set(V::friction_scale_sd, o.friction_scale_sd);
        let g = &self.est.grip;
        v.set(V::grip_utilisation, g.utilisation);
        v.set(V::mu_est, g.mu);
        v.set(V::grip_confidence, g.confidence);
        v.set(V::F_yf_est, g.f_yf);
        v.set(V::trail_est, g.trail);
        v.set(V::trail_scale, g.trail_scale);
        v.set(V::trail_peak, g.trail_peak);
        v.set(V::estimate_valid, o.estimate_valid as u8 as f64);
        v.set(V::fault_code, o.fault_code as f64);
        v.set(V::nis, o.nis);
    }
}

impl Model for RackForceObserver {
    fn configure(&mut self, values: &Values) -> Result<(), String> {
        let p = params(values)?;
        let design = Design::new(&p).map_err(|e| e.to_string())?;
        self.grip = rfo_core::design::grip(&grip_params(values)?, p.T_s, p.i_li0).map_err(|e| e.to_string())?;
        self.design = Some(design);
        Ok(())
    }

    fn initialize(&mut self, v: &mut Values) {
        let Some(d) = &self.design else { return };
        self.est = Estimate {
            core: d.initial(v.get(V::phi_ro), v.get(V::omega_ro)),
            grip: GripState::new(&self.grip),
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
        if let Some(t) = d.extended() {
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
    /// step, t0 the first step's time and the instants counted from the steps' sizes (the phase
    /// `lead`), not from the host's clock; the outputs hold the latest estimate (predicted to the
    /// next sample instant). The monitor checks each new set of inputs and every sample's
    /// innovations; while it is not valid the filter holds (see [`monitor`]).
    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), String> {
        let d = self.design.as_ref().ok_or("not initialised")?;
        let est = &mut self.est;
        let inputs = Inputs {
            t_em: v.get(V::T_em),
            t_sen: v.get(V::T_sen),
            phi_ro: v.get(V::phi_ro),
            omega_ro: v.get(V::omega_ro),
            // The FMU's angle is whole: the state's angle is absolute.
            phi_ro_base: 0.0,
            vehicle: learn::Vehicle { v_x: v.get(V::v_x), a_y: v.get(V::a_y), omega_z: v.get(V::omega_z) },
        };
        if !est.started {
            // Sample 0 is at the first step; the estimate starts at the measured angle and speed.
            est.started = true;
            est.lead = 0.0;
            est.next = 0;
            est.core = d.initial(inputs.phi_ro, inputs.omega_ro);
            est.grip = GripState::new(&self.grip);
        }
        if h / d.ts > MAX_SAMPLES_PER_STEP {
            return Err(format!(
                "a step of {h} s holds more than {MAX_SAMPLES_PER_STEP:e} samples of T_s = {} s",
                d.ts
            ));
        }
        // A sample instant within a millionth of a sample of the step's end belongs to the next
        // step (the phase's own rounding is far below it).
        let eps = 1e-6 * d.ts;
        let mut input_code = None;
        while est.lead < h - eps {
            // The inputs are checked once per step, with the first sample that sees them.
            let code = *input_code.get_or_insert_with(|| d.check_inputs(&mut est.core, &inputs, est.next));
            if let Some(event) = d.sample(&mut est.core, &inputs, code) {
                est.pending.push(event, t + est.lead, inputs.steering());
            }
            if self.grip.on {
                let (f_r, x_r, v_r, valid) = d.rack(&est.core);
                let bus = &inputs.vehicle;
                let seen = GripInputs { f_r, x_r, v_r, valid, v_x: bus.v_x, a_y: bus.a_y, omega_z: bus.omega_z };
                grip::step(&self.grip, &mut est.grip, &seen);
            }
            est.next += 1;
            est.lead += d.ts;
        }
        est.lead -= h;
        if !d.finite(&est.core) {
            return Err("the estimate is no longer finite".into());
        }
        self.write_outputs(v);
        Ok(())
    }

    fn messages(&mut self, emit: &mut dyn FnMut(crate::fmi::Status, &str)) {
        use std::fmt::Write;
        if self.est.pending.is_empty() {
            return;
        }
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
                        u[0], u[1], u[2], u[3], self.est.core.mon.held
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
        let (e, c) = (&self.est, &self.est.core);
        out.extend([c.x[0], c.x[1], c.x[2], c.t_f, e.lead, e.next as f64, e.started as u8 as f64, c.nis]);
        c.mon.save(out);
        c.motor.save(out);
        c.two.save(out);
        e.grip.save(out);
    }

    fn load_state(&mut self, data: &[f64]) -> Result<(), String> {
        let (data, grip_words) = data.split_at(data.len().saturating_sub(grip::WORDS));
        let grip = GripState::load(grip_words).ok_or("observer state: the grip estimate's words are invalid")?;
        let (head, rest) = data.split_at(data.len().min(8));
        let [x0, x1, x2, t_f, lead, next, started, nis] = head else {
            return Err(format!("observer state: {} words, expected at least 8", data.len()));
        };
        let (mon_words, motor_words) = rest.split_at(rest.len().min(MonitorState::WORDS));
        let mon = MonitorState::load(mon_words).map_err(|e| format!("observer state: {e}"))?;
        let d = self.design.as_ref().ok_or("not configured")?;
        let split = motor_words.len().saturating_sub(two_mass::Estimate::WORDS);
        let (motor_words, two_words) = motor_words.split_at(split);
        let motor = d.motor.load(motor_words).map_err(|e| e.to_string())?;
        let mode = d.extended().map(|t| t.mode).unwrap_or_default();
        let two = two_mass::Estimate::load(&mode, two_words).map_err(|e| e.to_string())?;
        // The phase lies within a sample of the communication point (one sample beyond it at most
        // when a step is shorter than a sample).
        let phase_ok = lead.abs() <= d.ts;
        if !(next.fract() == 0.0 && *next >= 0.0 && phase_ok && [x0, x1, x2, t_f].iter().all(|x| x.is_finite())) {
            return Err("observer state: invalid values".into());
        }
        self.est = Estimate {
            core: core_observer::Estimate {
                x: nalgebra::Vector3::new(*x0, *x1, *x2),
                t_f: *t_f,
                motor,
                two,
                mon,
                nis: *nis,
                origin: 0.0,
            },
            lead: *lead,
            next: *next as u64,
            started: *started != 0.0,
            grip,
            pending: Pending::default(),
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rfo_core::observer::LEARNED_START;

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
            match o.est.core.mon.phase {
                monitor::Phase::Settling { .. } => {
                    settled += 1;
                    assert_eq!(o.est.core.two.watch.ring, [[0.0; 2]; two_mass::RING], "sample {k}");
                }
                // Before the fault it watched the samples.
                monitor::Phase::Valid if k == 299 => assert!(o.est.core.two.watch.ring != [[0.0; 2]; two_mass::RING]),
                _ => {}
            }
        }
        assert_eq!(settled, 20);
        assert!(o.est.core.mon.valid());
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
            (V::inertia_scale_start, V::inertia_scale, 1.15),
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
        assert_eq!(o.est.core.two.scale, 1.7);
    }

    #[test]
    fn every_core_parameter_is_a_parameter_with_the_same_start_value_and_unit() {
        // One source of truth: the core's nominal Params (what an ECU starts from) are the FMU's
        // start values, parameter for parameter, and every parameter of the FMU is the core's.
        for &p in P::ALL {
            let var = &VARIABLES[variable_of(p.name()).unwrap_or_else(|| panic!("no variable {p:?}"))];
            assert_eq!(var.causality, crate::fmi::Causality::Parameter, "{p:?}");
            assert_eq!(var.start, Params::NOMINAL.get(p), "{p:?}");
            assert_eq!(var.unit, p.unit(), "{p:?}");
        }
        for &p in G::ALL {
            let var = &VARIABLES[variable_of(p.name()).unwrap_or_else(|| panic!("no variable {p:?}"))];
            assert_eq!(var.causality, crate::fmi::Causality::Parameter, "{p:?}");
            assert_eq!(var.start, GripParams::NOMINAL.get(p), "{p:?}");
            assert_eq!(var.unit, p.unit(), "{p:?}");
        }
        let fmu_parameters = VARIABLES.iter().filter(|var| var.causality == crate::fmi::Causality::Parameter);
        assert_eq!(fmu_parameters.count(), P::ALL.len() + G::ALL.len());
        for (start, output) in LEARNED_START.iter().zip(LEARNED_OUTPUTS) {
            assert_eq!(format!("{start:?}"), format!("{output:?}_start"));
        }
    }
}
