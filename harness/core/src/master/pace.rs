//! Real-time pacing: a [`Sink`] of every base step that holds each row back until the wall
//! clock has caught up with it, so that a run advances `factor` simulated seconds per
//! wall-clock second (`auv-cosim run --realtime FACTOR`).
//!
//! The schedule is absolute: row `t` is due `(t − t_first) / factor` seconds after the first
//! row, whatever happened before, so sleeping too long once is made up afterwards and the
//! errors do not add up. A run that cannot keep up (a row handed out more than [`BEHIND`] after
//! it was due) warns once, with the simulated time, and goes on as fast as it can; the summary
//! gives the achieved factor and the worst lag. Sleeps are cut into slices of at most
//! [`SLICE`] with a check in between, so that an interrupt is seen within one slice.

use super::{Columns, Row, Sink};
use anyhow::Result;
use std::time::{Duration, Instant};

/// A row more than this late is a run that cannot keep up.
pub const BEHIND: Duration = Duration::from_millis(100);

/// The longest sleep between two checks of the interrupt flag.
pub const SLICE: Duration = Duration::from_millis(50);

/// What a paced run achieved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pacing {
    /// The factor asked for.
    pub factor: f64,
    /// Simulated seconds per wall-clock second from the first row to the last.
    pub achieved: f64,
    /// The latest a row was handed out after it was due \[s\] (0 when none was late).
    pub worst_lag: f64,
    /// The simulated time at which the run first fell [`BEHIND`], if it did.
    pub fell_behind_at: Option<f64>,
}

/// The pacing sink. Put it before the sinks that write (files, a viewer) so that they get each
/// row when it is due.
pub struct Pacer {
    factor: f64,
    /// The first row: its wall-clock instant and its simulated time.
    first: Option<(Instant, f64)>,
    /// The last row's instant and time.
    last: Option<(Instant, f64)>,
    worst_lag: f64,
    fell_behind_at: Option<f64>,
    /// The base step, for printing times.
    step: f64,
    interrupted: Box<dyn Fn() -> bool + Send>,
}

impl Pacer {
    /// `factor` simulated seconds per wall-clock second (positive and finite: the caller has
    /// checked it) for a run of base step `step`; `interrupted` is asked between sleep slices
    /// and ends a sleep early.
    pub fn new(factor: f64, step: f64, interrupted: Box<dyn Fn() -> bool + Send>) -> Self {
        Self {
            factor,
            step,
            first: None,
            last: None,
            worst_lag: 0.0,
            fell_behind_at: None,
            interrupted,
        }
    }

    /// What the run achieved so far.
    pub fn pacing(&self) -> Pacing {
        let achieved = match (self.first, self.last) {
            (Some((w0, t0)), Some((w1, t1))) if w1 > w0 => {
                (t1 - t0) / w1.duration_since(w0).as_secs_f64()
            }
            _ => f64::NAN,
        };
        Pacing {
            factor: self.factor,
            achieved,
            worst_lag: self.worst_lag,
            fell_behind_at: self.fell_behind_at,
        }
    }

    /// Sleep until `due`, in slices, unless interrupted.
    fn sleep_until(&self, due: Instant) {
        loop {
            let now = Instant::now();
            if now >= due || (self.interrupted)() {
                return;
            }
            std::thread::sleep((due - now).min(SLICE));
        }
    }
}

/// The line the CLI prints after a paced run: the factor asked for and achieved, the worst lag.
pub fn summary(p: &Pacing) -> String {
    let behind = match p.fell_behind_at {
        Some(t) => format!("; fell behind from t = {t} s"),
        None => String::new(),
    };
    format!(
        "real time: asked x{}, achieved x{:.3}, worst lag {:.3} s{behind}",
        p.factor, p.achieved, p.worst_lag
    )
}

/// The factor of `--realtime` / `realtime=`: a positive, finite number (`what` names it).
pub fn check_factor(factor: f64, what: &str) -> Result<f64> {
    if factor > 0.0 && factor.is_finite() {
        Ok(factor)
    } else {
        anyhow::bail!(
            "{what}: {factor} is not a positive number of simulated seconds per wall-clock second"
        )
    }
}

impl Sink for Pacer {
    fn columns(&self) -> Columns {
        Columns::Only(Vec::new())
    }

    fn every_base_step(&self) -> bool {
        true
    }

    fn row(&mut self, row: &Row) -> Result<()> {
        let now = Instant::now();
        let (w0, t0) = *self.first.get_or_insert((now, row.time));
        let due = w0 + Duration::from_secs_f64(((row.time - t0) / self.factor).max(0.0));
        if due > now {
            self.sleep_until(due);
        } else {
            let lag = now - due;
            self.worst_lag = self.worst_lag.max(lag.as_secs_f64());
            if lag > BEHIND && self.fell_behind_at.is_none() {
                self.fell_behind_at = Some(row.time);
                crate::stderr::say(format_args!(
                    "warning: real time x{}: the simulation cannot keep up at t = {} s \
                     ({:.3} s behind the wall clock); it goes on as fast as it can",
                    self.factor,
                    crate::timefmt::format_time(row.time, self.step),
                    lag.as_secs_f64()
                ));
            }
        }
        self.last = Some((Instant::now().max(due), row.time));
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(time: f64) -> Row<'static> {
        Row {
            n: 0,
            time,
            values: &[],
            fresh: &[],
            timing: None,
        }
    }

    #[test]
    fn rows_wait_for_the_wall_clock() {
        let mut p = Pacer::new(10.0, 0.1, Box::new(|| false));
        let start = Instant::now();
        for k in 0..=20 {
            p.row(&row(0.1 * f64::from(k))).unwrap();
        }
        // 2 s simulated at 10x: at least 0.2 s of wall time.
        assert!(start.elapsed() >= Duration::from_millis(200));
        let got = p.pacing();
        assert!(got.achieved <= 10.0 + 1e-9, "{got:?}");
    }

    #[test]
    fn an_interrupt_ends_the_sleep() {
        let mut p = Pacer::new(1.0, 0.1, Box::new(|| true));
        let start = Instant::now();
        p.row(&row(0.0)).unwrap();
        p.row(&row(1000.0)).unwrap();
        assert!(start.elapsed() < Duration::from_secs(100));
    }

    #[test]
    fn factors_must_be_positive_and_finite() {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = check_factor(bad, "--realtime").unwrap_err().to_string();
            assert!(e.starts_with("--realtime: "), "{e}");
        }
        assert_eq!(check_factor(2.5, "x").unwrap(), 2.5);
    }
}
