//! The exported functions of `rfo.h`, pinned to its prototypes. See the header for the contract.

use core::borrow::Borrow;
use core::fmt::Write;
use core::mem::{align_of, size_of, MaybeUninit};

use rfo_core::grip::{self, Grip, GripInputs, GripState};
use rfo_core::learn::{Vehicle, K};
use rfo_core::two_mass::Tables;
use rfo_core::{single, GripParams, Inputs, Observer, Params, ToPrecision};

/// Bytes of an `rfo_observer` (the header's RFO_OBSERVER_BYTES); the build fails on a target
/// where the observer does not fit.
pub const OBSERVER_BYTES: usize = 24576;

/// Written into a storage that holds an initialised observer.
const MAGIC: u64 = 0x5246_4f5f_4f42_5331; // "RFO_OBS1"

/// A caller's storage of N bytes: a marker word, then the observer (a [`Slot`]).
#[repr(C, align(8))]
pub struct Storage<const N: usize> {
    bytes: [MaybeUninit<u8>; N],
}

impl<const N: usize> Storage<N> {
    /// A storage not initialised yet (what `rfo_init` and `rfo_init_tables` take), for a Rust host:
    /// zeroed, as C's static storage, so that reading its marker word is defined (with
    /// `MaybeUninit::uninit()` it was not, and `cargo test --release` died of SIGILL where a
    /// step asked a never-initialised grip storage for its marker).
    pub const UNINIT: Storage<N> = Storage { bytes: [MaybeUninit::new(0); N] };

    fn slot<O>(&mut self) -> *mut Slot<O> {
        self.bytes.as_mut_ptr().cast::<Slot<O>>()
    }
}

/// An `rfo_observer`: the observer with its gain tables, designed on the target.
pub type RfoObserver = Storage<OBSERVER_BYTES>;

/// Bytes of an `rfo_observer_flash`: an observer whose gain tables are a constant elsewhere
/// (flash), its state and small parts only.
pub const OBSERVER_FLASH_BYTES: usize = 5120;

/// An `rfo_observer_flash`: the observer around gain tables in flash.
pub type RfoObserverFlash = Storage<OBSERVER_FLASH_BYTES>;

/// Bytes of an `rfo_observer_f32`: the f32 observer around f32 gain tables in flash.
pub const OBSERVER_F32_BYTES: usize = 3072;

/// An `rfo_observer_f32`.
pub type RfoObserverF32 = Storage<OBSERVER_F32_BYTES>;

/// The observer of an `rfo_observer_f32`.
type F32Observer = single::Observer<&'static single::two_mass::Tables>;

#[repr(C)]
struct Slot<O> {
    magic: u64,
    observer: O,
}

const _: () = assert!(size_of::<Slot<Observer>>() <= OBSERVER_BYTES, "RFO_OBSERVER_BYTES is too small for this target");
const _: () = assert!(
    size_of::<Slot<Observer<&'static Tables>>>() <= OBSERVER_FLASH_BYTES,
    "RFO_OBSERVER_FLASH_BYTES is too small for this target"
);
const _: () = assert!(
    size_of::<Slot<F32Observer>>() <= OBSERVER_F32_BYTES,
    "RFO_OBSERVER_F32_BYTES is too small for this target"
);
const _: () = assert!(
    align_of::<Slot<Observer>>() <= 8
        && align_of::<Slot<Observer<&'static Tables>>>() <= 8
        && align_of::<Slot<F32Observer>>() <= 8
);

/// Bytes of an `rfo_grip`: the grip estimate's design and state (rfo-core's grip.rs).
pub const GRIP_BYTES: usize = 1280;

/// An `rfo_grip`.
pub type RfoGrip = Storage<GRIP_BYTES>;

/// What an `rfo_grip` holds.
#[derive(Default)]
struct GripEstimate {
    design: Grip,
    state: GripState,
}

const _: () = assert!(size_of::<Slot<GripEstimate>>() <= GRIP_BYTES, "RFO_GRIP_BYTES is too small for this target");
const _: () = assert!(align_of::<Slot<GripEstimate>>() <= 8);

/// Bytes of an `rfo_grip_f32`: the f32 grip estimate (its design rounded from the f64 one).
pub const GRIP_F32_BYTES: usize = 640;

/// An `rfo_grip_f32`.
pub type RfoGripF32 = Storage<GRIP_F32_BYTES>;

/// What an `rfo_grip_f32` holds.
#[derive(Default)]
struct GripEstimateF32 {
    design: single::grip::Grip,
    state: single::grip::GripState,
}

const _: () =
    assert!(size_of::<Slot<GripEstimateF32>>() <= GRIP_F32_BYTES, "RFO_GRIP_F32_BYTES is too small for this target");
const _: () = assert!(align_of::<Slot<GripEstimateF32>>() <= 8);

/// What the grip estimate tells after a sample (rfo_grip_outputs), the FMU's outputs of the same
/// names.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct RfoGripOutputs {
    pub grip_utilisation: f64,
    pub mu_est: f64,
    pub grip_confidence: f64,
    pub f_yf_est: f64,
    pub trail_est: f64,
    pub trail_scale: f64,
    pub trail_peak: f64,
}

/// rfo_grip_outputs in f32 (rfo_grip_outputs_f32).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct RfoGripOutputsF32 {
    pub grip_utilisation: f32,
    pub mu_est: f32,
    pub grip_confidence: f32,
    pub f_yf_est: f32,
    pub trail_est: f32,
    pub trail_scale: f32,
    pub trail_peak: f32,
}

/// A grip outputs struct of the C API from the core's grip state of its precision.
macro_rules! grip_outputs {
    ($t:ident, $s:expr) => {{
        let s = $s;
        $t {
            grip_utilisation: s.utilisation,
            mu_est: s.mu,
            grip_confidence: s.confidence,
            f_yf_est: s.f_yf,
            trail_est: s.trail,
            trail_scale: s.trail_scale,
            trail_peak: s.trail_peak,
        }
    }};
}

/// Marks an `rfo_tables` (and its layout's version).
pub const TABLES_MAGIC: u64 = 0x5246_4f5f_5442_4c31; // "RFO_TBL1"

/// The extended observer's gain tables computed on the host for one parameter set
/// (`rfo_tables`): kept in flash as a constant, referenced by `rfo_init_tables`.
#[repr(C)]
pub struct RfoTables {
    pub magic: u64,
    /// `Params::fingerprint` of the parameters they were computed for.
    pub params_hash: u64,
    pub tables: Tables,
}

const _: () = assert!(size_of::<RfoTables>() == 16 + 8 * Tables::WORDS);

/// Marks an `rfo_tables_f32`.
pub const TABLES_F32_MAGIC: u64 = 0x5246_4f5f_5442_5331; // "RFO_TBS1"

/// The gain tables of the f64 design rounded to f32 (`rfo_tables_f32`), for `rfo_init_tables_f32`.
#[repr(C)]
pub struct RfoTablesF32 {
    pub magic: u64,
    pub params_hash: u64,
    pub tables: single::two_mass::Tables,
}

const _: () = assert!(size_of::<RfoTablesF32>() == 16 + 4 * Tables::WORDS);

/// rfo_inputs in f32 (rfo_inputs_f32), and the rotor angle's coarse part: the angle is
/// `phi_ro_base + phi_ro`, so that a float keeps its precision at any steering angle (see
/// `rfo_core::Inputs`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct RfoInputsF32 {
    pub t_em: f32,
    pub t_sen: f32,
    pub phi_ro: f32,
    pub omega_ro: f32,
    pub v_x: f32,
    pub a_y: f32,
    pub omega_z: f32,
    pub phi_ro_base: f32,
}

/// rfo_outputs in f32 (rfo_outputs_f32).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct RfoOutputsF32 {
    pub f_r_est: f32,
    pub phi_ro_est: f32,
    pub omega_ro_est: f32,
    pub t_f_est: f32,
    pub x_r_est: f32,
    pub v_r_est: f32,
    pub f_f_est: f32,
    pub learned: [f32; K],
    pub f_r_load: f32,
    pub learn_updates: f32,
    pub load_share: f32,
    pub learn_confidence: f32,
    pub mode_frequency: f32,
    pub stiffness_scale: f32,
    pub friction_scale_sd: f32,
    pub nis: f32,
    pub estimate_valid: u32,
    pub fault_code: u32,
}

/// One sample's signals (rfo_inputs): SI units, v_x = 0 for no vehicle signals.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct RfoInputs {
    pub t_em: f64,
    pub t_sen: f64,
    pub phi_ro: f64,
    pub omega_ro: f64,
    pub v_x: f64,
    pub a_y: f64,
    pub omega_z: f64,
}

/// What a sample tells (rfo_outputs), the FMU's outputs of the same names.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct RfoOutputs {
    pub f_r_est: f64,
    pub phi_ro_est: f64,
    pub omega_ro_est: f64,
    pub t_f_est: f64,
    pub x_r_est: f64,
    pub v_r_est: f64,
    pub f_f_est: f64,
    /// friction_scale, load_k_x, load_k_x3, load_k_ay, load_k_yaw, load_b, load_k_r, inertia_scale
    pub learned: [f64; K],
    pub f_r_load: f64,
    pub learn_updates: f64,
    pub load_share: f64,
    pub learn_confidence: f64,
    /// Hz: the gear's mode the estimate is notched at (0: off)
    pub mode_frequency: f64,
    /// the ball screw's and belt's stiffness in use relative to the model's
    pub stiffness_scale: f64,
    /// the learned friction scale's standard deviation (carry it over with the scale)
    pub friction_scale_sd: f64,
    pub nis: f64,
    pub estimate_valid: u32,
    pub fault_code: u32,
}

/// `le_bytes` of an outputs struct whose numbers are `$w` bytes each.
macro_rules! le_bytes {
    ($t:ty, $w:expr) => {
        impl $t {
            /// The struct's bytes as a C host sees them (little-endian, in field order, no padding).
            pub fn le_bytes(&self) -> [u8; size_of::<$t>()] {
                let mut out = [0u8; size_of::<$t>()];
                let words = [
                    self.f_r_est,
                    self.phi_ro_est,
                    self.omega_ro_est,
                    self.t_f_est,
                    self.x_r_est,
                    self.v_r_est,
                    self.f_f_est,
                ]
                .into_iter()
                .chain(self.learned)
                .chain([
                    self.f_r_load,
                    self.learn_updates,
                    self.load_share,
                    self.learn_confidence,
                    self.mode_frequency,
                    self.stiffness_scale,
                    self.friction_scale_sd,
                    self.nis,
                ]);
                let mut at = 0;
                for w in words {
                    out[at..at + $w].copy_from_slice(&w.to_le_bytes());
                    at += $w;
                }
                out[at..at + 4].copy_from_slice(&self.estimate_valid.to_le_bytes());
                out[at + 4..at + 8].copy_from_slice(&self.fault_code.to_le_bytes());
                out
            }
        }
    };
}

le_bytes!(RfoOutputs, 8);
le_bytes!(RfoOutputsF32, 4);

/// An outputs struct of the C API from the core's outputs of its precision (field by field).
macro_rules! from_core {
    ($t:ty, $core:ty) => {
        impl From<&$core> for $t {
            fn from(y: &$core) -> $t {
                Self {
                    f_r_est: y.f_r_est,
                    phi_ro_est: y.phi_ro_est,
                    omega_ro_est: y.omega_ro_est,
                    t_f_est: y.t_f_est,
                    x_r_est: y.x_r_est,
                    v_r_est: y.v_r_est,
                    f_f_est: y.f_f_est,
                    learned: y.learned,
                    f_r_load: y.f_r_load,
                    learn_updates: y.learn_updates,
                    load_share: y.load_share,
                    learn_confidence: y.learn_confidence,
                    mode_frequency: y.mode_frequency,
                    stiffness_scale: y.stiffness_scale,
                    friction_scale_sd: y.friction_scale_sd,
                    nis: y.nis,
                    estimate_valid: y.estimate_valid as u32,
                    fault_code: y.fault_code,
                }
            }
        }
    };
}

from_core!(RfoOutputs, rfo_core::Outputs);
from_core!(RfoOutputsF32, single::Outputs);

/// Return codes.
pub const RFO_OK: i32 = 0;
/// rfo_step: the monitor began or ended a fault episode at this sample (outputs are written).
pub const RFO_EVENT: i32 = 1;
pub const RFO_NULL_POINTER: i32 = -1;
pub const RFO_NOT_INITIALISED: i32 = -2;
pub const RFO_BAD_PARAMETERS: i32 = -3;
/// rfo_step: the estimate is no longer finite (re-initialise).
pub const RFO_NOT_FINITE: i32 = -4;
/// rfo_init_tables: the tables are not an rfo_tables of these parameters.
pub const RFO_BAD_TABLES: i32 = -5;

/// A message into the caller's buffer, cut to fit, always terminated.
struct Message<'a> {
    buf: &'a mut [u8],
    len: usize,
}

impl Write for Message<'_> {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let room = self.buf.len().saturating_sub(1 + self.len);
        let n = s.len().min(room);
        self.buf[self.len..self.len + n].copy_from_slice(&s.as_bytes()[..n]);
        self.len += n;
        Ok(())
    }
}

/// The nominal parameters.
///
/// # Safety
/// `out` is null or points to an `rfo_params`.
#[no_mangle]
pub unsafe extern "C" fn rfo_params_nominal(out: *mut Params) -> i32 {
    match out.as_mut() {
        Some(p) => {
            *p = Params::NOMINAL;
            RFO_OK
        }
        None => RFO_NULL_POINTER,
    }
}

/// Bytes the observer needs on this target (at most RFO_OBSERVER_BYTES).
#[no_mangle]
pub extern "C" fn rfo_observer_size() -> u32 {
    size_of::<Slot<Observer>>() as u32
}

/// Designs the observer into `storage`; on refusal writes why into `message` (may be null).
///
/// # Safety
/// `storage` is null or points to an `rfo_observer`; `params` is null or points to an
/// `rfo_params`; `message` is null or points to `message_len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn rfo_init(
    storage: *mut RfoObserver,
    params: *const Params,
    message: *mut u8,
    message_len: usize,
) -> i32 {
    let (Some(storage), Some(params)) = (storage.as_mut(), params.as_ref()) else {
        return RFO_NULL_POINTER;
    };
    init_in_place(storage, Observer::empty(), |o| o.configure(params), message, message_len)
}

/// Writes `empty` into `storage` and `configure`s it there: the observer is designed where it
/// lives, its tables (17 kB with rfo_init) never a value on the stack. A refused init leaves the
/// storage marked not initialised; the refusal's text goes into `message`.
///
/// # Safety
/// `message` is null or points to `message_len` writable bytes.
unsafe fn init_in_place<O, const N: usize>(
    storage: &mut Storage<N>,
    empty: O,
    configure: impl FnOnce(&mut O) -> Result<(), rfo_core::Error>,
    message: *mut u8,
    message_len: usize,
) -> i32 {
    let slot = storage.slot::<O>();
    // SAFETY: Storage<N> holds a Slot<O> (size and alignment checked at compile time).
    slot.write(Slot { magic: 0, observer: empty });
    let slot = &mut *slot;
    match configure(&mut slot.observer) {
        Ok(()) => {
            slot.magic = MAGIC;
            RFO_OK
        }
        Err(e) => {
            tell(message, message_len, format_args!("{e}"));
            RFO_BAD_PARAMETERS
        }
    }
}

/// The observer in `storage` if an init succeeded there.
///
/// # Safety
/// `storage` holds a Slot<O> written by `init_in_place`, or its marker word is not MAGIC.
unsafe fn initialised<O, const N: usize>(storage: &mut Storage<N>) -> Option<&mut O> {
    let slot = storage.slot::<O>();
    (core::ptr::addr_of!((*slot).magic).read() == MAGIC).then(|| &mut (*slot).observer)
}

/// Marks `storage` as holding no observer (before an init's own checks).
fn forget<O, const N: usize>(storage: &mut Storage<N>) {
    // SAFETY: the marker word lies within the storage and is aligned (checked at compile time).
    unsafe { core::ptr::addr_of_mut!((*storage.slot::<O>()).magic).write(0) }
}

/// Writes `text` into the caller's buffer (cut to fit, terminated), if there is one.
///
/// # Safety
/// `message` is null or points to `message_len` writable bytes.
unsafe fn tell(message: *mut u8, message_len: usize, text: core::fmt::Arguments) {
    if !message.is_null() && message_len > 0 {
        let buf = core::slice::from_raw_parts_mut(message, message_len);
        let mut m = Message { buf, len: 0 };
        let _ = m.write_fmt(text);
        m.buf[m.len] = 0;
    }
}

/// The observer for `params` around the gain tables `tables` computed for them on the host
/// (flash): every check and the small parts are done here, the 17 kB of tables are not copied.
///
/// # Safety
/// As rfo_init; `tables` is null or points to an `rfo_tables` that lives as long as the observer
/// is used (a constant).
#[no_mangle]
pub unsafe extern "C" fn rfo_init_tables(
    storage: *mut RfoObserverFlash,
    params: *const Params,
    tables: *const RfoTables,
    message: *mut u8,
    message_len: usize,
) -> i32 {
    let (Some(storage), Some(params)) = (storage.as_mut(), params.as_ref()) else {
        return RFO_NULL_POINTER;
    };
    forget::<Observer<&'static Tables>, OBSERVER_FLASH_BYTES>(storage);
    let tables = match checked_tables(tables, params, message, message_len, |t: &RfoTables| {
        (t.magic == TABLES_MAGIC, t.params_hash, t.tables.all_finite())
    }) {
        Ok(t) => t,
        Err(code) => return code,
    };
    init_in_place(
        storage,
        Observer::empty_with(&tables.tables),
        |o| o.configure_around_tables(params),
        message,
        message_len,
    )
}

/// The tables at `tables` if they are aligned, carry their magic and the fingerprint of `params`
/// and are finite (`parts`: magic right, fingerprint, finite); else the refusal's code, its text
/// in `message`.
///
/// # Safety
/// `tables` is null or points to a `X` that lives as long as the observer is used; `message` as
/// in rfo_init.
unsafe fn checked_tables<X>(
    tables: *const X,
    params: &Params,
    message: *mut u8,
    message_len: usize,
    parts: impl FnOnce(&X) -> (bool, u64, bool),
) -> Result<&'static X, i32> {
    if tables.is_null() {
        return Err(RFO_NULL_POINTER);
    }
    if tables.align_offset(align_of::<X>()) != 0 {
        tell(message, message_len, format_args!("the tables are not aligned to {} bytes", align_of::<X>()));
        return Err(RFO_BAD_TABLES);
    }
    let tables: &'static X = &*tables;
    let (magic, hash, finite) = parts(tables);
    if !magic || hash != params.fingerprint() || !finite {
        tell(
            message,
            message_len,
            format_args!(
                "the tables are not those of these parameters (an rfo_tables made for their fingerprint {:#018x}: \
                 rerun the table tool with them)",
                params.fingerprint()
            ),
        );
        return Err(RFO_BAD_TABLES);
    }
    Ok(tables)
}

/// rfo_step for an observer with its tables in flash.
///
/// # Safety
/// As rfo_step, with an `rfo_observer_flash`.
#[no_mangle]
pub unsafe extern "C" fn rfo_step_tables(
    storage: *mut RfoObserverFlash,
    inputs: *const RfoInputs,
    outputs: *mut RfoOutputs,
) -> i32 {
    let (Some(storage), Some(u), Some(out)) = (storage.as_mut(), inputs.as_ref(), outputs.as_mut()) else {
        return RFO_NULL_POINTER;
    };
    match initialised::<Observer<&'static Tables>, OBSERVER_FLASH_BYTES>(storage) {
        Some(o) => step(o, u, out),
        None => RFO_NOT_INITIALISED,
    }
}

/// Bytes an observer with its tables in flash needs on this target.
#[no_mangle]
pub extern "C" fn rfo_observer_flash_size() -> u32 {
    size_of::<Slot<Observer<&'static Tables>>>() as u32
}

/// Bytes an f32 observer needs on this target.
#[no_mangle]
pub extern "C" fn rfo_observer_f32_size() -> u32 {
    size_of::<Slot<F32Observer>>() as u32
}

/// The f32 observer for `params` around `tables`, the f64 design's gain tables rounded to f32 on
/// the host (an `rfo_tables_f32`): every check and the small parts are designed here in f64 (a
/// few hundred thousand instructions on a single-precision FPU, once) and rounded.
///
/// # Safety
/// As rfo_init_tables, with an `rfo_observer_f32` and an `rfo_tables_f32`.
#[no_mangle]
pub unsafe extern "C" fn rfo_init_tables_f32(
    storage: *mut RfoObserverF32,
    params: *const Params,
    tables: *const RfoTablesF32,
    message: *mut u8,
    message_len: usize,
) -> i32 {
    let (Some(storage), Some(params)) = (storage.as_mut(), params.as_ref()) else {
        return RFO_NULL_POINTER;
    };
    forget::<F32Observer, OBSERVER_F32_BYTES>(storage);
    let tables = match checked_tables(tables, params, message, message_len, |t: &RfoTablesF32| {
        (t.magic == TABLES_F32_MAGIC, t.params_hash, t.tables.all_finite())
    }) {
        Ok(t) => t,
        Err(code) => return code,
    };
    init_in_place(
        storage,
        F32Observer::empty_with(&tables.tables),
        |o| o.configure_around_tables(params),
        message,
        message_len,
    )
}

/// The f32 paper's observer (`observer_model` 1, which has no gain tables) for `params`,
/// designed on the target in f64 and rounded (0.6 M instructions on a Cortex-M4F, once); the
/// extended observer is refused: its tables come from the host (rfo_init_tables_f32).
///
/// # Safety
/// As rfo_init, with an `rfo_observer_f32`.
#[no_mangle]
pub unsafe extern "C" fn rfo_init_f32(
    storage: *mut RfoObserverF32,
    params: *const Params,
    message: *mut u8,
    message_len: usize,
) -> i32 {
    let (Some(storage), Some(params)) = (storage.as_mut(), params.as_ref()) else {
        return RFO_NULL_POINTER;
    };
    /// Tables no paper's observer reads (zeros, in flash when rfo_init_f32 is linked).
    static NO_TABLES: single::two_mass::Tables = single::two_mass::Tables::ZEROS;
    init_in_place(storage, F32Observer::empty_with(&NO_TABLES), |o| o.configure_paper(params), message, message_len)
}

/// rfo_step of an f32 observer: inputs and outputs in f32.
///
/// # Safety
/// As rfo_step, with an `rfo_observer_f32`.
#[no_mangle]
pub unsafe extern "C" fn rfo_step_f32(
    storage: *mut RfoObserverF32,
    inputs: *const RfoInputsF32,
    outputs: *mut RfoOutputsF32,
) -> i32 {
    let (Some(storage), Some(u), Some(out)) = (storage.as_mut(), inputs.as_ref(), outputs.as_mut()) else {
        return RFO_NULL_POINTER;
    };
    let Some(o) = initialised::<F32Observer, OBSERVER_F32_BYTES>(storage) else {
        return RFO_NOT_INITIALISED;
    };
    let inputs = single::Inputs {
        t_em: u.t_em,
        t_sen: u.t_sen,
        phi_ro: u.phi_ro,
        omega_ro: u.omega_ro,
        phi_ro_base: u.phi_ro_base,
        vehicle: single::learn::Vehicle { v_x: u.v_x, a_y: u.a_y, omega_z: u.omega_z },
    };
    let (y, event) = o.step(&inputs);
    *out = RfoOutputsF32::from(&y);
    status(o.design.finite(&o.est), event.is_some())
}

/// The grip estimate's nominal parameters.
///
/// # Safety
/// `out` is null or points to an `rfo_grip_params`.
#[no_mangle]
pub unsafe extern "C" fn rfo_grip_params_nominal(out: *mut GripParams) -> i32 {
    match out.as_mut() {
        Some(p) => {
            *p = GripParams::NOMINAL;
            RFO_OK
        }
        None => RFO_NULL_POINTER,
    }
}

/// Bytes the grip estimate needs on this target (at most RFO_GRIP_BYTES).
#[no_mangle]
pub extern "C" fn rfo_grip_size() -> u32 {
    size_of::<Slot<GripEstimate>>() as u32
}

/// Designs the grip estimate into `storage` for the observer's sample period `t_s` (s) and
/// linkage ratio `i_li0` (rad/m, rfo_params' values); on refusal writes why into `message`.
///
/// # Safety
/// `storage` is null or points to an `rfo_grip`; `params` is null or points to an
/// `rfo_grip_params`; `message` is null or points to `message_len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn rfo_grip_init(
    storage: *mut RfoGrip,
    params: *const GripParams,
    t_s: f64,
    i_li0: f64,
    message: *mut u8,
    message_len: usize,
) -> i32 {
    let (Some(storage), Some(params)) = (storage.as_mut(), params.as_ref()) else {
        return RFO_NULL_POINTER;
    };
    init_grip(storage, params, t_s, i_li0, message, message_len, |design| GripEstimate {
        state: GripState::new(&design),
        design,
    })
}

/// A grip estimate of either precision designed into `storage` (the f64 design, `from` makes
/// the stored estimate of it), i_li0 checked first; the storage holds none until it succeeds.
///
/// # Safety
/// `message` is null or points to `message_len` writable bytes.
unsafe fn init_grip<O: Default, const N: usize>(
    storage: &mut Storage<N>,
    params: &GripParams,
    t_s: f64,
    i_li0: f64,
    message: *mut u8,
    message_len: usize,
    from: impl FnOnce(Grip) -> O,
) -> i32 {
    forget::<O, N>(storage);
    if !(i_li0 > 0.0 && i_li0.is_finite()) {
        // A fixed text: core's float formatting would cost an ECU about 20 kB of flash.
        tell(
            message,
            message_len,
            format_args!("i_li0 (rad/m, rfo_params' linkage ratio) must be positive and finite"),
        );
        return RFO_BAD_PARAMETERS;
    }
    init_in_place(
        storage,
        O::default(),
        |g| {
            *g = from(rfo_core::design::grip(params, t_s, i_li0)?);
            Ok(())
        },
        message,
        message_len,
    )
}

/// The grip step's inputs of either precision from the observer's outputs `e` and inputs `u`.
macro_rules! grip_inputs {
    ($t:path, $e:expr, $u:expr) => {{
        let (e, u) = ($e, $u);
        $t {
            f_r: e.f_r_est,
            x_r: e.x_r_est,
            v_r: e.v_r_est,
            valid: e.estimate_valid != 0,
            v_x: u.v_x,
            a_y: u.a_y,
            omega_z: u.omega_z,
        }
    }};
}

/// One sample of the grip estimate, after rfo_step: it reads that sample's estimate (`f_r_est`,
/// `x_r_est`, `estimate_valid` of `estimate`) and bus signals (`v_x`, `a_y`, `omega_z` of
/// `inputs`).
///
/// # Safety
/// `storage` is null or points to an `rfo_grip` (initialised by rfo_grip_init or not); the
/// others are null or point to their structs.
#[no_mangle]
pub unsafe extern "C" fn rfo_grip_step(
    storage: *mut RfoGrip,
    estimate: *const RfoOutputs,
    inputs: *const RfoInputs,
    outputs: *mut RfoGripOutputs,
) -> i32 {
    let (Some(storage), Some(e), Some(u), Some(out)) =
        (storage.as_mut(), estimate.as_ref(), inputs.as_ref(), outputs.as_mut())
    else {
        return RFO_NULL_POINTER;
    };
    let Some(g) = initialised::<GripEstimate, GRIP_BYTES>(storage) else {
        return RFO_NOT_INITIALISED;
    };
    grip::step(&g.design, &mut g.state, &grip_inputs!(GripInputs, e, u));
    *out = grip_outputs!(RfoGripOutputs, &g.state);
    RFO_OK
}

/// Bytes the f32 grip estimate needs on this target (at most RFO_GRIP_F32_BYTES).
#[no_mangle]
pub extern "C" fn rfo_grip_f32_size() -> u32 {
    size_of::<Slot<GripEstimateF32>>() as u32
}

/// rfo_grip_init for the f32 grip estimate: designed in f64 (once) and rounded to f32, the way
/// the f32 observer's small parts are.
///
/// # Safety
/// As rfo_grip_init, with an `rfo_grip_f32`.
#[no_mangle]
pub unsafe extern "C" fn rfo_grip_init_f32(
    storage: *mut RfoGripF32,
    params: *const GripParams,
    t_s: f64,
    i_li0: f64,
    message: *mut u8,
    message_len: usize,
) -> i32 {
    let (Some(storage), Some(params)) = (storage.as_mut(), params.as_ref()) else {
        return RFO_NULL_POINTER;
    };
    init_grip(storage, params, t_s, i_li0, message, message_len, |wide| {
        let design: single::grip::Grip = wide.to_precision();
        GripEstimateF32 { state: single::grip::GripState::new(&design), design }
    })
}

/// rfo_grip_step of the f32 grip estimate, after rfo_step_f32 on its outputs and inputs.
///
/// # Safety
/// As rfo_grip_step, with an `rfo_grip_f32` and the f32 structs.
#[no_mangle]
pub unsafe extern "C" fn rfo_grip_step_f32(
    storage: *mut RfoGripF32,
    estimate: *const RfoOutputsF32,
    inputs: *const RfoInputsF32,
    outputs: *mut RfoGripOutputsF32,
) -> i32 {
    let (Some(storage), Some(e), Some(u), Some(out)) =
        (storage.as_mut(), estimate.as_ref(), inputs.as_ref(), outputs.as_mut())
    else {
        return RFO_NULL_POINTER;
    };
    let Some(g) = initialised::<GripEstimateF32, GRIP_F32_BYTES>(storage) else {
        return RFO_NOT_INITIALISED;
    };
    single::grip::step(&g.design, &mut g.state, &grip_inputs!(single::grip::GripInputs, e, u));
    *out = grip_outputs!(RfoGripOutputsF32, &g.state);
    RFO_OK
}

/// rfo_step's return code: not finite, an event, or done.
fn status(finite: bool, event: bool) -> i32 {
    if !finite {
        RFO_NOT_FINITE
    } else if event {
        RFO_EVENT
    } else {
        RFO_OK
    }
}

/// One sample period: the checks, the filter, the outputs.
///
/// # Safety
/// `storage` is null or points to an `rfo_observer` (initialised by rfo_init or not); `inputs`
/// and `outputs` are null or point to their structs.
#[no_mangle]
pub unsafe extern "C" fn rfo_step(
    storage: *mut RfoObserver,
    inputs: *const RfoInputs,
    outputs: *mut RfoOutputs,
) -> i32 {
    let (Some(storage), Some(u), Some(out)) = (storage.as_mut(), inputs.as_ref(), outputs.as_mut()) else {
        return RFO_NULL_POINTER;
    };
    match initialised::<Observer, OBSERVER_BYTES>(storage) {
        Some(o) => step(o, u, out),
        None => RFO_NOT_INITIALISED,
    }
}

/// One sample of either kind of observer.
fn step<T: Borrow<Tables>>(o: &mut Observer<T>, u: &RfoInputs, out: &mut RfoOutputs) -> i32 {
    let inputs = Inputs {
        t_em: u.t_em,
        t_sen: u.t_sen,
        phi_ro: u.phi_ro,
        omega_ro: u.omega_ro,
        phi_ro_base: 0.0,
        vehicle: Vehicle { v_x: u.v_x, a_y: u.a_y, omega_z: u.omega_z },
    };
    let (y, event) = o.step(&inputs);
    *out = RfoOutputs::from(&y);
    status(o.design.finite(&o.est), event.is_some())
}

/// The C declarations of this module, for `include/rfo.h` (written and held current by a test).
#[cfg(test)]
pub mod header {
    use super::*;
    use core::mem::offset_of;
    use rfo_core::P;
    use std::string::String;

    /// (C name, Rust offset, unit and meaning) of each field of an rfo_inputs type, in the C order.
    macro_rules! inputs {
        ($t:ty) => {
            [
                ("T_em", offset_of!($t, t_em), "N.m: motor torque the ECU commands"),
                ("T_sen", offset_of!($t, t_sen), "N.m: torque sensor"),
                ("phi_ro", offset_of!($t, phi_ro), "rad: rotor angle"),
                ("omega_ro", offset_of!($t, omega_ro), "rad/s: rotor speed"),
                ("v_x", offset_of!($t, v_x), "m/s: vehicle speed (0: no vehicle signals)"),
                ("a_y", offset_of!($t, a_y), "m/s^2: lateral acceleration"),
                ("omega_z", offset_of!($t, omega_z), "rad/s: yaw rate"),
            ]
        };
    }

    /// The same for an rfo_outputs type (its two integers follow).
    macro_rules! outputs {
        ($t:ty) => {
            [
                ("F_r_est", offset_of!($t, f_r_est), "N: the rack force estimate"),
                ("phi_ro_est", offset_of!($t, phi_ro_est), "rad"),
                ("omega_ro_est", offset_of!($t, omega_ro_est), "rad/s"),
                ("T_f_est", offset_of!($t, t_f_est), "N.m: friction removed, at the rotor"),
                ("x_r_est", offset_of!($t, x_r_est), "m"),
                ("v_r_est", offset_of!($t, v_r_est), "m/s"),
                ("F_f_est", offset_of!($t, f_f_est), "N: rack friction"),
                (
                    "learned[8]",
                    offset_of!($t, learned),
                    "friction_scale, load_k_x, load_k_x3, load_k_ay, load_k_yaw, load_b, load_k_r, inertia_scale",
                ),
                ("F_r_load", offset_of!($t, f_r_load), "N: the load model's prediction"),
                ("learn_updates", offset_of!($t, learn_updates), "samples learned from"),
                ("load_share", offset_of!($t, load_share), "1: the vehicle path's share"),
                ("learn_confidence", offset_of!($t, learn_confidence), "1"),
                (
                    "mode_frequency",
                    offset_of!($t, mode_frequency),
                    "Hz: the gear's mode the estimate is notched at (0: off)",
                ),
                (
                    "stiffness_scale",
                    offset_of!($t, stiffness_scale),
                    "1: the screw's and belt's stiffness in use / the model's",
                ),
                (
                    "friction_scale_sd",
                    offset_of!($t, friction_scale_sd),
                    "1: the learned friction scale's standard deviation",
                ),
                ("nis", offset_of!($t, nis), "1: normalised innovation squared"),
            ]
        };
    }

    const FLAGS: [(&str, &str, &str); 2] = [
        ("uint32_t", "estimate_valid", "1 while the checks trust the estimate"),
        ("uint32_t", "fault_code", "the checks that fired in the current episode (bits)"),
    ];

    fn fields(out: &mut String, name: &str, ty: &str, list: &[(&str, usize, &str)], tail: &[(&str, &str, &str)]) {
        let _ = writeln!(out, "typedef struct {name} {{");
        let mut offset = 0;
        let size = if ty == "double" { 8 } else { 4 };
        for (field, at, doc) in list {
            assert_eq!(*at, offset, "{name}.{field}: the C order is not the Rust order");
            let _ = writeln!(out, "    {ty} {field}; /* {doc} */");
            // An array "name[n]": n elements.
            let elements = field.split_once('[').map_or(1, |(_, n)| n.trim_end_matches(']').parse().unwrap());
            offset += elements * size;
        }
        for (t, field, doc) in tail {
            let _ = writeln!(out, "    {t} {field}; /* {doc} */");
        }
        let _ = writeln!(out, "}} {name};\n");
    }

    pub fn text() -> String {
        let mut h = String::new();
        h.push_str(
            "/* rfo.h: the C API of the rack force observer core (rfo-core) for ECU integrators.\n \
             * Generated from rfo-ecu/src/capi.rs by its tests (RFO_WRITE_HEADER=1 cargo test -p rfo-ecu\n \
             * rewrites it; the test fails when it differs). Units SI; see docs/ecu.md.\n \
             *\n \
             * Use: static rfo_observer obs; rfo_params p; rfo_params_nominal(&p); adjust p;\n \
             * rfo_init(&obs, &p, msg, sizeof msg); then every T_s: rfo_step(&obs, &in, &out).\n \
             * No allocation; every function refuses null pointers (RFO_NULL_POINTER) and\n \
             * rfo_step an observer never initialised (RFO_NOT_INITIALISED). */\n\
             #ifndef RFO_H\n#define RFO_H\n\n#include <stddef.h>\n#include <stdint.h>\n\n\
             #ifdef __cplusplus\nextern \"C\" {\n#endif\n\n",
        );
        let _ = writeln!(h, "/* Bytes of an observer's storage (rfo_observer_size() tells what this target uses). */");
        let _ = writeln!(h, "#define RFO_OBSERVER_BYTES {OBSERVER_BYTES}");
        let _ = writeln!(h, "/* Bytes of an observer whose gain tables are a constant in flash (rfo_init_tables). */");
        let _ = writeln!(h, "#define RFO_OBSERVER_FLASH_BYTES {OBSERVER_FLASH_BYTES}");
        let _ = writeln!(h, "/* Doubles of the extended observer's gain tables; their magic. */");
        let _ = writeln!(h, "#define RFO_TABLE_WORDS {}", Tables::WORDS);
        let _ = writeln!(h, "#define RFO_TABLES_MAGIC 0x{TABLES_MAGIC:016x}ull");
        let _ = writeln!(h, "/* Bytes of an f32 observer (its gain tables in flash, floats); its tables' magic. */");
        let _ = writeln!(h, "#define RFO_OBSERVER_F32_BYTES {OBSERVER_F32_BYTES}");
        let _ = writeln!(h, "#define RFO_TABLES_F32_MAGIC 0x{TABLES_F32_MAGIC:016x}ull");
        let _ =
            writeln!(h, "/* Bytes of the grip estimate's storage (rfo_grip_size() tells what this target uses). */");
        let _ = writeln!(h, "#define RFO_GRIP_BYTES {GRIP_BYTES}");
        let _ = writeln!(h, "/* Bytes of the f32 grip estimate's storage (rfo_grip_f32_size()). */");
        let _ = writeln!(h, "#define RFO_GRIP_F32_BYTES {GRIP_F32_BYTES}\n");
        for (name, value, doc) in [
            ("RFO_OK", RFO_OK, "done"),
            ("RFO_EVENT", RFO_EVENT, "rfo_step: a fault episode began or ended at this sample"),
            ("RFO_NULL_POINTER", RFO_NULL_POINTER, "a pointer argument is null"),
            ("RFO_NOT_INITIALISED", RFO_NOT_INITIALISED, "rfo_step before a successful rfo_init"),
            ("RFO_BAD_PARAMETERS", RFO_BAD_PARAMETERS, "rfo_init refused the parameters (see its message)"),
            ("RFO_NOT_FINITE", RFO_NOT_FINITE, "rfo_step: the estimate is no longer finite; re-initialise"),
            ("RFO_BAD_TABLES", RFO_BAD_TABLES, "rfo_init_tables: not the tables of these parameters"),
        ] {
            let _ = writeln!(h, "#define {name} ({value}) /* {doc} */");
        }
        h.push('\n');
        let _ = writeln!(h, "/* The parameters: the RackForceObserver FMU's, same names, units and nominal values. */");
        let _ = writeln!(h, "typedef struct rfo_params {{");
        // Params is repr(C) of f64 in P::ALL's order (rfo-core's test checks its size).
        for &p in P::ALL {
            let unit = if p.unit().is_empty() { "0 or 1, or a count" } else { p.unit() };
            let _ = writeln!(h, "    double {}; /* {} */", p.name(), unit);
        }
        let _ = writeln!(h, "}} rfo_params;\n");
        let _ = writeln!(h, "/* The grip estimate's parameters: the FMU's, same names, units and nominal values. */");
        let _ = writeln!(h, "typedef struct rfo_grip_params {{");
        // GripParams is repr(C) of f64 in G::ALL's order.
        for &p in rfo_core::G::ALL {
            let unit = if p.unit().is_empty() { "0 or 1" } else { p.unit() };
            let _ = writeln!(h, "    double {}; /* {} */", p.name(), unit);
        }
        let _ = writeln!(h, "}} rfo_grip_params;\n");
        assert_eq!(size_of::<GripParams>(), 8 * rfo_core::G::ALL.len());
        fields(&mut h, "rfo_inputs", "double", &inputs!(RfoInputs), &[]);
        fields(&mut h, "rfo_outputs", "double", &outputs!(RfoOutputs), &FLAGS);
        assert_eq!(offset_of!(RfoOutputs, estimate_valid), 8 * (outputs!(RfoOutputs).len() + K - 1));
        h.push_str("/* The f32 observer's signals (rfo_init_tables_f32): the same fields in float. */\n");
        fields(
            &mut h,
            "rfo_inputs_f32",
            "float",
            &inputs!(RfoInputsF32),
            &[("float", "phi_ro_base", "rad: the angle's coarse part (2 pi turns); the angle is phi_ro_base + phi_ro")],
        );
        assert_eq!(offset_of!(RfoInputsF32, phi_ro_base), 4 * 7);
        fields(&mut h, "rfo_outputs_f32", "float", &outputs!(RfoOutputsF32), &FLAGS);
        assert_eq!(offset_of!(RfoOutputsF32, estimate_valid), 4 * (outputs!(RfoOutputsF32).len() + K - 1));
        macro_rules! grip_fields {
            ($t:ty) => {
                [
                    ("grip_utilisation", offset_of!($t, grip_utilisation), "1: the front axle's friction utilisation"),
                    ("mu_est", offset_of!($t, mu_est), "1: the road's friction coefficient estimate"),
                    ("grip_confidence", offset_of!($t, grip_confidence), "1: how far mu is observable now"),
                    ("f_yf_est", offset_of!($t, f_yf_est), "N: the front axle's lateral force"),
                    ("trail_est", offset_of!($t, trail_est), "m: the total trail read"),
                    ("trail_scale", offset_of!($t, trail_scale), "1: the trail level learned"),
                    ("trail_peak", offset_of!($t, trail_peak), "1: the tyre's trail ratio at its force's peak"),
                ]
            };
        }
        fields(&mut h, "rfo_grip_outputs", "double", &grip_fields!(RfoGripOutputs), &[]);
        h.push_str("/* The f32 grip estimate's outputs (rfo_grip_step_f32): the same fields in float. */\n");
        fields(&mut h, "rfo_grip_outputs_f32", "float", &grip_fields!(RfoGripOutputsF32), &[]);
        h.push_str("/* An observer's storage, owned by the caller (static RAM on an ECU). */\n");
        h.push_str("typedef struct rfo_observer {\n    uint64_t words[RFO_OBSERVER_BYTES / 8];\n} rfo_observer;\n\n");
        h.push_str("/* An observer whose gain tables are a constant (rfo_init_tables), owned by the caller. */\n");
        h.push_str("typedef struct rfo_observer_flash {\n    uint64_t words[RFO_OBSERVER_FLASH_BYTES / 8];\n} rfo_observer_flash;\n\n");
        h.push_str(
            "/* The extended observer's gain tables for one parameter set, computed on the host\n \
             * (cargo run -p rfo-ecu --example tables, which writes them as a C constant) and kept\n \
             * in flash; params_hash is the parameters' fingerprint, checked by rfo_init_tables. */\n",
        );
        h.push_str(
            "typedef struct rfo_tables {\n    uint64_t magic;\n    uint64_t params_hash;\n    \
             double words[RFO_TABLE_WORDS];\n} rfo_tables;\n\n",
        );
        h.push_str("/* An f32 observer's storage, owned by the caller. */\n");
        h.push_str("typedef struct rfo_observer_f32 {\n    uint64_t words[RFO_OBSERVER_F32_BYTES / 8];\n} rfo_observer_f32;\n\n");
        h.push_str(
            "/* The same tables rounded to float (the tables tool with --f32), for rfo_init_tables_f32. */\n\
             typedef struct rfo_tables_f32 {\n    uint64_t magic;\n    uint64_t params_hash;\n    \
             float words[RFO_TABLE_WORDS];\n} rfo_tables_f32;\n\n",
        );
        h.push_str(
            "int32_t rfo_params_nominal(rfo_params *out);\n\
             uint32_t rfo_observer_size(void);\n\
             int32_t rfo_init(rfo_observer *storage, const rfo_params *params, char *message, size_t message_len);\n\
             int32_t rfo_step(rfo_observer *storage, const rfo_inputs *inputs, rfo_outputs *outputs);\n\n\
             /* The same with the gain tables in flash: a few kB of RAM per observer, no design code. */\n\
             uint32_t rfo_observer_flash_size(void);\n\
             int32_t rfo_init_tables(rfo_observer_flash *storage, const rfo_params *params, const rfo_tables *tables,\n\
             \x20                       char *message, size_t message_len);\n\
             int32_t rfo_step_tables(rfo_observer_flash *storage, const rfo_inputs *inputs, rfo_outputs *outputs);\n\n\
             /* The step in f32 (a single-precision FPU), on the f64 design rounded: tables in flash. */\n\
             uint32_t rfo_observer_f32_size(void);\n\
             /* The paper's observer (observer_model 1, no tables) in f32, designed on the target. */\n\
             int32_t rfo_init_f32(rfo_observer_f32 *storage, const rfo_params *params, char *message, size_t message_len);\n\
             int32_t rfo_init_tables_f32(rfo_observer_f32 *storage, const rfo_params *params, const rfo_tables_f32 *tables,\n\
             \x20                           char *message, size_t message_len);\n\
             int32_t rfo_step_f32(rfo_observer_f32 *storage, const rfo_inputs_f32 *inputs, rfo_outputs_f32 *outputs);\n\n\
             /* The grip estimate (docs/grip.md): after each rfo_step, on its outputs and inputs. */\n\
             typedef struct rfo_grip {\n    uint64_t words[RFO_GRIP_BYTES / 8];\n} rfo_grip;\n\n\
             int32_t rfo_grip_params_nominal(rfo_grip_params *out);\n\
             uint32_t rfo_grip_size(void);\n\
             int32_t rfo_grip_init(rfo_grip *storage, const rfo_grip_params *params, double t_s, double i_li0, char *message,\n\
             \x20                     size_t message_len);\n\
             int32_t rfo_grip_step(rfo_grip *storage, const rfo_outputs *estimate, const rfo_inputs *inputs,\n\
             \x20                     rfo_grip_outputs *outputs);\n\n\
             /* The grip estimate in f32 (beside rfo_step_f32): designed in f64 at init and rounded. */\n\
             typedef struct rfo_grip_f32 {\n    uint64_t words[RFO_GRIP_F32_BYTES / 8];\n} rfo_grip_f32;\n\n\
             uint32_t rfo_grip_f32_size(void);\n\
             int32_t rfo_grip_init_f32(rfo_grip_f32 *storage, const rfo_grip_params *params, double t_s, double i_li0,\n\
             \x20                         char *message, size_t message_len);\n\
             int32_t rfo_grip_step_f32(rfo_grip_f32 *storage, const rfo_outputs_f32 *estimate, const rfo_inputs_f32 *inputs,\n\
             \x20                         rfo_grip_outputs_f32 *outputs);\n\n\
             #ifdef __cplusplus\n}\n#endif\n\n#endif /* RFO_H */\n",
        );
        h
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn the_header_is_current() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("include").join("rfo.h");
        let text = header::text();
        if std::env::var_os("RFO_WRITE_HEADER").is_some() {
            std::fs::write(&path, &text).unwrap();
        }
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(on_disk == text, "include/rfo.h is stale: RFO_WRITE_HEADER=1 cargo test -p rfo-ecu");
    }

    fn nominal_observer() -> Box<RfoObserver> {
        let mut storage = Box::new(RfoObserver::UNINIT);
        let mut p = Params::NOMINAL;
        assert_eq!(unsafe { rfo_params_nominal(&mut p) }, RFO_OK);
        assert_eq!(unsafe { rfo_init(&mut *storage, &p, core::ptr::null_mut(), 0) }, RFO_OK);
        storage
    }

    #[test]
    fn the_grip_estimate_through_the_api_is_the_cores_and_refuses_what_it_must() {
        // A corner at 20 m/s on the observer's outputs: rfo_grip_step gives the core's grip
        // step bit for bit; null pointers, a storage never initialised and a bad parameter are
        // refused (the last with its name).
        let mut storage = Box::new(RfoGrip::UNINIT);
        let mut p = GripParams::NOMINAL;
        let mut out = RfoGripOutputs::default();
        let (estimate, inputs) = (RfoOutputs::default(), RfoInputs::default());
        unsafe {
            assert_eq!(rfo_grip_step(&mut *storage, &estimate, &inputs, &mut out), RFO_NOT_INITIALISED);
            assert_eq!(rfo_grip_params_nominal(core::ptr::null_mut()), RFO_NULL_POINTER);
            assert_eq!(rfo_grip_params_nominal(&mut p), RFO_OK);
            assert_eq!(rfo_grip_init(core::ptr::null_mut(), &p, 1e-3, 8.6, core::ptr::null_mut(), 0), RFO_NULL_POINTER);
            let mut message = [0u8; 120];
            let mut bad = p;
            bad.grip_filter = 1e-4;
            let code = rfo_grip_init(&mut *storage, &bad, 1e-3, 8.6, message.as_mut_ptr(), message.len());
            assert_eq!(code, RFO_BAD_PARAMETERS);
            let text = std::str::from_utf8(&message[..message.iter().position(|&b| b == 0).unwrap()]).unwrap();
            assert!(text.contains("grip_filter"), "{text}");
            assert_eq!(rfo_grip_step(&mut *storage, &estimate, &inputs, &mut out), RFO_NOT_INITIALISED);
            assert_eq!(rfo_grip_init(&mut *storage, &p, 1e-3, 8.6, core::ptr::null_mut(), 0), RFO_OK);
            assert_eq!(rfo_grip_step(&mut *storage, core::ptr::null(), &inputs, &mut out), RFO_NULL_POINTER);
        }
        assert!(rfo_grip_size() as usize <= GRIP_BYTES);
        let g = rfo_core::design::grip(&p, 1e-3, 8.6).unwrap();
        let mut core_state = GripState::new(&g);
        for k in 0..3000 {
            let t = k as f64 * 1e-3;
            let a_y = 5.0 * (t / 3.0).min(1.0);
            let estimate = RfoOutputs {
                f_r_est: 240.0 * a_y,
                x_r_est: 0.002 * a_y,
                v_r_est: 0.002 * a_y.min(5.0 - a_y),
                estimate_valid: 1,
                ..Default::default()
            };
            let inputs = RfoInputs { v_x: 20.0, a_y, omega_z: a_y / 20.0, ..Default::default() };
            assert_eq!(unsafe { rfo_grip_step(&mut *storage, &estimate, &inputs, &mut out) }, RFO_OK);
            let seen = GripInputs {
                f_r: estimate.f_r_est,
                x_r: estimate.x_r_est,
                v_r: estimate.v_r_est,
                valid: true,
                v_x: 20.0,
                a_y,
                omega_z: a_y / 20.0,
            };
            grip::step(&g, &mut core_state, &seen);
            assert_eq!(out.grip_utilisation.to_bits(), core_state.utilisation.to_bits(), "sample {k}");
            assert_eq!(out.mu_est.to_bits(), core_state.mu.to_bits(), "sample {k}");
            assert_eq!(out.trail_scale.to_bits(), core_state.trail_scale.to_bits(), "sample {k}");
            assert_eq!(out.trail_peak.to_bits(), core_state.trail_peak.to_bits(), "sample {k}");
        }
        assert!(out.grip_utilisation > 0.1 && out.f_yf_est > 1000.0, "{out:?}");
    }

    #[test]
    fn the_f32_grip_estimate_through_the_api_is_the_cores_f32_step_and_refuses_what_it_must() {
        // The same corner in f32: rfo_grip_step_f32 gives the core's f32 grip step on the f64
        // design rounded, bit for bit, and stays within 1e-3 (utilisation) and 2e-3 (mu, 1.5 here)
        // of the f64 API's on these inputs (rfo-core/tests/precision.rs holds a physical corner);
        // null pointers, a storage never initialised and a bad parameter are refused.
        let p = GripParams::NOMINAL;
        let mut storage = Box::new(RfoGripF32::UNINIT);
        let mut out = RfoGripOutputsF32::default();
        let (estimate, inputs) = (RfoOutputsF32::default(), RfoInputsF32::default());
        unsafe {
            assert_eq!(rfo_grip_step_f32(&mut *storage, &estimate, &inputs, &mut out), RFO_NOT_INITIALISED);
            assert_eq!(
                rfo_grip_init_f32(core::ptr::null_mut(), &p, 1e-3, 8.6, core::ptr::null_mut(), 0),
                RFO_NULL_POINTER
            );
            let mut message = [0u8; 120];
            let mut bad = p;
            bad.grip_filter = 1e-4;
            let code = rfo_grip_init_f32(&mut *storage, &bad, 1e-3, 8.6, message.as_mut_ptr(), message.len());
            assert_eq!(code, RFO_BAD_PARAMETERS);
            let text = std::ffi::CStr::from_bytes_until_nul(&message).unwrap().to_str().unwrap();
            assert!(text.contains("grip_filter"), "{text}");
            assert_eq!(rfo_grip_init_f32(&mut *storage, &p, 1e-3, -1.0, core::ptr::null_mut(), 0), RFO_BAD_PARAMETERS);
            assert_eq!(rfo_grip_step_f32(&mut *storage, &estimate, &inputs, &mut out), RFO_NOT_INITIALISED);
            assert_eq!(rfo_grip_init_f32(&mut *storage, &p, 1e-3, 8.6, core::ptr::null_mut(), 0), RFO_OK);
            assert_eq!(rfo_grip_step_f32(&mut *storage, &estimate, core::ptr::null(), &mut out), RFO_NULL_POINTER);
        }
        assert!(rfo_grip_f32_size() as usize <= GRIP_F32_BYTES && rfo_grip_f32_size() < rfo_grip_size());
        let mut wide = Box::new(RfoGrip::UNINIT);
        assert_eq!(unsafe { rfo_grip_init(&mut *wide, &p, 1e-3, 8.6, core::ptr::null_mut(), 0) }, RFO_OK);
        let g: single::grip::Grip = rfo_core::design::grip(&p, 1e-3, 8.6).unwrap().to_precision();
        let mut core_state = single::grip::GripState::new(&g);
        let mut out64 = RfoGripOutputs::default();
        let mut worst = [0.0f64; 2];
        for k in 0..4000 {
            let a_y = 8.0 * (k as f64 * 1e-3 / 3.0).min(1.0);
            let (f_r, x_r, v_r) = (240.0 * a_y, 0.002 * a_y, 0.002 * a_y.min(8.0 - a_y));
            let estimate = RfoOutputsF32 {
                f_r_est: f_r as f32,
                x_r_est: x_r as f32,
                v_r_est: v_r as f32,
                estimate_valid: 1,
                ..Default::default()
            };
            let inputs =
                RfoInputsF32 { v_x: 20.0, a_y: a_y as f32, omega_z: (a_y / 20.0) as f32, ..Default::default() };
            assert_eq!(unsafe { rfo_grip_step_f32(&mut *storage, &estimate, &inputs, &mut out) }, RFO_OK);
            let seen = single::grip::GripInputs {
                f_r: estimate.f_r_est,
                x_r: estimate.x_r_est,
                v_r: estimate.v_r_est,
                valid: true,
                v_x: inputs.v_x,
                a_y: inputs.a_y,
                omega_z: inputs.omega_z,
            };
            single::grip::step(&g, &mut core_state, &seen);
            assert_eq!(out.grip_utilisation.to_bits(), core_state.utilisation.to_bits(), "sample {k}");
            assert_eq!(out.mu_est.to_bits(), core_state.mu.to_bits(), "sample {k}");
            assert_eq!(out.trail_peak.to_bits(), core_state.trail_peak.to_bits(), "sample {k}");
            let estimate =
                RfoOutputs { f_r_est: f_r, x_r_est: x_r, v_r_est: v_r, estimate_valid: 1, ..Default::default() };
            let inputs = RfoInputs { v_x: 20.0, a_y, omega_z: a_y / 20.0, ..Default::default() };
            assert_eq!(unsafe { rfo_grip_step(&mut *wide, &estimate, &inputs, &mut out64) }, RFO_OK);
            worst[0] = worst[0].max((out.grip_utilisation as f64 - out64.grip_utilisation).abs());
            worst[1] = worst[1].max((out.mu_est as f64 - out64.mu_est).abs());
        }
        assert!(out.grip_utilisation > 0.3 && out.f_yf_est > 1000.0, "{out:?}");
        assert!(worst[0] < 1e-3 && worst[1] < 2e-3, "f32 against f64: {worst:?}");
    }

    #[test]
    fn the_api_refuses_null_pointers_uninitialised_storage_and_bad_parameters_with_a_message() {
        let mut storage = Box::new(RfoObserver::UNINIT);
        let (mut out, inputs) = (RfoOutputs::default(), RfoInputs::default());
        unsafe {
            assert_eq!(rfo_params_nominal(core::ptr::null_mut()), RFO_NULL_POINTER);
            assert_eq!(rfo_init(core::ptr::null_mut(), &Params::NOMINAL, core::ptr::null_mut(), 0), RFO_NULL_POINTER);
            assert_eq!(rfo_step(&mut *storage, &inputs, &mut out), RFO_NOT_INITIALISED);
            assert_eq!(rfo_step(&mut *storage, core::ptr::null(), &mut out), RFO_NULL_POINTER);
            let mut p = Params::NOMINAL;
            p.T_s = -1.0;
            let mut message = [0u8; 20];
            assert_eq!(rfo_init(&mut *storage, &p, message.as_mut_ptr(), message.len()), RFO_BAD_PARAMETERS);
            let text = std::ffi::CStr::from_bytes_until_nul(&message).unwrap().to_str().unwrap();
            assert_eq!(text, "parameter T_s = -1 "); // "... must be positive", cut to the buffer
                                                     // A refused init leaves the storage not initialised, even after a good one.
            let mut good = nominal_observer();
            assert_eq!(rfo_init(&mut *good, &p, core::ptr::null_mut(), 0), RFO_BAD_PARAMETERS);
            assert_eq!(rfo_step(&mut *good, &inputs, &mut out), RFO_NOT_INITIALISED);
        }
        assert!(rfo_observer_size() as usize <= OBSERVER_BYTES);
    }

    fn tables_of(p: &Params) -> Box<RfoTables> {
        let design = rfo_core::Design::new(p).unwrap();
        let t = design.extended().unwrap().tables;
        Box::new(RfoTables { magic: TABLES_MAGIC, params_hash: p.fingerprint(), tables: t })
    }

    #[test]
    fn the_outputs_bytes_are_their_memory() {
        let y = RfoOutputs {
            f_r_est: 1.5,
            learned: [2.0; K],
            nis: -3.0,
            estimate_valid: 1,
            fault_code: 7,
            ..Default::default()
        };
        // SAFETY (test): RfoOutputs is repr(C) plain data without padding (its size is its fields').
        let memory =
            unsafe { core::slice::from_raw_parts((&y as *const RfoOutputs).cast::<u8>(), size_of::<RfoOutputs>()) };
        assert_eq!(&y.le_bytes()[..], memory);
    }

    #[test]
    fn the_tables_in_memory_are_their_words_in_order() {
        let t = tables_of(&Params::NOMINAL);
        // SAFETY (test): Tables is repr(C) of f64 arrays only, size checked at compile time.
        let memory = unsafe { core::slice::from_raw_parts((&t.tables as *const Tables).cast::<f64>(), Tables::WORDS) };
        let words: Vec<f64> = t.tables.words().collect();
        assert_eq!(words.len(), Tables::WORDS);
        assert!(memory.iter().zip(&words).all(|(a, b)| a.to_bits() == b.to_bits()));
    }

    #[test]
    fn tables_in_flash_step_what_the_designed_observer_steps_and_other_tables_are_refused() {
        let tables: &'static RfoTables = Box::leak(tables_of(&Params::NOMINAL));
        let mut flash = Box::new(RfoObserverFlash::UNINIT);
        let mut message = [0u8; 200];
        unsafe {
            let mut other = Params::NOMINAL;
            other.F_c_r *= 1.1;
            assert_eq!(
                rfo_init_tables(&mut *flash, &other, tables, message.as_mut_ptr(), message.len()),
                RFO_BAD_TABLES
            );
            let text = std::ffi::CStr::from_bytes_until_nul(&message).unwrap().to_str().unwrap();
            assert!(text.starts_with("the tables are not those of these parameters"), "{text}");
            assert_eq!(
                rfo_step_tables(&mut *flash, &RfoInputs::default(), &mut RfoOutputs::default()),
                RFO_NOT_INITIALISED
            );
            let misaligned = (tables as *const RfoTables).cast::<u8>().add(4).cast::<RfoTables>();
            assert_eq!(
                rfo_init_tables(&mut *flash, &Params::NOMINAL, misaligned, core::ptr::null_mut(), 0),
                RFO_BAD_TABLES
            );
            assert_eq!(
                rfo_init_tables(&mut *flash, &Params::NOMINAL, core::ptr::null(), core::ptr::null_mut(), 0),
                RFO_NULL_POINTER
            );
            assert_eq!(rfo_init_tables(&mut *flash, &Params::NOMINAL, tables, core::ptr::null_mut(), 0), RFO_OK);
        }
        assert!(rfo_observer_flash_size() as usize <= OBSERVER_FLASH_BYTES);
        assert!(rfo_observer_flash_size() < rfo_observer_size() / 3);
        let mut designed = nominal_observer();
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            let u = RfoInputs {
                t_em: 0.3 * (9.0 * t).sin(),
                t_sen: 1.5 * (3.0 * t).cos(),
                phi_ro: -30.0 / 7.0 * (7.0 * t).cos(),
                omega_ro: 30.0 * (7.0 * t).sin(),
                v_x: 20.0,
                a_y: 2.0 * (7.0 * t).sin(),
                omega_z: 0.1 * (7.0 * t).sin(),
            };
            let (mut a, mut b) = (RfoOutputs::default(), RfoOutputs::default());
            unsafe {
                assert_eq!(rfo_step(&mut *designed, &u, &mut a), RFO_OK);
                assert_eq!(rfo_step_tables(&mut *flash, &u, &mut b), RFO_OK);
            }
            assert_eq!(a.f_r_est.to_bits(), b.f_r_est.to_bits(), "sample {k}");
        }
    }

    #[test]
    fn the_api_steps_what_the_core_steps_bit_for_bit() {
        let mut storage = nominal_observer();
        let mut core = Observer::new(&Params::NOMINAL).unwrap();
        for k in 0..3000 {
            let t = k as f64 * 1e-3;
            let u = RfoInputs {
                t_em: 0.3 * (9.0 * t).sin(),
                t_sen: 1.5 * (3.0 * t).cos(),
                phi_ro: -30.0 / 7.0 * (7.0 * t).cos(),
                omega_ro: 30.0 * (7.0 * t).sin(),
                v_x: 20.0,
                a_y: 2.0 * (7.0 * t).sin(),
                omega_z: 0.1 * (7.0 * t).sin(),
            };
            let mut out = RfoOutputs::default();
            assert_eq!(unsafe { rfo_step(&mut *storage, &u, &mut out) }, RFO_OK, "sample {k}");
            let inputs = Inputs {
                t_em: u.t_em,
                t_sen: u.t_sen,
                phi_ro: u.phi_ro,
                omega_ro: u.omega_ro,
                phi_ro_base: 0.0,
                vehicle: Vehicle { v_x: u.v_x, a_y: u.a_y, omega_z: u.omega_z },
            };
            let (y, _) = core.step(&inputs);
            assert_eq!(out.f_r_est.to_bits(), y.f_r_est.to_bits(), "sample {k}");
            assert_eq!(out.learned.map(f64::to_bits), y.learned.map(f64::to_bits), "sample {k}");
        }
    }

    #[test]
    fn the_f32_api_steps_the_f32_core_bit_for_bit_and_refuses_what_the_f64_one_refuses() {
        let p = Params::NOMINAL;
        let design = rfo_core::Design::new(&p).unwrap();
        let mut tables = Box::new(RfoTablesF32 {
            magic: TABLES_F32_MAGIC,
            params_hash: p.fingerprint(),
            tables: single::two_mass::Tables::zeros(),
        });
        tables.tables.round_from(&design.extended().unwrap().tables);
        let tables: &'static RfoTablesF32 = Box::leak(tables);
        let mut storage = Box::new(RfoObserverF32::UNINIT);
        let (mut out, inputs) = (RfoOutputsF32::default(), RfoInputsF32::default());
        unsafe {
            assert_eq!(rfo_step_f32(&mut *storage, &inputs, &mut out), RFO_NOT_INITIALISED);
            assert_eq!(
                rfo_init_tables_f32(core::ptr::null_mut(), &p, tables, core::ptr::null_mut(), 0),
                RFO_NULL_POINTER
            );
            let mut other = p;
            other.F_c_r *= 1.1;
            assert_eq!(rfo_init_tables_f32(&mut *storage, &other, tables, core::ptr::null_mut(), 0), RFO_BAD_TABLES);
            // The extended observer's tables are the host's: rfo_init_f32 designs the paper's only.
            let mut message = [0u8; 120];
            assert_eq!(rfo_init_f32(&mut *storage, &p, message.as_mut_ptr(), message.len()), RFO_BAD_PARAMETERS);
            let text = std::ffi::CStr::from_bytes_until_nul(&message).unwrap().to_str().unwrap();
            assert!(text.contains("paper's observer"), "{text}");
            assert_eq!(rfo_step_f32(&mut *storage, &inputs, &mut out), RFO_NOT_INITIALISED);
            assert_eq!(rfo_init_tables_f32(&mut *storage, &p, tables, core::ptr::null_mut(), 0), RFO_OK);
        }
        assert!(rfo_observer_f32_size() as usize <= OBSERVER_F32_BYTES);
        let mut core = Box::new(single::Observer::empty_with(&tables.tables));
        core.configure_around_tables(&p).unwrap();
        for k in 0..2000 {
            let t = k as f32 * 1e-3;
            let u = RfoInputsF32 {
                t_em: 0.3 * (9.0 * t).sin(),
                t_sen: 1.5 * (3.0 * t).cos(),
                phi_ro: -30.0 / 7.0 * (7.0 * t).cos(),
                omega_ro: 30.0 * (7.0 * t).sin(),
                v_x: 20.0,
                a_y: 2.0 * (7.0 * t).sin(),
                omega_z: 0.1 * (7.0 * t).sin(),
                phi_ro_base: 12.566371,
            };
            assert_eq!(unsafe { rfo_step_f32(&mut *storage, &u, &mut out) }, RFO_OK, "sample {k}");
            let (y, _) = core.step(&single::Inputs {
                t_em: u.t_em,
                t_sen: u.t_sen,
                phi_ro: u.phi_ro,
                omega_ro: u.omega_ro,
                phi_ro_base: u.phi_ro_base,
                vehicle: single::learn::Vehicle { v_x: u.v_x, a_y: u.a_y, omega_z: u.omega_z },
            });
            assert_eq!(out.f_r_est.to_bits(), y.f_r_est.to_bits(), "sample {k}");
            assert_eq!(out.phi_ro_est.to_bits(), y.phi_ro_est.to_bits(), "sample {k}");
        }
        assert!(out.estimate_valid == 1 && out.f_r_est.abs() > 1.0, "{out:?}");
        // The estimate's angle is the whole angle: base and rest.
        assert!((out.phi_ro_est - (12.566371 - 30.0 / 7.0 * (7.0f32 * 1.999).cos())).abs() < 0.05, "{out:?}");
    }
}
