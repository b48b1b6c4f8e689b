//! Sweeps (`[sweep]`, `auv-cosim sweep`): the table of a campaign does not depend on the
//! thread count, on running a sample alone, or on the front end (engine or CLI CSV); a sample
//! that ends with fmi2Discard is a row; bad tables are refused at their line.

use crate::common;
use auv_harness::package;
use auv_harness::sweep::{Campaign, SampleRow};
use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A shipped Monte Carlo scenario, shortened to `stop` seconds (the dive starts at 5 s), as
/// `file` in the scratch directory.
fn shortened(scenario: &str, stop: f64, file: &str) -> PathBuf {
    let text = std::fs::read_to_string(
        package::workspace_root()
            .join("scenarios")
            .join(format!("{scenario}.toml")),
    )
    .unwrap();
    let at = text
        .lines()
        .find(|l| l.starts_with("stop_time = "))
        .expect("a stop_time line");
    let text = text.replacen(at, &format!("stop_time = {stop}"), 1);
    let p = scratch().join(file);
    std::fs::write(&p, text).unwrap();
    p
}

fn montecarlo(stop: f64, file: &str) -> PathBuf {
    shortened("montecarlo_dive_mfc", stop, file)
}

fn load(path: &Path) -> Campaign {
    Campaign::load(path).unwrap_or_else(|e| panic!("{e:#}"))
}

/// Rows compared bit for bit (NaN included).
fn bits(rows: &[SampleRow]) -> Vec<(u64, Vec<u64>, String, u64)> {
    rows.iter()
        .map(|r| {
            let v = r.values.iter().map(|x| x.to_bits()).collect();
            (r.sample, v, r.status.clone(), r.end_time.to_bits())
        })
        .collect()
}

fn no_progress(_: u64) {}

/// `auv-cosim sweep ARGS...`, which must succeed; its stderr.
fn sweep_cli(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_auv-cosim"))
        .arg("sweep")
        .args(args)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{err}");
    err
}

/// A campaign with every instance on its FMI 3.0 build (`fmi = 3`) gives the rows of the
/// same campaign on the FMI 2.0 archives, bit for bit.
#[test]
fn a_sweep_on_the_fmi3_builds_gives_the_same_rows() {
    let two = montecarlo(8.0, "mc_fmi2.toml");
    let text = std::fs::read_to_string(&two).unwrap();
    let mut text3 = text.clone();
    for id in ["AuvPlant", "ModelFollowingAutopilot"] {
        let line = format!("fmu = \"{id}\"\n");
        text3 = text3.replace(&line, &format!("{line}fmi = 3\n"));
    }
    assert_eq!(text3.matches("\nfmi = 3\n").count(), 2);
    let three = scratch().join("mc_fmi3.toml");
    std::fs::write(&three, text3).unwrap();
    let rows = |p: &Path| load(p).with_samples(3).run(0..3, 1, &no_progress).unwrap();
    let c3 = load(&three);
    assert!(c3
        .scenario()
        .instances
        .iter()
        .all(|(_, s)| *s.fmi.get_ref() == 3));
    let (a, b) = (rows(&two), rows(&three));
    assert!(a.iter().all(|r| r.status == "ok"), "{a:?}");
    assert_eq!(bits(&a), bits(&b));
}

/// The first `n` samples of the campaign at `path` on 1 thread, on 2, and through the CLI's
/// CSV (parsed back): the same rows bit for bit, every one `ok`. The campaign and its rows.
fn same_on_one_and_two_threads_and_the_cli(path: &Path, n: u64) -> (Campaign, Vec<SampleRow>) {
    let c = load(path).with_samples(n);
    let one = c.run(0..n, 1, &no_progress).unwrap();
    let two = c.run(0..n, 2, &no_progress).unwrap();
    assert_eq!(one.len() as u64, n);
    assert!(one.iter().enumerate().all(|(i, r)| r.sample == i as u64));
    assert!(
        one.iter().all(|r| r.status == "ok"),
        "{:?}",
        one.iter().find(|r| r.status != "ok")
    );
    assert_eq!(bits(&one), bits(&two), "1 thread vs 2 threads");
    let csv = path.with_extension("csv");
    let samples = n.to_string();
    let err = sweep_cli(&[
        path.to_str().unwrap(),
        "--samples",
        &samples,
        "--threads",
        "2",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(
        err.contains(&format!("done: {n} of {n} samples ({n} ok)")),
        "{err}"
    );
    let (header, fields) = read_fields(&csv);
    assert_eq!(header, c.columns());
    let parsed: Vec<SampleRow> = fields
        .iter()
        .map(|f| {
            let n = f.len();
            SampleRow {
                sample: f[0].parse().unwrap(),
                values: f[1..n - 2].iter().map(|x| x.parse().unwrap()).collect(),
                status: f[n - 2].to_string(),
                end_time: f[n - 1].parse().unwrap(),
                message: None,
            }
        })
        .collect();
    assert_eq!(bits(&parsed), bits(&one), "CLI CSV vs engine");
    (c, one)
}

/// The values of output `name` over the rows, each distinct: the draws reach the runs.
fn distinct(c: &Campaign, rows: &[SampleRow], name: &str) -> Vec<f64> {
    let k = c.columns().iter().position(|h| h == name).unwrap() - 1;
    let values: Vec<f64> = rows.iter().map(|r| r.values[k]).collect();
    let mut seen: Vec<u64> = values.iter().map(|x| x.to_bits()).collect();
    seen.sort_unstable();
    seen.dedup();
    assert_eq!(seen.len(), values.len(), "every sample has its own {name}");
    values
}

#[test]
fn forty_samples_are_the_same_on_one_and_two_threads_alone_and_through_the_cli() {
    let path = montecarlo(30.0, "mc40.toml");
    let (c, one) = same_on_one_and_two_threads_and_the_cli(&path, 40);
    distinct(&c, &one, "final(plant.z)");
    assert_eq!(
        c.columns(),
        [
            "sample",
            "plant.buoyancy_change",
            "plant.current_speed",
            "plant.current_direction",
            "plant.u_start",
            "plant.depth_bias",
            "plant.noise_seed",
            "final(plant.z)",
            "max_abs(depth_error)",
            "max_abs(plant.theta)",
            "max_abs(plant.delta_s)",
            "status",
            "end_time"
        ]
    );

    // Sample i alone (a fresh thread, first sample on new instances) is row i.
    for i in [0, 17, 39] {
        let alone = c.run(i..i + 1, 1, &no_progress).unwrap();
        assert_eq!(
            bits(&alone),
            bits(&one[i as usize..i as usize + 1]),
            "sample {i} alone"
        );
    }
    // Sample 17 as a plain run on new instances (no fmi2Reset at all): the same figures.
    let mut sc = auv_harness::scenario::Scenario::load(&path).unwrap();
    let spec = auv_harness::sweep::spec::check(&sc, sc.sweep.as_ref().unwrap()).unwrap();
    for (v, x) in spec
        .varied
        .iter()
        .zip(auv_harness::sweep::draw::sample(&spec, 17))
    {
        sc.set_start_value(&v.name, x).unwrap();
    }
    let (h, rows) = run_to_csv(&sc, &package::ensure_project_fmu, "mc40_sample17");
    let max_abs = |name: &str| {
        column(&h, &rows, name)
            .iter()
            .fold(0.0, |m: f64, x| m.max(x.abs()))
    };
    let plain = [
        *column(&h, &rows, "plant.z").last().unwrap(),
        max_abs("depth_error"),
        max_abs("plant.theta"),
        max_abs("plant.delta_s"),
    ];
    let figures: Vec<u64> = one[17].values[6..].iter().map(|x| x.to_bits()).collect();
    assert_eq!(
        figures,
        plain.map(f64::to_bits),
        "sample 17 after resets vs a plain run"
    );
}

/// montecarlo_sea.toml, shortened to 60 s: the same table on 1 and 2 threads and through the
/// CLI, with the sea's draws (current profile, drift, ballast) reaching every run.
#[test]
fn the_sea_campaign_is_the_same_on_one_and_two_threads_and_through_the_cli() {
    let path = shortened("montecarlo_sea", 60.0, "sea16.toml");
    let (c, rows) = same_on_one_and_two_threads_and_the_cli(&path, 16);
    let peaks = distinct(&c, &rows, "max_abs(depth_error)");
    distinct(&c, &rows, "max_abs(plant.theta)");
    assert!(peaks.iter().all(|p| *p > 0.0 && *p < 5.0), "{peaks:?}");
    for name in [
        "ocean.speed[1]",
        "ocean.shear",
        "ocean.seed",
        "plant.buoyancy_change",
    ] {
        distinct(&c, &rows, name);
    }
}

/// The open-loop plant with its stern plane held at a grid of angles: at 0.6 rad the vehicle
/// loops and its pitch passes 85° at 32.84 s (fmi2Discard); at 0 it flies on.
const LOOPING: &str = r#"stop_time = 60.0
step = 0.01
[instances.plant]
fmu = "AuvPlant"
record = ["theta", "z"]
[instances.plant.parameters]
n_cmd = 1500.0
delta_s_max = 0.6
[sweep]
samples = 4
outputs = ["max_abs(plant.theta)", "final(plant.z)"]
[[sweep.vary]]
set = "plant.delta_s_cmd"
grid = [0.6, 0.0]
"#;

#[test]
fn a_discarded_sample_is_a_row_and_the_next_one_runs_on() {
    let p = scratch().join("looping.toml");
    std::fs::write(&p, LOOPING).unwrap();
    let c = load(&p);
    assert_eq!(c.samples(), 4);
    let rows = c.run(0..4, 1, &no_progress).unwrap();
    let status: Vec<&str> = rows.iter().map(|r| r.status.as_str()).collect();
    assert_eq!(status, ["discard", "ok", "discard", "ok"], "{rows:?}");
    let looped = &rows[0];
    assert!(
        looped.end_time > 1.0 && looped.end_time < 60.0,
        "{looped:?}"
    );
    let msg = looped.message.as_deref().unwrap();
    assert!(msg.contains("fmi2DoStep returned Discard"), "{msg}");
    // Figures over the part it ran: the pitch got to 85°.
    assert!(looped.values[1] > 84f64.to_radians(), "{looped:?}");
    assert_eq!(rows[1].end_time, 60.0);
    // The sample after a discarded one, on the same reset instances, equals it run alone.
    let alone = c.run(1..2, 1, &no_progress).unwrap();
    assert_eq!(bits(&alone), bits(&rows[1..2]));
    let unnumbered = |r: &[SampleRow]| {
        let b = bits(r).into_iter();
        b.map(|(_, v, s, t)| (v, s, t)).collect::<Vec<_>>()
    };
    assert_eq!(
        unnumbered(&rows[0..2]),
        unnumbered(&rows[2..4]),
        "the grid's second round"
    );
}

/// `[sweep]` tables written wrong: each refused at `file:line` with what is wrong.
#[test]
fn bad_tables_are_refused_at_their_line() {
    let head = "stop_time = 1.0\nstep = 0.1\n[instances.lag]\nfmu = \"{lag}\"\n\
                [instances.gain]\nfmu = \"{gain}\"\n[sweep]\nsamples = 4\n";
    let vary = |body: &str| format!("{head}outputs = [\"final(lag.y)\"]\n[[sweep.vary]]\n{body}\n");
    let cases: Vec<(String, usize, Vec<&str>)> = vec![
        (vary("set = \"lag.nope\"\nuniform = { low = 0.0, high = 1.0 }"), 11, vec!["lag.nope", "unknown variable 'nope'"]),
        (vary("set = \"lag.tau\"\nnormal = { mean = 1.0, std = -0.5 }"), 12, vec!["lag.tau", "std = -0.5", ">= 0"]),
        (vary("set = \"lag.tau\"\nuniform = { low = 2.0, high = 1.0 }"), 12, vec!["low <= high"]),
        (vary("set = \"lag.tau\"\nnormal = { mean = 1.0, std = 0.1 }\nuniform = { low = 0.0, high = 1.0 }"), 11, vec!["exactly one of"]),
        (vary("set = \"lag.tau\"\nlognormal = { mean = 1.0 }"), 12, vec!["unknown field `lognormal`"]),
        (vary("set = \"lag.tau\"\nchoice = []"), 12, vec!["choice list is empty"]),
        (vary("set = \"gain.mode\"\nuniform = { low = 0.0, high = 3.0 }"), 11, vec!["gain.mode", "type mismatch", "Integer"]),
        (vary("set = \"lag.y\"\nuniform = { low = 0.0, high = 1.0 }"), 11, vec!["lag.y", "cannot be set"]),
        (vary("set = \"other.tau\"\nuniform = { low = 0.0, high = 1.0 }"), 11, vec!["unknown instance 'other'"]),
        (vary("set = \"lag.tau\"\ngrid = [1.0, 2.0, 3.0]"), 8, vec!["not a multiple of the 3 grid points"]),
        (format!("{head}outputs = [\"median(lag.y)\"]\n"), 9, vec!["median(lag.y)", "max_abs"]),
        (format!("{head}outputs = [\"rise(lag.y)\"]\n"), 9, vec!["needs a [[metrics]] table"]),
        (format!("{head}outputs = [\"final(gain.k)\"]\n"), 9, vec!["'gain.k' is not recorded"]),
        (format!("{head}outputs = [\"final(lag.y)\", \"final(lag.y)\"]\n"), 9, vec!["listed twice"]),
        (format!("{head}outputs = [\"final(lag.y)\"]\nrecord = [\"nosuch\"]\n"), 10, vec!["'nosuch'"]),
        (format!("{head}outputs = [\"final(lag.y)\"]\nseed = -1\n"), 10, vec!["expected u64"]),
    ];
    for (k, (text, line, needles)) in cases.iter().enumerate() {
        let file = format!("bad_sweep_{k}.toml");
        let p = scenario_file(&file, text);
        let e = match Campaign::load(&p) {
            Ok(_) => panic!("case {k} was accepted:\n{text}"),
            Err(e) => format!("{e:#}"),
        };
        assert_scenario_error(&e, &file, *line, needles);
    }
    // A connected input cannot be varied: the connection would overwrite it.
    let text = "stop_time = 1.0\nstep = 0.1\nconnections = [\"lag.y -> gain.u\"]\n\
                [instances.lag]\nfmu = \"{lag}\"\n[instances.gain]\nfmu = \"{gain}\"\n\
                [sweep]\nsamples = 2\noutputs = [\"final(lag.y)\"]\n\
                [[sweep.vary]]\nset = \"gain.u\"\nuniform = { low = 0.0, high = 1.0 }\n";
    let p = scenario_file("connected_sweep.toml", text);
    let e = format!("{:#}", Campaign::load(&p).err().unwrap());
    assert_scenario_error(
        &e,
        "connected_sweep.toml",
        12,
        &["driven by connection lag.y -> gain.u"],
    );
}

#[test]
fn the_ensemble_recording_has_every_sample_and_the_envelope() {
    let path = montecarlo(20.0, "mc_rrd.toml");
    let dir = scratch();
    let (csv, rrd) = (dir.join("mc_rrd.csv"), dir.join("mc_rrd.rrd"));
    sweep_cli(&args![path, "--samples", "6", "--out", csv, "--rrd", rrd]);
    let counts = rrd_sample_counts(&rrd);
    for signal in ["plant/z", "depth_error"] {
        for s in 0..6 {
            let e = format!("/ensemble/{signal}/sample/{s}");
            assert!(counts.get(&e).is_some_and(|&n| n > 100), "{e}: {counts:?}");
        }
        for line in ["min", "mean", "max"] {
            let e = format!("/ensemble/{signal}/envelope/{line}");
            assert_eq!(
                counts.get(&e),
                counts.get(&format!("/ensemble/{signal}/sample/0")),
                "{e}"
            );
        }
    }
    assert!(
        rerun_verify(&rrd),
        "rerun rrd verify rejected the ensemble recording"
    );
}

#[test]
fn the_output_interval_sets_the_ensemble_points_and_not_the_outputs() {
    let path = montecarlo(20.0, "mc_interval.toml");
    let dir = scratch();
    let run = |name: &str, extra: &[&str]| {
        let (csv, rrd) = (
            dir.join(format!("{name}.csv")),
            dir.join(format!("{name}.rrd")),
        );
        let mut args = args![path, "--samples", "3", "--out", csv, "--rrd", rrd].to_vec();
        args.extend(extra);
        sweep_cli(&args);
        (std::fs::read(&csv).unwrap(), rrd_sample_counts(&rrd))
    };
    let (default, _) = run("mc_default", &[]);
    let (interval, counts) = run("mc_interval", &["--output-interval", "0.5"]);
    assert!(
        default == interval,
        "the outputs are over every base step either way"
    );
    for s in 0..3 {
        let e = format!("/ensemble/plant/z/sample/{s}");
        assert_eq!(counts.get(&e), Some(&41), "20 s every 0.5 s: {counts:?}");
    }
    let out = Command::new(env!("CARGO_BIN_EXE_auv-cosim"))
        .args(["sweep", path.to_str().unwrap(), "--samples", "1", "--rrd"])
        .arg(dir.join("mc_bad.rrd"))
        .args(["--output-interval", "0.015"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("--output-interval 0.015 s is not a multiple of the step 0.01 s"),
        "{err}"
    );
}

#[test]
fn sigint_starts_no_new_sample_and_writes_the_finished_ones() {
    use std::io::BufRead;
    let path = montecarlo(120.0, "mc_sigint.toml");
    let csv = scratch().join("mc_sigint.csv");
    let mut child = Command::new(env!("CARGO_BIN_EXE_auv-cosim"))
        .args(["sweep", path.to_str().unwrap(), "--threads", "2", "--out"])
        .arg(&csv)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut lines = std::io::BufReader::new(child.stderr.take().unwrap()).lines();
    // The first progress line comes 5 s into the run, when the handler is installed.
    let mut seen = Vec::new();
    for line in lines.by_ref() {
        let line = line.unwrap();
        let progress = line.starts_with("progress:");
        seen.push(line);
        if progress {
            break;
        }
    }
    // SAFETY: signalling our own child by its pid.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    seen.extend(lines.map(|l| l.unwrap()));
    let status = child.wait().unwrap();
    let err = seen.join("\n");
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted by SIGINT: "), "{err}");
    let (_, fields) = read_fields(&csv);
    let rows: Vec<u64> = fields.iter().map(|f| f[0].parse().unwrap()).collect();
    assert!(!rows.is_empty() && rows.len() < 1000, "{} rows", rows.len());
    assert!(rows.windows(2).all(|w| w[0] < w[1]), "in sample order");
    assert!(
        fields.iter().all(|f| f[f.len() - 2..] == ["ok", "120"]),
        "whole runs only"
    );
}
