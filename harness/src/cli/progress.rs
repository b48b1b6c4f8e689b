//! Progress of a long run on stderr: the indicatif bar on a terminal, plain lines every few
//! seconds otherwise (a log file or CI output gets readable lines, not bar redraws).

use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Runs shorter than this many base steps show no progress at all.
const MIN_STEPS: u64 = 20_000;
/// Interval of the plain lines.
const LINE_EVERY: Duration = Duration::from_secs(5);

pub enum Progress {
    Hidden,
    Bar(indicatif::ProgressBar),
    Lines {
        start: Instant,
        last: Instant,
        steps: u64,
        t0: f64,
        h: f64,
    },
}

/// A progress bar on stderr counting `len` `things` (steps, samples).
pub fn bar(len: u64, things: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    let template = format!("{{bar:40}} {{pos}}/{{len}} {things}  {{elapsed}} (eta {{eta}})");
    bar.set_style(
        indicatif::ProgressStyle::with_template(&template)
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

impl Progress {
    /// For a run of `steps` base steps of `h` from `t0`.
    pub fn new(steps: u64, t0: f64, h: f64) -> Self {
        if steps < MIN_STEPS {
            return Progress::Hidden;
        }
        if std::io::stderr().is_terminal() {
            Progress::Bar(bar(steps, "steps"))
        } else {
            let now = Instant::now();
            Progress::Lines {
                start: now,
                last: now,
                steps,
                t0,
                h,
            }
        }
    }

    /// The master reached base step `n`.
    pub fn update(&mut self, n: u64) {
        match self {
            Progress::Hidden => {}
            Progress::Bar(bar) => bar.set_position(n),
            Progress::Lines {
                start,
                last,
                steps,
                t0,
                h,
            } => {
                if last.elapsed() < LINE_EVERY || n >= *steps {
                    return;
                }
                *last = Instant::now();
                let t = *t0 + n as f64 * *h;
                let stop = *t0 + *steps as f64 * *h;
                super::say(format_args!(
                    "progress: t = {} s of {} s ({n}/{steps} base steps, {:.0} %), {:.0} s wall",
                    crate::timefmt::format_time(t, *h),
                    crate::timefmt::format_time(stop, *h),
                    100.0 * n as f64 / *steps as f64,
                    start.elapsed().as_secs_f64()
                ));
            }
        }
    }

    pub fn finish(&self) {
        if let Progress::Bar(bar) = self {
            bar.finish_and_clear();
        }
    }
}
