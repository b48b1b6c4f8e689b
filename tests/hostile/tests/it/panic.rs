//! A model that panics: the ABI returns fmi2Fatal and the process lives on.

use fmi2::types::{Component, FmuStatePtr, Status};
use fmi2::{Experiment, Logger, Model, ModelInfo, Step, Store, Variable};

#[derive(Clone)]
struct Fragile;

impl Model for Fragile {
    const INFO: ModelInfo = ModelInfo::new(
        "Fragile",
        "panics when its input exceeds 1",
        Experiment::new(0.0, 1.0, 0.1),
    );
    const VARIABLES: &'static [Variable] = &[Variable::input("a", 0.0), Variable::state("y")];
    const STATE_VERSION: u32 = 1;
    fn new(_: &Store) -> Self {
        Fragile
    }
    fn initialize(&mut self, _: &mut Store, _: &Logger) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, store: &mut Store, _t: f64, h: f64, _: &Logger) -> Result<Step, String> {
        let a = store.real(0);
        assert!(a <= 1.0, "input too large");
        store.set_real(1, store.real(1) + a * h);
        Ok(Step::Done)
    }
}

fmi2::export_fmu!(Fragile);
use fmi2_exports::*;

#[test]
fn a_panic_becomes_fmi2_fatal() {
    let c = C_ABI.instantiate("f");
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), Status::Ok);
        assert_eq!(fmi2SetReal(c, &0, 1, &2.0), Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, 1), Status::Fatal);
        // Fatal is final: everything but freeing is refused.
        let mut y = 0.0;
        assert_eq!(fmi2GetReal(c, &1, 1, &mut y), Status::Error);
        assert_eq!(fmi2Reset(c), Status::Error);
        fmi2FreeInstance(c);
    }
}

/// Never written by any FMU: what an importer's uninitialized slot may hold.
const GARBAGE: usize = 0xdead_beef_0bad_f00d;

/// After fmi2Fatal (and in general after a failed call) every entry point
/// returns a status without following the pointers it is given: null,
/// never-written slots, a state pointer from a failed call, the component
/// itself as a state; out-parameters stay as they were (the size of a failed
/// fmi2SerializedFMUstateSize is 0).
#[test]
fn after_fatal_every_entry_point_answers_without_touching_bad_pointers() {
    let c = C_ABI.instantiate("f");
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    let mut live: FmuStatePtr = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(c, &mut live), Status::Ok);
        assert_eq!(fmi2SetReal(c, &0, 1, &2.0), Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), Status::Fatal);
        let mut y = 7.0;
        assert_eq!(fmi2GetReal(c, &1, 1, &mut y), Status::Error);
        assert_eq!(y, 7.0, "a failed get writes nothing");
        let garbage = GARBAGE as FmuStatePtr;
        for state in [std::ptr::null_mut(), garbage, live, c] {
            let mut size = GARBAGE;
            assert_eq!(
                fmi2SerializedFMUstateSize(c, state, &mut size),
                Status::Error
            );
            assert_eq!(size, 0, "a failed size call writes 0");
            assert_eq!(
                fmi2SerializedFMUstateSize(c, state, std::ptr::null_mut()),
                Status::Error
            );
            let mut buf = [0u8; 8];
            let n = buf.len();
            assert_eq!(
                fmi2SerializeFMUstate(c, state, buf.as_mut_ptr().cast(), n),
                Status::Error
            );
            assert_eq!(buf, [0; 8]);
            assert_eq!(fmi2SetFMUstate(c, state), Status::Error);
            let mut slot = state;
            assert_eq!(fmi2FreeFMUstate(c, &mut slot), Status::Error);
            assert_eq!(slot, state, "a failed free leaves the slot");
            assert_eq!(fmi2GetFMUstate(c, &mut slot), Status::Error);
            assert_eq!(slot, state, "a failed get leaves the slot");
            let bytes = [0u8; 4];
            assert_eq!(
                fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut slot),
                Status::Error
            );
            assert_eq!(slot, state, "a failed deserialize leaves the slot");
        }
        assert_eq!(fmi2GetFMUstate(c, std::ptr::null_mut()), Status::Error);
        assert_eq!(fmi2FreeFMUstate(c, std::ptr::null_mut()), Status::Error);
        let mut status = Status::Pending;
        assert_eq!(fmi2GetStatus(c, 0, &mut status), Status::Error);
        assert_eq!(status, Status::Pending);
        let mut s: *const std::ffi::c_char = std::ptr::null();
        assert_eq!(fmi2GetString(c, &0, 1, &mut s), Status::Error);
        assert!(s.is_null());
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, 1), Status::Error);
        assert_eq!(fmi2Terminate(c), Status::Error);
        assert_eq!(fmi2Reset(c), Status::Error);
        fmi2FreeInstance(c);
    }
}

/// A component that is not a live instance of this model (a state pointer,
/// an instance already freed) is refused, and freeing it again does nothing.
#[test]
fn components_that_are_not_live_instances_are_refused() {
    let c = C_ABI.instantiate("f");
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    let mut state: FmuStatePtr = std::ptr::null_mut();
    let word = GARBAGE as u64;
    let not_an_instance = &word as *const u64 as Component;
    unsafe {
        assert_eq!(fmi2GetFMUstate(c, &mut state), Status::Ok);
        assert_eq!(fmi2DoStep(state, 0.0, 0.1, 1), Status::Error);
        assert_eq!(fmi2DoStep(not_an_instance, 0.0, 0.1, 1), Status::Error);
        fmi2FreeInstance(not_an_instance);
        assert_eq!(
            word, GARBAGE as u64,
            "freeing a non-instance touches nothing"
        );
        assert_eq!(
            fmi2DoStep((c as *mut u8).wrapping_add(1).cast(), 0.0, 0.1, 1),
            Status::Error,
            "a misaligned component"
        );
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), Status::Ok);
        fmi2FreeInstance(c);
    }
}
