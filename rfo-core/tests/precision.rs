//! The f32 step ([`rfo_core::single`]) against the f64 one, on the same design: a drive of the
//! kind the observer sees (a steering sweep far from the centre, reversals where the rack
//! sticks, vehicle signals so that the learning runs), the f32 observer fed the angle as a base of
//! whole turns and the rest. The f32 estimate must stay within the 0.05 % of the f64
//! estimate's RMS, at the end as at the start.

use rfo_core::learn::Vehicle;
use rfo_core::{single, Inputs, Observer, Params};

/// Sample k of the drive: T_em, T_sen, phi_ro (rad, about 40 rad off the centre), omega_ro,
/// v_x, a_y, omega_z. The motor also overcomes the gear's nominal friction (0.119 N m at the
/// rotor, switching with the speed): without it the learned friction scale went to its bound
/// (0.3) and in and out of use at the confidence gate, and a last-bit difference moves the
/// sample at which a gate switches (measured with the inertia coefficient added, 2026-12-17:
/// 19.8 % at such a switch; with the friction 0.008 % and 0.013 %).
fn drive(k: usize) -> [f64; 7] {
    let t = k as f64 * 1e-3;
    // A sweep of the rotor angle from 0.5 Hz up, amplitude 30 rad, around 40 rad.
    let w = 2.0 * std::f64::consts::PI * (0.5 + 0.05 * t);
    let phase = 2.0 * std::f64::consts::PI * (0.5 * t + 0.025 * t * t);
    let phi = 40.0 + 30.0 * phase.sin();
    let omega = 30.0 * w * phase.cos();
    let t_sen = 2.0 * phase.sin() + 0.3 * (13.0 * t).sin();
    let t_em = 0.4 * phase.sin() + 0.05 * (29.0 * t).cos() + 0.119 * (omega / 2.0).tanh();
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

/// The grip estimate's f32 step against its f64 one on the same design rounded: a corner that
/// builds up to the front axle's limit on a brush tyre (mu 0.6), 30 s with a weave on top, the
/// moment as a rack force with noise. Utilisation and mu stay within 1e-3 of f64's, the trail
/// level within 5e-4 (measured 2026-12-17: 1.4e-4, 1.7e-4, 6.9e-5; `-- --nocapture` prints them).
#[test]
fn the_f32_grip_step_follows_the_f64_one() {
    use rfo_core::grip::{self, GripInputs, GripState};
    use rfo_core::ToPrecision;
    let g = rfo_core::design::grip(&rfo_core::GripParams::NOMINAL, 1e-3, 8.6).unwrap();
    let g32: single::grip::Grip = g.to_precision();
    let (mut s64, mut s32) = (GripState::new(&g), single::grip::GripState::new(&g32));
    let (_, f_zf) = grip::front_axle(&g, 0.0, 0.0);
    let mut worst = [0.0f64; 3];
    for k in 0..30_000 {
        let t = k as f64 * 1e-3;
        // y from 0 to 0.58 over 20 s (utilisation to 0.97 at mu 0.6) with a 0.3 Hz weave.
        let y = (0.58 * t / 20.0).min(0.58) * (1.0 + 0.1 * (2.0 * std::f64::consts::PI * 0.3 * t).sin());
        let eta = (y / 0.6).min(1.0);
        let u = (1.0 - eta).cbrt();
        let f_yf = y * f_zf;
        let x_r = 0.002 + 0.01 * y;
        let i_li = g.i_li0 + g.i_li2 * x_r * x_r;
        // The wheels turning with the weave (the rolling tyres' damping in the rack force).
        let v_r = 0.0004 * std::f64::consts::PI * (2.0 * std::f64::consts::PI * 0.3 * t).cos();
        let damping = g.turn_damping * (g.i_li0 + 3.0 * g.i_li2 * x_r * x_r) * v_r / 22.0;
        let moment = (g.n_c + g.n_p0 * grip::trail_ratio(u)) * f_yf + g.k_w * i_li * x_r + damping;
        let f_r = moment * i_li + 5.0 * (37.0 * t).sin();
        let a_y = f_yf * (g.l_f + g.l_r) / (g.mass * g.l_r);
        let inputs = GripInputs { f_r, x_r, v_r, valid: true, v_x: 22.0, a_y, omega_z: a_y / 22.0 };
        grip::step(&g, &mut s64, &inputs);
        let f = |v: f64| v as f32;
        let inputs32 = single::grip::GripInputs {
            f_r: f(f_r),
            x_r: f(x_r),
            v_r: f(v_r),
            valid: true,
            v_x: 22.0,
            a_y: f(a_y),
            omega_z: f(a_y / 22.0),
        };
        single::grip::step(&g32, &mut s32, &inputs32);
        let d = [
            (s32.utilisation as f64 - s64.utilisation).abs(),
            (s32.mu as f64 - s64.mu).abs(),
            (s32.trail_scale as f64 - s64.trail_scale).abs(),
        ];
        for (w, x) in worst.iter_mut().zip(d) {
            *w = w.max(x);
        }
    }
    println!("f32 grip against f64: utilisation {:.2e}, mu {:.2e}, trail level {:.2e}", worst[0], worst[1], worst[2]);
    assert!(s64.mu < 0.65 && s64.mu > 0.55 && s64.utilisation > 0.8, "{} {}", s64.mu, s64.utilisation);
    assert!(worst[0] <= 1e-3 && worst[1] <= 1e-3 && worst[2] <= 5e-4, "{worst:?}");
}
