//! The C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) that
//! cross the ABI, for the exporter's entry points and the importer's function pointers alike.

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type Component = *mut c_void;
pub type ComponentEnvironment = *mut c_void;
pub type FmuStatePtr = *mut c_void;
pub type ValueReference = c_uint;
pub type Real = f64;
pub type Integer = c_int;
pub type Boolean = c_int;
pub type CString = *const c_char;
pub type Byte = c_char;

/// `fmi2CallbackLogger`: C-variadic, so it can be called but not defined in stable Rust
/// (the exporter always passes a fully formatted message with `%` escaped; the importer
/// formats in a C shim).
pub type CallbackLogger =
    unsafe extern "C" fn(ComponentEnvironment, CString, c_int, CString, CString, ...);
pub type CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type StepFinished = unsafe extern "C" fn(ComponentEnvironment, c_int);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<CallbackLogger>,
    pub allocate_memory: Option<CallbackAllocateMemory>,
    pub free_memory: Option<CallbackFreeMemory>,
    pub step_finished: Option<StepFinished>,
    pub component_environment: ComponentEnvironment,
}

impl CallbackFunctions {
    /// No logger and no memory callbacks: what a test or a benchmark that
    /// calls the C entry points directly passes to `fmi2Instantiate`.
    pub const fn none() -> Self {
        CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        }
    }
}
