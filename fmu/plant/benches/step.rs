//! Cost of one AuvPlant communication step of 0.01 s (one RK4 step at the
//! default internal_step), through the C entry point an importer calls.
//!
//! Run: cargo bench -p auv-plant --bench step

use auv_plant::fmi2_exports::*;
use fmi2::types::Status;
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let h = 0.01;
    let steps = 200_000;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let c = C_ABI.instantiate("bench");
        assert_eq!(C_ABI.initialize(c), Status::Ok);
        // A maneuvering vehicle: planes and rudder deflected.
        assert_eq!(C_ABI.set_real(c, "delta_s_cmd", 0.05), Status::Ok);
        assert_eq!(C_ABI.set_real(c, "delta_r_cmd", 0.1), Status::Ok);
        unsafe {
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
