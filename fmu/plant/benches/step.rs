//! Cost of one AuvPlant communication step of 0.01 s (one RK4 step at the default
//! `internal_step`), a maneuvering vehicle: planes and rudder deflected. Twice: with the
//! commands held (an open-loop run: the first RK4 stage is the derivative published by the
//! step before) and with the stern plane command changing at every step (a closed loop).
//!
//! Then the same step through the C entry points of both versions, `fmi2DoStep` and
//! `fmi3DoStep` on one instance each, in alternating rounds so that both see the same machine
//! load: the median of the per-round ratio 3.0 / 2.0 (the FMI 3.0 step must be within 5 % of
//! the 2.0 one).
//!
//! Run: cargo bench -p auv-plant --bench step
//! (`-- abi [STEPS]`: only the 2.0 / 3.0 comparison, STEPS per round; under
//! `valgrind --tool=callgrind --toggle-collect=fmi2DoStep --toggle-collect=fmi3DoStep` the
//! instruction counts of the two entry points compare without the machine's load.)

use auv_plant::fmi3_exports as x3;
use auv_plant::{fmi2_exports, AuvPlant};
use fmi2::testing::StepBench;
use fmi2::types::Status;
use fmi2::{Model, Vr};
use fmi3::types::Instance3;
use std::ffi::CString;
use std::time::Instant;

const SETTINGS: &[(&str, f64)] = &[("delta_s_cmd", 0.05), ("delta_r_cmd", 0.1)];
const H: f64 = 0.01;

fn vr(name: &str) -> Vr {
    fmi2::variables::vr_by_name(AuvPlant::VARIABLES, name).expect("an AuvPlant variable")
}

/// An FMI 3.0 co-simulation instance with `SETTINGS`, initialized at t = 0.
fn fmi3_instance() -> Instance3 {
    let name = CString::new("bench").unwrap();
    let token = CString::new(fmi3::description::instantiation_token(
        &AuvPlant::INFO,
        AuvPlant::VARIABLES,
    ))
    .unwrap();
    // SAFETY: valid strings; no logger; the instance is used by this bench only.
    unsafe {
        let c = x3::fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        for &(n, x) in SETTINGS {
            assert_eq!(x3::fmi3SetFloat64(c, &vr(n), 1, &x, 1), Status::Ok);
        }
        assert_eq!(
            x3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            Status::Ok
        );
        assert_eq!(x3::fmi3ExitInitializationMode(c), Status::Ok);
        c
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let only_abi = args.first().is_some_and(|a| a == "abi");
    if !only_abi {
        let mut bench = StepBench {
            settings: SETTINGS,
            inputs: &[],
            ramp: None,
            h: H,
            steps: 200_000,
        };
        bench.print::<AuvPlant>("commands held");
        bench.ramp = Some(("delta_s_cmd", 2e-7));
        bench.print::<AuvPlant>("stern plane command changing every step");
    }
    let steps = match args.get(1) {
        Some(n) if only_abi => n.parse().expect("STEPS is a number"),
        _ => 20_000u64,
    };

    let abi = fmi2_exports::C_ABI;
    let c2 = abi.initialized("bench", SETTINGS);
    let c3 = fmi3_instance();
    let rounds = 21;
    let (mut n2, mut n3) = (0u64, 0u64);
    let mut ratios = Vec::with_capacity(rounds);
    let (mut flags, mut last) = ([0u8; 3], 0.0);
    for round in 0..rounds {
        let mut fmi2_steps = || {
            let start = Instant::now();
            for _ in 0..steps {
                assert_eq!(abi.do_step(c2, n2 as f64 * H, H), Status::Ok);
                n2 += 1;
            }
            start.elapsed().as_secs_f64()
        };
        let mut fmi3_steps = || {
            let start = Instant::now();
            for _ in 0..steps {
                let [a, b, e] = &mut flags;
                // SAFETY: a live instance and valid out-arguments.
                let s = unsafe { x3::fmi3DoStep(c3, n3 as f64 * H, H, 1, a, b, e, &mut last) };
                assert_eq!(s, Status::Ok);
                n3 += 1;
            }
            start.elapsed().as_secs_f64()
        };
        // Every other round 3.0 goes first, so neither version always meets a warm cache.
        let (t2, t3) = if round % 2 == 0 {
            (fmi2_steps(), fmi3_steps())
        } else {
            let t3 = fmi3_steps();
            (fmi2_steps(), t3)
        };
        ratios.push(t3 / t2);
    }
    ratios.sort_by(f64::total_cmp);
    println!(
        "AuvPlant fmi3DoStep / fmi2DoStep (h = {H} s, commands held): median ratio {:.3} over {rounds} alternating rounds of {steps} steps (range {:.3} to {:.3})",
        ratios[rounds / 2],
        ratios[0],
        ratios[rounds - 1]
    );
    abi.free_instance(c2);
    // SAFETY: the instance is not used again.
    unsafe { x3::fmi3FreeInstance(c3) };
}
