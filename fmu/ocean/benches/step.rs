//! Cost of one OceanCurrent step at the plant's 0.01 s communication step, with both
//! Gauss–Markov processes drifting, a tide, and the depth changing before every step (a
//! three-point profile read at a new depth each time, as behind a diving plant).
//!
//! Run: cargo bench -p auv-ocean --bench step

use fmi2::testing::StepBench;

fn main() {
    StepBench {
        settings: &[
            ("points", 3.0),
            ("depth[2]", 20.0),
            ("depth[3]", 50.0),
            ("speed[1]", 0.5),
            ("speed[2]", 0.3),
            ("speed[3]", 0.1),
            ("direction[3]", 1.0),
            ("speed_sigma", 0.05),
            ("direction_sigma", 0.1),
            ("tide_amplitude", 0.2),
        ],
        inputs: &[],
        ramp: Some(("z", 1e-4)),
        h: 0.01,
        steps: 1_000_000,
    }
    .print::<auv_ocean::OceanCurrent>("drifting, tide, a new depth every step");
}
