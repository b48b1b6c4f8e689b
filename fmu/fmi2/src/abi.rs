//! The C ABI: every `fmi2*` function as a generic Rust function over the
//! model type (one body serves the Real, Integer and Boolean gets, one their sets).
//! [`export_fmu!`](crate::export_fmu) instantiates them as unmangled `extern "C"`
//! symbols in a model's `cdylib`.
//!
//! Each entry point checks its pointers, runs under `catch_unwind` (a panic
//! becomes fmi2Fatal and a log line, never an unwind into the host) and logs
//! the reason of any status worse than fmi2OK.
//!
//! Pointers an importer may get wrong are never followed blindly:
//! - a component is a tagged `Handle`: null, misaligned, freed (by
//!   fmi2FreeInstance) or another model's component is refused with fmi2Error
//!   (and fmi2FreeInstance of it does nothing), as far as its first word can
//!   tell (a pointer into unmapped memory cannot be checked without reading it);
//! - an `fmi2FMUstate` is only compared against the states this instance
//!   handed out ([`crate::pool`]), never dereferenced, so null, stale, foreign
//!   or never-written ones are fmi2Error.
//!
//! Out-parameters on failure: a call that does not end with fmi2OK or
//! fmi2Warning leaves every out-parameter as it was (values, strings, the
//! `*FMUstate` slot of fmi2GetFMUstate / fmi2DeSerializeFMUstate), except
//! fmi2SerializedFMUstateSize, which writes 0 to a non-null `size`, so an
//! importer that ignores the status sizes no buffer from a stale number.
//!
//! Safety contract of every `unsafe fn` here: the arguments are those an FMI
//! 2.0 importer passes, i.e. a component returned by `instantiate` (or null),
//! and arrays holding as many elements as their length arguments say.
#![allow(clippy::missing_safety_doc)]

pub use crate::instance::Names;
use crate::instance::{panic_text, Core, EventInfo, Fault, Instance, Result, Version};
use crate::instance::{ERROR, STEP_FAILED, TERMINATED};
use crate::instance::{INIT, INSTANTIATED, STATEFUL, STEP_COMPLETE};
use crate::logger::Logger;
use crate::model::Model;
use crate::types::*;
use crate::variables::{Kind, Value, Vr};
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What an `fmi2Component` points to: the instance behind a tag that says it
/// is a live instance of this model.
#[repr(C)]
struct Handle<M: Model> {
    tag: u64,
    inst: Instance<M>,
}

/// FNV-1a of the model identifier, so a component of another model loaded in
/// the same process does not pass for one of this model.
const fn tag_of(id: &str) -> u64 {
    auv_numerics::hash::fnv1a(id.as_bytes(), auv_numerics::hash::FNV_OFFSET)
}

impl<M: Model> Handle<M> {
    /// The tag of a live instance (never 0, the tag fmi2FreeInstance leaves).
    const LIVE: u64 = tag_of(M::INFO.model_identifier) | 1;
}

/// The live instance behind `c`: `None` for null, misaligned, freed or
/// another model's components.
unsafe fn instance<'a, M: Model>(c: Component) -> Option<&'a mut Instance<M>> {
    let h = c as *mut Handle<M>;
    if h.is_null() || !h.is_aligned() {
        return None;
    }
    // SAFETY: `c` is non-null and aligned; an importer passes what
    // fmi2Instantiate returned, whose first word is the tag. Only the tag is
    // read until it says the rest is a live instance.
    unsafe {
        if std::ptr::addr_of!((*h).tag).read_volatile() != Handle::<M>::LIVE {
            return None;
        }
        Some(&mut (*h).inst)
    }
}

fn category(status: Status) -> &'static str {
    match status {
        Status::Warning => "logStatusWarning",
        Status::Discard => "logStatusDiscard",
        Status::Fatal => "logStatusFatal",
        _ => "logStatusError",
    }
}

/// Run `f` on the instance behind `c`, turning faults and panics into a status.
pub unsafe fn guard<M: Model>(
    c: Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> Result<()>,
) -> Status {
    unsafe { guard_named::<M>(c, (function, function), |inst, _| f(inst)) }
}

/// [`guard`] for an entry point of both versions: `f` gets the name of the instance's.
pub unsafe fn guard_named<'a, M: Model>(
    c: Component,
    names: (&'a str, &'a str),
    f: impl FnOnce(&mut Instance<M>, &'a str) -> Result<()>,
) -> Status {
    // SAFETY: the importer passes a component from fmi2Instantiate (checked).
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return Status::Error;
    };
    let function = match inst.version() {
        Version::Fmi2 => names.0,
        Version::Fmi3 => names.1,
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst, function))) {
        Ok(Ok(())) => Status::Ok,
        Ok(Err(fault)) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.logger
                    .log(fault.status, category(fault.status), &fault.message)
            }));
            fault.status
        }
        Err(p) => {
            inst.set_fatal();
            let msg = format!("{function}: internal error: {}", panic_text(&*p));
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.logger.log(Status::Fatal, "logStatusFatal", &msg)
            }));
            Status::Fatal
        }
    }
}

/// A C array as a slice; `None` for a null pointer with a nonzero length.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the caller promises `n` elements at `p`.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A writable C array as a slice; `None` for a null pointer with a nonzero length.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the caller promises `n` writable elements at `p`.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// The refusal of a null pointer argument.
pub fn null(function: &str, what: &str) -> Fault {
    Fault::error(format!("{function}: {what} is a null pointer"))
}

/// A C string as UTF-8; `None` for null or invalid UTF-8.
pub unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller passes a NUL-terminated string.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

pub fn types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn version() -> *const c_char {
    c"2.0".as_ptr()
}

/// The name an instance logs under, and what was wrong with the one given:
/// a null or empty name becomes the model identifier, invalid UTF-8 is
/// replaced by U+FFFD. The instance is created either way.
pub fn instance_name<M: Model>(function: &str, given: Option<&CStr>) -> (String, Option<String>) {
    let id = M::INFO.model_identifier;
    match given.map(|s| s.to_str()) {
        None => (
            id.to_string(),
            Some(format!(
                "{function}: instanceName is a null pointer; logging as {id:?}"
            )),
        ),
        Some(Ok("")) => (
            id.to_string(),
            Some(format!(
                "{function}: instanceName is empty; logging as {id:?}"
            )),
        ),
        Some(Ok(name)) => (name.to_string(), None),
        Some(Err(_)) => {
            let lossy = given
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            let problem = format!("{function}: instanceName is not UTF-8; logging as {lossy:?}");
            (lossy, Some(problem))
        }
    }
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    name: CString,
    fmu_type: c_int,
    guid: CString,
    _resource_location: CString,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    let run = || {
        // SAFETY: pointers come from the importer, checked for null.
        let (callback, env) = match unsafe { functions.as_ref() } {
            Some(f) => (f.logger, f.component_environment),
            None => (None, std::ptr::null_mut()),
        };
        // SAFETY: a non-null name is a NUL-terminated string.
        let (name, problem) = instance_name::<M>("fmi2Instantiate", unsafe {
            name.as_ref().map(|p| CStr::from_ptr(p))
        });
        let name = name.as_str();
        let logger = Logger::new(callback, env, name, logging_on != 0);
        if let Some(problem) = problem {
            logger.log(Status::Warning, "logStatusWarning", &problem);
        }
        let Some(guid) = (unsafe { c_str(guid) }) else {
            logger.error("fmi2Instantiate: fmuGUID is missing");
            return None;
        };
        match Instance::<M>::new(logger, fmu_type, guid) {
            Ok(inst) => Some(into_component(inst)),
            Err(_) => {
                // `new` consumed the logger; report through a fresh one.
                let logger = Logger::new(callback, env, name, true);
                logger.error(&format!(
                    "fmi2Instantiate: GUID {guid:?} or fmuType {fmu_type} does not match {} (GUID {}, co-simulation)",
                    M::INFO.model_identifier,
                    crate::description::guid(&M::INFO, M::VARIABLES)
                ));
                None
            }
        }
    };
    catch_unwind(AssertUnwindSafe(run))
        .ok()
        .flatten()
        .unwrap_or(std::ptr::null_mut())
}

/// A new instance as the component handed to the importer.
pub fn into_component<M: Model>(inst: Instance<M>) -> Component {
    Box::into_raw(Box::new(Handle {
        tag: Handle::<M>::LIVE,
        inst,
    })) as Component
}

/// Frees the instance and every FMU state it handed out; a component that is
/// not a live instance (null, freed already) is left alone.
pub unsafe fn free_instance<M: Model>(c: Component) {
    // SAFETY: the importer passes a component from fmi2Instantiate (checked).
    if unsafe { instance::<M>(c) }.is_none() {
        return;
    }
    let h = c as *mut Handle<M>;
    // SAFETY: a live handle we created with Box::into_raw in `instantiate`;
    // its tag is cleared first, so a second fmi2FreeInstance finds it dead.
    unsafe { std::ptr::addr_of_mut!((*h).tag).write_volatile(0) };
    let _ = catch_unwind(AssertUnwindSafe(|| drop(unsafe { Box::from_raw(h) })));
}

/// fmi2SetDebugLogging and fmi3SetDebugLogging.
pub unsafe fn set_debug_logging<M: Model>(
    c: Component,
    on: bool,
    n: usize,
    categories: *const CString,
) -> Status {
    unsafe {
        guard_named::<M>(
            c,
            ("fmi2SetDebugLogging", "fmi3SetDebugLogging"),
            |inst, f| {
                inst.require(f, STATEFUL)?;
                let cats = slice(categories, n).ok_or_else(|| null(f, "categories"))?;
                let names: Option<Vec<String>> =
                    cats.iter().map(|&p| c_str(p).map(str::to_string)).collect();
                let names = names.ok_or_else(|| null(f, "a category name"))?;
                inst.logger
                    .set_debug_logging(on, &names)
                    .map_err(|e| Fault::error(format!("{f}: {e}")))
            },
        )
    }
}

/// fmi2SetupExperiment: `stop` is the stop time if `stopTimeDefined` (the tolerance is unused).
pub unsafe fn setup_experiment<M: Model>(c: Component, start: Real, stop: Option<Real>) -> Status {
    unsafe {
        guard::<M>(c, "fmi2SetupExperiment", |i| {
            i.setup_experiment(start, stop)
        })
    }
}

pub unsafe fn enter_initialization_mode<M: Model>(c: Component) -> Status {
    unsafe {
        guard::<M>(c, "fmi2EnterInitializationMode", |i| {
            i.enter_initialization_mode()
        })
    }
}

/// fmi2ExitInitializationMode and fmi3ExitInitializationMode.
pub unsafe fn exit_initialization_mode<M: Model>(c: Component) -> Status {
    const F: Names = ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode");
    unsafe { guard_named::<M>(c, F, |i, _| i.exit_initialization_mode()) }
}

/// fmi2Terminate and fmi3Terminate.
pub unsafe fn terminate<M: Model>(c: Component) -> Status {
    unsafe { guard_named::<M>(c, ("fmi2Terminate", "fmi3Terminate"), |i, _| i.terminate()) }
}

/// fmi2Reset and fmi3Reset.
pub unsafe fn reset<M: Model>(c: Component) -> Status {
    unsafe { guard_named::<M>(c, ("fmi2Reset", "fmi3Reset"), |i, _| i.reset()) }
}

/// Shared body of fmi2GetReal, fmi2GetInteger and fmi2GetBoolean: `convert` gives the C value.
pub unsafe fn get<M: Model, T>(
    c: Component,
    function: &str,
    kind: Kind,
    vr: *const ValueReference,
    n: usize,
    out: *mut T,
    convert: impl Fn(&Value) -> T,
) -> Status {
    unsafe {
        guard::<M>(c, function, |inst| {
            let vrs = slice(vr, n).ok_or_else(|| null(function, "vr"))?;
            let out = slice_mut(out, n).ok_or_else(|| null(function, "value"))?;
            inst.get_each(function, kind, vrs, |i, v| out[i] = convert(v))
        })
    }
}

/// Shared body of the four fmi2Set* functions: `convert` gives the layer's value.
pub unsafe fn set<M: Model, T>(
    c: Component,
    function: &str,
    kind: Kind,
    vr: *const ValueReference,
    n: usize,
    values: *const T,
    convert: impl Fn(&T) -> Result<Value>,
) -> Status {
    unsafe {
        guard::<M>(c, function, |inst| {
            let vrs = slice(vr, n).ok_or_else(|| null(function, "vr"))?;
            let vals = slice(values, n).ok_or_else(|| null(function, "value"))?;
            inst.set_each(function, kind, vrs, |i| convert(&vals[i]))
        })
    }
}

/// A Real as fmi2GetReal and fmi3GetFloat64 return it (the checks before refuse another type).
pub fn real_out(v: &Value) -> f64 {
    match v {
        Value::Real(x) => *x,
        _ => f64::NAN,
    }
}

/// An Integer as fmi2GetInteger, fmi3GetInt32 and fmi3GetInt64 return it.
pub fn integer_out(v: &Value) -> i32 {
    match v {
        Value::Integer(x) => *x,
        _ => 0,
    }
}

/// A Boolean as fmi2GetBoolean and fmi3GetBoolean return it.
pub fn boolean_out(v: &Value) -> bool {
    matches!(v, Value::Boolean(true))
}

pub unsafe fn get_string<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    v: *mut CString,
) -> Status {
    const F: &str = "fmi2GetString";
    unsafe {
        guard::<M>(c, F, |inst| {
            let vrs = slice(vr, n).ok_or_else(|| null(F, "vr"))?;
            let out = slice_mut(v, n).ok_or_else(|| null(F, "value"))?;
            strings_out(inst, F, vrs, out)
        })
    }
}

/// The Strings at `vrs` into `out` as C strings, which stay valid until the instance's next
/// get of a String (fmi2GetString, fmi3GetString).
pub fn strings_out<M: Model>(
    inst: &mut Instance<M>,
    function: &str,
    vrs: &[Vr],
    out: &mut [CString],
) -> Result<()> {
    let mut texts = Vec::with_capacity(vrs.len());
    inst.get_each(function, Kind::String, vrs, |_, x| {
        if let Value::String(s) = x {
            texts.push(std::ffi::CString::new(s.replace('\0', "")).unwrap_or_default());
        }
    })?;
    inst.strings_out = texts;
    for (slot, s) in out.iter_mut().zip(&inst.strings_out) {
        *slot = s.as_ptr();
    }
    Ok(())
}

pub unsafe fn set_string<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    v: *const CString,
) -> Status {
    const F: &str = "fmi2SetString";
    unsafe { set::<M, CString>(c, F, Kind::String, vr, n, v, |&p| string_in(F, p)) }
}

/// A String from the importer (fmi2SetString, fmi3SetString): refused if null or not UTF-8.
pub unsafe fn string_in(function: &str, p: CString) -> Result<Value> {
    // SAFETY: the caller passes a NUL-terminated string or null.
    unsafe { c_str(p) }
        .map(|s| Value::String(s.to_string()))
        .ok_or_else(|| null(function, "a string (or it is not UTF-8)"))
}

/// The state behind `state`, if this instance handed it out and it is not freed.
fn state_of<'a, M: Model>(
    inst: &'a Instance<M>,
    function: &str,
    state: FmuStatePtr,
) -> Result<&'a Core<M>> {
    if state.is_null() {
        return Err(null(function, "FMUstate"));
    }
    inst.states.get(state).ok_or_else(|| {
        Fault::error(format!(
            "{function}: FMUstate {state:p} is not a live FMU state of this instance"
        ))
    })
}

/// Store `core` in the caller's slot: a new state when it holds null, else
/// the earlier state of this instance it points to, overwritten (as the
/// standard allows).
fn hand_out<M: Model>(
    inst: &mut Instance<M>,
    function: &str,
    slot: &mut FmuStatePtr,
    core: Core<M>,
) -> Result<()> {
    if slot.is_null() {
        *slot = inst.states.insert(core);
        return Ok(());
    }
    let p = *slot;
    let old = inst.states.get_mut(p).ok_or_else(|| {
        Fault::error(format!(
            "{function}: *FMUstate {p:p} is neither null nor a live FMU state of this instance"
        ))
    })?;
    *old = core;
    Ok(())
}

pub unsafe fn get_fmu_state<M: Model>(c: Component, state: *mut FmuStatePtr) -> Status {
    const F: Names = ("fmi2GetFMUstate", "fmi3GetFMUState");
    unsafe {
        guard_named::<M>(c, F, |inst, f| {
            let slot = state.as_mut().ok_or_else(|| null(f, "FMUstate"))?;
            let core = inst.get_state()?;
            hand_out(inst, f, slot, core)
        })
    }
}

pub unsafe fn set_fmu_state<M: Model>(c: Component, state: FmuStatePtr) -> Status {
    const F: Names = ("fmi2SetFMUstate", "fmi3SetFMUState");
    unsafe {
        guard_named::<M>(c, F, |inst, f| {
            inst.require(f, STATEFUL)?;
            let core = state_of(inst, f, state)?.clone();
            inst.set_state(&core)
        })
    }
}

pub unsafe fn free_fmu_state<M: Model>(c: Component, state: *mut FmuStatePtr) -> Status {
    const F: Names = ("fmi2FreeFMUstate", "fmi3FreeFMUState");
    unsafe {
        guard_named::<M>(c, F, |inst, f| {
            inst.require(f, STATEFUL)?;
            let slot = state.as_mut().ok_or_else(|| null(f, "FMUstate"))?;
            if !slot.is_null() {
                if !inst.states.remove(*slot) {
                    return Err(Fault::error(format!(
                        "{f}: FMUstate {:p} is not a live FMU state of this instance",
                        *slot
                    )));
                }
                *slot = std::ptr::null_mut();
            }
            Ok(())
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Component,
    state: FmuStatePtr,
    size: *mut usize,
) -> Status {
    const F: Names = ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize");
    unsafe {
        let status = guard_named::<M>(c, F, |inst, f| {
            inst.require(f, STATEFUL)?;
            let core = state_of(inst, f, state)?;
            let size = size.as_mut().ok_or_else(|| null(f, "size"))?;
            *size = inst.serialize(core).len();
            Ok(())
        });
        if status != Status::Ok {
            if let Some(size) = size.as_mut() {
                *size = 0;
            }
        }
        status
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: Component,
    state: FmuStatePtr,
    bytes: *mut Byte,
    size: usize,
) -> Status {
    const F: Names = ("fmi2SerializeFMUstate", "fmi3SerializeFMUState");
    unsafe {
        guard_named::<M>(c, F, |inst, f| {
            inst.require(f, STATEFUL)?;
            let data = inst.serialize(state_of(inst, f, state)?);
            if size < data.len() {
                return Err(Fault::error(format!(
                    "{f}: buffer of {size} bytes is smaller than the {} needed",
                    data.len()
                )));
            }
            let out = slice_mut(bytes as *mut u8, data.len())
                .ok_or_else(|| null(f, "serializedState"))?;
            out.copy_from_slice(&data);
            Ok(())
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Component,
    bytes: *const Byte,
    size: usize,
    state: *mut FmuStatePtr,
) -> Status {
    const F: Names = ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState");
    unsafe {
        guard_named::<M>(c, F, |inst, f| {
            inst.require(f, STATEFUL)?;
            let data = slice(bytes as *const u8, size).ok_or_else(|| null(f, "serializedState"))?;
            let slot = state.as_mut().ok_or_else(|| null(f, "FMUstate"))?;
            let core = inst
                .deserialize(data)
                .map_err(|e| Fault::error(format!("{f}: {e}")))?;
            hand_out(inst, f, slot, core)
        })
    }
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative<M: Model>(
    c: Component,
    unknown: *const ValueReference,
    n_unknown: usize,
    known: *const ValueReference,
    n_known: usize,
    dv_known: *const Real,
    dv_unknown: *mut Real,
) -> Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    unsafe {
        guard::<M>(c, F, |inst| {
            let unknowns: &[Vr] =
                slice(unknown, n_unknown).ok_or_else(|| null(F, "vUnknown_ref"))?;
            let knowns: &[Vr] = slice(known, n_known).ok_or_else(|| null(F, "vKnown_ref"))?;
            let seed = slice(dv_known, n_known).ok_or_else(|| null(F, "dvKnown"))?;
            let out = slice_mut(dv_unknown, n_unknown).ok_or_else(|| null(F, "dvUnknown"))?;
            inst.directional_derivative(unknowns, knowns, seed, out)
        })
    }
}

/// fmi2SetTime and fmi3SetTime.
pub unsafe fn set_time<M: Model>(c: Component, t: Real) -> Status {
    unsafe { guard_named::<M>(c, ("fmi2SetTime", "fmi3SetTime"), |i, _| i.set_time(t)) }
}

/// fmi2SetContinuousStates and fmi3SetContinuousStates.
pub unsafe fn set_continuous_states<M: Model>(c: Component, x: *const Real, nx: usize) -> Status {
    const F: Names = ("fmi2SetContinuousStates", "fmi3SetContinuousStates");
    unsafe {
        guard_named::<M>(c, F, |inst, f| {
            let x = slice(x, nx).ok_or_else(|| null(f, "x"))?;
            inst.set_continuous_states(x)
        })
    }
}

/// fmi2GetContinuousStates / fmi2GetDerivatives (`derivatives`) and their FMI 3.0 twins
/// fmi3GetContinuousStates / fmi3GetContinuousStateDerivatives.
pub unsafe fn get_continuous<M: Model>(
    c: Component,
    derivatives: bool,
    out: *mut Real,
    nx: usize,
) -> Status {
    let names = if derivatives {
        ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives")
    } else {
        ("fmi2GetContinuousStates", "fmi3GetContinuousStates")
    };
    unsafe {
        guard_named::<M>(c, names, |inst, f| {
            let out = slice_mut(out, nx).ok_or_else(|| null(f, "values"))?;
            inst.continuous(derivatives, out)
        })
    }
}

/// fmi2GetNominalsOfContinuousStates and fmi3GetNominalsOfContinuousStates.
pub unsafe fn get_nominals<M: Model>(c: Component, out: *mut Real, nx: usize) -> Status {
    const F: Names = (
        "fmi2GetNominalsOfContinuousStates",
        "fmi3GetNominalsOfContinuousStates",
    );
    unsafe {
        guard_named::<M>(c, F, |inst, f| {
            let out = slice_mut(out, nx).ok_or_else(|| null(f, "x_nominal"))?;
            inst.nominals(out)
        })
    }
}

/// fmi2GetEventIndicators and fmi3GetEventIndicators: there are none.
pub unsafe fn get_event_indicators<M: Model>(c: Component, n: usize) -> Status {
    const F: Names = ("fmi2GetEventIndicators", "fmi3GetEventIndicators");
    unsafe { guard_named::<M>(c, F, |inst, _| inst.event_indicators(n)) }
}

/// fmi2EnterEventMode and fmi3EnterEventMode.
pub unsafe fn enter_event_mode<M: Model>(c: Component) -> Status {
    const F: Names = ("fmi2EnterEventMode", "fmi3EnterEventMode");
    unsafe { guard_named::<M>(c, F, |i, _| i.enter_event_mode()) }
}

/// fmi2EnterContinuousTimeMode and fmi3EnterContinuousTimeMode.
pub unsafe fn enter_continuous_time_mode<M: Model>(c: Component) -> Status {
    const F: Names = ("fmi2EnterContinuousTimeMode", "fmi3EnterContinuousTimeMode");
    unsafe { guard_named::<M>(c, F, |i, _| i.enter_continuous_time_mode()) }
}

/// fmi2CompletedIntegratorStep and fmi3CompletedIntegratorStep: the flags `enterEventMode` and
/// `terminateSimulation` (`fmi2Boolean` or `fmi3Boolean`) are both false on success.
pub unsafe fn completed_integrator_step<M: Model, B: From<bool>>(
    c: Component,
    enter_event_mode: *mut B,
    terminate_simulation: *mut B,
) -> Status {
    const F: Names = ("fmi2CompletedIntegratorStep", "fmi3CompletedIntegratorStep");
    unsafe {
        guard_named::<M>(c, F, |i, f| {
            i.completed_integrator_step()?;
            let e = enter_event_mode
                .as_mut()
                .ok_or_else(|| null(f, "enterEventMode"))?;
            let t = terminate_simulation
                .as_mut()
                .ok_or_else(|| null(f, "terminateSimulation"))?;
            (*e, *t) = (B::from(false), B::from(false));
            Ok(())
        })
    }
}

/// fmi2NewDiscreteStates and fmi3UpdateDiscreteStates: `write` gets what the event iteration
/// found, to store in the version's out-arguments.
pub unsafe fn update_discrete_states<M: Model>(
    c: Component,
    write: impl FnOnce(&'static str, EventInfo) -> Result<()>,
) -> Status {
    const F: Names = ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates");
    unsafe {
        guard_named::<M>(c, F, |i, f| {
            let info = i.update_discrete_states()?;
            write(f, info)
        })
    }
}

/// `fmi2EventInfo`.
#[repr(C)]
pub struct EventInfo2 {
    pub new_discrete_states_needed: Boolean,
    pub terminate_simulation: Boolean,
    pub nominals_of_continuous_states_changed: Boolean,
    pub values_of_continuous_states_changed: Boolean,
    pub next_event_time_defined: Boolean,
    pub next_event_time: Real,
}

/// fmi2NewDiscreteStates.
pub unsafe fn new_discrete_states<M: Model>(c: Component, info: *mut EventInfo2) -> Status {
    unsafe {
        update_discrete_states::<M>(c, |f, e| {
            let out = info.as_mut().ok_or_else(|| null(f, "fmi2EventInfo"))?;
            *out = EventInfo2 {
                new_discrete_states_needed: 0,
                terminate_simulation: 0,
                nominals_of_continuous_states_changed: 0,
                values_of_continuous_states_changed: 0,
                next_event_time_defined: e.next_event_time.is_some() as Boolean,
                next_event_time: e.next_event_time.unwrap_or(0.0),
            };
            Ok(())
        })
    }
}

/// A function this FMU has no capability for: fmi2Error and a log line
/// saying why, as the Modelica Reference-FMUs' `fmi2Functions.c` answers
/// (fmi2Discard is not among the statuses the standard lets these functions
/// return). The state table still applies first: outside the states it
/// allows, the log line names the illegal call sequence instead.
unsafe fn not_available<M: Model>(c: Component, function: &str, allowed: u16, why: &str) -> Status {
    unsafe {
        guard::<M>(c, function, |inst| {
            inst.require(function, allowed)?;
            Err(Fault::error(format!("{function}: {why}")))
        })
    }
}

pub unsafe fn set_real_input_derivatives<M: Model>(c: Component) -> Status {
    unsafe {
        not_available::<M>(
            c,
            "fmi2SetRealInputDerivatives",
            INSTANTIATED | INIT | STEP_COMPLETE,
            "canInterpolateInputs is false: input derivatives are ignored",
        )
    }
}

pub unsafe fn get_real_output_derivatives<M: Model>(c: Component) -> Status {
    unsafe {
        not_available::<M>(
            c,
            "fmi2GetRealOutputDerivatives",
            STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR,
            "maxOutputDerivativeOrder is 0: no output derivatives",
        )
    }
}

pub unsafe fn do_step<M: Model>(c: Component, t: Real, h: Real, _no_prior: Boolean) -> Status {
    unsafe { guard::<M>(c, "fmi2DoStep", |i| i.do_step(t, h)) }
}

/// Steps are synchronous: there is never a step to cancel.
pub unsafe fn cancel_step<M: Model>(c: Component) -> Status {
    unsafe {
        not_available::<M>(
            c,
            "fmi2CancelStep",
            STEP_COMPLETE | STEP_FAILED,
            "no fmi2DoStep is pending (steps are synchronous)",
        )
    }
}

/// Where the fmi2Get*Status functions may be called.
const STATUS_STATES: u16 = STEP_COMPLETE | STEP_FAILED | TERMINATED;

/// Shared body of the five status functions: `read` gives the value for the
/// kinds this FMU knows, `None` for the others, which answer fmi2Discard
/// (the standard's rule for a status the slave cannot retrieve).
unsafe fn get_status<M: Model, T>(
    c: Component,
    function: &str,
    kind: c_int,
    value: *mut T,
    read: impl FnOnce(&Instance<M>, c_int) -> Option<T>,
) -> Status {
    unsafe {
        guard::<M>(c, function, |inst| {
            inst.require(function, STATUS_STATES)?;
            let out = value.as_mut().ok_or_else(|| null(function, "value"))?;
            let x = read(inst, kind).ok_or_else(|| {
                Fault::discard(format!(
                    "{function}: status kind {kind} is not available (steps are synchronous; \
                     this FMU reports fmi2LastSuccessfulTime as Real and fmi2Terminated as Boolean)"
                ))
            })?;
            *out = x;
            Ok(())
        })
    }
}

pub unsafe fn get_status_of<M: Model>(c: Component, kind: c_int, value: *mut Status) -> Status {
    unsafe { get_status::<M, Status>(c, "fmi2GetStatus", kind, value, |_, _| None) }
}

pub unsafe fn get_real_status<M: Model>(c: Component, kind: c_int, value: *mut Real) -> Status {
    unsafe {
        get_status::<M, Real>(c, "fmi2GetRealStatus", kind, value, |inst, k| {
            (k == LAST_SUCCESSFUL_TIME).then(|| inst.last_successful_time())
        })
    }
}

pub unsafe fn get_integer_status<M: Model>(
    c: Component,
    kind: c_int,
    value: *mut Integer,
) -> Status {
    unsafe { get_status::<M, Integer>(c, "fmi2GetIntegerStatus", kind, value, |_, _| None) }
}

pub unsafe fn get_boolean_status<M: Model>(
    c: Component,
    kind: c_int,
    value: *mut Boolean,
) -> Status {
    unsafe {
        get_status::<M, Boolean>(c, "fmi2GetBooleanStatus", kind, value, |inst, k| {
            (k == crate::types::TERMINATED).then(|| inst.terminate_requested() as Boolean)
        })
    }
}

pub unsafe fn get_string_status<M: Model>(
    c: Component,
    kind: c_int,
    value: *mut CString,
) -> Status {
    unsafe { get_status::<M, CString>(c, "fmi2GetStringStatus", kind, value, |_, _| None) }
}

/// Export the 34 FMI 2.0 co-simulation and the 10 Model Exchange functions for `$model`,
/// unprefixed (a co-simulation-only model refuses Model Exchange instances).
/// Put exactly one `export_fmu!` in a model's `cdylib` crate.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        /// The model type the exported FMI functions run.
        type Fmi2ExportedModel = $model;
        pub mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use std::ffi::{c_char, c_int};
            use $crate::abi;
            use $crate::types::*;
            use $crate::variables::{Kind, Value};
            type M = super::Fmi2ExportedModel;

            /// These entry points as a table, for tests and benches that call them.
            pub const C_ABI: $crate::testing::CAbi = $crate::testing::CAbi {
                info: <M as $crate::Model>::INFO,
                variables: <M as $crate::Model>::VARIABLES,
                instantiate: fmi2Instantiate,
                setup_experiment: fmi2SetupExperiment,
                enter_initialization_mode: fmi2EnterInitializationMode,
                exit_initialization_mode: fmi2ExitInitializationMode,
                set_real: fmi2SetReal,
                set_integer: fmi2SetInteger,
                set_boolean: fmi2SetBoolean,
                get_real: fmi2GetReal,
                get_fmu_state: fmi2GetFMUstate,
                free_fmu_state: fmi2FreeFMUstate,
                serialized_fmu_state_size: fmi2SerializedFMUstateSize,
                serialize_fmu_state: fmi2SerializeFMUstate,
                do_step: fmi2DoStep,
                get_real_status: fmi2GetRealStatus,
                free_instance: fmi2FreeInstance,
            };

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Component,
                on: Boolean,
                n: usize,
                cats: *const CString,
            ) -> Status {
                unsafe { abi::set_debug_logging::<M>(c, on != 0, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: CString,
                ty: c_int,
                guid: CString,
                res: CString,
                f: *const CallbackFunctions,
                visible: Boolean,
                logging: Boolean,
            ) -> Component {
                unsafe { abi::instantiate::<M>(name, ty, guid, res, f, visible, logging) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
                unsafe { abi::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Component,
                _td: Boolean,
                _tol: Real,
                t0: Real,
                sd: Boolean,
                t1: Real,
            ) -> Status {
                unsafe { abi::setup_experiment::<M>(c, t0, (sd != 0).then_some(t1)) }
            }
            $crate::__instance_calls! { Component:
                fmi2EnterInitializationMode = abi::enter_initialization_mode;
                fmi2ExitInitializationMode = abi::exit_initialization_mode;
                fmi2Terminate = abi::terminate;
                fmi2Reset = abi::reset;
                fmi2EnterEventMode = abi::enter_event_mode;
                fmi2EnterContinuousTimeMode = abi::enter_continuous_time_mode;
                fmi2CancelStep = abi::cancel_step;
            }
            $crate::__fmi2_values! {
                fmi2GetReal fmi2SetReal Real = Real: abi::real_out, |x: &Real| Ok(Value::Real(*x));
                fmi2GetInteger fmi2SetInteger Integer = Integer: abi::integer_out, |x: &Integer| Ok(Value::Integer(*x));
                fmi2GetBoolean fmi2SetBoolean Boolean = Boolean: |v| abi::boolean_out(v) as Boolean, |x: &Boolean| Ok(Value::Boolean(*x != 0));
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *mut CString,
            ) -> Status {
                unsafe { abi::get_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *const CString,
            ) -> Status {
                unsafe { abi::set_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, s: *mut FmuStatePtr) -> Status {
                unsafe { abi::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, s: FmuStatePtr) -> Status {
                unsafe { abi::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, s: *mut FmuStatePtr) -> Status {
                unsafe { abi::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Component,
                s: FmuStatePtr,
                size: *mut usize,
            ) -> Status {
                unsafe { abi::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Component,
                s: FmuStatePtr,
                b: *mut Byte,
                size: usize,
            ) -> Status {
                unsafe { abi::serialize_fmu_state::<M>(c, s, b, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Component,
                b: *const Byte,
                size: usize,
                s: *mut FmuStatePtr,
            ) -> Status {
                unsafe { abi::deserialize_fmu_state::<M>(c, b, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Component,
                u: *const ValueReference,
                nu: usize,
                k: *const ValueReference,
                nk: usize,
                dk: *const Real,
                du: *mut Real,
            ) -> Status {
                unsafe { abi::get_directional_derivative::<M>(c, u, nu, k, nk, dk, du) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: Component,
                info: *mut abi::EventInfo2,
            ) -> Status {
                unsafe { abi::new_discrete_states::<M>(c, info) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: Component,
                _no_prior: Boolean,
                enter_event_mode: *mut Boolean,
                terminate: *mut Boolean,
            ) -> Status {
                unsafe { abi::completed_integrator_step::<M, Boolean>(c, enter_event_mode, terminate) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: Component, t: Real) -> Status {
                unsafe { abi::set_time::<M>(c, t) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: Component,
                x: *const Real,
                nx: usize,
            ) -> Status {
                unsafe { abi::set_continuous_states::<M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: Component,
                dx: *mut Real,
                nx: usize,
            ) -> Status {
                unsafe { abi::get_continuous::<M>(c, true, dx, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: Component,
                _z: *mut Real,
                nz: usize,
            ) -> Status {
                unsafe { abi::get_event_indicators::<M>(c, nz) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: Component,
                x: *mut Real,
                nx: usize,
            ) -> Status {
                unsafe { abi::get_continuous::<M>(c, false, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: Component,
                x: *mut Real,
                nx: usize,
            ) -> Status {
                unsafe { abi::get_nominals::<M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Component,
                _vr: *const ValueReference,
                _n: usize,
                _order: *const Integer,
                _v: *const Real,
            ) -> Status {
                unsafe { abi::set_real_input_derivatives::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Component,
                _vr: *const ValueReference,
                _n: usize,
                _order: *const Integer,
                _v: *mut Real,
            ) -> Status {
                unsafe { abi::get_real_output_derivatives::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Component,
                t: Real,
                h: Real,
                no_prior: Boolean,
            ) -> Status {
                unsafe { abi::do_step::<M>(c, t, h, no_prior) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Component,
                k: c_int,
                v: *mut Status,
            ) -> Status {
                unsafe { abi::get_status_of::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Component,
                k: c_int,
                v: *mut Real,
            ) -> Status {
                unsafe { abi::get_real_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Component,
                k: c_int,
                v: *mut Integer,
            ) -> Status {
                unsafe { abi::get_integer_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Component,
                k: c_int,
                v: *mut Boolean,
            ) -> Status {
                unsafe { abi::get_boolean_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Component,
                k: c_int,
                v: *mut CString,
            ) -> Status {
                unsafe { abi::get_string_status::<M>(c, k, v) }
            }
        }
    };
}

/// The get/set pair of each value type but String, for [`export_fmu!`] (which has `M`, `abi`
/// and the C types in scope): `$get`/`$set` move the C type `$t` of the layer's `Kind::$kind`,
/// `$to` and `$from` convert.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_values {
    ($($get:ident $set:ident $t:ty = $kind:ident: $to:expr, $from:expr;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: Component,
            vr: *const ValueReference,
            n: usize,
            v: *mut $t,
        ) -> Status {
            unsafe { abi::get::<M, $t>(c, stringify!($get), Kind::$kind, vr, n, v, $to) }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: Component,
            vr: *const ValueReference,
            n: usize,
            v: *const $t,
        ) -> Status {
            unsafe { abi::set::<M, $t>(c, stringify!($set), Kind::$kind, vr, n, v, $from) }
        }
    )*};
}

/// Entry points that take only the instance (`$instance`, the version's handle type) and
/// return the status of `$f::<M>(c)`, for the `export_fmu!` macros (which have `M` in scope).
#[doc(hidden)]
#[macro_export]
macro_rules! __instance_calls {
    ($instance:ty: $($name:ident = $($f:ident)::+;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: $instance) -> Status {
            unsafe { $($f)::+::<M>(c) }
        }
    )*};
}
