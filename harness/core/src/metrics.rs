//! Step-response figures of a run (`[[metrics]]` in a scenario), from the series at every base
//! step, so closed-loop scenarios can be judged from the summary. The figures are
//! [`auv_design::step_metrics`]'s, the project's one definition of rise (10-90 %), settling
//! (into a band, default 2 %, around the final value) and overshoot, which `auv-cosim design`
//! uses too; this module collects the series and reports them.

use crate::master::{Columns, Layout, Row};
use crate::scenario::MetricSpec;
pub use auv_design::{step_metrics, StepMetrics};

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
                    f(s.rise_time),
                    f(s.settling_time),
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
        // Interpolated crossings: within round-off of the sampled exponential, far inside a
        // sample (1 ms).
        assert!(
            (m.rise_time.unwrap() - tau * 9f64.ln()).abs() < 1e-6,
            "{m:?}"
        );
        assert!(
            (m.settling_time.unwrap() - tau * 50f64.ln()).abs() < 1e-6,
            "{m:?}"
        );
        assert_eq!(m.overshoot_percent, 0.0);
    }
}
