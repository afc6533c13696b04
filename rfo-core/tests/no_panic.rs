//! No input makes the core panic (on an ECU a panic stops the task): parameters anywhere in f64,
//! NaN and infinities included, are designed or refused; an accepted observer steps any signals.
//! Debug builds check integer overflow, so an overflow would fail here too.

use proptest::prelude::*;
use rfo_core::learn::Vehicle;
use rfo_core::{Inputs, Observer, Params, P};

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
}
