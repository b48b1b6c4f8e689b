//! Seeded random call sequences on the FMI 3.0 entry points, with the FMI 2.0 fuzzer's
//! invalid arguments (unknown value references, null pointers, NaN/inf/huge values, bad step
//! sizes, wrong `nValues`, foreign and stale FMU states, damaged serialized states) plus FMI
//! 3.0's own: references of the wrong type family, `time`, bytes other than 0 and 1 as
//! Booleans, Int64s that fit no Enumeration, the Model Exchange and unavailable functions on a
//! co-simulation instance. A case fails on a crash, a hang, any fmi3Fatal, or a Float64
//! output read back with fmi3OK that is not finite; `auv-hostile fuzz --fmu ID --seed S
//! --cases 1` replays one.

use crate::fmi::{FmuState, OK};
use crate::fmi3::{Fmu, Inst, Vr};
use crate::fuzz::{drive, run_seeds, Ctx, Rng};
use crate::tally::{Findings, Tally};
use std::ffi::{c_char, CString};
use std::time::Duration;

impl Ctx<'_, Inst<'_>> {
    /// Value references: mostly of `kind`, some of any kind, `time`, unknown ones.
    fn vrs(&mut self, kind: &str) -> Vec<Vr> {
        let d = &self.inst.fmu.description;
        let of_kind: Vec<Vr> = d
            .variables
            .iter()
            .filter(|v| v.kind == kind)
            .map(|v| v.vr)
            .collect();
        let end = d.vr_end();
        let n = self.rng.pick(&[0usize, 1, 1, 1, 2, 3]);
        (0..n)
            .map(|_| match self.rng.below(10) {
                0 => end + self.rng.below(3) as Vr,
                1 => u32::MAX,
                2 | 3 => self.rng.below(end as usize) as Vr,
                _ if !of_kind.is_empty() => of_kind[self.rng.below(of_kind.len())],
                _ => self.rng.below(end as usize) as Vr,
            })
            .collect()
    }

    /// `n`, or another count now and then (nValues must equal it).
    fn count(&mut self, n: usize) -> usize {
        if self.rng.chance(0.1) {
            n + 1
        } else {
            n
        }
    }

    /// One random call: a draw picks the function, the group's method makes the call.
    fn step(&mut self) {
        let case = self.rng.below(24);
        match case {
            0..=8 => self.lifecycle(case),
            9..=13 => self.set_or_get(case),
            14..=18 => self.fmu_state(case),
            _ => self.derivatives_logging_and_refused(case),
        }
    }

    /// Draws 0 to 8: initialization, termination, reset and steps.
    fn lifecycle(&mut self, case: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        let h0 = self.inst.fmu.description.step_size;
        let mut flags = [0u8; 5];
        let mut x = 0.0;
        // SAFETY: every array holds as many elements as its count says (or the pointer is
        // null, which the FMU must refuse); `c` is live.
        unsafe {
            match case {
                0 => {
                    let s = (api.enter_initialization_mode)(
                        c,
                        self.rng.below(3) as u8,
                        self.rng.real(),
                        self.rng.real(),
                        self.rng.below(3) as u8,
                        self.rng.real(),
                    );
                    self.note("fmi3EnterInitializationMode".into(), s);
                }
                1 | 2 => {
                    let s = (api.exit_initialization_mode)(c);
                    self.note("fmi3ExitInitializationMode".into(), s);
                }
                3 => {
                    let s = (api.terminate)(c);
                    self.note("fmi3Terminate".into(), s);
                }
                4 => {
                    let s = (api.reset)(c);
                    if s == OK {
                        self.inst.t = 0.0;
                    }
                    self.note("fmi3Reset".into(), s);
                }
                _ => {
                    let (t, h) = self.draw_step(self.inst.t, h0);
                    let [a, b, e, ..] = &mut flags;
                    let (a, b) = (self.rng.maybe_null_mut(a), self.rng.maybe_null_mut(b));
                    let s = (api.do_step)(c, t, h, 1, a, b, e, self.rng.maybe_null_mut(&mut x));
                    let call = format!("fmi3DoStep({t:e}, {h:e})");
                    self.note(call.clone(), s);
                    if s == OK {
                        self.inst.t = t + h;
                        self.check_outputs(&call);
                    }
                }
            }
        }
    }

    /// Draws 9 to 13: setting and getting values of every type.
    fn set_or_get(&mut self, case: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        // SAFETY: every array holds as many elements as its count says (or the pointer is
        // null, which the FMU must refuse); `c` is live.
        unsafe {
            match case {
                9 | 10 => {
                    let vrs = self.vrs("Float64");
                    let xs: Vec<f64> = vrs.iter().map(|_| self.rng.real()).collect();
                    let n = self.count(vrs.len());
                    let s = (api.set_float64)(
                        c,
                        self.rng.maybe_null(vrs.as_ptr()),
                        vrs.len(),
                        self.rng.maybe_null(xs.as_ptr()),
                        n.min(xs.len()),
                    );
                    self.note(format!("fmi3SetFloat64({vrs:?}, {xs:?})"), s);
                }
                11 => {
                    let kind = self
                        .rng
                        .pick(&["Int32", "Enumeration", "Boolean", "String"]);
                    let vrs = self.vrs(kind);
                    let n = vrs.len();
                    let s = match kind {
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
                        _ => {
                            let text = CString::new("x").unwrap();
                            let ps: Vec<*const c_char> = vrs
                                .iter()
                                .map(|_| self.rng.maybe_null(text.as_ptr()))
                                .collect();
                            (api.set_string)(c, vrs.as_ptr(), n, ps.as_ptr(), n)
                        }
                    };
                    self.note(format!("fmi3Set{kind}({vrs:?})"), s);
                }
                _ => {
                    let kind =
                        self.rng
                            .pick(&["Float64", "Int32", "Enumeration", "Boolean", "String"]);
                    let vrs = self.vrs(kind);
                    let n = vrs.len();
                    let pv = self.rng.maybe_null(vrs.as_ptr());
                    let s = match kind {
                        "Float64" => {
                            let mut xs = vec![0.0; n];
                            let nv = self.count(n).min(n);
                            let s = (api.get_float64)(
                                c,
                                pv,
                                n,
                                self.rng.maybe_null_mut(xs.as_mut_ptr()),
                                nv,
                            );
                            if s == OK {
                                let d = &self.inst.fmu.description;
                                for (vr, x) in vrs.iter().zip(&xs) {
                                    let output = d
                                        .variables
                                        .iter()
                                        .any(|v| v.vr == *vr && v.causality == "output");
                                    if output && !x.is_finite() {
                                        self.findings.non_finite(format!(
                                            "vr {vr} = {x} from fmi3GetFloat64"
                                        ));
                                    }
                                }
                            }
                            s
                        }
                        "Int32" => (api.get_int32)(c, pv, n, vec![0; n].as_mut_ptr(), n),
                        "Enumeration" => (api.get_int64)(c, pv, n, vec![0; n].as_mut_ptr(), n),
                        "Boolean" => (api.get_boolean)(c, pv, n, vec![0; n].as_mut_ptr(), n),
                        _ => (api.get_string)(c, pv, n, vec![std::ptr::null(); n].as_mut_ptr(), n),
                    };
                    self.note(format!("fmi3Get{kind}({vrs:?})"), s);
                }
            }
        }
    }

    /// Draws 14 to 18: getting, setting, freeing, serializing and deserializing FMU states.
    fn fmu_state(&mut self, case: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        // SAFETY: every array holds as many elements as its count says (or the pointer is
        // null, which the FMU must refuse); `c` is live.
        unsafe {
            match case {
                14 => {
                    let mut s: FmuState = if self.rng.chance(0.7) {
                        std::ptr::null_mut()
                    } else {
                        self.rng.fmu_state(&self.states, self.inst.c)
                    };
                    let st = (api.get_fmu_state)(c, self.rng.maybe_null_mut(&mut s));
                    if st == OK && !s.is_null() && !self.states.contains(&s) {
                        self.states.push(s);
                    }
                    self.note("fmi3GetFMUState".into(), st);
                }
                15 => {
                    let s = self.rng.fmu_state(&self.states, self.inst.c);
                    let st = (api.set_fmu_state)(c, s);
                    self.note(format!("fmi3SetFMUState({s:p})"), st);
                }
                16 => {
                    let mut s = self.rng.fmu_state(&self.states, self.inst.c);
                    let st = (api.free_fmu_state)(c, self.rng.maybe_null_mut(&mut s));
                    self.note("fmi3FreeFMUState".into(), st);
                }
                17 => {
                    let s = self.rng.fmu_state(&self.states, self.inst.c);
                    let mut size = 0usize;
                    let st = (api.serialized_fmu_state_size)(c, s, &mut size);
                    self.note("fmi3SerializedFMUStateSize".into(), st);
                    if st == OK {
                        let room = if self.rng.chance(0.8) {
                            size
                        } else {
                            self.rng.below(size + 1)
                        };
                        let mut buf = vec![0u8; room.max(1)];
                        let st = (api.serialize_fmu_state)(c, s, buf.as_mut_ptr(), room);
                        self.note(format!("fmi3SerializeFMUState({room} of {size})"), st);
                        if st == OK {
                            buf.truncate(room);
                            self.blobs.push(buf);
                        }
                    }
                }
                _ => {
                    let b = self.rng.damaged(&self.blobs);
                    let mut s: FmuState = std::ptr::null_mut();
                    let st = (api.deserialize_fmu_state)(
                        c,
                        self.rng.maybe_null(b.as_ptr()),
                        b.len(),
                        &mut s,
                    );
                    self.note(format!("fmi3DeserializeFMUState({} bytes)", b.len()), st);
                    if st == OK {
                        self.states.push(s);
                        let st = (api.set_fmu_state)(c, s);
                        self.note("fmi3SetFMUState(deserialized)".into(), st);
                    }
                }
            }
        }
    }

    /// Draws 19 to 23: directional derivatives, debug logging, and the Model Exchange and unavailable functions that a co-simulation instance refuses.
    fn derivatives_logging_and_refused(&mut self, case: usize) {
        let api = self.inst.fmu.api;
        let c = self.inst.c;
        let mut flags = [0u8; 5];
        let mut x = 0.0;
        // SAFETY: every array holds as many elements as its count says (or the pointer is
        // null, which the FMU must refuse); `c` is live.
        unsafe {
            match case {
                19 => {
                    let unknowns = self.vrs("Float64");
                    let knowns = self.vrs("Float64");
                    let seed: Vec<f64> = knowns.iter().map(|_| self.rng.real()).collect();
                    let mut out = vec![0.0; unknowns.len()];
                    let st = (api.get_directional_derivative)(
                        c,
                        unknowns.as_ptr(),
                        unknowns.len(),
                        knowns.as_ptr(),
                        knowns.len(),
                        self.rng.maybe_null(seed.as_ptr()),
                        self.count(seed.len()).min(seed.len()),
                        out.as_mut_ptr(),
                        out.len(),
                    );
                    self.note(
                        format!("fmi3GetDirectionalDerivative({unknowns:?}, {knowns:?})"),
                        st,
                    );
                }
                20 => {
                    let names = ["logAll", "logEvents", "noSuchCategory"];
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
                        self.rng.below(3) as u8,
                        n,
                        self.rng.maybe_null(ps.as_ptr()),
                    );
                    self.note("fmi3SetDebugLogging".into(), st);
                }
                21 => {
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
}

/// fmi3InstantiateCoSimulation with hostile arguments: null or odd names, a wrong or missing
/// token, event mode asked for. Whatever comes back non-null is freed.
fn instantiate_badly(fmu: &Fmu, rng: &mut Rng, findings: &mut Findings) {
    let token = CString::new(fmu.description.token.as_str()).unwrap();
    let names: [&[u8]; 3] = [b"", b"\xff\xfe bad", b"%s%n"];
    let name = CString::new(names[rng.below(names.len())]).unwrap();
    let wrong = CString::new("{not-the-token}").unwrap();
    let name_p = if rng.chance(0.2) {
        std::ptr::null()
    } else {
        name.as_ptr()
    };
    let token_p = match rng.below(4) {
        0 => std::ptr::null(),
        1 => wrong.as_ptr(),
        _ => token.as_ptr(),
    };
    let event_mode = rng.pick(&[0u8, 0, 1, 7]);
    // SAFETY: every pointer is null or valid for the call.
    let c = unsafe {
        (fmu.api.instantiate_co_simulation)(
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
    };
    if !c.is_null() {
        if token_p != token.as_ptr() || event_mode != 0 {
            findings.wrong("fmi3InstantiateCoSimulation accepted a wrong token or event mode");
        }
        // SAFETY: an instance we got.
        unsafe { (fmu.api.free_instance)(c) };
    }
}

/// One sequence of `calls` random calls from `seed`: the findings' text.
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

/// `cases` sequences per FMU, seeds `seed`, `seed + 1`, ...
pub fn run(fmus: &[Fmu], seed: u64, cases: usize, calls: usize, timeout: Duration) -> Tally {
    let id = |f: &Fmu| format!("{} (FMI 3.0)", f.description.model_identifier);
    run_seeds(fmus, id, seed, cases, timeout, |f, s| sequence(f, s, calls))
}
