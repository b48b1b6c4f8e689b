//! The master against third-party FMUs it has never seen: the C fixtures in tests/fixtures
//! (a first-order lag, a direct-feedthrough gain, one with only the required functions, one
//! without fmi2DoStep, one that steps asynchronously), compiled by the test, and archives repackaged from them the way
//! other tools ship FMUs (other platforms only, sources only, ISO-8859-1 XML).

use crate::common;
use auv_harness::cli::run_with_sinks;
use auv_harness::importer::Fmu;
use auv_harness::master::Master;
use auv_harness::scenario::Scenario;
use common::*;

fn no_project(id: &str) -> anyhow::Result<std::path::PathBuf> {
    anyhow::bail!("no project FMUs in this test ({id})")
}

fn master(file: &str, text: &str) -> anyhow::Result<(Master, Scenario)> {
    let text = text
        .replace("{minimal}", &fixture_fmu("minimal").display().to_string())
        .replace("{pending}", &fixture_fmu("pending").display().to_string());
    let p = scenario_file(file, &text);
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
    assert_eq!(fmu.types_platform().as_deref(), Some("default"));
    assert!(fmu.resource_uri().starts_with("file:///"));
    let dir = fmu.directory().to_path_buf();
    {
        let mut i = fmu.instantiate("x", false).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i.set(&[0], &[1.0]).unwrap();
        i.do_step(0.0, 0.5).unwrap();
        let mut y = [0.0];
        i.get(&[1], &mut y).unwrap();
        assert!((y[0] - (1.0 - (-0.5f64).exp())).abs() < 1e-15);
        i.state_round_trip().unwrap();
        // A wrong communication point is an error that names instance, call and the FMU's words.
        let e = i.do_step(3.0, 0.5).unwrap_err().to_string();
        assert!(e.contains("instance 'x': fmi2DoStep returned Error"), "{e}");
        assert!(e.contains("expected t = 0.5"), "{e}");
        // Unknown value reference.
        let e = i.get(&[42], &mut y).unwrap_err().to_string();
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

/// An archive `<scratch>/<file>` holding these (path, bytes) entries.
fn archive(file: &str, entries: &[(&str, &[u8])]) -> std::path::PathBuf {
    use std::io::Write;
    let dir = scratch().join("archives");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(file);
    let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    for (name, bytes) in entries {
        z.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(bytes).unwrap();
    }
    z.finish().unwrap();
    p
}

/// The lag fixture's modelDescription.xml and compiled binary.
fn lag_parts() -> (String, Vec<u8>) {
    use std::io::Read;
    let xml = std::fs::read_to_string(fixtures_dir().join("lag/modelDescription.xml")).unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fixture_fmu("lag")).unwrap()).unwrap();
    let mut so = Vec::new();
    zip.by_name("binaries/linux64/lag.so")
        .unwrap()
        .read_to_end(&mut so)
        .unwrap();
    (xml, so)
}

fn load_err(p: &std::path::Path) -> String {
    match Fmu::load(p) {
        Ok(_) => panic!("{} was loaded", p.display()),
        Err(e) => format!("{e:#}"),
    }
}

#[test]
fn wrong_guid_is_refused_by_the_fmu() {
    let (xml, so) = lag_parts();
    let xml = xml.replace(
        "{8c4e810f-3df3-4a00-8276-176fa3c9f000}",
        "{00000000-0000-0000-0000-000000000000}",
    );
    let p = archive(
        "badguid.fmu",
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/linux64/lag.so", &so),
        ],
    );
    let bad = Fmu::load(&p).unwrap();
    let e = bad.instantiate("g", false).err().unwrap().to_string();
    assert!(
        e.contains("fmi2Instantiate returned NULL") && e.contains("bad GUID"),
        "{e}"
    );
}

#[test]
fn an_fmu_without_the_optional_functions_loads_and_runs() {
    let fmu = Fmu::load(&fixture_fmu("minimal")).unwrap_or_else(|e| panic!("{e:#}"));
    let mut i = fmu.instantiate("m", false).unwrap();
    i.setup_experiment(Some(1e-4), 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.set(&[0], &[2.5]).unwrap();
    i.do_step(0.0, 0.1).unwrap();
    let mut y = [0.0; 2];
    i.get(&[1, 2], &mut y).unwrap();
    assert_eq!(
        y,
        [2.5, 1e-4],
        "y = u, and the tolerance reached fmi2SetupExperiment"
    );
    // Calling one that is missing is an error naming it, and the instance goes on.
    for (e, call) in [
        (i.state_round_trip().unwrap_err(), "fmi2GetFMUstate"),
        (i.reset().unwrap_err(), "fmi2Reset"),
        (i.last_successful_time().unwrap_err(), "fmi2GetRealStatus"),
        (
            i.get_directional_derivative(&[1], &[0], &[1.0], &mut [0.0])
                .unwrap_err(),
            "fmi2GetDirectionalDerivative",
        ),
    ] {
        assert_eq!(
            e.to_string(),
            format!("instance 'm': the FMU does not provide {call} (an optional function it may leave out)")
        );
    }
    i.do_step(0.1, 0.1).unwrap();
}

#[test]
fn an_fmu_without_a_required_function_is_refused_at_load_by_name() {
    let e = load_err(&fixture_fmu("nostep"));
    assert!(
        e.contains("missing FMI 2.0 function fmi2DoStep (every co-simulation run calls it)"),
        "{e}"
    );
}

#[test]
fn the_scenario_tolerance_is_passed_to_setup_experiment() {
    let text = |tolerance: &str| {
        format!("stop_time = 0.2\nstep = 0.1\n{tolerance}[instances.m]\nfmu = \"{{minimal}}\"\n")
    };
    let (h, rows) = run_csv("tol.toml", &text("tolerance = 1e-6\n"));
    assert_eq!(column(&h, &rows, "m.tolerance"), [1e-6; 3]);
    let (h, rows) = run_csv("no_tol.toml", &text(""));
    assert_eq!(
        column(&h, &rows, "m.tolerance"),
        [-1.0; 3],
        "no tolerance key: none defined"
    );
}

#[test]
fn an_fmu_with_binaries_for_other_platforms_only_says_which() {
    let (xml, so) = lag_parts();
    let p = archive(
        "win64.fmu",
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/win64/lag.dll", &so),
            ("binaries/darwin64/lag.dylib", &so),
        ],
    );
    let e = load_err(&p);
    assert!(
        e.contains("no binary for linux64: the FMU has binaries only for darwin64, win64"),
        "{e}"
    );
    assert_eq!(e.matches("linux64").count(), 1, "{e}");
    let p = archive(
        "misnamed.fmu",
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/linux64/other.so", &so),
        ],
    );
    let e = load_err(&p);
    assert!(e.contains("binaries/linux64 has no lag.so"), "{e}");
}

#[test]
fn a_source_only_fmu_says_to_compile_it() {
    let (xml, _) = lag_parts();
    let c = std::fs::read(fixtures_dir().join("lag/lag.c")).unwrap();
    let p = archive(
        "sources.fmu",
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("sources/lag.c", &c),
        ],
    );
    let e = load_err(&p);
    assert!(
        e.contains("the FMU has only sources/, no binaries: compile it for linux64 first"),
        "{e}"
    );
}

#[test]
fn a_model_description_in_iso_8859_1_is_read_as_declared() {
    let (xml, so) = lag_parts();
    let xml = xml
        .replace(r#"encoding="UTF-8""#, r#"encoding="ISO-8859-1""#)
        .replace("First-order lag", "Verzögerung 1. Ordnung, τ in s");
    // ISO-8859-1 has no τ: such tools write it as a character reference.
    let xml = xml.replace('τ', "&#964;");
    let latin1: Vec<u8> = xml.chars().map(|c| u8::try_from(c).unwrap()).collect();
    assert!(
        std::str::from_utf8(&latin1).is_err(),
        "the test text is not UTF-8"
    );
    let p = archive(
        "latin1.fmu",
        &[
            ("modelDescription.xml", &latin1),
            ("binaries/linux64/lag.so", &so),
        ],
    );
    let fmu = Fmu::load(&p).unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(
        fmu.md.description.as_deref(),
        Some("Verzögerung 1. Ordnung, τ in s (harness test fixture)")
    );
    let mut i = fmu.instantiate("l", false).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();

    let utf8_declared = xml.replace(r#"encoding="ISO-8859-1""#, r#"encoding="UTF-8""#);
    let bytes: Vec<u8> = utf8_declared
        .chars()
        .map(|c| u8::try_from(c).unwrap())
        .collect();
    let p = archive("bad_utf8.fmu", &[("modelDescription.xml", &bytes)]);
    assert!(
        load_err(&p).contains("modelDescription.xml is not valid UTF-8"),
        "{}",
        load_err(&p)
    );
    let other = xml.replace(r#"encoding="ISO-8859-1""#, r#"encoding="Shift_JIS""#);
    let p = archive("sjis.fmu", &[("modelDescription.xml", other.as_bytes())]);
    assert!(
        load_err(&p).contains(
            "modelDescription.xml is encoded as 'Shift_JIS'; only UTF-8 and ISO-8859-1 can be read"
        ),
        "{}",
        load_err(&p)
    );
}

#[test]
fn an_fmu_that_steps_asynchronously_is_refused_clearly() {
    let text = "stop_time = 0.3\nstep = 0.1\n[instances.p]\nfmu = \"{pending}\"\n";
    let (mut m, sc) = master("pending.toml", text).unwrap_or_else(|e| panic!("{e:#}"));
    let csv = scratch().join("pending.csv");
    let e = run_with_sinks(&mut m, None, Some(&csv), &sc.metrics).unwrap_err();
    let e = format!("{e:#}");
    assert!(
        e.contains("instance 'p': fmi2DoStep returned Pending: the FMU wants to step asynchronously, which this master does not support"),
        "{e}"
    );
}

#[test]
fn a_directory_or_a_missing_file_given_as_an_fmu_says_so() {
    let dir = scratch().join("not_an_fmu");
    std::fs::create_dir_all(&dir).unwrap();
    let e = err_of(
        "dir_fmu.toml",
        &format!("{BASE}[instances.d]\nfmu = \"{}\"\n", dir.display()),
    );
    assert!(e.contains("dir_fmu.toml:4:"), "{e}");
    assert!(
        e.contains(&format!("{} is a directory, not an FMU", dir.display())),
        "{e}"
    );
    let e = load_err(&dir.join("nope.fmu"));
    assert!(e.contains("nope.fmu does not exist"), "{e}");
}

#[test]
fn bad_xml_states_its_cause_once() {
    let p = archive(
        "badxml.fmu",
        &[(
            "modelDescription.xml",
            b"<?xml version=\"1.0\"?><fmiModelDescription fmiVersion=\"2.0\"><ModelVariables>",
        )],
    );
    let e = load_err(&p);
    assert!(e.contains("badxml.fmu"), "{e}");
    assert!(
        e.contains("modelDescription.xml is not valid FMI 2.0 XML"),
        "{e}"
    );
    assert_eq!(e.matches("badxml.fmu").count(), 1, "{e}");
    assert_eq!(e.matches("not found before end of input").count(), 1, "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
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

/// A sink that keeps every row it is handed and reads only `columns` (None: all of them).
struct Keep {
    columns: Option<Vec<usize>>,
    rows: Vec<Vec<f64>>,
}

impl auv_harness::master::Sink for Keep {
    fn columns(&self) -> auv_harness::master::Columns {
        match &self.columns {
            Some(c) => auv_harness::master::Columns::Only(c.clone()),
            None => auv_harness::master::Columns::All,
        }
    }
    fn row(&mut self, row: &auv_harness::master::Row) -> anyhow::Result<()> {
        self.rows.push(row.values.to_vec());
        Ok(())
    }
    fn finish(&mut self) -> anyhow::Result<()> {
        Ok(())
    }
}

#[test]
fn sinks_get_the_columns_they_ask_for_and_nan_in_the_rest() {
    let run = |sinks: &mut [&mut dyn auv_harness::master::Sink]| {
        let (mut m, _) = master("lag_columns.toml", LAG_STEP).unwrap_or_else(|e| panic!("{e:#}"));
        let layout = m.layout().clone();
        m.run(sinks, &mut |_| {})
            .unwrap_or_else(|e| panic!("{e:#}"));
        layout
    };
    let mut all = Keep {
        columns: None,
        rows: vec![],
    };
    let layout = run(&mut [&mut all]);
    let y = layout.column("lag.y").unwrap();
    let error = layout.column("error").unwrap();
    // One sink asks for lag.y, another for the probe (which reads lag.u and lag.y).
    let mut only_y = Keep {
        columns: Some(vec![y]),
        rows: vec![],
    };
    let mut only_error = Keep {
        columns: Some(vec![error]),
        rows: vec![],
    };
    run(&mut [&mut only_y, &mut only_error]);
    assert_eq!(all.rows.len(), 11);
    for (k, full) in all.rows.iter().enumerate() {
        for kept in [&only_y.rows[k], &only_error.rows[k]] {
            for (c, &x) in kept.iter().enumerate() {
                if c == y || c == error {
                    assert_eq!(x.to_bits(), full[c].to_bits(), "row {k} column {c}");
                } else {
                    assert!(
                        x.is_nan(),
                        "row {k}: column {c} = {x}, asked for by no sink"
                    );
                }
            }
        }
    }
    assert!(
        all.rows[10][error] > 0.0 && all.rows[10][y] > 0.5,
        "{:?}",
        all.rows[10]
    );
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
    assert_eq!(counts.get("/plots/lag\\ outputs"), Some(&6), "{counts:?}");
    assert!(
        rerun_verify(&rrd),
        "rerun rrd verify rejected the partial recording"
    );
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
    // The default plots: each instance's outputs, the probes.
    assert_eq!(c.get("/plots/gain\\ outputs"), Some(&13), "{c:?}");
    assert_eq!(
        c.get("/plots/lag\\ outputs/lag"),
        Some(&5),
        "slow instance: its own points only: {c:?}"
    );
    assert_eq!(c.get("/plots/probes"), Some(&13), "{c:?}");
    assert!(rerun_verify(&rrd));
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
    assert_scenario_error(&err_of(file, text), file, line, needles);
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
fn a_parameter_as_a_source_reads_as_english() {
    let t = format!("{BASE}connections = [\"gain.k -> lag.u\"]\n[instances.gain]\nfmu = \"{{gain}}\"\n[instances.lag]\nfmu = \"{{lag}}\"\n");
    expect_error(
        "param_src.toml",
        &t,
        3,
        &["source gain.k is a parameter (must be an output)"],
    );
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

/// The FMI 3.0 fixture `types3` twice, `a`'s outputs feeding `b`'s inputs for every number
/// type, `b` ending the simulation at 1.0 s.
const TYPES3: &str = r#"
start_time = 0.5
stop_time = 2.0
step = 0.25
connections = [
  "a.out_Float32 -> b.in_Float32", "a.out_Float64 -> b.in_Float64", "a.out_Int8 -> b.in_Int8",
  "a.out_UInt8 -> b.in_UInt8", "a.out_Int16 -> b.in_Int16", "a.out_UInt16 -> b.in_UInt16",
  "a.out_Int32 -> b.in_Int32", "a.out_UInt32 -> b.in_UInt32", "a.out_Int64 -> b.in_Int64",
  "a.out_UInt64 -> b.in_UInt64", "a.out_Boolean -> b.in_Boolean",
]
[instances.a]
fmu = "{types3}"
[instances.a.parameters]
in_Float32 = 1.5
p_Float32 = 0.25
in_Float64 = 2.0
p_Float64 = 1.0
in_Int8 = -100
p_Int8 = -20
in_UInt8 = 200
p_UInt8 = 50
in_Int16 = -30000
p_Int16 = -2000
in_UInt16 = 60000
p_UInt16 = 5000
in_Int32 = -2000000000
p_Int32 = -100000000
in_UInt32 = 4000000000
p_UInt32 = 200000000
in_Int64 = -3000000000000
p_Int64 = -1
in_UInt64 = 3000000000000
p_UInt64 = 7
in_Boolean = true
mode = 2
label = "hello"
[instances.b]
fmu = "{types3}"
[instances.b.parameters]
p_Boolean = true
p_Int8 = 1
stop_at = 1.0
"#;

#[test]
fn fmi3_every_number_type_crosses_and_initialization_resolves_the_feedthrough() {
    let text = TYPES3.replace("{types3}", &fixture_fmu("types3").display().to_string());
    let (header, rows) = run_csv("types3.toml", &text);
    let col = |name: &str| column(&header, &rows, name);
    let first = |name: &str| col(name)[0];
    for (name, a) in [
        ("Float32", 1.75),
        ("Float64", 3.0),
        ("Int8", -120.0),
        ("UInt8", 250.0),
        ("Int16", -32000.0),
        ("UInt16", 65000.0),
        ("Int32", -2100000000.0),
        ("UInt32", 4200000000.0),
        ("Int64", -3000000000001.0),
        ("UInt64", 3000000000007.0),
        ("Boolean", 1.0),
    ] {
        // b's input is a's output from the initialization exchange on: already at t0.
        assert_eq!(first(&format!("a.out_{name}")), a, "a.out_{name}");
        let b = match name {
            "Boolean" => 0.0,
            "Int8" => a + 1.0,
            _ => a,
        };
        assert_eq!(first(&format!("b.out_{name}")), b, "b.out_{name}");
    }
    assert_eq!(first("a.mode_out"), 20.0, "the Enumeration parameter");
    assert_eq!(first("a.label_len"), 5.0, "the String parameter");
    assert_eq!(
        first("a.start_seen"),
        0.5,
        "startTime of fmi3EnterInitializationMode"
    );
    // b ends the simulation at 1.0 s: the run ends there, normally, with that last row.
    assert_eq!(col("time"), vec![0.5, 0.75, 1.0]);
    assert_eq!(col("b.clock"), vec![0.5, 0.75, 1.0]);
}

/// Arrays of the FMI 3.0 fixture `types3`: a whole array parameter from a TOML array, one
/// element by name, an array output feeding one element of an array input (through the
/// initialization exchange), and an event on the other element.
const ARRAYS3: &str = r#"
stop_time = 1.0
step = 0.25
connections = ["a.out_arr[2] -> b.in_arr[1]", "a.out_Float64 -> b.in_Float64"]
[instances.a]
fmu = "{types3}"
record = ["@outputs", "p_arr"]
[instances.a.parameters]
p_arr = [0.5, 1.5, -2.0]
"p_iarr[2]" = 7
in_Float64 = 2.0
in_Int32 = 10
[instances.b]
fmu = "{types3}"
record = ["@outputs", "in_arr"]
[instances.b.parameters]
"in_arr[2]" = 0.25
[[events]]
time = 0.5
set = "b.in_arr[2]"
value = 1.0
"#;

#[test]
fn fmi3_arrays_are_set_recorded_and_connected_element_by_element() {
    let fmu = fixture_fmu("types3").display().to_string();
    let text = ARRAYS3.replace("{types3}", &fmu);
    let (header, rows) = run_csv("arrays3.toml", &text);
    let col = |name: &str| column(&header, &rows, name);
    let time = col("time");
    assert_eq!(time, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    assert_eq!(col("a.p_arr[1]"), vec![0.5; 5], "the TOML array, element 1");
    for (k, p) in [(1, 0.5), (2, 1.5), (3, -2.0)] {
        let want: Vec<f64> = time.iter().map(|t| p * 2.0 + t).collect();
        assert_eq!(col(&format!("a.out_arr[{k}]")), want, "a.out_arr[{k}]");
        // b's in_Float64 is a's out_Float64 = 2: its p_arr keeps its start values 1 2 3.
        let want: Vec<f64> = time.iter().map(|t| k as f64 * 2.0 + t).collect();
        assert_eq!(col(&format!("b.out_arr[{k}]")), want, "b.out_arr[{k}]");
    }
    assert_eq!(
        col("a.out_iarr[1]"),
        vec![15.0; 5],
        "start value 5 + in_Int32"
    );
    assert_eq!(
        col("a.out_iarr[2]"),
        vec![17.0; 5],
        "p_iarr[2] = 7 + in_Int32"
    );
    let driven: Vec<f64> = time.iter().map(|t| 3.0 + t).collect();
    assert_eq!(col("b.in_arr[1]"), driven, "from a.out_arr[2] from t0 on");
    assert_eq!(col("b.in_arr[2]"), vec![0.25, 0.25, 1.0, 1.0, 1.0]);
    let sum: Vec<f64> = driven
        .iter()
        .zip(col("b.in_arr[2]"))
        .map(|(x, y)| x + 10.0 * y)
        .collect();
    assert_eq!(col("b.in_arr_sum"), sum);
}

#[test]
fn fmi3_array_values_of_the_wrong_length_or_index_name_the_variable() {
    let fmu = fixture_fmu("types3").display().to_string();
    let with = |params: &str| {
        format!("stop_time = 1.0\nstep = 0.5\n[instances.a]\nfmu = \"{fmu}\"\n[instances.a.parameters]\n{params}\n")
    };
    let cases: [(&str, &str, &[&str]); 6] = [
        (
            "arr_len.toml",
            "p_arr = [1.0, 2.0]",
            &["a.p_arr is an array of 3 elements: give 3 values", "not 2 values"],
        ),
        (
            "arr_scalar.toml",
            "p_arr = 1.0",
            &["or set one element as p_arr[1], not a float"],
        ),
        (
            "arr_index.toml",
            "\"p_arr[4]\" = 1.0",
            &["'p_arr[4]' is not an element of array 'p_arr', whose 3 elements are p_arr[1] .. p_arr[3]"],
        ),
        (
            "arr_type.toml",
            "p_iarr = [1, 2.5]",
            &["a.p_iarr[2] is Integer but the value is a float"],
        ),
        (
            "arr_output.toml",
            "\"out_arr[1]\" = 1.0",
            &["a.out_arr[1] is a continuous output and cannot be set"],
        ),
        (
            "arr_for_scalar.toml",
            "p_Float64 = [1.0]",
            &["a.p_Float64 is Real but the value is an array"],
        ),
    ];
    for (file, params, expected) in cases {
        let e = err_of(file, &with(params));
        assert!(expected.iter().all(|x| e.contains(x)), "{params}: {e}");
    }
}

#[test]
fn fmi3_values_out_of_their_type_and_types_that_do_not_move_are_refused() {
    let fmu = fixture_fmu("types3").display().to_string();
    let text = format!(
        "stop_time = 1.0\nstep = 0.5\n[instances.a]\nfmu = \"{fmu}\"\n[instances.a.parameters]\nin_UInt8 = 256\n"
    );
    let e = err_of("types3_range.toml", &text);
    assert!(e.contains("256 does not fit a UInt8"), "{e}");
    let text = format!(
        "stop_time = 1.0\nstep = 0.5\n[instances.a]\nfmu = \"{fmu}\"\nrecord = [\"label\"]\n"
    );
    let e = err_of("types3_string.toml", &text);
    assert!(
        e.contains("a.label is a String: only numbers can be recorded"),
        "{e}"
    );
}

#[test]
fn fmi_3_picks_the_fmi3_build_of_a_project_fmu() {
    // A project layout as `package` writes it: <dir>/<Id>.fmu and <dir>/fmi3/<Id>.fmu.
    let dir = scratch().join("project-fmus");
    std::fs::create_dir_all(dir.join("fmi3")).unwrap();
    std::fs::copy(fixture_fmu("types3"), dir.join("fmi3/types3.fmu")).unwrap();
    let resolve = |id: &str| Ok(dir.join(format!("{id}.fmu")));
    let load = |file: &str, text: &str| {
        let sc = Scenario::load(&scenario_file(file, text))?;
        Master::from_scenario(&sc, &resolve, None)
    };
    let error = |file: &str, text: &str| match load(file, text) {
        Ok(_) => panic!("{file} was accepted"),
        Err(e) => format!("{e:#}"),
    };
    let text = "stop_time = 1.0\nstep = 0.5\n[instances.a]\nfmu = \"types3\"\nfmi = 3\n";
    let m = load("fmi3_project.toml", text).unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(m.models()[0].fmi_version, "3.0");
    let e = error("fmi4.toml", &text.replace("fmi = 3", "fmi = 4"));
    assert!(
        e.contains("fmi = 4: the project FMUs are built as FMI 2 and 3"),
        "{e}"
    );
    let path = fixture_fmu("types3").display().to_string();
    let with_path = text.replace("\"types3\"", &format!("\"{path}\""));
    let e = error("fmi_path.toml", &with_path);
    assert!(e.contains("fmi applies to project FMUs"), "{e}");
}
