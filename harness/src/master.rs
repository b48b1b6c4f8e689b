//! The co-simulation master: wiring, ordering, multi-rate stepping, events and status handling.
//!
//! **Time.** A fixed base step `h`; base step `n` is at `t0 + n·h` (never a running sum, so the
//! FMUs see exactly the communication points they expect). Instance `i` has an integer
//! decimation `kᵢ`: it steps at every base step with `n % kᵢ == 0`, from `t0 + n·h` by `kᵢ·h`.
//! Between its communication points its outputs are held and its inputs are not touched, so a
//! 5 Hz autopilot and a 100 Hz plant exchange zero-order-held values.
//!
//! **Ordering.** At each communication point the master moves values along connections in an
//! order computed once from the connection graph and the FMUs' declared ModelStructure
//! dependencies: a node per connected output and input; edges output → input (connections) and
//! input → output inside an FMU when the output depends on that input (direct feedthrough; an
//! omitted `dependencies` attribute means "all inputs"). Outputs with `dependencies=""` (plant
//! states) have no incoming edges, so they are read first and break the loop — the Gauss-Seidel
//! order in which a controller's feedthrough output is computed from the plant's current
//! state. A cycle that remains is a true algebraic loop and is reported with its variables.
//!
//! **Statuses.** Warning is logged and the run goes on; Discard, Error and Fatal end the run
//! with an error naming the instance, the call and the simulated time. Every row produced
//! before the failure has already been handed to the sinks, and [`Master::run`] calls
//! [`Sink::finish`] on every path, so recordings stay valid up to the failure.

use crate::importer::{parse_start, FmiError, Fmu, Instance, Status};
use crate::model_description::{
    Causality, ModelDescription, ValueType, VarType, Variability, Variable,
};
use crate::scenario::{parse_linear, FmuRef, Scenario, Value, VarRef};
use anyhow::{anyhow, bail, Context, Result};
use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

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
    pub steps: u64,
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
    /// Per instance: is this base step one of its communication points (fresh values)?
    pub fresh: &'a [bool],
}

/// A consumer of rows: the Rerun recording, the CSV file, the metrics collector.
pub trait Sink {
    fn row(&mut self, row: &Row) -> Result<()>;
    /// Called once at the end, after success and after failure alike.
    fn finish(&mut self) -> Result<()>;
}

/// What a run did, for the summary line.
#[derive(Debug, Clone, Copy)]
pub struct RunStats {
    pub base_steps: u64,
    pub fmu_steps: u64,
    pub end_time: f64,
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

struct Inst {
    name: String,
    instance: Instance,
    k: u64,
    /// Variables read at each of its communication points (recorded / probed / connected).
    reads: Transfer,
}

/// A batch of values of one type between one instance and store slots.
#[derive(Default, Clone)]
struct Batch {
    vrs: Vec<u32>,
    slots: Vec<usize>,
}

#[derive(Default, Clone)]
struct Transfer {
    real: Batch,
    integer: Batch,
    boolean: Batch,
}

impl Transfer {
    fn push(&mut self, t: VarType, vr: u32, slot: usize) {
        let b = match t.value_type() {
            ValueType::Real => &mut self.real,
            ValueType::Integer => &mut self.integer,
            _ => &mut self.boolean,
        };
        b.vrs.push(vr);
        b.slots.push(slot);
    }
}

enum OpKind {
    Read,
    Write,
}

struct Op {
    kind: OpKind,
    inst: usize,
    transfer: Transfer,
    /// For writes: the source slot of each destination slot (connection).
    sources: Vec<usize>,
}

struct Event {
    n: u64,
    inst: usize,
    var_type: VarType,
    vr: u32,
    value: f64,
    string: Option<String>,
}

struct Probe {
    constant: f64,
    terms: Vec<(f64, usize)>,
}

/// A ready-to-run co-simulation.
pub struct Master {
    layout: Layout,
    insts: Vec<Inst>,
    ops: Vec<Op>,
    events: Vec<Event>,
    probes: Vec<Probe>,
    /// Value cache: every read or written variable has a slot.
    store: Vec<f64>,
    channel_slots: Vec<usize>,
    t0: f64,
    h: f64,
    n_stop: u64,
    scratch_f: Vec<f64>,
    scratch_i: Vec<i32>,
    scratch_b: Vec<bool>,
    /// Keeps the loaded libraries alive after the instances (field order = drop order).
    _fmus: Vec<Arc<Fmu>>,
}

/// How to turn a located problem into an error (scenario file position, or plain).
type ErrAt<'a> = &'a dyn Fn(Range<usize>, String) -> anyhow::Error;

/// Builder input for one instance (from a scenario or from `run-single`).
struct InstancePlan<'a> {
    name: String,
    fmu: Arc<Fmu>,
    k: u64,
    parameters: Vec<(String, Range<usize>, Value, Range<usize>)>,
    record: Vec<(String, Range<usize>)>,
    debug_logging: bool,
    _p: std::marker::PhantomData<&'a ()>,
}

fn find_var<'m>(
    md: &'m ModelDescription,
    inst: &str,
    var: &str,
    span: Range<usize>,
    err: ErrAt,
) -> Result<&'m Variable> {
    md.variable(var).ok_or_else(|| {
        err(
            span,
            format!(
                "unknown variable '{var}' in instance '{inst}' (FMU {} has no such variable)",
                md.co_simulation.model_identifier
            ),
        )
    })
}

fn value_for(
    v: &Variable,
    value: &Value,
    what: &str,
    span: Range<usize>,
    err: ErrAt,
) -> Result<(f64, Option<String>)> {
    let bad = || {
        err(
            span.clone(),
            format!(
                "type mismatch: {what} is {} but the value is {}",
                v.var_type.as_str(),
                value.kind()
            ),
        )
    };
    match (v.var_type, value) {
        (VarType::Real, Value::Float(_) | Value::Int(_)) => Ok((value.as_f64().unwrap(), None)),
        (VarType::Integer | VarType::Enumeration, Value::Int(i)) => {
            if *i < i32::MIN as i64 || *i > i32::MAX as i64 {
                return Err(err(
                    span,
                    format!("{what}: {i} does not fit a 32-bit Integer"),
                ));
            }
            Ok((*i as f64, None))
        }
        (VarType::Boolean, Value::Bool(b)) => Ok((*b as i32 as f64, None)),
        (VarType::String, Value::Str(s)) => Ok((0.0, Some(s.clone()))),
        _ => Err(bad()),
    }
}

impl Master {
    /// Build a master for a scenario. `resolve` turns a project FMU name into an archive path
    /// (packaging it when needed); errors in the file are reported at their location.
    pub fn from_scenario(
        sc: &Scenario,
        resolve: &dyn Fn(&str) -> Result<PathBuf>,
        stop_override: Option<f64>,
    ) -> Result<Self> {
        let err: ErrAt = &|span, msg| anyhow::Error::new(sc.error(span, msg));
        let mut loaded: HashMap<PathBuf, Arc<Fmu>> = HashMap::new();
        let mut plans = Vec::new();
        for (name, spec) in &sc.instances {
            let path = match sc.fmu_ref(spec) {
                FmuRef::Path(p) => p,
                FmuRef::Project(id) => resolve(&id)
                    .map_err(|e| err(spec.fmu.span(), format!("project FMU '{id}': {e:#}")))?,
            };
            let key = path.canonicalize().unwrap_or(path.clone());
            let fmu = match loaded.get(&key) {
                Some(f) => {
                    if f.md.co_simulation.can_be_instantiated_only_once_per_process {
                        return Err(err(
                            spec.fmu.span(),
                            format!(
                                "{} can be instantiated only once per process",
                                f.md.co_simulation.model_identifier
                            ),
                        ));
                    }
                    f.clone()
                }
                None => {
                    let f = Arc::new(
                        Fmu::load(&path).map_err(|e| err(spec.fmu.span(), format!("{e:#}")))?,
                    );
                    loaded.insert(key, f.clone());
                    f
                }
            };
            plans.push(InstancePlan {
                name: name.get_ref().clone(),
                fmu,
                k: *spec.decimation.get_ref() as u64,
                parameters: spec
                    .parameters
                    .iter()
                    .map(|(k, v)| (k.get_ref().clone(), k.span(), v.get_ref().clone(), v.span()))
                    .collect(),
                record: match &spec.record {
                    Some(r) => r.iter().map(|s| (s.get_ref().clone(), s.span())).collect(),
                    None => vec![("@outputs".to_string(), 0..0)],
                },
                debug_logging: spec.debug_logging,
                _p: Default::default(),
            });
        }
        let inst_index = |name: &str, span: Range<usize>| -> Result<usize> {
            plans.iter().position(|p| p.name == name).ok_or_else(|| {
                err(
                    span,
                    format!(
                        "unknown instance '{name}' (instances: {})",
                        plans
                            .iter()
                            .map(|p| p.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })
        };
        let mut connections = Vec::new();
        for c in &sc.connections {
            let fi = inst_index(&c.from.instance, c.span.clone())?;
            let ti = inst_index(&c.to.instance, c.span.clone())?;
            connections.push((
                fi,
                c.from.variable.clone(),
                ti,
                c.to.variable.clone(),
                c.span.clone(),
            ));
        }
        let mut events = Vec::new();
        for e in &sc.events {
            let r = VarRef::parse(e.set.get_ref()).ok_or_else(|| {
                err(
                    e.set.span(),
                    format!("'{}' is not 'instance.variable'", e.set.get_ref()),
                )
            })?;
            let i = inst_index(&r.instance, e.set.span())?;
            events.push((
                *e.time.get_ref(),
                e.time.span(),
                i,
                r.variable,
                e.set.span(),
                e.value.get_ref().clone(),
                e.value.span(),
            ));
        }
        let mut probes = Vec::new();
        for p in &sc.probes {
            let lin = parse_linear(p.expr.get_ref()).map_err(|e| {
                err(
                    p.expr.span(),
                    format!("probe '{}': {e:#}", p.name.get_ref()),
                )
            })?;
            let mut terms = Vec::new();
            for (c, r) in lin.terms {
                let i = inst_index(&r.instance, p.expr.span())?;
                terms.push((c, i, r.variable));
            }
            probes.push((p.name.get_ref().clone(), p.expr.span(), lin.constant, terms));
        }
        let mut extra_records = Vec::new();
        for m in &sc.metrics {
            if sc
                .probes
                .iter()
                .any(|p| p.name.get_ref() == m.signal.get_ref())
            {
                continue;
            }
            let r = VarRef::parse(m.signal.get_ref()).ok_or_else(|| {
                err(
                    m.signal.span(),
                    format!(
                        "metric signal '{}' is neither a probe nor 'instance.variable'",
                        m.signal.get_ref()
                    ),
                )
            })?;
            let i = inst_index(&r.instance, m.signal.span())?;
            extra_records.push((i, r.variable, m.signal.span()));
        }
        for (i, v, span) in extra_records {
            plans[i].record.push((v, span));
        }
        let stop = stop_override.unwrap_or(sc.stop_time);
        if stop <= sc.start_time {
            bail!("stop time {stop} is not after start time {}", sc.start_time);
        }
        Self::build(
            plans,
            connections,
            events,
            probes,
            sc.start_time,
            stop,
            sc.step,
            sc.tolerance,
            err,
        )
    }

    /// One FMU alone, the way `fmpy.simulate_fmu` runs it: default experiment (or the given
    /// stop time and step), inputs at their start values, all outputs recorded.
    pub fn single(path: &Path, stop: Option<f64>, step: Option<f64>) -> Result<Self> {
        let fmu = Arc::new(Fmu::load(path)?);
        let de = fmu.md.default_experiment.unwrap_or_default();
        let start = de.start_time.unwrap_or(0.0);
        let stop = stop.or(de.stop_time).unwrap_or(start + 1.0);
        let step = match step.or(de.step_size) {
            Some(h) => h,
            None => bail!(
                "{}: no DefaultExperiment stepSize; give --step",
                path.display()
            ),
        };
        let name = fmu.md.co_simulation.model_identifier.clone();
        let plan = InstancePlan {
            name,
            fmu,
            k: 1,
            parameters: vec![],
            record: vec![("@outputs".into(), 0..0)],
            debug_logging: false,
            _p: Default::default(),
        };
        let err: ErrAt = &|_, msg| anyhow!(msg);
        Self::build(
            vec![plan],
            vec![],
            vec![],
            vec![],
            start,
            stop,
            step,
            de.tolerance,
            err,
        )
    }

    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn build(
        plans: Vec<InstancePlan>,
        connections: Vec<(usize, String, usize, String, Range<usize>)>,
        events: Vec<(
            f64,
            Range<usize>,
            usize,
            String,
            Range<usize>,
            Value,
            Range<usize>,
        )>,
        probes: Vec<(String, Range<usize>, f64, Vec<(f64, usize, String)>)>,
        t0: f64,
        stop: f64,
        h: f64,
        tolerance: Option<f64>,
        err: ErrAt,
    ) -> Result<Self> {
        if h.is_nan() || h <= 0.0 {
            bail!("step must be positive");
        }
        let n_stop = ((stop - t0) / h + 1e-6).floor() as u64;
        if n_stop == 0 {
            bail!("stop time {stop} is less than one step ({h} s) after the start {t0}");
        }
        let mut store: Vec<f64> = Vec::new();
        let mut slot_of: HashMap<(usize, u32, ValueType), usize> = HashMap::new();
        let mut slot = |i: usize, v: &Variable, store: &mut Vec<f64>| -> usize {
            *slot_of
                .entry((i, v.value_reference, v.var_type.value_type()))
                .or_insert_with(|| {
                    store.push(
                        v.start
                            .as_deref()
                            .and_then(|s| parse_start(s).ok())
                            .unwrap_or(0.0),
                    );
                    store.len() - 1
                })
        };

        // ---- connections: existence, causality, type, unit ----
        struct Conn {
            from: (usize, usize),
            to: (usize, usize),
        }
        let mut conns = Vec::new();
        let mut driven: HashMap<(usize, usize), String> = HashMap::new();
        for (fi, fv, ti, tv, span) in &connections {
            let (fp, tp) = (&plans[*fi], &plans[*ti]);
            let from = find_var(&fp.fmu.md, &fp.name, fv, span.clone(), err)?;
            let to = find_var(&tp.fmu.md, &tp.name, tv, span.clone(), err)?;
            let cname = format!("{}.{} -> {}.{}", fp.name, fv, tp.name, tv);
            if from.causality != Causality::Output {
                return Err(err(
                    span.clone(),
                    format!(
                        "connection {cname}: source {}.{fv} is {} (must be an output)",
                        fp.name,
                        from.causality.with_article()
                    ),
                ));
            }
            if to.causality != Causality::Input {
                return Err(err(
                    span.clone(),
                    format!(
                        "connection {cname}: destination {}.{tv} is {} (must be an input)",
                        tp.name,
                        to.causality.with_article()
                    ),
                ));
            }
            if from.var_type.value_type() != to.var_type.value_type() {
                return Err(err(
                    span.clone(),
                    format!(
                        "connection {cname}: type mismatch ({} -> {})",
                        from.var_type.as_str(),
                        to.var_type.as_str()
                    ),
                ));
            }
            if from.var_type == VarType::String {
                return Err(err(
                    span.clone(),
                    format!("connection {cname}: String connections are not supported"),
                ));
            }
            // A variable without a unit (a generic block such as StateSpace)
            // carries whatever it is wired to; two declared units must agree.
            if from.unit.is_some() && to.unit.is_some() && from.unit != to.unit {
                return Err(err(
                    span.clone(),
                    format!(
                        "connection {cname}: unit mismatch ({} -> {})",
                        from.unit.as_deref().unwrap_or("no unit"),
                        to.unit.as_deref().unwrap_or("no unit")
                    ),
                ));
            }
            let fidx = fp.fmu.md.index_of(fv).unwrap();
            let tidx = tp.fmu.md.index_of(tv).unwrap();
            if let Some(prev) = driven.insert((*ti, tidx), cname.clone()) {
                return Err(err(
                    span.clone(),
                    format!("{}.{tv} is driven twice ({prev}; {cname})", tp.name),
                ));
            }
            conns.push(Conn {
                from: (*fi, fidx),
                to: (*ti, tidx),
            });
        }

        // ---- evaluation order (topological sort of the variable graph) ----
        #[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
        enum Node {
            Out(usize, usize),
            In(usize, usize),
        }
        let mut nodes: Vec<Node> = Vec::new();
        let mut node_ix: HashMap<Node, usize> = HashMap::new();
        let mut add = |n: Node, nodes: &mut Vec<Node>| -> usize {
            *node_ix.entry(n).or_insert_with(|| {
                nodes.push(n);
                nodes.len() - 1
            })
        };
        let mut edges: Vec<(usize, usize)> = Vec::new();
        for c in &conns {
            let a = add(Node::Out(c.from.0, c.from.1), &mut nodes);
            let b = add(Node::In(c.to.0, c.to.1), &mut nodes);
            edges.push((a, b));
        }
        // Feedthrough edges: connected input → connected output of the same instance.
        let snapshot = nodes.clone();
        for &o in &snapshot {
            if let Node::Out(i, ov) = o {
                let deps = plans[i].fmu.md.output_dependencies(ov);
                for &inp in &snapshot {
                    if let Node::In(j, iv) = inp {
                        if j == i && deps.contains(&iv) {
                            edges.push((node_ix[&inp], node_ix[&o]));
                        }
                    }
                }
            }
        }
        let nn = nodes.len();
        let mut indeg = vec![0usize; nn];
        let mut succ = vec![Vec::new(); nn];
        for &(a, b) in &edges {
            indeg[b] += 1;
            succ[a].push(b);
        }
        let mut ready: Vec<usize> = (0..nn).filter(|&v| indeg[v] == 0).collect();
        ready.reverse();
        let mut order = Vec::new();
        while let Some(v) = ready.pop() {
            order.push(v);
            for &s in &succ[v] {
                indeg[s] -= 1;
                if indeg[s] == 0 {
                    ready.push(s);
                }
            }
        }
        let vname = |n: Node| match n {
            Node::Out(i, v) | Node::In(i, v) => {
                format!("{}.{}", plans[i].name, plans[i].fmu.md.variables[v].name)
            }
        };
        if order.len() < nn {
            // Walk predecessors inside the remaining subgraph until a node repeats.
            let remaining: Vec<bool> = (0..nn).map(|v| indeg[v] > 0).collect();
            let mut pred = vec![Vec::new(); nn];
            for &(a, b) in &edges {
                if remaining[a] && remaining[b] {
                    pred[b].push(a);
                }
            }
            let mut v = (0..nn).find(|&v| remaining[v]).unwrap();
            let mut seen = vec![usize::MAX; nn];
            let mut path = Vec::new();
            while seen[v] == usize::MAX {
                seen[v] = path.len();
                path.push(v);
                v = pred[v][0];
            }
            let mut cycle: Vec<usize> = path[seen[v]..].to_vec();
            cycle.reverse();
            let mut names: Vec<String> = cycle.iter().map(|&v| vname(nodes[v])).collect();
            names.push(names[0].clone());
            bail!(
                "algebraic loop: {} (each output depends directly on the input before it; \
                 break it with an FMU whose output has dependencies=\"\")",
                names.join(" -> ")
            );
        }

        // ---- instantiate, set parameters ----
        let mut insts = Vec::new();
        let mut layout = Layout {
            instances: Vec::new(),
            channels: Vec::new(),
            probes: Vec::new(),
            start_time: t0,
            step: h,
            steps: n_stop,
        };
        let mut channel_slots = Vec::new();
        let mut fmus = Vec::new();
        for (i, p) in plans.iter().enumerate() {
            let md = &p.fmu.md;
            let mut instance = p
                .fmu
                .instantiate(&p.name, p.debug_logging)
                .with_context(|| format!("instantiating '{}'", p.name))?;
            let n_end = n_stop.div_ceil(p.k) * p.k;
            let stop_i = t0 + n_end as f64 * h;
            instance.setup_experiment(tolerance, t0, Some(stop_i.max(stop)))?;
            for (name, nspan, value, vspan) in &p.parameters {
                let v = find_var(md, &p.name, name, nspan.clone(), err)?;
                let settable = matches!(v.causality, Causality::Parameter | Causality::Input)
                    && v.variability != Variability::Constant;
                if !settable {
                    return Err(err(
                        nspan.clone(),
                        format!(
                            "{}.{name} is a {} {} and cannot be set",
                            p.name,
                            v.variability.as_str(),
                            v.causality.as_str()
                        ),
                    ));
                }
                let (x, s) =
                    value_for(v, value, &format!("{}.{name}", p.name), vspan.clone(), err)?;
                set_value(
                    &mut instance,
                    v.var_type,
                    v.value_reference,
                    x,
                    s.as_deref(),
                )?;
                if v.var_type != VarType::String {
                    let sl = slot(i, v, &mut store);
                    store[sl] = x;
                }
            }
            // Recorded channels: fmpy's column order (Real, Integer, Boolean; model order).
            let mut rec: Vec<usize> = Vec::new();
            for (sel, span) in &p.record {
                let add_all = |c: Causality, rec: &mut Vec<usize>| {
                    for ix in md.with_causality(c) {
                        if !rec.contains(&ix) && md.variables[ix].var_type != VarType::String {
                            rec.push(ix);
                        }
                    }
                };
                match sel.as_str() {
                    "@outputs" => add_all(Causality::Output, &mut rec),
                    "@inputs" => add_all(Causality::Input, &mut rec),
                    "@parameters" => add_all(Causality::Parameter, &mut rec),
                    name => {
                        let v = find_var(md, &p.name, name, span.clone(), err)?;
                        if v.var_type == VarType::String {
                            return Err(err(
                                span.clone(),
                                format!(
                                    "{}.{name} is a String: only numbers can be recorded",
                                    p.name
                                ),
                            ));
                        }
                        let ix = md.index_of(name).unwrap();
                        if !rec.contains(&ix) {
                            rec.push(ix);
                        }
                    }
                }
            }
            let type_rank = |t: VarType| match t.value_type() {
                ValueType::Real => 0,
                ValueType::Integer => 1,
                _ => 2,
            };
            rec.sort_by_key(|&ix| (type_rank(md.variables[ix].var_type), ix));
            let mut reads = Transfer::default();
            for &ix in &rec {
                let v = &md.variables[ix];
                let sl = slot(i, v, &mut store);
                reads.push(v.var_type, v.value_reference, sl);
                layout.channels.push(Channel {
                    instance: i,
                    variable: v.name.clone(),
                    causality: v.causality,
                    var_type: v.var_type,
                    unit: v.unit.clone(),
                    description: v.description.clone(),
                });
                channel_slots.push(sl);
            }
            layout.instances.push(InstanceInfo {
                name: p.name.clone(),
                decimation: p.k,
                model_identifier: md.co_simulation.model_identifier.clone(),
                outputs: md
                    .with_causality(Causality::Output)
                    .map(|ix| md.variables[ix].name.clone())
                    .collect(),
            });
            insts.push(Inst {
                name: p.name.clone(),
                instance,
                k: p.k,
                reads,
            });
            fmus.push(p.fmu.clone());
        }

        // ---- probes ----
        let mut probe_defs = Vec::new();
        for (name, span, constant, terms) in &probes {
            let mut t = Vec::new();
            for (c, i, var) in terms {
                let p = &plans[*i];
                let v = find_var(&p.fmu.md, &p.name, var, span.clone(), err)?;
                if v.var_type == VarType::String {
                    return Err(err(
                        span.clone(),
                        format!("probe '{name}': {}.{var} is a String", p.name),
                    ));
                }
                let sl = slot(*i, v, &mut store);
                if !insts[*i].reads.real.slots.contains(&sl)
                    && !insts[*i].reads.integer.slots.contains(&sl)
                    && !insts[*i].reads.boolean.slots.contains(&sl)
                {
                    insts[*i].reads.push(v.var_type, v.value_reference, sl);
                }
                t.push((*c, sl));
            }
            layout.probes.push(name.clone());
            probe_defs.push(Probe {
                constant: *constant,
                terms: t,
            });
        }

        // ---- ops in evaluation order, merged per instance ----
        let mut ops: Vec<Op> = Vec::new();
        for &v in &order {
            let (kind, i, var) = match nodes[v] {
                Node::Out(i, var) => (OpKind::Read, i, var),
                Node::In(i, var) => (OpKind::Write, i, var),
            };
            let md = &plans[i].fmu.md;
            let variable = &md.variables[var];
            let sl = slot(i, variable, &mut store);
            let merge = matches!(ops.last(), Some(o) if o.inst == i && std::mem::discriminant(&o.kind) == std::mem::discriminant(&kind));
            if !merge {
                ops.push(Op {
                    kind,
                    inst: i,
                    transfer: Transfer::default(),
                    sources: Vec::new(),
                });
            }
            let op = ops.last_mut().unwrap();
            op.transfer
                .push(variable.var_type, variable.value_reference, sl);
        }
        // For writes: the source slot of each destination, in the transfer's (per type) order.
        for op in &mut ops {
            if let OpKind::Write = op.kind {
                let mut srcs = Vec::new();
                for b in [
                    &op.transfer.real,
                    &op.transfer.integer,
                    &op.transfer.boolean,
                ] {
                    for &dst in &b.slots {
                        srcs.push(dst);
                    }
                }
                op.sources = srcs;
            }
        }
        // Map destination slot → source slot.
        let mut src_of_slot: HashMap<usize, usize> = HashMap::new();
        for c in &conns {
            let tv = &plans[c.to.0].fmu.md.variables[c.to.1];
            let fv = &plans[c.from.0].fmu.md.variables[c.from.1];
            let d = slot(c.to.0, tv, &mut store);
            let s = slot(c.from.0, fv, &mut store);
            src_of_slot.insert(d, s);
        }
        for op in &mut ops {
            for s in op.sources.iter_mut() {
                *s = src_of_slot[s];
            }
        }

        // ---- events ----
        let mut evs = Vec::new();
        for (time, tspan, i, var, vspan_name, value, vspan) in events {
            let p = &plans[i];
            let v = find_var(&p.fmu.md, &p.name, &var, vspan_name.clone(), err)?;
            let ok = v.causality == Causality::Input
                || (v.causality == Causality::Parameter && v.variability == Variability::Tunable);
            if !ok {
                return Err(err(
                    vspan_name,
                    format!(
                        "event sets {}.{var}, a {} {}: only inputs and tunable parameters can change during a run",
                        p.name,
                        v.variability.as_str(),
                        v.causality.as_str()
                    ),
                ));
            }
            let ix = p.fmu.md.index_of(&var).unwrap();
            if let Some(c) = driven.get(&(i, ix)) {
                return Err(err(
                    vspan_name,
                    format!(
                        "event sets {}.{var}, which is driven by connection {c}",
                        p.name
                    ),
                ));
            }
            let (x, s) = value_for(v, &value, &format!("{}.{var}", p.name), vspan, err)?;
            if time < t0 {
                return Err(err(
                    tspan,
                    format!("event time {time} is before the start time {t0}"),
                ));
            }
            let n = ((time - t0) / h - 1e-9).ceil().max(0.0) as u64;
            if n > n_stop {
                eprintln!("warning: event setting {}.{var} at t = {time} s is after the stop time; ignored", p.name);
                continue;
            }
            evs.push(Event {
                n,
                inst: i,
                var_type: v.var_type,
                vr: v.value_reference,
                value: x,
                string: s,
            });
        }
        evs.sort_by_key(|e| e.n);
        let nslots = store.len();
        Ok(Self {
            layout,
            insts,
            ops,
            events: evs,
            probes: probe_defs,
            store,
            channel_slots,
            t0,
            h,
            n_stop,
            scratch_f: vec![0.0; nslots],
            scratch_i: vec![0; nslots],
            scratch_b: vec![false; nslots],
            _fmus: fmus,
        })
    }

    /// The channels and probes every row will carry.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Initialize, step to the stop time and feed every communication point to `sinks`.
    /// `progress` is called with the base step index now and then.
    pub fn run(
        &mut self,
        sinks: &mut [&mut dyn Sink],
        progress: &mut dyn FnMut(u64),
    ) -> Result<RunStats, RunError> {
        let mut stats = RunStats {
            base_steps: 0,
            fmu_steps: 0,
            end_time: self.t0,
        };
        let result = self.run_inner(sinks, progress, &mut stats);
        let mut finish_err = None;
        for s in sinks.iter_mut() {
            if let Err(e) = s.finish() {
                finish_err.get_or_insert(e);
            }
        }
        match (result, finish_err) {
            (Ok(()), None) => Ok(stats),
            (Err(e), _) => Err(RunError { stats, error: e }),
            (Ok(()), Some(e)) => Err(RunError { stats, error: e }),
        }
    }

    fn run_inner(
        &mut self,
        sinks: &mut [&mut dyn Sink],
        progress: &mut dyn FnMut(u64),
        stats: &mut RunStats,
    ) -> Result<()> {
        let t0 = self.t0;
        for inst in &mut self.insts {
            inst.instance
                .enter_initialization_mode()
                .map_err(|e| at_time(e, t0))?;
        }
        for inst in &mut self.insts {
            inst.instance
                .exit_initialization_mode()
                .map_err(|e| at_time(e, t0))?;
        }
        let mut next_event = 0;
        let mut fresh = vec![false; self.insts.len()];
        let mut row = vec![0.0; self.channel_slots.len() + self.probes.len()];
        for n in 0..=self.n_stop {
            let t = self.t0 + n as f64 * self.h;
            for (i, inst) in self.insts.iter().enumerate() {
                fresh[i] = n % inst.k == 0;
            }
            while next_event < self.events.len() && self.events[next_event].n == n {
                let e = &self.events[next_event];
                let inst = &mut self.insts[e.inst];
                set_value(
                    &mut inst.instance,
                    e.var_type,
                    e.vr,
                    e.value,
                    e.string.as_deref(),
                )
                .map_err(|x| at_time_any(x, t))?;
                next_event += 1;
            }
            for op in &self.ops {
                if !fresh[op.inst] {
                    continue;
                }
                let inst = &mut self.insts[op.inst];
                match op.kind {
                    OpKind::Read => read(
                        &mut inst.instance,
                        &op.transfer,
                        &mut self.store,
                        &mut self.scratch_f,
                        &mut self.scratch_i,
                        &mut self.scratch_b,
                    )
                    .map_err(|e| at_time(e, t))?,
                    OpKind::Write => {
                        for (d, s) in [
                            &op.transfer.real,
                            &op.transfer.integer,
                            &op.transfer.boolean,
                        ]
                        .into_iter()
                        .flat_map(|b| b.slots.iter())
                        .zip(op.sources.iter())
                        {
                            self.store[*d] = self.store[*s];
                        }
                        write(
                            &mut inst.instance,
                            &op.transfer,
                            &self.store,
                            &mut self.scratch_f,
                            &mut self.scratch_i,
                            &mut self.scratch_b,
                        )
                        .map_err(|e| at_time(e, t))?
                    }
                }
            }
            for (i, inst) in self.insts.iter_mut().enumerate() {
                if fresh[i] {
                    read(
                        &mut inst.instance,
                        &inst.reads,
                        &mut self.store,
                        &mut self.scratch_f,
                        &mut self.scratch_i,
                        &mut self.scratch_b,
                    )
                    .map_err(|e| at_time(e, t))?;
                }
            }
            let nc = self.channel_slots.len();
            for (c, &s) in self.channel_slots.iter().enumerate() {
                row[c] = self.store[s];
            }
            for (p, probe) in self.probes.iter().enumerate() {
                row[nc + p] = probe.constant
                    + probe
                        .terms
                        .iter()
                        .map(|(c, s)| c * self.store[*s])
                        .sum::<f64>();
            }
            let r = Row {
                n,
                time: t,
                values: &row,
                fresh: &fresh,
            };
            for s in sinks.iter_mut() {
                s.row(&r)?;
            }
            stats.base_steps = n;
            stats.end_time = t;
            if n % 256 == 0 {
                progress(n);
            }
            if n == self.n_stop {
                break;
            }
            for (i, inst) in self.insts.iter_mut().enumerate() {
                if fresh[i] {
                    let hk = inst.k as f64 * self.h;
                    inst.instance.do_step(t, hk).map_err(|e| at_time(e, t))?;
                    stats.fmu_steps += 1;
                }
            }
        }
        progress(self.n_stop);
        for inst in &mut self.insts {
            let t = stats.end_time;
            inst.instance.terminate().map_err(|e| at_time(e, t))?;
        }
        Ok(())
    }

    /// Names of the instances, in layout order.
    pub fn instance_names(&self) -> Vec<&str> {
        self.insts.iter().map(|i| i.name.as_str()).collect()
    }
}

fn at_time(e: FmiError, t: f64) -> anyhow::Error {
    anyhow!("{e} at t = {t} s")
}

fn at_time_any(e: anyhow::Error, t: f64) -> anyhow::Error {
    anyhow!("{e:#} at t = {t} s")
}

fn set_value(inst: &mut Instance, t: VarType, vr: u32, x: f64, s: Option<&str>) -> Result<Status> {
    Ok(match t.value_type() {
        ValueType::Real => inst.set(&[vr], &[x])?,
        ValueType::Integer => inst.set(&[vr], &[x as i32])?,
        ValueType::Boolean => inst.set(&[vr], &[x != 0.0])?,
        ValueType::String => inst.set(&[vr], &[s.unwrap_or("").to_string()])?,
    })
}

fn read(
    inst: &mut Instance,
    t: &Transfer,
    store: &mut [f64],
    sf: &mut [f64],
    si: &mut [i32],
    sb: &mut [bool],
) -> Result<(), FmiError> {
    let n = t.real.vrs.len();
    if n > 0 {
        inst.get(&t.real.vrs, &mut sf[..n])?;
        for (k, &s) in t.real.slots.iter().enumerate() {
            store[s] = sf[k];
        }
    }
    let n = t.integer.vrs.len();
    if n > 0 {
        inst.get(&t.integer.vrs, &mut si[..n])?;
        for (k, &s) in t.integer.slots.iter().enumerate() {
            store[s] = si[k] as f64;
        }
    }
    let n = t.boolean.vrs.len();
    if n > 0 {
        inst.get(&t.boolean.vrs, &mut sb[..n])?;
        for (k, &s) in t.boolean.slots.iter().enumerate() {
            store[s] = sb[k] as i32 as f64;
        }
    }
    Ok(())
}

fn write(
    inst: &mut Instance,
    t: &Transfer,
    store: &[f64],
    sf: &mut [f64],
    si: &mut [i32],
    sb: &mut [bool],
) -> Result<(), FmiError> {
    let n = t.real.vrs.len();
    if n > 0 {
        for (k, &s) in t.real.slots.iter().enumerate() {
            sf[k] = store[s];
        }
        inst.set(&t.real.vrs, &sf[..n])?;
    }
    let n = t.integer.vrs.len();
    if n > 0 {
        for (k, &s) in t.integer.slots.iter().enumerate() {
            si[k] = store[s] as i32;
        }
        inst.set(&t.integer.vrs, &si[..n])?;
    }
    let n = t.boolean.vrs.len();
    if n > 0 {
        for (k, &s) in t.boolean.slots.iter().enumerate() {
            sb[k] = store[s] != 0.0;
        }
        inst.set(&t.boolean.vrs, &sb[..n])?;
    }
    Ok(())
}
