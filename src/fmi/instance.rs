//! One FMU instance: the Co-Simulation state machines of FMI 2.0 and FMI 3.0, value access with
//! the checks the standards ask for, and FMU state. Safe Rust only; the C ABIs call in from
//! [`crate::fmi2::abi`] and [`crate::fmi3::abi`]. The two standards differ here in their state
//! tables (see [`allowed`] and [`allowed3`]), FMI 3.0's Event Mode and independent variable, and
//! the function names in messages ([`Api`]).
//!
//! Misuse (an illegal call sequence, an unknown value reference, a non-finite value, a bad
//! argument) is logged and answered with [`Status::Error`] and changes nothing, so the instance
//! stays usable. Failures of the model itself (refused parameters, a failed step) put the
//! instance into the error state, from which fmi2Reset or fmi2SetFMUstate bring it back.

use super::logger::{LogSink, Logger};
use super::model::{Model, ModelInfo};
use super::state_bytes::{self, Snapshot};
use super::variables::{Causality, Values, VarType, Variable, TIME, TIME_VR};

/// The FMI version whose C ABI drives an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Api {
    Fmi2,
    Fmi3,
}

impl Api {
    /// The prefix of the standard's function names.
    pub fn prefix(self) -> &'static str {
        match self {
            Api::Fmi2 => "fmi2",
            Api::Fmi3 => "fmi3",
        }
    }
}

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

/// The states of an FMI 2.0 Co-Simulation slave (sec. 4.2.4 of the standard) and of an FMI 3.0
/// Co-Simulation instance (sec. 4.2: `StepComplete` is its Step Mode; `EventMode` exists in FMI 3.0
/// only, when the importer instantiated with eventModeUsed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LifeCycle {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
    EventMode,
    /// Model Exchange between events.
    ContinuousTimeMode,
}

/// The interface type an instance was instantiated as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

const ALL_STATES: [LifeCycle; 9] = [
    LifeCycle::Instantiated,
    LifeCycle::InitializationMode,
    LifeCycle::StepComplete,
    LifeCycle::StepFailed,
    LifeCycle::Terminated,
    LifeCycle::Error,
    LifeCycle::Fatal,
    LifeCycle::EventMode,
    LifeCycle::ContinuousTimeMode,
];

impl LifeCycle {
    const fn bit(self) -> u16 {
        1 << self as u16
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
            LifeCycle::EventMode => "eventMode",
            LifeCycle::ContinuousTimeMode => "continuousTimeMode",
        }
    }

    /// The state's name in the standard of `api` (FMI 3.0 calls stepComplete Step Mode).
    pub fn name_in(self, api: Api) -> &'static str {
        match (api, self) {
            (Api::Fmi3, LifeCycle::StepComplete) => "stepMode",
            _ => self.name(),
        }
    }

    pub fn to_code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<Self> {
        ALL_STATES.get(code as usize).copied()
    }
}

/// Sets of states in which a function may be called.
#[derive(Clone, Copy)]
pub struct States(u16);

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

    fn names(self, api: Api) -> String {
        ALL_STATES.iter().filter(|s| self.contains(**s)).map(|s| s.name_in(api)).collect::<Vec<_>>().join(", ")
    }
}

use LifeCycle as L;
/// Where each group of functions is allowed (the state table of the FMI 2.0 CS chapter).
pub mod allowed {
    use super::{States, L};
    pub const ANY_BUT_FATAL: States = States::of(&[
        L::Instantiated,
        L::InitializationMode,
        L::EventMode,
        L::ContinuousTimeMode,
        L::StepComplete,
        L::StepFailed,
        L::Terminated,
        L::Error,
    ]);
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

/// Where each group of functions is allowed in FMI 3.0 Co-Simulation (sec. 4.2 of the standard,
/// without the Configuration and Intermediate Update modes, which these FMUs do not have).
pub mod allowed3 {
    use super::{States, L};
    pub const ANY_BUT_FATAL: States = super::allowed::ANY_BUT_FATAL;
    pub const INSTANTIATED: States = States::of(&[L::Instantiated]);
    pub const INIT_MODE: States = States::of(&[L::InitializationMode]);
    pub const GET: States =
        States::of(&[L::InitializationMode, L::EventMode, L::StepComplete, L::Terminated, L::Error]);
    pub const SET: States = States::of(&[L::Instantiated, L::InitializationMode, L::EventMode, L::StepComplete]);
    pub const TERMINATE: States = States::of(&[L::EventMode, L::StepComplete]);
    pub const DO_STEP: States = States::of(&[L::StepComplete]);
    /// fmi3EnterStepMode and fmi3UpdateDiscreteStates.
    pub const EVENT_MODE: States = States::of(&[L::EventMode]);
    /// fmi3EnterEventMode (only for an instance with eventModeUsed).
    pub const ENTER_EVENT_MODE: States = States::of(&[L::StepComplete]);
    pub const FMU_STATE: States = ANY_BUT_FATAL;
    pub const GET_OUTPUT_DERIVATIVES: States = States::of(&[L::EventMode, L::StepComplete, L::Terminated, L::Error]);
    pub const DIRECTIONAL_DERIVATIVE: States = GET;
    /// fmi3EnterConfigurationMode.
    pub const CONFIGURATION: States = States::of(&[L::Instantiated, L::EventMode, L::StepComplete]);
}

/// Model Exchange, FMI 2.0 (sec. 3.2.3) and FMI 3.0 (sec. 3.2) alike for what these FMUs have.
pub mod allowed_me {
    use super::{States, L};
    /// fmi2NewDiscreteStates / fmi3UpdateDiscreteStates, EnterContinuousTimeMode.
    pub const EVENT_MODE: States = States::of(&[L::EventMode]);
    /// CompletedIntegratorStep, EnterEventMode.
    pub const CONTINUOUS: States = States::of(&[L::ContinuousTimeMode]);
    /// SetTime, SetContinuousStates.
    pub const SET_TIME: States = States::of(&[L::EventMode, L::ContinuousTimeMode]);
    /// GetDerivatives, GetContinuousStates, GetNominals, GetEventIndicators.
    pub const EVALUATE: States = States::of(&[L::EventMode, L::ContinuousTimeMode, L::Terminated, L::Error]);
    /// GetDirectionalDerivative (it needs the configured model, which the error state may lack).
    pub const DIRECTIONAL: States = States::of(&[L::EventMode, L::ContinuousTimeMode, L::Terminated]);
}

/// The state sets the instance's own methods check, per standard.
struct Rules {
    enter_init: States,
    exit_init: States,
    terminate: States,
    reset: States,
    get: States,
    set: States,
    do_step: States,
}

const RULES2: Rules = Rules {
    enter_init: allowed::INSTANTIATED,
    exit_init: allowed::INIT_MODE,
    terminate: allowed::TERMINATE,
    reset: allowed::ANY_BUT_FATAL,
    get: allowed::GET,
    set: allowed::SET,
    do_step: allowed::DO_STEP,
};

const RULES_ME: Rules = Rules {
    enter_init: allowed::INSTANTIATED,
    exit_init: allowed::INIT_MODE,
    terminate: States::of(&[L::EventMode, L::ContinuousTimeMode]),
    reset: allowed::ANY_BUT_FATAL,
    get: States::of(&[L::InitializationMode, L::EventMode, L::ContinuousTimeMode, L::Terminated, L::Error]),
    set: States::of(&[L::Instantiated, L::InitializationMode, L::EventMode, L::ContinuousTimeMode]),
    do_step: States::of(&[]),
};

const RULES3: Rules = Rules {
    enter_init: allowed3::INSTANTIATED,
    exit_init: allowed3::INIT_MODE,
    terminate: allowed3::TERMINATE,
    reset: allowed3::ANY_BUT_FATAL,
    get: allowed3::GET,
    set: allowed3::SET,
    do_step: allowed3::DO_STEP,
};

/// An FMU instance.
pub struct Instance {
    pub info: &'static ModelInfo,
    pub name: String,
    pub log: Logger,
    api: Api,
    interface: Interface,
    /// FMI 3.0: the importer instantiated with eventModeUsed (Event Mode after initialisation).
    event_mode_used: bool,
    /// Model Exchange: scratch for the derivatives (allocated once) and whether time, states or
    /// inputs changed since the outputs were last evaluated.
    me_dx: Vec<f64>,
    me_stale: bool,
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

/// What [`Instance::me_read`] reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeRead {
    Derivatives,
    States,
    Nominals,
}

/// Relative tolerance for matching a communication point with the instance's time.
const TIME_MATCH_REL: f64 = 1e-9;

fn time_matches(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_MATCH_REL * a.abs().max(b.abs()).max(1.0)
}

impl Instance {
    /// An FMI 2.0 instance.
    pub fn new(info: &'static ModelInfo, name: &str, sink: Box<dyn LogSink>, debug_logging: bool) -> Self {
        Self::new_for(Api::Fmi2, false, info, name, sink, debug_logging)
    }

    /// An instance for the C ABI of `api`; `event_mode_used` as fmi3InstantiateCoSimulation's.
    pub fn new_for(
        api: Api,
        event_mode_used: bool,
        info: &'static ModelInfo,
        name: &str,
        sink: Box<dyn LogSink>,
        debug_logging: bool,
    ) -> Self {
        Instance {
            info,
            name: name.to_owned(),
            log: Logger::new(sink, info.log_categories, debug_logging),
            api,
            interface: Interface::CoSimulation,
            event_mode_used: event_mode_used && api == Api::Fmi3,
            me_dx: vec![0.0; info.model_exchange.map_or(0, |s| s.len())],
            me_stale: true,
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

    /// A Model Exchange instance of a model with continuous states (the caller checks that
    /// `info.model_exchange` is set).
    pub fn new_model_exchange(
        api: Api,
        info: &'static ModelInfo,
        name: &str,
        sink: Box<dyn LogSink>,
        debug_logging: bool,
    ) -> Self {
        let mut i = Self::new_for(api, false, info, name, sink, debug_logging);
        i.interface = Interface::ModelExchange;
        i
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// Number of continuous states of the model (a Co-Simulation instance has them too, for
    /// the locals it computes from them).
    pub fn n_states(&self) -> usize {
        self.me_dx.len()
    }

    pub fn api(&self) -> Api {
        self.api
    }

    pub fn event_mode_used(&self) -> bool {
        self.event_mode_used
    }

    /// The standard's name of a function: `fname("DoStep")` is fmi2DoStep or fmi3DoStep.
    pub fn fname(&self, base: &str) -> String {
        format!("{}{base}", self.api.prefix())
    }

    fn rules(&self) -> &'static Rules {
        match (self.interface, self.api) {
            (Interface::ModelExchange, _) => &RULES_ME,
            (_, Api::Fmi2) => &RULES2,
            (_, Api::Fmi3) => &RULES3,
        }
    }

    /// The name of the function that restores a state, as the standard spells it.
    fn set_state_function(&self) -> &'static str {
        match self.api {
            Api::Fmi2 => "fmi2SetFMUstate",
            Api::Fmi3 => "fmi3SetFMUState",
        }
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    /// Checks that `function` may be called now; logs and answers otherwise.
    pub fn check_state(&self, function: &str, allowed: States) -> Result<(), Status> {
        if self.state == L::Fatal {
            self.log.fatal(&format!(
                "{function}: the instance is in the fatal state; only {} is allowed",
                self.fname("FreeInstance")
            ));
            return Err(Status::Fatal);
        }
        if allowed.contains(self.state) {
            return Ok(());
        }
        self.log.error(&format!(
            "{function}: illegal call in state {}; allowed in: {}",
            self.state.name_in(self.api),
            allowed.names(self.api)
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
        let f = self.fname("SetDebugLogging");
        if let Err(s) = self.check_state(&f, allowed::ANY_BUT_FATAL) {
            return s;
        }
        match self.log.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(&f, &e),
        }
    }

    /// The experiment's checks (fmi2SetupExperiment, fmi3EnterInitializationMode): nothing changes
    /// when one fails.
    fn experiment(&mut self, f: &str, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), Status> {
        if !start.is_finite() {
            return Err(self.fail(f, &format!("startTime {start} is not finite")));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(self.fail(f, &format!("stopTime {stop} is not finite or before startTime {start}")));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(self.fail(f, &format!("tolerance {tol} is not a positive number")));
            }
        }
        self.tolerance = tolerance;
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Ok(())
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        let f = self.fname("SetupExperiment");
        if let Err(s) = self.check_state(&f, allowed::INSTANTIATED) {
            return s;
        }
        match self.experiment(&f, tolerance, start, stop) {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    }

    /// fmi2EnterInitializationMode (the experiment came with fmi2SetupExperiment).
    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check_state(&self.fname("EnterInitializationMode"), self.rules().enter_init) {
            return s;
        }
        self.state = L::InitializationMode;
        self.time = self.start_time;
        self.initial_unknowns_stale = true;
        Status::Ok
    }

    /// fmi3EnterInitializationMode: the experiment and the mode change in one call.
    pub fn enter_initialization_mode_with(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        let f = self.fname("EnterInitializationMode");
        if let Err(s) = self.check_state(&f, self.rules().enter_init) {
            return s;
        }
        if let Err(s) = self.experiment(&f, tolerance, start, stop) {
            return s;
        }
        self.enter_initialization_mode()
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let f = self.fname("ExitInitializationMode");
        if let Err(s) = self.check_state(&f, self.rules().exit_init) {
            return s;
        }
        if let Err(e) = self.model.configure(&self.values) {
            self.state = L::Error;
            let reset = self.fname("Reset");
            return self.fail(&f, &format!("{e}; the instance is in the error state ({reset} to start over)"));
        }
        self.model.initialize(&mut self.values);
        self.initial_unknowns_stale = false;
        self.state = if self.event_mode_used { L::EventMode } else { L::StepComplete };
        if self.interface == Interface::ModelExchange {
            // Model Exchange continues in Event Mode; the inputs at the start are the first
            // point of the model's input history.
            self.state = L::EventMode;
            self.me_stale = true;
            if let Err(e) = self.model.accept(&self.values, self.time, false) {
                self.state = L::Error;
                return self.fail(&f, &e);
            }
        }
        Status::Ok
    }

    /// fmi3EnterEventMode (Step Mode to Event Mode) and fmi3EnterStepMode (back).
    pub fn switch_mode(&mut self, function: &str, allowed: States, to: LifeCycle) -> Status {
        if let Err(s) = self.check_state(function, allowed) {
            return s;
        }
        if !self.event_mode_used {
            return self
                .fail(function, "the instance was instantiated with eventModeUsed = false, so it has no Event Mode");
        }
        self.state = to;
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check_state(&self.fname("Terminate"), self.rules().terminate) {
            return s;
        }
        self.state = L::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check_state(&self.fname("Reset"), self.rules().reset) {
            return s;
        }
        self.values = Values::from_table(self.info.variables);
        self.model = (self.info.create)();
        self.state = L::Instantiated;
        self.me_stale = true;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.initial_unknowns_stale = true;
        Status::Ok
    }

    fn lookup(&self, function: &str, vr: u32, ty: VarType) -> Result<&'static Variable, Status> {
        let variable = match (self.api, vr) {
            (Api::Fmi3, TIME_VR) => Some(&TIME),
            _ => self.info.variable(vr),
        };
        match variable {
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
                let name = |t: VarType| match self.api {
                    Api::Fmi2 => format!("{t:?}"),
                    Api::Fmi3 => crate::model_description::fmi3_type_name(t).to_string(),
                };
                Err(self.fail(
                    function,
                    &format!("value reference {vr} is {} ({}), not of type {}", v.name, name(v.ty), name(ty)),
                ))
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
        if let Err(s) = self.check_state(function, self.rules().get) {
            return s;
        }
        let (mut needs_refresh, mut needs_locals) = (false, false);
        for &vr in vrs {
            match self.lookup(function, vr, ty) {
                Ok(v) => {
                    needs_refresh |= v.is_calculated();
                    needs_locals |= v.causality == Causality::Local;
                }
                Err(s) => return s,
            }
        }
        if needs_refresh {
            if let Err(s) = self.refresh_initial_unknowns(function).and_then(|_| self.refresh_me(function)) {
                return s;
            }
        }
        if needs_locals
            && self.interface == Interface::CoSimulation
            && matches!(self.state, L::StepComplete | L::StepFailed | L::Terminated | L::EventMode)
        {
            // Locals are derived quantities: computed from the current state when read.
            if let Err(e) = self.model.evaluate(&mut self.values, self.time, &mut self.me_dx) {
                return self.fail(function, &format!("cannot compute the local variables: {e}"));
            }
        }
        for (i, &vr) in vrs.iter().enumerate() {
            out(i, if vr == TIME_VR && self.api == Api::Fmi3 { self.time } else { self.values.get(vr as usize) });
        }
        Status::Ok
    }

    /// fmi2SetReal, fmi2SetInteger, fmi2SetBoolean: every value is checked before any is set,
    /// so a refused call changes nothing.
    pub fn set(&mut self, function: &str, ty: VarType, vrs: &[u32], value: &dyn Fn(usize) -> f64) -> Status {
        if let Err(s) = self.check_state(function, self.rules().set) {
            return s;
        }
        let initialized = matches!(self.state, L::StepComplete | L::EventMode);
        // The check of a set that passes (every input of every step), straight from the table:
        // the lookup, the causality match and the messages only for a refusal, which the full
        // check explains.
        let allowed = |i: usize, vr: u32| {
            self.info.variables.get(vr as usize).is_some_and(|v| {
                let now = if initialized { v.settable_after_init() } else { v.settable_before_init() };
                v.ty == ty && now && value(i).is_finite()
            })
        };
        if !vrs.iter().enumerate().all(|(i, &vr)| allowed(i, vr)) {
            if let Err(s) = self.check_set(function, ty, vrs, value, initialized) {
                return s;
            }
        }
        for (i, &vr) in vrs.iter().enumerate() {
            self.values.set(vr as usize, value(i));
        }
        self.initial_unknowns_stale = true;
        self.me_stale = true;
        Status::Ok
    }

    /// The full check of a set, with a message for the first value that may not be written.
    fn check_set(
        &self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        value: &dyn Fn(usize) -> f64,
        initialized: bool,
    ) -> Result<(), Status> {
        for (i, &vr) in vrs.iter().enumerate() {
            let var = self.lookup(function, vr, ty)?;
            let x = value(i);
            let what = match var.causality {
                Causality::Output => Some("an output"),
                Causality::CalculatedParameter => Some("a calculated parameter"),
                Causality::Local => Some("a local variable"),
                Causality::Independent => Some("the independent variable (it follows the communication points)"),
                _ if initialized && !var.settable_after_init() => {
                    Some("a fixed parameter, which cannot change after initialization")
                }
                _ if !initialized && !var.settable_before_init() => Some("not settable"),
                _ => None,
            };
            if let Some(what) = what {
                return Err(self.fail(function, &format!("{} (value reference {vr}) is {what}", var.name)));
            }
            if !x.is_finite() && !self.info.non_finite_inputs.contains(&vr) {
                return Err(self.fail(function, &format!("{} = {x} is not a finite number", var.name)));
            }
        }
        Ok(())
    }

    /// fmi2DoStep and fmi3DoStep. The step's checks format their messages only when they fail,
    /// so a step never allocates.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        let f = || format!("{}DoStep", self.api.prefix());
        if !self.rules().do_step.contains(self.state) {
            return self.check_state(&f(), self.rules().do_step).unwrap_err();
        }
        if !t.is_finite() || !time_matches(t, self.time) {
            return self.fail(
                &f(),
                &format!("currentCommunicationPoint {t} does not match the instance's time {}", self.time),
            );
        }
        if !(h.is_finite() && h > 0.0) {
            return self.fail(&f(), &format!("communicationStepSize {h} must be a positive number"));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop && !time_matches(t + h, stop) {
                return self.fail(&f(), &format!("step to {} goes past the stopTime {stop}", t + h));
            }
        }
        match self.model.do_step(&mut self.values, t, h) {
            Ok(()) => {
                self.time = t + h;
                let log = &self.log;
                self.model.messages(&mut |status, message| match status {
                    Status::Warning => log.warning(message),
                    Status::Error => log.error(message),
                    _ => log.debug("logStatusWarning", message),
                });
                Status::Ok
            }
            Err(e) => {
                self.state = L::Error;
                let (set_state, reset) = (self.set_state_function(), self.fname("Reset"));
                self.fail(&f(), &format!("step from t = {t} s by {h} s failed: {e}; the instance is in the error state ({set_state} or {reset} to go on)"))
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
        if matches!(
            self.state,
            L::StepComplete | L::StepFailed | L::Terminated | L::Error | L::EventMode | L::ContinuousTimeMode
        ) {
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
        let me = self.interface == Interface::ModelExchange;
        if s.state == L::EventMode && !self.event_mode_used && !me {
            return Err("the state is in Event Mode, which this instance (eventModeUsed = false) does not have".into());
        }
        if (s.state == L::ContinuousTimeMode) != me && matches!(s.state, L::ContinuousTimeMode | L::StepComplete) {
            return Err(format!(
                "the state is in {}, which a {} instance does not have",
                s.state.name_in(self.api),
                if me { "Model Exchange" } else { "Co-Simulation" }
            ));
        }
        if matches!(
            s.state,
            L::StepComplete | L::StepFailed | L::Terminated | L::Error | L::EventMode | L::ContinuousTimeMode
        ) {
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
        self.me_stale = true;
        Ok(())
    }

    // -----------------------------------------------------------------------------------------
    // Model Exchange.

    /// Model Exchange: after time, states or inputs changed, evaluates the model before its
    /// outputs or derivatives are read.
    fn refresh_me(&mut self, function: &str) -> Result<(), Status> {
        if self.interface != Interface::ModelExchange
            || !self.me_stale
            || !matches!(self.state, L::EventMode | L::ContinuousTimeMode)
        {
            return Ok(());
        }
        match self.model.evaluate(&mut self.values, self.time, &mut self.me_dx) {
            Ok(()) => {
                self.me_stale = false;
                Ok(())
            }
            Err(e) => Err(self.fail(function, &format!("at t = {} s: {e}", self.time))),
        }
    }

    /// The checks of every Model Exchange function: the interface type, then the state.
    fn check_me(&self, function: &str, allowed: States) -> Result<(), Status> {
        if self.interface != Interface::ModelExchange && self.state != L::Fatal {
            return Err(self
                .fail(function, "this instance was instantiated for Co-Simulation; it is a Model Exchange function"));
        }
        self.check_state(function, allowed)
    }

    /// EnterEventMode (continuous-time mode to Event Mode): the solution up to now is final.
    pub fn me_enter_event_mode(&mut self, function: &str) -> Status {
        if let Err(s) = self.check_me(function, allowed_me::CONTINUOUS) {
            return s;
        }
        if let Err(e) = self.model.accept(&self.values, self.time, false) {
            return self.fail(function, &e);
        }
        self.state = L::EventMode;
        Status::Ok
    }

    /// fmi2NewDiscreteStates / fmi3UpdateDiscreteStates of a Model Exchange instance: the
    /// model's next time event.
    pub fn me_event_update(&mut self, function: &str) -> Result<Option<f64>, Status> {
        self.check_me(function, allowed_me::EVENT_MODE)?;
        self.me_stale = true;
        self.model.event(&self.values, self.time).map_err(|e| self.fail(function, &e))
    }

    pub fn me_enter_continuous_time_mode(&mut self, function: &str) -> Status {
        if let Err(s) = self.check_me(function, allowed_me::EVENT_MODE) {
            return s;
        }
        self.state = L::ContinuousTimeMode;
        Status::Ok
    }

    pub fn me_completed_integrator_step(&mut self, function: &str) -> Status {
        if let Err(s) = self.check_me(function, allowed_me::CONTINUOUS) {
            return s;
        }
        match self.model.accept(&self.values, self.time, true) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(function, &e),
        }
    }

    pub fn me_set_time(&mut self, function: &str, t: f64) -> Status {
        if let Err(s) = self.check_me(function, allowed_me::SET_TIME) {
            return s;
        }
        if !t.is_finite() {
            return self.fail(function, &format!("time {t} is not finite"));
        }
        self.time = t;
        self.me_stale = true;
        Status::Ok
    }

    fn me_count(&self, function: &str, n: usize) -> Result<(), Status> {
        if n == self.n_states() {
            Ok(())
        } else {
            Err(self.fail(
                function,
                &format!("{n} continuous states passed; {} has {}", self.info.model_identifier, self.n_states()),
            ))
        }
    }

    pub fn me_set_states(&mut self, function: &str, x: &[f64]) -> Status {
        if let Err(s) = self.check_me(function, allowed_me::SET_TIME).and_then(|_| self.me_count(function, x.len())) {
            return s;
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return self.fail(function, &format!("continuous state {k} = {} is not a finite number", x[k]));
        }
        self.model.set_continuous_states(x);
        self.me_stale = true;
        Status::Ok
    }

    /// GetDerivatives, GetContinuousStates, GetNominalsOfContinuousStates.
    pub fn me_read(&mut self, function: &str, what: MeRead, out: &mut [f64]) -> Status {
        if let Err(s) = self.check_me(function, allowed_me::EVALUATE).and_then(|_| self.me_count(function, out.len())) {
            return s;
        }
        match what {
            MeRead::Derivatives => {
                if let Err(s) = self.refresh_me(function) {
                    return s;
                }
                out.copy_from_slice(&self.me_dx);
            }
            MeRead::States => self.model.get_continuous_states(out),
            MeRead::Nominals => self.model.nominals(out),
        }
        Status::Ok
    }

    /// GetDirectionalDerivative of a Model Exchange instance.
    pub fn me_directional(
        &mut self,
        function: &str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        if let Err(s) = self.check_me(function, allowed_me::DIRECTIONAL) {
            return s;
        }
        if seed.len() != knowns.len() || out.len() != unknowns.len() {
            return self.fail(
                function,
                &format!(
                    "{} seeds for {} knowns, {} sensitivities for {} unknowns",
                    seed.len(),
                    knowns.len(),
                    out.len(),
                    unknowns.len()
                ),
            );
        }
        if let Some(k) = seed.iter().position(|x| !x.is_finite()) {
            return self.fail(function, &format!("seed {k} = {} is not a finite number", seed[k]));
        }
        match self.model.directional(&self.values, self.time, unknowns, knowns, seed, out) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(function, &e),
        }
    }

    /// GetEventIndicators: the models have none (the documentation says why).
    pub fn me_event_indicators(&mut self, function: &str, n: usize) -> Status {
        if let Err(s) = self.check_me(function, allowed_me::EVALUATE) {
            return s;
        }
        if n != 0 {
            return self
                .fail(function, &format!("{n} event indicators asked for; {} has none", self.info.model_identifier));
        }
        Status::Ok
    }
}
