//! Cost of one ModelFollowingAutopilot step of 0.01 s averaged over a whole 200 s dive of the
//! reference model (maneuver triggered after initialization, so every phase of the maneuver
//! logic and its pull-out predictor is in the average), plant at steady flight: with the
//! 19-state design as `dive_mfc.toml` runs it and with the 30-state design.
//!
//! Run: cargo bench -p auv-mfc --bench step

use auv_mfc::Mfc;
use fmi2::testing::StepBench;

fn main() {
    let mut bench = StepBench {
        settings: &[("control_penalty", 2.0)],
        inputs: &[("maneuver_start", 1.0)],
        ramp: None,
        h: 0.01,
        steps: 20_000,
    };
    bench.print::<Mfc>("200 s dive, 19-state design");
    bench.settings = &[("control_penalty", 2.0), ("design_states", 30.0)];
    bench.print::<Mfc>("200 s dive, 30-state design");
}
