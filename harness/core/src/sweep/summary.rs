//! The per-sample sink: the output figures of one run, and the thinned series of the signals
//! the ensemble recording shows.
//!
//! Figures are over every base step the run reached (a failed sample's over the part it ran;
//! its status says so): `final` is the last value, `rms` is √(mean of squares) over the base
//! steps, the `[[metrics]]` figures are those of [`crate::metrics::step_metrics`] (NaN when it
//! finds none: no step, or a level never reached), the `[[manoeuvre]]` figures those of
//! [`crate::manoeuvre::evaluate`] (NaN when the run does not reach one).

use super::spec::Stat;
use crate::manoeuvre::ManoeuvreSpec;
use crate::master::{Columns, Row, Sink};
use crate::scenario::MetricSpec;
use anyhow::Result;

/// One output.
#[derive(Debug, Clone)]
pub enum Figure {
    /// A statistic of a row column.
    Stat {
        stat: Stat,
        column: usize,
        /// For the `[[metrics]]` figures: the metric's settings.
        metric: Option<MetricSpec>,
    },
    /// Figure `figure` of a `[[manoeuvre]]` table, from the columns of the signals it needs.
    Manoeuvre {
        spec: ManoeuvreSpec,
        figure: usize,
        columns: Vec<(String, usize)>,
    },
}

impl Figure {
    /// The columns it reads, and whether it needs their whole series (not only running
    /// figures).
    fn columns(&self) -> Vec<(usize, bool)> {
        match self {
            Figure::Stat { stat, column, .. } => vec![(*column, stat.is_metric())],
            Figure::Manoeuvre { columns, .. } => columns.iter().map(|&(_, c)| (c, true)).collect(),
        }
    }
}

/// The signals of one sample, kept every `stride` base steps (and at the last one).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    pub times: Vec<f64>,
    /// One series per recorded signal, aligned with `times`.
    pub values: Vec<Vec<f64>>,
}

/// Running figures of one column.
#[derive(Clone)]
struct Running {
    last: f64,
    min: f64,
    max: f64,
    max_abs: f64,
    squares: f64,
}

/// Collects one run; [`Summary::figures`] gives the outputs in order.
pub struct Summary<'a> {
    figures: &'a [Figure],
    /// Distinct columns of the figures, and their running values.
    columns: Vec<usize>,
    running: Vec<Running>,
    rows: u64,
    /// Time and the series of each column a metric needs (empty when none does).
    times: Vec<f64>,
    series: Vec<Option<Vec<f64>>>,
    trace_columns: &'a [usize],
    stride: u64,
    last_step: u64,
    pub trace: Trace,
}

impl<'a> Summary<'a> {
    /// For `figures`; `trace_columns` are kept every `stride` steps and at `last_step`.
    pub fn new(
        figures: &'a [Figure],
        trace_columns: &'a [usize],
        stride: u64,
        last_step: u64,
    ) -> Self {
        let read: Vec<(usize, bool)> = figures.iter().flat_map(Figure::columns).collect();
        let mut columns: Vec<usize> = read.iter().map(|&(c, _)| c).collect();
        columns.sort_unstable();
        columns.dedup();
        let start = Running {
            last: f64::NAN,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            max_abs: 0.0,
            squares: 0.0,
        };
        let series = columns
            .iter()
            .map(|c| read.contains(&(*c, true)).then(Vec::new))
            .collect();
        Self {
            figures,
            running: vec![start; columns.len()],
            columns,
            rows: 0,
            times: Vec::new(),
            series,
            trace_columns,
            stride: stride.max(1),
            last_step,
            trace: Trace {
                times: Vec::new(),
                values: vec![Vec::new(); trace_columns.len()],
            },
        }
    }

    /// The outputs, in the order of the figures (NaN for a figure of no row).
    pub fn figures(&self) -> Vec<f64> {
        self.figures
            .iter()
            .map(|f| {
                if self.rows == 0 {
                    return f64::NAN;
                }
                match f {
                    Figure::Stat {
                        stat,
                        column,
                        metric,
                    } => self.statistic(*stat, *column, metric.as_ref()),
                    Figure::Manoeuvre {
                        spec,
                        figure,
                        columns,
                    } => {
                        let series = |name: &str| -> &[f64] {
                            let c = columns.iter().find(|(n, _)| n == name);
                            self.series_of(c.expect("a needed signal").1)
                        };
                        crate::manoeuvre::evaluate(spec, &self.times, series)
                            .and_then(|found| found.figures().values[*figure])
                            .unwrap_or(f64::NAN)
                    }
                }
            })
            .collect()
    }

    fn index(&self, column: usize) -> usize {
        self.columns
            .binary_search(&column)
            .expect("a figure's column")
    }

    /// The whole series of a column a figure needs.
    fn series_of(&self, column: usize) -> &[f64] {
        self.series[self.index(column)]
            .as_deref()
            .unwrap_or_default()
    }

    fn statistic(&self, stat: Stat, column: usize, metric: Option<&MetricSpec>) -> f64 {
        let r = &self.running[self.index(column)];
        match stat {
            Stat::Final => r.last,
            Stat::MaxAbs => r.max_abs,
            Stat::Min => r.min,
            Stat::Max => r.max,
            Stat::Rms => (r.squares / self.rows as f64).sqrt(),
            Stat::Rise | Stat::Settling | Stat::Overshoot => {
                let m = metric.expect("a metric figure has its spec");
                let y = self.series_of(column);
                let s = crate::metrics::step_metrics(&self.times, y, m.step_time, m.target, m.band);
                match (stat, s) {
                    (Stat::Rise, Some(s)) => s.rise_time.unwrap_or(f64::NAN),
                    (Stat::Settling, Some(s)) => s.settling_time.unwrap_or(f64::NAN),
                    (Stat::Overshoot, Some(s)) => s.overshoot_percent,
                    _ => f64::NAN,
                }
            }
        }
    }
}

impl Sink for Summary<'_> {
    fn columns(&self) -> Columns {
        Columns::Only([&self.columns[..], self.trace_columns].concat())
    }

    /// The outputs are over every base step; the trace keeps every `stride`-th.
    fn every_base_step(&self) -> bool {
        true
    }

    fn row(&mut self, row: &Row) -> Result<()> {
        self.rows += 1;
        let mut timed = false;
        for ((c, r), s) in self
            .columns
            .iter()
            .zip(&mut self.running)
            .zip(&mut self.series)
        {
            let x = row.values[*c];
            r.last = x;
            r.min = r.min.min(x);
            r.max = r.max.max(x);
            r.max_abs = r.max_abs.max(x.abs());
            r.squares += x * x;
            if let Some(s) = s {
                s.push(x);
                timed = true;
            }
        }
        if timed {
            self.times.push(row.time);
        }
        if !self.trace_columns.is_empty()
            && (row.n.is_multiple_of(self.stride) || row.n == self.last_step)
        {
            self.trace.times.push(row.time);
            for (v, c) in self.trace.values.iter_mut().zip(self.trace_columns) {
                v.push(row.values[*c]);
            }
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}
