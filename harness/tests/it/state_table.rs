//! The master against the FMI 2.0 state table (tests/fixtures/fmi2_state_table.h): every C
//! fixture refuses a call the table forbids, and a logging shim applies the same table to the
//! project's FMUs. Every shipped scenario, a sweep with resets, and run-single of every FMU
//! must leave no line "FMI 2.0 state table:" on stderr.
//!
//! Why a shim and not a checker instance beside the shipped FMUs: a checker only sees the calls
//! made to itself, while the calls that differ between FMUs (connected inputs set in
//! Initialization Mode, events on tunable parameters, reads of recorded outputs, fmi2Reset
//! between sweep samples, fmi2Terminate and fmi2FreeInstance whose statuses nobody reads) are
//! made to the real FMUs. The shim sees every one of them and changes none.

use crate::common;
use auv_harness::importer::Fmu;
use auv_harness::package;
use common::*;
use std::path::{Path, PathBuf};

const MARK: &str = "FMI 2.0 state table:";

/// The project FMUs the shipped scenarios use.
const PROJECT_FMUS: [&str; 8] = [
    "AuvPlant",
    "HeadingAutopilot",
    "LqgAutopilot",
    "ModelFollowingAutopilot",
    "OceanCurrent",
    "PidAutopilot",
    "StateSpace",
    "ZigzagPilot",
];

/// Run `auv-cosim` with `args`; panics unless it exits 0 without a state-table line.
fn cosim_clean(args: &[&str]) -> String {
    let o = auv_cosim(&scratch(), args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "auv-cosim {args:?}: {err}");
    let lines: Vec<&str> = err.lines().filter(|l| l.contains(MARK)).collect();
    assert!(
        lines.is_empty(),
        "auv-cosim {args:?}:\n{}",
        lines.join("\n")
    );
    err
}

/// The project FMU `id`, packaged, inside the shim.
fn project_shimmed(id: &str) -> PathBuf {
    shimmed(&package::ensure_project_fmu(id).unwrap_or_else(|e| panic!("{id}: {e:#}")))
}

/// `scenario` copied to `<scratch>/shimmed_scenarios/`, its project FMUs replaced by their
/// shimmed archives.
fn with_shimmed_fmus(scenario: &Path) -> PathBuf {
    let mut text = std::fs::read_to_string(scenario).unwrap();
    for id in PROJECT_FMUS {
        let key = format!("fmu = \"{id}\"");
        if text.contains(&key) {
            let path = project_shimmed(id);
            text = text.replace(&key, &format!("fmu = \"{}\"", path.display()));
        }
    }
    for line in text
        .lines()
        .filter(|l| l.trim_start().starts_with("fmu = "))
    {
        assert!(
            line.contains(".fmu\""),
            "{}: an FMU the test does not shim: {line}",
            scenario.display()
        );
    }
    let dir = scratch().join("shimmed_scenarios");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(scenario.file_name().unwrap());
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_fixture_refuses_what_the_table_forbids_and_says_why() {
    let fmu = Fmu::load(&fixture_fmu("lag")).unwrap();
    let mut i = fmu.instantiate("l", false).unwrap();
    let mut y = [0.0];
    let refused = |e: auv_harness::importer::FmiError, why: &str| {
        let text = e.to_string();
        assert!(text.contains("returned Error"), "{text}");
        assert!(text.contains(&format!("{MARK} {why}")), "{text}");
    };
    refused(
        i.get(&[1], &mut y).unwrap_err(),
        "fmi2GetReal is not allowed in state instantiated",
    );
    refused(
        i.do_step(0.0, 0.1).unwrap_err(),
        "fmi2DoStep is not allowed in state instantiated",
    );
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    refused(
        i.terminate().unwrap_err(),
        "fmi2Terminate is not allowed in state initializationMode",
    );
    i.exit_initialization_mode().unwrap();
    // tau (vr 2) is a fixed parameter: settable before initialization only; u is an input.
    refused(
        i.set(&[2], &[2.0]).unwrap_err(),
        "fmi2SetReal of value reference 2 (causality p, variability f, initial e) is not \
         allowed in state stepComplete",
    );
    i.set(&[0], &[1.0]).unwrap();
    i.do_step(0.0, 0.1).unwrap();
}

#[test]
fn the_shim_logs_what_the_table_forbids_and_changes_nothing() {
    let fmu = Fmu::load(&project_shimmed("StateSpace")).unwrap();
    let mut i = fmu.instantiate("s", false).unwrap();
    let e = i.get(&[0], &mut [0.0]).unwrap_err().to_string();
    assert!(
        e.contains(&format!(
            "{MARK} fmi2GetReal is not allowed in state instantiated"
        )),
        "{e}"
    );
    // The same scenario with and without the shim: the same CSV, byte for byte.
    let scenario = package::workspace_root().join("scenarios/seed001_depth_step.toml");
    let plain = scratch().join("seed001_plain.csv");
    let shim = scratch().join("seed001_shim.csv");
    cosim_clean(&[
        "run",
        scenario.to_str().unwrap(),
        "--no-rrd",
        "--csv",
        plain.to_str().unwrap(),
    ]);
    cosim_clean(&[
        "run",
        with_shimmed_fmus(&scenario).to_str().unwrap(),
        "--no-rrd",
        "--csv",
        shim.to_str().unwrap(),
    ]);
    assert!(
        std::fs::read(&plain).unwrap() == std::fs::read(&shim).unwrap(),
        "the shim changed the run"
    );
}

#[test]
fn every_shipped_scenario_leaves_no_state_table_error() {
    for sc in &shipped_scenarios() {
        let copy = with_shimmed_fmus(sc);
        let copy = copy.to_str().unwrap();
        cosim_clean(&["run", copy, "--no-rrd"]);
        if std::fs::read_to_string(sc).unwrap().contains("[sweep]") {
            // Samples one after another on the same instances: fmi2Reset in between.
            let out = scratch().join("shimmed_sweep.csv");
            cosim_clean(&[
                "sweep",
                copy,
                "--samples",
                "3",
                "--threads",
                "1",
                "--out",
                out.to_str().unwrap(),
            ]);
        }
    }
}

#[test]
fn run_single_of_every_fmu_leaves_no_state_table_error() {
    for id in PROJECT_FMUS {
        cosim_clean(&["run-single", project_shimmed(id).to_str().unwrap()]);
    }
    for name in [
        "lag", "gain", "counter", "bouncing", "types", "resource", "chain",
    ] {
        cosim_clean(&["run-single", fixture_fmu(name).to_str().unwrap()]);
    }
}
