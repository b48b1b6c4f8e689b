//! Cost of one StateSpace step of 1 ms (seed 002's 3-state pitch model, continuous, exact ZOH
//! computed once for the step), as `seed002_pitch_step.toml` runs it.
//!
//! Run: cargo bench -p auv-statespace --bench step

use fmi2::testing::StepBench;

fn main() {
    StepBench {
        settings: &[
            ("nx", 3.0),
            ("nu", 1.0),
            ("ny", 3.0),
            ("mode", 1.0),
            ("A[1,1]", -0.1472),
            ("A[1,2]", -0.2397),
            ("A[2,1]", 1.0),
            ("A[3,2]", -3.0),
            ("B[1,1]", 0.0589),
            ("C[1,1]", 1.0),
            ("C[2,2]", 1.0),
            ("C[3,3]", 1.0),
        ],
        inputs: &[("u[1]", 0.1)],
        ramp: None,
        h: 0.001,
        steps: 1_000_000,
    }
    .print::<auv_statespace::StateSpace>("3 states, continuous");
}
