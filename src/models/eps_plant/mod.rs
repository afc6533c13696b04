//! EpsPlant: the nonlinear 4-mass rack-assist EPS of sec. 2 of the seed paper (eq. 1-5) with
//! the reduced 3-, 2- and 1-mass models of sec. 2.2.
//!
//! * [`variables`]: the variable table (contract names, units, defaults).
//! * [`params`]: parameters read and checked at initialisation.
//! * [`friction`]: eq. 4 and 5.
//! * [`dynamics`]: forces on the four bodies (eq. 2a-2d), energy and power.
//! * [`reduced`]: the chain in the coordinates of the selected model order, integrated by the
//!   Rosenbrock method of the `solver` parameter (RODAS4 by default), adaptive or, in the real-time
//!   mode (`realtime`), a fixed number of steps per communication step.
//! * [`dead_time`]: the exact motor dead time (eq. 2e), over communication steps and, for Model
//!   Exchange, over the importer's own steps.
//!
//! Model Exchange (FMI 2.0 and 3.0): the importer integrates the body state of
//! `reduced::Chain::body_state` (`variables::STATES`); `evaluate` gives its derivatives from the same
//! equations as the Co-Simulation integrator.

pub mod dead_time;
pub mod dynamics;
pub use super::friction;
pub mod params;
pub mod reduced;
pub mod variables;

use crate::fmi::{Model, ModelInfo, Values};
use dead_time::{DeadTime, DelayLine};
use dynamics::Inputs;
use params::Params;
use reduced::{BodyOutputs, BodyState, Chain, BODY_STATES};
use variables::{V, VARIABLES};

pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "EpsPlant",
    model_name: "EpsPlant",
    guid: "{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2001}",
    description: "Rack-assist electric power steering: nonlinear 4-mass model with friction on every body, motor lag and dead time (Fankem, Weiskircher, Mueller, eq. 1-5); 3-, 2- and 1-mass models selectable",
    variables: VARIABLES,
    log_categories: &[],
    default_experiment: (0.0, 10.0, 1e-6, 1e-3),
    create: || Box::new(EpsPlant::default()),
    model_exchange: Some(variables::STATES),
    non_finite_inputs: &[],
};

/// The chain of the selected model order.
#[derive(Clone, Debug)]
enum Solver {
    Four(Chain<4, 9>),
    Three(Chain<3, 7>),
    Two(Chain<2, 5>),
    One(Chain<1, 3>),
}

macro_rules! with_chain {
    ($solver:expr, $chain:ident => $body:expr) => {
        match $solver {
            Solver::Four($chain) => $body,
            Solver::Three($chain) => $body,
            Solver::Two($chain) => $body,
            Solver::One($chain) => $body,
        }
    };
}

#[derive(Default)]
pub struct EpsPlant {
    configured: Option<(Params, Solver, DeadTime)>,
    /// Model Exchange: the importer's state and the reference history (from the first
    /// `accept`, which only a Model Exchange instance calls).
    me: Option<Exchange>,
}

/// The state of a Model Exchange instance.
#[derive(Clone, Debug)]
struct Exchange {
    x: BodyState,
    history: DelayLine,
    /// Completed integrator steps (reported as solver_steps).
    steps: u64,
}

/// Nominal magnitudes of the body state for the importer's error control: 10 mm of rack
/// travel and 0.5 m/s of rack speed referred to each body by its ratio, 1 N m, 1 J.
fn nominals(p: &Params) -> BodyState {
    let to_rack = p.rigid_ratios();
    let mut n = [1.0; BODY_STATES];
    for b in 0..4 {
        n[b] = 0.01 * to_rack[b];
        n[4 + b] = 0.5 * to_rack[b];
    }
    n
}

/// The locals: the derivatives of the speeds, of T_em and of the two works.
fn write_locals(values: &mut Values, dx: &BodyState) {
    let locals = [V::alpha_sw, V::a_r, V::alpha_ba, V::alpha_ro, V::T_em_rate, V::P_in, V::P_diss];
    for (vr, x) in locals.iter().zip(&dx[4..]) {
        values.set(*vr, *x);
    }
}

fn inputs(values: &Values, p: &Params) -> (f64, f64, f64) {
    let t_em_ref = values.get(V::T_em_ref).clamp(-p.t_em_max, p.t_em_max);
    (values.get(V::T_ha), values.get(V::F_r), t_em_ref)
}

fn write_outputs(values: &mut Values, o: &BodyOutputs, w_in: f64, w_diss: f64, steps: u64) {
    let out = [
        (V::phi_sw, o.pos[0]),
        (V::omega_sw, o.vel[0]),
        (V::T_sen, o.t_sen),
        (V::x_r, o.pos[1]),
        (V::v_r, o.vel[1]),
        (V::phi_ba, o.pos[2]),
        (V::omega_ba, o.vel[2]),
        (V::phi_ro, o.pos[3]),
        (V::omega_ro, o.vel[3]),
        (V::T_em, o.t_em),
        (V::E_stored, o.energy),
        (V::F_stop, o.f_stop),
        (V::W_in, w_in),
        (V::W_diss, w_diss),
        (V::solver_steps, steps as f64),
    ];
    for (vr, x) in out {
        values.set(vr, x);
    }
}

impl EpsPlant {
    fn report(&self, values: &mut Values, u: &Inputs) {
        if let Some((p, solver, _)) = &self.configured {
            with_chain!(solver, c => write_outputs(values, &c.outputs(p, u), c.w_in, c.w_diss, c.steps));
        }
    }

    /// The inputs at time `t` with the delayed reference of the interface in use.
    fn inputs_at(&self, values: &Values, t: f64) -> Option<Inputs> {
        let (p, _, dead_time) = self.configured.as_ref()?;
        let (t_ha, f_r, t_em_ref) = inputs(values, p);
        let t_em_ref_delayed = match &self.me {
            Some(me) => me.history.value_at(t, t_em_ref),
            None => dead_time.value_at(t),
        };
        Some(Inputs { t_ha, f_r, t_em_ref_delayed })
    }
}

impl Model for EpsPlant {
    fn configure(&mut self, values: &Values) -> Result<(), String> {
        let p = Params::from_values(values)?;
        let solver = match p.model_order {
            4 => Solver::Four(Chain::new(&p)),
            3 => Solver::Three(Chain::new(&p)),
            2 => Solver::Two(Chain::new(&p)),
            _ => Solver::One(Chain::new(&p)),
        };
        let dead_time = DeadTime::new(p.t_t);
        self.configured = Some((p, solver, dead_time));
        Ok(())
    }

    fn initialize(&mut self, values: &mut Values) {
        if let Some((p, solver, _)) = &self.configured {
            let (t_ha, f_r, _) = inputs(values, p);
            let u = Inputs { t_ha, f_r, t_em_ref_delayed: 0.0 };
            self.report(values, &u);
            let dx = with_chain!(solver, c => c.body_rates(p, &u, &c.body_state()).0);
            write_locals(values, &dx);
        }
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), String> {
        let (p, solver, dead_time) = self.configured.as_mut().ok_or("not initialised")?;
        let (t_ha, f_r, t_em_ref) = inputs(values, p);
        dead_time.push(t, t_em_ref)?;
        let end = t + h;
        let mut s = t;
        let mut u = Inputs { t_ha, f_r, t_em_ref_delayed: 0.0 };
        if let Some(substeps) = p.realtime {
            // The real-time mode: the step in one piece, the delayed reference's changes inside
            // it passed on to the motor torque (eq. 2e, exact), a fixed number of steps.
            u.t_em_ref_delayed = dead_time.value_at(t);
            let mut switches = [(0.0, 0.0); reduced::MAX_SWITCHES + 1];
            let mut n = 0;
            while let Some(b) = dead_time.next_change_after(s) {
                if b >= end - 1e-12 * end.abs().max(1.0) || n > reduced::MAX_SWITCHES {
                    break;
                }
                switches[n] = (b - t, dead_time.value_at(b));
                n += 1;
                s = b;
            }
            with_chain!(solver, c => c.advance_fixed(p, u, &switches[..n], h, substeps))?;
            // The reference of the step's last piece, as the adaptive mode's last segment has it.
            if n > 0 {
                u.t_em_ref_delayed = switches[n - 1].1;
            }
            with_chain!(solver, c => c.close_power_quadrature(p, &u));
            dead_time.prune(end);
            self.report(values, &u);
            return Ok(());
        }
        // Segments between the instants at which the delayed reference changes (eq. 2e).
        while s < end {
            u.t_em_ref_delayed = dead_time.value_at(s);
            let seg_end = match dead_time.next_change_after(s) {
                Some(b) if b < end - 1e-12 * end.abs().max(1.0) => b,
                _ => end,
            };
            with_chain!(solver, c => c.advance(p, u, seg_end - s))?;
            s = seg_end;
        }
        with_chain!(solver, c => c.close_power_quadrature(p, &u));
        dead_time.prune(end);
        self.report(values, &u);
        Ok(())
    }

    fn get_continuous_states(&self, x: &mut [f64]) {
        match (&self.me, &self.configured) {
            (Some(me), _) => x.copy_from_slice(&me.x),
            (None, Some((_, solver, _))) => x.copy_from_slice(&with_chain!(solver, c => c.body_state())),
            (None, None) => x.fill(0.0),
        }
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        if let Some(me) = &mut self.me {
            me.x.copy_from_slice(x);
        }
    }

    fn nominals(&self, out: &mut [f64]) {
        match &self.configured {
            Some((p, _, _)) => out.copy_from_slice(&nominals(p)),
            None => out.fill(1.0), // refused parameters: the standard's default nominal
        }
    }

    /// Model Exchange: derivatives, outputs and locals at the importer's state. Co-Simulation:
    /// the locals at the current state (the outputs are current already).
    fn evaluate(&mut self, values: &mut Values, t: f64, dx: &mut [f64]) -> Result<(), String> {
        let u = self.inputs_at(values, t).ok_or("not initialised")?;
        let (p, solver, _) = self.configured.as_ref().ok_or("not initialised")?;
        let (x, steps) = match &self.me {
            Some(me) => (me.x, Some(me.steps)),
            None => (with_chain!(solver, c => c.body_state()), None),
        };
        let (rates, o) = with_chain!(solver, c => c.body_rates(p, &u, &x));
        if let Some(k) = rates.iter().position(|r| !r.is_finite()) {
            return Err(format!("the derivative of state {k} is not finite"));
        }
        dx.copy_from_slice(&rates);
        write_locals(values, &rates);
        if let Some(steps) = steps {
            write_outputs(values, &o, x[9], x[10], steps);
        }
        Ok(())
    }

    fn directional(
        &mut self,
        values: &Values,
        t: f64,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let u = self.inputs_at(values, t).ok_or("not initialised")?;
        let (p, solver, _) = self.configured.as_ref().ok_or("not initialised")?;
        let me = self.me.as_ref().ok_or("not a Model Exchange instance")?;
        let limited = values.get(V::T_em_ref).abs() > p.t_em_max;
        let dref = if limited { 0.0 } else { me.history.weight_of_now(t) };
        let jac = with_chain!(solver, c => c.body_jacobian(p, &u, &me.x, dref));
        let name = |vr: u32| VARIABLES.get(vr as usize).map_or("an unknown value reference", |v| v.name);
        let state_index = |vr: u32| variables::STATES.iter().position(|(state, _)| *state == vr);
        let column = |vr: u32| -> Result<usize, String> {
            match state_index(vr) {
                Some(k) => Ok(k),
                None if vr == V::T_ha as u32 => Ok(BODY_STATES),
                None if vr == V::T_em_ref as u32 => Ok(BODY_STATES + 1),
                None if vr == V::F_r as u32 => Ok(BODY_STATES + 2),
                None => Err(format!("known {vr} ({}) is neither a continuous state nor an input", name(vr))),
            }
        };
        // The row of an unknown: a state's is the unit vector of its column; a derivative's, or
        // T_sen's, E_stored's, F_stop's, the Jacobian's.
        let row = |vr: u32| -> Result<Result<usize, usize>, String> {
            if let Some(k) = state_index(vr) {
                return Ok(Err(k));
            }
            if let Some(k) = variables::STATES.iter().position(|(_, d)| *d == vr) {
                return Ok(Ok(k));
            }
            match vr {
                _ if vr == V::T_sen as u32 => Ok(Ok(BODY_STATES)),
                _ if vr == V::E_stored as u32 => Ok(Ok(BODY_STATES + 1)),
                _ if vr == V::F_stop as u32 => Ok(Ok(BODY_STATES + 2)),
                _ => Err(format!("unknown {vr} ({}) is neither a state derivative nor a Real output", name(vr))),
            }
        };
        for (i, &unknown) in unknowns.iter().enumerate() {
            let r = row(unknown)?;
            let mut sum = 0.0;
            for (&known, &w) in knowns.iter().zip(seed) {
                let c = column(known)?;
                sum += w * match r {
                    Ok(jac_row) => jac[jac_row][c],
                    Err(unit) => (unit == c) as u8 as f64,
                };
            }
            out[i] = sum;
        }
        Ok(())
    }

    fn accept(&mut self, values: &Values, t: f64, completed_step: bool) -> Result<(), String> {
        let (p, solver, _) = self.configured.as_ref().ok_or("not initialised")?;
        let (_, _, t_em_ref) = inputs(values, p);
        let me = self.me.get_or_insert_with(|| Exchange {
            x: with_chain!(solver, c => c.body_state()),
            history: DelayLine::new(p.t_t),
            steps: 0,
        });
        me.steps += completed_step as u64;
        me.history.record(t, t_em_ref)
    }

    fn event(&mut self, values: &Values, t: f64) -> Result<Option<f64>, String> {
        self.accept(values, t, false)?;
        let me = self.me.as_mut().ok_or("not initialised")?;
        me.history.apply_through(t);
        Ok(me.history.next_jump_after(t))
    }

    fn save_state(&self, out: &mut Vec<f64>) {
        if let Some((p, solver, dead_time)) = &self.configured {
            out.push(p.model_order as f64);
            with_chain!(solver, c => c.save(out));
            dead_time.save(out);
            // Model Exchange: a flag, then the importer's state and the reference history.
            match &self.me {
                None => out.push(0.0),
                Some(me) => {
                    out.push(1.0);
                    out.extend(me.x);
                    out.push(me.steps as f64);
                    me.history.save(out);
                }
            }
        }
    }

    fn load_state(&mut self, data: &[f64]) -> Result<(), String> {
        let (p, solver, dead_time) = self.configured.as_mut().ok_or("not configured")?;
        if data.first() != Some(&(p.model_order as f64)) {
            return Err("the stored plant state is of another model order".into());
        }
        let used = with_chain!(solver, c => c.load(&data[1..]))?;
        let rest = &data[1 + used..];
        let used_dt = dead_time.load(rest)?;
        let rest = &rest[used_dt..];
        let used_me = match rest.first() {
            Some(0.0) => {
                self.me = None;
                1
            }
            Some(&flag) if flag == 1.0 && rest.len() > 1 + BODY_STATES => {
                let mut x = [0.0; BODY_STATES];
                x.copy_from_slice(&rest[1..1 + BODY_STATES]);
                let mut history = DelayLine::new(p.t_t);
                let used = history.load(&rest[2 + BODY_STATES..])?;
                self.me = Some(Exchange { x, history, steps: rest[1 + BODY_STATES] as u64 });
                2 + BODY_STATES + used
            }
            _ => return Err("the stored plant state has no valid Model Exchange part".into()),
        };
        if used_me != rest.len() {
            return Err("the stored plant state has trailing words".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn configured() -> (EpsPlant, Values) {
        let values = Values::from_table(variables::VARIABLES);
        let mut plant = EpsPlant::default();
        plant.configure(&values).unwrap();
        (plant, values)
    }

    #[test]
    fn a_state_round_trips_and_a_bad_model_exchange_part_is_refused_not_misread() {
        // The words after the chain and the dead time: 0 for Co-Simulation, or 1, the body state,
        // the completed steps and the delay line for Model Exchange. The state bytes carry a
        // checksum, so only this layer sees such words; it must refuse them, never panic.
        let (cs, values) = configured();
        let mut cs_state = Vec::new();
        cs.save_state(&mut cs_state);
        let (mut me, _) = configured();
        me.accept(&values, 0.0, true).unwrap();
        me.accept(&values, 1e-4, true).unwrap();
        let mut me_state = Vec::new();
        me.save_state(&mut me_state);
        let flag = cs_state.len() - 1;
        assert_eq!((cs_state[flag], me_state[flag]), (0.0, 1.0));
        let (mut other, _) = configured();
        for state in [&cs_state, &me_state] {
            other.load_state(state).unwrap();
            let mut again = Vec::new();
            other.save_state(&mut again);
            assert_eq!(&again, state, "a loaded state saves as the same words");
        }
        for bad_flag in [2.0, -1.0, f64::NAN] {
            for state in [&cs_state, &me_state] {
                let mut bad = state.clone();
                bad[flag] = bad_flag;
                assert!(other.load_state(&bad).is_err(), "flag {bad_flag} accepted");
            }
        }
        for len in flag..me_state.len() {
            assert!(other.load_state(&me_state[..len]).is_err(), "truncated to {len} words accepted");
        }
        let mut longer = me_state.clone();
        longer.push(0.0);
        assert!(other.load_state(&longer).is_err());
    }
}
