//! OSP-IS folder (`DIR/OspSystemStructure.xml`) → [`Scenario`], the same value the TOML parser
//! and the SSP import produce, so `auv-cosim run DIR` goes through the same checks and master.
//!
//! The file is read into serde document types that follow libcosim's `OspSystemStructure.xsd`
//! (version 0.1): `StartTime` (default 0), `EndTime` (required here: the run needs a stop time),
//! `BaseStepSize` (default 0.1 s, as libcosim), `Algorithm` (`fixedStep`, the default, runs as
//! our `jacobi`, which is what libcosim's fixed-step algorithm does), `Simulators` (`source` a
//! path or `file:` URI relative to the file, `stepSize` a whole multiple of the base step,
//! `InitialValues` of type Real, Integer, Boolean or String), `VariableConnection`s (directed by
//! causality as libcosim does: from the end that is an output or calculated parameter) and
//! `VariableGroupConnection`s, whose groups come from `<modelName>_OspModelDescription.xml`
//! beside the FMU or else beside the file, as libcosim looks them up: two connected groups
//! connect their nested groups pair by pair, then their variables pair by pair.
//!
//! Every element or attribute the types do not declare (functions, signal connections, the
//! ECCO configuration, anything unknown) is an error at its `line:col`: the serde error's
//! element path is looked up in a span tree of the same text ([`super::xml`]).
//!
//! OSP-IS has no events; the events `export --osp` writes go into a libcosim scenario file
//! beside the structure (`<name>.scenario.json`). When the folder holds one, its `override`
//! events become the scenario's events and its stem the scenario's name (cosim-cli loads such
//! a file only with `--scenario`).

use super::import::empty;
use super::xml::{self, Element};
use super::{read_model_description, uri_decode, OSP_IS_NS};
use crate::model_description::{Causality, ModelDescription};
use crate::scenario::{
    Algorithm, ConnectionSpec, InstanceSpec, RawEvent, Scenario, ScenarioError, Value, VarRef,
};
use anyhow::{Context, Result};
use serde::Deserialize;
use serde_spanned::Spanned;
use std::collections::{BTreeMap, HashMap};
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The file name libcosim reads from an OSP-IS folder.
pub const FILE_NAME: &str = "OspSystemStructure.xml";

/// `<OspSystemStructure>`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SystemStructure {
    #[serde(rename = "@version")]
    version: String,
    /// The namespace declarations and schema location OSP tools write on the root.
    #[serde(rename = "@xmlns", default)]
    _xmlns: Option<String>,
    #[serde(rename = "@xmlns:xsi", default)]
    _xmlns_xsi: Option<String>,
    #[serde(rename = "@schemaLocation", default)]
    _schema_location: Option<String>,
    #[serde(rename = "StartTime")]
    start_time: Option<f64>,
    #[serde(rename = "EndTime")]
    end_time: Option<f64>,
    #[serde(rename = "BaseStepSize")]
    base_step_size: Option<f64>,
    #[serde(rename = "Algorithm")]
    algorithm: Option<String>,
    #[serde(rename = "Simulators")]
    simulators: Simulators,
    #[serde(rename = "Connections", default)]
    connections: Connections,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Simulators {
    #[serde(rename = "Simulator", default)]
    simulator: Vec<Simulator>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Simulator {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "@stepSize")]
    step_size: Option<f64>,
    #[serde(rename = "InitialValues", default)]
    initial_values: InitialValues,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct InitialValues {
    #[serde(rename = "InitialValue", default)]
    initial_value: Vec<InitialValue>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct InitialValue {
    #[serde(rename = "@variable")]
    variable: String,
    #[serde(rename = "$value")]
    value: TypedValue,
}

/// The value element of an `<InitialValue>`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
enum TypedValue {
    Real {
        #[serde(rename = "@value")]
        value: f64,
    },
    Integer {
        #[serde(rename = "@value")]
        value: i32,
    },
    /// `xs:boolean`: `true`, `false`, `1` or `0`.
    Boolean {
        #[serde(rename = "@value")]
        value: String,
    },
    String {
        #[serde(rename = "@value")]
        value: String,
    },
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct Connections {
    #[serde(rename = "$value", default)]
    list: Vec<Connection>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
enum Connection {
    VariableConnection {
        #[serde(rename = "@powerBond")]
        _power_bond: Option<String>,
        #[serde(rename = "Variable", default)]
        ends: Vec<Endpoint>,
    },
    VariableGroupConnection {
        #[serde(rename = "@powerBond")]
        _power_bond: Option<String>,
        #[serde(rename = "VariableGroup", default)]
        ends: Vec<Endpoint>,
    },
}

/// `<Variable>` / `<VariableGroup>` of a connection.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Endpoint {
    #[serde(rename = "@simulator")]
    simulator: String,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@causality")]
    _causality: Option<String>,
}

/// A variable group of an OSP model description: its name, its variables in order, its
/// nested groups in order.
#[derive(Debug, Clone)]
struct Group {
    name: String,
    variables: Vec<String>,
    groups: Vec<Group>,
}

impl Group {
    /// The group `name` among `groups`: a top-level one, else the first nested one found
    /// depth first (libcosim's lookup).
    fn find<'a>(groups: &'a [Group], name: &str) -> Option<&'a Group> {
        groups
            .iter()
            .find(|g| g.name == name)
            .or_else(|| groups.iter().find_map(|g| Self::find(&g.groups, name)))
    }
}

/// Read `path`: an OSP-IS folder or its `OspSystemStructure.xml`.
pub fn load(path: &Path) -> Result<Scenario> {
    let file = if path.is_dir() {
        path.join(FILE_NAME)
    } else {
        path.to_path_buf()
    };
    let text = std::fs::read_to_string(&file)
        .with_context(|| format!("cannot read the OSP-IS file {}", file.display()))?;
    let dir = file.parent().unwrap_or(Path::new(".")).to_path_buf();
    let tree = xml::parse(&text).with_context(|| format!("{}", file.display()))?;
    let r = Reader {
        sc: empty(&file, text),
        tree,
        dir,
        models: HashMap::new(),
    };
    r.read()
}

struct Reader {
    sc: Scenario,
    /// The same text as a span tree, for `line:col` of every element.
    tree: Element,
    dir: PathBuf,
    /// Per simulator: its FMU's model description and, once asked for, its variable groups.
    models: HashMap<String, (PathBuf, ModelDescription, Option<Vec<Group>>)>,
}

impl Reader {
    fn err(&self, span: Range<usize>, msg: impl Into<String>) -> ScenarioError {
        self.sc.error(span, msg.into())
    }

    /// The element at a serde error's `path` (`Simulators/Simulator[2]/InitialValues`): each
    /// step is the n-th child of that name (in a mixed list, the n-th child), as far as the
    /// tree has it.
    fn element_at(&self, path: &str) -> &Element {
        let mut el = &self.tree;
        for part in path
            .split('/')
            .filter(|p| !p.is_empty() && !p.starts_with('@'))
        {
            let (name, n) = match part.split_once('[') {
                Some((name, i)) => (name, i.trim_end_matches(']').parse::<usize>().unwrap_or(1)),
                None => (part, 1),
            };
            let nth_child = el.children.get(n - 1).filter(|c| c.name == name);
            match nth_child.or_else(|| el.children.iter().filter(|c| c.name == name).nth(n - 1)) {
                Some(c) => el = c,
                None => break,
            }
        }
        el
    }

    /// A document error at its line: an element or attribute the types do not declare is
    /// named as unsupported, at the element that holds it.
    fn document_error(&self, e: fmi2_schema::xml::XmlError) -> ScenarioError {
        let el = self.element_at(&e.path);
        let unknown = ["unknown field `", "unknown variant `"]
            .iter()
            .find_map(|p| e.message.split_once(p))
            .and_then(|(_, rest)| rest.split_once('`'))
            .map(|(name, _)| name);
        match unknown {
            Some(attr) if attr.starts_with('@') => self.err(
                el.span.clone(),
                format!(
                    "<{}>: attribute {} is not supported by auv-cosim's OSP-IS import",
                    el.qname,
                    &attr[1..]
                ),
            ),
            Some(name) => {
                let at = el.children.iter().find(|c| c.name == name).unwrap_or(el);
                self.err(
                    at.span.clone(),
                    format!("<{name}> is not supported by auv-cosim's OSP-IS import (it reads StartTime, EndTime, BaseStepSize, Algorithm, Simulators with InitialValues, VariableConnection and VariableGroupConnection)"),
                )
            }
            None => self.err(el.span.clone(), format!("{e}")),
        }
    }

    fn read(mut self) -> Result<Scenario> {
        if !self.tree.is(OSP_IS_NS, "OspSystemStructure") {
            return Err(self
                .err(
                    self.tree.span.clone(),
                    format!(
                        "the root element <{}> is not OspSystemStructure in namespace {OSP_IS_NS}",
                        self.tree.qname
                    ),
                )
                .into());
        }
        let doc: SystemStructure =
            fmi2_schema::xml::read(&self.sc.source).map_err(|e| self.document_error(e))?;
        let root = self.tree.span.clone();
        if doc.version != "0.1" {
            let msg = format!("OSP-IS version '{}' is not supported (0.1 is)", doc.version);
            return Err(self.err(root, msg).into());
        }
        let span_of = |name: &str| {
            let el = self.tree.children.iter().find(|c| c.name == name);
            el.map_or(root.clone(), |c| c.span.clone())
        };
        if let Some(a) = &doc.algorithm {
            if a.trim() != "fixedStep" {
                let msg = format!(
                    "algorithm '{}' is not run by auv-cosim: it runs fixedStep (as \"jacobi\", \
                     the way libcosim's fixed-step algorithm exchanges values; a TOML scenario \
                     may choose \"gauss-seidel\" instead)",
                    a.trim()
                );
                return Err(self.err(span_of("Algorithm"), msg).into());
            }
        }
        self.sc.algorithm = Algorithm::Jacobi;
        self.sc.start_time = doc.start_time.unwrap_or(0.0);
        self.sc.start_span = span_of("StartTime");
        self.sc.stop_time = doc.end_time.ok_or_else(|| {
            self.err(
                root.clone(),
                "no <EndTime>: auv-cosim needs the stop time of the run",
            )
        })?;
        self.sc.stop_span = span_of("EndTime");
        // libcosim's default base step.
        self.sc.step = doc.base_step_size.unwrap_or(0.1);
        self.sc.step_span = span_of("BaseStepSize");
        if !(self.sc.step > 0.0 && self.sc.step.is_finite()) {
            let msg = format!(
                "BaseStepSize {} is not a positive number of seconds",
                self.sc.step
            );
            return Err(self.err(self.sc.step_span.clone(), msg).into());
        }
        let simulators = self.tree.child(OSP_IS_NS, "Simulators").cloned();
        let simulators = simulators.map(|s| s.children).unwrap_or_default();
        if doc.simulators.simulator.is_empty() {
            let msg = "the system has no <Simulator>";
            return Err(self.err(span_of("Simulators"), msg).into());
        }
        for (s, el) in doc.simulators.simulator.iter().zip(&simulators) {
            self.simulator(s, el)?;
        }
        // Instances in name order, as the TOML table gives them.
        self.sc
            .instances
            .sort_by(|a, b| a.0.get_ref().cmp(b.0.get_ref()));
        let connections = self.tree.child(OSP_IS_NS, "Connections").cloned();
        let connections = connections.map(|c| c.children).unwrap_or_default();
        for (c, el) in doc.connections.list.iter().zip(&connections) {
            self.connection(c, el.span.clone())?;
        }
        let events = self.events()?;
        let sc = self.sc.checked(None, events, Vec::new())?;
        Ok(sc.with_manoeuvres(&[])?)
    }

    fn simulator(&mut self, s: &Simulator, el: &Element) -> Result<()> {
        let span = el.span.clone();
        if s.name.is_empty() || s.name.contains('.') {
            let msg = format!(
                "simulator name '{}' must be non-empty and contain no '.'",
                s.name
            );
            return Err(self.err(span, msg).into());
        }
        if self.models.contains_key(&s.name) {
            let msg = format!("two simulators are named '{}'", s.name);
            return Err(self.err(span, msg).into());
        }
        let fmu = self.resolve(&s.source, span.clone())?;
        let md =
            read_model_description(&fmu).map_err(|e| self.err(span.clone(), format!("{e:#}")))?;
        let decimation = match s.step_size {
            Some(h) => super::decimation(h, self.sc.step).map_err(|m| self.err(span.clone(), m))?,
            None => 1,
        };
        let values: Vec<&Element> = el
            .children
            .iter()
            .filter(|c| c.name == "InitialValues")
            .flat_map(|c| &c.children)
            .collect();
        let mut parameters = BTreeMap::new();
        for (v, vel) in s.initial_values.initial_value.iter().zip(values) {
            let vspan = vel
                .children
                .first()
                .map_or(vel.span.clone(), |c| c.span.clone());
            let value = match &v.value {
                TypedValue::Real { value } => Value::Float(*value),
                TypedValue::Integer { value } => Value::Int(*value as i64),
                TypedValue::Boolean { value } => Value::Bool(match value.trim() {
                    "true" | "1" => true,
                    "false" | "0" => false,
                    other => {
                        let msg = format!("'{other}' is not an xs:boolean");
                        return Err(self.err(vspan, msg).into());
                    }
                }),
                TypedValue::String { value } => Value::Str(value.clone()),
            };
            let key = Spanned::new(vel.span.clone(), v.variable.clone());
            // A later value of the same variable wins, as libcosim applies them in order.
            parameters.remove(&key);
            parameters.insert(key, Spanned::new(vspan, value));
        }
        let spec = InstanceSpec {
            fmu: Spanned::new(span.clone(), fmu.display().to_string()),
            decimation: Spanned::new(span.clone(), decimation),
            parameters,
            record: None,
            debug_logging: false,
            isolate: false,
            call_timeout: None,
            // An archive runs in the FMI version it declares.
            fmi: Spanned::new(0..0, 2),
        };
        self.sc
            .instances
            .push((Spanned::new(span, s.name.clone()), spec));
        self.models.insert(s.name.clone(), (fmu, md, None));
        Ok(())
    }

    /// A `source`: a path or `file:` URI, relative to the file's folder unless absolute.
    fn resolve(&self, source: &str, span: Range<usize>) -> Result<PathBuf, ScenarioError> {
        let path = match source.split_once(':') {
            Some(("file", rest)) => rest.trim_start_matches("//").to_string(),
            Some((scheme, _)) if scheme.len() > 1 => {
                return Err(self.err(
                    span,
                    format!("source '{source}': only file paths and file: URIs are supported"),
                ))
            }
            _ => source.to_string(),
        };
        let rel = uri_decode(&path).map_err(|e| self.err(span.clone(), format!("{e:#}")))?;
        let p = self.dir.join(&rel);
        if !p.is_file() {
            let msg = format!("source '{source}': no file {}", p.display());
            return Err(self.err(span, msg));
        }
        Ok(p)
    }

    fn causality(&self, end: &Endpoint, span: Range<usize>) -> Result<Causality, ScenarioError> {
        let (_, md, _) = self.models.get(&end.simulator).ok_or_else(|| {
            self.err(
                span.clone(),
                format!("no simulator named '{}'", end.simulator),
            )
        })?;
        md.variable(&end.name).map(|v| v.causality).ok_or_else(|| {
            self.err(
                span,
                format!(
                    "simulator '{}' ({}) has no variable '{}'",
                    end.simulator, md.model_name, end.name
                ),
            )
        })
    }

    /// `a` and `b` connected, from the end that is an output or calculated parameter.
    fn connect(&mut self, a: &Endpoint, b: &Endpoint, span: Range<usize>) -> Result<()> {
        let out = |c| matches!(c, Causality::Output | Causality::CalculatedParameter);
        let (from, to) = if out(self.causality(a, span.clone())?) {
            (a, b)
        } else {
            self.causality(b, span.clone())?;
            (b, a)
        };
        let r = |e: &Endpoint| VarRef {
            instance: e.simulator.clone(),
            variable: e.name.clone(),
        };
        self.sc.connections.push(ConnectionSpec {
            from: r(from),
            to: r(to),
            span,
        });
        Ok(())
    }

    fn connection(&mut self, c: &Connection, span: Range<usize>) -> Result<()> {
        let (ends, what) = match c {
            Connection::VariableConnection { ends, .. } => (ends, "Variable"),
            Connection::VariableGroupConnection { ends, .. } => (ends, "VariableGroup"),
        };
        let [a, b] = ends.as_slice() else {
            let msg = format!("a connection needs two <{what}> ends, not {}", ends.len());
            return Err(self.err(span, msg).into());
        };
        match c {
            Connection::VariableConnection { .. } => self.connect(a, b, span),
            Connection::VariableGroupConnection { .. } => {
                let ga = self.group(a, span.clone())?;
                let gb = self.group(b, span.clone())?;
                self.connect_groups(a, &ga, b, &gb, span)
            }
        }
    }

    /// Two groups connected: their nested groups pair by pair, then their variables pair by
    /// pair; the counts must agree.
    fn connect_groups(
        &mut self,
        a: &Endpoint,
        ga: &Group,
        b: &Endpoint,
        gb: &Group,
        span: Range<usize>,
    ) -> Result<()> {
        let mismatch = |what: &str, na: usize, nb: usize| {
            self.err(
                span.clone(),
                format!(
                    "variable group {}:{} has {na} {what}, {}:{} has {nb}: they cannot be connected",
                    a.simulator, ga.name, b.simulator, gb.name
                ),
            )
        };
        if ga.groups.len() != gb.groups.len() {
            return Err(mismatch("nested groups", ga.groups.len(), gb.groups.len()).into());
        }
        if ga.variables.len() != gb.variables.len() {
            return Err(mismatch("variables", ga.variables.len(), gb.variables.len()).into());
        }
        for (x, y) in ga.groups.iter().zip(&gb.groups) {
            self.connect_groups(a, x, b, y, span.clone())?;
        }
        for (x, y) in ga.variables.iter().zip(&gb.variables) {
            let end = |e: &Endpoint, name: &str| Endpoint {
                simulator: e.simulator.clone(),
                name: name.to_string(),
                _causality: None,
            };
            self.connect(&end(a, x), &end(b, y), span.clone())?;
        }
        Ok(())
    }

    /// The group an endpoint names, from its simulator's OSP model description.
    fn group(&mut self, end: &Endpoint, span: Range<usize>) -> Result<Group> {
        let Some((fmu, md, groups)) = self.models.get(&end.simulator) else {
            let msg = format!("no simulator named '{}'", end.simulator);
            return Err(self.err(span, msg).into());
        };
        let groups = match groups {
            Some(g) => g.clone(),
            None => {
                let name = format!("{}_OspModelDescription.xml", md.model_name);
                let beside_fmu = fmu.parent().unwrap_or(Path::new(".")).join(&name);
                let file = [beside_fmu, self.dir.join(&name)]
                    .into_iter()
                    .find(|p| p.is_file())
                    .ok_or_else(|| {
                        self.err(
                            span.clone(),
                            format!(
                                "simulator '{}': no {name} beside its FMU or in {} for its variable groups",
                                end.simulator,
                                self.dir.display()
                            ),
                        )
                    })?;
                let g = read_groups(&file)?;
                self.models
                    .get_mut(&end.simulator)
                    .expect("looked up above")
                    .2 = Some(g.clone());
                g
            }
        };
        Group::find(&groups, &end.name).cloned().ok_or_else(|| {
            let msg = format!(
                "simulator '{}' has no variable group '{}'",
                end.simulator, end.name
            );
            self.err(span, msg).into()
        })
    }

    /// The events of the one libcosim scenario file in the folder (none without one); its
    /// stem names the scenario, else the folder does.
    fn events(&mut self) -> Result<Vec<RawEvent>> {
        let mut files: Vec<PathBuf> = std::fs::read_dir(&self.dir)
            .with_context(|| format!("listing {}", self.dir.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.to_string_lossy().ends_with(".scenario.json"))
            .collect();
        files.sort();
        let folder = self.dir.canonicalize().unwrap_or(self.dir.clone());
        let stem = |p: &Path| {
            let n = p.file_name().map(|n| n.to_string_lossy().into_owned());
            n.map(|n| n.trim_end_matches(".scenario.json").to_string())
        };
        let name = match files.as_slice() {
            [one] => stem(one),
            _ => folder.file_name().map(|n| n.to_string_lossy().into_owned()),
        };
        let name = Some(Spanned::new(0..0, name.unwrap_or_else(|| "osp".into())));
        self.sc.name = self.sc.checked_name(name, &self.sc.path)?;
        match files.as_slice() {
            [] => Ok(Vec::new()),
            [one] => libcosim_events(one, self.sc.start_time, self.sc.stop_time),
            many => anyhow::bail!(
                "{}: {} libcosim scenario files ({}); auv-cosim applies one, so leave one",
                self.dir.display(),
                many.len(),
                many.iter()
                    .filter_map(|p| p.file_name())
                    .map(|n| n.to_string_lossy())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
}

/// The variable groups of an `OspModelDescription.xml`: every child of `<VariableGroups>` is a
/// group whose element name is its type (`Force`, `LinearVelocity`, `Generic`, ...); in a
/// group, `<Variable ref=.../>` is a variable and any other element a nested group.
fn read_groups(file: &Path) -> Result<Vec<Group>> {
    let at = || format!("{}", file.display());
    let text = std::fs::read_to_string(file).with_context(at)?;
    let root = xml::parse(&text).with_context(at)?;
    let line = |el: &Element| text[..el.span.start].matches('\n').count() + 1;
    fn group(el: &Element, line: &dyn Fn(&Element) -> usize) -> Result<Group> {
        let name = el
            .attr("name")
            .with_context(|| format!("line {}: <{}> has no name", line(el), el.qname))?;
        let mut g = Group {
            name: name.to_string(),
            variables: Vec::new(),
            groups: Vec::new(),
        };
        for c in &el.children {
            if c.name == "Variable" {
                let r = c
                    .attr("ref")
                    .with_context(|| format!("line {}: <{}> has no ref", line(c), c.qname))?;
                g.variables.push(r.to_string());
            } else {
                g.groups.push(group(c, line)?);
            }
        }
        Ok(g)
    }
    let groups = root.children.iter().find(|c| c.name == "VariableGroups");
    groups
        .map_or(&[][..], |g| &g.children[..])
        .iter()
        .map(|g| group(g, &line))
        .collect::<Result<_>>()
        .with_context(at)
}

/// A libcosim scenario file (`{"events": [{"time", "model", "variable", "action",
/// "value"}], "end"}`, times relative to the start) as events. Only `override` is an event
/// of ours; an `end` before the stop time would release the overrides, which our events never
/// do, so it is refused.
fn libcosim_events(file: &Path, start: f64, stop: f64) -> Result<Vec<RawEvent>> {
    let at = || format!("{}", file.display());
    let text = std::fs::read_to_string(file).with_context(at)?;
    let doc: serde_json::Value = serde_json::from_str(&text).with_context(at)?;
    if let Some(end) = doc.get("end").and_then(|e| e.as_f64()) {
        if start + end < stop {
            anyhow::bail!(
                "{}: the scenario ends at {} s, before the stop time {stop} s (auv-cosim keeps event values to the stop time)",
                at(),
                start + end
            );
        }
    }
    let events = doc.get("events").and_then(|e| e.as_array());
    let mut out = Vec::new();
    for (i, e) in events.into_iter().flatten().enumerate() {
        let fail = |what: &str| anyhow::anyhow!("{}: event {}: {what}", at(), i + 1);
        let field = |k: &str| e.get(k).ok_or_else(|| fail(&format!("no '{k}'")));
        let action = field("action")?.as_str().unwrap_or_default();
        if action != "override" {
            return Err(fail(&format!(
                "action '{action}' is not supported (override is: it sets the value from then on)"
            )));
        }
        let time = field("time")?
            .as_f64()
            .ok_or_else(|| fail("time is not a number"))?;
        let text = |k: &str| -> Result<String> {
            Ok(field(k)?
                .as_str()
                .ok_or_else(|| fail(&format!("'{k}' is not a string")))?
                .to_string())
        };
        let value = match field("value")? {
            serde_json::Value::Bool(b) => Value::Bool(*b),
            serde_json::Value::Number(n) if n.is_f64() => Value::Float(n.as_f64().unwrap_or(0.0)),
            serde_json::Value::Number(n) => {
                Value::Int(n.as_i64().ok_or_else(|| fail("value out of range"))?)
            }
            serde_json::Value::String(s) => Value::Str(s.clone()),
            _ => return Err(fail("value is not a number, boolean or string")),
        };
        out.push(RawEvent {
            time: Spanned::new(0..0, start + time),
            set: Spanned::new(0..0, format!("{}.{}", text("model")?, text("variable")?)),
            value: Spanned::new(0..0, value),
        });
    }
    Ok(out)
}
