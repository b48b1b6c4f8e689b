//! Loading an `.fmu` through its C ABI, FMI 2.0 or FMI 3.0, the way any third-party master
//! would.
//!
//! [`Fmu::load`] unzips the archive into a private temporary directory (deleted when the `Fmu` is
//! dropped), parses `modelDescription.xml` (into the document type of its `fmiVersion`),
//! `dlopen`s `binaries/linux64/<id>.so` (FMI 3.0: `binaries/x86_64-linux/`; saying which
//! platforms the FMU has instead when it has no binary for ours, or only sources) and resolves
//! its functions. The functions every co-simulation run calls are required: an FMU without one
//! fails at load with the name of the missing symbol, not half-way through a run. The others
//! (reset, debug logging, FMU state, directional derivatives, status queries) are optional, as
//! in fmpy and FMI Library: an FMU without them loads, and calling one is an [`FmiError`] that
//! names it.
//!
//! The master drives every instance through one interface, [`Simulator`] ([`Fmu::simulator`]):
//! FMI 2.0's [`Instance`] and FMI 3.0's `fmi3::Instance` implement it, so there is one master
//! loop for both versions. [`Instance`] also offers the typed FMI 2.0 calls (one generic pair,
//! [`Instance::get`] and [`Instance::set`], typed by [`FmiValue`]) for tests and benches. Every
//! call returns `Result`, with an [`FmiError`] that names the instance, the FMI function, how it
//! failed and the FMU's last log message; warnings are logged and treated as success. The FMI
//! vocabulary (statuses, C types, variable attributes) is `fmi2-schema`'s, shared with the
//! export layer.

use crate::logger::{auv_harness_fmi2_logger, lossy};
use crate::model_description::{ModelDescription, Wire};
use anyhow::{anyhow, bail, Context, Result};
use calls::{Calls, InstanceState, Statuses};
use fmi2_schema::c::{Boolean, CallbackFunctions, Component, ValueReference};
pub use fmi2_schema::Status;
use fmi2_schema::{InvalidStatus, StatusKind, Type, ValueType};
use std::ffi::{c_char, c_int, c_void, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// How an FMI call failed.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// The function returned this status (Discard, Error, Fatal or Pending).
    Returned(Status),
    /// The function returned a number that is not an `fmi2Status`.
    Invalid(InvalidStatus),
    /// `fmi2Instantiate` returned NULL.
    Null,
    /// The FMU does not export this optional function.
    Missing,
    /// The call was not made because its arguments cannot be passed to C.
    NotCalled(&'static str),
    /// The call succeeded but what it gave back cannot be right (named in the text).
    BadValue(String),
    /// The call did not return: the FMU's child process ended during it (how it ended, as
    /// "was killed by signal 11 (SIGSEGV)"; [`isolated`]).
    Died(String),
    /// The call did not return within its wall-clock limit, so its child process was killed.
    TimedOut(std::time::Duration),
}

/// How a communication step ended when it did not fail.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The FMU reached the end of the step (fmi2OK or fmi2Warning).
    Completed,
    /// The FMU ended the simulation itself, at `time` (its last successful time), with the
    /// reason it logged. FMI 2.0 says so with fmi2Discard from fmi2DoStep and
    /// `fmi2GetBooleanStatus(fmi2Terminated)` true; FMI 3.0 with `terminateSimulation`.
    Terminated { time: f64, message: Option<String> },
}

/// One co-simulation instance as the master drives it, whatever the FMI version behind it
/// (FMI 2.0: [`Instance`]; FMI 3.0: `fmi3::Instance`; an FMU in a child process could be
/// another). Values cross as the master stores them: numbers as `f64` (Booleans 0/1),
/// grouped by the [`Wire`] type their get/set function takes.
pub trait Simulator: Send {
    /// The instance name (as in messages).
    fn name(&self) -> &str;
    /// Debug logging for every category.
    fn set_debug_logging(&mut self, on: bool) -> Result<(), FmiError>;
    /// The experiment: FMI 2.0 passes it to fmi2SetupExperiment now, FMI 3.0 to
    /// fmi3EnterInitializationMode.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmiError>;
    fn enter_initialization_mode(&mut self) -> Result<(), FmiError>;
    fn exit_initialization_mode(&mut self) -> Result<(), FmiError>;
    /// One communication step from `t` by `h`.
    fn step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmiError>;
    fn terminate(&mut self) -> Result<(), FmiError>;
    /// Back to the state after instantiation (then `setup_experiment` again).
    fn reset(&mut self) -> Result<(), FmiError>;
    /// The values of `vrs`, all of type `wire`, into `values`: one per value reference, or
    /// all the elements (row-major) of an FMI 3.0 array's, so `values` may be longer.
    fn get_numbers(&mut self, wire: Wire, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError>;
    /// Set `vrs`, all of type `wire`, to `values` (laid out as for `get_numbers`).
    fn set_numbers(&mut self, wire: Wire, vrs: &[u32], values: &[f64]) -> Result<(), FmiError>;
    /// Set one String variable (of type `wire`, which must be [`Wire::String`]).
    fn set_string(&mut self, wire: Wire, vr: u32, value: &str) -> Result<(), FmiError>;
    fn get_string(&mut self, vr: u32) -> Result<String, FmiError>;
    /// The FMU's whole state as bytes (get the FMU state, serialize it, free it): a snapshot
    /// that owes the instance nothing, so it outlives no pointer and can be kept or dropped
    /// freely.
    fn save_state(&mut self) -> Result<Vec<u8>, FmiError>;
    /// Put back a state [`Simulator::save_state`] made on an instance of the same FMU.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), FmiError>;
    /// `out = J · seed`, J = ∂unknowns/∂knowns.
    fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError>;
}

/// `time`, where an FMU says it ended the simulation (`what`), if it lies in the step
/// `[t, t + h]` it was asked to make.
fn end_within(time: f64, t: f64, h: f64, what: &str) -> Result<f64, Failure> {
    if time >= t && time <= t + h {
        Ok(time)
    } else {
        Err(Failure::BadValue(format!(
            "{what} = {time}, outside the step [{t}, {}]",
            t + h
        )))
    }
}

/// A failed FMI call: which instance, which function, how it failed, what the FMU said.
#[derive(Debug, Clone)]
pub struct FmiError {
    pub instance: String,
    pub call: &'static str,
    pub failure: Failure,
    pub message: Option<String>,
}

impl fmt::Display for FmiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (instance, call) = (&self.instance, self.call);
        match &self.failure {
            Failure::Returned(Status::Pending) => write!(
                f,
                "instance '{instance}': {call} returned Pending: the FMU wants to step \
                 asynchronously, which this master does not support (it passes no stepFinished \
                 callback, so FMI 2.0 requires fmi2DoStep to finish before it returns)"
            )?,
            Failure::Returned(s) => write!(f, "instance '{instance}': {call} returned {s}")?,
            Failure::Invalid(e) => write!(f, "instance '{instance}': {call} returned {e}")?,
            Failure::Null => write!(f, "instance '{instance}': {call} returned NULL")?,
            Failure::Missing => write!(
                f,
                "instance '{instance}': the FMU does not provide {call} (an optional function it \
                 may leave out)"
            )?,
            Failure::NotCalled(why) => {
                write!(f, "instance '{instance}': {call} not called: {why}")?
            }
            Failure::BadValue(what) => write!(f, "instance '{instance}': {call} returned {what}")?,
            Failure::Died(_) | Failure::TimedOut(_) => write!(
                f,
                "instance '{instance}': {call} did not return: {}",
                isolated::describe(&self.failure)
            )?,
        }
        if let Some(m) = &self.message {
            write!(f, " (FMU said: {m})")?;
        }
        Ok(())
    }
}

impl std::error::Error for FmiError {}

/// Raw returns of the foreign functions: a broken FMU may return any int, so statuses cross
/// as `c_int` and become [`Status`] in [`Calls::check`].
type Raw = c_int;
type Str = *const c_char;
type Comp = Component;
type Vr = *const ValueReference;

/// The entry-point table of one FMI version: a struct of resolved function pointers, the
/// lists of required and optional symbol names, and `resolve`, which dlsyms them all.
macro_rules! fmi_functions {
    (
        $functions:ident, $version:literal, $required:ident, $optional:ident,
        required { $($field:ident : $sym:literal => fn($($arg:ty),*) $(-> $ret:ty)?;)* }
        optional { $($ofield:ident : $osym:literal => fn($($oarg:ty),*) $(-> $oret:ty)?;)* }
    ) => {
        /// The entry points the harness calls, resolved at load time. Opaque outside the
        /// importer.
        pub struct $functions {
            $($field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
            $($ofield: Option<unsafe extern "C" fn($($oarg),*) $(-> $oret)?>,)*
        }

        /// The functions every co-simulation run calls: an FMU without one is refused at load.
        pub const $required: &[&str] = &[$($sym),*];
        /// The functions only some uses call; an FMU may leave them out.
        pub const $optional: &[&str] = &[$($osym),*];

        impl $functions {
            /// dlsym every function; the first missing required one is the error.
            pub(super) unsafe fn resolve(so: &$crate::importer::Dl, lib: &Path) -> Result<Self> {
                Ok(Self {
                    $($field: match unsafe { symbol(so, concat!($sym, "\0")) } {
                        // SAFETY: the FMI standard fixes the signature of this symbol.
                        Some(p) => unsafe {
                            std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(p)
                        },
                        None => anyhow::bail!(
                            concat!("{}: missing FMI ", $version, " function {} (every co-simulation run calls it)"),
                            lib.display(),
                            $sym
                        ),
                    },)*
                    $($ofield: unsafe { symbol(so, concat!($osym, "\0")) }.map(|p| {
                        // SAFETY: the FMI standard fixes the signature of this symbol.
                        unsafe {
                            std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($oarg),*) $(-> $oret)?>(p)
                        }
                    }),)*
                })
            }
        }
    };
}

pub(crate) use fmi_functions;

mod calls;
mod fmi3;
pub mod isolated;
mod state;

pub use fmi3::{FMI3_OPTIONAL_SYMBOLS, FMI3_REQUIRED_SYMBOLS};

/// A loaded shared library (`dlopen`ed; `dlclose`d when dropped).
pub(crate) type Dl = libloading::os::unix::Library;

/// `dlsym`; `name` is NUL-terminated. A symbol that is absent or null is `None`.
unsafe fn symbol(so: &Dl, name: &str) -> Option<*mut c_void> {
    // SAFETY: the pointer is only transmuted to the signature the standard fixes for `name`.
    let p = unsafe { so.get::<*mut c_void>(name.as_bytes()) }
        .ok()
        .map(|s| *s)?;
    (!p.is_null()).then_some(p)
}

fmi_functions! {
    Functions, "2.0", FMI2_REQUIRED_SYMBOLS, FMI2_OPTIONAL_SYMBOLS,
    required {
        get_types_platform: "fmi2GetTypesPlatform" => fn() -> Str;
        get_version: "fmi2GetVersion" => fn() -> Str;
        instantiate: "fmi2Instantiate" => fn(Str, c_int, Str, Str, *const CallbackFunctions, Boolean, Boolean) -> Comp;
        free_instance: "fmi2FreeInstance" => fn(Comp);
        setup_experiment: "fmi2SetupExperiment" => fn(Comp, Boolean, f64, f64, Boolean, f64) -> Raw;
        enter_initialization_mode: "fmi2EnterInitializationMode" => fn(Comp) -> Raw;
        exit_initialization_mode: "fmi2ExitInitializationMode" => fn(Comp) -> Raw;
        terminate: "fmi2Terminate" => fn(Comp) -> Raw;
        get_real: "fmi2GetReal" => fn(Comp, Vr, usize, *mut f64) -> Raw;
        get_integer: "fmi2GetInteger" => fn(Comp, Vr, usize, *mut c_int) -> Raw;
        get_boolean: "fmi2GetBoolean" => fn(Comp, Vr, usize, *mut Boolean) -> Raw;
        get_string: "fmi2GetString" => fn(Comp, Vr, usize, *mut Str) -> Raw;
        set_real: "fmi2SetReal" => fn(Comp, Vr, usize, *const f64) -> Raw;
        set_integer: "fmi2SetInteger" => fn(Comp, Vr, usize, *const c_int) -> Raw;
        set_boolean: "fmi2SetBoolean" => fn(Comp, Vr, usize, *const Boolean) -> Raw;
        set_string: "fmi2SetString" => fn(Comp, Vr, usize, *const Str) -> Raw;
        do_step: "fmi2DoStep" => fn(Comp, f64, f64, Boolean) -> Raw;
    }
    optional {
        set_debug_logging: "fmi2SetDebugLogging" => fn(Comp, Boolean, usize, *const Str) -> Raw;
        reset: "fmi2Reset" => fn(Comp) -> Raw;
        get_fmu_state: "fmi2GetFMUstate" => fn(Comp, *mut *mut c_void) -> Raw;
        set_fmu_state: "fmi2SetFMUstate" => fn(Comp, *mut c_void) -> Raw;
        free_fmu_state: "fmi2FreeFMUstate" => fn(Comp, *mut *mut c_void) -> Raw;
        serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => fn(Comp, *mut c_void, *mut usize) -> Raw;
        serialize_fmu_state: "fmi2SerializeFMUstate" => fn(Comp, *mut c_void, *mut u8, usize) -> Raw;
        deserialize_fmu_state: "fmi2DeSerializeFMUstate" => fn(Comp, *const u8, usize, *mut *mut c_void) -> Raw;
        get_directional_derivative: "fmi2GetDirectionalDerivative" => fn(Comp, Vr, usize, Vr, usize, *const f64, *mut f64) -> Raw;
        get_real_status: "fmi2GetRealStatus" => fn(Comp, c_int, *mut f64) -> Raw;
        get_boolean_status: "fmi2GetBooleanStatus" => fn(Comp, c_int, *mut Boolean) -> Raw;
        cancel_step: "fmi2CancelStep" => fn(Comp) -> Raw;
    }
}

/// A Rust type that one `fmi2Get*`/`fmi2Set*` pair moves: `f64` (Real), `i32` (Integer and
/// Enumeration), `bool` (Boolean), `String` (String). Implemented once per FMI value type;
/// [`Instance::get`] and [`Instance::set`] do the checking for all of them.
pub trait FmiValue: Sized {
    const TYPE: ValueType;

    /// Call the getter of this type; returns the raw status.
    ///
    /// # Safety
    /// `c` is a live component of the library `f` was resolved from; `vr.len() == out.len()`.
    unsafe fn get(f: &Functions, c: Component, vr: &[ValueReference], out: &mut [Self]) -> Raw;

    /// Call the setter of this type; `Err` when the values cannot be passed to C.
    ///
    /// # Safety
    /// As for [`FmiValue::get`], with `values` for `out`.
    unsafe fn set(
        f: &Functions,
        c: Component,
        vr: &[ValueReference],
        values: &[Self],
    ) -> Result<Raw, &'static str>;
}

/// Real and Integer: the Rust type is the C type, so values pass in place.
macro_rules! in_place {
    ($t:ty, $type:ident, $get:ident, $set:ident) => {
        impl FmiValue for $t {
            const TYPE: ValueType = ValueType::$type;
            unsafe fn get(
                f: &Functions,
                c: Component,
                vr: &[ValueReference],
                out: &mut [$t],
            ) -> Raw {
                // SAFETY: the caller's contract; both arrays have vr.len() elements.
                unsafe { (f.$get)(c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) }
            }
            unsafe fn set(
                f: &Functions,
                c: Component,
                vr: &[ValueReference],
                values: &[$t],
            ) -> Result<Raw, &'static str> {
                // SAFETY: as above.
                Ok(unsafe { (f.$set)(c, vr.as_ptr(), vr.len(), values.as_ptr()) })
            }
        }
    };
}

in_place!(f64, Real, get_real, set_real);
in_place!(i32, Integer, get_integer, set_integer);

/// `fmi2Boolean` is a C int (0 false, anything else true), so values pass through a buffer.
impl FmiValue for bool {
    const TYPE: ValueType = ValueType::Boolean;
    unsafe fn get(f: &Functions, c: Component, vr: &[ValueReference], out: &mut [bool]) -> Raw {
        let mut raw: Vec<Boolean> = vec![0; out.len()];
        // SAFETY: as above.
        let status = unsafe { (f.get_boolean)(c, vr.as_ptr(), vr.len(), raw.as_mut_ptr()) };
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        status
    }
    unsafe fn set(
        f: &Functions,
        c: Component,
        vr: &[ValueReference],
        values: &[bool],
    ) -> Result<Raw, &'static str> {
        let raw: Vec<Boolean> = values.iter().map(|&b| Boolean::from(b)).collect();
        // SAFETY: as above.
        Ok(unsafe { (f.set_boolean)(c, vr.as_ptr(), vr.len(), raw.as_ptr()) })
    }
}

/// Strings are copied out of the FMU's memory before the next call may invalidate them.
impl FmiValue for String {
    const TYPE: ValueType = ValueType::String;
    unsafe fn get(f: &Functions, c: Component, vr: &[ValueReference], out: &mut [String]) -> Raw {
        let mut ptrs: Vec<Str> = vec![std::ptr::null(); out.len()];
        // SAFETY: as above.
        let status = unsafe { (f.get_string)(c, vr.as_ptr(), vr.len(), ptrs.as_mut_ptr()) };
        if Status::from_raw(status).is_ok_and(|s| s <= Status::Warning) {
            for (o, p) in out.iter_mut().zip(ptrs) {
                // SAFETY: on success the FMU returned NUL-terminated strings (or nulls).
                *o = unsafe { lossy(p) };
            }
        }
        status
    }
    unsafe fn set(
        f: &Functions,
        c: Component,
        vr: &[ValueReference],
        values: &[String],
    ) -> Result<Raw, &'static str> {
        let owned = values
            .iter()
            .map(|v| CString::new(v.as_str()))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| "a value contains NUL")?;
        let ptrs: Vec<Str> = owned.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: as above; `owned` outlives the call.
        Ok(unsafe { (f.set_string)(c, vr.as_ptr(), vr.len(), ptrs.as_ptr()) })
    }
}

/// The loaded library and the resolved functions of one FMI version; closed last, after
/// every instance is freed (instances hold an `Arc`). FMI 2.0 and 3.0 allow calling the
/// functions of different instances from different threads.
struct Library<F> {
    functions: F,
    // Dropped after `functions` (fields drop in order), so no pointer outlives the library.
    _so: Dl,
}

impl<F> Library<F> {
    /// dlopen `so` and resolve its functions with `resolve`; `fmu` names the archive.
    fn open(
        so: &Path,
        fmu: &Path,
        resolve: unsafe fn(&Dl, &Path) -> Result<F>,
    ) -> Result<Arc<Self>> {
        // SAFETY: loading a shared library runs its constructors; that is what loading an
        // FMU means. RTLD_LOCAL keeps two FMUs' identical symbol names apart.
        let dl = unsafe { Dl::open(Some(so), libc::RTLD_NOW | libc::RTLD_LOCAL) }
            .map_err(|e| anyhow::anyhow!("{}: dlopen failed: {e}", fmu.display()))?;
        // SAFETY: the library is loaded; on error it is closed when `dl` drops.
        match unsafe { resolve(&dl, so) } {
            Ok(functions) => Ok(Arc::new(Self { functions, _so: dl })),
            Err(e) => Err(e.context(format!("loading FMU {}", fmu.display()))),
        }
    }
}

/// The library of a loaded FMU, by FMI version, or none for an FMU whose instances run in
/// child processes ([`Fmu::describe`]).
enum Backend {
    Fmi2(Arc<Library<Functions>>),
    Fmi3(Arc<Library<fmi3::Functions>>),
    Described,
}

/// A loaded FMU: extracted files, parsed description and resolved functions.
pub struct Fmu {
    // Field order is drop order: the library is closed before its directory is removed.
    lib: Backend,
    pub md: ModelDescription,
    /// Where the archive was loaded from (for messages).
    pub source: PathBuf,
    dir: tempfile::TempDir,
}

/// The zip archive `path` (an `.fmu`, an `.ssp`) extracted into a fresh temporary directory
/// named `prefix<pid>-…`; an error says what was being done (`doing`: "loading FMU") or that the
/// file is not a zip archive. The first call with a prefix removes what dead processes left
/// under it ([`crate::leftovers`]).
pub fn extract_archive(path: &Path, prefix: &str, doing: &str) -> Result<tempfile::TempDir> {
    let ctx = || format!("{doing} {}", path.display());
    let dir = crate::leftovers::tempdir(prefix).with_context(ctx)?;
    let file = std::fs::File::open(path).with_context(ctx)?;
    let zip = crate::unzip::open(file)
        .with_context(|| format!("{} is not a zip archive", path.display()))?;
    crate::unzip::unpack(zip, dir.path()).with_context(ctx)?;
    Ok(dir)
}

/// The version string `version` that a freshly loaded library's `call` (`fmi2GetVersion`,
/// `fmi3GetVersion`) returned, refused unless it `fits` (`expected` says what would).
///
/// # Safety
/// `version` is null or a NUL-terminated string.
unsafe fn check_version(
    version: Str,
    call: &str,
    expected: &str,
    fits: fn(&str) -> bool,
    fmu: &Path,
) -> Result<()> {
    // SAFETY: the caller's contract.
    let version = unsafe { lossy(version) };
    if !fits(&version) {
        bail!(
            "{}: {call} returned '{version}', expected '{expected}'",
            fmu.display()
        );
    }
    Ok(())
}

/// The platform directory under `binaries/` whose shared libraries this master can load, in
/// FMI 2.0 and in FMI 3.0.
const PLATFORM: &str = "linux64";
const PLATFORM_FMI3: &str = "x86_64-linux";

impl Fmu {
    /// Unzip `path`, parse its model description, dlopen its binary and resolve its functions.
    pub fn load(path: &Path) -> Result<Self> {
        Self::open(path, true)
    }

    /// [`Fmu::load`] without opening the binary (which must be there all the same): the model
    /// description of an FMU whose instances run in child processes ([`isolated`]), so that
    /// nothing of its code runs in this process, not even its library's initializers.
    pub fn describe(path: &Path) -> Result<Self> {
        Self::open(path, false)
    }

    fn open(path: &Path, with_library: bool) -> Result<Self> {
        if path.is_dir() {
            bail!(
                "{} is a directory, not an FMU (an .fmu file is a zip archive)",
                path.display()
            );
        }
        if !path.exists() {
            bail!("FMU file {} does not exist", path.display());
        }
        let dir = extract_archive(path, "auv-cosim-fmu-", "loading FMU")?;
        let xml = std::fs::read(dir.path().join("modelDescription.xml"))
            .with_context(|| format!("{}: no modelDescription.xml at the root", path.display()))?;
        let md =
            ModelDescription::from_bytes(&xml).map_err(|e| anyhow!("{}: {e:#}", path.display()))?;
        let id = &md.co_simulation.model_identifier;
        let fmi3 = md.fmi_version.starts_with("3.");
        let platform = if fmi3 { PLATFORM_FMI3 } else { PLATFORM };
        let so =
            binary(dir.path(), platform, id).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        let lib = if !with_library {
            Backend::Described
        } else if fmi3 {
            let lib = Library::open(&so, path, fmi3::Functions::resolve)?;
            fmi3::check_version(&lib, path)?;
            Backend::Fmi3(lib)
        } else {
            let lib = Library::open(&so, path, Functions::resolve)?;
            let version = lib.functions.get_version;
            // SAFETY: fmi2GetVersion returns a static C string per the standard.
            unsafe { check_version(version(), "fmi2GetVersion", "2.0", |v| v == "2.0", path) }?;
            Backend::Fmi2(lib)
        };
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

    /// `fmi2GetTypesPlatform` (FMI 3.0 has none: its types are fixed).
    pub fn types_platform(&self) -> Option<String> {
        let Backend::Fmi2(lib) = &self.lib else {
            return None;
        };
        // SAFETY: returns a static C string.
        Some(unsafe { lossy((lib.functions.get_types_platform)()) })
    }

    /// A co-simulation instance named `name` behind the version-neutral interface the
    /// master drives: FMI 2.0's `fmi2Instantiate` or FMI 3.0's `fmi3InstantiateCoSimulation`.
    pub fn simulator(&self, name: &str, debug_logging: bool) -> Result<Box<dyn Simulator>> {
        Ok(match &self.lib {
            Backend::Described => bail!(
                "{}: loaded without its binary, for instances in child processes",
                self.source.display()
            ),
            Backend::Fmi2(_) => Box::new(self.instantiate(name, debug_logging)?),
            Backend::Fmi3(lib) => Box::new(fmi3::Instance::new(
                lib.clone(),
                &self.md.guid,
                &self.dir.path().join("resources"),
                name,
                debug_logging,
            )?),
        })
    }

    /// `fmi2Instantiate` as a co-simulation slave named `name` (an FMI 2.0 FMU only), with
    /// the typed FMI 2.0 calls.
    pub fn instantiate(&self, name: &str, debug_logging: bool) -> Result<Instance> {
        let Backend::Fmi2(lib) = &self.lib else {
            if let Backend::Described = self.lib {
                bail!("{}: loaded without its binary", self.source.display());
            }
            bail!(
                "{}: an FMI {} FMU has no fmi2Instantiate",
                self.source.display(),
                self.md.fmi_version
            );
        };
        let calls = Calls::new(name, debug_logging, Statuses::Fmi2);
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(auv_harness_fmi2_logger),
            allocate_memory: Some(libc::calloc),
            free_memory: Some(libc::free),
            step_finished: None,
            component_environment: calls.env_ptr(),
        });
        let cname = CString::new(name).context("instance name contains NUL")?;
        let guid = CString::new(self.md.guid.as_str())?;
        let uri = CString::new(self.resource_uri())?;
        // SAFETY: all strings are NUL-terminated and outlive the call; callbacks and the logger
        // are boxed and kept alive by the Instance for as long as the component exists.
        let comp = unsafe {
            (lib.functions.instantiate)(
                cname.as_ptr(),
                Type::CoSimulation as c_int,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                Boolean::from(debug_logging),
            )
        };
        if comp.is_null() {
            return Err(calls.error("fmi2Instantiate", Failure::Null).into());
        }
        Ok(Instance {
            lib: lib.clone(),
            comp,
            name: name.to_string(),
            _callbacks: callbacks,
            calls,
        })
    }
}

/// `binaries/<platform>/<id>.so` under the extracted `root`, or why there is none: the
/// platforms the FMU does have, or that it has only sources.
fn binary(root: &Path, platform: &str, id: &str) -> Result<PathBuf> {
    let so = root
        .join("binaries")
        .join(platform)
        .join(format!("{id}.so"));
    if so.is_file() {
        return Ok(so);
    }
    let mut platforms: Vec<String> = std::fs::read_dir(root.join("binaries"))
        .map(|d| {
            d.filter_map(|e| e.ok())
                .filter(|e| e.path().is_dir())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    platforms.sort();
    let sources = root.join("sources").is_dir();
    let compile = format!("compile it for {platform} first (e.g. `fmpy compile <file>.fmu`)");
    Err(if platforms.iter().any(|p| p == platform) {
        anyhow!("binaries/{platform} has no {id}.so (the modelIdentifier names the library)")
    } else if !platforms.is_empty() {
        let also = if sources {
            format!("; it also has sources/: {compile}")
        } else {
            String::new()
        };
        anyhow!(
            "no binary for {platform}: the FMU has binaries only for {}{also}",
            platforms.join(", ")
        )
    } else if sources {
        anyhow!("the FMU has only sources/, no binaries: {compile}")
    } else {
        anyhow!("the FMU has neither binaries/{platform}/{id}.so nor sources/")
    })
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

/// One `fmi2Component`. Freed on drop, after `fmi2Terminate` if it was stepping (the only
/// state of those it can be dropped in where FMI 2.0 allows fmi2Terminate), after
/// `fmi2CancelStep` if a step is still pending (fmi2FreeInstance is not allowed then); never
/// after fmi2Fatal (its memory is left to the process: the standard forbids freeing it).
pub struct Instance {
    lib: Arc<Library<Functions>>,
    comp: Component,
    pub name: String,
    _callbacks: Box<CallbackFunctions>,
    calls: Calls,
}

// SAFETY: an FMI 2.0 component may be used from any one thread at a time; `Instance` is not Sync.
unsafe impl Send for Instance {}

impl Instance {
    /// `fmi2SetDebugLogging` for all categories.
    pub fn set_debug_logging(&mut self, on: bool) -> Result<Status, FmiError> {
        let f = self.lib.functions.set_debug_logging;
        self.calls.call_optional(f, "fmi2SetDebugLogging", |f| {
            // SAFETY: comp is live; zero categories with a null array means all of them.
            unsafe { f(self.comp, Boolean::from(on), 0, std::ptr::null()) }
        })
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, FmiError> {
        // SAFETY: comp is live.
        let r = unsafe {
            (self.lib.functions.setup_experiment)(
                self.comp,
                Boolean::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                Boolean::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.calls.check("fmi2SetupExperiment", r)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<Status, FmiError> {
        // SAFETY: comp is live.
        let r = unsafe { (self.lib.functions.enter_initialization_mode)(self.comp) };
        self.calls.check_into(
            "fmi2EnterInitializationMode",
            r,
            InstanceState::Initialization,
        )
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<Status, FmiError> {
        // SAFETY: comp is live.
        let r = unsafe { (self.lib.functions.exit_initialization_mode)(self.comp) };
        self.calls
            .check_into("fmi2ExitInitializationMode", r, InstanceState::Stepping)
    }

    /// `fmi2DoStep` with `noSetFMUStatePriorToCurrentPoint = true` (we never roll back).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, FmiError> {
        // SAFETY: comp is live.
        let r = unsafe { (self.lib.functions.do_step)(self.comp, t, h, 1) };
        self.calls.check("fmi2DoStep", r)
    }

    /// One communication step from `t` by `h`, as a master sees it: fmi2DoStep, and after a
    /// Discard the question whether the FMU ended the simulation (fmi2Terminated), as fmpy
    /// asks it. Terminated ends at `fmi2LastSuccessfulTime` (the step's start `t` when the FMU
    /// cannot report it); a Discard without it stays the error it is.
    pub fn step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmiError> {
        let discard = match self.do_step(t, h) {
            Ok(_) => return Ok(StepOutcome::Completed),
            Err(e) if e.failure == Failure::Returned(Status::Discard) => e,
            Err(e) => return Err(e),
        };
        if !matches!(self.terminated_status(), Ok(true)) {
            return Err(discard);
        }
        let time = self.last_successful_time().unwrap_or(t);
        let what = "fmi2LastSuccessfulTime after fmi2Terminated";
        let time =
            end_within(time, t, h, what).map_err(|f| self.calls.error("fmi2GetRealStatus", f))?;
        Ok(StepOutcome::Terminated {
            time,
            message: discard.message,
        })
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<Status, FmiError> {
        // SAFETY: comp is live.
        let r = unsafe { (self.lib.functions.terminate)(self.comp) };
        self.calls.state = InstanceState::Terminated;
        self.calls.check("fmi2Terminate", r)
    }

    /// `fmi2Reset`.
    pub fn reset(&mut self) -> Result<Status, FmiError> {
        let f = self.lib.functions.reset;
        // SAFETY: comp is live.
        let s = self
            .calls
            .call_optional(f, "fmi2Reset", |f| unsafe { f(self.comp) })?;
        self.calls.state = InstanceState::Instantiated;
        Ok(s)
    }

    /// `fmi2Get<Type>` of `vr` into `out` (same length), the type chosen by `T`.
    pub fn get<T: FmiValue>(
        &mut self,
        vr: &[ValueReference],
        out: &mut [T],
    ) -> Result<Status, FmiError> {
        assert_eq!(vr.len(), out.len());
        if vr.is_empty() {
            return Ok(Status::Ok);
        }
        // SAFETY: comp is a live component of this library; lengths are equal.
        let r = unsafe { T::get(&self.lib.functions, self.comp, vr, out) };
        self.calls.check(T::TYPE.get_function(), r)
    }

    /// `fmi2Set<Type>` of `vr` to `values` (same length), the type chosen by `T`.
    pub fn set<T: FmiValue>(
        &mut self,
        vr: &[ValueReference],
        values: &[T],
    ) -> Result<Status, FmiError> {
        assert_eq!(vr.len(), values.len());
        if vr.is_empty() {
            return Ok(Status::Ok);
        }
        let call = T::TYPE.set_function();
        // SAFETY: as in `get`.
        match unsafe { T::set(&self.lib.functions, self.comp, vr, values) } {
            Ok(r) => self.calls.check(call, r),
            Err(why) => Err(self.calls.error(call, Failure::NotCalled(why))),
        }
    }

    /// `fmi2GetDirectionalDerivative`: `out = J · seed`, J = ∂unknowns/∂knowns.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<Status, FmiError> {
        assert_eq!(knowns.len(), seed.len());
        assert_eq!(unknowns.len(), out.len());
        let f = self.lib.functions.get_directional_derivative;
        let call = "fmi2GetDirectionalDerivative";
        self.calls.call_optional(f, call, |f| {
            // SAFETY: comp is live; every array has the length passed with it.
            unsafe {
                f(
                    self.comp,
                    unknowns.as_ptr(),
                    unknowns.len(),
                    knowns.as_ptr(),
                    knowns.len(),
                    seed.as_ptr(),
                    out.as_mut_ptr(),
                )
            }
        })
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: where the FMU got to after a Discard.
    pub fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        let f = self.lib.functions.get_real_status;
        let mut t = f64::NAN;
        self.calls.call_optional(f, "fmi2GetRealStatus", |f| {
            // SAFETY: comp is live; t is a valid out pointer.
            unsafe { f(self.comp, StatusKind::LastSuccessfulTime as c_int, &mut t) }
        })?;
        Ok(t)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: did the FMU ask to end the simulation?
    pub fn terminated_status(&mut self) -> Result<bool, FmiError> {
        let f = self.lib.functions.get_boolean_status;
        let mut b = 0;
        self.calls.call_optional(f, "fmi2GetBooleanStatus", |f| {
            // SAFETY: comp is live; b is a valid out pointer.
            unsafe { f(self.comp, StatusKind::Terminated as c_int, &mut b) }
        })?;
        Ok(b != 0)
    }

    /// `fmi2GetFMUstate` / `fmi2SetFMUstate` / `fmi2FreeFMUstate` round trip, used by tests
    /// to show the state functions are callable; returns the status of the set call.
    pub fn state_round_trip(&mut self) -> Result<Status, FmiError> {
        let functions = &self.lib.functions;
        let (get, set, free) = (
            functions.get_fmu_state,
            functions.set_fmu_state,
            functions.free_fmu_state,
        );
        let get = self.calls.optional(get, "fmi2GetFMUstate")?;
        let set = self.calls.optional(set, "fmi2SetFMUstate")?;
        let free = self.calls.optional(free, "fmi2FreeFMUstate")?;
        let mut st: *mut c_void = std::ptr::null_mut();
        // SAFETY: comp is live; st is a valid out pointer, then the state the FMU made.
        let r = unsafe { get(self.comp, &mut st) };
        self.calls.check("fmi2GetFMUstate", r)?;
        let r = unsafe { set(self.comp, st) };
        let s = self.calls.check("fmi2SetFMUstate", r);
        let r = unsafe { free(self.comp, &mut st) };
        self.calls.check("fmi2FreeFMUstate", r)?;
        s
    }
}

state::stateful!(Instance, comp, state::FMI2);

impl Simulator for Instance {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_debug_logging(&mut self, on: bool) -> Result<(), FmiError> {
        Instance::set_debug_logging(self, on).map(drop)
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmiError> {
        Instance::setup_experiment(self, tolerance, start, stop).map(drop)
    }

    fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        Instance::enter_initialization_mode(self).map(drop)
    }

    fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        Instance::exit_initialization_mode(self).map(drop)
    }

    fn step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmiError> {
        Instance::step(self, t, h)
    }

    fn terminate(&mut self) -> Result<(), FmiError> {
        Instance::terminate(self).map(drop)
    }

    fn reset(&mut self) -> Result<(), FmiError> {
        Instance::reset(self).map(drop)
    }

    fn get_numbers(&mut self, wire: Wire, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        match wire {
            Wire::Float64 => self.get(vrs, values).map(drop),
            Wire::Int32 => {
                let mut buf = vec![0i32; vrs.len()];
                self.get(vrs, &mut buf)?;
                values.iter_mut().zip(buf).for_each(|(o, k)| *o = k as f64);
                Ok(())
            }
            Wire::Boolean => {
                let mut buf = vec![false; vrs.len()];
                self.get(vrs, &mut buf)?;
                values
                    .iter_mut()
                    .zip(buf)
                    .for_each(|(o, b)| *o = b as i32 as f64);
                Ok(())
            }
            w => Err(self
                .calls
                .error("fmi2Get*", Failure::NotCalled(fmi2_has_no(w)))),
        }
    }

    fn set_numbers(&mut self, wire: Wire, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        match wire {
            Wire::Float64 => self.set(vrs, values).map(drop),
            Wire::Int32 => {
                let buf: Vec<i32> = values.iter().map(|&x| x as i32).collect();
                self.set(vrs, &buf).map(drop)
            }
            Wire::Boolean => {
                let buf: Vec<bool> = values.iter().map(|&x| x != 0.0).collect();
                self.set(vrs, &buf).map(drop)
            }
            w => Err(self
                .calls
                .error("fmi2Set*", Failure::NotCalled(fmi2_has_no(w)))),
        }
    }

    fn set_string(&mut self, wire: Wire, vr: u32, value: &str) -> Result<(), FmiError> {
        if wire != Wire::String {
            return Err(self
                .calls
                .error("fmi2SetString", Failure::NotCalled(fmi2_has_no(wire))));
        }
        self.set(&[vr], &[value.to_string()]).map(drop)
    }

    fn save_state(&mut self) -> Result<Vec<u8>, FmiError> {
        state::save(self)
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), FmiError> {
        state::restore(self, bytes)
    }

    fn get_string(&mut self, vr: u32) -> Result<String, FmiError> {
        let mut out = [String::new()];
        self.get(&[vr], &mut out)?;
        let [s] = out;
        Ok(s)
    }

    fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        Instance::get_directional_derivative(self, unknowns, knowns, seed, out).map(drop)
    }
}

/// Why FMI 2.0 cannot move values of `wire` (an FMI 3.0 type).
fn fmi2_has_no(wire: Wire) -> &'static str {
    match wire {
        Wire::String => "a String is not a number",
        _ => "FMI 2.0 has no such value type",
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: comp came from fmi2Instantiate of this library and is freed exactly once.
        // fmi2Terminate is legal only after initialization (not in Instantiated or
        // Initialization Mode); fmi2FreeInstance in every state but a pending step's and
        // after fmi2Fatal, when no call is allowed at all.
        unsafe {
            match self.calls.state {
                InstanceState::Fatal => return,
                InstanceState::Stepping => {
                    let _ = (self.lib.functions.terminate)(self.comp);
                }
                InstanceState::StepInProgress => {
                    if let Some(cancel) = self.lib.functions.cancel_step {
                        let _ = cancel(self.comp);
                    }
                }
                _ => {}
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
