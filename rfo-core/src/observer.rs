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

use super::Real;

use core::borrow::Borrow;

use nalgebra::Vector3;

use super::friction::Friction;
use super::ldo::{Ldo, OneMass};
use super::learn::{self, Vehicle};
use super::monitor::{Event, Filter, Monitor, MonitorState};
use super::motor::{self, MotorPath};
use super::two_mass::{self, Tables, TwoMass};
use crate::params::P;

/// The start parameters of the learned coefficients, in learn.rs's order.
pub const LEARNED_START: [P; learn::K] = [
    P::friction_scale_start,
    P::load_k_x_start,
    P::load_k_x3_start,
    P::load_k_ay_start,
    P::load_k_yaw_start,
    P::load_b_start,
    P::load_k_r_start,
    P::inertia_scale_start,
];

/// Parameters after checking, and what is derived from them.
#[derive(Clone, Debug)]
pub struct Design<T = Tables> {
    pub one_mass: OneMass,
    /// i_pi / i_APA (eq. 7)
    pub sensor_ratio: Real,
    pub friction: Friction,
    pub compensate: bool,
    pub dead_zone: Real,
    pub ts: Real,
    pub ldo: Ldo,
    pub motor: MotorPath,
    /// The plausibility checks.
    pub monitor: Monitor,
    /// The extended observer's design, in use with observer_model = 2 ([`Design::extended`]);
    /// designed in place, its 17 kB of tables never on the stack.
    pub(crate) two: TwoMass<T>,
    pub(crate) extended_on: bool,
}

/// The observer's state between samples.
#[derive(Clone, Debug, Default)]
pub struct Estimate {
    /// Prediction [phi_ro, omega_ro, F_r] for the next sample (the paper's observer).
    pub x: Vector3<Real>,
    pub t_f: Real,
    /// The torque path's delay line and lag state.
    pub motor: motor::MotorState,
    /// The extended observer's state (observer_model = 2).
    pub two: two_mass::Estimate,
    /// The plausibility checks' state, and the last sample's normalised innovation squared.
    pub mon: MonitorState,
    pub nis: Real,
    /// The angle (rad) the angle states are relative to: the inputs' `phi_ro_base`.
    pub origin: Real,
}

/// One sample's signals: the ECU's [T_em, T_sen, phi_ro, omega_ro] and the vehicle bus.
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs {
    pub t_em: Real,
    pub t_sen: Real,
    /// rad: the rotor angle is `phi_ro_base + phi_ro`. The base is a coarse part of it (2 pi
    /// times a resolver's turn count, say) that the angle states are kept relative to, so that
    /// they keep their precision in f32 (its last bit is 4e-6 rad at 50 rad, 2.4e-7 within a
    /// turn); 0 in the FMU.
    pub phi_ro: Real,
    pub omega_ro: Real,
    pub phi_ro_base: Real,
    pub vehicle: Vehicle,
}

impl Inputs {
    pub fn steering(&self) -> [Real; 4] {
        [self.t_em, self.t_sen, self.phi_ro, self.omega_ro]
    }
}

/// What the observer tells after a sample (the FMU's outputs of the same names).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// N: the estimate; held at its last valid value while the checks say not valid.
    pub f_r_est: Real,
    pub phi_ro_est: Real,
    pub omega_ro_est: Real,
    /// N m: the friction torque removed, at the rotor.
    pub t_f_est: Real,
    pub x_r_est: Real,
    pub v_r_est: Real,
    /// N: the rack friction of the extended observer (the paper's: T_f_est at the rack).
    pub f_f_est: Real,
    /// The friction scale in use, then the load model's coefficients (learn.rs's order).
    pub learned: [Real; learn::K],
    pub f_r_load: Real,
    pub learn_updates: Real,
    pub load_share: Real,
    pub learn_confidence: Real,
    /// Hz: the gear's mode the estimate is notched at ([`super::mode`]; 0 when off).
    pub mode_frequency: Real,
    /// The ball screw's and belt's stiffness in use relative to the model's (1: the model's).
    pub stiffness_scale: Real,
    /// The learned friction scale's standard deviation (1; 0 without learning).
    pub friction_scale_sd: Real,
    pub estimate_valid: bool,
    pub fault_code: u32,
    pub nis: Real,
}

/// The standard dead zone: zero inside +-width, shifted by the width outside.
pub fn dead_zone(w: Real, width: Real) -> Real {
    if w > width {
        w - width
    } else if w < -width {
        w + width
    } else {
        0.0
    }
}

impl<T> Design<T> {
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

    /// The state at the first sample: the estimate starts at the measured angle and speed (zero
    /// where they are not finite).
    pub fn initial(&self, phi: Real, omega: Real) -> Estimate {
        let (phi, omega) = if phi.is_finite() && omega.is_finite() { (phi, omega) } else { (0.0, 0.0) };
        Estimate {
            x: Vector3::new(phi, omega, 0.0),
            motor: self.motor.initial(),
            two: self.extended().map(|t| t.initial(phi, omega)).unwrap_or_default(),
            ..Default::default()
        }
    }
}

impl<T: Borrow<Tables>> Design<T> {
    /// The input checks of a new set of inputs (see [`monitor`]), `sample` its sample's index:
    /// once per set, with the first sample that sees it.
    pub fn check_inputs(&self, est: &mut Estimate, inputs: &Inputs, sample: u64) -> u32 {
        self.rebase(est, inputs.phi_ro_base);
        let mut u = inputs.steering();
        if !inputs.phi_ro_base.is_finite() {
            u[2] = Real::NAN; // the angle is not finite
        }
        self.monitor.inputs(&mut est.mon, u, sample)
    }

    /// Makes the angle states relative to `base` (rad) when it changed: the filters' angle and
    /// rack position and the monitor's last angle move by the change, once.
    pub fn rebase(&self, est: &mut Estimate, base: Real) {
        if base != est.origin && base.is_finite() {
            let shift = est.origin - base;
            est.x[0] += shift;
            est.two.x[2] += shift / self.one_mass.i_apa;
            est.mon.last[2] += shift;
            est.origin = base;
        }
    }

    /// One sample with the inputs' check result `code_in`: the innovation check, the verdict,
    /// then the filter (held, run, settling or restarted). Returns the monitor's event, if any.
    pub fn sample(&self, est: &mut Estimate, inputs: &Inputs, code_in: u32) -> Option<Event> {
        self.rebase(est, inputs.phi_ro_base);
        let [t_em, t_sen, phi, omega] = inputs.steering();
        let t_motor = self.motor.sample(&mut est.motor, if t_em.is_finite() { t_em } else { est.mon.last_t_em });
        let y = [phi, omega];
        let mut code = code_in;
        // The extended observer's prediction, shared by the innovation check and the update.
        let mut prediction = None;
        let nis = |est: &Estimate, p: &mut Option<two_mass::Prediction>| match self.extended() {
            Some(t) => t.nis_of(p.get_or_insert_with(|| t.predict(&est.two, y))),
            None => self.ldo.nis(&est.x, y),
        };
        if code == 0 && est.mon.valid() {
            est.nis = nis(est, &mut prediction);
            code |= self.monitor.innovation(&mut est.mon, est.nis);
        }
        // The estimate the observer told (held through a fault from there on).
        let estimate = if self.extended().is_some() { est.two.smooth.out } else { est.x[2] };
        let verdict = self.monitor.step(&mut est.mon, code, estimate);
        let learn = match verdict.filter {
            Filter::Hold => None,
            Filter::Run => Some(true),
            Filter::Settle => {
                est.nis = nis(est, &mut prediction);
                Some(false)
            }
            Filter::Restart => {
                prediction = None;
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
                    let origin = est.origin / self.one_mass.i_apa;
                    let p = prediction.unwrap_or_else(|| t.predict(&est.two, y));
                    t.update(&mut est.two, &p, t_motor, t_sen, learn, &inputs.vehicle, origin);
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

    /// What the grip estimate reads each sample ([`crate::grip`]): the rack force estimate (N),
    /// the rack position (m) and speed (m/s) and whether the estimate is valid;
    /// [`Design::outputs`]'s values.
    pub fn rack(&self, est: &Estimate) -> (Real, Real, Real, bool) {
        let i_apa = self.one_mass.i_apa;
        let (f, x, v) = match self.extended() {
            Some(_) => (est.two.mode.out, est.two.x[2] + est.origin / i_apa, est.two.x[3]),
            None => (est.x[2], (est.x[0] + est.origin) / i_apa, est.x[1] / i_apa),
        };
        (f, x, v, est.mon.valid())
    }

    pub fn outputs(&self, est: &Estimate) -> Outputs {
        let i_apa = self.one_mass.i_apa;
        let mut o = Outputs::default();
        if let Some(t) = self.extended() {
            let e = &est.two;
            o.phi_ro_est = (e.x[0] + e.x[2]) * i_apa + est.origin;
            o.omega_ro_est = (e.x[1] + e.x[3]) * i_apa;
            // The estimate notched at the gear's own mode (the filter's F_r with mode_filter off),
            // smoothed where the rack stick-slips in a car.
            o.f_r_est = e.smooth.out;
            o.mode_frequency = t.mode.frequency(&e.mode);
            o.stiffness_scale = t.stiffness_scale(e);
            o.t_f_est = e.rotor_friction + e.rack_friction / i_apa;
            o.x_r_est = e.x[2] + est.origin / i_apa;
            o.v_r_est = e.x[3];
            o.f_f_est = e.rack_friction;
            let l = &e.learned;
            o.learned = core::array::from_fn(|i| l.c[i]);
            // The friction and inertia scales in use, not the fit's own.
            o.learned[learn::FRICTION] = e.scale;
            o.learned[learn::INERTIA] = t.inertia(e);
            o.f_r_load = e.load;
            o.learn_updates = l.updates;
            o.load_share = e.load_share;
            o.learn_confidence = t.learning.as_ref().map_or(0.0, |p| l.confidence(&p.design));
            o.friction_scale_sd = t.learning.as_ref().map_or(0.0, |p| l.friction_sd(&p.design));
        } else {
            o.phi_ro_est = est.x[0] + est.origin;
            o.omega_ro_est = est.x[1];
            o.f_r_est = est.x[2];
            o.t_f_est = est.t_f;
            o.x_r_est = (est.x[0] + est.origin) / i_apa;
            o.v_r_est = est.x[1] / i_apa;
            o.f_f_est = est.t_f * i_apa;
            o.learned[learn::FRICTION] = 1.0;
            o.learned[learn::INERTIA] = 1.0;
            o.stiffness_scale = 1.0;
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

/// An observer with its state, for a host that samples it every T_s (an ECU task): the inputs
/// are checked at every sample.
#[derive(Clone, Debug)]
pub struct Observer<T = Tables> {
    pub design: Design<T>,
    pub est: Estimate,
    pub(crate) next: u64,
    pub(crate) started: bool,
}

impl<T> Observer<T> {
    /// An observer of zeros around `tables`, for [`Observer::configure_around_tables`] in place
    /// (an ECU's static storage: nothing of the observer is a value on the stack then).
    pub fn empty_with(tables: T) -> Observer<T> {
        Observer { design: Design::empty_with(tables), est: Estimate::default(), next: 0, started: false }
    }

    pub(crate) fn reset(&mut self) {
        self.est = self.design.initial(0.0, 0.0);
        self.next = 0;
        self.started = false;
    }
}

impl<T: Borrow<Tables>> Observer<T> {
    /// One sample: the checks, the filter, the outputs; the first sample starts the estimate at
    /// its measured angle and speed.
    pub fn step(&mut self, inputs: &Inputs) -> (Outputs, Option<Event>) {
        if !self.started {
            self.started = true;
            self.est = self.design.initial(inputs.phi_ro, inputs.omega_ro);
            if inputs.phi_ro_base.is_finite() {
                self.est.origin = inputs.phi_ro_base;
            }
        }
        let code = self.design.check_inputs(&mut self.est, inputs, self.next);
        let event = self.design.sample(&mut self.est, inputs, code);
        self.next += 1;
        (self.design.outputs(&self.est), event)
    }
}

impl<T> Design<T> {
    /// The f64 design `d` in this precision, around `self`'s tables (which must be `d`'s,
    /// rounded: [`Tables::round_from`]).
    pub fn round_from<U>(&mut self, d: &crate::observer::Design<U>) {
        use crate::ToPrecision;
        self.one_mass = d.one_mass.to_precision();
        self.sensor_ratio = d.sensor_ratio.to_precision();
        self.friction = d.friction.to_precision();
        self.compensate = d.compensate;
        self.dead_zone = d.dead_zone.to_precision();
        self.ts = d.ts.to_precision();
        self.ldo = d.ldo.to_precision();
        self.motor = d.motor.to_precision();
        self.monitor = d.monitor.to_precision();
        self.two.round_parts_from(&d.two);
        self.extended_on = d.extended_on;
    }
}

impl<T: Borrow<Tables>> Observer<T> {
    /// The observer of the f64 design `d` in this precision, its state reset; `self`'s tables
    /// must be `d`'s, rounded.
    pub fn round_from<U>(&mut self, d: &crate::observer::Design<U>) {
        self.design.round_from(d);
        self.reset();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Params;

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
                    phi_ro_base: 0.0,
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
