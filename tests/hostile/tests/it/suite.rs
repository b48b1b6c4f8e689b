//! The hostile-caller suite as tests: each runs the `auv-hostile` binary
//! (single-threaded, it forks a child per case) on the packaged FMUs, both
//! their FMI 2.0 and their FMI 3.0 archives, and passes when it reports 0
//! crashes, 0 hangs, 0 fatal statuses, 0 non-finite outputs with OK and 0
//! statuses the state table forbids.
//!
//! Package the FMUs first (`cargo run -p auv-harness -- package`, as
//! `tests/run.sh` does). `AUV_HOSTILE_CASES` sets the fuzz budget per FMU
//! (default 40 sequences of 40 calls, 2000 for the cheaper Model Exchange sequences of
//! `fuzz_model_exchange`); e.g. `AUV_HOSTILE_CASES=20000`.

use std::process::Command;

/// Run the suite's binary; panics with its report unless it found nothing.
fn hostile(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_auv-hostile"))
        .args(args)
        .output()
        .expect("the auv-hostile binary runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let summary = stdout.lines().last().unwrap_or("");
    eprintln!("{summary}");
    assert!(
        out.status.success(),
        "auv-hostile {}: {}\n{stdout}{}",
        args.join(" "),
        out.status,
        stderr
            .lines()
            .filter(|l| l.starts_with("auv-hostile"))
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn illegal_call_matrix() {
    hostile(&["matrix"]);
}

macro_rules! fuzz {
    ($($test:ident: $fmu:literal $(, ignore = $why:literal)?;)*) => {$(
        #[test]
        $(#[ignore = $why])?
        fn $test() {
            hostile(&["fuzz", "--fmu", $fmu]);
        }
    )*};
}

fuzz! {
    fuzz_auv_plant: "AuvPlant";
    fuzz_pid_autopilot: "PidAutopilot";
    fuzz_lqg_autopilot: "LqgAutopilot";
    fuzz_heading_autopilot: "HeadingAutopilot";
    fuzz_model_following_autopilot: "ModelFollowingAutopilot";
    fuzz_state_space: "StateSpace";
    fuzz_ocean_current: "OceanCurrent";
    fuzz_zigzag_pilot: "ZigzagPilot";
}

/// Model Exchange instances of the FMUs that declare `<ModelExchange>`, both versions
/// (`auv_hostile::me`): 2000 sequences of 40 calls per version from the runner's seed (1
/// unless `AUV_HOSTILE_SEED` says otherwise), a few seconds; `AUV_HOSTILE_CASES` overrides
/// the count as for the co-simulation fuzz tests.
#[test]
fn fuzz_model_exchange() {
    let cases = std::env::var("AUV_HOSTILE_CASES").unwrap_or_else(|_| "2000".into());
    hostile(&["fuzz", "--interface", "me", "--cases", &cases]);
}

macro_rules! regressions {
    ($($name:ident $(, ignore = $why:literal)?;)*) => {$(
        #[test]
        $(#[ignore = $why])?
        fn $name() {
            hostile(&["regress", stringify!($name)]);
        }
    )*};
}

regressions! {
    plant_huge_step_is_refused;
    plant_tiny_internal_step_is_refused;
    plant_zero_speed_huge_step_is_refused;
    pid_huge_step_is_refused;
    pid_step_of_1e6_is_refused;
    mfc_huge_step_is_refused;
    statespace_tiny_sample_time_is_refused;
    statespace_subprecision_step_is_not_fatal;
    mfc_subprecision_step_is_not_fatal;
    pid_takes_any_step_size;
    lqg_takes_any_step_size;
    heading_takes_any_step_size;
    statespace_state_with_invalid_parameters_is_refused;
    plant_state_with_a_tiny_sensor_period_is_refused;
    restored_non_finite_value_is_refused;
    model_state_layout_is_versioned;
    garbage_state_leaves_instance_usable;
    pid_huge_kd_pitch_gives_no_non_finite_output;
    heading_huge_yaw_rate_gives_no_non_finite_output;
    status_kinds_discard_missing_functions_error;
    terminate_is_refused_in_the_error_state;
    free_instance_frees_unfreed_states;
    input_a_hair_outside_its_range_is_clamped;
    parameter_outside_its_range_is_refused;
    bad_instance_names_are_logged;
    foreign_state_pointers_are_refused;
    heading_designs_once_per_parameter_set;
    heading_fuzz_seed_1519;
    heading_fuzz_seed_1913;
    heading_state_without_a_design_steps_to_an_error;
    heading_absurd_observer_weight_is_an_error_not_fatal;
    heading_absurd_lqr_weight_is_an_error_not_fatal;
    plant_time_far_ahead_counts_no_sensor_instants_for_ever;
}

/// Every named case of the runner has a test here.
#[test]
fn every_regression_case_has_a_test() {
    let out = Command::new(env!("CARGO_BIN_EXE_auv-hostile"))
        .arg("list")
        .output()
        .expect("the auv-hostile binary runs");
    let listed = String::from_utf8_lossy(&out.stdout);
    let here = include_str!("suite.rs");
    for line in listed.lines() {
        let name = line.split_whitespace().next().unwrap_or("");
        assert!(
            here.contains(&format!("    {name}")),
            "no test for regression case {name}"
        );
    }
}
