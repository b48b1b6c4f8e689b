//! The illegal-call matrix of the FMI 3.0 entry points: each function, with valid arguments,
//! on a co-simulation instance in each state it reaches (Step Mode is the layer's
//! `StepComplete`), against the same state rules as FMI 2.0 (the layer shares them).
//!
//! A call outside its states returns fmi3Error and leaves the state as it was; a call inside
//! them returns what an FMU with these capabilities must; a function of another interface
//! type, or of a capability the FMU does not have, is fmi3Error in every state, with a log
//! line naming it. The frame and the check are [`matrix`](crate::matrix)'s; here are the
//! rows and the calls of FMI 3.0.

use crate::driver::State;
use crate::fmi::{Status, ERROR, OK};
use crate::fmi3::{Fmu, Inst};
use crate::matrix::{
    directional_derivative, each_state, first, first_floats, instantiate_another, settable,
    string_status, Answer, Matrixed, Row, ALL, READABLE, SETTABLE,
};
use crate::tally::{Findings, Tally};
use std::time::Duration;

use State::*;

/// Every state: a function that is fmi3Error wherever it is called.
const NEVER: &[State] = &[];

/// A function whose legal calls are fmi3OK.
const fn row(function: &'static str, legal: &'static [State], next: Option<State>) -> Row {
    crate::matrix::row(function, legal, OK, next)
}

/// A function that is fmi3Error everywhere on a co-simulation instance of these FMUs.
const fn never(function: &'static str) -> Row {
    crate::matrix::row(function, NEVER, ERROR, None)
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
    directional_derivative("fmi3GetDirectionalDerivative"),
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

/// Functions that return no status and log nothing of their own.
const NO_LOG: &[&str] = &[
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
];

/// Every row in every state, for every FMI 3.0 FMU.
pub fn run(fmus: &[Fmu], timeout: Duration) -> Tally {
    let id = |f: &Fmu| format!("{} (FMI 3.0)", f.description.model_identifier);
    each_state(fmus, id, Inst::new, ROWS, timeout)
}

impl Matrixed for Inst<'_> {
    fn call(&mut self, function: &str, state: State) -> Status {
        let (api, c, d) = (self.fmu.api, self.c, &self.fmu.description);
        let (real_out, real_in) = first_floats(d, "Float64");
        let mut flags = [0u8; 5];
        let mut x = 0.0f64;
        // SAFETY: a live instance; every array holds as many elements as passed.
        unsafe {
            match function {
                "fmi3GetVersion" => string_status((api.get_version)(), "3.0"),
                "fmi3SetDebugLogging" => (api.set_debug_logging)(c, 1, 0, std::ptr::null()),
                "fmi3InstantiateCoSimulation" => instantiate_another(Inst::new(self.fmu)),
                "fmi3InstantiateScheduledExecution" => {
                    let token = std::ffi::CString::new(d.token.as_str()).unwrap();
                    let p = (api.instantiate_scheduled_execution)(
                        c"x".as_ptr(),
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
                    (api.do_step)(c, self.t, d.step_size, 1, a, b, e, &mut x)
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
                "fmi3SetTime" => (api.set_time)(c, self.t),
                "fmi3SetContinuousStates" => (api.set_continuous_states)(c, &0.0, 1),
                "fmi3GetContinuousStateDerivatives" => {
                    (api.get_continuous_state_derivatives)(c, &mut x, 1)
                }
                "fmi3GetEventIndicators" => (api.get_event_indicators)(c, &mut x, 0),
                "fmi3GetContinuousStates" => (api.get_continuous_states)(c, &mut x, 1),
                "fmi3GetNominalsOfContinuousStates" => (api.get_nominals)(c, &mut x, 1),
                "fmi3GetNumberOfContinuousStates" => {
                    (api.get_number_of_continuous_states)(c, &mut 0)
                }
                other => {
                    get_set(self, other, state).unwrap_or_else(|| panic!("no function {other}"))
                }
            }
        }
    }

    fn check_log(f: &mut Findings, call: &Answer, new: &[String]) {
        let function = call.row.function;
        if call.status == ERROR && !NO_LOG.contains(&function) {
            let named = new.iter().any(|l| l.contains(function));
            if !named {
                f.wrong(format!(
                    "{function} in {:?} returned fmi3Error without a log line naming it",
                    call.state
                ));
            }
        }
    }
}

/// The get and set functions of [`Matrixed::call`], on the first variable of the type (an
/// empty call when the FMU has none); `None` for another function.
fn get_set(inst: &mut Inst, function: &str, state: State) -> Option<Status> {
    let (api, c, d) = (inst.fmu.api, inst.c, &inst.fmu.description);
    let (real_out, real_in) = first_floats(d, "Float64");
    // SAFETY: a live instance; every array holds as many elements as passed.
    let s = unsafe {
        match function {
            "fmi3GetFloat64" => (api.get_float64)(c, &real_out, 1, &mut 0.0, 1),
            "fmi3GetInt32" => {
                let (vr, n) = first(d, "Int32");
                (api.get_int32)(c, &vr, n, &mut 0, n)
            }
            "fmi3GetInt64" => {
                let (vr, n) = first(d, "Enumeration");
                (api.get_int64)(c, &vr, n, &mut 0, n)
            }
            "fmi3GetBoolean" => {
                let (vr, n) = first(d, "Boolean");
                (api.get_boolean)(c, &vr, n, &mut 0, n)
            }
            "fmi3GetString" => {
                let (vr, n) = first(d, "String");
                (api.get_string)(c, &vr, n, &mut std::ptr::null(), n)
            }
            "fmi3GetFloat32" => (api.get_float32)(c, &0, 0, &mut 0.0, 0),
            "fmi3GetUInt64" => (api.get_uint64)(c, &0, 0, &mut 0, 0),
            "fmi3GetBinary" => (api.get_binary)(c, &0, 0, &mut 0, &mut std::ptr::null(), 0),
            "fmi3SetFloat64" => {
                let settable = d.settable("Float64", state == StepComplete);
                let (vr, v) = settable.unwrap_or((real_in, 0.0));
                (api.set_float64)(c, &vr, 1, &v, 1)
            }
            "fmi3SetInt32" => {
                let (vr, v, n) = settable(d, "Int32", state);
                (api.set_int32)(c, &vr, n, &(v as i32), n)
            }
            "fmi3SetInt64" => {
                let (vr, v, n) = settable(d, "Enumeration", state);
                (api.set_int64)(c, &vr, n, &(v as i64), n)
            }
            "fmi3SetBoolean" => {
                let (vr, v, n) = settable(d, "Boolean", state);
                (api.set_boolean)(c, &vr, n, &(v as u8), n)
            }
            "fmi3SetString" => {
                let (vr, _, n) = settable(d, "String", state);
                (api.set_string)(c, &vr, n, &c"".as_ptr(), n)
            }
            "fmi3SetFloat32" => (api.set_float32)(c, &0, 0, &0.0, 0),
            "fmi3SetUInt64" => (api.set_uint64)(c, &0, 0, &0, 0),
            "fmi3SetBinary" => (api.set_binary)(c, &0, 0, &0, &std::ptr::null(), 0),
            _ => return None,
        }
    };
    Some(s)
}
