//! One FMU instance driven through the C entry points, with the log lines
//! it wrote: the vocabulary the matrix, the fuzzer and the regressions share.

use crate::description::{Description, Var};
use crate::fmi::{Callbacks, Component, Fmu, FmuState, Status, OK};
use crate::frame;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

/// Log lines of this process (each case runs in its own child).
static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    _env: *mut c_void,
    _name: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings (or null).
    unsafe { log_line(status, category, message) }
}

/// Keep one log line of an FMU (FMI 2.0 or 3.0 logger).
///
/// # Safety
/// `category` and `message` are null or NUL-terminated strings.
pub unsafe fn log_line(status: Status, category: *const c_char, message: *const c_char) {
    let text = |p: *const c_char| {
        if p.is_null() {
            "(null)".to_string()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let line = format!(
        "{} [{}] {}",
        crate::fmi::status_name(status),
        text(category),
        text(message)
    );
    if let Ok(mut log) = LOG.lock() {
        log.push(line);
    }
}

/// The log lines written so far in this process.
pub fn log_lines() -> Vec<String> {
    LOG.lock().map(|l| l.clone()).unwrap_or_default()
}

/// The last log line, for reports.
pub fn last_log() -> String {
    log_lines().pop().unwrap_or_else(|| "(no log line)".into())
}

/// Callbacks with the collecting logger.
pub fn callbacks() -> Callbacks {
    Callbacks {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

/// The states of the FMI 2.0 co-simulation state machine the suite reaches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

pub const STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
];

impl State {
    /// The code the layer writes for it in a serialized FMU state.
    pub fn code(self) -> u8 {
        match self {
            State::Instantiated => frame::INSTANTIATED,
            State::InitializationMode => frame::INITIALIZATION_MODE,
            State::StepComplete => frame::STEP_COMPLETE,
            State::StepFailed => frame::STEP_FAILED,
            State::Terminated => frame::TERMINATED,
            State::Error => frame::ERROR,
        }
    }

    pub fn from_code(code: u8) -> Option<Self> {
        STATES.iter().copied().find(|s| s.code() == code)
    }
}

/// A live instance.
pub struct Inst<'a> {
    pub fmu: &'a Fmu,
    pub c: Component,
    /// The current communication point.
    pub t: f64,
    _callbacks: Box<Callbacks>,
}

impl<'a> Inst<'a> {
    /// fmi2Instantiate as co-simulation with the collecting logger.
    pub fn new(fmu: &'a Fmu) -> Result<Self, String> {
        let callbacks = Box::new(callbacks());
        let name = CString::new("hostile").unwrap();
        let guid = CString::new(fmu.description.token.as_str()).unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (fmu.api.instantiate)(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(format!("fmi2Instantiate returned null: {}", last_log()));
        }
        Ok(Inst {
            fmu,
            c,
            t: 0.0,
            _callbacks: callbacks,
        })
    }

    pub fn set_real(&mut self, name: &str, x: f64) -> Status {
        let vr = self.var(name).vr;
        // SAFETY: one reference, one value.
        unsafe { (self.fmu.api.set_real)(self.c, &vr, 1, &x) }
    }

    pub fn set_integer(&mut self, name: &str, k: i32) -> Status {
        let vr = self.var(name).vr;
        // SAFETY: one reference, one value.
        unsafe { (self.fmu.api.set_integer)(self.c, &vr, 1, &k) }
    }

    pub fn get_real(&self, name: &str) -> (Status, f64) {
        let vr = self.var(name).vr;
        let mut x = f64::NAN;
        // SAFETY: one reference, one slot.
        let s = unsafe { (self.fmu.api.get_real)(self.c, &vr, 1, &mut x) };
        (s, x)
    }

    /// fmi2DoStep from the current time; advances it on fmi2OK.
    pub fn step(&mut self, h: f64) -> Status {
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.api.do_step)(self.c, self.t, h, 1) };
        if s == OK {
            self.t += h;
        }
        s
    }

    pub fn var(&self, name: &str) -> &'a Var {
        self.fmu.description.var(name).unwrap_or_else(|| {
            panic!(
                "{} has no variable {name}",
                self.fmu.description.model_identifier
            )
        })
    }

    /// fmi2FreeInstance; the instance is gone afterwards.
    pub fn free(self) {
        // SAFETY: a live instance, freed once (self is consumed).
        unsafe { (self.fmu.api.free_instance)(self.c) }
    }
}

/// The version-specific calls the suite's shared logic makes on one instance (FMI 2.0's
/// [`Inst`], FMI 3.0's [`crate::fmi3::Inst`]); the provided methods are that logic.
pub trait Driven: Sized {
    /// The valid calls from Instantiated into Initialization Mode (the first failure).
    fn enter_initialization(&mut self) -> Result<(), String>;
    fn exit_initialization(&mut self) -> Status;
    fn terminate(&mut self) -> Status;
    fn get_fmu_state(&self, s: &mut FmuState) -> Status;
    fn set_fmu_state(&self, s: FmuState) -> Status;
    fn free_fmu_state(&self, s: &mut FmuState) -> Status;
    fn serialized_size(&self, s: FmuState, size: &mut usize) -> Status;
    fn serialize_into(&self, s: FmuState, buf: &mut [u8]) -> Status;
    fn deserialize(&self, bytes: &[u8], s: &mut FmuState) -> Status;
    /// The name of a function in this version (`"Terminate"` → `fmi2Terminate`).
    fn name(&self, function: &str) -> String;
    fn description(&self) -> &Description;
    /// The element of a 64-bit float variable: `Real` or `Float64`.
    fn float_kind(&self) -> &'static str;
    /// fmi2GetReal / fmi3GetFloat64 of `vrs` into `xs` (as long).
    fn get_floats(&self, vrs: &[u32], xs: &mut [f64]) -> Status;

    /// Every float output whose value comes back with OK but is not finite: (name, value).
    fn non_finite_outputs(&self) -> Vec<(String, f64)> {
        let outs: Vec<&Var> = self.description().of(self.float_kind(), "output").collect();
        let vrs: Vec<u32> = outs.iter().map(|v| v.vr).collect();
        let mut xs = vec![0.0; vrs.len()];
        if self.get_floats(&vrs, &mut xs) != OK {
            return Vec::new();
        }
        outs.iter()
            .zip(&xs)
            .filter(|(_, x)| !x.is_finite())
            .map(|(v, &x)| (v.name.clone(), x))
            .collect()
    }

    /// Drive a fresh instance into `state` with valid calls (the error and step-failed
    /// states through a forged FMU state).
    fn reach(&mut self, state: State) -> Result<(), String> {
        let ok = |what: String, s: Status| {
            if s == OK {
                Ok(())
            } else {
                Err(format!(
                    "{what} returned {}: {}",
                    crate::fmi::status_name(s),
                    last_log()
                ))
            }
        };
        if state == State::Instantiated {
            return Ok(());
        }
        self.enter_initialization()?;
        if state == State::InitializationMode {
            return Ok(());
        }
        let exit = self.exit_initialization();
        ok(self.name("ExitInitializationMode"), exit)?;
        match state {
            State::Terminated => {
                let s = self.terminate();
                ok(self.name("Terminate"), s)
            }
            State::StepFailed | State::Error => {
                let bytes = self.serialize().ok_or("cannot serialize the FMU state")?;
                let forged = frame::with_machine(&bytes, state.code()).ok_or("bad frame")?;
                let s = self.restore(&forged);
                ok("restoring a forged state".into(), s)
            }
            _ => Ok(()),
        }
    }

    /// Get, serialize and free the current FMU state.
    fn serialize(&self) -> Option<Vec<u8>> {
        let mut s: FmuState = std::ptr::null_mut();
        if self.get_fmu_state(&mut s) != OK {
            return None;
        }
        let bytes = self.serialize_state(s);
        self.free_fmu_state(&mut s);
        bytes
    }

    /// The bytes of the FMU state `s` of this instance.
    fn serialize_state(&self, s: FmuState) -> Option<Vec<u8>> {
        let mut size = 0usize;
        if self.serialized_size(s, &mut size) != OK {
            return None;
        }
        let mut buf = vec![0u8; size];
        (self.serialize_into(s, &mut buf) == OK).then_some(buf)
    }

    /// Deserialize, set and free `bytes`: the first status that is not OK.
    fn restore(&mut self, bytes: &[u8]) -> Status {
        let mut s: FmuState = std::ptr::null_mut();
        let st = self.deserialize(bytes, &mut s);
        if st != OK {
            return st;
        }
        let st = self.set_fmu_state(s);
        let freed = self.free_fmu_state(&mut s);
        if st != OK {
            st
        } else {
            freed
        }
    }

    /// The machine state, read from a serialized FMU state.
    fn machine(&self) -> Option<State> {
        self.serialize()
            .and_then(|b| frame::machine(&b))
            .and_then(State::from_code)
    }
}

// SAFETY (every method): `self.c` is a live instance of `self.fmu`; the pointers passed are
// valid for the call. FMU state pointers go to the FMU unread: handing it stale or foreign ones
// is what the suite does.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
impl Driven for Inst<'_> {
    fn description(&self) -> &Description {
        &self.fmu.description
    }

    fn float_kind(&self) -> &'static str {
        "Real"
    }

    fn get_floats(&self, vrs: &[u32], xs: &mut [f64]) -> Status {
        assert_eq!(vrs.len(), xs.len());
        // SAFETY: matching lengths; a live instance.
        unsafe { (self.fmu.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), xs.as_mut_ptr()) }
    }

    fn enter_initialization(&mut self) -> Result<(), String> {
        let api = &self.fmu.api;
        for (what, s) in [
            ("fmi2SetupExperiment", unsafe {
                (api.setup_experiment)(self.c, 0, 0.0, 0.0, 0, 0.0)
            }),
            ("fmi2EnterInitializationMode", unsafe {
                (api.enter_initialization_mode)(self.c)
            }),
        ] {
            if s != OK {
                return Err(format!(
                    "{what} returned {}: {}",
                    crate::fmi::status_name(s),
                    last_log()
                ));
            }
        }
        Ok(())
    }
    fn exit_initialization(&mut self) -> Status {
        unsafe { (self.fmu.api.exit_initialization_mode)(self.c) }
    }
    fn terminate(&mut self) -> Status {
        unsafe { (self.fmu.api.terminate)(self.c) }
    }
    fn get_fmu_state(&self, s: &mut FmuState) -> Status {
        unsafe { (self.fmu.api.get_fmu_state)(self.c, s) }
    }
    fn set_fmu_state(&self, s: FmuState) -> Status {
        unsafe { (self.fmu.api.set_fmu_state)(self.c, s) }
    }
    fn free_fmu_state(&self, s: &mut FmuState) -> Status {
        unsafe { (self.fmu.api.free_fmu_state)(self.c, s) }
    }
    fn serialized_size(&self, s: FmuState, size: &mut usize) -> Status {
        unsafe { (self.fmu.api.serialized_fmu_state_size)(self.c, s, size) }
    }
    fn serialize_into(&self, s: FmuState, buf: &mut [u8]) -> Status {
        unsafe { (self.fmu.api.serialize_fmu_state)(self.c, s, buf.as_mut_ptr().cast(), buf.len()) }
    }
    fn deserialize(&self, bytes: &[u8], s: &mut FmuState) -> Status {
        unsafe {
            (self.fmu.api.deserialize_fmu_state)(self.c, bytes.as_ptr().cast(), bytes.len(), s)
        }
    }
    fn name(&self, function: &str) -> String {
        format!("fmi2{function}")
    }
}
