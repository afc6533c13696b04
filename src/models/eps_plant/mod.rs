//! EpsPlant: the nonlinear 4-mass rack-assist EPS of sec. 2 of the seed paper (eq. 1-5) with
//! the reduced 3-, 2- and 1-mass models of sec. 2.2.
//!
//! * [`variables`]: the variable table (contract names, units, defaults).
//! * [`params`]: parameters read and checked at initialisation.
//! * [`friction`]: eq. 4 and 5.
//! * [`dynamics`]: forces on the four bodies (eq. 2a-2d), energy and power.
//! * [`reduced`]: the chain in the coordinates of the selected model order, integrated by the
//!   Rosenbrock method of the `solver` parameter (RODAS3 by default).
//! * [`dead_time`]: the exact motor dead time (eq. 2e).

pub mod dead_time;
pub mod dynamics;
pub use super::friction;
pub mod params;
pub mod reduced;
pub mod variables;

use crate::fmi::{Model, ModelInfo, Values};
use dead_time::DeadTime;
use dynamics::Inputs;
use params::Params;
use reduced::{BodyOutputs, Chain};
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
        if let Some((p, _, _)) = &self.configured {
            let (t_ha, f_r, _) = inputs(values, p);
            self.report(values, &Inputs { t_ha, f_r, t_em_ref_delayed: 0.0 });
        }
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), String> {
        let (p, solver, dead_time) = self.configured.as_mut().ok_or("not initialised")?;
        let (t_ha, f_r, t_em_ref) = inputs(values, p);
        dead_time.push(t, t_em_ref)?;
        let end = t + h;
        let mut s = t;
        let mut u = Inputs { t_ha, f_r, t_em_ref_delayed: 0.0 };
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
        dead_time.prune(end);
        self.report(values, &u);
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<f64>) {
        if let Some((p, solver, dead_time)) = &self.configured {
            out.push(p.model_order as f64);
            with_chain!(solver, c => c.save(out));
            dead_time.save(out);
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
        if used_dt != rest.len() {
            return Err("the stored plant state has trailing words".into());
        }
        Ok(())
    }
}
