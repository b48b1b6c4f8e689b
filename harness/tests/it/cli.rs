//! `auv-cosim` as a user runs it: the real binary, its exit codes and what it leaves on disk.
//! A run never overwrites its inputs or writes two outputs into one file; SIGINT / SIGTERM
//! finish both files; unbounded runs and bad design inputs are clear errors, not panics.

use crate::common;
mod rules;
mod signals;
use auv_harness::importer::Fmu;
use auv_harness::package;
use common::*;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn exe() -> Command {
    auv_cosim_in(&scratch())
}

fn run(args: &[&str]) -> Output {
    auv_cosim(&scratch(), args)
}

/// A copy of a shipped scenario in its own scratch directory.
fn scenario_copy(name: &str, dir: &str) -> PathBuf {
    let d = scratch().join(dir);
    std::fs::create_dir_all(&d).unwrap();
    let p = d.join(name);
    std::fs::copy(package::workspace_root().join("scenarios").join(name), &p).unwrap();
    p
}

/// Exit code 1 (an error of ours, not a panic's 101 or clap's 2), with `what` in the message.
fn assert_error(o: &Output, what: &str) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(!e.contains("panicked"), "{e}");
    assert!(e.contains(what), "expected {what:?} in: {e}");
}

#[test]
fn outputs_that_are_inputs_or_each_other_are_refused() {
    let sc = scenario_copy("plant_stern_step.toml", "overwrite");
    let before = std::fs::read(&sc).unwrap();
    let s = sc.to_str().unwrap();
    for flag in ["--csv", "--rrd"] {
        let o = run(&["run", s, flag, s]);
        assert_error(&o, "is the scenario");
        assert_eq!(
            std::fs::read(&sc).unwrap(),
            before,
            "{flag} left the scenario intact"
        );
    }
    // The same file by two spellings.
    let out = sc.parent().unwrap().join("out.dat");
    let other = sc.parent().unwrap().join(".").join("out.dat");
    let o = run(&args!["run", s, "--rrd", out, "--csv", other]);
    assert_error(&o, "are the same file");
    assert!(!out.exists(), "nothing was written");
    // The project FMU the scenario runs.
    let fmu = package::ensure_project_fmu("AuvPlant").unwrap();
    let size = std::fs::metadata(&fmu).unwrap().len();
    let o = run(&args!["run", s, "--no-rrd", "--csv", fmu]);
    assert_error(&o, "is the FMU of instance 'plant'");
    assert_eq!(std::fs::metadata(&fmu).unwrap().len(), size);
    let o = run(&args!["run-single", fmu, "--csv", fmu]);
    assert_error(&o, "is the FMU");
    assert_eq!(std::fs::metadata(&fmu).unwrap().len(), size);
}

#[test]
fn a_bad_output_leaves_no_file_behind_and_says_why_once() {
    let sc = scenario_copy("plant_stern_step.toml", "bad_output");
    let dir = sc.parent().unwrap();
    let rrd = dir.join("left_behind.rrd");
    let (bad_csv, bad_rrd) = ("/no/such/dir/x.csv", "/no/such/dir/x.rrd");
    let o = run(&args!["run", sc, "--rrd", rrd, "--csv", bad_csv]);
    assert_error(&o, "/no/such");
    assert!(!rrd.exists(), "no empty .rrd is left behind");
    let o = run(&args!["run", sc, "--rrd", bad_rrd]);
    assert_error(&o, "/no/such");
    let e = stderr(&o);
    assert_eq!(e.matches("os error").count(), 1, "the cause once: {e}");
}

#[test]
fn infinite_times_and_unbounded_runs_are_refused() {
    let sc = scenario_copy("plant_stern_step.toml", "unbounded");
    let s = sc.to_str().unwrap();
    for stop in ["--stop=inf", "--stop=nan", "--stop=-inf"] {
        let o = run(&["run", s, stop]);
        assert_eq!(
            o.status.code(),
            Some(2),
            "clap refuses --stop {stop}: {}",
            stderr(&o)
        );
        assert!(stderr(&o).contains("finite"), "{}", stderr(&o));
    }
    // 10^9 base steps at 0.01 s.
    let o = run(&["run", s, "--no-rrd", "--stop", "1e7"]);
    assert_error(
        &o,
        "1.000e9 base steps of 0.01 s from 0 to 10000000 are more than the limit of 100000000",
    );
    assert!(stderr(&o).contains("--max-steps"), "{}", stderr(&o));
    let o = run(&["run", s, "--no-rrd", "--stop", "10", "--max-steps", "100"]);
    assert_error(
        &o,
        "1.000e3 base steps of 0.01 s from 0 to 10 are more than the limit of 100",
    );
    let fmu = package::ensure_project_fmu("AuvPlant").unwrap();
    let o = run(&["run-single", fmu.to_str().unwrap(), "--step", "1e-9"]);
    assert_error(&o, "--max-steps");
    let o = run(&["run-single", fmu.to_str().unwrap(), "--step", "0"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// `run-single` and `inspect` read an `.fmu` path by its fmiVersion: AuvPlant's FMI 3.0
/// archive runs to the same CSV bytes as its FMI 2.0 one and is described as FMI 3.0.
#[test]
fn run_single_and_inspect_take_an_fmi3_archive() {
    let two = package::ensure_project_fmu("AuvPlant").unwrap();
    let three = package::fmu_dir().join("fmi3").join("AuvPlant.fmu");
    let csv = |fmu: &std::path::Path, name: &str| {
        let out = scratch().join(name);
        let o = run(&args!["run-single", fmu, "--stop", "2", "--csv", out]);
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read(&out).unwrap()
    };
    let (a, b) = (csv(&two, "single-fmi2.csv"), csv(&three, "single-fmi3.csv"));
    assert!(a.len() > 1000, "a real run");
    assert!(
        a == b,
        "run-single on the FMI 3.0 archive writes another CSV"
    );
    let o = run(&["inspect", three.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(text.contains("FMI 3.0"), "{text}");
    assert!(text.contains("delta_s_cmd"), "{text}");
}

#[test]
fn run_single_options_have_help() {
    let o = run(&["run-single", "--help"]);
    let h = String::from_utf8_lossy(&o.stdout);
    for text in [
        "Stop time",
        "Communication step",
        "CSV file",
        "Rerun recording",
        "--max-steps",
    ] {
        assert!(h.contains(text), "{text:?} missing from:\n{h}");
    }
}

/// Start a long run, send `signal` once the CSV has rows, and check what is left.
fn interrupted_run_finishes_both_files(signal: i32, code: i32, name: &str) {
    let sc = scenario_copy("plant_stern_step.toml", name);
    let dir = sc.parent().unwrap();
    let (rrd, csv) = (dir.join("run.rrd"), dir.join("run.csv"));
    // 10^8 base steps: far longer than the test waits.
    let mut child = exe()
        .args(["run", sc.to_str().unwrap(), "--stop", "1e6", "--rrd"])
        .arg(&rrd)
        .arg("--csv")
        .arg(&csv)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while std::fs::metadata(&csv).map_or(0, |m| m.len()) < 100_000 {
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "the run did not start"
        );
        assert!(child.try_wait().unwrap().is_none(), "the run ended early");
        std::thread::sleep(Duration::from_millis(50));
    }
    // SAFETY: kill(2) on our own child's pid.
    assert_eq!(unsafe { libc::kill(child.id() as i32, signal) }, 0);
    let deadline = Instant::now() + Duration::from_secs(60);
    while child.try_wait().unwrap().is_none() {
        if Instant::now() > deadline {
            child.kill().unwrap();
            panic!("the run did not stop within 60 s of the signal");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let out = child.wait_with_output().unwrap();
    let e = stderr(&out);
    assert_eq!(out.status.code(), Some(code), "{e}");
    let summary = e
        .lines()
        .find(|l| l.starts_with("interrupted by "))
        .unwrap_or_else(|| panic!("no summary line in: {e}"));

    // The CSV: every row whole, the last one ends the file with a newline.
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.ends_with('\n'), "the last row is whole");
    let (header, rows) = read_csv(&csv);
    assert!(rows.len() > 100, "{} rows", rows.len());
    assert!(rows.iter().all(|r| r.len() == header.len()));
    let t_last = *rows.last().unwrap().first().unwrap();
    // The summary names the time of the last row, at the step's resolution (0.01 s).
    let reached = summary
        .split("simulated to t = ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .unwrap_or_else(|| panic!("no time in {summary:?}"));
    assert!(
        reached.split('.').nth(1).is_none_or(|d| d.len() <= 2),
        "{reached} is printed at 0.01 s resolution"
    );
    assert!(
        (reached.parse::<f64>().unwrap() - t_last).abs() < 1e-9,
        "{summary} vs {t_last}"
    );

    // The recording: decodes with as many samples as the CSV has rows, and verifies.
    let counts = rrd_sample_counts(&rrd);
    assert_eq!(
        counts.get("/plots/depth"),
        Some(&(rows.len() as u64)),
        "{counts:?}"
    );
    let v = Command::new(rerun_cli())
        .args(["rrd", "verify"])
        .arg(&rrd)
        .output()
        .unwrap();
    assert!(v.status.success(), "rerun rrd verify: {}", stderr(&v));
}

#[test]
fn sigint_stops_the_run_with_both_files_finished() {
    interrupted_run_finishes_both_files(libc::SIGINT, 130, "sigint");
}

#[test]
fn sigterm_stops_the_run_with_both_files_finished() {
    interrupted_run_finishes_both_files(libc::SIGTERM, 143, "sigterm");
}

/// What the packaged FMU `id` says when its Real `name` is set to `x` before initialization.
fn fmu_refusal(id: &str, name: &str, x: f64) -> String {
    let fmu = Fmu::load(&package::fmu_dir().join(format!("{id}.fmu"))).unwrap();
    let vr = fmu.md.variable(name).unwrap().value_reference;
    let mut inst = fmu.instantiate("refusal", false).unwrap();
    let e = inst.set(&[vr], &[x]).unwrap_err();
    e.message
        .clone()
        .unwrap_or_else(|| panic!("{id} said nothing: {e}"))
}

#[test]
fn bad_design_inputs_are_the_fmus_errors_not_panics() {
    // Each bad value as `auv-cosim design` refuses it and as the FMU that takes it as a
    // parameter refuses it: the same sentence, from the one domain both check.
    let same = |args: [&str; 2], fmu: &str, name: &str, x: f64, sentence: &str| {
        let o = run(&[&["design", "lqg"][..], &args].concat());
        assert_error(&o, &format!("{}: {sentence}", args[0]));
        let said = fmu_refusal(fmu, name, x);
        assert!(
            said.ends_with(sentence),
            "{fmu}: {said:?}, CLI: {sentence:?}"
        );
    };
    let (lqg, heading) = ("LqgAutopilot", "HeadingAutopilot");
    same(
        ["--q", "-1,1,1"],
        lqg,
        "Q_1",
        -1.0,
        "parameter Q_1 = -1 is outside [0, inf]",
    );
    let sentence = "parameter sample_time = 0.0000001 is outside [0.000001, inf]";
    same(
        ["--sample-time", "1e-7"],
        heading,
        "sample_time",
        1e-7,
        sentence,
    );
    let sentence = "parameter Q_1 = NaN is not a finite number";
    same(
        ["--heading-q", "nan,1,1"],
        heading,
        "Q_1",
        f64::NAN,
        sentence,
    );
    let sentence = "parameter observer_pole_1 = 1.5 must be inside (-1, 1)";
    same(
        ["--poles", "1.5,0.6,0.6,0.6"],
        lqg,
        "observer_pole_1",
        1.5,
        sentence,
    );
    same(["--r", "0"], lqg, "R", 0.0, "parameter R = 0 must be > 0");
    same(
        ["--heading-r", "0"],
        heading,
        "R",
        0.0,
        "parameter R = 0 must be > 0",
    );
    let o = run(&["design", "lqg", "--speed", "-2"]);
    assert_error(&o, "--speed: parameter speed = -2 must be > 0");
    let o = run(&["design", "pid", "--damping", "0"]);
    assert_error(&o, "--damping: parameter damping = 0 must be > 0");
}

/// Every importer unpacks the binary at every load: it is stored, the text is deflated.
#[test]
fn packaged_binaries_are_stored_uncompressed() {
    let fmu = package::ensure_project_fmu("AuvPlant").unwrap();
    let mut z = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let method =
        |z: &mut zip::ZipArchive<std::fs::File>, name: &str| z.by_name(name).unwrap().compression();
    assert_eq!(
        method(&mut z, "binaries/linux64/AuvPlant.so"),
        zip::CompressionMethod::Stored
    );
    assert_eq!(
        method(&mut z, "modelDescription.xml"),
        zip::CompressionMethod::Deflated
    );
}

/// The pacing line's achieved factor.
fn achieved_factor(stderr: &str) -> f64 {
    let line = stderr
        .lines()
        .find(|l| l.starts_with("real time: "))
        .unwrap_or_else(|| panic!("no pacing line in: {stderr}"));
    line.split("achieved x")
        .nth(1)
        .and_then(|r| r.split(',').next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("no achieved factor in {line:?}"))
}

#[test]
fn realtime_runs_keep_pace_and_write_the_same_rows() {
    let sc = scenario_copy("plant_stern_step.toml", "realtime");
    let dir = sc.parent().unwrap();
    let s = sc.to_str().unwrap();
    let (paced, plain, stats) = (
        dir.join("paced.csv"),
        dir.join("plain.csv"),
        dir.join("s.json"),
    );
    let started = Instant::now();
    let o = exe()
        .args([
            "run",
            s,
            "--stop",
            "2",
            "--no-rrd",
            "--realtime",
            "10",
            "--csv",
        ])
        .arg(&paced)
        .arg("--stats")
        .arg(&stats)
        .output()
        .unwrap();
    let wall = started.elapsed();
    let e = stderr(&o);
    assert!(o.status.success(), "{e}");
    // 2 s simulated at 10x: at least 0.2 s of wall time, and a factor near the one asked for.
    assert!(wall >= Duration::from_millis(200), "{wall:?}");
    let achieved = achieved_factor(&e);
    assert!((1.0..=10.5).contains(&achieved), "{e}");
    assert!(e.contains("real time: asked x10,"), "{e}");

    let o = run(&args!["run", s, "--stop", "2", "--no-rrd", "--csv", plain]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("real time: "), "{}", stderr(&o));
    assert_eq!(
        std::fs::read(&paced).unwrap(),
        std::fs::read(&plain).unwrap(),
        "pacing changes no value"
    );

    // The statistics: every DoStep counted (200 base steps of 0.01 s), times that add up.
    let j: serde_json::Value = serde_json::from_slice(&std::fs::read(&stats).unwrap()).unwrap();
    let plant = &j["instances"][0];
    assert_eq!(plant["instance"], "plant", "{j}");
    assert_eq!(plant["model_identifier"], "AuvPlant", "{j}");
    assert_eq!(plant["do_step_calls"], 200, "{j}");
    assert_eq!(j["fmu_steps"], 200, "{j}");
    let total = plant["do_step_total_s"].as_f64().unwrap();
    let max = plant["do_step_max_s"].as_f64().unwrap();
    let wall_s = j["wall_s"].as_f64().unwrap();
    assert!(max > 0.0 && max <= total && total <= wall_s, "{j}");
    let factor = j["real_time_factor"].as_f64().unwrap();
    assert!(
        (factor - 2.0 / wall_s).abs() < 1e-9 && factor <= 10.5,
        "{j}"
    );
    // The table on stderr names the instance.
    assert!(e.lines().any(|l| l.starts_with("plant ")), "{e}");
}

#[test]
fn realtime_factors_must_be_positive() {
    let sc = scenario_copy("plant_stern_step.toml", "realtime_bad");
    for bad in ["0", "-2", "inf"] {
        let o = run(&["run", sc.to_str().unwrap(), "--no-rrd", "--realtime", bad]);
        assert_error(&o, "--realtime: ");
    }
}

#[test]
fn recordings_carry_the_step_times_decimated() {
    let sc = scenario_copy("plant_stern_step.toml", "stats_rrd");
    let rrd = sc.parent().unwrap().join("run.rrd");
    // 1201 rows: a sample at rows 500 and 1000 (at row 0 no call has been timed yet).
    let o = run(&args!["run", sc, "--stop", "12", "--rrd", rrd]);
    assert!(o.status.success(), "{}", stderr(&o));
    let counts = rrd_sample_counts(&rrd);
    assert_eq!(counts.get("/stats/plant/step_time"), Some(&2), "{counts:?}");
    assert_eq!(counts.get("/plots/depth"), Some(&1201), "{counts:?}");
}

/// run-single on the lag fixture without a DefaultExperiment stepSize (stop 2 s) and without a
/// DefaultExperiment (stop 1 s): fmpy.simulate_fmu's auto_interval gives 0.004 s and 0.002 s
/// (500 steps each), and the run says which step it took and why.
#[test]
fn run_single_without_a_step_size_takes_fmpys_step_and_says_so() {
    let de = r#"<DefaultExperiment startTime="0" stopTime="2" stepSize="0.1"/>"#;
    let mut built = Vec::new();
    for (name, edit, h, stop) in [
        (
            "lag_nostepsize",
            r#"<DefaultExperiment startTime="0" stopTime="2"/>"#,
            0.004,
            2.0,
        ),
        ("lag_noexperiment", "", 0.002, 1.0),
    ] {
        let fmu = crate::variant::variant_fixture("lag", name, &[(de, edit)]);
        built.push(fmu.clone());
        let csv = scratch().join(format!("{name}.csv"));
        let o = run(&args!["run-single", fmu, "--csv", csv]);
        let e = stderr(&o);
        assert!(o.status.success(), "{e}");
        assert!(
            e.contains(&format!(
                "step {h} s: no DefaultExperiment stepSize, so as fmpy.simulate_fmu"
            )),
            "{e}"
        );
        let (header, rows) = read_csv(&csv);
        let t = column(&header, &rows, "time");
        assert_eq!(t.len(), 501, "{name}");
        assert!(
            (t[1] - h).abs() < 1e-15 && (t[500] - stop).abs() < 1e-12,
            "{name}: {t:?}"
        );
        // fmpy.simulate_fmu with no step of its own: the same points and values.
        let (fh, fr) = fmpy_simulate(&fmu, "", &scratch().join(format!("{name}.fmpy.csv")));
        for (c, fc) in [("time", "time"), ("lag.y", "y"), ("lag.last_h", "last_h")] {
            let (a, b) = (column(&header, &rows, c), column(&fh, &fr, fc));
            assert_eq!(a.len(), b.len(), "{name} {c}");
            for (x, y) in a.iter().zip(&b) {
                assert!(
                    (x - y).abs() <= 1e-12 * (1.0 + y.abs()),
                    "{name} {c}: {x} vs {y}"
                );
            }
        }
    }
    // A given step is taken without a word.
    let o = run(&["run-single", built[0].to_str().unwrap(), "--step", "0.5"]);
    assert!(
        o.status.success() && !stderr(&o).contains("fmpy"),
        "{}",
        stderr(&o)
    );
}
