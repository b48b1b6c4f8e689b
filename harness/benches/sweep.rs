//! Monte Carlo benchmark (not run in CI): `cargo bench -p auv-harness --bench sweep`.
//!
//! The shipped campaign `scenarios/montecarlo_dive_mfc.toml`, 1 000 samples, on 1 thread and
//! on 2 threads: the wall time of each (best of `AUV_BENCH_REPEAT` runs, default 1) and the
//! speed-up. The goal is under 10 s on 2 cores and at least 1.8× from 1 to 2 threads.
//! Loading the campaign (packaging the FMUs when stale, checking the table) is not timed; each
//! timed run includes every thread's FMU loading and instantiation. The process CPU time of
//! each run is printed too: on a machine shared with other work the wall time shows what the
//! run got, the CPU time what it cost.

use auv_harness::package::workspace_root;
use auv_harness::sweep::Campaign;
use std::time::Instant;

const SAMPLES: u64 = 1000;

/// User + system CPU time of this process so far [s].
fn cpu_seconds() -> f64 {
    // SAFETY: getrusage fills the zeroed struct it is given.
    let u = unsafe {
        let mut u: libc::rusage = std::mem::zeroed();
        libc::getrusage(libc::RUSAGE_SELF, &mut u);
        u
    };
    let s = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    s(u.ru_utime) + s(u.ru_stime)
}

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
        .unwrap_or(1);
    let mut walls = Vec::new();
    let mut tables = Vec::new();
    for threads in [1, 2] {
        let (mut best, mut cpu) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..repeat {
            let (t, c) = (Instant::now(), cpu_seconds());
            let rows = campaign
                .run(0..SAMPLES, threads, &|_| {})
                .unwrap_or_else(|e| panic!("{e:#}"));
            best = best.min(t.elapsed().as_secs_f64());
            cpu = cpu.min(cpu_seconds() - c);
            tables.push(rows);
        }
        let ok = tables
            .last()
            .map_or(0, |r| r.iter().filter(|r| r.status == "ok").count());
        println!(
            "{SAMPLES} samples of {} on {threads} thread(s): {best:.3} s wall, {cpu:.3} s CPU \
             ({:.2} ms CPU per dive, {ok} ok)",
            path.file_name().unwrap().to_string_lossy(),
            1e3 * cpu / SAMPLES as f64
        );
        walls.push(best);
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
    println!("speed-up 1 -> 2 threads: {:.2}x", walls[0] / walls[1]);
}
