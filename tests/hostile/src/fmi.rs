//! The 34 FMI 2.0 co-simulation entry points of one FMU binary, loaded with
//! `dlopen`, and the archive they come from.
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

macro_rules! api {
    ($($field:ident: $symbol:literal fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// The entry points, each under its standard name.
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        /// Every symbol name, in the order of the standard's header.
        pub const SYMBOLS: &[&str] = &[$($symbol),*];

        impl Api {
            /// Resolve every symbol in the library `handle`.
            ///
            /// # Safety
            /// `handle` is a live `dlopen` handle of an FMI 2.0 binary.
            unsafe fn resolve(handle: *mut c_void) -> Result<Self, String> {
                Ok(Api {
                    $($field: unsafe {
                        let name = CString::new($symbol).unwrap();
                        let p = libc::dlsym(handle, name.as_ptr());
                        if p.is_null() {
                            return Err(format!("symbol {} is missing", $symbol));
                        }
                        std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(p)
                    },)*
                })
            }
        }
    };
}

api! {
    get_types_platform: "fmi2GetTypesPlatform" fn() -> *const c_char;
    get_version: "fmi2GetVersion" fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging" fn(Component, c_int, usize, *const *const c_char) -> Status;
    instantiate: "fmi2Instantiate" fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component;
    free_instance: "fmi2FreeInstance" fn(Component);
    setup_experiment: "fmi2SetupExperiment" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
    enter_initialization_mode: "fmi2EnterInitializationMode" fn(Component) -> Status;
    exit_initialization_mode: "fmi2ExitInitializationMode" fn(Component) -> Status;
    terminate: "fmi2Terminate" fn(Component) -> Status;
    reset: "fmi2Reset" fn(Component) -> Status;
    get_real: "fmi2GetReal" fn(Component, *const Vr, usize, *mut f64) -> Status;
    get_integer: "fmi2GetInteger" fn(Component, *const Vr, usize, *mut c_int) -> Status;
    get_boolean: "fmi2GetBoolean" fn(Component, *const Vr, usize, *mut c_int) -> Status;
    get_string: "fmi2GetString" fn(Component, *const Vr, usize, *mut *const c_char) -> Status;
    set_real: "fmi2SetReal" fn(Component, *const Vr, usize, *const f64) -> Status;
    set_integer: "fmi2SetInteger" fn(Component, *const Vr, usize, *const c_int) -> Status;
    set_boolean: "fmi2SetBoolean" fn(Component, *const Vr, usize, *const c_int) -> Status;
    set_string: "fmi2SetString" fn(Component, *const Vr, usize, *const *const c_char) -> Status;
    get_fmu_state: "fmi2GetFMUstate" fn(Component, *mut FmuState) -> Status;
    set_fmu_state: "fmi2SetFMUstate" fn(Component, FmuState) -> Status;
    free_fmu_state: "fmi2FreeFMUstate" fn(Component, *mut FmuState) -> Status;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" fn(Component, FmuState, *mut usize) -> Status;
    serialize_fmu_state: "fmi2SerializeFMUstate" fn(Component, FmuState, *mut c_char, usize) -> Status;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" fn(Component, *const c_char, usize, *mut FmuState) -> Status;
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
}

/// One packaged FMU: its description and its loaded binary.
pub struct Fmu {
    pub path: PathBuf,
    pub description: Description,
    pub api: Api,
}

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

/// Every `*.fmu` in [`fmu_dir`], loaded, sorted by name; an error that says
/// how to package them when there are none.
pub fn load_all() -> Result<Vec<Fmu>, String> {
    let dir = fmu_dir();
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map_err(|e| no_fmus(&dir, &e.to_string()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    if paths.is_empty() {
        return Err(no_fmus(&dir, "no .fmu files"));
    }
    paths.sort();
    paths.iter().map(|p| load(p)).collect()
}

fn no_fmus(dir: &Path, why: &str) -> String {
    format!(
        "{}: {why}. Package the FMUs first: cargo run -p auv-harness -- package",
        dir.display()
    )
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

/// Unzip the description and the linux64 binary of `path`, dlopen it.
pub fn load(path: &Path) -> Result<Fmu, String> {
    let (description, handle) = crate::description::open(path, Version::Fmi2)?;
    // SAFETY: a live handle of an FMI binary.
    let api = unsafe { Api::resolve(handle) }.map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(Fmu {
        path: path.to_path_buf(),
        description,
        api,
    })
}
