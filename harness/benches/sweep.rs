//! Monte Carlo benchmark (not run in CI): `cargo bench -p auv-harness --bench sweep`.
//!
//! The shipped campaign `scenarios/montecarlo_dive_mfc.toml`, 1 000 samples, on 1 thread and
//! on 2 threads, round-robin (1, 2, 1, 2, ...) `AUV_BENCH_REPEAT` times each (default 3) in
//! this process: the median wall time of each, the process CPU time, and the speed-up as the
//! ratio of the medians, which a machine shared with other work disturbs less than either
//! wall alone. The goal is at least 1.9× from 1 to 2 threads. Loading the campaign (packaging
//! the FMUs when stale, checking the table) is not timed; each timed run includes every
//! thread's FMU loading and instantiation. The CPU model and the load average are printed
//! before and after: the speed-up says something only when the machine had two cores to
//! give.

use auv_harness::package::workspace_root;
use auv_harness::sweep::Campaign;
use std::time::Instant;

mod common;
use common::{cpu_model, cpu_time, load_average, median};

const SAMPLES: u64 = 1000;

fn main() {
    let path = workspace_root()
        .join("scenarios")
        .join("montecarlo_dive_mfc.toml");
    let campaign = Campaign::load(&path)
        .unwrap_or_else(|e| panic!("{e:#}"))
        .with_samples(SAMPLES);
    let repeat: usize = std::env::var("AUV_BENCH_REPEAT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    println!("{}, load average {}", cpu_model(), load_average());
    let threads = [1, 2];
    let mut times: [(Vec<f64>, Vec<f64>); 2] = Default::default();
    let mut tables = Vec::new();
    for _ in 0..repeat {
        for (k, &n) in threads.iter().enumerate() {
            let (t, c) = (Instant::now(), cpu_time());
            let rows = campaign
                .run(0..SAMPLES, n, &|_| {})
                .unwrap_or_else(|e| panic!("{e:#}"));
            times[k].0.push(t.elapsed().as_secs_f64());
            times[k].1.push(cpu_time() - c);
            tables.push(rows);
        }
    }
    let ok = tables
        .last()
        .map_or(0, |r| r.iter().filter(|r| r.status == "ok").count());
    let [one, two] = times.map(|(w, c)| (median(w), median(c)));
    for (n, (wall, cpu)) in threads.iter().zip([one, two]) {
        println!(
            "{SAMPLES} samples of {} on {n} thread(s): {wall:.3} s wall, {cpu:.3} s CPU \
             ({:.2} ms CPU per dive, {ok} ok; medians of {repeat})",
            path.file_name().unwrap().to_string_lossy(),
            1e3 * cpu / SAMPLES as f64
        );
    }
    let bits = |rows: &[auv_harness::sweep::SampleRow]| -> Vec<Vec<u64>> {
        rows.iter()
            .map(|r| r.values.iter().map(|x| x.to_bits()).collect())
            .collect()
    };
    assert!(
        tables.windows(2).all(|w| bits(&w[0]) == bits(&w[1])),
        "the table depends on the thread count"
    );
    println!(
        "speed-up 1 -> 2 threads: {:.2}x (ratio of the median walls); load average {}",
        one.0 / two.0,
        load_average()
    );
}
