//! HeadingAutopilot with variable communication steps and under a hostile caller (issue #10):
//! any step size samples at t0 + k·Ts; a step of unbounded work is refused before it runs.

use auv_heading::fmi2_exports::*;
use auv_heading::HeadingAutopilot;
use fmi2::testing::takes_any_step_size;
use fmi2::types::Status;

/// A yaw rate that changes, so every sample sees a different measurement.
fn yaw_rate(t: f64) -> f64 {
    0.05 * (1.3 * t).cos()
}

#[test]
fn issue10_steps_that_do_not_divide_sample_time_sample_at_t0_plus_k_ts() {
    takes_any_step_size::<HeadingAutopilot>(&[], 0.2, "yaw_rate_meas", yaw_rate, &[0.03; 300])
        .unwrap();
    let pattern = [0.03, 0.17, 0.2, 0.45, 0.01, 0.07, 1.0];
    let steps: Vec<f64> = pattern.iter().cycle().take(140).copied().collect();
    takes_any_step_size::<HeadingAutopilot>(&[], 0.2, "yaw_rate_meas", yaw_rate, &steps).unwrap();
}

#[test]
fn issue10_a_step_of_unbounded_work_is_refused_not_run() {
    let c = C_ABI.instantiate("heading");
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    let before = C_ABI.get_real(c, "delta_r_cmd");
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, 1e300, 1) }, Status::Discard);
    assert_eq!(C_ABI.get_real(c, "delta_r_cmd"), before);
    unsafe { fmi2FreeInstance(c) };
}
