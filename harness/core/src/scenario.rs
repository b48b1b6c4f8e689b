//! Scenario files: what to simulate, written by users in TOML.
//!
//! This module is the parsing half of the front end: the file is deserialized with serde into
//! structs that keep the source span of every name a user can get wrong, and everything the
//! file alone decides is checked and parsed here (connection strings, `instance.variable`
//! references, probe expressions, finite times, unique probe names). The master's plan
//! ([`crate::master::plan`]) then checks the result against the model descriptions and reports
//! `file:line:col: message` through [`Scenario::error`]. Syntax errors come from the toml crate
//! with its own span.
//!
//! ```toml
//! start_time = 0.0          # optional, default 0
//! stop_time = 60.0
//! step = 0.01               # base communication step h [s]
//! tolerance = 1e-6          # optional: relative tolerance for fmi2SetupExperiment
//! output_interval = 0.1     # optional: one CSV / .rrd row every 0.1 s (a multiple of step)
//! algorithm = "jacobi"      # optional: how connected values move (default "gauss-seidel")
//! connections = ["autopilot.delta_s -> plant.delta_s_cmd"]
//!
//! [instances.plant]
//! fmu = "AuvPlant"          # project FMU (model identifier) or a path to an .fmu
//! decimation = 1            # steps every k base steps with step k*h
//! isolate = true            # optional: run this FMU in a child process of its own
//! call_timeout = 10.0       # optional, isolated only: wall-clock limit of each FMI call [s]
//! record = ["@outputs", "@inputs", "some_local"]   # default ["@outputs"]
//! [instances.plant.parameters]  # parameters / input start values, set before initialization
//! n_cmd = 1500.0
//!
//! [[events]]                # set an input or tunable parameter at a time
//! time = 5.0
//! set = "plant.delta_s_cmd"
//! value = 0.0872665
//!
//! [[probes]]                # derived signal: linear combination of variables
//! name = "depth_error"
//! expr = "plant.depth_meas - plant.z"
//!
//! [[metrics]]               # step-response figures printed at the end
//! signal = "plant.theta"    # a variable or a probe name
//! step_time = 5.0
//! ```

use anyhow::{bail, Context, Result};
use serde::Deserialize;
use serde_spanned::Spanned;
use std::collections::BTreeMap;
use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// A scenario error located in the file: `path:line:col: message`.
#[derive(Debug, Clone)]
pub struct ScenarioError {
    pub file: PathBuf,
    pub line: usize,
    pub column: usize,
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            // Not from a line of the file (a start value set by the caller).
            return write!(f, "{}: {}", self.file.display(), self.message);
        }
        write!(
            f,
            "{}:{}:{}: {}",
            self.file.display(),
            self.line,
            self.column,
            self.message
        )
    }
}

impl std::error::Error for ScenarioError {}

/// A number, boolean or string from the file (checked against the variable's type later).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum Value {
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(String),
    /// The values of an FMI 3.0 array parameter, row-major.
    Array(Vec<Value>),
}

impl Value {
    /// The value as f64 for Real/Integer/Boolean variables, or a description of why not.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Bool(b) => Some(*b as i32 as f64),
            Value::Int(i) => Some(*i as f64),
            Value::Float(f) => Some(*f),
            Value::Str(_) | Value::Array(_) => None,
        }
    }

    /// Short type name for error messages.
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Bool(_) => "a boolean",
            Value::Int(_) => "an integer",
            Value::Float(_) => "a float",
            Value::Str(_) => "a string",
            Value::Array(_) => "an array",
        }
    }
}

/// How connected values move between the instances at a communication point (see
/// [`crate::master::wiring`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// Outputs are read and inputs written in the order of the direct dependencies, so an
    /// output that feeds through from an input is read after that input got this point's
    /// value; a real algebraic loop is cut by a one-step delay on one of its connections.
    #[default]
    GaussSeidel,
    /// Every output is read before any input is written: every instance steps on the values
    /// of the previous communication point (libcosim's fixed-step algorithm).
    Jacobi,
}

impl Algorithm {
    /// Every algorithm, as a scenario names it.
    pub const ALL: [Algorithm; 2] = [Algorithm::GaussSeidel, Algorithm::Jacobi];

    /// The name a scenario gives it.
    pub fn as_str(self) -> &'static str {
        match self {
            Algorithm::GaussSeidel => "gauss-seidel",
            Algorithm::Jacobi => "jacobi",
        }
    }

    /// The algorithm named `name`, or a sentence naming the ones the master runs.
    pub fn parse(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|a| a.as_str() == name)
            .ok_or_else(|| {
                let all: Vec<String> = Self::ALL
                    .iter()
                    .map(|a| format!("\"{}\"", a.as_str()))
                    .collect();
                format!(
                    "algorithm '{name}' is not one this master runs (it runs {})",
                    all.join(" and ")
                )
            })
    }
}

/// Whether an instance's `fmu` is a path to an archive (else a project model identifier).
fn names_a_file(fmu: &str) -> bool {
    fmu.ends_with(".fmu") || fmu.contains('/')
}

/// The archive of project FMU `id` in FMI version `fmi`: the FMI 2.0 archive `resolve` gives,
/// or with `fmi = 3` the FMI 3.0 build `package` writes beside it, `fmi3/<Id>.fmu`. Errors
/// name the project FMU.
pub fn project_archive(
    id: &str,
    fmi: u8,
    resolve: &dyn Fn(&str) -> anyhow::Result<PathBuf>,
) -> Result<PathBuf, String> {
    let fmi2 = resolve(id).map_err(|e| format!("project FMU '{id}': {e:#}"))?;
    if fmi == 2 {
        return Ok(fmi2);
    }
    let file = fmi2.file_name().unwrap_or_default();
    let fmi3 = fmi2.with_file_name("fmi3").join(file);
    if !fmi3.is_file() && fmi2.is_file() {
        return Err(format!(
            "project FMU '{id}' with fmi = 3: {} does not exist (packaging wrote no FMI 3.0 \
             build beside {})",
            fmi3.display(),
            fmi2.display()
        ));
    }
    Ok(fmi3)
}

/// How an instance names its FMU.
#[derive(Debug, Clone)]
pub enum FmuRef {
    /// One of this workspace's FMUs, by model identifier (packaged on demand), in the FMI
    /// version the instance asks for (`fmi = 2` or `3`).
    Project(String, u8),
    /// A path to an `.fmu`, already made absolute relative to the scenario file.
    Path(PathBuf),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InstanceSpec {
    pub fmu: Spanned<String>,
    #[serde(default = "one")]
    pub decimation: Spanned<u32>,
    #[serde(default)]
    pub parameters: BTreeMap<Spanned<String>, Spanned<Value>>,
    pub record: Option<Vec<Spanned<String>>>,
    #[serde(default)]
    pub debug_logging: bool,
    /// For a project FMU: its FMI 2.0 (default) or FMI 3.0 build. An `.fmu` path is run in
    /// the version its file declares.
    #[serde(default = "two")]
    pub fmi: Spanned<u8>,
    /// Run the FMU in a child process of its own (`importer::isolated`): a crash or a hang
    /// of it becomes an error of the run instead of the end of the master.
    #[serde(default)]
    pub isolate: bool,
    /// The wall-clock limit of each FMI call of an isolated instance \[s\].
    pub call_timeout: Option<Spanned<f64>>,
}

fn one() -> Spanned<u32> {
    Spanned::new(0..0, 1)
}

fn two() -> Spanned<u8> {
    Spanned::new(0..0, 2)
}

/// `[[events]]` as written in the file (or in an SSP's annotation).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawEvent {
    pub(crate) time: Spanned<f64>,
    pub(crate) set: Spanned<String>,
    pub(crate) value: Spanned<Value>,
}

/// `[[probes]]` as written in the file (or in an SSP's annotation).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawProbe {
    pub(crate) name: Spanned<String>,
    pub(crate) expr: Spanned<String>,
}

/// An event: set `target` to `value` at the first base step at or after `time` (finite).
#[derive(Debug, Clone)]
pub struct EventSpec {
    pub time: Spanned<f64>,
    pub target: VarRef,
    /// Where `set = "..."` is written.
    pub target_span: Range<usize>,
    pub value: Spanned<Value>,
}

/// A probe: a derived signal `expr` (a linear combination of variables), its name unique.
#[derive(Debug, Clone)]
pub struct ProbeSpec {
    pub name: Spanned<String>,
    pub expr: LinearExpr,
    /// Where `expr = "..."` is written.
    pub expr_span: Range<usize>,
}

/// A step response to characterise: rise time (10-90 %), settling time (band, default 2 %) and
/// overshoot of `signal` after `step_time`, relative to its value at `step_time` and its final
/// value (or `target` when given).
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct MetricSpec {
    pub signal: Spanned<String>,
    pub step_time: f64,
    pub target: Option<f64>,
    #[serde(default = "default_band")]
    pub band: f64,
}

fn default_band() -> f64 {
    auv_design::SETTLING_BAND
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    #[serde(default)]
    name: Option<Spanned<String>>,
    #[serde(default)]
    description: Option<String>,
    start_time: Option<Spanned<f64>>,
    stop_time: Spanned<f64>,
    step: Spanned<f64>,
    tolerance: Option<Spanned<f64>>,
    output_interval: Option<Spanned<f64>>,
    algorithm: Option<Spanned<String>>,
    #[serde(default)]
    connections: Vec<Spanned<String>>,
    instances: BTreeMap<Spanned<String>, InstanceSpec>,
    #[serde(default)]
    events: Vec<RawEvent>,
    #[serde(default)]
    probes: Vec<RawProbe>,
    #[serde(default)]
    metrics: Vec<MetricSpec>,
    #[serde(default)]
    manoeuvre: Vec<crate::manoeuvre::spec::RawManoeuvre>,
    #[serde(default)]
    plots: Vec<crate::plots::PlotSpec>,
    sweep: Option<crate::sweep::spec::RawSweep>,
}

/// A connection `from.var -> to.var`, split and located.
#[derive(Debug, Clone)]
pub struct ConnectionSpec {
    pub from: VarRef,
    pub to: VarRef,
    pub span: Range<usize>,
}

/// `instance.variable` (the variable part may itself contain dots, e.g. `a.b.c` → `a`, `b.c`).
#[derive(Debug, Clone, PartialEq)]
pub struct VarRef {
    pub instance: String,
    pub variable: String,
}

impl fmt::Display for VarRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.instance, self.variable)
    }
}

impl VarRef {
    /// Split `inst.var` at the first dot.
    pub fn parse(s: &str) -> Option<Self> {
        let (i, v) = s.trim().split_once('.')?;
        if i.is_empty() || v.is_empty() {
            return None;
        }
        Some(Self {
            instance: i.trim().to_string(),
            variable: v.trim().to_string(),
        })
    }
}

/// A parsed scenario; keeps its text so later checks can point into it.
///
/// Everything that can be checked from the file alone is checked here (syntax, finite and
/// positive times, names, probe expressions); what needs the FMUs' model descriptions (do the
/// variables exist, types, ranges, the time grid against the FMUs' capabilities) is the
/// master's plan front end ([`crate::master::plan`]).
#[derive(Debug, Clone)]
pub struct Scenario {
    pub path: PathBuf,
    pub(crate) source: String,
    pub name: String,
    pub description: Option<String>,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
    /// Relative tolerance passed to every FMU's fmi2SetupExperiment (none: the FMU's own).
    pub tolerance: Option<f64>,
    /// Time between the rows the CSV and the recording get \[s\] (none: every base step), and
    /// where it is written (checked against `step` by [`crate::master::plan`]).
    pub output_interval: Option<Spanned<f64>>,
    /// How connected values move at a communication point.
    pub algorithm: Algorithm,
    /// Where `start_time` (empty when defaulted), `stop_time` and `step` are written.
    pub start_span: Range<usize>,
    pub stop_span: Range<usize>,
    pub step_span: Range<usize>,
    pub connections: Vec<ConnectionSpec>,
    /// Instance name (with span) → spec, in name order.
    pub instances: Vec<(Spanned<String>, InstanceSpec)>,
    pub events: Vec<EventSpec>,
    pub probes: Vec<ProbeSpec>,
    pub metrics: Vec<MetricSpec>,
    /// The `[[manoeuvre]]` tables (see [`crate::manoeuvre::spec`]).
    pub manoeuvres: Vec<crate::manoeuvre::ManoeuvreSpec>,
    /// The metric and manoeuvre signals that are variables (not probes): the master records
    /// them.
    pub metric_variables: Vec<(VarRef, Range<usize>)>,
    /// The recording's time-series views, in order (see [`crate::plots`]).
    pub plots: Vec<crate::plots::PlotSpec>,
    /// A campaign's `[sweep]` table as written (checked by [`crate::sweep::Campaign::load`];
    /// `run` runs the file's own values and ignores it).
    pub sweep: Option<crate::sweep::spec::RawSweep>,
}

impl Scenario {
    /// Read and parse a scenario file.
    pub fn load(path: &Path) -> Result<Self> {
        let source = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read scenario {}", path.display()))?;
        Ok(Self::parse(path, source)?)
    }

    /// Parse scenario text (`path` is used for messages and relative FMU paths).
    pub fn parse(path: &Path, source: String) -> Result<Self, ScenarioError> {
        let raw: RawScenario = match toml::from_str(&source) {
            Ok(r) => r,
            Err(e) => {
                let span = e.span().unwrap_or(0..0);
                let msg = e.message().trim().to_string();
                return Err(locate(path, &source, span, msg));
            }
        };
        let start = raw.start_time.unwrap_or_else(|| Spanned::new(0..0, 0.0));
        let mut s = Self {
            path: path.to_path_buf(),
            name: String::new(),
            description: raw.description,
            start_time: *start.get_ref(),
            stop_time: *raw.stop_time.get_ref(),
            step: *raw.step.get_ref(),
            tolerance: None,
            output_interval: raw.output_interval,
            algorithm: Algorithm::default(),
            start_span: start.span(),
            stop_span: raw.stop_time.span(),
            step_span: raw.step.span(),
            connections: Vec::new(),
            instances: raw.instances.into_iter().collect(),
            events: Vec::new(),
            probes: Vec::new(),
            metrics: raw.metrics,
            manoeuvres: Vec::new(),
            metric_variables: Vec::new(),
            plots: raw.plots,
            sweep: raw.sweep,
            source,
        };
        s.name = s.checked_name(raw.name, path)?;
        if let Some(a) = &raw.algorithm {
            s.algorithm = Algorithm::parse(a.get_ref()).map_err(|m| s.error(a.span(), m))?;
        }
        s.connections = raw
            .connections
            .iter()
            .map(|c| s.connection(c))
            .collect::<Result<_, _>>()?;
        let s = s.checked(raw.tolerance, raw.events, raw.probes)?;
        s.with_manoeuvres(&raw.manoeuvre)
    }

    /// The `[[manoeuvre]]` tables checked, their variables recorded.
    pub(crate) fn with_manoeuvres(
        mut self,
        raw: &[crate::manoeuvre::spec::RawManoeuvre],
    ) -> Result<Self, ScenarioError> {
        self.manoeuvres = crate::manoeuvre::spec::checked(&self, raw)?;
        for m in &self.manoeuvres {
            let spans = m.signals.iter().map(|(s, span)| (s.as_str(), span.clone()));
            let check = match &m.check_angle {
                Some(crate::manoeuvre::CheckAngle::Signal(s)) => Some((s.as_str(), m.span.clone())),
                _ => None,
            };
            for (signal, span) in spans.chain(check) {
                if self.probes.iter().any(|p| p.name.get_ref() == signal) {
                    continue;
                }
                if let Some(r) = VarRef::parse(signal) {
                    self.metric_variables.push((r, span));
                }
            }
        }
        Ok(self)
    }

    /// The checks every source of a scenario goes through (this parser and the SSP import,
    /// [`crate::ssp::import`]), once name, times, instances and connections are filled in:
    /// times, tolerance, instances; then the events, probes and metric signals are built from
    /// their written form, and the plots' shape is checked.
    pub(crate) fn checked(
        mut self,
        tolerance: Option<Spanned<f64>>,
        events: Vec<RawEvent>,
        probes: Vec<RawProbe>,
    ) -> Result<Self, ScenarioError> {
        self.check_times()?;
        self.check_tolerance(tolerance.clone())?;
        self.tolerance = tolerance.map(|t| *t.get_ref());
        self.check_instances()?;
        self.events = events
            .into_iter()
            .map(|e| self.event(e))
            .collect::<Result<_, _>>()?;
        self.probes = self.probes_of(probes)?;
        self.metric_variables = self.metric_variables_of()?;
        crate::plots::check(&self)?;
        Ok(self)
    }

    /// `name` (default: the file stem) names the default `.rrd`, so it must be a plain file
    /// name: no path separators, not `.` or `..`.
    pub(crate) fn checked_name(
        &self,
        name: Option<Spanned<String>>,
        path: &Path,
    ) -> Result<String, ScenarioError> {
        let Some(name) = name else {
            return Ok(path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "scenario".into()));
        };
        let n = name.get_ref();
        if n.is_empty() || n == "." || n == ".." || n.contains(['/', '\\']) {
            return Err(self.error(
                name.span(),
                format!("name '{n}' must be a plain file name (no '/' or '\\', not '.' or '..'): it names the default .rrd"),
            ));
        }
        Ok(n.clone())
    }

    fn check_times(&self) -> Result<(), ScenarioError> {
        if !self.start_time.is_finite() {
            return Err(self.error(
                self.start_span.clone(),
                format!("start_time {} is not a finite number", self.start_time),
            ));
        }
        if !(self.step > 0.0 && self.step.is_finite()) {
            return Err(self.error(
                self.step_span.clone(),
                "step must be a positive number of seconds",
            ));
        }
        if !self.stop_time.is_finite() || self.stop_time <= self.start_time {
            return Err(self.error(
                self.stop_span.clone(),
                format!(
                    "stop_time must be a finite time after start_time ({})",
                    self.start_time
                ),
            ));
        }
        Ok(())
    }

    /// A relative tolerance is a positive finite number (NaN would reach every FMU's
    /// fmi2SetupExperiment unchecked).
    fn check_tolerance(&self, tolerance: Option<Spanned<f64>>) -> Result<(), ScenarioError> {
        match tolerance {
            Some(t) if !(*t.get_ref() > 0.0 && t.get_ref().is_finite()) => Err(self.error(
                t.span(),
                format!("tolerance {} is not a positive finite number", t.get_ref()),
            )),
            _ => Ok(()),
        }
    }

    fn check_instances(&self) -> Result<(), ScenarioError> {
        if self.instances.is_empty() {
            return Err(self.error(0..0, "no [instances.<name>] table"));
        }
        for (name, spec) in &self.instances {
            if name.get_ref().is_empty() || name.get_ref().contains('.') {
                return Err(self.error(
                    name.span(),
                    "instance names must be non-empty and contain no '.'",
                ));
            }
            if *spec.decimation.get_ref() == 0 {
                return Err(self.error(spec.decimation.span(), "decimation must be at least 1"));
            }
            if let Some(t) = &spec.call_timeout {
                if let Err(m) = crate::importer::isolated::check_call_timeout(*t.get_ref()) {
                    return Err(self.error(t.span(), format!("call_timeout {m}")));
                }
                if !spec.isolate {
                    let msg = "call_timeout applies to an isolated instance: add isolate = true";
                    return Err(self.error(t.span(), msg));
                }
            }
            let fmi = &spec.fmi;
            if !matches!(fmi.get_ref(), 2 | 3) {
                let msg = format!(
                    "fmi = {}: the project FMUs are built as FMI 2 and 3",
                    fmi.get_ref()
                );
                return Err(self.error(fmi.span(), msg));
            }
            if fmi.span() != (0..0) && matches!(self.fmu_ref(spec), FmuRef::Path(_)) {
                let msg =
                    "fmi applies to project FMUs: an .fmu file runs in the FMI version it declares";
                return Err(self.error(fmi.span(), msg));
            }
        }
        Ok(())
    }

    fn connection(&self, c: &Spanned<String>) -> Result<ConnectionSpec, ScenarioError> {
        let (from, to) = c.get_ref().split_once("->").ok_or_else(|| {
            self.error(
                c.span(),
                format!(
                    "connection '{}' is not 'instance.output -> instance.input'",
                    c.get_ref()
                ),
            )
        })?;
        let parse = |t: &str| {
            VarRef::parse(t).ok_or_else(|| {
                self.error(
                    c.span(),
                    format!(
                        "'{}' in connection '{}' is not 'instance.variable'",
                        t.trim(),
                        c.get_ref()
                    ),
                )
            })
        };
        Ok(ConnectionSpec {
            from: parse(from)?,
            to: parse(to)?,
            span: c.span(),
        })
    }

    fn event(&self, e: RawEvent) -> Result<EventSpec, ScenarioError> {
        if !e.time.get_ref().is_finite() {
            return Err(self.error(
                e.time.span(),
                format!("event time {} is not a finite number", e.time.get_ref()),
            ));
        }
        let target = VarRef::parse(e.set.get_ref()).ok_or_else(|| {
            self.error(
                e.set.span(),
                format!("'{}' is not 'instance.variable'", e.set.get_ref()),
            )
        })?;
        Ok(EventSpec {
            time: e.time,
            target,
            target_span: e.set.span(),
            value: e.value,
        })
    }

    /// Probe names are CSV columns and entity paths: they must be unique.
    fn probes_of(&self, raw: Vec<RawProbe>) -> Result<Vec<ProbeSpec>, ScenarioError> {
        let mut probes: Vec<ProbeSpec> = Vec::new();
        for p in raw {
            if probes.iter().any(|q| q.name.get_ref() == p.name.get_ref()) {
                return Err(self.error(
                    p.name.span(),
                    format!(
                        "probe name '{}' is used twice (each probe is one CSV column)",
                        p.name.get_ref()
                    ),
                ));
            }
            let expr = parse_linear(p.expr.get_ref()).map_err(|e| {
                self.error(
                    p.expr.span(),
                    format!("probe '{}': {e:#}", p.name.get_ref()),
                )
            })?;
            probes.push(ProbeSpec {
                name: p.name,
                expr,
                expr_span: p.expr.span(),
            });
        }
        Ok(probes)
    }

    fn metric_variables_of(&self) -> Result<Vec<(VarRef, Range<usize>)>, ScenarioError> {
        let mut out = Vec::new();
        for m in &self.metrics {
            let signal = m.signal.get_ref();
            if self.probes.iter().any(|p| p.name.get_ref() == signal) {
                continue;
            }
            let r = VarRef::parse(signal).ok_or_else(|| {
                self.error(
                    m.signal.span(),
                    format!("metric signal '{signal}' is neither a probe nor 'instance.variable'"),
                )
            })?;
            out.push((r, m.signal.span()));
        }
        Ok(out)
    }

    /// An error pointing at `span` of this file.
    pub fn error(&self, span: Range<usize>, message: impl Into<String>) -> ScenarioError {
        locate(&self.path, &self.source, span, message.into())
    }

    /// Resolve an instance's `fmu = "..."`: a name without '/' or ".fmu" is a project FMU.
    pub fn fmu_ref(&self, spec: &InstanceSpec) -> FmuRef {
        let s = spec.fmu.get_ref();
        if names_a_file(s) {
            let p = Path::new(s);
            let base = self.path.parent().unwrap_or(Path::new("."));
            FmuRef::Path(if p.is_absolute() {
                p.to_path_buf()
            } else {
                base.join(p)
            })
        } else {
            FmuRef::Project(s.clone(), *spec.fmi.get_ref())
        }
    }

    /// Run instance `name` on the archive at `archive` (an absolute path) instead of what its
    /// `fmu` names; false when there is no such instance.
    pub fn use_archive(&mut self, name: &str, archive: &Path) -> bool {
        let Some((_, spec)) = self.instances.iter_mut().find(|(n, _)| n.get_ref() == name) else {
            return false;
        };
        spec.fmu = Spanned::new(spec.fmu.span(), archive.display().to_string());
        true
    }

    /// Run every project-FMU instance on its FMI `version` build (as `fmi = version` on each
    /// would); instances given by `.fmu` path keep their file.
    pub fn use_fmi_version(&mut self, version: u8) {
        for (_, spec) in &mut self.instances {
            if !names_a_file(spec.fmu.get_ref()) {
                spec.fmi = Spanned::new(spec.fmi.span(), version);
            }
        }
    }

    /// The archive instance `spec` runs: its `.fmu` path, or the project FMU that `resolve`
    /// gives for a model identifier (its FMI 2.0 archive; with `fmi = 3`, the FMI 3.0 build
    /// `package` writes beside it, `fmi3/<Id>.fmu`). Errors name the project FMU.
    pub fn archive(
        &self,
        spec: &InstanceSpec,
        resolve: &dyn Fn(&str) -> anyhow::Result<PathBuf>,
    ) -> Result<PathBuf, String> {
        match self.fmu_ref(spec) {
            FmuRef::Path(p) => Ok(p),
            FmuRef::Project(id, fmi) => project_archive(&id, fmi, resolve),
        }
    }

    /// Override a parameter or start value, `name` = `"instance.variable"`, as a caller's
    /// `start_values` (Python) or a sweep sample does. It replaces the file's setting, if any,
    /// and is checked against the model description like one (type, range, causality) when the
    /// plan is made; errors about it say `start value instance.variable` instead of a line.
    pub fn set_start_value(&mut self, name: &str, value: Value) -> Result<(), ScenarioError> {
        let override_error = |message: String| ScenarioError {
            file: self.path.clone(),
            line: 0,
            column: 0,
            message,
        };
        let Some(r) = VarRef::parse(name) else {
            return Err(override_error(format!(
                "start value '{name}': expected instance.variable"
            )));
        };
        let Some((_, spec)) = self
            .instances
            .iter_mut()
            .find(|(n, _)| *n.get_ref() == r.instance)
        else {
            return Err(override_error(format!(
                "start value '{name}': no instance '{}' in this scenario",
                r.instance
            )));
        };
        let key = Spanned::new(OVERRIDE_SPAN, r.variable);
        spec.parameters.remove(&key);
        spec.parameters
            .insert(key, Spanned::new(OVERRIDE_SPAN, value));
        Ok(())
    }

    /// Look up an instance spec by name.
    pub fn instance(&self, name: &str) -> Option<&InstanceSpec> {
        self.instances
            .iter()
            .find(|(n, _)| n.get_ref() == name)
            .map(|(_, s)| s)
    }
}

/// The span of a value set by [`Scenario::set_start_value`]: not in the file.
const OVERRIDE_SPAN: Range<usize> = usize::MAX..usize::MAX;

fn locate(path: &Path, source: &str, span: Range<usize>, message: String) -> ScenarioError {
    if span == OVERRIDE_SPAN {
        return ScenarioError {
            file: path.to_path_buf(),
            line: 0,
            column: 0,
            message: format!("start value: {message}"),
        };
    }
    let start = span.start.min(source.len());
    let before = &source[..start];
    let line = before.matches('\n').count() + 1;
    let column = before.rfind('\n').map(|i| start - i).unwrap_or(start + 1);
    ScenarioError {
        file: path.to_path_buf(),
        line,
        column,
        message,
    }
}

/// A parsed probe expression: `c0 + Σ cᵢ·varᵢ`.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearExpr {
    pub constant: f64,
    pub terms: Vec<(f64, VarRef)>,
}

/// Written back as `a.x - 2*b.y + 0.5` (a coefficient 1 left out), which [`parse_linear`] reads
/// to the same value (numbers in shortest round-trip form): exports write probes this way.
impl fmt::Display for LinearExpr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let sign = |f: &mut fmt::Formatter<'_>, first: bool, x: f64| match (first, x < 0.0) {
            (true, true) => write!(f, "-"),
            (true, false) => Ok(()),
            (false, true) => write!(f, " - "),
            (false, false) => write!(f, " + "),
        };
        for (k, (c, v)) in self.terms.iter().enumerate() {
            sign(f, k == 0, *c)?;
            if c.abs() == 1.0 {
                write!(f, "{v}")?;
            } else {
                write!(f, "{}*{v}", c.abs())?;
            }
        }
        if self.terms.is_empty() || self.constant != 0.0 {
            sign(f, self.terms.is_empty(), self.constant)?;
            write!(f, "{}", self.constant.abs())?;
        }
        Ok(())
    }
}

/// Parse `a.x - b.y`, `plant.psi - 0.5`, `2*a.x + 0.5*b.y`: a sum of terms, each a number, a
/// variable, or `number * variable`. Deliberately small: probes are differences and scalings.
pub fn parse_linear(expr: &str) -> Result<LinearExpr> {
    let mut constant = 0.0;
    let mut terms = Vec::new();
    let mut rest = expr.trim();
    if rest.is_empty() {
        bail!("empty expression");
    }
    let mut sign = 1.0;
    if let Some(r) = rest.strip_prefix('-') {
        sign = -1.0;
        rest = r.trim_start();
    } else if let Some(r) = rest.strip_prefix('+') {
        rest = r.trim_start();
    }
    loop {
        // Take the term up to the next + or - that is not part of a number's exponent.
        let bytes = rest.as_bytes();
        let mut end = rest.len();
        for i in 1..bytes.len() {
            if (bytes[i] == b'+' || bytes[i] == b'-')
                && !(matches!(bytes[i - 1], b'e' | b'E')
                    && i >= 2
                    && (bytes[i - 2].is_ascii_digit() || bytes[i - 2] == b'.'))
            {
                end = i;
                break;
            }
        }
        let term = rest[..end].trim();
        let (coef, var) = match term.split_once('*') {
            Some((a, b)) => {
                let (a, b) = (a.trim(), b.trim());
                if let Ok(c) = a.parse::<f64>() {
                    (c, Some(b))
                } else if let Ok(c) = b.parse::<f64>() {
                    (c, Some(a))
                } else {
                    bail!("'{term}': a product needs a number on one side");
                }
            }
            None => match term.parse::<f64>() {
                Ok(c) => (c, None),
                Err(_) => (1.0, Some(term)),
            },
        };
        match var {
            None => constant += sign * coef,
            Some(v) => {
                let r = VarRef::parse(v)
                    .with_context(|| format!("'{v}' is not a number or 'instance.variable'"))?;
                terms.push((sign * coef, r));
            }
        }
        if end == rest.len() {
            break;
        }
        sign = if bytes[end] == b'-' { -1.0 } else { 1.0 };
        rest = rest[end + 1..].trim_start();
        if rest.is_empty() {
            bail!("expression ends with an operator");
        }
    }
    Ok(LinearExpr { constant, terms })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_expressions_read_back_from_their_text() {
        for text in [
            "a.x - b.y",
            "plant.psi - 0.5",
            "2*a.x + 0.5*b.y",
            "-1e-7*a.x - 3 + 0.1*b.c.d",
            "-2.5",
            "0.1 + 0.2",
        ] {
            let e = parse_linear(text).unwrap();
            assert_eq!(parse_linear(&e.to_string()).unwrap(), e, "{text} -> {e}");
        }
        assert_eq!(parse_linear("a.x - b.y").unwrap().to_string(), "a.x - b.y");
    }

    #[test]
    fn linear_expressions() {
        let e = parse_linear("a.x - b.y").unwrap();
        assert_eq!(e.terms.len(), 2);
        assert_eq!(e.terms[1].0, -1.0);
        let e = parse_linear("2*a.x + 1e-3 - b.y*0.5").unwrap();
        assert_eq!(e.constant, 1e-3);
        assert_eq!(e.terms[0].0, 2.0);
        assert_eq!(e.terms[1], (-0.5, VarRef::parse("b.y").unwrap()));
        assert!(parse_linear("a.x -").is_err());
        assert!(parse_linear("a.x * b.y").is_err());
    }

    #[test]
    fn syntax_error_has_line() {
        let e =
            Scenario::parse(Path::new("s.toml"), "stop_time = 1\nstep = = 2\n".into()).unwrap_err();
        assert_eq!(e.line, 2, "{e}");
    }

    #[test]
    fn spans_point_at_names() {
        let src = "stop_time = 1.0\nstep = 0.1\nconnections = [\"a.y -> b\"]\n[instances.a]\nfmu = \"x.fmu\"\n";
        let e = Scenario::parse(Path::new("s.toml"), src.into()).unwrap_err();
        assert_eq!(e.line, 3, "{e}");
        assert!(e.message.contains("'b'"), "{e}");
        let src = "stop_time = 1.0\nstep = 0.1\n[instances.a]\nfmu = \"x.fmu\"\n[instances.a.parameters]\nk = 2\n";
        let s = Scenario::parse(Path::new("s.toml"), src.into()).unwrap();
        let (k, v) = s.instances[0].1.parameters.iter().next().unwrap();
        assert_eq!(s.error(k.span(), "x").line, 6);
        assert_eq!(v.get_ref(), &Value::Int(2));
    }
}
