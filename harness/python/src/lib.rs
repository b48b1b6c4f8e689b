//! `auv_cosim._native`: the Rust half of the Python package `auv_cosim`.
//!
//! It runs a scenario through the same functions as `auv-cosim run` (scenario loading, project
//! FMUs packaged on demand, the master, the CSV writer, the metrics), with the GIL released,
//! and hands back plain data: column names, the values as one `(columns, rows)` float64 array
//! (so each column is contiguous), the `[[metrics]]` figures and, for a run that failed after
//! its master was built, the CLI's error text. The Python half (`auv_cosim/__init__.py`) turns
//! that into a `Result` or raises `SimulationError` carrying the partial one; failures before
//! any row can exist are raised here: [`ScenarioError`] (the CLI's `file:line:col: message`),
//! `SimulationError` without a result (an FMI call that failed while instantiating), `OSError`
//! (an output file).
//!
//! `sweep` runs a range of a campaign's samples on the engine of `auv-cosim sweep`
//! ([`Campaign::run_traced`], untraced) and returns the rows as arrays; the Python half makes
//! the DataFrame and, with a Dask client, sends ranges to the workers, each calling `sweep`
//! there on the campaign the client shipped: the scenario's text (`campaign_archives`) and the
//! local archive of each instance, so a worker never opens the client's paths.
//!
//! Project FMUs (`fmu = "AuvPlant"`) resolve through `project_fmu`: the clone the extension
//! was compiled in while it and cargo are there, else the archives the package carries.
//! Ctrl-C stops either call: `run` at its next signal check, `sweep` once each of its threads
//! has finished the dive it is on.

use auv_cosim_core::csv::CsvWriter;
use auv_cosim_core::errors::error_text;
use auv_cosim_core::importer::FmiError;
use auv_cosim_core::manoeuvre::{Found, ManoeuvreCollector};
use auv_cosim_core::master::{
    pace, Layout, Master, Report, Row, RunError, RunOptions, RunStats, Sink, DEFAULT_MAX_STEPS,
};
use auv_cosim_core::metrics::MetricsCollector;
use auv_cosim_core::package;
use auv_cosim_core::plots::Plot;
use auv_cosim_core::scenario::{MetricSpec, Scenario, Value};
use auv_cosim_core::sweep::spec::FIXED_COLUMNS;
use auv_cosim_core::sweep::Campaign;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyException, PyOSError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::sync::OnceLock;
use std::time::Duration;

mod session;

pyo3::create_exception!(
    auv_cosim,
    ScenarioError,
    PyException,
    "A scenario the master refuses, with the CLI's `file:line:col: message` text."
);
pyo3::create_exception!(
    auv_cosim,
    SimulationError,
    PyException,
    "A run that failed: the instance, the FMI call, the time and the FMU's message, as the CLI \
     prints them. `.result` holds the rows up to the failure (None when no row was made)."
);

/// How often (in rows) a run takes the GIL to let Python see Ctrl-C.
const SIGNAL_CHECK_ROWS: u64 = 2000;

/// How often a local sweep takes the GIL to let Python see Ctrl-C (its samples run on threads
/// of their own; only the calling thread can run Python's signal handlers).
const SIGNAL_CHECK_INTERVAL: Duration = Duration::from_millis(50);

/// The FMU archives installed with the package (`auv_cosim/fmu`, laid out as `target/fmu`),
/// named once by the Python half when it is imported.
static PACKAGED: OnceLock<PathBuf> = OnceLock::new();

/// Project FMU `id` as every run and sweep resolves it: built in the clone this extension was
/// compiled in while that clone and cargo are there, else the package's own archive.
fn project_fmu(id: &str) -> anyhow::Result<PathBuf> {
    match PACKAGED.get() {
        Some(dir) => package::project_fmu_or_packaged(id, dir),
        None => package::ensure_project_fmu(id),
    }
}

/// `_native.use_packaged(dir)`: the directory of the package's FMU archives (the first call
/// counts; the package makes it at import).
#[pyfunction]
fn use_packaged(dir: PathBuf) {
    let _ = PACKAGED.set(dir);
}

/// `_native.fmu_path(id, fmi)` -> the archive `fmu = id` (with `fmi = 2` or `3`) runs, as a
/// scenario resolves it; a ScenarioError names the FMU and what the package holds.
#[pyfunction]
#[pyo3(signature = (id, fmi=2))]
fn fmu_path(py: Python<'_>, id: String, fmi: u8) -> PyResult<PathBuf> {
    if fmi != 2 && fmi != 3 {
        return Err(PyValueError::new_err(format!(
            "fmi must be 2 or 3, got {fmi}"
        )));
    }
    py.detach(|| auv_cosim_core::scenario::project_archive(&id, fmi, &project_fmu))
        .map_err(ScenarioError::new_err)
}

/// `_native.clone_scenarios()` -> the clone's `scenarios/` directory when project FMUs are
/// built there ([`package::clone_can_build`]), else None (the package's own copies count).
#[pyfunction]
fn clone_scenarios() -> Option<PathBuf> {
    package::clone_can_build().then(|| package::workspace_root().join("scenarios"))
}

/// What one call of [`run`] asks for, owned so that it can cross into the GIL-free closure.
struct Request {
    scenario: PathBuf,
    start_values: Vec<(String, Value)>,
    stop_time: Option<f64>,
    output_interval: Option<f64>,
    csv: Option<PathBuf>,
    rrd: Option<PathBuf>,
    /// Real-time pacing at this factor (checked positive and finite).
    realtime: Option<f64>,
    isolation: Isolation,
}

/// `isolate=` and `call_timeout=`: every FMU in a child process of its own, each call limited.
#[derive(Clone, Copy, Default)]
pub(crate) struct Isolation {
    pub isolate: bool,
    pub call_timeout: Option<f64>,
}

impl Isolation {
    /// Run options with these (and the package's directory, where the wheel ships the host).
    pub fn options(self, base: RunOptions) -> RunOptions {
        RunOptions {
            isolate: self.isolate,
            call_timeout: self.call_timeout,
            host_dir: PACKAGED.get().map(PathBuf::as_path),
            ..base
        }
    }
}

/// A run that produced a master: its rows (possibly up to a failure) and figures.
struct Outcome {
    columns: Vec<String>,
    /// Row-major: time then every column, for each row.
    rows: Vec<f64>,
    metrics: Vec<Figures>,
    /// Each `[[manoeuvre]]` table's name and what the run holds of it.
    manoeuvres: Vec<(String, auv_cosim_core::manoeuvre::Kind, Option<Found>)>,
    /// The CLI's text of the error that ended the run early.
    failure: Option<String>,
    /// An FMU that ended the simulation itself: its instance, the time, what it said.
    terminated: Option<(String, f64, Option<String>)>,
    /// The per-instance statistics as JSON (the CLI's `--stats` file).
    stats: Option<String>,
}

/// One `[[metrics]]` entry's figures (`step` is `None` when the signal never stepped).
struct Figures {
    signal: String,
    step_time: f64,
    step: Option<auv_cosim_core::metrics::StepMetrics>,
}

/// Why a run could not start.
enum Refused {
    Scenario(String),
    /// An FMI call failed before the first row (instantiation, a parameter the FMU refused).
    Fmi(String),
    Output(String),
    /// An argument the run refuses before it starts (an output that is an input).
    Argument(String),
    /// `rrd=` without the `rerun` feature.
    #[cfg(not(feature = "rerun"))]
    Feature(String),
    /// Python raised while the run held the GIL (KeyboardInterrupt at a signal check).
    Python(PyErr),
}

impl From<Refused> for PyErr {
    fn from(r: Refused) -> PyErr {
        match r {
            Refused::Scenario(text) => ScenarioError::new_err(text),
            Refused::Fmi(text) => Python::attach(|py| {
                let e = SimulationError::new_err(text);
                // No row was made, so there is no partial result.
                match e.value(py).setattr("result", py.None()) {
                    Ok(()) => e,
                    Err(other) => other,
                }
            }),
            Refused::Output(text) => PyOSError::new_err(text),
            Refused::Argument(text) => PyValueError::new_err(text),
            #[cfg(not(feature = "rerun"))]
            Refused::Feature(text) => pyo3::exceptions::PyRuntimeError::new_err(text),
            Refused::Python(e) => e,
        }
    }
}

/// Every output row kept for the `Result`, time first.
#[derive(Default)]
struct Collect {
    rows: Vec<f64>,
}

impl Sink for Collect {
    fn row(&mut self, row: &Row) -> anyhow::Result<()> {
        self.rows.push(row.time);
        self.rows.extend_from_slice(row.values);
        Ok(())
    }

    fn finish(&mut self) -> anyhow::Result<()> {
        Ok(())
    }
}

/// Lets a pending KeyboardInterrupt stop the run: every `every` rows ([`SIGNAL_CHECK_ROWS`],
/// fewer in a paced run: about every [`pace::SLICE`] of wall time) it takes the GIL and asks
/// Python whether a signal handler raised (only the main thread gets signals).
struct Signals {
    every: u64,
    raised: Option<PyErr>,
}

impl Signals {
    /// For a run of base step `step`, paced at `realtime` when given.
    fn new(step: f64, realtime: Option<f64>) -> Self {
        let every = match realtime {
            Some(f) => ((pace::SLICE.as_secs_f64() * f / step) as u64).clamp(1, SIGNAL_CHECK_ROWS),
            None => SIGNAL_CHECK_ROWS,
        };
        Self {
            every,
            raised: None,
        }
    }
}

impl Sink for Signals {
    fn every_base_step(&self) -> bool {
        true
    }

    fn row(&mut self, row: &Row) -> anyhow::Result<()> {
        if !row.n.is_multiple_of(self.every) {
            return Ok(());
        }
        if let Err(e) = Python::attach(|py| py.check_signals()) {
            self.raised = Some(e);
            anyhow::bail!("interrupted");
        }
        Ok(())
    }

    fn finish(&mut self) -> anyhow::Result<()> {
        Ok(())
    }
}

/// A failure before the run: an FMI call (the FMU said no), else the scenario itself.
fn refused(e: anyhow::Error) -> Refused {
    let text = error_text(&e);
    if e.chain().any(|c| c.is::<FmiError>()) {
        Refused::Fmi(text)
    } else {
        Refused::Scenario(text)
    }
}

/// The scenario (TOML or SSP) with the caller's start values, and the directory an SSP was
/// unpacked into (kept while its FMUs are in use).
fn load(
    scenario: &Path,
    start_values: Vec<(String, Value)>,
) -> Result<(Scenario, Option<tempfile::TempDir>), Refused> {
    let (mut sc, extracted) = auv_cosim_core::ssp::load_scenario(scenario).map_err(refused)?;
    for (name, value) in start_values {
        sc.set_start_value(&name, value)
            .map_err(|e| Refused::Scenario(e.to_string()))?;
    }
    Ok((sc, extracted))
}

/// Load, build and run `req` as `auv-cosim run` does; no Python object is touched here.
fn simulate(req: Request) -> Result<Outcome, Refused> {
    let (sc, _extracted) = load(&req.scenario, req.start_values)?;
    // The CLI's guard, before anything is built or written: an output that is an input or the
    // other output is a ValueError, one that cannot be written an OSError.
    auv_cosim_core::outputs::guard(
        &sc,
        &[("csv", req.csv.as_deref()), ("rrd", req.rrd.as_deref())],
    )
    .map_err(|e| {
        if e.is::<auv_cosim_core::outputs::Clash>() {
            Refused::Argument(error_text(&e))
        } else {
            Refused::Output(error_text(&e))
        }
    })?;
    let options = req.isolation.options(RunOptions {
        stop: req.stop_time,
        max_steps: DEFAULT_MAX_STEPS,
        output_interval: req.output_interval,
        ..RunOptions::default()
    });
    let mut master = Master::from_scenario_with(&sc, &project_fmu, &options).map_err(refused)?;
    let layout = master.layout().clone();
    // Checked for every run, as the CLI does, whether or not a recording is written.
    let plots = auv_cosim_core::plots::resolve(&sc, master.layout())
        .map_err(|e| Refused::Scenario(e.to_string()))?;
    let mut recorder = recorder(&layout, &plots, &sc.manoeuvres, req.rrd.as_deref())?;
    let mut csv = match &req.csv {
        Some(p) => {
            Some(CsvWriter::create(p, &layout).map_err(|e| Refused::Output(error_text(&e)))?)
        }
        None => None,
    };
    let mut collect = Collect::default();
    let mut metrics = MetricsCollector::new(&sc.metrics, &layout);
    let mut manoeuvres = ManoeuvreCollector::new(&sc.manoeuvres, &layout);
    let mut signals = Signals::new(layout.step, req.realtime);
    let mut sinks: Vec<&mut dyn Sink> = vec![&mut signals];
    // Python's signals are seen by `signals`, between the pacer's sleeps.
    let mut pacer = req
        .realtime
        .map(|f| pace::Pacer::new(f, layout.step, Box::new(|| false)));
    if let Some(p) = pacer.as_mut() {
        sinks.push(p);
    }
    if let Some(r) = recorder.as_mut() {
        sinks.push(r.as_mut());
    }
    if let Some(c) = csv.as_mut() {
        sinks.push(c);
    }
    sinks.push(&mut collect);
    sinks.push(&mut metrics);
    sinks.push(&mut manoeuvres);
    let result = master.run_with(&mut sinks, &mut |_| {}, true);
    drop(sinks);
    if let Some(e) = signals.raised {
        return Err(Refused::Python(e));
    }
    Ok(outcome(
        &layout,
        collect.rows,
        &metrics,
        &manoeuvres,
        result,
    ))
}

/// The names of a `Result`'s columns: `time`, the channels, the probes.
fn column_names(layout: &Layout) -> Vec<String> {
    let mut columns = vec!["time".to_string()];
    columns.extend((0..layout.channels.len()).map(|c| layout.channel_name(c)));
    columns.extend(layout.probes.iter().cloned());
    columns
}

/// What a run (or a session so far) hands back: its `rows`, the collectors' figures, and how
/// it ended (`result`).
fn outcome(
    layout: &Layout,
    rows: Vec<f64>,
    metrics: &MetricsCollector,
    manoeuvres: &ManoeuvreCollector,
    result: Result<RunStats, RunError>,
) -> Outcome {
    let columns = column_names(layout);
    let stats = Report::new(
        layout,
        match &result {
            Ok(s) => s,
            Err(e) => &e.stats,
        },
    )
    .map(|r| serde_json::to_string(&r).expect("a report of numbers and names serializes"));
    let (terminated, failure) = match result {
        Ok(stats) => (
            stats.terminated.map(|end| {
                let name = layout.instances[end.instance].name.clone();
                (name, end.time, end.message)
            }),
            None,
        ),
        Err(RunError { error, .. }) => (None, Some(error_text(&error))),
    };
    Outcome {
        columns,
        rows,
        metrics: figures(metrics),
        manoeuvres: manoeuvres
            .results()
            .into_iter()
            .map(|(spec, found)| (spec.name.clone(), spec.kind, found))
            .collect(),
        failure,
        terminated,
        stats,
    }
}

fn figures(metrics: &MetricsCollector) -> Vec<Figures> {
    metrics
        .figures()
        .into_iter()
        .map(|(m, step): (&MetricSpec, _)| Figures {
            signal: m.signal.get_ref().clone(),
            step_time: m.step_time,
            step,
        })
        .collect()
}

/// The `.rrd` sink, opening on the scenario's plots, when asked for and built in.
#[cfg(feature = "rerun")]
fn recorder(
    layout: &Layout,
    plots: &[Plot],
    manoeuvres: &[auv_cosim_core::manoeuvre::ManoeuvreSpec],
    rrd: Option<&std::path::Path>,
) -> Result<Option<Box<dyn Sink>>, Refused> {
    let Some(path) = rrd else {
        return Ok(None);
    };
    let rec = auv_harness::recording::RerunRecorder::create(path, layout, plots)
        .map_err(|e| Refused::Output(error_text(&e)))?
        .with_manoeuvres(manoeuvres, layout);
    Ok(Some(Box::new(rec)))
}

/// Without the Rerun SDK an `.rrd` is refused before anything runs, saying how to get one.
#[cfg(not(feature = "rerun"))]
fn recorder(
    _layout: &Layout,
    _plots: &[Plot],
    _manoeuvres: &[auv_cosim_core::manoeuvre::ManoeuvreSpec],
    rrd: Option<&std::path::Path>,
) -> Result<Option<Box<dyn Sink>>, Refused> {
    match rrd {
        None => Ok(None),
        Some(p) => Err(Refused::Feature(format!(
            "rrd={}: this auv_cosim was built without the Rerun SDK; reinstall it with \
             MATURIN_PEP517_ARGS=\"--features rerun\" pip install ./harness/python, or write \
             the recording with `auv-cosim run SCENARIO --rrd FILE`",
            p.display()
        ))),
    }
}

/// A Python start value as a scenario value (bool before int: Python's bool is an int; a
/// list or tuple for an FMI 3.0 array).
fn start_value(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Value> {
    if let Ok(b) = v.extract::<bool>() {
        return Ok(Value::Bool(b));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(Value::Str(s.to_str()?.to_string()));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items = v.try_iter()?.map(|x| start_value(name, &x?));
        return Ok(Value::Array(items.collect::<PyResult<_>>()?));
    }
    if let Ok(i) = v.extract::<i64>() {
        return Ok(Value::Int(i));
    }
    if let Ok(x) = v.extract::<f64>() {
        return Ok(Value::Float(x));
    }
    Err(PyTypeError::new_err(format!(
        "start value '{name}': expected a bool, int, float, str or a list of them, got {}",
        v.get_type().name()?
    )))
}

/// `{"instance.variable": value}` as scenario values, in the dict's order.
fn start_values_of(d: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, Value)>> {
    let mut values = Vec::new();
    for (k, v) in d.into_iter().flat_map(|d| d.iter()) {
        let name: String = k.extract()?;
        let value = start_value(&name, &v)?;
        values.push((name, value));
    }
    Ok(values)
}

/// The figures as dicts, the `[[metrics]]` then the `[[manoeuvre]]` tables, in the file's order.
/// A step response: `kind` "step", `signal`, `step_time`, `rise`, `settling`, `overshoot` [%],
/// `initial`, `final` (None where the level was never reached; all None when the signal never
/// stepped). A manoeuvre: `kind` ("turning_circle", "zigzag"), `name`, `execute_time` and its
/// figures by name (`auv_cosim_core::manoeuvre::figures`; None where not reached, all None without
/// an execute).
fn metrics_list<'py>(py: Python<'py>, o: &Outcome) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for f in &o.metrics {
        let d = PyDict::new(py);
        d.set_item("kind", "step")?;
        d.set_item("signal", &f.signal)?;
        d.set_item("step_time", f.step_time)?;
        let s = f.step.as_ref();
        d.set_item("rise", s.and_then(|s| s.rise_time))?;
        d.set_item("settling", s.and_then(|s| s.settling_time))?;
        d.set_item("overshoot", s.map(|s| s.overshoot_percent))?;
        d.set_item("initial", s.map(|s| s.initial))?;
        d.set_item("final", s.map(|s| s.final_value))?;
        list.append(d)?;
    }
    for (name, kind, found) in &o.manoeuvres {
        let d = PyDict::new(py);
        d.set_item("kind", kind.name())?;
        d.set_item("name", name)?;
        d.set_item("execute_time", found.as_ref().map(Found::execute_time))?;
        let values = found.as_ref().map(|f| f.figures().values);
        for (k, (figure, _)) in kind.figures().iter().enumerate() {
            d.set_item(*figure, values.as_ref().and_then(|v| v[k]))?;
        }
        list.append(d)?;
    }
    Ok(list)
}

/// `_native.run(scenario, start_values, stop_time, output_interval, rrd, csv, realtime)` ->
/// `(columns, values[columns, rows], metrics, failure, terminated, stats)`: `failure` is the
/// CLI's text of the error that ended the run after its master was built (the rows are those
/// before it), `terminated` `(instance, time, message)` when an FMU ended the simulation
/// itself, `stats` the statistics as the JSON of `auv-cosim run --stats`.
#[pyfunction]
#[pyo3(signature = (scenario, start_values=None, stop_time=None, output_interval=None, rrd=None, csv=None, realtime=None, isolate=false, call_timeout=None))]
#[allow(clippy::too_many_arguments)]
fn run<'py>(
    py: Python<'py>,
    scenario: PathBuf,
    start_values: Option<&Bound<'py, PyDict>>,
    stop_time: Option<f64>,
    output_interval: Option<f64>,
    rrd: Option<PathBuf>,
    csv: Option<PathBuf>,
    realtime: Option<f64>,
    isolate: bool,
    call_timeout: Option<f64>,
) -> PyResult<Bound<'py, pyo3::types::PyTuple>> {
    let realtime = realtime
        .map(|f| pace::check_factor(f, "realtime"))
        .transpose()
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let req = Request {
        scenario,
        start_values: start_values_of(start_values)?,
        stop_time,
        output_interval,
        csv,
        rrd,
        realtime,
        isolation: Isolation {
            isolate,
            call_timeout,
        },
    };
    let outcome = py.detach(move || simulate(req))?;
    outcome_tuple(py, outcome)
}

/// `(columns, values[columns, rows], metrics, failure, terminated, stats)`, what `run` and
/// `Session.result` hand to the Python half.
fn outcome_tuple(py: Python<'_>, o: Outcome) -> PyResult<Bound<'_, PyTuple>> {
    let width = o.columns.len();
    let height = o.rows.len() / width;
    let mut by_column = vec![0.0; o.rows.len()];
    for (r, row) in o.rows.chunks_exact(width).enumerate() {
        for (c, &x) in row.iter().enumerate() {
            by_column[c * height + r] = x;
        }
    }
    let array = PyArray1::from_vec(py, by_column).reshape([width, height])?;
    let metrics = metrics_list(py, &o)?;
    (o.columns, array, metrics, o.failure, o.terminated, o.stats).into_pyobject(py)
}

/// A campaign shipped to a Dask worker: the client's scenario text (parsed under the client's
/// path, which names it in messages and is never opened) and the local archive each instance
/// runs.
struct Shipped {
    source: String,
    archives: HashMap<String, PathBuf>,
}

/// A campaign with the caller's overrides, from the scenario file or as `shipped`: a bad
/// `[sweep]` table is a ScenarioError, an FMU that fails while the nominal master is built a
/// SimulationError.
fn campaign(
    scenario: &Path,
    samples: Option<u64>,
    seed: Option<u64>,
    shipped: Option<Shipped>,
    isolation: Isolation,
) -> Result<Campaign, Refused> {
    let options = isolation.options(RunOptions::default());
    let mut c = match shipped {
        None => {
            Scenario::load(scenario).and_then(|sc| Campaign::of_with(sc, &project_fmu, options))
        }
        Some(Shipped { source, archives }) => {
            let mut sc =
                Scenario::parse(scenario, source).map_err(|e| Refused::Scenario(e.to_string()))?;
            for (name, archive) in &archives {
                if !sc.use_archive(name, archive) {
                    return Err(Refused::Scenario(format!(
                        "{}: no instance '{name}' to run on {}",
                        scenario.display(),
                        archive.display()
                    )));
                }
            }
            Campaign::of_with(sc, &project_fmu, options)
        }
    }
    .map_err(refused)?;
    if let Some(n) = samples {
        c = c.with_samples(n);
    }
    if let Some(s) = seed {
        c = c.with_seed(s);
    }
    Ok(c)
}

/// `_native.campaign_size(scenario, samples, seed)` -> `(columns, samples)`: the table's columns and
/// how many samples the campaign has, for splitting it into batches.
#[pyfunction]
#[pyo3(signature = (scenario, samples=None, seed=None))]
fn campaign_size(
    py: Python<'_>,
    scenario: PathBuf,
    samples: Option<u64>,
    seed: Option<u64>,
) -> PyResult<(Vec<String>, u64)> {
    let c = py.detach(move || campaign(&scenario, samples, seed, None, Isolation::default()))?;
    Ok((c.columns(), c.samples()))
}

/// `_native.campaign_archives(scenario)` -> `(source, [(instance, archive)])`: the scenario's
/// text and the archive each instance runs here (its `.fmu` path, or the project FMU as
/// resolved here), what a client ships to its Dask workers.
#[pyfunction]
fn campaign_archives(
    py: Python<'_>,
    scenario: PathBuf,
) -> PyResult<(String, Vec<(String, PathBuf)>)> {
    py.detach(move || {
        let source = std::fs::read_to_string(&scenario).map_err(|e| {
            PyOSError::new_err(format!("cannot read scenario {}: {e}", scenario.display()))
        })?;
        let sc = Scenario::parse(&scenario, source.clone())
            .map_err(|e| ScenarioError::new_err(e.to_string()))?;
        let mut archives = Vec::new();
        for (name, spec) in &sc.instances {
            let archive = sc
                .archive(spec, &project_fmu)
                .map_err(|e| ScenarioError::new_err(sc.error(spec.fmu.span(), e).to_string()))?;
            archives.push((name.get_ref().clone(), archive));
        }
        Ok((source, archives))
    })
}

/// How far a local sweep is: written by its threads, read by the calling thread to report
/// progress.
struct Tally {
    /// Samples in the range, once the campaign is loaded (`u64::MAX` before).
    total: AtomicU64,
    /// Samples finished.
    done: AtomicU64,
}

/// `_native.sweep(scenario, start, stop, samples, seed, threads, progress)` -> `(columns,
/// sample, values[varied + outputs, rows], status, end_time)` for samples `start..stop`
/// (default: all) on `threads` threads (default: every core), with the GIL released: the rows
/// of `auv-cosim sweep`, in sample order. `progress(done, total)` is called on this thread once
/// the campaign is loaded and whenever more samples have finished. An exception (Ctrl-C's
/// KeyboardInterrupt, or one `progress` raised) stops the campaign once each thread has
/// finished its dive, and is raised with the finished rows, that same tuple, as `_partial`.
#[pyfunction]
#[pyo3(signature = (scenario, start=None, stop=None, samples=None, seed=None, threads=None, progress=None, source=None, archives=None, isolate=false, call_timeout=None))]
#[allow(clippy::too_many_arguments)]
fn sweep<'py>(
    py: Python<'py>,
    scenario: PathBuf,
    start: Option<u64>,
    stop: Option<u64>,
    samples: Option<u64>,
    seed: Option<u64>,
    threads: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
    source: Option<String>,
    archives: Option<HashMap<String, PathBuf>>,
    isolate: bool,
    call_timeout: Option<f64>,
) -> PyResult<Bound<'py, pyo3::types::PyTuple>> {
    let isolation = Isolation {
        isolate,
        call_timeout,
    };
    let shipped = source.map(|source| Shipped {
        source,
        archives: archives.unwrap_or_default(),
    });
    let threads = match threads {
        Some(0) => return Err(PyValueError::new_err("threads must be at least 1")),
        Some(k) => k,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let cancel = AtomicBool::new(false);
    let tally = Tally {
        total: AtomicU64::new(u64::MAX),
        done: AtomicU64::new(0),
    };
    let job = || {
        let c = campaign(&scenario, samples, seed, shipped, isolation)?;
        let range = start.unwrap_or(0)..stop.unwrap_or(c.samples());
        tally
            .total
            .store(range.end.saturating_sub(range.start), Ordering::Relaxed);
        let cancelled = || cancel.load(Ordering::Relaxed);
        let finished = |n: u64| {
            tally.done.fetch_max(n, Ordering::Relaxed);
        };
        let rows = c
            .run_traced(range, threads, &finished, &cancelled, false)
            .map_err(refused)?;
        Ok::<_, Refused>((c.columns(), rows))
    };
    let mut reported = None;
    let mut report = || -> PyResult<()> {
        let (Some(callback), total) = (&progress, tally.total.load(Ordering::Relaxed)) else {
            return Ok(());
        };
        let done = tally.done.load(Ordering::Relaxed);
        if total == u64::MAX || reported == Some(done) {
            return Ok(());
        }
        reported = Some(done);
        callback.call1((done, total)).map(drop)
    };
    let ((columns, rows), raised) = until_done_or_interrupted(py, job, &cancel, &mut report)?;
    let width = columns.len() - FIXED_COLUMNS.len();
    let mut values = vec![0.0; width * rows.len()];
    for (r, (row, _)) in rows.iter().enumerate() {
        for (c, &x) in row.values.iter().enumerate() {
            values[c * rows.len() + r] = x;
        }
    }
    let values = PyArray1::from_vec(py, values).reshape([width, rows.len()])?;
    let sample: Vec<i64> = rows.iter().map(|(r, _)| r.sample as i64).collect();
    let status: Vec<&str> = rows.iter().map(|(r, _)| r.status.as_str()).collect();
    let end_time: Vec<f64> = rows.iter().map(|(r, _)| r.end_time).collect();
    let table = (
        columns,
        PyArray1::from_vec(py, sample),
        values,
        status,
        PyArray1::from_vec(py, end_time),
    )
        .into_pyobject(py)?;
    match raised {
        None => Ok(table),
        Some(e) => {
            e.value(py).setattr("_partial", table)?;
            Err(e)
        }
    }
}

/// Run `job` on a thread of its own with the GIL released, while this (the calling) thread
/// calls `report` and checks for Ctrl-C every [`SIGNAL_CHECK_INTERVAL`], and calls `report`
/// once more when `job` is done. When either raises, it sets `cancel`, which `job` must heed
/// (a campaign starts no further sample; each thread finishes its dive), and waits for `job`
/// to end: no thread is left running. Returns what `job` returned with the exception raised
/// on the way, if any; a `job` that failed after an exception gives that exception.
fn until_done_or_interrupted<T: Send>(
    py: Python<'_>,
    job: impl FnOnce() -> Result<T, Refused> + Send,
    cancel: &AtomicBool,
    report: &mut dyn FnMut() -> PyResult<()>,
) -> PyResult<(T, Option<PyErr>)> {
    let mut raised = None;
    let outcome = std::thread::scope(|s| {
        let (done, mut outcome) = mpsc::channel();
        let worker = s.spawn(move || done.send(job()));
        loop {
            // The receiver goes into the GIL-free closure and comes back (it is not Sync).
            let (received, back) = py.detach(move || {
                let received = outcome.recv_timeout(SIGNAL_CHECK_INTERVAL);
                (received, outcome)
            });
            outcome = back;
            match received {
                Ok(outcome) => return outcome,
                // The sender is only dropped unsent when `job` panicked: pass the panic on.
                Err(RecvTimeoutError::Disconnected) => match worker.join() {
                    Err(panic) => std::panic::resume_unwind(panic),
                    Ok(_) => unreachable!("a finished job has sent its outcome"),
                },
                Err(RecvTimeoutError::Timeout) if raised.is_none() => {
                    if let Err(e) = report().and_then(|()| py.check_signals()) {
                        cancel.store(true, Ordering::Relaxed);
                        raised = Some(e);
                    }
                }
                Err(RecvTimeoutError::Timeout) => {}
            }
        }
    });
    match (outcome, raised) {
        (Err(_), Some(e)) => Err(e),
        (Err(refused), None) => Err(refused.into()),
        (Ok(t), Some(e)) => Ok((t, Some(e))),
        (Ok(t), None) => Ok((t, report().err())),
    }
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(campaign_size, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(campaign_archives, m)?)?;
    m.add_function(wrap_pyfunction!(use_packaged, m)?)?;
    m.add_function(wrap_pyfunction!(fmu_path, m)?)?;
    m.add_function(wrap_pyfunction!(clone_scenarios, m)?)?;
    m.add_class::<session::Session>()?;
    m.add_class::<session::Saved>()?;
    m.add("ScenarioError", py.get_type::<ScenarioError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add("HAS_RERUN", cfg!(feature = "rerun"))?;
    m.add("VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
