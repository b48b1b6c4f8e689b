//! PidAutopilot through the master: seed 002 Tables 7 and 12 on the eq. 59 StateSpace model,
//! the nonlinear dive with designed gains, and the design command against the shipped scenario.

use crate::common;
use auv_harness::metrics::step_metrics;
use auv_harness::package;
use auv_harness::scenario::Scenario;
use common::*;
use std::path::PathBuf;
use std::process::Command;

fn scenario(file: &str) -> Scenario {
    Scenario::load(&package::workspace_root().join("scenarios").join(file)).unwrap()
}

/// Run a scenario with `resolve` and return the CSV.
fn run(
    sc: &Scenario,
    resolve: &dyn Fn(&str) -> anyhow::Result<PathBuf>,
) -> (Vec<String>, Vec<Vec<f64>>) {
    run_to_csv(sc, resolve, &sc.name)
}

fn within(what: &str, x: f64, printed: f64) {
    assert!(
        (x - printed).abs() <= 0.02 * printed.abs(),
        "{what}: {x:.4} vs the seed's {printed} (±2 %)"
    );
}

/// The harness' own metrics (the ones `auv-cosim run` prints) on the scenario's declared signal.
fn check_seed(
    file: &str,
    resolve: &dyn Fn(&str) -> anyhow::Result<PathBuf>,
    table: (f64, f64, f64),
) {
    let sc = scenario(file);
    let (h, rows) = run(&sc, resolve);
    let spec = &sc.metrics[0];
    let t = column(&h, &rows, "time");
    let y = column(&h, &rows, spec.signal.get_ref());
    let m = step_metrics(&t, &y, spec.step_time, spec.target, spec.band).unwrap();
    within(&format!("{file} rise"), m.rise_time.unwrap(), table.0);
    within(
        &format!("{file} settling"),
        m.settling_time.unwrap(),
        table.1,
    );
    within(&format!("{file} overshoot"), m.overshoot_percent, table.2);
}

/// Seed 002's printed step figures (rise 10-90 % [s], settling 2 % [s], overshoot [%]).
const TABLE_7_TUNING_3: (f64, f64, f64) = (0.961, 12.8, 10.6);
const TABLE_12_DEPTH: (f64, f64, f64) = (1.55, 8.83, 4.92);

#[test]
fn seed002_pitch_step_reproduces_table_7_tuning_3() {
    check_seed(
        "seed002_pitch_step.toml",
        &package::ensure_project_fmu,
        TABLE_7_TUNING_3,
    );
}

#[test]
fn seed002_depth_step_reproduces_table_12() {
    check_seed(
        "seed002_depth_step.toml",
        &package::ensure_project_fmu,
        TABLE_12_DEPTH,
    );
}

/// Reaches the new depth within 0.1 m and the new heading within 0.5° and stays there to the
/// end; the planes and rudder never pass their 20° stops.
#[test]
fn dive_pid_holds_the_new_depth_and_heading() {
    let sc = scenario("dive_pid.toml");
    let (h, rows) = run(&sc, &package::ensure_project_fmu);
    let t = column(&h, &rows, "time");
    let z = column(&h, &rows, "plant.z");
    let psi = column(&h, &rows, "plant.psi");
    let (z_ref, psi_ref) = (20.0, 30f64.to_radians());
    assert_eq!(*t.last().unwrap(), 200.0);
    // The last time outside the band, after the step.
    let last_out = |e: &dyn Fn(usize) -> bool, from: f64| {
        (0..t.len())
            .rev()
            .find(|&i| t[i] >= from && e(i))
            .map(|i| t[i])
    };
    let depth_out = last_out(&|i| (z[i] - z_ref).abs() > 0.1, 10.0);
    let heading_out = last_out(&|i| (psi[i] - psi_ref).abs() > 0.5f64.to_radians(), 60.0);
    assert!(
        depth_out.is_some_and(|s| s < 120.0),
        "depth enters 0.1 m for good at {depth_out:?}"
    );
    assert!(
        heading_out.is_some_and(|s| s < 150.0),
        "heading enters 0.5 deg for good at {heading_out:?}"
    );
    let stop = 20f64.to_radians() + 1e-9;
    for s in [
        "plant.delta_s",
        "plant.delta_r",
        "plant.delta_bp",
        "plant.delta_bs",
    ] {
        let max = column(&h, &rows, s)
            .iter()
            .fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(max <= stop, "{s} reached {max} rad");
    }
    for s in ["pid.delta_s_cmd", "pid.delta_r_cmd"] {
        let max = column(&h, &rows, s)
            .iter()
            .fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(max <= stop, "{s} commanded {max} rad");
    }
}

/// Every number `auv-cosim design pid --speed 1.885` prints is the one in dive_pid.toml.
#[test]
fn dive_pid_gains_are_the_designed_ones() {
    let out = Command::new(env!("CARGO_BIN_EXE_auv-cosim"))
        .args(["design", "pid", "--speed", "1.885"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed: toml::Table = toml::from_str(&String::from_utf8(out.stdout).unwrap()).unwrap();
    assert!(printed.len() >= 12, "{printed:?}");
    let text =
        std::fs::read_to_string(package::workspace_root().join("scenarios/dive_pid.toml")).unwrap();
    let sc: toml::Table = toml::from_str(&text).unwrap();
    let params = sc["instances"]["pid"]["parameters"].as_table().unwrap();
    for (k, v) in &printed {
        assert_eq!(
            params.get(k),
            Some(v),
            "dive_pid.toml's pid.{k} differs from the design"
        );
    }
    assert!(
        text.contains("design pid --speed 1.885"),
        "the scenario names the command"
    );
}

/// `dive_pid` and `dive_mfc` with every instance on the FMI 3.0 build (`fmi = 3`) write the
/// same CSV bytes as on the FMI 2.0 archives: one model, two interfaces, the same numbers.
#[test]
fn the_dives_on_fmi3_builds_write_the_same_csv_bytes() {
    for file in ["dive_pid.toml", "dive_mfc.toml"] {
        let csv = |fmi: u8| {
            let mut sc = scenario(file);
            sc.use_fmi_version(fmi);
            let mut m =
                auv_harness::master::Master::from_scenario(&sc, &package::ensure_project_fmu, None)
                    .unwrap_or_else(|e| panic!("{file}, fmi = {fmi}: {e:#}"));
            let version = format!("{fmi}.0");
            assert!(m.models().iter().all(|md| md.fmi_version == version));
            let out = scratch().join(format!("{file}-fmi{fmi}.csv"));
            auv_harness::cli::run_with_sinks(&mut m, None, Some(&out), &sc.metrics)
                .unwrap_or_else(|e| panic!("{file}, fmi = {fmi}: {e:#}"));
            std::fs::read(&out).unwrap()
        };
        let (two, three) = (csv(2), csv(3));
        assert!(two.len() > 1000, "{file}: a real run");
        assert!(
            two == three,
            "{file}: the FMI 3.0 run's CSV differs from the FMI 2.0 one"
        );
    }
}
