//! FMUs in a child process of their own (`isolate`): the same numbers to the last bit as in
//! process, and a crash (tests/fixtures/segfault) or a hang (tests/fixtures/hang) that ends
//! the run with an error naming the instance, the call, the time and the signal or limit,
//! its files finished; in a sweep, a `crash` or `hang` row and a fresh child for the next.

use crate::common::*;
use auv_harness::importer::isolated::HOST_ENV;
use auv_harness::master::RunOptions;
use auv_harness::package;
use auv_harness::scenario::Scenario;
use auv_harness::sweep::Campaign;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The host program built from this tree, as `auv-cosim package` puts it in target/fmu (a
/// release build: a debug build inside a debug test would wait for cargo's lock on it).
fn host() -> &'static Path {
    static HOST: OnceLock<PathBuf> = OnceLock::new();
    HOST.get_or_init(|| package::package_host().unwrap_or_else(|e| panic!("{e:#}")))
}

fn auv_cosim(dir: &Path, args: &[&str]) -> Output {
    auv_cosim_in(dir)
        .env(HOST_ENV, host())
        .args(args)
        .output()
        .unwrap()
}

fn dir(name: &str) -> PathBuf {
    let d = scratch().join("isolate").join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `scenarios/<name>.toml` with `isolate = true` (and `extra`) under `[instances.<instance>]`.
fn isolated_copy(name: &str, instance: &str, extra: &str, to: &Path) -> PathBuf {
    let file = package::workspace_root().join(format!("scenarios/{name}.toml"));
    let text = std::fs::read_to_string(file).unwrap();
    let table = format!("[instances.{instance}]\n");
    assert!(text.contains(&table), "{name} has {table}");
    let text = text.replace(&table, &format!("{table}isolate = true\n{extra}"));
    let p = to.join(format!("{name}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn dive_pid_with_the_plant_isolated_writes_the_csv_of_the_in_process_run_bit_for_bit() {
    let d = dir("dive_pid");
    let original = package::workspace_root().join("scenarios/dive_pid.toml");
    let isolated = isolated_copy("dive_pid", "plant", "", &d);
    let mut csvs = Vec::new();
    for (tag, sc) in [("in", &original), ("out", &isolated)] {
        let csv = d.join(format!("{tag}.csv"));
        let o = auv_cosim(
            &d,
            &args!["run", sc, "--no-rrd", "--stop", "20", "--csv", csv],
        );
        assert!(o.status.success(), "{tag}: {}", stderr(&o));
        csvs.push(std::fs::read(&csv).unwrap());
    }
    assert!(csvs[0].len() > 2000 * 20, "a 20 s run of rows");
    assert!(csvs[0] == csvs[1], "the isolated plant's CSV differs");
}

#[test]
fn run_single_isolate_gives_the_in_process_csv_and_every_option_is_checked() {
    let d = dir("single");
    let fmu = package::ensure_project_fmu("AuvPlant").unwrap();
    let fmu = fmu.to_str().unwrap();
    let mut csvs = Vec::new();
    for (tag, extra) in [
        ("in", &[][..]),
        ("out", &["--isolate", "--call-timeout", "30"][..]),
    ] {
        let csv = d.join(format!("{tag}.csv"));
        let args = args!["run-single", fmu, "--stop", "5", "--csv", csv];
        let o = auv_cosim(&d, &[&args[..], extra].concat());
        assert!(o.status.success(), "{tag}: {}", stderr(&o));
        csvs.push(std::fs::read(&csv).unwrap());
    }
    assert!(csvs[0] == csvs[1], "run-single --isolate differs");
    let o = auv_cosim(&d, &["run-single", fmu, "--isolate", "--call-timeout", "0"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("call_timeout = 0"), "{}", stderr(&o));
    // A host that is not there is named, with the variable that named it.
    let o = Command::new(env!("CARGO_BIN_EXE_auv-cosim"))
        .env(HOST_ENV, d.join("no-such-host"))
        .args(["run-single", fmu, "--isolate", "--stop", "1"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("no-such-host is not a file"),
        "{}",
        stderr(&o)
    );
}

/// A scenario of one fixture instance `name` (fixture `fixture`) to 1 s, isolated.
fn misbehaving(d: &Path, fixture: &str, name: &str, keys: &str, parameters: &str) -> PathBuf {
    let p = d.join(format!("{name}.toml"));
    let text = format!(
        "stop_time = 1.0\nstep = 0.01\n\n[instances.{name}]\nfmu = \"{}\"\n{keys}\n\
         [instances.{name}.parameters]\n{parameters}\n",
        fixture_fmu(fixture).display()
    );
    std::fs::write(&p, text).unwrap();
    p
}

/// Run `sc` into run.csv and run.rrd in `d`: the error it ends with, and the CSV's rows once
/// both files are shown whole (the last row ends its line, the recording verifies).
fn failed_run(d: &Path, sc: &Path) -> (String, Vec<Vec<f64>>) {
    let (csv, rrd) = (d.join("run.csv"), d.join("run.rrd"));
    let o = auv_cosim(d, &args!["run", sc, "--csv", csv, "--rrd", rrd]);
    assert!(!o.status.success(), "the run failed");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.ends_with('\n'), "the CSV ends on a whole row");
    assert!(rerun_verify(&rrd), "rerun rrd verify {}", rrd.display());
    (stderr(&o), read_csv(&csv).1)
}

#[test]
fn a_segfault_in_do_step_is_an_error_naming_instance_call_time_and_signal() {
    let d = dir("crash");
    let sc = misbehaving(
        &d,
        "segfault",
        "crash",
        "isolate = true",
        "crash_time = 0.505",
    );
    let (e, rows) = failed_run(&d, &sc);
    for needle in [
        "instance 'crash'",
        "fmi2DoStep",
        "signal 11 (SIGSEGV)",
        "t = 0.5 s",
    ] {
        assert!(e.contains(needle), "{needle:?} in {e}");
    }
    assert_eq!(rows.len(), 51, "the rows up to t = 0.5 s");
    assert_eq!(rows.last().unwrap()[0], 0.5);
    // run-single too: the fixture's default crash_time is 1 s.
    let fmu = fixture_fmu("segfault");
    let o = auv_cosim(&d, &["run-single", fmu.to_str().unwrap(), "--isolate"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("SIGSEGV"), "{}", stderr(&o));
}

#[test]
fn a_call_that_never_returns_is_killed_at_call_timeout_and_named() {
    let d = dir("hang");
    let keys = "isolate = true\ncall_timeout = 2.0";
    let sc = misbehaving(&d, "hang", "stall", keys, "hang_time = 0.305");
    let (e, rows) = failed_run(&d, &sc);
    for needle in [
        "instance 'stall'",
        "fmi2DoStep",
        "call_timeout of 2 s",
        "t = 0.3 s",
    ] {
        assert!(e.contains(needle), "{needle:?} in {e}");
    }
    assert_eq!(rows.len(), 31, "the rows up to t = 0.3 s");
}

/// `(command name, state, parent pid)` of `pid` from `/proc/<pid>/stat`; `None` once it is
/// gone. The name is in parentheses and may itself hold ") ", so the last one ends it.
fn proc_stat(pid: u32) -> Option<(String, char, u32)> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    let (head, rest) = stat.rsplit_once(") ")?;
    let comm = head.split_once(" (")?.1.to_string();
    let mut fields = rest.split(' ');
    let state = fields.next()?.chars().next()?;
    let ppid = fields.next()?.parse().ok()?;
    Some((comm, state, ppid))
}

/// The pids of the running (not zombie) `auv-fmu-host` children of `parent`.
fn hosts_of(parent: u32) -> Vec<u32> {
    std::fs::read_dir("/proc")
        .unwrap()
        .flatten()
        .filter_map(|e| e.file_name().to_string_lossy().parse::<u32>().ok())
        .filter(|&pid| {
            proc_stat(pid).is_some_and(|(comm, state, ppid)| {
                comm == "auv-fmu-host" && state != 'Z' && ppid == parent
            })
        })
        .collect()
}

/// Whether `pid` has ended (gone, or a zombie nobody has reaped yet).
fn ended(pid: u32) -> bool {
    proc_stat(pid).is_none_or(|(_, state, _)| state == 'Z')
}

/// Whether `pid`'s main thread waits in pause(2), where the hang fixture stays for good
/// (syscall 34 on x86_64; elsewhere: in any system call).
fn paused(pid: u32) -> bool {
    let call = std::fs::read_to_string(format!("/proc/{pid}/syscall")).unwrap_or_default();
    if cfg!(target_arch = "x86_64") {
        call.starts_with("34 ")
    } else {
        !call.is_empty() && !call.starts_with("running")
    }
}

/// Poll `done` every 20 ms for at most `limit` (a generous bound: the wait is for a condition).
fn wait_for(limit: std::time::Duration, mut done: impl FnMut() -> bool) -> bool {
    let start = std::time::Instant::now();
    while !done() {
        if start.elapsed() > limit {
            return false;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    true
}

#[test]
fn a_host_whose_fmu_hangs_ends_when_its_master_is_killed() {
    let d = dir("orphan");
    let keys = "isolate = true\ncall_timeout = 600.0";
    let sc = misbehaving(&d, "hang", "stall", keys, "hang_time = 0.105");
    let mut master = auv_cosim_in(&d)
        .env(HOST_ENV, host())
        .args(["run", sc.to_str().unwrap(), "--no-rrd"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let limit = std::time::Duration::from_secs(60);
    let mut host = None;
    assert!(
        wait_for(limit, || {
            host = hosts_of(master.id()).first().copied();
            host.is_some()
        }),
        "no auv-fmu-host child of the master"
    );
    let host = host.unwrap();
    assert!(
        wait_for(limit, || paused(host)),
        "auv-fmu-host {host} never reached the fixture's hang"
    );
    master.kill().unwrap(); // SIGKILL: the master cannot close the pipe or kill the host
    master.wait().unwrap();
    let gone = wait_for(limit, || ended(host));
    if !gone {
        unsafe { libc::kill(host as i32, libc::SIGKILL) };
    }
    assert!(
        gone,
        "auv-fmu-host {host} still runs after its master was killed"
    );
}

#[test]
fn call_timeout_is_checked_where_it_is_written() {
    let d = dir("keys");
    for (keys, line, needle) in [
        (
            "isolate = true\ncall_timeout = -1.0",
            7,
            "call_timeout = -1: must be a positive",
        ),
        ("call_timeout = 5.0", 6, "add isolate = true"),
        ("isolated = true", 6, "unknown field `isolated`"),
    ] {
        let sc = misbehaving(&d, "segfault", "crash", keys, "crash_time = 5.0");
        let o = auv_cosim(&d, &["run", sc.to_str().unwrap(), "--no-rrd"]);
        assert!(!o.status.success(), "{keys}");
        let e = stderr(&o);
        let at = format!("crash.toml:{line}:");
        assert!(e.contains(&at) && e.contains(needle), "{keys}: {e}");
    }
}

/// A sweep over when each fixture misbehaves (grid: at 0.5 s / 0.7 s, or never) and a gain;
/// the two fixtures in child processes or not.
const SWEEP: &str = r#"
stop_time = 1.0
step = 0.01

[instances.crash]
fmu = "{segfault}"
isolate = {isolate}
[instances.stall]
fmu = "{hang}"
isolate = {isolate}
[instances.gain]
fmu = "{gain}"
[instances.gain.parameters]
u = 1.0

[sweep]
outputs = ["final(gain.y)", "final(crash.time)"]
[[sweep.vary]]
set = "crash.crash_time"
grid = [{crash}]
[[sweep.vary]]
set = "stall.hang_time"
grid = [{stall}]
[[sweep.vary]]
set = "gain.k"
grid = [1.5, 2.5]
"#;

/// [`SWEEP`] written to `name`, the fixtures isolated by the scenario or not.
fn sweep_scenario(name: &str, isolate: bool, crash: &str, stall: &str) -> PathBuf {
    let text = SWEEP
        .replace("{isolate}", &isolate.to_string())
        .replace("{segfault}", &fixture_fmu("segfault").display().to_string())
        .replace("{hang}", &fixture_fmu("hang").display().to_string())
        .replace("{crash}", crash)
        .replace("{stall}", stall);
    scenario_file(name, &text)
}

/// The status a sample of [`SWEEP`] must end with: a crash before the stop time wins.
fn expected_status(crash_time: f64, hang_time: f64) -> &'static str {
    match (crash_time < 1.0, hang_time < 1.0) {
        (true, _) => "crash",
        (false, true) => "hang",
        (false, false) => "ok",
    }
}

fn sweep_rows(
    name: &str,
    isolate: bool,
    crash: &str,
    stall: &str,
) -> Vec<auv_harness::sweep::SampleRow> {
    let sc = Scenario::load(&sweep_scenario(name, isolate, crash, stall)).unwrap();
    let options = RunOptions {
        host_dir: Some(host().parent().unwrap().to_path_buf().leak()),
        call_timeout: Some(2.0),
        ..RunOptions::default()
    };
    let no_project = |id: &str| anyhow::bail!("no project FMU {id}");
    let c = Campaign::of_with(sc, &no_project, options).unwrap_or_else(|e| panic!("{e:#}"));
    c.run(0..c.samples(), 1, &|_| {}).unwrap()
}

/// Equal but for the rounding of a time summed from steps.
fn near(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn a_sweep_gets_crash_and_hang_rows_and_goes_on_in_a_fresh_child() {
    let rows = sweep_rows("isolate_sweep.toml", true, "0.505, 100.0", "0.705, 100.0");
    // The same campaign in process, where neither fixture misbehaves.
    let reference = sweep_rows(
        "isolate_sweep_ok.toml",
        false,
        "100.0, 100.0",
        "100.0, 100.0",
    );
    assert_eq!(rows.len(), 8);
    let mut seen = Vec::new();
    for (r, want) in rows.iter().zip(&reference) {
        let (crash_time, hang_time) = (r.values[0], r.values[1]);
        let expected = expected_status(crash_time, hang_time);
        assert_eq!(r.status, expected, "sample {}: {r:?}", r.sample);
        seen.push(r.status.as_str());
        let message = r.message.as_deref().unwrap_or_default();
        match expected {
            "crash" => assert!(
                message.contains("SIGSEGV") && near(r.end_time, 0.5),
                "{r:?}"
            ),
            "hang" => assert!(
                message.contains("call_timeout") && near(r.end_time, 0.7),
                "{r:?}"
            ),
            _ => assert_eq!(
                r, want,
                "an ok row is the row of the campaign without faults"
            ),
        }
    }
    // One thread ran the samples in order: an ok row after a crash and after a hang ran in a
    // fresh child.
    let ok_after = |fault: &str| {
        let i = seen.iter().position(|s| *s == fault);
        i.is_some_and(|i| seen[i..].contains(&"ok"))
    };
    assert!(ok_after("crash") && ok_after("hang"), "{seen:?}");
}

#[test]
fn sweep_isolate_on_the_command_line_isolates_every_instance() {
    let d = dir("cli_sweep");
    let sc = sweep_scenario(
        "isolate_sweep_cli.toml",
        false,
        "0.505, 100.0",
        "0.705, 100.0",
    );
    let out = d.join("sweep.csv");
    let args = ["sweep", sc.to_str().unwrap(), "--threads", "1", "--out"];
    let o = auv_cosim(
        &d,
        &[
            &args[..],
            &[out.to_str().unwrap(), "--isolate", "--call-timeout", "2"],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("8 of 8 samples (4 crash, 2 hang, 2 ok)"),
        "{}",
        stderr(&o)
    );
    let reference = sweep_rows(
        "isolate_sweep_cli_ok.toml",
        false,
        "100.0, 100.0",
        "100.0, 100.0",
    );
    let (header, rows) = read_fields(&out);
    let status = header.iter().position(|h| h == "status").unwrap();
    for (row, want) in rows.iter().zip(&reference) {
        let number = |i: usize| row[i].parse::<f64>().unwrap();
        assert_eq!(
            row[status],
            expected_status(number(1), number(2)),
            "{row:?}"
        );
        if row[status] == "ok" {
            let values: Vec<f64> = (1..status).map(number).collect();
            assert_eq!(values, want.values, "an ok row is the row without faults");
        }
    }
}

#[test]
fn an_isolated_fmu_s_library_is_never_opened_in_the_master() {
    let d = dir("unopened");
    let sc = misbehaving(
        &d,
        "segfault",
        "crash",
        "isolate = true",
        "crash_time = 5.0",
    );
    let sc = Scenario::load(&sc).unwrap();
    let options = RunOptions {
        host_dir: Some(host().parent().unwrap().to_path_buf().leak()),
        ..RunOptions::default()
    };
    let no_project = |id: &str| anyhow::bail!("no project FMU {id}");
    let m = auv_harness::master::Master::from_scenario_with(&sc, &no_project, &options)
        .unwrap_or_else(|e| panic!("{e:#}"));
    let unpacked = m.fmus()[0].directory().to_str().unwrap().to_string();
    assert!(Path::new(&unpacked)
        .join("binaries/linux64/segfault.so")
        .is_file());
    let maps = std::fs::read_to_string("/proc/self/maps").unwrap();
    assert!(
        !maps.contains(&unpacked),
        "{unpacked} is mapped in the master"
    );
}
