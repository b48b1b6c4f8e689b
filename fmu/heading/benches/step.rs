//! Cost of one HeadingAutopilot step at its sample time (0.2 s, one sample per step), turning;
//! and of one read in Initialization Mode (where the layer re-runs the initialization, and the
//! design is kept while the parameters stay the same).
//!
//! Run: cargo bench -p auv-heading --bench step

use auv_heading::{variables::VARIABLES, HeadingAutopilot};
use fmi2::instance::Instance;
use fmi2::testing::StepBench;
use fmi2::variables::Kind;
use fmi2::{vr, Logger, Model};

/// Seconds per fmi2GetReal(K_1) in Initialization Mode, best of 5 runs of `reads`.
fn init_mode_read(reads: usize) -> f64 {
    let guid = fmi2::description::guid(&HeadingAutopilot::INFO, VARIABLES);
    let logger = Logger::new(None, std::ptr::null_mut(), "bench", false);
    let mut inst = Instance::<HeadingAutopilot>::new(logger, 1, &guid).expect("instance");
    inst.setup_experiment(0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("init mode");
    let k1 = [vr(VARIABLES, "K_1")];
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let start = std::time::Instant::now();
        for _ in 0..reads {
            inst.get("get", Kind::Real, &k1, &mut |_, v| {
                std::hint::black_box(v);
            })
            .expect("get");
        }
        best = best.min(start.elapsed().as_secs_f64() / reads as f64);
    }
    best
}

fn main() {
    StepBench {
        settings: &[("sample_time", 0.2)],
        inputs: &[("psi_ref", 0.5)],
        ramp: None,
        h: 0.2,
        steps: 1_000_000,
    }
    .print::<HeadingAutopilot>("one sample per step");
    let reads = 20_000;
    println!(
        "HeadingAutopilot fmi2GetReal(K_1) in Initialization Mode: {:.3} µs per read (best of 5 x {reads})",
        init_mode_read(reads) * 1e6
    );
}
