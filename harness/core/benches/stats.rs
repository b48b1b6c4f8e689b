//! What collecting the per-instance statistics costs (not run in CI):
//! `cargo bench -p auv-cosim-core --bench stats [-- SCENARIO.toml ...]` (default: `dive_pid`).
//!
//! The same scenario runs on one master with the statistics off and on (`Master::run_with`'s
//! `timed`: the DoStep counts, the sampled call timings), with no sink, so nothing else of a
//! run dilutes their cost. Each run is timed from its first communication point to its last
//! (the progress callback marks them) for the wall and the CPU time of the thread that runs
//! it (the kernel's count in nanoseconds: the process's `getrusage` figure can move in
//! scheduler ticks, a sizeable share of a 50 ms run). Off and on
//! alternate (off-on, on-off, ...), [`RUNS`] times each, in one process; the figures are the medians and the ratio
//! of the medians (on / off), which a loaded machine disturbs less than either time alone.
//! Both end in the same last row, which is checked.

use auv_cosim_core::master::{Master, Row, Sink};
use auv_cosim_core::package::{ensure_project_fmu, workspace_root};
use auv_cosim_core::scenario::Scenario;
use std::time::Instant;

// The tool's benches' helpers; this one lives in the core, which builds without the Rerun SDK.
// It times one thread, so the process's `cpu_time` goes unused here.
#[path = "../../benches/common/mod.rs"]
#[allow(dead_code)]
mod common;
use common::{cpu_model, load_average, median};

const RUNS: usize = 21;

/// CPU time of the calling thread so far [s].
fn thread_cpu_time() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime only writes the struct it is given.
    let r = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    assert_eq!(r, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID)");
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

/// A sink that keeps the last row's values (bits).
struct LastRow(Vec<u64>);

impl Sink for LastRow {
    fn row(&mut self, row: &Row) -> anyhow::Result<()> {
        self.0.clear();
        self.0.extend(row.values.iter().map(|x| x.to_bits()));
        Ok(())
    }

    fn finish(&mut self) -> anyhow::Result<()> {
        Ok(())
    }
}

/// One run of `m`'s scenario, timed or not: its wall and CPU time over the steps [s], and its
/// last row.
fn run(m: &mut Master, timed: bool) -> (f64, f64, Vec<u64>) {
    let mut last = LastRow(Vec::new());
    let (mut start, mut end, mut cpu_start, mut cpu_end) = (None, Instant::now(), 0.0, 0.0);
    let stats = m
        .run_with(
            &mut [&mut last],
            &mut |n| {
                let now = Instant::now();
                if n == 0 {
                    start = Some(now);
                    cpu_start = thread_cpu_time();
                }
                end = now;
                cpu_end = thread_cpu_time();
            },
            timed,
        )
        .expect("run");
    assert_eq!(stats.timing.is_some(), timed);
    let wall = end.duration_since(start.expect("progress at n = 0"));
    (wall.as_secs_f64(), cpu_end - cpu_start, last.0)
}

fn main() {
    let mut files: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a.ends_with(".toml"))
        .collect();
    if files.is_empty() {
        files = vec!["scenarios/dive_pid.toml".into()];
    }
    println!(
        "{}, load average {}; median of {RUNS} runs each, alternating, over the steps:",
        cpu_model(),
        load_average()
    );
    for file in &files {
        let sc = Scenario::load(&workspace_root().join(file)).expect("scenario");
        let fmus = Master::from_scenario(&sc, &ensure_project_fmu, None)
            .expect("master")
            .fmus()
            .to_vec();
        let mut times: [(Vec<f64>, Vec<f64>); 2] = Default::default();
        let mut last: [Vec<u64>; 2] = Default::default();
        for r in 0..RUNS {
            // Off then on, then on then off: a drift of the machine's speed over the bench
            // weighs on both alike.
            let order = if r % 2 == 0 { [0, 1] } else { [1, 0] };
            for k in order {
                let timed = k == 1;
                let mut m =
                    Master::from_fmus(&sc, fmus.clone(), &Default::default()).expect("master");
                let (wall, cpu, row) = run(&mut m, timed);
                times[k].0.push(wall);
                times[k].1.push(cpu);
                last[k] = row;
            }
        }
        assert_eq!(last[0], last[1], "{file}: the runs end in different rows");
        let [off, on] = times.map(|(w, c)| (median(w), median(c)));
        println!(
            "{file}: wall off {:.1} ms, on {:.1} ms, ratio {:.3}; \
             CPU off {:.1} ms, on {:.1} ms, ratio {:.3} (with statistics / without)",
            off.0 * 1e3,
            on.0 * 1e3,
            on.0 / off.0,
            off.1 * 1e3,
            on.1 * 1e3,
            on.1 / off.1
        );
    }
    println!("load average {}", load_average());
}
