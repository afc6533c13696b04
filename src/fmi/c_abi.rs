//! What the FMI 2.0 and FMI 3.0 C ABIs share: the boxes behind the opaque instance and FMU-state
//! pointers, the panic guard, pointer and array checks, the value getters and setters and the
//! FMU-state functions. With [`crate::fmi2::abi`] and [`crate::fmi3::abi`] the only code with
//! `unsafe`; both ABIs map the [`Status`] answers to their own status codes.

use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::{Api, Instance, States, Status};
use super::state_bytes;
use super::VarType;

const COMPONENT_MAGIC: u64 = 0x4550_535f_464d_5532; // "EPS_FMU2"
const STATE_MAGIC: u64 = 0x4550_535f_5354_4154; // "EPS_STAT"

/// A C string without interior NULs; with `printf_escape`, `%` doubled for FMI 2.0's logger,
/// which takes a format string (FMI 3.0's takes the message as it is).
pub fn c_text(text: &str, printf_escape: bool) -> CString {
    let text = text.replace('\0', " ");
    let text = if printf_escape { text.replace('%', "%%") } else { text };
    CString::new(text).unwrap_or_default()
}

/// # Safety
/// `s` is null or a NUL-terminated string.
pub unsafe fn text<'a>(s: *const c_char) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        Some(CStr::from_ptr(s).to_str().unwrap_or("<not UTF-8>"))
    }
}

pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

/// What an fmi2Component or fmi3Instance points to. The magic word catches null, foreign and
/// freed pointers (it is cleared on free) before anything else is read.
struct Component {
    magic: u64,
    instance: Instance,
}

/// What an fmi2FMUstate or fmi3FMUState points to: the serialised state.
struct StoredState {
    magic: u64,
    bytes: Vec<u8>,
}

/// Boxes a new instance for the host.
pub fn into_component(instance: Instance) -> *mut c_void {
    Box::into_raw(Box::new(Component { magic: COMPONENT_MAGIC, instance })) as *mut c_void
}

/// # Safety
/// `c` is null or a component of this library that is not used after this call.
pub unsafe fn free_component(c: *mut c_void) {
    let ptr = c as *mut Component;
    if let Some(component) = ptr.as_mut() {
        if component.magic == COMPONENT_MAGIC {
            component.magic = 0;
            let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(ptr))));
        }
    }
}

/// Runs `body` on the instance behind `c`, behind the panic guard: a panic puts the instance
/// into the fatal state and answers [`Status::Fatal`]. A pointer that is not a live instance is
/// answered with [`Status::Error`] (there is no logger to report to).
pub fn with_instance(c: *mut c_void, function: &str, body: impl FnOnce(&mut Instance) -> Status) -> Status {
    // SAFETY: checked for null and for the magic word of a live component.
    let component = match unsafe { (c as *mut Component).as_mut() } {
        Some(component) if component.magic == COMPONENT_MAGIC => component,
        _ => return Status::Error,
    };
    let instance = &mut component.instance;
    match catch_unwind(AssertUnwindSafe(|| body(instance))) {
        Ok(status) => status,
        Err(payload) => {
            // SAFETY: the same live component; the panicking borrow has ended.
            let instance = unsafe { &mut (*(c as *mut Component)).instance };
            instance.enter_fatal(function, &panic_message(payload.as_ref()));
            Status::Fatal
        }
    }
}

/// Checks an array argument of `n` elements: null is allowed only for `n == 0`.
pub fn array_ok(instance: &Instance, function: &str, name: &str, ptr: *const c_void, n: usize) -> Result<(), Status> {
    if n > 0 && ptr.is_null() {
        Err(instance.fail(function, &format!("{name} is a null pointer with {n} elements")))
    } else {
        Ok(())
    }
}

/// # Safety
/// `ptr` is valid for `n` elements or `n == 0`.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> &'a [T] {
    if n == 0 {
        &[]
    } else {
        std::slice::from_raw_parts(ptr, n)
    }
}

/// # Safety
/// `ptr` is valid for `n` elements or `n == 0`.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> &'a mut [T] {
    if n == 0 {
        &mut []
    } else {
        std::slice::from_raw_parts_mut(ptr, n)
    }
}

/// The category names of a SetDebugLogging call.
///
/// # Safety
/// `categories` is valid for `n` string pointers or `n == 0`.
pub unsafe fn set_debug_logging(
    inst: &mut Instance,
    function: &str,
    logging_on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    if let Err(s) = array_ok(inst, function, "categories", categories as *const c_void, n) {
        return s;
    }
    let mut names = Vec::with_capacity(n);
    for (i, p) in slice(categories, n).iter().enumerate() {
        match text(*p) {
            Some(name) => names.push(name),
            None => return inst.fail(function, &format!("categories[{i}] is a null pointer")),
        }
    }
    inst.set_debug_logging(logging_on, &names)
}

/// The common part of the getters of both ABIs (fmi2GetReal, fmi3GetFloat64, ...).
///
/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
pub unsafe fn get_values<T>(
    c: *mut c_void,
    function: &'static str,
    ty: VarType,
    vr: *const u32,
    nvr: usize,
    value: *mut T,
    convert: fn(f64) -> T,
) -> Status {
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

/// The common part of the setters of both ABIs.
///
/// # Safety
/// `vr` and `value` are valid for `nvr` elements.
pub unsafe fn set_values<T: Copy>(
    c: *mut c_void,
    function: &'static str,
    ty: VarType,
    vr: *const u32,
    nvr: usize,
    value: *const T,
    convert: fn(T) -> f64,
) -> Status {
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

/// The standard's spelling of the state argument's name (FMUstate in FMI 2.0, FMUState in 3.0).
fn noun(inst: &Instance) -> &'static str {
    match inst.api() {
        Api::Fmi2 => "FMUstate",
        Api::Fmi3 => "FMUState",
    }
}

/// # Safety
/// `state` is null or was returned by this library (checked by its magic word).
unsafe fn stored_state<'a>(state: *mut c_void) -> Option<&'a mut StoredState> {
    (state as *mut StoredState).as_mut().filter(|s| s.magic == STATE_MAGIC)
}

/// Puts `bytes` into `*slot`: a new state if it is null, else the existing state of this library.
///
/// # Safety
/// `slot` is null or writable.
unsafe fn store(inst: &Instance, function: &str, slot: *mut *mut c_void, bytes: Vec<u8>) -> Status {
    let Some(slot) = slot.as_mut() else {
        return inst.fail(function, &format!("{} is a null pointer", noun(inst)));
    };
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(StoredState { magic: STATE_MAGIC, bytes })) as *mut c_void;
    } else {
        match stored_state(*slot) {
            Some(existing) => existing.bytes = bytes,
            None => return inst.fail(function, &format!("*{} is neither null nor a state of this FMU", noun(inst))),
        }
    }
    Status::Ok
}

/// fmi2GetFMUstate, fmi3GetFMUState.
///
/// # Safety
/// `slot` is null or points to null or to a state of this library.
pub unsafe fn get_fmu_state(c: *mut c_void, function: &str, allowed: States, slot: *mut *mut c_void) -> Status {
    with_instance(c, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed) {
            return s;
        }
        let bytes = inst.snapshot();
        store(inst, function, slot, bytes)
    })
}

/// fmi2SetFMUstate, fmi3SetFMUState.
///
/// # Safety
/// `state` is null or a state returned by this library.
pub unsafe fn set_fmu_state(c: *mut c_void, function: &str, allowed: States, state: *mut c_void) -> Status {
    with_instance(c, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed) {
            return s;
        }
        let Some(stored) = stored_state(state) else {
            return inst.fail(function, &format!("{} is null or not a state of this FMU", noun(inst)));
        };
        match inst.restore(&stored.bytes) {
            Ok(()) => Status::Ok,
            Err(e) => inst.fail(function, &format!("{e}; the instance is unchanged")),
        }
    })
}

/// fmi2FreeFMUstate, fmi3FreeFMUState.
///
/// # Safety
/// `slot` is null or points to null or to a state of this library.
pub unsafe fn free_fmu_state(c: *mut c_void, function: &str, allowed: States, slot: *mut *mut c_void) -> Status {
    with_instance(c, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed) {
            return s;
        }
        let Some(slot) = slot.as_mut() else {
            return inst.fail(function, &format!("{} is a null pointer", noun(inst)));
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
            None => inst.fail(function, &format!("*{} is not a state of this FMU", noun(inst))),
        }
    })
}

/// fmi2SerializedFMUstateSize, fmi3SerializedFMUStateSize.
///
/// # Safety
/// `state` is a state returned by this library; `size` is null or writable.
pub unsafe fn serialized_size(
    c: *mut c_void,
    function: &str,
    allowed: States,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    with_instance(c, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed) {
            return s;
        }
        let Some(stored) = stored_state(state) else {
            return inst.fail(function, &format!("{} is null or not a state of this FMU", noun(inst)));
        };
        let Some(size) = size.as_mut() else {
            return inst.fail(function, "size is a null pointer");
        };
        *size = stored.bytes.len();
        Status::Ok
    })
}

/// fmi2SerializeFMUstate, fmi3SerializeFMUState.
///
/// # Safety
/// `state` is a state returned by this library; `bytes` is null or writable for `size` bytes.
pub unsafe fn serialize(
    c: *mut c_void,
    function: &str,
    allowed: States,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    with_instance(c, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed) {
            return s;
        }
        let Some(stored) = stored_state(state) else {
            return inst.fail(function, &format!("{} is null or not a state of this FMU", noun(inst)));
        };
        if bytes.is_null() {
            return inst.fail(function, "serializedState is a null pointer");
        }
        if size < stored.bytes.len() {
            return inst.fail(
                function,
                &format!(
                    "size {size} is smaller than the {} bytes of the state ({}Serialized{}Size)",
                    stored.bytes.len(),
                    inst.api().prefix(),
                    noun(inst)
                ),
            );
        }
        slice_mut(bytes, stored.bytes.len()).copy_from_slice(&stored.bytes);
        Status::Ok
    })
}

/// fmi2DeSerializeFMUstate, fmi3DeserializeFMUState: the bytes are checked before a state is made.
///
/// # Safety
/// `bytes` is readable for `size` bytes; `slot` is null or points to null or to a state of this library.
pub unsafe fn deserialize(
    c: *mut c_void,
    function: &str,
    allowed: States,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> Status {
    with_instance(c, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed) {
            return s;
        }
        if let Err(s) = array_ok(inst, function, "serializedState", bytes as *const c_void, size) {
            return s;
        }
        let data = slice(bytes, size).to_vec();
        if let Err(e) = state_bytes::decode(&data, inst.info.guid, inst.info.variables.len()) {
            return inst.fail(function, &format!("refused: {e}"));
        }
        store(inst, function, slot, data)
    })
}

/// The answer of a function this FMU does not provide: legal in `allowed`, then refused with `why`.
pub fn not_provided(c: *mut c_void, function: &str, allowed: States, why: &str) -> Status {
    with_instance(c, function, |inst| match inst.check_state(function, allowed) {
        Err(s) => s,
        Ok(()) => inst.fail(function, why),
    })
}
