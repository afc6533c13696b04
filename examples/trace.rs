use eps_fmu::fmi2::{logger::LogSink, Instance, Status, VarType};
use eps_fmu::models::eps_plant::{variables::V, INFO};
struct Print;
impl LogSink for Print { fn emit(&self, s: Status, c: &str, m: &str) { eprintln!("{s:?} {c} {m}"); } }
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let order = args.first().copied().unwrap_or(4.0);
    let tol = args.get(1).copied().unwrap_or(1e-6);
    let mut i = Instance::new(&INFO, "t", Box::new(Print), false);
    i.setup_experiment(None, 0.0, None);
    i.set("set", VarType::Integer, &[V::model_order as u32], &|_| order);
    i.set("set", VarType::Real, &[V::rel_tol as u32], &|_| tol);
    i.enter_initialization_mode();
    let clock = std::time::Instant::now();
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let h = 1e-3;
    let mut last = 0.0;
    let mut out = Vec::new();
    let n = (args.get(2).copied().unwrap_or(2.0) / h) as usize;
    for k in 0..n {
        let t = k as f64 * h;
        let u = 0.4 * (2.0 * std::f64::consts::PI * t).sin();
        i.set("set", VarType::Real, &[V::T_em_ref as u32], &|_| u);
        i.do_step(t, h);
        out.push((i.values().get(V::x_r), i.values().get(V::v_r), i.values().get(V::T_sen)));
        let s = i.values().get(V::solver_steps);
        let _ = &mut last;
        if false { println!("{:.3} steps/ms {:5} v_r {:+.3e} w_sw {:+.3e} w_ba {:+.3e} w_ro {:+.3e}", t, (s - last)/20.0, i.values().get(V::v_r), i.values().get(V::omega_sw), i.values().get(V::omega_ba), i.values().get(V::omega_ro)); last = s; }
    }
    let el = clock.elapsed().as_secs_f64();
    println!("order {order} tol {tol:e}: {} steps, {:.2} ms for {} s, RTF {:.0}, {:.0} ns/step", i.values().get(V::solver_steps), el*1e3, n as f64 * h, n as f64 * h / el, el * 1e9 / i.values().get(V::solver_steps));
    let name = format!("/tmp/trace_{order}_{tol:e}.txt");
    std::fs::write(name, out.iter().map(|(a,b,c)| format!("{a:e} {b:e} {c:e}\n")).collect::<String>()).unwrap();
}
