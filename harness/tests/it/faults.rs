//! A fault at every step: the fixture `fault` (tests/fixtures/fault) returns fmi2Discard,
//! fmi2Error or fmi2Fatal at a step drawn from its seed, beside AuvPlant. Under `run`, `sweep`
//! and the SSP round trip (`export --ssp`, then `run` of the archive) no fault may cause a
//! panic, lose a row finished before it, or leave an output file unreadable: every CSV ends on
//! a whole row, every `.rrd` passes `rerun rrd verify`.

use crate::common::*;
use auv_harness::package;
use std::path::{Path, PathBuf};

/// Seeds per kind of fault.
const SEEDS: i64 = 6;
/// The fault comes at one of the first this many steps (of 200 in the 2 s run).
const WITHIN: i64 = 150;
/// The base step of plant_stern_step [s].
const H: f64 = 0.01;
/// fmi2Status of each fault, with the status a sweep row gets.
const FAULTS: [(i64, &str); 3] = [(2, "discard"), (3, "error"), (4, "fatal")];

/// plant_stern_step to 2 s with a `fault` instance (extra TOML appended).
fn faulty_scenario(dir: &Path, status: i64, seed: i64, extra: &str) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let text =
        std::fs::read_to_string(package::workspace_root().join("scenarios/plant_stern_step.toml"))
            .unwrap()
            .replace("stop_time = 60.0", "stop_time = 2.0");
    let p = dir.join("faulty.toml");
    std::fs::write(
        &p,
        format!(
            "{text}\n[instances.fault]\nfmu = \"{}\"\n\n[instances.fault.parameters]\n\
             status = {status}\nseed = {seed}\nwithin = {WITHIN}\n{extra}",
            fixture_fmu("fault").display()
        ),
    )
    .unwrap();
    p
}

/// Run `input` (a scenario or an SSP) into run.csv / run.rrd in `dir`; the fault's step and
/// the rows.
fn faulty_run(dir: &Path, input: &Path) -> (i64, Vec<Vec<f64>>, String) {
    let (csv, rrd) = (dir.join("run.csv"), dir.join("run.rrd"));
    let out = auv_cosim(dir, &args!["run", input, "--csv", csv, "--rrd", rrd]);
    let err = stderr(&out);
    assert!(!err.contains("panicked"), "{err}");
    // The fixture checks the FMI 2.0 state table: after fmi2Fatal not even fmi2FreeInstance.
    assert!(!err.contains("is not allowed in state"), "{err}");
    assert_eq!(
        out.status.code(),
        Some(1),
        "a fault is an error of the run: {err}"
    );
    let (header, rows) = finished_files(&csv, &rrd);
    let col = header.iter().position(|c| c == "fault.fault_step").unwrap();
    (rows[0][col] as i64, rows, err)
}

#[test]
fn a_fault_at_any_step_of_a_run_keeps_every_row_before_it() {
    for (status, name) in FAULTS {
        for seed in 0..SEEDS {
            let dir = scratch().join(format!("run-{name}-{seed}"));
            let sc = faulty_scenario(&dir, status, seed, "");
            let (k, rows, err) = faulty_run(&dir, &sc);
            assert!((1..=WITHIN).contains(&k), "{k}");
            // Rows at t = 0 and after each of the k - 1 steps before the fault.
            assert_eq!(rows.len() as i64, k, "{name} seed {seed}: {err}");
            let last = rows.last().unwrap()[0];
            assert!((last - (k - 1) as f64 * H).abs() < 1e-9, "{last} {k}");
            // The FMU's own message reaches the user.
            assert!(err.contains(&format!("at step {k} ")), "{err}");
        }
    }
}

#[test]
fn a_fault_in_an_ssp_round_trip_keeps_the_same_rows() {
    for (status, name) in FAULTS {
        let seed = 3;
        let dir = scratch().join(format!("ssp-{name}"));
        let sc = faulty_scenario(&dir, status, seed, "");
        let (_, direct, _) = faulty_run(&dir, &sc);
        let ssp = dir.join("faulty.ssp");
        let out = auv_cosim(&dir, &args!["export", sc, "--ssp", ssp]);
        assert!(out.status.success(), "{}", stderr(&out));
        let (_, through_ssp, _) = faulty_run(&dir, &ssp);
        assert_eq!(through_ssp, direct, "{name}");
    }
}

#[test]
fn a_fault_in_every_sample_of_a_sweep_keeps_every_sample() {
    for (status, name) in FAULTS {
        let dir = scratch().join(format!("sweep-{name}"));
        let seeds: Vec<String> = (0..SEEDS).map(|s| s.to_string()).collect();
        let sc = faulty_scenario(
            &dir,
            status,
            0,
            &format!(
                "\n[sweep]\noutputs = [\"final(fault.steps)\", \"final(fault.fault_step)\"]\n\
                 record = [\"plant.z\"]\n\n[[sweep.vary]]\nset = \"fault.seed\"\ngrid = [{}]\n",
                seeds.join(", ")
            ),
        );
        let (table, rrd) = (dir.join("table.csv"), dir.join("ensemble.rrd"));
        let args = args!["sweep", sc, "--threads", "2", "--out", table, "--rrd", rrd];
        let out = auv_cosim(&dir, &args);
        let err = stderr(&out);
        assert!(!err.contains("panicked"), "{err}");
        assert!(
            out.status.success(),
            "a failed sample is a row, not a failed sweep: {err}"
        );
        let text = std::fs::read_to_string(&table).unwrap();
        assert!(text.ends_with('\n'));
        let (header, rows) = read_fields(&table);
        let at = |c: &str| header.iter().position(|h| h == c).unwrap();
        let (steps, fault_step, status_col, end) = (
            at("final(fault.steps)"),
            at("final(fault.fault_step)"),
            at("status"),
            at("end_time"),
        );
        assert_eq!(rows.len() as i64, SEEDS, "{text}");
        for (i, row) in rows.iter().enumerate() {
            assert_eq!(row.len(), header.len());
            assert_eq!(row[0], i.to_string());
            assert_eq!(row[status_col], name, "{text}");
            let k: f64 = row[fault_step].parse().unwrap();
            assert_eq!(row[steps].parse::<f64>().unwrap(), k - 1.0, "{text}");
            let end_time: f64 = row[end].parse().unwrap();
            assert!((end_time - (k - 1.0) * H).abs() < 1e-9, "{text}");
        }
        assert!(rerun_verify(&rrd), "rerun rrd verify {}", rrd.display());
    }
}
