//! `_native.Session`: a scenario's run driven from Python a step at a time, on the master's
//! steppable loop ([`Master::advance_to`]) with the sinks `run` has (the rows for the
//! `Result`, the metrics, the manoeuvres), so a session advanced to the stop time hands out
//! the same rows as `run`. Between steps it sets inputs and tunable parameters by name and
//! saves or restores the whole run ([`Master::save`], [`Master::restore`]). Stepping
//! releases the GIL and takes it back every [`SIGNAL_CHECK_ROWS`] base steps to let Python
//! see Ctrl-C; the KeyboardInterrupt leaves the session at the base step it had reached,
//! usable.

use super::{
    column_names, load, outcome, outcome_tuple, project_fmu, refused, start_value, start_values_of,
    Collect, Refused, SimulationError, SIGNAL_CHECK_ROWS,
};
use auv_cosim_core::errors::error_text;
use auv_cosim_core::manoeuvre::ManoeuvreCollector;
use auv_cosim_core::master::{
    Cursor, Layout, Master, RunError, RunOptions, Settable, Sink, Snapshot, DEFAULT_MAX_STEPS,
};
use auv_cosim_core::metrics::MetricsCollector;
use pyo3::exceptions::{PyKeyError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard, TryLockError};

/// Numbers the sessions of the process, so a saved state is restored only where it was made.
static SESSIONS: AtomicU64 = AtomicU64::new(0);

/// A session's run: the master, where it stands, its sinks.
struct Live {
    master: Master,
    cursor: Cursor,
    collect: Collect,
    metrics: MetricsCollector,
    manoeuvres: ManoeuvreCollector,
    layout: Layout,
    /// The variables set so far, resolved once.
    settable: HashMap<String, Settable>,
    /// The columns read so far, by name.
    columns: HashMap<String, usize>,
    /// What `control` sets and reads, resolved once by `bind`.
    bound: Option<Binding>,
    /// The error that ended the run, as the CLI prints it.
    failure: Option<String>,
    /// An SSP scenario's unpacked directory, kept while the run lives.
    _extracted: Option<tempfile::TempDir>,
}

impl Live {
    /// Build the run of `scenario` and hand out its first row; no Python object is touched.
    fn start(
        scenario: PathBuf,
        start_values: Vec<(String, auv_cosim_core::scenario::Value)>,
        stop_time: Option<f64>,
        isolation: crate::Isolation,
    ) -> Result<Self, Refused> {
        let (sc, extracted) = load(&scenario, start_values)?;
        let options = isolation.options(RunOptions {
            stop: stop_time,
            max_steps: DEFAULT_MAX_STEPS,
            ..RunOptions::default()
        });
        let master = Master::from_scenario_with(&sc, &project_fmu, &options).map_err(refused)?;
        let layout = master.layout().clone();
        // Checked as for every run, though a session writes no recording.
        auv_cosim_core::plots::resolve(&sc, &layout)
            .map_err(|e| Refused::Scenario(e.to_string()))?;
        let mut collect = Collect::default();
        let mut metrics = MetricsCollector::new(&sc.metrics, &layout);
        let mut manoeuvres = ManoeuvreCollector::new(&sc.manoeuvres, &layout);
        let cursor = {
            let sinks: [&mut dyn Sink; 3] = [&mut collect, &mut metrics, &mut manoeuvres];
            master.cursor(&sinks, true)
        };
        let mut live = Self {
            master,
            cursor,
            collect,
            metrics,
            manoeuvres,
            layout,
            settable: HashMap::new(),
            columns: HashMap::new(),
            bound: None,
            failure: None,
            _extracted: extracted,
        };
        live.advance(0).map_err(|e| Refused::Fmi(error_text(&e)))?;
        Ok(live)
    }

    /// The column of a recorded variable or probe, or the KeyError naming it.
    fn column(&mut self, name: &str) -> PyResult<usize> {
        if let Some(&c) = self.columns.get(name) {
            return Ok(c);
        }
        let c = self.layout.column(name).ok_or_else(|| {
            PyKeyError::new_err(format!(
                "'{name}' is neither a recorded variable nor a probe of this session \
                 (columns: {})",
                column_names(&self.layout)[1..].join(", ")
            ))
        })?;
        self.columns.insert(name.to_string(), c);
        Ok(c)
    }

    /// `name` as a variable to set, resolved on first use (ValueError naming what is wrong).
    fn settable(&mut self, name: &str) -> PyResult<Settable> {
        if let Some(s) = self.settable.get(name) {
            return Ok(s.clone());
        }
        let s = self
            .master
            .settable(name)
            .map_err(|e| PyValueError::new_err(format!("{e:#}")))?;
        self.settable.insert(name.to_string(), s.clone());
        Ok(s)
    }

    /// Set `var` to `value`: a ValueError for a value the variable does not take, a
    /// SimulationError when the FMU refuses it.
    fn set(&mut self, var: &Settable, value: &auv_cosim_core::scenario::Value) -> PyResult<()> {
        self.master.set(&self.cursor, var, value).map_err(|e| {
            if e.chain()
                .any(|c| c.is::<auv_cosim_core::master::FailedCall>())
            {
                failed(&e)
            } else {
                PyValueError::new_err(format!("{e:#}"))
            }
        })
    }

    /// Advance to the first communication point at or after `t` [s], releasing the GIL while
    /// stepping and taking it back every [`SIGNAL_CHECK_ROWS`] base steps for Ctrl-C.
    fn advance_to(&mut self, py: Python<'_>, t: f64) -> PyResult<()> {
        let now = self.cursor.time();
        if t.is_nan() {
            return Err(PyValueError::new_err("advance_to: t is NaN"));
        }
        if t < now - 1e-9 * self.layout.step {
            return Err(PyValueError::new_err(format!(
                "advance_to({t}): time goes forward only, and the session is at t = {now} s \
                 (restore a saved state to go back)"
            )));
        }
        let Some(target) = self.master.base_step_at(t) else {
            return Err(PyValueError::new_err(format!(
                "advance_to({t}): after the stop time {} s",
                self.master.stop_time()
            )));
        };
        loop {
            let at = self.cursor.base_step().unwrap_or(0);
            if at >= target || self.cursor.ended() {
                return Ok(());
            }
            let next = target.min(at + SIGNAL_CHECK_ROWS);
            py.detach(|| self.advance(next)).map_err(|e| failed(&e))?;
            py.check_signals()?;
        }
    }

    /// [`Session::control`] with `bound` taken out of the session while it runs.
    fn control(
        &mut self,
        py: Python<'_>,
        bound: &Binding,
        values: &[f64],
        t: f64,
    ) -> PyResult<(Vec<f64>, bool, f64)> {
        if values.len() != bound.actions.len() {
            return Err(PyValueError::new_err(format!(
                "control: {} values for {} bound actions",
                values.len(),
                bound.actions.len()
            )));
        }
        for (var, &v) in bound.actions.iter().zip(values) {
            self.set(var, &auv_cosim_core::scenario::Value::Float(v))?;
        }
        self.advance_to(py, t)?;
        let row = self.cursor.values();
        let observed = bound.observations.iter().map(|&c| row[c]).collect();
        Ok((observed, self.cursor.ended(), self.cursor.time()))
    }

    /// Move on to base step `n` (the master's error, kept for `result`).
    fn advance(&mut self, n: u64) -> anyhow::Result<()> {
        let Live {
            master,
            cursor,
            collect,
            metrics,
            manoeuvres,
            ..
        } = self;
        let mut sinks: [&mut dyn Sink; 3] = [collect, metrics, manoeuvres];
        let r = master.advance_to(cursor, &mut sinks, n, &mut |_| {});
        if let Err(e) = &r {
            self.failure.get_or_insert_with(|| error_text(e));
        }
        r
    }
}

/// The inputs `control` sets and the columns it reads, in the order `bind` got them.
struct Binding {
    actions: Vec<Settable>,
    observations: Vec<usize>,
}

/// A state of a session (`Session.save`): every instance's FMU state and the master's.
#[pyclass(module = "auv_cosim._native", frozen)]
pub struct Saved {
    session: u64,
    snapshot: Snapshot,
    /// How much each sink held.
    rows: usize,
    metric_rows: usize,
    manoeuvre_rows: usize,
}

#[pymethods]
impl Saved {
    /// The session's time when it was saved [s].
    #[getter]
    fn time(&self) -> f64 {
        self.snapshot.time()
    }
}

/// `_native.Session(scenario, start_values=None, stop_time=None)`: see `auv_cosim.Session`.
#[pyclass(module = "auv_cosim._native")]
pub struct Session {
    id: u64,
    /// `None` once closed.
    live: Mutex<Option<Live>>,
}

impl Session {
    /// The run, or a RuntimeError when another thread is using the session (waiting for it
    /// with the GIL held would deadlock: that thread takes the GIL back between steps).
    fn lock(&self) -> PyResult<MutexGuard<'_, Option<Live>>> {
        self.live.try_lock().map_err(|e| match e {
            TryLockError::WouldBlock => {
                PyRuntimeError::new_err("the session is in use by another thread")
            }
            TryLockError::Poisoned(_) => {
                PyRuntimeError::new_err("the session failed in another thread")
            }
        })
    }
}

/// A SimulationError with the CLI's text of `e`.
fn failed(e: &anyhow::Error) -> PyErr {
    SimulationError::new_err(error_text(e))
}

impl Session {
    /// `f` on the open run; a closed session is a RuntimeError.
    fn with<T>(&self, f: impl FnOnce(&mut Live) -> PyResult<T>) -> PyResult<T> {
        let mut guard = self.lock()?;
        match guard.as_mut() {
            Some(live) => f(live),
            None => Err(PyRuntimeError::new_err("the session is closed")),
        }
    }
}

#[pymethods]
impl Session {
    #[new]
    #[pyo3(signature = (scenario, start_values=None, stop_time=None, isolate=false, call_timeout=None))]
    fn new(
        py: Python<'_>,
        scenario: PathBuf,
        start_values: Option<&Bound<'_, PyDict>>,
        stop_time: Option<f64>,
        isolate: bool,
        call_timeout: Option<f64>,
    ) -> PyResult<Self> {
        let values = start_values_of(start_values)?;
        let isolation = crate::Isolation {
            isolate,
            call_timeout,
        };
        let live = py.detach(move || Live::start(scenario, values, stop_time, isolation))?;
        Ok(Self {
            id: SESSIONS.fetch_add(1, Ordering::Relaxed),
            live: Mutex::new(Some(live)),
        })
    }

    /// The time of the last communication point [s].
    #[getter]
    fn time(&self) -> PyResult<f64> {
        self.with(|l| Ok(l.cursor.time()))
    }

    /// The stop time [s]: no session goes beyond it.
    #[getter]
    fn stop_time(&self) -> PyResult<f64> {
        self.with(|l| Ok(l.master.stop_time()))
    }

    /// The base step [s].
    #[getter]
    fn step(&self) -> PyResult<f64> {
        self.with(|l| Ok(l.layout.step))
    }

    /// Has the run reached its end (the stop time, or an FMU ended the simulation)?
    #[getter]
    fn ended(&self) -> PyResult<bool> {
        self.with(|l| Ok(l.cursor.ended()))
    }

    /// The names `get` takes, in the order of a `Result`'s columns (without `time`).
    #[getter]
    fn columns(&self) -> PyResult<Vec<String>> {
        self.with(|l| Ok(column_names(&l.layout).split_off(1)))
    }

    /// Advance to the first communication point at or after `t` [s].
    fn advance_to(&self, py: Python<'_>, t: f64) -> PyResult<()> {
        self.with(|l| l.advance_to(py, t))
    }

    /// Advance by `dt` [s] (to the first communication point at or after `time + dt`).
    fn advance(&self, py: Python<'_>, dt: f64) -> PyResult<()> {
        if !(dt >= 0.0 && dt.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "advance({dt}): dt must be a finite number of seconds, at least 0"
            )));
        }
        let now = self.time()?;
        self.advance_to(py, now + dt)
    }

    /// The value of a recorded variable (`instance.variable`) or a probe at the last
    /// communication point (Integer and Boolean as float); for a list of names, their values.
    fn get<'py>(&self, py: Python<'py>, name: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.with(|l| {
            if let Ok(name) = name.cast::<PyString>() {
                let c = l.column(name.to_str()?)?;
                return Ok(l.cursor.values()[c].into_pyobject(py)?.into_any());
            }
            let mut values = Vec::new();
            for n in name.try_iter()? {
                let n = n?;
                let c = l.column(n.cast::<PyString>()?.to_str()?)?;
                values.push(l.cursor.values()[c]);
            }
            Ok(values.into_pyobject(py)?.into_any())
        })
    }

    /// Set an input that no connection drives, or a tunable parameter, for the next steps.
    fn set(&self, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let value = start_value(name, value)?;
        self.with(|l| {
            let var = l.settable(name)?;
            l.set(&var, &value)
        })
    }

    /// Resolve, once, the variables `control` sets (`actions`, as `set` takes them) and the
    /// ones it reads (`observations`, as `get` takes them); errors name the first bad one.
    fn bind(&self, actions: Vec<String>, observations: Vec<String>) -> PyResult<()> {
        self.with(|l| {
            let actions = actions
                .iter()
                .map(|a| l.settable(a))
                .collect::<PyResult<_>>()?;
            let observations = observations
                .iter()
                .map(|o| l.column(o))
                .collect::<PyResult<_>>()?;
            l.bound = Some(Binding {
                actions,
                observations,
            });
            Ok(())
        })
    }

    /// One control step in one call, for an environment's loop: set the bound actions to
    /// `values` (as `set` does each), advance to `t` (as `advance_to`) and return the bound
    /// observations, whether the run has ended, and the time.
    fn control(&self, py: Python<'_>, values: Vec<f64>, t: f64) -> PyResult<(Vec<f64>, bool, f64)> {
        self.with(|l| {
            let bound = l.bound.take().ok_or_else(|| {
                PyRuntimeError::new_err("control: nothing bound (call bind first)")
            })?;
            let r = l.control(py, &bound, &values, t);
            l.bound = Some(bound);
            r
        })
    }

    /// Every instance's FMU state and the master's, to `restore` later.
    fn save(&self, py: Python<'_>) -> PyResult<Saved> {
        let id = self.id;
        self.with(|l| {
            let snapshot = py
                .detach(|| l.master.save(&l.cursor))
                .map_err(|e| failed(&e))?;
            Ok(Saved {
                session: id,
                snapshot,
                rows: l.collect.rows.len(),
                metric_rows: l.metrics.rows(),
                manoeuvre_rows: l.manoeuvres.rows(),
            })
        })
    }

    /// Put the run back where `saved` was made (by this session).
    fn restore(&self, py: Python<'_>, saved: &Saved) -> PyResult<()> {
        if saved.session != self.id {
            return Err(PyValueError::new_err(
                "restore: this state was saved by another session",
            ));
        }
        self.with(|l| {
            py.detach(|| l.master.restore(&mut l.cursor, &saved.snapshot))
                .map_err(|e| failed(&e))?;
            l.collect.rows.truncate(saved.rows);
            l.metrics.rewind(saved.metric_rows);
            l.manoeuvres.rewind(saved.manoeuvre_rows);
            l.failure = None;
            Ok(())
        })
    }

    /// The rows so far, as `run` returns them: `(columns, values, metrics, failure,
    /// terminated, stats)`.
    fn result<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let o = self.with(|l| {
            let stats = l.cursor.stats();
            let result = match &l.failure {
                None => Ok(stats),
                Some(text) => Err(RunError {
                    stats,
                    error: anyhow::anyhow!(text.clone()),
                }),
            };
            let rows = l.collect.rows.clone();
            Ok(outcome(&l.layout, rows, &l.metrics, &l.manoeuvres, result))
        })?;
        outcome_tuple(py, o)
    }

    /// Terminate every instance and free them; closing twice does nothing.
    fn close(&self, py: Python<'_>) -> PyResult<()> {
        let live = self.lock()?.take();
        let Some(mut l) = live else {
            return Ok(());
        };
        let outcome = match l.failure.take() {
            None => Ok(()),
            Some(text) => Err(anyhow::anyhow!(text)),
        };
        let failed_before = outcome.is_err();
        let ended = py.detach(move || {
            let mut sinks: [&mut dyn Sink; 3] = [&mut l.collect, &mut l.metrics, &mut l.manoeuvres];
            l.master.end(l.cursor, &mut sinks, outcome)
        });
        match ended {
            Err(e) if !failed_before => Err(failed(&e.error)),
            _ => Ok(()),
        }
    }
}
