//! Speed figures, printed (nothing is asserted): `cargo bench --bench speed`.
//!
//! * EpsPlant, model_order 4, 3, 2, 1, nominal parameters, 1 ms communication steps, the bench
//!   motor-torque sweep (0.4 N m, 0-3 Hz) against the bench spring: cost per simulated second
//!   and real-time factor, in process (no FMI call overhead beyond the safe layer).
//! * EpsPlant accuracy per cost: 4-mass, a multi-sine of all three inputs, each solver and
//!   tolerance against a RODAS4 run at 1e-11, with a 1.5 ms and the nominal 1 ms dead time.
//! * RackForceObserver: cost of one 1 ms step, with and without the sensor fault checks
//!   (`BENCH_ONLY=observer cargo bench --bench speed` runs these lines alone, `BENCH_ONLY=grip`
//!   the grip line alone;
//!   `BENCH_ONLY=default` the default, learning observer alone for 2 M steps, for a profiler:
//!   `perf record --call-graph dwarf` on the bench binary).
//!
//! `BENCH_DOCS=1 make bench` also writes the tables into docs/plant.md between its markers.

use std::time::Instant;

use eps_fmu::fmi::{logger::LogSink, Instance, Status, VarType};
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

/// An initialised EpsPlant with the given parameters (the others at their defaults).
fn plant_instance(parameters: &[(eps_plant::variables::V, VarType, f64)]) -> Instance {
    let mut i = Instance::new(&eps_plant::INFO, "bench", Box::new(Quiet), false);
    for &(vr, ty, x) in parameters {
        set(&mut i, ty, vr, x);
    }
    i.setup_experiment(None, 0.0, None);
    i.enter_initialization_mode();
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    i
}

fn plant(order: f64, solver: f64, rel_tol: f64, seconds: f64) -> (f64, f64) {
    use eps_plant::variables::V;
    let mut i = plant_instance(&[
        (V::model_order, VarType::Integer, order),
        (V::solver, VarType::Integer, solver),
        (V::rel_tol, VarType::Real, rel_tol),
    ]);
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

/// The multi-sine of all three inputs of the accuracy figures (T_ha, T_em_ref, F_r).
pub fn multi_sine(t: f64) -> [f64; 3] {
    let w = |f: f64| (2.0 * std::f64::consts::PI * f * t).sin();
    [
        2.0 * w(0.7) + 0.5 * w(3.1),
        1.5 * w(1.3) + 0.8 * w(7.7) + 0.3 * w(23.0),
        800.0 * w(0.9) + 300.0 * w(5.3) + 100.0 * w(17.0),
    ]
}

const ACCURACY_OUTPUTS: [eps_plant::variables::V; 10] = {
    use eps_plant::variables::V;
    [V::phi_sw, V::omega_sw, V::T_sen, V::x_r, V::v_r, V::phi_ba, V::omega_ba, V::phi_ro, V::omega_ro, V::T_em]
};

/// 4-mass plant, multi-sine inputs, motor dead time 1.5 ms (not a multiple of the 1 ms step):
/// (wall s per simulated s, internal steps per s, outputs at every communication point).
fn multi_sine_run(solver: f64, rel_tol: f64, dead_time: f64, seconds: f64) -> (f64, f64, Vec<[f64; 10]>) {
    use eps_plant::variables::V;
    let mut i = plant_instance(&[
        (V::solver, VarType::Integer, solver),
        (V::rel_tol, VarType::Real, rel_tol),
        (V::T_t, VarType::Real, dead_time),
    ]);
    let h = 1e-3;
    let n = (seconds / h) as usize;
    let mut out = Vec::with_capacity(n);
    // The inputs are the importer's work: made before the clock starts.
    let inputs: Vec<[f64; 3]> = (0..n).map(|k| multi_sine(k as f64 * h)).collect();
    let clock = Instant::now();
    for (k, u) in inputs.iter().enumerate() {
        let t = k as f64 * h;
        set(&mut i, VarType::Real, V::T_ha, u[0]);
        set(&mut i, VarType::Real, V::T_em_ref, u[1]);
        set(&mut i, VarType::Real, V::F_r, u[2]);
        assert_eq!(i.do_step(t, h), Status::Ok);
        out.push(ACCURACY_OUTPUTS.map(|v| i.values().get(v)));
    }
    let elapsed = clock.elapsed().as_secs_f64();
    (elapsed / seconds, i.values().get(V::solver_steps) / seconds, out)
}

/// The largest deviation of any output from the reference, over that output's range, and which.
fn worst_error(run: &[[f64; 10]], reference: &[[f64; 10]]) -> (f64, &'static str) {
    const NAMES: [&str; 10] =
        ["phi_sw", "omega_sw", "T_sen", "x_r", "v_r", "phi_ba", "omega_ba", "phi_ro", "omega_ro", "T_em"];
    let mut worst = (0.0, NAMES[0]);
    for j in 0..10 {
        let (lo, hi) =
            reference.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| (a.min(r[j]), b.max(r[j])));
        let e = run.iter().zip(reference).map(|(a, b)| (a[j] - b[j]).abs()).fold(0.0, f64::max) / (hi - lo);
        if e > worst.0 {
            worst = (e, NAMES[j]);
        }
    }
    worst
}

fn accuracy_table(out: &mut Report, dead_time: f64, tolerances: &[f64]) {
    const SECONDS: f64 = 3.0;
    const RUNS: usize = 5;
    out.line(format!(
        "EpsPlant accuracy per cost: 4-mass, multi-sine of T_ha, T_em_ref and F_r, dead time {} ms, 1 ms steps, {SECONDS} s;",
        dead_time * 1e3
    ));
    out.line("error = largest deviation of any output from a RODAS4 run at rel_tol 1e-11, over that output's range;");
    out.line(format!("cost = the fastest of {RUNS} runs, inputs made before the clock starts:"));
    out.line("");
    out.line("| solver | rel_tol | internal steps per s | real-time factor | worst error / range (output) |");
    out.line("|---|---|---|---|---|");
    let (_, _, reference) = multi_sine_run(3.0, 1e-11, dead_time, SECONDS);
    for (solver, name) in [(1.0, "ROS2"), (2.0, "RODAS3"), (3.0, "RODAS4")] {
        for &rel_tol in tolerances {
            // A warm-up, then the fastest of five identical runs (the same outputs each time): a
            // 3 s run takes a few ms, where a preemption or a slow phase of this VM shows as cost.
            multi_sine_run(solver, rel_tol, dead_time, 0.3);
            let (mut cost, steps, outputs) = multi_sine_run(solver, rel_tol, dead_time, SECONDS);
            for _ in 1..RUNS {
                cost = cost.min(multi_sine_run(solver, rel_tol, dead_time, SECONDS).0);
            }
            let (e, which) = worst_error(&outputs, &reference);
            out.line(format!("| {name} | {rel_tol:e} | {steps:.0} | {:.0} | {e:.1e} ({which}) |", 1.0 / cost));
        }
    }
}

/// One configuration of the observer for the bench.
#[derive(Clone, Copy)]
struct ObserverCase {
    model: f64,
    learn: bool,
    vehicle: bool,
    adapt: bool,
    checks: bool,
    grip: bool,
    name: &'static str,
}

fn observer_step_ns(c: ObserverCase, steps: usize) -> f64 {
    use rack_force_observer::variables::V;
    let mut i = Instance::new(&rack_force_observer::INFO, "bench", Box::new(Quiet), false);
    i.setup_experiment(None, 0.0, None);
    i.enter_initialization_mode();
    let flag = |b: bool| if b { 1.0 } else { 0.0 };
    set(&mut i, VarType::Integer, V::observer_model, c.model);
    set(&mut i, VarType::Boolean, V::learn_gear, flag(c.learn));
    set(&mut i, VarType::Boolean, V::adapt_friction, flag(c.adapt));
    set(&mut i, VarType::Boolean, V::fault_detection, flag(c.checks));
    set(&mut i, VarType::Boolean, V::grip_estimation, flag(c.grip));
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let h = 1e-3;
    // The inputs of every step, computed before the clock starts (their sines are the harness's
    // cost, not the FMU's: about 35 ns of a step when they were computed in the loop), and set
    // in one call per step, as a host sets its input vector (fmpy's setReal with a list).
    let steering = [V::omega_ro, V::phi_ro, V::T_em, V::T_sen].map(|v| v as u32);
    let bus = [V::v_x, V::a_y, V::omega_z].map(|v| v as u32);
    let vrs: Vec<u32> = if c.vehicle { [&steering[..], &bus[..]].concat() } else { steering.to_vec() };
    let inputs: Vec<[f64; 7]> = (0..steps)
        .map(|k| {
            let t = k as f64 * h;
            [
                50.0 * (6.0 * t).sin(),
                -50.0 / 6.0 * (6.0 * t).cos(),
                0.3 * (6.0 * t).cos(),
                // A torque sensor that moves with the rotor: a constant one is flagged as frozen,
                // and the bench would time the fault path (no filter update) instead of the
                // estimator.
                1.2 * (6.0 * t).cos() + 0.1 * (23.0 * t).sin(),
                // The vehicle bus: 20 m/s, a_y and yaw rate following the steering.
                20.0,
                2.0 * (6.0 * t - 0.3).sin(),
                0.1 * (6.0 * t - 0.4).sin(),
            ]
        })
        .collect();
    let clock = Instant::now();
    for (k, u) in inputs.iter().enumerate() {
        let t = k as f64 * h;
        assert_eq!(i.set("bench", VarType::Real, &vrs, &|j| u[j]), Status::Ok);
        assert_eq!(i.do_step(t, h), Status::Ok);
    }
    let elapsed = clock.elapsed().as_secs_f64() * 1e9 / steps as f64;
    assert_eq!(i.values().get(V::estimate_valid), 1.0, "the bench's inputs must not look like a sensor fault");
    elapsed
}

/// What the bench prints, kept to be written into docs/plant.md when asked.
#[derive(Default)]
struct Report(Vec<String>);

impl Report {
    fn line(&mut self, text: impl Into<String>) {
        let text = text.into();
        println!("{text}");
        self.0.push(text);
    }
}

const DOCS_BEGIN: &str = "<!-- speed tables: generated by BENCH_DOCS=1 make bench -->";
const DOCS_END: &str = "<!-- end of speed tables -->";

/// Replaces the generated speed tables of docs/plant.md with this run's (`BENCH_DOCS=1`).
fn write_docs(report: &Report) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/plant.md");
    let text = std::fs::read_to_string(&path).expect("docs/plant.md");
    let (head, rest) = text.split_once(DOCS_BEGIN).expect("docs/plant.md lacks the speed-table markers");
    let (_, tail) = rest.split_once(DOCS_END).expect("docs/plant.md lacks the end marker of the speed tables");
    let body = report.0.join("\n");
    std::fs::write(&path, format!("{head}{DOCS_BEGIN}\n{body}\n{DOCS_END}{tail}")).expect("write docs/plant.md");
    println!("(written into docs/plant.md)");
}

/// The observers' cost per step, with and without the sensor fault checks (issue 24).
fn observer_lines(out: &mut Report) {
    // The rotor swings at about 1 Hz with 20 mm/s at the rack: the adaptation sees a reversal
    // every half second.
    let case = |model, learn, vehicle, adapt, checks, name| ObserverCase {
        model,
        learn,
        vehicle,
        adapt,
        checks,
        grip: true,
        name,
    };
    let mut paper = None;
    for c in [
        case(1.0, false, false, false, true, "paper's, sec. 3"),
        case(2.0, true, true, false, true, "extended, learning its gear with vehicle signals (the default in a car)"),
        case(2.0, true, false, false, true, "extended, learning its gear, steering-only"),
        case(2.0, false, false, false, true, "extended, learning off"),
        case(2.0, false, false, true, true, "extended, learning off, adapt_friction on"),
        case(2.0, true, true, false, false, "extended, learning with vehicle signals, fault_detection off"),
        ObserverCase {
            grip: false,
            ..case(2.0, true, true, false, true, "extended, learning with vehicle signals, grip_estimation off")
        },
    ] {
        // The fastest of three: this VM's neighbours slow single runs by up to 1.8x (measured:
        // the paper's observer at 148 and at 267 ns in two runs of the same build).
        observer_step_ns(c, 10_000);
        let ns = (0..3).map(|_| observer_step_ns(c, 300_000)).fold(f64::INFINITY, f64::min);
        let ratio = *paper.get_or_insert(ns);
        out.line(format!(
            "RackForceObserver, observer_model {} ({}): {ns:.0} ns per 1 ms step (set the inputs + fmi2DoStep, in process), {:.2}x the paper's; ECU budget 1 ms: {:.0}x.",
            c.model,
            c.name,
            ns / ratio,
            1e6 / ns
        ));
        out.line("");
    }
    grip_line(out);
}

/// The grip estimate's own step (rfo-core's grip.rs, issue 28: at most 100 ns on top of the
/// estimator), called directly on a corner that makes it read the trail and update mu.
fn grip_line(out: &mut Report) {
    use rfo_core::grip::{self, GripInputs, GripState};
    let g = rfo_core::design::grip(&rfo_core::GripParams::NOMINAL, 1e-3, 8.6).expect("nominal grip design");
    // A second of inputs, computed beforehand and cycled.
    let inputs: Vec<GripInputs> = (0..1000)
        .map(|k| {
            let t = k as f64 * 1e-3;
            let a_y = 6.0 * (2.0 * std::f64::consts::PI * t).sin();
            GripInputs {
                f_r: 300.0 * a_y + 20.0 * (7.0 * t).sin(),
                x_r: 0.002 * a_y,
                v_r: 0.012 * std::f64::consts::PI * (2.0 * std::f64::consts::PI * t).cos(),
                valid: true,
                v_x: 22.0,
                a_y,
                omega_z: a_y / 22.0,
            }
        })
        .collect();
    let time = |n: usize| {
        let mut s = GripState::new(&g);
        let clock = Instant::now();
        for k in 0..n {
            grip::step(&g, &mut s, std::hint::black_box(&inputs[k % 1000]));
        }
        std::hint::black_box(&s);
        clock.elapsed().as_secs_f64() * 1e9 / n as f64
    };
    time(10_000);
    let ns = (0..3).map(|_| time(1_000_000)).fold(f64::INFINITY, f64::min);
    out.line(format!(
        "Grip estimate (grip_utilisation, mu_est; rfo-core grip::step called directly, a corner at 22 m/s): {ns:.0} ns per sample on top of the estimator (target 100 ns)."
    ));
    out.line("");
}

fn main() {
    let mut out = Report::default();
    // BENCH_ONLY=observer: the observers' lines alone (nothing written into the docs).
    if std::env::var("BENCH_ONLY").as_deref() == Ok("default") {
        let c = ObserverCase {
            model: 2.0,
            learn: true,
            vehicle: true,
            adapt: false,
            checks: true,
            grip: true,
            name: "default",
        };
        // BENCH_STEPS: fewer steps for an instruction-counting profiler (callgrind).
        let steps = std::env::var("BENCH_STEPS").ok().and_then(|n| n.parse().ok()).unwrap_or(2_000_000);
        println!("{:.0}", observer_step_ns(c, steps));
        return;
    }
    if std::env::var("BENCH_ONLY").as_deref() == Ok("observer") {
        observer_lines(&mut out);
        return;
    }
    // BENCH_ONLY=grip: the grip line alone (for an A/B against another build).
    if std::env::var("BENCH_ONLY").as_deref() == Ok("grip") {
        grip_line(&mut out);
        return;
    }
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    out.line(format!("eps-fmu speed figures ({cores} cores available, one used)."));
    out.line("");
    out.line("EpsPlant, bench torque sweep 0-3 Hz over 30 s, 1 ms communication step, the fastest of 5 runs:");
    out.line("");
    out.line(
        "| model_order | solver | rel_tol | cost per simulated s (ms) | real-time factor | internal steps per s |",
    );
    out.line("|---|---|---|---|---|---|");
    // The default (from the variable table), the default until 2026-12-17 (RODAS3, 1e-4) and
    // the first release's (ROS2, 1e-5) side by side.
    let table = eps_plant::variables::VARIABLES;
    let default_solver = table[eps_plant::variables::V::solver as usize].start;
    let default_tol = table[eps_plant::variables::V::rel_tol as usize].start;
    let name = |solver: f64| ["ROS2", "RODAS3", "RODAS4"][solver as usize - 1];
    let mut configurations = vec![(default_solver, default_tol)];
    for earlier in [(2.0, 1e-4), (1.0, 1e-5)] {
        if !configurations.contains(&earlier) {
            configurations.push(earlier);
        }
    }
    for (solver, rel_tol) in configurations {
        let name = name(solver);
        for order in [4.0, 3.0, 2.0, 1.0] {
            plant(order, solver, rel_tol, 2.0); // warm-up
                                                // The fastest of five identical runs (see `accuracy_table`).
            let (mut cost, steps) = plant(order, solver, rel_tol, 30.0);
            for _ in 1..5 {
                cost = cost.min(plant(order, solver, rel_tol, 30.0).0);
            }
            out.line(format!(
                "| {order} | {name} | {rel_tol:e} | {:.3} | {:.0} | {:.0} |",
                cost * 1e3,
                1.0 / cost,
                steps
            ));
        }
    }
    out.line("");
    accuracy_table(&mut out, 1.5e-3, &[1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8]);
    out.line("");
    accuracy_table(&mut out, 1.0e-3, &[1e-3, 1e-4, 1e-5, 1e-6]);
    out.line("");
    observer_lines(&mut out);
    if std::env::var_os("BENCH_DOCS").is_some() {
        write_docs(&out);
    }
}
