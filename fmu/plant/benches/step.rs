//! Cost of one AuvPlant communication step of 0.01 s (one RK4 step at the
//! default internal_step), through the C entry point an importer calls.
//!
//! Run: cargo bench -p auv-plant --bench step

use auv_plant::fmi2_exports::*;
use auv_plant::{variables::VARIABLES, AuvPlant};
use fmi2::types::{CallbackFunctions, Status};
use fmi2::{vr, Model};
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::null;
use std::time::Instant;

fn main() {
    let guid = CString::new(fmi2::description::guid(
        &AuvPlant::INFO,
        AuvPlant::VARIABLES,
    ))
    .unwrap();
    let name = CString::new("bench").unwrap();
    let f = CallbackFunctions::none();
    let h = 0.01;
    let steps = 200_000;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        unsafe {
            let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &f, 0, 0);
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            fmi2ExitInitializationMode(c);
            // A maneuvering vehicle: planes and rudder deflected.
            let vrs = [vr(VARIABLES, "delta_s_cmd"), vr(VARIABLES, "delta_r_cmd")];
            fmi2SetReal(c, vrs.as_ptr(), 2, [0.05, 0.1].as_ptr());
            let start = Instant::now();
            for k in 0..steps {
                let st = fmi2DoStep(c, black_box(k as f64 * h), h, 1);
                assert_eq!(st, Status::Ok);
            }
            let per_step = start.elapsed().as_secs_f64() / steps as f64;
            best = best.min(per_step);
            fmi2FreeInstance(c);
        }
    }
    println!(
        "AuvPlant fmi2DoStep(h = 0.01 s): {:.3} µs per step (best of 5 x {steps})",
        best * 1e6
    );
}
