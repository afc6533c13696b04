//! Every design from the parameters, in f64 whatever the step's precision: the checks of
//! [`Params`] (each refusal names its parameter), the paper's observer ([`paper`]: the exact
//! discretisation and the LQE gain), the extended observer ([`extended`]: the gain schedule), the
//! torque path, the plausibility checks' limits and the learning's design. The per-sample code
//! ([`crate::observer`] and the modules it calls) runs on what this module designs; in
//! [`crate::single`] the same step runs in f32 on this design rounded.

pub mod extended;
pub mod grip;
pub use grip::grip;
pub mod paper;

use nalgebra::Vector3;

use crate::error::{Error, Kind, Rule};
use crate::friction::Friction;
use crate::ldo::{Ldo, OneMass, Sensors, Weights};
use crate::learn;
use crate::math;
use crate::mode;
use crate::monitor::{self, Limits, Monitor};
use crate::motor::{MotorPath, MAX_DELAY_SAMPLES};
use crate::observer::{Design, Estimate, Observer, LEARNED_START};
use crate::params::{Params, P};
use crate::smooth;
use crate::two_mass::{self, Tables, TwoMass};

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

impl<T> Design<T> {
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

    /// The paper's observer (`observer_model` 1) for `v` in place, with no gain tables: what an
    /// ECU without tables designs on the target. Refuses the extended observer.
    pub fn configure_paper(&mut self, v: &Params) -> Result<(), Error> {
        if v.observer_model != 1.0 {
            self.extended_on = false;
            return Err("without gain tables only the paper's observer (observer_model 1) is designed here".into());
        }
        self.configure_with::<true>(v, |_, _, _| Ok(()))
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
        P::friction_scale_sd_start,
    ];
    check(v, &non_negative, Rule::NonNegative)?;
    check(
        v,
        &[
            P::learn_memory,
            P::learn_residual,
            P::sigma_v_load,
            P::sigma_v_load_bench,
            P::learn_filter,
            P::learn_balance_time,
            P::learn_speed,
            P::inertia_scale_start,
            P::stiffness_scale_start,
        ],
        Rule::Positive,
    )?;
    static_not_below_coulomb(v, &[(P::F_s_r, P::F_c_r), (P::T_s_ba, P::T_c_ba), (P::T_s_ro, P::T_c_ro)])?;
    let (i_sc, i_be) = (v.i_sc, v.i_be);
    // Ball screw and belt in series, at the rack; dampers weighted by each spring's compliance share.
    let c_belt = v.c_be * i_sc * i_sc;
    let series = 1.0 / (1.0 / v.c_sc + 1.0 / c_belt);
    let damping = v.b_sc * math::sq(series / v.c_sc) + v.b_be * i_sc * i_sc * math::sq(series / c_belt);
    // Both springs scaled by what an earlier run's gear mode said (stiffness_scale_start).
    let stiffness = v.stiffness_scale_start * series;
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
            rotor_mass: phys.rotor_mass,
            learn_inertia: v.learn_inertia,
            steer_filter: 1.0 - math::exp(-ts / learn::STEER_LAG),
            friction_sd_start: v.friction_scale_sd_start,
        };
        let start = learn::Coefficients::from(LEARNED_START.map(|p| v.get(p)));
        // The load model's noise: on a bench its force is the bench's static load, which the
        // fit describes better than a car's (measured 2026-12-18, worn gear, bench torque sweep
        // warm: 5.6 % with 300 N, 2.8 % with 100 N, 2.4 % with 30 N; the force sweep, whose
        // load no model describes, 16.2 / 16.9 / 17.4 %).
        let load_noise = if design.on_bench() { v.sigma_v_load_bench } else { v.sigma_v_load };
        (design, start, load_noise)
    });
    // The 2-mass model's own mode (mode.rs): the rotor side against the rack side on c_s.
    let mode_hz =
        math::sqrt(phys.stiffness * (1.0 / phys.rotor_mass + 1.0 / phys.rack_mass)) / (2.0 * core::f64::consts::PI);
    let mode = mode::Design::new(v.mode_filter != 0.0, mode_hz, ts).starting_at(v.mode_frequency_start);
    let learn_stiffness = v.learn_stiffness != 0.0 && learning.is_some();
    let stiffness_start = v.stiffness_scale_start;
    // The smoothing's first-order factors, in f64 here for every target (smooth.rs).
    let smooth = smooth::Design::new(v.stick_smoothing != 0.0, ts);
    Ok(two_mass::Spec { phys, weights, adapt, learning, mode, learn_stiffness, stiffness_start, smooth })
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

impl<T> Observer<T> {
    /// The observer for `params` in place, around the tables it holds
    /// ([`Design::configure_around_tables`]), its state reset.
    pub fn configure_around_tables(&mut self, params: &Params) -> Result<(), Error> {
        self.design.configure_around_tables(params)?;
        self.reset();
        Ok(())
    }
}

impl MotorPath {
    /// The torque path of a dead time and a lag time constant (s) at the sample period `ts`.
    pub fn new(dead_time: f64, tau: f64, ts: f64) -> Result<MotorPath, Error> {
        let delay = math::round(dead_time / ts);
        if delay as usize >= MAX_DELAY_SAMPLES {
            return Err(Error::new(Kind::DeadTime { dead_time, samples: delay, max: MAX_DELAY_SAMPLES - 1 }));
        }
        let (decay, mean) = if tau > 0.0 {
            let a = math::exp(-ts / tau);
            (a, tau / ts * (1.0 - a))
        } else {
            (0.0, 1.0)
        };
        Ok(MotorPath { delay: delay as usize, decay, mean })
    }
}
