//! The shipped manoeuvre scenarios (turning circle, zigzags 20/20 and 10/10, vertical zigzag):
//! each ITTC figure the harness reports equals the same figure computed here, from the CSV's
//! time, position, heading (or pitch) and command columns, by code of this file; `run` prints
//! them; a sweep reports them as outputs; bad `[[manoeuvre]]` tables (`bad_manoeuvres.toml`)
//! are refused at their line.
//!
//! Sign convention: AuvPlant's positive rudder turns it to port (the heading decreases) and its
//! positive stern plane pitches the nose down. The harness reports every figure as a magnitude
//! measured towards the side of the turn; the code here compares magnitudes and checks the
//! direction of each turn separately.

use crate::common;
use auv_harness::manoeuvre::{Found, ManoeuvreCollector};
use auv_harness::master::{Master, Sink};
use auv_harness::package;
use auv_harness::scenario::Scenario;
use auv_harness::sweep::Campaign;
use common::*;
use std::f64::consts::PI;
use std::path::PathBuf;
use std::process::Command;

fn shipped(name: &str) -> PathBuf {
    package::workspace_root()
        .join("scenarios")
        .join(format!("{name}.toml"))
}

/// Run a shipped scenario to a CSV; its header and rows, and what the harness found of its one
/// `[[manoeuvre]]` table.
fn run(name: &str) -> (Vec<String>, Vec<Vec<f64>>, Found) {
    let sc = Scenario::load(&shipped(name)).unwrap_or_else(|e| panic!("{e:#}"));
    let mut m = Master::from_scenario(&sc, &package::ensure_project_fmu, None)
        .unwrap_or_else(|e| panic!("{e:#}"));
    // One file per call: tests run the same scenario in parallel.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let csv = scratch().join(format!("{name}-{call}.csv"));
    let mut writer = auv_harness::csv::CsvWriter::create(&csv, m.layout()).unwrap();
    let mut collector = ManoeuvreCollector::new(&sc.manoeuvres, m.layout());
    {
        let mut sinks: Vec<&mut dyn Sink> = vec![&mut writer, &mut collector];
        m.run(&mut sinks, &mut |_| {})
            .unwrap_or_else(|e| panic!("{e}"));
    }
    drop(writer);
    let mut results = collector.results();
    assert_eq!(results.len(), 1);
    let found = results.remove(0).1.expect("the command changes");
    let (h, rows) = read_csv(&csv);
    (h, rows, found)
}

/// `auv-cosim run SCENARIO ARGS...` on a shipped scenario, which must succeed: its stdout.
fn run_cli(args: &[&str], name: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_auv-cosim"))
        .arg("run")
        .arg(shipped(name))
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn figure(found: &Found, name: &str) -> f64 {
    found
        .figures()
        .get(name)
        .unwrap_or_else(|| panic!("no figure {name}"))
        .unwrap_or_else(|| panic!("{name} not reached"))
}

fn assert_close(what: &str, ours: f64, theirs: f64, tol: f64) {
    assert!(
        (ours - theirs).abs() <= tol,
        "{what}: computed here {ours}, reported {theirs} (tolerance {tol})"
    );
    eprintln!("{what}: {theirs:.6} (here {ours:.6})");
}

/// Asserts that the harness's figure `key` equals `ours`, computed here, to `tol`.
fn assert_figure(found: &Found, key: &str, what: &str, ours: f64, tol: f64) {
    assert_close(what, ours, figure(found, key), tol);
}

/// The first row whose command differs from the first row's.
fn first_change(command: &[f64]) -> usize {
    (1..command.len())
        .find(|&i| command[i] != command[0])
        .expect("the command changes")
}

/// Where the piecewise-linear `f(row)` first reaches `level` after row `from`: the row before
/// and the fraction of the way to the next.
fn reach(f: &dyn Fn(usize) -> f64, from: usize, rows: usize, level: f64) -> (usize, f64) {
    let j = (from..rows).find(|&j| f(j) >= level).expect("reached");
    let (lo, hi) = (f(j - 1), f(j));
    (j - 1, (level - lo) / (hi - lo))
}

#[test]
fn turning_circle_figures_match_the_track() {
    let (h, rows, found) = run("turning_circle");
    let col = |n: &str| column(&h, &rows, n);
    let (t, x, y, psi, rudder) = (
        col("time"),
        col("plant.x"),
        col("plant.y"),
        col("plant.psi"),
        col("plant.delta_r_cmd"),
    );
    let n = t.len();
    let e = first_change(&rudder);
    assert_eq!(t[e], 10.0);
    assert!(rudder[e] > 0.0);
    // Positive rudder: a turn to port, the heading decreasing.
    let turned = |j: usize| psi[e] - psi[j];
    assert!(turned(n - 1) > 3.0 * PI, "{}", turned(n - 1));
    let (s, c) = psi[e].sin_cos();
    // Along ψ0, and across towards port (the side of the turn).
    let along = |px: f64, py: f64| (px - x[e]) * c + (py - y[e]) * s;
    let across = |px: f64, py: f64| -((py - y[e]) * c - (px - x[e]) * s);
    let at = |level: f64| {
        let (j, f) = reach(&turned, e + 1, n, level);
        let p = |v: &[f64]| v[j] + f * (v[j + 1] - v[j]);
        (p(&t) - t[e], p(&x), p(&y))
    };
    let (t90, x90, y90) = at(PI / 2.0);
    let (t180, x180, y180) = at(PI);
    let tactical = across(x180, y180);
    for (key, what, ours) in [
        ("advance", "advance [m]", along(x90, y90)),
        ("transfer", "transfer [m]", across(x90, y90)),
        ("tactical_diameter", "tactical diameter [m]", tactical),
        ("time_to_90", "time to 90 deg [s]", t90),
        ("time_to_180", "time to 180 deg [s]", t180),
    ] {
        assert_figure(&found, key, what, ours, 1e-9);
    }

    // The steady turn, here over the last 60 s: speed from the track, yaw rate from the
    // heading, the diameter as 2 U / r (the harness fits a circle to the last whole turn), the
    // drift as the mean heading minus course (central differences).
    let a = n - 6001;
    let speed: f64 = (a..n - 1)
        .map(|j| (x[j + 1] - x[j]).hypot(y[j + 1] - y[j]))
        .sum::<f64>()
        / (t[n - 1] - t[a]);
    let rate = (turned(n - 1) - turned(a)) / (t[n - 1] - t[a]);
    let approach = (x[e] - x[e - 1]).hypot(y[e] - y[e - 1]) / (t[e] - t[e - 1]);
    let drift = (a..n - 1)
        .map(|j| {
            let course = (y[j + 1] - y[j - 1]).atan2(x[j + 1] - x[j - 1]);
            let d = course - psi[j];
            (d + PI).rem_euclid(2.0 * PI) - PI
        })
        .sum::<f64>()
        / (n - 1 - a) as f64;
    for (key, what, ours, tol) in [
        ("steady_speed", "steady speed [m/s]", speed, 2e-4),
        ("speed_loss", "speed loss", 1.0 - speed / approach, 2e-4),
        ("steady_yaw_rate", "steady yaw rate [rad/s]", rate, 2e-5),
        ("drift_angle", "drift angle [rad]", drift, 1e-3),
    ] {
        assert_figure(&found, key, what, ours, tol);
    }
    let diameter = 2.0 * speed / rate;
    let fitted = figure(&found, "steady_turning_diameter");
    assert_close(
        "steady turning diameter [m]",
        diameter,
        fitted,
        2e-3 * diameter,
    );
    // Turning to port, the bow points to port of the track: course minus heading is positive.
    assert!(drift > 0.0 && tactical > fitted * 0.9, "{drift} {tactical}");
}

/// A zigzag's figures from the CSV's `angle` and `command` columns, with the check angle
/// `check`: the first reversal when the angle change reaches it, overshoots as the peaks past
/// it between reversals, the period to the third command.
fn zigzag_matches(name: &str, angle: &str, command: &str, check: f64, first_sign: f64) {
    let (h, rows, found) = run(name);
    let col = |n: &str| column(&h, &rows, n);
    let (t, psi, cmd) = (col("time"), col(angle), col(command));
    let changes: Vec<usize> = (1..t.len()).filter(|&j| cmd[j] != cmd[j - 1]).collect();
    assert!(
        changes.len() >= 4,
        "{name}: {} command changes",
        changes.len()
    );
    let e = changes[0];
    assert_eq!(t[e], 10.0, "{name}");
    // The first command's sign, and the way the angle goes: up first (starboard / nose up)
    // with a negative rudder or plane.
    assert_eq!(cmd[e].signum(), first_sign, "{name}");
    let change = |j: usize| psi[j] - psi[e];
    assert!(change(changes[1]) > 0.0, "{name}: the angle went up first");
    for w in changes.windows(2) {
        assert_eq!(cmd[w[1]], -cmd[w[0]], "{name}: the command alternates");
    }
    let (j, f) = reach(&change, e + 1, t.len(), check);
    let first_check = t[j] + f * (t[j + 1] - t[j]) - t[e];
    let peak = |from: usize, to: usize, side: f64| {
        (from..=to)
            .map(|j| side * change(j))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let first = peak(changes[1], changes[2], 1.0) - check;
    let second = peak(changes[2], changes[3], -1.0) - check;
    let what = |w: &str| format!("{name} {w}");
    let initial = figure(&found, "initial_turning_time");
    assert_close(
        &what("initial turning time [s]"),
        first_check,
        initial,
        1e-9,
    );
    let reported = figure(&found, "first_overshoot");
    assert_close(&what("first overshoot [rad]"), first, reported, 1e-12);
    let reported = figure(&found, "second_overshoot");
    assert_close(&what("second overshoot [rad]"), second, reported, 1e-12);
    let period = t[changes[2]] - t[e];
    assert_close(&what("period [s]"), period, figure(&found, "period"), 1e-12);
    assert!(
        first > 0.0 && second > 0.0,
        "{name}: the angle runs past the check"
    );
}

#[test]
fn zigzag_20_20_figures_match_the_heading() {
    zigzag_matches(
        "zigzag_20_20",
        "plant.psi",
        "plant.delta_r_cmd",
        20f64.to_radians(),
        -1.0,
    );
}

#[test]
fn zigzag_10_10_figures_match_the_heading() {
    zigzag_matches(
        "zigzag_10_10",
        "plant.psi",
        "plant.delta_r_cmd",
        10f64.to_radians(),
        -1.0,
    );
}

#[test]
fn vertical_zigzag_figures_match_the_pitch() {
    let check = 10f64.to_radians();
    zigzag_matches(
        "zigzag_vertical",
        "plant.theta",
        "plant.delta_s_cmd",
        check,
        -1.0,
    );
}

#[test]
fn run_prints_the_figures() {
    let (_, _, found) = run("turning_circle");
    let stdout = run_cli(&["--no-rrd"], "turning_circle");
    let line = stdout
        .lines()
        .find(|l| l.starts_with("manoeuvre turning_circle (turning_circle, execute at t = 10 s):"))
        .unwrap_or_else(|| panic!("{stdout}"));
    let want = format!(
        "tactical_diameter={:.4} m",
        figure(&found, "tactical_diameter")
    );
    assert!(line.contains(&want), "{want} in {line}");
    assert!(
        line.contains("drift_angle=") && line.contains(" deg)"),
        "{line}"
    );
}

/// A turning circle campaign over the rudder stop: each row's figures are those of a run with
/// the sample's value.
#[test]
fn sweep_outputs_are_the_figures_of_each_run() {
    let text = std::fs::read_to_string(shipped("turning_circle")).unwrap();
    let text = format!(
        "{text}\n[sweep]\noutputs = [\"tactical_diameter\", \"steady_turning_diameter\", \"max(plant.U)\"]\n\
         [[sweep.vary]]\nset = \"plant.delta_r_max\"\ngrid = [0.25, 0.3490658503988659]\n"
    );
    let path = scratch().join("turning_circle_sweep.toml");
    std::fs::write(&path, text).unwrap();
    let campaign = Campaign::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
    let rows = campaign.run(0..2, 2, &|_| {}).unwrap();
    let columns = campaign.columns();
    let at = |name: &str| columns.iter().position(|c| c == name).unwrap() - 1;
    let mut diameters = Vec::new();
    for (row, stop) in rows.iter().zip([0.25, 0.3490658503988659]) {
        let mut sc = Scenario::load(&path).unwrap();
        sc.set_start_value(
            "plant.delta_r_max",
            auv_harness::scenario::Value::Float(stop),
        )
        .unwrap();
        let mut m = Master::from_scenario(&sc, &package::ensure_project_fmu, None).unwrap();
        let mut collector = ManoeuvreCollector::new(&sc.manoeuvres, m.layout());
        m.run(&mut [&mut collector as &mut dyn Sink], &mut |_| {})
            .unwrap();
        let found = collector.results().remove(0).1.unwrap();
        for name in ["tactical_diameter", "steady_turning_diameter"] {
            assert_eq!(
                row.values[at(name)].to_bits(),
                figure(&found, name).to_bits(),
                "{name} at delta_r_max = {stop}"
            );
        }
        diameters.push(row.values[at("tactical_diameter")]);
    }
    assert!(
        diameters[0] > diameters[1],
        "a smaller stop turns wider: {diameters:?}"
    );
}

#[test]
fn bad_manoeuvre_tables_are_refused_at_their_line() {
    let path = package::workspace_root().join("harness/tests/it/bad_manoeuvres.toml");
    let cases: toml::Value = toml::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let base = cases["base"].as_str().unwrap();
    for case in cases["case"].as_array().unwrap() {
        let table = case["table"].as_str().unwrap();
        let line = case["line"].as_integer().unwrap() as usize;
        let says: Vec<&str> = case["says"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap())
            .collect();
        let e = Scenario::parse(std::path::Path::new("m.toml"), format!("{base}{table}"))
            .err()
            .unwrap_or_else(|| panic!("accepted: {table}"))
            .to_string();
        assert_scenario_error(&e, "m.toml", line, &says);
    }
}

/// `auv-cosim run NAME --rrd`: the recording draws the manoeuvre: the track and its marks for
/// a turning circle, the angle change, command and check levels (a row per base step) and the
/// overshoot peaks for a zigzag.
#[test]
fn the_recording_draws_the_manoeuvres() {
    for (name, entities, rows) in [
        (
            "turning_circle",
            &[
                "/manoeuvre/turning_circle/track",
                "/manoeuvre/turning_circle/execute",
                "/manoeuvre/turning_circle/figures",
                "/manoeuvre/turning_circle/headings",
                "/manoeuvre/turning_circle/steady_circle",
            ][..],
            None,
        ),
        (
            "zigzag_10_10",
            &["/manoeuvre/zigzag/zigzag", "/manoeuvre/zigzag/overshoots"][..],
            Some(("/manoeuvre/zigzag/zigzag", 6001)),
        ),
    ] {
        let rrd = scratch().join(format!("{name}.rrd"));
        run_cli(&["--rrd", rrd.to_str().unwrap()], name);
        let counts = rrd_sample_counts(&rrd);
        for e in entities {
            assert!(
                counts.contains_key(*e),
                "{name}: no {e} in {:?}",
                counts.keys()
            );
        }
        if let Some((e, n)) = rows {
            assert_eq!(counts[e], n, "{name}: {e}");
            assert_eq!(
                counts["/manoeuvre/zigzag/overshoots"], 2,
                "{name}: two peaks"
            );
        }
    }
}
