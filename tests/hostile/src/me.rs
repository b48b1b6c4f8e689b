//! Seeded random call sequences on Model Exchange instances, for every FMU whose description
//! declares `<ModelExchange>`, in both FMI versions (`auv-hostile fuzz --interface me`). The
//! co-simulation fuzzer ([`fuzz`](crate::fuzz)) only calls the Model Exchange functions on
//! co-simulation instances, to see them refused; an importer that integrates the FMU itself
//! reaches the states and arguments only an instance made for Model Exchange has.
//!
//! A sequence: hostile Model Exchange instantiations, then an instance driven on the legal
//! path to Instantiated, Initialization Mode, Event Mode or Continuous-Time Mode, then random
//! draws: SetTime (NaN, infinite, backwards, huge); SetContinuousStates and the four vector
//! reads (states, derivatives, nominals, event indicators) with right and wrong counts, null
//! arrays and NaN/inf/huge states; EnterEventMode, the discrete-state update
//! (fmi2NewDiscreteStates, fmi3UpdateDiscreteStates; null out-arguments),
//! EnterContinuousTimeMode, CompletedIntegratorStep; explicit Euler steps as an integrator
//! makes them, with any step size; DoStep, which a Model Exchange instance must refuse; FMI
//! 3.0's counts of states and event indicators; and the draws the co-simulation fuzzer makes
//! that mean the same here (values, FMU states and forged serialized states, Terminate, Reset,
//! directional derivatives, the version's own draws), DoStep's share going to the Euler
//! steps. Now and then a co-simulation instance's serialized state is among those the
//! deserialization draws damage or pass on unchanged.
//!
//! A case fails, as a co-simulation one does, on a crash, a hang, any Fatal status, or a
//! Float64 output read with OK that is not finite, and also when:
//!
//! - a state, derivative or nominal read with OK is not finite (the buffer is filled with NaN
//!   first, so a slot the FMU leaves unwritten counts too);
//! - a read, a count or a set returns OK for a wrong count or a null array;
//! - the states read back after a set are not the values set;
//! - a next event time is defined but not finite;
//! - the instance is in a co-simulation state (a forged or foreign FMU state let in);
//! - a Model Exchange call the state table forbids in the instance's state (read from a
//!   serialized FMU state before the call) returns anything but Error. The tables here are
//!   the states the standard allows each call in, widened where FMI 2.0 and 3.0 differ, so
//!   only a call both forbid is held to Error.
//!
//! `auv-hostile fuzz --interface me --fmu ID --seed S --cases 1` replays a case.

use crate::driver::{ok, Driven, State};
use crate::fmi::{EventInfo, Status, ERROR, FATAL, OK};
use crate::frame::{
    CONTINUOUS_TIME_MODE as CONTINUOUS, ERROR as IN_ERROR, EVENT_MODE as EVENT,
    INITIALIZATION_MODE as INIT, INSTANTIATED, STEP_COMPLETE, STEP_FAILED, TERMINATED,
};
use crate::fuzz::{drive, is_do_step, open, Ctx, Fuzzed, Interface, Rng, Target, SHARED_DRAWS};

/// A vector a Model Exchange instance reads out: as long as its continuous states, the event
/// indicators as many as it has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Vector {
    States,
    Derivatives,
    Nominals,
    EventIndicators,
}

const VECTORS: [Vector; 4] = [
    Vector::States,
    Vector::Derivatives,
    Vector::Nominals,
    Vector::EventIndicators,
];

/// The Model Exchange calls of one version, on an instance of either interface type. The
/// pointer methods are `unsafe`: each pointer is null or holds the count's elements.
pub trait Exchanged: Fuzzed {
    /// The derivatives' read: fmi2GetDerivatives, fmi3GetContinuousStateDerivatives.
    const DERIVATIVES: &'static str;
    /// Event Mode's update: fmi2NewDiscreteStates, fmi3UpdateDiscreteStates.
    const UPDATE: &'static str;
    fn set_time(&mut self, t: f64) -> Status;
    /// # Safety
    /// `x` is null or holds `n` values.
    unsafe fn set_continuous_states(&self, x: *const f64, n: usize) -> Status;
    /// # Safety
    /// `out` is null or holds `n` values.
    unsafe fn get_vector(&self, v: Vector, out: *mut f64, n: usize) -> Status;
    fn enter_event_mode(&self) -> Status;
    fn enter_continuous_time_mode(&self) -> Status;
    /// The update, its out-arguments valid or, with `rng`, null now and then: the status and
    /// the next time event, when the FMU defines one.
    fn update_discrete_states(&self, rng: Option<&mut Rng>) -> (Status, Option<f64>);
    /// CompletedIntegratorStep with noSetFMUStatePriorToCurrentPoint `no_prior` (any byte),
    /// its out-arguments valid or, with `rng`, null now and then.
    fn completed_integrator_step(&self, no_prior: u8, rng: Option<&mut Rng>) -> Status;
    /// FMI 3.0's fmi3GetNumberOfContinuousStates (`states`) or fmi3GetNumberOfEventIndicators
    /// into `n`; `None` in FMI 2.0, which has neither.
    ///
    /// # Safety
    /// `n` is null or valid to write.
    unsafe fn count(&self, states: bool, n: *mut usize) -> Option<Status>;

    /// The name of the read of `v` in this version.
    fn vector_name(&self, v: Vector) -> String {
        match v {
            Vector::States => self.name("GetContinuousStates"),
            Vector::Derivatives => Self::DERIVATIVES.into(),
            Vector::Nominals => self.name("GetNominalsOfContinuousStates"),
            Vector::EventIndicators => self.name("GetEventIndicators"),
        }
    }
}

/// `p`, or null now and then when there is an `rng`.
fn out<T>(rng: &mut Option<&mut Rng>, p: *mut T) -> *mut T {
    match rng {
        Some(r) => r.maybe_null_mut(p),
        None => p,
    }
}

// The states each Model Exchange call is allowed in (machine state codes of a serialized FMU
// state); outside them it must return Error.
const SET_TIME: &[u8] = &[EVENT, CONTINUOUS];
const SET_STATES: &[u8] = &[EVENT, CONTINUOUS];
const READ: &[u8] = &[INIT, EVENT, CONTINUOUS, TERMINATED, IN_ERROR];
const READ_NOMINALS: &[u8] = &[INSTANTIATED, INIT, EVENT, CONTINUOUS, TERMINATED, IN_ERROR];
const ENTER_EVENT_MODE: &[u8] = &[EVENT, CONTINUOUS];
const UPDATE: &[u8] = &[EVENT];
const ENTER_CONTINUOUS_TIME_MODE: &[u8] = &[EVENT];
const COMPLETED_INTEGRATOR_STEP: &[u8] = &[CONTINUOUS];
/// DoStep: nowhere, on a Model Exchange instance.
const DO_STEP: &[u8] = &[];

fn state_name(code: u8) -> String {
    match code {
        INSTANTIATED => "Instantiated".into(),
        INIT => "Initialization Mode".into(),
        EVENT => "Event Mode".into(),
        CONTINUOUS => "Continuous-Time Mode".into(),
        TERMINATED => "Terminated".into(),
        IN_ERROR => "the error state".into(),
        c => format!("machine state {c}"),
    }
}

/// How many draws the Model Exchange calls take: [`Ctx::exchange`] gets 0 to `ME_DRAWS - 1`.
const ME_DRAWS: usize = 15;

impl<I: Exchanged> Ctx<'_, I> {
    /// Model Exchange draw `k`: 0 and 1 SetTime, 2 and 3 SetContinuousStates, 4 to 6 a vector
    /// read, 7 EnterEventMode, 8 the discrete-state update, 9 EnterContinuousTimeMode, 10
    /// CompletedIntegratorStep, 11 and 12 an Euler step, 13 the counts, 14 DoStep.
    fn exchange(&mut self, k: usize) {
        match k {
            0 | 1 => {
                let t = self.hostile_time();
                self.time_to(t);
            }
            2 | 3 => {
                let xs = self.hostile_states();
                self.set_states(&xs);
            }
            4..=6 => {
                let v = self.rng.pick(&VECTORS);
                let n = self.hostile_count(self.len(v));
                self.read(v, n);
            }
            7 => {
                let call = self.inst.name("EnterEventMode");
                self.me_call(call, ENTER_EVENT_MODE, |c| c.inst.enter_event_mode());
            }
            8 => self.update(true),
            9 => self.enter_continuous_time_mode(),
            10 => {
                let no_prior = self.rng.pick(&[1u8, 1, 0, 2, 255]);
                self.completed(no_prior, true);
            }
            11 | 12 => self.integrator_step(),
            13 => self.counts(),
            _ => {
                let (t, h) = (*self.inst.t(), self.inst.description().step_size);
                let call = format!("{}({t:e}, {h:e})", self.inst.name("DoStep"));
                self.me_call(call, DO_STEP, |c| c.inst.do_step(t, h, &mut c.rng));
            }
        }
    }

    /// The machine state, read from a serialized FMU state (`None` when the FMU will not
    /// serialize one); a co-simulation state is a finding.
    fn me_state(&mut self) -> Option<u8> {
        let m = self
            .inst
            .serialize()
            .and_then(|b| crate::frame::machine(&b));
        if let Some(code @ (STEP_COMPLETE | STEP_FAILED)) = m {
            self.findings.wrong(format!(
                "a Model Exchange instance is in the co-simulation state {code}"
            ));
        }
        m
    }

    /// Make the Model Exchange call `f`, named `call`, allowed in the states `allowed`: its
    /// status noted; made in any other state, anything but Error (or Fatal, counted already)
    /// is a finding.
    fn me_call(
        &mut self,
        call: String,
        allowed: &[u8],
        f: impl FnOnce(&mut Self) -> Status,
    ) -> Status {
        let before = self.me_state();
        let s = f(self);
        self.note(call.clone(), s);
        if let Some(m) = before.filter(|m| !allowed.contains(m)) {
            if s != ERROR && s != FATAL {
                self.findings.wrong(format!(
                    "{call} in {} returned {}, not the Error the state table asks for",
                    state_name(m),
                    self.inst.status_name(s)
                ));
            }
        }
        s
    }

    /// How many elements `v` has.
    fn len(&self, v: Vector) -> usize {
        let d = self.inst.description();
        match v {
            Vector::EventIndicators => d.event_indicators,
            _ => d.continuous_states(),
        }
    }

    /// A count for a vector of `right` elements: mostly right, else 0, one off, twice as
    /// many or far too many (the buffer passed always holds the count's elements).
    fn hostile_count(&mut self, right: usize) -> usize {
        match self.rng.below(10) {
            0 => 0,
            1 => right + 1,
            2 => right.saturating_sub(1),
            3 => 2 * right + 2,
            4 => 1000,
            _ => right,
        }
    }

    /// A time to set: the next step, or backwards, not finite, huge, or any.
    fn hostile_time(&mut self) -> f64 {
        let now = *self.inst.t();
        match self.rng.below(6) {
            0 | 1 => now + self.inst.description().step_size * self.rng.pick(&[1.0, 0.5, 10.0]),
            2 => now - self.rng.pick(&[1e-9, 1.0, 1e3]),
            3 => self.rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]),
            4 => self.rng.pick(&[1e300, -1e300, f64::MAX, 1e15]),
            _ => self.rng.real(),
        }
    }

    /// States to set: the current ones (read unnoted) with some replaced by nasty or random
    /// values, as many as a hostile count.
    fn hostile_states(&mut self) -> Vec<f64> {
        let right = self.len(Vector::States);
        let mut x = vec![0.0; right];
        // SAFETY: a buffer of `right` values.
        unsafe { self.inst.get_vector(Vector::States, x.as_mut_ptr(), right) };
        let n = self.hostile_count(right);
        (0..n)
            .map(|i| {
                let here = x.get(i).copied().unwrap_or(0.0);
                if self.rng.chance(0.3) {
                    self.rng.real()
                } else {
                    here
                }
            })
            .collect()
    }

    /// SetTime to `t`; after an OK, the instance's time and its outputs checked.
    fn time_to(&mut self, t: f64) {
        let call = format!("{}({t:e})", self.inst.name("SetTime"));
        let s = self.me_call(call.clone(), SET_TIME, |c| c.inst.set_time(t));
        if s == OK {
            *self.inst.t() = t;
            self.check_outputs(&call);
        }
    }

    /// SetContinuousStates of `xs` (their count as `nx`, the array null now and then); an OK
    /// for a wrong count or a null array is a finding. After an OK, the outputs are checked
    /// and the states read back (unnoted) must be the very values set: an integrator takes
    /// them for its own.
    fn set_states(&mut self, xs: &[f64]) {
        let right = self.len(Vector::States);
        let n = xs.len();
        let p = self.rng.maybe_null(xs.as_ptr());
        let call = format!("{}(nx = {n})", self.inst.name("SetContinuousStates"));
        // SAFETY: `n` values or null.
        let s = self.me_call(call.clone(), SET_STATES, |c| unsafe {
            c.inst.set_continuous_states(p, n)
        });
        if s != OK || self.accepted(&call, n, right, p.is_null()) {
            return;
        }
        self.check_outputs(&call);
        let mut back = vec![f64::NAN; n];
        // SAFETY: a buffer of `n` values.
        let read = unsafe { self.inst.get_vector(Vector::States, back.as_mut_ptr(), n) };
        let same = back.iter().zip(xs).all(|(a, b)| a.to_bits() == b.to_bits());
        if read == OK && !same {
            self.findings.wrong(format!(
                "states read back as {back:?} after {call} of {xs:?}"
            ));
        }
    }

    /// An OK for `call` with a count `n` (the FMU's: `right`) or a null array.
    fn accepted(&mut self, call: &str, n: usize, right: usize, null: bool) -> bool {
        let what = if n != right {
            format!("a count of {n} (the FMU has {right})")
        } else if null && n > 0 {
            "a null array".into()
        } else {
            return false;
        };
        self.findings.wrong(format!("{call} accepted {what}"));
        true
    }

    /// Read `v` with a count of `n` into as many NaNs (the array null now and then): the
    /// values after an OK for the right count, each of which must be finite.
    fn read(&mut self, v: Vector, n: usize) -> Option<Vec<f64>> {
        let right = self.len(v);
        let mut xs = vec![f64::NAN; n];
        let p = self.rng.maybe_null_mut(xs.as_mut_ptr());
        let call = format!("{}(nx = {n})", self.inst.vector_name(v));
        let allowed = if v == Vector::Nominals {
            READ_NOMINALS
        } else {
            READ
        };
        // SAFETY: a buffer of `n` values, or null.
        let s = self.me_call(call.clone(), allowed, |c| unsafe {
            c.inst.get_vector(v, p, n)
        });
        if s != OK || self.accepted(&call, n, right, p.is_null()) {
            return None;
        }
        if let Some((i, x)) = xs.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            self.findings
                .non_finite(format!("element {i} = {x} from {call}"));
        }
        Some(xs)
    }

    /// The discrete-state update (out-arguments null now and then when `hostile`); a next
    /// event time defined with OK must be finite.
    fn update(&mut self, hostile: bool) {
        let mut next = None;
        let s = self.me_call(I::UPDATE.into(), UPDATE, |c| {
            let (s, t) = c.inst.update_discrete_states(hostile.then_some(&mut c.rng));
            next = t;
            s
        });
        if let Some(t) = next.filter(|t| s == OK && !t.is_finite()) {
            self.findings
                .non_finite(format!("next event time {t} from {}", I::UPDATE));
        }
    }

    fn enter_continuous_time_mode(&mut self) {
        let call = self.inst.name("EnterContinuousTimeMode");
        let allowed = ENTER_CONTINUOUS_TIME_MODE;
        self.me_call(call, allowed, |c| c.inst.enter_continuous_time_mode());
    }

    /// CompletedIntegratorStep (out-arguments null now and then when `hostile`); the outputs
    /// checked after an OK.
    fn completed(&mut self, no_prior: u8, hostile: bool) {
        let call = format!("{}({no_prior})", self.inst.name("CompletedIntegratorStep"));
        let s = self.me_call(call.clone(), COMPLETED_INTEGRATOR_STEP, |c| {
            let rng = hostile.then_some(&mut c.rng);
            c.inst.completed_integrator_step(no_prior, rng)
        });
        if s == OK {
            self.check_outputs(&call);
        }
    }

    /// One explicit Euler step as an integrator makes it: in Event Mode mostly the event
    /// iteration's end first (the update, EnterContinuousTimeMode), then the states and their
    /// derivatives read, the time advanced by the default step (or a scaled one, or any), the
    /// states moved along the derivatives, the step completed.
    fn integrator_step(&mut self) {
        if self.me_state() == Some(EVENT) && self.rng.chance(0.8) {
            self.update(false);
            self.enter_continuous_time_mode();
        }
        let n = self.len(Vector::States);
        let Some(x) = self.read(Vector::States, n) else {
            return;
        };
        let Some(dx) = self.read(Vector::Derivatives, n) else {
            return;
        };
        let h0 = self.inst.description().step_size;
        let h = match self.rng.below(4) {
            0 | 1 => h0,
            2 => h0 * self.rng.pick(&[1e-3, 10.0, 1e3]),
            _ => self.rng.real(),
        };
        let t = *self.inst.t() + h;
        self.time_to(t);
        let next: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + h * d).collect();
        self.set_states(&next);
        self.completed(1, false);
    }

    /// FMI 3.0's counts of continuous states and event indicators (the out-pointer null now
    /// and then), which must be the description's; in FMI 2.0, a vector read instead.
    fn counts(&mut self) {
        let states = self.rng.chance(0.5);
        let (v, call) = if states {
            (Vector::States, "fmi3GetNumberOfContinuousStates")
        } else {
            (Vector::EventIndicators, "fmi3GetNumberOfEventIndicators")
        };
        let right = self.len(v);
        let mut n = usize::MAX;
        let p = self.rng.maybe_null_mut(&mut n as *mut usize);
        // SAFETY: a valid slot, or null.
        let Some(s) = (unsafe { self.inst.count(states, p) }) else {
            self.read(v, right);
            return;
        };
        self.note(call.into(), s);
        if s == OK && (p.is_null() || n != right) {
            let got = if p.is_null() {
                "a null pointer".into()
            } else {
                format!("{n}")
            };
            self.findings.wrong(format!(
                "{call} returned OK with {got} (the FMU has {right})"
            ));
        }
    }
}

/// Drive a fresh Model Exchange instance into `start` with valid calls.
fn reach<I: Exchanged>(inst: &mut I, start: u8) -> Result<(), String> {
    if start == INSTANTIATED {
        return Ok(());
    }
    inst.enter_initialization()?;
    if start == INIT {
        return Ok(());
    }
    let s = inst.exit_initialization();
    ok(&inst.name("ExitInitializationMode"), s)?;
    if start == EVENT {
        return Ok(());
    }
    ok(I::UPDATE, inst.update_discrete_states(None).0)?;
    let s = inst.enter_continuous_time_mode();
    ok(&inst.name("EnterContinuousTimeMode"), s)
}

/// A serialized state of a co-simulation instance of `fmu` after its initialization: a state
/// an importer may hand a Model Exchange instance by mistake, which it must refuse.
fn co_simulation_state<F: Target>(fmu: &F) -> Option<Vec<u8>> {
    let mut cs = fmu.instantiate().ok()?;
    let bytes = cs
        .reach(State::StepComplete)
        .ok()
        .and_then(|_| cs.serialize());
    cs.free();
    bytes
}

/// One sequence of `calls` random calls from `seed` on a Model Exchange instance of an FMU of
/// either version (see the module's documentation): the findings' text, with the last calls
/// when there are findings.
pub fn sequence<F: Target>(fmu: &F, seed: u64, calls: usize) -> String {
    let (mut inst, mut rng, mut findings) = match open(fmu, Interface::ModelExchange, seed) {
        Ok(opened) => opened,
        Err(text) => return text,
    };
    let start = rng.pick(&[INSTANTIATED, INIT, EVENT, CONTINUOUS, CONTINUOUS]);
    if let Err(e) = reach(&mut inst, start) {
        findings.wrong(format!("cannot reach {}: {e}", state_name(start)));
        return findings.into_text();
    }
    let blobs = if rng.chance(0.3) {
        co_simulation_state(fmu).into_iter().collect()
    } else {
        Vec::new()
    };
    drive(inst, rng, findings, blobs, calls, |ctx| {
        let k = ctx.rng.below(ME_DRAWS + SHARED_DRAWS + F::OWN_DRAWS);
        match k.checked_sub(ME_DRAWS) {
            None => ctx.exchange(k),
            Some(j) if is_do_step(j) => ctx.integrator_step(),
            Some(j) if j < SHARED_DRAWS => ctx.shared(j),
            Some(j) => F::own(ctx, j - SHARED_DRAWS),
        }
    })
}

/// The [`Exchanged`] methods whose entry points FMI 2.0 and 3.0 declare alike (the Model
/// Exchange fields `crate::fmi::entry_points` declares for both versions), `$derivatives` the
/// field of the derivatives' read, for an `Inst` with the fields `fmu` and `c`.
macro_rules! exchanged_alike {
    ($derivatives:ident) => {
        // SAFETY (each call): a live instance; the caller's pointers as the trait requires.
        fn set_time(&mut self, t: f64) -> Status {
            unsafe { (self.fmu.api.set_time)(self.c, t) }
        }
        unsafe fn set_continuous_states(&self, x: *const f64, n: usize) -> Status {
            unsafe { (self.fmu.api.set_continuous_states)(self.c, x, n) }
        }
        unsafe fn get_vector(&self, v: Vector, out: *mut f64, n: usize) -> Status {
            let api = &self.fmu.api;
            let f = match v {
                Vector::States => api.get_continuous_states,
                Vector::Derivatives => api.$derivatives,
                Vector::Nominals => api.get_nominals,
                Vector::EventIndicators => api.get_event_indicators,
            };
            unsafe { f(self.c, out, n) }
        }
        fn enter_event_mode(&self) -> Status {
            unsafe { (self.fmu.api.enter_event_mode)(self.c) }
        }
        fn enter_continuous_time_mode(&self) -> Status {
            unsafe { (self.fmu.api.enter_continuous_time_mode)(self.c) }
        }
    };
}

impl Exchanged for crate::driver::Inst<'_> {
    const DERIVATIVES: &'static str = "fmi2GetDerivatives";
    const UPDATE: &'static str = "fmi2NewDiscreteStates";
    exchanged_alike!(get_derivatives);

    // SAFETY (each call): a live instance; each out-pointer valid or null.
    fn update_discrete_states(&self, mut rng: Option<&mut Rng>) -> (Status, Option<f64>) {
        let mut info = EventInfo::default();
        let p = out(&mut rng, &mut info as *mut EventInfo);
        let s = unsafe { (self.fmu.api.new_discrete_states)(self.c, p) };
        let defined = s == OK && !p.is_null() && info.next_event_time_defined != 0;
        (s, defined.then_some(info.next_event_time))
    }
    fn completed_integrator_step(&self, no_prior: u8, mut rng: Option<&mut Rng>) -> Status {
        let (mut event, mut terminate) = (0, 0);
        let pe = out(&mut rng, &mut event as *mut _);
        let pt = out(&mut rng, &mut terminate as *mut _);
        let f = self.fmu.api.completed_integrator_step;
        unsafe { f(self.c, no_prior.into(), pe, pt) }
    }
    unsafe fn count(&self, _: bool, _: *mut usize) -> Option<Status> {
        None
    }
}

impl Exchanged for crate::fmi3::Inst<'_> {
    const DERIVATIVES: &'static str = "fmi3GetContinuousStateDerivatives";
    const UPDATE: &'static str = "fmi3UpdateDiscreteStates";
    exchanged_alike!(get_continuous_state_derivatives);

    // SAFETY (each call): a live instance; each out-pointer valid or null.
    fn update_discrete_states(&self, mut rng: Option<&mut Rng>) -> (Status, Option<f64>) {
        let mut flags = [0u8; 5];
        let mut next = f64::NAN;
        let [a, b, c, d, e] = flags.each_mut().map(|f| out(&mut rng, f as *mut u8));
        let pn = out(&mut rng, &mut next as *mut f64);
        let f = self.fmu.api.update_discrete_states;
        let s = unsafe { f(self.c, a, b, c, d, e, pn) };
        let defined = s == OK && !e.is_null() && !pn.is_null() && flags[4] != 0;
        (s, defined.then_some(next))
    }
    fn completed_integrator_step(&self, no_prior: u8, mut rng: Option<&mut Rng>) -> Status {
        let (mut event, mut terminate) = (0u8, 0u8);
        let pe = out(&mut rng, &mut event as *mut u8);
        let pt = out(&mut rng, &mut terminate as *mut u8);
        let f = self.fmu.api.completed_integrator_step;
        unsafe { f(self.c, no_prior, pe, pt) }
    }
    unsafe fn count(&self, states: bool, n: *mut usize) -> Option<Status> {
        let api = &self.fmu.api;
        let f = if states {
            api.get_number_of_continuous_states
        } else {
            api.get_number_of_event_indicators
        };
        Some(unsafe { f(self.c, n) })
    }
}
