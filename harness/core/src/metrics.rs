//! Step-response figures (`[[metrics]]` in a scenario): 10-90 % rise time, settling time into a
//! band (default 2 %) around the final value, and overshoot in percent of the step. Computed in
//! the harness from the recorded series so closed-loop scenarios can be judged from the summary.

use crate::master::{Columns, Layout, Row};
use crate::scenario::MetricSpec;

/// Results for one signal; `None` where the signal never reached the level.
#[derive(Debug, Clone, PartialEq)]
pub struct StepMetrics {
    pub rise: Option<f64>,
    pub settling: Option<f64>,
    pub overshoot_percent: f64,
    pub initial: f64,
    pub final_value: f64,
}

/// Compute the figures for samples `(t, y)` of a step applied at `step_time`.
pub fn step_metrics(
    t: &[f64],
    y: &[f64],
    step_time: f64,
    target: Option<f64>,
    band: f64,
) -> Option<StepMetrics> {
    let i0 = t.iter().rposition(|&x| x <= step_time + 1e-12)?;
    let y0 = y[i0];
    let yf = target.unwrap_or(*y.last()?);
    let dy = yf - y0;
    if dy == 0.0 {
        return None;
    }
    let frac = |v: f64| (v - y0) / dy;
    let cross = |level: f64| (i0..t.len()).find(|&i| frac(y[i]) >= level).map(|i| t[i]);
    let rise = match (cross(0.1), cross(0.9)) {
        (Some(a), Some(b)) => Some(b - a),
        _ => None,
    };
    let last_out = (i0..t.len())
        .rev()
        .find(|&i| (y[i] - yf).abs() > band * dy.abs());
    let settling = match last_out {
        None => Some(0.0),
        Some(i) if i + 1 < t.len() => Some(t[i + 1] - step_time),
        Some(_) => None,
    };
    let peak = (i0..t.len())
        .map(|i| frac(y[i]))
        .fold(f64::NEG_INFINITY, f64::max);
    Some(StepMetrics {
        rise,
        settling,
        overshoot_percent: ((peak - 1.0) * 100.0).max(0.0),
        initial: y0,
        final_value: yf,
    })
}

/// The [`Sink`](crate::master::Sink) of a collector that gathers its rows into its `traces`
/// field and evaluates them when the run has ended (step metrics, manoeuvres): it reads every
/// base step, whatever the output interval, because its figures are over every base step.
macro_rules! traces_sink {
    ($collector:ty) => {
        impl $crate::master::Sink for $collector {
            fn columns(&self) -> $crate::master::Columns {
                self.traces.columns()
            }

            fn every_base_step(&self) -> bool {
                true
            }

            fn row(&mut self, row: &$crate::master::Row) -> anyhow::Result<()> {
                self.traces.push(row);
                Ok(())
            }

            fn finish(&mut self) -> anyhow::Result<()> {
                Ok(())
            }
        }

        impl $collector {
            /// How many rows it holds (to [`Self::rewind`] to, when a run goes back).
            pub fn rows(&self) -> usize {
                self.traces.t.len()
            }

            /// Forget every row after the first `rows`: the run went back to a snapshot.
            pub fn rewind(&mut self, rows: usize) {
                self.traces.truncate(rows);
            }
        }
    };
}
pub(crate) use traces_sink;

/// The times and values of some columns at every base step: what the collectors of run
/// figures (step metrics, manoeuvres) evaluate at the end of a run.
pub struct Traces {
    columns: Vec<usize>,
    /// The time of each row collected.
    pub t: Vec<f64>,
    /// Per column, its value at each row.
    pub y: Vec<Vec<f64>>,
}

impl Traces {
    pub fn new(columns: Vec<usize>) -> Self {
        Self {
            y: vec![Vec::new(); columns.len()],
            columns,
            t: Vec::new(),
        }
    }

    /// What a collector asks of the master, as a [`Sink`](crate::master::Sink).
    pub fn columns(&self) -> Columns {
        Columns::Only(self.columns.clone())
    }

    /// Keeps the first `rows` rows only.
    pub fn truncate(&mut self, rows: usize) {
        self.t.truncate(rows);
        self.y.iter_mut().for_each(|y| y.truncate(rows));
    }

    /// Keeps `row`'s time and the columns' values (nothing when no column is asked for).
    pub fn push(&mut self, row: &Row) {
        if self.columns.is_empty() {
            return;
        }
        self.t.push(row.time);
        for (&c, y) in self.columns.iter().zip(self.y.iter_mut()) {
            y.push(row.values[c]);
        }
    }
}

/// Collects the series the scenario's `[[metrics]]` ask for, and formats the report lines.
pub struct MetricsCollector {
    specs: Vec<MetricSpec>,
    traces: Traces,
}

impl MetricsCollector {
    pub fn new(specs: &[MetricSpec], layout: &Layout) -> Self {
        let (specs, columns) = specs
            .iter()
            .filter_map(|m| layout.column(m.signal.get_ref()).map(|c| (m.clone(), c)))
            .unzip();
        Self {
            specs,
            traces: Traces::new(columns),
        }
    }

    /// Each requested metric with its figures (`None`: no step after its `step_time`), in the
    /// scenario's order: what [`MetricsCollector::report`] prints and Python's `Result.metrics`.
    pub fn figures(&self) -> Vec<(&MetricSpec, Option<StepMetrics>)> {
        self.specs
            .iter()
            .zip(&self.traces.y)
            .map(|(m, y)| {
                let s = step_metrics(&self.traces.t, y, m.step_time, m.target, m.band);
                (m, s)
            })
            .collect()
    }

    /// `metrics <signal>: rise=<s> settling=<s> overshoot=<%>` for each requested signal.
    pub fn report(&self) -> Vec<String> {
        let f = |x: Option<f64>| x.map(|v| format!("{v:.3}")).unwrap_or_else(|| "n/a".into());
        self.figures()
            .into_iter()
            .map(|(m, s)| match s {
                Some(s) => format!(
                    "metrics {}: rise={} settling={} overshoot={:.2}% (from {:.6} to {:.6})",
                    m.signal.get_ref(),
                    f(s.rise),
                    f(s.settling),
                    s.overshoot_percent,
                    s.initial,
                    s.final_value
                ),
                None => format!(
                    "metrics {}: no step after t = {}",
                    m.signal.get_ref(),
                    m.step_time
                ),
            })
            .collect()
    }
}

traces_sink!(MetricsCollector);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_order_step() {
        // y = 1 - exp(-(t-1)/tau) after t = 1: rise = tau ln 9, 2 % settling = tau ln 50.
        let tau = 0.5;
        let t: Vec<f64> = (0..=20000).map(|i| i as f64 * 1e-3).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| {
                if t <= 1.0 {
                    0.0
                } else {
                    1.0 - (-(t - 1.0) / tau).exp()
                }
            })
            .collect();
        let m = step_metrics(&t, &y, 1.0, Some(1.0), 0.02).unwrap();
        assert!((m.rise.unwrap() - tau * 9f64.ln()).abs() < 2e-3, "{m:?}");
        assert!(
            (m.settling.unwrap() - tau * 50f64.ln()).abs() < 2e-3,
            "{m:?}"
        );
        assert_eq!(m.overshoot_percent, 0.0);
    }
}
