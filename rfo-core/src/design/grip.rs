//! The grip estimate's design ([`crate::grip`]) from [`GripParams`]: the checks (each refusal
//! names its parameter) and the filter's and the delay line's sample counts.

use crate::error::{Error, Kind, Rule};
use crate::grip::{Grip, DELAY_MAX, MU_RANGE, TRAIL_PEAK_RANGE, TRAIL_SCALE_RANGE};
use crate::params::{GripParams, G};

fn check(v: &GripParams, ps: &[G], rule: Rule) -> Result<(), Error> {
    let broken = |x: f64| match rule {
        Rule::Positive => !(x > 0.0),
        Rule::NonNegative => !(x >= 0.0),
    };
    match ps.iter().find(|&&p| broken(v.get(p)) || !v.get(p).is_finite()) {
        Some(&p) => Err(Error::new(Kind::Parameter { name: p.name(), value: v.get(p), rule })),
        None => Ok(()),
    }
}

/// The design for sample period `ts` (s) on a linkage of centre ratio `i_li0` (rad/m, the
/// observer's parameter).
pub fn grip(v: &GripParams, ts: f64, i_li0: f64) -> Result<Grip, Error> {
    use G::*;
    check(v, &[m_veh, I_z_veh, l_f, l_r, n_p0, grip_filter, mu_start, trail_scale_start], Rule::Positive)?;
    check(v, &[n_c, k_w, i_li2, grip_delay, trail_memory, turn_damping], Rule::NonNegative)?;
    let l = v.l_f + v.l_r;
    let load = v.m_veh * crate::grip::GRAVITY * v.l_r / l;
    let finite = [l, v.m_veh * v.l_r, v.I_z_veh, load, v.n_c + v.n_p0, v.k_w * v.i_li2, v.turn_damping]
        .iter()
        .all(|x| x.is_finite());
    // The yaw term's scale bounded like the load's (an I_z_veh of f64::MAX made F_yf infinite at
    // the first yaw acceleration: found by the no-panic test's random parameters, 2026-12-18).
    if !(finite && load > 0.0 && load < 1e9 && v.I_z_veh / l < 1e9) {
        return Err(
            "the vehicle's parameters m_veh, I_z_veh, l_f, l_r, n_c, n_p0, k_w, i_li2 are far out of range".into()
        );
    }
    if !(1e-6..=1.0).contains(&ts) {
        return Err(Error::new(Kind::SamplePeriod(ts)));
    }
    let omega = 1.0 / v.grip_filter;
    if omega * ts > 0.5 {
        return Err("parameter grip_filter must be at least twice the sample period T_s".into());
    }
    if !(v.grip_delay <= 1.0) {
        return Err("parameter grip_delay must be at most 1 s".into());
    }
    // The delay in samples, held in at most DELAY_MAX - 1 slots of `stride` samples each.
    let delay = libm::round(v.grip_delay / ts);
    let stride = libm::ceil(delay / (DELAY_MAX - 1) as f64).max(1.0);
    let slots = libm::round(delay / stride);
    if !(v.mu_start >= MU_RANGE[0] && v.mu_start <= MU_RANGE[1]) {
        return Err("parameter mu_start must lie in [0.1, 1.5]".into());
    }
    if !(v.trail_scale_start >= TRAIL_SCALE_RANGE[0] && v.trail_scale_start <= TRAIL_SCALE_RANGE[1]) {
        return Err("parameter trail_scale_start must lie in [0.5, 2]".into());
    }
    if !(v.trail_peak_start >= TRAIL_PEAK_RANGE[0] && v.trail_peak_start <= TRAIL_PEAK_RANGE[1]) {
        return Err("parameter trail_peak_start must lie in [-0.2, 0.2]".into());
    }
    Ok(Grip {
        on: v.grip_estimation != 0.0,
        mass: v.m_veh,
        yaw_inertia: v.I_z_veh,
        l_f: v.l_f,
        l_r: v.l_r,
        n_c: v.n_c,
        n_p0: v.n_p0,
        k_w: v.k_w,
        turn_damping: v.turn_damping,
        i_li0,
        i_li2: v.i_li2,
        omega,
        ts,
        slots: slots as usize,
        stride: stride as usize,
        trail_rate: if v.trail_memory > 0.0 { ts / v.trail_memory } else { 0.0 },
        mu_start: v.mu_start,
        trail_scale_start: v.trail_scale_start,
        trail_peak_start: v.trail_peak_start,
        learn_peak: v.learn_trail_peak != 0.0,
    })
}
