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

use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2 as sys;
use sys::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2ComponentEnvironment,
    fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type, fmi2ValueReference,
};

use super::instance::{allowed, Instance, LifeCycle, Status};
use super::logger::LogSink;
use super::state_bytes;
use super::VarType;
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

/// A C string without interior NULs; `%` doubled because the logger takes a format string.
fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', " ").replace('%', "%%")).unwrap_or_default()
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
        let category = c_text(category);
        let message = c_text(message);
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
        HostLogger { logger, environment: env, instance_name: c_text(name) }.emit(
            Status::Error,
            "logStatusError",
            message,
        );
    }
}

/// # Safety
/// `s` is null or a NUL-terminated string.
unsafe fn text<'a>(s: *const c_char) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        Some(CStr::from_ptr(s).to_str().unwrap_or("<not UTF-8>"))
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

// ---------------------------------------------------------------------------------------------
// Instances behind the opaque fmi2Component.

const COMPONENT_MAGIC: u64 = 0x4550_535f_464d_5532; // "EPS_FMU2"
const STATE_MAGIC: u64 = 0x4550_535f_5354_4154; // "EPS_STAT"

/// What an fmi2Component points to. The magic word catches null, foreign and freed pointers
/// (it is cleared on free) before anything else is read.
struct Component {
    magic: u64,
    instance: Instance,
}

/// What an fmi2FMUstate points to: the serialised state and the model it belongs to.
struct StoredState {
    magic: u64,
    bytes: Vec<u8>,
}

/// Runs `body` on the instance behind `c`, behind the panic guard.
fn with_instance(c: fmi2Component, function: &str, body: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    // SAFETY: checked for null and for the magic word of a live component.
    let component = match unsafe { (c as *mut Component).as_mut() } {
        Some(component) if component.magic == COMPONENT_MAGIC => component,
        _ => return code(Status::Error), // no instance: no logger to report to
    };
    let instance = &mut component.instance;
    match catch_unwind(AssertUnwindSafe(|| body(instance))) {
        Ok(status) => code(status),
        Err(payload) => {
            // SAFETY: the same live component; the panicking borrow has ended.
            let instance = unsafe { &mut (*(c as *mut Component)).instance };
            instance.enter_fatal(function, &panic_message(payload.as_ref()));
            code(Status::Fatal)
        }
    }
}

/// Checks an array argument of `n` elements: null is allowed only for `n == 0`.
fn array_ok(instance: &Instance, function: &str, name: &str, ptr: *const c_void, n: usize) -> Result<(), Status> {
    if n > 0 && ptr.is_null() {
        Err(instance.fail(function, &format!("{name} is a null pointer with {n} elements")))
    } else {
        Ok(())
    }
}

/// # Safety
/// `ptr` is valid for `n` elements or `n == 0`.
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> &'a [T] {
    if n == 0 {
        &[]
    } else {
        std::slice::from_raw_parts(ptr, n)
    }
}

/// # Safety
/// `ptr` is valid for `n` elements or `n == 0`.
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> &'a mut [T] {
    if n == 0 {
        &mut []
    } else {
        std::slice::from_raw_parts_mut(ptr, n)
    }
}

/// # Safety
/// `state` is null or was returned by this library (checked by its magic word).
unsafe fn stored_state<'a>(state: fmi2FMUstate) -> Option<&'a mut StoredState> {
    (state as *mut StoredState).as_mut().filter(|s| s.magic == STATE_MAGIC)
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
        let info = match models::by_guid(guid_text) {
            Some(info) => info,
            None => {
                return refuse(format!(
                    "unknown fmuGUID {guid_text}; this library implements {}",
                    models::ALL
                        .iter()
                        .map(|m| format!("{} {}", m.model_identifier, m.guid))
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            }
        };
        if fmu_type != sys::fmi2Type_fmi2CoSimulation {
            return refuse(format!(
                "{} supports Co-Simulation only (fmuType {fmu_type} requested)",
                info.model_identifier
            ));
        }
        // Neither model reads resources (the FMUs have no resources/ folder), so the location
        // may be null or empty, as importers such as fmusim pass for such FMUs; a given one may
        // be a file:///abs/path or file:/abs/path URI (both mandatory forms of the standard).
        let resources = text(resource_location).unwrap_or("");
        let sink = HostLogger { logger, environment: env, instance_name: c_text(name) };
        let instance = Instance::new(info, name, Box::new(sink), logging_on != 0);
        instance.calls(|| {
            format!(
                "fmi2Instantiate: {} instance \"{name}\" (fmuResourceLocation {}, not used)",
                info.model_identifier,
                if resource_location.is_null() { "null".to_string() } else { format!("\"{resources}\"") }
            )
        });
        Some(Box::into_raw(Box::new(Component { magic: COMPONENT_MAGIC, instance })) as fmi2Component)
    });
    result.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is null or a component of this library that is not used after this call.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let ptr = c as *mut Component;
    if let Some(component) = ptr.as_mut() {
        if component.magic == COMPONENT_MAGIC {
            component.magic = 0;
            let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(ptr))));
        }
    }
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
    with_instance(c, F, |inst| {
        if let Err(s) = array_ok(inst, F, "categories", categories as *const c_void, n_categories) {
            return s;
        }
        let mut names = Vec::with_capacity(n_categories);
        for (i, p) in slice(categories, n_categories).iter().enumerate() {
            match text(*p) {
                Some(name) => names.push(name),
                None => return inst.fail(F, &format!("categories[{i}] is a null pointer")),
            }
        }
        inst.set_debug_logging(logging_on != 0, &names)
    })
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

/// The common part of fmi2Get{Real,Integer,Boolean}.
unsafe fn get_values<T>(
    c: fmi2Component,
    function: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: fn(f64) -> T,
) -> fmi2Status {
    with_instance(c, function, |inst| {
        if let Err(s) = array_ok(inst, function, "vr", vr as *const c_void, nvr)
            .and_then(|_| array_ok(inst, function, "value", value as *const c_void, nvr))
        {
            return s;
        }
        let vrs = slice(vr, nvr);
        let out = slice_mut(value, nvr);
        inst.calls(|| format!("{function}(vr {vrs:?})"));
        inst.get(function, ty, vrs, &mut |i, x| out[i] = convert(x))
    })
}

/// The common part of fmi2Set{Real,Integer,Boolean}.
unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    function: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: fn(T) -> f64,
) -> fmi2Status {
    with_instance(c, function, |inst| {
        if let Err(s) = array_ok(inst, function, "vr", vr as *const c_void, nvr)
            .and_then(|_| array_ok(inst, function, "value", value as *const c_void, nvr))
        {
            return s;
        }
        let vrs = slice(vr, nvr);
        let values = slice(value, nvr);
        inst.calls(|| format!("{function}(vr {vrs:?}, {} values)", values.len()));
        inst.set(function, ty, vrs, &|i| convert(values[i]))
    })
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
    const F: &str = "fmi2GetFMUstate";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_state(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(slot) = state.as_mut() else {
            return inst.fail(F, "FMUstate is a null pointer");
        };
        let bytes = inst.snapshot();
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(StoredState { magic: STATE_MAGIC, bytes })) as fmi2FMUstate;
        } else {
            match stored_state(*slot) {
                Some(existing) => existing.bytes = bytes,
                None => return inst.fail(F, "*FMUstate is neither null nor a state of this FMU"),
            }
        }
        Status::Ok
    })
}

/// # Safety
/// `state` is null or a state returned by this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_state(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(stored) = stored_state(state) else {
            return inst.fail(F, "FMUstate is null or not a state of this FMU");
        };
        match inst.restore(&stored.bytes) {
            Ok(()) => Status::Ok,
            Err(e) => inst.fail(F, &format!("{e}; the instance is unchanged")),
        }
    })
}

/// # Safety
/// `state` points to null or to a state returned by this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_state(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(slot) = state.as_mut() else {
            return inst.fail(F, "FMUstate is a null pointer");
        };
        if slot.is_null() {
            return Status::Ok;
        }
        match stored_state(*slot) {
            Some(stored) => {
                stored.magic = 0;
                drop(Box::from_raw(stored as *mut StoredState));
                *slot = std::ptr::null_mut();
                Status::Ok
            }
            None => inst.fail(F, "*FMUstate is not a state of this FMU"),
        }
    })
}

/// # Safety
/// `state` is a state returned by this library; `size` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_state(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(stored) = stored_state(state) else {
            return inst.fail(F, "FMUstate is null or not a state of this FMU");
        };
        let Some(size) = size.as_mut() else {
            return inst.fail(F, "size is a null pointer");
        };
        *size = stored.bytes.len();
        Status::Ok
    })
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
    const F: &str = "fmi2SerializeFMUstate";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_state(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(stored) = stored_state(state) else {
            return inst.fail(F, "FMUstate is null or not a state of this FMU");
        };
        if bytes.is_null() {
            return inst.fail(F, "serializedState is a null pointer");
        }
        if size < stored.bytes.len() {
            return inst.fail(
                F,
                &format!(
                    "size {size} is smaller than the {} bytes of the state (fmi2SerializedFMUstateSize)",
                    stored.bytes.len()
                ),
            );
        }
        slice_mut(bytes as *mut u8, stored.bytes.len()).copy_from_slice(&stored.bytes);
        Status::Ok
    })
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
    const F: &str = "fmi2DeSerializeFMUstate";
    with_instance(c, F, |inst| {
        if let Err(s) = inst.check_state(F, allowed::FMU_STATE) {
            return s;
        }
        if let Err(s) = array_ok(inst, F, "serializedState", bytes as *const c_void, size) {
            return s;
        }
        let Some(slot) = state.as_mut() else {
            return inst.fail(F, "FMUstate is a null pointer");
        };
        let data = slice(bytes as *const u8, size).to_vec();
        if let Err(e) = state_bytes::decode(&data, inst.info.guid, inst.info.variables.len()) {
            return inst.fail(F, &format!("refused: {e}"));
        }
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(StoredState { magic: STATE_MAGIC, bytes: data })) as fmi2FMUstate;
        } else {
            match stored_state(*slot) {
                Some(existing) => existing.bytes = data,
                None => return inst.fail(F, "*FMUstate is neither null nor a state of this FMU"),
            }
        }
        Status::Ok
    })
}

/// The answer of a function this FMU does not provide: legal in `allowed`, then refused with `why`.
fn not_provided(c: fmi2Component, function: &'static str, allowed: super::instance::States, why: &str) -> fmi2Status {
    with_instance(c, function, |inst| match inst.check_state(function, allowed) {
        Err(s) => s,
        Ok(()) => inst.fail(function, why),
    })
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    not_provided(
        c,
        "fmi2GetDirectionalDerivative",
        allowed::DIRECTIONAL_DERIVATIVE,
        "not provided (providesDirectionalDerivative=\"false\")",
    )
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
