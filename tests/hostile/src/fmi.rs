//! The FMI 2.0 entry points of one FMU binary (the co-simulation ones and those of Model
//! Exchange), loaded with `dlopen`, and the archive they come from.
//!
//! Declared here from the standard's headers rather than taken from the
//! project's `fmi2` crate: the suite is an outside importer and must not
//! share the code it tests.

use crate::description::{Description, Version};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::{Path, PathBuf};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Vr = c_uint;
pub type Status = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

/// A status as the standard names it.
pub fn status_name(s: Status) -> String {
    match s {
        OK => "fmi2OK".into(),
        WARNING => "fmi2Warning".into(),
        DISCARD => "fmi2Discard".into(),
        ERROR => "fmi2Error".into(),
        FATAL => "fmi2Fatal".into(),
        5 => "fmi2Pending".into(),
        k => format!("status {k} (not an fmi2Status)"),
    }
}

/// The logger: the FMU calls it as the C-variadic `fmi2CallbackLogger`; the
/// layer always passes a fully formatted message and no variadic
/// arguments, and on the x86-64 and AArch64 Linux ABIs the named arguments
/// of a variadic call arrive as in a plain call, so a plain function can
/// receive them (stable Rust cannot define a variadic one).
pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct Callbacks {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    pub component_environment: *mut c_void,
}

/// Declares a version's `Api` and its [`Resolve`] impl: the version's own entry points as
/// given (`field: "symbol" fn(args) -> ret;` a line), and those FMI 2.0 and 3.0 declare alike,
/// listed here once (under the version's names; an FMU state's bytes are `fmi2Byte`, a `char`,
/// or `fmi3Byte`, one byte either way).
macro_rules! entry_points {
    (
        $version:expr, exported: $exported:expr;
        $($field:ident: $symbol:literal fn($($arg:ty),*) $(-> $ret:ty)?;)*
    ) => {
        $crate::fmi::entry_points! {
            @api $version, $exported;
            $($field: $symbol, fn($($arg),*) $(-> $ret)?;)*
            free_instance: &$crate::fmi::alike($version, "FreeInstance"), fn($crate::fmi::Component);
            exit_initialization_mode: &$crate::fmi::alike($version, "ExitInitializationMode"), fn($crate::fmi::Component) -> $crate::fmi::Status;
            terminate: &$crate::fmi::alike($version, "Terminate"), fn($crate::fmi::Component) -> $crate::fmi::Status;
            reset: &$crate::fmi::alike($version, "Reset"), fn($crate::fmi::Component) -> $crate::fmi::Status;
            get_fmu_state: $crate::driver::StateFn::Get.name($version), fn($crate::fmi::Component, *mut $crate::fmi::FmuState) -> $crate::fmi::Status;
            set_fmu_state: $crate::driver::StateFn::Set.name($version), fn($crate::fmi::Component, $crate::fmi::FmuState) -> $crate::fmi::Status;
            free_fmu_state: $crate::driver::StateFn::Free.name($version), fn($crate::fmi::Component, *mut $crate::fmi::FmuState) -> $crate::fmi::Status;
            serialized_fmu_state_size: $crate::driver::StateFn::Size.name($version), fn($crate::fmi::Component, $crate::fmi::FmuState, *mut usize) -> $crate::fmi::Status;
            serialize_fmu_state: $crate::driver::StateFn::Serialize.name($version), fn($crate::fmi::Component, $crate::fmi::FmuState, *mut u8, usize) -> $crate::fmi::Status;
            deserialize_fmu_state: $crate::driver::StateFn::Deserialize.name($version), fn($crate::fmi::Component, *const u8, usize, *mut $crate::fmi::FmuState) -> $crate::fmi::Status;
            enter_event_mode: &$crate::fmi::alike($version, "EnterEventMode"), fn($crate::fmi::Component) -> $crate::fmi::Status;
            enter_continuous_time_mode: &$crate::fmi::alike($version, "EnterContinuousTimeMode"), fn($crate::fmi::Component) -> $crate::fmi::Status;
            set_time: &$crate::fmi::alike($version, "SetTime"), fn($crate::fmi::Component, f64) -> $crate::fmi::Status;
            set_continuous_states: &$crate::fmi::alike($version, "SetContinuousStates"), fn($crate::fmi::Component, *const f64, usize) -> $crate::fmi::Status;
            get_continuous_states: &$crate::fmi::alike($version, "GetContinuousStates"), fn($crate::fmi::Component, *mut f64, usize) -> $crate::fmi::Status;
            get_nominals: &$crate::fmi::alike($version, "GetNominalsOfContinuousStates"), fn($crate::fmi::Component, *mut f64, usize) -> $crate::fmi::Status;
            get_event_indicators: &$crate::fmi::alike($version, "GetEventIndicators"), fn($crate::fmi::Component, *mut f64, usize) -> $crate::fmi::Status;
        }
    };
    (@api $version:expr, $exported:expr; $($field:ident: $symbol:expr, fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// The entry points, each under its standard name.
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl $crate::fmi::Resolve for Api {
            const VERSION: $crate::description::Version = $version;
            const EXPORTED: &'static [&'static str] = $exported;

            unsafe fn resolve(handle: *mut std::ffi::c_void) -> Result<Self, String> {
                Ok(Api {
                    // SAFETY (each field): the caller's live handle; the symbol is the
                    // standard's function of this signature.
                    $($field: unsafe {
                        let p = $crate::fmi::symbol(handle, $symbol)?;
                        std::mem::transmute::<*mut std::ffi::c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(p)
                    },)*
                })
            }
        }
    };
}
pub(crate) use entry_points;

/// The name of `function` in `version` (`"Reset"` → `fmi2Reset`).
pub fn alike(version: Version, function: &str) -> String {
    format!("{}{function}", version.tag())
}

/// A version's entry points, resolved from its binary by [`load`].
pub trait Resolve: Sized {
    const VERSION: Version;
    /// Functions of the version's header that the binary must export beside the fields.
    const EXPORTED: &'static [&'static str];

    /// Every field's symbol in the library `handle`.
    ///
    /// # Safety
    /// `handle` is a live `dlopen` handle of a binary of this version.
    unsafe fn resolve(handle: *mut c_void) -> Result<Self, String>;
}

/// The address of `name` in the library `handle`; an error when it is missing.
///
/// # Safety
/// `handle` is a live `dlopen` handle.
pub unsafe fn symbol(handle: *mut c_void, name: &str) -> Result<*mut c_void, String> {
    let c = CString::new(name).map_err(|e| e.to_string())?;
    // SAFETY: the caller's handle and a NUL-terminated name.
    let p = unsafe { libc::dlsym(handle, c.as_ptr()) };
    if p.is_null() {
        Err(format!("symbol {name} is missing"))
    } else {
        Ok(p)
    }
}

entry_points! {
    Version::Fmi2, exported: &[];
    get_types_platform: "fmi2GetTypesPlatform" fn() -> *const c_char;
    get_version: "fmi2GetVersion" fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging" fn(Component, c_int, usize, *const *const c_char) -> Status;
    instantiate: "fmi2Instantiate" fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component;
    setup_experiment: "fmi2SetupExperiment" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
    enter_initialization_mode: "fmi2EnterInitializationMode" fn(Component) -> Status;
    get_real: "fmi2GetReal" fn(Component, *const Vr, usize, *mut f64) -> Status;
    get_integer: "fmi2GetInteger" fn(Component, *const Vr, usize, *mut c_int) -> Status;
    get_boolean: "fmi2GetBoolean" fn(Component, *const Vr, usize, *mut c_int) -> Status;
    get_string: "fmi2GetString" fn(Component, *const Vr, usize, *mut *const c_char) -> Status;
    set_real: "fmi2SetReal" fn(Component, *const Vr, usize, *const f64) -> Status;
    set_integer: "fmi2SetInteger" fn(Component, *const Vr, usize, *const c_int) -> Status;
    set_boolean: "fmi2SetBoolean" fn(Component, *const Vr, usize, *const c_int) -> Status;
    set_string: "fmi2SetString" fn(Component, *const Vr, usize, *const *const c_char) -> Status;
    get_directional_derivative: "fmi2GetDirectionalDerivative" fn(Component, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> Status;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" fn(Component, *const Vr, usize, *const c_int, *const f64) -> Status;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" fn(Component, *const Vr, usize, *const c_int, *mut f64) -> Status;
    do_step: "fmi2DoStep" fn(Component, f64, f64, c_int) -> Status;
    cancel_step: "fmi2CancelStep" fn(Component) -> Status;
    get_status: "fmi2GetStatus" fn(Component, c_int, *mut Status) -> Status;
    get_real_status: "fmi2GetRealStatus" fn(Component, c_int, *mut f64) -> Status;
    get_integer_status: "fmi2GetIntegerStatus" fn(Component, c_int, *mut c_int) -> Status;
    get_boolean_status: "fmi2GetBooleanStatus" fn(Component, c_int, *mut c_int) -> Status;
    get_string_status: "fmi2GetStringStatus" fn(Component, c_int, *mut *const c_char) -> Status;
    new_discrete_states: "fmi2NewDiscreteStates" fn(Component, *mut EventInfo) -> Status;
    completed_integrator_step: "fmi2CompletedIntegratorStep" fn(Component, c_int, *mut c_int, *mut c_int) -> Status;
    get_derivatives: "fmi2GetDerivatives" fn(Component, *mut f64, usize) -> Status;
}

/// `fmi2EventInfo`, what fmi2NewDiscreteStates writes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: c_int,
    pub terminate_simulation: c_int,
    pub nominals_of_continuous_states_changed: c_int,
    pub values_of_continuous_states_changed: c_int,
    pub next_event_time_defined: c_int,
    pub next_event_time: f64,
}

/// One packaged FMU of either version: its description and its loaded binary.
pub struct Loaded<A> {
    pub path: PathBuf,
    pub description: Description,
    pub api: A,
}

/// A packaged FMI 2.0 FMU.
pub type Fmu = Loaded<Api>;

/// Where the packaged FMUs are: `AUV_FMU_DIR`, else `<workspace>/target/fmu`.
pub fn fmu_dir() -> PathBuf {
    std::env::var_os("AUV_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../target/fmu")
                .components()
                .collect()
        })
}

/// Every `*.fmu` in [`fmu_dir`], loaded, sorted by name.
pub fn load_all() -> Result<Vec<Fmu>, String> {
    load_dir(&fmu_dir())
}

/// Every `*.fmu` in `dir`, loaded, sorted by name; an error that says how to package them
/// when there are none.
pub fn load_dir<A: Resolve>(dir: &Path) -> Result<Vec<Loaded<A>>, String> {
    let no_fmus = |why: &dyn std::fmt::Display| {
        format!(
            "{}: {why}. Package the FMUs first: cargo run -p auv-harness -- package",
            dir.display()
        )
    };
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| no_fmus(&e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    if paths.is_empty() {
        return Err(no_fmus(&"no .fmu files"));
    }
    paths.sort();
    paths.iter().map(|p| load(p)).collect()
}

/// Load the shared object `bytes` (the binary of FMU `id`, from its FMI `version`'s archive):
/// written to a file of this process, opened, removed again (the mapping outlives the file,
/// so no run leaves binaries in /tmp). The same binary loads once per version: each copy
/// is its own file, so `dlopen` maps it anew.
pub fn dlopen_bytes(id: &str, version: &str, bytes: &[u8]) -> Result<*mut c_void, String> {
    let dir = std::env::temp_dir().join(format!("auv-hostile-{}-{version}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let lib = dir.join(format!("{id}.so"));
    std::fs::write(&lib, bytes).map_err(|e| e.to_string())?;
    let c_lib = CString::new(lib.to_string_lossy().as_bytes()).map_err(|e| e.to_string())?;
    // SAFETY: a path to a shared object we just wrote.
    let handle = unsafe { libc::dlopen(c_lib.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    let _ = std::fs::remove_file(&lib);
    let _ = std::fs::remove_dir(&dir);
    if handle.is_null() {
        // SAFETY: dlerror returns a message or null.
        let why = unsafe { libc::dlerror() };
        return Err(if why.is_null() {
            "dlopen failed".to_string()
        } else {
            unsafe { CStr::from_ptr(why) }
                .to_string_lossy()
                .into_owned()
        });
    }
    Ok(handle)
}

/// Unzip the description and the binary of `path` (of `A`'s version), dlopen it, check that it
/// exports every function the version's header declares and resolve them.
pub fn load<A: Resolve>(path: &Path) -> Result<Loaded<A>, String> {
    let (description, handle) = crate::description::open(path, A::VERSION)?;
    let err = |e: String| format!("{}: {e}", path.display());
    for name in A::EXPORTED {
        // SAFETY: a live handle.
        unsafe { symbol(handle, name) }.map_err(err)?;
    }
    // SAFETY: a live handle of a binary of A's version.
    let api = unsafe { A::resolve(handle) }.map_err(err)?;
    Ok(Loaded {
        path: path.to_path_buf(),
        description,
        api,
    })
}
