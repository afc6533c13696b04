//! The 4-, 3-, 2- and 1-mass models of sec. 2.2 as one chain in reduced coordinates.
//!
//! Each body is rigidly tied to one generalised coordinate, p_b = rho_b q_g(b):
//!
//! | model | coordinates q | rigid links |
//! |---|---|---|
//! | 4-mass | phi_1, x_2, phi_3, phi_4 | none |
//! | 3-mass | phi_1, x_2, phi_4 | ball screw (phi_3 = i_sc x_2) |
//! | 2-mass | phi_1, x_2 | and belt (phi_4 = i_APA x_2) |
//! | 1-mass | x_2 | and column (phi_1 = i_pi x_2) |
//!
//! Lagrange's equations in q give M_k(q) q_k'' = sum over the bodies of group k of
//! rho_b f_b with M_k = sum rho_b^2 m_b, the exact reduction of eq. 2 (the forces of a rigid
//! link cancel). State y = [q, q', T_em] of dimension S = 2 N + 1; eq. 2e closes it.

// NaN-aware checks: `!(x > 0.0)` also refuses NaN, which `x <= 0.0` would let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::cell::Cell;

use nalgebra::{SMatrix, SVector, Vector4};

use super::dynamics::{
    body_forces, end_stop_contact, end_stop_force, powers, powers_with_friction, stored_energy, CouplingMatrices,
    Inputs, Motion, RigidCouplings,
};
use super::params::{Params, TORSION_BAR};
use crate::numerics::lu::{inverse4, Lu};
use crate::numerics::rosenbrock::{self, LinearSolve, StiffOde, Tolerances};

/// Absolute tolerances are rel_tol times these rack-equivalent scales of position (m) and
/// speed (m/s), referred to each coordinate by its ratio to the rack. The speed scale is a
/// slow creep's, not a steering speed's: while the rack sticks or creeps, the absolute part is
/// what controls the error, and a local error there moves the sticking position for good. At
/// 0.5 m/s (until 2026-12-17) 10 of 500 members of the property family with long still phases
/// ended up to 3.5e-3 of v_r's range off at rel_tol 1e-6; at 0.01 m/s none over 1e-3 (worst
/// 3.0e-4), for 19 % more internal steps than at 0.05 m/s (validation/plant_family.py).
const RACK_POSITION_SCALE: f64 = 0.01;
const RACK_SPEED_SCALE: f64 = 0.01;
/// T_em is exact within a step (see `ChainOde`) and set to its exact value after every step, so
/// its bookkeeping slot takes no part in the error control.
const ATOL_MOTOR_TORQUE: f64 = 1e3;
/// Largest internal step (s).
const H_MAX: f64 = 5e-3;
/// Most internal steps per integration segment (about a second of CPU): a communication step
/// of hours, or parameters that make the plant absurdly stiff, end in an error, not a hang.
const MAX_STEPS: u32 = 2_000_000;

/// Body-to-coordinate map of one model order.
#[derive(Clone, Copy, Debug)]
pub struct Lumping<const N: usize> {
    pub group: [usize; 4],
    pub ratio: [f64; 4],
    pub rigid: RigidCouplings,
    /// M_k of each coordinate without the rack's share rho_2^2 m_2(x_2), which is added per
    /// evaluation, and 1 / M_k for the coordinates that do not carry the rack (constant).
    fixed_mass: [f64; N],
    fixed_inverse: [f64; N],
    /// The constant part of K and D for this model's rigid links.
    pub couplings: CouplingMatrices,
}

impl<const N: usize> Lumping<N> {
    pub fn new(p: &Params) -> Self {
        let (i_pi, i_sc, i_apa) = (p.i_pi, p.i_sc, p.i_apa());
        let (group, ratio) = match N {
            4 => ([0, 1, 2, 3], [1.0, 1.0, 1.0, 1.0]),
            3 => ([0, 1, 1, 2], [1.0, 1.0, i_sc, 1.0]),
            2 => ([0, 1, 1, 1], [1.0, 1.0, i_sc, i_apa]),
            1 => ([0, 0, 0, 0], [i_pi, 1.0, i_sc, i_apa]),
            _ => unreachable!("model order {N}"),
        };
        let rigid = p.couplings.map(|cp| group[cp.a] == group[cp.b]);
        let mut fixed_mass = [0.0; N];
        for b in [0, 2, 3] {
            fixed_mass[group[b]] += ratio[b] * ratio[b] * p.inertia[b];
        }
        let fixed_inverse = fixed_mass.map(|m| 1.0 / m);
        let couplings = CouplingMatrices::new(p, &rigid);
        Lumping { group, ratio, rigid, fixed_mass, fixed_inverse, couplings }
    }

    /// Index of the rack's coordinate.
    pub fn rack(&self) -> usize {
        self.group[1]
    }

    pub fn bodies(&self, q: &SVector<f64, N>) -> Vector4<f64> {
        if N == 4 {
            // The 4-mass model's coordinates are the bodies' (group b = b, ratio 1).
            return Vector4::from_fn(|b, _| q[b]);
        }
        Vector4::from_fn(|b, _| self.ratio[b] * q[self.group[b]])
    }

    /// The bodies' motion for the state y = [q, q', T_em].
    pub fn motion<const S: usize>(&self, y: &SVector<f64, S>) -> Motion {
        let q = y.fixed_rows::<N>(0).into_owned();
        let qd = y.fixed_rows::<N>(N).into_owned();
        Motion { pos: self.bodies(&q), vel: self.bodies(&qd), t_em: y[2 * N] }
    }

    /// M_k(x_2) = sum rho_b^2 m_b and dM_rack/dx_2.
    pub fn masses(&self, p: &Params, x: f64) -> (SVector<f64, N>, f64) {
        self.masses_with(p.rack_mass(x))
    }

    /// [`Self::masses`] with the rack's mass (m_2, dm_2/dx_2, ..) already evaluated.
    pub fn masses_with(&self, (m2, dm2, _): (f64, f64, f64)) -> (SVector<f64, N>, f64) {
        let mut out = SVector::<f64, N>::from(self.fixed_mass);
        out[self.group[1]] += self.ratio[1] * self.ratio[1] * m2;
        (out, dm2)
    }

    /// 1 / M_k for the masses of [`Self::masses_with`]: one division, for the rack's coordinate.
    pub fn inverse_masses(&self, mass: &SVector<f64, N>) -> SVector<f64, N> {
        let mut inv = SVector::<f64, N>::from(self.fixed_inverse);
        let r = self.group[1];
        inv[r] = 1.0 / mass[r];
        inv
    }
}

/// The ODE of one integration segment. The motor torque follows eq. 2e exactly: with the
/// delayed reference constant over the segment, T_em(t) = T_ref + (T_em(0) - T_ref) e^(-t/tau),
/// so the mechanical equations see T_em as a known function of time (a non-autonomous ODE), not
/// as a state that the integrator approximates. The state keeps T_em's slot for bookkeeping:
/// its derivative is the exact one and `advance` sets the exact value after every step.
struct ChainOde<'a, const N: usize> {
    p: &'a Params,
    lump: &'a Lumping<N>,
    u: Inputs,
    /// T_em at the start of the segment (N m).
    t_em_start: f64,
    /// Sampled by every linearisation (see [`PowerQuadrature`]).
    quadrature: Cell<PowerQuadrature>,
    /// The last (t, T_em(t)): a step's end time is its last stages' time, the accepted state's
    /// T_em and the next step's start, so one exponential per step serves all four.
    t_em_cache: Cell<(f64, f64)>,
    /// The real-time mode integrates a communication step without splitting it: the instants
    /// (from the segment's start) at which the delayed reference changes inside it, with the
    /// reference from then on. None in the adaptive mode, whose segments end there.
    switches: [(f64, f64); MAX_SWITCHES],
    n_switches: usize,
}

/// The most changes of the delayed reference inside one real-time communication step: one per
/// communication step of the inputs' own step size, so a few when a step is longer than those
/// before it.
pub const MAX_SWITCHES: usize = 8;

/// Trapezoidal quadrature of the input and the dissipated power over the internal steps
/// (J). A step's end is the next step's start, where the linearisation evaluates the friction
/// anyway: so an accepted step leaves only its length pending, and the next linearisation (or
/// the end of the segment) closes it with the powers there. A rejected step's retry samples
/// the same state again, which changes nothing.
#[derive(Clone, Copy, Debug, Default)]
struct PowerQuadrature {
    w_in: f64,
    w_diss: f64,
    /// (input, dissipated) power at the start of the pending step, W.
    at_start: Option<(f64, f64)>,
    pending: Option<f64>,
}

impl PowerQuadrature {
    /// With the powers at the current state: closes the pending step, or starts the first.
    fn sampled(self, power: (f64, f64)) -> Self {
        match (self.at_start, self.pending) {
            (Some(start), Some(dt)) => PowerQuadrature {
                w_in: self.w_in + 0.5 * dt * (start.0 + power.0),
                w_diss: self.w_diss + 0.5 * dt * (start.1 + power.1),
                at_start: Some(power),
                pending: None,
            },
            (None, _) => PowerQuadrature { at_start: Some(power), ..self },
            (Some(_), None) => self,
        }
    }
}

/// The Jacobian of the chain has the block form `[[0, I, 0], [A21, A22, 0], [0, 0, 0]]`
/// (positions, speeds, T_em's bookkeeping slot); `a` = d(acceleration)/dT_em gives the time
/// derivative of f through T_em(t); `power` is the by-product for the energy balance.
struct Blocks<const N: usize> {
    a21: SMatrix<f64, N, N>,
    a22: SMatrix<f64, N, N>,
    a: SVector<f64, N>,
    power: (f64, f64),
}

impl<const N: usize> Blocks<N> {
    fn zeros() -> Self {
        Blocks { a21: SMatrix::zeros(), a22: SMatrix::zeros(), a: SVector::zeros(), power: (0.0, 0.0) }
    }
}

/// eq. 2e solved exactly: T_em a time t after it was `start`, with the delayed reference held.
fn motor_torque(start: f64, reference: f64, tau: f64, t: f64) -> f64 {
    reference + (start - reference) * rfo_core::math::exp(-t / tau)
}

impl<'a, const N: usize> ChainOde<'a, N> {
    fn new(p: &'a Params, lump: &'a Lumping<N>, u: Inputs, t_em_start: f64) -> Self {
        let t_em_cache = Cell::new((f64::NAN, f64::NAN));
        let switches = [(0.0, 0.0); MAX_SWITCHES];
        ChainOde { p, lump, u, t_em_start, quadrature: Cell::default(), t_em_cache, switches, n_switches: 0 }
    }

    /// T_em at time t of the segment (eq. 2e, exact: an exponential per piece of constant
    /// delayed reference) and its rate.
    fn t_em_at(&self, t: f64) -> (f64, f64) {
        let tau = self.p.tau_em;
        // The piece t falls in: its start, T_em there and the reference over it.
        let (mut t0, mut start, mut r) = (0.0, self.t_em_start, self.u.t_em_ref_delayed);
        for &(b, next) in &self.switches[..self.n_switches] {
            if t < b {
                break;
            }
            start = motor_torque(start, r, tau, b - t0);
            (t0, r) = (b, next);
        }
        let (cached_t, cached) = self.t_em_cache.get();
        let t_em = if t == cached_t {
            cached
        } else {
            let t_em = motor_torque(start, r, tau, t - t0);
            self.t_em_cache.set((t, t_em));
            t_em
        };
        (t_em, (r - t_em) / tau)
    }

    /// f(t, y), and the Jacobian's blocks into `jac` when given.
    fn eval<const S: usize>(&self, t: f64, y: &SVector<f64, S>, jac: Option<&mut Blocks<N>>) -> SVector<f64, S> {
        match jac {
            Some(j) => self.eval_with::<S, true>(t, y, Some(j)),
            None => self.eval_with::<S, false>(t, y, None),
        }
    }

    /// [`Self::eval`] compiled once with (`JAC`) and once without the Jacobian: the stages
    /// that need no Jacobian skip building the force derivatives altogether.
    #[inline(always)]
    fn eval_with<const S: usize, const JAC: bool>(
        &self,
        t: f64,
        y: &SVector<f64, S>,
        jac: Option<&mut Blocks<N>>,
    ) -> SVector<f64, S> {
        let l = self.lump;
        let (t_em, t_em_rate) = self.t_em_at(t);
        let m = Motion { t_em, ..l.motion(y) };
        let bf = body_forces::<JAC>(self.p, &l.rigid, &l.couplings, &m, &self.u);
        let mut gen_force = SVector::<f64, N>::zeros();
        if N == 4 {
            gen_force.copy_from_slice(bf.f.as_slice());
        } else {
            for b in 0..4 {
                gen_force[l.group[b]] += l.ratio[b] * bf.f[b];
            }
        }
        let (mass, dm_rack) = l.masses_with(bf.rack_mass);
        let inv_mass = l.inverse_masses(&mass);
        let mut dy = SVector::<f64, S>::zeros();
        for k in 0..N {
            dy[k] = y[N + k];
            dy[N + k] = gen_force[k] * inv_mass[k];
        }
        dy[2 * N] = t_em_rate;
        if let Some(j) = jac {
            if N == 4 {
                // Identity lumping: row a of K and D over the body's mass.
                for a in 0..4 {
                    for b in 0..4 {
                        j.a21[(a, b)] = inv_mass[a] * bf.k[(a, b)];
                        j.a22[(a, b)] = inv_mass[a] * bf.d[(a, b)];
                    }
                }
            } else {
                j.a21.fill(0.0);
                j.a22.fill(0.0);
                for a in 0..4 {
                    for b in 0..4 {
                        let (ga, gb) = (l.group[a], l.group[b]);
                        let w = l.ratio[a] * l.ratio[b] * inv_mass[ga];
                        j.a21[(ga, gb)] += w * bf.k[(a, b)];
                        j.a22[(ga, gb)] += w * bf.d[(a, b)];
                    }
                }
            }
            let r = l.rack();
            j.a21[(r, r)] -= gen_force[r] * dm_rack * inv_mass[r] * inv_mass[r];
            j.a.fill(0.0);
            let g4 = l.group[3];
            j.a[g4] = l.ratio[3] * inv_mass[g4];
            j.power = powers_with_friction(self.p, &l.rigid, &m, &self.u, &bf.friction);
        }
        dy
    }
}

/// (I - g h J) x = b by block elimination: with x = [x1, x2, x3], x3 = b3,
/// x2 from (I - gh A22 - (gh)^2 A21) x2 = b2 + gh A21 b1, x1 = b1 + gh x2. One N x N
/// factorisation instead of (2N+1) x (2N+1), inverted once per step: the stages' solves are
/// then products with no substitution chain (the chain of four solves was a fifth of a step's
/// time). The Schur matrix is I plus terms of order gh and (gh)^2 and well conditioned at the
/// steps the controller takes, so the inverse's products agree with the substitutions to
/// rounding (a unit test compares the two).
pub struct ChainLinear<const N: usize> {
    inverse: SMatrix<f64, N, N>,
    a21: SMatrix<f64, N, N>,
    gh: f64,
}

impl<const N: usize, const S: usize> LinearSolve<S> for ChainLinear<N> {
    fn solve(&self, b: &SVector<f64, S>) -> SVector<f64, S> {
        let b1 = b.fixed_rows::<N>(0).into_owned();
        let b2 = b.fixed_rows::<N>(N).into_owned();
        let x3 = b[2 * N];
        let x2 = self.inverse * (b2 + self.a21 * b1 * self.gh);
        let x1 = b1 + x2 * self.gh;
        let mut x = SVector::<f64, S>::zeros();
        x.fixed_rows_mut::<N>(0).copy_from(&x1);
        x.fixed_rows_mut::<N>(N).copy_from(&x2);
        x[2 * N] = x3;
        x
    }
}

impl<const N: usize, const S: usize> StiffOde<S> for ChainOde<'_, N> {
    type Linear = ChainLinear<N>;

    fn rhs(&self, t: f64, y: &SVector<f64, S>) -> SVector<f64, S> {
        self.eval(t, y, None)
    }

    fn linearize(
        &self,
        t: f64,
        y: &SVector<f64, S>,
        gh: f64,
    ) -> (SVector<f64, S>, SVector<f64, S>, Option<ChainLinear<N>>) {
        let mut j = Blocks::zeros();
        let f = self.eval(t, y, Some(&mut j));
        self.quadrature.update(|q| q.sampled(j.power));
        // df/dt through T_em(t): the accelerations a T_em', and T_em'' = -T_em' / tau.
        let t_em_rate = f[2 * N];
        let mut ft = SVector::<f64, S>::zeros();
        for k in 0..N {
            ft[N + k] = j.a[k] * t_em_rate;
        }
        ft[2 * N] = -t_em_rate / self.p.tau_em;
        let schur = SMatrix::<f64, N, N>::identity() - j.a22 * gh - j.a21 * (gh * gh);
        let inverse = if N == 4 {
            // The 4-mass default: the adjugate inverse, no pivot search (see `inverse4`).
            let m4 = nalgebra::Matrix4::from_fn(|i, k| schur[(i, k)]);
            inverse4(&m4).map(|inv| SMatrix::<f64, N, N>::from_fn(|i, k| inv[(i, k)]))
        } else {
            Lu::new(&schur).map(|lu| lu.inverse())
        };
        let linear = inverse.map(|inverse| ChainLinear { inverse, a21: j.a21, gh });
        (f, ft, linear)
    }
}

/// Number of states of the body state (see [`Chain::body_state`]).
pub const BODY_STATES: usize = 11;
/// [positions (4), speeds (4), T_em, W_in, W_diss].
pub type BodyState = [f64; BODY_STATES];
/// Columns of [`Chain::body_jacobian`]: the body states, then T_ha, T_em_ref, F_r.
pub const JAC_COLS: usize = BODY_STATES + 3;
/// Rows of [`Chain::body_jacobian`]: the state derivatives, then T_sen, E_stored, F_stop.
pub const JAC_ROWS: usize = BODY_STATES + 3;
pub type BodyJacobian = [[f64; JAC_COLS]; JAC_ROWS];

/// What the plant reports at a communication point.
#[derive(Clone, Copy, Debug, Default)]
pub struct BodyOutputs {
    pub pos: [f64; 4],
    pub vel: [f64; 4],
    pub t_em: f64,
    pub t_sen: f64,
    pub energy: f64,
    /// End-stop force on the rack, signed like F_r (N).
    pub f_stop: f64,
}

/// State and integrator of one model order: N coordinates, S = 2 N + 1 states.
#[derive(Clone, Debug)]
pub struct Chain<const N: usize, const S: usize> {
    lump: Lumping<N>,
    y: SVector<f64, S>,
    tol: Tolerances<S>,
    h_next: f64,
    /// Integrals of input and dissipated power (J), trapezoidal over internal steps; closed at
    /// communication points (see [`Self::close_power_quadrature`]).
    pub w_in: f64,
    pub w_diss: f64,
    /// The quadrature between two segments of one communication step, its last step still
    /// open: inside a communication step T_ha and F_r are held and T_em is continuous, so the
    /// next segment's first linearisation samples the powers that close it (at a communication
    /// point the inputs change and the outputs need W_in and W_diss, so it is closed there).
    open: Option<PowerQuadrature>,
    pub steps: u64,
}

impl<const N: usize, const S: usize> Chain<N, S> {
    const SIZE_OK: () = assert!(S == 2 * N + 1, "state size must be 2 N + 1");

    /// At rest with relaxed springs at x_r = x_r_start.
    pub fn new(p: &Params) -> Self {
        #[allow(clippy::let_unit_value)]
        let _ = Self::SIZE_OK;
        let lump = Lumping::<N>::new(p);
        let to_rack = p.rigid_ratios();
        // With every link relaxed, p_b = to_rack_b x_2 and p_b = rho_b q_k: q_k / x_2 follows.
        let mut lead_ratio = [1.0; N];
        for b in 0..4 {
            lead_ratio[lump.group[b]] = to_rack[b] / lump.ratio[b];
        }
        let mut y = SVector::<f64, S>::zeros();
        let mut atol = SVector::<f64, S>::zeros();
        for k in 0..N {
            y[k] = p.x_r_start * lead_ratio[k];
            atol[k] = p.rel_tol * RACK_POSITION_SCALE * lead_ratio[k];
            atol[N + k] = p.rel_tol * RACK_SPEED_SCALE * lead_ratio[k];
        }
        atol[2 * N] = ATOL_MOTOR_TORQUE;
        Chain {
            lump,
            y,
            tol: Tolerances {
                rtol: p.rel_tol,
                atol,
                h_max: H_MAX,
                max_steps: MAX_STEPS,
                method: rosenbrock::METHODS[p.solver - 1],
            },
            h_next: 1e-4,
            w_in: 0.0,
            w_diss: 0.0,
            open: None,
            steps: 0,
        }
    }

    /// Integrates one segment of constant inputs. Segments of one communication step follow one
    /// another; [`Self::close_power_quadrature`] ends the step.
    pub fn advance(&mut self, p: &Params, u: Inputs, span: f64) -> Result<(), String> {
        self.segment(p, u, &[], span, None)
    }

    /// The real-time mode's communication step: `substeps` fixed steps over `span` with the
    /// inputs `u`, the delayed reference switching at `switches` (time from the start, reference
    /// from then on) inside the step; no error control, the same work whatever the inputs.
    pub fn advance_fixed(
        &mut self,
        p: &Params,
        u: Inputs,
        switches: &[(f64, f64)],
        span: f64,
        substeps: u32,
    ) -> Result<(), String> {
        if switches.len() > MAX_SWITCHES {
            return Err(format!(
                "the delayed motor torque reference changes {} times inside one step (at most {MAX_SWITCHES} in the real-time mode: a step far longer than the ones before it)",
                switches.len()
            ));
        }
        self.segment(p, u, switches, span, Some(substeps))
    }

    /// One segment, adaptive (`substeps` None) or in a fixed number of steps, with the power
    /// quadrature carried on from the segment before and T_em set exact after every step.
    fn segment(
        &mut self,
        p: &Params,
        u: Inputs,
        switches: &[(f64, f64)],
        span: f64,
        substeps: Option<u32>,
    ) -> Result<(), String> {
        let start =
            self.open.take().unwrap_or(PowerQuadrature { w_in: self.w_in, w_diss: self.w_diss, ..Default::default() });
        let mut ode = ChainOde { quadrature: Cell::new(start), ..ChainOde::new(p, &self.lump, u, self.y[2 * N]) };
        ode.switches[..switches.len()].copy_from_slice(switches);
        ode.n_switches = switches.len();
        let on_step = |t_end: f64, _: &SVector<f64, S>, y1: &mut SVector<f64, S>, dt: f64| {
            y1[2 * N] = ode.t_em_at(t_end).0;
            ode.quadrature.update(|q| PowerQuadrature { pending: Some(dt), ..q });
        };
        let stats = match substeps {
            None => rosenbrock::integrate(&ode, &mut self.y, span, &mut self.h_next, &self.tol, on_step)?,
            Some(n) => rosenbrock::fixed(&ode, &mut self.y, span, n, self.tol.method, on_step)?,
        };
        self.open = Some(ode.quadrature.get());
        self.steps += stats.accepted as u64;
        Ok(())
    }

    /// Closes the power quadrature at the current state with the inputs `u` of the last
    /// segment: W_in and W_diss are then those of the communication point.
    pub fn close_power_quadrature(&mut self, p: &Params, u: &Inputs) {
        if let Some(mut quadrature) = self.open.take() {
            if quadrature.pending.is_some() {
                quadrature = quadrature.sampled(powers(p, &self.lump.rigid, &self.lump.motion(&self.y), u));
            }
            self.w_in = quadrature.w_in;
            self.w_diss = quadrature.w_diss;
        }
    }

    pub fn outputs(&self, p: &Params, u: &Inputs) -> BodyOutputs {
        self.outputs_of(p, u, &self.y)
    }

    /// The outputs at the chain state `y`.
    fn outputs_of(&self, p: &Params, u: &Inputs, y: &SVector<f64, S>) -> BodyOutputs {
        let m = self.lump.motion(y);
        let t_sen = if self.lump.rigid[TORSION_BAR] {
            // 1-mass model: what the rigid column passes on, T_ha - T_f,1 - J_1 phi_1''.
            let ode = ChainOde::new(p, &self.lump, *u, y[2 * N]);
            let dy = ode.eval::<S>(0.0, y, None);
            let phi1_acc = self.lump.ratio[0] * dy[N];
            u.t_ha - p.friction[0].eval(m.vel[0]).0 - p.inertia[0] * phi1_acc
        } else {
            let cp = &p.couplings[TORSION_BAR];
            cp.c * cp.stretch(&m.pos) // eq. 6
        };
        BodyOutputs {
            pos: m.pos.into(),
            vel: m.vel.into(),
            t_em: m.t_em,
            t_sen,
            energy: stored_energy(p, &self.lump.rigid, &m),
            f_stop: end_stop_force(p, m.pos[1], m.vel[1]),
        }
    }

    /// The body state [positions (4), speeds (4), T_em, W_in, W_diss] of the chain's state: what
    /// Model Exchange integrates (see `variables::STATES`) and what the locals are computed from.
    pub fn body_state(&self) -> BodyState {
        let m = self.lump.motion(&self.y);
        let mut x = [0.0; BODY_STATES];
        x[..4].copy_from_slice(m.pos.as_slice());
        x[4..8].copy_from_slice(m.vel.as_slice());
        x[8] = m.t_em;
        x[9] = self.w_in;
        x[10] = self.w_diss;
        x
    }

    /// The chain state of a body state: each coordinate from the first body of its group.
    fn chain_state(&self, x: &BodyState) -> SVector<f64, S> {
        let mut y = SVector::<f64, S>::zeros();
        for k in 0..N {
            let b = self.lump.group.iter().position(|g| *g == k).expect("every coordinate has a body");
            y[k] = x[b] / self.lump.ratio[b];
            y[N + k] = x[4 + b] / self.lump.ratio[b];
        }
        y[2 * N] = x[8];
        y
    }

    /// Derivatives of the body state (eq. 2a-2e, the powers for W_in and W_diss) and the outputs,
    /// at inputs `u` (with the delayed reference in force). Rigidly linked bodies get
    /// proportional derivatives, so their states stay proportional.
    pub fn body_rates(&self, p: &Params, u: &Inputs, x: &BodyState) -> (BodyState, BodyOutputs) {
        let y = self.chain_state(x);
        let ode = ChainOde::new(p, &self.lump, *u, x[8]);
        let dy = ode.eval::<S>(0.0, &y, None);
        let mut dx = [0.0; BODY_STATES];
        for b in 0..4 {
            dx[b] = x[4 + b];
            dx[4 + b] = self.lump.ratio[b] * dy[N + self.lump.group[b]];
        }
        dx[8] = dy[2 * N];
        let m = self.lump.motion(&y);
        (dx[9], dx[10]) = powers(p, &self.lump.rigid, &m, u);
        let mut o = self.outputs_of(p, u, &y);
        o.pos.copy_from_slice(&x[..4]);
        o.vel.copy_from_slice(&x[4..8]);
        o.t_em = x[8];
        (dx, o)
    }

    /// The analytic Jacobian of Model Exchange at the body state `x`: rows are the 11 state
    /// derivatives, then T_sen, E_stored and F_stop; columns the 11 states, then T_ha, T_em_ref
    /// and F_r (see [`JAC_COLS`]). `dref_dnow` is d(delayed reference)/d(current T_em_ref) (1 with
    /// no dead time, 0 with one longer than the importer's step; the torque limit is the
    /// caller's). Built from the blocks the Co-Simulation integrator uses (eq. 2a-2d), eq. 2e, and
    /// the power, energy and end-stop formulas of `dynamics`.
    pub fn body_jacobian(&self, p: &Params, u: &Inputs, x: &BodyState, dref_dnow: f64) -> BodyJacobian {
        let l = &self.lump;
        let y = self.chain_state(x);
        let ode = ChainOde::new(p, l, *u, x[8]);
        let mut blocks = Blocks::zeros();
        ode.eval::<S>(0.0, &y, Some(&mut blocks));
        let m = l.motion(&y);
        let (mass, dm) = l.masses(p, m.pos[1]);
        let lead: [usize; N] =
            std::array::from_fn(|k| l.group.iter().position(|g| *g == k).expect("a body per coordinate"));
        // Body b's position and speed follow the state of its group's first body: (column, factor).
        let via = |b: usize| (lead[l.group[b]], l.ratio[b] / l.ratio[lead[l.group[b]]]);
        let mut jac = [[0.0; JAC_COLS]; JAC_ROWS];
        let (t_ha, t_em_ref, f_r) = (BODY_STATES, BODY_STATES + 1, BODY_STATES + 2);
        for b in 0..4 {
            jac[b][4 + b] = 1.0; // positions' derivatives are the speed states
            let g = l.group[b];
            for (k, &c) in lead.iter().enumerate() {
                jac[4 + b][c] += l.ratio[b] * blocks.a21[(g, k)] / l.ratio[c];
                jac[4 + b][4 + c] += l.ratio[b] * blocks.a22[(g, k)] / l.ratio[c];
            }
            jac[4 + b][8] = l.ratio[b] * blocks.a[g];
            if l.group[0] == g {
                jac[4 + b][t_ha] = l.ratio[b] * l.ratio[0] / mass[g];
            }
            if l.group[1] == g {
                jac[4 + b][f_r] = -l.ratio[b] * l.ratio[1] / mass[g];
            }
        }
        jac[8][8] = -1.0 / p.tau_em; // eq. 2e
        jac[8][t_em_ref] = dref_dnow / p.tau_em;
        // Gradients with respect to the bodies' positions and speeds, then mapped to the states.
        let add = |jac: &mut BodyJacobian, row: usize, d_pos: [f64; 4], d_vel: [f64; 4]| {
            for b in 0..4 {
                let (c, factor) = via(b);
                jac[row][c] += d_pos[b] * factor;
                jac[row][4 + c] += d_vel[b] * factor;
            }
        };
        let (pos, vel) = (m.pos, m.vel);
        // P_in = T_ha w_1 - F_r v_2 + T_em w_4.
        add(&mut jac, 9, [0.0; 4], [u.t_ha, -u.f_r, 0.0, m.t_em]);
        jac[9][8] += vel[3];
        jac[9][t_ha] += vel[0];
        jac[9][f_r] -= vel[1];
        // P_diss: friction, dampers, end stop.
        let mut d_vel = [0.0; 4];
        let mut d_pos = [0.0; 4];
        let mut slope0 = 0.0;
        for b in 0..4 {
            let (force, slope) = p.friction[b].eval(vel[b]);
            d_vel[b] += force + slope * vel[b];
            if b == 0 {
                slope0 = slope;
            }
        }
        for (cp, rigid) in p.couplings.iter().zip(&l.rigid) {
            if !*rigid {
                let stretch = cp.stretch(&vel);
                d_vel[cp.a] += 2.0 * cp.d * stretch * cp.alpha_a;
                d_vel[cp.b] += 2.0 * cp.d * stretch * cp.alpha_b;
            }
        }
        let contact = end_stop_contact(p, pos[1], vel[1]);
        match contact {
            Some((_, true)) => d_vel[1] += 2.0 * p.b_stop * vel[1],
            Some((side, false)) => {
                let depth = pos[1].abs() - p.x_r_max;
                d_vel[1] += -p.c_stop * depth * side;
                d_pos[1] += -p.c_stop * vel[1];
            }
            None => {}
        }
        add(&mut jac, 10, d_pos, d_vel);
        // T_sen (eq. 6), or in the 1-mass model T_ha - T_f,1 - J_1 phi_1''.
        if l.rigid[TORSION_BAR] {
            jac[11] = jac[4].map(|d| -p.inertia[0] * d);
            jac[11][t_ha] += 1.0;
            add(&mut jac, 11, [0.0; 4], [-slope0, 0.0, 0.0, 0.0]);
        } else {
            let cp = &p.couplings[TORSION_BAR];
            let mut d = [0.0; 4];
            d[cp.a] += cp.c * cp.alpha_a;
            d[cp.b] += cp.c * cp.alpha_b;
            add(&mut jac, 11, d, [0.0; 4]);
        }
        // E_stored: kinetic (with the rack mass m_2(x_2)), springs, end stop.
        let masses = [p.inertia[0], p.rack_mass(pos[1]).0, p.inertia[2], p.inertia[3]];
        let mut d_vel = [0.0; 4];
        let mut d_pos = [0.0; 4];
        for b in 0..4 {
            d_vel[b] = masses[b] * vel[b];
        }
        d_pos[1] += 0.5 * dm * vel[1] * vel[1];
        for (cp, rigid) in p.couplings.iter().zip(&l.rigid) {
            if !*rigid {
                let stretch = cp.stretch(&pos);
                d_pos[cp.a] += cp.c * stretch * cp.alpha_a;
                d_pos[cp.b] += cp.c * stretch * cp.alpha_b;
            }
        }
        if contact.is_some() {
            d_pos[1] += p.c_stop * (pos[1].abs() - p.x_r_max) * pos[1].signum();
        }
        add(&mut jac, 12, d_pos, d_vel);
        // F_stop = side * push while the stop pushes.
        if let Some((_, true)) = contact {
            let (mut d_pos, mut d_vel) = ([0.0; 4], [0.0; 4]);
            d_pos[1] = p.c_stop;
            d_vel[1] = p.b_stop;
            add(&mut jac, 13, d_pos, d_vel);
        }
        jac
    }

    pub fn save(&self, out: &mut Vec<f64>) {
        out.extend(self.y.iter());
        out.extend([self.h_next, self.w_in, self.w_diss, self.steps as f64]);
    }

    /// Reads what `save` wrote; returns the number of words used.
    pub fn load(&mut self, data: &[f64]) -> Result<usize, String> {
        let n = S + 4;
        if data.len() < n {
            return Err(format!("plant state: {} words, expected at least {n}", data.len()));
        }
        self.y.copy_from_slice(&data[..S]);
        self.h_next = data[S];
        self.w_in = data[S + 1];
        self.w_diss = data[S + 2];
        self.steps = data[S + 3] as u64;
        if !(self.h_next > 0.0) || !self.y.iter().all(|x| x.is_finite()) {
            return Err("plant state: non-finite state or step size".into());
        }
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::Values;
    use crate::models::eps_plant::variables::{V, VARIABLES};

    fn params() -> Params {
        let mut v = Values::from_table(VARIABLES);
        v.set(V::x_r_max, 0.01); // so that the state below is in the end stop
        Params::from_values(&v).unwrap()
    }

    /// The analytic Jacobian blocks against central differences of the right-hand side, at a
    /// state with every body moving, in the end stop, away from the friction's kinks.
    fn check<const N: usize, const S: usize>() {
        let p = params();
        let lump = Lumping::<N>::new(&p);
        let u = Inputs { t_ha: 0.7, f_r: -300.0, t_em_ref_delayed: 1.1 };
        let ode = ChainOde::new(&p, &lump, u, 0.4);
        let mut y = SVector::<f64, S>::zeros();
        let to_rack = p.rigid_ratios();
        for (b, rack_ratio) in to_rack.iter().enumerate() {
            let k = lump.group[b];
            let q = rack_ratio / lump.ratio[b];
            y[k] = 0.0123 * q * (1.0 + 1e-4 * b as f64);
            y[N + k] = 0.0371 * q * (1.0 - 2e-4 * b as f64);
        }
        y[2 * N] = 0.4;
        let t = 3e-4;
        let mut blocks = Blocks::zeros();
        ode.eval::<S>(t, &y, Some(&mut blocks));
        // df/dt through the exact T_em(t), against a central difference in time.
        let (_, ft, _) = StiffOde::<S>::linearize(&ode, t, &y, 1e-4);
        let dt = 1e-8;
        let fd_t = (ode.eval::<S>(t + dt, &y, None) - ode.eval::<S>(t - dt, &y, None)) / (2.0 * dt);
        for k in 0..S {
            let scale = fd_t[k].abs().max(ft[k].abs()).max(1e-6);
            assert!(
                (fd_t[k] - ft[k]).abs() <= 1e-5 * scale,
                "order {N}: df[{k}]/dt: fd {} analytic {}",
                fd_t[k],
                ft[k]
            );
        }
        assert!(ft.norm() > 0.0);
        for j in 0..S {
            let step = 1e-7 * y[j].abs().max(1e-6);
            let mut up = y;
            let mut down = y;
            up[j] += step;
            down[j] -= step;
            let fd = (ode.eval::<S>(t, &up, None) - ode.eval::<S>(t, &down, None)) / (2.0 * step);
            for k in 0..N {
                // T_em's slot is bookkeeping: the accelerations depend on T_em(t), not on it.
                let analytic = if j < N {
                    blocks.a21[(k, j)]
                } else if j < 2 * N {
                    blocks.a22[(k, j - N)]
                } else {
                    0.0
                };
                let scale = fd[N + k].abs().max(analytic.abs()).max(1e-9);
                assert!(
                    (fd[N + k] - analytic).abs() <= 1e-5 * scale,
                    "order {N}: d acc[{k}] / d y[{j}]: fd {} analytic {analytic}",
                    fd[N + k]
                );
            }
        }
    }

    /// Model Exchange: the body Jacobian (state derivatives, T_sen, E_stored, F_stop against the
    /// states and inputs) against central differences of `body_rates`, in the end stop, every
    /// body moving, T_t = 0 (so that T_em_ref acts at once: `dref_dnow` = 1).
    fn check_body_jacobian<const N: usize, const S: usize>() {
        let p = params();
        let chain = Chain::<N, S>::new(&p);
        let mut x: BodyState = [0.0; BODY_STATES];
        let to_rack = p.rigid_ratios();
        for b in 0..4 {
            // Consistent with the rigid links: p_b = to_rack_b x_2 (plus a stretch where elastic).
            let stretch = if chain.lump.rigid.iter().all(|r| *r) { 0.0 } else { 1e-4 * b as f64 };
            x[b] = 0.0123 * to_rack[b] * (1.0 + stretch);
            x[4 + b] = 0.0371 * to_rack[b] * (1.0 - stretch);
        }
        x[8] = 0.4;
        x[9] = 2.0;
        x[10] = 1.0;
        let u = [0.7, 1.1, -300.0]; // T_ha, T_em_ref, F_r
        let inputs = |u: &[f64; 3]| Inputs { t_ha: u[0], f_r: u[2], t_em_ref_delayed: u[1] };
        let jac = chain.body_jacobian(&p, &inputs(&u), &x, 1.0);
        let outputs = |x: &BodyState, u: &[f64; 3]| -> [f64; JAC_ROWS] {
            let (dx, o) = chain.body_rates(&p, &inputs(u), x);
            let mut y = [0.0; JAC_ROWS];
            y[..BODY_STATES].copy_from_slice(&dx);
            y[BODY_STATES] = o.t_sen;
            y[BODY_STATES + 1] = o.energy;
            y[BODY_STATES + 2] = o.f_stop;
            y
        };
        let lead: Vec<usize> = (0..N).map(|k| chain.lump.group.iter().position(|g| *g == k).unwrap()).collect();
        for c in 0..JAC_COLS {
            // Only a group's first body moves its coordinate: the other bodies' columns are zero.
            let mut up = (x, u);
            let mut down = (x, u);
            let step =
                if c < BODY_STATES { 1e-7 * x[c].abs().max(1e-6) } else { 1e-7 * u[c - BODY_STATES].abs().max(1e-3) };
            if c < BODY_STATES {
                up.0[c] += step;
                down.0[c] -= step;
            } else {
                up.1[c - BODY_STATES] += step;
                down.1[c - BODY_STATES] -= step;
            }
            let (yu, yd) = (outputs(&up.0, &up.1), outputs(&down.0, &down.1));
            for r in 0..JAC_ROWS {
                let fd = (yu[r] - yd[r]) / (2.0 * step);
                let scale = fd.abs().max(jac[r][c].abs()).max(1e-6);
                assert!(
                    (fd - jac[r][c]).abs() <= 1e-5 * scale,
                    "order {N}: d row {r} / d column {c}: fd {fd} analytic {} (lead bodies {lead:?})",
                    jac[r][c]
                );
            }
        }
        assert!(jac[BODY_STATES + 2].iter().any(|d| *d != 0.0), "order {N}: in the stop, F_stop has a gradient");
    }

    #[test]
    fn body_jacobian_matches_finite_differences() {
        check_body_jacobian::<4, 9>();
        check_body_jacobian::<3, 7>();
        check_body_jacobian::<2, 5>();
        check_body_jacobian::<1, 3>();
    }

    #[test]
    fn jacobian_blocks_match_finite_differences() {
        check::<4, 9>();
        check::<3, 7>();
        check::<2, 5>();
        check::<1, 3>();
    }

    #[test]
    fn block_solve_equals_the_dense_solve() {
        let p = params();
        let lump = Lumping::<4>::new(&p);
        let ode = ChainOde::new(&p, &lump, Inputs::default(), 0.09);
        let y = SVector::<f64, 9>::from_fn(|i, _| 0.01 * (i as f64 + 1.0));
        let gh = 3e-4;
        let (_, _, linear) = ode.linearize(0.0, &y, gh);
        let linear = linear.unwrap();
        let mut blocks = Blocks::zeros();
        ode.eval::<9>(0.0, &y, Some(&mut blocks));
        let mut j = SMatrix::<f64, 9, 9>::zeros();
        for k in 0..4 {
            j[(k, 4 + k)] = 1.0;
            for m in 0..4 {
                j[(4 + k, m)] = blocks.a21[(k, m)];
                j[(4 + k, 4 + m)] = blocks.a22[(k, m)];
            }
        }
        let w = SMatrix::<f64, 9, 9>::identity() - j * gh;
        let b = SVector::<f64, 9>::from_fn(|i, _| (i as f64 * 0.7).sin());
        let x: SVector<f64, 9> = linear.solve(&b);
        assert!((w * x - b).norm() < 1e-9 * b.norm(), "{}", (w * x - b).norm());
    }
}
