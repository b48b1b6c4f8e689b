//! Loading an `.fmu` through the FMI 2.0 C ABI, the way any third-party master would.
//!
//! [`Fmu::load`] unzips the archive into a private temporary directory (deleted when the `Fmu` is
//! dropped), parses `modelDescription.xml`, `dlopen`s `binaries/linux64/<id>.so` and resolves all
//! 34 co-simulation functions up front, so a broken FMU fails at load time with the name of the
//! missing symbol rather than half-way through a run. [`Instance`] wraps one `fmi2Component`
//! with safe, typed calls: every call returns `Result`, with an [`FmiError`] that names the
//! instance, the FMI function, the status and the FMU's last log message. Warnings are logged
//! and treated as success.

use crate::logger::{auv_harness_fmi2_logger, Fmi2CallbackLogger, LoggerEnv};
use crate::model_description::ModelDescription;
use anyhow::{anyhow, bail, Context, Result};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub type Fmi2Component = *mut c_void;
pub type Fmi2Status = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2Vr = u32;

/// `fmi2Status`, as returned by every call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A value outside the enum (a broken FMU); treated like Fatal.
    Invalid(c_int),
}

impl Status {
    pub fn from_raw(s: c_int) -> Self {
        match s {
            0 => Self::Ok,
            1 => Self::Warning,
            2 => Self::Discard,
            3 => Self::Error,
            4 => Self::Fatal,
            5 => Self::Pending,
            x => Self::Invalid(x),
        }
    }

    /// Name of a raw status code, for log lines.
    pub fn name_of(s: c_int) -> String {
        Self::from_raw(s).to_string()
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Ok => write!(f, "OK"),
            Self::Warning => write!(f, "Warning"),
            Self::Discard => write!(f, "Discard"),
            Self::Error => write!(f, "Error"),
            Self::Fatal => write!(f, "Fatal"),
            Self::Pending => write!(f, "Pending"),
            Self::Invalid(x) => write!(f, "invalid status {x}"),
        }
    }
}

/// A failed FMI call: which instance, which function, what status, what the FMU said.
#[derive(Debug, Clone)]
pub struct FmiError {
    pub instance: String,
    pub call: &'static str,
    pub status: Status,
    pub message: Option<String>,
}

impl fmt::Display for FmiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "instance '{}': {} returned {}",
            self.instance, self.call, self.status
        )?;
        if let Some(m) = &self.message {
            write!(f, " (FMU said: {m})")?;
        }
        Ok(())
    }
}

impl std::error::Error for FmiError {}

/// `fmi2CallbackFunctions`.
#[repr(C)]
struct CallbackFunctions {
    logger: Fmi2CallbackLogger,
    allocate_memory: unsafe extern "C" fn(usize, usize) -> *mut c_void,
    free_memory: unsafe extern "C" fn(*mut c_void),
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    component_environment: *mut c_void,
}

type Str = *const c_char;
type Comp = Fmi2Component;
type Vr = *const Fmi2Vr;

macro_rules! fmi2_functions {
    ($($field:ident : $sym:literal => fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// The 34 FMI 2.0 co-simulation entry points, resolved at load time.
        #[allow(dead_code)]
        struct Functions {
            $($field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        /// Every symbol we require, in declaration order (for messages and tests).
        pub const FMI2_CS_SYMBOLS: &[&str] = &[$($sym),*];

        impl Functions {
            /// dlsym every symbol; the first missing one is the error.
            unsafe fn resolve(handle: *mut c_void, lib: &Path) -> Result<Self> {
                Ok(Self {
                    $($field: {
                        let name = concat!($sym, "\0");
                        // SAFETY: handle is a live dlopen handle; name is NUL-terminated.
                        let p = unsafe { libc::dlsym(handle, name.as_ptr() as *const c_char) };
                        if p.is_null() {
                            bail!("{}: missing FMI 2.0 symbol {}", lib.display(), $sym);
                        }
                        // SAFETY: the FMI standard fixes the signature of this symbol.
                        unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(p) }
                    },)*
                })
            }
        }
    };
}

fmi2_functions! {
    get_types_platform: "fmi2GetTypesPlatform" => fn() -> Str;
    get_version: "fmi2GetVersion" => fn() -> Str;
    set_debug_logging: "fmi2SetDebugLogging" => fn(Comp, Fmi2Boolean, usize, *const Str) -> Fmi2Status;
    instantiate: "fmi2Instantiate" => fn(Str, c_int, Str, Str, *const CallbackFunctions, Fmi2Boolean, Fmi2Boolean) -> Comp;
    free_instance: "fmi2FreeInstance" => fn(Comp);
    setup_experiment: "fmi2SetupExperiment" => fn(Comp, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status;
    enter_initialization_mode: "fmi2EnterInitializationMode" => fn(Comp) -> Fmi2Status;
    exit_initialization_mode: "fmi2ExitInitializationMode" => fn(Comp) -> Fmi2Status;
    terminate: "fmi2Terminate" => fn(Comp) -> Fmi2Status;
    reset: "fmi2Reset" => fn(Comp) -> Fmi2Status;
    get_real: "fmi2GetReal" => fn(Comp, Vr, usize, *mut f64) -> Fmi2Status;
    get_integer: "fmi2GetInteger" => fn(Comp, Vr, usize, *mut c_int) -> Fmi2Status;
    get_boolean: "fmi2GetBoolean" => fn(Comp, Vr, usize, *mut Fmi2Boolean) -> Fmi2Status;
    get_string: "fmi2GetString" => fn(Comp, Vr, usize, *mut Str) -> Fmi2Status;
    set_real: "fmi2SetReal" => fn(Comp, Vr, usize, *const f64) -> Fmi2Status;
    set_integer: "fmi2SetInteger" => fn(Comp, Vr, usize, *const c_int) -> Fmi2Status;
    set_boolean: "fmi2SetBoolean" => fn(Comp, Vr, usize, *const Fmi2Boolean) -> Fmi2Status;
    set_string: "fmi2SetString" => fn(Comp, Vr, usize, *const Str) -> Fmi2Status;
    get_fmu_state: "fmi2GetFMUstate" => fn(Comp, *mut *mut c_void) -> Fmi2Status;
    set_fmu_state: "fmi2SetFMUstate" => fn(Comp, *mut c_void) -> Fmi2Status;
    free_fmu_state: "fmi2FreeFMUstate" => fn(Comp, *mut *mut c_void) -> Fmi2Status;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => fn(Comp, *mut c_void, *mut usize) -> Fmi2Status;
    serialize_fmu_state: "fmi2SerializeFMUstate" => fn(Comp, *mut c_void, *mut u8, usize) -> Fmi2Status;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => fn(Comp, *const u8, usize, *mut *mut c_void) -> Fmi2Status;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => fn(Comp, Vr, usize, Vr, usize, *const f64, *mut f64) -> Fmi2Status;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => fn(Comp, Vr, usize, *const c_int, *const f64) -> Fmi2Status;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => fn(Comp, Vr, usize, *const c_int, *mut f64) -> Fmi2Status;
    do_step: "fmi2DoStep" => fn(Comp, f64, f64, Fmi2Boolean) -> Fmi2Status;
    cancel_step: "fmi2CancelStep" => fn(Comp) -> Fmi2Status;
    get_status: "fmi2GetStatus" => fn(Comp, c_int, *mut c_int) -> Fmi2Status;
    get_real_status: "fmi2GetRealStatus" => fn(Comp, c_int, *mut f64) -> Fmi2Status;
    get_integer_status: "fmi2GetIntegerStatus" => fn(Comp, c_int, *mut c_int) -> Fmi2Status;
    get_boolean_status: "fmi2GetBooleanStatus" => fn(Comp, c_int, *mut Fmi2Boolean) -> Fmi2Status;
    get_string_status: "fmi2GetStringStatus" => fn(Comp, c_int, *mut Str) -> Fmi2Status;
}

/// `fmi2CoSimulation`.
const FMI2_COSIMULATION: c_int = 1;

/// The dlopen handle; closed last, after every instance is freed (instances hold an `Arc`).
struct Library {
    handle: *mut c_void,
    functions: Functions,
}

// SAFETY: the handle and function pointers are plain addresses; FMI 2.0 allows calling the
// functions of different instances from different threads.
unsafe impl Send for Library {}
unsafe impl Sync for Library {}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen and no instance outlives us.
        unsafe { libc::dlclose(self.handle) };
    }
}

/// A loaded FMU: extracted files, parsed description and resolved functions.
pub struct Fmu {
    // Field order is drop order: the library is closed before its directory is removed.
    lib: Arc<Library>,
    pub md: ModelDescription,
    /// Where the archive was loaded from (for messages).
    pub source: PathBuf,
    dir: tempfile::TempDir,
}

impl Fmu {
    /// Unzip `path`, parse its model description, dlopen its binary and resolve its symbols.
    pub fn load(path: &Path) -> Result<Self> {
        let ctx = || format!("loading FMU {}", path.display());
        let dir = tempfile::Builder::new()
            .prefix("auv-cosim-fmu-")
            .tempdir()
            .with_context(ctx)?;
        let file = std::fs::File::open(path).with_context(ctx)?;
        let mut zip = zip::ZipArchive::new(file)
            .with_context(|| format!("{} is not a zip archive", path.display()))?;
        zip.extract(dir.path()).with_context(ctx)?;
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .with_context(|| format!("{}: no modelDescription.xml at the root", path.display()))?;
        let md = ModelDescription::parse(&xml).with_context(ctx)?;
        let id = &md.co_simulation.model_identifier;
        let so = dir
            .path()
            .join("binaries")
            .join("linux64")
            .join(format!("{id}.so"));
        if !so.is_file() {
            bail!(
                "{}: no binary binaries/linux64/{id}.so for this platform",
                path.display()
            );
        }
        let cso = CString::new(so.as_os_str().as_encoded_bytes())?;
        // SAFETY: loading a shared library runs its constructors; that is what loading an
        // FMU means. RTLD_LOCAL keeps two FMUs' identical symbol names apart.
        let handle = unsafe { libc::dlopen(cso.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            // SAFETY: dlerror returns a thread-local C string or null.
            let err = unsafe { libc::dlerror() };
            let msg = if err.is_null() {
                "unknown error".to_string()
            } else {
                unsafe { CStr::from_ptr(err) }
                    .to_string_lossy()
                    .into_owned()
            };
            bail!("{}: dlopen failed: {msg}", path.display());
        }
        // SAFETY: handle is live; on error we close it.
        let functions = match unsafe { Functions::resolve(handle, &so) } {
            Ok(f) => f,
            Err(e) => {
                unsafe { libc::dlclose(handle) };
                return Err(e.context(format!("loading FMU {}", path.display())));
            }
        };
        let lib = Arc::new(Library { handle, functions });
        // SAFETY: both return static C strings per the standard.
        let version = unsafe { CStr::from_ptr((lib.functions.get_version)()) }
            .to_string_lossy()
            .into_owned();
        if version != "2.0" {
            bail!(
                "{}: fmi2GetVersion returned '{version}', expected '2.0'",
                path.display()
            );
        }
        Ok(Self {
            lib,
            md,
            source: path.to_path_buf(),
            dir,
        })
    }

    /// Where the archive was extracted.
    pub fn directory(&self) -> &Path {
        self.dir.path()
    }

    /// The `fmuResourceLocation` URI (`file:///abs/path/resources`, percent-encoded).
    pub fn resource_uri(&self) -> String {
        file_uri(&self.dir.path().join("resources"))
    }

    /// `fmi2GetTypesPlatform`.
    pub fn types_platform(&self) -> String {
        // SAFETY: returns a static C string.
        unsafe { CStr::from_ptr((self.lib.functions.get_types_platform)()) }
            .to_string_lossy()
            .into_owned()
    }

    /// `fmi2Instantiate` as a co-simulation slave named `name`.
    pub fn instantiate(&self, name: &str, debug_logging: bool) -> Result<Instance> {
        let env = LoggerEnv::new(name, debug_logging);
        let callbacks = Box::new(CallbackFunctions {
            logger: auv_harness_fmi2_logger,
            allocate_memory: libc::calloc,
            free_memory: libc::free,
            step_finished: None,
            component_environment: &*env as *const LoggerEnv as *mut c_void,
        });
        let cname = CString::new(name).context("instance name contains NUL")?;
        let guid = CString::new(self.md.guid.as_str())?;
        let uri = CString::new(self.resource_uri())?;
        // SAFETY: all strings are NUL-terminated and outlive the call; callbacks and env are
        // boxed and kept alive by the Instance for as long as the component exists.
        let comp = unsafe {
            (self.lib.functions.instantiate)(
                cname.as_ptr(),
                FMI2_COSIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                debug_logging as c_int,
            )
        };
        if comp.is_null() {
            return Err(FmiError {
                instance: name.to_string(),
                call: "fmi2Instantiate",
                status: Status::Error,
                message: env.take_last_message().or(Some("returned NULL".into())),
            }
            .into());
        }
        Ok(Instance {
            lib: self.lib.clone(),
            comp,
            name: name.to_string(),
            state: InstanceState::Instantiated,
            _callbacks: callbacks,
            env,
        })
    }
}

/// Percent-encode an absolute path as a `file:///` URI.
pub fn file_uri(path: &Path) -> String {
    let mut s = String::from("file://");
    for b in path.as_os_str().as_encoded_bytes() {
        match *b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                s.push(*b as char)
            }
            b => s.push_str(&format!("%{b:02X}")),
        }
    }
    s
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum InstanceState {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
    Failed,
}

/// One `fmi2Component`. Freed (after `fmi2Terminate` if it was running) on drop.
pub struct Instance {
    lib: Arc<Library>,
    comp: Fmi2Component,
    pub name: String,
    state: InstanceState,
    _callbacks: Box<CallbackFunctions>,
    env: Box<LoggerEnv>,
}

// SAFETY: an FMI 2.0 component may be used from any one thread at a time; `Instance` is not Sync.
unsafe impl Send for Instance {}

impl Instance {
    fn check(&mut self, call: &'static str, raw: Fmi2Status) -> Result<Status, FmiError> {
        match Status::from_raw(raw) {
            Status::Ok => Ok(Status::Ok),
            Status::Warning => {
                let m = self.env.take_last_message();
                eprintln!(
                    "warning: instance '{}': {call} returned Warning{}",
                    self.name,
                    m.map(|m| format!(": {m}")).unwrap_or_default()
                );
                Ok(Status::Warning)
            }
            status => {
                if matches!(status, Status::Error | Status::Fatal | Status::Invalid(_)) {
                    self.state = InstanceState::Failed;
                }
                Err(FmiError {
                    instance: self.name.clone(),
                    call,
                    status,
                    message: self.env.take_last_message(),
                })
            }
        }
    }

    /// `fmi2SetDebugLogging` for all categories.
    pub fn set_debug_logging(&mut self, on: bool) -> Result<Status, FmiError> {
        let r = unsafe {
            (self.lib.functions.set_debug_logging)(self.comp, on as c_int, 0, std::ptr::null())
        };
        self.check("fmi2SetDebugLogging", r)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, FmiError> {
        let r = unsafe {
            (self.lib.functions.setup_experiment)(
                self.comp,
                tolerance.is_some() as c_int,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", r)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<Status, FmiError> {
        let r = unsafe { (self.lib.functions.enter_initialization_mode)(self.comp) };
        let s = self.check("fmi2EnterInitializationMode", r)?;
        self.state = InstanceState::Initialization;
        Ok(s)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<Status, FmiError> {
        let r = unsafe { (self.lib.functions.exit_initialization_mode)(self.comp) };
        let s = self.check("fmi2ExitInitializationMode", r)?;
        self.state = InstanceState::Stepping;
        Ok(s)
    }

    /// `fmi2DoStep` with `noSetFMUStatePriorToCurrentPoint = true` (we never roll back).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, FmiError> {
        let r = unsafe { (self.lib.functions.do_step)(self.comp, t, h, 1) };
        self.check("fmi2DoStep", r)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<Status, FmiError> {
        let r = unsafe { (self.lib.functions.terminate)(self.comp) };
        self.state = InstanceState::Terminated;
        self.check("fmi2Terminate", r)
    }

    /// `fmi2Reset`.
    pub fn reset(&mut self) -> Result<Status, FmiError> {
        let r = unsafe { (self.lib.functions.reset)(self.comp) };
        let s = self.check("fmi2Reset", r)?;
        self.state = InstanceState::Instantiated;
        Ok(s)
    }

    /// `fmi2GetReal` into `out` (same length as `vr`).
    pub fn get_real(&mut self, vr: &[Fmi2Vr], out: &mut [f64]) -> Result<Status, FmiError> {
        assert_eq!(vr.len(), out.len());
        if vr.is_empty() {
            return Ok(Status::Ok);
        }
        let r = unsafe {
            (self.lib.functions.get_real)(self.comp, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        };
        self.check("fmi2GetReal", r)
    }

    /// `fmi2GetInteger` into `out`.
    pub fn get_integer(&mut self, vr: &[Fmi2Vr], out: &mut [i32]) -> Result<Status, FmiError> {
        assert_eq!(vr.len(), out.len());
        if vr.is_empty() {
            return Ok(Status::Ok);
        }
        let r = unsafe {
            (self.lib.functions.get_integer)(self.comp, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        };
        self.check("fmi2GetInteger", r)
    }

    /// `fmi2GetBoolean` into `out` (fmi2Boolean is a C int: 0 false, else true).
    pub fn get_boolean(&mut self, vr: &[Fmi2Vr], out: &mut [i32]) -> Result<Status, FmiError> {
        assert_eq!(vr.len(), out.len());
        if vr.is_empty() {
            return Ok(Status::Ok);
        }
        let r = unsafe {
            (self.lib.functions.get_boolean)(self.comp, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        };
        self.check("fmi2GetBoolean", r)
    }

    /// `fmi2GetString` of one variable, copied out.
    pub fn get_string(&mut self, vr: Fmi2Vr) -> Result<String, FmiError> {
        let mut p: Str = std::ptr::null();
        let r = unsafe { (self.lib.functions.get_string)(self.comp, &vr, 1, &mut p) };
        self.check("fmi2GetString", r)?;
        Ok(if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        })
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vr: &[Fmi2Vr], v: &[f64]) -> Result<Status, FmiError> {
        assert_eq!(vr.len(), v.len());
        if vr.is_empty() {
            return Ok(Status::Ok);
        }
        let r =
            unsafe { (self.lib.functions.set_real)(self.comp, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.check("fmi2SetReal", r)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vr: &[Fmi2Vr], v: &[i32]) -> Result<Status, FmiError> {
        assert_eq!(vr.len(), v.len());
        if vr.is_empty() {
            return Ok(Status::Ok);
        }
        let r = unsafe {
            (self.lib.functions.set_integer)(self.comp, vr.as_ptr(), vr.len(), v.as_ptr())
        };
        self.check("fmi2SetInteger", r)
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vr: &[Fmi2Vr], v: &[i32]) -> Result<Status, FmiError> {
        assert_eq!(vr.len(), v.len());
        if vr.is_empty() {
            return Ok(Status::Ok);
        }
        let r = unsafe {
            (self.lib.functions.set_boolean)(self.comp, vr.as_ptr(), vr.len(), v.as_ptr())
        };
        self.check("fmi2SetBoolean", r)
    }

    /// `fmi2SetString` of one variable.
    pub fn set_string(&mut self, vr: Fmi2Vr, v: &str) -> Result<Status, FmiError> {
        let c = CString::new(v).map_err(|_| FmiError {
            instance: self.name.clone(),
            call: "fmi2SetString",
            status: Status::Error,
            message: Some("value contains NUL".into()),
        })?;
        let p = c.as_ptr();
        let r = unsafe { (self.lib.functions.set_string)(self.comp, &vr, 1, &p) };
        self.check("fmi2SetString", r)
    }

    /// `fmi2GetDirectionalDerivative`: `out = J · seed`, J = ∂unknowns/∂knowns.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[Fmi2Vr],
        knowns: &[Fmi2Vr],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<Status, FmiError> {
        assert_eq!(knowns.len(), seed.len());
        assert_eq!(unknowns.len(), out.len());
        let r = unsafe {
            (self.lib.functions.get_directional_derivative)(
                self.comp,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        self.check("fmi2GetDirectionalDerivative", r)
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: where the FMU got to after a Discard.
    pub fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        let mut t = f64::NAN;
        let r = unsafe { (self.lib.functions.get_real_status)(self.comp, 2, &mut t) };
        self.check("fmi2GetRealStatus", r)?;
        Ok(t)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: did the FMU ask to end the simulation?
    pub fn terminated_status(&mut self) -> Result<bool, FmiError> {
        let mut b = 0;
        let r = unsafe { (self.lib.functions.get_boolean_status)(self.comp, 3, &mut b) };
        self.check("fmi2GetBooleanStatus", r)?;
        Ok(b != 0)
    }

    /// `fmi2GetFMUstate` / `fmi2SetFMUstate` / `fmi2FreeFMUstate` round trip, used by tests
    /// to show the resolved state functions are callable; returns the status of the set call.
    pub fn state_round_trip(&mut self) -> Result<Status, FmiError> {
        let mut st: *mut c_void = std::ptr::null_mut();
        let r = unsafe { (self.lib.functions.get_fmu_state)(self.comp, &mut st) };
        self.check("fmi2GetFMUstate", r)?;
        let r = unsafe { (self.lib.functions.set_fmu_state)(self.comp, st) };
        let s = self.check("fmi2SetFMUstate", r);
        let r = unsafe { (self.lib.functions.free_fmu_state)(self.comp, &mut st) };
        self.check("fmi2FreeFMUstate", r)?;
        s
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: comp came from fmi2Instantiate of this library and is freed exactly once.
        unsafe {
            // fmi2Terminate only where FMI 2.0 allows it: not in Initialization Mode (an
            // instance left there when another failed to initialize is only freed).
            if self.state == InstanceState::Stepping {
                let _ = (self.lib.functions.terminate)(self.comp);
            }
            (self.lib.functions.free_instance)(self.comp);
        }
    }
}

/// Parse a start value string of a Real/Integer/Boolean variable into f64 (booleans as 0/1).
pub fn parse_start(s: &str) -> Result<f64> {
    match s.trim() {
        "true" => Ok(1.0),
        "false" => Ok(0.0),
        t => t
            .parse::<f64>()
            .map_err(|_| anyhow!("bad start value '{t}'")),
    }
}
