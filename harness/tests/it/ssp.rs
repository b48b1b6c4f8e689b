//! SSP: TOML → SSP → our master gives the same CSV bit for bit for every shipped scenario; a
//! hand-written SSP (tests/fixtures/ssp) runs; what the import does not support is an error
//! naming the element and its line.

use crate::common;
use auv_harness::cli::run_with_sinks;
use auv_harness::master::Master;
use auv_harness::package;
use auv_harness::scenario::Scenario;
use auv_harness::ssp::{self, export, import, osp};
use common::*;
use std::io::Write;
use std::path::{Path, PathBuf};

fn run_to_csv(sc: &Scenario, csv: &Path) -> Vec<u8> {
    let mut m = Master::from_scenario(sc, &package::ensure_project_fmu, None)
        .unwrap_or_else(|e| panic!("{}: {e:#}", sc.name));
    run_with_sinks(&mut m, None, Some(csv), &sc.metrics).unwrap_or_else(|e| panic!("{e:#}"));
    std::fs::read(csv).unwrap()
}

fn export_ssp(sc: &Scenario, out: &Path) {
    let sys = export::System::new(sc, &package::ensure_project_fmu).unwrap();
    export::write_ssp(&sys, out).unwrap();
}

/// What the annotation carries, without spans: events, probes, metric signals, manoeuvres,
/// plots.
fn annotated(sc: &Scenario) -> Vec<String> {
    let mut out: Vec<String> = sc
        .events
        .iter()
        .map(|e| {
            format!(
                "event {} {} {:?}",
                e.time.get_ref(),
                e.target,
                e.value.get_ref()
            )
        })
        .collect();
    out.extend(
        sc.probes
            .iter()
            .map(|p| format!("probe {} {:?}", p.name.get_ref(), p.expr)),
    );
    out.extend(
        sc.metric_variables
            .iter()
            .map(|(v, _)| format!("metric {v}")),
    );
    out.extend(sc.manoeuvres.iter().map(|m| {
        let signals: Vec<&String> = m.signals.iter().map(|(s, _)| s).collect();
        format!(
            "manoeuvre {} {:?} {signals:?} {:?}",
            m.name, m.kind, m.check_angle
        )
    }));
    out.extend(sc.plots.iter().map(|p| {
        let series: Vec<&String> = p.series.get_ref().iter().map(|s| s.get_ref()).collect();
        format!(
            "plot {} {series:?} {:?} {:?}",
            p.title.get_ref(),
            p.unit.as_ref().map(|u| u.get_ref()),
            p.labels.as_ref().map(|l| l.get_ref())
        )
    }));
    out
}

#[test]
fn round_trip_every_shipped_scenario_gives_the_same_csv() {
    for f in shipped_scenarios() {
        let sc = Scenario::load(&f).unwrap();
        let out = scratch().join(format!("{}.ssp", sc.name));
        export_ssp(&sc, &out);
        let (back, _guard) = ssp::load_scenario(&out).unwrap();
        assert_eq!(back.name, sc.name);
        assert_eq!(back.tolerance, sc.tolerance, "{}", sc.name);
        assert_eq!(back.algorithm, sc.algorithm, "{}", sc.name);
        assert_eq!(back.instances.len(), sc.instances.len());
        assert!(!sc.plots.is_empty(), "{}", sc.name);
        assert_eq!(annotated(&back), annotated(&sc), "{}", sc.name);
        let a = run_to_csv(&sc, &scratch().join(format!("{}.toml.csv", sc.name)));
        let b = run_to_csv(&back, &scratch().join(format!("{}.ssp.csv", sc.name)));
        assert!(a.len() > 1000, "{}", sc.name);
        assert!(a == b, "{}: the CSV through SSP differs", sc.name);
    }
}

/// dive_pid on the FMI 3.0 builds through SSP: the package holds the FMI 3.0 archives, and
/// the imported system runs them to the CSV of the FMI 2.0 run of the TOML file.
#[test]
fn an_fmi3_system_round_trips_through_ssp() {
    let path = package::workspace_root().join("scenarios/dive_pid.toml");
    let two = Scenario::load(&path).unwrap();
    let mut three = two.clone();
    three.use_fmi_version(3);
    let out = scratch().join("dive_pid_fmi3.ssp");
    export_ssp(&three, &out);
    let (back, _guard) = ssp::load_scenario(&out).unwrap();
    let m = Master::from_scenario(&back, &package::ensure_project_fmu, None).unwrap();
    assert!(m.models().iter().all(|md| md.fmi_version == "3.0"));
    let a = run_to_csv(&two, &scratch().join("dive_pid_fmi2.toml.csv"));
    let b = run_to_csv(&back, &scratch().join("dive_pid_fmi3.ssp.csv"));
    assert!(a.len() > 1000);
    assert!(
        a == b,
        "dive_pid on FMI 3.0 through SSP differs from the FMI 2.0 run"
    );
}

/// Zip `tests/fixtures/ssp/depth_hold` (its SSD passed through `edit`) with the project's FMUs
/// into `<scratch>/<file>`.
fn hand_written_ssp(file: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let src = fixtures_dir().join("ssp").join("depth_hold");
    let out = scratch().join(file);
    let mut z = zip::ZipWriter::new(std::fs::File::create(&out).unwrap());
    let opt = zip::write::SimpleFileOptions::default();
    let ssd = edit(std::fs::read_to_string(src.join("SystemStructure.ssd")).unwrap());
    z.start_file("SystemStructure.ssd", opt).unwrap();
    z.write_all(ssd.as_bytes()).unwrap();
    z.start_file("resources/plant.ssv", opt).unwrap();
    z.write_all(&std::fs::read(src.join("resources/plant.ssv")).unwrap())
        .unwrap();
    for id in ["AuvPlant", "PidAutopilot"] {
        let fmu = package::ensure_project_fmu(id).unwrap();
        z.start_file(format!("resources/{id}.fmu"), opt).unwrap();
        z.write_all(&std::fs::read(fmu).unwrap()).unwrap();
    }
    z.finish().unwrap();
    out
}

#[test]
fn a_hand_written_ssp_runs_like_the_same_scenario_in_toml() {
    let (sc, _guard) = ssp::load_scenario(&hand_written_ssp("depth_hold.ssp", |s| s)).unwrap();
    assert_eq!(sc.name, "depth_hold");
    // Without our annotation: run as libcosim, the master its annotations are for, runs it.
    assert_eq!(sc.algorithm, auv_harness::scenario::Algorithm::Jacobi);
    assert_eq!(sc.step, 0.01);
    assert_eq!(sc.instances[0].0.get_ref(), "autopilot");
    assert_eq!(*sc.instances[0].1.decimation.get_ref(), 5);
    // Written by hand, without our plots: the recording opens on the default plots.
    assert!(sc.plots.is_empty());
    let toml = scenario_file(
        "depth_hold.toml",
        r#"
stop_time = 30.0
step = 0.01
connections = [
    "autopilot.delta_s_cmd -> plant.delta_s_cmd",
    "autopilot.delta_r_cmd -> plant.delta_r_cmd",
    "plant.depth_meas -> autopilot.z",
    "plant.pitch_meas -> autopilot.theta",
    "plant.pitch_rate_meas -> autopilot.q",
    "plant.heading_meas -> autopilot.psi",
    "plant.yaw_rate_meas -> autopilot.r",
]
[instances.plant]
fmu = "AuvPlant"
[instances.plant.parameters]
n_cmd = 1500.0
u_start = 1.885
z_start = 10.0
[instances.autopilot]
fmu = "PidAutopilot"
decimation = 5
[instances.autopilot.parameters]
z_ref = 10.0
sample_time = 0.05
plane_sign = -1
rudder_sign = -1
kp_pitch = 3.743176374836729
ki_pitch = 0.4762454253368059
kd_pitch = 2.918729702184409
kpd = -0.10610079575596817
"#,
    );
    let a = run_to_csv(&sc, &scratch().join("depth_hold.ssp.csv"));
    let b = run_to_csv(
        &Scenario::load(&toml).unwrap(),
        &scratch().join("depth_hold.toml.csv"),
    );
    assert!(
        a == b,
        "the hand-written SSP runs differently from its TOML twin"
    );
    let (h, rows) = read_csv(&scratch().join("depth_hold.ssp.csv"));
    assert_eq!(rows.len(), 3001);
    let z = column(&h, &rows, "plant.z");
    assert!((z[3000] - 10.0).abs() < 0.5, "holds 10 m: {}", z[3000]);
}

/// The exported dive_pid SSD, extracted next to its FMUs.
fn exported_dive_pid() -> (String, tempfile::TempDir) {
    let sc = Scenario::load(&package::workspace_root().join("scenarios/dive_pid.toml")).unwrap();
    let sys = export::System::new(&sc, &package::ensure_project_fmu).unwrap();
    let out = scratch().join("dive_pid_errors.ssp");
    export::write_ssp(&sys, &out).unwrap();
    let dir = tempfile::tempdir().unwrap();
    zip::ZipArchive::new(std::fs::File::open(&out).unwrap())
        .unwrap()
        .extract(dir.path())
        .unwrap();
    (export::ssd(&sys).unwrap(), dir)
}

fn import_error(text: String, root: &Path) -> String {
    let e = import::from_ssd(Path::new("x.ssp!/SystemStructure.ssd"), text, root, None)
        .expect_err("the import must fail");
    format!("{e:#}")
}

#[test]
fn unsupported_features_and_bad_values_are_errors_naming_the_element_and_line() {
    let (ssd, dir) = exported_dive_pid();
    let line_of =
        |text: &str, needle: &str| text[..text.find(needle).unwrap()].matches('\n').count() + 1;
    let cases = [
        (
            "<ssd:Connections>",
            "<ssd:SignalDictionaries><ssd:SignalDictionary name=\"d\"/></ssd:SignalDictionaries><ssd:Connections>",
            "<ssd:SignalDictionaries>",
            "signal dictionaries",
        ),
        (
            "endConnector=\"delta_s_cmd\"/>",
            "endConnector=\"delta_s_cmd\"><ssc:LinearTransformation factor=\"2\"/></ssd:Connection>",
            "<ssc:LinearTransformation",
            "connection transformations",
        ),
        (
            "<ssv:Real value=\"0.05\"/>",
            "<ssv:Real value=\"0.05\" unit=\"s\"/>",
            "unit=\"s\"",
            "unit conversion",
        ),
        (
            "<ssd:Elements>",
            "<ssd:Elements><ssd:System name=\"inner\"/>",
            "<ssd:System name=\"inner\"/>",
            "nested systems",
        ),
        (
            "<osp:StepSizeHint value=\"0.05\"/>",
            "<osp:StepSizeHint value=\"0.055\"/>",
            "<osp:StepSizeHint value=\"0.055\"/>",
            "not a whole multiple of the base step",
        ),
        // The TOML parser's load-time checks run on an imported scenario too.
        (
            "<auv:Event time=\"60\"",
            "<auv:Event time=\"NaN\"",
            "<auv:Event time=\"NaN\"",
            "event time NaN is not a finite number",
        ),
        (
            "<auv:Probe name=\"heading_error\"",
            "<auv:Probe name=\"depth_error\"",
            "depth_error\" expr=\"pid.psi_ref",
            "probe name 'depth_error' is used twice",
        ),
        (
            "<auv:Plot title=\"pitch\">",
            "<auv:Plot title=\"pitch\"><auv:Series name=\"nosuch.z\"/>",
            "nosuch.z",
            "names unknown instance 'nosuch'",
        ),
    ];
    for (from, to, at, says) in cases {
        assert!(ssd.contains(from), "{from}");
        let text = ssd.replacen(from, to, 1);
        let line = line_of(&text, at);
        let e = import_error(text, dir.path());
        assert!(e.contains(says), "{e}");
        assert!(
            e.starts_with(&format!("x.ssp!/SystemStructure.ssd:{line}:")),
            "{e} (expected line {line})"
        );
    }
}

#[test]
fn a_bad_parameter_in_an_ssp_is_reported_at_its_ssd_line() {
    let (ssd, dir) = exported_dive_pid();
    let text = ssd.replacen("name=\"kpd\"", "name=\"kpdx\"", 1);
    let line = text[..text.find("kpdx").unwrap()].matches('\n').count() + 1;
    let sc = import::from_ssd(
        Path::new("x.ssp!/SystemStructure.ssd"),
        text,
        dir.path(),
        None,
    )
    .unwrap();
    let e = Master::from_scenario(&sc, &package::ensure_project_fmu, None)
        .err()
        .expect("unknown variable");
    let e = format!("{e:#}");
    assert!(
        e.starts_with(&format!("x.ssp!/SystemStructure.ssd:{line}:")) && e.contains("kpdx"),
        "{e}"
    );
}

#[test]
fn the_tolerance_and_the_output_interval_travel_in_our_annotation() {
    let text =
        std::fs::read_to_string(package::workspace_root().join("scenarios/plant_stern_step.toml"))
            .unwrap();
    let toml = scenario_file(
        "tolerance.toml",
        &format!("tolerance = 1e-7\noutput_interval = 0.5\n{text}"),
    );
    let sc = Scenario::load(&toml).unwrap();
    assert_eq!(sc.tolerance, Some(1e-7));
    let out = scratch().join("tolerance.ssp");
    export_ssp(&sc, &out);
    let (back, _guard) = ssp::load_scenario(&out).unwrap();
    assert_eq!(back.tolerance, Some(1e-7));
    assert_eq!(
        back.output_interval.as_ref().map(|t| *t.get_ref()),
        Some(0.5)
    );
    let a = run_to_csv(&sc, &scratch().join("interval.toml.csv"));
    let b = run_to_csv(&back, &scratch().join("interval.ssp.csv"));
    assert!(a == b, "the CSV through SSP differs");
    // 60 s at a row every 0.5 s, and the header.
    assert_eq!(a.iter().filter(|&&c| c == b'\n').count(), 122);
}

/// dive_pid exported as an OSP-IS folder (its events in the libcosim scenario file beside it).
fn exported_dive_pid_osp() -> (Scenario, PathBuf) {
    let sc = Scenario::load(&package::workspace_root().join("scenarios/dive_pid.toml")).unwrap();
    let sys = export::System::new(&sc, &package::ensure_project_fmu).unwrap();
    let dir = scratch().join("dive_pid_osp");
    let _ = std::fs::remove_dir_all(&dir);
    osp::write_osp(&sys, &dir).unwrap();
    (sc, dir)
}

#[test]
fn dive_pid_through_an_exported_osp_folder_runs_to_the_same_numbers() {
    let (sc, dir) = exported_dive_pid_osp();
    for path in [dir.clone(), dir.join("OspSystemStructure.xml")] {
        let (back, _) = ssp::load_scenario(&path).unwrap_or_else(|e| panic!("{e:#}"));
        assert_eq!(
            back.name, "dive_pid",
            "named after the scenario file beside it"
        );
        assert_eq!(back.algorithm, auv_harness::scenario::Algorithm::Jacobi);
        assert_eq!(
            (back.start_time, back.stop_time, back.step),
            (0.0, 200.0, 0.01)
        );
        let decimations = |s: &Scenario| -> Vec<(String, u32)> {
            let d = s.instances.iter();
            d.map(|(n, i)| (n.get_ref().clone(), *i.decimation.get_ref()))
                .collect()
        };
        assert_eq!(decimations(&back), decimations(&sc));
        let events = |s: &Scenario| -> Vec<String> {
            annotated(s)
                .into_iter()
                .filter(|l| l.starts_with("event"))
                .collect()
        };
        assert_eq!(events(&back).len(), 2);
        assert_eq!(events(&back), events(&sc));
    }
    let (back, _) = ssp::load_scenario(&dir).unwrap();
    let (h0, rows0) = read_fields_from(&run_to_csv(&sc, &scratch().join("dive_pid_osp.toml.csv")));
    let (h1, rows1) = read_fields_from(&run_to_csv(&back, &scratch().join("dive_pid_osp.osp.csv")));
    // OSP-IS carries no record lists or probes: the OSP run writes the outputs, and every
    // column it writes is the TOML run's column, bit for bit.
    assert!(h1.len() > 20 && h1.len() < h0.len(), "{h1:?}");
    assert_eq!(rows0.len(), rows1.len());
    for (c, name) in h1.iter().enumerate() {
        let c0 = h0
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("{name}"));
        for (n, (a, b)) in rows0.iter().zip(&rows1).enumerate() {
            assert_eq!(a[c0], b[c], "{name} at row {n}");
        }
    }
    let z = h1.iter().position(|h| h == "plant.z").unwrap();
    let last: f64 = rows1.last().unwrap()[z].parse().unwrap();
    assert!(
        (last - 20.0).abs() < 0.05,
        "the events reached the autopilot: z {last}"
    );
}

#[test]
fn what_the_osp_import_does_not_run_is_an_error_at_its_line() {
    let (_, dir) = exported_dive_pid_osp();
    let xml = std::fs::read_to_string(dir.join("OspSystemStructure.xml")).unwrap();
    let line_of =
        |text: &str, needle: &str| text[..text.find(needle).unwrap()].matches('\n').count() + 1;
    let cases = [
        (
            "<Algorithm>fixedStep</Algorithm>",
            "<Algorithm>ecco</Algorithm>",
            "<Algorithm>ecco",
            vec!["algorithm 'ecco'", "fixedStep", "jacobi"],
        ),
        (
            "<Connections>",
            "<Functions>\n<Sum name=\"s\" inputCount=\"2\"/>\n</Functions>\n<Connections>",
            "<Functions>",
            vec!["<Functions> is not supported"],
        ),
        (
            "<Connections>",
            "<Connections>\n<SignalConnection>\n<Variable simulator=\"pid\" name=\"z\"/><Signal function=\"f\" name=\"in\"/></SignalConnection>",
            "<SignalConnection>",
            vec!["<SignalConnection> is not supported"],
        ),
        (
            "stepSize=\"0.05\"",
            "stepSize=\"0.05\" fmuRotation=\"1\"",
            "fmuRotation",
            vec!["attribute fmuRotation is not supported"],
        ),
        (
            "stepSize=\"0.05\"",
            "stepSize=\"0.055\"",
            "stepSize=\"0.055\"",
            vec!["not a whole multiple of the base step"],
        ),
        (
            "<Real value=\"1500\"/>",
            "<Real value=\"fast\"/>",
            "value=\"fast\"",
            vec!["fast"],
        ),
        (
            "version=\"0.1\"",
            "version=\"0.2\"",
            "version=\"0.2\"",
            vec!["OSP-IS version '0.2'"],
        ),
    ];
    for (from, to, at, needles) in cases {
        assert!(xml.contains(from), "{from}");
        let text = xml.replacen(from, to, 1);
        let file = dir.join("edited.xml");
        std::fs::write(&file, &text).unwrap();
        let e = format!("{:#}", ssp::osp_import::load(&file).expect_err(to));
        assert_scenario_error(&e, "edited.xml", line_of(&text, at), &needles);
    }
    let text = xml.replace("<EndTime>200</EndTime>", "");
    assert_ne!(text, xml);
    std::fs::write(dir.join("edited.xml"), &text).unwrap();
    let e = format!(
        "{:#}",
        ssp::osp_import::load(&dir.join("edited.xml")).unwrap_err()
    );
    assert!(e.contains("no <EndTime>"), "{e}");
    std::fs::remove_file(dir.join("edited.xml")).unwrap();
}
