//! The FMI 3.0 side of the suite: the entry points of `fmi3Functions.h` of one FMU binary
//! (loaded with `dlopen` from `target/fmu/fmi3/<Id>.fmu`), what the suite reads from an FMI
//! 3.0 `modelDescription.xml`, and one instance (co-simulation or Model Exchange) driven through
//! them.
//!
//! Declared here from the standard's headers rather than taken from the project's `fmi3`
//! crate, as the FMI 2.0 side is: the suite is an outside importer.

use crate::description::Version;
pub use crate::description::{Description, Var};
use crate::driver::{driven_alike, instantiate, log_line, ok, Driven};
use crate::fmi::{entry_points, fmu_dir, load_dir, Loaded, Status};
use std::ffi::{c_char, c_int, c_void};

pub type Instance = *mut c_void;
pub type Vr = u32;
/// `fmi3Boolean`: C `bool`, one byte.
pub type Boolean = u8;

/// `fmi3LogMessageCallback`: a plain C function.
pub type LogMessage = unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);

/// The collecting logger, as an `fmi3LogMessageCallback`.
///
/// # Safety
/// `category` and `message` are null or NUL-terminated strings.
pub unsafe extern "C" fn log_message(
    _env: *mut c_void,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings (or null, which log_line shows).
    unsafe { log_line(status, category, message) }
}

/// Every function of `fmi3Functions.h`: each must be exported, whatever the FMU supports
/// (the suite calls those of [`Api`]).
pub const SYMBOLS: &[&str] = &[
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

entry_points! {
    Version::Fmi3, exported: SYMBOLS;
    get_version: "fmi3GetVersion" fn() -> *const c_char;
    set_debug_logging: "fmi3SetDebugLogging" fn(Instance, Boolean, usize, *const *const c_char) -> Status;
    instantiate_model_exchange: "fmi3InstantiateModelExchange" fn(*const c_char, *const c_char, *const c_char, Boolean, Boolean, *mut c_void, Option<LogMessage>) -> Instance;
    instantiate_co_simulation: "fmi3InstantiateCoSimulation" fn(*const c_char, *const c_char, *const c_char, Boolean, Boolean, Boolean, Boolean, *const Vr, usize, *mut c_void, Option<LogMessage>, *const c_void) -> Instance;
    instantiate_scheduled_execution: "fmi3InstantiateScheduledExecution" fn(*const c_char, *const c_char, *const c_char, Boolean, Boolean, *mut c_void, Option<LogMessage>, *const c_void, *const c_void, *const c_void) -> Instance;
    enter_initialization_mode: "fmi3EnterInitializationMode" fn(Instance, Boolean, f64, f64, Boolean, f64) -> Status;
    get_float32: "fmi3GetFloat32" fn(Instance, *const Vr, usize, *mut f32, usize) -> Status;
    get_float64: "fmi3GetFloat64" fn(Instance, *const Vr, usize, *mut f64, usize) -> Status;
    get_int32: "fmi3GetInt32" fn(Instance, *const Vr, usize, *mut i32, usize) -> Status;
    get_int64: "fmi3GetInt64" fn(Instance, *const Vr, usize, *mut i64, usize) -> Status;
    get_uint64: "fmi3GetUInt64" fn(Instance, *const Vr, usize, *mut u64, usize) -> Status;
    get_boolean: "fmi3GetBoolean" fn(Instance, *const Vr, usize, *mut Boolean, usize) -> Status;
    get_string: "fmi3GetString" fn(Instance, *const Vr, usize, *mut *const c_char, usize) -> Status;
    get_binary: "fmi3GetBinary" fn(Instance, *const Vr, usize, *mut usize, *mut *const u8, usize) -> Status;
    set_float32: "fmi3SetFloat32" fn(Instance, *const Vr, usize, *const f32, usize) -> Status;
    set_float64: "fmi3SetFloat64" fn(Instance, *const Vr, usize, *const f64, usize) -> Status;
    set_int32: "fmi3SetInt32" fn(Instance, *const Vr, usize, *const i32, usize) -> Status;
    set_int64: "fmi3SetInt64" fn(Instance, *const Vr, usize, *const i64, usize) -> Status;
    set_uint64: "fmi3SetUInt64" fn(Instance, *const Vr, usize, *const u64, usize) -> Status;
    set_boolean: "fmi3SetBoolean" fn(Instance, *const Vr, usize, *const Boolean, usize) -> Status;
    set_string: "fmi3SetString" fn(Instance, *const Vr, usize, *const *const c_char, usize) -> Status;
    set_binary: "fmi3SetBinary" fn(Instance, *const Vr, usize, *const usize, *const *const u8, usize) -> Status;
    get_clock: "fmi3GetClock" fn(Instance, *const Vr, usize, *mut Boolean) -> Status;
    get_directional_derivative: "fmi3GetDirectionalDerivative" fn(Instance, *const Vr, usize, *const Vr, usize, *const f64, usize, *mut f64, usize) -> Status;
    get_adjoint_derivative: "fmi3GetAdjointDerivative" fn(Instance, *const Vr, usize, *const Vr, usize, *const f64, usize, *mut f64, usize) -> Status;
    enter_configuration_mode: "fmi3EnterConfigurationMode" fn(Instance) -> Status;
    exit_configuration_mode: "fmi3ExitConfigurationMode" fn(Instance) -> Status;
    get_interval_decimal: "fmi3GetIntervalDecimal" fn(Instance, *const Vr, usize, *mut f64, *mut c_int) -> Status;
    evaluate_discrete_states: "fmi3EvaluateDiscreteStates" fn(Instance) -> Status;
    update_discrete_states: "fmi3UpdateDiscreteStates" fn(Instance, *mut Boolean, *mut Boolean, *mut Boolean, *mut Boolean, *mut Boolean, *mut f64) -> Status;
    completed_integrator_step: "fmi3CompletedIntegratorStep" fn(Instance, Boolean, *mut Boolean, *mut Boolean) -> Status;
    get_continuous_state_derivatives: "fmi3GetContinuousStateDerivatives" fn(Instance, *mut f64, usize) -> Status;
    get_number_of_continuous_states: "fmi3GetNumberOfContinuousStates" fn(Instance, *mut usize) -> Status;
    get_number_of_event_indicators: "fmi3GetNumberOfEventIndicators" fn(Instance, *mut usize) -> Status;
    enter_step_mode: "fmi3EnterStepMode" fn(Instance) -> Status;
    get_output_derivatives: "fmi3GetOutputDerivatives" fn(Instance, *const Vr, usize, *const i32, *mut f64, usize) -> Status;
    do_step: "fmi3DoStep" fn(Instance, f64, f64, Boolean, *mut Boolean, *mut Boolean, *mut Boolean, *mut f64) -> Status;
    activate_model_partition: "fmi3ActivateModelPartition" fn(Instance, Vr, f64) -> Status;
}

/// A packaged FMI 3.0 FMU.
pub type Fmu = Loaded<Api>;

/// Every `*.fmu` in the `fmi3` folder beside the FMI 2.0 archives, loaded, sorted by name.
pub fn load_all() -> Result<Vec<Fmu>, String> {
    load_dir(&fmu_dir().join("fmi3"))
}

/// A live instance (co-simulation or Model Exchange).
pub struct Inst<'a> {
    pub fmu: &'a Fmu,
    pub c: Instance,
    pub t: f64,
}

impl<'a> Inst<'a> {
    /// fmi3InstantiateCoSimulation with the collecting logger, no event mode.
    pub fn new(fmu: &'a Fmu) -> Result<Self, String> {
        // SAFETY: valid strings; the logger is a plain function.
        Self::made(fmu, "fmi3InstantiateCoSimulation", |name, token| unsafe {
            (fmu.api.instantiate_co_simulation)(
                name,
                token,
                std::ptr::null(),
                0,
                0,
                0,
                0,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(log_message),
                std::ptr::null(),
            )
        })
    }

    /// fmi3InstantiateModelExchange with the collecting logger.
    pub fn new_model_exchange(fmu: &'a Fmu) -> Result<Self, String> {
        let null = std::ptr::null_mut();
        // SAFETY: valid strings; the logger is a plain function.
        Self::made(fmu, "fmi3InstantiateModelExchange", |name, token| unsafe {
            let f = fmu.api.instantiate_model_exchange;
            f(name, token, std::ptr::null(), 0, 0, null, Some(log_message))
        })
    }

    /// The instance `call` makes from the name and the token (`what`, for the error).
    fn made(
        fmu: &'a Fmu,
        what: &str,
        call: impl FnOnce(*const c_char, *const c_char) -> Instance,
    ) -> Result<Self, String> {
        let c = instantiate(what, &fmu.description.token, call)?;
        Ok(Inst { fmu, c, t: 0.0 })
    }
}

impl Driven for Inst<'_> {
    driven_alike!(Version::Fmi3, "Float64");

    unsafe fn get_floats_raw(&self, vrs: *const u32, n: usize, xs: *mut f64) -> Status {
        // SAFETY: a live instance; the caller's arrays of `n` elements each.
        unsafe { (self.fmu.api.get_float64)(self.c, vrs, n, xs, n) }
    }

    fn enter_initialization(&mut self) -> Result<(), String> {
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.api.enter_initialization_mode)(self.c, 0, 0.0, 0.0, 0, 0.0) };
        ok("fmi3EnterInitializationMode", s)
    }
}
