//! Rust side of the FMU logger callback.
//!
//! Each instance owns a boxed [`LoggerEnv`] whose address is the FMI `componentEnvironment`
//! (FMI 3.0: `instanceEnvironment`). The C shim (`logger_shim.c`) formats FMI 2.0's variadic
//! message and calls `LoggerEnv::sink`, the first field, with that pointer; FMI 3.0's callback
//! (`fmi3_log_message`) is not variadic and goes to the same sink directly. We print the
//! message to stderr with the instance name, status and category, and remember the last
//! Error/Fatal message (or the last message at all) so a failing FMI call can quote what the FMU
//! said. No global state: the pointer says which instance is talking.

use fmi2_schema::Status;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

extern "C" {
    /// Defined in `logger_shim.c`, with the signature of `fmi2CallbackLogger`
    /// ([`fmi2_schema::c::CallbackLogger`]). Its variadic tail is handled entirely in C; from
    /// Rust we only pass its address to the FMU.
    pub fn auv_harness_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

type Sink = unsafe extern "C" fn(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// Per-instance logger state; `#[repr(C)]` because the shim reads the first field.
#[repr(C)]
pub struct LoggerEnv {
    sink: Sink,
    /// Our name for the instance (the FMU may report another one; we show both if they differ).
    pub instance: String,
    /// Print messages with status OK (only when debug logging was asked for).
    pub verbose: bool,
    last: Mutex<LastMessages>,
}

#[derive(Default)]
struct LastMessages {
    error: Option<String>,
    any: Option<String>,
}

impl LoggerEnv {
    /// A new boxed environment: the box gives the stable address the FMU keeps.
    pub fn new(instance: &str, verbose: bool) -> Box<Self> {
        Box::new(Self {
            sink: log_sink,
            instance: instance.to_string(),
            verbose,
            last: Mutex::new(LastMessages::default()),
        })
    }

    /// The most relevant thing the FMU said: its last Error/Fatal message, else its last
    /// message of any status. Taking it clears it, so a later error does not quote a stale one.
    pub fn take_last_message(&self) -> Option<String> {
        let mut l = self.last.lock().unwrap_or_else(|e| e.into_inner());
        let m = l.error.take().or_else(|| l.any.take());
        l.any = None;
        m
    }

    pub(crate) fn record(&self, reported: &str, status: c_int, category: &str, message: &str) {
        let status = Status::from_raw(status);
        let status_name = match status {
            Ok(s) => s.to_string(),
            Err(e) => e.to_string(),
        };
        let who = if reported.is_empty() || reported == self.instance {
            self.instance.clone()
        } else {
            format!("{} ({reported})", self.instance)
        };
        {
            let mut l = self.last.lock().unwrap_or_else(|e| e.into_inner());
            // An invalid status is as bad as Fatal.
            if matches!(status, Err(_) | Ok(Status::Error | Status::Fatal)) {
                l.error = Some(message.to_string());
            }
            l.any = Some(message.to_string());
        }
        if status != Ok(Status::Ok) || self.verbose {
            crate::stderr::say(format_args!(
                "[fmu {who}] {status_name} [{category}] {message}"
            ));
        }
    }
}

/// A C string an FMU passed (a null pointer is empty), copied before the FMU may reuse it.
///
/// # Safety
/// `p` is null or a NUL-terminated string.
pub(crate) unsafe fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the caller's contract.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // A panic must not unwind into the FMU's C frames.
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: `env` is the `Box<LoggerEnv>` we passed as componentEnvironment; it lives
        // until after fmi2FreeInstance returns.
        let env = unsafe { &*(env as *const LoggerEnv) };
        // SAFETY: the shim passes NUL-terminated strings from the FMU or its own buffer (or
        // null for an instance name an FMI 3.0 callback does not give).
        let (reported, category, message) =
            unsafe { (lossy(instance), lossy(category), lossy(message)) };
        env.record(&reported, status, &category, &message);
    });
}

/// The `fmi3LogMessageCallback`: not variadic in FMI 3.0, so no C shim is needed, and without
/// the instance name an FMI 2.0 logger is passed; otherwise what [`log_sink`] does.
///
/// # Safety
/// `env` is the `Box<LoggerEnv>` passed as instanceEnvironment, alive until after
/// fmi3FreeInstance returns; the strings are the FMU's, NUL-terminated.
pub(crate) unsafe extern "C" fn fmi3_log_message(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the caller's contract, which is log_sink's.
    unsafe { log_sink(env, std::ptr::null(), status, category, message) }
}
