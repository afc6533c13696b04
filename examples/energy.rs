use eps_fmu::fmi2::{logger::LogSink, Instance, Status, VarType};
use eps_fmu::models::eps_plant::{variables::V, INFO};
struct Print;
impl LogSink for Print { fn emit(&self, s: Status, c: &str, m: &str) { eprintln!("{s:?} {c} {m}"); } }
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let mut i = Instance::new(&INFO, "t", Box::new(Print), false);
    i.setup_experiment(None, 0.0, None);
    let zero = [V::T_c_sw, V::T_s_sw, V::b_sw, V::b_sen, V::F_c_r, V::F_s_r, V::b_r, V::b_sc, V::T_c_ba, V::T_s_ba, V::b_ba, V::b_be, V::T_c_ro, V::T_s_ro, V::b_ro, V::i_li2];
    for v in zero { i.set("s", VarType::Real, &[v as u32], &|_| 0.0); }
    i.set("s", VarType::Real, &[V::x_r_max as u32], &|_| 1.0);
    i.set("s", VarType::Real, &[V::rel_tol as u32], &|_| args[1]);
    i.set("s", VarType::Integer, &[V::model_order as u32], &|_| args[0]);
    i.enter_initialization_mode();
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let h = args.get(2).copied().unwrap_or(1e-3);
    let n = (1.3 / h) as usize;
    let mut e0 = 0.0;
    for k in 0..n {
        let t = k as f64 * h;
        let u = if t < 0.2 { 0.5 * (std::f64::consts::PI * t / 0.2).sin().powi(2) } else { 0.0 };
        i.set("s", VarType::Real, &[V::T_em_ref as u32], &|_| u);
        i.do_step(t, h);
        if (t - 0.3).abs() < h / 2.0 { e0 = i.values().get(V::E_stored); }
    }
    let e = i.values().get(V::E_stored);
    println!("order {} tol {:e} h {h:e}: steps {} drift {:e} T_sen {:e}", args[0], args[1], i.values().get(V::solver_steps), (e - e0) / e0, i.values().get(V::T_sen));
}
