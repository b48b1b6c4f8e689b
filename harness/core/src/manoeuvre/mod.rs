//! Standard manoeuvres: the `[[manoeuvre]]` tables of a scenario ([`spec`]), the ITTC figures
//! ([`figures`]), and [`evaluate`], the one function from a run's recorded series to them that
//! the `run` command, the Python package and the sweeps all call.

pub mod figures;
pub mod spec;

use crate::master::Layout;
use crate::metrics::Traces;
pub use figures::{Figures, Kind, TurningCircle, Zigzag};
pub use spec::{CheckAngle, ManoeuvreSpec};

/// What a run's series hold of a manoeuvre: its figures and the geometry they came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Found {
    TurningCircle(TurningCircle),
    Zigzag(Zigzag),
}

impl Found {
    pub fn figures(&self) -> Figures {
        match self {
            Found::TurningCircle(tc) => tc.figures(),
            Found::Zigzag(z) => z.figures(),
        }
    }

    /// The time of the execute.
    pub fn execute_time(&self) -> f64 {
        match self {
            Found::TurningCircle(tc) => tc.execute.t,
            Found::Zigzag(z) => z.executes[0],
        }
    }
}

/// The manoeuvre `spec` in a run's series: `t` the times, `series(signal)` the recorded values
/// of each signal [`ManoeuvreSpec::needed`] names, aligned with `t`. `None` when the command
/// never changes (no execute).
pub fn evaluate<'a>(
    spec: &ManoeuvreSpec,
    t: &[f64],
    series: impl Fn(&str) -> &'a [f64],
) -> Option<Found> {
    let s: Vec<&[f64]> = spec.signals.iter().map(|(name, _)| series(name)).collect();
    match spec.kind {
        Kind::TurningCircle => {
            figures::turning_circle(t, s[0], s[1], s[2], s[3]).map(Found::TurningCircle)
        }
        Kind::Zigzag => {
            let command = s[1];
            let check = match spec.check_angle.as_ref()? {
                CheckAngle::Value(x) => *x,
                CheckAngle::Signal(name) => series(name)[figures::execute_index(command)?],
            };
            figures::zigzag(t, s[0], command, check).map(Found::Zigzag)
        }
    }
}

/// `name = value unit` of each figure, `n/a` where the run did not reach it; angles also in
/// degrees.
pub fn describe(figures: &Figures) -> String {
    figures
        .kind
        .figures()
        .iter()
        .zip(&figures.values)
        .map(|((name, unit), v)| match (v, *unit) {
            (None, _) => format!("{name}=n/a"),
            (Some(v), "rad") => format!("{name}={v:.6} rad ({:.3} deg)", v.to_degrees()),
            (Some(v), "rad/s") => format!("{name}={v:.6} rad/s ({:.3} deg/s)", v.to_degrees()),
            (Some(v), "1") => format!("{name}={v:.6}"),
            (Some(v), unit) => format!("{name}={v:.4} {unit}"),
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Collects the series a run's `[[manoeuvre]]` tables read, for [`evaluate`] at the end.
pub struct ManoeuvreCollector {
    specs: Vec<ManoeuvreSpec>,
    /// The distinct signals the tables need, in the order of `traces`' columns.
    signals: Vec<String>,
    traces: Traces,
}

impl ManoeuvreCollector {
    /// For `specs` on a run of `layout` (the master records every variable they name).
    pub fn new(specs: &[ManoeuvreSpec], layout: &Layout) -> Self {
        let mut signals: Vec<String> = Vec::new();
        let mut columns = Vec::new();
        for s in specs.iter().flat_map(ManoeuvreSpec::needed) {
            if signals.iter().all(|n| n != s) {
                let c = layout
                    .column(s)
                    .expect("the master records manoeuvre signals");
                signals.push(s.to_string());
                columns.push(c);
            }
        }
        Self {
            specs: specs.to_vec(),
            signals,
            traces: Traces::new(columns),
        }
    }

    /// The times of the rows collected.
    pub fn times(&self) -> &[f64] {
        &self.traces.t
    }

    /// The collected values of `signal`, one of the tables' [`ManoeuvreSpec::needed`].
    pub fn series(&self, signal: &str) -> &[f64] {
        let k = self.signals.iter().position(|n| n == signal);
        &self.traces.y[k.expect("a collected signal")]
    }

    /// Each table with what the run holds of it, in the scenario's order.
    pub fn results(&self) -> Vec<(&ManoeuvreSpec, Option<Found>)> {
        self.specs
            .iter()
            .map(|s| (s, evaluate(s, &self.traces.t, |name| self.series(name))))
            .collect()
    }

    /// `manoeuvre <name>: figure=value unit ...` for each table.
    pub fn report(&self) -> Vec<String> {
        self.results()
            .into_iter()
            .map(|(s, found)| match found {
                Some(f) => format!(
                    "manoeuvre {} ({}, execute at t = {} s): {}",
                    s.name,
                    s.kind.name(),
                    f.execute_time(),
                    describe(&f.figures())
                ),
                None => format!(
                    "manoeuvre {} ({}): no execute (the command never changes)",
                    s.name,
                    s.kind.name()
                ),
            })
            .collect()
    }
}

crate::metrics::traces_sink!(ManoeuvreCollector);
