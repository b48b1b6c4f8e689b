//! An FMU's state as bytes, the same sequence of calls in FMI 2.0 and FMI 3.0: to save, get the
//! FMU state, serialize it and free it; to restore, deserialize it, set it and free it. The
//! master keeps bytes rather than the FMU's pointer so that a snapshot owes the instance
//! nothing: it can be kept, dropped or outlive the instance without an FMI call.

use super::FmiError;
use std::ffi::{c_int, c_void};

type Comp = *mut c_void;
type Raw = c_int;

/// One version's FMU-state entry points, as resolved (`None`: the FMU does not export it).
#[derive(Clone, Copy)]
pub(super) struct Functions {
    pub get: Option<unsafe extern "C" fn(Comp, *mut *mut c_void) -> Raw>,
    pub set: Option<unsafe extern "C" fn(Comp, *mut c_void) -> Raw>,
    pub free: Option<unsafe extern "C" fn(Comp, *mut *mut c_void) -> Raw>,
    pub size: Option<unsafe extern "C" fn(Comp, *mut c_void, *mut usize) -> Raw>,
    pub serialize: Option<unsafe extern "C" fn(Comp, *mut c_void, *mut u8, usize) -> Raw>,
    pub deserialize: Option<unsafe extern "C" fn(Comp, *const u8, usize, *mut *mut c_void) -> Raw>,
}

/// The names of those functions in one FMI version, for the errors.
pub(super) struct Names {
    pub get: &'static str,
    pub set: &'static str,
    pub free: &'static str,
    pub size: &'static str,
    pub serialize: &'static str,
    pub deserialize: &'static str,
}

pub(super) const FMI2: Names = Names {
    get: "fmi2GetFMUstate",
    set: "fmi2SetFMUstate",
    free: "fmi2FreeFMUstate",
    size: "fmi2SerializedFMUstateSize",
    serialize: "fmi2SerializeFMUstate",
    deserialize: "fmi2DeSerializeFMUstate",
};

pub(super) const FMI3: Names = Names {
    get: "fmi3GetFMUState",
    set: "fmi3SetFMUState",
    free: "fmi3FreeFMUState",
    size: "fmi3SerializedFMUStateSize",
    serialize: "fmi3SerializeFMUState",
    deserialize: "fmi3DeserializeFMUState",
};

/// What an instance of either version lends to the sequence.
pub(super) trait Stateful {
    /// The live component (`fmi2Component`, `fmi3Instance`).
    fn component(&self) -> Comp;
    fn state_functions(&self) -> Functions;
    fn state_names(&self) -> &'static Names;
    /// The status `raw` of `call` as a result (Warning logged, as every call's).
    fn check_raw(&mut self, call: &'static str, raw: Raw) -> Result<(), FmiError>;
    /// The error for an optional function the FMU does not export.
    fn missing(&mut self, call: &'static str) -> FmiError;
}

/// `impl Stateful` for an importer's `Instance` (field `$comp` the component, `lib.functions`
/// its table, which names the six FMU-state functions alike in both versions, and `calls` its
/// [`Calls`](super::calls::Calls)), with the function names `$names` of its FMI version.
macro_rules! stateful {
    ($instance:ty, $comp:ident, $names:expr) => {
        impl $crate::importer::state::Stateful for $instance {
            fn component(&self) -> *mut std::ffi::c_void {
                self.$comp
            }

            fn state_functions(&self) -> $crate::importer::state::Functions {
                let f = &self.lib.functions;
                $crate::importer::state::Functions {
                    get: f.get_fmu_state,
                    set: f.set_fmu_state,
                    free: f.free_fmu_state,
                    size: f.serialized_fmu_state_size,
                    serialize: f.serialize_fmu_state,
                    deserialize: f.deserialize_fmu_state,
                }
            }

            fn state_names(&self) -> &'static $crate::importer::state::Names {
                &$names
            }

            fn check_raw(
                &mut self,
                call: &'static str,
                raw: std::ffi::c_int,
            ) -> Result<(), $crate::importer::FmiError> {
                self.calls.check(call, raw).map(|_| ())
            }

            fn missing(&mut self, call: &'static str) -> $crate::importer::FmiError {
                self.calls.error(call, $crate::importer::Failure::Missing)
            }
        }
    };
}
pub(super) use stateful;

/// `f`, or the error naming it.
fn present<S: Stateful + ?Sized, F>(
    s: &mut S,
    f: Option<F>,
    call: &'static str,
) -> Result<F, FmiError> {
    f.ok_or_else(|| s.missing(call))
}

/// The instance's state, serialized; the FMU's state is freed also when serializing failed.
pub(super) fn save<S: Stateful + ?Sized>(s: &mut S) -> Result<Vec<u8>, FmiError> {
    let (f, n) = (s.state_functions(), s.state_names());
    let get = present(s, f.get, n.get)?;
    let size = present(s, f.size, n.size)?;
    let serialize = present(s, f.serialize, n.serialize)?;
    let free = present(s, f.free, n.free)?;
    let c = s.component();
    let mut st: *mut c_void = std::ptr::null_mut();
    // SAFETY: c is live; st is a valid out pointer.
    let r = unsafe { get(c, &mut st) };
    s.check_raw(n.get, r)?;
    let mut len = 0usize;
    // SAFETY: st is the state the FMU just made; len is a valid out pointer.
    let r = unsafe { size(c, st, &mut len) };
    let bytes = s.check_raw(n.size, r).and_then(|()| {
        let mut bytes = vec![0u8; len];
        // SAFETY: bytes holds the `len` bytes the FMU asked for.
        let r = unsafe { serialize(c, st, bytes.as_mut_ptr(), len) };
        s.check_raw(n.serialize, r).map(|()| bytes)
    });
    // SAFETY: st is the FMU's state, freed once.
    let r = unsafe { free(c, &mut st) };
    let freed = s.check_raw(n.free, r);
    let bytes = bytes?;
    freed?;
    Ok(bytes)
}

/// Put back the state `bytes` ([`save`] on an instance of the same FMU).
pub(super) fn restore<S: Stateful + ?Sized>(s: &mut S, bytes: &[u8]) -> Result<(), FmiError> {
    let (f, n) = (s.state_functions(), s.state_names());
    let deserialize = present(s, f.deserialize, n.deserialize)?;
    let set = present(s, f.set, n.set)?;
    let free = present(s, f.free, n.free)?;
    let c = s.component();
    let mut st: *mut c_void = std::ptr::null_mut();
    // SAFETY: c is live; bytes is valid for its length; st is a valid out pointer.
    let r = unsafe { deserialize(c, bytes.as_ptr(), bytes.len(), &mut st) };
    s.check_raw(n.deserialize, r)?;
    // SAFETY: st is the state the FMU just made, set and then freed once.
    let r = unsafe { set(c, st) };
    let set = s.check_raw(n.set, r);
    let r = unsafe { free(c, &mut st) };
    let freed = s.check_raw(n.free, r);
    set?;
    freed
}
