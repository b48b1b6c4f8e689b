//! LqgAutopilot with variable communication steps and under a hostile caller:
//! any step size samples at t0 + k·Ts; a step of unbounded work is refused before it runs.

use auv_lqg::fmi2_exports::C_ABI;
use auv_lqg::LqgAutopilot;
use fmi2::testing::{steps_around_0_2_s, takes_any_step_size};

/// A depth that moves, so every sample sees a different measurement.
fn depth(t: f64) -> f64 {
    2.0 * (0.7 * t).sin()
}

#[test]
fn steps_that_do_not_divide_sample_time_sample_at_t0_plus_k_ts() {
    for steps in steps_around_0_2_s() {
        takes_any_step_size::<LqgAutopilot>(&[], 0.2, "depth_meas", depth, &steps).unwrap();
    }
}

#[test]
fn a_step_of_unbounded_work_is_refused_not_run() {
    let c = C_ABI.initialized("lqg", &[]);
    C_ABI.assert_refused_up_front(c, 0.0, 1e300, &["delta_s_cmd"]);
    C_ABI.free_instance(c);
}
