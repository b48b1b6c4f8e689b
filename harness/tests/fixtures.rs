//! The master against third-party FMUs it has never seen: the C fixtures in tests/fixtures
//! (a first-order lag and a direct-feedthrough gain), compiled by the test.

mod common;
use auv_harness::cli::run_with_sinks;
use auv_harness::importer::Fmu;
use auv_harness::master::Master;
use auv_harness::scenario::Scenario;
use common::*;

fn no_project(id: &str) -> anyhow::Result<std::path::PathBuf> {
    anyhow::bail!("no project FMUs in this test ({id})")
}

fn master(file: &str, text: &str) -> anyhow::Result<(Master, Scenario)> {
    let p = scenario_file(file, text);
    let sc = Scenario::load(&p)?;
    let m = Master::from_scenario(&sc, &no_project, None)?;
    Ok((m, sc))
}

fn run_csv(file: &str, text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let (mut m, sc) = master(file, text).unwrap_or_else(|e| panic!("{e:#}"));
    let csv = scratch().join(format!("{file}.csv"));
    run_with_sinks(&mut m, None, Some(&csv), &sc.metrics).unwrap_or_else(|e| panic!("{e:#}"));
    read_csv(&csv)
}

fn err_of(file: &str, text: &str) -> String {
    match master(file, text) {
        Ok(_) => panic!("scenario {file} was accepted"),
        Err(e) => format!("{e:#}"),
    }
}

#[test]
fn importer_resolves_everything_and_instantiates() {
    let fmu = Fmu::load(&fixture_fmu("lag")).unwrap();
    assert_eq!(fmu.md.co_simulation.model_identifier, "lag");
    assert_eq!(fmu.types_platform(), "default");
    assert!(fmu.resource_uri().starts_with("file:///"));
    assert_eq!(auv_harness::importer::FMI2_CS_SYMBOLS.len(), 34);
    let dir = fmu.directory().to_path_buf();
    {
        let mut i = fmu.instantiate("x", false).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i.set_real(&[0], &[1.0]).unwrap();
        i.do_step(0.0, 0.5).unwrap();
        let mut y = [0.0];
        i.get_real(&[1], &mut y).unwrap();
        assert!((y[0] - (1.0 - (-0.5f64).exp())).abs() < 1e-15);
        i.state_round_trip().unwrap();
        // A wrong communication point is an error that names instance, call and the FMU's words.
        let e = i.do_step(3.0, 0.5).unwrap_err().to_string();
        assert!(e.contains("instance 'x': fmi2DoStep returned Error"), "{e}");
        assert!(e.contains("expected t = 0.5"), "{e}");
        // Unknown value reference.
        let e = i.get_real(&[42], &mut y).unwrap_err().to_string();
        assert!(
            e.contains("fmi2GetReal") && e.contains("unknown value reference 42"),
            "{e}"
        );
    }
    drop(fmu);
    assert!(
        !dir.exists(),
        "temporary directory {} was not removed",
        dir.display()
    );
}

#[test]
fn wrong_guid_is_refused_by_the_fmu() {
    let fmu = Fmu::load(&fixture_fmu("gain")).unwrap();
    // Same binary, but tamper with the description we hand over: rebuild an archive.
    let dir = scratch().join("badguid");
    std::fs::create_dir_all(&dir).unwrap();
    let xml = std::fs::read_to_string(fixtures_dir().join("gain/modelDescription.xml"))
        .unwrap()
        .replace(
            "{5f0a9c1e-2b7d-4f7e-9a8e-3a1c2b0d9001}",
            "{00000000-0000-0000-0000-000000000000}",
        );
    let so = std::fs::read(fmu.directory().join("binaries/linux64/gain.so")).unwrap();
    let p = dir.join("gain.fmu");
    {
        use std::io::Write;
        let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
        let o = zip::write::SimpleFileOptions::default();
        z.start_file("modelDescription.xml", o).unwrap();
        z.write_all(xml.as_bytes()).unwrap();
        z.start_file("binaries/linux64/gain.so", o).unwrap();
        z.write_all(&so).unwrap();
        z.finish().unwrap();
    }
    let bad = Fmu::load(&p).unwrap();
    let e = bad.instantiate("g", false).err().unwrap().to_string();
    assert!(
        e.contains("fmi2Instantiate") && e.contains("bad GUID"),
        "{e}"
    );
}

const LAG_STEP: &str = r#"
stop_time = 1.0
step = 0.1
[instances.lag]
fmu = "{lag}"
record = ["@outputs", "u"]
[instances.lag.parameters]
tau = 0.5
[[events]]
time = 0.3
set = "lag.u"
value = 1.0
[[probes]]
name = "error"
expr = "lag.u - lag.y"
[[metrics]]
signal = "lag.y"
step_time = 0.3
"#;

#[test]
fn event_steps_the_lag_input_and_the_response_is_exact() {
    let (h, rows) = run_csv("lag_step.toml", LAG_STEP);
    assert_eq!(h[0], "time");
    assert!(
        h.contains(&"lag.y".to_string()) && h.contains(&"error".to_string()),
        "{h:?}"
    );
    assert_eq!(rows.len(), 11, "one row per base step including t0");
    let t = column(&h, &rows, "time");
    let y = column(&h, &rows, "lag.y");
    let u = column(&h, &rows, "lag.u");
    let e = column(&h, &rows, "error");
    for k in 0..rows.len() {
        assert_eq!(t[k], k as f64 * 0.1, "time is t0 + n*h");
        let expect = if k <= 3 {
            0.0
        } else {
            1.0 - (-(t[k] - 0.3) / 0.5).exp()
        };
        assert!(
            (y[k] - expect).abs() < 1e-12,
            "t={} y={} expected {}",
            t[k],
            y[k],
            expect
        );
        assert_eq!(u[k], if k >= 3 { 1.0 } else { 0.0 });
        assert!((e[k] - (u[k] - y[k])).abs() < 1e-15);
    }
    let steps = column(&h, &rows, "lag.steps");
    assert_eq!(steps[10], 10.0);
}

#[test]
fn multi_rate_decimation_holds_slow_outputs() {
    let text = r#"
stop_time = 1.2
step = 0.1
connections = ["lag.y -> gain.u"]
[instances.lag]
fmu = "{lag}"
decimation = 3
[instances.lag.parameters]
u = 1.0
tau = 0.2
[instances.gain]
fmu = "{gain}"
"#;
    let (h, rows) = run_csv("multirate.toml", text);
    let last_h = column(&h, &rows, "lag.last_h");
    let steps = column(&h, &rows, "lag.steps");
    let ly = column(&h, &rows, "lag.y");
    let gy = column(&h, &rows, "gain.y");
    assert_eq!(rows.len(), 13);
    for n in 0..rows.len() {
        let done = n.div_ceil(3) as f64; // steps taken by base step n (held between)
        let held = (n / 3) as f64;
        assert_eq!(
            steps[n], held,
            "n={n}: outputs only refresh at the lag's own points"
        );
        if n >= 3 {
            assert!((last_h[n] - 0.3).abs() < 1e-15, "lag steps with k*h = 0.3");
        }
        let expect = 1.0 - (-(held * 0.3) / 0.2).exp();
        assert!((ly[n] - expect).abs() < 1e-12, "n={n}");
        assert!(
            (gy[n] - 2.0 * ly[n]).abs() < 1e-15,
            "gain sees the held lag output"
        );
        let _ = done;
    }
}

#[test]
fn event_on_tunable_parameter_and_feedthrough_order() {
    // gain feeds the lag; gain's input is the lag's output: no algebraic loop, because the lag's
    // output has dependencies="" — the lag output is read first, then gain.y is fresh.
    let text = r#"
stop_time = 1.0
step = 0.1
connections = ["lag.y -> gain.u", "gain.y -> lag.u"]
[instances.lag]
fmu = "{lag}"
[instances.lag.parameters]
tau = 1.0
[instances.gain]
fmu = "{gain}"
[instances.gain.parameters]
k = 0.0
[[events]]
time = 0.0
set = "gain.k"
value = 0.5
[[events]]
time = 0.5
set = "gain.k"
value = -1.0
"#;
    let (h, rows) = run_csv("feedback.toml", text);
    let ly = column(&h, &rows, "lag.y");
    let gy = column(&h, &rows, "gain.y");
    for n in 0..rows.len() {
        let k = if n >= 5 { -1.0 } else { 0.5 };
        assert!(
            (gy[n] - k * ly[n]).abs() < 1e-15,
            "n={n}: gain.y = k*lag.y at the same point"
        );
    }
}

#[test]
fn algebraic_loop_is_reported_by_name() {
    let text = r#"
stop_time = 1.0
step = 0.1
connections = ["a.y -> b.u", "b.y -> a.u"]
[instances.a]
fmu = "{gain}"
[instances.b]
fmu = "{gain}"
"#;
    let e = err_of("loop.toml", text);
    assert!(e.contains("algebraic loop"), "{e}");
    for v in ["a.y", "b.u", "b.y", "a.u"] {
        assert!(e.contains(v), "{v} missing from: {e}");
    }
}

#[test]
fn fmi_error_mid_run_stops_with_a_clear_error_and_a_readable_recording() {
    let text = r#"
stop_time = 1.0
step = 0.1
[instances.lag]
fmu = "{lag}"
[instances.lag.parameters]
u = 1.0
fail_at = 0.5
"#;
    let (mut m, sc) = master("fail.toml", text).unwrap();
    let rrd = scratch().join("fail.rrd");
    let csv = scratch().join("fail.csv");
    let e = run_with_sinks(&mut m, Some(&rrd), Some(&csv), &sc.metrics).unwrap_err();
    let e = format!("{e:#}");
    assert!(e.contains("instance 'lag'"), "{e}");
    assert!(e.contains("fmi2DoStep returned Error"), "{e}");
    assert!(e.contains("at t = 0.5 s"), "{e}");
    assert!(
        e.contains("lag failure injected at t = 0.5 (fail_at = 0.5, 50% done)"),
        "the variadic message is formatted by the C shim: {e}"
    );
    let (_, rows) = read_csv(&csv);
    assert_eq!(rows.len(), 6, "rows t = 0 .. 0.5 were written");
    let counts = rrd_sample_counts(&rrd);
    assert_eq!(
        counts.get("/lag/outputs/length_m/y"),
        Some(&6),
        "{counts:?}"
    );
    if let Some(ok) = rerun_verify(&rrd) {
        assert!(ok, "rerun rrd verify rejected the partial recording");
    }
}

#[test]
fn recording_has_entities_and_counts_per_rate() {
    let text = r#"
stop_time = 1.2
step = 0.1
connections = ["lag.y -> gain.u"]
[instances.lag]
fmu = "{lag}"
decimation = 3
[instances.gain]
fmu = "{gain}"
[[probes]]
name = "diff"
expr = "gain.y - lag.y"
"#;
    let (mut m, sc) = master("rec.toml", text).unwrap();
    let rrd = scratch().join("rec.rrd");
    run_with_sinks(&mut m, Some(&rrd), None, &sc.metrics).unwrap();
    let c = rrd_sample_counts(&rrd);
    assert_eq!(c.get("/gain/outputs/length_m/y"), Some(&13), "{c:?}");
    assert_eq!(
        c.get("/lag/outputs/length_m/y"),
        Some(&5),
        "slow instance: its own points only: {c:?}"
    );
    assert_eq!(c.get("/probes/diff"), Some(&13), "{c:?}");
    if let Some(ok) = rerun_verify(&rrd) {
        assert!(ok);
    }
}

#[test]
fn run_single_matches_the_fmpy_sampling() {
    let fmu = fixture_fmu("lag");
    let mut m = Master::single(&fmu, None, Some(0.25)).unwrap();
    let csv = scratch().join("single.csv");
    run_with_sinks(&mut m, None, Some(&csv), &[]).unwrap();
    let (h, rows) = read_csv(&csv);
    // fmpy: outputs (Real then Integer, model order) at t0 after init, then after each step.
    assert_eq!(h, ["time", "lag.y", "lag.last_h", "lag.steps"]);
    assert_eq!(rows.len(), 9);
    assert_eq!(rows[8][0], 2.0);
    assert_eq!(rows[8][3], 8.0);
}

// ---- malformed scenarios: one clear error each, with file and line ----

fn expect_error(file: &str, text: &str, line: usize, needles: &[&str]) {
    let e = err_of(file, text);
    let loc = format!("{file}:{line}:");
    assert!(e.contains(&loc), "expected location {loc} in: {e}");
    for n in needles {
        assert!(e.contains(n), "expected '{n}' in: {e}");
    }
    assert_eq!(e.lines().count(), 1, "one line: {e}");
}

const BASE: &str = "stop_time = 1.0\nstep = 0.1\n";

#[test]
fn unknown_instance() {
    let t = format!(
        "{BASE}connections = [\"nope.y -> gain.u\"]\n[instances.gain]\nfmu = \"{{gain}}\"\n"
    );
    expect_error("bad_inst.toml", &t, 3, &["unknown instance 'nope'"]);
}

#[test]
fn unknown_variable() {
    let t = format!(
        "{BASE}[instances.gain]\nfmu = \"{{gain}}\"\n[instances.gain.parameters]\nkk = 1.0\n"
    );
    expect_error(
        "bad_var.toml",
        &t,
        6,
        &["unknown variable 'kk'", "instance 'gain'"],
    );
    let t = format!("{BASE}connections = [\"lag.y -> gain.uu\"]\n[instances.gain]\nfmu = \"{{gain}}\"\n[instances.lag]\nfmu = \"{{lag}}\"\n");
    expect_error("bad_var2.toml", &t, 3, &["unknown variable 'uu'"]);
}

#[test]
fn output_to_output() {
    let t = format!("{BASE}connections = [\"lag.y -> gain.y\"]\n[instances.gain]\nfmu = \"{{gain}}\"\n[instances.lag]\nfmu = \"{{lag}}\"\n");
    expect_error(
        "out_out.toml",
        &t,
        3,
        &["gain.y is an output (must be an input)"],
    );
}

#[test]
fn type_mismatch() {
    let t = format!("{BASE}connections = [\"lag.y -> gain.mode\"]\n[instances.gain]\nfmu = \"{{gain}}\"\n[instances.lag]\nfmu = \"{{lag}}\"\n");
    expect_error("types.toml", &t, 3, &["type mismatch (Real -> Integer)"]);
    let t = format!(
        "{BASE}[instances.gain]\nfmu = \"{{gain}}\"\n[instances.gain.parameters]\nmode = 1.5\n"
    );
    expect_error(
        "types2.toml",
        &t,
        6,
        &["gain.mode is Integer but the value is a float"],
    );
}

#[test]
fn toml_syntax_error() {
    let t = format!("{BASE}[instances.gain\nfmu = \"{{gain}}\"\n");
    expect_error("syntax.toml", &t, 3, &[]);
}

#[test]
fn unit_mismatch_and_bad_event_target() {
    let t = format!("{BASE}connections = [\"lag.last_h -> gain.u\"]\n[instances.gain]\nfmu = \"{{gain}}\"\n[instances.lag]\nfmu = \"{{lag}}\"\n");
    expect_error("units.toml", &t, 3, &["unit mismatch (s -> m)"]);
    let t = format!("{BASE}[instances.lag]\nfmu = \"{{lag}}\"\n[[events]]\ntime = 0.5\nset = \"lag.tau\"\nvalue = 2.0\n");
    expect_error("ev.toml", &t, 7, &["only inputs and tunable parameters"]);
}
