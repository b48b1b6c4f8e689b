//! Seeded random call sequences with invalid arguments: unknown value
//! references, null pointers, NaN/inf/huge/denormal values, zero, negative,
//! tiny and huge step sizes, foreign and stale FMU state pointers, and
//! serialized states that are truncated, bit-flipped or forged with a valid
//! checksum. A case is one sequence on one instance in a child; it fails on
//! a crash, a hang, any fmi2Fatal, or a Real output read back with fmi2OK
//! that is not finite. The seed of each case is printed with any finding,
//! so `auv-hostile fuzz --fmu ID --seed S --cases 1` replays it
//! (`AUV_HOSTILE_TRACE=1` prints each call as it returns, for a hang).
//!
//! The frame of a sequence and the draws both FMI versions share (the calls whose arguments
//! mean the same in FMI 2.0 and 3.0: [`Ctx::shared`]) are here, for any [`Fuzzed`] instance;
//! here too the FMI 2.0 fuzzer's own draws, [`fuzz3`](crate::fuzz3) has the FMI 3.0 one's.

use crate::child;
use crate::description::Description;
use crate::driver::{callbacks, Driven, Inst, State, StateFn};
use crate::fmi::{Fmu, FmuState, Status, FATAL, OK};
use crate::frame;
use crate::me::Exchanged;
use crate::tally::{Findings, Tally};
use auv_numerics::random::{splitmix64, unit};
use std::ffi::{c_char, c_int, CStr, CString};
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

impl Rng {
    /// `n` pointers to the string "x", null now and then.
    pub fn strings(&mut self, n: usize) -> Vec<*const c_char> {
        (0..n).map(|_| self.maybe_null(c"x".as_ptr())).collect()
    }

    /// The instance name and token of a hostile instantiation: a name that is null, empty, not
    /// UTF-8, a format string or plain; a token that is null, wrong or `token`.
    pub fn identity(&mut self, token: &CStr) -> (*const c_char, *const c_char) {
        let names = [c"", c"\xff\xfe bad", c"x", c"%s%n"];
        let name = names[self.below(names.len())];
        let name = if self.chance(0.2) {
            std::ptr::null()
        } else {
            name.as_ptr()
        };
        let token = match self.below(4) {
            0 => std::ptr::null(),
            1 => c"{not-the-token}".as_ptr(),
            _ => token.as_ptr(),
        };
        (name, token)
    }
}

const NASTY_INTEGERS: [c_int; 12] = [0, 1, -1, 2, 3, 7, 13, 19, 30, 1000, c_int::MAX, c_int::MIN];

/// The calls of [`Ctx::shared`] whose arguments differ between the versions, as a version's
/// instance makes them.
pub trait Fuzzed: Driven {
    /// The function that takes the experiment's tolerance, start and stop time:
    /// fmi2SetupExperiment, fmi3EnterInitializationMode.
    const EXPERIMENT: &'static str;
    /// That function with (toleranceDefined, tolerance), startTime, (stopTimeDefined,
    /// stopTime); the Booleans any byte.
    fn experiment(&mut self, tolerance: (u8, f64), start: f64, stop: (u8, f64)) -> Status;
    /// DoStep from `t` by `h`; a version with out-arguments may pass null for some (`rng`).
    fn do_step(&mut self, t: f64, h: f64, rng: &mut Rng) -> Status;
    /// fmi2SetReal / fmi3SetFloat64 of `n` references at `vrs` to the values at `xs`.
    ///
    /// # Safety
    /// `vrs` and `xs` are null or hold `n` elements.
    unsafe fn set_floats(&self, vrs: *const u32, n: usize, xs: *const f64) -> Status;
    /// GetDirectionalDerivative of `unknowns` by `knowns`, the seed at `seed`, into a buffer
    /// of its own.
    ///
    /// # Safety
    /// `seed` is null or holds one value per known.
    unsafe fn derivative(&self, unknowns: &[u32], knowns: &[u32], seed: *const f64) -> Status;
}

/// What a sequence holds between calls, for an instance `I` of either FMI version.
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

/// How many draws the shared calls take: [`Ctx::shared`] gets 0 to `SHARED_DRAWS - 1`.
pub const SHARED_DRAWS: usize = 21;

/// Whether shared draw `k` is a DoStep (which a Model Exchange sequence replaces).
pub fn is_do_step(k: usize) -> bool {
    (4..=7).contains(&k)
}

impl<I: Fuzzed> Ctx<'_, I> {
    /// Record a call and its status (in the version's spelling); a Fatal is a finding.
    pub fn note(&mut self, call: String, status: Status) {
        if status == FATAL {
            self.findings
                .fatal(format!("{call}: {}", crate::driver::last_log()));
        }
        let line = format!("{call} -> {}", self.inst.status_name(status));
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

    /// Value references: mostly of `kind`, some of any variable, any number below the end
    /// (gaps and `time` too), unknown ones.
    pub fn vrs(&mut self, kind: &str) -> Vec<u32> {
        let d = self.inst.description();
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
                2 => any[self.rng.below(any.len())],
                3 => self.rng.below(end as usize) as u32,
                _ if !of_kind.is_empty() => of_kind[self.rng.below(of_kind.len())],
                _ => any[self.rng.below(any.len())],
            })
            .collect()
    }

    /// Shared draw `k`: 0 and 1 ExitInitializationMode, 2 Terminate, 3 Reset, 4 to 7 DoStep,
    /// 8 and 9 setting floats, 10 getting them, 11 to 17 the FMU-state functions
    /// (`Ctx::fmu_state` draw `k - 11`), 18 directional derivatives, 19 debug logging,
    /// 20 the experiment's arguments ([`Fuzzed::experiment`]).
    pub fn shared(&mut self, k: usize) {
        match k {
            0 | 1 => {
                let s = self.inst.exit_initialization();
                self.note(self.inst.name("ExitInitializationMode"), s);
            }
            2 => {
                let s = self.inst.terminate();
                self.note(self.inst.name("Terminate"), s);
            }
            3 => {
                let s = self.inst.reset();
                if s == OK {
                    *self.inst.t() = 0.0;
                }
                self.note(self.inst.name("Reset"), s);
            }
            k if is_do_step(k) => self.do_step(),
            8 | 9 => self.set_floats(),
            10 => self.get_floats(),
            11..=17 => self.fmu_state(k - 11),
            18 => self.derivative(),
            19 => self.debug_logging(),
            _ => {
                let tolerance = (self.rng.below(3) as u8, self.rng.real());
                let start = self.rng.real();
                let stop = (self.rng.below(3) as u8, self.rng.real());
                let s = self.inst.experiment(tolerance, start, stop);
                self.note(I::EXPERIMENT.into(), s);
            }
        }
    }

    /// A DoStep: mostly from the instance's time by the default step, sometimes by a scaled or
    /// a random step, or from a random time; the outputs checked after an OK.
    fn do_step(&mut self) {
        let now = *self.inst.t();
        let h0 = self.inst.description().step_size;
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
        let s = self.inst.do_step(t, h, &mut self.rng);
        let call = format!("{}({t:e}, {h:e})", self.inst.name("DoStep"));
        self.note(call.clone(), s);
        if s == OK {
            *self.inst.t() = t + h;
            self.check_outputs(&call);
        }
    }

    fn set_floats(&mut self) {
        let vrs = self.vrs(I::FLOAT);
        let xs: Vec<f64> = vrs.iter().map(|_| self.rng.real()).collect();
        let (pv, px) = (
            self.rng.maybe_null(vrs.as_ptr()),
            self.rng.maybe_null(xs.as_ptr()),
        );
        // SAFETY: arrays of `vrs.len()` elements, or null.
        let s = unsafe { self.inst.set_floats(pv, vrs.len(), px) };
        let call = format!("{}Set{}({vrs:?}, {xs:?})", I::VERSION.tag(), I::FLOAT);
        self.note(call, s);
    }

    /// Get floats; a non-finite output read with OK is a finding.
    fn get_floats(&mut self) {
        let vrs = self.vrs(I::FLOAT);
        let mut xs = vec![0.0; vrs.len()];
        let (pv, px) = (
            self.rng.maybe_null(vrs.as_ptr()),
            self.rng.maybe_null_mut(xs.as_mut_ptr()),
        );
        // SAFETY: arrays of `vrs.len()` elements, or null.
        let s = unsafe { self.inst.get_floats_raw(pv, vrs.len(), px) };
        let call = format!("{}Get{}", I::VERSION.tag(), I::FLOAT);
        if s == OK {
            let d = self.inst.description();
            for (vr, x) in vrs.iter().zip(&xs) {
                let is_output = d
                    .variables
                    .iter()
                    .any(|v| v.vr == *vr && v.causality == "output" && v.kind == I::FLOAT);
                if is_output && !x.is_finite() {
                    self.findings
                        .non_finite(format!("vr {vr} = {x} from {call}"));
                }
            }
        }
        self.note(format!("{call}({vrs:?})"), s);
    }

    /// FMU-state draw `k`: 0 get, 1 set, 2 free, 3 and 4 serialize, 5 and 6 deserialize (and
    /// set the result now and then).
    fn fmu_state(&mut self, k: usize) {
        let name = |f| self.inst.state_name(f);
        let (get, set, free) = (name(StateFn::Get), name(StateFn::Set), name(StateFn::Free));
        let (size, serialize) = (name(StateFn::Size), name(StateFn::Serialize));
        let deserialize = name(StateFn::Deserialize);
        // SAFETY: every array passed holds as many elements as its count (or the pointer is
        // null, which the FMU must refuse); FMU state pointers go to the FMU unread.
        unsafe {
            match k {
                0 => {
                    let mut s: FmuState = if self.rng.chance(0.7) {
                        std::ptr::null_mut()
                    } else {
                        self.some_state()
                    };
                    let st = self.inst.get_fmu_state(self.rng.maybe_null_mut(&mut s));
                    if st == OK && !s.is_null() && !self.states.contains(&s) {
                        self.states.push(s);
                    }
                    self.note(get.into(), st);
                }
                1 => {
                    let s = self.some_state();
                    let st = self.inst.set_fmu_state(s);
                    self.note(format!("{set}({s:p})"), st);
                }
                2 => {
                    let mut s = self.some_state();
                    let st = self.inst.free_fmu_state(self.rng.maybe_null_mut(&mut s));
                    self.note(free.into(), st);
                }
                3 | 4 => {
                    let s = self.some_state();
                    let mut n = 0usize;
                    let st = self
                        .inst
                        .serialized_size(s, self.rng.maybe_null_mut(&mut n));
                    self.note(size.into(), st);
                    if st == OK {
                        let room = if self.rng.chance(0.8) {
                            n
                        } else {
                            self.rng.below(n + 1)
                        };
                        let mut buf = vec![0u8; room.max(1)];
                        let p = self.rng.maybe_null_mut(buf.as_mut_ptr());
                        let st = self.inst.serialize_into(s, p, room);
                        self.note(format!("{serialize}({room} of {n})"), st);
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
                        self.some_state()
                    };
                    let p = self.rng.maybe_null(b.as_ptr());
                    let st = self.inst.deserialize(p, b.len(), &mut s);
                    self.note(format!("{deserialize}({} bytes)", b.len()), st);
                    if st == OK && !self.states.contains(&s) {
                        self.states.push(s);
                    }
                    if st == OK && self.rng.chance(0.7) {
                        let st = self.inst.set_fmu_state(s);
                        self.note(format!("{set}(deserialized)"), st);
                    }
                }
            }
        }
    }

    /// An FMU state pointer: a live or stale one of those obtained, null, made up, or the
    /// instance itself.
    fn some_state(&mut self) -> FmuState {
        let c = self.inst.component();
        self.rng.fmu_state(&self.states, c)
    }

    fn derivative(&mut self) {
        let unknowns = self.vrs(I::FLOAT);
        let knowns = self.vrs(I::FLOAT);
        let seed: Vec<f64> = knowns.iter().map(|_| self.rng.real()).collect();
        let p = self.rng.maybe_null(seed.as_ptr());
        // SAFETY: one seed value per known, or null.
        let st = unsafe { self.inst.derivative(&unknowns, &knowns, p) };
        let call = self.inst.name("GetDirectionalDerivative");
        self.note(format!("{call}({unknowns:?}, {knowns:?})"), st);
    }

    /// SetDebugLogging with a Boolean of 0, 1 or 2 and up to two categories, known, unknown
    /// or null.
    fn debug_logging(&mut self) {
        let names = [
            c"logAll",
            c"logEvents",
            c"logStatusError",
            c"noSuchCategory",
        ];
        let n = self.rng.below(3);
        let ps: Vec<*const c_char> = (0..n)
            .map(|_| {
                let k = self.rng.below(names.len());
                self.rng.maybe_null(names[k].as_ptr())
            })
            .collect();
        let on = self.rng.below(3) as u8;
        let p = self.rng.maybe_null(ps.as_ptr());
        // SAFETY: `n` pointers to static strings or null, or null.
        let st = unsafe { self.inst.set_debug_logging(on, n, p) };
        self.note(self.inst.name("SetDebugLogging"), st);
    }
}

/// Calls per sequence unless `--calls` says otherwise; a seed replays only
/// with the same count.
pub const DEFAULT_CALLS: usize = 40;

/// A packaged FMU of either version, as the fuzzer instantiates it.
pub trait Target {
    type Inst<'a>: Exchanged
    where
        Self: 'a;
    /// How many draws the version's own calls take: [`Target::own`] gets 0 to
    /// `OWN_DRAWS - 1`, after the [`SHARED_DRAWS`].
    const OWN_DRAWS: usize;
    /// The FMU's name in the report.
    fn id(&self) -> String;
    fn description(&self) -> &Description;
    /// A co-simulation instance with valid arguments.
    fn instantiate(&self) -> Result<Self::Inst<'_>, String>;
    /// A Model Exchange instance with valid arguments.
    fn instantiate_model_exchange(&self) -> Result<Self::Inst<'_>, String>;
    /// Instantiate for `interface` with hostile arguments drawn from `rng`: an instance that
    /// comes back is freed, and a finding if the arguments were wrong.
    fn instantiate_badly(&self, interface: Interface, rng: &mut Rng, findings: &mut Findings);
    /// Make the version's own call of draw `k`.
    fn own(ctx: &mut Ctx<'_, Self::Inst<'_>>, k: usize);
}

/// The interface type an instance is made for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// One sequence of `calls` random calls from `seed` on an FMU of either version: first
/// hostile co-simulation instantiations (from the same seed), then an instance driven to a
/// random start on the legal path, the calls (each a shared or the version's own draw), and
/// its FreeInstance; the findings' text, with the last calls when there are findings.
pub fn sequence<F: Target>(fmu: &F, seed: u64, calls: usize) -> String {
    let (mut inst, mut rng, mut findings) = match open(fmu, Interface::CoSimulation, seed) {
        Ok(opened) => opened,
        Err(text) => return text,
    };
    let start = rng.pick(&[
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepComplete,
    ]);
    if let Err(e) = inst.reach(start) {
        findings.wrong(format!("cannot reach {start:?}: {e}"));
        return findings.into_text();
    }
    drive(inst, rng, findings, Vec::new(), calls, |ctx| {
        let k = ctx.rng.below(SHARED_DRAWS + F::OWN_DRAWS);
        if k < SHARED_DRAWS {
            ctx.shared(k)
        } else {
            F::own(ctx, k - SHARED_DRAWS)
        }
    })
}

/// A sequence's opening: the generator of `seed`, hostile instantiations for `interface` from
/// it, then an instance made for `interface` with valid arguments, and the findings so far;
/// the findings' text when there is no instance.
#[allow(clippy::type_complexity)] // the three parts a sequence goes on with
pub fn open<F: Target>(
    fmu: &F,
    interface: Interface,
    seed: u64,
) -> Result<(F::Inst<'_>, Rng, Findings), String> {
    let mut rng = Rng::new(seed);
    let mut findings = Findings::default();
    fmu.instantiate_badly(interface, &mut rng, &mut findings);
    let inst = match interface {
        Interface::CoSimulation => fmu.instantiate(),
        Interface::ModelExchange => fmu.instantiate_model_exchange(),
    };
    match inst {
        Ok(i) => Ok((i, rng, findings)),
        Err(e) => {
            findings.wrong(e);
            Err(findings.into_text())
        }
    }
}

/// Make `calls` draws (`draw`) on `inst`, the serialized states `blobs` seen already, then
/// free it: the findings' text, with the last calls when there are findings.
pub fn drive<I: Fuzzed>(
    mut inst: I,
    rng: Rng,
    findings: Findings,
    blobs: Vec<Vec<u8>>,
    calls: usize,
    mut draw: impl FnMut(&mut Ctx<'_, I>),
) -> String {
    let mut ctx = Ctx {
        inst: &mut inst,
        rng,
        states: Vec::new(),
        blobs,
        findings,
        trail: Vec::new(),
    };
    for _ in 0..calls {
        draw(&mut ctx);
    }
    let (mut findings, trail) = (ctx.findings, ctx.trail);
    if !findings.is_empty() {
        let tail = trail.len().saturating_sub(6);
        findings.context(format!("last calls: {}", trail[tail..].join("; ")));
    }
    inst.free();
    findings.into_text()
}

/// `cases` sequences per FMU of either version, seeds `seed`, `seed + 1`, ..., each in a
/// child: co-simulation ones ([`sequence`]) or, for the FMUs that declare Model Exchange,
/// Model Exchange ones ([`crate::me::sequence`]).
pub fn run<F: Target>(
    fmus: &[F],
    interface: Interface,
    seed: u64,
    cases: usize,
    calls: usize,
    timeout: Duration,
) -> Tally {
    let mut tally = Tally::default();
    let (kind, case): (_, fn(&F, u64, usize) -> String) = match interface {
        Interface::CoSimulation => ("fuzz", sequence),
        Interface::ModelExchange => ("Model Exchange fuzz", crate::me::sequence),
    };
    for fmu in fmus {
        if interface == Interface::ModelExchange && !fmu.description().model_exchange {
            continue;
        }
        let id = fmu.id();
        for k in 0..cases as u64 {
            let s = seed.wrapping_add(k);
            let outcome = child::run(timeout, || case(fmu, s, calls));
            tally.add(&format!("{id} {kind} seed {s}"), outcome);
        }
    }
    tally
}

impl Fuzzed for Inst<'_> {
    const EXPERIMENT: &'static str = "fmi2SetupExperiment";

    fn do_step(&mut self, t: f64, h: f64, _: &mut Rng) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.fmu.api.do_step)(self.c, t, h, 1) }
    }

    unsafe fn set_floats(&self, vrs: *const u32, n: usize, xs: *const f64) -> Status {
        // SAFETY: a live instance; the caller's arrays.
        unsafe { (self.fmu.api.set_real)(self.c, vrs, n, xs) }
    }

    unsafe fn derivative(&self, unknowns: &[u32], knowns: &[u32], seed: *const f64) -> Status {
        let (u, k) = (unknowns, knowns);
        let mut out = vec![0.0; u.len()];
        let f = self.fmu.api.get_directional_derivative;
        // SAFETY: a live instance; arrays as long as their counts, the seed the caller's.
        unsafe {
            f(
                self.c,
                u.as_ptr(),
                u.len(),
                k.as_ptr(),
                k.len(),
                seed,
                out.as_mut_ptr(),
            )
        }
    }

    fn experiment(&mut self, tolerance: (u8, f64), start: f64, stop: (u8, f64)) -> Status {
        let f = self.fmu.api.setup_experiment;
        let (tolerance_defined, stop_defined) = (c_int::from(tolerance.0), c_int::from(stop.0));
        // SAFETY: a live instance.
        unsafe {
            f(
                self.c,
                tolerance_defined,
                tolerance.1,
                start,
                stop_defined,
                stop.1,
            )
        }
    }
}

impl Ctx<'_, Inst<'_>> {
    /// The FMI 2.0 fuzzer's own draw `k`: 0 and 1 EnterInitializationMode, 2 and 3 setting
    /// Integers and Booleans, 4 Strings, 5 getting values other than Reals, 6 the status
    /// queries, 7 the functions of capabilities the FMUs lack.
    fn own(&mut self, k: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        // SAFETY: every array passed holds as many elements as its count
        // (or the pointer is null, which the FMU must refuse); `c` is live.
        unsafe {
            match k {
                0 | 1 => {
                    let s = (api.enter_initialization_mode)(c);
                    self.note("fmi2EnterInitializationMode".into(), s);
                }
                2 | 3 => {
                    let (kind, set, values): (_, _, &[c_int]) = if k == 2 {
                        ("Integer", api.set_integer, &NASTY_INTEGERS[..])
                    } else {
                        ("Boolean", api.set_boolean, &[0, 1, 2, -1][..])
                    };
                    let vrs = self.vrs(kind);
                    let ks: Vec<c_int> = vrs.iter().map(|_| self.rng.pick(values)).collect();
                    let (pv, pk) = (
                        self.rng.maybe_null(vrs.as_ptr()),
                        self.rng.maybe_null(ks.as_ptr()),
                    );
                    let s = set(c, pv, vrs.len(), pk);
                    self.note(format!("fmi2Set{kind}({vrs:?}, {ks:?})"), s);
                }
                4 => {
                    let vrs = self.vrs("String");
                    let ps = self.rng.strings(vrs.len());
                    let s = (api.set_string)(c, vrs.as_ptr(), vrs.len(), ps.as_ptr());
                    self.note(format!("fmi2SetString({vrs:?})"), s);
                }
                5 => self.get_other(),
                6 => self.status(),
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

    /// fmi2GetInteger, fmi2GetBoolean or fmi2GetString.
    fn get_other(&mut self) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        let kind = self.rng.pick(&["Integer", "Boolean", "String"]);
        let vrs = self.vrs(kind);
        let n = vrs.len();
        let pv = self.rng.maybe_null(vrs.as_ptr());
        let mut ints: Vec<c_int> = vec![0; n];
        let mut strs: Vec<*const c_char> = vec![std::ptr::null(); n];
        let pi = self.rng.maybe_null_mut(ints.as_mut_ptr());
        let ps = self.rng.maybe_null_mut(strs.as_mut_ptr());
        // SAFETY: arrays of `n` elements, or null; `c` is live.
        let s = unsafe {
            match kind {
                "Integer" => (api.get_integer)(c, pv, n, pi),
                "Boolean" => (api.get_boolean)(c, pv, n, pi),
                _ => (api.get_string)(c, pv, n, ps),
            }
        };
        self.note(format!("fmi2Get{kind}({vrs:?})"), s);
    }

    /// One of the fmi2Get*Status functions, of any status kind (some not one).
    fn status(&mut self) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        let kind = self.rng.below(6) as c_int - 1;
        let mut x = 0.0;
        let mut k: c_int = 0;
        let mut st_out: Status = 0;
        let mut p: *const c_char = std::ptr::null();
        // SAFETY: each out-pointer valid or null; `c` is live.
        let st = unsafe {
            match self.rng.below(5) {
                0 => (api.get_status)(c, kind, self.rng.maybe_null_mut(&mut st_out)),
                1 => (api.get_real_status)(c, kind, self.rng.maybe_null_mut(&mut x)),
                2 => (api.get_integer_status)(c, kind, self.rng.maybe_null_mut(&mut k)),
                3 => (api.get_boolean_status)(c, kind, self.rng.maybe_null_mut(&mut k)),
                _ => (api.get_string_status)(c, kind, self.rng.maybe_null_mut(&mut p)),
            }
        };
        self.note(format!("fmi2Get*Status({kind})"), st);
    }
}

/// The [`Target`] items FMI 2.0 and 3.0 write alike, for an `Fmu` with a `description` and
/// an `Inst` made by `Inst::new` and `Inst::new_model_exchange` (each version's own types).
macro_rules! target_alike {
    () => {
        type Inst<'a> = Inst<'a>;

        fn description(&self) -> &$crate::description::Description {
            &self.description
        }

        fn instantiate(&self) -> Result<Inst<'_>, String> {
            Inst::new(self)
        }

        fn instantiate_model_exchange(&self) -> Result<Inst<'_>, String> {
            Inst::new_model_exchange(self)
        }
    };
}
pub(crate) use target_alike;

impl Target for Fmu {
    target_alike!();
    const OWN_DRAWS: usize = 8;

    fn id(&self) -> String {
        self.description.model_identifier.clone()
    }

    /// fmi2Instantiate with hostile arguments: null, empty or non-UTF-8 names, a wrong GUID
    /// or type (mostly the one of `interface`), no callbacks.
    fn instantiate_badly(&self, interface: Interface, rng: &mut Rng, findings: &mut Findings) {
        let guid = CString::new(self.description.token.as_str()).unwrap();
        let (name_p, guid_p) = rng.identity(&guid);
        let cb = callbacks();
        let ty = rng.pick(match interface {
            Interface::CoSimulation => &[0, 1, 1, 2],
            Interface::ModelExchange => &[1, 0, 0, 2],
        });
        let cb_p: *const crate::fmi::Callbacks = if rng.chance(0.2) {
            std::ptr::null()
        } else {
            &cb
        };
        let api = self.api;
        // SAFETY: every pointer is null or valid for the call.
        let c = unsafe { (api.instantiate)(name_p, ty, guid_p, std::ptr::null(), cb_p, 0, 1) };
        if !c.is_null() {
            let accepted = ty == 1 || (ty == 0 && self.description.model_exchange);
            if guid_p != guid.as_ptr() || !accepted {
                findings.wrong("fmi2Instantiate accepted a wrong GUID or fmuType");
            }
            // SAFETY: an instance we got.
            unsafe { (api.free_instance)(c) };
        }
    }

    fn own(ctx: &mut Ctx<'_, Inst<'_>>, k: usize) {
        ctx.own(k)
    }
}
