//! AuvPlant under a hostile caller, through its C entry points: steps that would
//! take unbounded work are refused before they run, a step below the resolution of t is refused by the layer and changes nothing
//! no-op, and the declared ModelStructure sparsity matches the directional derivatives.

use auv_plant::fmi2_exports::C_ABI;
use auv_plant::{AuvPlant, MAX_SENSOR_DRAWS, MAX_SUBSTEPS};
use fmi2::types::{Component, Status};

/// Refused at t = 0 with the states untouched.
fn assert_refused_up_front(c: Component, h: f64) {
    C_ABI.assert_refused_up_front(c, 0.0, h, &["u"]);
    C_ABI.free_instance(c);
}

#[test]
fn do_step_of_1e6_s_is_refused_not_run() {
    // 10^8 sub-steps of internal_step = 0.01 s.
    assert_refused_up_front(C_ABI.initialized("plant", &[]), 1e6);
}

#[test]
fn u_start_0_then_a_step_of_1e300_s_is_refused_not_run() {
    assert_refused_up_front(C_ABI.initialized("plant", &[("u_start", 0.0)]), 1e300);
}

#[test]
fn internal_step_1e_12_is_refused_by_the_table() {
    C_ABI.assert_set_refused("plant", "internal_step", 1e-12);
}

#[test]
fn the_limit_is_max_substeps() {
    let dt = 1e-3;
    assert_refused_up_front(
        C_ABI.initialized("plant", &[("internal_step", dt)]),
        (MAX_SUBSTEPS + 1) as f64 * dt,
    );
    // Exactly MAX_SUBSTEPS sub-steps: accepted (the vehicle flies straight for 100 s).
    let c = C_ABI.initialized("plant", &[("internal_step", dt)]);
    assert_eq!(C_ABI.do_step(c, 0.0, MAX_SUBSTEPS as f64 * dt), Status::Ok);
    assert!(C_ABI.get_real(c, "x") > 100.0);
    C_ABI.free_instance(c);
}

#[test]
fn a_sensor_period_below_the_smallest_sample_time_is_refused_by_the_table() {
    let e = fmi2::testing::initialized::<AuvPlant>(&[("sensor_period", 1e-300)])
        .err()
        .expect("refused");
    assert!(
        e.contains("parameter sensor_period = 0.0")
            && e.ends_with("1 must be 0 or at least 0.000001"),
        "{e}"
    );
    C_ABI.assert_set_refused("plant", "sensor_period", 1e-300);
    // The smallest one is accepted.
    let c = C_ABI.initialized("plant", &[("sensor_period", 1e-6)]);
    assert_eq!(C_ABI.do_step(c, 0.0, 0.01), Status::Ok);
    C_ABI.free_instance(c);
}

#[test]
fn the_sensor_draws_of_one_step_are_bounded_before_it_runs() {
    let p = 1e-3;
    assert_refused_up_front(
        C_ABI.initialized("plant", &[("sensor_period", p), ("depth_noise", 0.1)]),
        (MAX_SENSOR_DRAWS as f64 + 1.5) * p,
    );
    // MAX_SENSOR_DRAWS instants after instant 0 (drawn at initialization): accepted.
    let c = C_ABI.initialized("plant", &[("sensor_period", p), ("depth_noise", 0.1)]);
    assert_eq!(
        C_ABI.do_step(c, 0.0, MAX_SENSOR_DRAWS as f64 * p),
        Status::Ok
    );
    C_ABI.free_instance(c);
}

#[test]
fn a_step_below_the_resolution_of_t_is_refused_and_changes_nothing() {
    let c = C_ABI.initialized("plant", &[("depth_noise", 0.1)]);
    let mut t = 0.0;
    for _ in 0..3 {
        assert_eq!(C_ABI.do_step(c, t, 0.01), Status::Ok);
        t += 0.01;
    }
    let before = [C_ABI.get_real(c, "z"), C_ABI.get_real(c, "depth_meas")];
    assert_eq!(C_ABI.do_step(c, t, 5e-324), Status::Error);
    let after = [C_ABI.get_real(c, "z"), C_ABI.get_real(c, "depth_meas")];
    assert_eq!(
        before, after,
        "no time passed: no state change and no new noise"
    );
    assert_eq!(C_ABI.do_step(c, t, 0.01), Status::Ok);
    C_ABI.free_instance(c);
}

#[test]
fn declared_zero_dependencies_are_computed_zeros() {
    // Random commands (planes, rudder, rpm, current, buoyancy) stepped 0.5 s between points.
    let checked = fmi2::testing::declared_zeros_are_computed_zeros::<AuvPlant>(
        &[("n_cmd", 1200.0)],
        0.1,
        0.5,
        8,
    )
    .unwrap();
    // 6 derived outputs and 17 state outputs, against 9 inputs and 17 states, 8 points.
    assert_eq!(checked, 8 * (17 * 25 + (26 - 3) + 5 * (26 - 1)));
}
