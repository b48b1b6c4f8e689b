//! The regression cases by name, each a short recipe on one FMU through
//! the C entry points. A case passes when its recipe ends as the case
//! requires; any fmi2Fatal, crash or hang fails it too.

use crate::child;
use crate::driver::Driven;
use crate::driver::{last_log, log_lines, Inst, State};
use crate::fmi::{status_name, Fmu, FmuState, Status, DISCARD, ERROR, FATAL, OK, WARNING};
use crate::frame;
use crate::tally::{Findings, Tally};
use std::ffi::{c_int, CString};
use std::time::Duration;

/// A named case on the FMU `fmu` (model identifier; `"*"` = every FMU).
pub struct Case {
    pub name: &'static str,
    pub fmu: &'static str,
    pub run: fn(&Fmu, &mut Findings),
}

/// `status` is one of `allowed`, else a finding naming `what`.
fn expect(f: &mut Findings, what: &str, status: Status, allowed: &[Status]) {
    if status == FATAL {
        f.fatal(format!("{what}: {}", last_log()));
    } else if !allowed.contains(&status) {
        let want: Vec<String> = allowed.iter().map(|&s| status_name(s)).collect();
        f.wrong(format!(
            "{what} returned {}, expected {}: {}",
            status_name(status),
            want.join(" or "),
            last_log()
        ));
    }
}

/// Some log line contains every one of `words`.
fn logged(f: &mut Findings, what: &str, words: &[&str]) {
    if !log_lines()
        .iter()
        .any(|l| words.iter().all(|w| l.contains(w)))
    {
        f.wrong(format!(
            "{what}: no log line with {words:?}; last: {}",
            last_log()
        ));
    }
}

fn ready<'a>(fmu: &'a Fmu, f: &mut Findings, state: State) -> Option<Inst<'a>> {
    let mut inst = match Inst::new(fmu) {
        Ok(i) => i,
        Err(e) => {
            f.wrong(e);
            return None;
        }
    };
    match inst.reach(state) {
        Ok(()) => Some(inst),
        Err(e) => {
            f.wrong(format!("cannot reach {state:?}: {e}"));
            None
        }
    }
}

/// A step that needs unbounded work is refused up front (when the bad value is set, or at
/// the step), not run.
fn huge_step(fmu: &Fmu, f: &mut Findings, setup: &[(&str, f64)], h: f64) {
    let Some(mut inst) = Inst::new(fmu).map_err(|e| f.wrong(e)).ok() else {
        return;
    };
    for &(name, x) in setup {
        // The table may refuse the value when set (a range rule): refused up front.
        let s = inst.set_real(name, x);
        expect(f, &format!("set {name} = {x}"), s, &[OK, ERROR]);
        if s == ERROR {
            return;
        }
    }
    if let Err(e) = inst.reach(State::StepComplete) {
        f.wrong(e);
        return;
    }
    let s = inst.step(h);
    expect(f, &format!("fmi2DoStep(0, {h:e})"), s, &[ERROR, DISCARD]);
}

/// After a normal step, a step below the precision of t gives a status,
/// never a panic (fmi2Fatal).
fn subprecision_step(fmu: &Fmu, f: &mut Findings) {
    let Some(mut inst) = ready(fmu, f, State::StepComplete) else {
        return;
    };
    let h = fmu.description.step_size;
    expect(f, "a normal step", inst.step(h), &[OK]);
    let s = inst.step(5e-324);
    expect(
        f,
        "fmi2DoStep(t, 5e-324)",
        s,
        &[OK, WARNING, DISCARD, ERROR],
    );
    expect(
        f,
        "fmi2Reset afterwards",
        unsafe { (fmu.api.reset)(inst.c) },
        &[OK],
    );
}

/// A sampled controller takes a step that is not a multiple of its sample
/// time, and the next step too.
fn any_step_size(fmu: &Fmu, f: &mut Findings) {
    let Some(mut inst) = ready(fmu, f, State::StepComplete) else {
        return;
    };
    let h = fmu.description.step_size;
    expect(f, "fmi2DoStep(0, 0.3 Ts)", inst.step(0.3 * h), &[OK]);
    expect(f, "fmi2DoStep(0.3 Ts, 1.1 Ts)", inst.step(1.1 * h), &[OK]);
    expect(f, "fmi2DoStep(1.4 Ts, Ts)", inst.step(h), &[OK]);
}

/// A huge value where the model cannot keep its outputs finite: the step
/// ends with fmi2Discard (or the value is refused), never fmi2OK with a
/// non-finite output.
fn huge_value(fmu: &Fmu, f: &mut Findings, name: &str, x: f64) {
    let Some(mut inst) = Inst::new(fmu).map_err(|e| f.wrong(e)).ok() else {
        return;
    };
    let set = inst.set_real(name, x);
    if set != OK {
        expect(f, &format!("set {name} = {x:e}"), set, &[ERROR]);
        return;
    }
    if let Err(e) = inst.reach(State::StepComplete) {
        // Refused at initialization: prevented by a parameter check.
        if !e.contains("fmi2Error") {
            f.wrong(e);
        }
        return;
    }
    let h = fmu.description.step_size;
    for _ in 0..5 {
        let s = inst.step(h);
        if s == OK {
            for (out, v) in inst.non_finite_outputs() {
                f.non_finite(format!("{out} = {v} with fmi2OK after {name} = {x:e}"));
            }
        } else {
            expect(f, "the step", s, &[DISCARD]);
            logged(f, "the discarded step", &["not finite"]);
            return;
        }
    }
}

/// The serialized state of an instance that has taken one step.
fn stepped_state<'a>(fmu: &'a Fmu, f: &mut Findings) -> Option<(Inst<'a>, Vec<u8>)> {
    let mut inst = ready(fmu, f, State::StepComplete)?;
    expect(f, "a step", inst.step(fmu.description.step_size), &[OK]);
    let bytes = inst.serialize();
    if bytes.is_none() {
        f.wrong("cannot serialize the state");
    }
    Some((inst, bytes?))
}

/// A refused fmi2DeSerializeFMUstate leaves the instance usable: Reset,
/// Get/Set/FreeFMUstate and a step still work.
fn still_usable(inst: &mut Inst, f: &mut Findings) {
    let (api, c) = (inst.fmu.api, inst.c);
    let mut s: FmuState = std::ptr::null_mut();
    let mut want = |what, status, allowed| expect(f, what, status, &[allowed]);
    // SAFETY: a live instance.
    unsafe {
        want("fmi2GetFMUstate after", (api.get_fmu_state)(c, &mut s), OK);
        want("fmi2SetFMUstate after", (api.set_fmu_state)(c, s), OK);
        want(
            "fmi2FreeFMUstate after",
            (api.free_fmu_state)(c, &mut s),
            OK,
        );
        want(
            "fmi2DoStep after",
            inst.step(inst.fmu.description.step_size),
            OK,
        );
        want("fmi2Reset after", (api.reset)(c), OK);
    }
    inst.t = 0.0;
    if let Err(e) = inst.reach(State::StepComplete) {
        f.wrong(format!("initializing again after the refused state: {e}"));
    }
}

/// Forged bytes (valid checksum) are refused with a message and change
/// nothing.
fn forged_state_refused(
    fmu: &Fmu,
    f: &mut Findings,
    forge: fn(&Fmu, &[u8]) -> Option<Vec<u8>>,
    words: &[&str],
) {
    let Some((mut inst, bytes)) = stepped_state(fmu, f) else {
        return;
    };
    let Some(bad) = forge(fmu, &bytes) else {
        f.wrong("cannot forge the state (frame layout changed?)");
        return;
    };
    expect(
        f,
        "fmi2DeSerializeFMUstate of a forged state",
        inst.restore(&bad),
        &[ERROR],
    );
    logged(f, "the refusal", words);
    still_usable(&mut inst, f);
    // The same bytes on a healthy fresh instance: refused there too.
    if let Some(mut other) = ready(fmu, f, State::StepComplete) {
        expect(
            f,
            "the forged state on a fresh instance",
            other.restore(&bad),
            &[ERROR],
        );
        still_usable(&mut other, f);
    }
}

fn forge_nan_state(fmu: &Fmu, bytes: &[u8]) -> Option<Vec<u8>> {
    let (values, _) = frame::values(bytes);
    let out = fmu.description.of("Real", "output").next()?;
    let &(tag, at) = values.get(out.vr as usize)?;
    (tag == 0).then(|| frame::patched(bytes, at, &f64::NAN.to_le_bytes()))
}

/// AuvPlant's `sensor_period` at 1e-300 s, inside the table's `min = 0`: a step would count
/// sensor instants for ever, so the restore refuses it.
fn forge_tiny_sensor_period(fmu: &Fmu, bytes: &[u8]) -> Option<Vec<u8>> {
    let p = fmu.description.var("sensor_period")?;
    let &(tag, at) = frame::values(bytes).0.get(p.vr as usize)?;
    (tag == 0).then(|| frame::patched(bytes, at, &1e-300f64.to_le_bytes()))
}

fn forge_model_version(_: &Fmu, bytes: &[u8]) -> Option<Vec<u8>> {
    let at = frame::values(bytes).1?;
    let v = u32::from_le_bytes(bytes.get(at..at + 4)?.try_into().ok()?);
    Some(frame::patched(bytes, at, &(v + 1).to_le_bytes()))
}

fn forge_nx_13(fmu: &Fmu, bytes: &[u8]) -> Option<Vec<u8>> {
    let nx = fmu.description.var("nx")?;
    let &(tag, at) = frame::values(bytes).0.get(nx.vr as usize)?;
    (tag == 1).then(|| frame::patched(bytes, at, &13u32.to_le_bytes()))
}

/// A status kind the FMU cannot report answers fmi2Discard (the standard's
/// rule for fmi2Get*Status); a function it does not have answers fmi2Error
/// with a log line saying why (what the Modelica Reference-FMUs do).
fn status_rules(fmu: &Fmu, f: &mut Findings) {
    let Some(inst) = ready(fmu, f, State::StepComplete) else {
        return;
    };
    let (api, c) = (fmu.api, inst.c);
    let mut x = 0.0;
    let mut k: c_int = 0;
    let mut want = |what, status, allowed| expect(f, what, status, &[allowed]);
    // SAFETY: a live instance, valid out-pointers.
    unsafe {
        let status = (api.get_status)(c, 0, &mut 0);
        want("fmi2GetStatus(fmi2DoStepStatus)", status, DISCARD);
        want(
            "fmi2GetIntegerStatus",
            (api.get_integer_status)(c, 0, &mut k),
            DISCARD,
        );
        let string = (api.get_string_status)(c, 1, &mut std::ptr::null());
        want("fmi2GetStringStatus(fmi2PendingStatus)", string, DISCARD);
        let real = (api.get_real_status)(c, 0, &mut x);
        want("fmi2GetRealStatus(fmi2DoStepStatus)", real, DISCARD);
        let boolean = (api.get_boolean_status)(c, 0, &mut k);
        want("fmi2GetBooleanStatus(fmi2DoStepStatus)", boolean, DISCARD);
        let real = (api.get_real_status)(c, 2, &mut x);
        want("fmi2GetRealStatus(fmi2LastSuccessfulTime)", real, OK);
        let boolean = (api.get_boolean_status)(c, 3, &mut k);
        want("fmi2GetBooleanStatus(fmi2Terminated)", boolean, OK);
        want("fmi2CancelStep", (api.cancel_step)(c), ERROR);
        let input = (api.set_real_input_derivatives)(c, &0, 1, &1, &0.0);
        want("fmi2SetRealInputDerivatives", input, ERROR);
        let output = (api.get_real_output_derivatives)(c, &0, 1, &1, &mut x);
        want("fmi2GetRealOutputDerivatives", output, ERROR);
    }
    logged(f, "fmi2CancelStep", &["fmi2CancelStep", "pending"]);
    logged(
        f,
        "fmi2SetRealInputDerivatives",
        &["fmi2SetRealInputDerivatives", "canInterpolateInputs"],
    );
    logged(
        f,
        "fmi2GetRealOutputDerivatives",
        &["fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder"],
    );
    // None of them puts the instance in the error state: it steps on.
    let mut inst = inst;
    still_usable(&mut inst, f);
}

/// In the error state only Reset, FreeInstance and the FMU-state functions
/// are allowed: fmi2Terminate is refused.
fn terminate_in_error(fmu: &Fmu, f: &mut Findings) {
    let Some(inst) = ready(fmu, f, State::Error) else {
        return;
    };
    // SAFETY: a live instance.
    unsafe {
        expect(
            f,
            "fmi2Terminate in Error",
            (fmu.api.terminate)(inst.c),
            &[ERROR],
        );
        if inst.machine() != Some(State::Error) {
            f.wrong("the refused fmi2Terminate changed the state");
        }
        expect(f, "fmi2Reset in Error", (fmu.api.reset)(inst.c), &[OK]);
    }
}

/// Resident set size of this process in bytes.
fn rss() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: usize = statm
        .split_whitespace()
        .nth(1)
        .and_then(|x| x.parse().ok())
        .unwrap_or(0);
    // SAFETY: sysconf has no preconditions.
    pages * unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as usize
}

/// fmi2FreeInstance frees the FMU states the caller did not: GetFMUstate
/// then FreeInstance, 2000 times, does not grow the process.
fn free_instance_frees_states(fmu: &Fmu, f: &mut Findings) {
    let cycle = || {
        let Ok(inst) = Inst::new(fmu) else {
            return;
        };
        let mut s: FmuState = std::ptr::null_mut();
        // SAFETY: a live instance.
        unsafe { (fmu.api.get_fmu_state)(inst.c, &mut s) };
        inst.free();
    };
    (0..200).for_each(|_| cycle());
    let before = rss();
    (0..2000).for_each(|_| cycle());
    let grown = rss().saturating_sub(before);
    if grown > 2 << 20 {
        f.wrong(format!(
            "2000 GetFMUstate + FreeInstance cycles grew the process by {} kB",
            grown >> 10
        ));
    }
}

/// An input a hair outside its range is clamped with a warning naming it.
fn input_clamped(fmu: &Fmu, f: &mut Findings) {
    let Some(mut inst) = ready(fmu, f, State::StepComplete) else {
        return;
    };
    expect(
        f,
        "set current_speed = -1e-17",
        inst.set_real("current_speed", -1e-17),
        &[WARNING],
    );
    logged(f, "the clamp", &["current_speed", "clamped"]);
    let (s, x) = inst.get_real("current_speed");
    if s != OK || x != 0.0 {
        f.wrong(format!(
            "current_speed reads {x} ({}) after the clamp, not 0",
            status_name(s)
        ));
    }
    expect(
        f,
        "the next step",
        inst.step(fmu.description.step_size),
        &[OK],
    );
}

/// A parameter outside its table range is refused with a message naming it.
fn parameter_refused(fmu: &Fmu, f: &mut Findings) {
    let Some(mut inst) = Inst::new(fmu).map_err(|e| f.wrong(e)).ok() else {
        return;
    };
    expect(
        f,
        "set sample_time = 0",
        inst.set_real("sample_time", 0.0),
        &[ERROR],
    );
    logged(f, "the refusal", &["sample_time"]);
    expect(
        f,
        "set plane_sign = 0",
        inst.set_integer("plane_sign", 0),
        &[ERROR],
    );
    logged(f, "the refusal", &["plane_sign", "one of"]);
    expect(
        f,
        "set n_pitch = -1",
        inst.set_real("n_pitch", -1.0),
        &[ERROR],
    );
    if let Err(e) = inst.reach(State::StepComplete) {
        f.wrong(format!("the refused values changed the instance: {e}"));
    }
}

/// Empty, non-UTF-8 and null instance names: an instance and a log line.
fn instance_names(fmu: &Fmu, f: &mut Findings) {
    let guid = CString::new(fmu.description.token.as_str()).unwrap();
    let cb = crate::driver::callbacks();
    let empty = CString::new("").unwrap();
    let bad = CString::new(b"tr\xffp".to_vec()).unwrap();
    for (name, p, word) in [
        ("empty", empty.as_ptr(), "empty"),
        ("non-UTF-8", bad.as_ptr(), "UTF-8"),
        ("null", std::ptr::null(), "null"),
    ] {
        // SAFETY: valid or null strings, valid callbacks.
        let c = unsafe { (fmu.api.instantiate)(p, 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0) };
        if c.is_null() {
            f.wrong(format!("a {name} instance name: no instance"));
            continue;
        }
        logged(
            f,
            &format!("a {name} instance name"),
            &["instanceName", word],
        );
        // SAFETY: the instance we got.
        unsafe { (fmu.api.free_instance)(c) };
    }
}

/// An FMU state pointer this instance did not hand out is refused.
fn foreign_state_refused(fmu: &Fmu, f: &mut Findings) {
    let (Some(a), Some(b)) = (
        ready(fmu, f, State::StepComplete),
        ready(fmu, f, State::StepComplete),
    ) else {
        return;
    };
    let api = fmu.api;
    let mut s: FmuState = std::ptr::null_mut();
    let made_up = 0x1000 as FmuState;
    let mut want = |what, status, allowed| expect(f, what, status, &[allowed]);
    // SAFETY: live instances; the made-up pointers are never dereferenced
    // by a correct FMU.
    unsafe {
        want("fmi2GetFMUstate", (api.get_fmu_state)(a.c, &mut s), OK);
        want(
            "another instance's state",
            (api.set_fmu_state)(b.c, s),
            ERROR,
        );
        want("a made-up state", (api.set_fmu_state)(b.c, made_up), ERROR);
        let size = (api.serialized_fmu_state_size)(b.c, made_up, &mut 0);
        want("size of a made-up state", size, ERROR);
        let mut stale = s;
        want("fmi2FreeFMUstate", (api.free_fmu_state)(a.c, &mut s), OK);
        want("a freed state", (api.set_fmu_state)(a.c, stale), ERROR);
        want(
            "freeing it again",
            (api.free_fmu_state)(a.c, &mut stale),
            ERROR,
        );
    }
}

/// The FMI 2.0 fuzz sequence of `seed` (the fuzzer's default length), in
/// this process: it must find nothing.
fn fuzz_seed(fmu: &Fmu, f: &mut Findings, seed: u64) {
    let text = crate::fuzz::sequence(fmu, seed, crate::fuzz::DEFAULT_CALLS);
    for line in text.lines() {
        match line.split_once(' ') {
            Some(("fatal", what)) => f.fatal(format!("fuzz seed {seed}: {what}")),
            Some(("non-finite", what)) => f.non_finite(format!("fuzz seed {seed}: {what}")),
            Some(("context", what)) => f.context(format!("fuzz seed {seed}: {what}")),
            _ => f.wrong(format!("fuzz seed {seed}: {line}")),
        }
    }
}

/// A Model Exchange AuvPlant with `sensor_period` = 1 s, in Event Mode at t = 0 after its
/// initialization.
fn plant_in_event_mode<'a>(fmu: &'a Fmu, f: &mut Findings) -> Option<Inst<'a>> {
    let mut inst = Inst::new_model_exchange(fmu).map_err(|e| f.wrong(e)).ok()?;
    if let Err(e) = inst.enter_initialization() {
        f.wrong(e);
        return None;
    }
    expect(
        f,
        "set sensor_period = 1",
        inst.set_real("sensor_period", 1.0),
        &[OK],
    );
    let s = inst.exit_initialization();
    expect(f, "fmi2ExitInitializationMode", s, &[OK]);
    (s == OK).then_some(inst)
}

/// fmi2NewDiscreteStates: its status and event information.
fn new_discrete_states(inst: &Inst) -> (Status, crate::fmi::EventInfo) {
    let mut info = crate::fmi::EventInfo::default();
    // SAFETY: a live instance; a valid fmi2EventInfo.
    let s = unsafe { (inst.fmu.api.new_discrete_states)(inst.c, &mut info) };
    (s, info)
}

/// The event iteration at t = 0 ended, the time set to `t` in Continuous-Time Mode, back in
/// Event Mode: fmi2NewDiscreteStates there.
fn event_at(inst: &Inst, f: &mut Findings, t: f64) -> (Status, crate::fmi::EventInfo) {
    let api = &inst.fmu.api;
    expect(
        f,
        "fmi2NewDiscreteStates at 0",
        new_discrete_states(inst).0,
        &[OK],
    );
    // SAFETY: a live instance.
    unsafe {
        let s = (api.enter_continuous_time_mode)(inst.c);
        expect(f, "fmi2EnterContinuousTimeMode", s, &[OK]);
        expect(
            f,
            &format!("fmi2SetTime({t:e})"),
            (api.set_time)(inst.c, t),
            &[OK],
        );
        expect(
            f,
            "fmi2EnterEventMode",
            (api.enter_event_mode)(inst.c),
            &[OK],
        );
    }
    new_discrete_states(inst)
}

/// The sensor instants a Model Exchange time set far ahead leaves due are handled at the next
/// event, each drawing its noise, up to as many as a co-simulation step may draw; more, or
/// a time so large that its round-off spans more, are refused with fmi2Error saying why, not
/// counted one by one (for ever at t = 1e300). So is a co-simulation step whose end's
/// round-off spans more instants than the step does.
fn plant_time_far_ahead(fmu: &Fmu, f: &mut Findings) {
    let refused = |f: &mut Findings, what: &str, s: Status, allowed: &[Status]| {
        expect(f, what, s, allowed);
        logged(f, what, &["sensor instants", "MAX_SENSOR_DRAWS"]);
    };
    if let Some(inst) = plant_in_event_mode(fmu, f) {
        let (s, info) = event_at(&inst, f, 10.0);
        expect(f, "fmi2NewDiscreteStates 10 instants on", s, &[OK]);
        if s == OK && (info.next_event_time_defined == 0 || info.next_event_time != 11.0) {
            f.wrong(format!("next time event {info:?} after t = 10, not 11"));
        }
        inst.free();
    }
    if let Some(inst) = plant_in_event_mode(fmu, f) {
        let (s, _) = event_at(&inst, f, 1e300);
        refused(f, "fmi2NewDiscreteStates at t = 1e300", s, &[ERROR]);
        inst.free();
    }
    if let Some(inst) = plant_in_event_mode(fmu, f) {
        // SAFETY: a live instance.
        let s = unsafe { (inst.fmu.api.set_time)(inst.c, 1e300) };
        expect(f, "fmi2SetTime(1e300) in Event Mode", s, &[OK]);
        let (s, _) = new_discrete_states(&inst);
        refused(
            f,
            "the first fmi2NewDiscreteStates at t = 1e300",
            s,
            &[ERROR],
        );
        inst.free();
    }
    let Some(mut inst) = Inst::new(fmu).map_err(|e| f.wrong(e)).ok() else {
        return;
    };
    let api = &inst.fmu.api;
    // SAFETY: a live instance.
    let s = unsafe { (api.setup_experiment)(inst.c, 0, 0.0, 1e13, 0, 0.0) };
    expect(f, "fmi2SetupExperiment(start 1e13)", s, &[OK]);
    // SAFETY: a live instance.
    let s = unsafe { (api.enter_initialization_mode)(inst.c) };
    expect(f, "fmi2EnterInitializationMode", s, &[OK]);
    let s = inst.set_real("sensor_period", 1e-6);
    expect(f, "set sensor_period = 1e-6", s, &[OK]);
    expect(
        f,
        "fmi2ExitInitializationMode",
        inst.exit_initialization(),
        &[OK],
    );
    // Round-off at t = 1e13 spans 1e10 instants of 1e-6 s, the step itself 5e4.
    // SAFETY: a live instance.
    let s = unsafe { (api.do_step)(inst.c, 1e13, 0.05, 1) };
    refused(f, "fmi2DoStep(1e13, 0.05)", s, &[DISCARD]);
    inst.free();
}

/// Never written by any FMU: what an importer's uninitialized variable may hold.
const GARBAGE: usize = 0xdead_beef_0bad_f00d;

/// After a failed call every FMU-state function answers with a status and
/// follows none of the pointers it is given: null, a never-written slot, a
/// state pointer that a failed call did not set, the component itself.
fn state_functions_refuse_bad_pointers(inst: &Inst, f: &mut Findings) {
    let (api, c) = (inst.fmu.api, inst.c);
    let garbage = GARBAGE as FmuState;
    // SAFETY: a live instance; the pointers under test are never dereferenced
    // by a correct FMU (the buffers passed are valid for their sizes).
    unsafe {
        for (what, state) in [
            ("null", std::ptr::null_mut()),
            ("never written", garbage),
            ("the component", c),
        ] {
            let mut size = GARBAGE;
            let s = (api.serialized_fmu_state_size)(c, state, &mut size);
            expect(
                f,
                &format!("fmi2SerializedFMUstateSize({what})"),
                s,
                &[ERROR],
            );
            if size != 0 {
                f.wrong(format!(
                    "a failed fmi2SerializedFMUstateSize({what}) left size = {size:#x}, not 0"
                ));
            }
            let mut buf = [0u8; 16];
            let s = (api.serialize_fmu_state)(c, state, buf.as_mut_ptr().cast(), buf.len());
            expect(f, &format!("fmi2SerializeFMUstate({what})"), s, &[ERROR]);
            let s = (api.set_fmu_state)(c, state);
            expect(f, &format!("fmi2SetFMUstate({what})"), s, &[ERROR]);
            let mut slot = state;
            let s = (api.free_fmu_state)(c, &mut slot);
            expect(f, &format!("fmi2FreeFMUstate({what})"), s, &[OK, ERROR]);
            let mut slot = state;
            let bytes = b"AUVFMI2S not a state";
            let s = (api.deserialize_fmu_state)(c, bytes.as_ptr().cast(), bytes.len(), &mut slot);
            expect(
                f,
                &format!("fmi2DeSerializeFMUstate into {what}"),
                s,
                &[ERROR],
            );
            if slot != state {
                f.wrong(format!(
                    "a failed fmi2DeSerializeFMUstate changed the {what} slot"
                ));
            }
        }
        let mut slot = garbage;
        let s = (api.get_fmu_state)(c, &mut slot);
        expect(f, "fmi2GetFMUstate into a never-written slot", s, &[ERROR]);
        if slot != garbage {
            f.wrong("a failed fmi2GetFMUstate changed the never-written slot");
        }
    }
}

/// An instance in Initialization Mode with the weight `name` at 1.7e308: finite and inside its
/// range, but more than the design can take.
fn with_absurd_weight<'a>(fmu: &'a Fmu, f: &mut Findings, name: &str) -> Option<Inst<'a>> {
    let mut inst = ready(fmu, f, State::InitializationMode)?;
    let s = inst.set_real(name, 1.7e308);
    expect(f, &format!("set {name} = 1.7e308"), s, &[OK]);
    Some(inst)
}

/// Absurd but finite design weights: initialization is an fmi2Error naming
/// the weights (not a panic in the design's SVD of NaN, which the layer
/// turns into fmi2Fatal), and everything after it still answers.
fn absurd_weight(fmu: &Fmu, f: &mut Findings, name: &str, names: &str) {
    let Some(mut inst) = with_absurd_weight(fmu, f, name) else {
        return;
    };
    // SAFETY: a live instance.
    let s = unsafe { (fmu.api.exit_initialization_mode)(inst.c) };
    expect(f, "fmi2ExitInitializationMode", s, &[ERROR]);
    logged(f, "the refused design", &[names, "1.7e308"]);
    let (s, _) = inst.get_real("delta_r_cmd");
    expect(f, "fmi2GetReal afterwards", s, &[ERROR]);
    state_functions_refuse_bad_pointers(&inst, f);
    expect(f, "set it back to 1", inst.set_real(name, 1.0), &[OK]);
    // SAFETY: a live instance.
    let s = unsafe { (fmu.api.exit_initialization_mode)(inst.c) };
    expect(f, "fmi2ExitInitializationMode with a sane weight", s, &[OK]);
    state_functions_refuse_bad_pointers(&inst, f);
}

/// An FMU state taken in Initialization Mode with a weight the design refuses, its machine
/// state forged to StepComplete: it restores (every parameter is inside its range), but there
/// is no design to step with, so the step is an fmi2Error naming why, not a panic (fmi2Fatal).
fn undesignable_state_steps_to_an_error(fmu: &Fmu, f: &mut Findings, name: &str) {
    let Some(inst) = with_absurd_weight(fmu, f, name) else {
        return;
    };
    let Some(bytes) = inst.serialize() else {
        f.wrong("cannot serialize the state");
        return;
    };
    let Some(forged) = frame::with_machine(&bytes, State::StepComplete.code()) else {
        f.wrong("cannot forge the state (frame layout changed?)");
        return;
    };
    let Some(mut other) = ready(fmu, f, State::StepComplete) else {
        return;
    };
    expect(
        f,
        "restoring the forged state",
        other.restore(&forged),
        &[OK],
    );
    expect(
        f,
        "fmi2DoStep without a design",
        other.step(fmu.description.step_size),
        &[ERROR],
    );
    logged(f, "the refused step", &["no design", name]);
}

/// In Initialization Mode every read re-runs the initialization; the design
/// (ZOH and two DAREs) runs only when a parameter changed: one
/// "HeadingAutopilot designed" event per parameter set (logEvents on).
fn heading_designs_once_per_parameter_set(fmu: &Fmu, f: &mut Findings) {
    let Some(mut inst) = ready(fmu, f, State::InitializationMode) else {
        return;
    };
    // SAFETY: a live instance; no categories means all of them.
    let s = unsafe { (fmu.api.set_debug_logging)(inst.c, 1, 0, std::ptr::null()) };
    expect(f, "fmi2SetDebugLogging(on)", s, &[OK]);
    let designs = || {
        log_lines()
            .iter()
            .filter(|l| l.contains("HeadingAutopilot designed"))
            .count()
    };
    let read = |inst: &mut Inst, f: &mut Findings, times: usize| {
        for _ in 0..times {
            expect(f, "fmi2GetReal(K_3)", inst.get_real("K_3").0, &[OK]);
        }
    };
    read(&mut inst, f, 10);
    if designs() != 1 {
        f.wrong(format!(
            "10 reads in Initialization Mode ran {} designs, not 1",
            designs()
        ));
    }
    expect(f, "set Q_3 = 4", inst.set_real("Q_3", 4.0), &[OK]);
    read(&mut inst, f, 5);
    expect(
        f,
        "set psi_ref = 0.3 (an input)",
        inst.set_real("psi_ref", 0.3),
        &[OK],
    );
    read(&mut inst, f, 5);
    // SAFETY: a live instance.
    let s = unsafe { (fmu.api.exit_initialization_mode)(inst.c) };
    expect(f, "fmi2ExitInitializationMode", s, &[OK]);
    if designs() != 2 {
        f.wrong(format!(
            "one parameter change ran {} designs in all, not 2",
            designs()
        ));
    }
}

/// Every named case.
pub const CASES: &[Case] = &[
    Case {
        name: "plant_huge_step_is_refused",
        fmu: "AuvPlant",
        run: |m, f| huge_step(m, f, &[], 1e6),
    },
    Case {
        name: "plant_tiny_internal_step_is_refused",
        fmu: "AuvPlant",
        run: |m, f| huge_step(m, f, &[("internal_step", 1e-12)], 0.01),
    },
    Case {
        name: "plant_zero_speed_huge_step_is_refused",
        fmu: "AuvPlant",
        run: |m, f| huge_step(m, f, &[("u_start", 0.0)], 1e300),
    },
    Case {
        name: "pid_huge_step_is_refused",
        fmu: "PidAutopilot",
        run: |m, f| huge_step(m, f, &[], 1e300),
    },
    Case {
        name: "pid_step_of_1e6_is_refused",
        fmu: "PidAutopilot",
        run: |m, f| huge_step(m, f, &[], 1e6),
    },
    Case {
        name: "mfc_huge_step_is_refused",
        fmu: "ModelFollowingAutopilot",
        run: |m, f| huge_step(m, f, &[], 1.7e308),
    },
    Case {
        name: "statespace_tiny_sample_time_is_refused",
        fmu: "StateSpace",
        run: |m, f| {
            let Some(mut inst) = Inst::new(m).map_err(|e| f.wrong(e)).ok() else {
                return;
            };
            expect(f, "set mode = 2", inst.set_integer("mode", 2), &[OK]);
            let s = inst.set_real("Ts", 1e-300);
            if s != OK {
                expect(f, "set Ts = 1e-300", s, &[ERROR]);
                return;
            }
            match inst.reach(State::StepComplete) {
                Ok(()) => expect(f, "fmi2DoStep(0, 0.1)", inst.step(0.1), &[ERROR, DISCARD]),
                Err(e) if e.contains("fmi2Error") => {}
                Err(e) => f.wrong(e),
            }
        },
    },
    Case {
        name: "statespace_subprecision_step_is_not_fatal",
        fmu: "StateSpace",
        run: subprecision_step,
    },
    Case {
        name: "mfc_subprecision_step_is_not_fatal",
        fmu: "ModelFollowingAutopilot",
        run: subprecision_step,
    },
    Case {
        name: "pid_takes_any_step_size",
        fmu: "PidAutopilot",
        run: any_step_size,
    },
    Case {
        name: "lqg_takes_any_step_size",
        fmu: "LqgAutopilot",
        run: any_step_size,
    },
    Case {
        name: "heading_takes_any_step_size",
        fmu: "HeadingAutopilot",
        run: any_step_size,
    },
    Case {
        name: "statespace_state_with_invalid_parameters_is_refused",
        fmu: "StateSpace",
        run: |m, f| forged_state_refused(m, f, forge_nx_13, &["nx"]),
    },
    Case {
        name: "plant_state_with_a_tiny_sensor_period_is_refused",
        fmu: "AuvPlant",
        run: |m, f| forged_state_refused(m, f, forge_tiny_sensor_period, &["sensor_period"]),
    },
    Case {
        name: "restored_non_finite_value_is_refused",
        fmu: "*",
        run: |m, f| forged_state_refused(m, f, forge_nan_state, &["not finite"]),
    },
    Case {
        name: "model_state_layout_is_versioned",
        fmu: "*",
        run: |m, f| forged_state_refused(m, f, forge_model_version, &["layout"]),
    },
    Case {
        name: "garbage_state_leaves_instance_usable",
        fmu: "*",
        run: |m, f| {
            let Some((mut inst, bytes)) = stepped_state(m, f) else {
                return;
            };
            for bad in [&bytes[..bytes.len() / 2], b"AUVFMI2S garbage", &[]] {
                expect(
                    f,
                    "fmi2DeSerializeFMUstate of garbage",
                    inst.restore(bad),
                    &[ERROR],
                );
            }
            still_usable(&mut inst, f);
        },
    },
    Case {
        name: "pid_huge_kd_pitch_gives_no_non_finite_output",
        fmu: "PidAutopilot",
        run: |m, f| huge_value(m, f, "kd_pitch", 1.7e308),
    },
    Case {
        name: "heading_huge_yaw_rate_gives_no_non_finite_output",
        fmu: "HeadingAutopilot",
        run: |m, f| huge_value(m, f, "yaw_rate_meas", 1.7e308),
    },
    Case {
        name: "status_kinds_discard_missing_functions_error",
        fmu: "*",
        run: status_rules,
    },
    Case {
        name: "terminate_is_refused_in_the_error_state",
        fmu: "*",
        run: terminate_in_error,
    },
    Case {
        name: "free_instance_frees_unfreed_states",
        fmu: "*",
        run: free_instance_frees_states,
    },
    Case {
        name: "input_a_hair_outside_its_range_is_clamped",
        fmu: "AuvPlant",
        run: input_clamped,
    },
    Case {
        name: "parameter_outside_its_range_is_refused",
        fmu: "PidAutopilot",
        run: parameter_refused,
    },
    Case {
        name: "bad_instance_names_are_logged",
        fmu: "*",
        run: instance_names,
    },
    Case {
        name: "foreign_state_pointers_are_refused",
        fmu: "*",
        run: foreign_state_refused,
    },
    Case {
        name: "heading_designs_once_per_parameter_set",
        fmu: "HeadingAutopilot",
        run: heading_designs_once_per_parameter_set,
    },
    Case {
        name: "heading_fuzz_seed_1519",
        fmu: "HeadingAutopilot",
        run: |m, f| fuzz_seed(m, f, 1519),
    },
    Case {
        name: "heading_fuzz_seed_1913",
        fmu: "HeadingAutopilot",
        run: |m, f| fuzz_seed(m, f, 1913),
    },
    Case {
        name: "heading_state_without_a_design_steps_to_an_error",
        fmu: "HeadingAutopilot",
        run: |m, f| undesignable_state_steps_to_an_error(m, f, "Q_1"),
    },
    Case {
        name: "heading_absurd_observer_weight_is_an_error_not_fatal",
        fmu: "HeadingAutopilot",
        run: |m, f| absurd_weight(m, f, "W_1", "W_1..W_3"),
    },
    Case {
        name: "heading_absurd_lqr_weight_is_an_error_not_fatal",
        fmu: "HeadingAutopilot",
        run: |m, f| absurd_weight(m, f, "Q_1", "Q_1..Q_3"),
    },
    Case {
        name: "plant_time_far_ahead_counts_no_sensor_instants_for_ever",
        fmu: "AuvPlant",
        run: plant_time_far_ahead,
    },
];

/// Run the case called `name` on its FMUs, each in a child.
pub fn run(fmus: &[Fmu], name: &str, timeout: Duration) -> Result<Tally, String> {
    let case = CASES
        .iter()
        .find(|c| c.name == name)
        .ok_or_else(|| format!("no regression case {name:?}"))?;
    let mut tally = Tally::default();
    for fmu in fmus {
        let id = &fmu.description.model_identifier;
        if case.fmu != "*" && case.fmu != id {
            continue;
        }
        let outcome = child::run(timeout, || {
            let mut f = Findings::default();
            (case.run)(fmu, &mut f);
            f.into_text()
        });
        tally.add(&format!("{name} on {id}"), outcome);
    }
    if tally.cases == 0 {
        return Err(format!("no FMU {} for case {name}", case.fmu));
    }
    Ok(tally)
}
