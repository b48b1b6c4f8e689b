//! One FMU instance: the FMI state machine around a model, for co-simulation and Model
//! Exchange, in FMI 2.0 and FMI 3.0 (the rules are the same; the names in messages are
//! the version's).
//!
//! Everything here is safe Rust; [`crate::abi`] (and the FMI 3.0 layer) turns C calls into
//! calls on an `Instance`. A refused call (wrong state, bad value reference, a value
//! outside its variable's bounds) returns [`Fault`] with fmi2Error and leaves
//! the instance as it was; a model error during a step moves it to the error
//! state. No Real leaves with fmi2OK unless it is finite: a step whose outputs
//! are not is discarded, a get of such a value is fmi2Discard.

use crate::description::guid;
use crate::logger::Logger;
use crate::model::{Model, Step};
use crate::pool::StatePool;
use crate::snapshot::{open, seal, Reader, Writer};
use crate::types::Status;
use crate::variables::{Causality, Kind, Store, Value, Variability, Vr};
use std::panic::AssertUnwindSafe;

/// The states of the FMI state machine (FMI 2.0 sections 3.2.3 and 4.2.4; FMI 3.0's Step
/// Mode is `StepComplete`), as bits so a function can name the set it is allowed in.
/// `StepComplete` and `StepFailed` are co-simulation states, `EventMode` and
/// `ContinuousTimeMode` Model Exchange states; the others are common.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u16)]
pub enum Machine {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepFailed = 8,
    Terminated = 16,
    Error = 32,
    Fatal = 64,
    EventMode = 128,
    ContinuousTimeMode = 256,
}

pub const INSTANTIATED: u16 = Machine::Instantiated as u16;
pub const INIT: u16 = Machine::InitializationMode as u16;
pub const STEP_COMPLETE: u16 = Machine::StepComplete as u16;
pub const STEP_FAILED: u16 = Machine::StepFailed as u16;
pub const TERMINATED: u16 = Machine::Terminated as u16;
pub const ERROR: u16 = Machine::Error as u16;
pub const EVENT: u16 = Machine::EventMode as u16;
pub const CONTINUOUS: u16 = Machine::ContinuousTimeMode as u16;
/// Where values can be read: after initialization has begun, not fatal.
pub const READABLE: u16 =
    INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR | EVENT | CONTINUOUS;
/// Where the FMU state can be taken or restored.
pub const STATEFUL: u16 = INSTANTIATED | READABLE;
/// Where values can be set (which ones depends on the state, see [`Instance::set_each`]).
pub const SETTABLE: u16 = INSTANTIATED | INIT | STEP_COMPLETE | EVENT | CONTINUOUS;
/// Where an instance can be terminated: initialized, not in error.
pub const RUNNING: u16 = STEP_COMPLETE | STEP_FAILED | EVENT | CONTINUOUS;

impl Machine {
    /// The byte an FMU state stores: the bit of each state below 256 (the layout of the
    /// co-simulation states since the format began), 3 for Continuous-Time Mode.
    fn code(self) -> u8 {
        match self {
            Machine::ContinuousTimeMode => 3,
            m => m as u16 as u8,
        }
    }

    fn from_code(x: u8) -> std::result::Result<Self, String> {
        Ok(match x {
            1 => Machine::Instantiated,
            2 => Machine::InitializationMode,
            3 => Machine::ContinuousTimeMode,
            4 => Machine::StepComplete,
            8 => Machine::StepFailed,
            16 => Machine::Terminated,
            32 => Machine::Error,
            64 => Machine::Fatal,
            128 => Machine::EventMode,
            _ => return Err(format!("FMU state has an unknown machine state {x}")),
        })
    }

    /// Whether an instance of `interface` can be in this state.
    fn belongs_to(self, interface: Interface) -> bool {
        match self {
            Machine::StepComplete | Machine::StepFailed => interface == Interface::CoSimulation,
            Machine::EventMode | Machine::ContinuousTimeMode => {
                interface == Interface::ModelExchange
            }
            _ => true,
        }
    }
}

/// The interface type an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// The FMI version whose entry points drive an instance: it names the functions in messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

/// A function's name in FMI 2.0 and in FMI 3.0, for an entry point both versions share:
/// messages name the one of the instance's version.
pub type Names = (&'static str, &'static str);

impl Version {
    /// The name of a function in this version: `fmi2` or `fmi3` of the pair.
    pub const fn pick(self, fmi2: &'static str, fmi3: &'static str) -> &'static str {
        match self {
            Version::Fmi2 => fmi2,
            Version::Fmi3 => fmi3,
        }
    }
}

/// What Model Exchange's event handling tells the importer (`fmi2EventInfo`, the out-arguments
/// of `fmi3UpdateDiscreteStates`): the model has no state events, no iteration and never
/// changes its continuous states at an event; only the next time event.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventInfo {
    pub next_event_time: Option<f64>,
}

/// Why a call did not return fmi2OK.
#[derive(Debug, Clone, PartialEq)]
pub struct Fault {
    pub status: Status,
    pub message: String,
}

impl Fault {
    pub fn error(message: impl Into<String>) -> Self {
        Fault {
            status: Status::Error,
            message: message.into(),
        }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Fault {
            status: Status::Discard,
            message: message.into(),
        }
    }
    /// The call took effect, with a warning to log (e.g. a clamped input).
    fn warning(message: impl Into<String>) -> Self {
        Fault {
            status: Status::Warning,
            message: message.into(),
        }
    }
}

pub type Result<T> = std::result::Result<T, Fault>;

/// Communication time kept as `start + n·h` within runs of equal steps, so
/// thousands of steps do not accumulate round-off.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Clock {
    start: f64,
    step: f64,
    n: u64,
}

impl Clock {
    fn at(t: f64) -> Self {
        Clock {
            start: t,
            step: 0.0,
            n: 0,
        }
    }
    fn now(&self) -> f64 {
        self.start + self.n as f64 * self.step
    }
    fn after(&self, h: f64) -> Self {
        if h == self.step {
            Clock {
                n: self.n + 1,
                ..*self
            }
        } else {
            Clock {
                start: self.now(),
                step: h,
                n: 1,
            }
        }
    }
}

/// Everything an FMU state (fmi2GetFMUstate) captures.
#[derive(Clone)]
pub struct Core<M> {
    machine: Machine,
    store: Store,
    model: M,
    clock: Clock,
    stop_time: Option<f64>,
    last_successful_time: f64,
    /// fmi2Terminated: the model asks to end the simulation. A discarded step is a failure,
    /// not such a request (importers report it as the failure it is), so no model sets it.
    terminate_requested: bool,
    /// Inputs were set since the model last computed its outputs.
    inputs_changed: bool,
}

pub struct Instance<M: Model> {
    pub logger: Logger,
    version: Version,
    interface: Interface,
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0) the instance was created with; FMU
    /// state bytes are sealed with it.
    guid: String,
    core: Core<M>,
    /// What the last fmi2GetString handed out; valid until the next call.
    pub(crate) strings_out: Vec<std::ffi::CString>,
    /// The FMU states handed out and not yet freed; freed with the instance.
    pub(crate) states: StatePool<Core<M>>,
    /// The Real outputs, checked for finiteness after every step.
    outputs: Vec<Vr>,
    /// Their values before the step in progress, restored if it is discarded.
    outputs_before: Box<[f64]>,
    /// Where the check after a step copies them, in the same pass; it becomes
    /// `outputs_before` of the next step when every one is finite.
    outputs_after: Box<[f64]>,
    /// `outputs_before` holds the outputs in the store now: a completed step leaves them so,
    /// and anything else that may change them (initialization, refresh, reset, a restored FMU
    /// state, a step that did not complete) clears it, so the next step copies them first.
    before_is_current: bool,
    /// For each value reference, the closed interval of values a set between co-simulation
    /// steps stores as it is ([`Domain::window`](fmi2_schema::Domain::window)): a Real input
    /// whose domain makes one; an empty interval for every other variable.
    input_windows: Box<[[f64; 2]]>,
    /// Model Exchange: the continuous states, in the order of their derivatives in the table
    /// (the order of `Derivatives` / `ContinuousStateDerivative` in the XML), and those
    /// derivatives.
    continuous_states: Vec<Vr>,
    derivatives: Vec<Vr>,
}

fn fresh<M: Model>() -> Core<M> {
    let store = Store::from_table(M::VARIABLES);
    let model = M::new(&store);
    Core {
        machine: Machine::Instantiated,
        store,
        model,
        clock: Clock::at(0.0),
        stop_time: None,
        last_successful_time: 0.0,
        terminate_requested: false,
        inputs_changed: false,
    }
}

/// The message a panic carried.
pub(crate) fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Whether `vr` is a variable of `kind` in `M`'s table (the fast test of a get; a refusal is
/// worded by [`Instance::variable`]).
fn is_of_kind<M: Model>(vr: Vr, kind: Kind) -> bool {
    M::VARIABLES
        .get(vr as usize)
        .is_some_and(|v| v.kind == kind)
}

/// "co-simulation" or "Model Exchange", for messages.
fn interface_name(interface: Interface) -> &'static str {
    match interface {
        Interface::CoSimulation => "co-simulation",
        Interface::ModelExchange => "Model Exchange",
    }
}

/// Two times agree when both are finite and they differ by round-off of the larger one (an
/// infinite time would agree with any: `inf - t <= 1e-9 * inf`).
fn same_time(a: f64, b: f64) -> bool {
    a.is_finite() && b.is_finite() && (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// The continuous states of `table` (the variables a derivative names), in the order of
/// their derivatives, and those derivatives.
pub fn continuous_states(table: &[crate::Variable]) -> (Vec<Vr>, Vec<Vr>) {
    table
        .iter()
        .enumerate()
        .filter_map(|(i, d)| {
            let of = d.derivative_of?;
            let state = crate::variables::vr_by_name(table, of)?;
            Some((state, i as Vr))
        })
        .unzip()
}

impl<M: Model> Instance<M> {
    /// fmi2Instantiate, after the ABI has read its arguments.
    pub fn new(logger: Logger, fmu_type: i32, requested_guid: &str) -> Result<Self> {
        let interface = match fmu_type {
            t if t == crate::types::CO_SIMULATION => Interface::CoSimulation,
            t if t == crate::types::MODEL_EXCHANGE => Interface::ModelExchange,
            t => {
                return Err(Fault::error(format!(
                    "fmi2Instantiate: fmuType {t} is neither fmi2ModelExchange nor fmi2CoSimulation"
                )))
            }
        };
        Self::create(
            logger,
            Version::Fmi2,
            interface,
            &guid(&M::INFO, M::VARIABLES),
            requested_guid,
        )
    }

    /// An instance of `interface` driven through `version`'s entry points, if the importer's
    /// `requested` GUID or instantiation token is this binary's `expected` one and the model
    /// has the interface type.
    pub fn create(
        logger: Logger,
        version: Version,
        interface: Interface,
        expected: &str,
        requested: &str,
    ) -> Result<Self> {
        let function = match (version, interface) {
            (Version::Fmi2, _) => "fmi2Instantiate",
            (Version::Fmi3, Interface::CoSimulation) => "fmi3InstantiateCoSimulation",
            (Version::Fmi3, Interface::ModelExchange) => "fmi3InstantiateModelExchange",
        };
        if interface == Interface::ModelExchange && !M::INFO.model_exchange {
            return Err(Fault::error(format!(
                "{function}: {} supports co-simulation only, not Model Exchange",
                M::INFO.model_identifier
            )));
        }
        if requested != expected {
            let what = version.pick("GUID", "instantiationToken");
            return Err(Fault::error(format!(
                "{function}: {what} {requested:?} does not match this binary's {expected:?} (stale FMU?)"
            )));
        }
        let guid = expected.to_string();
        let (continuous_states, derivatives) = continuous_states(M::VARIABLES);
        let outputs: Vec<Vr> = (0..M::VARIABLES.len() as Vr)
            .filter(|&vr| {
                let v = &M::VARIABLES[vr as usize];
                v.kind == Kind::Real && v.causality == Causality::Output
            })
            .collect();
        let input_windows = M::VARIABLES
            .iter()
            .map(|v| match (v.kind, v.causality) {
                (Kind::Real, Causality::Input) => v.domain_of().window(),
                _ => None,
            })
            .map(|w| w.unwrap_or([f64::INFINITY, f64::NEG_INFINITY]))
            .collect();
        Ok(Instance {
            logger,
            version,
            interface,
            guid,
            core: fresh::<M>(),
            strings_out: Vec::new(),
            states: StatePool::default(),
            outputs_before: vec![0.0; outputs.len()].into(),
            outputs_after: vec![0.0; outputs.len()].into(),
            before_is_current: false,
            input_windows,
            outputs,
            continuous_states,
            derivatives,
        })
    }

    pub fn machine(&self) -> Machine {
        self.core.machine
    }

    pub fn version(&self) -> Version {
        self.version
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// Refuse a call outside its allowed states.
    pub fn require(&self, function: &str, allowed: u16) -> Result<()> {
        if self.core.machine as u16 & allowed == 0 {
            Err(Fault::error(format!(
                "{function}: Illegal call sequence (in state {:?}).",
                self.core.machine
            )))
        } else {
            Ok(())
        }
    }

    pub fn set_fatal(&mut self) {
        self.core.machine = Machine::Fatal;
    }

    /// The checks of a Model Exchange call (named `fmi2` in FMI 2.0, `fmi3` in FMI 3.0), allowed
    /// in `states`: its name in this instance's version, for the rest of the call's messages.
    fn model_exchange(&self, (fmi2, fmi3): Names, states: u16) -> Result<&'static str> {
        let f = self.version.pick(fmi2, fmi3);
        self.require_interface(f, Interface::ModelExchange)?;
        self.require(f, states)?;
        Ok(f)
    }

    /// Refuse a call that exists only for the other interface type (fmi2DoStep on a Model
    /// Exchange instance, fmi3SetTime on a co-simulation one).
    pub fn require_interface(&self, function: &str, interface: Interface) -> Result<()> {
        if self.interface == interface {
            Ok(())
        } else {
            Err(Fault::error(format!(
                "{function}: this instance was instantiated for {}, and {function} belongs to {}",
                interface_name(self.interface),
                interface_name(interface)
            )))
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        let f = self
            .version
            .pick("fmi2SetupExperiment", "fmi3EnterInitializationMode");
        self.require(f, INSTANTIATED)?;
        if !start.is_finite() || stop.is_some_and(|s| s.is_nan() || s < start) {
            return Err(Fault::error(format!(
                "{f}: startTime {start} and stopTime {stop:?} are not a valid interval"
            )));
        }
        self.core.clock = Clock::at(start);
        self.core.last_successful_time = start;
        self.core.stop_time = stop;
        Ok(())
    }

    fn initialize_model(&mut self, function: &str) -> Result<()> {
        self.before_is_current = false;
        self.core
            .store
            .check_settable(M::VARIABLES)
            .map_err(|e| Fault::error(format!("{function}: {e}")))?;
        let core = &mut self.core;
        core.model
            .initialize(&mut core.store, &self.logger)
            .map_err(|e| Fault::error(format!("{function}: {e}")))
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        let f = self
            .version
            .pick("fmi2EnterInitializationMode", "fmi3EnterInitializationMode");
        self.require(f, INSTANTIATED)?;
        self.core.machine = Machine::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let f = self
            .version
            .pick("fmi2ExitInitializationMode", "fmi3ExitInitializationMode");
        self.require(f, INIT)?;
        self.initialize_model(f)?;
        if let Some(bad) = self.non_finite(&self.outputs) {
            return Err(Fault::error(format!(
                "{f}: the initial output {bad} is not finite"
            )));
        }
        self.core.machine = match self.interface {
            Interface::CoSimulation => Machine::StepComplete,
            Interface::ModelExchange => Machine::EventMode,
        };
        self.logger
            .event(&format!("initialized at t = {}", self.core.clock.now()));
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        self.require(self.version.pick("fmi2Terminate", "fmi3Terminate"), RUNNING)?;
        self.core.machine = Machine::Terminated;
        Ok(())
    }

    /// Back to a freshly instantiated FMU: start values, time zero.
    pub fn reset(&mut self) -> Result<()> {
        self.require(self.version.pick("fmi2Reset", "fmi3Reset"), STATEFUL)?;
        self.core = fresh::<M>();
        self.before_is_current = false;
        Ok(())
    }

    fn variable(&self, function: &str, vr: Vr, kind: Kind) -> Result<&'static crate::Variable> {
        let v = M::VARIABLES
            .get(vr as usize)
            .ok_or_else(|| Fault::error(format!("{function}: unknown value reference {vr}")))?;
        if v.kind != kind {
            return Err(Fault::error(format!(
                "{function}: value reference {vr} ({}) is a {:?}, not a {kind:?}",
                v.name, v.kind
            )));
        }
        Ok(v)
    }

    /// Make computed values consistent with the values set before `vrs` are read: during
    /// initialization by re-running the model's initialization, between
    /// steps by its `refresh`.
    fn bring_up_to_date(&mut self, function: &str, vrs: &[Vr]) -> Result<()> {
        if self.core.machine == Machine::InitializationMode {
            self.initialize_model(function)?;
        } else if self.core.model.needs_refresh(vrs, self.core.inputs_changed) {
            let core = &mut self.core;
            core.model.refresh(&mut core.store);
            core.inputs_changed = false;
            self.before_is_current = false;
        }
        Ok(())
    }

    /// Read values; during initialization the model first recomputes what
    /// depends on values set since it last ran. `out` receives each value with
    /// its position in `vrs`, only once every one is known to be fine.
    pub fn get(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[Vr],
        out: &mut dyn FnMut(usize, &Value),
    ) -> Result<()> {
        self.get_each(function, kind, vrs, out)
    }

    /// [`Instance::get`] with `out` known at compile time (the C ABI's), so it is inlined.
    pub fn get_each(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[Vr],
        out: impl FnMut(usize, &Value),
    ) -> Result<()> {
        self.get_each_of(function, kind, vrs, false, out)
    }

    /// [`Instance::get_each`] in full: the state, then the usual read (finite Reals with
    /// nothing to recompute) in one pass over the values; anything else takes the checks in
    /// their order, each with its message: the kind of each reference (unless `kinds_known`:
    /// the caller has found every one a variable of `kind`, as the FMI 3.0 layer does with
    /// its finer check of types, which comes first), computed values brought up to date, a
    /// Real that is not finite.
    pub fn get_each_of(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[Vr],
        kinds_known: bool,
        mut out: impl FnMut(usize, &Value),
    ) -> Result<()> {
        self.require(function, READABLE)?;
        if kind == Kind::Real && self.read_current_finite_reals(vrs, &mut out) {
            return Ok(());
        }
        if !kinds_known {
            if let Some(&vr) = vrs.iter().find(|&&vr| !is_of_kind::<M>(vr, kind)) {
                return self.variable(function, vr, kind).map(|_| ());
            }
        }
        self.bring_up_to_date(function, vrs)?;
        if kind == Kind::Real {
            if let Some(bad) = self.non_finite(vrs) {
                return Err(Fault::discard(format!(
                    "{function}: {bad} is not finite with the values set"
                )));
            }
        }
        self.copy_out(vrs, out);
        Ok(())
    }

    /// The usual read of Reals, all of whose checks one pass over the values answers: in a
    /// state that allows reads, with nothing to recompute, every one of `vrs` a finite Real.
    /// Then `out` receives each value with its position in `vrs` and the answer is `true`;
    /// otherwise nothing is read, nothing changes, and the answer is `false` (the caller's
    /// checks word the refusal). A get that moves only Reals (fmi3GetFloat64) takes it before
    /// its own per-reference checks, which such a read passes by construction.
    pub fn read_current_finite_reals(&self, vrs: &[Vr], out: impl FnMut(usize, &Value)) -> bool {
        let current = self.core.machine as u16 & READABLE != 0
            && self.core.machine != Machine::InitializationMode
            && !self.core.model.needs_refresh(vrs, self.core.inputs_changed);
        if !(current && self.core.store.finite_reals(vrs)) {
            return false;
        }
        self.copy_out(vrs, out);
        true
    }

    /// Each value at `vrs` to `out`, with its position in `vrs`.
    fn copy_out(&self, vrs: &[Vr], mut out: impl FnMut(usize, &Value)) {
        let values = self.core.store.values();
        for (i, &vr) in vrs.iter().enumerate() {
            out(i, &values[vr as usize]);
        }
    }

    /// Write values, all or none: every reference and value is checked
    /// first. A Real input outside its `[min, max]` is clamped into it and
    /// the call ends with fmi2Warning; any other value that breaks its
    /// variable's bounds or rule is refused.
    pub fn set(&mut self, function: &str, kind: Kind, vrs: &[Vr], values: &[Value]) -> Result<()> {
        let n = vrs.len().min(values.len());
        self.set_each(function, kind, &vrs[..n], |i| Ok(values[i].clone()))
    }

    /// [`Instance::set`] with the value for `vrs[i]` made by `value(i)` (the C ABI converts
    /// the importer's array element), so a call builds no array of values. `value` is called
    /// for every position before anything is checked (a conversion error comes first), then
    /// again to check and to store: it must give the same answer each time.
    pub fn set_each(
        &mut self,
        function: &str,
        kind: Kind,
        vrs: &[Vr],
        value: impl Fn(usize) -> Result<Value>,
    ) -> Result<()> {
        if kind == Kind::Real && self.set_admitted_inputs(vrs, &value) {
            return Ok(());
        }
        self.require(function, SETTABLE)?;
        for i in 0..vrs.len() {
            value(i)?;
        }
        let machine = self.core.machine;
        let between_steps = matches!(
            machine,
            Machine::StepComplete | Machine::EventMode | Machine::ContinuousTimeMode
        );
        let mut clamped = Vec::new();
        for (i, &vr) in vrs.iter().enumerate() {
            let value = value(i)?;
            let v = self.variable(function, vr, kind)?;
            let allowed = match machine {
                // Between integrator steps only what the integrator sees continuously.
                Machine::ContinuousTimeMode => {
                    v.causality == Causality::Input && v.variability == Variability::Continuous
                }
                _ if between_steps => v.settable_between_steps(),
                _ => v.settable_at_init(),
            };
            if !allowed {
                let what = match v.causality {
                    Causality::Parameter => "a fixed parameter after initialization",
                    Causality::CalculatedParameter => "a calculated parameter",
                    Causality::Output => "an output",
                    Causality::Local => "a local variable",
                    Causality::Input => "an input",
                    Causality::Independent => "the independent variable",
                };
                return Err(Fault::error(format!(
                    "{function}: cannot set {} ({what})",
                    v.name
                )));
            }
            let why = match value {
                Value::Real(x) if v.causality == Causality::Input && x.is_finite() => {
                    let inside = v.clamp(x);
                    if inside != x {
                        clamped.push(format!(
                            "input {} = {x:e} is outside [{}, {}]: clamped to {inside}",
                            v.name,
                            v.min.unwrap_or(f64::NEG_INFINITY),
                            v.max.unwrap_or(f64::INFINITY)
                        ));
                    }
                    v.violation(inside)
                }
                ref other => v.value_violation(other),
            };
            if let Some(why) = why {
                return Err(Fault::error(format!("{function}: {why}")));
            }
        }
        let store = self.core.store.values_mut();
        for (i, &vr) in vrs.iter().enumerate() {
            let v = &M::VARIABLES[vr as usize];
            store[vr as usize] = match value(i)? {
                Value::Real(x) if v.causality == Causality::Input => Value::Real(v.clamp(x)),
                other => other,
            };
        }
        self.core.inputs_changed |= between_steps;
        if clamped.is_empty() {
            Ok(())
        } else {
            Err(Fault::warning(format!(
                "{function}: {}",
                clamped.join("; ")
            )))
        }
    }

    /// The usual set of Reals, all of whose checks one pass answers: between co-simulation
    /// steps, every one of `vrs` a Real input and its value inside the input's domain (so
    /// nothing is clamped or refused). Then the values are stored, as [`Instance::set_each`]
    /// stores them, and the answer is `true`; otherwise nothing changes and the answer is
    /// `false` (the full checks word the refusal or the warning).
    fn set_admitted_inputs(&mut self, vrs: &[Vr], value: &impl Fn(usize) -> Result<Value>) -> bool {
        if self.core.machine != Machine::StepComplete {
            return false;
        }
        let real = |i: usize| match value(i) {
            Ok(Value::Real(x)) => x,
            _ => f64::NAN,
        };
        let windows = &self.input_windows;
        let admitted = |i: usize, vr: Vr| {
            let x = real(i);
            windows
                .get(vr as usize)
                .is_some_and(|&[lo, hi]| lo <= x && x <= hi)
        };
        if !vrs.iter().enumerate().all(|(i, &vr)| admitted(i, vr)) {
            return false;
        }
        let store = self.core.store.values_mut();
        for (i, &vr) in vrs.iter().enumerate() {
            if let Value::Real(slot) = &mut store[vr as usize] {
                *slot = real(i);
            }
        }
        self.core.inputs_changed = true;
        true
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> Result<()> {
        let f = self.version.pick("fmi2DoStep", "fmi3DoStep");
        self.require_interface(f, Interface::CoSimulation)?;
        self.require(f, STEP_COMPLETE)?;
        let now = self.core.clock.now();
        if h.is_nan() || h <= 0.0 || !h.is_finite() {
            return Err(Fault::error(format!(
                "{f}: communicationStepSize {h} must be > 0"
            )));
        }
        if !same_time(current, now) {
            return Err(Fault::error(format!(
                "{f}: currentCommunicationPoint {current} is not the current time {now}"
            )));
        }
        let next = self.core.clock.after(h);
        if next.now() <= now {
            return Err(Fault::error(format!(
                "{f}: communicationStepSize {h:e} is below the precision of t = {now:e}: the step would not advance time"
            )));
        }
        if let Some(stop) = self.core.stop_time {
            if next.now() > stop && !same_time(next.now(), stop) {
                return Err(Fault::error(format!(
                    "{f}: a step to t = {} passes the stopTime {stop}",
                    next.now()
                )));
            }
        }
        if !self.before_is_current {
            self.core
                .store
                .reals_into(&self.outputs, &mut self.outputs_before);
        }
        // Until the check after the step says otherwise, the store is ahead of the copy.
        self.before_is_current = false;
        let core = &mut self.core;
        let step = core
            .model
            .do_step(&mut core.store, now, next.now() - now, &self.logger)
            .map(|step| match step {
                Step::Done => self.non_finite_output(now, next.now()),
                discard => discard,
            });
        let core = &mut self.core;
        match step {
            Ok(Step::Done) => {
                core.inputs_changed = false;
                core.clock = next;
                core.last_successful_time = next.now();
                Ok(())
            }
            Ok(Step::Discard { reached, reason }) => {
                core.machine = Machine::StepFailed;
                core.last_successful_time = reached;
                Err(Fault::discard(format!("{f}: {reason}")))
            }
            Err(e) => {
                core.machine = Machine::Error;
                Err(Fault::error(format!("{f} at t = {now}: {e}")))
            }
        }
    }

    /// `name = value` of the first Real of `vrs` that is not finite.
    fn non_finite(&self, vrs: &[Vr]) -> Option<String> {
        let store = &self.core.store;
        let vr = store.first_non_finite(vrs)?;
        Some(format!(
            "{} = {}",
            M::VARIABLES[vr as usize].name,
            store.real(vr)
        ))
    }

    /// After a completed step: a discard naming the first output that is
    /// not finite, with every output back at its value before the step.
    fn non_finite_output(&mut self, t: f64, t_next: f64) -> Step {
        let store = &mut self.core.store;
        let Some(vr) = store.finite_into(&self.outputs, &mut self.outputs_after) else {
            std::mem::swap(&mut self.outputs_before, &mut self.outputs_after);
            self.before_is_current = true;
            return Step::Done;
        };
        let reason = format!(
            "output {} = {} is not finite after the step from t = {t} to {t_next}; the step is discarded",
            M::VARIABLES[vr as usize].name,
            store.real(vr)
        );
        for (&vr, &x) in self.outputs.iter().zip(&self.outputs_before) {
            store.set_real(vr, x);
        }
        Step::Discard { reached: t, reason }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.core.last_successful_time
    }

    pub fn terminate_requested(&self) -> bool {
        self.core.terminate_requested
    }

    pub fn get_state(&self) -> Result<Core<M>> {
        self.require(
            self.version.pick("fmi2GetFMUstate", "fmi3GetFMUState"),
            STATEFUL,
        )?;
        Ok(self.core.clone())
    }

    pub fn set_state(&mut self, state: &Core<M>) -> Result<()> {
        let f = self.version.pick("fmi2SetFMUstate", "fmi3SetFMUState");
        self.require(f, STATEFUL)?;
        if !state.machine.belongs_to(self.interface) {
            return Err(Fault::error(format!(
                "{f}: the FMU state is in {:?}, a state of no {} instance",
                state.machine,
                interface_name(self.interface)
            )));
        }
        self.core = state.clone();
        self.before_is_current = false;
        Ok(())
    }

    pub fn serialize(&self, state: &Core<M>) -> Vec<u8> {
        let mut w = Writer::default();
        w.u8(state.machine.code());
        w.f64(state.clock.start);
        w.f64(state.clock.step);
        w.u64(state.clock.n);
        w.u8(state.stop_time.is_some() as u8);
        w.f64(state.stop_time.unwrap_or(0.0));
        w.f64(state.last_successful_time);
        w.u8(state.terminate_requested as u8);
        w.u8(state.inputs_changed as u8);
        w.u32(state.store.values().len() as u32);
        for v in state.store.values() {
            w.value(v);
        }
        let mut m = Writer::default();
        state.model.save(&mut m);
        w.u32(M::STATE_VERSION);
        w.bytes(&m.into_bytes());
        seal(&self.guid, &w.into_bytes())
    }

    /// The FMU state in `bytes`, checked as far as the layer can: frame,
    /// GUID, the model's state version, every Real finite, every input and
    /// parameter inside its bounds and rule, and a model that restores
    /// without panicking. A refusal leaves this instance as it was.
    pub fn deserialize(&self, bytes: &[u8]) -> std::result::Result<Core<M>, String> {
        let mut r = Reader::new(open(&self.guid, bytes)?);
        let machine = Machine::from_code(r.u8()?)?;
        if machine == Machine::Fatal {
            return Err("FMU state is in the fatal state, which cannot be restored".into());
        }
        if !machine.belongs_to(self.interface) {
            return Err(format!(
                "FMU state is in {machine:?}, a state of no {} instance",
                interface_name(self.interface)
            ));
        }
        let clock = Clock {
            start: r.f64()?,
            step: r.f64()?,
            n: r.u64()?,
        };
        let has_stop = r.u8()? != 0;
        let stop = r.f64()?;
        let last_successful_time = r.f64()?;
        let times = [clock.start, clock.step, stop, last_successful_time];
        if times.iter().any(|t| !t.is_finite()) || clock.step < 0.0 || !clock.now().is_finite() {
            return Err("FMU state has a time that is not finite".into());
        }
        let terminate_requested = r.u8()? != 0;
        let inputs_changed = r.u8()? != 0;
        let n = r.u32()? as usize;
        let mut store = Store::from_table(M::VARIABLES);
        if n != store.values().len() {
            return Err(format!(
                "FMU state has {n} variables, this FMU {}",
                store.values().len()
            ));
        }
        for (slot, var) in store.values_mut().iter_mut().zip(M::VARIABLES) {
            let v = r.value()?;
            if std::mem::discriminant(&v) != std::mem::discriminant(slot) {
                return Err(format!(
                    "FMU state has a value of the wrong type for {}",
                    var.name
                ));
            }
            if let Value::Real(x) = v {
                if !x.is_finite() {
                    return Err(format!("FMU state has {} = {x}, not finite", var.name));
                }
            }
            *slot = v;
        }
        store
            .check_settable(M::VARIABLES)
            .map_err(|e| format!("FMU state: {e}"))?;
        let version = r.u32()?;
        if version != M::STATE_VERSION {
            return Err(format!(
                "FMU state was saved by {} state layout {version}, this binary has layout {}",
                M::INFO.model_identifier,
                M::STATE_VERSION
            ));
        }
        let model_bytes = r.bytes()?;
        if !r.finished() {
            return Err("FMU state has trailing bytes".into());
        }
        let model = std::panic::catch_unwind(AssertUnwindSafe(|| {
            let mut model = M::new(&store);
            let mut mr = Reader::new(model_bytes);
            model.restore(&store, &mut mr)?;
            if mr.finished() {
                Ok(model)
            } else {
                Err("FMU state has trailing bytes in the model's part".to_string())
            }
        }))
        .map_err(|p| format!("the model cannot restore this state: {}", panic_text(&*p)))??;
        Ok(Core {
            machine,
            store,
            model,
            clock,
            stop_time: has_stop.then_some(stop),
            last_successful_time,
            terminate_requested,
            inputs_changed,
        })
    }

    /// Model Exchange: the number of continuous states.
    pub fn n_states(&self) -> usize {
        self.continuous_states.len()
    }

    /// Model Exchange: `n`, the importer's count of continuous states (or event
    /// indicators, `expected`), must be the model's.
    fn require_count(&self, function: &str, what: &str, n: usize, expected: usize) -> Result<()> {
        if n == expected {
            Ok(())
        } else {
            Err(Fault::error(format!(
                "{function}: {what} is {n}, but this FMU has {expected}"
            )))
        }
    }

    /// Model Exchange: fmi2SetTime / fmi3SetTime.
    pub fn set_time(&mut self, t: f64) -> Result<()> {
        const F: Names = ("fmi2SetTime", "fmi3SetTime");
        let f = self.model_exchange(F, EVENT | CONTINUOUS)?;
        if !t.is_finite() {
            return Err(Fault::error(format!("{f}: time {t} is not finite")));
        }
        self.core.clock = Clock::at(t);
        self.core.last_successful_time = t;
        Ok(())
    }

    /// Model Exchange: the current time (as set by the importer).
    pub fn time(&self) -> f64 {
        self.core.clock.now()
    }

    /// Model Exchange: fmi2SetContinuousStates / fmi3SetContinuousStates. Every value must be
    /// finite; the model then recomputes what it computes from the states.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<()> {
        const F: Names = ("fmi2SetContinuousStates", "fmi3SetContinuousStates");
        let f = self.model_exchange(F, CONTINUOUS)?;
        self.require_count(f, "nx", x.len(), self.continuous_states.len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(Fault::error(format!(
                "{f}: {} = {} is not finite",
                M::VARIABLES[self.continuous_states[i] as usize].name,
                x[i]
            )));
        }
        let core = &mut self.core;
        for (&vr, &v) in self.continuous_states.iter().zip(x) {
            core.store.set_real(vr, v);
        }
        core.model.states_set(&mut core.store);
        Ok(())
    }

    /// Model Exchange: the continuous states (`derivatives = false`) or their derivatives,
    /// as fmi2GetContinuousStates / fmi2GetDerivatives (and their FMI 3.0 names) return them.
    pub fn continuous(&mut self, derivatives: bool, out: &mut [f64]) -> Result<()> {
        let f = match (derivatives, self.version) {
            (false, v) => v.pick("fmi2GetContinuousStates", "fmi3GetContinuousStates"),
            (true, v) => v.pick("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
        };
        self.require_interface(f, Interface::ModelExchange)?;
        self.require_count(f, "nx", out.len(), self.continuous_states.len())?;
        let vrs = std::mem::take(if derivatives {
            &mut self.derivatives
        } else {
            &mut self.continuous_states
        });
        let read = self.get_each(f, Kind::Real, &vrs, |i, v| {
            if let Value::Real(x) = v {
                out[i] = *x;
            }
        });
        *(if derivatives {
            &mut self.derivatives
        } else {
            &mut self.continuous_states
        }) = vrs;
        read
    }

    /// Model Exchange: the nominal values of the continuous states (all 1: the states are in
    /// SI units of the order of one).
    pub fn nominals(&self, out: &mut [f64]) -> Result<()> {
        const F: Names = (
            "fmi2GetNominalsOfContinuousStates",
            "fmi3GetNominalsOfContinuousStates",
        );
        let f = self.model_exchange(F, READABLE)?;
        self.require_count(f, "nx", out.len(), self.continuous_states.len())?;
        out.fill(1.0);
        Ok(())
    }

    /// Model Exchange: the event indicators: there are none.
    pub fn event_indicators(&self, n: usize) -> Result<()> {
        const F: Names = ("fmi2GetEventIndicators", "fmi3GetEventIndicators");
        let f = self.model_exchange(F, READABLE)?;
        self.require_count(f, "the number of event indicators", n, 0)
    }

    /// Model Exchange: fmi2EnterEventMode / fmi3EnterEventMode.
    pub fn enter_event_mode(&mut self) -> Result<()> {
        const F: Names = ("fmi2EnterEventMode", "fmi3EnterEventMode");
        self.model_exchange(F, EVENT | CONTINUOUS)?;
        self.core.machine = Machine::EventMode;
        Ok(())
    }

    /// Model Exchange, in Event Mode: fmi2NewDiscreteStates / fmi3UpdateDiscreteStates. The
    /// model handles the time events due now and says when its next one is.
    pub fn update_discrete_states(&mut self) -> Result<EventInfo> {
        const F: Names = ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates");
        let f = self.model_exchange(F, EVENT)?;
        let now = self.core.clock.now();
        let core = &mut self.core;
        core.model
            .check_time_events(&core.store, now)
            .map_err(|e| Fault::error(format!("{f}: {e}")))?;
        let next_event_time = core.model.time_event(&mut core.store, now);
        Ok(EventInfo { next_event_time })
    }

    /// Model Exchange: fmi2EnterContinuousTimeMode / fmi3EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> Result<()> {
        const F: Names = ("fmi2EnterContinuousTimeMode", "fmi3EnterContinuousTimeMode");
        self.model_exchange(F, EVENT)?;
        self.core.machine = Machine::ContinuousTimeMode;
        Ok(())
    }

    /// Model Exchange: fmi2CompletedIntegratorStep / fmi3CompletedIntegratorStep. There are
    /// no step events, and the model never asks to terminate.
    pub fn completed_integrator_step(&mut self) -> Result<()> {
        const F: Names = ("fmi2CompletedIntegratorStep", "fmi3CompletedIntegratorStep");
        self.model_exchange(F, CONTINUOUS)?;
        Ok(())
    }

    /// fmi2GetDirectionalDerivative: unknowns are outputs or state
    /// derivatives, knowns are inputs or states.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[Vr],
        knowns: &[Vr],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<()> {
        let f = self.version.pick(
            "fmi2GetDirectionalDerivative",
            "fmi3GetDirectionalDerivative",
        );
        self.require(f, READABLE)?;
        if !M::INFO.provides_directional_derivative {
            return Err(Fault::error(format!(
                "{f}: providesDirectionalDerivative is false: no directional derivatives"
            )));
        }
        let table = M::VARIABLES;
        let is_state = |name: &str| table.iter().any(|d| d.derivative_of == Some(name));
        for &vr in unknowns {
            let v = self.variable(f, vr, Kind::Real)?;
            if v.causality != Causality::Output && v.derivative_of.is_none() {
                return Err(Fault::error(format!(
                    "{f}: {} is neither an output nor a state derivative",
                    v.name
                )));
            }
        }
        for (&vr, s) in knowns.iter().zip(seed) {
            let v = self.variable(f, vr, Kind::Real)?;
            if v.causality != Causality::Input && !is_state(v.name) {
                return Err(Fault::error(format!(
                    "{f}: {} is neither an input nor a state",
                    v.name
                )));
            }
            if !s.is_finite() {
                return Err(Fault::error(format!(
                    "{f}: seed for {} is not finite",
                    v.name
                )));
            }
        }
        self.bring_up_to_date(f, unknowns)?;
        self.core
            .model
            .directional_derivative(&self.core.store, unknowns, knowns, seed, out)
            .map_err(|e| Fault::error(format!("{f}: {e}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_fault;
    use crate::{vr, Experiment, ModelInfo, Variable};

    /// `y = a` when an input is set (refresh, counted), `y = 10 a k` after a step: a step with
    /// a huge `k` makes `y` infinite; `n` counts the steps. Only `y` needs a refresh, by the
    /// default `needs_refresh`: it declares that it depends on `a`, while `n` declares that it
    /// depends on no input and the inputs are read as set.
    #[derive(Clone, Default)]
    struct Feedthrough {
        refreshes: u32,
    }

    const TABLE: &[Variable] = &[
        Variable::input("a", 1.0),
        Variable::input("k", 1.0),
        Variable::output("y", &["a"]),
        Variable::output("n", &[]),
    ];
    const A: Vr = vr(TABLE, "a");
    const K: Vr = vr(TABLE, "k");
    const Y: Vr = vr(TABLE, "y");
    const N: Vr = vr(TABLE, "n");

    impl Model for Feedthrough {
        const INFO: ModelInfo = ModelInfo::new(
            "Feedthrough",
            "y = a, stepped to 10 a k",
            Experiment::new(0.0, 1.0, 0.1),
        );
        const VARIABLES: &'static [Variable] = TABLE;
        const STATE_VERSION: u32 = 1;
        fn new(_: &Store) -> Self {
            Feedthrough::default()
        }
        fn initialize(&mut self, store: &mut Store, _: &Logger) -> std::result::Result<(), String> {
            store.set_real(Y, store.real(A));
            Ok(())
        }
        fn do_step(
            &mut self,
            s: &mut Store,
            _: f64,
            _: f64,
            _: &Logger,
        ) -> std::result::Result<Step, String> {
            s.set_real(Y, 10.0 * s.real(A) * s.real(K));
            s.set_real(N, s.real(N) + 1.0);
            Ok(Step::Done)
        }
        fn refresh(&mut self, store: &mut Store) {
            store.set_real(Y, store.real(A));
            self.refreshes += 1;
        }
    }

    fn y(inst: &mut Instance<Feedthrough>) -> f64 {
        get(inst, Y)
    }

    fn set(inst: &mut Instance<Feedthrough>, vr: Vr, x: f64) {
        inst.set("set", Kind::Real, &[vr], &[Value::Real(x)])
            .unwrap();
    }

    fn running() -> Instance<Feedthrough> {
        let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
        let guid = guid(&Feedthrough::INFO, TABLE);
        let mut inst =
            Instance::<Feedthrough>::new(logger, crate::types::CO_SIMULATION, &guid).unwrap();
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        inst
    }

    fn get(inst: &mut Instance<Feedthrough>, vr: Vr) -> f64 {
        let mut got = f64::NAN;
        inst.get("get", Kind::Real, &[vr], &mut |_, v| {
            if let Value::Real(x) = v {
                got = *x;
            }
        })
        .unwrap();
        got
    }

    /// A step from t = 0.1 with `k` so large that `y` overflows is discarded and leaves `y` at
    /// `expected` in the store (read there: a get after the discard would refresh).
    fn assert_a_step_to_inf_leaves(inst: &mut Instance<Feedthrough>, expected: f64, why: &str) {
        set(inst, K, 1.7e308);
        assert_eq!(inst.do_step(0.1, 0.1).unwrap_err().status, Status::Discard);
        assert_eq!(inst.core.store.real(Y), expected, "{why}");
    }

    /// The outputs a discarded step restores are those in the store when it began, also when
    /// something other than a step changed them after the last step (the copy a completed step
    /// leaves is then stale).
    #[test]
    fn a_discarded_step_restores_the_outputs_as_they_were_when_it_began() {
        let mut inst = running();
        set(&mut inst, K, 2.0);
        inst.do_step(0.0, 0.1).unwrap();
        assert_eq!(y(&mut inst), 20.0);
        let after_first = inst.get_state().unwrap();
        // A refresh changes y between steps.
        set(&mut inst, A, 3.0);
        assert_eq!(y(&mut inst), 3.0);
        assert_a_step_to_inf_leaves(&mut inst, 3.0, "the refreshed value, not the step's");
        // A restored FMU state changes y too.
        inst.set_state(&after_first).unwrap();
        set(&mut inst, K, 5.0);
        inst.do_step(0.1, 0.1).unwrap();
        assert_eq!(y(&mut inst), 50.0);
        inst.set_state(&after_first).unwrap();
        assert_a_step_to_inf_leaves(&mut inst, 20.0, "the restored value, not the last step's");
    }

    /// A communication point that is not the current time is refused, an infinite one too,
    /// and the instance steps on from where it was.
    #[test]
    fn a_step_from_another_time_is_refused_an_infinite_one_too() {
        let mut inst = running();
        inst.do_step(0.0, 0.1).unwrap();
        for t in [0.0, 0.2, f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
            assert_fault(
                inst.do_step(t, 0.1),
                Status::Error,
                "is not the current time 0.1",
            );
        }
        inst.do_step(0.1, 0.1).unwrap();
    }

    /// A read after a set between steps refreshes only when it asks for a value that may
    /// depend directly on an input (here `y`, not the inputs nor `n`).
    #[test]
    fn a_read_refreshes_only_for_the_values_that_need_it() {
        let mut inst = running();
        inst.do_step(0.0, 0.1).unwrap();
        set(&mut inst, A, 3.0);
        let before = inst.core.model.refreshes;
        assert_eq!(get(&mut inst, A), 3.0);
        assert_eq!(get(&mut inst, K), 1.0);
        assert_eq!(get(&mut inst, N), 1.0);
        assert_eq!(
            inst.core.model.refreshes, before,
            "the inputs are read as set, n as the step left it"
        );
        assert_eq!(y(&mut inst), 3.0);
        assert_eq!(y(&mut inst), 3.0);
        assert_eq!(
            inst.core.model.refreshes,
            before + 1,
            "y computed once, when read"
        );
    }
}
