//! Cost of one LqgAutopilot step at its sample time (0.2 s, one sample per step: observer
//! update, disturbance estimate and control law), with the default seed 001 design.
//!
//! Run: cargo bench -p auv-lqg --bench step

use fmi2::testing::StepBench;

fn main() {
    StepBench {
        settings: &[("sample_time", 0.2)],
        inputs: &[("depth_meas", 1.0), ("z_ref", 2.0)],
        ramp: None,
        h: 0.2,
        steps: 1_000_000,
    }
    .print::<auv_lqg::LqgAutopilot>("one sample per step");
}
