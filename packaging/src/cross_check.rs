//! Reference results in the FMI cross-check layout, under
//! `target/cross-check/fmus/2.0/cs/linux64/eps-fmu/<version>/<Model>/` and, for the FMI 3.0 FMUs,
//! `target/cross-check/fmus/3.0/cs/x86_64-linux/eps-fmu/<version>/<Model>/`: the FMU,
//! `<Model>_in.csv`, `<Model>_ref.csv`, `<Model>_ref.opt` and `ReadMe.md`. Both versions share
//! one reference run (the FMI layer is the same; a test holds the FMI 3.0 FMUs to it bit for bit). The references are computed in process
//! by the same library the FMU carries, stepping with the inputs held over each step as an FMI
//! master does; a test re-simulates each FMU from its `_in.csv` with fmpy and meets `_ref.csv`.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use eps_fmu::fmi::logger::LogSink;
use eps_fmu::fmi::{Causality, Instance, ModelInfo, Status, VarType};

pub const START: f64 = 0.0;
pub const STOP: f64 = 2.0;
pub const STEP: f64 = 1e-3;
/// Relative tolerance of the comparison, written to `_ref.opt` (of each column's range).
pub const REL_TOL: f64 = 1e-6;
/// The same for Model Exchange at the importer's default tolerance (measured 4.7e-4 with fmpy's
/// CVode, tests/python/test_model_exchange.py).
pub const REL_TOL_ME: f64 = 1e-3;

struct Stderr;
impl LogSink for Stderr {
    fn emit(&self, status: Status, _category: &str, message: &str) {
        eprintln!("cross-check reference: {status:?}: {message}");
    }
}

/// Inputs of the plant's reference run: driver torque, a motor-torque chirp and a rack force.
fn plant_inputs(t: f64) -> Vec<(&'static str, f64)> {
    use std::f64::consts::PI;
    vec![
        ("T_ha", 1.0 * (2.0 * PI * 0.8 * t).sin()),
        ("T_em_ref", 0.6 * (2.0 * PI * (0.5 * t + 1.0 * t * t)).sin()),
        ("F_r", 300.0 + 500.0 * (2.0 * PI * 1.3 * t).sin()),
    ]
}

/// Column names and rows of a table.
type Table = (Vec<String>, Vec<Vec<f64>>);

/// Runs `info` with `inputs(k, t)` over the experiment; returns the input and the output table.
fn simulate(
    info: &'static ModelInfo,
    inputs: &dyn Fn(usize, f64) -> Vec<(&'static str, f64)>,
) -> Result<(Table, Table), String> {
    let vr =
        |name: &str| info.variables.iter().position(|v| v.name == name).map(|i| i as u32).ok_or(format!("no {name}"));
    let outputs: Vec<(u32, &str)> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|(i, v)| (i as u32, v.name))
        .collect();
    let mut inst = Instance::new(info, "cross-check", Box::new(Stderr), false);
    let ok = |s: Status, what: &str| if s == Status::Ok { Ok(()) } else { Err(format!("{what}: {s:?}")) };
    ok(inst.setup_experiment(None, START, Some(STOP)), "setup")?;
    ok(inst.enter_initialization_mode(), "enter")?;
    ok(inst.exit_initialization_mode(), "exit")?;
    let n = ((STOP - START) / STEP).round() as usize;
    let input_names: Vec<String> = inputs(0, START).iter().map(|(n, _)| n.to_string()).collect();
    let (mut ins, mut outs) = (Vec::new(), Vec::new());
    let record = |inst: &Instance, t: f64, outs: &mut Vec<Vec<f64>>| {
        let mut row = vec![t];
        row.extend(outputs.iter().map(|(r, _)| inst.values().get(*r as usize)));
        outs.push(row);
    };
    // Communication points k * STEP (not a running sum, which drifts a few ulp off the grid that
    // importers such as fmpy compute the same way).
    for k in 0..=n {
        let t = START + k as f64 * STEP;
        let u = inputs(k, t);
        let mut row = vec![t];
        row.extend(u.iter().map(|(_, x)| *x));
        ins.push(row);
        if k == n {
            break;
        }
        for (name, x) in &u {
            ok(inst.set("set", VarType::Real, &[vr(name)?], &|_| *x), name)?;
        }
        if k == 0 {
            record(&inst, t, &mut outs);
        }
        // From this row's time to the next row's, as a master reading `_in.csv` steps.
        let next = START + (k + 1) as f64 * STEP;
        ok(inst.do_step(t, next - t), "step")?;
        record(&inst, next, &mut outs);
    }
    Ok(((input_names, ins), (outputs.iter().map(|(_, n)| n.to_string()).collect(), outs)))
}

fn csv(names: &[String], rows: &[Vec<f64>]) -> String {
    let mut x = String::from("\"time\"");
    for n in names {
        write!(x, ",\"{n}\"").unwrap();
    }
    x.push('\n');
    for row in rows {
        let line: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        x.push_str(&line.join(","));
        x.push('\n');
    }
    x
}

fn write_model(
    fmi: &str,
    dir: &Path,
    info: &'static ModelInfo,
    fmu: &Path,
    ins: (&[String], &[Vec<f64>]),
    outs: (&[String], &[Vec<f64>]),
    about: &str,
) -> Result<(), String> {
    let id = info.model_identifier;
    let io = |e: std::io::Error| e.to_string();
    fs::create_dir_all(dir).map_err(io)?;
    fs::copy(fmu, dir.join(format!("{id}.fmu"))).map_err(io)?;
    fs::write(dir.join(format!("{id}_in.csv")), csv(ins.0, ins.1)).map_err(io)?;
    fs::write(dir.join(format!("{id}_ref.csv")), csv(outs.0, outs.1)).map_err(io)?;
    fs::write(
        dir.join(format!("{id}_ref.opt")),
        format!("StartTime, {START}\nStopTime, {STOP}\nStepSize, {STEP}\nRelTol, {REL_TOL}\n"),
    )
    .map_err(io)?;
    let readme = format!(
        "# {id}: cross-check reference\n\n{about}\n\n* `{id}_in.csv`: the inputs, one row per communication point, held over the step that starts there.\n* `{id}_ref.csv`: the outputs at every communication point from {START} s to {STOP} s, step {STEP} s, computed by the same library this FMU carries.\n* `{id}_ref.opt`: start, stop, step and the relative tolerance of the comparison ({REL_TOL} of each column's range).\n\nRe-simulate with the FMU's default parameters, apply each input row at its time (before {fmi}DoStep, or for Model Exchange at an event there), and compare every output column of `_ref.csv`.\n"
    );
    fs::write(dir.join("ReadMe.md"), readme).map_err(io)?;
    Ok(())
}

/// Writes both models' cross-check folders for both FMI versions (`fmus2`, `fmus3`: plant and
/// observer); returns the folder of each.
pub fn write(
    root: &Path,
    fmus2: &[(&'static ModelInfo, PathBuf); 2],
    fmus3: &[(&'static ModelInfo, PathBuf); 2],
) -> Result<Vec<PathBuf>, String> {
    let (plant, observer) = (&fmus2[0], &fmus2[1]);
    let ((pin, pins), (pout, pouts)) = simulate(plant.0, &|_, t| plant_inputs(t))?;
    // The observer sees the plant's run: commanded torque, torque sensor, rotor angle and speed.
    let column = |name: &str| pout.iter().position(|n| n == name).unwrap() + 1;
    let (c_sen, c_phi, c_omega) = (column("T_sen"), column("phi_ro"), column("omega_ro"));
    let observer_inputs = |k: usize, t: f64| -> Vec<(&'static str, f64)> {
        let row = &pouts[k.min(pouts.len() - 1)];
        let t_em = plant_inputs(t)[1].1;
        vec![("T_em", t_em), ("T_sen", row[c_sen]), ("phi_ro", row[c_phi]), ("omega_ro", row[c_omega])]
    };
    let ((oin, oins), (oout, oouts)) = simulate(observer.0, &observer_inputs)?;
    let mut dirs = Vec::new();
    for (fmi, layout, fmus) in [("fmi2", "fmus/2.0/cs/linux64", fmus2), ("fmi3", "fmus/3.0/cs/x86_64-linux", fmus3)] {
        let base = root.join(layout).join("eps-fmu").join(env!("CARGO_PKG_VERSION"));
        let plant_dir = base.join(plant.0.model_identifier);
        let observer_dir = base.join(observer.0.model_identifier);
        write_model(fmi, &plant_dir, plant.0, &fmus[0].1, (&pin, &pins), (&pout, &pouts),
            "The 4-mass plant at nominal parameters driven by a driver-torque sine (0.8 Hz), a motor-torque chirp (0.5-4.5 Hz) and an offset rack-force sine (1.3 Hz): every input acts.")?;
        write_model(fmi, &observer_dir, observer.0, &fmus[1].1, (&oin, &oins), (&oout, &oouts),
            "The observer at nominal parameters fed with the plant reference run's signals: T_em_ref as T_em, and T_sen, phi_ro, omega_ro from the plant's outputs.")?;
        dirs.extend([plant_dir, observer_dir]);
    }
    // Model Exchange: the plant only, against the same reference (an importer's solver instead
    // of the FMU's own, so to the looser tolerance REL_TOL_ME).
    for (fmi, layout, fmu) in
        [("fmi2", "fmus/2.0/me/linux64", &fmus2[0]), ("fmi3", "fmus/3.0/me/x86_64-linux", &fmus3[0])]
    {
        let dir = root.join(layout).join("eps-fmu").join(env!("CARGO_PKG_VERSION")).join(plant.0.model_identifier);
        write_model(fmi, &dir, plant.0, &fmu.1, (&pin, &pins), (&pout, &pouts),
            "Model Exchange: the same inputs and reference as the Co-Simulation folder; the importer's solver integrates the plant (the inputs change at events, every 1 ms).")?;
        fs::write(
            dir.join(format!("{}_ref.opt", plant.0.model_identifier)),
            format!("StartTime, {START}\nStopTime, {STOP}\nStepSize, {STEP}\nRelTol, {REL_TOL_ME}\n"),
        )
        .map_err(|e| e.to_string())?;
        dirs.push(dir);
    }
    Ok(dirs)
}
