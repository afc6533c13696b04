//! The packaged FMUs driven through the C ABI alone by a second host (dlopen via libloading):
//! exported symbols, instantiation checks, misuse, FMU state, many instances.

mod host;

use eps_fmu::models::eps_plant::variables::V as P;
use eps_fmu::models::rack_force_observer::variables::V as O;
use host::*;

fn vr<T: Into<usize>>(v: T) -> u32 {
    v.into() as u32
}

#[test]
fn only_fmi2_symbols_are_exported() {
    // 34 common and Co-Simulation functions and the 10 of Model Exchange (EpsPlant has both
    // interface types; the observer's library carries the same FMI layer and refuses Model
    // Exchange at fmi2Instantiate).
    if host::packaging_only("only fmi2 symbols exported") {
        return;
    }
    for id in ["EpsPlant", "RackForceObserver"] {
        let path = packaged_library(id);
        let out = std::process::Command::new("nm").args(["-D", "--defined-only"]).arg(&path).output().expect("nm");
        let text = String::from_utf8_lossy(&out.stdout);
        let names: Vec<&str> = text.lines().filter_map(|l| l.split_whitespace().nth(2)).collect();
        let foreign: Vec<&&str> = names.iter().filter(|n| !n.starts_with("fmi2")).collect();
        assert!(foreign.is_empty(), "{id} exports {foreign:?}");
        for required in
            ["fmi2Instantiate", "fmi2DoStep", "fmi2GetFMUstate", "fmi2DeSerializeFMUstate", "fmi2GetRealStatus"]
        {
            assert!(names.contains(&required), "{id} lacks {required}");
        }
        assert_eq!(names.len(), 44, "{id}: {names:?}");
    }
}

#[test]
fn instantiate_refuses_bad_arguments_with_a_message() {
    let fmu = Fmu::load("EpsPlant");
    let cases = [
        ("host", 1, "{not-a-guid}", Some("file:///tmp"), "unknown fmuGUID"),
        (
            "host",
            7,
            EPS_PLANT_GUID,
            Some("file:///tmp"),
            "fmuType 7 is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)",
        ),
        ("", 1, EPS_PLANT_GUID, Some("file:///tmp"), "instanceName is null or empty"),
    ];
    for (name, ty, guid, res, expected) in cases {
        let (inst, log) = fmu.instantiate_with(name, ty, guid, res);
        assert!(inst.is_none(), "accepted {guid} {ty} {res:?}");
        let log = log.lock().unwrap();
        assert!(log.iter().any(|(s, _, m)| *s == ERROR && m.contains(expected)), "{expected}: {log:?}");
    }
    // Each FMU's library carries its own model only: the plant's refuses the observer's GUID,
    // and the other way round.
    if host::packaging_only("one model per library") {
        return;
    }
    let (inst, log) = fmu.instantiate_with("host", 1, OBSERVER_GUID, None);
    assert!(inst.is_none());
    assert!(log.lock().unwrap().iter().any(|(_, _, m)| m.contains("this library implements EpsPlant")), "{log:?}");
    let obs = Fmu::load("RackForceObserver");
    let (inst, _) = obs.instantiate_with("host", 1, EPS_PLANT_GUID, None);
    assert!(inst.is_none());
    // The observer is a sampled ECU task: Co-Simulation only.
    let (inst, log) = obs.instantiate_with("host", 0, OBSERVER_GUID, None);
    assert!(inst.is_none());
    assert!(
        log.lock().unwrap().iter().any(|(_, _, m)| m.contains("RackForceObserver supports Co-Simulation only")),
        "{log:?}"
    );
}

#[test]
fn each_packaged_binary_holds_its_own_model_only_and_is_stripped() {
    // No code or variable name of the other model, no debug info (a supplier hands over the
    // observer alone without the plant inside it).
    if host::packaging_only("one model per library, stripped") {
        return;
    }
    let plant_only = ["x_r_start", "solver_steps", "E_stored", "EpsPlant has"];
    let observer_only = ["F_r_est", "sigma_w_Fr", "observer_model", "RackForceObserver has"];
    for (id, foreign) in [("EpsPlant", observer_only), ("RackForceObserver", plant_only)] {
        let bytes = std::fs::read(packaged_library(id)).unwrap();
        let contains = |needle: &str| bytes.windows(needle.len()).any(|w| w == needle.as_bytes());
        for name in foreign {
            assert!(!contains(name), "{id}'s binary contains {name}");
        }
        assert!(contains(if id == "EpsPlant" { "x_r_start" } else { "F_r_est" }), "{id} lacks its own names");
        let sections =
            std::process::Command::new("readelf").arg("-S").arg(packaged_library(id)).output().expect("readelf");
        let sections = String::from_utf8_lossy(&sections.stdout);
        assert!(
            sections.contains(".dynsym") && !sections.contains(".debug_") && !sections.contains(".symtab"),
            "{id}: {sections}"
        );
        assert!(bytes.len() < 2_000_000, "{id}: {} bytes", bytes.len());
    }
}

#[test]
fn instantiate_accepts_null_empty_and_both_file_uri_forms_as_resource_location() {
    // FMI 2.0 lets an importer pass a null location for an FMU without resources (fmusim does);
    // both file:///abs/path and file:/abs/path are mandatory forms. Neither FMU reads resources.
    for id in ["EpsPlant", "RackForceObserver"] {
        let fmu = Fmu::load(id);
        let guid = if id == "EpsPlant" { EPS_PLANT_GUID } else { OBSERVER_GUID };
        for res in [None, Some(""), Some("file:///tmp/eps-fmu/resources"), Some("file:/tmp/eps-fmu/resources")] {
            let (inst, log) = fmu.instantiate_with("host", 1, guid, res);
            let inst = inst.unwrap_or_else(|| panic!("{id} refused {res:?}: {:?}", log.lock().unwrap()));
            inst.initialize();
            assert_eq!(inst.do_step(0.0, 1e-3), OK, "{id} {res:?}");
        }
    }
}

#[test]
fn misuse_is_refused_with_a_message_and_changes_nothing() {
    let fmu = Fmu::load("EpsPlant");
    let i = fmu.instantiate(EPS_PLANT_GUID);
    // Before initialisation: get and step are illegal.
    assert_eq!(i.get_real(&[vr(P::x_r)]).0, ERROR);
    assert!(i.last_message().contains("fmi2GetReal: illegal call in state instantiated"), "{}", i.last_message());
    assert_eq!(i.do_step(0.0, 1e-3), ERROR);
    assert!(i.last_message().contains("fmi2DoStep"));
    assert_eq!(i.exit_init(), ERROR);
    i.initialize();
    let before = i.get_real(&[vr(P::x_r), vr(P::T_ha)]).1;
    type Check<'a> = (Box<dyn Fn() -> Status + 'a>, &'static str);
    let checks: Vec<Check> = vec![
        (Box::new(|| i.set_real(&[vr(P::x_r)], &[1.0])), "x_r (value reference 6) is an output"),
        (Box::new(|| i.set_real(&[vr(P::J_sw)], &[1.0])), "fixed parameter"),
        (Box::new(|| i.set_real(&[9999], &[1.0])), "unknown value reference 9999"),
        (Box::new(|| i.set_real(&[vr(P::T_ha)], &[f64::NAN])), "T_ha = NaN is not a finite number"),
        (Box::new(|| i.set_real(&[vr(P::T_ha)], &[f64::INFINITY])), "T_ha = inf is not a finite number"),
        (Box::new(|| i.set_real(&[vr(P::model_order)], &[1.0])), "not of type Real"),
        (Box::new(|| i.set_integer(&[vr(P::model_order)], &[3])), "fixed parameter"),
        (Box::new(|| i.do_step(0.5, 1e-3)), "currentCommunicationPoint 0.5 does not match the instance's time 0"),
        (Box::new(|| i.do_step(0.0, 0.0)), "communicationStepSize 0 must be a positive number"),
        (Box::new(|| i.do_step(0.0, -1e-3)), "must be a positive number"),
        (Box::new(|| i.setup(0.0)), "fmi2SetupExperiment: illegal call in state stepComplete"),
        (Box::new(|| i.enter_init()), "fmi2EnterInitializationMode: illegal call"),
    ];
    for (call, text) in checks {
        assert_eq!(call(), ERROR, "{text}");
        assert!(i.last_message().contains(text), "expected '{text}', got '{}'", i.last_message());
    }
    // A refused multi-value set changes none of the values.
    assert_eq!(i.set_real(&[vr(P::T_ha), vr(P::F_r), 9999], &[1.0, 2.0, 3.0]), ERROR);
    assert_eq!(i.get_real(&[vr(P::x_r), vr(P::T_ha)]).1, before);
    assert_eq!(i.real(vr(P::F_r)), 0.0);
    // Null arrays with nvr > 0; nvr = 0 is fine.
    let set: libloading::Symbol<unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status> =
        fmu.symbol("fmi2SetReal").unwrap();
    assert_eq!(unsafe { set(i.c, std::ptr::null(), 1, [1.0].as_ptr()) }, ERROR);
    assert!(i.last_message().contains("vr is a null pointer"));
    assert_eq!(unsafe { set(i.c, [0u32].as_ptr(), 1, std::ptr::null()) }, ERROR);
    assert_eq!(unsafe { set(i.c, std::ptr::null(), 0, std::ptr::null()) }, OK);
    assert_eq!(unsafe { set(std::ptr::null_mut(), [0u32].as_ptr(), 1, [1.0].as_ptr()) }, ERROR);
    // Still usable: it steps.
    assert_eq!(i.set_real(&[vr(P::T_em_ref)], &[1.0]), OK);
    for k in 0..10 {
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    assert!(i.real(vr(P::T_em)) > 0.0);
}

#[test]
fn non_physical_parameters_fail_initialisation_with_their_name() {
    let fmu = Fmu::load("EpsPlant");
    let cases: [(P, f64, &str); 6] = [
        (P::m_r, 0.0, "m_r = 0 must be positive"),
        (P::c_sc, -1.0, "c_sc = -1 must be positive"),
        (P::J_ro, -1e-4, "J_ro = -0.0001 must be positive"),
        (P::b_r, -5.0, "b_r = -5 must not be negative"),
        (P::T_s_ba, 0.01, "static friction T_s_ba = 0.01 is below the Coulomb friction T_c_ba = 0.05"),
        (P::x_r_start, 0.2, "x_r_start = 0.2 m lies beyond the end stop"),
    ];
    for (p, value, text) in cases {
        let i = fmu.instantiate(EPS_PLANT_GUID);
        assert_eq!(i.set_real(&[vr(p)], &[value]), OK);
        assert_eq!(i.setup(0.0), OK);
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.exit_init(), ERROR, "{p:?} = {value} accepted");
        assert!(i.last_message().contains(text), "{}", i.last_message());
        // The error state: stepping is refused, reset brings the instance back.
        assert_eq!(i.do_step(0.0, 1e-3), ERROR);
        assert_eq!(i.reset(), OK);
        i.initialize();
        assert_eq!(i.do_step(0.0, 1e-3), OK);
    }
    let i = fmu.instantiate(EPS_PLANT_GUID);
    assert_eq!(i.set_integer(&[vr(P::model_order)], &[5]), OK);
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), ERROR);
    assert!(i.last_message().contains("model_order = 5 must be 4, 3, 2 or 1"));
}

/// Drives the plant with a torque sine and a force sine for `n` steps from step `from`.
fn drive(i: &Instance, from: usize, n: usize, h: f64) -> Vec<u64> {
    let mut out = Vec::new();
    for k in from..from + n {
        let t = k as f64 * h;
        let u = [1.5 * (7.0 * t).sin(), 0.3 * (11.0 * t).sin(), 400.0 * (3.0 * t).cos()];
        assert_eq!(i.set_real(&[vr(P::T_em_ref), vr(P::T_ha), vr(P::F_r)], &u), OK);
        assert_eq!(i.do_step(t, h), OK, "{:?}", i.messages());
        let (_, y) = i.get_real(&[vr(P::x_r), vr(P::v_r), vr(P::phi_ro), vr(P::T_sen), vr(P::T_em), vr(P::W_diss)]);
        out.extend(y.iter().map(|x| x.to_bits()));
    }
    out
}

#[test]
fn restoring_a_state_gives_bit_identical_results_also_in_another_instance() {
    let fmu = Fmu::load("EpsPlant");
    let h = 1e-3;
    let a = fmu.instantiate(EPS_PLANT_GUID);
    a.initialize();
    drive(&a, 0, 300, h);
    let (s, state) = a.get_state();
    assert_eq!(s, OK);
    let bytes = a.serialize(state);
    let first = drive(&a, 300, 300, h);
    assert_eq!(a.set_state(state), OK);
    let again = drive(&a, 300, 300, h);
    assert_eq!(first, again, "restored run differs");
    // Into a fresh instance through the byte buffer.
    let b = fmu.instantiate(EPS_PLANT_GUID);
    let (s, state_b) = b.deserialize(&bytes);
    assert_eq!(s, OK, "{:?}", b.messages());
    assert_eq!(b.set_state(state_b), OK, "{:?}", b.messages());
    assert_eq!(drive(&b, 300, 300, h), first, "deserialized run differs");
    assert_eq!(a.free_state(state), OK);
    assert_eq!(b.free_state(state_b), OK);
    // Truncated and foreign buffers are refused and change nothing.
    for bad in [&bytes[..bytes.len() / 2], &bytes[..7], b"not a state at all, not at all".as_slice()] {
        let (s, _) = b.deserialize(bad);
        assert_eq!(s, ERROR);
        assert!(b.last_message().contains("fmi2DeSerializeFMUstate: refused"), "{}", b.last_message());
    }
    let observer = Fmu::load("RackForceObserver");
    let obs = observer.instantiate(OBSERVER_GUID);
    let (s, _) = obs.deserialize(&bytes);
    assert_eq!(s, ERROR);
    assert!(obs.last_message().contains("belongs to another model"), "{}", obs.last_message());
}

#[test]
fn parallel_instances_match_sequential_runs() {
    let fmu = Fmu::load("EpsPlant");
    let run = |order: i32| {
        let i = fmu.instantiate(EPS_PLANT_GUID);
        assert_eq!(i.set_integer(&[vr(P::model_order)], &[order]), OK);
        i.initialize();
        drive(&i, 0, 400, 1e-3)
    };
    let sequential: Vec<Vec<u64>> = (0..8).map(|k| run(4 - (k % 4))).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8).map(|k| s.spawn(move || run(4 - (k % 4)))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(sequential, parallel);
}

#[test]
fn observer_exposes_its_gain_and_estimates() {
    let fmu = Fmu::load("RackForceObserver");
    let i = fmu.instantiate(OBSERVER_GUID);
    i.initialize();
    let j = i.real(vr(O::J_1m));
    assert!((j - 2.6766e-4).abs() < 1e-8, "J_1m {j}");
    assert!(i.real(vr(O::L_F_phi)).abs() > 0.0);
    assert_eq!(i.set_real(&[vr(O::F_r_est)], &[1.0]), ERROR);
    assert!(i.last_message().contains("is an output"));
    assert_eq!(i.set_real(&[vr(O::J_1m)], &[1.0]), ERROR);
    assert!(i.last_message().contains("calculated parameter"));
}

#[test]
#[cfg_attr(
    not(feature = "panic-probe"),
    ignore = "needs the panic probe: cargo test --features panic-probe (make test-rust)"
)]
fn a_panic_inside_a_model_becomes_fatal_and_spares_other_instances() {
    // The library cargo built beside this test, with the model that panics (feature panic-probe).
    let path = host::cargo_built_library();
    assert!(path.exists(), "{} missing", path.display());
    let fmu = Fmu::load_path(path);
    let guid = "{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2999}";
    let probe = fmu.instantiate(guid);
    let bystander = fmu.instantiate(EPS_PLANT_GUID);
    probe.initialize();
    bystander.initialize();
    assert_eq!(probe.set_real(&[0], &[1.0]), OK);
    assert_eq!(probe.do_step(0.0, 1e-3), OK);
    assert_eq!(probe.set_real(&[0], &[13.0]), OK);
    assert_eq!(probe.do_step(1e-3, 1e-3), FATAL);
    let log = probe.log.lock().unwrap().clone();
    assert!(
        log.iter().any(|(s, c, m)| *s == FATAL
            && c == "logStatusFatal"
            && m.contains("fmi2DoStep: internal error (panic probe: u = 13)")),
        "{log:?}"
    );
    // Fatal is final: every call but fmi2FreeInstance answers fmi2Fatal.
    assert_eq!(probe.do_step(2e-3, 1e-3), FATAL);
    assert_eq!(probe.get_real(&[1]).0, FATAL);
    assert_eq!(probe.reset(), FATAL);
    // The other instance in the same process carries on.
    for k in 0..5 {
        assert_eq!(bystander.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
}

#[test]
fn life_cycle_debug_logging_and_status_calls() {
    use std::ffi::{c_char, CString};
    let fmu = Fmu::load("EpsPlant");
    let i = fmu.instantiate(EPS_PLANT_GUID);
    type DebugLogging = unsafe extern "C" fn(Component, i32, usize, *const *const c_char) -> Status;
    let debug: libloading::Symbol<DebugLogging> = fmu.symbol("fmi2SetDebugLogging").unwrap();
    let bad = CString::new("logNonsense").unwrap();
    assert_eq!(unsafe { debug(i.c, 1, 1, [bad.as_ptr()].as_ptr()) }, ERROR);
    assert!(i.last_message().contains("unknown log category \"logNonsense\""), "{}", i.last_message());
    let calls = CString::new("logCalls").unwrap();
    assert_eq!(unsafe { debug(i.c, 1, 1, [calls.as_ptr()].as_ptr()) }, OK);
    i.clear_log();
    assert_eq!(i.setup_with_stop(0.0, 0.01), OK);
    assert!(i
        .log
        .lock()
        .unwrap()
        .iter()
        .any(|(s, c, m)| *s == OK && c == "logCalls" && m.starts_with("fmi2SetupExperiment")));
    assert_eq!(unsafe { debug(i.c, 0, 0, std::ptr::null()) }, OK); // all categories off
    assert_eq!(i.enter_init(), OK);
    // In initialization mode the outputs follow the parameters set so far.
    assert_eq!(i.set_real(&[vr(P::x_r_start)], &[0.01]), OK);
    assert!((i.real(vr(P::phi_ro)) - 0.01 * 2.75 * 897.6).abs() < 1e-9);
    assert_eq!(i.exit_init(), OK);
    for k in 0..10 {
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    assert_eq!(i.do_step(0.01, 1e-3), ERROR);
    assert!(i.last_message().contains("goes past the stopTime 0.01"), "{}", i.last_message());
    type RealStatus = unsafe extern "C" fn(Component, u32, *mut f64) -> Status;
    type StepStatus = unsafe extern "C" fn(Component, u32, *mut i32) -> Status;
    let real_status: libloading::Symbol<RealStatus> = fmu.symbol("fmi2GetRealStatus").unwrap();
    let status: libloading::Symbol<StepStatus> = fmu.symbol("fmi2GetStatus").unwrap();
    let mut t = 0.0;
    assert_eq!(unsafe { real_status(i.c, 2, &mut t) }, OK); // fmi2LastSuccessfulTime
    assert!((t - 0.01).abs() < 1e-15);
    let mut s = -1;
    assert_eq!(unsafe { status(i.c, 0, &mut s) }, DISCARD); // no asynchronous step
    assert!(i.last_message().contains("never returns fmi2Pending"));
    let cancel: libloading::Symbol<unsafe extern "C" fn(Component) -> Status> = fmu.symbol("fmi2CancelStep").unwrap();
    assert_eq!(unsafe { cancel(i.c) }, ERROR);
    assert_eq!(i.terminate(), OK);
    assert_eq!(i.do_step(0.01, 1e-3), ERROR);
    assert!(i.last_message().contains("illegal call in state terminated"));
    let _ = i.real(vr(P::x_r)); // get stays allowed
    assert_eq!(i.reset(), OK);
    i.initialize();
    assert_eq!(i.do_step(0.0, 1e-3), OK);
}

#[test]
fn rollback_with_a_smaller_step_equals_taking_it_first() {
    // A master that rejects a step: get state, step 2 ms, set state, step 1 ms twice. The
    // result equals a run that took 1 ms steps from the start, bit for bit.
    let fmu = Fmu::load("EpsPlant");
    let direct = fmu.instantiate(EPS_PLANT_GUID);
    let retried = fmu.instantiate(EPS_PLANT_GUID);
    direct.initialize();
    retried.initialize();
    let u = [vr(P::T_em_ref), vr(P::F_r)];
    for k in 0..200 {
        let t = k as f64 * 1e-3;
        let v = [1.0 + (5.0 * t).sin(), 200.0 * (2.0 * t).cos()];
        assert_eq!(direct.set_real(&u, &v), OK);
        assert_eq!(direct.do_step(t, 1e-3), OK);
        assert_eq!(retried.set_real(&u, &v), OK);
        if k % 2 == 0 {
            let (_, s) = retried.get_state();
            assert_eq!(retried.do_step(t, 2e-3), OK);
            assert_eq!(retried.set_state(s), OK);
            assert_eq!(retried.free_state(s), OK);
        }
        assert_eq!(retried.do_step(t, 1e-3), OK);
        let names = [vr(P::x_r), vr(P::omega_ro), vr(P::T_sen), vr(P::T_em)];
        let a: Vec<u64> = direct.get_real(&names).1.iter().map(|x| x.to_bits()).collect();
        let b: Vec<u64> = retried.get_real(&names).1.iter().map(|x| x.to_bits()).collect();
        assert_eq!(a, b, "step {k}");
    }
}

#[test]
fn sixteen_parallel_instances_of_each_fmu_match_sequential_runs() {
    let fmu = Fmu::load("EpsPlant");
    let observer = Fmu::load("RackForceObserver");
    let run = |k: usize| -> Vec<u64> {
        if k.is_multiple_of(2) {
            let i = fmu.instantiate(EPS_PLANT_GUID);
            i.initialize();
            drive(&i, 0, 300, 1e-3)
        } else {
            let i = observer.instantiate(OBSERVER_GUID);
            i.initialize();
            let mut out = Vec::new();
            for s in 0..300 {
                let t = s as f64 * 1e-3;
                let y = [0.3 * (7.0 * t).sin(), 40.0 * (3.0 * t).sin(), 120.0 * (3.0 * t).cos()];
                assert_eq!(i.set_real(&[vr(O::T_em), vr(O::phi_ro), vr(O::omega_ro)], &y), OK);
                assert_eq!(i.do_step(t, 1e-3), OK);
                out.push(i.real(vr(O::F_r_est)).to_bits());
            }
            out
        }
    };
    let sequential: Vec<Vec<u64>> = (0..32).map(run).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..32).map(|k| s.spawn(move || run(k))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(sequential, parallel);
}

/// Drives an observer with varying inputs (a torque that changes every step, so the motor
/// path's delay line and lag hold information) and returns its outputs' bits per step.
fn drive_observer(i: &Instance, from: usize, n: usize, h: f64) -> Vec<u64> {
    let inputs = [vr(O::T_em), vr(O::T_sen), vr(O::phi_ro), vr(O::omega_ro)];
    let outputs = [vr(O::F_r_est), vr(O::omega_ro_est), vr(O::T_f_est), vr(O::friction_scale), vr(O::v_r_est)];
    let mut out = Vec::new();
    for k in from..from + n {
        let t = k as f64 * h;
        let omega = 30.0 * (7.0 * t).sin();
        let u = [2.0 * (11.0 * t).sin(), 1.5 * (3.0 * t).cos(), -30.0 / 7.0 * (7.0 * t).cos(), omega];
        assert_eq!(i.set_real(&inputs, &u), OK);
        assert_eq!(i.do_step(t, h), OK, "{:?}", i.messages());
        out.extend(i.get_real(&outputs).1.iter().map(|x| x.to_bits()));
    }
    out
}

#[test]
fn observer_state_restores_bit_identically_with_its_motor_path_in_both_structures() {
    // A restored or deserialised observer continues exactly as the uninterrupted one: the
    // estimate, the motor path's delay line and lag, and the extended observer's friction
    // adaptation are all in the state (a restore without the motor path is off by hundreds of N).
    let fmu = Fmu::load("RackForceObserver");
    for (model, adapt) in [(1, 0), (2, 0), (2, 1)] {
        let setup = |i: &Instance| {
            assert_eq!(i.setup(0.0), OK);
            assert_eq!(i.enter_init(), OK);
            assert_eq!(i.set_integer(&[vr(O::observer_model)], &[model]), OK);
            assert_eq!(i.set_boolean(&[vr(O::adapt_friction)], &[adapt]), OK);
            assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
        };
        let h = 1e-3;
        let a = fmu.instantiate(OBSERVER_GUID);
        setup(&a);
        drive_observer(&a, 0, 400, h);
        let (s, state) = a.get_state();
        assert_eq!(s, OK);
        let bytes = a.serialize(state);
        let first = drive_observer(&a, 400, 300, h);
        assert_eq!(a.set_state(state), OK);
        assert_eq!(drive_observer(&a, 400, 300, h), first, "model {model}: restored run differs");
        let b = fmu.instantiate(OBSERVER_GUID);
        setup(&b);
        let (s, state_b) = b.deserialize(&bytes);
        assert_eq!(s, OK, "{:?}", b.messages());
        assert_eq!(b.set_state(state_b), OK, "{:?}", b.messages());
        assert_eq!(drive_observer(&b, 400, 300, h), first, "model {model}: deserialised run differs");
        assert_eq!(a.free_state(state), OK);
        assert_eq!(b.free_state(state_b), OK);
    }
}

/// An observer of structure `model` (1 the paper's, 2 extended), initialised.
fn observer_instance(fmu: &Fmu, model: i32) -> Instance<'_> {
    let i = fmu.instantiate(OBSERVER_GUID);
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_integer(&[vr(O::observer_model)], &[model]), OK);
    assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
    i
}

#[test]
fn a_nan_sensor_signal_is_taken_flagged_bounded_told_once_and_recovered_from() {
    // fmi2SetReal of NaN into an observer input answers OK: the observer checks its signals
    // itself (ModelInfo::non_finite_inputs). The estimate is not valid, finite and bounded by the
    // last valid one; one warning for the whole episode, one when it is valid again.
    let fmu = Fmu::load("RackForceObserver");
    let h = 1e-3;
    for model in [1, 2] {
        for input in [O::T_em, O::T_sen, O::phi_ro, O::omega_ro] {
            let i = observer_instance(&fmu, model);
            drive_observer(&i, 0, 300, h);
            assert!(i.boolean(vr(O::estimate_valid)) && i.integer(vr(O::fault_code)) == 0, "{:?}", i.messages());
            let last_valid = i.real(vr(O::F_r_est)).abs();
            i.clear_log();
            for k in 300..350 {
                assert_eq!(i.set_real(&[vr(input)], &[f64::NAN]), OK, "{:?}", i.messages());
                assert_eq!(i.do_step(k as f64 * h, h), OK, "{:?}", i.messages());
                let estimate = i.real(vr(O::F_r_est));
                assert!(estimate.is_finite() && estimate.abs() <= last_valid, "{estimate} against {last_valid}");
                assert!(!i.boolean(vr(O::estimate_valid)));
                assert_eq!(i.integer(vr(O::fault_code)) & 1, 1);
            }
            let log = i.messages();
            assert_eq!(log.len(), 1, "model {model}, {input:?}: {log:?}");
            assert!(
                log[0].contains("an input is not a finite number (fault_code 1)") && log[0].contains("= NaN"),
                "{log:?}"
            );
            // The sensors agree again: valid after recovery_time and the settling, 40 samples.
            i.clear_log();
            let back = (350..450).find(|&k| {
                drive_observer(&i, k, 1, h);
                i.boolean(vr(O::estimate_valid))
            });
            assert_eq!(back, Some(389), "model {model}, {input:?}: {:?}", i.messages());
            let log = i.messages();
            assert!(
                log.len() == 1 && log[0].contains("estimate valid again at t = 0.3890 s, 0.0900 s after"),
                "{log:?}"
            );
        }
    }
    // The plant's inputs are physics, not sensor signals: NaN stays refused there.
    let plant_fmu = Fmu::load("EpsPlant");
    let plant = plant_fmu.instantiate(EPS_PLANT_GUID);
    plant.initialize();
    assert_eq!(plant.set_real(&[vr(P::T_ha)], &[f64::NAN]), ERROR);
}

#[test]
fn with_fault_detection_off_a_nan_signal_fails_the_step_instead() {
    let fmu = Fmu::load("RackForceObserver");
    let i = fmu.instantiate(OBSERVER_GUID);
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_boolean(&[vr(O::fault_detection)], &[0]), OK);
    assert_eq!(i.exit_init(), OK);
    drive_observer(&i, 0, 10, 1e-3);
    assert_eq!(i.set_real(&[vr(O::omega_ro)], &[f64::NAN]), OK);
    assert_eq!(i.do_step(0.01, 1e-3), ERROR);
    assert!(i.last_message().contains("the estimate is no longer finite"), "{:?}", i.messages());
}

#[test]
fn an_observer_state_taken_during_a_fault_continues_bit_identically() {
    // The monitor's windows, phase and held estimate are part of the FMU state.
    let fmu = Fmu::load("RackForceObserver");
    let h = 1e-3;
    for model in [1, 2] {
        let a = observer_instance(&fmu, model);
        drive_observer(&a, 0, 300, h);
        let stuck = |i: &Instance, from: usize, n: usize| -> Vec<u64> {
            let mut out = Vec::new();
            for k in from..from + n {
                assert_eq!(i.set_real(&[vr(O::phi_ro)], &[0.25]), OK);
                assert_eq!(i.do_step(k as f64 * h, h), OK);
                out.extend([i.real(vr(O::F_r_est)).to_bits(), i.integer(vr(O::fault_code)) as u64]);
            }
            out
        };
        stuck(&a, 300, 30);
        assert!(!a.boolean(vr(O::estimate_valid)));
        let (s, state) = a.get_state();
        assert_eq!(s, OK);
        let bytes = a.serialize(state);
        let mut first = stuck(&a, 330, 10);
        first.extend(drive_observer(&a, 340, 100, h));
        let b = observer_instance(&fmu, model);
        let (s, state_b) = b.deserialize(&bytes);
        assert_eq!(s, OK, "{:?}", b.messages());
        assert_eq!(b.set_state(state_b), OK, "{:?}", b.messages());
        let mut second = stuck(&b, 330, 10);
        second.extend(drive_observer(&b, 340, 100, h));
        assert_eq!(first, second, "model {model}");
        assert_eq!(a.free_state(state), OK);
        assert_eq!(b.free_state(state_b), OK);
    }
}

#[test]
fn extended_observer_refuses_bad_parameters_with_their_names() {
    let fmu = Fmu::load("RackForceObserver");
    for (name, vr_, value, expected) in [
        ("c_sc", vr(O::c_sc), 0.0, "c_sc = 0 must be positive"),
        ("c_be", vr(O::c_be), -1.0, "c_be = -1 must be positive"),
        ("sigma_w_Fr", vr(O::sigma_w_Fr), 0.0, "sigma_w_Fr = 0 must be positive"),
        ("F_s_r", vr(O::F_s_r), 100.0, "F_s_r = 100 is below the Coulomb friction F_c_r = 200"),
    ] {
        let i = fmu.instantiate(OBSERVER_GUID);
        assert_eq!(i.setup(0.0), OK);
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.set_real(&[vr_], &[value]), OK);
        assert_eq!(i.exit_init(), ERROR, "{name} accepted");
        assert!(i.last_message().contains(expected), "{name}: {}", i.last_message());
    }
    let i = fmu.instantiate(OBSERVER_GUID);
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_integer(&[vr(O::observer_model)], &[3]), OK);
    assert_eq!(i.exit_init(), ERROR);
    assert!(i.last_message().contains("observer_model = 3 must be 1"), "{}", i.last_message());
}

#[test]
fn a_dead_time_off_the_step_grid_acts_at_its_instant_inside_a_step() {
    // T_t = 1.5 ms with 1 ms steps and a new reference at every step (1, 2, 3, ... N m): each
    // reaches the motor 1.5 ms later, in the middle of a step, and eq. 2e then gives T_em
    // exactly, relaxing with tau_em towards the reference in force. A step that is not split at
    // that instant, split at the wrong one, or run past its end to the next change, is off by a
    // large part of it; the integrator's T_em is exact, so the bound is rounding.
    let fmu = Fmu::load("EpsPlant");
    let i = fmu.instantiate(EPS_PLANT_GUID);
    assert_eq!(i.set_real(&[vr(P::T_t)], &[1.5e-3]), OK);
    i.initialize();
    let (tau, h, delay) = (i.real(vr(P::tau_em)), 1e-3, 1.5e-3);
    let reference = |k: usize| (k + 1) as f64;
    // The reference in force at time t: the one set at the last step start before t - T_t.
    let delayed = |t: f64| if t < delay { 0.0 } else { reference(((t - delay) / h + 1e-9).floor() as usize) };
    let mut want = 0.0;
    for k in 0..6 {
        assert_eq!(i.set_real(&[vr(P::T_em_ref)], &[reference(k)]), OK);
        assert_eq!(i.do_step(k as f64 * h, h), OK);
        // Exact over the step: relax towards the delayed reference, piece by piece.
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        let mut cuts = vec![t0];
        let b = t0 + (delay - h * (delay / h).floor());
        if b > t0 && b < t1 {
            cuts.push(b);
        }
        cuts.push(t1);
        for w in cuts.windows(2) {
            let r = delayed(0.5 * (w[0] + w[1]));
            want = r + (want - r) * (-(w[1] - w[0]) / tau).exp();
        }
        let got = i.real(vr(P::T_em));
        assert!((got - want).abs() < 1e-12 * want.abs().max(1.0), "T_em({t1}) = {got}, eq. 2e gives {want}");
    }
}

#[test]
fn each_model_order_ties_exactly_the_bodies_it_should() {
    // The reduced models of sec. 2.2 make links rigid: 3-mass the ball screw (phi_ba = i_sc x_r),
    // 2-mass also the belt (phi_ro = i_be i_sc x_r), 1-mass also the column (phi_sw = i_pi x_r).
    // After 20 ms of driver and motor torque each rigid relation holds to rounding and each
    // compliant one is visibly off, so every order is the model it names.
    let fmu = Fmu::load("EpsPlant");
    for order in [4, 3, 2, 1] {
        let i = fmu.instantiate(EPS_PLANT_GUID);
        assert_eq!(i.set_integer(&[vr(P::model_order)], &[order]), OK);
        i.initialize();
        assert_eq!(i.set_real(&[vr(P::T_ha), vr(P::T_em_ref)], &[3.0, 2.0]), OK);
        for k in 0..20 {
            assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), OK);
        }
        let x = i.real(vr(P::x_r));
        let (i_pi, i_sc, i_be) = (i.real(vr(P::i_pi)), i.real(vr(P::i_sc)), i.real(vr(P::i_be)));
        let links = [
            ("ball screw", i.real(vr(P::phi_ba)), i_sc * x, order <= 3),
            ("belt", i.real(vr(P::phi_ro)), i_be * i_sc * x, order <= 2),
            ("column", i.real(vr(P::phi_sw)), i_pi * x, order <= 1),
        ];
        assert!(x.abs() > 1e-5, "order {order}: the rack should move (x_r = {x})");
        for (name, body, rigid_image, rigid) in links {
            let off = (body - rigid_image).abs() / rigid_image.abs();
            if rigid {
                assert!(off < 1e-12, "order {order}: the {name} should be rigid, off by {off:e}");
            } else {
                assert!(off > 1e-6, "order {order}: the {name} should be compliant, off by only {off:e}");
            }
        }
    }
}

#[test]
fn a_host_clock_that_sums_its_steps_takes_one_sample_per_step_however_long_it_runs() {
    // Hosts commonly advance time as t += h. Far from zero that sum runs ahead of t0 + k h by more
    // than a millionth of a sample within a few hundred steps (here from t = 1e5 s); the observer
    // must still take exactly one sample per 1 ms step. It did not: a step took two samples,
    // the next input set arrived a sample late by the observer's count, and at a rotor speed
    // above 10 rad/s the angle-and-speed check fired (an hour's drive from t = 0 hit it at
    // t = 2256.7 s).
    let fmu = Fmu::load("RackForceObserver");
    let i = fmu.instantiate(OBSERVER_GUID);
    let start = 1e5;
    assert_eq!(i.setup(start), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
    let (h, omega) = (1e-3, 15.0);
    let mut t = start;
    let mut drift_ahead = 0.0f64;
    for k in 0..2000 {
        let phi = omega * k as f64 * h;
        // A torque sensor that is never exactly still (a still one is a frozen sensor).
        let t_sen = 0.01 * (0.7 * k as f64).sin();
        let inputs = [vr(O::T_em), vr(O::T_sen), vr(O::phi_ro), vr(O::omega_ro)];
        assert_eq!(i.set_real(&inputs, &[0.0, t_sen, phi, omega]), OK);
        assert_eq!(i.do_step(t, h), OK, "{:?}", i.messages());
        assert_eq!(i.integer(vr(O::fault_code)), 0, "step {k} at t = {t}: {:?}", i.messages());
        t += h;
        drift_ahead = drift_ahead.max(t - (start + (k + 1) as f64 * h));
    }
    // One sample per step, none ahead: the estimated angle (predicted to the next sample
    // instant, the end of the last step) is the measured one a step on, well within the step's
    // rotation.
    let phi_est = i.real(vr(O::phi_ro_est));
    let expected = omega * 2000.0 * h;
    assert!((phi_est - expected).abs() < 0.2 * omega * h, "phi_ro_est {phi_est}, expected {expected}");
    // The run did reach the drift that broke it (the old tolerance was 1e-9 s).
    assert!(drift_ahead > 5e-9, "the host's clock drifted ahead by {drift_ahead} s only");
}

#[test]
fn the_observer_samples_every_t_s_whatever_the_communication_step() {
    // Inputs that change every `hold` ms, stepped at T_s = 1 ms, at a multiple of it (several
    // samples per step) and at a quarter of it (a sample every fourth step): the estimate at every
    // common communication point is the same bits. The plausibility checks are off: they look at
    // each step's inputs once, so a step held over several samples is another input history for
    // them.
    let fmu = Fmu::load("RackForceObserver");
    let inputs = |ms: usize| {
        let t = ms as f64 * 1e-3;
        let w = 2.0 * std::f64::consts::PI * 1.5;
        [
            0.2 * (w * t).sin(),
            0.5 * (w * t).sin() + 0.01 * (0.7 * ms as f64).sin(),
            3.0 * (w * t).sin(),
            3.0 * w * (w * t).cos(),
        ]
    };
    let run = |h_ms: f64, hold: usize| {
        let i = fmu.instantiate(OBSERVER_GUID);
        assert_eq!(i.set_boolean(&[vr(O::fault_detection)], &[0]), OK);
        i.initialize();
        let refs = [vr(O::T_em), vr(O::T_sen), vr(O::phi_ro), vr(O::omega_ro), vr(O::F_r_est)];
        let mut at_4ms = Vec::new();
        let steps = (400.0 / h_ms).round() as usize;
        for k in 0..steps {
            let start_ms = k as f64 * h_ms;
            let held = (start_ms / hold as f64).floor() as usize * hold;
            assert_eq!(i.set_real(&refs[..4], &inputs(held)), OK);
            assert_eq!(i.do_step(start_ms * 1e-3, h_ms * 1e-3), OK, "{:?}", i.messages());
            if (((k + 1) as f64 * h_ms) / 4.0).fract() == 0.0 {
                at_4ms.push(i.real(refs[4]).to_bits());
            }
        }
        at_4ms
    };
    let every_4ms = run(1.0, 4);
    assert_eq!(every_4ms.len(), 100);
    assert_eq!(every_4ms, run(4.0, 4), "four samples per 4 ms step");
    assert_eq!(every_4ms, run(2.0, 4), "two samples per 2 ms step");
    let every_ms = run(1.0, 1);
    assert_ne!(every_ms, every_4ms, "the inputs' history is seen");
    assert_eq!(every_ms, run(0.25, 1), "a sample every fourth 0.25 ms step");
    assert_eq!(every_ms, run(0.5, 1), "a sample every other 0.5 ms step");
}
