//! The project's own AuvPlant FMU through the whole path: package on demand, run the shipped
//! scenario, read the recording back; and `run-single` against fmpy when fmpy is installed.

use crate::common;
use auv_harness::cli::run_with_sinks;
use auv_harness::master::Master;
use auv_harness::package;
use auv_harness::scenario::Scenario;
use common::*;

#[test]
fn plant_stern_step_scenario_records_the_expected_entities() {
    let sc =
        Scenario::load(&package::workspace_root().join("scenarios/plant_stern_step.toml")).unwrap();
    let mut m = Master::from_scenario(&sc, &package::ensure_project_fmu, Some(20.0))
        .unwrap_or_else(|e| panic!("{e:#}"));
    assert!(package::fmu_dir().join("AuvPlant.fmu").is_file());
    let rrd = scratch().join("plant_stern_step.rrd");
    let csv = scratch().join("plant_stern_step.csv");
    run_with_sinks(&mut m, Some(&rrd), Some(&csv), &sc.metrics).unwrap_or_else(|e| panic!("{e:#}"));

    let (h, rows) = read_csv(&csv);
    assert_eq!(rows.len(), 2001, "20 s at 0.01 s plus t0");
    let theta = column(&h, &rows, "plant.theta");
    let z = column(&h, &rows, "plant.z");
    assert!(
        theta[2000] < -0.01,
        "+5 deg stern plane pitches the nose down: {}",
        theta[2000]
    );
    assert!(
        z[2000] > z[0] + 0.5,
        "and the vehicle dives: {} -> {}",
        z[0],
        z[2000]
    );
    let cmd = column(&h, &rows, "plant.delta_s_cmd");
    assert_eq!(cmd[499], 0.0);
    assert_eq!(cmd[500], 0.0872665, "the event lands at t = 5 s exactly");

    let c = rrd_sample_counts(&rrd);
    // Plotted series under their plot, the others under their instance.
    for e in [
        "/plots/pitch",
        "/plant/outputs",
        "/plots/depth",
        "/plots/stern\\ plane",
        "/plots/probes",
        "/world/plant",
    ] {
        assert_eq!(c.get(e), Some(&2001), "{e}: {c:?}");
    }
    assert!(
        c.keys().any(|k| k.starts_with("/world/plant/hull")),
        "{c:?}"
    );
    assert!(
        c.keys().any(|k| k.starts_with("/world/plant_path/")),
        "{c:?}"
    );
    assert!(rerun_verify(&rrd));
}

#[test]
fn run_single_equals_fmpy() {
    let fmu = package::ensure_project_fmu("AuvPlant").unwrap();
    let ours = scratch().join("single_ours.csv");
    let mut m = Master::single(&fmu, Some(5.0), Some(0.01)).unwrap();
    run_with_sinks(&mut m, None, Some(&ours), &[]).unwrap();
    let theirs = scratch().join("single_fmpy.csv");
    let (h2, r2) = fmpy_simulate(&fmu, "stop_time=5.0, output_interval=0.01", &theirs);
    let (h1, r1) = read_csv(&ours);
    let h1: Vec<String> = h1
        .iter()
        .map(|h| h.trim_start_matches("AuvPlant.").to_string())
        .collect();
    assert_eq!(h1, h2);
    assert_eq!(r1.len(), r2.len());
    for (a, b) in r1.iter().zip(&r2) {
        for (k, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                (x - y).abs() <= 1e-12 * (1.0 + y.abs()),
                "{} at t={}: {x} vs {y}",
                h2[k],
                a[0]
            );
        }
    }
}

/// Pitch driven past 85°: the plant discards the step, the run stops with the
/// instance, the call, the time and the plant's own reason, and the partial
/// recording is still readable.
#[test]
fn plant_discard_stops_the_run_with_the_reason() {
    let fmu = package::ensure_project_fmu("AuvPlant").unwrap();
    let path = scenario_file(
        "discard.toml",
        &format!(
            "stop_time = 20.0\nstep = 0.01\n\n[instances.plant]\nfmu = '{}'\n\n\
             [instances.plant.parameters]\ntheta_start = 1.47\ndelta_s_cmd = -0.3\n",
            fmu.display()
        ),
    );
    let sc = Scenario::load(&path).unwrap();
    let mut m = Master::from_scenario(&sc, &package::ensure_project_fmu, None).unwrap();
    let csv = scratch().join("discard.csv");
    let rrd = scratch().join("discard.rrd");
    let e = run_with_sinks(&mut m, Some(&rrd), Some(&csv), &[]).unwrap_err();
    let msg = format!("{e:#}");
    for part in ["plant", "fmi2DoStep", "Discard", "pitch reached"] {
        assert!(msg.contains(part), "{part:?} missing in: {msg}");
    }
    let (_, rows) = read_csv(&csv);
    assert!(rows.len() > 1, "rows up to the failure are kept");
    assert!(rrd_sample_counts(&rrd)
        .values()
        .any(|&n| n as usize >= rows.len() - 1));
    assert!(rerun_verify(&rrd), "the partial recording verifies");
}
