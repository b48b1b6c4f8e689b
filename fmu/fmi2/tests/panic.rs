//! A model that panics: the ABI returns fmi2Fatal and the process lives on.

use fmi2::types::Status;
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
