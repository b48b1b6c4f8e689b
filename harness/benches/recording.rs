//! What recording costs beside simulating (not run in CI):
//! `cargo bench -p auv-harness --bench recording [-- SCENARIO]`.
//!
//! The main job (`scenarios/dive_mfc.toml`: AuvPlant + ModelFollowingAutopilot, 200 s at
//! 100 Hz; every plant input and output, every autopilot output, 5 probes) run to its end without sinks, with the `.rrd` only, with the
//! `.csv` only and with both; each the median of 7 runs, wall time from before the sinks are
//! created to after they have finished (the `.rrd` footer written), and the CPU time of the
//! whole process over the same span (all threads: the writers run beside the simulation, so on
//! a machine with a second core the wall grows less than the CPU). The recording's cost is the
//! difference to the run without sinks. Cases are run round-robin, so a burst of load from
//! elsewhere hits all of them alike.

use auv_harness::csv::CsvWriter;
use auv_harness::master::{Master, Sink};
use auv_harness::package::{ensure_project_fmu, workspace_root};
use auv_harness::plots;
use auv_harness::recording::RerunRecorder;
use auv_harness::scenario::Scenario;
use std::path::Path;
use std::time::Instant;

mod common;
use common::{cpu_model, cpu_time, load_average, median};

const RUNS: usize = 7;

fn main() {
    let file = std::env::args()
        .skip(1)
        .find(|a| a.ends_with(".toml"))
        .unwrap_or_else(|| "scenarios/dive_mfc.toml".into());
    let sc = Scenario::load(&workspace_root().join(&file)).expect("scenario");
    let dir = tempfile::tempdir().unwrap();
    let rrd = dir.path().join("bench.rrd");
    let csv = dir.path().join("bench.csv");
    let run = |rrd: Option<&Path>, csv: Option<&Path>| -> (f64, f64) {
        let mut m = Master::from_scenario(&sc, &ensure_project_fmu, None).expect("master");
        let layout = m.layout().clone();
        let plots = plots::resolve(&sc, &layout).expect("plots");
        let (t, cpu) = (Instant::now(), cpu_time());
        let mut rec = rrd.map(|p| RerunRecorder::create(p, &layout, &plots).unwrap());
        let mut out = csv.map(|p| CsvWriter::create(p, &layout).unwrap());
        let mut sinks: Vec<&mut dyn Sink> = Vec::new();
        if let Some(r) = rec.as_mut() {
            sinks.push(r);
        }
        if let Some(c) = out.as_mut() {
            sinks.push(c);
        }
        m.run(&mut sinks, &mut |_| {}).expect("run");
        drop(sinks);
        drop(rec);
        drop(out);
        (t.elapsed().as_secs_f64(), cpu_time() - cpu)
    };
    let cases: [(&str, Option<&Path>, Option<&Path>); 4] = [
        ("no recording", None, None),
        (".rrd", Some(&rrd), None),
        (".csv", None, Some(&csv)),
        (".rrd + .csv", Some(&rrd), Some(&csv)),
    ];
    let mut times: Vec<(Vec<f64>, Vec<f64>)> = vec![Default::default(); cases.len()];
    for _ in 0..RUNS {
        for (k, (_, r, c)) in cases.iter().enumerate() {
            let (wall, cpu) = run(*r, *c);
            times[k].0.push(wall);
            times[k].1.push(cpu);
        }
    }
    println!(
        "{file}: median of {RUNS} runs ({}, load average {} at the end)",
        cpu_model(),
        load_average()
    );
    let (mut base_wall, mut base_cpu) = (None, None);
    for ((what, r, c), (walls, cpus)) in cases.into_iter().zip(times) {
        let (t, cpu) = (median(walls), median(cpus));
        let sim = *base_wall.get_or_insert(t);
        let sim_cpu = *base_cpu.get_or_insert(cpu);
        let size = |p: Option<&Path>| {
            p.and_then(|p| std::fs::metadata(p).ok())
                .map_or(0, |m| m.len())
        };
        println!(
            "{what:>14}: {t:.4} s wall, {cpu:.4} s CPU; recording costs {:.4} s wall = {:.2}x \
             the simulation, {:.4} s CPU ({} bytes)",
            t - sim,
            (t - sim) / sim,
            cpu - sim_cpu,
            size(r) + size(c)
        );
    }
}
