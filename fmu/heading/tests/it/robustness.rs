//! HeadingAutopilot with variable communication steps and under a hostile caller:
//! any step size samples at t0 + k·Ts; a step of unbounded work is refused before it runs.

use auv_heading::fmi2_exports::C_ABI;
use auv_heading::HeadingAutopilot;
use fmi2::testing::{steps_around_0_2_s, takes_any_step_size};

/// A yaw rate that changes, so every sample sees a different measurement.
fn yaw_rate(t: f64) -> f64 {
    0.05 * (1.3 * t).cos()
}

#[test]
fn steps_that_do_not_divide_sample_time_sample_at_t0_plus_k_ts() {
    for steps in steps_around_0_2_s() {
        takes_any_step_size::<HeadingAutopilot>(&[], 0.2, "yaw_rate_meas", yaw_rate, &steps)
            .unwrap();
    }
}

#[test]
fn a_step_of_unbounded_work_is_refused_not_run() {
    let c = C_ABI.initialized("heading", &[]);
    C_ABI.assert_refused_up_front(c, 0.0, 1e300, &["delta_r_cmd"]);
    C_ABI.free_instance(c);
}
