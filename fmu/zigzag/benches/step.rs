//! Cost of one ZigzagPilot step at the plant's 0.01 s communication step, the angle changing
//! every step (a decision each time).
//!
//! Run: cargo bench -p auv-zigzag --bench step

use fmi2::testing::StepBench;

fn main() {
    StepBench {
        settings: &[("execute_time", 0.0)],
        inputs: &[],
        ramp: Some(("angle", 1e-6)),
        h: 0.01,
        steps: 1_000_000,
    }
    .print::<auv_zigzag::ZigzagPilot>("the angle changing every step");
}
