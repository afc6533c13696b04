//! A second FMI host beside fmpy: loads a packaged FMU's shared library with dlopen
//! (libloading) and drives it through the C ABI alone. Shared by the integration tests.
#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use libloading::{Library, Symbol};

pub type Component = *mut c_void;
pub type Status = c_int;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

pub const EPS_PLANT_GUID: &str = "{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2001}";
pub const OBSERVER_GUID: &str = "{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2002}";

type Logger = unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char);

#[repr(C)]
pub struct Callbacks {
    logger: Logger,
    allocate: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: *const c_void,
    env: *mut c_void,
}

/// Messages one instance logged: (status, category, message).
pub type Log = Mutex<Vec<(Status, String, String)>>;

/// The host's logger. FMI declares it variadic; the FMU passes no extra arguments, so a
/// non-variadic function with the five fixed parameters receives them correctly on x86-64 (System V
/// and Windows) and on AArch64 Linux, where a variadic callee's fixed arguments are passed alike.
unsafe extern "C" fn record(
    env: *mut c_void,
    _name: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    let log = &*(env as *const Log);
    let text =
        |p: *const c_char| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
    log.lock().unwrap().push((status, text(category), text(message)));
}

static EXTRACTING: Mutex<()> = Mutex::new(());

pub mod fmi3;

/// The folder under `binaries/` and the library extension of the platform this host runs on.
pub const PLATFORM: (&str, &str) = if cfg!(windows) {
    ("win64", "dll")
} else if cfg!(target_arch = "aarch64") {
    ("aarch64-linux", "so")
} else {
    ("linux64", "so")
};

/// Extracts this platform's `binaries/<platform>/<id>.<ext>` from the FMU at `fmu` into `dir`.
pub fn extract_library(fmu: &Path, id: &str, dir: &Path) -> PathBuf {
    extract_binary(fmu, PLATFORM, id, dir)
}

/// Extracts `binaries/<folder>/<id>.<ext>` from the FMU at `fmu` into `dir` (once per process
/// and id; tests run in parallel threads, so extraction is serialised and the file appears whole).
pub fn extract_binary(fmu: &Path, (folder, ext): (&str, &str), id: &str, dir: &Path) -> PathBuf {
    let _guard = EXTRACTING.lock().unwrap_or_else(|e| e.into_inner());
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("{}: {e}; run `make fmus` first", fmu.display()));
    let mut zip = zip::ZipArchive::new(file).expect("FMU is a zip");
    let name = format!("binaries/{folder}/{id}.{ext}");
    let mut entry = zip.by_name(&name).unwrap_or_else(|e| panic!("{name} in {}: {e}", fmu.display()));
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join(format!("{id}.{ext}"));
    if !path.exists() {
        // other test processes (nextest runs one per test) may extract the same file at once
        let partial = dir.join(format!("{id}.{ext}.partial-{}", std::process::id()));
        let mut out = std::fs::File::create(&partial).unwrap();
        std::io::copy(&mut entry, &mut out).unwrap();
        drop(out);
        if std::fs::rename(&partial, &path).is_err() {
            let _ = std::fs::remove_file(&partial);
            assert!(path.exists(), "cannot move {} into place", partial.display());
        }
    }
    path
}

/// Where the test hosts extract the library of the FMU at `fmu`: a folder in `target/`, named by
/// the FMU's content, so every test process of one build shares it and nothing is left in the
/// system's temporary folder (one folder per process there used to pile up run after run).
pub fn extraction_dir(fmu: &Path, id: &str) -> PathBuf {
    use std::hash::{Hash, Hasher};
    let bytes = std::fs::read(fmu).unwrap_or_else(|e| panic!("{}: {e}; run `make fmus` first", fmu.display()));
    let mut h = std::collections::hash_map::DefaultHasher::new();
    bytes.hash(&mut h);
    let folder = fmu.parent().and_then(|p| p.file_name()).and_then(|n| n.to_str()).unwrap_or("fmu");
    Path::new(env!("CARGO_MANIFEST_DIR")).join("target/host-extract").join(format!("{folder}-{id}-{:016x}", h.finish()))
}

/// The library cargo itself built beside this test (`target/<profile>/deps/libeps_fmu.so`, all
/// models and both ABIs), when `EPS_FMU_CARGO_LIBRARY` is set: what `make mutants` uses, since
/// cargo-mutants rebuilds that library for every mutant but not the packaged FMUs. Tests of what
/// only packaging gives (one model and one ABI per library, stripped) skip themselves then.
pub fn cargo_library() -> Option<PathBuf> {
    std::env::var_os("EPS_FMU_CARGO_LIBRARY")?;
    let lib = cargo_built_library();
    assert!(lib.exists(), "EPS_FMU_CARGO_LIBRARY is set but {} is missing", lib.display());
    Some(lib)
}

/// The library cargo built beside this test executable (its `deps` folder): every model of the
/// test build's features, both ABIs; with `--features panic-probe` (`make test-rust`) also the
/// model that panics on purpose.
pub fn cargo_built_library() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable");
    exe.parent().expect("deps folder").join(format!("libeps_fmu.{}", PLATFORM.1))
}

/// True (with a note on stderr) when a test of what only packaging gives must skip itself: the
/// cargo-built library of [`cargo_library`] has both models and both ABIs by design.
pub fn packaging_only(what: &str) -> bool {
    let skip = std::env::var_os("EPS_FMU_CARGO_LIBRARY").is_some();
    if skip {
        eprintln!("skipped with EPS_FMU_CARGO_LIBRARY (the packaged library's property): {what}");
    }
    skip
}

/// Extracts this platform's library from `target/fmu/<id>.fmu` (or the cargo-built library, see
/// [`cargo_library`]).
pub fn packaged_library(id: &str) -> PathBuf {
    if let Some(lib) = cargo_library() {
        return lib;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let fmu = root.join("target/fmu").join(format!("{id}.fmu"));
    extract_library(&fmu, id, &extraction_dir(&fmu, id))
}

/// One loaded FMU library.
pub struct Fmu {
    pub lib: Library,
    pub path: PathBuf,
}

/// One instance with its own log.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub c: Component,
    pub log: Box<Log>,
    callbacks: Box<Callbacks>,
}

unsafe impl Send for Instance<'_> {}

macro_rules! call {
    ($fmu:expr, $name:literal : fn($($t:ty),*) -> $r:ty, $($arg:expr),*) => {{
        let f: Symbol<unsafe extern "C" fn($($t),*) -> $r> = unsafe { $fmu.lib.get(concat!($name, "\0").as_bytes()) }.expect($name);
        unsafe { f($($arg),*) }
    }};
}

impl Fmu {
    pub fn load(id: &str) -> Fmu {
        Fmu::load_path(packaged_library(id))
    }

    pub fn load_path(path: PathBuf) -> Fmu {
        let lib = unsafe { Library::new(&path) }.unwrap_or_else(|e| panic!("dlopen {}: {e}", path.display()));
        Fmu { lib, path }
    }

    pub fn symbol<T>(&self, name: &str) -> Option<Symbol<'_, T>> {
        unsafe { self.lib.get(format!("{name}\0").as_bytes()) }.ok()
    }

    /// fmi2Instantiate for Co-Simulation; `None` when the FMU refuses (the log says why).
    pub fn instantiate_with(
        &self,
        name: &str,
        fmu_type: c_uint,
        guid: &str,
        resources: Option<&str>,
    ) -> (Option<Instance<'_>>, Box<Log>) {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let callbacks = Box::new(Callbacks {
            logger: record,
            allocate: None,
            free: None,
            step_finished: std::ptr::null(),
            env: &*log as *const Log as *mut c_void,
        });
        let name_c = CString::new(name).unwrap();
        let guid_c = CString::new(guid).unwrap();
        let res_c = resources.map(|r| CString::new(r).unwrap());
        let c = call!(self, "fmi2Instantiate": fn(*const c_char, c_uint, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component,
            name_c.as_ptr(), fmu_type, guid_c.as_ptr(), res_c.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()), &*callbacks, 0, 0);
        if c.is_null() {
            (None, log)
        } else {
            let probe = Box::new(Mutex::new(Vec::new()));
            (Some(Instance { fmu: self, c, log, callbacks }), probe)
        }
    }

    pub fn instantiate(&self, guid: &str) -> Instance<'_> {
        let (inst, log) = self.instantiate_with("host", 1, guid, Some("file:///tmp"));
        inst.unwrap_or_else(|| panic!("instantiate refused: {:?}", log.lock().unwrap()))
    }
}

impl Instance<'_> {
    pub fn messages(&self) -> Vec<String> {
        self.log.lock().unwrap().iter().map(|(_, _, m)| m.clone()).collect()
    }

    pub fn last_message(&self) -> String {
        self.messages().last().cloned().unwrap_or_default()
    }

    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }

    pub fn setup(&self, start: f64) -> Status {
        call!(self.fmu, "fmi2SetupExperiment": fn(Component, c_int, f64, f64, c_int, f64) -> Status, self.c, 0, 0.0, start, 0, 0.0)
    }

    pub fn setup_with_stop(&self, start: f64, stop: f64) -> Status {
        call!(self.fmu, "fmi2SetupExperiment": fn(Component, c_int, f64, f64, c_int, f64) -> Status, self.c, 0, 0.0, start, 1, stop)
    }

    pub fn enter_init(&self) -> Status {
        call!(self.fmu, "fmi2EnterInitializationMode": fn(Component) -> Status, self.c)
    }

    pub fn exit_init(&self) -> Status {
        call!(self.fmu, "fmi2ExitInitializationMode": fn(Component) -> Status, self.c)
    }

    /// setup, enter and exit initialization mode, asserting OK.
    pub fn initialize(&self) {
        assert_eq!(self.setup(0.0), OK);
        assert_eq!(self.enter_init(), OK);
        assert_eq!(self.exit_init(), OK, "{:?}", self.messages());
    }

    pub fn terminate(&self) -> Status {
        call!(self.fmu, "fmi2Terminate": fn(Component) -> Status, self.c)
    }

    pub fn reset(&self) -> Status {
        call!(self.fmu, "fmi2Reset": fn(Component) -> Status, self.c)
    }

    pub fn do_step(&self, t: f64, h: f64) -> Status {
        call!(self.fmu, "fmi2DoStep": fn(Component, f64, f64, c_int) -> Status, self.c, t, h, 1)
    }

    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> Status {
        call!(self.fmu, "fmi2SetReal": fn(Component, *const u32, usize, *const f64) -> Status, self.c, vr.as_ptr(), vr.len(), v.as_ptr())
    }

    pub fn get_real(&self, vr: &[u32]) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        let s = call!(self.fmu, "fmi2GetReal": fn(Component, *const u32, usize, *mut f64) -> Status, self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr());
        (s, out)
    }

    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert_eq!(s, OK, "{:?}", self.messages());
        v[0]
    }

    pub fn integer(&self, vr: u32) -> i32 {
        let mut out = [0i32];
        let s = call!(self.fmu, "fmi2GetInteger": fn(Component, *const u32, usize, *mut i32) -> Status, self.c, [vr].as_ptr(), 1, out.as_mut_ptr());
        assert_eq!(s, OK, "{:?}", self.messages());
        out[0]
    }

    pub fn boolean(&self, vr: u32) -> bool {
        let mut out = [0i32];
        let s = call!(self.fmu, "fmi2GetBoolean": fn(Component, *const u32, usize, *mut i32) -> Status, self.c, [vr].as_ptr(), 1, out.as_mut_ptr());
        assert_eq!(s, OK, "{:?}", self.messages());
        out[0] != 0
    }

    pub fn set_integer(&self, vr: &[u32], v: &[i32]) -> Status {
        call!(self.fmu, "fmi2SetInteger": fn(Component, *const u32, usize, *const i32) -> Status, self.c, vr.as_ptr(), vr.len(), v.as_ptr())
    }

    pub fn set_boolean(&self, vr: &[u32], v: &[i32]) -> Status {
        call!(self.fmu, "fmi2SetBoolean": fn(Component, *const u32, usize, *const i32) -> Status, self.c, vr.as_ptr(), vr.len(), v.as_ptr())
    }

    pub fn get_state(&self) -> (Status, *mut c_void) {
        let mut s: *mut c_void = std::ptr::null_mut();
        let st = call!(self.fmu, "fmi2GetFMUstate": fn(Component, *mut *mut c_void) -> Status, self.c, &mut s);
        (st, s)
    }

    pub fn set_state(&self, s: *mut c_void) -> Status {
        call!(self.fmu, "fmi2SetFMUstate": fn(Component, *mut c_void) -> Status, self.c, s)
    }

    pub fn free_state(&self, mut s: *mut c_void) -> Status {
        call!(self.fmu, "fmi2FreeFMUstate": fn(Component, *mut *mut c_void) -> Status, self.c, &mut s)
    }

    pub fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            call!(self.fmu, "fmi2SerializedFMUstateSize": fn(Component, *mut c_void, *mut usize) -> Status, self.c, s, &mut size),
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            call!(self.fmu, "fmi2SerializeFMUstate": fn(Component, *mut c_void, *mut u8, usize) -> Status, self.c, s, bytes.as_mut_ptr(), size),
            OK
        );
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (Status, *mut c_void) {
        let mut s: *mut c_void = std::ptr::null_mut();
        let st = call!(self.fmu, "fmi2DeSerializeFMUstate": fn(Component, *const u8, usize, *mut *mut c_void) -> Status, self.c, bytes.as_ptr(), bytes.len(), &mut s);
        (st, s)
    }
    /// The state cycle of [`round_trip_state`] on this instance.
    pub fn state_round_trip(&self) {
        round_trip_state(StateCalls {
            get: &|| self.get_state(),
            serialize: &|s| self.serialize(s),
            deserialize: &|b| self.deserialize(b),
            set: &|s| self.set_state(s),
            free: &|s| self.free_state(s),
        });
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        call!(self.fmu, "fmi2FreeInstance": fn(Component) -> (), self.c);
        let _ = &self.callbacks;
    }
}

/// The FMU-state calls of one instance (FMI 2.0 or 3.0), for the cycle both hosts share.
pub struct StateCalls<'a> {
    pub get: &'a dyn Fn() -> (Status, *mut c_void),
    pub serialize: &'a dyn Fn(*mut c_void) -> Vec<u8>,
    pub deserialize: &'a dyn Fn(&[u8]) -> (Status, *mut c_void),
    pub set: &'a dyn Fn(*mut c_void) -> Status,
    pub free: &'a dyn Fn(*mut c_void) -> Status,
}

/// Takes the FMU state, serialises it, deserialises it into a new state, sets that and frees
/// both, asserting each call succeeds (what the memcheck cycles exercise).
pub fn round_trip_state(calls: StateCalls) {
    let (status, state) = (calls.get)();
    assert_eq!(status, OK);
    let bytes = (calls.serialize)(state);
    let (status, copy) = (calls.deserialize)(&bytes);
    assert_eq!(status, OK);
    assert_eq!((calls.set)(copy), OK);
    assert_eq!((calls.free)(copy), OK);
    assert_eq!((calls.free)(state), OK);
}
