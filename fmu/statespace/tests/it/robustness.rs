//! StateSpace under a hostile caller, through its C entry points: no step runs
//! unbounded work, a step below the resolution of t is refused by the layer and changes nothing, and FMU states holding invalid
//! parameters are errors, never a panic (fmi2Fatal).

use auv_numerics::hash::{fnv1a, FNV_OFFSET};
use auv_statespace::fmi2_exports::*;
use fmi2::types::{Component, FmuStatePtr, Status};
use std::ptr::null_mut;

/// A one-state system x' = a x + u (or x[k+1] = a x[k] + u[k]), y = x.
fn system(a: f64, mode: i32, ts: f64) -> Component {
    system_of(1, a, mode, ts)
}

/// The same with `nx` states (the others unconnected).
fn system_of(nx: i32, a: f64, mode: i32, ts: f64) -> Component {
    let c = C_ABI.instantiate("ss");
    for (name, k) in [("nx", nx), ("nu", 1), ("ny", 1), ("mode", mode)] {
        assert_eq!(C_ABI.set_integer(c, name, k), Status::Ok, "{name}");
    }
    for (name, x) in [("A[1,1]", a), ("B[1,1]", 1.0), ("C[1,1]", 1.0), ("Ts", ts)] {
        assert_eq!(C_ABI.set_real(c, name, x), Status::Ok, "{name}");
    }
    c
}

/// Initialized, with u = 1.
fn initialized(a: f64, mode: i32, ts: f64) -> Component {
    initialized_of(system(a, mode, ts))
}

fn initialized_of(c: Component) -> Component {
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    assert_eq!(C_ABI.set_real(c, "u[1]", 1.0), Status::Ok);
    c
}

#[test]
fn discrete_ts_1e_300_is_refused_at_initialization() {
    let c = system(0.5, 2, 1e-300);
    assert_eq!(C_ABI.initialize(c), Status::Error);
    C_ABI.free_instance(c);
}

#[test]
fn a_discrete_step_of_unbounded_work_is_refused_not_run() {
    let c = initialized(0.5, 2, 1e-3);
    // 10^6 samples in one step.
    assert_eq!(C_ABI.do_step(c, 0.0, 1e3), Status::Discard);
    assert_eq!(C_ABI.get_real(c, "x[1]"), 0.0, "nothing ran");
    C_ABI.free_instance(c);
    // 10^5 samples are within the limit.
    let c = initialized(0.5, 2, 1e-3);
    assert_eq!(C_ABI.do_step(c, 0.0, 100.0), Status::Ok);
    assert!(
        (C_ABI.get_real(c, "x[1]") - 2.0).abs() < 1e-12,
        "x → u/(1 - a)"
    );
    C_ABI.free_instance(c);
}

#[test]
fn continuous_steps_of_any_length_are_exact_or_refused() {
    // Stable: over 1e308 s the state reaches its equilibrium u/(-a) = 1.
    let c = initialized(-1.0, 1, 0.1);
    assert_eq!(C_ABI.do_step(c, 0.0, 1e308), Status::Ok);
    assert!((C_ABI.get_real(c, "x[1]") - 1.0).abs() < 1e-12);
    C_ABI.free_instance(c);
    // Unstable: e^1000 overflows; refused with the state as it was.
    let c = initialized(1.0, 1, 0.1);
    assert_eq!(C_ABI.do_step(c, 0.0, 1000.0), Status::Discard);
    assert_eq!(C_ABI.get_real(c, "x[1]"), 0.0);
    C_ABI.free_instance(c);
}

#[test]
fn a_step_below_the_resolution_of_t_is_refused_and_changes_nothing() {
    for mode in [1, 2] {
        let c = initialized(0.5, mode, 0.1);
        assert_eq!(C_ABI.do_step(c, 0.0, 0.1), Status::Ok);
        let x = C_ABI.get_real(c, "x[1]");
        assert_eq!(C_ABI.do_step(c, 0.1, 5e-324), Status::Error, "mode {mode}");
        assert_eq!(C_ABI.get_real(c, "x[1]"), x);
        assert_eq!(C_ABI.do_step(c, 0.1, 0.1), Status::Ok);
        C_ABI.free_instance(c);
    }
}

/// fmi2DeSerializeFMUstate then fmi2SetFMUstate: the first status that is not fmi2OK.
fn restore(c: Component, bytes: &[i8]) -> Status {
    unsafe {
        let mut s: FmuStatePtr = null_mut();
        let status = fmi2DeSerializeFMUstate(c, bytes.as_ptr(), bytes.len(), &mut s);
        if status != Status::Ok {
            assert!(s.is_null());
            return status;
        }
        let status = fmi2SetFMUstate(c, s);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), Status::Ok);
        status
    }
}

#[test]
fn nx_13_is_refused_by_the_table_and_the_instance_goes_on() {
    // The table refuses nx = 13 when set; a state holding it can only come from patched
    // bytes (the next test).
    let c = C_ABI.instantiate("ss");
    assert_eq!(C_ABI.set_integer(c, "nx", 13), Status::Error);
    C_ABI.free_instance(c);
    let d = initialized(0.5, 1, 0.1);
    let bytes = C_ABI.serialize(d);
    assert_eq!(restore(d, &bytes), Status::Ok);
    assert_eq!(C_ABI.do_step(d, 0.0, 0.1), Status::Ok);
    C_ABI.free_instance(d);
}

/// FNV-1a 64 of everything before the trailing checksum, written there: bytes that were
/// patched pass the integrity check, so only the model's own validation can refuse them.
fn reseal(bytes: &mut [i8]) {
    let n = bytes.len() - 8;
    let unsigned: Vec<u8> = bytes[..n].iter().map(|&b| b as u8).collect();
    let sum = fnv1a(&unsigned, FNV_OFFSET);
    for (slot, b) in bytes[n..].iter_mut().zip(sum.to_le_bytes()) {
        *slot = b as i8;
    }
}

#[test]
fn a_state_after_initialization_patched_to_nx_13_is_refused() {
    // Two initialized states that differ only in nx (1 and 2) locate its bytes.
    let a = initialized(0.5, 1, 0.1);
    let b = initialized_of(system_of(2, 0.5, 1, 0.1));
    let (mut bytes, other) = (C_ABI.serialize(a), C_ABI.serialize(b));
    assert_eq!(bytes.len(), other.len());
    let n = bytes.len() - 8;
    let at: Vec<usize> = (0..n).filter(|&i| bytes[i] != other[i]).collect();
    assert_eq!(at.len(), 1, "nx differs in one byte: {at:?}");
    bytes[at[0]] = 13;
    reseal(&mut bytes);
    assert_eq!(restore(a, &bytes), Status::Error);
    // The instance that refused it goes on.
    assert_eq!(C_ABI.do_step(a, 0.0, 0.1), Status::Ok);
    C_ABI.free_instance(a);
    C_ABI.free_instance(b);
}
