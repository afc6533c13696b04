//! Forces on the four bodies of the rack-assist EPS (eq. 2a-2d with eq. 4-5), in body
//! coordinates p = [phi_1, x_2, phi_3, phi_4] (rad, m, rad, rad), and the power terms of the
//! energy balance. The reduced models project these onto their coordinates (see `reduced`).

use nalgebra::{Matrix4, Vector4};

use super::params::Params;

/// The plant's inputs during one integration segment (held constant by the master).
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs {
    /// T_ha, N m
    pub t_ha: f64,
    /// F_r, N
    pub f_r: f64,
    /// T_em,r(t - T_t) after the torque limit, N m (eq. 2e)
    pub t_em_ref_delayed: f64,
}

/// Positions and speeds of the four bodies and the motor torque, at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Motion {
    pub pos: Vector4<f64>,
    pub vel: Vector4<f64>,
    pub t_em: f64,
}

/// Which couplings are rigid in the selected model (their elongation is zero by construction).
pub type RigidCouplings = [bool; 3];

/// Generalised forces on the bodies and, when asked, their derivatives
/// K = df/dp and D = df/dw (N/m, N m/rad and N s/m, N m s/rad mixed by body).
pub struct BodyForces {
    pub f: Vector4<f64>,
    pub k: Matrix4<f64>,
    pub d: Matrix4<f64>,
    /// The friction force or torque of each body (eq. 4, 5), for the power balance.
    pub friction: Vector4<f64>,
    /// The rack's mass m_2(x_2) and its first two derivatives (eq. 1e), at this position.
    pub rack_mass: (f64, f64, f64),
}

/// End-stop contact force along the rack (N, pushing back toward the centre, never pulling)
/// and whether the stop is in contact; eq. 2b extended by a spring-damper beyond x_r_max.
fn end_stop(p: &Params, x: f64, v: f64) -> Option<(f64, f64)> {
    let depth = x.abs() - p.x_r_max;
    if depth <= 0.0 {
        return None;
    }
    let s = x.signum();
    let push = p.c_stop * depth + p.b_stop * v * s;
    Some((s, push.max(0.0)))
}

/// Whether the rack is beyond a stop: `(side, pushing)`, side the sign of x; `pushing` false
/// where the damper would pull and the force is clipped to zero.
pub fn end_stop_contact(p: &Params, x: f64, v: f64) -> Option<(f64, bool)> {
    end_stop(p, x, v).map(|(s, push)| (s, push > 0.0))
}

/// The end stop's force on the rack with the sign convention of F_r (positive pushes the rack
/// toward negative x_r), N; zero off the stop.
pub fn end_stop_force(p: &Params, x: f64, v: f64) -> f64 {
    end_stop(p, x, v).map_or(0.0, |(s, push)| s * push)
}

/// The constant part of K and D: the elastic couplings (torsion bar, ball screw, belt,
/// eq. 2a-2d) that are not rigid in the selected model. Built once per model; the Jacobian
/// evaluations add the state-dependent terms (friction, end stop, rack mass) to it.
#[derive(Clone, Copy, Debug)]
pub struct CouplingMatrices {
    pub k: Matrix4<f64>,
    pub d: Matrix4<f64>,
}

impl CouplingMatrices {
    pub fn new(p: &Params, rigid: &RigidCouplings) -> Self {
        let mut k = Matrix4::zeros();
        let mut d = Matrix4::zeros();
        for (cp, rigid) in p.couplings.iter().zip(rigid) {
            if *rigid {
                continue;
            }
            let alpha = [(cp.a, cp.alpha_a), (cp.b, cp.alpha_b)];
            for (i, ai) in alpha {
                for (j, aj) in alpha {
                    k[(i, j)] -= cp.c * ai * aj;
                    d[(i, j)] -= cp.d * ai * aj;
                }
            }
        }
        CouplingMatrices { k, d }
    }
}

/// f = sum of the forces of eq. 2a-2d on each body, including the Lagrange term
/// -1/2 m_2'(x_2) v_2^2 of the position-dependent rack mass (eq. 1e); K and D only with `JAC`
/// (zero otherwise). Compiled once with and once without the derivatives, so the integrator's
/// stages, which need no Jacobian, skip that work and the copying of the matrices entirely.
/// `couplings` are the model's [`CouplingMatrices`] (for `rigid`).
#[inline(always)]
pub fn body_forces<const JAC: bool>(
    p: &Params,
    rigid: &RigidCouplings,
    couplings: &CouplingMatrices,
    m: &Motion,
    u: &Inputs,
) -> BodyForces {
    let (pos, vel) = (&m.pos, &m.vel);
    let mut f = Vector4::new(u.t_ha, -u.f_r, 0.0, m.t_em);
    let (mut k, mut d) = if JAC { (couplings.k, couplings.d) } else { (Matrix4::zeros(), Matrix4::zeros()) };
    // Torsion bar, ball screw, belt (eq. 2a-2d).
    for (cp, rigid) in p.couplings.iter().zip(rigid) {
        if *rigid {
            continue;
        }
        let force = cp.c * cp.stretch(pos) + cp.d * cp.stretch(vel);
        f[cp.a] -= cp.alpha_a * force;
        f[cp.b] -= cp.alpha_b * force;
    }
    // Friction on every body (eq. 4, 5).
    let mut friction = Vector4::zeros();
    for (b, fr) in p.friction.iter().enumerate() {
        let force = if JAC {
            let (force, slope) = fr.eval(vel[b]);
            d[(b, b)] -= slope;
            force
        } else {
            fr.force(vel[b])
        };
        friction[b] = force;
        f[b] -= force;
    }
    // End stop.
    let (x, v) = (pos[1], vel[1]);
    if let Some((s, push)) = end_stop(p, x, v) {
        f[1] -= s * push;
        if JAC && push > 0.0 {
            k[(1, 1)] -= p.c_stop;
            d[(1, 1)] -= p.b_stop;
        }
    }
    // Lagrange term of m_2(x_2): m_2 v' + 1/2 m_2' v^2 = sum of forces.
    let rack_mass = p.rack_mass(x);
    let (_, dm, ddm) = rack_mass;
    f[1] -= 0.5 * dm * v * v;
    if JAC {
        k[(1, 1)] -= 0.5 * ddm * v * v;
        d[(1, 1)] -= dm * v;
    }
    BodyForces { f, k, d, friction, rack_mass }
}

/// Stored energy (J): kinetic energy of the bodies plus the potential energy of the
/// elastic couplings and of the end stop.
pub fn stored_energy(p: &Params, rigid: &RigidCouplings, m: &Motion) -> f64 {
    let (pos, vel) = (&m.pos, &m.vel);
    let masses = [p.inertia[0], p.rack_mass(pos[1]).0, p.inertia[2], p.inertia[3]];
    let kinetic: f64 = (0..4).map(|b| 0.5 * masses[b] * vel[b] * vel[b]).sum();
    let elastic: f64 =
        p.couplings.iter().zip(rigid).filter(|(_, r)| !**r).map(|(cp, _)| 0.5 * cp.c * cp.stretch(pos).powi(2)).sum();
    let depth = (pos[1].abs() - p.x_r_max).max(0.0);
    kinetic + elastic + 0.5 * p.c_stop * depth * depth
}

/// Power fed in by the inputs and power dissipated (W), at one state.
pub fn powers(p: &Params, rigid: &RigidCouplings, m: &Motion, u: &Inputs) -> (f64, f64) {
    let friction = Vector4::from_fn(|b, _| p.friction[b].force(m.vel[b]));
    powers_with_friction(p, rigid, m, u, &friction)
}

/// [`powers`] with the bodies' friction forces already evaluated at `m` (see [`BodyForces`]).
pub fn powers_with_friction(
    p: &Params,
    rigid: &RigidCouplings,
    m: &Motion,
    u: &Inputs,
    friction_forces: &Vector4<f64>,
) -> (f64, f64) {
    let (pos, vel, t_em) = (&m.pos, &m.vel, m.t_em);
    let input = u.t_ha * vel[0] - u.f_r * vel[1] + t_em * vel[3];
    let friction: f64 = (0..4).map(|b| friction_forces[b] * vel[b]).sum();
    let damping: f64 =
        p.couplings.iter().zip(rigid).filter(|(_, r)| !**r).map(|(cp, _)| cp.d * cp.stretch(vel).powi(2)).sum();
    // The stop's force times the speed into it, less what its spring stores.
    let stop = match end_stop(p, pos[1], vel[1]) {
        Some((s, push)) => (push - p.c_stop * (pos[1].abs() - p.x_r_max)) * vel[1] * s,
        None => 0.0,
    };
    (input, friction + damping + stop)
}
