//! `auv-cosim sweep SCENARIO [--samples N] [--seed S] [--threads K] [--out FILE.csv]
//! [--rrd FILE.rrd [--output-interval T]] [--isolate] [--call-timeout S]`: a campaign
//! ([`crate::sweep`]) on every core, one CSV row per sample.
//!
//! The CSV has the columns of [`Campaign::columns`]: `sample`, each varied value, each output,
//! `status`, `end_time`, numbers in the run CSV's shortest round-trip form. Progress goes to
//! stderr (a bar on a terminal, a line every 5 s otherwise), then one line per sample that did
//! not end `ok` (the first few) and a summary line. With `--isolate` a sample whose FMU
//! crashes or hangs is a `crash` or `hang` row, and the next sample gets a fresh process.
//! SIGINT, SIGTERM or SIGHUP start no new sample: the samples running finish, the files are
//! written with every finished sample, and the exit code is 130 / 143 / 129
//! ([`super::interrupt`] has the rule for repeated signals).

use crate::csv::{field, fmt_f64};
use crate::master::RunOptions;
use crate::outputs;
use crate::scenario::Scenario;
use crate::sweep::{Campaign, SampleRow};
use anyhow::{bail, Context, Result};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Samples that did not end `ok` listed one per line before the summary.
const LISTED_FAILURES: usize = 10;

/// What `auv-cosim sweep` was given.
#[derive(clap::Args)]
pub struct SweepArgs {
    /// Scenario file with a [sweep] table.
    scenario: PathBuf,
    /// Number of samples (overrides [sweep] samples; at least 1).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    samples: Option<u64>,
    /// Seed of the draws (overrides [sweep] seed).
    #[arg(long)]
    seed: Option<u64>,
    /// Threads (default: every core).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    threads: Option<u64>,
    /// CSV file to write (default: <scenario name>_sweep.csv).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Ensemble recording of the [sweep] record signals, with their envelope.
    #[arg(long)]
    rrd: Option<PathBuf>,
    /// A point every T seconds in the ensemble recording (a multiple of the step; default:
    /// the scenario's output_interval, else at most 1000 points per sample). The outputs are
    /// over every base step.
    #[arg(long, value_name = "T", requires = "rrd", allow_negative_numbers = true,
          value_parser = super::times::parse_time)]
    output_interval: Option<f64>,
    #[command(flatten)]
    isolation: super::Isolation,
}

/// Progress of a campaign on stderr, updated from every worker thread.
enum Progress {
    Bar(indicatif::ProgressBar),
    Lines {
        start: Instant,
        last: Mutex<Instant>,
        total: u64,
    },
}

impl Progress {
    fn new(total: u64) -> Self {
        if std::io::stderr().is_terminal() {
            Progress::Bar(super::progress::bar(total, "samples"))
        } else {
            let now = Instant::now();
            Progress::Lines {
                start: now,
                last: Mutex::new(now),
                total,
            }
        }
    }

    fn update(&self, done: u64) {
        match self {
            Progress::Bar(bar) => bar.set_position(done),
            Progress::Lines { start, last, total } => {
                let Ok(mut last) = last.lock() else { return };
                if last.elapsed() < Duration::from_secs(5) || done >= *total {
                    return;
                }
                *last = Instant::now();
                super::say(format_args!(
                    "progress: {done}/{total} samples ({:.0} %), {:.0} s wall",
                    100.0 * done as f64 / *total as f64,
                    start.elapsed().as_secs_f64()
                ));
            }
        }
    }

    fn finish(&self) {
        if let Progress::Bar(bar) = self {
            bar.finish_and_clear();
        }
    }
}

/// Write the campaign's table to `path`.
pub fn write_csv(path: &Path, columns: &[String], rows: &[SampleRow]) -> Result<()> {
    let f = std::fs::File::create(path)
        .with_context(|| format!("cannot create CSV file {}", path.display()))?;
    let mut out = std::io::BufWriter::new(f);
    let header: Vec<String> = columns.iter().map(|c| field(c).into_owned()).collect();
    let mut text = header.join(",");
    text.push('\n');
    for r in rows {
        text.push_str(&r.sample.to_string());
        for &v in &r.values {
            text.push(',');
            fmt_f64(v, &mut text);
        }
        text.push(',');
        text.push_str(&r.status);
        text.push(',');
        fmt_f64(r.end_time, &mut text);
        text.push('\n');
    }
    out.write_all(text.as_bytes())
        .and_then(|_| out.flush())
        .with_context(|| format!("writing {}", path.display()))
}

/// `auv-cosim sweep`.
pub fn run(a: SweepArgs) -> Result<()> {
    super::interrupt::install()?;
    let options = a.isolation.apply(RunOptions::default());
    let sc = Scenario::load(&a.scenario)?;
    let mut campaign = Campaign::of_with(sc, &crate::package::ensure_project_fmu, options)?;
    if let Some(n) = a.samples {
        campaign = campaign.with_samples(n);
    }
    if let Some(s) = a.seed {
        campaign = campaign.with_seed(s);
    }
    if let Some(t) = a.output_interval {
        campaign = campaign.with_output_interval(t)?;
    }
    if a.rrd.is_some() && campaign.record().is_empty() {
        bail!("--rrd: the [sweep] table names no signals to record (record = [\"plant.z\", ...])");
    }
    let sc = campaign.scenario();
    let out = a
        .out
        .unwrap_or_else(|| PathBuf::from(format!("{}_sweep.csv", sc.name)));
    outputs::guard(sc, &[("--out", Some(&out)), ("--rrd", a.rrd.as_deref())])?;
    let threads = match a.threads {
        Some(k) => k as usize,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let total = campaign.samples();
    let progress = Progress::new(total);
    let wall = Instant::now();
    super::interrupt::before_start()?;
    let cancel = || super::interrupt::received().is_some();
    let update = |n: u64| progress.update(n);
    let result = campaign.run_traced(0..total, threads, &update, &cancel, a.rrd.is_some());
    progress.finish();
    let samples = result?;
    let elapsed = wall.elapsed().as_secs_f64();
    let rows: Vec<SampleRow> = samples.iter().map(|(r, _)| r.clone()).collect();
    write_csv(&out, &campaign.columns(), &rows)?;
    let mut files = vec![out.display().to_string()];
    if let Some(rrd) = &a.rrd {
        let (t0, t1) = campaign.time_range();
        crate::recording::ensemble::write(rrd, &campaign.record(), &samples, (t0, t1))?;
        files.push(rrd.display().to_string());
    }
    let failed: Vec<&SampleRow> = rows.iter().filter(|r| r.status != "ok").collect();
    for r in failed.iter().take(LISTED_FAILURES) {
        super::say(format_args!(
            "sample {}: {}: {}",
            r.sample,
            r.status,
            r.message.as_deref().unwrap_or("")
        ));
    }
    if failed.len() > LISTED_FAILURES {
        super::say(format_args!(
            "... and {} more samples not ok",
            failed.len() - LISTED_FAILURES
        ));
    }
    let mut counts: Vec<(String, usize)> = Vec::new();
    for r in &rows {
        match counts.iter_mut().find(|(s, _)| *s == r.status) {
            Some((_, n)) => *n += 1,
            None => counts.push((r.status.clone(), 1)),
        }
    }
    let counts: Vec<String> = counts.iter().map(|(s, n)| format!("{n} {s}")).collect();
    // Interrupted when a signal cut the campaign short (one during the writing changes nothing).
    let cut_short = super::interrupt::received()
        .filter(|_| (rows.len() as u64) < total)
        .map(|signal| super::interrupt::Interrupted { signal });
    let what = cut_short.map_or("done".to_string(), |i| i.to_string());
    super::say(format_args!(
        "{what}: {} of {total} samples ({}) in {:.3} s wall on {} threads; wrote {}",
        rows.len(),
        counts.join(", "),
        elapsed,
        threads.min(rows.len().max(1)),
        files.join(", ")
    ));
    match cut_short {
        Some(i) => Err(i.into()),
        None => Ok(()),
    }
}
