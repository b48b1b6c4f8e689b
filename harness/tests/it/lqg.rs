//! LqgAutopilot / HeadingAutopilot through the master: the design command against the numbers
//! pasted into depth_lqg_disturbance.toml, the nonlinear run with and without the disturbance
//! observer, and the seed 001 prototype scenario.

use crate::common;
use auv_harness::design::lqg::{design, LqgArgs};
use auv_harness::package;
use auv_harness::scenario::Scenario;
use common::*;

fn scenario(file: &str, edit: &dyn Fn(String) -> String) -> Scenario {
    let path = package::workspace_root().join("scenarios").join(file);
    let text = edit(std::fs::read_to_string(&path).unwrap());
    Scenario::parse(&path, text).unwrap_or_else(|e| panic!("{e}"))
}

/// Largest |x| over the samples with t >= from.
fn worst_after(h: &[String], rows: &[Vec<f64>], name: &str, from: f64) -> f64 {
    let t = column(h, rows, "time");
    let x = column(h, rows, name);
    t.iter()
        .zip(&x)
        .filter(|(t, _)| **t >= from)
        .map(|(_, x)| x.abs())
        .fold(0.0, f64::max)
}

#[test]
fn design_command_reproduces_the_scenario_gains() {
    let d = design(&LqgArgs::default()).unwrap_or_else(|e| panic!("{e:#}"));
    let sc = scenario("depth_lqg_disturbance.toml", &|s| s);
    for (inst, printed) in [("lqg", &d.lqg), ("heading", &d.heading)] {
        let spec = sc.instance(inst).unwrap();
        for (key, want) in printed.iter().filter(|(k, _)| !k.starts_with('#')) {
            let got = spec
                .parameters
                .iter()
                .find(|(k, _)| k.get_ref() == key)
                .unwrap_or_else(|| panic!("{inst}.{key} is not in the scenario"))
                .1
                .get_ref()
                .as_f64()
                .unwrap();
            assert!(
                (got - want).abs() <= 1e-9 * want.abs().max(1e-6),
                "{inst}.{key}: scenario {got}, design {want}: re-run the command in the scenario's comment"
            );
        }
    }
}

#[test]
fn depth_lqg_disturbance_rejects_the_ballast_error_and_turns() {
    let sc = scenario("depth_lqg_disturbance.toml", &|s| s);
    let (h, rows) = run_to_csv(&sc, &package::ensure_project_fmu, "depth_lqg_disturbance");
    for p in [
        "z_hat_error",
        "theta_hat_error",
        "q_hat_error",
        "v_hat_error",
        "r_hat_error",
        "psi_hat_error",
    ] {
        assert!(h.iter().any(|c| c == p), "probe {p} is recorded");
    }
    let with = worst_after(&h, &rows, "depth_error", 130.0);
    eprintln!("steady depth error with the disturbance observer: {with:.3e} m");
    assert!(with < 0.05, "steady depth error {with} m");
    let heading = worst_after(&h, &rows, "heading_error", 130.0);
    assert!(heading < 0.01, "heading error {heading} rad");
    let z_hat = worst_after(&h, &rows, "z_hat_error", 130.0);
    assert!(z_hat < 0.01, "depth estimate error {z_hat} m");

    // The same run without the disturbance observer (the FMU designs the plain observer from
    // observer_pole_1..3): the ballast error leaves an offset.
    let sc = scenario("depth_lqg_disturbance.toml", &|s| {
        s.replace(
            "use_disturbance_observer = true",
            "use_disturbance_observer = false",
        )
        .replace("explicit_gains = true", "explicit_gains = false")
    });
    let (h, rows) = run_to_csv(
        &sc,
        &package::ensure_project_fmu,
        "depth_lqg_no_disturbance_observer",
    );
    let t = column(&h, &rows, "time");
    let e = column(&h, &rows, "depth_error");
    let without = e[t.len() - 1];
    eprintln!("steady depth error without the disturbance observer: {without:.3} m");
    assert!(without.abs() > 0.3, "offset {without} m");
    assert!(
        worst_after(&h, &rows, "depth_error", 130.0) - without.abs() < 0.01,
        "steady"
    );
}

#[test]
// Needs the master to accept unitless StateSpace ports (the unit check in master.rs).
fn seed001_depth_step_estimates_the_disturbance_and_returns_to_depth() {
    let sc = scenario("seed001_depth_step.toml", &|s| s);
    let (h, rows) = run_to_csv(&sc, &package::ensure_project_fmu, "seed001_depth_step");
    let w_err = worst_after(&h, &rows, "disturbance_hat_error", 90.0);
    let z_err = worst_after(&h, &rows, "depth_error", 90.0);
    eprintln!("seed001: |w_hat - 0.2| = {w_err:.2e}, |z - z_ref| = {z_err:.2e} m");
    assert!(w_err < 1e-3, "disturbance estimate error {w_err}");
    assert!(
        z_err < 0.01,
        "steady depth error {z_err} m (1 % of the 1 m step)"
    );
    assert!(worst_after(&h, &rows, "z_hat_error", 90.0) < 1e-3);
}
