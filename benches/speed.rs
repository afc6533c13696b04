//! Speed figures, printed (nothing is asserted): `cargo bench --bench speed`.
//!
//! * EpsPlant, model_order 4, 3, 2, 1, nominal parameters, 1 ms communication steps, the bench
//!   motor-torque sweep (0.4 N m, 0-3 Hz) against the bench spring: cost per simulated second
//!   and real-time factor, in process (no FMI call overhead beyond the safe layer).
//! * RackForceObserver: cost of one 1 ms step.

use std::time::Instant;

use eps_fmu::fmi2::{logger::LogSink, Instance, Status, VarType};
use eps_fmu::models::{eps_plant, rack_force_observer};

struct Quiet;
impl LogSink for Quiet {
    fn emit(&self, s: Status, _c: &str, m: &str) {
        eprintln!("{s:?}: {m}");
    }
}

fn set(i: &mut Instance, ty: VarType, vr: impl Into<usize>, x: f64) {
    assert_eq!(i.set("bench", ty, &[vr.into() as u32], &|_| x), Status::Ok);
}

fn plant(order: f64, rel_tol: f64, seconds: f64) -> (f64, f64) {
    use eps_plant::variables::V;
    let mut i = Instance::new(&eps_plant::INFO, "bench", Box::new(Quiet), false);
    set(&mut i, VarType::Integer, V::model_order, order);
    set(&mut i, VarType::Real, V::rel_tol, rel_tol);
    i.setup_experiment(None, 0.0, None);
    i.enter_initialization_mode();
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let h = 1e-3;
    let n = (seconds / h) as usize;
    let clock = Instant::now();
    for k in 0..n {
        let t = k as f64 * h;
        let phase = 2.0 * std::f64::consts::PI * (0.5 * 3.0 / seconds * t * t);
        let f_r = 9.0e4 * i.values().get(V::x_r) + 2.9e3 * i.values().get(V::v_r);
        set(&mut i, VarType::Real, V::T_em_ref, 0.4 * phase.sin());
        set(&mut i, VarType::Real, V::F_r, f_r);
        assert_eq!(i.do_step(t, h), Status::Ok);
    }
    let elapsed = clock.elapsed().as_secs_f64();
    (elapsed / seconds, i.values().get(V::solver_steps) / seconds)
}

fn observer_step_ns(model: f64, steps: usize) -> f64 {
    use rack_force_observer::variables::V;
    let mut i = Instance::new(&rack_force_observer::INFO, "bench", Box::new(Quiet), false);
    i.setup_experiment(None, 0.0, None);
    i.enter_initialization_mode();
    set(&mut i, VarType::Integer, V::observer_model, model);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let h = 1e-3;
    let clock = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        let w = 50.0 * (6.0 * t).sin();
        set(&mut i, VarType::Real, V::omega_ro, w);
        set(&mut i, VarType::Real, V::phi_ro, -50.0 / 6.0 * (6.0 * t).cos());
        set(&mut i, VarType::Real, V::T_em, 0.3 * (6.0 * t).cos());
        assert_eq!(i.do_step(t, h), Status::Ok);
    }
    clock.elapsed().as_secs_f64() * 1e9 / steps as f64
}

fn main() {
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    println!("eps-fmu speed figures ({cores} cores available, one used)");
    println!("EpsPlant, bench torque sweep 0-3 Hz over 30 s, 1 ms communication step:");
    println!("| model_order | rel_tol | cost per simulated s (ms) | real-time factor | internal steps per s |");
    println!("|---|---|---|---|---|");
    for rel_tol in [1e-5, 1e-4] {
        for order in [4.0, 3.0, 2.0, 1.0] {
            plant(order, rel_tol, 2.0); // warm-up
            let (cost, steps) = plant(order, rel_tol, 30.0);
            println!("| {order} | {rel_tol:e} | {:.3} | {:.0} | {:.0} |", cost * 1e3, 1.0 / cost, steps);
        }
    }
    for (model, name) in [(1.0, "paper's, sec. 3"), (2.0, "extended")] {
        observer_step_ns(model, 10_000);
        let ns = observer_step_ns(model, 1_000_000);
        println!(
            "RackForceObserver, observer_model {model} ({name}): {ns:.0} ns per 1 ms step (set 3 inputs + fmi2DoStep, in process); ECU budget 1 ms: {:.0}x",
            1e6 / ns
        );
    }
}
