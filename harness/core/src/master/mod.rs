//! The co-simulation master: a typed pipeline from a scenario to a run.
//!
//! 1. **Front end** ([`plan`]): a [`Scenario`] (parsed by [`crate::scenario`]) is checked
//!    against the FMUs' model descriptions and becomes a [`plan::Plan`]: instances with their
//!    parameter settings and recorded variables, `Connection { from: VarId, to: VarId }`,
//!    events on the base-step grid, probes. Every error names the file, line and item.
//! 2. **Wiring** ([`wiring`]): the evaluation order of the connected variables, at run time
//!    and during initialization, or the algebraic loop that prevents one.
//! 3. **Build** (`build`): instantiate the FMUs, set parameters, allocate the value store and
//!    compile the order into batched get/set operations (`transfer`).
//! 4. **Run** (`run`): initialize (exchanging connected values in Initialization Mode), step,
//!    and hand every communication point to the [`Sink`]s. The loop is steppable: a
//!    [`Cursor`] advanced to the last base step is a run (or one base step at a time, with
//!    the same calls), and [`timing`] measures it per instance. Between base steps a caller
//!    may set inputs and tunable parameters by name and save or restore the whole run
//!    (`steer`).
//!
//! **Time.** A fixed base step `h`; base step `n` is at `t0 + n·h` (never a running sum, so the
//! FMUs see exactly the communication points they expect). Instance `i` has an integer
//! decimation `kᵢ`: it steps at every base step with `n % kᵢ == 0`, from `t0 + n·h` by `kᵢ·h`.
//! Between its communication points its outputs are held and its inputs are not touched, so a
//! 5 Hz autopilot and a 100 Hz plant exchange zero-order-held values. When `stop_time` is not
//! on the grid, one last shorter step ends every instance exactly at `stop_time` (allowed only
//! when every FMU can handle a variable communication step size).
//!
//! **Statuses.** Warning is logged and the run goes on; Discard, Error and Fatal end the run
//! with an error naming the instance, the call and the simulated time. An FMU that ends the
//! simulation itself (a step outcome of the importer: FMI 2.0's Discard with fmi2Terminated,
//! FMI 3.0's `terminateSimulation`) ends the run normally after that step: one last row at its
//! last successful time, then fmi2Terminate on every instance, and [`RunStats::terminated`]
//! says who and when. Every row produced
//! before the failure has already been handed to the sinks, and [`Master::run`] calls
//! [`Sink::finish`] on every path, so recordings stay valid up to the failure.

mod build;
pub mod pace;
pub mod plan;
mod reuse;
mod run;
mod steer;
pub mod timing;
mod transfer;
pub mod wiring;

use crate::importer::Fmu;
use crate::model_description::{Causality, ModelDescription, VarType};
use crate::scenario::Scenario;
use anyhow::{bail, Result};
use plan::{Grid, Plan};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use wiring::Wiring;

pub use run::{AlreadyFailed, Cursor};
pub use steer::{Settable, Snapshot};
pub use timing::{InstanceTiming, Report, Timing};

/// The default bound on the number of base steps of a run (10^8): above it a run needs an
/// explicit [`RunOptions::max_steps`], so that a typo in `step` does not fill the disk.
pub const DEFAULT_MAX_STEPS: u64 = 100_000_000;

/// What the command line may change about a run.
#[derive(Debug, Clone, Copy)]
pub struct RunOptions {
    /// Overrides the scenario's (or the DefaultExperiment's) stop time.
    pub stop: Option<f64>,
    /// The largest number of base steps accepted (default [`DEFAULT_MAX_STEPS`]).
    pub max_steps: u64,
    /// Overrides the scenario's output interval \[s\] (`--output-interval`).
    pub output_interval: Option<f64>,
    /// Run every instance in a child process of its own (`--isolate`), as the scenario's
    /// `isolate = true` does for one.
    pub isolate: bool,
    /// Overrides the wall-clock limit of each call of an isolated instance \[s\].
    pub call_timeout: Option<f64>,
    /// One more place to look for the `auv-fmu-host` program (the Python package's FMUs).
    pub host_dir: Option<&'static Path>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            stop: None,
            max_steps: DEFAULT_MAX_STEPS,
            output_interval: None,
            isolate: false,
            call_timeout: None,
            host_dir: None,
        }
    }
}

/// One recorded variable.
#[derive(Debug, Clone)]
pub struct Channel {
    /// Index into [`Layout::instances`].
    pub instance: usize,
    pub variable: String,
    pub causality: Causality,
    pub var_type: VarType,
    pub unit: Option<String>,
    pub description: Option<String>,
}

/// Static description of an instance for the sinks.
#[derive(Debug, Clone)]
pub struct InstanceInfo {
    pub name: String,
    pub decimation: u64,
    pub model_identifier: String,
    /// Names of every variable the FMU declares as output (for pose detection etc.).
    pub outputs: Vec<String>,
}

/// What the sinks will receive: the channels, then the probes, in this order in every row.
#[derive(Debug, Clone)]
pub struct Layout {
    pub instances: Vec<InstanceInfo>,
    pub channels: Vec<Channel>,
    pub probes: Vec<String>,
    pub start_time: f64,
    pub step: f64,
    /// Index of the last base step.
    pub steps: u64,
    /// The sinks that write rows (the CSV, the recording, a result table) get base steps
    /// `n` with `n % k == 0` and the last one; `None`: every base step (`k = 1`), the default
    /// thinning of an ensemble recording for a campaign.
    pub output_every: Option<u64>,
}

impl Layout {
    /// `instance.variable` of channel `c`.
    pub fn channel_name(&self, c: usize) -> String {
        let ch = &self.channels[c];
        format!("{}.{}", self.instances[ch.instance].name, ch.variable)
    }

    /// Column index (channels then probes) of `name` (`inst.var` or a probe name).
    pub fn column(&self, name: &str) -> Option<usize> {
        (0..self.channels.len())
            .find(|&c| self.channel_name(c) == name)
            .or_else(|| {
                self.probes
                    .iter()
                    .position(|p| p == name)
                    .map(|p| p + self.channels.len())
            })
    }
}

/// One communication point's values.
pub struct Row<'a> {
    pub n: u64,
    pub time: f64,
    /// Channel values then probe values (Integer/Boolean as f64).
    pub values: &'a [f64],
    /// Per instance: has it had a communication point since the previous row this sink got,
    /// this base step included (fresh values)? For a sink of every base step: is this base
    /// step one of its communication points?
    pub fresh: &'a [bool],
    /// The run's timing so far, when it is timed (cumulative; its `wall` is not kept up to
    /// date in every row).
    pub timing: Option<&'a Timing>,
}

/// Which columns of [`Row::values`] a sink reads.
#[derive(Debug, Clone, PartialEq)]
pub enum Columns {
    All,
    /// These column indices (channels then probes, as in [`Layout`]); may be empty.
    Only(Vec<usize>),
}

/// A consumer of rows: the Rerun recording, the CSV file, the metrics collector.
pub trait Sink {
    /// The columns this sink reads. The master gets from the FMUs only the values some sink
    /// of the run needs (a `get` per recorded variable and step is most of the master's cost
    /// when nothing is written), and hands out NaN in the columns no sink asked for.
    fn columns(&self) -> Columns {
        Columns::All
    }
    /// Whether the sink gets every base step (statistics, metrics, signal checks) rather than
    /// the output rows only (files and result tables: every [`Layout::output_every`]-th
    /// base step and the last).
    fn every_base_step(&self) -> bool {
        false
    }
    fn row(&mut self, row: &Row) -> Result<()>;
    /// Called once at the end, after success and after failure alike.
    fn finish(&mut self) -> Result<()>;
}

/// What a run did, for the summary line.
#[derive(Debug, Clone)]
pub struct RunStats {
    pub base_steps: u64,
    pub fmu_steps: u64,
    pub end_time: f64,
    /// Set when an FMU ended the simulation before the stop time.
    pub terminated: Option<Termination>,
    /// Per-instance wall-clock figures, when the run was timed ([`Master::run_with`]).
    pub timing: Option<Timing>,
}

/// An FMU that ended the simulation itself (FMI 2.0: fmi2Discard from fmi2DoStep with
/// fmi2Terminated true; FMI 3.0: `terminateSimulation`). The run ends normally: the last row
/// is at `time`, the FMU's last successful time, and every instance is terminated.
#[derive(Debug, Clone, PartialEq)]
pub struct Termination {
    /// Index into [`Layout::instances`].
    pub instance: usize,
    pub time: f64,
    /// What the FMU logged with it.
    pub message: Option<String>,
}

/// A run that stopped with an error after producing `stats.base_steps` steps.
#[derive(Debug)]
pub struct RunError {
    pub stats: RunStats,
    pub error: anyhow::Error,
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:#}", self.error)
    }
}

impl std::error::Error for RunError {}

/// A failed FMI call during a run and the simulated time it failed at: the error a run ends
/// with when an FMU refused (so a caller can tell fmi2Discard from fmi2Error or fmi2Fatal).
#[derive(Debug)]
pub struct FailedCall {
    pub error: crate::importer::FmiError,
    pub time: f64,
    /// The time at the resolution of the base step, as the message prints it.
    time_text: String,
}

impl FailedCall {
    /// `error` at time `t` of a run with base step `h`.
    pub fn new(error: crate::importer::FmiError, t: f64, h: f64) -> Self {
        let time_text = crate::timefmt::format_time(t, h);
        Self {
            error,
            time: t,
            time_text,
        }
    }
}

impl std::fmt::Display for FailedCall {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} at t = {} s", self.error, self.time_text)
    }
}

impl std::error::Error for FailedCall {}

/// A ready-to-run co-simulation: instantiated FMUs and the compiled exchange.
pub struct Master {
    /// What it was built from; [`Master::reset_with`] takes plans of the same shape.
    plan: Plan,
    /// The store as built (start values, then the parameters), restored on a reset.
    initial_store: Vec<f64>,
    /// Per instance, the store slot of each of its plan's parameters (`None`: a String).
    param_targets: Vec<Vec<transfer::Target>>,
    layout: Layout,
    insts: Vec<build::Inst>,
    /// The exchange at every communication point, in the run-time evaluation order.
    ops: Vec<transfer::Op>,
    /// The recorded variables are read after `ops[..record_at]` (see [`wiring::Wiring`]).
    record_at: usize,
    /// The connections that carry a one-step delay to cut an algebraic loop, `a.y -> b.u`.
    delayed: Vec<String>,
    /// The exchange in Initialization Mode, in the initialization order.
    init_ops: Vec<transfer::Op>,
    /// The initialization dependency loop, if any (named when the exchange does not settle).
    init_loop: Option<String>,
    /// Slots of the connection sources: the exchange has settled when they stop changing.
    source_slots: Vec<usize>,
    events: Vec<build::RtEvent>,
    probes: Vec<build::RtProbe>,
    /// Value cache: every read or written variable has a slot.
    store: Vec<f64>,
    scratch: transfer::Scratch,
    channel_slots: Vec<usize>,
    grid: Grid,
    /// Keeps the loaded libraries alive after the instances (field order = drop order).
    _fmus: Vec<Arc<Fmu>>,
}

impl Master {
    /// Build a master for a scenario. `resolve` turns a project FMU name into an archive path
    /// (packaging it when needed); errors in the file are reported at their location.
    pub fn from_scenario(
        sc: &Scenario,
        resolve: &dyn Fn(&str) -> Result<PathBuf>,
        stop_override: Option<f64>,
    ) -> Result<Self> {
        let options = RunOptions {
            stop: stop_override,
            ..RunOptions::default()
        };
        Self::from_scenario_with(sc, resolve, &options)
    }

    /// [`Master::from_scenario`] with every run option (stop time, step-count bound).
    pub fn from_scenario_with(
        sc: &Scenario,
        resolve: &dyn Fn(&str) -> Result<PathBuf>,
        options: &RunOptions,
    ) -> Result<Self> {
        Self::from_fmus(sc, load_fmus(sc, resolve, options.isolate)?, options)
    }

    /// [`Master::from_scenario_with`] on FMUs already loaded, one per instance in scenario
    /// order (as [`Master::fmus`] gives them): a new set of instances without unpacking again.
    pub fn from_fmus(sc: &Scenario, fmus: Vec<Arc<Fmu>>, options: &RunOptions) -> Result<Self> {
        let models: Vec<&ModelDescription> = fmus.iter().map(|f| &f.md).collect();
        let plan = Plan::from_scenario(sc, &models, options)?;
        let wiring = Wiring::new(&plan, &models);
        build::build(&plan, &wiring, fmus)
    }

    /// One FMU alone, the way `fmpy.simulate_fmu` runs it: default experiment (or the given
    /// stop time and step), inputs at their start values, all outputs recorded.
    pub fn single(path: &Path, stop: Option<f64>, step: Option<f64>) -> Result<Self> {
        let options = RunOptions {
            stop,
            ..RunOptions::default()
        };
        Self::single_with(path, step, &options)
    }

    /// [`Master::single`] with every run option.
    pub fn single_with(path: &Path, step: Option<f64>, options: &RunOptions) -> Result<Self> {
        let load = if options.isolate {
            Fmu::describe
        } else {
            Fmu::load
        };
        let fmu = Arc::new(load(path)?);
        let plan = Plan::single(&fmu.md, step, options)
            .map_err(|e| anyhow::anyhow!("{}: {e:#}", path.display()))?;
        let wiring = Wiring::new(&plan, &[&fmu.md]);
        build::build(&plan, &wiring, vec![fmu])
    }

    /// The channels and probes every row will carry.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The loaded FMU of each instance, in scenario order.
    pub fn fmus(&self) -> &[Arc<Fmu>] {
        &self._fmus
    }

    /// The model description of each instance, in scenario order.
    pub fn models(&self) -> Vec<&ModelDescription> {
        self._fmus.iter().map(|f| &f.md).collect()
    }

    /// How connected values move at each communication point.
    pub fn algorithm(&self) -> crate::scenario::Algorithm {
        self.plan.algorithm
    }

    /// The connections (`a.y -> b.u`) whose input gets its output's value of the previous
    /// communication point because they cut an algebraic loop (Gauss-Seidel; empty for
    /// Jacobi, where every connection does so).
    pub fn delayed_connections(&self) -> &[String] {
        &self.delayed
    }

    /// How a single-FMU run chose its step when none was given (see
    /// [`plan::single_step`]).
    pub fn step_choice(&self) -> Option<&str> {
        self.plan.step_choice.as_deref()
    }

    /// Names of the instances, in layout order.
    pub fn instance_names(&self) -> Vec<&str> {
        self.insts.iter().map(|i| i.name.as_str()).collect()
    }
}

/// Load each instance's FMU once per archive (several instances of one FMU share it); one
/// whose instance runs in a child process (`isolate` on it, or `isolate_all`) only for its
/// description ([`Fmu::describe`]).
fn load_fmus(
    sc: &Scenario,
    resolve: &dyn Fn(&str) -> Result<PathBuf>,
    isolate_all: bool,
) -> Result<Vec<Arc<Fmu>>> {
    let mut loaded: HashMap<(PathBuf, bool), Arc<Fmu>> = HashMap::new();
    let mut fmus = Vec::new();
    for (_, spec) in &sc.instances {
        let span = spec.fmu.span();
        let path = sc
            .archive(spec, resolve)
            .map_err(|e| sc.error(span.clone(), e))?;
        let isolated = isolate_all || spec.isolate;
        let key = (path.canonicalize().unwrap_or(path.clone()), isolated);
        if let Some(f) = loaded.get(&key) {
            if !isolated && f.md.co_simulation.can_be_instantiated_only_once_per_process {
                bail!(sc.error(
                    span,
                    format!(
                        "{} can be instantiated only once per process",
                        f.md.co_simulation.model_identifier
                    ),
                ));
            }
            fmus.push(f.clone());
            continue;
        }
        let load = if isolated { Fmu::describe } else { Fmu::load };
        let f = Arc::new(load(&path).map_err(|e| sc.error(span, format!("{e:#}")))?);
        loaded.insert(key, f.clone());
        fmus.push(f);
    }
    Ok(fmus)
}
