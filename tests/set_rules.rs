//! fmi2Set* against the standard's rules, variable by variable: the FMI layer's quick check of a
//! set (straight from the variable table, without the lookup and its messages) must accept
//! exactly what the full check accepts. Each rule is written here from the standard (FMI 2.0 sec. 3.2.3 / 4.2.4:
//! before initialisation ends parameters and inputs, after it inputs and tunable parameters;
//! a value of the variable's own type; finite unless the model takes a non-finite input),
//! not from the layer's helpers, for every variable of both models, before, during and after
//! initialisation. A refused batch writes nothing.

use std::sync::{Arc, Mutex};

use eps_fmu::fmi::{logger::LogSink, Causality, Instance, ModelInfo, Status, VarType, Variability};
use eps_fmu::models::{eps_plant, rack_force_observer};

/// Collects the messages of the instance's logger.
struct Log(Arc<Mutex<Vec<String>>>);
impl LogSink for Log {
    fn emit(&self, _s: Status, _c: &str, m: &str) {
        self.0.lock().unwrap().push(m.to_owned());
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
}

fn instance(info: &'static ModelInfo, phase: Phase) -> (Instance, Arc<Mutex<Vec<String>>>) {
    let log = Arc::new(Mutex::new(Vec::new()));
    let mut i = Instance::new(info, "set-rules", Box::new(Log(log.clone())), false);
    if phase != Phase::Instantiated {
        assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
    }
    if phase == Phase::StepComplete {
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
    }
    log.lock().unwrap().clear();
    (i, log)
}

/// The standard's answer for one variable in one phase.
fn allowed(causality: Causality, variability: Variability, phase: Phase) -> bool {
    match phase {
        Phase::Instantiated | Phase::Initialization => matches!(causality, Causality::Parameter | Causality::Input),
        Phase::StepComplete => {
            causality == Causality::Input || (causality == Causality::Parameter && variability == Variability::Tunable)
        }
    }
}

const TYPES: [VarType; 3] = [VarType::Real, VarType::Integer, VarType::Boolean];

#[test]
fn every_variable_is_settable_exactly_where_the_standard_allows_it() {
    let mut checked = [0usize; 2];
    for info in [&eps_plant::INFO, &rack_force_observer::INFO] {
        for phase in [Phase::Instantiated, Phase::Initialization, Phase::StepComplete] {
            let (mut i, log) = instance(info, phase);
            for (vr, v) in info.variables.iter().enumerate() {
                let vr = vr as u32;
                let current = i.values().as_slice()[vr as usize];
                let rule = allowed(v.causality, v.variability, phase);
                // Its own type and its current value (a set that passes changes nothing).
                let got = i.set("fmi2SetX", v.ty, &[vr], &|_| current);
                let want = if rule { Status::Ok } else { Status::Error };
                assert_eq!(got, want, "{} {phase:?}: set to {current}", v.name);
                checked[usize::from(rule)] += 1;
                if !rule {
                    let message = log.lock().unwrap().pop().unwrap_or_default();
                    assert!(message.contains(v.name), "{} {phase:?}: the refusal names it: {message:?}", v.name);
                }
                // Another type: refused, and named.
                for ty in TYPES.into_iter().filter(|t| *t != v.ty) {
                    assert_eq!(i.set("fmi2SetX", ty, &[vr], &|_| current), Status::Error, "{} as {ty:?}", v.name);
                    let message = log.lock().unwrap().pop().unwrap_or_default();
                    assert!(message.contains(v.name), "{} as {ty:?}: {message:?}", v.name);
                }
                // Not a number: only where the model takes a non-finite input (a sensor that
                // says it has no reading), and there the value is written.
                if rule && v.ty == VarType::Real {
                    let takes = info.non_finite_inputs.contains(&vr);
                    let got = i.set("fmi2SetReal", VarType::Real, &[vr], &|_| f64::NAN);
                    assert_eq!(got, if takes { Status::Ok } else { Status::Error }, "{} = NaN {phase:?}", v.name);
                    assert_eq!(i.values().as_slice()[vr as usize].is_nan(), takes, "{}", v.name);
                    assert_eq!(i.set("fmi2SetReal", VarType::Real, &[vr], &|_| current), Status::Ok);
                }
            }
            // A value reference beyond the table.
            let beyond = info.variables.len() as u32;
            assert_eq!(i.set("fmi2SetReal", VarType::Real, &[beyond], &|_| 0.0), Status::Error);
            assert!(log.lock().unwrap().pop().unwrap_or_default().contains("unknown value reference"));
        }
    }
    assert!(checked[0] > 100 && checked[1] > 100, "allowed and refused both checked: {checked:?}");
}

#[test]
fn a_refused_batch_writes_none_of_its_values() {
    use rack_force_observer::variables::V;
    for phase in [Phase::Instantiated, Phase::StepComplete] {
        let (mut i, _) = instance(&rack_force_observer::INFO, phase);
        let before = i.values().as_slice().to_vec();
        // Two inputs, then an output: refused as a whole, the inputs keep their values.
        let vrs = [V::omega_ro as u32, V::T_sen as u32, V::F_r_est as u32];
        assert_eq!(i.set("fmi2SetReal", VarType::Real, &vrs, &|k| 7.0 + k as f64), Status::Error);
        assert_eq!(i.values().as_slice(), &before[..], "{phase:?}");
        // Two inputs, then an infinite vehicle speed.
        let vrs = [V::omega_ro as u32, V::T_sen as u32, V::v_x as u32];
        let x = [1.0, 2.0, f64::INFINITY];
        assert_eq!(i.set("fmi2SetReal", VarType::Real, &vrs, &|k| x[k]), Status::Error);
        assert_eq!(i.values().as_slice(), &before[..], "{phase:?}");
        // The same batch, finite: all three written.
        let x = [1.0, 2.0, 3.0];
        assert_eq!(i.set("fmi2SetReal", VarType::Real, &vrs, &|k| x[k]), Status::Ok);
        for (vr, x) in vrs.iter().zip(x) {
            assert_eq!(i.values().as_slice()[*vr as usize], x);
        }
    }
}
