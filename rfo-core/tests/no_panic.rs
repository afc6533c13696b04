//! No input makes the core panic (on an ECU a panic stops the task): parameters anywhere in f64,
//! NaN and infinities included, are designed or refused; an accepted observer steps any signals.
//! Debug builds check integer overflow, so an overflow would fail here too.

use proptest::prelude::*;
use rfo_core::grip::{self, GripInputs, GripState};
use rfo_core::learn::Vehicle;
use rfo_core::{GripParams, Inputs, Observer, Params, G, P};

/// A parameter value: mostly near nominal, sometimes far off or not a number at all.
fn value(nominal: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => (-1.0f64..1.0).prop_map(move |e| nominal * 10f64.powf(e)),
        1 => prop_oneof![Just(0.0), Just(-1.0), Just(f64::NAN), Just(f64::INFINITY), Just(-f64::INFINITY),
                         Just(1e300), Just(1e-300), Just(f64::MAX)],
        1 => any::<f64>(),
    ]
}

fn params() -> impl Strategy<Value = Params> {
    let strategies: Vec<_> = P::ALL.iter().map(|&p| value(Params::NOMINAL.get(p)).boxed()).collect();
    (strategies, any::<u64>()).prop_map(|(values, pick)| {
        // Most cases change a few parameters only (a deep design); some change all of them.
        let mut p = Params::NOMINAL;
        for (i, (&q, x)) in P::ALL.iter().zip(values).enumerate() {
            if pick % 4 == 0 || (pick >> (i % 58)) & 0x1f == 0 {
                p.set(q, x);
            }
        }
        // Both structures are reached.
        p.observer_model = if pick & (1 << 63) != 0 { 1.0 } else { 2.0 };
        p
    })
}

fn grip_params() -> impl Strategy<Value = GripParams> {
    let strategies: Vec<_> = G::ALL.iter().map(|&p| value(GripParams::NOMINAL.get(p)).boxed()).collect();
    (strategies, any::<u16>()).prop_map(|(values, pick)| {
        let mut p = GripParams::NOMINAL;
        for (i, (&q, x)) in G::ALL.iter().zip(values).enumerate() {
            if pick % 4 == 0 || (pick >> (i % 14)) & 0x3 == 0 {
                p.set(q, x);
            }
        }
        p
    })
}

fn signal() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -50.0f64..50.0,
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(-1e30), Just(0.0)],
        1 => any::<f64>(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn any_parameters_are_designed_or_refused_and_any_signals_stepped(
        p in params(),
        u in proptest::collection::vec(proptest::array::uniform8(signal()), 50),
    ) {
        if let Ok(mut o) = Observer::new(&p) {
            for s in &u {
                let inputs = Inputs {
                    t_em: s[0],
                    t_sen: s[1],
                    phi_ro: s[2],
                    omega_ro: s[3],
                    phi_ro_base: s[7],
                    vehicle: Vehicle { v_x: s[4], a_y: s[5], omega_z: s[6] },
                };
                let _ = o.step(&inputs);
            }
        }
        // The f32 step on the same design, rounded (f64 values beyond f32's range become inf).
        if let Ok(mut o) = rfo_core::single::Observer::new(&p) {
            for s in &u {
                let f = |i: usize| s[i] as f32;
                let inputs = rfo_core::single::Inputs {
                    t_em: f(0),
                    t_sen: f(1),
                    phi_ro: f(2),
                    omega_ro: f(3),
                    phi_ro_base: f(7),
                    vehicle: rfo_core::single::learn::Vehicle { v_x: f(4), a_y: f(5), omega_z: f(6) },
                };
                let _ = o.step(&inputs);
            }
        }
    }

    #[test]
    fn any_grip_parameters_are_designed_or_refused_and_any_signals_stepped(
        p in grip_params(),
        ts in prop_oneof![Just(1e-3), 1e-6f64..1.0, Just(f64::NAN)],
        u in proptest::collection::vec(proptest::array::uniform8(signal()), 200),
    ) {
        if let Ok(g) = rfo_core::design::grip(&p, ts, 8.6) {
            let mut s = GripState::new(&g);
            let mut s32 = rfo_core::single::grip::GripState::new(&rfo_core::ToPrecision::to_precision(&g));
            let g32: rfo_core::single::grip::Grip = rfo_core::ToPrecision::to_precision(&g);
            for x in &u {
                let inputs = GripInputs { f_r: x[0] * 100.0, x_r: x[1] * 1e-3, v_r: x[2] * 1e-2, valid: x[2] > 0.0, v_x: x[3], a_y: x[4], omega_z: x[5] };
                grip::step(&g, &mut s, &inputs);
                let f = |v: f64| v as f32;
                let inputs32 = rfo_core::single::grip::GripInputs {
                    f_r: f(inputs.f_r), x_r: f(inputs.x_r), v_r: f(inputs.v_r), valid: inputs.valid, v_x: f(x[3]), a_y: f(x[4]), omega_z: f(x[5]),
                };
                rfo_core::single::grip::step(&g32, &mut s32, &inputs32);
            }
            // Whatever came in, mu_est and the trail level stay in their ranges.
            prop_assert!(s.mu >= grip::MU_RANGE[0] && s.mu <= grip::MU_RANGE[1], "mu {}", s.mu);
            prop_assert!(s.trail_scale >= grip::TRAIL_SCALE_RANGE[0] && s.trail_scale <= grip::TRAIL_SCALE_RANGE[1]);
            prop_assert!(s.utilisation >= 0.0 && s.utilisation <= 1.0);
            // Nothing implausible reaches the filters: they stay finite.
            prop_assert!([s.a_y.x, s.a_y.rate, s.yaw.x, s.yaw.rate, s.moment.x, s.moment.rate, s.f_yf].iter().all(|x| x.is_finite()),
                         "{:?}", s);
        }
    }
}
