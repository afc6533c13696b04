//! The f32 step ([`rfo_core::single`]) against the f64 one, on the same design: a drive of the
//! kind the observer sees (a steering sweep far from the centre, reversals where the rack
//! sticks, vehicle signals so that the learning runs), the f32 observer fed the angle as a base of
//! whole turns and the rest. The f32 estimate must stay within the 0.05 % of the f64
//! estimate's RMS, at the end as at the start.

use rfo_core::learn::Vehicle;
use rfo_core::{single, Inputs, Observer, Params};

/// Sample k of the drive: T_em, T_sen, phi_ro (rad, about 40 rad off the centre), omega_ro,
/// v_x, a_y, omega_z.
fn drive(k: usize) -> [f64; 7] {
    let t = k as f64 * 1e-3;
    // A sweep of the rotor angle from 0.5 Hz up, amplitude 30 rad, around 40 rad.
    let w = 2.0 * std::f64::consts::PI * (0.5 + 0.05 * t);
    let phase = 2.0 * std::f64::consts::PI * (0.5 * t + 0.025 * t * t);
    let phi = 40.0 + 30.0 * phase.sin();
    let omega = 30.0 * w * phase.cos();
    let t_sen = 2.0 * phase.sin() + 0.3 * (13.0 * t).sin();
    let t_em = 0.4 * phase.sin() + 0.05 * (29.0 * t).cos();
    [t_em, t_sen, phi, omega, 20.0, 3.0 * phase.sin(), 0.15 * phase.sin()]
}

fn worst_deviation_percent(seconds: f64) -> (f64, f64) {
    let p = Params::NOMINAL;
    let mut o64 = Observer::new(&p).unwrap();
    let mut o32 = Box::new(single::Observer::new(&p).unwrap());
    let n = (seconds * 1e3) as usize;
    let (mut sq, mut first, mut second) = (0.0, 0.0f64, 0.0f64);
    for k in 0..n {
        let s = drive(k);
        let vehicle = Vehicle { v_x: s[4], a_y: s[5], omega_z: s[6] };
        let (a, _) =
            o64.step(&Inputs { t_em: s[0], t_sen: s[1], phi_ro: s[2], omega_ro: s[3], phi_ro_base: 0.0, vehicle });
        let base = (std::f64::consts::TAU * (s[2] / std::f64::consts::TAU + 0.5).floor()) as f32;
        let f = |x: f64| x as f32;
        let (b, _) = o32.step(&single::Inputs {
            t_em: f(s[0]),
            t_sen: f(s[1]),
            phi_ro: (s[2] - base as f64) as f32,
            omega_ro: f(s[3]),
            phi_ro_base: base,
            vehicle: single::learn::Vehicle { v_x: f(s[4]), a_y: f(s[5]), omega_z: f(s[6]) },
        });
        assert!(a.estimate_valid && b.estimate_valid, "sample {k}: {a:?} {b:?}");
        sq += a.f_r_est * a.f_r_est;
        let d = (a.f_r_est - b.f_r_est as f64).abs();
        if k < n / 2 {
            first = first.max(d);
        } else {
            second = second.max(d);
        }
    }
    let rms = (sq / n as f64).sqrt();
    assert!(rms > 10.0, "the drive loads the rack ({rms} N)");
    (100.0 * first / rms, 100.0 * second / rms)
}

#[test]
fn the_f32_step_follows_the_f64_one_within_five_hundredths_of_a_percent_and_does_not_drift() {
    let (first, second) = worst_deviation_percent(20.0);
    println!("f32 against f64: worst {first:.4} % of RMS F_r in the first 10 s, {second:.4} % in the last 10 s");
    assert!(first <= 0.05 && second <= 0.05, "worst deviation {first:.4} % then {second:.4} % of RMS F_r");
}
