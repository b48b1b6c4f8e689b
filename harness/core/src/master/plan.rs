//! The front end's output: a validated, typed description of a co-simulation.
//!
//! [`Plan::from_scenario`] checks a parsed [`Scenario`] against the FMUs' model descriptions
//! (given in the scenario's instance order) and resolves every name into a [`VarId`]: which
//! variables exist, causality, types, units, min/max, what may be set when, and the time grid.
//! Nothing here loads or calls an FMU, so the checks are unit-tested on model descriptions
//! parsed from text. What the plan holds is plain data; the master builds and runs from it
//! alone (another front end, such as SSP, only has to produce a `Plan`).

use super::RunOptions;
use crate::importer::isolated;
use crate::model_description::{
    Causality, ModelDescription, ValueType, VarType, Variability, Variable, Wire,
};
use crate::scenario::{Algorithm, InstanceSpec, Scenario, ScenarioError, Value, VarRef};
use anyhow::{anyhow, Result};
use serde_spanned::Spanned;
use std::collections::HashMap;
use std::ops::Range;

/// A byte range of the scenario file (empty when the item has no place in a file).
pub type Span = Range<usize>;

/// One variable of one instance: indices into [`Plan::instances`] and into that instance's
/// `ModelDescription::variables`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarId {
    pub instance: usize,
    pub variable: usize,
}

/// A value checked against its variable's type: numbers (Real, Integer, Boolean as 0/1) or text.
#[derive(Debug, Clone, PartialEq)]
pub enum Scalar {
    Number(f64),
    Text(String),
}

/// A value set before initialization.
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    pub variable: usize,
    pub value: Scalar,
}

/// One instance of an FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct InstancePlan {
    pub name: String,
    /// Steps every `decimation` base steps, by `decimation · h`.
    pub decimation: u64,
    pub debug_logging: bool,
    /// Run in a child process, each call limited to this wall-clock time; `None`: in process.
    pub isolated: Option<std::time::Duration>,
    pub parameters: Vec<Setting>,
    /// Recorded variables in fmpy's column order (Real, Integer, Boolean; model order).
    pub record: Vec<usize>,
}

/// `from` (an output) drives `to` (an input).
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub from: VarId,
    pub to: VarId,
    pub span: Span,
}

/// Set `var` to `value` before the exchange of base step `n`.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    pub n: u64,
    pub var: VarId,
    pub value: Scalar,
}

/// A derived signal `constant + Σ cᵢ·varᵢ`.
#[derive(Debug, Clone, PartialEq)]
pub struct Probe {
    pub name: String,
    pub constant: f64,
    pub terms: Vec<(f64, VarId)>,
}

/// The base-step grid: points `t0 + n·h` for `n = 0..=n_full`, and, when `stop` is not on the
/// grid (`tail`), one last point at `stop` reached by a shorter step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub t0: f64,
    pub h: f64,
    pub stop: f64,
    pub n_full: u64,
    pub tail: bool,
}

/// Which setting a grid problem is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GridItem {
    Start,
    Stop,
    Step,
}

impl Grid {
    /// The grid from `t0` to `stop` by `h`, refusing non-finite times, a step longer than
    /// the run and more than `max_steps` base steps.
    pub fn new(t0: f64, stop: f64, h: f64, max_steps: u64) -> Result<Self, (GridItem, String)> {
        if !t0.is_finite() {
            return Err((
                GridItem::Start,
                format!("start time {t0} is not a finite number"),
            ));
        }
        if !stop.is_finite() {
            return Err((
                GridItem::Stop,
                format!("stop time {stop} is not a finite number"),
            ));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err((
                GridItem::Step,
                format!("step {h} is not a positive number of seconds"),
            ));
        }
        if stop <= t0 {
            return Err((
                GridItem::Stop,
                format!("stop time {stop} is not after the start time {t0}"),
            ));
        }
        let ratio = (stop - t0) / h;
        if ratio < 1.0 - 1e-6 {
            return Err((
                GridItem::Step,
                format!(
                    "step {h} s is longer than the run ({} s from {t0} to {stop})",
                    stop - t0
                ),
            ));
        }
        if ratio > max_steps as f64 {
            return Err((
                GridItem::Step,
                format!(
                    "{ratio:.3e} base steps of {h} s from {t0} to {stop} are more than the limit of {max_steps}: \
                     raise the limit explicitly (--max-steps) if this is meant"
                ),
            ));
        }
        let n_full = (ratio + 1e-6).floor() as u64;
        let tail = ratio - n_full as f64 > 1e-6;
        Ok(Self {
            t0,
            h,
            stop,
            n_full,
            tail,
        })
    }

    /// Index of the last point.
    pub fn last(&self) -> u64 {
        self.n_full + self.tail as u64
    }

    /// Time of point `n`.
    pub fn time(&self, n: u64) -> f64 {
        if self.tail && n == self.last() {
            self.stop
        } else {
            self.t0 + n as f64 * self.h
        }
    }

    /// Is point `n` a communication point of an instance with decimation `k`?
    pub fn fresh(&self, n: u64, k: u64) -> bool {
        n.is_multiple_of(k) || (self.tail && n == self.last())
    }

    /// The step an instance with decimation `k` takes from its point `n`.
    pub fn step_from(&self, n: u64, k: u64) -> f64 {
        let hk = k as f64 * self.h;
        if self.tail {
            hk.min(self.stop - self.time(n))
        } else {
            hk
        }
    }

    /// The stop time to announce to an instance with decimation `k` (its last step may end
    /// after `stop` when `stop` is on the base grid but not on the instance's).
    pub fn instance_stop(&self, k: u64) -> f64 {
        if self.tail {
            self.stop
        } else {
            let n_end = self.n_full.div_ceil(k) * k;
            (self.t0 + n_end as f64 * self.h).max(self.stop)
        }
    }

    /// The first point at or after `time`; `None` after the stop time.
    pub fn point_at(&self, time: f64) -> Option<u64> {
        let n = ((time - self.t0) / self.h - 1e-9).ceil().max(0.0) as u64;
        let after = n > self.last() || (self.tail && time > self.stop);
        (!after).then_some(n)
    }
}

/// Base steps per output row for an output interval of `interval` seconds on base step `h`:
/// the interval must be a positive whole multiple of the step (to the grid's 1e-6 of a step).
/// The error says what is wrong with `interval`, naming the step, for the caller to prefix with
/// where the interval was given.
pub fn output_every(interval: f64, h: f64) -> Result<u64, String> {
    if !(interval > 0.0 && interval.is_finite()) {
        return Err(format!("{interval} is not a positive number of seconds"));
    }
    let ratio = interval / h;
    let k = ratio.round();
    if k < 1.0 || (ratio - k).abs() > 1e-6 || k > u64::MAX as f64 {
        return Err(format!("{interval} s is not a multiple of the step {h} s"));
    }
    Ok(k as u64)
}

/// A validated co-simulation, ready to build.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub grid: Grid,
    /// Base steps per output row (see [`crate::master::Layout::output_every`]).
    pub output_every: Option<u64>,
    pub tolerance: Option<f64>,
    /// How connected values move at a communication point ([`super::wiring`]).
    pub algorithm: Algorithm,
    pub instances: Vec<InstancePlan>,
    pub connections: Vec<Connection>,
    pub events: Vec<Event>,
    pub probes: Vec<Probe>,
    /// How a single-FMU run without `--step` chose its communication step (none when the
    /// step was given or a scenario runs).
    pub step_choice: Option<String>,
    /// The `auv-fmu-host` program, when an instance runs isolated.
    pub host: Option<std::path::PathBuf>,
}

impl Plan {
    /// Check `sc` against `models` (one per instance, in `sc.instances` order).
    pub fn from_scenario(
        sc: &Scenario,
        models: &[&ModelDescription],
        options: &RunOptions,
    ) -> Result<Self> {
        let fe = FrontEnd { sc, models };
        let grid = fe.grid(options)?;
        let output_every = fe.output_every(options)?;
        let mut instances = Vec::new();
        for (i, (name, spec)) in sc.instances.iter().enumerate() {
            let mut instance = fe.instance(i, name, spec)?;
            let timeout = spec.call_timeout.as_ref().map(|t| *t.get_ref());
            instance.isolated = isolation(options, spec.isolate, timeout)?;
            instances.push(instance);
        }
        let host = host(&instances, options)?;
        let connections = fe.connections()?;
        let events = fe.events(&grid, &connections)?;
        let probes = fe.probes()?;
        Ok(Self {
            grid,
            output_every,
            tolerance: sc.tolerance,
            algorithm: sc.algorithm,
            step_choice: None,
            host,
            instances,
            connections,
            events,
            probes,
        })
    }

    /// One FMU alone with its default experiment, outputs recorded (`run-single`).
    pub fn single(md: &ModelDescription, step: Option<f64>, options: &RunOptions) -> Result<Self> {
        let de = md.default_experiment.unwrap_or_default();
        let start = de.start_time.unwrap_or(0.0);
        let stop = options.stop.or(de.stop_time).unwrap_or(start + 1.0);
        let (h, step_choice) = match step {
            Some(h) => (h, None),
            None => {
                let (h, why) = single_step(md, start, stop)?;
                (h, Some(why))
            }
        };
        // A time the command line gave is named by its option.
        let grid =
            Grid::new(start, stop, h, options.max_steps).map_err(|(item, m)| match item {
                GridItem::Stop if options.stop.is_some() => anyhow!("--stop: {m}"),
                GridItem::Step if step.is_some() => anyhow!("--step: {m}"),
                _ => anyhow!(m),
            })?;
        if grid.tail && !md.co_simulation.can_handle_variable_communication_step_size {
            return Err(anyhow!(off_grid(&grid, &md.co_simulation.model_identifier)));
        }
        let output_every = options
            .output_interval
            .map(|t| output_every(t, h).map_err(|m| anyhow!("--output-interval {m}")))
            .transpose()?;
        let mut plan = Self {
            grid,
            output_every,
            tolerance: de.tolerance,
            algorithm: Algorithm::default(),
            step_choice,
            host: None,
            instances: vec![InstancePlan {
                name: md.co_simulation.model_identifier.clone(),
                decimation: 1,
                debug_logging: false,
                isolated: isolation(options, false, None)?,
                parameters: Vec::new(),
                record: with_causalities(md, &[Causality::Output]),
            }],
            connections: Vec::new(),
            events: Vec::new(),
            probes: Vec::new(),
        };
        plan.host = host(&plan.instances, options)?;
        Ok(plan)
    }
}

/// The call limit of an instance that runs in a child process (asked by the scenario's
/// `isolate` or by `options` for every instance), `None` for one that runs in process. The
/// option's `call_timeout` comes before the scenario's, then the default.
fn isolation(
    options: &RunOptions,
    isolate: bool,
    scenario_timeout: Option<f64>,
) -> Result<Option<std::time::Duration>> {
    if let Some(t) = options.call_timeout {
        isolated::check_call_timeout(t).map_err(|m| anyhow!("call_timeout {m}"))?;
    }
    if !(isolate || options.isolate) {
        return Ok(None);
    }
    let t = options
        .call_timeout
        .or(scenario_timeout)
        .unwrap_or(isolated::DEFAULT_CALL_TIMEOUT);
    Ok(Some(std::time::Duration::from_secs_f64(t)))
}

/// The host program for `instances`, found once, when one of them runs isolated.
fn host(instances: &[InstancePlan], options: &RunOptions) -> Result<Option<std::path::PathBuf>> {
    if instances.iter().all(|i| i.isolated.is_none()) {
        return Ok(None);
    }
    isolated::find_host(options.host_dir).map(Some)
}

/// Why variable `v` cannot change once the run has started (only inputs and tunable
/// parameters can), as the end of a sentence naming it; `None` when it can.
pub fn fixed_during_run(v: &Variable) -> Option<String> {
    let ok = v.causality == Causality::Input
        || (v.causality == Causality::Parameter && v.variability == Variability::Tunable);
    (!ok).then(|| {
        format!(
            "a {} {}: only inputs and tunable parameters can change during a run",
            v.variability.as_str(),
            v.causality.as_str()
        )
    })
}

/// `value` checked against variable `v` (named `what` in the message): type, 32-bit range,
/// finite, and within the variable's declared min/max.
pub fn scalar_for(v: &Variable, value: &Value, what: &str) -> Result<Scalar, String> {
    let x = match (v.var_type, value) {
        (VarType::String, Value::Str(s)) => return Ok(Scalar::Text(s.clone())),
        (VarType::Real, Value::Float(x)) => *x,
        (VarType::Real, Value::Int(i)) => *i as f64,
        (VarType::Integer | VarType::Enumeration, Value::Int(i)) => {
            let (lo, hi, kind) = integer_range(v.wire);
            if *i < lo || *i > hi {
                let msg = format!("{what}: {i} does not fit {kind}");
                return Err(msg);
            }
            *i as f64
        }
        (VarType::Boolean, Value::Bool(b)) => *b as i32 as f64,
        (t, value) => {
            let msg = format!(
                "type mismatch: {what} is {} but the value is {}",
                t.as_str(),
                value.kind()
            );
            return Err(msg);
        }
    };
    if !x.is_finite() {
        let msg = format!("{what} = {x} is not a finite number");
        return Err(msg);
    }
    let below = v.min.filter(|m| x < *m).map(|m| ("minimum", m));
    if let Some((side, bound)) = below.or(v.max.filter(|m| x > *m).map(|m| ("maximum", m))) {
        let (lo, hi) = (
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY),
        );
        let msg = format!("{what} = {x} is outside [{lo}, {hi}] (its {side} is {bound})");
        return Err(msg);
    }
    Ok(Scalar::Number(x))
}

/// The communication step of a single-FMU run from `start` to `stop` without `--step`, and a
/// sentence saying why: the DefaultExperiment's stepSize; without one, the step
/// `fmpy.simulate_fmu` (fmpy 0.3) takes for a co-simulation FMU, its output interval: the FMI
/// 3.0 `fixedInternalStepSize` doubled until the run has at most 1000 steps, else fmpy's
/// `auto_interval(stop - start)`, a round step that gives between 500 and 1000 of them.
pub fn single_step(md: &ModelDescription, start: f64, stop: f64) -> Result<(f64, String)> {
    if let Some(h) = md.default_experiment.and_then(|de| de.step_size) {
        return Ok((h, format!("step {h} s: the DefaultExperiment's stepSize")));
    }
    let t = stop - start;
    if !(t > 0.0 && t.is_finite()) {
        return Err(anyhow!(
            "no DefaultExperiment stepSize, and stop time {stop} s is not after start time {start} s to choose one from; give --step"
        ));
    }
    if let Some(fixed) = md.fixed_internal_step_size {
        let mut h = fixed;
        while t / h > 1000.0 {
            h *= 2.0;
        }
        return Ok((
            h,
            format!("step {h} s: no DefaultExperiment stepSize, so as fmpy.simulate_fmu the fixedInternalStepSize {fixed} s, doubled until {t} s takes at most 1000 steps"),
        ));
    }
    Ok((
        auto_interval(t),
        format!("step {} s: no DefaultExperiment stepSize, so as fmpy.simulate_fmu a round step that divides {t} s into 500 to 1000 steps (fmpy's auto_interval)", auto_interval(t)),
    ))
}

/// fmpy's `util.auto_interval(t)`: `10^(round(log10 t) - 3)`, scaled by 5, 4, 2, 1/5, 1/4 or
/// 1/2 by how many steps that makes (numpy rounds half to even).
fn auto_interval(t: f64) -> f64 {
    let h = 10f64.powf(t.log10().round_ties_even() - 3.0);
    let n = t / h;
    // Multiplied and divided as fmpy does, for the same bits.
    if n >= 2500.0 {
        h * 5.0
    } else if n >= 2000.0 {
        h * 4.0
    } else if n >= 1000.0 {
        h * 2.0
    } else if n <= 200.0 {
        h / 5.0
    } else if n <= 250.0 {
        h / 4.0
    } else if n <= 500.0 {
        h / 2.0
    } else {
        h
    }
}

fn off_grid(grid: &Grid, who: &str) -> String {
    format!(
        "stop time {} is not a multiple of the step {} s after {}: the last step would be shorter, \
         and {who} cannot handle a variable communication step size",
        grid.stop, grid.h, grid.t0
    )
}

/// fmpy's column order: Real, Integer, Boolean, each in model order.
fn sort_record(md: &ModelDescription, rec: &mut [usize]) {
    let rank = |t: VarType| match t.value_type() {
        ValueType::Real => 0,
        ValueType::Integer => 1,
        _ => 2,
    };
    rec.sort_by_key(|&ix| (rank(md.variables[ix].var_type), ix));
}

/// The non-String variables of the given causalities, in fmpy's column order.
fn with_causalities(md: &ModelDescription, cs: &[Causality]) -> Vec<usize> {
    let mut rec = Vec::new();
    for &c in cs {
        for ix in md.with_causality(c) {
            if !rec.contains(&ix) && md.variables[ix].var_type != VarType::String {
                rec.push(ix);
            }
        }
    }
    sort_record(md, &mut rec);
    rec
}

/// The checks of one scenario against its model descriptions.
struct FrontEnd<'a> {
    sc: &'a Scenario,
    models: &'a [&'a ModelDescription],
}

impl FrontEnd<'_> {
    fn err(&self, span: Span, msg: impl Into<String>) -> ScenarioError {
        self.sc.error(span, msg)
    }

    /// The output interval of `--output-interval`, else of the file, in base steps.
    fn output_every(&self, options: &RunOptions) -> Result<Option<u64>> {
        let sc = self.sc;
        if let Some(t) = options.output_interval {
            let k = output_every(t, sc.step).map_err(|m| anyhow!("--output-interval {m}"))?;
            return Ok(Some(k));
        }
        let Some(t) = &sc.output_interval else {
            return Ok(None);
        };
        let k = output_every(*t.get_ref(), sc.step)
            .map_err(|m| self.err(t.span(), format!("output_interval {m}")))?;
        Ok(Some(k))
    }

    fn grid(&self, options: &RunOptions) -> Result<Grid> {
        let sc = self.sc;
        let stop = options.stop.unwrap_or(sc.stop_time);
        let grid =
            Grid::new(sc.start_time, stop, sc.step, options.max_steps).map_err(|(item, msg)| {
                match item {
                    GridItem::Stop if options.stop.is_some() => anyhow!("--stop: {msg}"),
                    GridItem::Start => self.err(sc.start_span.clone(), msg).into(),
                    GridItem::Stop => self.err(sc.stop_span.clone(), msg).into(),
                    GridItem::Step => self.err(sc.step_span.clone(), msg).into(),
                }
            })?;
        if grid.tail {
            for (i, (name, _)) in sc.instances.iter().enumerate() {
                let cs = &self.models[i].co_simulation;
                if !cs.can_handle_variable_communication_step_size {
                    let who = format!(
                        "instance '{}' (FMU {})",
                        name.get_ref(),
                        cs.model_identifier
                    );
                    return Err(self.err(sc.stop_span.clone(), off_grid(&grid, &who)).into());
                }
            }
        }
        Ok(grid)
    }

    fn instance_index(&self, name: &str, span: &Span) -> Result<usize, ScenarioError> {
        let names = &self.sc.instances;
        names
            .iter()
            .position(|(n, _)| n.get_ref() == name)
            .ok_or_else(|| {
                let all: Vec<&str> = names.iter().map(|(n, _)| n.get_ref().as_str()).collect();
                self.err(
                    span.clone(),
                    format!("unknown instance '{name}' (instances: {})", all.join(", ")),
                )
            })
    }

    /// `r` resolved, with the variable itself.
    fn var(&self, r: &VarRef, span: &Span) -> Result<(VarId, &Variable), ScenarioError> {
        let instance = self.instance_index(&r.instance, span)?;
        let md = self.models[instance];
        let variable = md.index_of(&r.variable).ok_or_else(|| {
            let why = md.bad_element(&r.variable).unwrap_or_else(|| {
                format!(
                    "FMU {} has no such variable",
                    md.co_simulation.model_identifier
                )
            });
            self.err(
                span.clone(),
                format!(
                    "unknown variable '{}' in instance '{}' ({why})",
                    r.variable, r.instance
                ),
            )
        })?;
        Ok((VarId { instance, variable }, &md.variables[variable]))
    }

    fn instance(
        &self,
        i: usize,
        name: &Spanned<String>,
        spec: &InstanceSpec,
    ) -> Result<InstancePlan> {
        let name = name.get_ref();
        let at = |variable: &str| VarRef {
            instance: name.clone(),
            variable: variable.to_string(),
        };
        let md = self.models[i];
        let mut parameters = Vec::new();
        for (key, value) in &spec.parameters {
            if let Some(elements) = md.array(key.get_ref()) {
                // A whole FMI 3.0 array: a TOML array of one value per element.
                let what = format!("{name}.{}", key.get_ref());
                let n = elements.len();
                let items = match value.get_ref() {
                    Value::Array(items) if items.len() == n => items,
                    other => {
                        let got = match other {
                            Value::Array(items) => format!("{} values", items.len()),
                            v => v.kind().to_string(),
                        };
                        let msg = format!(
                            "{what} is an array of {n} elements: give {n} values \
                             ([{}]) or set one element as {}, not {got}",
                            vec!["..."; n.min(3)].join(", "),
                            md.variables[elements.start].name
                        );
                        return Err(self.err(value.span(), msg).into());
                    }
                };
                for (ix, item) in elements.zip(items) {
                    let element = &md.variables[ix].name;
                    let item = Spanned::new(value.span(), item.clone());
                    let value = self.setting(name, element, &key.span(), &item)?;
                    parameters.push(Setting {
                        variable: ix,
                        value,
                    });
                }
                continue;
            }
            let (id, _) = self.var(&at(key.get_ref()), &key.span())?;
            let value = self.setting(name, key.get_ref(), &key.span(), value)?;
            parameters.push(Setting {
                variable: id.variable,
                value,
            });
        }
        let mut record = Vec::new();
        let selectors: Vec<(String, Span)> = match &spec.record {
            Some(r) => r.iter().map(|s| (s.get_ref().clone(), s.span())).collect(),
            None => vec![("@outputs".to_string(), 0..0)],
        };
        let metrics = self.sc.metric_variables.iter();
        let metrics = metrics.filter(|(r, _)| r.instance == *name);
        let extra = metrics.map(|(r, s)| (r.variable.clone(), s.clone()));
        for (sel, span) in selectors.into_iter().chain(extra) {
            let ixs = match sel.as_str() {
                "@outputs" => with_causalities(md, &[Causality::Output]),
                "@inputs" => with_causalities(md, &[Causality::Input]),
                "@parameters" => with_causalities(md, &[Causality::Parameter]),
                var if md.array(var).is_some() => md.array(var).into_iter().flatten().collect(),
                var => {
                    let (id, v) = self.var(&at(var), &span)?;
                    if v.var_type == VarType::String {
                        let msg = format!("{name}.{var} is a String: only numbers can be recorded");
                        return Err(self.err(span, msg).into());
                    }
                    vec![id.variable]
                }
            };
            for ix in ixs {
                if !record.contains(&ix) {
                    record.push(ix);
                }
            }
        }
        sort_record(md, &mut record);
        Ok(InstancePlan {
            name: name.clone(),
            decimation: *spec.decimation.get_ref() as u64,
            debug_logging: spec.debug_logging,
            isolated: None,
            parameters,
            record,
        })
    }

    /// The value of parameter `variable` of instance `name` (key at `key`), checked: the
    /// variable must be settable, the value fit it.
    fn setting(
        &self,
        name: &str,
        variable: &str,
        key: &Span,
        value: &Spanned<Value>,
    ) -> Result<Scalar> {
        let r = VarRef {
            instance: name.to_string(),
            variable: variable.to_string(),
        };
        let (_, v) = self.var(&r, key)?;
        let settable = matches!(v.causality, Causality::Parameter | Causality::Input)
            && v.variability != Variability::Constant;
        if !settable {
            let msg = format!(
                "{name}.{variable} is a {} {} and cannot be set",
                v.variability.as_str(),
                v.causality.as_str()
            );
            return Err(self.err(key.clone(), msg).into());
        }
        self.value_for(v, value, &format!("{name}.{variable}"))
    }

    /// A value from the file checked against its variable: type, 32-bit range, finite,
    /// and within the variable's declared min/max.
    fn value_for(&self, v: &Variable, value: &Spanned<Value>, what: &str) -> Result<Scalar> {
        scalar_for(v, value.get_ref(), what).map_err(|m| self.err(value.span(), m).into())
    }

    fn connections(&self) -> Result<Vec<Connection>> {
        let mut out: Vec<Connection> = Vec::new();
        let mut driven: HashMap<VarId, String> = HashMap::new();
        for c in &self.sc.connections {
            let (from, fv) = self.var(&c.from, &c.span)?;
            let (to, tv) = self.var(&c.to, &c.span)?;
            let name = format!("{} -> {}", c.from, c.to);
            let problem = connection_problem(&c.from, fv, &c.to, tv);
            if let Some(p) = problem {
                return Err(self
                    .err(c.span.clone(), format!("connection {name}: {p}"))
                    .into());
            }
            if let Some(prev) = driven.insert(to, name.clone()) {
                let msg = format!("{} is driven twice ({prev}; {name})", c.to);
                return Err(self.err(c.span.clone(), msg).into());
            }
            out.push(Connection {
                from,
                to,
                span: c.span.clone(),
            });
        }
        Ok(out)
    }

    fn events(&self, grid: &Grid, connections: &[Connection]) -> Result<Vec<Event>> {
        let mut out = Vec::new();
        for e in &self.sc.events {
            let (var, v) = self.var(&e.target, &e.target_span)?;
            let target = &e.target;
            if let Some(why) = fixed_during_run(v) {
                let msg = format!("event sets {target}, {why}");
                return Err(self.err(e.target_span.clone(), msg).into());
            }
            // `connections` is built one for one from the scenario's, in its order.
            if let Some(c) = connections.iter().position(|c| c.to == var) {
                let c = &self.sc.connections[c];
                let msg = format!(
                    "event sets {target}, which is driven by connection {} -> {}",
                    c.from, c.to
                );
                return Err(self.err(e.target_span.clone(), msg).into());
            }
            let value = self.value_for(v, &e.value, &target.to_string())?;
            let time = *e.time.get_ref();
            if time < grid.t0 {
                let msg = format!("event time {time} is before the start time {}", grid.t0);
                return Err(self.err(e.time.span(), msg).into());
            }
            match grid.point_at(time) {
                Some(n) => out.push(Event { n, var, value }),
                None => crate::stderr::say(format_args!(
                    "warning: event setting {target} at t = {time} s is after the stop time; ignored"
                )),
            }
        }
        out.sort_by_key(|e| e.n);
        Ok(out)
    }

    fn probes(&self) -> Result<Vec<Probe>> {
        let mut out = Vec::new();
        for p in &self.sc.probes {
            let mut terms = Vec::new();
            for (c, r) in &p.expr.terms {
                let (id, v) = self.var(r, &p.expr_span)?;
                if v.var_type == VarType::String {
                    let msg = format!("probe '{}': {r} is a String", p.name.get_ref());
                    return Err(self.err(p.expr_span.clone(), msg).into());
                }
                terms.push((*c, id));
            }
            out.push(Probe {
                name: p.name.get_ref().clone(),
                constant: p.expr.constant,
                terms,
            });
        }
        Ok(out)
    }
}

/// The values an integer of this wire type holds (a TOML integer is an i64) and its name.
fn integer_range(wire: Wire) -> (i64, i64, &'static str) {
    match wire {
        Wire::Int8 => (i8::MIN.into(), i8::MAX.into(), "an Int8"),
        Wire::UInt8 => (0, u8::MAX.into(), "a UInt8"),
        Wire::Int16 => (i16::MIN.into(), i16::MAX.into(), "an Int16"),
        Wire::UInt16 => (0, u16::MAX.into(), "a UInt16"),
        Wire::UInt32 => (0, u32::MAX.into(), "a UInt32"),
        Wire::Int64 => (i64::MIN, i64::MAX, "an Int64"),
        Wire::UInt64 => (0, i64::MAX, "a UInt64"),
        _ => (i32::MIN.into(), i32::MAX.into(), "a 32-bit Integer"),
    }
}

/// Why `from -> to` cannot be a connection: causality, type, unit.
fn connection_problem(fr: &VarRef, from: &Variable, tr: &VarRef, to: &Variable) -> Option<String> {
    if from.causality != Causality::Output {
        let c = from.causality.with_article();
        return Some(format!("source {fr} is {c} (must be an output)"));
    }
    if to.causality != Causality::Input {
        let c = to.causality.with_article();
        return Some(format!("destination {tr} is {c} (must be an input)"));
    }
    if from.var_type.value_type() != to.var_type.value_type() {
        let (a, b) = (from.var_type.as_str(), to.var_type.as_str());
        return Some(format!("type mismatch ({a} -> {b})"));
    }
    if from.var_type == VarType::String {
        return Some("String connections are not supported".into());
    }
    // A variable without a unit (a generic block such as StateSpace) carries whatever it is
    // wired to; two declared units must agree.
    if from.unit.is_some() && to.unit.is_some() && from.unit != to.unit {
        let a = from.unit.as_deref().unwrap_or("no unit");
        let b = to.unit.as_deref().unwrap_or("no unit");
        return Some(format!("unit mismatch ({a} -> {b})"));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    const LAG: &str = include_str!("../../../../tests/fixtures/lag/modelDescription.xml");
    const GAIN: &str = include_str!("../../../../tests/fixtures/gain/modelDescription.xml");

    /// The scenario's instances are `gain` and `lag` (name order): models in that order.
    fn plan(text: &str) -> Result<Plan> {
        let sc = Scenario::parse(Path::new("t.toml"), text.to_string())?;
        let (gain, lag) = (
            ModelDescription::parse(GAIN)?,
            ModelDescription::parse(LAG)?,
        );
        let models: Vec<&ModelDescription> = sc
            .instances
            .iter()
            .map(|(n, _)| if n.get_ref() == "lag" { &lag } else { &gain })
            .collect();
        Plan::from_scenario(&sc, &models, &RunOptions::default())
    }

    const TWO: &str = "stop_time = 1.0\nstep = 0.1\nconnections = [\"lag.y -> gain.u\"]\n\
        [instances.lag]\nfmu = \"lag.fmu\"\ndecimation = 3\n[instances.gain]\nfmu = \"gain.fmu\"\n";

    #[test]
    fn connections_resolve_to_variable_ids() {
        let p = plan(TWO).unwrap();
        let names: Vec<&str> = p.instances.iter().map(|i| i.name.as_str()).collect();
        assert_eq!(names, ["gain", "lag"]);
        let c = &p.connections[0];
        assert_eq!(
            c.from,
            VarId {
                instance: 1,
                variable: 1
            },
            "lag.y is variable #2"
        );
        assert_eq!(
            c.to,
            VarId {
                instance: 0,
                variable: 0
            },
            "gain.u is variable #1"
        );
        // Default record: outputs, Real before Integer (lag: y, last_h, steps).
        assert_eq!(p.instances[1].record, [1, 4, 5]);
    }

    #[test]
    fn decimation_sets_communication_points_and_steps() {
        let p = plan(TWO).unwrap();
        let g = p.grid;
        assert_eq!((g.n_full, g.tail, g.last()), (10, false, 10));
        assert_eq!(p.instances[1].decimation, 3);
        let points: Vec<u64> = (0..=g.last()).filter(|&n| g.fresh(n, 3)).collect();
        assert_eq!(points, [0, 3, 6, 9]);
        assert!((g.step_from(9, 3) - 0.3).abs() < 1e-15);
        // Its last step (from 0.9 by 0.3) ends after the stop: announced as its stop time.
        assert!((g.instance_stop(3) - 1.2).abs() < 1e-12);
        assert_eq!(g.instance_stop(1), 1.0);
    }

    #[test]
    fn events_land_on_the_first_point_at_or_after_their_time() {
        let ev =
            |time: &str| format!("{TWO}[[events]]\ntime = {time}\nset = \"gain.k\"\nvalue = 1.5\n");
        for (time, n) in [
            ("0.0", 0),
            ("0.25", 3),
            ("0.3", 3),
            ("0.30000001", 4),
            ("1.0", 10),
        ] {
            let p = plan(&ev(time)).unwrap();
            assert_eq!(p.events.len(), 1);
            assert_eq!(p.events[0].n, n, "time {time}");
            assert_eq!(p.events[0].value, Scalar::Number(1.5));
            assert_eq!(
                p.events[0].var,
                VarId {
                    instance: 0,
                    variable: 2
                }
            );
        }
        assert!(
            plan(&ev("1.01")).unwrap().events.is_empty(),
            "after the stop: ignored"
        );
        let e = plan(&ev("-0.5")).unwrap_err().to_string();
        assert!(
            e.starts_with("t.toml:10:") && e.contains("before the start time"),
            "{e}"
        );
    }

    #[test]
    fn events_are_sorted_by_point_and_may_not_drive_connected_inputs() {
        let text = format!(
            "{TWO}[[events]]\ntime = 0.5\nset = \"gain.k\"\nvalue = 1\n\
             [[events]]\ntime = 0.2\nset = \"gain.mode\"\nvalue = 2\n"
        );
        let p = plan(&text).unwrap();
        assert_eq!(p.events.iter().map(|e| e.n).collect::<Vec<_>>(), [2, 5]);
        let text = format!("{TWO}[[events]]\ntime = 0.5\nset = \"gain.u\"\nvalue = 1\n");
        let e = plan(&text).unwrap_err().to_string();
        assert!(e.contains("driven by connection lag.y -> gain.u"), "{e}");
    }

    #[test]
    fn grid_with_a_shorter_last_step() {
        let g = Grid::new(0.0, 1.05, 0.1, 1000).unwrap();
        assert_eq!((g.n_full, g.tail, g.last()), (10, true, 11));
        assert_eq!(g.time(11), 1.05);
        assert!((g.step_from(10, 1) - 0.05).abs() < 1e-12);
        assert_eq!(g.step_from(9, 1), 0.1, "full steps before the tail");
        assert!(g.fresh(11, 3), "every instance ends at the stop time");
        assert!(
            (g.step_from(9, 3) - 0.15).abs() < 1e-12,
            "clipped at the stop"
        );
        assert_eq!(g.point_at(1.02), Some(11));
        assert_eq!(g.point_at(1.08), None);
        // On the grid up to rounding: no tail.
        let g = Grid::new(0.0, 0.3, 0.1, 1000).unwrap();
        assert_eq!((g.n_full, g.tail), (3, false));
    }

    #[test]
    fn grid_refuses_what_cannot_run() {
        let item = |r: Result<Grid, (GridItem, String)>| r.unwrap_err().0;
        assert_eq!(item(Grid::new(0.0, f64::INFINITY, 0.1, 10)), GridItem::Stop);
        assert_eq!(item(Grid::new(f64::NAN, 1.0, 0.1, 10)), GridItem::Start);
        assert_eq!(item(Grid::new(0.0, 1.0, 2.0, 10)), GridItem::Step);
        assert_eq!(item(Grid::new(0.0, 1.0, 0.01, 10)), GridItem::Step);
        assert!(Grid::new(0.0, 1.0, 0.1, 10).is_ok(), "exactly the limit");
    }
}
