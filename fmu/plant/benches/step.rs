//! Cost of one AuvPlant communication step of 0.01 s (one RK4 step at the default
//! `internal_step`), a maneuvering vehicle: planes and rudder deflected. Twice: with the
//! commands held (an open-loop run: the first RK4 stage is the derivative published by the
//! step before) and with the stern plane command changing at every step (a closed loop).
//!
//! Run: cargo bench -p auv-plant --bench step

use fmi2::testing::StepBench;

fn main() {
    let mut bench = StepBench {
        settings: &[("delta_s_cmd", 0.05), ("delta_r_cmd", 0.1)],
        inputs: &[],
        ramp: None,
        h: 0.01,
        steps: 200_000,
    };
    bench.print::<auv_plant::AuvPlant>("commands held");
    bench.ramp = Some(("delta_s_cmd", 2e-7));
    bench.print::<auv_plant::AuvPlant>("stern plane command changing every step");
}
