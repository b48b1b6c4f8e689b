//! The illegal-call matrix of the FMI 3.0 entry points: each function, with valid arguments,
//! on a co-simulation instance in each state it reaches (Step Mode is the layer's
//! `StepComplete`), against the same state rules as FMI 2.0 (the layer shares them).
//!
//! A call outside its states returns fmi3Error and leaves the state as it was; a call inside
//! them returns what an FMU with these capabilities must; a function of another interface
//! type, or of a capability the FMU does not have, is fmi3Error in every state, with a log
//! line naming it.

use crate::driver::Driven;
use crate::driver::{last_log, log_lines, State, STATES};
use crate::fmi::{status_name, FmuState, Status, ERROR, FATAL, OK};
use crate::fmi3::{Fmu, Inst, Vr};
use crate::matrix::each_state;
use crate::tally::{Findings, Tally};
use std::ffi::{c_char, CStr, CString};
use std::time::Duration;

use State::*;

const ALL: &[State] = &STATES;
const READABLE: &[State] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const SETTABLE: &[State] = &[Instantiated, InitializationMode, StepComplete];
/// Every state: a function that is fmi3Error wherever it is called.
const NEVER: &[State] = &[];

/// One row: the function, where it is legal, what a legal call returns, and where it leads.
pub struct Row {
    pub function: &'static str,
    pub legal: &'static [State],
    /// `None`: fmi3OK if the FMU provides directional derivatives, else fmi3Error.
    pub expect: Option<Status>,
    pub next: Option<State>,
}

const fn row(function: &'static str, legal: &'static [State], next: Option<State>) -> Row {
    Row {
        function,
        legal,
        expect: Some(OK),
        next,
    }
}

/// A function that is fmi3Error everywhere on a co-simulation instance of these FMUs.
const fn never(function: &'static str) -> Row {
    Row {
        function,
        legal: NEVER,
        expect: Some(ERROR),
        next: None,
    }
}

pub const ROWS: &[Row] = &[
    row("fmi3GetVersion", ALL, None),
    row("fmi3SetDebugLogging", ALL, None),
    row("fmi3InstantiateCoSimulation", ALL, None),
    row(
        "fmi3EnterInitializationMode",
        &[Instantiated],
        Some(InitializationMode),
    ),
    row(
        "fmi3ExitInitializationMode",
        &[InitializationMode],
        Some(StepComplete),
    ),
    row(
        "fmi3Terminate",
        &[StepComplete, StepFailed],
        Some(Terminated),
    ),
    row("fmi3Reset", ALL, Some(Instantiated)),
    row("fmi3GetFloat64", READABLE, None),
    row("fmi3GetInt32", READABLE, None),
    row("fmi3GetInt64", READABLE, None),
    row("fmi3GetBoolean", READABLE, None),
    row("fmi3GetString", READABLE, None),
    row("fmi3GetFloat32", READABLE, None),
    row("fmi3GetUInt64", READABLE, None),
    row("fmi3GetBinary", READABLE, None),
    row("fmi3SetFloat64", SETTABLE, None),
    row("fmi3SetInt32", SETTABLE, None),
    row("fmi3SetInt64", SETTABLE, None),
    row("fmi3SetBoolean", SETTABLE, None),
    row("fmi3SetString", SETTABLE, None),
    row("fmi3SetFloat32", SETTABLE, None),
    row("fmi3SetUInt64", SETTABLE, None),
    row("fmi3SetBinary", SETTABLE, None),
    row("fmi3GetFMUState", ALL, None),
    row("fmi3SetFMUState", ALL, None),
    row("fmi3FreeFMUState", ALL, None),
    row("fmi3SerializedFMUStateSize", ALL, None),
    row("fmi3SerializeFMUState", ALL, None),
    row("fmi3DeserializeFMUState", ALL, None),
    Row {
        function: "fmi3GetDirectionalDerivative",
        legal: READABLE,
        expect: None,
        next: None,
    },
    row("fmi3DoStep", &[StepComplete], None),
    never("fmi3EnterStepMode"),
    never("fmi3GetOutputDerivatives"),
    never("fmi3InstantiateScheduledExecution"),
    never("fmi3GetClock"),
    never("fmi3GetAdjointDerivative"),
    never("fmi3EnterConfigurationMode"),
    never("fmi3ExitConfigurationMode"),
    never("fmi3GetIntervalDecimal"),
    never("fmi3EvaluateDiscreteStates"),
    never("fmi3ActivateModelPartition"),
    never("fmi3EnterEventMode"),
    never("fmi3UpdateDiscreteStates"),
    never("fmi3EnterContinuousTimeMode"),
    never("fmi3CompletedIntegratorStep"),
    never("fmi3SetTime"),
    never("fmi3SetContinuousStates"),
    never("fmi3GetContinuousStateDerivatives"),
    never("fmi3GetEventIndicators"),
    never("fmi3GetContinuousStates"),
    never("fmi3GetNominalsOfContinuousStates"),
    never("fmi3GetNumberOfContinuousStates"),
];

/// The first variable of element `kind` settable in `state`, and its start as a number.
fn settable(inst: &Inst, kind: &str, state: State) -> Option<(Vr, f64)> {
    inst.fmu.description.settable(kind, state == StepComplete)
}

/// Call `function` on `inst` (in `state`) with valid arguments.
pub fn call(inst: &mut Inst, function: &str, state: State) -> Status {
    if function.contains("FMUState") {
        return call_fmu_state(inst, function);
    }
    if GET_SET.contains(&function) {
        return call_get_set(inst, function, state);
    }
    let api = inst.fmu.api;
    let c = inst.c;
    let d = &inst.fmu.description;
    let real_out = d.of("Float64", "output").next().map_or(0, |v| v.vr);
    let real_in = d.of("Float64", "input").next().map_or(0, |v| v.vr);
    let mut flags = [0u8; 5];
    let mut x = 0.0f64;
    let mut n = 0usize;
    // SAFETY: a live instance; every array holds as many elements as passed.
    unsafe {
        match function {
            "fmi3GetVersion" => {
                let p = (api.get_version)();
                if !p.is_null() && CStr::from_ptr(p).to_str() == Ok("3.0") {
                    OK
                } else {
                    ERROR
                }
            }
            "fmi3SetDebugLogging" => (api.set_debug_logging)(c, 1, 0, std::ptr::null()),
            "fmi3InstantiateCoSimulation" => match Inst::new(inst.fmu) {
                Ok(other) => {
                    other.free();
                    OK
                }
                Err(_) => ERROR,
            },
            "fmi3InstantiateScheduledExecution" => {
                let name = CString::new("x").unwrap();
                let token = CString::new(d.token.as_str()).unwrap();
                let p = (api.instantiate_scheduled_execution)(
                    name.as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    0,
                    0,
                    std::ptr::null_mut(),
                    None,
                    std::ptr::null(),
                    std::ptr::null(),
                    std::ptr::null(),
                );
                if p.is_null() {
                    ERROR
                } else {
                    OK
                }
            }
            "fmi3EnterInitializationMode" => {
                (api.enter_initialization_mode)(c, 0, 0.0, 0.0, 0, 0.0)
            }
            "fmi3ExitInitializationMode" => (api.exit_initialization_mode)(c),
            "fmi3Terminate" => (api.terminate)(c),
            "fmi3Reset" => (api.reset)(c),
            "fmi3GetDirectionalDerivative" => {
                let derivative = d.variables.iter().find(|v| v.derivative.is_some());
                let unknown = derivative.map_or(real_out, |v| v.vr);
                let known = derivative.and_then(|v| v.derivative).unwrap_or(real_in);
                (api.get_directional_derivative)(c, &unknown, 1, &known, 1, &1.0, 1, &mut x, 1)
            }
            "fmi3DoStep" => {
                let [a, b, e, ..] = &mut flags;
                (api.do_step)(c, inst.t, d.step_size, 1, a, b, e, &mut x)
            }
            "fmi3EnterStepMode" => (api.enter_step_mode)(c),
            "fmi3GetOutputDerivatives" => {
                (api.get_output_derivatives)(c, &real_out, 1, &1, &mut x, 1)
            }
            "fmi3GetClock" => (api.get_clock)(c, &0, 1, &mut 0),
            "fmi3GetAdjointDerivative" => {
                (api.get_adjoint_derivative)(c, &real_out, 1, &real_in, 1, &1.0, 1, &mut x, 1)
            }
            "fmi3EnterConfigurationMode" => (api.enter_configuration_mode)(c),
            "fmi3ExitConfigurationMode" => (api.exit_configuration_mode)(c),
            "fmi3GetIntervalDecimal" => (api.get_interval_decimal)(c, &0, 1, &mut x, &mut 0),
            "fmi3EvaluateDiscreteStates" => (api.evaluate_discrete_states)(c),
            "fmi3ActivateModelPartition" => (api.activate_model_partition)(c, 0, 0.0),
            "fmi3EnterEventMode" => (api.enter_event_mode)(c),
            "fmi3UpdateDiscreteStates" => {
                let [a, b, c2, d2, e] = &mut flags;
                (api.update_discrete_states)(c, a, b, c2, d2, e, &mut x)
            }
            "fmi3EnterContinuousTimeMode" => (api.enter_continuous_time_mode)(c),
            "fmi3CompletedIntegratorStep" => {
                let [a, b, ..] = &mut flags;
                (api.completed_integrator_step)(c, 1, a, b)
            }
            "fmi3SetTime" => (api.set_time)(c, inst.t),
            "fmi3SetContinuousStates" => (api.set_continuous_states)(c, &0.0, 1),
            "fmi3GetContinuousStateDerivatives" => {
                (api.get_continuous_state_derivatives)(c, &mut x, 1)
            }
            "fmi3GetEventIndicators" => (api.get_event_indicators)(c, &mut x, 0),
            "fmi3GetContinuousStates" => (api.get_continuous_states)(c, &mut x, 1),
            "fmi3GetNominalsOfContinuousStates" => (api.get_nominals)(c, &mut x, 1),
            "fmi3GetNumberOfContinuousStates" => (api.get_number_of_continuous_states)(c, &mut n),
            other => panic!("no function {other}"),
        }
    }
}

/// The functions [`call_get_set`] makes.
const GET_SET: &[&str] = &[
    "fmi3GetFloat64",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetFloat32",
    "fmi3GetUInt64",
    "fmi3GetBinary",
    "fmi3SetFloat64",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetFloat32",
    "fmi3SetUInt64",
    "fmi3SetBinary",
];

/// The get and set functions of [`call`], on the first variable of the type (an empty call
/// when the FMU has none).
fn call_get_set(inst: &mut Inst, function: &str, state: State) -> Status {
    let api = inst.fmu.api;
    let c = inst.c;
    let d = &inst.fmu.description;
    let first = |kind: &str| d.variables.iter().find(|v| v.kind == kind).map(|v| v.vr);
    let real_out = d.of("Float64", "output").next().map_or(0, |v| v.vr);
    let real_in = d.of("Float64", "input").next().map_or(0, |v| v.vr);
    let mut x = 0.0f64;
    let mut n = 0usize;
    // An empty call when the FMU has no such variable.
    let one = |vr: Option<Vr>| vr.map_or((0, 0), |vr| (vr, 1));
    // SAFETY: a live instance; every array holds as many elements as passed.
    unsafe {
        match function {
            "fmi3GetFloat64" => (api.get_float64)(c, &real_out, 1, &mut x, 1),
            "fmi3GetInt32" => {
                let (vr, k) = one(first("Int32"));
                (api.get_int32)(c, &vr, k, &mut 0, k)
            }
            "fmi3GetInt64" => {
                let (vr, k) = one(first("Enumeration"));
                (api.get_int64)(c, &vr, k, &mut 0, k)
            }
            "fmi3GetBoolean" => {
                let (vr, k) = one(first("Boolean"));
                (api.get_boolean)(c, &vr, k, &mut 0, k)
            }
            "fmi3GetString" => {
                let (vr, k) = one(first("String"));
                let mut p: *const c_char = std::ptr::null();
                (api.get_string)(c, &vr, k, &mut p, k)
            }
            "fmi3GetFloat32" => (api.get_float32)(c, &0, 0, &mut 0.0, 0),
            "fmi3GetUInt64" => (api.get_uint64)(c, &0, 0, &mut 0, 0),
            "fmi3GetBinary" => (api.get_binary)(c, &0, 0, &mut n, &mut std::ptr::null(), 0),
            "fmi3SetFloat64" => {
                let (vr, v) = settable(inst, "Float64", state).unwrap_or((real_in, 0.0));
                (api.set_float64)(c, &vr, 1, &v, 1)
            }
            "fmi3SetInt32" => match settable(inst, "Int32", state) {
                Some((vr, v)) => (api.set_int32)(c, &vr, 1, &(v as i32), 1),
                None => (api.set_int32)(c, &0, 0, &0, 0),
            },
            "fmi3SetInt64" => match settable(inst, "Enumeration", state) {
                Some((vr, v)) => (api.set_int64)(c, &vr, 1, &(v as i64), 1),
                None => (api.set_int64)(c, &0, 0, &0, 0),
            },
            "fmi3SetBoolean" => match settable(inst, "Boolean", state) {
                Some((vr, v)) => (api.set_boolean)(c, &vr, 1, &(v as u8), 1),
                None => (api.set_boolean)(c, &0, 0, &0, 0),
            },
            "fmi3SetString" => {
                let empty = CString::new("").unwrap();
                match settable(inst, "String", state) {
                    Some((vr, _)) => (api.set_string)(c, &vr, 1, &empty.as_ptr(), 1),
                    None => (api.set_string)(c, &0, 0, &empty.as_ptr(), 0),
                }
            }
            "fmi3SetFloat32" => (api.set_float32)(c, &0, 0, &0.0, 0),
            "fmi3SetUInt64" => (api.set_uint64)(c, &0, 0, &0, 0),
            "fmi3SetBinary" => (api.set_binary)(c, &0, 0, &0, &std::ptr::null(), 0),
            other => panic!("no function {other}"),
        }
    }
}

/// The FMU-state functions of [`call`]: a state is got where the function needs one, and freed.
fn call_fmu_state(inst: &mut Inst, function: &str) -> Status {
    let api = inst.fmu.api;
    let c = inst.c;
    let mut s: FmuState = std::ptr::null_mut();
    let mut n = 0usize;
    // SAFETY: a live instance; every array holds as many elements as passed.
    unsafe {
        match function {
            "fmi3GetFMUState" => {
                let st = (api.get_fmu_state)(c, &mut s);
                (api.free_fmu_state)(c, &mut s);
                st
            }
            "fmi3SetFMUState" => {
                (api.get_fmu_state)(c, &mut s);
                let st = (api.set_fmu_state)(c, s);
                (api.free_fmu_state)(c, &mut s);
                st
            }
            "fmi3FreeFMUState" => {
                (api.get_fmu_state)(c, &mut s);
                (api.free_fmu_state)(c, &mut s)
            }
            "fmi3SerializedFMUStateSize" => {
                (api.get_fmu_state)(c, &mut s);
                let st = (api.serialized_fmu_state_size)(c, s, &mut n);
                (api.free_fmu_state)(c, &mut s);
                st
            }
            "fmi3SerializeFMUState" | "fmi3DeserializeFMUState" => {
                (api.get_fmu_state)(c, &mut s);
                let bytes = inst.serialize_state(s).unwrap_or_default();
                let st = if function == "fmi3SerializeFMUState" {
                    let mut buf = vec![0u8; bytes.len().max(1)];
                    (api.serialize_fmu_state)(c, s, buf.as_mut_ptr(), bytes.len())
                } else {
                    let mut fresh: FmuState = std::ptr::null_mut();
                    let st =
                        (api.deserialize_fmu_state)(c, bytes.as_ptr(), bytes.len(), &mut fresh);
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

/// Functions that return no status and log nothing of their own.
const NO_LOG: &[&str] = &[
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
];

/// The case of `row` on an instance in `state`, run in this process.
fn check(inst: &mut Inst, row: &Row, state: State) -> Findings {
    let mut f = Findings::default();
    let logged_before = log_lines().len();
    let status = call(inst, row.function, state);
    let legal = row.legal.contains(&state);
    let expected = if !legal && !row.legal.is_empty() {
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
            status_name(status).replace("fmi2", "fmi3"),
            status_name(expected).replace("fmi2", "fmi3"),
            last_log()
        ));
    }
    if status == ERROR && !NO_LOG.contains(&row.function) {
        let named = log_lines()[logged_before..]
            .iter()
            .any(|l| l.contains(row.function));
        if !named {
            f.wrong(format!(
                "{} in {state:?} returned fmi3Error without a log line naming it",
                row.function
            ));
        }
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

/// Every row in every state, for every FMI 3.0 FMU.
pub fn run(fmus: &[Fmu], timeout: Duration) -> Tally {
    let id = |f: &Fmu| format!("{} (FMI 3.0)", f.description.model_identifier);
    let name = |row: &Row| row.function;
    each_state(fmus, id, Inst::new, Inst::free, ROWS, name, check, timeout)
}
