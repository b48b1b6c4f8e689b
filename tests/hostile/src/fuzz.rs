//! Seeded random call sequences with invalid arguments: unknown value
//! references, null pointers, NaN/inf/huge/denormal values, zero, negative,
//! tiny and huge step sizes, foreign and stale FMU state pointers, and
//! serialized states that are truncated, bit-flipped or forged with a valid
//! checksum. A case is one sequence on one instance in a child; it fails on
//! a crash, a hang, any fmi2Fatal, or a Real output read back with fmi2OK
//! that is not finite. The seed of each case is printed with any finding,
//! so `auv-hostile fuzz --fmu ID --seed S --cases 1` replays it
//! (`AUV_HOSTILE_TRACE=1` prints each call as it returns, for a hang).

use crate::child;
use crate::driver::Driven;
use crate::driver::{callbacks, last_log, Inst};
use crate::fmi::{status_name, Fmu, FmuState, Status, FATAL, OK};
use crate::frame;
use crate::tally::{Findings, Tally};
use auv_numerics::random::{splitmix64, unit};
use std::ffi::{c_char, c_int, CString};
use std::time::Duration;

/// SplitMix64: small, seedable, good enough to pick cases.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        splitmix64(&mut self.0)
    }
    /// Uniform in `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        unit(self.next_u64()) <= p
    }
    pub fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

pub const NASTY_REALS: [f64; 16] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1.7e308,
    -1.7e308,
    5e-324,
    -1e-17,
    1e-300,
    1e6,
    -1e6,
    1e300,
    0.1,
];

impl Rng {
    /// A Real for an argument: mostly a nasty one, else a plain number of any size.
    pub fn real(&mut self) -> f64 {
        if self.chance(0.6) {
            self.pick(&NASTY_REALS)
        } else {
            let mantissa = self.below(2001) as f64 / 1000.0 - 1.0;
            mantissa * 10f64.powi(self.below(9) as i32 - 4)
        }
    }

    /// `p`, or null now and then.
    pub fn maybe_null<T>(&mut self, p: *const T) -> *const T {
        if self.chance(0.05) {
            std::ptr::null()
        } else {
            p
        }
    }

    pub fn maybe_null_mut<T>(&mut self, p: *mut T) -> *mut T {
        if self.chance(0.05) {
            std::ptr::null_mut()
        } else {
            p
        }
    }

    /// An FMU state pointer: a live or stale one of `states`, null, made up, or the instance
    /// `c` itself.
    pub fn fmu_state(&mut self, states: &[FmuState], c: *mut std::ffi::c_void) -> FmuState {
        match self.below(10) {
            0 => std::ptr::null_mut(),
            1 => 0x1000 as FmuState,
            2 => c,
            _ if !states.is_empty() => states[self.below(states.len())],
            _ => std::ptr::null_mut(),
        }
    }

    /// A serialized state: one of `blobs` (or random bytes), damaged in one of several ways.
    pub fn damaged(&mut self, blobs: &[Vec<u8>]) -> Vec<u8> {
        let mut b = if blobs.is_empty() || self.chance(0.1) {
            (0..self.below(64)).map(|_| self.next_u64() as u8).collect()
        } else {
            blobs[self.below(blobs.len())].clone()
        };
        match self.below(8) {
            0 => {}
            1 if !b.is_empty() => {
                let at = self.below(b.len());
                b[at] ^= 1 << self.below(8);
            }
            2 if !b.is_empty() => {
                let at = self.below(b.len());
                b[at] = self.next_u64() as u8;
                frame::reseal(&mut b);
            }
            3 => b.truncate(self.below(b.len() + 1)),
            4 => {
                let reals = frame::real_offsets(&b);
                if !reals.is_empty() {
                    let at = reals[self.below(reals.len())];
                    let x = self.pick(&NASTY_REALS);
                    b[at..at + 8].copy_from_slice(&x.to_le_bytes());
                    frame::reseal(&mut b);
                }
            }
            5 => {
                if let Some(f) = frame::with_machine(&b, self.next_u64() as u8) {
                    b = f;
                }
            }
            6 => b.extend((0..self.below(16)).map(|_| self.next_u64() as u8)),
            _ => b.clear(),
        }
        b
    }
}

const NASTY_INTEGERS: [c_int; 12] = [0, 1, -1, 2, 3, 7, 13, 19, 30, 1000, c_int::MAX, c_int::MIN];

/// What a sequence holds between calls, for an instance `I` of either FMI version (each
/// version's fuzzer has its own `impl` with its calls).
pub struct Ctx<'b, I> {
    pub inst: &'b mut I,
    pub rng: Rng,
    /// FMU states obtained (some freed again: stale on purpose).
    pub states: Vec<FmuState>,
    /// Serialized states seen.
    pub blobs: Vec<Vec<u8>>,
    pub findings: Findings,
    /// Calls made, for the report.
    pub trail: Vec<String>,
}

impl<I: Driven> Ctx<'_, I> {
    /// Record a call and its status (in the version's spelling); a Fatal is a finding.
    pub fn note(&mut self, call: String, status: Status) {
        if status == FATAL {
            self.findings.fatal(format!("{call}: {}", last_log()));
        }
        let line = format!(
            "{call} -> {}",
            status_name(status).replace("fmi2", &self.inst.name(""))
        );
        if std::env::var_os("AUV_HOSTILE_TRACE").is_some() {
            eprintln!("{line}");
        }
        self.trail.push(line);
    }

    /// Read every float output; count non-finite ones returned with OK.
    pub fn check_outputs(&mut self, after: &str) {
        for (name, x) in self.inst.non_finite_outputs() {
            self.findings
                .non_finite(format!("{name} = {x} after {after}"));
        }
    }

    /// The time and step of a random DoStep: mostly the instance's time `now` and the default
    /// step `h0`, sometimes a scaled or a random step, or a random time.
    pub fn draw_step(&mut self, now: f64, h0: f64) -> (f64, f64) {
        let t = if self.rng.chance(0.8) {
            now
        } else {
            self.rng.real()
        };
        let h = match self.rng.below(4) {
            0 | 1 => h0,
            2 => h0 * self.rng.pick(&[0.5, 2.0, 0.3, 3.0, 1e-3]),
            _ => self.rng.real(),
        };
        (t, h)
    }
}

/// One sequence of `calls` random calls on an instance from `new`: the findings' text. `step`
/// makes one call (the version's fuzzer).
pub fn drive<I: Driven>(
    rng: Rng,
    findings: Findings,
    new: impl FnOnce() -> Result<I, String>,
    free: impl FnOnce(I),
    calls: usize,
    mut step: impl FnMut(&mut Ctx<'_, I>),
) -> String {
    run_sequence(rng, findings, new, free, |inst, rng, findings| {
        let mut ctx = Ctx {
            inst,
            rng,
            states: Vec::new(),
            blobs: Vec::new(),
            findings,
            trail: Vec::new(),
        };
        for _ in 0..calls {
            step(&mut ctx);
        }
        (ctx.findings, ctx.trail)
    })
}

impl Ctx<'_, Inst<'_>> {
    /// Value references for `kind`: mostly real ones, some unknown.
    fn vrs(&mut self, kind: &str) -> Vec<u32> {
        let d = &self.inst.fmu.description;
        let of_kind: Vec<u32> = d
            .variables
            .iter()
            .filter(|v| v.kind == kind)
            .map(|v| v.vr)
            .collect();
        let any: Vec<u32> = d.variables.iter().map(|v| v.vr).collect();
        let end = d.vr_end();
        let n = self.rng.pick(&[0usize, 1, 1, 1, 2, 3, 5]);
        (0..n)
            .map(|_| match self.rng.below(10) {
                0 => end + self.rng.below(5) as u32,
                1 => u32::MAX,
                2 | 3 => any[self.rng.below(any.len())],
                _ if !of_kind.is_empty() => of_kind[self.rng.below(of_kind.len())],
                _ => any[self.rng.below(any.len())],
            })
            .collect()
    }

    /// One random call: a draw picks the function, the group's method makes the call.
    fn step(&mut self) {
        let case = self.rng.below(30);
        match case {
            0..=11 => self.lifecycle(case),
            12..=18 => self.set_or_get(case),
            19..=25 => self.fmu_state(case),
            _ => self.derivatives_status_logging(case),
        }
    }

    /// Draws 0 to 11: setup, mode changes, reset and steps.
    fn lifecycle(&mut self, case: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        let h0 = self.inst.fmu.description.step_size;
        // SAFETY: every array passed holds as many elements as its count
        // (or the pointer is null, which the FMU must refuse); `c` is live.
        unsafe {
            match case {
                0 => {
                    let s = (api.setup_experiment)(
                        c,
                        self.rng.below(2) as c_int,
                        self.rng.real(),
                        self.rng.real(),
                        self.rng.below(2) as c_int,
                        self.rng.real(),
                    );
                    self.note("fmi2SetupExperiment".into(), s);
                }
                1 | 2 => {
                    let s = (api.enter_initialization_mode)(c);
                    self.note("fmi2EnterInitializationMode".into(), s);
                }
                3 | 4 => {
                    let s = (api.exit_initialization_mode)(c);
                    self.note("fmi2ExitInitializationMode".into(), s);
                }
                5 => {
                    let s = (api.terminate)(c);
                    self.note("fmi2Terminate".into(), s);
                }
                6 => {
                    let s = (api.reset)(c);
                    if s == OK {
                        self.inst.t = 0.0;
                    }
                    self.note("fmi2Reset".into(), s);
                }
                _ => {
                    let (t, h) = self.draw_step(self.inst.t, h0);
                    let s = (api.do_step)(c, t, h, 1);
                    let call = format!("fmi2DoStep({t:e}, {h:e})");
                    self.note(call.clone(), s);
                    if s == OK {
                        self.inst.t = t + h;
                        self.check_outputs(&call);
                    }
                }
            }
        }
    }

    /// Draws 12 to 18: setting and getting values of every type.
    fn set_or_get(&mut self, case: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        // SAFETY: every array passed holds as many elements as its count
        // (or the pointer is null, which the FMU must refuse); `c` is live.
        unsafe {
            match case {
                12 | 13 => {
                    let vrs = self.vrs("Real");
                    let xs: Vec<f64> = vrs.iter().map(|_| self.rng.real()).collect();
                    let (pv, px) = (
                        self.rng.maybe_null(vrs.as_ptr()),
                        self.rng.maybe_null(xs.as_ptr()),
                    );
                    let s = (api.set_real)(c, pv, vrs.len(), px);
                    self.note(format!("fmi2SetReal({vrs:?}, {xs:?})"), s);
                }
                14 => {
                    let vrs = self.vrs("Integer");
                    let ks: Vec<c_int> =
                        vrs.iter().map(|_| self.rng.pick(&NASTY_INTEGERS)).collect();
                    let s = (api.set_integer)(
                        c,
                        self.rng.maybe_null(vrs.as_ptr()),
                        vrs.len(),
                        self.rng.maybe_null(ks.as_ptr()),
                    );
                    self.note(format!("fmi2SetInteger({vrs:?}, {ks:?})"), s);
                }
                15 => {
                    let vrs = self.vrs("Boolean");
                    let bs: Vec<c_int> =
                        vrs.iter().map(|_| self.rng.pick(&[0, 1, 2, -1])).collect();
                    let s = (api.set_boolean)(
                        c,
                        self.rng.maybe_null(vrs.as_ptr()),
                        vrs.len(),
                        self.rng.maybe_null(bs.as_ptr()),
                    );
                    self.note(format!("fmi2SetBoolean({vrs:?})"), s);
                }
                16 => {
                    let vrs = self.vrs("String");
                    let text = CString::new("x").unwrap();
                    let ps: Vec<*const c_char> = vrs
                        .iter()
                        .map(|_| self.rng.maybe_null(text.as_ptr()))
                        .collect();
                    let s = (api.set_string)(c, vrs.as_ptr(), vrs.len(), ps.as_ptr());
                    self.note(format!("fmi2SetString({vrs:?})"), s);
                }
                _ => {
                    let kind = self.rng.pick(&["Real", "Integer", "Boolean", "String"]);
                    let vrs = self.vrs(kind);
                    let n = vrs.len();
                    let pv = self.rng.maybe_null(vrs.as_ptr());
                    let mut ints: Vec<c_int> = vec![0; n];
                    let mut strs: Vec<*const c_char> = vec![std::ptr::null(); n];
                    let s = match kind {
                        "Real" => {
                            let mut xs = vec![0.0; n];
                            let s =
                                (api.get_real)(c, pv, n, self.rng.maybe_null_mut(xs.as_mut_ptr()));
                            if s == OK {
                                let d = &self.inst.fmu.description;
                                for (vr, x) in vrs.iter().zip(&xs) {
                                    let is_output = d.variables.iter().any(|v| {
                                        v.vr == *vr && v.causality == "output" && v.kind == "Real"
                                    });
                                    if is_output && !x.is_finite() {
                                        self.findings
                                            .non_finite(format!("vr {vr} = {x} from fmi2GetReal"));
                                    }
                                }
                            }
                            s
                        }
                        "Integer" => {
                            (api.get_integer)(c, pv, n, self.rng.maybe_null_mut(ints.as_mut_ptr()))
                        }
                        "Boolean" => {
                            (api.get_boolean)(c, pv, n, self.rng.maybe_null_mut(ints.as_mut_ptr()))
                        }
                        _ => (api.get_string)(c, pv, n, self.rng.maybe_null_mut(strs.as_mut_ptr())),
                    };
                    self.note(format!("fmi2Get{kind}({vrs:?})"), s);
                }
            }
        }
    }

    /// Draws 19 to 25: getting, setting, freeing, serializing and deserializing FMU states.
    fn fmu_state(&mut self, case: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        // SAFETY: every array passed holds as many elements as its count
        // (or the pointer is null, which the FMU must refuse); `c` is live.
        unsafe {
            match case {
                19 => {
                    let mut s: FmuState = if self.rng.chance(0.7) {
                        std::ptr::null_mut()
                    } else {
                        self.rng.fmu_state(&self.states, self.inst.c)
                    };
                    let st = (api.get_fmu_state)(c, self.rng.maybe_null_mut(&mut s));
                    if st == OK && !s.is_null() && !self.states.contains(&s) {
                        self.states.push(s);
                    }
                    self.note("fmi2GetFMUstate".into(), st);
                }
                20 => {
                    let s = self.rng.fmu_state(&self.states, self.inst.c);
                    let st = (api.set_fmu_state)(c, s);
                    self.note(format!("fmi2SetFMUstate({s:p})"), st);
                }
                21 => {
                    let mut s = self.rng.fmu_state(&self.states, self.inst.c);
                    let st = (api.free_fmu_state)(c, self.rng.maybe_null_mut(&mut s));
                    self.note("fmi2FreeFMUstate".into(), st);
                }
                22 | 23 => {
                    let s = self.rng.fmu_state(&self.states, self.inst.c);
                    let mut size = 0usize;
                    let st =
                        (api.serialized_fmu_state_size)(c, s, self.rng.maybe_null_mut(&mut size));
                    self.note("fmi2SerializedFMUstateSize".into(), st);
                    if st == OK {
                        let room = if self.rng.chance(0.8) {
                            size
                        } else {
                            self.rng.below(size + 1)
                        };
                        let mut buf = vec![0u8; room.max(1)];
                        let st = (api.serialize_fmu_state)(
                            c,
                            s,
                            self.rng.maybe_null_mut(buf.as_mut_ptr().cast()),
                            room,
                        );
                        self.note(format!("fmi2SerializeFMUstate({room} of {size})"), st);
                        if st == OK {
                            buf.truncate(room);
                            self.blobs.push(buf);
                        }
                    }
                }
                _ => {
                    let b = self.rng.damaged(&self.blobs);
                    let mut s: FmuState = if self.rng.chance(0.8) {
                        std::ptr::null_mut()
                    } else {
                        self.rng.fmu_state(&self.states, self.inst.c)
                    };
                    let st = (api.deserialize_fmu_state)(
                        c,
                        self.rng.maybe_null(b.as_ptr().cast()),
                        b.len(),
                        &mut s,
                    );
                    self.note(format!("fmi2DeSerializeFMUstate({} bytes)", b.len()), st);
                    if st == OK && !self.states.contains(&s) {
                        self.states.push(s);
                    }
                    if st == OK && self.rng.chance(0.7) {
                        let st = (api.set_fmu_state)(c, s);
                        self.note("fmi2SetFMUstate(deserialized)".into(), st);
                    }
                }
            }
        }
    }

    /// Draws 26 to 29: directional derivatives, status queries, debug logging, capability functions.
    fn derivatives_status_logging(&mut self, case: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        // SAFETY: every array passed holds as many elements as its count
        // (or the pointer is null, which the FMU must refuse); `c` is live.
        unsafe {
            match case {
                26 => {
                    let unknowns = self.vrs("Real");
                    let knowns = self.vrs("Real");
                    let seed: Vec<f64> = knowns.iter().map(|_| self.rng.real()).collect();
                    let mut out = vec![0.0; unknowns.len()];
                    let st = (api.get_directional_derivative)(
                        c,
                        unknowns.as_ptr(),
                        unknowns.len(),
                        knowns.as_ptr(),
                        knowns.len(),
                        self.rng.maybe_null(seed.as_ptr()),
                        out.as_mut_ptr(),
                    );
                    self.note(
                        format!("fmi2GetDirectionalDerivative({unknowns:?}, {knowns:?})"),
                        st,
                    );
                }
                27 => {
                    let kind = self.rng.below(6) as c_int - 1;
                    let mut x = 0.0;
                    let mut k: c_int = 0;
                    let mut st_out: Status = 0;
                    let mut p: *const c_char = std::ptr::null();
                    let st = match self.rng.below(5) {
                        0 => (api.get_status)(c, kind, self.rng.maybe_null_mut(&mut st_out)),
                        1 => (api.get_real_status)(c, kind, self.rng.maybe_null_mut(&mut x)),
                        2 => (api.get_integer_status)(c, kind, self.rng.maybe_null_mut(&mut k)),
                        3 => (api.get_boolean_status)(c, kind, self.rng.maybe_null_mut(&mut k)),
                        _ => (api.get_string_status)(c, kind, self.rng.maybe_null_mut(&mut p)),
                    };
                    self.note(format!("fmi2Get*Status({kind})"), st);
                }
                28 => {
                    let names = ["logAll", "logEvents", "logStatusError", "noSuchCategory"];
                    let texts: Vec<CString> =
                        names.iter().map(|n| CString::new(*n).unwrap()).collect();
                    let n = self.rng.below(3);
                    let ps: Vec<*const c_char> = (0..n)
                        .map(|_| {
                            let k = self.rng.below(texts.len());
                            self.rng.maybe_null(texts[k].as_ptr())
                        })
                        .collect();
                    let st = (api.set_debug_logging)(
                        c,
                        self.rng.below(2) as c_int,
                        n,
                        self.rng.maybe_null(ps.as_ptr()),
                    );
                    self.note("fmi2SetDebugLogging".into(), st);
                }
                _ => {
                    let st = match self.rng.below(3) {
                        0 => (api.cancel_step)(c),
                        1 => (api.set_real_input_derivatives)(c, &0, 1, &1, &0.0),
                        _ => (api.get_real_output_derivatives)(c, &0, 1, &1, &mut 0.0),
                    };
                    self.note("capability function".into(), st);
                }
            }
        }
    }
}

/// fmi2Instantiate with hostile arguments: null, empty or non-UTF-8 names,
/// a wrong GUID or type, no callbacks. Whatever comes back non-null is freed.
fn instantiate_badly(fmu: &Fmu, rng: &mut Rng, findings: &mut Findings) {
    let guid = CString::new(fmu.description.token.as_str()).unwrap();
    let names: [&[u8]; 4] = [b"", b"\xff\xfe bad", b"x", b"%s%n"];
    let name = CString::new(names[rng.below(names.len())]).unwrap();
    let wrong = CString::new("{not-the-guid}").unwrap();
    let cb = callbacks();
    let name_p = if rng.chance(0.2) {
        std::ptr::null()
    } else {
        name.as_ptr()
    };
    let guid_p = match rng.below(4) {
        0 => std::ptr::null(),
        1 => wrong.as_ptr(),
        _ => guid.as_ptr(),
    };
    let ty = rng.pick(&[0, 1, 1, 2]);
    let cb_p: *const crate::fmi::Callbacks = if rng.chance(0.2) {
        std::ptr::null()
    } else {
        &cb
    };
    // SAFETY: every pointer is null or valid for the call.
    let c = unsafe { (fmu.api.instantiate)(name_p, ty, guid_p, std::ptr::null(), cb_p, 0, 1) };
    if !c.is_null() {
        let accepted = ty == 1 || (ty == 0 && fmu.description.model_exchange);
        if guid_p != guid.as_ptr() || !accepted {
            findings.wrong("fmi2Instantiate accepted a wrong GUID or fmuType");
        }
        // SAFETY: an instance we got.
        unsafe { (fmu.api.free_instance)(c) };
    }
}

/// Calls per sequence unless `--calls` says otherwise; a seed replays only
/// with the same count.
pub const DEFAULT_CALLS: usize = 40;

/// One sequence of `calls` random calls from seed `seed`: the findings' text.
pub fn sequence(fmu: &Fmu, seed: u64, calls: usize) -> String {
    let mut rng = Rng::new(seed);
    let mut findings = Findings::default();
    instantiate_badly(fmu, &mut rng, &mut findings);
    drive(
        rng,
        findings,
        || Inst::new(fmu),
        Inst::free,
        calls,
        |c| c.step(),
    )
}

/// The frame of a sequence of either FMI version: an instance from `new`, driven to a random
/// start on the legal path, then `go` (the random calls: the findings and the calls made),
/// then `free`; the findings' text, with the last calls when there are findings.
pub fn run_sequence<I: Driven>(
    mut rng: Rng,
    mut findings: Findings,
    new: impl FnOnce() -> Result<I, String>,
    free: impl FnOnce(I),
    go: impl FnOnce(&mut I, Rng, Findings) -> (Findings, Vec<String>),
) -> String {
    let mut inst = match new() {
        Ok(i) => i,
        Err(e) => {
            findings.wrong(e);
            return findings.into_text();
        }
    };
    let start = rng.pick(&[
        crate::driver::State::Instantiated,
        crate::driver::State::InitializationMode,
        crate::driver::State::StepComplete,
        crate::driver::State::StepComplete,
    ]);
    if let Err(e) = inst.reach(start) {
        findings.wrong(format!("cannot reach {start:?}: {e}"));
        return findings.into_text();
    }
    let (mut findings, trail) = go(&mut inst, rng, findings);
    if !findings.is_empty() {
        let tail = trail.len().saturating_sub(6);
        findings.context(format!("last calls: {}", trail[tail..].join("; ")));
    }
    free(inst);
    findings.into_text()
}

/// `cases` sequences per FMU, seeds `seed`, `seed + 1`, ...
pub fn run(fmus: &[Fmu], seed: u64, cases: usize, calls: usize, timeout: Duration) -> Tally {
    let id = |f: &Fmu| f.description.model_identifier.clone();
    run_seeds(fmus, id, seed, cases, timeout, |f, s| sequence(f, s, calls))
}

/// `cases` sequences per FMU of either version (`id` names it), seeds `seed`, `seed + 1`,
/// ..., each in a child.
pub fn run_seeds<F>(
    fmus: &[F],
    id: impl Fn(&F) -> String,
    seed: u64,
    cases: usize,
    timeout: Duration,
    sequence: impl Fn(&F, u64) -> String,
) -> Tally {
    let mut tally = Tally::default();
    for fmu in fmus {
        let id = id(fmu);
        for k in 0..cases as u64 {
            let s = seed.wrapping_add(k);
            let outcome = child::run(timeout, || sequence(fmu, s));
            tally.add(&format!("{id} fuzz seed {s}"), outcome);
        }
    }
    tally
}
