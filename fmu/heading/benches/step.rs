//! Cost of one HeadingAutopilot step at its sample time (0.2 s, one sample per step), turning.
//!
//! Run: cargo bench -p auv-heading --bench step

use fmi2::testing::StepBench;

fn main() {
    StepBench {
        settings: &[("sample_time", 0.2)],
        inputs: &[("psi_ref", 0.5)],
        ramp: None,
        h: 0.2,
        steps: 1_000_000,
    }
    .print::<auv_heading::HeadingAutopilot>("one sample per step");
}
