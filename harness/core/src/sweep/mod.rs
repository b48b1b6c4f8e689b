//! Sweeps and Monte Carlo campaigns: one scenario run many times with drawn start values.
//!
//! A [`Campaign`] is a scenario with a `[sweep]` table ([`spec`]): which parameters and start
//! values vary and how, and which figures of each run to report. Sample `i` takes its values
//! from [`draw::sample`], a function of `(seed, i)` alone, so a table does not depend on how
//! many threads (or Dask workers, through the Python package) run it, nor in which batches:
//! any sample can be re-run alone and gives its row again, bit for bit.
//!
//! [`Campaign::run`] spreads samples over threads. Each thread unpacks and instantiates the
//! FMUs once and runs its samples one after the other on the same instances, reset with
//! `fmi2Reset` ([`Master::reset_with`]); every sample, the first included, goes through that
//! reset, so all samples take the same path. A sample that ends early (fmi2Discard, say a
//! pitch past 85°, or fmi2Error) is a row with its status and the time it reached (a sample
//! whose FMU ended the simulation itself is `terminated`, at its last successful time); only a
//! campaign that cannot run at all (an FMU missing, a bad scenario) is an error. The engine
//! knows nothing of files or recordings: the CLI (`auv-cosim sweep`) writes the CSV and the
//! ensemble recording, the Python package calls the same functions.

pub mod draw;
pub mod spec;
mod summary;

pub use summary::Trace;

use crate::importer::{Failure, FmiError, Status};
use crate::master::plan::Plan;
use crate::master::{FailedCall, Layout, Master, RunError, RunOptions, RunStats};
use crate::scenario::{FmuRef, Scenario, ScenarioError, Value};
use anyhow::{bail, Result};
use spec::{Dispersion, Measure, Spec, FIXED_COLUMNS};
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use summary::{Figure, Summary};

/// At most this many points per sample and signal go to the ensemble recording, unless an
/// output interval says otherwise.
pub const TRACE_POINTS: u64 = 1000;

/// A loaded scenario and its checked `[sweep]` table.
pub struct Campaign {
    /// The scenario with every varied variable set (to the first of its extreme values), so
    /// that every master is built with the same parameters set.
    base: Scenario,
    spec: Spec,
    options: RunOptions,
    /// Archive of each project FMU the scenario names, resolved once.
    fmu_paths: Vec<(String, PathBuf)>,
    layout: Layout,
    figures: Vec<Figure>,
    /// Row columns of the `record` signals.
    trace_columns: Vec<usize>,
}

/// One sample's row: `values` are the varied values then the outputs, in
/// [`Campaign::columns`] order.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleRow {
    pub sample: u64,
    pub values: Vec<f64>,
    /// `ok`, `terminated` (an FMU ended the simulation itself), or how the sample failed:
    /// `discard`, `error` or `fatal` (the FMI status of the call that failed; `error` too for
    /// a failure that is not an FMI status), `crash` (an isolated FMU's process died) or `hang`
    /// (one of its calls overran `call_timeout`; the next sample gets a fresh process).
    pub status: String,
    /// The simulated time of the last communication point reached.
    pub end_time: f64,
    /// Why a sample that is not `ok` ended (instance, FMI call, time, the FMU's message).
    pub message: Option<String>,
}

impl Campaign {
    /// Load a scenario file with a `[sweep]` table; a bad table is a
    /// [`ScenarioError`] (`file:line:col`). Project FMUs are packaged when missing or stale.
    pub fn load(path: &Path) -> Result<Campaign> {
        Self::load_with(path, &crate::package::ensure_project_fmu)
    }

    /// [`Campaign::load`] with project FMUs found by `resolve` (model identifier → archive).
    pub fn load_with(path: &Path, resolve: &dyn Fn(&str) -> Result<PathBuf>) -> Result<Campaign> {
        Self::of(Scenario::load(path)?, resolve)
    }

    /// The campaign of a scenario already parsed (a Dask worker parses the client's text and
    /// points its instances at local archives, [`Scenario::use_archive`]).
    pub fn of(sc: Scenario, resolve: &dyn Fn(&str) -> Result<PathBuf>) -> Result<Campaign> {
        Self::of_with(sc, resolve, RunOptions::default())
    }

    /// [`Campaign::of`] with run options for every sample (the stop time and the output
    /// interval stay the scenario's; `isolate` and `call_timeout` put FMUs in child
    /// processes, so a sample whose FMU crashes or hangs is a `crash` or `hang` row).
    pub fn of_with(
        sc: Scenario,
        resolve: &dyn Fn(&str) -> Result<PathBuf>,
        options: RunOptions,
    ) -> Result<Campaign> {
        let options = RunOptions {
            stop: None,
            output_interval: None,
            ..options
        };
        let Some(raw) = &sc.sweep else {
            bail!(sc.error(
                0..0,
                "no [sweep] table: nothing to vary (see docs/sweeps.md)"
            ));
        };
        let spec = spec::check(&sc, raw)?;
        let mut fmu_paths: Vec<(String, PathBuf)> = Vec::new();
        for (_, inst) in &sc.instances {
            if let FmuRef::Project(id, _) = sc.fmu_ref(inst) {
                if !fmu_paths.iter().any(|(i, _)| *i == id) {
                    let p = resolve(&id).map_err(|e| {
                        sc.error(inst.fmu.span(), format!("project FMU '{id}': {e:#}"))
                    })?;
                    fmu_paths.push((id, p));
                }
            }
        }
        let lookup = |id: &str| lookup(&fmu_paths, id);
        let nominal = Master::from_scenario_with(&sc, &lookup, &options)?;
        let mut base = sc.clone();
        for v in &spec.varied {
            check_varied(&sc, &nominal, v, &options)?;
            let first = v.extremes().swap_remove(0);
            base.set_start_value(&v.name, first)?;
        }
        let layout = nominal.layout().clone();
        let column = |signal: &str, span: Range<usize>| {
            layout.column(signal).ok_or_else(|| {
                sc.error(
                    span,
                    format!(
                        "[sweep] signal '{signal}' is not recorded: add it to its instance's \
                         record list (or make it a probe)"
                    ),
                )
            })
        };
        let mut figures = Vec::new();
        for o in &spec.outputs {
            figures.push(match &o.measure {
                Measure::Stat { stat, signal } => Figure::Stat {
                    stat: *stat,
                    column: column(signal, o.span.clone())?,
                    metric: stat.is_metric().then(|| {
                        let m = sc.metrics.iter().find(|m| m.signal.get_ref() == signal);
                        m.expect("checked with the table").clone()
                    }),
                },
                Measure::Manoeuvre { table, figure } => {
                    let m = &sc.manoeuvres[*table];
                    let columns = m
                        .needed()
                        .into_iter()
                        .map(|s| Ok((s.to_string(), column(s, o.span.clone())?)))
                        .collect::<Result<_, ScenarioError>>()?;
                    Figure::Manoeuvre {
                        spec: m.clone(),
                        figure: *figure,
                        columns,
                    }
                }
            });
        }
        let trace_columns = spec
            .record
            .iter()
            .map(|(s, span)| column(s, span.clone()))
            .collect::<Result<_, _>>()?;
        Ok(Campaign {
            base,
            spec,
            options,
            fmu_paths,
            layout,
            figures,
            trace_columns,
        })
    }

    /// Overrides `samples`.
    pub fn with_samples(mut self, n: u64) -> Self {
        self.spec.samples = n;
        self
    }

    /// Overrides `seed`.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.spec.seed = seed;
        self
    }

    /// Overrides the scenario's output interval \[s\], which sets the points of the ensemble
    /// recording's traces (the outputs are over every base step whatever it is).
    pub fn with_output_interval(mut self, interval: f64) -> Result<Self> {
        let k = crate::master::plan::output_every(interval, self.base.step)
            .map_err(|m| anyhow::anyhow!("--output-interval {m}"))?;
        self.options.output_interval = Some(interval);
        self.layout.output_every = Some(k);
        Ok(self)
    }

    /// The number of samples of the campaign.
    pub fn samples(&self) -> u64 {
        self.spec.samples
    }

    /// The seed the samples are drawn with.
    pub fn seed(&self) -> u64 {
        self.spec.seed
    }

    /// The scenario, with every varied variable at a first value.
    pub fn scenario(&self) -> &Scenario {
        &self.base
    }

    /// Start and stop time of every sample \[s\].
    pub fn time_range(&self) -> (f64, f64) {
        (self.base.start_time, self.base.stop_time)
    }

    /// `sample`, each varied `inst.var`, each output name, `status`, `end_time`.
    pub fn columns(&self) -> Vec<String> {
        let [sample, status, end_time] = FIXED_COLUMNS.map(String::from);
        let mut c = vec![sample];
        c.extend(self.spec.varied.iter().map(|v| v.name.clone()));
        c.extend(self.spec.outputs.iter().map(|o| o.name.clone()));
        c.extend([status, end_time]);
        c
    }

    /// The signals of the ensemble recording (`[sweep] record`) and their units.
    pub fn record(&self) -> Vec<(String, Option<String>)> {
        self.spec
            .record
            .iter()
            .zip(&self.trace_columns)
            .map(|((name, _), &c)| {
                let unit = self.layout.channels.get(c).and_then(|ch| ch.unit.clone());
                (name.clone(), unit)
            })
            .collect()
    }

    /// Run samples `range` on `threads` threads; rows come back in sample order.
    pub fn run(
        &self,
        range: Range<u64>,
        threads: usize,
        progress: &(dyn Fn(u64) + Sync),
    ) -> Result<Vec<SampleRow>> {
        let rows = self.run_traced(range, threads, progress, &|| false, false)?;
        Ok(rows.into_iter().map(|(r, _)| r).collect())
    }

    /// [`Campaign::run`] that also returns each sample's `record` signals (every
    /// output interval, by default every `⌈steps / TRACE_POINTS⌉`-th base step, and the last
    /// one) when `traced`, for the ensemble
    /// recording, and stops starting samples once `cancel()` is true (the samples running
    /// then finish; the rows of every finished sample come back, in sample order).
    pub fn run_traced(
        &self,
        range: Range<u64>,
        threads: usize,
        progress: &(dyn Fn(u64) + Sync),
        cancel: &(dyn Fn() -> bool + Sync),
        traced: bool,
    ) -> Result<Vec<(SampleRow, Trace)>> {
        if range.end > self.spec.samples {
            bail!(
                "samples {}..{} are beyond the campaign's {} samples",
                range.start,
                range.end,
                self.spec.samples
            );
        }
        let count = range.end.saturating_sub(range.start);
        if count == 0 {
            return Ok(Vec::new());
        }
        let threads = threads.clamp(1, count.min(usize::MAX as u64) as usize);
        let queue = Queue {
            next: AtomicU64::new(range.start),
            end: range.end,
            done: AtomicU64::new(0),
            failed: AtomicBool::new(false),
            progress,
            cancel,
            traced,
        };
        let work = || {
            let r = self.worker(&queue);
            if r.is_err() {
                queue.failed.store(true, Ordering::Relaxed);
            }
            r
        };
        let results: Vec<Result<Vec<(SampleRow, Trace)>>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..threads).map(|_| s.spawn(work)).collect();
            handles
                .into_iter()
                .map(|h| {
                    h.join()
                        .unwrap_or_else(|_| Err(anyhow::anyhow!("a sweep thread panicked")))
                })
                .collect()
        });
        let mut rows = Vec::new();
        for r in results {
            rows.extend(r?);
        }
        rows.sort_by_key(|(r, _)| r.sample);
        Ok(rows)
    }

    /// One thread: its own instances, then samples until none is left.
    fn worker(&self, q: &Queue) -> Result<Vec<(SampleRow, Trace)>> {
        let lookup = |id: &str| lookup(&self.fmu_paths, id);
        let mut master = Master::from_scenario_with(&self.base, &lookup, &self.options)?;
        let mut sc = self.base.clone();
        let mut out = Vec::new();
        while !q.failed.load(Ordering::Relaxed) && !(q.cancel)() {
            let i = q.next.fetch_add(1, Ordering::Relaxed);
            if i >= q.end {
                break;
            }
            let values = draw::sample(&self.spec, i);
            for (v, x) in self.spec.varied.iter().zip(&values) {
                sc.set_start_value(&v.name, x.clone())?;
            }
            out.push(self.run_sample(&mut master, &sc, i, &values, q.traced)?);
            (q.progress)(q.done.fetch_add(1, Ordering::Relaxed) + 1);
        }
        Ok(out)
    }

    /// Reset `master` to sample `i`'s values and run it.
    fn run_sample(
        &self,
        master: &mut Master,
        sc: &Scenario,
        i: u64,
        values: &[Value],
        traced: bool,
    ) -> Result<(SampleRow, Trace)> {
        let varied = values.iter().map(|v| v.as_f64().unwrap_or(f64::NAN));
        let row =
            |outputs: Vec<f64>, status: String, end_time: f64, message: Option<String>| SampleRow {
                sample: i,
                values: varied.clone().chain(outputs).collect(),
                status,
                end_time,
                message,
            };
        let not_run = |e: anyhow::Error| {
            let outputs = vec![f64::NAN; self.figures.len()];
            let r = row(
                outputs,
                status_of(&e).into(),
                self.layout.start_time,
                Some(format!("{e:#}")),
            );
            (r, Trace::default())
        };
        if let Err(e) = master.reset_with(sc, &self.options) {
            if e.downcast_ref::<ScenarioError>().is_some() {
                return Ok(not_run(e));
            }
            // An instance that cannot be reset (after fmi2Fatal, say): new instances.
            *master = Master::from_fmus(sc, master.fmus().to_vec(), &self.options)?;
            if let Err(e) = master.reset_with(sc, &self.options) {
                return Ok(not_run(e));
            }
        }
        let trace_columns: &[usize] = if traced { &self.trace_columns } else { &[] };
        let thinned = self.layout.steps.div_ceil(TRACE_POINTS).max(1);
        let stride = self.layout.output_every.unwrap_or(thinned);
        let mut summary = Summary::new(&self.figures, trace_columns, stride, self.layout.steps);
        let result = master.run(&mut [&mut summary], &mut |_| {});
        let (status, end_time, message) = match result {
            Ok(RunStats {
                terminated: Some(end),
                end_time,
                ..
            }) => ("terminated", end_time, end.message),
            Ok(s) => ("ok", s.end_time, None),
            Err(RunError { stats, error }) => (
                status_of(&error),
                stats.end_time,
                Some(format!("{error:#}")),
            ),
        };
        let r = row(summary.figures(), status.into(), end_time, message);
        Ok((r, std::mem::take(&mut summary.trace)))
    }
}

/// What the threads of one run share: the next sample to start, how many are done, whether a
/// thread failed, and the caller's hooks.
struct Queue<'a> {
    next: AtomicU64,
    end: u64,
    done: AtomicU64,
    failed: AtomicBool,
    progress: &'a (dyn Fn(u64) + Sync),
    cancel: &'a (dyn Fn() -> bool + Sync),
    traced: bool,
}

/// The archive of project FMU `id` among those resolved at load.
fn lookup(paths: &[(String, PathBuf)], id: &str) -> Result<PathBuf> {
    match paths.iter().find(|(i, _)| i == id) {
        Some((_, p)) => Ok(p.clone()),
        None => bail!("project FMU '{id}' was not resolved when the campaign was loaded"),
    }
}

/// The status column of a sample that ended with `e`.
fn status_of(e: &anyhow::Error) -> &'static str {
    let failure = e
        .downcast_ref::<FailedCall>()
        .map(|f| &f.error)
        .or_else(|| e.downcast_ref::<FmiError>())
        .map(|e| &e.failure);
    match failure {
        Some(Failure::Returned(Status::Discard)) => "discard",
        Some(Failure::Returned(Status::Fatal)) => "fatal",
        Some(Failure::Died(_)) => "crash",
        Some(Failure::TimedOut(_)) => "hang",
        _ => "error",
    }
}

/// A varied variable checked against the FMUs, at its `[[sweep.vary]]` table: it can be set
/// before initialization (a parameter or an unconnected input) and every value a draw can
/// take at its extremes passes the checks a value in the file passes (type, range).
fn check_varied(
    sc: &Scenario,
    nominal: &Master,
    v: &spec::Varied,
    options: &RunOptions,
) -> Result<(), ScenarioError> {
    let at = |msg: String| sc.error(v.span.clone(), format!("[[sweep.vary]] {}: {msg}", v.name));
    if let Some(c) = sc.connections.iter().find(|c| c.to == v.target) {
        return Err(at(format!(
            "is driven by connection {} -> {}: its start value would be overwritten",
            c.from, c.to
        )));
    }
    let models = nominal.models();
    let inst = sc
        .instances
        .iter()
        .position(|(n, _)| *n.get_ref() == v.target.instance);
    let var = inst.and_then(|i| {
        let md = models[i];
        md.index_of(&v.target.variable).map(|ix| &md.variables[ix])
    });
    if let (Some(var), Dispersion::Normal { clip: None, .. }) = (var, &v.dispersion) {
        if var.min.is_some() || var.max.is_some() {
            let lo = var.min.unwrap_or(f64::NEG_INFINITY);
            let hi = var.max.unwrap_or(f64::INFINITY);
            return Err(at(format!(
                "the variable is bounded to [{lo}, {hi}]: a normal dispersion needs clip = [low, high] inside that"
            )));
        }
    }
    for x in v.extremes() {
        let mut t = sc.clone();
        t.set_start_value(&v.name, x)?;
        if let Err(e) = Plan::from_scenario(&t, &models, options) {
            let msg = match e.downcast_ref::<ScenarioError>() {
                Some(s) => s.message.trim_start_matches("start value: ").to_string(),
                None => format!("{e:#}"),
            };
            return Err(at(msg));
        }
    }
    Ok(())
}
