//! The FMI 3.0 co-simulation side of the importer.
//!
//! An FMI 3.0 archive's `binaries/x86_64-linux/<id>.so` is loaded and its `fmi3*` functions
//! resolved as for FMI 2.0 (the same `fmi_functions!` table). [`Instance`] runs the sequence
//! the master needs without event mode or early return: `fmi3InstantiateCoSimulation`, the
//! experiment passed to `fmi3EnterInitializationMode`, `fmi3ExitInitializationMode`,
//! `fmi3DoStep` (whose `terminateSimulation` ends the run at `lastSuccessfulTime`),
//! `fmi3Terminate`, `fmi3FreeInstance`. Values move per C type, converted from and to the
//! master's `f64` store here, so the master sees FMI 3.0 through the same [`Simulator`]
//! interface as FMI 2.0; an array's value reference moves all its elements (`nValues` is the
//! number of values, not of value references).

use super::{end_within, state, symbol, Failure, FmiError, Library, Simulator, StepOutcome};
use crate::logger::LoggerEnv;
use crate::model_description::Wire;
use anyhow::{bail, Context, Result};
use fmi2_schema::{InvalidStatus, Status};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;
use std::sync::Arc;

type Raw = c_int;
type Str = *const c_char;
type Inst = *mut c_void;
type Vr = *const u32;
/// `fmi3Boolean` is C99 `bool`: one byte.
type Bool = bool;
type LogMessage = unsafe extern "C" fn(*mut c_void, c_int, Str, Str);

super::fmi_functions! {
    Functions, "3.0", FMI3_REQUIRED_SYMBOLS, FMI3_OPTIONAL_SYMBOLS,
    required {
        get_version: "fmi3GetVersion" => fn() -> Str;
        instantiate: "fmi3InstantiateCoSimulation" => fn(Str, Str, Str, Bool, Bool, Bool, Bool, Vr, usize, *mut c_void, Option<LogMessage>, *const c_void) -> Inst;
        free_instance: "fmi3FreeInstance" => fn(Inst);
        enter_initialization_mode: "fmi3EnterInitializationMode" => fn(Inst, Bool, f64, f64, Bool, f64) -> Raw;
        exit_initialization_mode: "fmi3ExitInitializationMode" => fn(Inst) -> Raw;
        terminate: "fmi3Terminate" => fn(Inst) -> Raw;
        do_step: "fmi3DoStep" => fn(Inst, f64, f64, Bool, *mut Bool, *mut Bool, *mut Bool, *mut f64) -> Raw;
        get_float32: "fmi3GetFloat32" => fn(Inst, Vr, usize, *mut f32, usize) -> Raw;
        get_float64: "fmi3GetFloat64" => fn(Inst, Vr, usize, *mut f64, usize) -> Raw;
        get_int8: "fmi3GetInt8" => fn(Inst, Vr, usize, *mut i8, usize) -> Raw;
        get_uint8: "fmi3GetUInt8" => fn(Inst, Vr, usize, *mut u8, usize) -> Raw;
        get_int16: "fmi3GetInt16" => fn(Inst, Vr, usize, *mut i16, usize) -> Raw;
        get_uint16: "fmi3GetUInt16" => fn(Inst, Vr, usize, *mut u16, usize) -> Raw;
        get_int32: "fmi3GetInt32" => fn(Inst, Vr, usize, *mut i32, usize) -> Raw;
        get_uint32: "fmi3GetUInt32" => fn(Inst, Vr, usize, *mut u32, usize) -> Raw;
        get_int64: "fmi3GetInt64" => fn(Inst, Vr, usize, *mut i64, usize) -> Raw;
        get_uint64: "fmi3GetUInt64" => fn(Inst, Vr, usize, *mut u64, usize) -> Raw;
        get_boolean: "fmi3GetBoolean" => fn(Inst, Vr, usize, *mut Bool, usize) -> Raw;
        get_string: "fmi3GetString" => fn(Inst, Vr, usize, *mut Str, usize) -> Raw;
        set_float32: "fmi3SetFloat32" => fn(Inst, Vr, usize, *const f32, usize) -> Raw;
        set_float64: "fmi3SetFloat64" => fn(Inst, Vr, usize, *const f64, usize) -> Raw;
        set_int8: "fmi3SetInt8" => fn(Inst, Vr, usize, *const i8, usize) -> Raw;
        set_uint8: "fmi3SetUInt8" => fn(Inst, Vr, usize, *const u8, usize) -> Raw;
        set_int16: "fmi3SetInt16" => fn(Inst, Vr, usize, *const i16, usize) -> Raw;
        set_uint16: "fmi3SetUInt16" => fn(Inst, Vr, usize, *const u16, usize) -> Raw;
        set_int32: "fmi3SetInt32" => fn(Inst, Vr, usize, *const i32, usize) -> Raw;
        set_uint32: "fmi3SetUInt32" => fn(Inst, Vr, usize, *const u32, usize) -> Raw;
        set_int64: "fmi3SetInt64" => fn(Inst, Vr, usize, *const i64, usize) -> Raw;
        set_uint64: "fmi3SetUInt64" => fn(Inst, Vr, usize, *const u64, usize) -> Raw;
        set_boolean: "fmi3SetBoolean" => fn(Inst, Vr, usize, *const Bool, usize) -> Raw;
        set_string: "fmi3SetString" => fn(Inst, Vr, usize, *const Str, usize) -> Raw;
    }
    optional {
        set_debug_logging: "fmi3SetDebugLogging" => fn(Inst, Bool, usize, *const Str) -> Raw;
        reset: "fmi3Reset" => fn(Inst) -> Raw;
        get_fmu_state: "fmi3GetFMUState" => fn(Inst, *mut *mut c_void) -> Raw;
        set_fmu_state: "fmi3SetFMUState" => fn(Inst, *mut c_void) -> Raw;
        free_fmu_state: "fmi3FreeFMUState" => fn(Inst, *mut *mut c_void) -> Raw;
        serialized_fmu_state_size: "fmi3SerializedFMUStateSize" => fn(Inst, *mut c_void, *mut usize) -> Raw;
        serialize_fmu_state: "fmi3SerializeFMUState" => fn(Inst, *mut c_void, *mut u8, usize) -> Raw;
        deserialize_fmu_state: "fmi3DeserializeFMUState" => fn(Inst, *const u8, usize, *mut *mut c_void) -> Raw;
        get_directional_derivative: "fmi3GetDirectionalDerivative" => fn(Inst, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize) -> Raw;
    }
}

/// `fmi3GetVersion` of a freshly loaded library, checked.
pub(super) fn check_version(lib: &Library<Functions>, so: &Path) -> Result<()> {
    // SAFETY: returns a static C string per the standard.
    let version = unsafe { CStr::from_ptr((lib.functions.get_version)()) }.to_string_lossy();
    if !version.starts_with("3.") {
        bail!(
            "{}: fmi3GetVersion returned '{version}', expected '3.x'",
            so.display()
        );
    }
    Ok(())
}

/// The `fmi3LogMessageCallback`: not variadic in FMI 3.0, so no C shim is needed.
unsafe extern "C" fn log_message(env: *mut c_void, status: c_int, category: Str, message: Str) {
    // A panic must not unwind into the FMU's C frames.
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: `env` is the `Box<LoggerEnv>` passed as instanceEnvironment; it lives until
        // after fmi3FreeInstance returns. The strings are the FMU's, NUL-terminated.
        let env = unsafe { &*(env as *const LoggerEnv) };
        let text = |p: Str| {
            if p.is_null() {
                String::new()
            } else {
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        env.record("", status, &text(category), &text(message));
    });
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
    Failed,
    /// A call returned fmi3Fatal: FMI 3.0 allows no further call on any instance of the FMU.
    Fatal,
}

/// One `fmi3Instance` in co-simulation. Freed on drop, after `fmi3Terminate` when it was
/// stepping.
pub struct Instance {
    lib: Arc<Library<Functions>>,
    inst: Inst,
    name: String,
    state: State,
    /// Tolerance, start and stop time, passed on at `fmi3EnterInitializationMode`.
    experiment: (Option<f64>, f64, Option<f64>),
    env: Box<LoggerEnv>,
}

// SAFETY: an FMI 3.0 instance may be used from any one thread at a time; `Instance` is not Sync.
unsafe impl Send for Instance {}

impl Instance {
    /// `fmi3InstantiateCoSimulation` without event mode and without early return;
    /// `resources` is the archive's `resources/` directory.
    pub(super) fn new(
        lib: Arc<Library<Functions>>,
        token: &str,
        resources: &Path,
        name: &str,
        debug_logging: bool,
    ) -> Result<Self> {
        let env = LoggerEnv::new(name, debug_logging);
        let cname = CString::new(name).context("instance name contains NUL")?;
        let token = CString::new(token).context("instantiationToken contains NUL")?;
        // FMI 3.0 passes a native path with a trailing separator, not a URI.
        let mut path = resources.as_os_str().as_encoded_bytes().to_vec();
        path.push(b'/');
        let path = CString::new(path).context("the resource path contains NUL")?;
        // SAFETY: all strings are NUL-terminated and outlive the call; env is boxed and kept
        // alive by the Instance for as long as the FMU instance exists.
        let inst = unsafe {
            (lib.functions.instantiate)(
                cname.as_ptr(),
                token.as_ptr(),
                path.as_ptr(),
                false,
                debug_logging,
                false,
                false,
                std::ptr::null(),
                0,
                &*env as *const LoggerEnv as *mut c_void,
                Some(log_message),
                std::ptr::null(),
            )
        };
        if inst.is_null() {
            return Err(FmiError {
                instance: name.to_string(),
                call: "fmi3InstantiateCoSimulation",
                failure: Failure::Null,
                message: env.take_last_message(),
            }
            .into());
        }
        Ok(Self {
            lib,
            inst,
            name: name.to_string(),
            state: State::Instantiated,
            experiment: (None, 0.0, None),
            env,
        })
    }

    fn error(&mut self, call: &'static str, failure: Failure) -> FmiError {
        FmiError {
            instance: self.name.clone(),
            call,
            failure,
            message: self.env.take_last_message(),
        }
    }

    /// The status `raw` as a result: Warning is logged and counts as success. `fmi3Status`
    /// has no Pending; its numbers are otherwise those of FMI 2.0.
    fn check(&mut self, call: &'static str, raw: Raw) -> Result<(), FmiError> {
        let failure = match Status::from_raw(raw) {
            Ok(Status::Ok) => return Ok(()),
            Ok(Status::Warning) => {
                let m = self.env.take_last_message();
                crate::stderr::say(format_args!(
                    "warning: instance '{}': {call} returned Warning{}",
                    self.name,
                    m.map(|m| format!(": {m}")).unwrap_or_default()
                ));
                return Ok(());
            }
            Ok(Status::Pending) => Failure::Invalid(InvalidStatus(raw)),
            Ok(s) => Failure::Returned(s),
            Err(e) => Failure::Invalid(e),
        };
        match failure {
            Failure::Returned(Status::Discard) => {}
            Failure::Returned(Status::Fatal) => self.state = State::Fatal,
            _ => self.state = State::Failed,
        }
        Err(self.error(call, failure))
    }

    fn optional<F>(&mut self, f: Option<F>, call: &'static str) -> Result<F, FmiError> {
        f.ok_or_else(|| self.error(call, Failure::Missing))
    }
}

/// `get_numbers` / `set_numbers` for the numeric C types: values cross through a buffer of
/// the C type, converted from and to the master's f64.
macro_rules! numbers {
    ($self:ident, $wire:ident, $vrs:ident, $values:ident, get {
        $($w:ident => $f:ident: $t:ty,)*
    }) => {
        match $wire {
            $(Wire::$w => {
                let mut buf: Vec<$t> = vec![Default::default(); $values.len()];
                // SAFETY: the instance is live; buf has nValues = values.len() elements.
                let r = unsafe {
                    ($self.lib.functions.$f)($self.inst, $vrs.as_ptr(), $vrs.len(), buf.as_mut_ptr(), buf.len())
                };
                $self.check(concat!("fmi3Get", stringify!($w)), r)?;
                for (o, x) in $values.iter_mut().zip(buf) {
                    *o = x as f64;
                }
                Ok(())
            })*
            Wire::Boolean => {
                let mut buf = vec![false; $values.len()];
                // SAFETY: as above.
                let r = unsafe {
                    ($self.lib.functions.get_boolean)($self.inst, $vrs.as_ptr(), $vrs.len(), buf.as_mut_ptr(), buf.len())
                };
                $self.check("fmi3GetBoolean", r)?;
                for (o, b) in $values.iter_mut().zip(buf) {
                    *o = b as i32 as f64;
                }
                Ok(())
            }
            w => Err($self.error("fmi3Get*", Failure::NotCalled(not_a_number(w)))),
        }
    };
    ($self:ident, $wire:ident, $vrs:ident, $values:ident, set {
        $($w:ident => $f:ident: $t:ty,)*
    }) => {
        match $wire {
            $(Wire::$w => {
                let buf: Vec<$t> = $values.iter().map(|&x| x as $t).collect();
                // SAFETY: the instance is live; buf has nValues = values.len() elements.
                let r = unsafe {
                    ($self.lib.functions.$f)($self.inst, $vrs.as_ptr(), $vrs.len(), buf.as_ptr(), buf.len())
                };
                $self.check(concat!("fmi3Set", stringify!($w)), r)
            })*
            Wire::Boolean => {
                let buf: Vec<bool> = $values.iter().map(|&x| x != 0.0).collect();
                // SAFETY: as above.
                let r = unsafe {
                    ($self.lib.functions.set_boolean)($self.inst, $vrs.as_ptr(), $vrs.len(), buf.as_ptr(), buf.len())
                };
                $self.check("fmi3SetBoolean", r)
            }
            w => Err($self.error("fmi3Set*", Failure::NotCalled(not_a_number(w)))),
        }
    };
}

/// Why values of `wire` cannot pass as numbers.
fn not_a_number(wire: Wire) -> &'static str {
    match wire {
        Wire::String => "a String is not a number",
        Wire::Binary => "Binary values cannot be exchanged by this master",
        _ => "Clocks need Event Mode, which this master does not use",
    }
}

state::stateful!(Instance, inst, state::FMI3);

impl Simulator for Instance {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_debug_logging(&mut self, on: bool) -> Result<(), FmiError> {
        const F: &str = "fmi3SetDebugLogging";
        let f = self.optional(self.lib.functions.set_debug_logging, F)?;
        // SAFETY: the instance is live; zero categories with a null array means all of them.
        let r = unsafe { f(self.inst, on, 0, std::ptr::null()) };
        self.check(F, r)
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmiError> {
        self.experiment = (tolerance, start, stop);
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        let (tolerance, start, stop) = self.experiment;
        // SAFETY: the instance is live.
        let r = unsafe {
            (self.lib.functions.enter_initialization_mode)(
                self.inst,
                tolerance.is_some(),
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi3EnterInitializationMode", r)?;
        self.state = State::Initialization;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        // SAFETY: the instance is live.
        let r = unsafe { (self.lib.functions.exit_initialization_mode)(self.inst) };
        self.check("fmi3ExitInitializationMode", r)?;
        self.state = State::Stepping;
        Ok(())
    }

    /// `fmi3DoStep` with `noSetFMUStatePriorToCurrentPoint = true` (we never roll back).
    fn step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmiError> {
        let (mut event, mut terminate, mut early) = (false, false, false);
        let mut last = t + h;
        // SAFETY: the instance is live; the four out pointers are valid.
        let r = unsafe {
            (self.lib.functions.do_step)(
                self.inst,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        self.check("fmi3DoStep", r)?;
        if !terminate {
            return Ok(StepOutcome::Completed);
        }
        let what = "lastSuccessfulTime with terminateSimulation";
        let time = end_within(last, t, h, what).map_err(|f| self.error("fmi3DoStep", f))?;
        Ok(StepOutcome::Terminated {
            time,
            message: self.env.take_last_message(),
        })
    }

    fn terminate(&mut self) -> Result<(), FmiError> {
        // SAFETY: the instance is live.
        let r = unsafe { (self.lib.functions.terminate)(self.inst) };
        self.state = State::Terminated;
        self.check("fmi3Terminate", r)
    }

    fn reset(&mut self) -> Result<(), FmiError> {
        const F: &str = "fmi3Reset";
        let f = self.optional(self.lib.functions.reset, F)?;
        // SAFETY: the instance is live.
        let r = unsafe { f(self.inst) };
        self.check(F, r)?;
        self.state = State::Instantiated;
        Ok(())
    }

    fn get_numbers(&mut self, wire: Wire, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        assert!(values.len() >= vrs.len());
        if vrs.is_empty() {
            return Ok(());
        }
        if wire == Wire::Float64 {
            // The master's own type: straight into `values`, no buffer.
            // SAFETY: the instance is live; `values` has nValues elements.
            let r = unsafe {
                (self.lib.functions.get_float64)(
                    self.inst,
                    vrs.as_ptr(),
                    vrs.len(),
                    values.as_mut_ptr(),
                    values.len(),
                )
            };
            return self.check("fmi3GetFloat64", r);
        }
        numbers!(self, wire, vrs, values, get {
            Float32 => get_float32: f32,
            Int8 => get_int8: i8,
            UInt8 => get_uint8: u8,
            Int16 => get_int16: i16,
            UInt16 => get_uint16: u16,
            Int32 => get_int32: i32,
            UInt32 => get_uint32: u32,
            Int64 => get_int64: i64,
            UInt64 => get_uint64: u64,
        })
    }

    fn set_numbers(&mut self, wire: Wire, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        assert!(values.len() >= vrs.len());
        if vrs.is_empty() {
            return Ok(());
        }
        if wire == Wire::Float64 {
            // SAFETY: the instance is live; `values` has nValues elements.
            let r = unsafe {
                (self.lib.functions.set_float64)(
                    self.inst,
                    vrs.as_ptr(),
                    vrs.len(),
                    values.as_ptr(),
                    values.len(),
                )
            };
            return self.check("fmi3SetFloat64", r);
        }
        numbers!(self, wire, vrs, values, set {
            Float32 => set_float32: f32,
            Int8 => set_int8: i8,
            UInt8 => set_uint8: u8,
            Int16 => set_int16: i16,
            UInt16 => set_uint16: u16,
            Int32 => set_int32: i32,
            UInt32 => set_uint32: u32,
            Int64 => set_int64: i64,
            UInt64 => set_uint64: u64,
        })
    }

    fn set_string(&mut self, wire: Wire, vr: u32, value: &str) -> Result<(), FmiError> {
        const F: &str = "fmi3SetString";
        if wire != Wire::String {
            return Err(self.error(F, Failure::NotCalled(not_a_number(wire))));
        }
        let Ok(c) = CString::new(value) else {
            return Err(self.error(F, Failure::NotCalled("a value contains NUL")));
        };
        let p = c.as_ptr();
        // SAFETY: the instance is live; one value reference and one string that outlives
        // the call.
        let r = unsafe { (self.lib.functions.set_string)(self.inst, &vr, 1, &p, 1) };
        self.check(F, r)
    }

    fn get_string(&mut self, vr: u32) -> Result<String, FmiError> {
        let mut p: Str = std::ptr::null();
        // SAFETY: the instance is live; one value reference and one out pointer.
        let r = unsafe { (self.lib.functions.get_string)(self.inst, &vr, 1, &mut p, 1) };
        self.check("fmi3GetString", r)?;
        Ok(if p.is_null() {
            String::new()
        } else {
            // SAFETY: on success the FMU returned a NUL-terminated string.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        })
    }

    fn save_state(&mut self) -> Result<Vec<u8>, FmiError> {
        state::save(self)
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), FmiError> {
        state::restore(self, bytes)
    }

    fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        const F: &str = "fmi3GetDirectionalDerivative";
        assert_eq!(knowns.len(), seed.len());
        assert_eq!(unknowns.len(), out.len());
        let f = self.optional(self.lib.functions.get_directional_derivative, F)?;
        // SAFETY: the instance is live; every array has the length passed with it.
        let r = unsafe {
            f(
                self.inst,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        self.check(F, r)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: inst came from fmi3InstantiateCoSimulation of this library and is freed
        // exactly once; fmi3Terminate is legal after initialization, fmi3FreeInstance always
        // but after fmi3Fatal, when no call is allowed at all (its memory is left to the process).
        if self.state == State::Fatal {
            return;
        }
        unsafe {
            if self.state == State::Stepping {
                let _ = (self.lib.functions.terminate)(self.inst);
            }
            (self.lib.functions.free_instance)(self.inst);
        }
    }
}
