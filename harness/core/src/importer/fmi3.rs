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

use super::calls::{Calls, InstanceState, Statuses};
use super::{end_within, state, symbol, Failure, FmiError, Library, Simulator, StepOutcome};
use crate::logger::{fmi3_log_message, lossy};
use crate::model_description::Wire;
use anyhow::{Context, Result};
use std::ffi::{c_char, c_int, c_void, CString};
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
    let version = lib.functions.get_version;
    // SAFETY: fmi3GetVersion returns a static C string per the standard.
    unsafe {
        super::check_version(
            version(),
            "fmi3GetVersion",
            "3.x",
            |v| v.starts_with("3."),
            so,
        )
    }
}

/// One `fmi3Instance` in co-simulation. Freed on drop, after `fmi3Terminate` when it was
/// stepping.
pub struct Instance {
    lib: Arc<Library<Functions>>,
    inst: Inst,
    /// Tolerance, start and stop time, passed on at `fmi3EnterInitializationMode`.
    experiment: (Option<f64>, f64, Option<f64>),
    calls: Calls,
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
        let calls = Calls::new(name, debug_logging, Statuses::Fmi3);
        let cname = CString::new(name).context("instance name contains NUL")?;
        let token = CString::new(token).context("instantiationToken contains NUL")?;
        // FMI 3.0 passes a native path with a trailing separator, not a URI.
        let mut path = resources.as_os_str().as_encoded_bytes().to_vec();
        path.push(b'/');
        let path = CString::new(path).context("the resource path contains NUL")?;
        // SAFETY: all strings are NUL-terminated and outlive the call; the logger is boxed and
        // kept alive by the Instance for as long as the FMU instance exists.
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
                calls.env_ptr(),
                Some(fmi3_log_message),
                std::ptr::null(),
            )
        };
        if inst.is_null() {
            return Err(calls
                .error("fmi3InstantiateCoSimulation", Failure::Null)
                .into());
        }
        Ok(Self {
            lib,
            inst,
            experiment: (None, 0.0, None),
            calls,
        })
    }

    /// [`Calls::check`]: every call the master makes of an FMI 3.0 instance only passes or
    /// fails (`fmi3Status` has no Pending that could leave a step running).
    fn check(&mut self, call: &'static str, raw: Raw) -> Result<(), FmiError> {
        self.calls.check(call, raw).map(drop)
    }
}

/// A C type FMI 3.0 moves numbers as. Its values cross through a buffer, converted from and
/// to the master's `f64` (a Boolean as 0/1), except those of `f64` itself, which move in place.
trait Number: Copy + Default {
    fn from_f64(x: f64) -> Self;
    fn to_f64(self) -> f64;
    /// The master's values as this type's when they are the same (`f64`): then no buffer.
    fn in_place(_values: &mut [f64]) -> Option<&mut [Self]> {
        None
    }
    /// As [`Number::in_place`], to be read.
    fn in_place_ref(_values: &[f64]) -> Option<&[Self]> {
        None
    }
}

/// The numeric C types other than the master's own, converted with `as`.
macro_rules! number {
    ($($t:ty),*) => {$(
        impl Number for $t {
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            fn to_f64(self) -> f64 {
                self as f64
            }
        }
    )*};
}

number!(f32, i8, u8, i16, u16, i32, u32, i64, u64);

impl Number for f64 {
    fn from_f64(x: f64) -> Self {
        x
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn in_place(values: &mut [f64]) -> Option<&mut [f64]> {
        Some(values)
    }
    fn in_place_ref(values: &[f64]) -> Option<&[f64]> {
        Some(values)
    }
}

impl Number for Bool {
    fn from_f64(x: f64) -> Self {
        x != 0.0
    }
    fn to_f64(self) -> f64 {
        self as i32 as f64
    }
}

/// The get/set family of one C type (`fmi3GetInt8`, `fmi3SetInt8`), with the names of its
/// two functions.
struct Family<T> {
    get: unsafe extern "C" fn(Inst, Vr, usize, *mut T, usize) -> Raw,
    set: unsafe extern "C" fn(Inst, Vr, usize, *const T, usize) -> Raw,
    names: [&'static str; 2],
}

/// Which way numbers move, the one thing in which `get_numbers` and `set_numbers` differ;
/// [`Instance::numbers`] chooses the C type, the same for both.
trait Direction {
    /// The name of the family when the wire has no C number type.
    const ANY: &'static str;
    /// How many values move (nValues: an array's value reference moves all its elements).
    fn n_values(&self) -> usize;
    /// Move the values of `vrs` of instance `i` with the function of `f` that goes this way.
    fn run<T: Number>(self, i: &mut Instance, vrs: &[u32], f: Family<T>) -> Result<(), FmiError>;
}

/// Into the master's values.
struct Get<'a>(&'a mut [f64]);

/// From the master's values.
struct Set<'a>(&'a [f64]);

impl Direction for Get<'_> {
    const ANY: &'static str = "fmi3Get*";

    fn n_values(&self) -> usize {
        self.0.len()
    }

    fn run<T: Number>(self, i: &mut Instance, vrs: &[u32], f: Family<T>) -> Result<(), FmiError> {
        let values = self.0;
        if let Some(direct) = T::in_place(values) {
            // SAFETY: the instance is live; `direct` has nValues elements.
            let r = unsafe {
                (f.get)(
                    i.inst,
                    vrs.as_ptr(),
                    vrs.len(),
                    direct.as_mut_ptr(),
                    direct.len(),
                )
            };
            return i.check(f.names[0], r);
        }
        let mut buf = vec![T::default(); values.len()];
        // SAFETY: the instance is live; buf has nValues = values.len() elements.
        let r = unsafe { (f.get)(i.inst, vrs.as_ptr(), vrs.len(), buf.as_mut_ptr(), buf.len()) };
        i.check(f.names[0], r)?;
        for (o, x) in values.iter_mut().zip(buf) {
            *o = x.to_f64();
        }
        Ok(())
    }
}

impl Direction for Set<'_> {
    const ANY: &'static str = "fmi3Set*";

    fn n_values(&self) -> usize {
        self.0.len()
    }

    fn run<T: Number>(self, i: &mut Instance, vrs: &[u32], f: Family<T>) -> Result<(), FmiError> {
        let buf: Vec<T>;
        let values = match T::in_place_ref(self.0) {
            Some(direct) => direct,
            None => {
                buf = self.0.iter().map(|&x| T::from_f64(x)).collect();
                &buf
            }
        };
        // SAFETY: the instance is live; `values` has nValues elements.
        let r = unsafe {
            (f.set)(
                i.inst,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        };
        i.check(f.names[1], r)
    }
}

impl Instance {
    /// Move the numbers of `vrs`, all of type `wire`, the way `to` says, with the get or set
    /// function of the C type `wire` names.
    fn numbers<D: Direction>(&mut self, wire: Wire, vrs: &[u32], to: D) -> Result<(), FmiError> {
        assert!(to.n_values() >= vrs.len());
        if vrs.is_empty() {
            return Ok(());
        }
        let f = &self.lib.functions;
        macro_rules! by_wire {
            ($($w:ident => $get:ident, $set:ident;)*) => {
                match wire {
                    $(Wire::$w => {
                        let names = [
                            concat!("fmi3Get", stringify!($w)),
                            concat!("fmi3Set", stringify!($w)),
                        ];
                        let family = Family { get: f.$get, set: f.$set, names };
                        to.run(self, vrs, family)
                    })*
                    w => Err(self.calls.error(D::ANY, Failure::NotCalled(not_a_number(w)))),
                }
            };
        }
        by_wire! {
            Float64 => get_float64, set_float64;
            Float32 => get_float32, set_float32;
            Int8 => get_int8, set_int8;
            UInt8 => get_uint8, set_uint8;
            Int16 => get_int16, set_int16;
            UInt16 => get_uint16, set_uint16;
            Int32 => get_int32, set_int32;
            UInt32 => get_uint32, set_uint32;
            Int64 => get_int64, set_int64;
            UInt64 => get_uint64, set_uint64;
            Boolean => get_boolean, set_boolean;
        }
    }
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
        self.calls.name()
    }

    fn set_debug_logging(&mut self, on: bool) -> Result<(), FmiError> {
        let f = self.lib.functions.set_debug_logging;
        self.calls.call_optional(f, "fmi3SetDebugLogging", |f| {
            // SAFETY: the instance is live; zero categories with a null array means all of them.
            unsafe { f(self.inst, on, 0, std::ptr::null()) }
        })?;
        Ok(())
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
        self.calls.check_into(
            "fmi3EnterInitializationMode",
            r,
            InstanceState::Initialization,
        )?;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        // SAFETY: the instance is live.
        let r = unsafe { (self.lib.functions.exit_initialization_mode)(self.inst) };
        self.calls
            .check_into("fmi3ExitInitializationMode", r, InstanceState::Stepping)?;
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
        let time = end_within(last, t, h, what).map_err(|f| self.calls.error("fmi3DoStep", f))?;
        Ok(StepOutcome::Terminated {
            time,
            message: self.calls.env.take_last_message(),
        })
    }

    fn terminate(&mut self) -> Result<(), FmiError> {
        // SAFETY: the instance is live.
        let r = unsafe { (self.lib.functions.terminate)(self.inst) };
        self.calls.state = InstanceState::Terminated;
        self.check("fmi3Terminate", r)
    }

    fn reset(&mut self) -> Result<(), FmiError> {
        let f = self.lib.functions.reset;
        // SAFETY: the instance is live.
        self.calls
            .call_optional(f, "fmi3Reset", |f| unsafe { f(self.inst) })?;
        self.calls.state = InstanceState::Instantiated;
        Ok(())
    }

    fn get_numbers(&mut self, wire: Wire, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        self.numbers(wire, vrs, Get(values))
    }

    fn set_numbers(&mut self, wire: Wire, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        self.numbers(wire, vrs, Set(values))
    }

    fn set_string(&mut self, wire: Wire, vr: u32, value: &str) -> Result<(), FmiError> {
        const F: &str = "fmi3SetString";
        if wire != Wire::String {
            return Err(self.calls.error(F, Failure::NotCalled(not_a_number(wire))));
        }
        let Ok(c) = CString::new(value) else {
            return Err(self
                .calls
                .error(F, Failure::NotCalled("a value contains NUL")));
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
        // SAFETY: on success the FMU returned a NUL-terminated string (or null).
        Ok(unsafe { lossy(p) })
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
        assert_eq!(knowns.len(), seed.len());
        assert_eq!(unknowns.len(), out.len());
        let f = self.lib.functions.get_directional_derivative;
        let call = "fmi3GetDirectionalDerivative";
        self.calls.call_optional(f, call, |f| {
            // SAFETY: the instance is live; every array has the length passed with it.
            unsafe {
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
            }
        })?;
        Ok(())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: inst came from fmi3InstantiateCoSimulation of this library and is freed
        // exactly once; fmi3Terminate is legal after initialization, fmi3FreeInstance always
        // but after fmi3Fatal, when no call is allowed at all (its memory is left to the process).
        if self.calls.state == InstanceState::Fatal {
            return;
        }
        unsafe {
            if self.calls.state == InstanceState::Stepping {
                let _ = (self.lib.functions.terminate)(self.inst);
            }
            (self.lib.functions.free_instance)(self.inst);
        }
    }
}
