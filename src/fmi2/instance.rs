//! One FMU instance: the FMI 2.0 Co-Simulation state machine, value access with the checks the
//! standard asks for, and FMU state. Safe Rust only; the C ABI calls in from [`super::abi`].
//!
//! Misuse (an illegal call sequence, an unknown value reference, a non-finite value, a bad
//! argument) is logged and answered with [`Status::Error`] and changes nothing, so the instance
//! stays usable. Failures of the model itself (refused parameters, a failed step) put the
//! instance into the error state, from which fmi2Reset or fmi2SetFMUstate bring it back.

use super::logger::{LogSink, Logger};
use super::model::{Model, ModelInfo};
use super::state_bytes::{self, Snapshot};
use super::variables::{Causality, Values, VarType, Variable};

/// fmi2Status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
}

/// The states of an FMI 2.0 Co-Simulation slave (sec. 4.2.4 of the standard).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LifeCycle {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl LifeCycle {
    const fn bit(self) -> u8 {
        1 << self as u8
    }

    pub fn name(self) -> &'static str {
        match self {
            LifeCycle::Instantiated => "instantiated",
            LifeCycle::InitializationMode => "initializationMode",
            LifeCycle::StepComplete => "stepComplete",
            LifeCycle::StepFailed => "stepFailed",
            LifeCycle::Terminated => "terminated",
            LifeCycle::Error => "error",
            LifeCycle::Fatal => "fatal",
        }
    }

    pub fn to_code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<Self> {
        use LifeCycle::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error, Fatal]
            .get(code as usize)
            .copied()
    }
}

/// Sets of states in which a function may be called.
#[derive(Clone, Copy)]
pub struct States(u8);

impl States {
    const fn of(list: &[LifeCycle]) -> States {
        let mut bits = 0;
        let mut i = 0;
        while i < list.len() {
            bits |= list[i].bit();
            i += 1;
        }
        States(bits)
    }

    fn contains(self, s: LifeCycle) -> bool {
        self.0 & s.bit() != 0
    }

    fn names(self) -> String {
        use LifeCycle::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error, Fatal]
            .iter()
            .filter(|s| self.contains(**s))
            .map(|s| s.name())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

use LifeCycle as L;
/// Where each group of functions is allowed (the state table of the FMI 2.0 CS chapter).
pub mod allowed {
    use super::{States, L};
    pub const ANY_BUT_FATAL: States =
        States::of(&[L::Instantiated, L::InitializationMode, L::StepComplete, L::StepFailed, L::Terminated, L::Error]);
    pub const INSTANTIATED: States = States::of(&[L::Instantiated]);
    pub const INIT_MODE: States = States::of(&[L::InitializationMode]);
    pub const GET: States =
        States::of(&[L::InitializationMode, L::StepComplete, L::StepFailed, L::Terminated, L::Error]);
    pub const SET: States = States::of(&[L::Instantiated, L::InitializationMode, L::StepComplete]);
    pub const TERMINATE: States = States::of(&[L::StepComplete, L::StepFailed]);
    pub const DO_STEP: States = States::of(&[L::StepComplete]);
    pub const STATUS: States = States::of(&[L::StepComplete, L::StepFailed, L::Terminated]);
    pub const FMU_STATE: States = ANY_BUT_FATAL;
    pub const SET_INPUT_DERIVATIVES: States = States::of(&[L::Instantiated, L::InitializationMode, L::StepComplete]);
    pub const GET_OUTPUT_DERIVATIVES: States = States::of(&[L::StepComplete, L::StepFailed, L::Terminated, L::Error]);
    pub const DIRECTIONAL_DERIVATIVE: States = GET;
}

/// An FMU instance.
pub struct Instance {
    pub info: &'static ModelInfo,
    pub name: String,
    pub log: Logger,
    state: LifeCycle,
    values: Values,
    model: Box<dyn Model>,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    /// In initialization mode: a set happened since outputs were last computed.
    initial_unknowns_stale: bool,
}

/// Relative tolerance for matching a communication point with the instance's time.
const TIME_MATCH_REL: f64 = 1e-9;

fn time_matches(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_MATCH_REL * a.abs().max(b.abs()).max(1.0)
}

impl Instance {
    pub fn new(info: &'static ModelInfo, name: &str, sink: Box<dyn LogSink>, debug_logging: bool) -> Self {
        Instance {
            info,
            name: name.to_owned(),
            log: Logger::new(sink, info.log_categories, debug_logging),
            state: L::Instantiated,
            values: Values::from_table(info.variables),
            model: (info.create)(),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            initial_unknowns_stale: true,
        }
    }

    pub fn state(&self) -> LifeCycle {
        self.state
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    /// Checks that `function` may be called now; logs and answers otherwise.
    pub fn check_state(&self, function: &str, allowed: States) -> Result<(), Status> {
        if self.state == L::Fatal {
            self.log
                .fatal(&format!("{function}: the instance is in the fatal state; only fmi2FreeInstance is allowed"));
            return Err(Status::Fatal);
        }
        if allowed.contains(self.state) {
            return Ok(());
        }
        self.log.error(&format!(
            "{function}: illegal call in state {}; allowed in: {}",
            self.state.name(),
            allowed.names()
        ));
        Err(Status::Error)
    }

    /// Logs an error for `function` and returns [`Status::Error`].
    pub fn fail(&self, function: &str, message: &str) -> Status {
        self.log.error(&format!("{function}: {message}"));
        Status::Error
    }

    /// After a caught panic: nothing of this instance can be trusted any more.
    pub fn enter_fatal(&mut self, function: &str, message: &str) {
        self.state = L::Fatal;
        self.log.fatal(&format!("{function}: internal error ({message}); the instance is unusable, free it"));
    }

    pub fn calls(&self, message: impl FnOnce() -> String) {
        if self.log.is_enabled("logCalls") {
            self.log.debug("logCalls", &message());
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        const F: &str = "fmi2SetDebugLogging";
        if let Err(s) = self.check_state(F, allowed::ANY_BUT_FATAL) {
            return s;
        }
        match self.log.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(F, &e),
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = self.check_state(F, allowed::INSTANTIATED) {
            return s;
        }
        if !start.is_finite() {
            return self.fail(F, &format!("startTime {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return self.fail(F, &format!("stopTime {stop} is not finite or before startTime {start}"));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.fail(F, &format!("tolerance {tol} is not a positive number"));
            }
        }
        self.tolerance = tolerance;
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check_state("fmi2EnterInitializationMode", allowed::INSTANTIATED) {
            return s;
        }
        self.state = L::InitializationMode;
        self.time = self.start_time;
        self.initial_unknowns_stale = true;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2ExitInitializationMode";
        if let Err(s) = self.check_state(F, allowed::INIT_MODE) {
            return s;
        }
        if let Err(e) = self.model.configure(&self.values) {
            self.state = L::Error;
            return self.fail(F, &format!("{e}; the instance is in the error state (fmi2Reset to start over)"));
        }
        self.model.initialize(&mut self.values);
        self.initial_unknowns_stale = false;
        self.state = L::StepComplete;
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check_state("fmi2Terminate", allowed::TERMINATE) {
            return s;
        }
        self.state = L::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check_state("fmi2Reset", allowed::ANY_BUT_FATAL) {
            return s;
        }
        self.values = Values::from_table(self.info.variables);
        self.model = (self.info.create)();
        self.state = L::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.initial_unknowns_stale = true;
        Status::Ok
    }

    fn lookup(&self, function: &str, vr: u32, ty: VarType) -> Result<&'static Variable, Status> {
        match self.info.variable(vr) {
            None => Err(self.fail(
                function,
                &format!(
                    "unknown value reference {vr} ({} has {} variables, 0..{})",
                    self.info.model_identifier,
                    self.info.variables.len(),
                    self.info.variables.len() - 1
                ),
            )),
            Some(v) if v.ty != ty => {
                Err(self
                    .fail(function, &format!("value reference {vr} is {} ({:?}), not of type {:?}", v.name, v.ty, ty)))
            }
            Some(v) => Ok(v),
        }
    }

    /// In initialization mode, outputs and calculated parameters follow the parameters set so
    /// far: recompute them before they are read.
    fn refresh_initial_unknowns(&mut self, function: &str) -> Result<(), Status> {
        if self.state != L::InitializationMode || !self.initial_unknowns_stale {
            return Ok(());
        }
        let mut trial = (self.info.create)();
        match trial.configure(&self.values) {
            Ok(()) => {
                trial.initialize(&mut self.values);
                self.initial_unknowns_stale = false;
                Ok(())
            }
            Err(e) => Err(self.fail(function, &format!("cannot compute the initial outputs: {e}"))),
        }
    }

    /// fmi2GetReal, fmi2GetInteger, fmi2GetBoolean: all checks first, then the values.
    pub fn get(&mut self, function: &str, ty: VarType, vrs: &[u32], out: &mut dyn FnMut(usize, f64)) -> Status {
        if let Err(s) = self.check_state(function, allowed::GET) {
            return s;
        }
        let mut needs_refresh = false;
        for &vr in vrs {
            match self.lookup(function, vr, ty) {
                Ok(v) => needs_refresh |= v.is_calculated(),
                Err(s) => return s,
            }
        }
        if needs_refresh {
            if let Err(s) = self.refresh_initial_unknowns(function) {
                return s;
            }
        }
        for (i, &vr) in vrs.iter().enumerate() {
            out(i, self.values.get(vr as usize));
        }
        Status::Ok
    }

    /// fmi2SetReal, fmi2SetInteger, fmi2SetBoolean: every value is checked before any is set,
    /// so a refused call changes nothing.
    pub fn set(&mut self, function: &str, ty: VarType, vrs: &[u32], value: &dyn Fn(usize) -> f64) -> Status {
        if let Err(s) = self.check_state(function, allowed::SET) {
            return s;
        }
        let initialized = self.state == L::StepComplete;
        for (i, &vr) in vrs.iter().enumerate() {
            let var = match self.lookup(function, vr, ty) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let x = value(i);
            let what = match var.causality {
                Causality::Output => Some("an output"),
                Causality::CalculatedParameter => Some("a calculated parameter"),
                Causality::Local => Some("a local variable"),
                _ if initialized && !var.settable_after_init() => {
                    Some("a fixed parameter, which cannot change after initialization")
                }
                _ if !initialized && !var.settable_before_init() => Some("not settable"),
                _ => None,
            };
            if let Some(what) = what {
                return self.fail(function, &format!("{} (value reference {vr}) is {what}", var.name));
            }
            if !x.is_finite() {
                return self.fail(function, &format!("{} = {x} is not a finite number", var.name));
            }
        }
        for (i, &vr) in vrs.iter().enumerate() {
            self.values.set(vr as usize, value(i));
        }
        self.initial_unknowns_stale = true;
        Status::Ok
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        const F: &str = "fmi2DoStep";
        if let Err(s) = self.check_state(F, allowed::DO_STEP) {
            return s;
        }
        if !t.is_finite() || !time_matches(t, self.time) {
            return self
                .fail(F, &format!("currentCommunicationPoint {t} does not match the instance's time {}", self.time));
        }
        if !(h.is_finite() && h > 0.0) {
            return self.fail(F, &format!("communicationStepSize {h} must be a positive number"));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop && !time_matches(t + h, stop) {
                return self.fail(F, &format!("step to {} goes past the stopTime {stop}", t + h));
            }
        }
        match self.model.do_step(&mut self.values, t, h) {
            Ok(()) => {
                self.time = t + h;
                Status::Ok
            }
            Err(e) => {
                self.state = L::Error;
                self.fail(F, &format!("step from t = {t} s by {h} s failed: {e}; the instance is in the error state (fmi2SetFMUstate or fmi2Reset to go on)"))
            }
        }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }

    /// The instance's complete state as bytes (fmi2GetFMUstate and fmi2SerializeFMUstate).
    pub fn snapshot(&self) -> Vec<u8> {
        let mut model_state = Vec::new();
        if matches!(self.state, L::StepComplete | L::StepFailed | L::Terminated | L::Error) {
            self.model.save_state(&mut model_state);
        }
        state_bytes::encode(&Snapshot {
            guid: self.info.guid,
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
            values: self.values.as_slice(),
            model: &model_state,
        })
    }

    /// Restores what [`Instance::snapshot`] made, possibly in another instance of the same
    /// model. Either the whole state is restored, or nothing changes and the error says why.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), String> {
        let s = state_bytes::decode(bytes, self.info.guid, self.info.variables.len())?;
        let mut values = Values::from_table(self.info.variables);
        values.as_mut_slice().copy_from_slice(&s.values);
        let mut model = (self.info.create)();
        if matches!(s.state, L::StepComplete | L::StepFailed | L::Terminated | L::Error) {
            model.configure(&values).map_err(|e| format!("the stored parameters are refused: {e}"))?;
            model.load_state(&s.model)?;
        }
        self.values = values;
        self.model = model;
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.tolerance = s.tolerance;
        self.initial_unknowns_stale = true;
        Ok(())
    }
}
