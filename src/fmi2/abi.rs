//! The FMI 2.0 Co-Simulation C ABI: the only module with `unsafe`.
//!
//! Each exported function
//! * is pinned at compile time to the standard's function-pointer typedef (bindgen's output of
//!   `fmi2FunctionTypes.h`, from the fmi-sys crate), see [`pin`];
//! * checks its pointers before it touches them, then hands safe Rust values to
//!   [`Instance`];
//! * runs behind a panic guard: a panic never unwinds into the host, it becomes fmi2Fatal with a
//!   log message, and the instance stays in the fatal state until it is freed.
//!
//! The linker exports only the `fmi2*` symbols (version script from build.rs).

use std::ffi::{c_char, c_void, CString};
use std::panic::catch_unwind;

use fmi_sys::fmi2 as sys;
use sys::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2ComponentEnvironment,
    fmi2EventInfo, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type,
    fmi2ValueReference,
};

use crate::fmi::c_abi::{self, c_text, text};
use crate::fmi::instance::{allowed, Api, Instance, Interface, LifeCycle, MeRead, States, Status};
use crate::fmi::logger::LogSink;
use crate::fmi::VarType;
use crate::models;

// ---------------------------------------------------------------------------------------------
// Compile-time pinning of every exported function to the standard's typedef.

macro_rules! pin {
    ($($function:ident : $typedef:ident),* $(,)?) => {
        $( const _: sys::$typedef = Some($function); )*
    };
}

pin! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    fmi2Instantiate: fmi2InstantiateTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE,
    fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE,
    fmi2Reset: fmi2ResetTYPE,
    fmi2GetReal: fmi2GetRealTYPE,
    fmi2GetInteger: fmi2GetIntegerTYPE,
    fmi2GetBoolean: fmi2GetBooleanTYPE,
    fmi2GetString: fmi2GetStringTYPE,
    fmi2SetReal: fmi2SetRealTYPE,
    fmi2SetInteger: fmi2SetIntegerTYPE,
    fmi2SetBoolean: fmi2SetBooleanTYPE,
    fmi2SetString: fmi2SetStringTYPE,
    fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE,
    fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE,
    fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus: fmi2GetStringStatusTYPE,
    fmi2EnterEventMode: fmi2EnterEventModeTYPE,
    fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE,
    fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE,
    fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE,
    fmi2SetTime: fmi2SetTimeTYPE,
    fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
    fmi2GetDerivatives: fmi2GetDerivativesTYPE,
    fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE,
    fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE,
    fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE,
}

// ---------------------------------------------------------------------------------------------
// Conversions and the host's logger.

fn code(s: Status) -> fmi2Status {
    match s {
        Status::Ok => sys::fmi2Status_fmi2OK,
        Status::Warning => sys::fmi2Status_fmi2Warning,
        Status::Discard => sys::fmi2Status_fmi2Discard,
        Status::Error => sys::fmi2Status_fmi2Error,
        Status::Fatal => sys::fmi2Status_fmi2Fatal,
        Status::Pending => sys::fmi2Status_fmi2Pending,
    }
}

/// The host's logger callback with its componentEnvironment and the instance name.
struct HostLogger {
    logger: unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

// SAFETY: the FMI standard lets the host call an instance from any thread (one at a time); the
// componentEnvironment is the host's, handed back to its own logger unchanged.
unsafe impl Send for HostLogger {}

impl LogSink for HostLogger {
    fn emit(&self, status: Status, category: &str, message: &str) {
        let category = c_text(category, true);
        let message = c_text(message, true);
        // SAFETY: all strings are NUL-terminated and outlive the call; the callback is the
        // host's, non-null (checked in fmi2Instantiate), with the standard's signature.
        unsafe {
            (self.logger)(
                self.environment,
                self.instance_name.as_ptr(),
                code(status),
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// Logs through a host logger before an instance exists (fmi2Instantiate's refusals).
fn log_without_instance(logger: fmi2CallbackLogger, env: fmi2ComponentEnvironment, name: &str, message: &str) {
    if let Some(logger) = logger {
        HostLogger { logger, environment: env, instance_name: c_text(name, true) }.emit(
            Status::Error,
            "logStatusError",
            message,
        );
    }
}

/// Runs `body` on the instance behind `c` behind the panic guard (see [`c_abi::with_instance`]).
fn with_instance(c: fmi2Component, function: &str, body: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    code(c_abi::with_instance(c, function, body))
}

// ---------------------------------------------------------------------------------------------
// Common functions.

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    sys::fmi2TypesPlatform.as_ptr() as *const c_char
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    sys::fmi2Version.as_ptr() as *const c_char
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        let functions = functions.as_ref()?;
        let logger = functions.logger?;
        let env = functions.componentEnvironment;
        let name = text(instance_name).unwrap_or("");
        let refuse = |message: String| {
            log_without_instance(functions.logger, env, name, &format!("fmi2Instantiate: {message}"));
            None
        };
        if name.trim().is_empty() {
            return refuse("instanceName is null or empty".into());
        }
        let guid_text = match text(guid) {
            Some(g) => g,
            None => return refuse("fmuGUID is a null pointer".into()),
        };
        let info = match models::find(guid_text, "fmuGUID") {
            Ok(info) => info,
            Err(e) => return refuse(e),
        };
        let model_exchange = fmu_type == sys::fmi2Type_fmi2ModelExchange;
        if model_exchange && info.model_exchange.is_none() {
            return refuse(format!(
                "{} supports Co-Simulation only (fmuType {fmu_type}, Model Exchange, requested)",
                info.model_identifier
            ));
        }
        if !model_exchange && fmu_type != sys::fmi2Type_fmi2CoSimulation {
            return refuse(format!("fmuType {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"));
        }
        // Neither model reads resources (the FMUs have no resources/ folder), so the location
        // may be null or empty, as importers such as fmusim pass for such FMUs; a given one may
        // be a file:///abs/path or file:/abs/path URI (both mandatory forms of the standard).
        let resources = text(resource_location).unwrap_or("");
        let sink = HostLogger { logger, environment: env, instance_name: c_text(name, true) };
        let instance = if model_exchange {
            Instance::new_model_exchange(Api::Fmi2, info, name, Box::new(sink), logging_on != 0)
        } else {
            Instance::new(info, name, Box::new(sink), logging_on != 0)
        };
        instance.calls(|| {
            format!(
                "fmi2Instantiate: {} instance \"{name}\" (fmuResourceLocation {}, not used)",
                info.model_identifier,
                if resource_location.is_null() { "null".to_string() } else { format!("\"{resources}\"") }
            )
        });
        Some(c_abi::into_component(instance) as fmi2Component)
    });
    result.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is null or a component of this library that is not used after this call.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    c_abi::free_component(c);
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    with_instance(c, F, |inst| c_abi::set_debug_logging(inst, F, logging_on != 0, n_categories, categories))
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetupExperiment", |inst| {
        inst.calls(|| format!("fmi2SetupExperiment(tolerance {tolerance} defined {tolerance_defined}, start {start_time}, stop {stop_time} defined {stop_time_defined})"));
        inst.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )
    })
}

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", |inst| {
        inst.calls(|| "fmi2EnterInitializationMode".into());
        inst.enter_initialization_mode()
    })
}

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", |inst| {
        inst.calls(|| "fmi2ExitInitializationMode".into());
        inst.exit_initialization_mode()
    })
}

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Terminate", |inst| {
        inst.calls(|| "fmi2Terminate".into());
        inst.terminate()
    })
}

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Reset", |inst| {
        inst.calls(|| "fmi2Reset".into());
        inst.reset()
    })
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values.

/// The common part of fmi2Get{Real,Integer,Boolean,String}.
unsafe fn get_values<T>(
    c: fmi2Component,
    function: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: fn(f64) -> T,
) -> fmi2Status {
    code(c_abi::get_values(c, function, ty, vr, nvr, value, convert))
}

/// The common part of fmi2Set{Real,Integer,Boolean,String}.
unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    function: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: fn(T) -> f64,
) -> fmi2Status {
    code(c_abi::set_values(c, function, ty, vr, nvr, value, convert))
}

/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, "fmi2GetReal", VarType::Real, vr, nvr, value, |x| x)
}

/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, "fmi2GetInteger", VarType::Integer, vr, nvr, value, |x| x as fmi2Integer)
}

/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, "fmi2GetBoolean", VarType::Boolean, vr, nvr, value, |x| (x != 0.0) as fmi2Boolean)
}

/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    get_values(c, "fmi2GetString", VarType::String, vr, nvr, value, |_| std::ptr::null())
}

/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, "fmi2SetReal", VarType::Real, vr, nvr, value, |x| x)
}

/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(c, "fmi2SetInteger", VarType::Integer, vr, nvr, value, |x| x as f64)
}

/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, "fmi2SetBoolean", VarType::Boolean, vr, nvr, value, |x| (x != 0) as u8 as f64)
}

/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set_values(c, "fmi2SetString", VarType::String, vr, nvr, value, |_| 0.0)
}

// ---------------------------------------------------------------------------------------------
// FMU state.

/// # Safety
/// `state` points to null or to a state returned by this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    code(c_abi::get_fmu_state(c, "fmi2GetFMUstate", allowed::FMU_STATE, state))
}

/// # Safety
/// `state` is null or a state returned by this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    code(c_abi::set_fmu_state(c, "fmi2SetFMUstate", allowed::FMU_STATE, state))
}

/// # Safety
/// `state` points to null or to a state returned by this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    code(c_abi::free_fmu_state(c, "fmi2FreeFMUstate", allowed::FMU_STATE, state))
}

/// # Safety
/// `state` is a state returned by this library; `size` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    code(c_abi::serialized_size(c, "fmi2SerializedFMUstateSize", allowed::FMU_STATE, state, size))
}

/// # Safety
/// `state` is a state returned by this library; `bytes` is writable for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    code(c_abi::serialize(c, "fmi2SerializeFMUstate", allowed::FMU_STATE, state, bytes as *mut u8, size))
}

/// # Safety
/// `bytes` is readable for `size` bytes; `state` points to null or to a state of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    code(c_abi::deserialize(c, "fmi2DeSerializeFMUstate", allowed::FMU_STATE, bytes as *const u8, size, state))
}

/// The answer of a function this FMU does not provide: legal in `allowed`, then refused with `why`.
fn not_provided(c: fmi2Component, function: &'static str, allowed: States, why: &str) -> fmi2Status {
    code(c_abi::not_provided(c, function, allowed, why))
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    with_instance(c, F, |inst| {
        if inst.interface() == Interface::CoSimulation {
            return match inst.check_state(F, allowed::DIRECTIONAL_DERIVATIVE) {
                Err(s) => s,
                Ok(()) => inst.fail(F, "not provided for Co-Simulation (providesDirectionalDerivative=\"false\" there; Model Exchange provides it)"),
            };
        }
        let arrays = [
            ("vUnknown_ref", unknown as *const c_void, n_unknown),
            ("vKnown_ref", known as *const c_void, n_known),
            ("dvKnown", dv_known as *const c_void, n_known),
            ("dvUnknown", dv_unknown as *const c_void, n_unknown),
        ];
        for (name, ptr, n) in arrays {
            if let Err(s) = c_abi::array_ok(inst, F, name, ptr, n) {
                return s;
            }
        }
        inst.me_directional(
            F,
            c_abi::slice(unknown, n_unknown),
            c_abi::slice(known, n_known),
            c_abi::slice(dv_known, n_known),
            c_abi::slice_mut(dv_unknown, n_unknown),
        )
    })
}

// ---------------------------------------------------------------------------------------------
// Co-Simulation functions.

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    not_provided(
        c,
        "fmi2SetRealInputDerivatives",
        allowed::SET_INPUT_DERIVATIVES,
        "inputs are not interpolated (canInterpolateInputs=\"false\")",
    )
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    not_provided(
        c,
        "fmi2GetRealOutputDerivatives",
        allowed::GET_OUTPUT_DERIVATIVES,
        "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
    )
}

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2DoStep", |inst| {
        inst.calls(|| format!("fmi2DoStep(t {current_communication_point}, h {communication_step_size})"));
        inst.do_step(current_communication_point, communication_step_size)
    })
}

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2CancelStep";
    with_instance(c, F, |inst| {
        if inst.state() == LifeCycle::Fatal {
            return inst.check_state(F, allowed::ANY_BUT_FATAL).unwrap_err();
        }
        inst.fail(
            F,
            &format!(
                "no asynchronous step is in progress (fmi2DoStep never returns fmi2Pending; state {})",
                inst.state().name()
            ),
        )
    })
}

/// The common part of the fmi2Get*Status functions.
unsafe fn get_status<T>(
    c: fmi2Component,
    function: &'static str,
    value: *mut T,
    answer: impl FnOnce(&Instance) -> Result<T, String>,
) -> fmi2Status {
    with_instance(c, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed::STATUS) {
            return s;
        }
        let Some(slot) = value.as_mut() else {
            return inst.fail(function, "value is a null pointer");
        };
        match answer(inst) {
            Ok(v) => {
                *slot = v;
                Status::Ok
            }
            Err(why) => {
                inst.log.warning(&format!("{function}: {why}"));
                Status::Discard
            }
        }
    })
}

const NO_PENDING: &str = "fmi2DoStep never returns fmi2Pending, so there is no asynchronous status to report";

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    get_status(c, "fmi2GetStatus", value, |_| Err(format!("status kind {kind}: {NO_PENDING}")))
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    get_status(c, "fmi2GetRealStatus", value, |inst| {
        if kind == sys::fmi2StatusKind_fmi2LastSuccessfulTime {
            Ok(inst.last_successful_time())
        } else {
            Err(format!("status kind {kind} has no Real value"))
        }
    })
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_status(c, "fmi2GetIntegerStatus", value, |_| Err(format!("status kind {kind} has no Integer value")))
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_status(c, "fmi2GetBooleanStatus", value, |_| {
        if kind == sys::fmi2StatusKind_fmi2Terminated {
            Ok(sys::fmi2False as fmi2Boolean) // the slave never asks to end the simulation
        } else {
            Err(format!("status kind {kind} has no Boolean value"))
        }
    })
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    get_status(c, "fmi2GetStringStatus", value, |_| Err(format!("status kind {kind}: {NO_PENDING}")))
}

// ---------------------------------------------------------------------------------------------
// Model Exchange functions (EpsPlant; the observer refuses Model Exchange at fmi2Instantiate).

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterEventMode", |inst| inst.me_enter_event_mode("fmi2EnterEventMode"))
}

/// # Safety
/// `event_info` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, event_info: *mut fmi2EventInfo) -> fmi2Status {
    const F: &str = "fmi2NewDiscreteStates";
    with_instance(c, F, |inst| {
        let Some(info) = event_info.as_mut() else {
            return inst.fail(F, "fmi2EventInfo is a null pointer");
        };
        match inst.me_event_update(F) {
            Ok(next) => {
                // No discrete states, no iteration; a delayed jump of T_em_ref is a time event.
                info.newDiscreteStatesNeeded = sys::fmi2False as fmi2Boolean;
                info.terminateSimulation = sys::fmi2False as fmi2Boolean;
                info.nominalsOfContinuousStatesChanged = sys::fmi2False as fmi2Boolean;
                info.valuesOfContinuousStatesChanged = sys::fmi2False as fmi2Boolean;
                info.nextEventTimeDefined = next.is_some() as fmi2Boolean;
                info.nextEventTime = next.unwrap_or(0.0);
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterContinuousTimeMode", |inst| {
        inst.me_enter_continuous_time_mode("fmi2EnterContinuousTimeMode")
    })
}

/// # Safety
/// The out-pointers are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    with_instance(c, F, |inst| {
        let (Some(enter), Some(terminate)) = (enter_event_mode.as_mut(), terminate_simulation.as_mut()) else {
            return inst.fail(F, "enterEventMode or terminateSimulation is a null pointer");
        };
        let status = inst.me_completed_integrator_step(F);
        *enter = sys::fmi2False as fmi2Boolean;
        *terminate = sys::fmi2False as fmi2Boolean;
        status
    })
}

/// # Safety
/// `c` is a component of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    with_instance(c, "fmi2SetTime", |inst| inst.me_set_time("fmi2SetTime", time))
}

/// # Safety
/// `x` is valid for `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
    const F: &str = "fmi2SetContinuousStates";
    with_instance(c, F, |inst| match c_abi::array_ok(inst, F, "x", x as *const c_void, nx) {
        Err(s) => s,
        Ok(()) => inst.me_set_states(F, c_abi::slice(x, nx)),
    })
}

/// The common part of the functions that read nx reals of the continuous state.
unsafe fn me_read(c: fmi2Component, function: &'static str, what: MeRead, out: *mut fmi2Real, n: usize) -> fmi2Status {
    with_instance(c, function, |inst| match c_abi::array_ok(inst, function, "the array", out as *const c_void, n) {
        Err(s) => s,
        Ok(()) => inst.me_read(function, what, c_abi::slice_mut(out, n)),
    })
}

/// # Safety
/// `derivatives` is writable for `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status {
    me_read(c, "fmi2GetDerivatives", MeRead::Derivatives, derivatives, nx)
}

/// # Safety
/// `x` is writable for `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
    me_read(c, "fmi2GetContinuousStates", MeRead::States, x, nx)
}

/// # Safety
/// `x_nominal` is writable for `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    me_read(c, "fmi2GetNominalsOfContinuousStates", MeRead::Nominals, x_nominal, nx)
}

/// # Safety
/// `indicators` is writable for `ni` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, _indicators: *mut fmi2Real, ni: usize) -> fmi2Status {
    with_instance(c, "fmi2GetEventIndicators", |inst| inst.me_event_indicators("fmi2GetEventIndicators", ni))
}
