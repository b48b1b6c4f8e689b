//! The FMI 3.0 entry points on a small probe model, called as an importer calls them: the
//! typed families and `nValues`, `time`, Enumerations as Int64, one-byte Booleans,
//! `fmi3DoStep`'s out-arguments, Model Exchange's event handling, functions the FMU does not
//! have, and instances on many threads.

use fmi2::types::Status;
use fmi2::{vr, Choice, Choices, Experiment, Logger, Model, ModelInfo, Step, Store, Variable as V};
use fmi3::types::{Boolean, FmiString, Instance3, InstanceEnvironment};
use std::ffi::{c_char, c_int, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

/// `x' = -k x + u`, stepped exactly; `mode` 2 doubles the output; a time event every
/// `period`, at which `events` counts up.
#[derive(Clone)]
struct Probe {
    next_event: Option<f64>,
}

const MODES: Choices = Choices {
    name: "Mode",
    items: &[
        Choice::new(1, "single", "y = x"),
        Choice::new(2, "double", "y = 2 x"),
    ],
};

const VARIABLES: &[V] = &[
    V::input("u", 0.0),
    V::parameter("k", 1.0).positive(),
    V::parameter_integer("mode", 1)
        .one_of(&[1, 2])
        .choices(&MODES),
    V::parameter_boolean("flag", false),
    V::parameter("period", 0.5).positive(),
    V::state("x"),
    V::output("y", &["x"]),
    V::output("events", &[]),
    V::derivative("der(x)", "x"),
];
const U: u32 = vr(VARIABLES, "u");
const K: u32 = vr(VARIABLES, "k");
const MODE: u32 = vr(VARIABLES, "mode");
const FLAG: u32 = vr(VARIABLES, "flag");
const X: u32 = vr(VARIABLES, "x");
const Y: u32 = vr(VARIABLES, "y");
const EVENTS: u32 = vr(VARIABLES, "events");
const DER_X: u32 = vr(VARIABLES, "der(x)");
const TIME: u32 = VARIABLES.len() as u32;

fn outputs(store: &mut Store) {
    let gain = if store.integer(MODE) == 2 { 2.0 } else { 1.0 };
    store.set_real(Y, gain * store.real(X));
    store.set_real(DER_X, -store.real(K) * store.real(X) + store.real(U));
}

impl Model for Probe {
    const INFO: ModelInfo =
        ModelInfo::new("Probe3", "x' = -k x + u", Experiment::new(0.0, 1.0, 0.1))
            .with_model_exchange();
    const VARIABLES: &'static [V] = VARIABLES;
    const STATE_VERSION: u32 = 1;
    fn new(_: &Store) -> Self {
        Probe { next_event: None }
    }
    fn initialize(&mut self, store: &mut Store, _: &Logger) -> Result<(), String> {
        store.set_real(X, 1.0);
        store.set_real(EVENTS, 0.0);
        self.next_event = None;
        outputs(store);
        Ok(())
    }
    fn do_step(&mut self, s: &mut Store, _: f64, h: f64, _: &Logger) -> Result<Step, String> {
        let (k, u) = (s.real(K), s.real(U));
        let x = u / k + (s.real(X) - u / k) * (-k * h).exp();
        s.set_real(X, x);
        outputs(s);
        Ok(Step::Done)
    }
    fn refresh(&mut self, store: &mut Store) {
        outputs(store);
    }
    fn states_set(&mut self, store: &mut Store) {
        outputs(store);
    }
    fn time_event(&mut self, store: &mut Store, t: f64) -> Option<f64> {
        let period = store.real(vr(VARIABLES, "period"));
        let next = self.next_event.get_or_insert(t + period);
        if t >= *next - 1e-12 {
            store.set_real(EVENTS, store.real(EVENTS) + 1.0);
            *next += period;
        }
        Some(*next)
    }
}

fmi2::export_fmu!(Probe);
fmi3::export_fmu!(Probe);
use fmi3_exports::*;

/// The log lines an instance wrote, through the environment pointer (no global state).
#[derive(Default)]
struct Log(Mutex<Vec<String>>);

unsafe extern "C" fn log_message(
    env: InstanceEnvironment,
    status: c_int,
    cat: FmiString,
    msg: FmiString,
) {
    // SAFETY: the environment is the `Log` the test passed; the strings are valid C strings.
    unsafe {
        let log = &*(env as *const Log);
        let text = format!(
            "{status} {}: {}",
            CStr::from_ptr(cat).to_string_lossy(),
            CStr::from_ptr(msg).to_string_lossy()
        );
        log.0.lock().unwrap().push(text);
    }
}

impl Log {
    fn last(&self) -> String {
        self.0.lock().unwrap().last().cloned().unwrap_or_default()
    }
}

fn token() -> CString {
    CString::new(fmi3::description::instantiation_token(
        &Probe::INFO,
        VARIABLES,
    ))
    .unwrap()
}

/// fmi3InstantiateCoSimulation, with or without `eventModeUsed`.
unsafe fn instantiate_co_simulation(log: &Log, event_mode_used: bool) -> Instance3 {
    let name = CString::new("probe").unwrap();
    let env = log as *const Log as InstanceEnvironment;
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token().as_ptr(),
            null(),
            0,
            0,
            event_mode_used as Boolean,
            0,
            null(),
            0,
            env,
            Some(log_message),
            None,
        )
    }
}

unsafe fn co_simulation(log: &Log) -> Instance3 {
    let c = unsafe { instantiate_co_simulation(log, false) };
    assert!(!c.is_null(), "{}", log.last());
    c
}

unsafe fn model_exchange(log: &Log) -> Instance3 {
    let name = CString::new("probe").unwrap();
    let env = log as *const Log as InstanceEnvironment;
    let c = unsafe {
        fmi3InstantiateModelExchange(
            name.as_ptr(),
            token().as_ptr(),
            null(),
            0,
            0,
            env,
            Some(log_message),
        )
    };
    assert!(!c.is_null(), "{}", log.last());
    c
}

/// Run `test` on a fresh instance made by `make` (`co_simulation` or `model_exchange`) that
/// logs into a log of its own, then free the instance.
fn with_instance(make: unsafe fn(&Log) -> Instance3, test: impl FnOnce(Instance3, &Log)) {
    let log = Log::default();
    // SAFETY: `make` instantiates through the probe's own entry points; the instance is freed
    // once, after the test.
    unsafe {
        let c = make(&log);
        test(c, &log);
        fmi3FreeInstance(c);
    }
}

unsafe fn get(c: Instance3, vrs: &[u32]) -> (Status, Vec<f64>) {
    let mut out = vec![f64::NAN; vrs.len()];
    let s = unsafe { fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len()) };
    (s, out)
}

#[test]
fn co_simulation_steps_with_typed_access_and_time() {
    with_instance(co_simulation, |c, log| unsafe {
        // Enumerations move as Int64, other Integers as Int32; a mismatch is an error.
        assert_eq!(fmi3SetInt64(c, &MODE, 1, &2, 1), Status::Ok);
        assert_eq!(fmi3SetInt32(c, &MODE, 1, &2, 1), Status::Error);
        assert!(
            log.last().contains("is an Enumeration, not an Int32"),
            "{}",
            log.last()
        );
        assert_eq!(fmi3SetInt64(c, &MODE, 1, &(1 << 40), 1), Status::Error);
        assert_eq!(
            fmi3SetInt64(c, &MODE, 1, &3, 1),
            Status::Error,
            "outside one_of"
        );
        // Any nonzero byte is true.
        assert_eq!(fmi3SetBoolean(c, &FLAG, 1, &2, 1), Status::Ok);
        // nValues must count the scalars.
        assert_eq!(fmi3SetFloat64(c, &U, 1, &1.0, 2), Status::Error);
        assert!(log.last().contains("nValues"), "{}", log.last());
        assert_eq!(fmi3SetFloat64(c, &U, 1, &1.0, 1), Status::Ok);
        assert_eq!(fmi3SetFloat64(c, &TIME, 1, &1.0, 1), Status::Error);
        assert_eq!(
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 1.0),
            Status::Ok
        );
        assert_eq!(fmi3ExitInitializationMode(c), Status::Ok);
        let (mut ehn, mut term, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        assert_eq!(
            fmi3DoStep(c, 0.0, 0.1, 1, &mut ehn, &mut term, &mut early, &mut last),
            Status::Ok
        );
        assert_eq!((ehn, term, early, last), (0, 0, 0, 0.1));
        let (s, v) = get(c, &[TIME, Y, X]);
        assert_eq!(s, Status::Ok);
        let x = 1.0 + (1.0 - 1.0) * (-0.1f64).exp();
        assert_eq!(v, [0.1, 2.0 * x, x]);
        let mut b: Boolean = 9;
        assert_eq!(fmi3GetBoolean(c, &FLAG, 1, &mut b, 1), Status::Ok);
        assert_eq!(b, 1);
        let mut m = 0i64;
        assert_eq!(fmi3GetInt64(c, &MODE, 1, &mut m, 1), Status::Ok);
        assert_eq!(m, 2);
        // A step past the stop time is refused; the out-arguments stay as they were.
        last = -1.0;
        assert_eq!(
            fmi3DoStep(c, 0.1, 5.0, 1, &mut ehn, &mut term, &mut early, &mut last),
            Status::Error
        );
        assert_eq!(last, -1.0);
        // No such variables of these types: an empty call is fine, any reference an error.
        let mut f = 0f32;
        assert_eq!(fmi3GetFloat32(c, null(), 0, &mut f, 0), Status::Ok);
        assert_eq!(fmi3GetFloat32(c, &U, 1, &mut f, 1), Status::Error);
        // Model Exchange functions on a co-simulation instance.
        assert_eq!(fmi3SetTime(c, 0.2), Status::Error);
        assert!(log.last().contains("fmi3SetTime"), "{}", log.last());
        assert_eq!(fmi3Terminate(c), Status::Ok);
    });
}

/// A refused get or set answers with the message of its first fault in the order the layer
/// checks them (the type of each reference, `nValues`, `time`, the state, the values), writes
/// no out-argument and changes no value, whether the call is the usual one or not.
#[test]
fn refused_gets_and_sets_name_their_first_fault_and_change_nothing() {
    with_instance(co_simulation, |c, log| unsafe {
        let refused = |status: Status, what: &str| {
            assert_eq!(status, Status::Error, "{what}");
            assert!(log.last().contains(what), "{what}: {}", log.last());
        };
        refused(
            fmi3SetFloat64(c, [U, MODE].as_ptr(), 2, [1.0, 2.0].as_ptr(), 2),
            "fmi3SetFloat64: value reference 2 (mode) is an Enumeration, not a Float64",
        );
        refused(
            fmi3SetBoolean(c, &U, 1, &1, 1),
            "fmi3SetBoolean: value reference 0 (u) is a Float64, not a Boolean",
        );
        refused(
            fmi3SetFloat64(c, [U, TIME].as_ptr(), 2, [1.0, 2.0].as_ptr(), 2),
            "fmi3SetFloat64: time is the independent variable",
        );
        refused(
            fmi3SetFloat64(c, [U, 99].as_ptr(), 2, [1.0, 2.0].as_ptr(), 2),
            "fmi3SetFloat64: unknown value reference 99",
        );
        // All or nothing: `u` keeps its value when `k` is refused.
        refused(
            fmi3SetFloat64(c, [U, K].as_ptr(), 2, [3.0, -1.0].as_ptr(), 2),
            "fmi3SetFloat64",
        );
        // Nothing is readable before initialization.
        let mut y = f64::NAN;
        refused(fmi3GetFloat64(c, &Y, 1, &mut y, 1), "Illegal call sequence");
        assert!(y.is_nan());
        assert_eq!(
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 1.0),
            Status::Ok
        );
        assert_eq!(fmi3ExitInitializationMode(c), Status::Ok);
        assert_eq!(get(c, &[U]), (Status::Ok, vec![0.0]));
        // Between steps a set input makes the derivative stale: the read recomputes it.
        assert_eq!(fmi3SetFloat64(c, &U, 1, &3.0, 1), Status::Ok);
        assert_eq!(
            get(c, &[DER_X, TIME, U]),
            (Status::Ok, vec![-1.0 + 3.0, 0.0, 3.0])
        );
        let mut out = [f64::NAN; 2];
        refused(
            fmi3GetFloat64(c, [Y, MODE].as_ptr(), 2, out.as_mut_ptr(), 2),
            "fmi3GetFloat64: value reference 2 (mode) is an Enumeration, not a Float64",
        );
        refused(
            fmi3GetFloat64(c, [Y, X].as_ptr(), 2, out.as_mut_ptr(), 3),
            "fmi3GetFloat64: nValues is 3 for 2 value references",
        );
        assert!(out.iter().all(|x| x.is_nan()), "{out:?}");
        assert_eq!(fmi3Terminate(c), Status::Ok);
        // After fmi3Terminate no set is allowed; a reference of the wrong type is named first.
        refused(fmi3SetFloat64(c, &U, 1, &1.0, 1), "Illegal call sequence");
        refused(
            fmi3SetFloat64(c, [U, FLAG].as_ptr(), 2, [1.0, 2.0].as_ptr(), 2),
            "value reference 3 (flag) is a Boolean, not a Float64",
        );
    });
}

#[test]
fn functions_the_fmu_does_not_have_are_errors_with_a_log_line() {
    with_instance(co_simulation, |c, log| unsafe {
        let checks: [(&str, Status); 5] = [
            ("fmi3EnterConfigurationMode", fmi3EnterConfigurationMode(c)),
            ("fmi3GetClock", fmi3GetClock(c, &U, 1, &mut 0)),
            (
                "fmi3GetOutputDerivatives",
                fmi3GetOutputDerivatives(c, &U, 1, &1, &mut 0.0, 1),
            ),
            ("fmi3EvaluateDiscreteStates", fmi3EvaluateDiscreteStates(c)),
            ("fmi3EnterStepMode", fmi3EnterStepMode(c)),
        ];
        for (name, status) in checks {
            assert_eq!(status, Status::Error, "{name}");
            assert!(
                log.0.lock().unwrap().iter().any(|l| l.contains(name)),
                "{name} logged nothing"
            );
        }
        // Scheduled Execution and Event Mode in co-simulation are no interface of this FMU.
        let name = CString::new("x").unwrap();
        let env = log as *const Log as InstanceEnvironment;
        let s = fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token().as_ptr(),
            null(),
            0,
            0,
            env,
            Some(log_message),
            None,
            None,
            None,
        );
        assert!(s.is_null());
        let e = instantiate_co_simulation(log, true);
        assert!(e.is_null());
        assert!(log.last().contains("eventModeUsed"), "{}", log.last());
        let stale = CString::new("{stale}").unwrap();
        let t = fmi3InstantiateModelExchange(
            name.as_ptr(),
            stale.as_ptr(),
            null(),
            0,
            0,
            env,
            Some(log_message),
        );
        assert!(t.is_null());
        assert!(log.last().contains("instantiationToken"), "{}", log.last());
    });
}

#[test]
fn model_exchange_integrates_and_announces_time_events() {
    with_instance(model_exchange, |c, log| unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            Status::Ok
        );
        assert_eq!(fmi3ExitInitializationMode(c), Status::Ok);
        let mut n = 0usize;
        assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut n), Status::Ok);
        assert_eq!(n, 1);
        assert_eq!(fmi3GetNumberOfEventIndicators(c, &mut n), Status::Ok);
        assert_eq!(n, 0);
        let mut flags = [9u8; 5];
        let mut next = f64::NAN;
        let [a, b, c2, d, e] = &mut flags;
        assert_eq!(
            fmi3UpdateDiscreteStates(c, a, b, c2, d, e, &mut next),
            Status::Ok
        );
        assert_eq!((flags, next), ([0, 0, 0, 0, 1], 0.5));
        assert_eq!(fmi3EnterContinuousTimeMode(c), Status::Ok);
        assert_eq!(fmi3SetFloat64(c, &U, 1, &3.0, 1), Status::Ok);
        assert_eq!(fmi3SetTime(c, 0.25), Status::Ok);
        assert_eq!(fmi3SetContinuousStates(c, &2.0, 1), Status::Ok);
        assert_eq!(fmi3SetContinuousStates(c, &f64::NAN, 1), Status::Error);
        assert_eq!(
            fmi3SetContinuousStates(c, [1.0, 2.0].as_ptr(), 2),
            Status::Error
        );
        let mut dx = 0.0;
        assert_eq!(fmi3GetContinuousStateDerivatives(c, &mut dx, 1), Status::Ok);
        assert_eq!(dx, -2.0 + 3.0);
        let (s, v) = get(c, &[TIME, Y]);
        assert_eq!((s, v), (Status::Ok, vec![0.25, 2.0]));
        let (mut enter, mut terminate) = (9u8, 9u8);
        assert_eq!(
            fmi3CompletedIntegratorStep(c, 1, &mut enter, &mut terminate),
            Status::Ok
        );
        assert_eq!((enter, terminate), (0, 0));
        // The time event at 0.5.
        assert_eq!(fmi3SetTime(c, 0.5), Status::Ok);
        assert_eq!(fmi3EnterEventMode(c), Status::Ok);
        let [a, b, c2, d, e] = &mut flags;
        assert_eq!(
            fmi3UpdateDiscreteStates(c, a, b, c2, d, e, &mut next),
            Status::Ok
        );
        assert_eq!(next, 1.0);
        assert_eq!(get(c, &[EVENTS]).1, [1.0]);
        let mut x = 0.0;
        assert_eq!(fmi3GetContinuousStates(c, &mut x, 1), Status::Ok);
        assert_eq!(x, 2.0);
        // No step in Model Exchange.
        let (mut ehn, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        assert_eq!(
            fmi3DoStep(c, 0.5, 0.1, 1, &mut ehn, &mut term, &mut early, &mut last),
            Status::Error
        );
        // An FMU state of Event Mode restores here, not into a co-simulation instance.
        let mut state = null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut state), Status::Ok);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(c, state, &mut size), Status::Ok);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size),
            Status::Ok
        );
        let other = co_simulation(log);
        let mut restored = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(other, bytes.as_ptr(), size, &mut restored),
            Status::Error
        );
        assert!(log.last().contains("EventMode"), "{}", log.last());
        assert_eq!(fmi3FreeFMUState(c, &mut state), Status::Ok);
        assert_eq!(fmi3Terminate(c), Status::Ok);
        fmi3FreeInstance(other);
    });
}

#[test]
fn instances_on_many_threads_share_nothing() {
    let results: Vec<Vec<f64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..8)
            .map(|k| {
                scope.spawn(move || unsafe {
                    let log = Log::default();
                    let c = co_simulation(&log);
                    let u = k as f64;
                    assert_eq!(fmi3SetFloat64(c, &U, 1, &u, 1), Status::Ok);
                    assert_eq!(
                        fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
                        Status::Ok
                    );
                    assert_eq!(fmi3ExitInitializationMode(c), Status::Ok);
                    let (mut a, mut b, mut e, mut t) = (0u8, 0u8, 0u8, 0.0);
                    for n in 0..100 {
                        let status =
                            fmi3DoStep(c, n as f64 * 0.01, 0.01, 1, &mut a, &mut b, &mut e, &mut t);
                        assert_eq!(status, Status::Ok);
                    }
                    let v = get(c, &[X]).1;
                    fmi3FreeInstance(c);
                    v
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, v) in results.iter().enumerate() {
        let u = k as f64;
        let mut x = 1.0;
        for _ in 0..100 {
            x = u + (x - u) * (-0.01f64).exp();
        }
        // Equal to round-off (the layer steps by differences of its communication points).
        assert!((v[0] - x).abs() < 1e-12, "instance {k}: {} vs {x}", v[0]);
    }
}

#[test]
fn the_version_is_3_0() {
    // SAFETY: a static string.
    let v = unsafe { CStr::from_ptr(fmi3GetVersion() as *const c_char) };
    assert_eq!(v.to_str(), Ok("3.0"));
}
