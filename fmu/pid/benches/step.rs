//! Cost of one PidAutopilot step at its sample time (0.05 s, one sample per step, as
//! `dive_pid.toml` runs it with decimation 5), tracking a depth change.
//!
//! Run: cargo bench -p auv-pid --bench step

use fmi2::testing::StepBench;

fn main() {
    StepBench {
        settings: &[("sample_time", 0.05), ("z", 10.0), ("z_ref", 10.0)],
        inputs: &[("z_ref", 20.0), ("psi_ref", 0.5)],
        ramp: None,
        h: 0.05,
        steps: 1_000_000,
    }
    .print::<auv_pid::PidAutopilot>("one sample per step");
}
