//! Scenario mistakes, each refused at load with `file:line:` and the offending item; and a
//! stop time off the step grid, which ends exactly at the stop time with a shorter last step.

use crate::common;
use crate::variant;
use auv_harness::cli::run_with_sinks;
use auv_harness::master::{Master, RunOptions};
use auv_harness::scenario::{Scenario, Value};
use common::*;
use variant::variant_fixture;

fn no_project(id: &str) -> anyhow::Result<std::path::PathBuf> {
    anyhow::bail!("no project FMUs in this test ({id})")
}

fn load(file: &str, text: &str, options: &RunOptions) -> anyhow::Result<(Master, Scenario)> {
    let sc = Scenario::load(&scenario_file(file, text))?;
    let m = Master::from_scenario_with(&sc, &no_project, options)?;
    Ok((m, sc))
}

/// The one-line error of `text`, which must point at `line` and contain `needles`.
fn refused(file: &str, text: &str, line: usize, needles: &[&str]) {
    let e = match load(file, text, &RunOptions::default()) {
        Ok(_) => panic!("{file} was accepted"),
        Err(e) => format!("{e:#}"),
    };
    assert_scenario_error(&e, file, line, needles);
}

const LAG: &str = "[instances.lag]\nfmu = \"{lag}\"\n";

#[test]
fn event_time_nan_is_refused() {
    let t = format!(
        "stop_time = 1.0\nstep = 0.1\n{LAG}[[events]]\ntime = nan\nset = \"lag.u\"\nvalue = 1.0\n"
    );
    refused(
        "ev_nan.toml",
        &t,
        6,
        &["event time NaN is not a finite number"],
    );
}

#[test]
fn two_probes_with_one_name_are_refused() {
    let t = format!(
        "stop_time = 1.0\nstep = 0.1\n{LAG}[[probes]]\nname = \"d\"\nexpr = \"lag.y\"\n\
         [[probes]]\nname = \"d\"\nexpr = \"lag.u\"\n"
    );
    refused("probes.toml", &t, 9, &["probe name 'd' is used twice"]);
}

#[test]
fn a_name_with_a_path_separator_is_refused() {
    let t = format!("name = \"../x\"\nstop_time = 1.0\nstep = 0.1\n{LAG}");
    refused(
        "name.toml",
        &t,
        1,
        &["name '../x' must be a plain file name"],
    );
    let t = format!("name = \"a\\\\b\"\nstop_time = 1.0\nstep = 0.1\n{LAG}");
    refused("name2.toml", &t, 1, &["must be a plain file name"]);
}

#[test]
fn nan_and_infinite_values_are_refused() {
    let t = format!("stop_time = 1.0\nstep = 0.1\n{LAG}[instances.lag.parameters]\ntau = nan\n");
    refused(
        "par_nan.toml",
        &t,
        6,
        &["lag.tau = NaN is not a finite number"],
    );
    let t = format!(
        "stop_time = 1.0\nstep = 0.1\n{LAG}[[events]]\ntime = 0.5\nset = \"lag.u\"\nvalue = inf\n"
    );
    refused(
        "ev_inf.toml",
        &t,
        8,
        &["lag.u = inf is not a finite number"],
    );
}

#[test]
fn infinite_start_and_stop_times_are_refused_like_nan() {
    refused(
        "stop_inf.toml",
        &format!("stop_time = inf\nstep = 0.1\n{LAG}"),
        1,
        &["stop_time must be a finite time"],
    );
    refused(
        "stop_nan.toml",
        &format!("stop_time = nan\nstep = 0.1\n{LAG}"),
        1,
        &["stop_time must be a finite time"],
    );
    let t = format!("start_time = -inf\nstop_time = 1.0\nstep = 0.1\n{LAG}");
    refused(
        "start_inf.toml",
        &t,
        1,
        &["start_time -inf is not a finite number"],
    );
    // The command line's stop time (`--stop inf`) is checked the same way.
    let options = RunOptions {
        stop: Some(f64::INFINITY),
        ..RunOptions::default()
    };
    let e = load(
        "stop_opt.toml",
        &format!("stop_time = 1.0\nstep = 0.1\n{LAG}"),
        &options,
    )
    .err()
    .map(|e| format!("{e:#}"))
    .expect("--stop inf was accepted");
    assert!(
        e.contains("--stop: stop time inf is not a finite number"),
        "{e}"
    );
}

#[test]
fn a_tolerance_that_is_not_positive_and_finite_is_refused() {
    for (file, tol, shown) in [
        ("tol_nan.toml", "nan", "NaN"),
        ("tol_inf.toml", "inf", "inf"),
        ("tol_zero.toml", "0.0", "0"),
        ("tol_neg.toml", "-1e-6", "-0.000001"),
    ] {
        let t = format!("stop_time = 1.0\nstep = 0.1\ntolerance = {tol}\n{LAG}");
        let msg = format!("tolerance {shown} is not a positive finite number");
        refused(file, &t, 3, &[&msg]);
    }
}

#[test]
fn a_step_longer_than_the_run_is_refused() {
    let t = format!("stop_time = 1.0\nstep = 2.0\n{LAG}");
    refused(
        "long_step.toml",
        &t,
        2,
        &["step 2 s is longer than the run (1 s from 0 to 1)"],
    );
}

#[test]
fn more_than_1e8_base_steps_need_an_explicit_limit() {
    let t = format!("stop_time = 1.0\nstep = 1e-9\n{LAG}");
    refused(
        "many.toml",
        &t,
        2,
        &["1.000e9 base steps", "limit of 100000000", "--max-steps"],
    );
    let options = RunOptions {
        max_steps: 2_000_000_000,
        ..RunOptions::default()
    };
    let (m, _) = load("many_ok.toml", &t, &options).unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(m.layout().steps, 1_000_000_000);
    // run-single too (`--step 1e-9`).
    let e = Master::single(&fixture_fmu("lag"), None, Some(1e-9))
        .err()
        .unwrap();
    assert!(format!("{e:#}").contains("--max-steps"), "{e:#}");
}

/// The lag fixture with `tau` in [0.01, 10] and its input `u` at most 5.
fn bounded_lag() -> std::path::PathBuf {
    variant_fixture(
        "lag",
        "lag_bounded",
        &[
            ("<Real unit=\"s\" start=\"1\"/>", "<Real unit=\"s\" start=\"1\" min=\"0.01\" max=\"10\"/>"),
            ("<Real unit=\"m\" start=\"0\"/></ScalarVariable>\n    <ScalarVariable name=\"y\"",
             "<Real unit=\"m\" start=\"0\" max=\"5\"/></ScalarVariable>\n    <ScalarVariable name=\"y\""),
        ],
    )
}

#[test]
fn values_outside_min_max_are_refused_at_load() {
    let lag = format!("[instances.lag]\nfmu = \"{}\"\n", bounded_lag().display());
    let t = format!("stop_time = 1.0\nstep = 0.1\n{lag}[instances.lag.parameters]\ntau = 20.0\n");
    refused(
        "tau_max.toml",
        &t,
        6,
        &["lag.tau = 20 is outside [0.01, 10] (its maximum is 10)"],
    );
    let t = format!("stop_time = 1.0\nstep = 0.1\n{lag}[instances.lag.parameters]\ntau = 0.0\n");
    refused(
        "tau_min.toml",
        &t,
        6,
        &["lag.tau = 0 is outside [0.01, 10] (its minimum is 0.01)"],
    );
    let t = format!(
        "stop_time = 1.0\nstep = 0.1\n{lag}[[events]]\ntime = 0.5\nset = \"lag.u\"\nvalue = 7.0\n"
    );
    refused("u_max.toml", &t, 8, &["lag.u = 7 is outside [-inf, 5]"]);
    let t = format!("stop_time = 1.0\nstep = 0.1\n{lag}[instances.lag.parameters]\ntau = 10.0\n");
    assert!(
        load("tau_ok.toml", &t, &RunOptions::default()).is_ok(),
        "the bound itself is allowed"
    );
}

#[test]
fn a_stop_time_off_the_grid_ends_exactly_there_with_a_shorter_last_step() {
    let t = format!(
        "stop_time = 1.05\nstep = 0.1\nconnections = [\"lag.y -> gain.u\"]\n{LAG}\
         [instances.lag.parameters]\nu = 1.0\ntau = 0.5\n[instances.gain]\nfmu = \"{{gain}}\"\ndecimation = 4\n"
    );
    let (mut m, sc) =
        load("tail.toml", &t, &RunOptions::default()).unwrap_or_else(|e| panic!("{e:#}"));
    let csv = scratch().join("tail.csv");
    run_with_sinks(&mut m, None, Some(&csv), &sc.metrics).unwrap_or_else(|e| panic!("{e:#}"));
    let (h, rows) = read_csv(&csv);
    let time = column(&h, &rows, "time");
    assert_eq!(rows.len(), 12, "points 0, 0.1, .., 1.0 and the stop time");
    assert_eq!(time[11], 1.05);
    assert!((time[10] - 1.0).abs() < 1e-12);
    let last_h = column(&h, &rows, "lag.last_h");
    assert!(
        (last_h[11] - 0.05).abs() < 1e-12,
        "last step {}",
        last_h[11]
    );
    assert!((last_h[10] - 0.1).abs() < 1e-12);
    assert_eq!(column(&h, &rows, "lag.steps")[11], 11.0);
    let y = column(&h, &rows, "lag.y");
    assert!(
        (y[11] - (1.0 - (-1.05f64 / 0.5).exp())).abs() < 1e-12,
        "y(1.05) = {}",
        y[11]
    );
    // The decimated gain (points 0, 0.4, 0.8) also ends at 1.05, with a 0.25 s step.
    let g = column(&h, &rows, "gain.y");
    assert!(
        (g[11] - 2.0 * y[11]).abs() < 1e-12,
        "fresh at the stop time"
    );
}

#[test]
fn a_stop_time_off_the_grid_is_refused_when_an_fmu_cannot_vary_its_step() {
    let fixed = variant_fixture(
        "lag",
        "lag_fixed_step",
        &[(
            "canHandleVariableCommunicationStepSize=\"true\"",
            "canHandleVariableCommunicationStepSize=\"false\"",
        )],
    );
    let t = format!(
        "stop_time = 1.05\nstep = 0.1\n[instances.lag]\nfmu = \"{}\"\n",
        fixed.display()
    );
    refused(
        "tail_fixed.toml",
        &t,
        1,
        &[
            "stop time 1.05 is not a multiple of the step 0.1 s",
            "instance 'lag' (FMU lag) cannot handle a variable communication step size",
        ],
    );
    // On the grid it runs as before.
    let t = format!(
        "stop_time = 1.0\nstep = 0.1\n[instances.lag]\nfmu = \"{}\"\n",
        fixed.display()
    );
    assert!(load("grid_fixed.toml", &t, &RunOptions::default()).is_ok());
}

#[test]
fn start_values_set_by_the_caller_replace_the_file_and_are_checked_like_it() {
    let lag = format!("[instances.lag]\nfmu = \"{}\"\n", bounded_lag().display());
    let t = format!(
        "stop_time = 1.0\nstep = 0.1\n{lag}[instances.lag.parameters]\ntau = 2.0\nu = 1.0\n"
    );
    let path = scenario_file("overrides.toml", &t);
    let mut sc = Scenario::load(&path).unwrap();
    sc.set_start_value("lag.tau", Value::Float(0.5)).unwrap();
    let mut m = Master::from_scenario_with(&sc, &no_project, &RunOptions::default())
        .unwrap_or_else(|e| panic!("{e:#}"));
    let csv = scratch().join("overrides.csv");
    run_with_sinks(&mut m, None, Some(&csv), &sc.metrics).unwrap_or_else(|e| panic!("{e:#}"));
    let (h, rows) = read_csv(&csv);
    let y = column(&h, &rows, "lag.y");
    assert!(
        (y[10] - (1.0 - (-1.0f64 / 0.5).exp())).abs() < 1e-12,
        "tau = 0.5 from the override, not 2 from the file: y(1) = {}",
        y[10]
    );

    sc.set_start_value("lag.tau", Value::Float(20.0)).unwrap();
    let e = format!(
        "{:#}",
        Master::from_scenario_with(&sc, &no_project, &RunOptions::default())
            .err()
            .unwrap()
    );
    let at = format!(
        "{}: start value: lag.tau = 20 is outside [0.01, 10]",
        path.display()
    );
    assert!(e.contains(&at), "expected '{at}' in: {e}");

    let e = sc
        .set_start_value("nope.tau", Value::Float(1.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("no instance 'nope'"), "{e}");
    let e = sc
        .set_start_value("tau", Value::Float(1.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("expected instance.variable"), "{e}");
}
