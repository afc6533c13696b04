//! The FMI 3.0 C ABI: Co-Simulation over the same [`Instance`] as FMI 2.0.
//!
//! Each exported function is pinned at compile time to the standard's typedef (bindgen's output
//! of `fmi3FunctionTypes.h`, from the fmi-sys crate, see `pin!`), checks its pointers, and runs
//! behind the panic guard of [`c_abi::with_instance`]. Every function of `fmi3Functions.h` is
//! exported, so an importer that resolves them all loads the library; those of interface types
//! and features these FMUs do not have (Scheduled Execution, clocks, configuration mode,
//! directional derivatives) check the state and answer fmi3Error with a message that says what
//! the FMU provides. Model Exchange is EpsPlant's (the layer's Model Exchange functions). The
//! linker exports the `fmi3*` symbols only (build.rs).
//!
//! What FMI 3.0 adds over the FMI 2.0 layer:
//! * Event Mode, for importers that instantiate with eventModeUsed (hasEventMode="true"): the
//!   models have no events, so fmi3UpdateDiscreteStates reports none and fmi3DoStep never asks
//!   for event handling;
//! * the independent variable `time` (value reference [`TIME_VR`]), which may be read;
//! * array-aware getters and setters: every variable is a scalar, so nValues must equal
//!   nValueReferences.

use std::ffi::{c_char, c_void};
use std::panic::catch_unwind;

use fmi_sys::fmi3 as sys;
use sys::{
    fmi3Binary, fmi3Boolean, fmi3Byte, fmi3Clock, fmi3ClockUpdateCallback, fmi3DependencyKind, fmi3FMUState,
    fmi3Float32, fmi3Float64, fmi3Instance, fmi3InstanceEnvironment, fmi3Int16, fmi3Int32, fmi3Int64, fmi3Int8,
    fmi3IntermediateUpdateCallback, fmi3IntervalQualifier, fmi3LockPreemptionCallback, fmi3LogMessageCallback,
    fmi3Status, fmi3String, fmi3UInt16, fmi3UInt32, fmi3UInt64, fmi3UInt8, fmi3UnlockPreemptionCallback,
    fmi3ValueReference,
};

use crate::fmi::c_abi::{self, array_ok, c_text, slice, text};
use crate::fmi::instance::{allowed3, Api, Instance, Interface, LifeCycle, MeRead, States, Status};
use crate::fmi::logger::LogSink;
use crate::fmi::variables::TIME_VR;
use crate::fmi::VarType;
use crate::model_description::fmi3_type_name;
use crate::models;

// ---------------------------------------------------------------------------------------------
// Compile-time pinning of every exported function to the standard's typedef.

macro_rules! pin {
    ($($function:ident : $typedef:ident),* $(,)?) => {
        $( const _: sys::$typedef = Some($function); )*
    };
}

pin! {
    fmi3GetVersion: fmi3GetVersionTYPE,
    fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE,
    fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE,
    fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
    fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
    fmi3FreeInstance: fmi3FreeInstanceTYPE,
    fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
    fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
    fmi3EnterEventMode: fmi3EnterEventModeTYPE,
    fmi3Terminate: fmi3TerminateTYPE,
    fmi3Reset: fmi3ResetTYPE,
    fmi3GetFloat32: fmi3GetFloat32TYPE,
    fmi3GetFloat64: fmi3GetFloat64TYPE,
    fmi3GetInt8: fmi3GetInt8TYPE,
    fmi3GetUInt8: fmi3GetUInt8TYPE,
    fmi3GetInt16: fmi3GetInt16TYPE,
    fmi3GetUInt16: fmi3GetUInt16TYPE,
    fmi3GetInt32: fmi3GetInt32TYPE,
    fmi3GetUInt32: fmi3GetUInt32TYPE,
    fmi3GetInt64: fmi3GetInt64TYPE,
    fmi3GetUInt64: fmi3GetUInt64TYPE,
    fmi3GetBoolean: fmi3GetBooleanTYPE,
    fmi3GetString: fmi3GetStringTYPE,
    fmi3GetBinary: fmi3GetBinaryTYPE,
    fmi3GetClock: fmi3GetClockTYPE,
    fmi3SetFloat32: fmi3SetFloat32TYPE,
    fmi3SetFloat64: fmi3SetFloat64TYPE,
    fmi3SetInt8: fmi3SetInt8TYPE,
    fmi3SetUInt8: fmi3SetUInt8TYPE,
    fmi3SetInt16: fmi3SetInt16TYPE,
    fmi3SetUInt16: fmi3SetUInt16TYPE,
    fmi3SetInt32: fmi3SetInt32TYPE,
    fmi3SetUInt32: fmi3SetUInt32TYPE,
    fmi3SetInt64: fmi3SetInt64TYPE,
    fmi3SetUInt64: fmi3SetUInt64TYPE,
    fmi3SetBoolean: fmi3SetBooleanTYPE,
    fmi3SetString: fmi3SetStringTYPE,
    fmi3SetBinary: fmi3SetBinaryTYPE,
    fmi3SetClock: fmi3SetClockTYPE,
    fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
    fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
    fmi3GetFMUState: fmi3GetFMUStateTYPE,
    fmi3SetFMUState: fmi3SetFMUStateTYPE,
    fmi3FreeFMUState: fmi3FreeFMUStateTYPE,
    fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
    fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE,
    fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
    fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
    fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
    fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
    fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
    fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
    fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
    fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
    fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
    fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
    fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
    fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
    fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
    fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
    fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
    fmi3SetTime: fmi3SetTimeTYPE,
    fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
    fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
    fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
    fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
    fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
    fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
    fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
    fmi3EnterStepMode: fmi3EnterStepModeTYPE,
    fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
    fmi3DoStep: fmi3DoStepTYPE,
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
}

// ---------------------------------------------------------------------------------------------
// Conversions and the host's logger.

fn code(s: Status) -> fmi3Status {
    match s {
        Status::Ok => sys::fmi3Status_fmi3OK,
        Status::Warning => sys::fmi3Status_fmi3Warning,
        Status::Discard => sys::fmi3Status_fmi3Discard,
        // FMI 3.0 has no fmi3Pending (no asynchronous steps).
        Status::Error | Status::Pending => sys::fmi3Status_fmi3Error,
        Status::Fatal => sys::fmi3Status_fmi3Fatal,
    }
}

type LogMessage = unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);

/// The host's logMessage callback with its instanceEnvironment. FMI 3.0's callback has no
/// instance name argument, so messages name the instance themselves.
struct HostLogger {
    log: Option<LogMessage>,
    environment: fmi3InstanceEnvironment,
    instance_name: String,
}

// SAFETY: the standard lets the host call an instance from any thread (one at a time); the
// instanceEnvironment is the host's, handed back to its own callback unchanged.
unsafe impl Send for HostLogger {}

impl LogSink for HostLogger {
    fn emit(&self, status: Status, category: &str, message: &str) {
        let Some(log) = self.log else { return };
        let category = c_text(category, false);
        let message = c_text(&format!("[{}] {message}", self.instance_name), false);
        // SAFETY: both strings are NUL-terminated and outlive the call; the callback is the
        // host's, with the standard's signature.
        unsafe { log(self.environment, code(status), category.as_ptr(), message.as_ptr()) }
    }
}

/// Runs `body` on the instance behind `instance` behind the panic guard.
fn with_instance(instance: fmi3Instance, function: &str, body: impl FnOnce(&mut Instance) -> Status) -> fmi3Status {
    code(c_abi::with_instance(instance, function, body))
}

/// The answer of a function this FMU does not provide: legal in `allowed`, then refused.
fn not_provided(instance: fmi3Instance, function: &str, allowed: States, why: &str) -> fmi3Status {
    code(c_abi::not_provided(instance, function, allowed, why))
}

// ---------------------------------------------------------------------------------------------
// Common functions.

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    sys::fmi3Version.as_ptr() as *const c_char
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    with_instance(instance, F, |inst| c_abi::set_debug_logging(inst, F, logging_on, n_categories, categories))
}

/// Logs a refused instantiation through the host's callback (there is no instance yet).
fn refuse(
    log: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    name: &str,
    message: &str,
) -> fmi3Instance {
    HostLogger { log, environment, instance_name: name.to_owned() }.emit(Status::Error, "logStatusError", message);
    std::ptr::null_mut()
}

/// What both instantiation functions check first: a non-empty instance name and a known
/// instantiation token. The model, or the refusal logged through the host's callback (null).
///
/// # Safety
/// `instance_name` and `instantiation_token` are null or NUL-terminated strings.
unsafe fn named_model(
    f: &str,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    log: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
) -> Result<&'static crate::fmi::ModelInfo, fmi3Instance> {
    let name = text(instance_name).unwrap_or("");
    let refused = |message: &str| Err(refuse(log, environment, name, &format!("{f}: {message}")));
    if name.trim().is_empty() {
        return refused("instanceName is null or empty");
    }
    let Some(token) = text(instantiation_token) else {
        return refused("instantiationToken is a null pointer");
    };
    models::find(token, "instantiationToken").or_else(|e| refused(&e))
}

/// How the instantiation's log line names the resource path, which neither model reads.
fn resource_note(resource_path: Option<&str>) -> String {
    resource_path.map_or("null".to_string(), |r| format!("\"{r}\""))
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the standard's signature
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let result = catch_unwind(|| {
        let info = match named_model(F, instance_name, instantiation_token, log_message, instance_environment) {
            Ok(info) => info,
            Err(null) => return null,
        };
        let name = text(instance_name).unwrap_or("");
        let refuse = |message: String| refuse(log_message, instance_environment, name, &format!("{F}: {message}"));
        if n_required_intermediate_variables > 0 {
            let vrs = if required_intermediate_variables.is_null() {
                "a null pointer".to_string()
            } else {
                format!("{:?}", slice(required_intermediate_variables, n_required_intermediate_variables))
            };
            return refuse(format!(
                "requiredIntermediateVariables ({vrs}) given, but {} has providesIntermediateUpdate=\"false\"",
                info.model_identifier
            ));
        }
        // Neither model reads resources (the FMUs have no resources/ folder), so the path may be
        // null; a given one is not used.
        let resources = text(resource_path);
        let sink = HostLogger { log: log_message, environment: instance_environment, instance_name: name.to_owned() };
        let inst = Instance::new_for(Api::Fmi3, event_mode_used, info, name, Box::new(sink), logging_on);
        inst.calls(|| {
            format!(
                "{F}: {} instance \"{name}\" (eventModeUsed {event_mode_used}, resourcePath {}, not used)",
                info.model_identifier,
                resource_note(resources)
            )
        });
        c_abi::into_component(inst)
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateModelExchange";
    catch_unwind(|| {
        let info = match named_model(F, instance_name, instantiation_token, log_message, instance_environment) {
            Ok(info) => info,
            Err(null) => return null,
        };
        let name = text(instance_name).unwrap_or("");
        let refuse = |message: String| refuse(log_message, instance_environment, name, &format!("{F}: {message}"));
        if info.model_exchange.is_none() {
            return refuse(format!(
                "{} is Co-Simulation only (a sampled ECU task; no <ModelExchange>)",
                info.model_identifier
            ));
        }
        let sink = HostLogger { log: log_message, environment: instance_environment, instance_name: name.to_owned() };
        let inst = Instance::new_model_exchange(Api::Fmi3, info, name, Box::new(sink), logging_on);
        inst.calls(|| {
            format!(
                "{F}: {} instance \"{name}\" (resourcePath {}, not used)",
                info.model_identifier,
                resource_note(text(resource_path))
            )
        });
        c_abi::into_component(inst)
    })
    .unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the standard's signature
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    catch_unwind(|| {
        let name = text(instance_name).unwrap_or("");
        let message = "fmi3InstantiateScheduledExecution: these FMUs implement Co-Simulation only (no <ScheduledExecution> element)";
        refuse(log_message, instance_environment, name, message)
    })
    .unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `instance` is null or an instance of this library that is not used after this call.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    c_abi::free_component(instance);
}

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    with_instance(instance, "fmi3EnterInitializationMode", |inst| {
        inst.calls(|| format!("fmi3EnterInitializationMode(tolerance {tolerance} defined {tolerance_defined}, start {start_time}, stop {stop_time} defined {stop_time_defined})"));
        inst.enter_initialization_mode_with(
            tolerance_defined.then_some(tolerance),
            start_time,
            stop_time_defined.then_some(stop_time),
        )
    })
}

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3ExitInitializationMode", |inst| {
        inst.calls(|| "fmi3ExitInitializationMode".into());
        inst.exit_initialization_mode()
    })
}

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EnterEventMode";
    with_instance(instance, F, |inst| {
        inst.calls(|| F.into());
        match inst.interface() {
            Interface::ModelExchange => inst.me_enter_event_mode(F),
            Interface::CoSimulation => inst.switch_mode(F, allowed3::ENTER_EVENT_MODE, LifeCycle::EventMode),
        }
    })
}

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3Terminate", |inst| {
        inst.calls(|| "fmi3Terminate".into());
        inst.terminate()
    })
}

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3Reset", |inst| {
        inst.calls(|| "fmi3Reset".into());
        inst.reset()
    })
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values.

/// Every variable is a scalar: nValues must equal nValueReferences (checked before the values).
fn scalars(instance: fmi3Instance, function: &str, nvr: usize, n_values: usize) -> Result<(), fmi3Status> {
    let status = with_instance(instance, function, |inst| {
        if n_values == nvr {
            Status::Ok
        } else {
            inst.fail(
                function,
                &format!(
                    "nValues {n_values} differs from nValueReferences {nvr} (every variable of this FMU is a scalar)"
                ),
            )
        }
    });
    if status == sys::fmi3Status_fmi3OK {
        Ok(())
    } else {
        Err(status)
    }
}

/// The getters and setters of the types the models have: Float64, Int32, Boolean (and String,
/// which none has, so that the answer names the variable's real type).
unsafe fn get_values<T>(
    instance: fmi3Instance,
    function: &'static str,
    ty: VarType,
    vr: *const fmi3ValueReference,
    (nvr, n_values): (usize, usize),
    value: *mut T,
    convert: fn(f64) -> T,
) -> fmi3Status {
    match scalars(instance, function, nvr, n_values) {
        Ok(()) => code(c_abi::get_values(instance, function, ty, vr, nvr, value, convert)),
        Err(s) => s,
    }
}

unsafe fn set_values<T: Copy>(
    instance: fmi3Instance,
    function: &'static str,
    ty: VarType,
    vr: *const fmi3ValueReference,
    (nvr, n_values): (usize, usize),
    value: *const T,
    convert: fn(T) -> f64,
) -> fmi3Status {
    match scalars(instance, function, nvr, n_values) {
        Ok(()) => code(c_abi::set_values(instance, function, ty, vr, nvr, value, convert)),
        Err(s) => s,
    }
}

/// The getters and setters of the types no variable has (Float32, the other integer types,
/// Binary, Clock): legal in `allowed`, no value references is a legal no-op, and any value
/// reference is refused with the type it really has.
unsafe fn no_such_type(
    instance: fmi3Instance,
    function: &'static str,
    allowed: States,
    type_name: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    with_instance(instance, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed) {
            return s;
        }
        if let Err(s) = array_ok(inst, function, "valueReferences", vr as *const c_void, nvr) {
            return s;
        }
        let Some(&first) = slice(vr, nvr).first() else {
            return Status::Ok;
        };
        let what = match (first, inst.info.variable(first)) {
            (TIME_VR, _) => "time (Float64)".to_string(),
            (_, Some(v)) => format!("{} ({})", v.name, fmi3_type_name(v.ty)),
            (_, None) => "not a value reference of this FMU".to_string(),
        };
        inst.fail(
            function,
            &format!("{} has no {type_name} variables: value reference {first} is {what}", inst.info.model_identifier),
        )
    })
}

macro_rules! absent_getters {
    ($($function:ident : $t:ty, $name:literal;)*) => {$(
        /// # Safety
        /// Called by an FMI host with the arguments the standard describes.
        #[no_mangle]
        pub unsafe extern "C" fn $function(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *mut $t,
            _n_values: usize,
        ) -> fmi3Status {
            no_such_type(instance, stringify!($function), allowed3::GET, $name, vr, nvr)
        }
    )*};
}

macro_rules! absent_setters {
    ($($function:ident : $t:ty, $name:literal;)*) => {$(
        /// # Safety
        /// Called by an FMI host with the arguments the standard describes.
        #[no_mangle]
        pub unsafe extern "C" fn $function(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *const $t,
            _n_values: usize,
        ) -> fmi3Status {
            no_such_type(instance, stringify!($function), allowed3::SET, $name, vr, nvr)
        }
    )*};
}

absent_getters! {
    fmi3GetFloat32: fmi3Float32, "Float32";
    fmi3GetInt8: fmi3Int8, "Int8";
    fmi3GetUInt8: fmi3UInt8, "UInt8";
    fmi3GetInt16: fmi3Int16, "Int16";
    fmi3GetUInt16: fmi3UInt16, "UInt16";
    fmi3GetUInt32: fmi3UInt32, "UInt32";
    fmi3GetInt64: fmi3Int64, "Int64";
    fmi3GetUInt64: fmi3UInt64, "UInt64";
}

absent_setters! {
    fmi3SetFloat32: fmi3Float32, "Float32";
    fmi3SetInt8: fmi3Int8, "Int8";
    fmi3SetUInt8: fmi3UInt8, "UInt8";
    fmi3SetInt16: fmi3Int16, "Int16";
    fmi3SetUInt16: fmi3UInt16, "UInt16";
    fmi3SetUInt32: fmi3UInt32, "UInt32";
    fmi3SetInt64: fmi3Int64, "Int64";
    fmi3SetUInt64: fmi3UInt64, "UInt64";
}

/// # Safety
/// `vr` and `values` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    get_values(instance, "fmi3GetFloat64", VarType::Real, vr, (nvr, n_values), values, |x| x)
}

/// # Safety
/// `vr` and `values` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    get_values(instance, "fmi3GetInt32", VarType::Integer, vr, (nvr, n_values), values, |x| x as fmi3Int32)
}

/// # Safety
/// `vr` and `values` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    get_values(instance, "fmi3GetBoolean", VarType::Boolean, vr, (nvr, n_values), values, |x| x != 0.0)
}

/// # Safety
/// `vr` and `values` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    get_values(instance, "fmi3GetString", VarType::String, vr, (nvr, n_values), values, |_| std::ptr::null())
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _value_sizes: *mut usize,
    _values: *mut fmi3Binary,
    _n_values: usize,
) -> fmi3Status {
    no_such_type(instance, "fmi3GetBinary", allowed3::GET, "Binary", vr, nvr)
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    no_such_type(instance, "fmi3GetClock", allowed3::GET, "Clock", vr, nvr)
}

/// # Safety
/// `vr` and `values` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    set_values(instance, "fmi3SetFloat64", VarType::Real, vr, (nvr, n_values), values, |x| x)
}

/// # Safety
/// `vr` and `values` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    set_values(instance, "fmi3SetInt32", VarType::Integer, vr, (nvr, n_values), values, |x| x as f64)
}

/// # Safety
/// `vr` and `values` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    set_values(instance, "fmi3SetBoolean", VarType::Boolean, vr, (nvr, n_values), values, |x| x as u8 as f64)
}

/// # Safety
/// `vr` and `values` are valid for `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    set_values(instance, "fmi3SetString", VarType::String, vr, (nvr, n_values), values, |_| 0.0)
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _value_sizes: *const usize,
    _values: *const fmi3Binary,
    _n_values: usize,
) -> fmi3Status {
    no_such_type(instance, "fmi3SetBinary", allowed3::SET, "Binary", vr, nvr)
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    no_such_type(instance, "fmi3SetClock", allowed3::SET, "Clock", vr, nvr)
}

// ---------------------------------------------------------------------------------------------
// Dependencies, FMU state, derivatives.

const NO_RUNTIME_DEPENDENCIES: &str =
    "not provided: the dependencies are in the modelDescription's <ModelStructure> (providesPerElementDependencies=\"false\")";

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    _value_reference: fmi3ValueReference,
    _n_dependencies: *mut usize,
) -> fmi3Status {
    not_provided(instance, "fmi3GetNumberOfVariableDependencies", allowed3::GET, NO_RUNTIME_DEPENDENCIES)
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    _dependent: fmi3ValueReference,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _element_indices_of_independents: *mut usize,
    _dependency_kinds: *mut fmi3DependencyKind,
    _n_dependencies: usize,
) -> fmi3Status {
    not_provided(instance, "fmi3GetVariableDependencies", allowed3::GET, NO_RUNTIME_DEPENDENCIES)
}

/// # Safety
/// `state` points to null or to a state returned by this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    code(c_abi::get_fmu_state(instance, "fmi3GetFMUState", allowed3::FMU_STATE, state))
}

/// # Safety
/// `state` is null or a state returned by this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    code(c_abi::set_fmu_state(instance, "fmi3SetFMUState", allowed3::FMU_STATE, state))
}

/// # Safety
/// `state` points to null or to a state returned by this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    code(c_abi::free_fmu_state(instance, "fmi3FreeFMUState", allowed3::FMU_STATE, state))
}

/// # Safety
/// `state` is a state returned by this library; `size` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    code(c_abi::serialized_size(instance, "fmi3SerializedFMUStateSize", allowed3::FMU_STATE, state, size))
}

/// # Safety
/// `state` is a state returned by this library; `bytes` is writable for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    code(c_abi::serialize(instance, "fmi3SerializeFMUState", allowed3::FMU_STATE, state, bytes, size))
}

/// # Safety
/// `bytes` is readable for `size` bytes; `state` points to null or to a state of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    code(c_abi::deserialize(instance, "fmi3DeserializeFMUState", allowed3::FMU_STATE, bytes, size, state))
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the standard's signature
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetDirectionalDerivative";
    with_instance(instance, F, |inst| {
        if inst.interface() == Interface::CoSimulation {
            return match inst.check_state(F, allowed3::DIRECTIONAL_DERIVATIVE) {
                Err(s) => s,
                Ok(()) => inst.fail(F, "not provided for Co-Simulation (providesDirectionalDerivative=\"false\" there; Model Exchange provides it)"),
            };
        }
        let arrays = [
            ("unknowns", unknowns as *const c_void, n_unknowns),
            ("knowns", knowns as *const c_void, n_knowns),
            ("seed", seed as *const c_void, n_seed),
            ("sensitivity", sensitivity as *const c_void, n_sensitivity),
        ];
        for (name, ptr, n) in arrays {
            if let Err(s) = array_ok(inst, F, name, ptr, n) {
                return s;
            }
        }
        inst.me_directional(
            F,
            slice(unknowns, n_unknowns),
            slice(knowns, n_knowns),
            slice(seed, n_seed),
            c_abi::slice_mut(sensitivity, n_sensitivity),
        )
    })
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the standard's signature
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _n_unknowns: usize,
    _knowns: *const fmi3ValueReference,
    _n_knowns: usize,
    _seed: *const fmi3Float64,
    _n_seed: usize,
    _sensitivity: *mut fmi3Float64,
    _n_sensitivity: usize,
) -> fmi3Status {
    not_provided(
        instance,
        "fmi3GetAdjointDerivative",
        allowed3::DIRECTIONAL_DERIVATIVE,
        "not provided (providesAdjointDerivatives=\"false\")",
    )
}

const NO_STRUCTURAL_PARAMETERS: &str = "these FMUs have no structural parameters, so no Configuration Mode";

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    not_provided(instance, "fmi3EnterConfigurationMode", allowed3::CONFIGURATION, NO_STRUCTURAL_PARAMETERS)
}

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    // Never in Configuration Mode: illegal in every state.
    not_provided(instance, "fmi3ExitConfigurationMode", allowed3::ANY_BUT_FATAL, NO_STRUCTURAL_PARAMETERS)
}

const NO_CLOCKS: &str = "these FMUs have no clocks";

macro_rules! clock_functions {
    ($($function:ident ( $($arg:ident : $t:ty),* );)*) => {$(
        /// # Safety
        /// Called by an FMI host with the arguments the standard describes.
        #[no_mangle]
        pub unsafe extern "C" fn $function(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $( let _ = $arg; )*
            not_provided(instance, stringify!($function), allowed3::ANY_BUT_FATAL, NO_CLOCKS)
        }
    )*};
}

clock_functions! {
    fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *mut fmi3Float64);
    fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64);
    fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *const fmi3Float64);
    fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
    fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *const fmi3Float64);
    fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
    fmi3ActivateModelPartition(clock_reference: fmi3ValueReference, activation_time: fmi3Float64);
}

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    not_provided(
        instance,
        "fmi3EvaluateDiscreteStates",
        allowed3::ANY_BUT_FATAL,
        "not provided (providesEvaluateDiscreteStates=\"false\")",
    )
}

/// Writes `value` through each out-pointer; a null one is an error that writes nothing.
///
/// # Safety
/// Each pointer is null or writable.
unsafe fn write_outputs<T: Copy>(inst: &Instance, function: &str, outputs: &[(&str, *mut T, T)]) -> Status {
    if let Some((name, _, _)) = outputs.iter().find(|(_, p, _)| p.is_null()) {
        return inst.fail(function, &format!("{name} is a null pointer"));
    }
    for (_, p, value) in outputs {
        **p = *value;
    }
    Status::Ok
}

/// # Safety
/// The out-pointers are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_of_continuous_states_changed: *mut fmi3Boolean,
    values_of_continuous_states_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3UpdateDiscreteStates";
    with_instance(instance, F, |inst| {
        if next_event_time.is_null() {
            return inst.fail(F, "nextEventTime is a null pointer");
        }
        // No discrete states. Co-Simulation: no events at all. Model Exchange: a delayed jump of
        // T_em_ref is the next time event.
        let next = match inst.interface() {
            Interface::ModelExchange => match inst.me_event_update(F) {
                Ok(next) => next,
                Err(s) => return s,
            },
            Interface::CoSimulation => match inst.check_state(F, allowed3::EVENT_MODE) {
                Ok(()) => None,
                Err(s) => return s,
            },
        };
        let status = write_outputs(
            inst,
            F,
            &[
                ("discreteStatesNeedUpdate", discrete_states_need_update, false),
                ("terminateSimulation", terminate_simulation, false),
                ("nominalsOfContinuousStatesChanged", nominals_of_continuous_states_changed, false),
                ("valuesOfContinuousStatesChanged", values_of_continuous_states_changed, false),
                ("nextEventTimeDefined", next_event_time_defined, next.is_some()),
            ],
        );
        if status == Status::Ok {
            *next_event_time = next.unwrap_or(0.0);
        }
        status
    })
}

// ---------------------------------------------------------------------------------------------
// Model Exchange functions (EpsPlant; the observer refuses fmi3InstantiateModelExchange). The
// layer refuses them on a Co-Simulation instance.

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EnterContinuousTimeMode";
    with_instance(instance, F, |inst| inst.me_enter_continuous_time_mode(F))
}

/// # Safety
/// The out-pointers are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    const F: &str = "fmi3CompletedIntegratorStep";
    with_instance(instance, F, |inst| {
        let (Some(enter), Some(terminate)) = (enter_event_mode.as_mut(), terminate_simulation.as_mut()) else {
            return inst.fail(F, "enterEventMode or terminateSimulation is a null pointer");
        };
        let status = inst.me_completed_integrator_step(F);
        *enter = false;
        *terminate = false;
        status
    })
}

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    with_instance(instance, "fmi3SetTime", |inst| inst.me_set_time("fmi3SetTime", time))
}

/// # Safety
/// `states` is valid for `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    states: *const fmi3Float64,
    n: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetContinuousStates";
    with_instance(instance, F, |inst| match array_ok(inst, F, "continuousStates", states as *const c_void, n) {
        Err(s) => s,
        Ok(()) => inst.me_set_states(F, slice(states, n)),
    })
}

/// The common part of the functions that read n reals of the continuous state.
unsafe fn me_read(
    instance: fmi3Instance,
    function: &'static str,
    what: MeRead,
    out: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    with_instance(instance, function, |inst| match array_ok(inst, function, "the array", out as *const c_void, n) {
        Err(s) => s,
        Ok(()) => inst.me_read(function, what, c_abi::slice_mut(out, n)),
    })
}

/// # Safety
/// `derivatives` is writable for `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    me_read(instance, "fmi3GetContinuousStateDerivatives", MeRead::Derivatives, derivatives, n)
}

/// # Safety
/// `states` is writable for `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    states: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    me_read(instance, "fmi3GetContinuousStates", MeRead::States, states, n)
}

/// # Safety
/// `nominals` is writable for `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    me_read(instance, "fmi3GetNominalsOfContinuousStates", MeRead::Nominals, nominals, n)
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    _indicators: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetEventIndicators", |inst| inst.me_event_indicators("fmi3GetEventIndicators", n))
}

/// The common part of the two counts.
unsafe fn me_count(
    instance: fmi3Instance,
    function: &'static str,
    n: *mut usize,
    count: fn(&Instance) -> usize,
) -> fmi3Status {
    with_instance(instance, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed3::ANY_BUT_FATAL) {
            return s;
        }
        if inst.interface() != Interface::ModelExchange {
            return inst
                .fail(function, "this instance was instantiated for Co-Simulation; it is a Model Exchange function");
        }
        match n.as_mut() {
            Some(n) => {
                *n = count(inst);
                Status::Ok
            }
            None => inst.fail(function, "the count is a null pointer"),
        }
    })
}

/// # Safety
/// `n` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(instance: fmi3Instance, n: *mut usize) -> fmi3Status {
    me_count(instance, "fmi3GetNumberOfEventIndicators", n, |_| 0)
}

/// # Safety
/// `n` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(instance: fmi3Instance, n: *mut usize) -> fmi3Status {
    me_count(instance, "fmi3GetNumberOfContinuousStates", n, Instance::n_states)
}

// ---------------------------------------------------------------------------------------------
// Co-Simulation functions.

/// # Safety
/// `instance` is an instance of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EnterStepMode";
    with_instance(instance, F, |inst| {
        inst.calls(|| F.into());
        inst.switch_mode(F, allowed3::EVENT_MODE, LifeCycle::StepComplete)
    })
}

/// # Safety
/// Called by an FMI host with the arguments the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _n_values: usize,
) -> fmi3Status {
    not_provided(
        instance,
        "fmi3GetOutputDerivatives",
        allowed3::GET_OUTPUT_DERIVATIVES,
        "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
    )
}

/// # Safety
/// `instance` is an instance of this library; the out-pointers are writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the standard's signature
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    with_instance(instance, F, |inst| {
        inst.calls(|| format!("{F}(t {current_communication_point}, h {communication_step_size})"));
        let outputs = [
            ("eventHandlingNeeded", event_handling_needed),
            ("terminateSimulation", terminate_simulation),
            ("earlyReturn", early_return),
        ];
        if let Some((name, _)) = outputs.iter().find(|(_, p)| p.is_null()) {
            return inst.fail(F, &format!("{name} is a null pointer"));
        }
        if last_successful_time.is_null() {
            return inst.fail(F, "lastSuccessfulTime is a null pointer");
        }
        let status = inst.do_step(current_communication_point, communication_step_size);
        // No events, no early return, never a request to stop: the step ends where it was asked
        // to, or (on error) where the last one ended.
        for (_, p) in outputs {
            *p = false;
        }
        *last_successful_time = inst.last_successful_time();
        status
    })
}
