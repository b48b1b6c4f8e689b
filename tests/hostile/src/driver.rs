//! One FMU instance driven through the C entry points, with the log lines
//! it wrote: the vocabulary the matrix, the fuzzer and the regressions share.
//! [`Driven`] is that vocabulary over an instance of either FMI version, so the
//! logic both versions follow is written once.

use crate::description::{Description, Var, Version};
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

/// `Ok` when `s` is OK, else an error saying that `what` returned `s`, with the last log line.
pub fn ok(what: &str, s: Status) -> Result<(), String> {
    if s == OK {
        Ok(())
    } else {
        Err(format!(
            "{what} returned {}: {}",
            crate::fmi::status_name(s),
            last_log()
        ))
    }
}

/// An instance named "hostile" with `token`, made by `call` (given the name and the token);
/// null is an error naming `what`, with the last log line.
pub fn instantiate(
    what: &str,
    token: &str,
    call: impl FnOnce(*const c_char, *const c_char) -> *mut c_void,
) -> Result<*mut c_void, String> {
    let token = CString::new(token).map_err(|e| e.to_string())?;
    let c = call(c"hostile".as_ptr(), token.as_ptr());
    if c.is_null() {
        return Err(format!("{what} returned null: {}", last_log()));
    }
    Ok(c)
}

impl<'a> Inst<'a> {
    /// fmi2Instantiate as co-simulation with the collecting logger.
    pub fn new(fmu: &'a Fmu) -> Result<Self, String> {
        Self::of_type(fmu, 1)
    }

    /// fmi2Instantiate for Model Exchange with the collecting logger.
    pub fn new_model_exchange(fmu: &'a Fmu) -> Result<Self, String> {
        Self::of_type(fmu, 0)
    }

    /// fmi2Instantiate with `fmu_type` (0 Model Exchange, 1 co-simulation).
    fn of_type(fmu: &'a Fmu, fmu_type: std::ffi::c_int) -> Result<Self, String> {
        let callbacks = Box::new(callbacks());
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = instantiate(
            "fmi2Instantiate",
            &fmu.description.token,
            |name, guid| unsafe {
                (fmu.api.instantiate)(name, fmu_type, guid, std::ptr::null(), &*callbacks, 0, 0)
            },
        )?;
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
}

/// The FMU-state functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StateFn {
    Get,
    Set,
    Free,
    Size,
    Serialize,
    Deserialize,
}

impl StateFn {
    pub const ALL: [StateFn; 6] = [
        StateFn::Get,
        StateFn::Set,
        StateFn::Free,
        StateFn::Size,
        StateFn::Serialize,
        StateFn::Deserialize,
    ];

    /// The function's name in `version` (FMI 3.0 spells `FMUState` and `Deserialize`).
    pub fn name(self, version: Version) -> &'static str {
        let [fmi2, fmi3] = match self {
            StateFn::Get => ["fmi2GetFMUstate", "fmi3GetFMUState"],
            StateFn::Set => ["fmi2SetFMUstate", "fmi3SetFMUState"],
            StateFn::Free => ["fmi2FreeFMUstate", "fmi3FreeFMUState"],
            StateFn::Size => ["fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"],
            StateFn::Serialize => ["fmi2SerializeFMUstate", "fmi3SerializeFMUState"],
            StateFn::Deserialize => ["fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"],
        };
        match version {
            Version::Fmi2 => fmi2,
            Version::Fmi3 => fmi3,
        }
    }
}

/// The calls the suite's shared logic makes on one instance of either version (FMI 2.0's
/// [`Inst`], FMI 3.0's [`crate::fmi3::Inst`]); the provided methods are that logic. The
/// pointer methods are `unsafe`: each pointer is null or valid for the call (what the FMU
/// must refuse or may use), and an FMU state is one the FMU may refuse.
pub trait Driven: Sized {
    const VERSION: Version;
    /// The element of a 64-bit float variable: `Real` or `Float64`.
    const FLOAT: &'static str;

    fn description(&self) -> &Description;
    /// The valid calls from Instantiated into Initialization Mode (the first failure).
    fn enter_initialization(&mut self) -> Result<(), String>;
    fn exit_initialization(&mut self) -> Status;
    fn terminate(&mut self) -> Status;
    fn reset(&mut self) -> Status;
    /// FreeInstance; the instance is gone afterwards.
    fn free(self);
    /// The current communication point.
    fn t(&mut self) -> &mut f64;
    /// The instance's handle (what a hostile caller may pass as an FMU state).
    fn component(&self) -> *mut c_void;
    /// fmi2GetReal / fmi3GetFloat64 of `n` references at `vrs` into `xs`.
    ///
    /// # Safety
    /// `vrs` and `xs` are null or hold `n` elements.
    unsafe fn get_floats_raw(&self, vrs: *const u32, n: usize, xs: *mut f64) -> Status;
    /// SetDebugLogging with `n` categories at `categories` (`on`: any byte, 0 for false).
    ///
    /// # Safety
    /// `categories` is null or holds `n` pointers, each null or to a NUL-terminated string.
    unsafe fn set_debug_logging(
        &self,
        on: u8,
        n: usize,
        categories: *const *const c_char,
    ) -> Status;
    /// # Safety
    /// `s` is null or valid to write.
    unsafe fn get_fmu_state(&self, s: *mut FmuState) -> Status;
    fn set_fmu_state(&self, s: FmuState) -> Status;
    /// # Safety
    /// `s` is null or valid to read and write.
    unsafe fn free_fmu_state(&self, s: *mut FmuState) -> Status;
    /// # Safety
    /// `size` is null or valid to write.
    unsafe fn serialized_size(&self, s: FmuState, size: *mut usize) -> Status;
    /// # Safety
    /// `buf` is null or holds `size` bytes.
    unsafe fn serialize_into(&self, s: FmuState, buf: *mut u8, size: usize) -> Status;
    /// # Safety
    /// `bytes` is null or holds `size` bytes; `s` is null or valid to read and write.
    unsafe fn deserialize(&self, bytes: *const u8, size: usize, s: *mut FmuState) -> Status;

    /// The name of a function in this version (`"Terminate"` → `fmi2Terminate`).
    fn name(&self, function: &str) -> String {
        crate::fmi::alike(Self::VERSION, function)
    }

    /// A status as this version names it.
    fn status_name(&self, s: Status) -> String {
        crate::fmi::status_name(s).replace("fmi2", Self::VERSION.tag())
    }

    /// The name of an FMU-state function in this version.
    fn state_name(&self, f: StateFn) -> &'static str {
        f.name(Self::VERSION)
    }

    /// fmi2GetReal / fmi3GetFloat64 of `vrs` into `xs` (as long).
    fn get_floats(&self, vrs: &[u32], xs: &mut [f64]) -> Status {
        assert_eq!(vrs.len(), xs.len());
        // SAFETY: matching lengths.
        unsafe { self.get_floats_raw(vrs.as_ptr(), vrs.len(), xs.as_mut_ptr()) }
    }

    /// Every float output whose value comes back with OK but is not finite: (name, value).
    fn non_finite_outputs(&self) -> Vec<(String, f64)> {
        let outs: Vec<&Var> = self.description().of(Self::FLOAT, "output").collect();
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
        if state == State::Instantiated {
            return Ok(());
        }
        self.enter_initialization()?;
        if state == State::InitializationMode {
            return Ok(());
        }
        let exit = self.exit_initialization();
        ok(&self.name("ExitInitializationMode"), exit)?;
        match state {
            State::Terminated => {
                let s = self.terminate();
                ok(&self.name("Terminate"), s)
            }
            State::StepFailed | State::Error => {
                let bytes = self.serialize().ok_or("cannot serialize the FMU state")?;
                let forged = frame::with_machine(&bytes, state.code()).ok_or("bad frame")?;
                let s = self.restore(&forged);
                ok("restoring a forged state", s)
            }
            _ => Ok(()),
        }
    }

    /// Get, serialize and free the current FMU state.
    fn serialize(&self) -> Option<Vec<u8>> {
        let mut s: FmuState = std::ptr::null_mut();
        // SAFETY: a valid slot.
        if unsafe { self.get_fmu_state(&mut s) } != OK {
            return None;
        }
        let bytes = self.serialize_state(s);
        // SAFETY: a valid slot.
        unsafe { self.free_fmu_state(&mut s) };
        bytes
    }

    /// The bytes of the FMU state `s` of this instance.
    #[allow(clippy::not_unsafe_ptr_arg_deref)] // the FMU checks `s`; the suite reads no state
    fn serialize_state(&self, s: FmuState) -> Option<Vec<u8>> {
        let mut size = 0usize;
        // SAFETY: a valid slot.
        if unsafe { self.serialized_size(s, &mut size) } != OK {
            return None;
        }
        let mut buf = vec![0u8; size];
        // SAFETY: a buffer of `size` bytes.
        (unsafe { self.serialize_into(s, buf.as_mut_ptr(), size) } == OK).then_some(buf)
    }

    /// Deserialize, set and free `bytes`: the first status that is not OK.
    fn restore(&mut self, bytes: &[u8]) -> Status {
        let mut s: FmuState = std::ptr::null_mut();
        // SAFETY: the bytes of the slice; a valid slot.
        let st = unsafe { self.deserialize(bytes.as_ptr(), bytes.len(), &mut s) };
        if st != OK {
            return st;
        }
        let st = self.set_fmu_state(s);
        // SAFETY: a valid slot.
        let freed = unsafe { self.free_fmu_state(&mut s) };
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

/// The [`Driven`] items of version `$version` with floats of type `$float`, and the methods
/// whose entry points FMI 2.0 and 3.0 declare alike (the fields `crate::fmi::entry_points`
/// declares for both versions, and SetDebugLogging, whose Boolean is an `int` or a byte), for
/// an `Inst` with the fields `fmu`, `c` and `t`: one body for both versions.
macro_rules! driven_alike {
    ($version:expr, $float:literal) => {
        const VERSION: $crate::description::Version = $version;
        const FLOAT: &'static str = $float;

        fn description(&self) -> &$crate::description::Description {
            &self.fmu.description
        }
        fn exit_initialization(&mut self) -> $crate::fmi::Status {
            // SAFETY: a live instance.
            unsafe { (self.fmu.api.exit_initialization_mode)(self.c) }
        }
        fn terminate(&mut self) -> $crate::fmi::Status {
            // SAFETY: a live instance.
            unsafe { (self.fmu.api.terminate)(self.c) }
        }
        fn reset(&mut self) -> $crate::fmi::Status {
            // SAFETY: a live instance.
            unsafe { (self.fmu.api.reset)(self.c) }
        }
        fn free(self) {
            // SAFETY: a live instance, freed once (self is consumed).
            unsafe { (self.fmu.api.free_instance)(self.c) }
        }
        fn t(&mut self) -> &mut f64 {
            &mut self.t
        }
        fn component(&self) -> *mut std::ffi::c_void {
            self.c
        }
        // SAFETY (the pointer methods): a live instance; the caller's pointers as the trait
        // requires. `on` is an `fmi2Boolean` (int) or an `fmi3Boolean` (byte).
        unsafe fn set_debug_logging(
            &self,
            on: u8,
            n: usize,
            categories: *const *const std::ffi::c_char,
        ) -> $crate::fmi::Status {
            unsafe { (self.fmu.api.set_debug_logging)(self.c, on.into(), n, categories) }
        }
        unsafe fn get_fmu_state(&self, s: *mut $crate::fmi::FmuState) -> $crate::fmi::Status {
            unsafe { (self.fmu.api.get_fmu_state)(self.c, s) }
        }
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the FMU checks `s`
        fn set_fmu_state(&self, s: $crate::fmi::FmuState) -> $crate::fmi::Status {
            // SAFETY: the FMU checks the state; handing it a stale or foreign one is what the
            // suite does.
            unsafe { (self.fmu.api.set_fmu_state)(self.c, s) }
        }
        unsafe fn free_fmu_state(&self, s: *mut $crate::fmi::FmuState) -> $crate::fmi::Status {
            unsafe { (self.fmu.api.free_fmu_state)(self.c, s) }
        }
        unsafe fn serialized_size(
            &self,
            s: $crate::fmi::FmuState,
            size: *mut usize,
        ) -> $crate::fmi::Status {
            unsafe { (self.fmu.api.serialized_fmu_state_size)(self.c, s, size) }
        }
        unsafe fn serialize_into(
            &self,
            s: $crate::fmi::FmuState,
            buf: *mut u8,
            size: usize,
        ) -> $crate::fmi::Status {
            unsafe { (self.fmu.api.serialize_fmu_state)(self.c, s, buf, size) }
        }
        unsafe fn deserialize(
            &self,
            bytes: *const u8,
            size: usize,
            s: *mut $crate::fmi::FmuState,
        ) -> $crate::fmi::Status {
            unsafe { (self.fmu.api.deserialize_fmu_state)(self.c, bytes, size, s) }
        }
    };
}
pub(crate) use driven_alike;

impl Driven for Inst<'_> {
    driven_alike!(Version::Fmi2, "Real");

    unsafe fn get_floats_raw(&self, vrs: *const u32, n: usize, xs: *mut f64) -> Status {
        // SAFETY: a live instance; the caller's arrays.
        unsafe { (self.fmu.api.get_real)(self.c, vrs, n, xs) }
    }

    fn enter_initialization(&mut self) -> Result<(), String> {
        let api = &self.fmu.api;
        // SAFETY: a live instance.
        let s = unsafe { (api.setup_experiment)(self.c, 0, 0.0, 0.0, 0, 0.0) };
        ok("fmi2SetupExperiment", s)?;
        // SAFETY: a live instance.
        let s = unsafe { (api.enter_initialization_mode)(self.c) };
        ok("fmi2EnterInitializationMode", s)
    }
}
