//! The `[sweep]` table of a scenario: what to vary, how, and what to report per sample.
//!
//! ```toml
//! [sweep]
//! samples = 1000            # rows; with grid variables: default one round of the grid
//! seed = 2026               # sample i draws from a generator seeded by (seed, i) only
//! outputs = ["final(plant.z)", "max_abs(depth_error)", "rise(plant.theta)"]
//! record = ["plant.z"]      # signals of the ensemble recording (`auv-cosim sweep --rrd`)
//!
//! [[sweep.vary]]
//! set = "plant.buoyancy_change"                       # a parameter or unconnected input
//! normal = { mean = 0.0, std = 20.0, clip = [-60.0, 60.0] }
//! [[sweep.vary]]
//! set = "plant.current_speed"
//! uniform = { low = 0.0, high = 0.3 }
//! [[sweep.vary]]
//! set = "plant.noise_seed"
//! integer = { low = 1, high = 1000000 }               # both ends included
//! [[sweep.vary]]
//! set = "mfc.feedback_enabled"
//! choice = [true, false]                              # one of the list, equally likely
//! [[sweep.vary]]
//! set = "mfc.model_speed"
//! grid = [1.5, 1.8288, 2.1]                           # full factorial over the grid variables
//! ```
//!
//! An output is `stat(signal)`, its CSV column named as written: `final`, `max_abs`, `min`,
//! `max`, `rms` of any recorded channel or probe, or `rise`, `settling`, `overshoot` of a signal
//! that has a `[[metrics]]` table (the figures the run command prints); or the name of a figure
//! of a `[[manoeuvre]]` table, such as `tactical_diameter`. This module checks what
//! the file alone decides (shape, numbers, names); [`super::Campaign::load`] checks the varied
//! variables and the signals against the FMUs. Errors are at `file:line:col`.

use crate::scenario::{Scenario, ScenarioError, Value, VarRef};
use serde::Deserialize;
use serde_spanned::Spanned;
use std::ops::Range;

/// `[sweep]` as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSweep {
    pub samples: Option<Spanned<u64>>,
    pub seed: Option<Spanned<u64>>,
    #[serde(default)]
    pub vary: Vec<Spanned<RawVary>>,
    pub outputs: Spanned<Vec<Spanned<String>>>,
    #[serde(default)]
    pub record: Vec<Spanned<String>>,
}

/// One `[[sweep.vary]]` table as written: `set` and exactly one distribution.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawVary {
    pub set: Spanned<String>,
    pub normal: Option<Spanned<RawNormal>>,
    pub uniform: Option<Spanned<RawUniform>>,
    pub integer: Option<Spanned<RawInteger>>,
    pub choice: Option<Spanned<Vec<Spanned<Value>>>>,
    pub grid: Option<Spanned<Vec<Spanned<Value>>>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawNormal {
    pub mean: f64,
    pub std: Spanned<f64>,
    pub clip: Option<Spanned<[f64; 2]>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawUniform {
    pub low: f64,
    pub high: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawInteger {
    pub low: i64,
    pub high: i64,
}

/// How one variable is drawn (see [`super::draw`]).
#[derive(Debug, Clone, PartialEq)]
pub enum Dispersion {
    /// Gaussian; a draw outside `clip` is set to the nearer end.
    Normal {
        mean: f64,
        std: f64,
        clip: Option<(f64, f64)>,
    },
    /// Uniform on `[low, high)`.
    Uniform { low: f64, high: f64 },
    /// Uniform on the integers `low..=high`.
    Integer { low: i64, high: i64 },
    /// One of the values, equally likely.
    Choice(Vec<Value>),
    /// Every value in turn: the grid variables together form a full factorial.
    Grid(Vec<Value>),
}

/// A varied variable.
#[derive(Debug, Clone)]
pub struct Varied {
    /// `instance.variable` as written: the CSV column.
    pub name: String,
    pub target: VarRef,
    pub dispersion: Dispersion,
    /// Where its `set = "..."` is (errors about the variable point there).
    pub span: Range<usize>,
}

impl Varied {
    /// Values a draw can take at its extremes (every value of a list): each is checked
    /// against the variable when the campaign is loaded, so no sample is refused later.
    pub fn extremes(&self) -> Vec<Value> {
        match &self.dispersion {
            Dispersion::Normal { mean, clip, .. } => match clip {
                Some((lo, hi)) => vec![Value::Float(*lo), Value::Float(*hi)],
                None => vec![Value::Float(*mean)],
            },
            Dispersion::Uniform { low, high } => vec![Value::Float(*low), Value::Float(*high)],
            Dispersion::Integer { low, high } => vec![Value::Int(*low), Value::Int(*high)],
            Dispersion::Choice(v) | Dispersion::Grid(v) => v.clone(),
        }
    }
}

/// A summary figure of one run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stat {
    Final,
    MaxAbs,
    Min,
    Max,
    Rms,
    /// The `[[metrics]]` figures: 10-90 % rise time, settling time, overshoot [%].
    Rise,
    Settling,
    Overshoot,
}

impl Stat {
    const NAMES: [(&'static str, Stat); 8] = [
        ("final", Stat::Final),
        ("max_abs", Stat::MaxAbs),
        ("min", Stat::Min),
        ("max", Stat::Max),
        ("rms", Stat::Rms),
        ("rise", Stat::Rise),
        ("settling", Stat::Settling),
        ("overshoot", Stat::Overshoot),
    ];

    /// Needs the signal's `[[metrics]]` table.
    pub fn is_metric(self) -> bool {
        matches!(self, Stat::Rise | Stat::Settling | Stat::Overshoot)
    }
}

/// What an output column measures.
#[derive(Debug, Clone, PartialEq)]
pub enum Measure {
    /// `stat(signal)`.
    Stat { stat: Stat, signal: String },
    /// A `[[manoeuvre]]` figure: the table's index in the scenario, the figure's in its kind's
    /// list ([`crate::manoeuvre::Kind::figures`]).
    Manoeuvre { table: usize, figure: usize },
}

/// One output column: `stat(signal)`, or a manoeuvre figure by name (`tactical_diameter`).
#[derive(Debug, Clone)]
pub struct Output {
    /// As written: the CSV column.
    pub name: String,
    pub measure: Measure,
    pub span: Range<usize>,
}

/// A checked `[sweep]` table.
#[derive(Debug, Clone)]
pub struct Spec {
    pub samples: u64,
    pub seed: u64,
    pub varied: Vec<Varied>,
    pub outputs: Vec<Output>,
    /// Signals of the ensemble recording, with where each is written.
    pub record: Vec<(String, Range<usize>)>,
}

impl Spec {
    /// The grid variables' list lengths, in file order.
    pub fn grid_sizes(&self) -> Vec<u64> {
        self.varied
            .iter()
            .filter_map(|v| match &v.dispersion {
                Dispersion::Grid(l) => Some(l.len() as u64),
                _ => None,
            })
            .collect()
    }

    /// Number of points of the full factorial (1 without grid variables).
    pub fn grid_points(&self) -> u64 {
        self.grid_sizes().iter().product()
    }
}

/// The CSV columns that are not varied values or outputs.
pub const FIXED_COLUMNS: [&str; 3] = ["sample", "status", "end_time"];

/// Check the `[sweep]` table `raw` of `sc` as far as the file decides.
pub fn check(sc: &Scenario, raw: &RawSweep) -> Result<Spec, ScenarioError> {
    let mut varied: Vec<Varied> = Vec::new();
    for v in &raw.vary {
        let item = v.get_ref();
        let v_span = item.set.span();
        let name = item.set.get_ref().trim().to_string();
        let target = VarRef::parse(&name).ok_or_else(|| {
            sc.error(
                item.set.span(),
                format!("[[sweep.vary]] set = '{name}' is not 'instance.variable'"),
            )
        })?;
        if sc.instance(&target.instance).is_none() {
            return Err(sc.error(
                item.set.span(),
                format!(
                    "[[sweep.vary]] {name}: unknown instance '{}'",
                    target.instance
                ),
            ));
        }
        if varied.iter().any(|w| w.name == name) {
            return Err(sc.error(
                item.set.span(),
                format!("[[sweep.vary]] {name} is varied twice"),
            ));
        }
        let dispersion = dispersion(sc, &name, item, v_span.clone())?;
        varied.push(Varied {
            name,
            target,
            dispersion,
            span: v_span,
        });
    }
    let outputs = outputs(sc, raw, &varied)?;
    let record = raw
        .record
        .iter()
        .map(|r| {
            signal_of_file(sc, r.get_ref(), r.span(), "record")?;
            Ok((r.get_ref().trim().to_string(), r.span()))
        })
        .collect::<Result<_, ScenarioError>>()?;
    let mut spec = Spec {
        samples: 0,
        seed: raw.seed.as_ref().map_or(0, |s| *s.get_ref()),
        varied,
        outputs,
        record,
    };
    let points = spec.grid_points();
    spec.samples = match &raw.samples {
        Some(s) if *s.get_ref() == 0 => {
            return Err(sc.error(s.span(), "[sweep] samples must be at least 1"))
        }
        Some(s) if !s.get_ref().is_multiple_of(points) => {
            return Err(sc.error(
                s.span(),
                format!(
                    "[sweep] samples = {} is not a multiple of the {points} grid points \
                     (each round of samples runs the whole grid once)",
                    s.get_ref()
                ),
            ))
        }
        Some(s) => *s.get_ref(),
        None if points > 1 => points,
        None => {
            return Err(sc.error(
                raw.outputs.span(),
                "[sweep] needs samples = N (or grid variables, whose full factorial sets it)",
            ))
        }
    };
    Ok(spec)
}

/// The one distribution of a `[[sweep.vary]]` table, its numbers checked.
fn dispersion(
    sc: &Scenario,
    name: &str,
    item: &RawVary,
    span: Range<usize>,
) -> Result<Dispersion, ScenarioError> {
    let given = [
        item.normal.is_some(),
        item.uniform.is_some(),
        item.integer.is_some(),
        item.choice.is_some(),
        item.grid.is_some(),
    ];
    if given.iter().filter(|g| **g).count() != 1 {
        return Err(sc.error(
            span,
            format!(
                "[[sweep.vary]] {name}: give exactly one of normal, uniform, integer, choice, grid"
            ),
        ));
    }
    let err =
        |span: Range<usize>, what: String| sc.error(span, format!("[[sweep.vary]] {name}: {what}"));
    if let Some(n) = &item.normal {
        let r = n.get_ref();
        let std = *r.std.get_ref();
        if !r.mean.is_finite() {
            return Err(err(
                n.span(),
                format!("normal mean {} is not finite", r.mean),
            ));
        }
        if !(std >= 0.0 && std.is_finite()) {
            return Err(err(
                r.std.span(),
                format!("normal std = {std} must be a finite number >= 0"),
            ));
        }
        let clip = match &r.clip {
            Some(c) => {
                let [lo, hi] = *c.get_ref();
                if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                    return Err(err(
                        c.span(),
                        format!("normal clip = [{lo}, {hi}] must be finite with low <= high"),
                    ));
                }
                Some((lo, hi))
            }
            None => None,
        };
        return Ok(Dispersion::Normal {
            mean: r.mean,
            std,
            clip,
        });
    }
    if let Some(u) = &item.uniform {
        let RawUniform { low, high } = *u.get_ref();
        if !(low.is_finite() && high.is_finite() && low <= high) {
            return Err(err(
                u.span(),
                format!("uniform low = {low}, high = {high} must be finite with low <= high"),
            ));
        }
        return Ok(Dispersion::Uniform { low, high });
    }
    if let Some(i) = &item.integer {
        let RawInteger { low, high } = *i.get_ref();
        if low > high {
            return Err(err(
                i.span(),
                format!("integer low = {low} is above high = {high}"),
            ));
        }
        return Ok(Dispersion::Integer { low, high });
    }
    let (list, kind) = match (&item.choice, &item.grid) {
        (Some(c), _) => (c, "choice"),
        (_, Some(g)) => (g, "grid"),
        _ => unreachable!("exactly one distribution is given"),
    };
    if list.get_ref().is_empty() {
        return Err(err(list.span(), format!("{kind} list is empty")));
    }
    let mut values = Vec::new();
    for v in list.get_ref() {
        if let Value::Str(_) = v.get_ref() {
            return Err(err(
                v.span(),
                format!("{kind} values must be numbers or booleans (a CSV column is numeric)"),
            ));
        }
        values.push(v.get_ref().clone());
    }
    Ok(if kind == "choice" {
        Dispersion::Choice(values)
    } else {
        Dispersion::Grid(values)
    })
}

/// `outputs = [...]`: each `stat(signal)`, unique, not a column name taken by the table.
fn outputs(sc: &Scenario, raw: &RawSweep, varied: &[Varied]) -> Result<Vec<Output>, ScenarioError> {
    if raw.outputs.get_ref().is_empty() {
        return Err(sc.error(raw.outputs.span(), "[sweep] outputs is empty"));
    }
    let mut out: Vec<Output> = Vec::new();
    for o in raw.outputs.get_ref() {
        let text = o.get_ref().trim();
        let span = o.span();
        let bad = || {
            let stats: Vec<&str> = Stat::NAMES.iter().map(|(n, _)| *n).collect();
            sc.error(
                span.clone(),
                format!(
                    "[sweep] output '{text}' is not stat(signal) with stat one of {}, nor a \
                     figure of a [[manoeuvre]] table",
                    stats.join(", ")
                ),
            )
        };
        let measure = match text.split_once('(') {
            None => manoeuvre_figure(sc, text, span.clone())?.ok_or_else(bad)?,
            Some((stat, rest)) => {
                let signal = rest.strip_suffix(')').ok_or_else(bad)?.trim();
                let stat = Stat::NAMES
                    .iter()
                    .find(|(n, _)| *n == stat.trim())
                    .map(|(_, s)| *s)
                    .ok_or_else(bad)?;
                signal_of_file(sc, signal, span.clone(), "output")?;
                if stat.is_metric() && !sc.metrics.iter().any(|m| m.signal.get_ref() == signal) {
                    return Err(sc.error(
                        span,
                        format!(
                            "[sweep] output '{text}' needs a [[metrics]] table with signal = \"{signal}\""
                        ),
                    ));
                }
                Measure::Stat {
                    stat,
                    signal: signal.to_string(),
                }
            }
        };
        let taken = FIXED_COLUMNS.contains(&text)
            || varied.iter().any(|v| v.name == text)
            || out.iter().any(|p| p.name == text);
        if taken {
            return Err(sc.error(span, format!("[sweep] output '{text}' is listed twice")));
        }
        out.push(Output {
            name: text.to_string(),
            measure,
            span,
        });
    }
    Ok(out)
}

/// `figure` of the scenario's `[[manoeuvre]]` tables (`None`: no table has a figure of that
/// name); an error when two tables have it.
fn manoeuvre_figure(
    sc: &Scenario,
    figure: &str,
    span: Range<usize>,
) -> Result<Option<Measure>, ScenarioError> {
    let mut found = sc.manoeuvres.iter().enumerate().filter_map(|(table, m)| {
        let k = m.kind.figures().iter().position(|(n, _)| *n == figure)?;
        Some((table, k, &m.name))
    });
    let Some((table, figure_index, name)) = found.next() else {
        return Ok(None);
    };
    if let Some((_, _, other)) = found.next() {
        return Err(sc.error(
            span,
            format!("[sweep] output '{figure}' is a figure of two [[manoeuvre]] tables ('{name}' and '{other}'): a campaign reports one"),
        ));
    }
    Ok(Some(Measure::Manoeuvre {
        table,
        figure: figure_index,
    }))
}

/// A signal named in the table: a probe, or `instance.variable` of a declared instance
/// (whether it is recorded is checked against the master's layout).
fn signal_of_file(
    sc: &Scenario,
    signal: &str,
    span: Range<usize>,
    what: &str,
) -> Result<(), ScenarioError> {
    if sc.probes.iter().any(|p| p.name.get_ref() == signal) {
        return Ok(());
    }
    match VarRef::parse(signal) {
        Some(r) if sc.instance(&r.instance).is_some() => Ok(()),
        _ => Err(sc.error(
            span,
            format!("[sweep] {what} signal '{signal}' is neither a probe nor instance.variable of an instance"),
        )),
    }
}
