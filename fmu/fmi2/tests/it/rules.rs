//! What the layer enforces for every model, on a small probe model through
//! the C entry points: the table's rules, clamped inputs, non-finite
//! outputs, the status rules, FMU state ownership and validation, and
//! instance names.

use auv_numerics::hash::{fnv1a, FNV_OFFSET};
use fmi2::instance::Instance;
use fmi2::testing::{assert_fault, get_real};
use fmi2::types::{CallbackFunctions, FmuStatePtr, Status};
use fmi2::variables::{Kind, Value};
use fmi2::{vr, Experiment, Logger, Model, ModelInfo, Reader, Step, Store, Variable as V, Writer};
use std::ffi::CString;
use std::ptr::null_mut;

#[derive(Clone)]
struct Probe {
    /// Saved and restored; a restore of `true` panics, as a model with a bug.
    panic_on_restore: bool,
}

const VARIABLES: &[V] = &[
    V::input("a", 0.5).range(0.0, 1.0),
    V::parameter("k", 1.0).tunable().positive(),
    V::parameter_integer("mode", 1).one_of(&[1, 2]),
    V::parameter("pole", 0.5).inside(-1.0, 1.0),
    V::parameter("g", 1.0).nonzero(),
    V::parameter_boolean("panic_on_restore", false),
    V::output("y", &["a"]),
];
const A: u32 = vr(VARIABLES, "a");
const K: u32 = vr(VARIABLES, "k");
const MODE: u32 = vr(VARIABLES, "mode");
const POLE: u32 = vr(VARIABLES, "pole");
const G: u32 = vr(VARIABLES, "g");
const PANIC: u32 = vr(VARIABLES, "panic_on_restore");
const Y: u32 = vr(VARIABLES, "y");

impl Model for Probe {
    const INFO: ModelInfo = ModelInfo::new(
        "Probe",
        "y = 10 k a, stepped",
        Experiment::new(0.0, 1.0, 0.1),
    );
    const VARIABLES: &'static [V] = VARIABLES;
    const STATE_VERSION: u32 = 3;
    fn new(store: &Store) -> Self {
        Probe {
            panic_on_restore: store.boolean(PANIC),
        }
    }
    fn initialize(&mut self, store: &mut Store, _: &Logger) -> Result<(), String> {
        self.panic_on_restore = store.boolean(PANIC);
        store.set_real(Y, 0.0);
        Ok(())
    }
    fn do_step(&mut self, store: &mut Store, _: f64, _: f64, _: &Logger) -> Result<Step, String> {
        store.set_real(Y, 10.0 * store.real(K) * store.real(A));
        Ok(Step::Done)
    }
    fn save(&self, out: &mut Writer) {
        out.u8(self.panic_on_restore as u8);
    }
    fn restore(&mut self, _: &Store, input: &mut Reader) -> Result<(), String> {
        assert!(input.u8()? == 0, "a model bug in restore");
        Ok(())
    }
}

fmi2::export_fmu!(Probe);
use fmi2_exports::*;

fn instance() -> Instance<Probe> {
    let logger = Logger::new(None, null_mut(), "probe", false);
    Instance::new(logger, 1, &fmi2::description::guid(&Probe::INFO, VARIABLES)).unwrap()
}

fn initialized() -> Instance<Probe> {
    let mut inst = instance();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

fn set_error(inst: &mut Instance<Probe>, vr: u32, value: Value) -> String {
    let kind = match value {
        Value::Integer(_) => Kind::Integer,
        _ => Kind::Real,
    };
    let e = inst.set("fmi2Set", kind, &[vr], &[value]).unwrap_err();
    assert_eq!(e.status, Status::Error, "{}", e.message);
    e.message
}

#[test]
fn table_rules_refuse_bad_parameters_with_their_name() {
    let mut inst = instance();
    let cases = [
        (K, Value::Real(0.0), "parameter k = 0 must be > 0"),
        (
            K,
            Value::Real(f64::INFINITY),
            "parameter k = inf is not a finite number",
        ),
        (
            MODE,
            Value::Integer(3),
            "parameter mode = 3 must be one of 1, 2",
        ),
        (
            POLE,
            Value::Real(1.0),
            "parameter pole = 1 must be inside (-1, 1)",
        ),
        (G, Value::Real(0.0), "parameter g = 0 must not be 0"),
    ];
    for (vr, value, message) in cases {
        let e = set_error(&mut inst, vr, value);
        assert!(e.contains(message), "{e}");
    }
    // Refused sets change nothing; a tunable parameter is checked between steps too.
    let mut inst = initialized();
    let e = set_error(&mut inst, K, Value::Real(-1.0));
    assert!(e.contains("k = -1"), "{e}");
    inst.do_step(0.0, 0.1).unwrap();
}

#[test]
fn the_xml_carries_the_bounds_and_integer_bounds_are_integers() {
    let xml = fmi2::model_description(&Probe::INFO, VARIABLES);
    assert!(
        xml.contains(r#"<Integer min="1" max="2" start="1"/>"#),
        "{xml}"
    );
    assert!(
        xml.contains(r#"<Real min="-1.0" max="1.0" start="0.5"/>"#),
        "{xml}"
    );
    assert!(xml.contains(r#"<Real min="0.0" start="1.0"/>"#), "{xml}");
    assert_eq!(fmi2::description::lint(VARIABLES), Vec::<String>::new());
    // A start value against its own rule is a lint problem.
    let bad = [V::parameter("k", 0.0).positive()];
    assert_eq!(
        fmi2::description::lint(&bad),
        ["start value: parameter k = 0 must be > 0"]
    );
}

#[test]
fn an_input_a_hair_outside_its_range_is_clamped_with_a_warning() {
    let mut inst = initialized();
    let e = inst
        .set("fmi2SetReal", Kind::Real, &[A], &[Value::Real(-1e-17)])
        .unwrap_err();
    assert_eq!(e.status, Status::Warning);
    assert!(
        e.message.contains("input a = -1e-17") && e.message.contains("clamped to 0"),
        "{}",
        e.message
    );
    assert_eq!(get_real(&mut inst, "a"), 0.0);
    // Through the C ABI the call returns fmi2Warning and takes effect.
    let c = C_ABI.instantiate("p");
    assert_eq!(C_ABI.set_real(c, "a", 1.0 + 1e-15), Status::Warning);
    assert_eq!(C_ABI.set_real(c, "a", f64::NAN), Status::Error);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn a_non_finite_output_discards_the_step_and_keeps_the_last_good_values() {
    let mut inst = initialized();
    inst.set("s", Kind::Real, &[A], &[Value::Real(1.0)])
        .unwrap();
    inst.do_step(0.0, 0.1).unwrap();
    inst.set("s", Kind::Real, &[K], &[Value::Real(1.7e308)])
        .unwrap();
    assert_fault(
        inst.do_step(0.1, 0.1),
        Status::Discard,
        "output y = inf is not finite",
    );
    assert_eq!(
        get_real(&mut inst, "y"),
        10.0,
        "the output before the discarded step"
    );
    assert_eq!(inst.last_successful_time(), 0.1);
    assert!(
        !inst.terminate_requested(),
        "a failed step is no request to end the simulation (fmi2Terminated stays false)"
    );
}

#[test]
fn a_step_below_the_precision_of_t_is_refused_and_changes_nothing() {
    let mut inst = initialized();
    inst.do_step(0.0, 0.1).unwrap();
    assert_fault(
        inst.do_step(0.1, 5e-324),
        Status::Error,
        "below the precision of t",
    );
    inst.do_step(0.1, 0.1).unwrap();
}

#[test]
fn status_kinds_discard_missing_capabilities_error() {
    let c = C_ABI.instantiate("p");
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    let mut x = 0.0;
    let mut k = 0;
    let mut s = Status::Ok;
    let mut p = std::ptr::null();
    unsafe {
        assert_eq!(fmi2GetStatus(c, 0, &mut s), Status::Discard);
        assert_eq!(fmi2GetIntegerStatus(c, 0, &mut k), Status::Discard);
        assert_eq!(fmi2GetStringStatus(c, 1, &mut p), Status::Discard);
        assert_eq!(fmi2GetRealStatus(c, 0, &mut x), Status::Discard);
        assert_eq!(fmi2GetRealStatus(c, 2, &mut x), Status::Ok);
        assert_eq!(fmi2GetBooleanStatus(c, 1, &mut k), Status::Discard);
        assert_eq!(fmi2GetBooleanStatus(c, 3, &mut k), Status::Ok);
        assert_eq!(
            fmi2GetRealStatus(c, 2, null_mut()),
            Status::Error,
            "null value"
        );
        assert_eq!(fmi2CancelStep(c), Status::Error);
        assert_eq!(
            fmi2SetRealInputDerivatives(c, &0, 1, &1, &0.0),
            Status::Error
        );
        assert_eq!(
            fmi2GetRealOutputDerivatives(c, &0, 1, &1, &mut x),
            Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(c, &Y, 1, &A, 1, &1.0, &mut x),
            Status::Error
        );
        // A missing function leaves the instance usable.
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), Status::Ok);
        fmi2FreeInstance(c);
    }
    // Outside their states they are illegal calls.
    let c = C_ABI.instantiate("p");
    unsafe {
        assert_eq!(fmi2GetStatus(c, 0, &mut s), Status::Error);
        assert_eq!(fmi2CancelStep(c), Status::Error);
        assert_eq!(
            fmi2GetRealOutputDerivatives(c, &0, 1, &1, &mut x),
            Status::Error
        );
        fmi2FreeInstance(c);
    }
}

/// Serialized state bytes with their checksum (FNV-1a 64 of all before
/// it) recomputed after a patch: what a forger does.
fn reseal(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 8;
    let sum = fnv1a(&b[..n], FNV_OFFSET);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

#[test]
fn terminate_is_refused_in_the_error_state() {
    let mut inst = initialized();
    let mut bytes = inst.serialize(&inst.get_state().unwrap());
    // The machine state is the payload's first byte: force Error, reseal.
    let guid_len = u64::from_le_bytes(bytes[12..20].try_into().unwrap()) as usize;
    bytes[20 + guid_len + 8] = fmi2::instance::ERROR as u8;
    let state = inst.deserialize(&reseal(bytes)).unwrap();
    inst.set_state(&state).unwrap();
    assert_eq!(inst.machine(), fmi2::instance::Machine::Error);
    let e = inst.terminate().unwrap_err();
    assert!(e.message.contains("Illegal call sequence"), "{}", e.message);
    inst.reset().unwrap();
}

#[test]
fn free_instance_frees_the_states_it_handed_out_and_refuses_foreign_ones() {
    let a = C_ABI.instantiate("a");
    let b = C_ABI.instantiate("b");
    let mut s: FmuStatePtr = null_mut();
    let mut size = 0;
    unsafe {
        assert_eq!(fmi2GetFMUstate(a, &mut s), Status::Ok);
        assert_eq!(
            fmi2SetFMUstate(b, s),
            Status::Error,
            "a state of another instance"
        );
        assert_eq!(fmi2SerializedFMUstateSize(b, s, &mut size), Status::Error);
        assert_eq!(
            fmi2SetFMUstate(a, 0x1000 as FmuStatePtr),
            Status::Error,
            "made up"
        );
        let mut made_up = 0x1000 as FmuStatePtr;
        assert_eq!(
            fmi2GetFMUstate(a, &mut made_up),
            Status::Error,
            "not null, not ours"
        );
        assert_eq!(fmi2SetFMUstate(a, s), Status::Ok);
        let stale = s;
        assert_eq!(fmi2FreeFMUstate(a, &mut s), Status::Ok);
        assert!(s.is_null());
        assert_eq!(fmi2SetFMUstate(a, stale), Status::Error, "a freed state");
        // One left unfreed: fmi2FreeInstance takes it along (no leak; the
        // hostile suite measures the process over many cycles).
        assert_eq!(fmi2GetFMUstate(a, &mut s), Status::Ok);
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

#[test]
fn restored_states_are_validated_and_a_refusal_changes_nothing() {
    let mut inst = initialized();
    inst.do_step(0.0, 0.1).unwrap();
    let good = inst.serialize(&inst.get_state().unwrap());
    let find = |b: &[u8], needle: &[u8]| b.windows(needle.len()).position(|w| w == needle).unwrap();
    // The output y = 5 as stored, patched to NaN.
    let at = find(&good, &5.0f64.to_le_bytes());
    let mut nan = good.clone();
    nan[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    let e = inst.deserialize(&reseal(nan)).err().expect("refused");
    assert!(e.contains("y = NaN, not finite"), "{e}");
    // The model's layout version (3) is checked.
    let at = good.len() - 8 - 8 - 1 - 4;
    assert_eq!(good[at..at + 4], 3u32.to_le_bytes());
    let mut version = good.clone();
    version[at..at + 4].copy_from_slice(&4u32.to_le_bytes());
    let e = inst.deserialize(&reseal(version)).err().expect("refused");
    assert!(e.contains("layout 4") && e.contains("layout 3"), "{e}");
    // A parameter outside its rule.
    let at = find(&good, &[1, 1, 0, 0, 0]);
    let mut mode = good.clone();
    mode[at + 1] = 9;
    let e = inst.deserialize(&reseal(mode)).err().expect("refused");
    assert!(e.contains("mode = 9 must be one of 1, 2"), "{e}");
    // The instance is as it was.
    inst.do_step(0.1, 0.1).unwrap();
}

#[test]
fn a_model_that_panics_in_restore_gives_an_error_not_a_dead_instance() {
    let c = C_ABI.instantiate("p");
    assert_eq!(C_ABI.set_boolean(c, "panic_on_restore", true), Status::Ok);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    let mut s: FmuStatePtr = null_mut();
    let mut size = 0;
    unsafe {
        assert_eq!(fmi2GetFMUstate(c, &mut s), Status::Ok);
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), Status::Ok);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr().cast(), size),
            Status::Ok
        );
        let mut restored: FmuStatePtr = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), size, &mut restored),
            Status::Error
        );
        assert!(restored.is_null());
        assert_eq!(fmi2Reset(c), Status::Ok, "the instance lives on");
        assert_eq!(fmi2SetFMUstate(c, s), Status::Ok);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), Status::Ok);
        fmi2FreeInstance(c);
    }
}

/// Messages the logger of the test below received (one test uses it).
static LOG: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

/// A plain function as the variadic logger: the layer passes no variadic
/// arguments, and the named ones arrive as in a plain call on x86-64 and
/// AArch64 Linux.
unsafe extern "C" fn record(
    _: *mut std::ffi::c_void,
    name: *const std::ffi::c_char,
    _: i32,
    _: *const std::ffi::c_char,
    message: *const std::ffi::c_char,
) {
    let text = |p| {
        unsafe { std::ffi::CStr::from_ptr(p) }
            .to_string_lossy()
            .into_owned()
    };
    LOG.lock()
        .unwrap()
        .push(format!("{}: {}", text(name), text(message)));
}

#[test]
fn empty_null_and_non_utf8_instance_names_are_logged_and_the_instance_made() {
    let mut f = CallbackFunctions::none();
    // SAFETY: see `record`.
    f.logger = Some(unsafe {
        std::mem::transmute::<*const (), fmi2::types::CallbackLogger>(record as *const ())
    });
    let guid = C_ABI.guid();
    let empty = CString::new("").unwrap();
    let bad = CString::new(b"tr\xffp".to_vec()).unwrap();
    for (name, expected) in [
        (
            empty.as_ptr(),
            "Probe: fmi2Instantiate: instanceName is empty; logging as \"Probe\"",
        ),
        (
            bad.as_ptr(),
            "tr\u{fffd}p: fmi2Instantiate: instanceName is not UTF-8; logging as \"tr\u{fffd}p\"",
        ),
        (
            std::ptr::null(),
            "Probe: fmi2Instantiate: instanceName is a null pointer",
        ),
    ] {
        let c = unsafe { fmi2Instantiate(name, 1, guid.as_ptr(), std::ptr::null(), &f, 0, 0) };
        assert!(!c.is_null());
        let log = LOG.lock().unwrap().pop().unwrap_or_default();
        assert!(log.starts_with(expected), "{log}");
        unsafe { fmi2FreeInstance(c) };
    }
}
