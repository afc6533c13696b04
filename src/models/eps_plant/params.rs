//! The plant's parameters, read from the variable values and checked once at initialisation.

// NaN-aware checks: `!(x > 0.0)` also refuses NaN, which `x <= 0.0` would let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::friction::{self, Friction};
use super::variables::V;
use crate::fmi::Values;

/// A coupling of two bodies (eq. 2): elongation e = alpha_a p_a + alpha_b p_b, force
/// F = c e + d e', acting with -alpha_a F on body a and -alpha_b F on body b.
#[derive(Clone, Copy, Debug)]
pub struct Coupling {
    pub a: usize,
    pub b: usize,
    pub alpha_a: f64,
    pub alpha_b: f64,
    pub c: f64,
    pub d: f64,
}

/// Everything the dynamics need, in SI units. Body indices: 0 column, 1 rack, 2 nut, 3 rotor
/// (the paper's bodies 1 to 4).
#[derive(Clone, Debug)]
pub struct Params {
    pub model_order: usize,
    pub x_r_start: f64,
    pub rel_tol: f64,
    /// The integration method: `rosenbrock::METHODS[solver - 1]`.
    pub solver: usize,
    /// The real-time mode's steps per communication step; `None`: the adaptive integration.
    pub realtime: Option<u32>,
    /// Inertias J_sw, (rack: m_r, see `rack_mass`), J_ba, J_ro.
    pub inertia: [f64; 4],
    pub m_r: f64,
    pub j_wh: f64,
    pub i_li0: f64,
    pub i_li2: f64,
    pub i_pi: f64,
    pub i_sc: f64,
    pub i_be: f64,
    /// Torsion bar, ball screw, belt (eq. 2a-2d).
    pub couplings: [Coupling; 3],
    pub friction: [Friction; 4],
    pub x_r_max: f64,
    pub c_stop: f64,
    pub b_stop: f64,
    pub tau_em: f64,
    pub t_t: f64,
    pub t_em_max: f64,
}

impl Coupling {
    /// alpha_a q_a + alpha_b q_b: the elongation for positions, its rate for speeds.
    pub fn stretch(&self, q: &nalgebra::Vector4<f64>) -> f64 {
        self.alpha_a * q[self.a] + self.alpha_b * q[self.b]
    }
}

pub const TORSION_BAR: usize = 0;

impl Params {
    /// i_APA = i_be i_sc (eq. 1g).
    pub fn i_apa(&self) -> f64 {
        self.i_be * self.i_sc
    }

    /// Angle of each body per metre of rack travel when all links are rigid.
    pub fn rigid_ratios(&self) -> [f64; 4] {
        [self.i_pi, 1.0, self.i_sc, self.i_apa()]
    }

    /// i_li(x_r) = i_li0 + i_li2 x_r^2 and its derivatives d/dx, d2/dx2.
    pub fn linkage_ratio(&self, x: f64) -> (f64, f64, f64) {
        (self.i_li0 + self.i_li2 * x * x, 2.0 * self.i_li2 * x, 2.0 * self.i_li2)
    }

    /// m_2(x_r) = m_r + i_li(x_r)^2 J_wh (eq. 1e) and its first two derivatives.
    pub fn rack_mass(&self, x: f64) -> (f64, f64, f64) {
        let (i, di, ddi) = self.linkage_ratio(x);
        (self.m_r + i * i * self.j_wh, 2.0 * i * di * self.j_wh, 2.0 * (di * di + i * ddi) * self.j_wh)
    }

    /// Reads and checks the parameters. The message names the first bad one and its value.
    pub fn from_values(v: &Values) -> Result<Params, String> {
        let positive = [
            (V::J_sw, "inertia"),
            (V::c_sen, "stiffness"),
            (V::i_pi, "ratio"),
            (V::omega_s_sw, "Stribeck velocity"),
            (V::omega_96_sw, "friction velocity"),
            (V::m_r, "mass"),
            (V::J_wh, "inertia"),
            (V::i_li0, "ratio"),
            (V::v_s_r, "Stribeck velocity"),
            (V::v_96_r, "friction velocity"),
            (V::x_r_max, "travel"),
            (V::c_stop, "stiffness"),
            (V::J_ba, "inertia"),
            (V::i_sc, "ratio"),
            (V::c_sc, "stiffness"),
            (V::omega_s_ba, "Stribeck velocity"),
            (V::omega_96_ba, "friction velocity"),
            (V::J_ro, "inertia"),
            (V::i_be, "ratio"),
            (V::c_be, "stiffness"),
            (V::tau_em, "time constant"),
            (V::T_em_max, "torque limit"),
            (V::omega_s_ro, "Stribeck velocity"),
            (V::omega_96_ro, "friction velocity"),
            (V::rel_tol, "tolerance"),
        ];
        for (vr, what) in positive {
            let x = v.get(vr);
            if !(x > 0.0) {
                return Err(format!("parameter {vr:?} = {x} must be positive ({what})"));
            }
        }
        let non_negative = [
            V::b_sen,
            V::T_c_sw,
            V::T_s_sw,
            V::b_sw,
            V::F_c_r,
            V::F_s_r,
            V::b_r,
            V::b_stop,
            V::b_sc,
            V::T_c_ba,
            V::T_s_ba,
            V::b_ba,
            V::b_be,
            V::T_t,
            V::T_c_ro,
            V::T_s_ro,
            V::b_ro,
        ];
        for vr in non_negative {
            let x = v.get(vr);
            if !(x >= 0.0) {
                return Err(format!("parameter {vr:?} = {x} must not be negative (damping, friction or time)"));
            }
        }
        for (s, c) in [(V::T_s_sw, V::T_c_sw), (V::F_s_r, V::F_c_r), (V::T_s_ba, V::T_c_ba), (V::T_s_ro, V::T_c_ro)] {
            if v.get(s) < v.get(c) {
                return Err(format!(
                    "static friction {s:?} = {} is below the Coulomb friction {c:?} = {}",
                    v.get(s),
                    v.get(c)
                ));
            }
        }
        if !(1e-12..=0.1).contains(&v.get(V::rel_tol)) {
            return Err(format!("parameter rel_tol = {} must lie in [1e-12, 0.1]", v.get(V::rel_tol)));
        }
        let order = v.get(V::model_order);
        if ![1.0, 2.0, 3.0, 4.0].contains(&order) {
            return Err(format!("parameter model_order = {order} must be 4, 3, 2 or 1"));
        }
        let solver = v.get(V::solver);
        if ![1.0, 2.0, 3.0].contains(&solver) {
            return Err(format!("parameter solver = {solver} must be 1 (ROS2), 2 (RODAS3) or 3 (RODAS4)"));
        }
        let substeps = v.get(V::realtime_substeps);
        if !(1.0..=64.0).contains(&substeps) || substeps.fract() != 0.0 {
            return Err(format!("parameter realtime_substeps = {substeps} must be a whole number from 1 to 64"));
        }
        let (x_max, x0) = (v.get(V::x_r_max), v.get(V::x_r_start));
        if x0.abs() > x_max {
            return Err(format!("parameter x_r_start = {x0} m lies beyond the end stop x_r_max = {x_max} m"));
        }
        let i_li_end = v.get(V::i_li0) + v.get(V::i_li2) * x_max * x_max;
        if !(i_li_end > 0.0) {
            return Err(format!(
                "parameter i_li2 = {} makes the linkage ratio non-positive ({i_li_end}) at the end stop",
                v.get(V::i_li2)
            ));
        }
        let friction = |c, s, vs, v96, b| friction::from_values(v, [c, s, vs, v96, b]);
        let (i_pi, i_sc, i_be) = (v.get(V::i_pi), v.get(V::i_sc), v.get(V::i_be));
        let params = Params {
            model_order: order as usize,
            x_r_start: x0,
            rel_tol: v.get(V::rel_tol),
            solver: solver as usize,
            realtime: (v.get(V::realtime) != 0.0).then_some(substeps as u32),
            inertia: [v.get(V::J_sw), v.get(V::m_r), v.get(V::J_ba), v.get(V::J_ro)],
            m_r: v.get(V::m_r),
            j_wh: v.get(V::J_wh),
            i_li0: v.get(V::i_li0),
            i_li2: v.get(V::i_li2),
            i_pi,
            i_sc,
            i_be,
            couplings: [
                // eq. 2a/2b: c_sen (phi_1 - i_pi x_2)
                Coupling { a: 0, b: 1, alpha_a: 1.0, alpha_b: -i_pi, c: v.get(V::c_sen), d: v.get(V::b_sen) },
                // eq. 2b/2c: c_sc (phi_3 / i_sc - x_2)
                Coupling { a: 2, b: 1, alpha_a: 1.0 / i_sc, alpha_b: -1.0, c: v.get(V::c_sc), d: v.get(V::b_sc) },
                // eq. 2c/2d: c_be (phi_4 / i_be - phi_3)
                Coupling { a: 3, b: 2, alpha_a: 1.0 / i_be, alpha_b: -1.0, c: v.get(V::c_be), d: v.get(V::b_be) },
            ],
            friction: [
                friction(V::T_c_sw, V::T_s_sw, V::omega_s_sw, V::omega_96_sw, V::b_sw),
                friction(V::F_c_r, V::F_s_r, V::v_s_r, V::v_96_r, V::b_r),
                friction(V::T_c_ba, V::T_s_ba, V::omega_s_ba, V::omega_96_ba, V::b_ba),
                friction(V::T_c_ro, V::T_s_ro, V::omega_s_ro, V::omega_96_ro, V::b_ro),
            ],
            x_r_max: x_max,
            c_stop: v.get(V::c_stop),
            b_stop: v.get(V::b_stop),
            tau_em: v.get(V::tau_em),
            t_t: v.get(V::T_t),
            t_em_max: v.get(V::T_em_max),
        };
        params.check_magnitudes()?;
        Ok(params)
    }

    /// Each parameter may be finite and positive and still overflow in combination (a ratio of
    /// 1e300 squared): the quantities the dynamics multiply must stay finite.
    fn check_magnitudes(&self) -> Result<(), String> {
        let ratios = self.rigid_ratios();
        let (m2, dm2, ddm2) = self.rack_mass(self.x_r_max);
        let masses = [self.inertia[0], m2, self.inertia[2], self.inertia[3]];
        let rigid_mass: f64 = (0..4).map(|b| masses[b] * ratios[b] * ratios[b]).sum();
        let mut derived = vec![
            ("the rack mass m_2 at the end stop", m2),
            ("its derivatives", dm2 + ddm2),
            ("the rack-equivalent mass of the rigid chain", rigid_mass),
            ("i_APA", self.i_apa()),
            ("the end-stop force at full travel", self.c_stop * self.x_r_max),
        ];
        for (cp, name) in self.couplings.iter().zip(["torsion bar", "ball screw", "belt"]) {
            derived.push((
                name,
                (cp.c + cp.d) * (cp.alpha_a * cp.alpha_a + cp.alpha_b * cp.alpha_b) * ratios[cp.a] * ratios[cp.b],
            ));
        }
        for fr in &self.friction {
            derived
                .push(("a friction slope", fr.stiction / fr.speed_96 + fr.stiction / fr.stribeck_speed + fr.viscous));
        }
        match derived.iter().find(|(_, x)| !x.is_finite() || *x < 0.0) {
            Some((what, x)) => Err(format!("the parameters make {what} = {x}; some value is far out of range")),
            None => Ok(()),
        }
    }
}
