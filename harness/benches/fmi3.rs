//! A scenario on the FMUs' FMI 3.0 builds against the same scenario on their FMI 2.0 archives
//! (not run in CI): `cargo bench -p auv-harness --bench fmi3 [-- SCENARIO.toml ...]`
//! (default: `dive_pid`, `dive_mfc`).
//!
//! Each run is the master with no sinks, timed from its first communication point (the
//! progress callback marks it) to its last for the wall, to the end of the run for the
//! process's CPU time (so the FMUs' terminate is in it too), so loading and the FMUs'
//! initialization are in neither. The two versions alternate, [`RUNS`] times each, on
//! one machine in one process; the figures are the ratios of the medians (FMI 3.0 / FMI 2.0),
//! which a loaded machine disturbs less than either time alone, and the CPU time's less than
//! the wall's (time this process waits for a core is in the wall only). Both runs end in the
//! same last row, which is checked.
//!
//! `-- --once 2|3 SCENARIO.toml` makes one run of one version, for instruction counts that no
//! load disturbs: `valgrind --tool=callgrind <bench binary> --once 2 ...` against `--once 3`.

use auv_harness::master::{Master, Row, Sink};
use auv_harness::package::{ensure_project_fmu, workspace_root};
use auv_harness::scenario::Scenario;
use std::time::Instant;

mod common;
use common::{cpu_model, cpu_time, load_average, median};

const RUNS: usize = 9;

/// A sink that keeps the last row's values.
struct LastRow(Vec<f64>);

impl Sink for LastRow {
    fn row(&mut self, row: &Row) -> anyhow::Result<()> {
        self.0.clear();
        self.0.extend_from_slice(row.values);
        Ok(())
    }

    fn finish(&mut self) -> anyhow::Result<()> {
        Ok(())
    }
}

/// A run's wall and CPU time over its steps [s].
struct Times {
    wall: f64,
    cpu: f64,
}

/// One run of `file` on the FMI `fmi` builds: its times and its last row.
fn run(file: &str, fmi: u8) -> (Times, Vec<u64>) {
    let mut sc = Scenario::load(&workspace_root().join(file)).expect("scenario");
    sc.use_fmi_version(fmi);
    let mut m = Master::from_scenario(&sc, &ensure_project_fmu, None).expect("master");
    let mut last = LastRow(Vec::new());
    let (mut start, mut end, mut cpu_start) = (None, Instant::now(), 0.0);
    m.run(&mut [&mut last], &mut |n| {
        let now = Instant::now();
        if n == 0 {
            start = Some(now);
            cpu_start = cpu_time();
        }
        end = now;
    })
    .expect("run");
    let cpu = cpu_time() - cpu_start;
    let wall = end.duration_since(start.expect("progress at n = 0"));
    let times = Times {
        wall: wall.as_secs_f64(),
        cpu,
    };
    (times, last.0.iter().map(|x| x.to_bits()).collect())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut files: Vec<String> = args
        .iter()
        .filter(|a| a.ends_with(".toml"))
        .cloned()
        .collect();
    if let Some(at) = args.iter().position(|a| a == "--once") {
        let fmi: u8 = args
            .get(at + 1)
            .and_then(|v| v.parse().ok())
            .expect("--once 2|3");
        for file in &files {
            let (t, _) = run(file, fmi);
            println!(
                "{file}: FMI {fmi}.0 {:.1} ms wall, {:.1} ms CPU",
                t.wall * 1e3,
                t.cpu * 1e3
            );
        }
        return;
    }
    if files.is_empty() {
        files = vec![
            "scenarios/dive_pid.toml".into(),
            "scenarios/dive_mfc.toml".into(),
        ];
    }
    println!(
        "{}, load average {}; median of {RUNS} runs each, alternating, over the steps:",
        cpu_model(),
        load_average()
    );
    for file in &files {
        let mut runs: [Vec<Times>; 2] = [Vec::new(), Vec::new()];
        for _ in 0..RUNS {
            let (t2, row2) = run(file, 2);
            let (t3, row3) = run(file, 3);
            assert_eq!(row2, row3, "{file}: the two versions end in different rows");
            runs[0].push(t2);
            runs[1].push(t3);
        }
        let of = |k: usize, f: fn(&Times) -> f64| median(runs[k].iter().map(f).collect());
        let (wall, cpu) = (
            [of(0, |t| t.wall), of(1, |t| t.wall)],
            [of(0, |t| t.cpu), of(1, |t| t.cpu)],
        );
        println!(
            "{file}: wall FMI 2.0 {:.1} ms, FMI 3.0 {:.1} ms, ratio {:.3}; \
             CPU FMI 2.0 {:.1} ms, FMI 3.0 {:.1} ms, ratio {:.3} (FMI 3.0 / FMI 2.0)",
            wall[0] * 1e3,
            wall[1] * 1e3,
            wall[1] / wall[0],
            cpu[0] * 1e3,
            cpu[1] * 1e3,
            cpu[1] / cpu[0]
        );
    }
    println!("load average {}", load_average());
}
