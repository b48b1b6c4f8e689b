//! A scenario on the FMUs' FMI 3.0 builds against the same scenario on their FMI 2.0 archives
//! (not run in CI): `cargo bench -p auv-harness --bench fmi3 [-- SCENARIO.toml ...]`
//! (default: `dive_pid`, `dive_mfc`).
//!
//! Each run is the master with no sinks, timed from its first communication point to its last
//! (the progress callback marks them), so loading and the FMUs' initialization are not in it.
//! The two versions alternate, [`RUNS`] times each, on one machine in one process; the figure
//! is the ratio of the medians (FMI 3.0 / FMI 2.0), which a loaded machine disturbs less than
//! either time alone. Both runs end in the same last row, which is checked.
//!
//! `-- --once 2|3 SCENARIO.toml` makes one run of one version, for instruction counts that no
//! load disturbs: `valgrind --tool=callgrind <bench binary> --once 2 ...` against `--once 3`.

use auv_harness::master::{Master, Row, Sink};
use auv_harness::package::{ensure_project_fmu, workspace_root};
use auv_harness::scenario::Scenario;
use std::time::Instant;

const RUNS: usize = 9;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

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

/// One run of `file` on the FMI `fmi` builds: its wall time over the steps and its last row.
fn run(file: &str, fmi: u8) -> (f64, Vec<u64>) {
    let mut sc = Scenario::load(&workspace_root().join(file)).expect("scenario");
    sc.use_fmi_version(fmi);
    let mut m = Master::from_scenario(&sc, &ensure_project_fmu, None).expect("master");
    let mut last = LastRow(Vec::new());
    let (mut start, mut end) = (None, Instant::now());
    m.run(&mut [&mut last], &mut |n| {
        let now = Instant::now();
        if n == 0 {
            start = Some(now);
        }
        end = now;
    })
    .expect("run");
    let wall = end.duration_since(start.expect("progress at n = 0"));
    (
        wall.as_secs_f64(),
        last.0.iter().map(|x| x.to_bits()).collect(),
    )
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
            let (wall, _) = run(file, fmi);
            println!("{file}: FMI {fmi}.0 {:.1} ms", wall * 1e3);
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
        "median of {RUNS} runs each, alternating, from the first communication point to the last:"
    );
    for file in &files {
        let (mut two, mut three) = (Vec::new(), Vec::new());
        for _ in 0..RUNS {
            let (w2, row2) = run(file, 2);
            let (w3, row3) = run(file, 3);
            assert_eq!(row2, row3, "{file}: the two versions end in different rows");
            two.push(w2);
            three.push(w3);
        }
        let (a, b) = (median(two), median(three));
        println!(
            "{file}: FMI 2.0 {:.1} ms, FMI 3.0 {:.1} ms, ratio FMI 3.0 / FMI 2.0 = {:.3}",
            a * 1e3,
            b * 1e3,
            b / a
        );
    }
}
