//! Every numeric option of `auv-cosim run`, `run-single` and `sweep` through the table of bad
//! numbers the Python package's test walks too (tests/bad_inputs.toml): each is refused with a
//! message naming the option, no panic, and no output file created.

use crate::common::*;
use auv_harness::package;
use std::process::Command;

/// `table[key]` as text.
fn field<'a>(table: &'a toml::Value, key: &str) -> &'a str {
    table[key]
        .as_str()
        .unwrap_or_else(|| panic!("{key} is not text in {table}"))
}

#[test]
fn every_numeric_option_refuses_every_bad_number_naming_it() {
    let root = package::workspace_root();
    let text = std::fs::read_to_string(root.join("tests/bad_inputs.toml")).unwrap();
    let table: toml::Value = toml::from_str(&text).unwrap();
    let lag = fixture_fmu("lag");
    let dir = scratch();
    let (csv, rrd) = (dir.join("bad.csv"), dir.join("bad.rrd"));
    let mut checked = 0;
    for o in table["cli"].as_array().unwrap() {
        let (command, option) = (field(o, "command"), field(o, "option"));
        let input = match command {
            "run" => root.join("scenarios/plant_stern_step.toml"),
            "run-single" => lag.clone(),
            "sweep" => root.join("scenarios/montecarlo_dive_mfc.toml"),
            other => panic!("tests/bad_inputs.toml: no command {other:?}"),
        };
        let csv_option = if command == "sweep" { "--out" } else { "--csv" };
        for v in table["values"][field(o, "kind")].as_array().unwrap() {
            let v = v.as_str().unwrap();
            let out = Command::new(env!("CARGO_BIN_EXE_auv-cosim"))
                .current_dir(&dir)
                .arg(command)
                .arg(&input)
                .arg(csv_option)
                .arg(&csv)
                .arg("--rrd")
                .arg(&rrd)
                .arg(format!("{option}={v}"))
                .output()
                .unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            let what = format!("auv-cosim {command} {option}={v}");
            assert!(
                matches!(out.status.code(), Some(1 | 2)),
                "{what}: exit {:?}\n{err}",
                out.status
            );
            assert!(!err.contains("panicked"), "{what}: {err}");
            assert!(
                err.contains(option),
                "{what}: the message does not name it: {err}"
            );
            assert!(
                !csv.exists() && !rrd.exists(),
                "{what}: an output file was created"
            );
            checked += 1;
        }
    }
    assert!(checked >= 20, "only {checked} cases in the table");
}
