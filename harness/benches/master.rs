//! Master overhead benchmark (not run in CI): `cargo bench -p auv-harness --bench master`.
//!
//! 1. The plant's own cost per 0.01 s step: `fmi2DoStep` + one `fmi2GetReal` of its outputs,
//!    called directly through the importer (what any master must pay).
//! 2. The same 200 s run at 100 Hz through `Master` with no sinks: the difference is the
//!    master's overhead per step.
//! 3. 200 s at 100 Hz with the Rerun recording and the CSV written, for the wall time.

use auv_harness::cli::run_with_sinks;
use auv_harness::importer::Fmu;
use auv_harness::master::Master;
use auv_harness::package::ensure_project_fmu;
use std::time::Instant;

fn main() {
    let fmu_path = ensure_project_fmu("AuvPlant").expect("package the AuvPlant FMU");
    let steps = 20_000u64;
    let h = 0.01;

    // 1. raw FMU cost
    let fmu = Fmu::load(&fmu_path).unwrap();
    let n_out = fmu.md.outputs.len();
    let vrs: Vec<u32> = fmu
        .md
        .outputs
        .iter()
        .map(|u| fmu.md.variables[u.variable].value_reference)
        .collect();
    let mut out = vec![0.0; n_out];
    let mut raw = f64::INFINITY;
    for _ in 0..3 {
        let mut i = fmu.instantiate("raw", false).unwrap();
        i.setup_experiment(None, 0.0, Some(steps as f64 * h))
            .unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let t = Instant::now();
        for n in 0..steps {
            i.get(&vrs, &mut out).unwrap();
            i.do_step(n as f64 * h, h).unwrap();
        }
        raw = raw.min(t.elapsed().as_secs_f64() / steps as f64);
    }

    // 2. master, no sinks
    let mut master_t = f64::INFINITY;
    for _ in 0..3 {
        let mut m = Master::single(&fmu_path, Some(steps as f64 * h), Some(h)).unwrap();
        let t = Instant::now();
        m.run(&mut [], &mut |_| {}).unwrap();
        master_t = master_t.min(t.elapsed().as_secs_f64() / steps as f64);
    }

    // 3. with recording
    let dir = tempfile::tempdir().unwrap();
    let rrd = dir.path().join("bench.rrd");
    let csv = dir.path().join("bench.csv");
    let mut m = Master::single(&fmu_path, Some(steps as f64 * h), Some(h)).unwrap();
    let t = Instant::now();
    run_with_sinks(&mut m, Some(&rrd), Some(&csv), &[]).unwrap();
    let with_rec = t.elapsed().as_secs_f64();

    println!(
        "plant FMU alone (DoStep + GetReal of {n_out} outputs): {:.2} us/step",
        raw * 1e6
    );
    println!(
        "master, no recording: {:.2} us/step -> overhead {:.2} us/step ({:.1} % of the FMU)",
        master_t * 1e6,
        (master_t - raw) * 1e6,
        (master_t - raw) / raw * 100.0
    );
    println!(
        "200 s at 100 Hz: {:.3} s wall without recording, {:.3} s with .rrd + .csv ({} + {} bytes)",
        master_t * steps as f64,
        with_rec,
        std::fs::metadata(&rrd).map(|m| m.len()).unwrap_or(0),
        std::fs::metadata(&csv).map(|m| m.len()).unwrap_or(0)
    );
}
