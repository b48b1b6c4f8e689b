//! The C types of `fmi3PlatformTypes.h` / `fmi3FunctionTypes.h` that cross the ABI.
//!
//! `fmi3Boolean` is C's `bool`, one byte; it is taken as a `u8` (any byte an importer passes is
//! a valid `u8`, not every one a valid Rust `bool`) and read as `!= 0`.

use std::ffi::{c_char, c_int, c_void};

pub use fmi2::types::Status;

pub type Instance3 = *mut c_void;
pub type InstanceEnvironment = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = u32;
pub type Float32 = f32;
pub type Float64 = f64;
pub type Boolean = u8;
pub type Byte = u8;
pub type Binary = *const Byte;
pub type Clock = u8;
pub type FmiString = *const c_char;
pub type IntervalQualifier = c_int;
pub type DependencyKind = c_int;

/// `fmi3LogMessageCallback`.
pub type LogMessage = fmi2::logger::LogMessage;
/// `fmi3IntermediateUpdateCallback` (never called: no intermediate update).
pub type IntermediateUpdate = Option<
    unsafe extern "C" fn(
        InstanceEnvironment,
        Float64,
        Boolean,
        Boolean,
        Boolean,
        Boolean,
        *mut Boolean,
        *mut Float64,
    ),
>;
/// `fmi3ClockUpdateCallback` (Scheduled Execution, which this layer does not have).
pub type ClockUpdate = Option<unsafe extern "C" fn(InstanceEnvironment)>;
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback`.
pub type Preemption = Option<unsafe extern "C" fn()>;
