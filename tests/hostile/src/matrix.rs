//! The illegal-call matrix: each of the 34 functions, with valid arguments,
//! in each state an FMU reaches, checked against the FMI 2.0 co-simulation
//! state table (section 4.2.4).
//!
//! A call outside its states must return fmi2Error and leave the state as
//! it was; a call inside them must return what the standard requires of an
//! FMU with these capabilities and move the machine where the table says.
//! The parent drives one instance into each state and forks a child per
//! function, so every call meets exactly that state.

use crate::child;
use crate::driver::Driven;
use crate::driver::{last_log, log_lines, Inst, State, STATES};
use crate::fmi::{status_name, Fmu, FmuState, Status, DISCARD, ERROR, FATAL, OK};
use crate::tally::{Findings, Tally};
use std::ffi::{c_char, c_int, CStr, CString};
use std::time::Duration;

use State::*;

const STATEFUL: &[State] = &STATES;
const READABLE: &[State] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const SETTABLE: &[State] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[State] = &[StepComplete, StepFailed, Terminated];
const OUTPUT_DERIVATIVES: &[State] = &[StepComplete, StepFailed, Terminated, Error];

/// One row of the state table.
pub struct Row {
    pub function: &'static str,
    /// The states the call is allowed in.
    pub legal: &'static [State],
    /// Status of a legal call with valid arguments (`None`: capability-dependent).
    pub expect: Option<Status>,
    /// The state after a legal call (`None`: unchanged).
    pub next: Option<State>,
}

const fn row(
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

/// The 34 functions. fmi2Error in the error state is kept for Get*
/// (the standard allows reading values there for debugging). A function
/// for a capability this FMU lacks answers fmi2Error with a log line
/// (as the Modelica Reference-FMUs), a status kind it cannot report
/// fmi2Discard (as the standard says of the fmi2Get*Status functions).
pub const ROWS: [Row; 34] = [
    row("fmi2GetTypesPlatform", STATEFUL, OK, None),
    row("fmi2GetVersion", STATEFUL, OK, None),
    row("fmi2SetDebugLogging", STATEFUL, OK, None),
    row("fmi2Instantiate", STATEFUL, OK, None),
    row("fmi2FreeInstance", STATEFUL, OK, None),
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
    row("fmi2Reset", STATEFUL, OK, Some(Instantiated)),
    row("fmi2GetReal", READABLE, OK, None),
    row("fmi2GetInteger", READABLE, OK, None),
    row("fmi2GetBoolean", READABLE, OK, None),
    row("fmi2GetString", READABLE, OK, None),
    row("fmi2SetReal", SETTABLE, OK, None),
    row("fmi2SetInteger", SETTABLE, OK, None),
    row("fmi2SetBoolean", SETTABLE, OK, None),
    row("fmi2SetString", SETTABLE, OK, None),
    row("fmi2GetFMUstate", STATEFUL, OK, None),
    row("fmi2SetFMUstate", STATEFUL, OK, None),
    row("fmi2FreeFMUstate", STATEFUL, OK, None),
    row("fmi2SerializedFMUstateSize", STATEFUL, OK, None),
    row("fmi2SerializeFMUstate", STATEFUL, OK, None),
    row("fmi2DeSerializeFMUstate", STATEFUL, OK, None),
    Row {
        function: "fmi2GetDirectionalDerivative",
        legal: READABLE,
        expect: None,
        next: None,
    },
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

/// A string function's result as a status: fmi2OK when it is `want`.
fn string_status(p: *const c_char, want: &str) -> Status {
    // SAFETY: the FMU returns a static NUL-terminated string (or null).
    if !p.is_null() && unsafe { CStr::from_ptr(p) }.to_str() == Ok(want) {
        OK
    } else {
        ERROR
    }
}

/// The first value reference of a `kind` variable settable in `state` and
/// its start value as a number (`None`: none, call with nvr = 0).
fn settable(inst: &Inst, kind: &str, state: State) -> Option<(u32, f64)> {
    inst.fmu.description.settable(kind, state == StepComplete)
}

/// Call `function` on `inst` (in `state`) with valid arguments.
pub fn call(inst: &mut Inst, function: &str, state: State) -> Status {
    if function.contains("FMUstate") {
        return call_fmu_state(inst, function);
    }
    if GET_SET.contains(&function) {
        return call_get_set(inst, function, state);
    }
    let api = inst.fmu.api;
    let c = inst.c;
    let d = &inst.fmu.description;
    let real_out = d.of("Real", "output").next().map(|v| v.vr).unwrap_or(0);
    let real_in = d.of("Real", "input").next().map(|v| v.vr).unwrap_or(0);
    // SAFETY: a live instance; every array holds as many elements as passed.
    unsafe {
        match function {
            "fmi2GetTypesPlatform" => string_status((api.get_types_platform)(), "default"),
            "fmi2GetVersion" => string_status((api.get_version)(), "2.0"),
            "fmi2SetDebugLogging" => (api.set_debug_logging)(c, 1, 0, std::ptr::null()),
            "fmi2Instantiate" => match Inst::new(inst.fmu) {
                Ok(other) => {
                    other.free();
                    OK
                }
                Err(_) => ERROR,
            },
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
                let mut x = 0.0;
                (api.get_real_output_derivatives)(c, &real_out, 1, &1, &mut x)
            }
            "fmi2DoStep" => (api.do_step)(c, inst.t, d.step_size, 1),
            "fmi2CancelStep" => (api.cancel_step)(c),
            "fmi2GetStatus" => {
                let mut x: Status = 0;
                (api.get_status)(c, 0, &mut x)
            }
            "fmi2GetRealStatus" => {
                let mut x = 0.0;
                (api.get_real_status)(c, 2, &mut x)
            }
            "fmi2GetIntegerStatus" => {
                let mut x: c_int = 0;
                (api.get_integer_status)(c, 1, &mut x)
            }
            "fmi2GetBooleanStatus" => {
                let mut x: c_int = 0;
                (api.get_boolean_status)(c, 3, &mut x)
            }
            "fmi2GetStringStatus" => {
                let mut x: *const c_char = std::ptr::null();
                (api.get_string_status)(c, 1, &mut x)
            }
            other => panic!("no function {other}"),
        }
    }
}

/// The functions [`call_get_set`] makes.
const GET_SET: &[&str] = &[
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
];

/// The get and set functions of [`call`], on the first variable of the type (an empty call
/// when the FMU has none).
fn call_get_set(inst: &mut Inst, function: &str, state: State) -> Status {
    let api = inst.fmu.api;
    let c = inst.c;
    let d = &inst.fmu.description;
    let first = |kind: &str| d.variables.iter().find(|v| v.kind == kind).map(|v| v.vr);
    let real_out = d.of("Real", "output").next().map(|v| v.vr).unwrap_or(0);
    let real_in = d.of("Real", "input").next().map(|v| v.vr).unwrap_or(0);
    // SAFETY: a live instance; every array holds as many elements as passed.
    unsafe {
        match function {
            "fmi2GetReal" => {
                let mut x = 0.0;
                (api.get_real)(c, &real_out, 1, &mut x)
            }
            "fmi2GetInteger" | "fmi2GetBoolean" => {
                let kind = if function == "fmi2GetInteger" {
                    "Integer"
                } else {
                    "Boolean"
                };
                let mut k: c_int = 0;
                match first(kind) {
                    Some(vr) if function == "fmi2GetInteger" => {
                        (api.get_integer)(c, &vr, 1, &mut k)
                    }
                    Some(vr) => (api.get_boolean)(c, &vr, 1, &mut k),
                    None if function == "fmi2GetInteger" => (api.get_integer)(c, &0, 0, &mut k),
                    None => (api.get_boolean)(c, &0, 0, &mut k),
                }
            }
            "fmi2GetString" => {
                let mut p: *const c_char = std::ptr::null();
                match first("String") {
                    Some(vr) => (api.get_string)(c, &vr, 1, &mut p),
                    None => (api.get_string)(c, &0, 0, &mut p),
                }
            }
            "fmi2SetReal" => {
                let (vr, x) = settable(inst, "Real", state).unwrap_or((real_in, 0.0));
                (api.set_real)(c, &vr, 1, &x)
            }
            "fmi2SetInteger" => match settable(inst, "Integer", state) {
                Some((vr, x)) => (api.set_integer)(c, &vr, 1, &(x as c_int)),
                None => (api.set_integer)(c, &0, 0, &0),
            },
            "fmi2SetBoolean" => match settable(inst, "Boolean", state) {
                Some((vr, x)) => (api.set_boolean)(c, &vr, 1, &(x as c_int)),
                None => (api.set_boolean)(c, &0, 0, &0),
            },
            "fmi2SetString" => {
                let empty = CString::new("").unwrap();
                match settable(inst, "String", state) {
                    Some((vr, _)) => (api.set_string)(c, &vr, 1, &empty.as_ptr()),
                    None => (api.set_string)(c, &0, 0, &empty.as_ptr()),
                }
            }
            other => panic!("no function {other}"),
        }
    }
}

/// The FMU-state functions of [`call`]: a state is got where the function needs one, and freed.
fn call_fmu_state(inst: &mut Inst, function: &str) -> Status {
    let api = inst.fmu.api;
    let c = inst.c;
    let mut s: FmuState = std::ptr::null_mut();
    // SAFETY: a live instance; every array holds as many elements as passed.
    unsafe {
        match function {
            "fmi2GetFMUstate" => {
                let st = (api.get_fmu_state)(c, &mut s);
                (api.free_fmu_state)(c, &mut s);
                st
            }
            "fmi2SetFMUstate" => {
                (api.get_fmu_state)(c, &mut s);
                let st = (api.set_fmu_state)(c, s);
                (api.free_fmu_state)(c, &mut s);
                st
            }
            "fmi2FreeFMUstate" => {
                (api.get_fmu_state)(c, &mut s);
                (api.free_fmu_state)(c, &mut s)
            }
            "fmi2SerializedFMUstateSize" => {
                (api.get_fmu_state)(c, &mut s);
                let mut n = 0usize;
                let st = (api.serialized_fmu_state_size)(c, s, &mut n);
                (api.free_fmu_state)(c, &mut s);
                st
            }
            "fmi2SerializeFMUstate" | "fmi2DeSerializeFMUstate" => {
                (api.get_fmu_state)(c, &mut s);
                let bytes = inst.serialize_state(s).unwrap_or_default();
                let mut buf = vec![0u8; bytes.len().max(1)];
                let st = if function == "fmi2SerializeFMUstate" {
                    (api.serialize_fmu_state)(c, s, buf.as_mut_ptr().cast(), bytes.len())
                } else {
                    let mut fresh: FmuState = std::ptr::null_mut();
                    let st = (api.deserialize_fmu_state)(
                        c,
                        bytes.as_ptr().cast(),
                        bytes.len(),
                        &mut fresh,
                    );
                    (api.free_fmu_state)(c, &mut fresh);
                    st
                };
                (api.free_fmu_state)(c, &mut s);
                st
            }
            other => panic!("no function {other}"),
        }
    }
}

/// The case of `row` on an instance in `state`, run in this process.
fn check(inst: &mut Inst, row: &Row, state: State) -> Findings {
    let mut f = Findings::default();
    let logged_before = log_lines().len();
    let status = call(inst, row.function, state);
    if row.function == "fmi2FreeInstance" {
        return f;
    }
    let legal = row.legal.contains(&state);
    let expected = if !legal {
        ERROR
    } else {
        row.expect
            .unwrap_or(if inst.fmu.description.provides_directional_derivatives {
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
            status_name(status),
            status_name(expected),
            last_log()
        ));
    }
    if legal && expected == ERROR {
        missing_function_logged(&mut f, row.function, state, logged_before);
    }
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

/// A legal call of a function the FMU does not have must say so in a log
/// line of its own that names the function, not as an illegal call sequence.
fn missing_function_logged(f: &mut Findings, function: &str, state: State, before: usize) {
    let lines = log_lines();
    let new = lines.get(before..).unwrap_or_default();
    let says_why = new
        .iter()
        .any(|l| l.contains(function) && !l.contains("Illegal call sequence"));
    if !says_why {
        f.wrong(format!(
            "{function} in {state:?} returned fmi2Error without a log line saying why: {new:?}"
        ));
    }
}

/// Every row in every state, for every FMU.
pub fn run(fmus: &[Fmu], timeout: Duration) -> Tally {
    let id = |f: &Fmu| f.description.model_identifier.clone();
    let name = |row: &Row| row.function;
    each_state(fmus, id, Inst::new, Inst::free, &ROWS, name, check, timeout)
}

/// For every FMU (of either version, `id` names it) and state: a fresh instance from `new`
/// driven there, then `check` of each row on it, each in a child forked from that instance
/// (so every call meets exactly that state), then `free`.
#[allow(clippy::too_many_arguments)]
pub fn each_state<'f, F, I: Driven, R>(
    fmus: &'f [F],
    id: impl Fn(&F) -> String,
    new: impl Fn(&'f F) -> Result<I, String>,
    free: impl Fn(I),
    rows: &[R],
    name: impl Fn(&R) -> &'static str,
    check: impl Fn(&mut I, &R, State) -> Findings,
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
                free(inst);
                continue;
            }
            for row in rows {
                let outcome = child::run(timeout, || check(&mut inst, row, state).into_text());
                tally.add(&format!("{id} {} in {state:?}", name(row)), outcome);
            }
            free(inst);
        }
    }
    tally
}
