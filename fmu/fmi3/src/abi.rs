//! The FMI 3.0 C ABI: every `fmi3*` function as a generic Rust function over the model type.
//! [`export_fmu!`](crate::export_fmu) instantiates them as unmangled `extern "C"` symbols.
//!
//! The layer under them is the FMI 2.0 layer's: the same [`Instance`] (state machine,
//! store, checks, FMU state bytes), the same component handle and pointer checks, the same
//! `catch_unwind` guard ([`fmi2::abi`]); what is FMI 3.0's is here: the entry points'
//! shapes, the typed get/set families with `nValues`, `time`, Enumerations as Int64,
//! `fmi3Boolean` as one byte, `fmi3DoStep`'s out-arguments and `fmi3UpdateDiscreteStates`.
//!
//! A function the FMU does not have (another interface type, clocks, configuration mode,
//! adjoint derivatives, ...) answers fmi3Error with a log line saying why, as the Modelica
//! Reference-FMUs' `fmi3Functions.c` does. Out-arguments of a call that does not end with
//! fmi3OK or fmi3Warning are left as they were, except `fmi3DoStep`'s, which also say where
//! a discarded step stopped.
//!
//! Safety contract of every `unsafe fn` here: the arguments are those an FMI 3.0 importer
//! passes, i.e. an instance returned by `fmi3Instantiate*` (or null), and arrays holding as
//! many elements as their length arguments say (an array and its length are one argument
//! here, a `(pointer, length)` pair).
#![allow(clippy::missing_safety_doc)]

use crate::access::{scan, Access};
use crate::types::*;
use fmi2::abi::{c_str, guard, instance_name, into_component, null, slice, slice_mut};
use fmi2::instance::{Fault, Instance, Interface, Result, Version, READABLE};
use fmi2::variables::Value;
use fmi2::{Logger, Model, Vr};
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub fn version() -> *const c_char {
    c"3.0".as_ptr()
}

/// What the importer asked `fmi3InstantiateCoSimulation` for beyond a plain instance.
pub struct CoSimulationOptions {
    pub event_mode_used: bool,
    pub n_required_intermediate_variables: usize,
}

/// `fmi3InstantiateCoSimulation` (`options: Some`) and `fmi3InstantiateModelExchange`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    name: FmiString,
    token: FmiString,
    logging_on: Boolean,
    environment: InstanceEnvironment,
    log_message: Option<LogMessage>,
    options: Option<CoSimulationOptions>,
) -> Instance3 {
    let (function, interface) = match options {
        Some(_) => ("fmi3InstantiateCoSimulation", Interface::CoSimulation),
        None => ("fmi3InstantiateModelExchange", Interface::ModelExchange),
    };
    let run = || {
        // SAFETY: a non-null name is a NUL-terminated string.
        let (name, problem) = instance_name::<M>(function, unsafe {
            name.as_ref().map(|p| CStr::from_ptr(p))
        });
        let logger = Logger::fmi3(log_message, environment, &name, logging_on != 0);
        if let Some(problem) = problem {
            logger.log(Status::Warning, "logStatusWarning", &problem);
        }
        let refuse = |why: String| {
            let logger = Logger::fmi3(log_message, environment, &name, true);
            logger.error(&why);
            None
        };
        if let Some(o) = &options {
            if o.event_mode_used {
                return refuse(format!(
                    "{function}: eventModeUsed is true, but {} has no Event Mode in co-simulation (hasEventMode=\"false\")",
                    M::INFO.model_identifier
                ));
            }
            if o.n_required_intermediate_variables > 0 {
                return refuse(format!(
                    "{function}: {} requiredIntermediateVariables, but {} provides no intermediate update",
                    o.n_required_intermediate_variables,
                    M::INFO.model_identifier
                ));
            }
        }
        // SAFETY: a NUL-terminated string or null.
        let Some(token) = (unsafe { c_str(token) }) else {
            return refuse(format!("{function}: instantiationToken is missing"));
        };
        let expected = crate::description::instantiation_token(&M::INFO, M::VARIABLES);
        match Instance::<M>::create(logger, Version::Fmi3, interface, &expected, token) {
            Ok(inst) => Some(into_component(inst)),
            Err(fault) => refuse(fault.message),
        }
    };
    catch_unwind(AssertUnwindSafe(run))
        .ok()
        .flatten()
        .unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateScheduledExecution`: not an interface type of this FMU, so no instance.
pub unsafe fn instantiate_scheduled_execution<M: Model>(
    name: FmiString,
    environment: InstanceEnvironment,
    log_message: Option<LogMessage>,
) -> Instance3 {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a non-null name is a NUL-terminated string.
        let (name, _) = instance_name::<M>("fmi3InstantiateScheduledExecution", unsafe {
            name.as_ref().map(|p| CStr::from_ptr(p))
        });
        Logger::fmi3(log_message, environment, &name, true).error(&format!(
            "fmi3InstantiateScheduledExecution: {} has no Scheduled Execution interface",
            M::INFO.model_identifier
        ));
    }));
    std::ptr::null_mut()
}

/// fmi3EnterInitializationMode: the experiment (FMI 2.0's fmi2SetupExperiment; `stop` if
/// `stopTimeDefined`) and the mode.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: Instance3,
    start: Float64,
    stop: Option<Float64>,
) -> Status {
    unsafe {
        guard::<M>(c, "fmi3EnterInitializationMode", |i| {
            i.setup_experiment(start, stop)?;
            i.enter_initialization_mode()
        })
    }
}

/// Read `vrs` into `out`: the `time` reference (`has_time`: it is among them) from the
/// instance's time, the others by `read` (one call for all of them when `time` is not among
/// them, the common read).
fn with_time<M: Model, T>(
    inst: &mut Instance<M>,
    function: &str,
    (vrs, has_time): (&[Vr], bool),
    out: &mut [T],
    mut read: impl FnMut(&mut Instance<M>, &[Vr], &mut [T]) -> Result<()>,
    time: impl Fn(f64) -> T,
) -> Result<()> {
    if !has_time {
        return read(inst, vrs, out);
    }
    inst.require(function, READABLE)?;
    let t = crate::access::time_vr(M::VARIABLES);
    for (i, &vr) in vrs.iter().enumerate() {
        if vr == t {
            out[i] = time(inst.time());
        } else {
            read(inst, std::slice::from_ref(&vr), &mut out[i..=i])?;
        }
    }
    Ok(())
}

/// Every reference in `vrs` is one `access` moves, and `n_values` counts them (every variable
/// is a scalar): whether `time` is among them, found in the same pass.
fn check_access<M: Model>(
    function: &str,
    access: Access,
    vrs: &[Vr],
    n_values: usize,
) -> Result<bool> {
    let has_time = scan(M::VARIABLES, vrs, access)
        .map_err(|why| Fault::error(format!("{function}: {why}")))?;
    if n_values != vrs.len() {
        return Err(Fault::error(format!(
            "{function}: nValues is {n_values} for {} value references (every variable is a scalar)",
            vrs.len()
        )));
    }
    Ok(has_time)
}

/// The body of every fmi3Get* of a number or Boolean.
pub unsafe fn get<M: Model, T>(
    c: Instance3,
    function: &'static str,
    access: Access,
    (vr, nvr): (*const ValueReference, usize),
    (values, n_values): (*mut T, usize),
    convert: impl Fn(&Value) -> T,
    from_time: impl Fn(f64) -> T,
) -> Status {
    unsafe {
        guard::<M>(c, function, |inst| {
            let vrs = slice(vr, nvr).ok_or_else(|| null(function, "valueReferences"))?;
            // The usual read (fmi3GetFloat64 of finite, current Reals) in the one pass over
            // the values that finds them Reals: then no reference is of another type nor
            // `time`, which is in no table slot, and every check below would pass.
            if access == Access::Float64 && n_values == nvr {
                if let Some(out) = slice_mut(values, nvr) {
                    if inst.read_current_finite_reals(vrs, |i, v| out[i] = convert(v)) {
                        return Ok(());
                    }
                }
            }
            let has_time = check_access::<M>(function, access, vrs, n_values)?;
            let Some(kind) = access.kind() else {
                return inst.require(function, READABLE);
            };
            let out = slice_mut(values, nvr).ok_or_else(|| null(function, "values"))?;
            with_time(
                inst,
                function,
                (vrs, has_time),
                out,
                |inst, vrs, out| {
                    inst.get_each_of(function, kind, vrs, true, |i, v| out[i] = convert(v))
                },
                &from_time,
            )
        })
    }
}

/// fmi3GetString.
pub unsafe fn get_string<M: Model>(
    c: Instance3,
    (vr, nvr): (*const ValueReference, usize),
    (values, n_values): (*mut FmiString, usize),
) -> Status {
    const F: &str = "fmi3GetString";
    unsafe {
        guard::<M>(c, F, |inst| {
            let vrs = slice(vr, nvr).ok_or_else(|| null(F, "valueReferences"))?;
            // `time` is a Float64: the check refuses it here.
            check_access::<M>(F, Access::String, vrs, n_values)?;
            let out = slice_mut(values, nvr).ok_or_else(|| null(F, "values"))?;
            fmi2::abi::strings_out(inst, F, vrs, out)
        })
    }
}

/// The body of every fmi3Set*: `value(i)` converts the importer's element `i`.
pub unsafe fn set<M: Model, T>(
    c: Instance3,
    function: &'static str,
    access: Access,
    (vr, nvr): (*const ValueReference, usize),
    (values, n_values): (*const T, usize),
    value: impl Fn(&T) -> Result<Value>,
) -> Status {
    unsafe {
        guard::<M>(c, function, |inst| {
            let vrs = slice(vr, nvr).ok_or_else(|| null(function, "valueReferences"))?;
            // A family that is exactly one of the layer's value types moves what the FMI 2.0
            // checks of that type admit (`time` is in no table slot, so they refuse it). The
            // usual set then takes their one pass over the references; a set they refuse
            // changed nothing and takes the checks below, in their order, for the message.
            if let (true, Some(kind), Some(vals)) = (
                n_values == nvr && access.is_kind(),
                access.kind(),
                slice(values, nvr),
            ) {
                match inst.set_each(function, kind, vrs, |i| value(&vals[i])) {
                    Err(fault) if fault.status != Status::Warning => {}
                    done => return done,
                }
            }
            if check_access::<M>(function, access, vrs, n_values)? {
                return Err(Fault::error(format!(
                    "{function}: time is the independent variable: it is set by fmi3EnterInitializationMode, fmi3DoStep or fmi3SetTime"
                )));
            }
            let Some(kind) = access.kind() else {
                return inst.require(function, fmi2::instance::SETTABLE);
            };
            let vals = slice(values, nvr).ok_or_else(|| null(function, "values"))?;
            inst.set_each(function, kind, vrs, |i| value(&vals[i]))
        })
    }
}

/// An Int64 from the importer as the Integer of an Enumeration.
pub fn enumeration_value(function: &str, x: i64) -> Result<Value> {
    i32::try_from(x).map(Value::Integer).map_err(|_| {
        Fault::error(format!(
            "{function}: {x} is not a value of any Enumeration of this FMU"
        ))
    })
}

/// fmi3SetString: a null or non-UTF-8 string is refused.
pub unsafe fn set_string<M: Model>(
    c: Instance3,
    vrs: (*const ValueReference, usize),
    values: (*const FmiString, usize),
) -> Status {
    const F: &str = "fmi3SetString";
    // SAFETY: each element is a string the importer passes, NUL-terminated or null.
    let string_in = |&p: &FmiString| unsafe { fmi2::abi::string_in(F, p) };
    unsafe { set::<M, FmiString>(c, F, Access::String, vrs, values, string_in) }
}

/// fmi3DoStep: a step the model could not complete is fmi3Discard, its end in
/// `lastSuccessfulTime`; `terminateSimulation` says whether the model asked to end the
/// simulation (the flag behind fmi2Terminated; a discarded step is a failure, not such a
/// request). There are no events and no early returns.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: Instance3,
    t: Float64,
    h: Float64,
    event_handling_needed: *mut Boolean,
    terminate_simulation: *mut Boolean,
    early_return: *mut Boolean,
    last_successful_time: *mut Float64,
) -> Status {
    const F: &str = "fmi3DoStep";
    unsafe {
        let mut ended = None;
        let status = guard::<M>(c, F, |inst| {
            for (p, what) in [
                (event_handling_needed, "eventHandlingNeeded"),
                (terminate_simulation, "terminateSimulation"),
                (early_return, "earlyReturn"),
            ] {
                if p.is_null() {
                    return Err(null(F, what));
                }
            }
            if last_successful_time.is_null() {
                return Err(null(F, "lastSuccessfulTime"));
            }
            let step = inst.do_step(t, h);
            if step.is_ok() || inst.machine() == fmi2::instance::Machine::StepFailed {
                ended = Some((inst.terminate_requested(), inst.last_successful_time()));
            }
            step
        });
        if let Some((terminate, reached)) = ended {
            *event_handling_needed = 0;
            *early_return = 0;
            *terminate_simulation = terminate as Boolean;
            *last_successful_time = reached;
        }
        status
    }
}

/// fmi3GetDirectionalDerivative: `nSeed` must be `nKnowns`, `nSensitivity` `nUnknowns`.
pub unsafe fn get_directional_derivative<M: Model>(
    c: Instance3,
    (unknowns, n_unknowns): (*const ValueReference, usize),
    (knowns, n_knowns): (*const ValueReference, usize),
    (seed, n_seed): (*const Float64, usize),
    (sensitivity, n_sensitivity): (*mut Float64, usize),
) -> Status {
    const F: &str = "fmi3GetDirectionalDerivative";
    unsafe {
        guard::<M>(c, F, |inst| {
            if n_seed != n_knowns || n_sensitivity != n_unknowns {
                return Err(Fault::error(format!(
                    "{F}: nSeed = {n_seed} and nSensitivity = {n_sensitivity} must be nKnowns = {n_knowns} and nUnknowns = {n_unknowns} (every variable is a scalar)"
                )));
            }
            let u = slice(unknowns, n_unknowns).ok_or_else(|| null(F, "unknowns"))?;
            let k = slice(knowns, n_knowns).ok_or_else(|| null(F, "knowns"))?;
            let s = slice(seed, n_seed).ok_or_else(|| null(F, "seed"))?;
            let out = slice_mut(sensitivity, n_unknowns).ok_or_else(|| null(F, "sensitivity"))?;
            inst.directional_derivative(u, k, s, out)
        })
    }
}

/// fmi3UpdateDiscreteStates (Model Exchange, Event Mode): no iteration, no change of the
/// continuous states, the next time event if there is one. `flags` are its Boolean
/// out-arguments in order, the last `nextEventTimeDefined`.
pub unsafe fn update_discrete_states<M: Model>(
    c: Instance3,
    flags: [*mut Boolean; 5],
    next_event_time: *mut Float64,
) -> Status {
    unsafe {
        fmi2::abi::update_discrete_states::<M>(c, |f, e| {
            if flags.iter().any(|p| p.is_null()) || next_event_time.is_null() {
                return Err(null(f, "an out-argument"));
            }
            for p in flags {
                *p = 0;
            }
            *flags[4] = e.next_event_time.is_some() as Boolean;
            *next_event_time = e.next_event_time.unwrap_or(0.0);
            Ok(())
        })
    }
}

/// fmi3GetNumberOfContinuousStates / fmi3GetNumberOfEventIndicators (`states` false).
pub unsafe fn get_number<M: Model>(c: Instance3, states: bool, n: *mut usize) -> Status {
    let function = if states {
        "fmi3GetNumberOfContinuousStates"
    } else {
        "fmi3GetNumberOfEventIndicators"
    };
    unsafe {
        guard::<M>(c, function, |inst| {
            inst.require_interface(function, Interface::ModelExchange)?;
            let out = n.as_mut().ok_or_else(|| null(function, "the count"))?;
            *out = if states { inst.n_states() } else { 0 };
            Ok(())
        })
    }
}

/// fmi3EnterStepMode: only for an instance in Event Mode, which co-simulation instances of
/// this FMU never are (no `eventModeUsed`).
pub unsafe fn enter_step_mode<M: Model>(c: Instance3) -> Status {
    const F: &str = "fmi3EnterStepMode";
    unsafe {
        guard::<M>(c, F, |inst| {
            inst.require_interface(F, Interface::CoSimulation)?;
            Err(Fault::error(format!(
                "{F}: Illegal call sequence (in state {:?}): this FMU has no Event Mode in co-simulation, so an instance is in Step Mode from fmi3ExitInitializationMode on",
                inst.machine()
            )))
        })
    }
}

/// A function whose capability this FMU does not have: fmi3Error and a log line naming it
/// and why. Only a live instance is answered (anything else is fmi3Error without a log).
pub unsafe fn not_available<M: Model>(c: Instance3, function: &'static str, why: &str) -> Status {
    unsafe {
        guard::<M>(c, function, |_| {
            Err(Fault::error(format!("{function}: {why}")))
        })
    }
}
