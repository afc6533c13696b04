//! The packaged FMI 3.0 FMUs (`target/fmu/fmi3/`) driven through their C ABI alone: exports,
//! results bit for bit equal to the FMI 2.0 FMUs', Event Mode, the independent variable, FMU
//! state, and what a host may get wrong.

mod host;

use eps_fmu::fmi::{Causality, ModelInfo, VarType};
use eps_fmu::models::eps_plant::variables::V as P;
use eps_fmu::models::{eps_plant, rack_force_observer};
use host::fmi3::*;
use host::*;

const MODELS: [(&str, &ModelInfo, &str); 2] =
    [("EpsPlant", &eps_plant::INFO, EPS_PLANT_GUID), ("RackForceObserver", &rack_force_observer::INFO, OBSERVER_GUID)];

/// The 75 functions of fmi3Functions.h (FMI 3.0): an importer may resolve every one of them.
const FMI3_FUNCTIONS: usize = 75;

#[test]
fn only_fmi3_symbols_are_exported_and_all_of_them() {
    if host::packaging_only("only fmi3 symbols exported") {
        return;
    }
    for (id, _, _) in MODELS {
        let path = packaged_library3(id);
        let out = std::process::Command::new("nm").args(["-D", "--defined-only"]).arg(&path).output().expect("nm");
        let text = String::from_utf8_lossy(&out.stdout);
        let names: Vec<&str> = text.lines().filter_map(|l| l.split_whitespace().nth(2)).collect();
        let foreign: Vec<&&str> = names.iter().filter(|n| !n.starts_with("fmi3")).collect();
        assert!(foreign.is_empty(), "{id} exports {foreign:?}");
        for required in [
            "fmi3InstantiateCoSimulation",
            "fmi3InstantiateModelExchange",
            "fmi3DoStep",
            "fmi3EnterStepMode",
            "fmi3UpdateDiscreteStates",
            "fmi3GetFMUState",
            "fmi3DeserializeFMUState",
            "fmi3GetClock",
            "fmi3ActivateModelPartition",
        ] {
            assert!(names.contains(&required), "{id} lacks {required}");
        }
        assert_eq!(names.len(), FMI3_FUNCTIONS, "{id}: {names:?}");
    }
}

/// A cross-check input file: column names (without time) and rows (with time first).
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}; run `make fmus`", path.display()));
    let mut lines = text.lines();
    let names = lines.next().unwrap().split(',').skip(1).map(|n| n.trim_matches('"').to_string()).collect();
    let rows = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    (names, rows)
}

fn vr_of(info: &ModelInfo, name: &str) -> u32 {
    info.variables.iter().position(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")) as u32
}

/// Every Real output of the model.
fn outputs(info: &ModelInfo) -> Vec<u32> {
    (0..info.variables.len() as u32)
        .filter(|&vr| {
            let v = &info.variables[vr as usize];
            v.causality == Causality::Output && v.ty == VarType::Real
        })
        .collect()
}

#[test]
fn fmi3_results_equal_the_fmi2_results_bit_for_bit_on_the_cross_check_inputs() {
    let root =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/cross-check/fmus/3.0/cs/x86_64-linux/eps-fmu");
    if !root.exists() && host::packaging_only("needs the cross-check inputs of `make fmus`") {
        return;
    }
    let version = env!("CARGO_PKG_VERSION");
    for (id, info, token) in MODELS {
        let (names, rows) = read_csv(&root.join(version).join(id).join(format!("{id}_in.csv")));
        let inputs: Vec<u32> = names.iter().map(|n| vr_of(info, n)).collect();
        let outs = outputs(info);
        let (fmu2, fmu3) = (Fmu::load(id), Fmu3::load(id));
        let a = fmu2.instantiate(token);
        for event_mode in [false, true] {
            let b = fmu3.instantiate(token, event_mode);
            assert_eq!(a.reset(), OK);
            a.initialize();
            b.initialize();
            if event_mode {
                assert_eq!(b.simple("fmi3EnterStepMode"), OK, "{:?}", b.messages());
            }
            let mut compared = 0;
            for k in 0..rows.len() - 1 {
                let (t, h) = (rows[k][0], rows[k + 1][0] - rows[k][0]);
                let u = &rows[k][1..];
                assert_eq!(a.set_real(&inputs, u), OK);
                assert_eq!(b.set_float64(&inputs, u), OK, "{:?}", b.messages());
                assert_eq!(a.do_step(t, h), OK);
                let (status, event, terminate, early, last) = b.do_step(t, h);
                assert_eq!((status, event, terminate, early), (OK, false, false, false), "{:?}", b.messages());
                assert_eq!(last, t + h);
                let (_, ya) = a.get_real(&outs);
                let (_, yb) = b.get_float64(&outs);
                for (j, (x, y)) in ya.iter().zip(&yb).enumerate() {
                    assert_eq!(
                        x.to_bits(),
                        y.to_bits(),
                        "{id} {} at t = {}: FMI 2.0 {x}, FMI 3.0 {y}",
                        info.variables[outs[j] as usize].name,
                        t + h
                    );
                }
                compared += outs.len();
                if event_mode && k % 500 == 250 {
                    // An event iteration between steps changes nothing.
                    assert_eq!(b.simple("fmi3EnterEventMode"), OK);
                    let (s, flags, _) = b.update_discrete_states();
                    assert_eq!((s, flags), (OK, [false; 5]));
                    assert_eq!(b.simple("fmi3EnterStepMode"), OK);
                }
            }
            assert!(compared > 10_000, "{id}: only {compared} values compared");
        }
    }
}

#[test]
fn event_mode_follows_the_state_machine() {
    let fmu = Fmu3::load("EpsPlant");
    let i = fmu.instantiate(EPS_PLANT_GUID, true);
    i.initialize();
    // After initialisation an instance with eventModeUsed is in Event Mode: no step yet.
    assert_eq!(i.do_step(0.0, 1e-3).0, ERROR);
    assert!(i.last_message().contains("illegal call in state eventMode"), "{}", i.last_message());
    let (s, flags, _) = i.update_discrete_states();
    assert_eq!((s, flags), (OK, [false; 5]), "{:?}", i.messages());
    assert_eq!(i.set_float64(&[P::T_ha as u32], &[1.0]), OK, "inputs may be set in Event Mode");
    assert_eq!(i.simple("fmi3EnterStepMode"), OK);
    assert_eq!(i.do_step(0.0, 1e-3).0, OK);
    assert_eq!(i.update_discrete_states().0, ERROR, "only in Event Mode");
    assert!(i.last_message().contains("illegal call in state stepMode"), "{}", i.last_message());
    assert_eq!(i.simple("fmi3EnterStepMode"), ERROR);
    assert_eq!(i.simple("fmi3EnterEventMode"), OK);
    assert_eq!(i.simple("fmi3Terminate"), OK, "Terminate is allowed in Event Mode");

    // Without eventModeUsed there is no Event Mode at all.
    let j = fmu.instantiate(EPS_PLANT_GUID, false);
    j.initialize();
    assert_eq!(j.simple("fmi3EnterEventMode"), ERROR);
    assert!(j.last_message().contains("eventModeUsed = false"), "{}", j.last_message());
    assert_eq!(j.do_step(0.0, 1e-3).0, OK);
}

#[test]
fn the_independent_variable_reads_as_the_communication_point_and_cannot_be_set() {
    let fmu = Fmu3::load("EpsPlant");
    let i = fmu.instantiate(EPS_PLANT_GUID, false);
    assert_eq!(i.enter_init(0.25, Some(1.0)), OK);
    assert_eq!(i.float64(TIME_VR), 0.25);
    assert_eq!(i.exit_init(), OK);
    for k in 0..10 {
        assert_eq!(i.do_step(0.25 + k as f64 * 1e-2, 1e-2).0, OK);
    }
    assert!((i.float64(TIME_VR) - 0.35).abs() < 1e-15);
    assert_eq!(i.set_float64(&[TIME_VR], &[0.0]), ERROR);
    assert!(
        i.last_message().contains("time (value reference 1000000) is the independent variable"),
        "{}",
        i.last_message()
    );
    // Past the stop time: refused, and lastSuccessfulTime says where the instance is.
    let (s, _, _, _, last) = i.do_step(0.35, 1.0);
    assert_eq!(s, ERROR);
    assert!((last - 0.35).abs() < 1e-15, "{last}");
}

#[test]
fn bad_instantiation_is_refused_with_a_message_and_a_null_logger_is_accepted() {
    let fmu = Fmu3::load("EpsPlant");
    let (inst, log) = fmu.instantiate_with("host3", "{not-a-token}", false, &[], true);
    assert!(inst.is_none());
    let text = format!("{:?}", log.lock().unwrap());
    assert!(text.contains("unknown instantiationToken {not-a-token}"), "{text}");
    assert!(text.contains(EPS_PLANT_GUID), "{text}");

    let (inst, log) = fmu.instantiate_with("  ", EPS_PLANT_GUID, false, &[], true);
    assert!(inst.is_none());
    assert!(format!("{:?}", log.lock().unwrap()).contains("instanceName is null or empty"));

    let (inst, log) = fmu.instantiate_with("host3", EPS_PLANT_GUID, false, &[3, 4], true);
    assert!(inst.is_none());
    assert!(format!("{:?}", log.lock().unwrap()).contains("providesIntermediateUpdate"));

    // The observer is Co-Simulation only: its Model Exchange instantiation is refused.
    let fmu_observer = Fmu3::load("RackForceObserver");
    type InstantiateMe = unsafe extern "C" fn(
        *const std::ffi::c_char,
        *const std::ffi::c_char,
        *const std::ffi::c_char,
        bool,
        bool,
        *mut std::ffi::c_void,
        *const std::ffi::c_void,
    ) -> *mut std::ffi::c_void;
    let me: libloading::Symbol<InstantiateMe> = fmu_observer.symbol("fmi3InstantiateModelExchange").unwrap();
    let name = std::ffi::CString::new("me").unwrap();
    let token = std::ffi::CString::new(OBSERVER_GUID).unwrap();
    let c = unsafe {
        me(name.as_ptr(), token.as_ptr(), std::ptr::null(), false, false, std::ptr::null_mut(), std::ptr::null())
    };
    assert!(c.is_null());

    // The standard lets logMessage be null: the instance runs, it just cannot report.
    let (inst, _) = fmu.instantiate_with("quiet", EPS_PLANT_GUID, false, &[], false);
    let inst = inst.expect("instantiated without a logger");
    inst.initialize();
    assert_eq!(inst.do_step(0.0, 1e-3).0, OK);
    assert_eq!(inst.do_step(5.0, 1e-3).0, ERROR, "a refused call without a logger still answers fmi3Error");
}

#[test]
fn misused_getters_and_setters_change_nothing_and_say_why() {
    let fmu = Fmu3::load("EpsPlant");
    let i = fmu.instantiate(EPS_PLANT_GUID, false);
    i.initialize();
    let before = i.float64(P::T_ha as u32);
    let f = |name: &str| -> libloading::Symbol<
        unsafe extern "C" fn(*mut std::ffi::c_void, *const u32, usize, *const f64, usize) -> Status,
    > { fmu.symbol(name).unwrap() };
    // nValues must equal nValueReferences (every variable is a scalar).
    let set = f("fmi3SetFloat64");
    let vrs = [P::T_ha as u32];
    assert_eq!(unsafe { set(i.c, vrs.as_ptr(), 1, [1.0, 2.0].as_ptr(), 2) }, ERROR);
    assert!(i.last_message().contains("nValues 2 differs from nValueReferences 1"), "{}", i.last_message());
    assert_eq!(i.float64(P::T_ha as u32), before);
    // A type the model does not have, with the variable's real type in the answer.
    let set32: libloading::Symbol<
        unsafe extern "C" fn(*mut std::ffi::c_void, *const u32, usize, *const f32, usize) -> Status,
    > = fmu.symbol("fmi3SetFloat32").unwrap();
    assert_eq!(unsafe { set32(i.c, vrs.as_ptr(), 1, [1.0f32].as_ptr(), 1) }, ERROR);
    assert!(
        i.last_message().contains("EpsPlant has no Float32 variables: value reference 0 is T_ha (Float64)"),
        "{}",
        i.last_message()
    );
    assert_eq!(unsafe { set32(i.c, std::ptr::null(), 0, std::ptr::null(), 0) }, OK, "no value references: a no-op");
    // Int32 on a Float64 variable, a non-finite value, an output, an unknown value reference.
    assert_eq!(i.set_int32(&vrs, &[1]), ERROR);
    assert!(i.last_message().contains("T_ha (Float64), not of type Int32"), "{}", i.last_message());
    assert_eq!(i.set_float64(&vrs, &[f64::NAN]), ERROR);
    assert_eq!(i.set_float64(&[P::T_sen as u32], &[1.0]), ERROR);
    assert!(i.last_message().contains("is an output"));
    assert_eq!(i.get_float64(&[4242]).0, ERROR);
    assert!(i.last_message().contains("unknown value reference 4242"));
    assert_eq!(i.float64(P::T_ha as u32), before);
    // A fixed parameter after initialisation.
    assert_eq!(i.set_float64(&[P::m_r as u32], &[3.0]), ERROR);
    assert!(i.last_message().contains("fixed parameter"));
    // The functions of what these FMUs do not have answer fmi3Error with the reason.
    for (name, says) in [
        ("fmi3EnterConfigurationMode", "no structural parameters"),
        ("fmi3EnterContinuousTimeMode", "instantiated for Co-Simulation; it is a Model Exchange function"),
        ("fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates"),
    ] {
        assert_eq!(i.simple(name), ERROR, "{name}");
        assert!(i.last_message().contains(says), "{name}: {}", i.last_message());
    }
    // Null out-pointers of fmi3DoStep are refused before the step.
    let step: libloading::Symbol<
        unsafe extern "C" fn(
            *mut std::ffi::c_void,
            f64,
            f64,
            bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut f64,
        ) -> Status,
    > = fmu.symbol("fmi3DoStep").unwrap();
    let (mut a, mut b, mut last) = (false, false, 0.0);
    assert_eq!(unsafe { step(i.c, 0.0, 1e-3, false, &mut a, &mut b, std::ptr::null_mut(), &mut last) }, ERROR);
    assert!(i.last_message().contains("earlyReturn is a null pointer"));
    assert_eq!(i.do_step(0.0, 1e-3).0, OK, "the refused step did not advance the instance");
}

#[test]
fn fmu_state_restores_and_serialises_bit_identically_across_instances() {
    let fmu = Fmu3::load("EpsPlant");
    let a = fmu.instantiate(EPS_PLANT_GUID, false);
    a.initialize();
    let drive = |i: &Instance3, k: usize| {
        let t = k as f64 * 1e-3;
        assert_eq!(
            i.set_float64(&[P::T_ha as u32, P::T_em_ref as u32], &[(7.0 * t).sin(), 2.0 * (13.0 * t).cos()]),
            OK
        );
        assert_eq!(i.do_step(t, 1e-3).0, OK);
    };
    for k in 0..300 {
        drive(&a, k);
    }
    let (s, state) = a.get_state();
    assert_eq!(s, OK);
    let bytes = a.serialize(state);
    let watched = [P::T_sen as u32, P::x_r as u32, P::omega_ro as u32, P::T_em as u32];
    for k in 300..600 {
        drive(&a, k);
    }
    let (_, first) = a.get_float64(&watched);
    // Rollback in the same instance.
    assert_eq!(a.set_state(state), OK);
    for k in 300..600 {
        drive(&a, k);
    }
    assert_eq!(a.get_float64(&watched).1, first);
    // Deserialised into a fresh instance (an importer's checkpoint).
    let b = fmu.instantiate(EPS_PLANT_GUID, false);
    let (s, restored) = b.deserialize(&bytes);
    assert_eq!(s, OK, "{:?}", b.messages());
    assert_eq!(b.set_state(restored), OK, "{:?}", b.messages());
    for k in 300..600 {
        drive(&b, k);
    }
    assert_eq!(b.get_float64(&watched).1, first);
    // A corrupted buffer is refused and changes nothing.
    let mut bad = bytes.clone();
    bad[40] ^= 0xff;
    assert_eq!(b.deserialize(&bad).0, ERROR);
    assert!(b.last_message().contains("refused"), "{}", b.last_message());
    assert_eq!(a.free_state(state), OK);
    assert_eq!(b.free_state(restored), OK);

    // A state taken in Event Mode cannot be restored into an instance without Event Mode.
    let e = fmu.instantiate(EPS_PLANT_GUID, true);
    e.initialize();
    let (_, event_state) = e.get_state();
    let bytes = e.serialize(event_state);
    let (_, copy) = b.deserialize(&bytes);
    assert_eq!(b.set_state(copy), ERROR);
    assert!(b.last_message().contains("Event Mode"), "{}", b.last_message());
    assert_eq!(e.free_state(event_state), OK);
    assert_eq!(b.free_state(copy), OK);
}

#[test]
#[cfg_attr(
    not(feature = "panic-probe"),
    ignore = "needs the panic probe: cargo test --features panic-probe (make test-rust)"
)]
fn a_panic_inside_the_model_is_fatal_for_its_instance_only() {
    // The library cargo built beside this test, with the model that panics (feature panic-probe).
    let path = host::cargo_built_library();
    assert!(path.exists(), "{} missing", path.display());
    let fmu = Fmu3::load_path(path);
    let guid = "{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2999}"; // src/models/panic_probe.rs
    let probe = fmu.instantiate(guid, false);
    let bystander = fmu.instantiate(EPS_PLANT_GUID, false);
    probe.initialize();
    bystander.initialize();
    assert_eq!(probe.set_float64(&[0], &[1.0]), OK);
    assert_eq!(probe.do_step(0.0, 1e-3).0, OK);
    assert_eq!(probe.set_float64(&[0], &[13.0]), OK);
    assert_eq!(probe.do_step(1e-3, 1e-3).0, FATAL);
    assert!(
        probe.last_message().contains("fmi3DoStep: internal error (panic probe: u = 13)"),
        "{:?}",
        probe.messages()
    );
    assert_eq!(probe.do_step(2e-3, 1e-3).0, FATAL, "only fmi3FreeInstance is allowed");
    assert!(probe.last_message().contains("only fmi3FreeInstance"), "{}", probe.last_message());
    assert_eq!(bystander.do_step(0.0, 1e-3).0, OK);
}
