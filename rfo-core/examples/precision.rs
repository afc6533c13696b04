//! f32 against f64 on a record of validation/ecu.py (FOLDER/params.bin, FOLDER/inputs.bin): the
//! worst |F_r_est(f32) - F_r_est(f64)| relative to the RMS of F_r_est(f64).

use rfo_core::{learn::Vehicle, single, Inputs, Observer, Params};

fn words(bytes: &[u8]) -> Vec<f64> {
    bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect()
}

fn main() {
    let folder = std::path::PathBuf::from(std::env::args().nth(1).expect("usage: precision FOLDER"));
    let mut params = Params::from_le_bytes(&std::fs::read(folder.join("params.bin")).unwrap()).unwrap();
    if std::env::var("NOFROZEN").is_ok() {
        params.frozen_time = 0.0;
    }
    if let Ok(v) = std::env::var("LEARN") {
        params.learn_gear = v.parse().unwrap();
    }
    let u = words(&std::fs::read(folder.join("inputs.bin")).unwrap());
    let n = u[0] as usize;
    let mut o64 = Observer::new(&params).unwrap();
    let mut o_r = Observer::new(&params).unwrap();
    let mut worst_r = 0.0f64;
    let mut o32 = Box::new(single::Observer::new(&params).unwrap());
    let (mut worst, mut sq, mut at) = (0.0f64, 0.0f64, 0);
    let mut f = Vec::with_capacity(n);
    let phi0 = if std::env::var("REL").is_ok() { u[1 + 2] } else { 0.0 };
    for (k, s) in u[1..].chunks_exact(7).enumerate() {
        let mut s: [f64; 7] = s.try_into().unwrap();
        s[2] -= phi0;
        let i64 = Inputs {
            t_em: s[0],
            t_sen: s[1],
            phi_ro: s[2],
            omega_ro: s[3],
            phi_ro_base: 0.0,
            vehicle: Vehicle { v_x: s[4], a_y: s[5], omega_z: s[6] },
        };
        const TURN: f64 = std::f64::consts::TAU;
        let base = (TURN * (s[2] / TURN + 0.5).floor()) as f32;
        let i32 = single::Inputs {
            t_em: s[0] as f32,
            t_sen: s[1] as f32,
            phi_ro: if std::env::var("WHOLE").is_ok() { s[2] as f32 } else { (s[2] - base as f64) as f32 },
            omega_ro: s[3] as f32,
            phi_ro_base: if std::env::var("WHOLE").is_ok() { 0.0 } else { base },
            vehicle: single::learn::Vehicle { v_x: s[4] as f32, a_y: s[5] as f32, omega_z: s[6] as f32 },
        };
        let eps: f64 = std::env::var("EPS").map(|v| v.parse().unwrap()).unwrap_or(-1.0);
        let r = |x: f64| if eps < 0.0 { x as f32 as f64 } else { x * (1.0 + eps) };
        let ir = Inputs {
            t_em: r(s[0]),
            t_sen: r(s[1]),
            phi_ro: r(s[2]),
            omega_ro: r(s[3]),
            phi_ro_base: 0.0,
            vehicle: Vehicle { v_x: r(s[4]), a_y: r(s[5]), omega_z: r(s[6]) },
        };
        let (a, _) = o64.step(&i64);
        let (c, _) = o_r.step(&ir);
        worst_r = worst_r.max((a.f_r_est - c.f_r_est).abs());
        let (b, _) = o32.step(&i32);
        let d = (a.f_r_est - b.f_r_est as f64).abs();
        if d > std::env::var("SHOW").map(|v| v.parse::<f64>().unwrap()).unwrap_or(f64::INFINITY) {
            println!(
                "{k}: {:.2} {:.2} valid {} {} code {} {} nis {:.3} {:.3} x {:.6} {:.6} v {:.5} {:.5}",
                a.f_r_est,
                b.f_r_est,
                a.estimate_valid,
                b.estimate_valid,
                a.fault_code,
                b.fault_code,
                a.nis,
                b.nis,
                a.x_r_est,
                b.x_r_est,
                a.v_r_est,
                b.v_r_est
            );
        }
        if d > worst {
            worst = d;
            at = k;
        }
        sq += a.f_r_est * a.f_r_est;
        f.push((a.f_r_est, b.f_r_est as f64, a.learned[0], b.learned[0] as f64));
    }
    let rms = (sq / n as f64).sqrt();
    println!("f64 on f32-rounded inputs: worst {:.4} %", 100.0 * worst_r / (sq / n as f64).sqrt());
    println!("samples {n}; RMS F_r {rms:.1} N; worst |dF| {worst:.3} N = {:.4} % at sample {at}", 100.0 * worst / rms);
    for k in (0..n).step_by(n / 10) {
        println!("  {k}: f64 {:.3} f32 {:.3} scale {:.5} {:.5}", f[k].0, f[k].1, f[k].2, f[k].3);
    }
}
