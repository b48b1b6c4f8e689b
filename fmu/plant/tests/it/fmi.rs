//! AuvPlant through its C entry points, as an importer calls it.

use auv_plant::fmi2_exports::*;
use auv_plant::{variables::VARIABLES, AuvPlant};
use fmi2::types::{CallbackFunctions, Component, FmuStatePtr, Status};
use fmi2::vr;
use std::ffi::CString;
use std::ptr::{null, null_mut};

fn vref(name: &str) -> u32 {
    vr(VARIABLES, name)
}

/// A fresh instance without a logger.
fn instantiate() -> Component {
    C_ABI.instantiate("plant")
}

/// A fresh instance, `settings` set, initialized at t = 0 without a stop time; panics unless
/// every call returns fmi2OK.
fn initialized(settings: &[(&str, f64)]) -> Component {
    C_ABI.initialized("plant", settings)
}

fn set(c: Component, name: &str, x: f64) -> Status {
    C_ABI.set_real(c, name, x)
}

fn get(c: Component, name: &str) -> f64 {
    C_ABI.get_real(c, name)
}

fn all_reals(c: Component) -> Vec<f64> {
    let vrs: Vec<u32> = (0..VARIABLES.len() as u32)
        .filter(|&i| VARIABLES[i as usize].kind == fmi2::variables::Kind::Real)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(
        unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
        Status::Ok
    );
    out
}

fn initialize(c: Component, stop: Option<f64>) {
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0)),
            Status::Ok
        );
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
    }
}

/// A dive and turn: stern plane and rudder steps at t = 1 s.
fn run(c: Component, steps: usize) -> Vec<Vec<f64>> {
    let h = 0.05;
    let mut rows = Vec::new();
    for k in 0..steps {
        if k == 20 {
            assert_eq!(set(c, "delta_s_cmd", 0.1), Status::Ok);
            assert_eq!(set(c, "delta_r_cmd", -0.2), Status::Ok);
        }
        assert_eq!(
            unsafe { fmi2DoStep(c, k as f64 * h, h, 1) },
            Status::Ok,
            "step {k}"
        );
        rows.push(all_reals(c));
    }
    rows
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
}

fn drive(state: State) -> Component {
    let c = instantiate();
    unsafe {
        if state == State::Instantiated {
            return c;
        }
        if state == State::StepFailed {
            // Start near the Euler limit and pitch up: the step is discarded.
            assert_eq!(set(c, "theta_start", 1.47), Status::Ok);
            assert_eq!(set(c, "delta_s_cmd", -0.3), Status::Ok);
        }
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        if state == State::Init {
            return c;
        }
        fmi2ExitInitializationMode(c);
        match state {
            State::StepFailed => {
                assert_eq!(fmi2DoStep(c, 0.0, 10.0, 1), Status::Discard);
                let mut t = 0.0;
                assert_eq!(fmi2GetRealStatus(c, 2, &mut t), Status::Ok);
                assert!(t > 0.0 && t < 10.0, "last successful time {t}");
                assert!(get(c, "theta") < 85f64.to_radians());
            }
            State::Terminated => assert_eq!(fmi2Terminate(c), Status::Ok),
            _ => {}
        }
    }
    c
}

type Call = fn(Component) -> Status;

/// Every state-dependent function, with the states in which the standard allows it.
fn calls_and_their_states() -> Vec<(&'static str, Call, Vec<State>)> {
    use State::*;
    vec![
        (
            "SetupExperiment",
            |c| unsafe { fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) },
            vec![Instantiated],
        ),
        (
            "EnterInitializationMode",
            |c| unsafe { fmi2EnterInitializationMode(c) },
            vec![Instantiated],
        ),
        (
            "ExitInitializationMode",
            |c| unsafe { fmi2ExitInitializationMode(c) },
            vec![Init],
        ),
        (
            "Terminate",
            |c| unsafe { fmi2Terminate(c) },
            vec![StepComplete, StepFailed],
        ),
        (
            "DoStep",
            |c| unsafe { fmi2DoStep(c, 0.0, 0.01, 1) },
            vec![StepComplete],
        ),
        (
            "GetReal",
            |c| unsafe { fmi2GetReal(c, &0, 1, &mut 0.0) },
            vec![Init, StepComplete, StepFailed, Terminated],
        ),
        (
            "SetReal",
            |c| unsafe { fmi2SetReal(c, &0, 1, &0.0) },
            vec![Instantiated, Init, StepComplete],
        ),
        (
            "SetRealParameter",
            |c| unsafe { fmi2SetReal(c, &vref("rho"), 1, &1000.0) },
            vec![Instantiated, Init],
        ),
        (
            "GetDirectionalDerivative",
            |c| unsafe {
                fmi2GetDirectionalDerivative(
                    c,
                    &vref("der(w)"),
                    1,
                    &vref("delta_s"),
                    1,
                    &1.0,
                    &mut 0.0,
                )
            },
            vec![Init, StepComplete, StepFailed, Terminated],
        ),
        (
            "GetRealStatus",
            |c| unsafe { fmi2GetRealStatus(c, 2, &mut 0.0) },
            vec![StepComplete, StepFailed, Terminated],
        ),
        (
            "GetBooleanStatus",
            |c| unsafe { fmi2GetBooleanStatus(c, 3, &mut 0) },
            vec![StepComplete, StepFailed, Terminated],
        ),
        (
            "CancelStep",
            |c| unsafe { fmi2CancelStep(c) },
            vec![StepComplete, StepFailed],
        ),
        (
            "SetRealInputDerivatives",
            |c| unsafe { fmi2SetRealInputDerivatives(c, &0, 1, &1, &0.0) },
            vec![Instantiated, Init, StepComplete],
        ),
        (
            "GetRealOutputDerivatives",
            |c| unsafe { fmi2GetRealOutputDerivatives(c, &0, 1, &1, &mut 0.0) },
            vec![StepComplete, StepFailed, Terminated],
        ),
        (
            "GetStatus",
            |c| unsafe { fmi2GetStatus(c, 0, &mut Status::Ok) },
            vec![StepComplete, StepFailed, Terminated],
        ),
        (
            "GetIntegerStatus",
            |c| unsafe { fmi2GetIntegerStatus(c, 1, &mut 0) },
            vec![StepComplete, StepFailed, Terminated],
        ),
        (
            "GetStringStatus",
            |c| unsafe { fmi2GetStringStatus(c, 1, &mut null()) },
            vec![StepComplete, StepFailed, Terminated],
        ),
    ]
}

/// Each function, called where the standard forbids it, returns fmi2Error
/// and leaves the instance usable.
#[test]
fn every_function_in_every_wrong_state_is_an_error() {
    use State::*;
    let calls = calls_and_their_states();
    for state in [Instantiated, Init, StepComplete, StepFailed, Terminated] {
        for (name, call, allowed) in &calls {
            let c = drive(state);
            let status = call(c);
            if allowed.contains(&state) {
                assert_ne!(status, Status::Fatal, "{name} in {state:?}");
            } else {
                assert_eq!(status, Status::Error, "{name} in {state:?} must be refused");
                // Refused calls change nothing: the legal next call still works.
                if state == StepComplete {
                    assert_eq!(
                        unsafe { fmi2DoStep(c, 0.0, 0.01, 1) },
                        Status::Ok,
                        "after {name}"
                    );
                }
            }
            unsafe { fmi2FreeInstance(c) };
        }
    }
}

#[test]
fn bad_references_arrays_and_values_are_errors() {
    let c = initialized(&[]);
    unsafe {
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &9999, 1, &mut x), Status::Error);
        assert_eq!(fmi2GetReal(c, null(), 1, &mut x), Status::Error);
        assert_eq!(fmi2GetReal(c, &0, 1, null_mut()), Status::Error);
        assert_eq!(fmi2SetReal(c, null(), 2, &x), Status::Error);
        // Wrong type for the reference: crossflow is an Integer.
        assert_eq!(fmi2GetReal(c, &vref("crossflow"), 1, &mut x), Status::Error);
        assert_eq!(fmi2GetReal(null_mut(), &0, 1, &mut x), Status::Error);
        assert_eq!(
            fmi2GetReal(c, null(), 0, null_mut()),
            Status::Ok,
            "empty request"
        );
        // Outputs and fixed parameters cannot be set between steps.
        assert_eq!(set(c, "z", 3.0), Status::Error);
        assert_eq!(set(c, "rho", 1000.0), Status::Error);
        assert_eq!(set(c, "delta_s_cmd", f64::NAN), Status::Error);
        assert_eq!(set(c, "delta_s_cmd", f64::INFINITY), Status::Error);
        assert_eq!(
            set(c, "current_speed", -1.0),
            Status::Warning,
            "clamped to min"
        );
        // DoStep checks: communication point, step size.
        assert_eq!(fmi2DoStep(c, 0.5, 0.01, 1), Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, 0.0, 1), Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, -0.01, 1), Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), Status::Ok);
        fmi2FreeInstance(c);
        // A stale GUID is refused at instantiation.
        let f = CallbackFunctions::none();
        let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let name = CString::new("p").unwrap();
        assert!(fmi2Instantiate(name.as_ptr(), 1, bad.as_ptr(), null(), &f, 0, 0).is_null());
        assert!(
            fmi2Instantiate(name.as_ptr(), 2, C_ABI.guid().as_ptr(), null(), &f, 0, 0).is_null(),
            "an fmuType that is neither"
        );
        let me = fmi2Instantiate(name.as_ptr(), 0, C_ABI.guid().as_ptr(), null(), &f, 0, 0);
        assert!(!me.is_null(), "AuvPlant has Model Exchange");
        assert_eq!(
            fmi2DoStep(me, 0.0, 0.01, 1),
            Status::Error,
            "no steps in Model Exchange"
        );
        fmi2FreeInstance(me);
    }
}

#[test]
fn errors_name_the_variable_and_the_call() {
    use fmi2::instance::Instance;
    use fmi2::variables::{Kind, Value};
    let mut inst = Instance::<AuvPlant>::new(
        fmi2::Logger::new(None, null_mut(), "p", false),
        1,
        C_ABI.guid().to_str().unwrap(),
    )
    .unwrap();
    let e = inst
        .set(
            "fmi2SetReal",
            Kind::Real,
            &[vref("delta_s_cmd")],
            &[Value::Real(f64::NAN)],
        )
        .unwrap_err();
    assert!(
        e.message.contains("delta_s_cmd") && e.message.contains("fmi2SetReal"),
        "{}",
        e.message
    );
    let e = inst
        .set(
            "fmi2SetReal",
            Kind::Real,
            &[vref("internal_step")],
            &[Value::Real(-1.0)],
        )
        .unwrap_err();
    assert!(
        e.message.contains("internal_step") && e.message.contains("outside [0.000001"),
        "{}",
        e.message
    );
    let e = inst.do_step(0.0, 0.1).unwrap_err();
    assert!(e.message.contains("Illegal call sequence"), "{}", e.message);
}

#[test]
fn stop_time_is_enforced() {
    let c = instantiate();
    initialize(c, Some(0.1));
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.05, 1), Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.05, 0.05, 1), Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.1, 0.05, 1), Status::Error);
        fmi2FreeInstance(c);
    }
}

#[test]
fn reset_reproduces_the_first_run_bit_for_bit() {
    let c = initialized(&[("z_start", 5.0), ("depth_noise", 0.01)]);
    let first = run(c, 60);
    unsafe { assert_eq!(fmi2Reset(c), Status::Ok) };
    assert_eq!(get_after_reset_start(c), 0.0, "reset restores start values");
    set(c, "z_start", 5.0);
    set(c, "depth_noise", 0.01);
    initialize(c, None);
    assert_eq!(bits(&first), bits(&run(c, 60)));
    unsafe { fmi2FreeInstance(c) };
}

fn get_after_reset_start(c: Component) -> f64 {
    // z_start is readable once initialization has begun.
    unsafe { fmi2EnterInitializationMode(c) };
    let z = get(c, "z_start");
    unsafe { fmi2Reset(c) };
    z
}

#[test]
fn get_set_and_serialized_state_reproduce_the_run() {
    let c = initialized(&[("pitch_noise", 0.01)]);
    run(c, 10);
    unsafe {
        let mut s: FmuStatePtr = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), Status::Ok);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), Status::Ok);
        let mut bytes = vec![0i8; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size),
            Status::Ok
        );
        assert_eq!(
            fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size - 1),
            Status::Error
        );
        let step = |c: Component| {
            let mut rows = Vec::new();
            for k in 10..40 {
                assert_eq!(fmi2DoStep(c, k as f64 * 0.05, 0.05, 1), Status::Ok);
                rows.push(all_reals(c));
            }
            bits(&rows)
        };
        // fmi2DeSerializeFMUstate of the first `n` bytes of `b` into `c`: status, new state.
        let deserialize = |c: Component, b: &[i8], n: usize| {
            let mut s: FmuStatePtr = null_mut();
            (fmi2DeSerializeFMUstate(c, b.as_ptr(), n, &mut s), s)
        };
        let first = step(c);
        assert_eq!(fmi2SetFMUstate(c, s), Status::Ok);
        assert_eq!(step(c), first, "set state");
        let (status, mut s2) = deserialize(c, &bytes, size);
        assert_eq!(status, Status::Ok);
        assert_eq!(fmi2SetFMUstate(c, s2), Status::Ok);
        assert_eq!(step(c), first, "deserialized state");
        // Another instance can take the state through its bytes (not its
        // pointer: an FMU state belongs to the instance that made it).
        let d = instantiate();
        assert_eq!(fmi2SetFMUstate(d, s2), Status::Error, "a foreign pointer");
        let (status, s4) = deserialize(d, &bytes, size);
        assert_eq!(status, Status::Ok);
        assert_eq!(fmi2SetFMUstate(d, s4), Status::Ok);
        assert_eq!(step(d), first, "state moved to another instance");
        // Truncated or corrupted bytes are rejected, never read out of bounds, and no state is
        // handed out for them.
        let refused = (Status::Error, null_mut());
        for cut in [0, 1, 8, size / 2, size - 1] {
            assert_eq!(deserialize(c, &bytes, cut), refused, "cut {cut}");
        }
        for i in (0..size).step_by(7) {
            let mut bad = bytes.clone();
            bad[i] ^= 0x10;
            assert_eq!(deserialize(c, &bad, size), refused, "flip {i}");
        }
        assert_eq!(fmi2FreeFMUstate(c, &mut s), Status::Ok);
        assert!(s.is_null());
        assert_eq!(fmi2FreeFMUstate(c, &mut s2), Status::Ok);
        fmi2FreeInstance(c);
        fmi2FreeInstance(d);
    }
}

#[test]
fn eight_threads_agree_with_one() {
    let single = {
        let c = initialized(&[("heading_noise", 0.02)]);
        let r = bits(&run(c, 100));
        unsafe { fmi2FreeInstance(c) };
        r
    };
    let handles: Vec<_> = (0..8)
        .map(|_| {
            std::thread::spawn(|| {
                let c = initialized(&[("heading_noise", 0.02)]);
                let r = bits(&run(c, 100));
                unsafe { fmi2FreeInstance(c) };
                r
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), single);
    }
}

#[test]
fn directional_derivatives_agree_with_central_differences() {
    // n_cmd away from the 1500 rpm stop, where the derivative has a kink.
    let c = initialized(&[("delta_s_cmd", 0.1), ("n_cmd", 1200.0)]);
    run(c, 30);
    let plant =
        npsauv::Plant::new(npsauv::Vehicle::nps_auv_ii(), npsauv::Actuators::default()).unwrap();
    let x: [f64; 17] = std::array::from_fn(|i| get(c, VARIABLES[vref("u") as usize + i].name));
    let cmd = [
        get(c, "delta_r_cmd"),
        get(c, "delta_s_cmd"),
        0.0,
        0.0,
        get(c, "n_cmd"),
    ];
    let unknowns: Vec<u32> = (0..17).map(|i| vref("der(u)") + i).collect();
    for k in 0..17 {
        let known = vref("u") + k;
        let mut out = vec![0.0; 17];
        let st = unsafe {
            fmi2GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                17,
                &known,
                1,
                &1.0,
                out.as_mut_ptr(),
            )
        };
        assert_eq!(st, Status::Ok);
        let h = if k == 16 { 1e-2 } else { 1e-6 };
        let (mut xp, mut xm) = (x, x);
        xp[k as usize] += h;
        xm[k as usize] -= h;
        let fp = plant.derivatives(&xp, &npsauv::Inputs::commands(cmd));
        let fm = plant.derivatives(&xm, &npsauv::Inputs::commands(cmd));
        for i in 0..17 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            assert!(
                (out[i] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                "d der({i}) / d x{k}: {} vs {fd}",
                out[i]
            );
        }
    }
    // Inputs are knowns too; states are unknowns of themselves.
    let mut d = 0.0;
    let st = unsafe {
        fmi2GetDirectionalDerivative(
            c,
            &vref("der(delta_s)"),
            1,
            &vref("delta_s_cmd"),
            1,
            &1.0,
            &mut d,
        )
    };
    assert_eq!(st, Status::Ok);
    assert!((d - 10.0).abs() < 1e-12, "1/T = {d}");
    // A parameter is not a known.
    let st = unsafe {
        fmi2GetDirectionalDerivative(c, &vref("der(w)"), 1, &vref("rho"), 1, &1.0, &mut d)
    };
    assert_eq!(st, Status::Error);
    unsafe { fmi2FreeInstance(c) };
}

/// canHandleVariableCommunicationStepSize: any sequence of step sizes, each
/// sub-stepped at internal_step; the expected communication point follows.
#[test]
fn variable_communication_steps_are_accepted_and_timed() {
    let c = initialized(&[]);
    let mut t = 0.0;
    unsafe {
        for &(h, n) in &[(0.01, 10), (0.05, 4), (0.013, 3), (0.5, 2)] {
            for _ in 0..n {
                assert_eq!(fmi2DoStep(c, t, h, 1), Status::Ok, "h = {h} at t = {t}");
                t += h;
            }
        }
        let mut last = 0.0;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut last), Status::Ok);
        assert!((last - t).abs() < 1e-12, "{last} vs {t}");
        // The point after a run of equal steps is exact: start + n·h.
        assert_eq!(
            fmi2DoStep(c, t + 0.01, 0.01, 1),
            Status::Error,
            "skipping ahead is refused"
        );
        fmi2FreeInstance(c);
    }
}

/// A derivative read after an input changed between steps reflects the new input.
#[test]
fn derivatives_follow_inputs_set_between_steps() {
    let c = initialized(&[]);
    assert_eq!(get(c, "der(delta_s)"), 0.0);
    assert_eq!(set(c, "delta_s_cmd", 0.1), Status::Ok);
    assert!(
        (get(c, "der(delta_s)") - 1.0).abs() < 1e-12,
        "(0.1 - 0) / 0.1 s"
    );
    assert_eq!(get(c, "delta_s"), 0.0, "the state itself does not jump");
    unsafe { fmi2FreeInstance(c) };
}

/// After a step (no input set since) the derivative outputs are f at the new states: the step
/// leaves them to the read, which must compute them, not hand out the ones from before it.
#[test]
fn derivatives_read_after_a_step_are_those_of_the_new_state() {
    let c = initialized(&[]);
    assert_eq!(set(c, "delta_s_cmd", 0.1), Status::Ok);
    for k in 0..3 {
        assert_eq!(
            unsafe { fmi2DoStep(c, k as f64 * 0.01, 0.01, 1) },
            Status::Ok
        );
        // δs lags towards its command: der(δs) = (0.1 − δs) / 0.1 s at the state now.
        let expected = (0.1 - get(c, "delta_s")) / 0.1;
        let d = get(c, "der(delta_s)");
        assert!((d - expected).abs() < 1e-12, "step {k}: {d} vs {expected}");
    }
    unsafe { fmi2FreeInstance(c) };
}
