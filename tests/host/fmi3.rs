//! The FMI 3.0 side of the test host: loads the library of a packaged FMI 3.0 FMU
//! (`target/fmu/fmi3/<id>.fmu`, `binaries/x86_64-linux`) and drives it through its C ABI.

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use libloading::{Library, Symbol};

use super::{Log, StateCalls, Status, OK};

pub type Instance3Ptr = *mut c_void;

/// The independent variable's value reference in the FMI 3.0 FMUs.
pub const TIME_VR: u32 = 1_000_000;

type LogMessage = unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);

unsafe extern "C" fn record(env: *mut c_void, status: Status, category: *const c_char, message: *const c_char) {
    let log = &*(env as *const Log);
    let text =
        |p: *const c_char| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
    log.lock().unwrap().push((status, text(category), text(message)));
}

/// The FMI 3.0 platform tuple (folder under `binaries/`) and library extension of this host.
pub const PLATFORM3: (&str, &str) = if cfg!(windows) {
    ("x86_64-windows", "dll")
} else if cfg!(target_arch = "aarch64") {
    ("aarch64-linux", "so")
} else {
    ("x86_64-linux", "so")
};

/// Extracts this platform's library from the FMI 3.0 FMU at `fmu` into `dir`.
pub fn extract_library3(fmu: &Path, id: &str, dir: &Path) -> PathBuf {
    super::extract_binary(fmu, PLATFORM3, id, dir)
}

/// Extracts this platform's library from `target/fmu/fmi3/<id>.fmu`.
pub fn packaged_library3(id: &str) -> PathBuf {
    if let Some(lib) = super::cargo_library() {
        return lib;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let fmu = root.join("target/fmu/fmi3").join(format!("{id}.fmu"));
    extract_library3(&fmu, id, &super::extraction_dir(&fmu, id))
}

pub struct Fmu3 {
    pub lib: Library,
    pub path: PathBuf,
}

pub struct Instance3<'a> {
    pub fmu: &'a Fmu3,
    pub c: Instance3Ptr,
    pub log: Box<Log>,
}

unsafe impl Send for Instance3<'_> {}

macro_rules! call3 {
    ($fmu:expr, $name:literal : fn($($t:ty),*) -> $r:ty, $($arg:expr),*) => {{
        let f: Symbol<unsafe extern "C" fn($($t),*) -> $r> = unsafe { $fmu.lib.get(concat!($name, "\0").as_bytes()) }.expect($name);
        unsafe { f($($arg),*) }
    }};
}

/// What fmi3DoStep wrote: status, eventHandlingNeeded, terminateSimulation, earlyReturn,
/// lastSuccessfulTime.
pub type StepResult = (Status, bool, bool, bool, f64);

impl Fmu3 {
    pub fn load(id: &str) -> Fmu3 {
        Fmu3::load_path(packaged_library3(id))
    }

    pub fn load_path(path: PathBuf) -> Fmu3 {
        let lib = unsafe { Library::new(&path) }.unwrap_or_else(|e| panic!("dlopen {}: {e}", path.display()));
        Fmu3 { lib, path }
    }

    pub fn symbol<T>(&self, name: &str) -> Option<Symbol<'_, T>> {
        unsafe { self.lib.get(format!("{name}\0").as_bytes()) }.ok()
    }

    /// fmi3InstantiateCoSimulation; `None` when refused, with the log of the refusal.
    pub fn instantiate_with(
        &self,
        name: &str,
        token: &str,
        event_mode_used: bool,
        intermediate: &[u32],
        with_logger: bool,
    ) -> (Option<Instance3<'_>>, Box<Log>) {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name_c = CString::new(name).unwrap();
        let token_c = CString::new(token).unwrap();
        let logger: Option<LogMessage> = if with_logger { Some(record) } else { None };
        let env = &*log as *const Log as *mut c_void;
        let c = call3!(self, "fmi3InstantiateCoSimulation": fn(*const c_char, *const c_char, *const c_char, bool, bool, bool, bool, *const u32, usize, *mut c_void, Option<LogMessage>, *const c_void) -> Instance3Ptr,
            name_c.as_ptr(), token_c.as_ptr(), std::ptr::null(), false, false, event_mode_used, false,
            if intermediate.is_empty() { std::ptr::null() } else { intermediate.as_ptr() }, intermediate.len(), env, logger, std::ptr::null());
        if c.is_null() {
            (None, log)
        } else {
            (Some(Instance3 { fmu: self, c, log }), Box::new(Mutex::new(Vec::new())))
        }
    }

    /// fmi3InstantiateModelExchange, asserting it is accepted.
    pub fn instantiate_model_exchange(&self, token: &str) -> Instance3<'_> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name_c = CString::new("me").unwrap();
        let token_c = CString::new(token).unwrap();
        let env = &*log as *const Log as *mut c_void;
        let c = call3!(self, "fmi3InstantiateModelExchange": fn(*const c_char, *const c_char, *const c_char, bool, bool, *mut c_void, Option<LogMessage>) -> Instance3Ptr,
            name_c.as_ptr(), token_c.as_ptr(), std::ptr::null(), false, false, env, Some(record));
        assert!(!c.is_null(), "{:?}", log.lock().unwrap());
        Instance3 { fmu: self, c, log }
    }

    pub fn instantiate(&self, token: &str, event_mode_used: bool) -> Instance3<'_> {
        let (inst, log) = self.instantiate_with("host3", token, event_mode_used, &[], true);
        inst.unwrap_or_else(|| panic!("instantiate refused: {:?}", log.lock().unwrap()))
    }
}

impl Instance3<'_> {
    pub fn messages(&self) -> Vec<String> {
        self.log.lock().unwrap().iter().map(|(_, _, m)| m.clone()).collect()
    }

    pub fn last_message(&self) -> String {
        self.messages().last().cloned().unwrap_or_default()
    }

    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }

    pub fn enter_init(&self, start: f64, stop: Option<f64>) -> Status {
        call3!(self.fmu, "fmi3EnterInitializationMode": fn(Instance3Ptr, bool, f64, f64, bool, f64) -> Status,
            self.c, false, 0.0, start, stop.is_some(), stop.unwrap_or(0.0))
    }

    pub fn exit_init(&self) -> Status {
        call3!(self.fmu, "fmi3ExitInitializationMode": fn(Instance3Ptr) -> Status, self.c)
    }

    /// Enter and exit initialization mode at t = 0, asserting OK.
    pub fn initialize(&self) {
        assert_eq!(self.enter_init(0.0, None), OK, "{:?}", self.messages());
        assert_eq!(self.exit_init(), OK, "{:?}", self.messages());
    }

    pub fn simple(&self, name: &str) -> Status {
        let f: Symbol<unsafe extern "C" fn(Instance3Ptr) -> Status> =
            unsafe { self.fmu.lib.get(format!("{name}\0").as_bytes()) }.expect("symbol");
        unsafe { f(self.c) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> StepResult {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        let s = call3!(self.fmu, "fmi3DoStep": fn(Instance3Ptr, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> Status,
            self.c, t, h, true, &mut ev, &mut term, &mut early, &mut last);
        (s, ev, term, early, last)
    }

    /// fmi3UpdateDiscreteStates: status and the five flags, then nextEventTime.
    pub fn update_discrete_states(&self) -> (Status, [bool; 5], f64) {
        let mut flags = [true; 5];
        let mut next = f64::NAN;
        let [a, b, c, d, e] = &mut flags;
        let s = call3!(self.fmu, "fmi3UpdateDiscreteStates": fn(Instance3Ptr, *mut bool, *mut bool, *mut bool, *mut bool, *mut bool, *mut f64) -> Status,
            self.c, a, b, c, d, e, &mut next);
        (s, flags, next)
    }

    pub fn set_float64(&self, vr: &[u32], v: &[f64]) -> Status {
        call3!(self.fmu, "fmi3SetFloat64": fn(Instance3Ptr, *const u32, usize, *const f64, usize) -> Status,
            self.c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len())
    }

    pub fn get_float64(&self, vr: &[u32]) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        let s = call3!(self.fmu, "fmi3GetFloat64": fn(Instance3Ptr, *const u32, usize, *mut f64, usize) -> Status,
            self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len());
        (s, out)
    }

    pub fn float64(&self, vr: u32) -> f64 {
        let (s, v) = self.get_float64(&[vr]);
        assert_eq!(s, OK, "{:?}", self.messages());
        v[0]
    }

    pub fn set_int32(&self, vr: &[u32], v: &[i32]) -> Status {
        call3!(self.fmu, "fmi3SetInt32": fn(Instance3Ptr, *const u32, usize, *const i32, usize) -> Status,
            self.c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len())
    }

    pub fn get_state(&self) -> (Status, *mut c_void) {
        let mut s: *mut c_void = std::ptr::null_mut();
        let st = call3!(self.fmu, "fmi3GetFMUState": fn(Instance3Ptr, *mut *mut c_void) -> Status, self.c, &mut s);
        (st, s)
    }

    pub fn set_state(&self, s: *mut c_void) -> Status {
        call3!(self.fmu, "fmi3SetFMUState": fn(Instance3Ptr, *mut c_void) -> Status, self.c, s)
    }

    pub fn free_state(&self, mut s: *mut c_void) -> Status {
        call3!(self.fmu, "fmi3FreeFMUState": fn(Instance3Ptr, *mut *mut c_void) -> Status, self.c, &mut s)
    }

    pub fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            call3!(self.fmu, "fmi3SerializedFMUStateSize": fn(Instance3Ptr, *mut c_void, *mut usize) -> Status, self.c, s, &mut size),
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            call3!(self.fmu, "fmi3SerializeFMUState": fn(Instance3Ptr, *mut c_void, *mut u8, usize) -> Status, self.c, s, bytes.as_mut_ptr(), size),
            OK
        );
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (Status, *mut c_void) {
        let mut s: *mut c_void = std::ptr::null_mut();
        let st = call3!(self.fmu, "fmi3DeserializeFMUState": fn(Instance3Ptr, *const u8, usize, *mut *mut c_void) -> Status,
            self.c, bytes.as_ptr(), bytes.len(), &mut s);
        (st, s)
    }
    /// The state cycle of [`round_trip_state`] on this instance.
    pub fn state_round_trip(&self) {
        super::round_trip_state(StateCalls {
            get: &|| self.get_state(),
            serialize: &|s| self.serialize(s),
            deserialize: &|b| self.deserialize(b),
            set: &|s| self.set_state(s),
            free: &|s| self.free_state(s),
        });
    }
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        call3!(self.fmu, "fmi3FreeInstance": fn(Instance3Ptr) -> (), self.c);
    }
}
