//! The illegal-call matrix: each of the 34 functions, with valid arguments,
//! in each state an FMU reaches, checked against the FMI 2.0 co-simulation
//! state table (section 4.2.4).
//!
//! A call outside its states must return fmi2Error and leave the state as
//! it was; a call inside them must return what the standard requires of an
//! FMU with these capabilities and move the machine where the table says.
//! The parent drives one instance into each state and forks a child per
//! function, so every call meets exactly that state.
//!
//! The frame, the check of a call against its row and the calls whose arguments mean the same
//! in both versions serve [`matrix3`](crate::matrix3) too; what differs is each version's
//! [`Matrixed`] impl and its table of rows.

use crate::child;
use crate::description::Description;
use crate::driver::{last_log, log_lines, Driven, Inst, State, StateFn, STATES};
use crate::fmi::{Fmu, FmuState, Status, DISCARD, ERROR, FATAL, OK};
use crate::tally::{Findings, Tally};
use std::ffi::{c_char, c_int, CStr};
use std::time::Duration;

use State::*;

/// Every state.
pub const ALL: &[State] = &STATES;
pub const READABLE: &[State] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
pub const SETTABLE: &[State] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[State] = &[StepComplete, StepFailed, Terminated];
const OUTPUT_DERIVATIVES: &[State] = &[StepComplete, StepFailed, Terminated, Error];

/// One row of the state table (of either version).
pub struct Row {
    pub function: &'static str,
    /// The states the call is allowed in.
    pub legal: &'static [State],
    /// Status of a legal call with valid arguments (`None`: OK if the FMU provides
    /// directional derivatives, else Error).
    pub expect: Option<Status>,
    /// The state after a legal call (`None`: unchanged).
    pub next: Option<State>,
}

pub const fn row(
    function: &'static str,
    legal: &'static [State],
    expect: Status,
    next: Option<State>,
) -> Row {
    Row {
        function,
        legal,
        expect: Some(expect),
        next,
    }
}

/// The row of GetDirectionalDerivative: legal where values may be read, its status the
/// capability's.
pub const fn directional_derivative(function: &'static str) -> Row {
    Row {
        function,
        legal: READABLE,
        expect: None,
        next: None,
    }
}

/// The 34 functions. fmi2Error in the error state is kept for Get*
/// (the standard allows reading values there for debugging). A function
/// for a capability this FMU lacks answers fmi2Error with a log line
/// (as the Modelica Reference-FMUs), a status kind it cannot report
/// fmi2Discard (as the standard says of the fmi2Get*Status functions).
pub const ROWS: [Row; 34] = [
    row("fmi2GetTypesPlatform", ALL, OK, None),
    row("fmi2GetVersion", ALL, OK, None),
    row("fmi2SetDebugLogging", ALL, OK, None),
    row("fmi2Instantiate", ALL, OK, None),
    row("fmi2FreeInstance", ALL, OK, None),
    row("fmi2SetupExperiment", &[Instantiated], OK, None),
    row(
        "fmi2EnterInitializationMode",
        &[Instantiated],
        OK,
        Some(InitializationMode),
    ),
    row(
        "fmi2ExitInitializationMode",
        &[InitializationMode],
        OK,
        Some(StepComplete),
    ),
    row(
        "fmi2Terminate",
        &[StepComplete, StepFailed],
        OK,
        Some(Terminated),
    ),
    row("fmi2Reset", ALL, OK, Some(Instantiated)),
    row("fmi2GetReal", READABLE, OK, None),
    row("fmi2GetInteger", READABLE, OK, None),
    row("fmi2GetBoolean", READABLE, OK, None),
    row("fmi2GetString", READABLE, OK, None),
    row("fmi2SetReal", SETTABLE, OK, None),
    row("fmi2SetInteger", SETTABLE, OK, None),
    row("fmi2SetBoolean", SETTABLE, OK, None),
    row("fmi2SetString", SETTABLE, OK, None),
    row("fmi2GetFMUstate", ALL, OK, None),
    row("fmi2SetFMUstate", ALL, OK, None),
    row("fmi2FreeFMUstate", ALL, OK, None),
    row("fmi2SerializedFMUstateSize", ALL, OK, None),
    row("fmi2SerializeFMUstate", ALL, OK, None),
    row("fmi2DeSerializeFMUstate", ALL, OK, None),
    directional_derivative("fmi2GetDirectionalDerivative"),
    row("fmi2SetRealInputDerivatives", SETTABLE, ERROR, None),
    row(
        "fmi2GetRealOutputDerivatives",
        OUTPUT_DERIVATIVES,
        ERROR,
        None,
    ),
    row("fmi2DoStep", &[StepComplete], OK, None),
    row("fmi2CancelStep", &[StepComplete, StepFailed], ERROR, None),
    row("fmi2GetStatus", STATUS, DISCARD, None),
    row("fmi2GetRealStatus", STATUS, OK, None),
    row("fmi2GetIntegerStatus", STATUS, DISCARD, None),
    row("fmi2GetBooleanStatus", STATUS, OK, None),
    row("fmi2GetStringStatus", STATUS, DISCARD, None),
];

/// What a version's matrix does its own way.
pub trait Matrixed: Driven {
    /// Call `function` (one of the version's rows, not an FMU-state function) with valid
    /// arguments on the instance in `state`.
    fn call(&mut self, function: &str, state: State) -> Status;
    /// The log lines a call must have written (`new`, since the call began).
    fn check_log(f: &mut Findings, call: &Answer, new: &[String]);
}

/// A call of the matrix and what the state table makes of it.
pub struct Answer<'r> {
    pub row: &'r Row,
    pub state: State,
    /// The row allows the call in `state`.
    pub legal: bool,
    pub status: Status,
    /// What the table requires.
    pub expected: Status,
}

/// A string function's result as a status: OK when it is `want`.
///
/// # Safety
/// `p` is null or a NUL-terminated string (what the FMU returns).
pub unsafe fn string_status(p: *const c_char, want: &str) -> Status {
    // SAFETY: the caller's string, or null.
    if !p.is_null() && unsafe { CStr::from_ptr(p) }.to_str() == Ok(want) {
        OK
    } else {
        ERROR
    }
}

/// The status of instantiating another instance beside the one under test (freed again).
pub fn instantiate_another<I: Driven>(other: Result<I, String>) -> Status {
    match other {
        Ok(other) => {
            other.free();
            OK
        }
        Err(_) => ERROR,
    }
}

/// The value references of the first output and the first input of type `kind` (0 where
/// there is none).
pub fn first_floats(d: &Description, kind: &str) -> (u32, u32) {
    let first = |causality| d.of(kind, causality).next().map_or(0, |v| v.vr);
    (first("output"), first("input"))
}

/// The first value reference of a `kind` variable and a count of 1; `(0, 0)`, an empty call,
/// when the FMU has none.
pub fn first(d: &Description, kind: &str) -> (u32, usize) {
    let vr = d.variables.iter().find(|v| v.kind == kind).map(|v| v.vr);
    vr.map_or((0, 0), |vr| (vr, 1))
}

/// The first `kind` variable settable in `state`, its start value as a number and a count
/// of 1; `(0, 0.0, 0)`, an empty call, when the FMU has none.
pub fn settable(d: &Description, kind: &str, state: State) -> (u32, f64, usize) {
    d.settable(kind, state == StepComplete)
        .map_or((0, 0.0, 0), |(vr, x)| (vr, x, 1))
}

/// The FMU-state function `function` of either version (`None`: `function` is not one): a
/// state is got where the function needs one, and freed.
pub fn call_fmu_state<I: Driven>(inst: &mut I, function: &str) -> Option<Status> {
    let f = StateFn::ALL
        .into_iter()
        .find(|&f| inst.state_name(f) == function)?;
    let mut s: FmuState = std::ptr::null_mut();
    // SAFETY: valid slots, and buffers as long as passed.
    unsafe {
        let got = inst.get_fmu_state(&mut s);
        let st = match f {
            StateFn::Get => got,
            StateFn::Set => inst.set_fmu_state(s),
            StateFn::Free => return Some(inst.free_fmu_state(&mut s)),
            StateFn::Size => inst.serialized_size(s, &mut 0),
            StateFn::Serialize => {
                let n = inst.serialize_state(s).unwrap_or_default().len();
                inst.serialize_into(s, vec![0u8; n.max(1)].as_mut_ptr(), n)
            }
            StateFn::Deserialize => {
                let bytes = inst.serialize_state(s).unwrap_or_default();
                let mut fresh: FmuState = std::ptr::null_mut();
                let st = inst.deserialize(bytes.as_ptr(), bytes.len(), &mut fresh);
                inst.free_fmu_state(&mut fresh);
                st
            }
        };
        inst.free_fmu_state(&mut s);
        Some(st)
    }
}

/// The case of `row` on an instance in `state`, run in this process.
fn check<I: Matrixed>(inst: &mut I, row: &Row, state: State) -> Findings {
    let mut f = Findings::default();
    let logged_before = log_lines().len();
    let status =
        call_fmu_state(inst, row.function).unwrap_or_else(|| inst.call(row.function, state));
    if row.function == inst.name("FreeInstance") {
        return f;
    }
    let legal = row.legal.contains(&state);
    let expected = if !legal {
        ERROR
    } else {
        row.expect
            .unwrap_or(if inst.description().provides_directional_derivatives {
                OK
            } else {
                ERROR
            })
    };
    if status == FATAL {
        f.fatal(format!("{} in {state:?}: {}", row.function, last_log()));
    } else if status != expected {
        f.wrong(format!(
            "{} in {state:?} returned {}, the state table requires {}: {}",
            row.function,
            inst.status_name(status),
            inst.status_name(expected),
            last_log()
        ));
    }
    let lines = log_lines();
    let new = lines.get(logged_before..).unwrap_or_default();
    let answer = Answer {
        row,
        state,
        legal,
        status,
        expected,
    };
    I::check_log(&mut f, &answer, new);
    let want = if legal {
        row.next.unwrap_or(state)
    } else {
        state
    };
    match inst.machine() {
        Some(now) if now == want => {}
        now => f.wrong(format!(
            "{} in {state:?} left the instance in {now:?}, not {want:?}",
            row.function
        )),
    }
    f
}

/// For every FMU (of either version, `id` names it) and state: a fresh instance from `new`
/// driven there, then the check of each row on it, each in a child forked from that instance
/// (so every call meets exactly that state), then FreeInstance.
pub fn each_state<'f, F, I: Matrixed>(
    fmus: &'f [F],
    id: impl Fn(&F) -> String,
    new: impl Fn(&'f F) -> Result<I, String>,
    rows: &[Row],
    timeout: Duration,
) -> Tally {
    let mut tally = Tally::default();
    for fmu in fmus {
        let id = id(fmu);
        for state in STATES {
            let mut inst = match new(fmu) {
                Ok(i) => i,
                Err(e) => {
                    tally.details.push(format!("{id}: {e}"));
                    tally.crashes += 1;
                    continue;
                }
            };
            if let Err(e) = inst.reach(state) {
                tally.wrong_status += 1;
                tally
                    .details
                    .push(format!("{id}: cannot reach {state:?}: {e}"));
                inst.free();
                continue;
            }
            for row in rows {
                let outcome = child::run(timeout, || check(&mut inst, row, state).into_text());
                tally.add(&format!("{id} {} in {state:?}", row.function), outcome);
            }
            inst.free();
        }
    }
    tally
}

/// Every row in every state, for every FMU.
pub fn run(fmus: &[Fmu], timeout: Duration) -> Tally {
    let id = |f: &Fmu| f.description.model_identifier.clone();
    each_state(fmus, id, Inst::new, &ROWS, timeout)
}

impl Matrixed for Inst<'_> {
    fn call(&mut self, function: &str, state: State) -> Status {
        let (api, c, d) = (self.fmu.api, self.c, &self.fmu.description);
        let (real_out, real_in) = first_floats(d, "Real");
        // SAFETY: a live instance; every array holds as many elements as passed.
        unsafe {
            match function {
                "fmi2GetTypesPlatform" => string_status((api.get_types_platform)(), "default"),
                "fmi2GetVersion" => string_status((api.get_version)(), "2.0"),
                "fmi2SetDebugLogging" => (api.set_debug_logging)(c, 1, 0, std::ptr::null()),
                "fmi2Instantiate" => instantiate_another(Inst::new(self.fmu)),
                "fmi2FreeInstance" => {
                    (api.free_instance)(c);
                    OK
                }
                "fmi2SetupExperiment" => (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
                "fmi2EnterInitializationMode" => (api.enter_initialization_mode)(c),
                "fmi2ExitInitializationMode" => (api.exit_initialization_mode)(c),
                "fmi2Terminate" => (api.terminate)(c),
                "fmi2Reset" => (api.reset)(c),
                "fmi2GetDirectionalDerivative" => {
                    let unknown = d
                        .variables
                        .iter()
                        .find(|v| v.derivative.is_some())
                        .map_or(real_out, |v| v.vr);
                    let known = d
                        .variables
                        .iter()
                        .find_map(|v| v.derivative)
                        .and_then(|i| d.variables.get(i as usize - 1))
                        .map_or(real_in, |v| v.vr);
                    let mut out = 0.0;
                    (api.get_directional_derivative)(c, &unknown, 1, &known, 1, &1.0, &mut out)
                }
                "fmi2SetRealInputDerivatives" => {
                    (api.set_real_input_derivatives)(c, &real_in, 1, &1, &0.0)
                }
                "fmi2GetRealOutputDerivatives" => {
                    (api.get_real_output_derivatives)(c, &real_out, 1, &1, &mut 0.0)
                }
                "fmi2DoStep" => (api.do_step)(c, self.t, d.step_size, 1),
                "fmi2CancelStep" => (api.cancel_step)(c),
                "fmi2GetStatus" => (api.get_status)(c, 0, &mut 0),
                "fmi2GetRealStatus" => (api.get_real_status)(c, 2, &mut 0.0),
                "fmi2GetIntegerStatus" => (api.get_integer_status)(c, 1, &mut 0),
                "fmi2GetBooleanStatus" => (api.get_boolean_status)(c, 3, &mut 0),
                "fmi2GetStringStatus" => (api.get_string_status)(c, 1, &mut std::ptr::null()),
                get_or_set => get_set(self, get_or_set, state),
            }
        }
    }

    fn check_log(f: &mut Findings, call: &Answer, new: &[String]) {
        if !call.legal || call.expected != ERROR {
            return;
        }
        // A legal call of a function the FMU does not have must say so in a log line of its
        // own that names the function, not as an illegal call sequence.
        let function = call.row.function;
        let says_why = new
            .iter()
            .any(|l| l.contains(function) && !l.contains("Illegal call sequence"));
        if !says_why {
            f.wrong(format!(
                "{function} in {:?} returned fmi2Error without a log line saying why: {new:?}",
                call.state
            ));
        }
    }
}

/// The get and set functions of [`Matrixed::call`], on the first variable of the type (an
/// empty call when the FMU has none).
fn get_set(inst: &mut Inst, function: &str, state: State) -> Status {
    let (api, c, d) = (inst.fmu.api, inst.c, &inst.fmu.description);
    let (real_out, real_in) = first_floats(d, "Real");
    // SAFETY: a live instance; every array holds as many elements as passed.
    unsafe {
        match function {
            "fmi2GetReal" => (api.get_real)(c, &real_out, 1, &mut 0.0),
            "fmi2GetInteger" => {
                let (vr, n) = first(d, "Integer");
                (api.get_integer)(c, &vr, n, &mut 0)
            }
            "fmi2GetBoolean" => {
                let (vr, n) = first(d, "Boolean");
                (api.get_boolean)(c, &vr, n, &mut 0)
            }
            "fmi2GetString" => {
                let (vr, n) = first(d, "String");
                (api.get_string)(c, &vr, n, &mut std::ptr::null())
            }
            "fmi2SetReal" => {
                let settable = d.settable("Real", state == StepComplete);
                let (vr, x) = settable.unwrap_or((real_in, 0.0));
                (api.set_real)(c, &vr, 1, &x)
            }
            "fmi2SetInteger" => {
                let (vr, x, n) = settable(d, "Integer", state);
                (api.set_integer)(c, &vr, n, &(x as c_int))
            }
            "fmi2SetBoolean" => {
                let (vr, x, n) = settable(d, "Boolean", state);
                (api.set_boolean)(c, &vr, n, &(x as c_int))
            }
            "fmi2SetString" => {
                let (vr, _, n) = settable(d, "String", state);
                (api.set_string)(c, &vr, n, &c"".as_ptr())
            }
            other => panic!("no function {other}"),
        }
    }
}
