//! PidAutopilot under a hostile caller and with variable communication steps,
//! through its entry points: any step size samples at t0 + k·Ts, and a step that would take
//! unbounded work is refused before it runs.

use auv_pid::fmi2_exports::C_ABI;
use auv_pid::PidAutopilot;
use fmi2::sampling::MAX_SAMPLES_PER_STEP;
use fmi2::testing::{cycled, takes_any_step_size};
use fmi2::types::{Component, Status};

fn initialized() -> Component {
    let c = C_ABI.initialized("pid", &[("depth_loop", 0.0)]);
    assert_eq!(C_ABI.set_real(c, "theta_ref_in", 0.1), Status::Ok);
    c
}

/// After a step of 0.05 s, a step of `h` is refused before it runs.
fn assert_refused_up_front(h: f64) {
    let c = initialized();
    assert_eq!(C_ABI.do_step(c, 0.0, 0.05), Status::Ok);
    C_ABI.assert_refused_up_front(c, 0.05, h, &["delta_s_cmd"]);
    C_ABI.free_instance(c);
}

#[test]
fn do_step_of_1e300_is_refused_not_run() {
    assert_refused_up_front(1e300);
}

#[test]
fn do_step_of_1e6_s_is_refused_not_run() {
    // 2·10^7 samples of 0.05 s.
    assert_refused_up_front(1e6);
}

#[test]
fn a_step_of_max_samples_runs() {
    let c = initialized();
    let h = MAX_SAMPLES_PER_STEP as f64 * 0.05;
    assert_eq!(C_ABI.do_step(c, 0.0, h), Status::Ok);
    assert_ne!(C_ABI.get_real(c, "delta_s_cmd"), 0.0);
    C_ABI.free_instance(c);
}

/// The pitch reference as a function of time: every sample sees a different value.
fn reference(t: f64) -> f64 {
    0.2 * (3.0 * t).sin()
}

const PITCH_ONLY: [(&str, f64); 2] = [("depth_loop", 0.0), ("sample_time", 0.01)];

#[test]
fn steps_of_3_ms_sample_at_t0_plus_k_ts() {
    let n = takes_any_step_size::<PidAutopilot>(
        &PITCH_ONLY,
        0.01,
        "theta_ref_in",
        reference,
        &[0.003; 400],
    )
    .unwrap();
    assert_eq!(n, 400);
}

#[test]
fn a_variable_step_sequence_samples_at_t0_plus_k_ts() {
    // Shorter than, equal to, between and several times Ts; not aligned to the instants.
    let steps = cycled(
        &[0.003, 0.007, 0.01, 0.025, 0.001, 0.0135, 0.05, 0.0045],
        200,
    );
    takes_any_step_size::<PidAutopilot>(&PITCH_ONLY, 0.01, "theta_ref_in", reference, &steps)
        .unwrap();
}

#[test]
fn a_sample_time_below_one_microsecond_is_refused_by_the_table() {
    C_ABI.assert_set_refused("pid", "sample_time", 1e-300);
}
