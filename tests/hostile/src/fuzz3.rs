//! Seeded random call sequences on the FMI 3.0 entry points: the draws [`fuzz`](crate::fuzz)
//! shares between the versions (unknown value references, null pointers, NaN/inf/huge values,
//! bad step sizes, foreign and stale FMU states, damaged serialized states) plus FMI 3.0's
//! own: references of the wrong type family, `time`, bytes other than 0 and 1 as Booleans,
//! Int64s that fit no Enumeration, the Model Exchange and unavailable functions on a
//! co-simulation instance. A case fails on a crash, a hang, any fmi3Fatal, or a Float64
//! output read back with fmi3OK that is not finite; `auv-hostile fuzz --fmu ID --seed S
//! --cases 1` replays one.

use crate::fmi::Status;
use crate::fmi3::{log_message, Fmu, Inst, LogMessage};
use crate::fuzz::{target_alike, Ctx, Fuzzed, Interface, Rng, Target};
use crate::tally::Findings;
use std::ffi::CString;

impl Fuzzed for Inst<'_> {
    const EXPERIMENT: &'static str = "fmi3EnterInitializationMode";

    fn do_step(&mut self, t: f64, h: f64, rng: &mut Rng) -> Status {
        let mut flags = [0u8; 3];
        let mut last = 0.0;
        let [a, b, e] = &mut flags;
        let (a, b) = (rng.maybe_null_mut(a), rng.maybe_null_mut(b));
        let last = rng.maybe_null_mut(&mut last);
        // SAFETY: a live instance; each out-pointer valid or null.
        unsafe { (self.fmu.api.do_step)(self.c, t, h, 1, a, b, e, last) }
    }

    unsafe fn set_floats(&self, vrs: *const u32, n: usize, xs: *const f64) -> Status {
        // SAFETY: a live instance; the caller's arrays, as many values as references.
        unsafe { (self.fmu.api.set_float64)(self.c, vrs, n, xs, n) }
    }

    unsafe fn derivative(&self, unknowns: &[u32], knowns: &[u32], seed: *const f64) -> Status {
        let (u, k) = (unknowns, knowns);
        let (nu, nk) = (u.len(), k.len());
        let mut out = vec![0.0; nu];
        let f = self.fmu.api.get_directional_derivative;
        // SAFETY: a live instance; arrays as long as their counts, the seed the caller's.
        unsafe {
            f(
                self.c,
                u.as_ptr(),
                nu,
                k.as_ptr(),
                nk,
                seed,
                nk,
                out.as_mut_ptr(),
                nu,
            )
        }
    }

    fn experiment(&mut self, tolerance: (u8, f64), start: f64, stop: (u8, f64)) -> Status {
        let f = self.fmu.api.enter_initialization_mode;
        // SAFETY: a live instance.
        unsafe { f(self.c, tolerance.0, tolerance.1, start, stop.0, stop.1) }
    }
}

impl Ctx<'_, Inst<'_>> {
    /// The FMI 3.0 fuzzer's own draw `k`: 0 setting values other than Float64s, 1 getting
    /// them, 2 a Model Exchange function, 3 a function a co-simulation instance of these FMUs
    /// does not have.
    fn own(&mut self, k: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        let mut flags = [0u8; 5];
        let mut x = 0.0;
        // SAFETY: every array holds as many elements as its count says (or the pointer is
        // null, which the FMU must refuse); `c` is live.
        unsafe {
            match k {
                0 | 1 => {
                    let kind = self
                        .rng
                        .pick(&["Int32", "Enumeration", "Boolean", "String"]);
                    let vrs = self.vrs(kind);
                    if k == 0 {
                        self.set_other(kind, &vrs)
                    } else {
                        self.get_other(kind, &vrs)
                    }
                }
                2 => {
                    let st = match self.rng.below(6) {
                        0 => (api.set_time)(c, self.rng.real()),
                        1 => (api.set_continuous_states)(c, &x, 1),
                        2 => (api.get_continuous_state_derivatives)(c, &mut x, 1),
                        3 => (api.enter_event_mode)(c),
                        4 => {
                            let [a, b, c2, d, e] = &mut flags;
                            (api.update_discrete_states)(c, a, b, c2, d, e, &mut x)
                        }
                        _ => (api.enter_continuous_time_mode)(c),
                    };
                    self.note("Model Exchange function".into(), st);
                }
                _ => {
                    let st = match self.rng.below(5) {
                        0 => (api.enter_step_mode)(c),
                        1 => (api.get_output_derivatives)(c, &0, 1, &1, &mut x, 1),
                        2 => (api.enter_configuration_mode)(c),
                        3 => (api.get_clock)(c, &0, 1, &mut 0),
                        _ => (api.evaluate_discrete_states)(c),
                    };
                    self.note("unavailable function".into(), st);
                }
            }
        }
    }

    /// fmi3SetInt32, fmi3SetInt64 (of an Enumeration), fmi3SetBoolean or fmi3SetString of
    /// `vrs`, with out-of-range Int64s and Booleans other than 0 and 1.
    fn set_other(&mut self, kind: &str, vrs: &[u32]) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        let n = vrs.len();
        // SAFETY: arrays of `n` elements (the values' pointer sometimes null); `c` is live.
        let s = unsafe {
            match kind {
                "Int32" => {
                    let ks: Vec<i32> = vrs
                        .iter()
                        .map(|_| self.rng.next_u64() as i32 % 40)
                        .collect();
                    (api.set_int32)(c, vrs.as_ptr(), n, self.rng.maybe_null(ks.as_ptr()), n)
                }
                "Enumeration" => {
                    let ks: Vec<i64> = vrs
                        .iter()
                        .map(|_| self.rng.pick(&[0i64, 1, 2, 3, -1, i64::MAX, 1 << 33]))
                        .collect();
                    (api.set_int64)(c, vrs.as_ptr(), n, self.rng.maybe_null(ks.as_ptr()), n)
                }
                "Boolean" => {
                    let bs: Vec<u8> = vrs
                        .iter()
                        .map(|_| self.rng.pick(&[0u8, 1, 2, 255]))
                        .collect();
                    (api.set_boolean)(c, vrs.as_ptr(), n, bs.as_ptr(), n)
                }
                _ => (api.set_string)(c, vrs.as_ptr(), n, self.rng.strings(n).as_ptr(), n),
            }
        };
        self.note(format!("fmi3Set{kind}({vrs:?})"), s);
    }

    /// fmi3GetInt32, fmi3GetInt64 (of an Enumeration), fmi3GetBoolean or fmi3GetString of
    /// `vrs`.
    fn get_other(&mut self, kind: &str, vrs: &[u32]) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        let n = vrs.len();
        let pv = self.rng.maybe_null(vrs.as_ptr());
        // SAFETY: arrays of `n` elements (the references' pointer sometimes null); `c` is live.
        let s = unsafe {
            match kind {
                "Int32" => (api.get_int32)(c, pv, n, vec![0; n].as_mut_ptr(), n),
                "Enumeration" => (api.get_int64)(c, pv, n, vec![0; n].as_mut_ptr(), n),
                "Boolean" => (api.get_boolean)(c, pv, n, vec![0; n].as_mut_ptr(), n),
                _ => (api.get_string)(c, pv, n, vec![std::ptr::null(); n].as_mut_ptr(), n),
            }
        };
        self.note(format!("fmi3Get{kind}({vrs:?})"), s);
    }
}

impl Target for Fmu {
    target_alike!();
    const OWN_DRAWS: usize = 4;

    fn id(&self) -> String {
        format!("{} (FMI 3.0)", self.description.model_identifier)
    }

    /// fmi3InstantiateCoSimulation or fmi3InstantiateModelExchange (`interface`) with hostile
    /// arguments: null or odd names, a wrong or missing token; for co-simulation event mode
    /// asked for, for Model Exchange any bytes as Booleans and no logger now and then.
    fn instantiate_badly(&self, interface: Interface, rng: &mut Rng, findings: &mut Findings) {
        let token = CString::new(self.description.token.as_str()).unwrap();
        let (name_p, token_p) = rng.identity(&token);
        let event_mode = rng.pick(&[0u8, 0, 1, 7]);
        let (function, c) = match interface {
            Interface::CoSimulation => ("fmi3InstantiateCoSimulation", unsafe {
                // SAFETY: every pointer is null or valid for the call.
                (self.api.instantiate_co_simulation)(
                    name_p,
                    token_p,
                    std::ptr::null(),
                    0,
                    1,
                    event_mode,
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null_mut(),
                    None,
                    std::ptr::null(),
                )
            }),
            Interface::ModelExchange => {
                let logger = rng.chance(0.8).then_some(log_message as LogMessage);
                ("fmi3InstantiateModelExchange", unsafe {
                    // SAFETY: every pointer is null or valid for the call.
                    (self.api.instantiate_model_exchange)(
                        name_p,
                        token_p,
                        std::ptr::null(),
                        event_mode,
                        rng.pick(&[0u8, 1, 2, 255]),
                        std::ptr::null_mut(),
                        logger,
                    )
                })
            }
        };
        if !c.is_null() {
            let bad_mode = event_mode != 0 && interface == Interface::CoSimulation;
            if token_p != token.as_ptr() || bad_mode {
                findings.wrong(format!("{function} accepted a wrong token or event mode"));
            }
            // SAFETY: an instance we got.
            unsafe { (self.api.free_instance)(c) };
        }
    }

    fn own(ctx: &mut Ctx<'_, Inst<'_>>, k: usize) {
        ctx.own(k)
    }
}
