//! SSP 1.0 archive → [`Scenario`], the same value the TOML parser produces.
//!
//! Read: the components (FMU co-simulation sources inside the archive), their connectors (the
//! connection endpoints must be declared there), inline and `.ssv` parameter bindings (later
//! bindings win, as SSP says), the connections, the default experiment's start and stop, the
//! base step from libcosim's `osp:FixedStepAlgorithm` and each component's step from
//! `osp:StepSizeHint` (a whole multiple of the base step: the decimation), and our own
//! `org.auv-cosim` annotations (record lists, tolerance, events, probes, metrics, plots). The
//! result goes through the TOML parser's checks (`Scenario::checked`); a scenario without plots (an
//! SSP from another tool) opens on the default plots, as a TOML file without `[[plots]]` does.
//!
//! Everything else that would change the run is an error naming the element: nested systems,
//! system connectors or system parameter bindings, signal dictionaries, parameter mappings,
//! connection transformations, unit conversions, non-FMU or model-exchange components.
//! Geometry, graphics, enumerations, units without conversion and foreign annotations are
//! ignored. The scenario's file is `FILE.ssp!/SystemStructure.ssd`, its text the SSD, and every
//! span points at the element it came from, so the master's checks report `line:col` in the SSD.

use super::xml::{self, Element};
use super::{
    parse_value, uri_decode, AUV_ANNOTATION, AUV_NS, OSP_ANNOTATION, OSP_NS, SSC_NS, SSD_NS, SSV_NS,
};
use crate::manoeuvre::spec::RawManoeuvre;
use crate::plots::PlotSpec;
use crate::scenario::{
    Algorithm, ConnectionSpec, InstanceSpec, MetricSpec, RawEvent, RawProbe, Scenario,
    ScenarioError, Value, VarRef,
};
use anyhow::{Context, Result};
use serde_spanned::Spanned;
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// An imported scenario and the directory holding the extracted archive (its FMUs).
pub struct Imported {
    pub scenario: Scenario,
    pub dir: tempfile::TempDir,
}

/// Read `path` (an `.ssp` archive).
pub fn load(path: &Path) -> Result<Imported> {
    let dir = crate::importer::extract_archive(path, "auv-cosim-ssp-", "reading SSP")?;
    let ssd_path = dir.path().join("SystemStructure.ssd");
    let text = std::fs::read_to_string(&ssd_path)
        .with_context(|| format!("{}: no SystemStructure.ssd at the root", path.display()))?;
    let name = path.file_stem().map(|s| s.to_string_lossy().into_owned());
    let file = PathBuf::from(format!("{}!/SystemStructure.ssd", path.display()));
    let scenario = from_ssd(&file, text, dir.path(), name)?;
    Ok(Imported { scenario, dir })
}

/// Build the scenario from SSD `text`; `root` is the extracted archive (for `source` URIs).
pub fn from_ssd(file: &Path, text: String, root: &Path, name: Option<String>) -> Result<Scenario> {
    let doc = xml::parse(&text).with_context(|| format!("{}", file.display()))?;
    let mut r = Reader {
        sc: empty(file, text),
        root,
        tolerance: None,
        events: Vec::new(),
        probes: Vec::new(),
        manoeuvres: Vec::new(),
    };
    r.sc.name = name.unwrap_or_else(|| "ssp".into());
    r.document(&doc)?;
    // The same checks as a TOML scenario's, pointing into the SSD.
    let sc = r.sc.checked(r.tolerance, r.events, r.probes)?;
    Ok(sc.with_manoeuvres(&r.manoeuvres)?)
}

struct Reader<'a> {
    sc: Scenario,
    root: &'a Path,
    /// Our annotation's items as written; [`Scenario::checked`] builds and checks them.
    tolerance: Option<Spanned<f64>>,
    events: Vec<RawEvent>,
    probes: Vec<RawProbe>,
    manoeuvres: Vec<RawManoeuvre>,
}

/// A component's declared connectors: name → (kind, unit).
type Connectors = BTreeMap<String, (String, Option<String>)>;

impl Reader<'_> {
    fn err(&self, el: &Element, msg: impl Into<String>) -> ScenarioError {
        self.sc.error(el.span.clone(), msg.into())
    }

    /// Nothing, or the error `refuse(value)` at `el` when its attribute `attr` is present and
    /// not one of `allowed`.
    fn absent_or_one_of(
        &self,
        el: &Element,
        attr: &str,
        allowed: &[&str],
        refuse: impl Fn(&str) -> String,
    ) -> Result<()> {
        match el.attr(attr) {
            Some(v) if !allowed.contains(&v) => Err(self.err(el, refuse(v)).into()),
            _ => Ok(()),
        }
    }

    fn unsupported(&self, el: &Element, what: &str) -> ScenarioError {
        self.err(
            el,
            format!(
                "<{}>: {what} are not supported by auv-cosim's SSP import",
                el.qname
            ),
        )
    }

    fn required<'e>(&self, el: &'e Element, attr: &str) -> Result<&'e str, ScenarioError> {
        el.attr(attr)
            .ok_or_else(|| self.err(el, format!("<{}> has no {attr} attribute", el.qname)))
    }

    fn double(&self, el: &Element, attr: &str) -> Result<Option<f64>, ScenarioError> {
        el.attr(attr)
            .map(|v| {
                v.trim()
                    .parse::<f64>()
                    .map_err(|e| self.err(el, format!("<{}> {attr}=\"{v}\": {e}", el.qname)))
            })
            .transpose()
    }

    fn document(&mut self, doc: &Element) -> Result<()> {
        if !doc.is(SSD_NS, "SystemStructureDescription") {
            return Err(self
                .err(
                    doc,
                    format!(
                        "the root element <{}> is not ssd:SystemStructureDescription (SSP 1.0)",
                        doc.qname
                    ),
                )
                .into());
        }
        let version = self.required(doc, "version")?;
        if version != "1.0" {
            return Err(self
                .err(
                    doc,
                    format!("SSP version '{version}' is not supported (1.0 is)"),
                )
                .into());
        }
        if let Some(n) = doc.attr("name") {
            let n = Some(Spanned::new(doc.span.clone(), n.to_string()));
            self.sc.name = self.sc.checked_name(n, &self.sc.path)?;
        }
        let mut base_step = None;
        let mut system = None;
        for c in &doc.children {
            match (c.ns.as_str(), c.name.as_str()) {
                (SSD_NS, "System") => system = Some(c),
                (SSD_NS, "DefaultExperiment") => base_step = self.default_experiment(c)?,
                (SSD_NS, "Units" | "Enumerations" | "Annotations" | "MetaData") => {}
                _ => return Err(self.unsupported(c, "these elements").into()),
            }
        }
        let default_experiment = doc.child(SSD_NS, "DefaultExperiment");
        let (Some(de), Some(step)) = (default_experiment, base_step) else {
            return Err(self
                .err(
                    default_experiment.unwrap_or(doc),
                    "no base step: auv-cosim needs <ssd:DefaultExperiment stopTime=...> with the \
                     com.opensimulationplatform annotation <osp:Algorithm><osp:FixedStepAlgorithm \
                     baseStepSize=.../></osp:Algorithm> (SSP 1.0 itself has no step size)",
                )
                .into());
        };
        self.sc.step = step;
        self.sc.start_span = de.span.clone();
        self.sc.stop_span = de.span.clone();
        let system = system.ok_or_else(|| self.err(doc, "no <ssd:System> element".to_string()))?;
        self.system(system, step)
    }

    /// Start and stop time; returns the base step from libcosim's annotation.
    fn default_experiment(&mut self, de: &Element) -> Result<Option<f64>> {
        self.sc.start_time = self.double(de, "startTime")?.unwrap_or(0.0);
        self.sc.stop_time = self.double(de, "stopTime")?.ok_or_else(|| {
            self.err(
                de,
                "<ssd:DefaultExperiment> has no stopTime (auv-cosim needs one)",
            )
        })?;
        let mut step = None;
        for a in osp_annotations(de) {
            for alg in a.children_named(OSP_NS, "Algorithm") {
                for f in &alg.children {
                    if !f.is(OSP_NS, "FixedStepAlgorithm") {
                        return Err(self
                            .unsupported(f, "algorithms other than osp:FixedStepAlgorithm")
                            .into());
                    }
                    let h = self.double(f, "baseStepSize")?.ok_or_else(|| {
                        self.err(f, "<osp:FixedStepAlgorithm> has no baseStepSize")
                    })?;
                    if !(h > 0.0 && h.is_finite()) {
                        return Err(self
                            .err(
                                f,
                                format!("baseStepSize {h} is not a positive number of seconds"),
                            )
                            .into());
                    }
                    step = Some(h);
                    self.sc.step_span = f.span.clone();
                }
            }
        }
        Ok(step)
    }

    fn system(&mut self, sys: &Element, step: f64) -> Result<()> {
        if let Some(d) = sys.attr("description") {
            self.sc.description = Some(d.to_string());
        }
        let mut connectors: BTreeMap<String, Connectors> = BTreeMap::new();
        for c in &sys.children {
            match (c.ns.as_str(), c.name.as_str()) {
                (SSD_NS, "Elements") => {
                    for e in &c.children {
                        if e.is(SSD_NS, "Component") {
                            let (name, conns) = self.component(e, step)?;
                            if connectors.insert(name.clone(), conns).is_some() {
                                return Err(self
                                    .err(e, format!("two elements are named '{name}'"))
                                    .into());
                            }
                        } else if e.is(SSD_NS, "System") {
                            return Err(self.unsupported(e, "nested systems").into());
                        } else {
                            return Err(self.unsupported(e, "signal dictionary references").into());
                        }
                    }
                }
                (SSD_NS, "Connections") => {}
                (SSD_NS, "Connectors") => {
                    return Err(self.unsupported(c, "system-level connectors").into())
                }
                (SSD_NS, "ParameterBindings") => {
                    return Err(self
                        .unsupported(c, "system-level parameter bindings")
                        .into())
                }
                (SSD_NS, "SignalDictionaries") => {
                    return Err(self.unsupported(c, "signal dictionaries").into())
                }
                (SSD_NS, "Annotations") => self.scenario_annotation(c)?,
                (SSD_NS, "ElementGeometry" | "SystemGeometry" | "GraphicalElements") => {}
                _ => return Err(self.unsupported(c, "these elements").into()),
            }
        }
        if self.sc.instances.is_empty() {
            return Err(self.err(sys, "the system has no ssd:Component").into());
        }
        // Instances in name order, as the TOML table gives them.
        self.sc
            .instances
            .sort_by(|a, b| a.0.get_ref().cmp(b.0.get_ref()));
        for list in sys.children_named(SSD_NS, "Connections") {
            for c in &list.children {
                self.connection(c, &connectors)?;
            }
        }
        Ok(())
    }

    fn component(&mut self, el: &Element, step: f64) -> Result<(String, Connectors)> {
        let name = self.required(el, "name")?.to_string();
        if name.is_empty() || name.contains('.') {
            return Err(self
                .err(
                    el,
                    format!("component name '{name}' must be non-empty and contain no '.'"),
                )
                .into());
        }
        self.absent_or_one_of(el, "type", &["application/x-fmu-sharedlibrary"], |t| {
            format!("component type '{t}' is not supported (only FMUs, application/x-fmu-sharedlibrary)")
        })?;
        self.absent_or_one_of(el, "implementation", &["any", "CoSimulation"], |i| {
            format!("implementation '{i}' is not supported (auv-cosim runs FMUs as co-simulation)")
        })?;
        let source = self.required(el, "source")?;
        let fmu = self.resolve(el, source)?;
        let mut spec = InstanceSpec {
            fmu: Spanned::new(el.span.clone(), fmu.display().to_string()),
            decimation: Spanned::new(el.span.clone(), 1),
            parameters: BTreeMap::new(),
            record: None,
            debug_logging: false,
            isolate: false,
            call_timeout: None,
            // The archive in the .ssp runs in the FMI version it declares.
            fmi: Spanned::new(0..0, 2),
        };
        let mut connectors = Connectors::new();
        for c in &el.children {
            match (c.ns.as_str(), c.name.as_str()) {
                (SSD_NS, "Connectors") => {
                    for k in c.children_named(SSD_NS, "Connector") {
                        let unit = k
                            .children
                            .iter()
                            .find(|t| t.ns == SSC_NS)
                            .and_then(|t| t.attr("unit"))
                            .map(String::from);
                        let kind = self.required(k, "kind")?.to_string();
                        connectors.insert(self.required(k, "name")?.to_string(), (kind, unit));
                    }
                }
                (SSD_NS, "ParameterBindings") => {
                    for b in &c.children {
                        self.binding(b, &mut spec.parameters)?;
                    }
                }
                (SSD_NS, "Annotations") => {
                    for a in osp_annotations(c) {
                        for h in a.children_named(OSP_NS, "StepSizeHint") {
                            spec.decimation =
                                Spanned::new(h.span.clone(), self.decimation(h, step)?);
                        }
                    }
                    for a in annotations(c, AUV_ANNOTATION) {
                        for i in a.children_named(AUV_NS, "Instance") {
                            spec.debug_logging = i.attr("debugLogging") == Some("true");
                            spec.record = Some(
                                i.children_named(AUV_NS, "Record")
                                    .map(|r| {
                                        Ok(Spanned::new(
                                            r.span.clone(),
                                            self.required(r, "variable")?.to_string(),
                                        ))
                                    })
                                    .collect::<Result<_, ScenarioError>>()?,
                            );
                        }
                    }
                }
                (SSD_NS, "ElementGeometry") => {}
                _ => return Err(self.unsupported(c, "these elements").into()),
            }
        }
        self.sc
            .instances
            .push((Spanned::new(el.span.clone(), name.clone()), spec));
        Ok((name, connectors))
    }

    /// `osp:StepSizeHint value` as a whole number of base steps.
    fn decimation(&self, h: &Element, step: f64) -> Result<u32, ScenarioError> {
        let v = self
            .double(h, "value")?
            .ok_or_else(|| self.err(h, "<osp:StepSizeHint> has no value"))?;
        super::decimation(v, step).map_err(|m| self.err(h, m))
    }

    /// A `source` URI relative to the SSD, inside the extracted archive.
    fn resolve(&self, el: &Element, source: &str) -> Result<PathBuf, ScenarioError> {
        let rel = uri_decode(source).map_err(|e| self.err(el, format!("{e:#}")))?;
        if rel.contains(':') || rel.starts_with('/') || rel.split('/').any(|p| p == "..") {
            return Err(self.err(
                el,
                format!("source '{source}': only relative URIs inside the archive are supported"),
            ));
        }
        let p = self.root.join(&rel);
        if !p.is_file() {
            return Err(self.err(el, format!("source '{source}' is not in the archive")));
        }
        Ok(p)
    }

    fn binding(
        &self,
        b: &Element,
        into: &mut BTreeMap<Spanned<String>, Spanned<Value>>,
    ) -> Result<()> {
        if !b.is(SSD_NS, "ParameterBinding") {
            return Err(self.unsupported(b, "these elements").into());
        }
        self.absent_or_one_of(b, "type", &["application/x-ssp-parameter-set"], |t| {
            format!("parameter binding type '{t}' is not supported")
        })?;
        if b.attr("prefix").is_some_and(|p| !p.is_empty()) {
            return Err(self.unsupported(b, "parameter binding prefixes").into());
        }
        if b.attr("sourceBase").is_some_and(|s| s != "SSD") {
            return Err(self
                .unsupported(b, "parameter sources relative to the component")
                .into());
        }
        if let Some(m) = b.child(SSD_NS, "ParameterMapping") {
            return Err(self.unsupported(m, "parameter mappings").into());
        }
        let inline = b
            .child(SSD_NS, "ParameterValues")
            .and_then(|v| v.child(SSV_NS, "ParameterSet"));
        match (b.attr("source"), inline) {
            (Some(src), None) => {
                let path = self.resolve(b, src)?;
                let text = std::fs::read_to_string(&path)
                    .map_err(|e| self.err(b, format!("cannot read '{src}': {e}")))?;
                let set = xml::parse(&text).map_err(|e| self.err(b, format!("'{src}': {e:#}")))?;
                if !set.is(SSV_NS, "ParameterSet") {
                    return Err(self
                        .err(
                            b,
                            format!("'{src}': the root element is not ssv:ParameterSet"),
                        )
                        .into());
                }
                // Spans point at the binding: the values are in another file.
                self.parameter_set(&set, Some((b, src)), into)
            }
            (None, Some(set)) => self.parameter_set(set, None, into),
            (Some(_), Some(_)) => Err(self
                .err(
                    b,
                    "a parameter binding with a source must not have inline values",
                )
                .into()),
            (None, None) => Ok(()),
        }
    }

    fn parameter_set(
        &self,
        set: &Element,
        file: Option<(&Element, &str)>,
        into: &mut BTreeMap<Spanned<String>, Spanned<Value>>,
    ) -> Result<()> {
        let at = |el: &Element| -> Range<usize> {
            file.map(|(b, _)| b.span.clone()).unwrap_or(el.span.clone())
        };
        let fail = |el: &Element, msg: String| -> anyhow::Error {
            let msg = match file {
                Some((_, src)) => format!("in '{src}': {msg}"),
                None => msg,
            };
            self.sc.error(at(el), msg).into()
        };
        for list in set.children_named(SSV_NS, "Parameters") {
            for p in list.children_named(SSV_NS, "Parameter") {
                let name = p
                    .attr("name")
                    .ok_or_else(|| fail(p, "<ssv:Parameter> has no name".into()))?;
                let v =
                    p.children.iter().find(|c| c.ns == SSV_NS).ok_or_else(|| {
                        fail(p, format!("parameter '{name}' has no value element"))
                    })?;
                if v.attr("unit").is_some() {
                    return Err(fail(
                        v,
                        format!("parameter '{name}': units (unit conversion) are not supported"),
                    ));
                }
                let value =
                    parse_value(v).map_err(|e| fail(v, format!("parameter '{name}': {e:#}")))?;
                let key = Spanned::new(at(p), name.to_string());
                // A later binding of the same name wins: replace key and value.
                into.remove(&key);
                into.insert(key, Spanned::new(at(v), value));
            }
        }
        Ok(())
    }

    fn connection(&mut self, c: &Element, connectors: &BTreeMap<String, Connectors>) -> Result<()> {
        if !c.is(SSD_NS, "Connection") {
            return Err(self.unsupported(c, "these elements").into());
        }
        for t in &c.children {
            if !(t.is(SSD_NS, "ConnectionGeometry") || t.is(SSD_NS, "Annotations")) {
                return Err(self.unsupported(t, "connection transformations").into());
            }
        }
        let end = |e: &str, k: &str| -> Result<(VarRef, String, Option<String>), ScenarioError> {
            let element = c.attr(e).ok_or_else(|| {
                self.unsupported(
                    c,
                    "connections to system connectors (no startElement/endElement)",
                )
            })?;
            let connector = self.required(c, k)?;
            let conns = connectors
                .get(element)
                .ok_or_else(|| self.err(c, format!("{e}: no component named '{element}'")))?;
            let (kind, unit) = conns.get(connector).ok_or_else(|| {
                self.err(
                    c,
                    format!("{k}: component '{element}' declares no connector '{connector}'"),
                )
            })?;
            Ok((
                VarRef {
                    instance: element.to_string(),
                    variable: connector.to_string(),
                },
                kind.clone(),
                unit.clone(),
            ))
        };
        let a = end("startElement", "startConnector")?;
        let b = end("endElement", "endConnector")?;
        let is_out = |k: &str| k == "output" || k == "calculatedParameter";
        // SSP: start and end do not fix the direction; the connector kinds do.
        let (from, to) = match (a.1.as_str(), b.1.as_str()) {
            (x, "input") if is_out(x) => (a, b),
            ("input", y) if is_out(y) => (b, a),
            (x, y) => {
                return Err(self
                    .err(c, format!("connection between a '{x}' and a '{y}' connector: auv-cosim connects an output to an input"))
                    .into())
            }
        };
        if from.2 != to.2 && c.attr("suppressUnitConversion") != Some("true") {
            return Err(self
                .err(c, format!("connection {} -> {} needs a unit conversion ({:?} to {:?}), which is not supported", from.0, to.0, from.2, to.2))
                .into());
        }
        self.sc.connections.push(ConnectionSpec {
            from: from.0,
            to: to.0,
            span: c.span.clone(),
        });
        Ok(())
    }

    /// `<auv:Plot title unit?><auv:Series name label?/>...</auv:Plot>`: one `[[plots]]` table
    /// (labels only when a series has one; [`crate::plots::check`] wants one per series).
    fn plot(&self, e: &Element) -> Result<PlotSpec, ScenarioError> {
        let sp = || e.span.clone();
        let mut series = Vec::new();
        let mut labels = Vec::new();
        for s in e.children_named(AUV_NS, "Series") {
            series.push(Spanned::new(
                s.span.clone(),
                self.required(s, "name")?.to_string(),
            ));
            labels.extend(s.attr("label").map(String::from));
        }
        Ok(PlotSpec {
            title: Spanned::new(sp(), self.required(e, "title")?.to_string()),
            series: Spanned::new(sp(), series),
            unit: e.attr("unit").map(|u| Spanned::new(sp(), u.to_string())),
            labels: (!labels.is_empty()).then(|| Spanned::new(sp(), labels)),
        })
    }

    /// Our system annotation: the tolerance, the output interval, events, probes, metrics,
    /// manoeuvres, plots.
    fn scenario_annotation(&mut self, list: &Element) -> Result<()> {
        for a in annotations(list, AUV_ANNOTATION) {
            for s in a.children_named(AUV_NS, "Scenario") {
                self.tolerance = self
                    .double(s, "tolerance")?
                    .map(|t| Spanned::new(s.span.clone(), t));
                self.sc.output_interval = self
                    .double(s, "outputInterval")?
                    .map(|t| Spanned::new(s.span.clone(), t));
                if let Some(a) = s.attr("algorithm") {
                    self.sc.algorithm = Algorithm::parse(a).map_err(|m| self.err(s, m))?;
                }
                for e in &s.children {
                    let sp = || e.span.clone();
                    match e.name.as_str() {
                        "Event" => {
                            let v = e
                                .children
                                .first()
                                .ok_or_else(|| self.err(e, "<auv:Event> has no value element"))?;
                            let value =
                                parse_value(v).map_err(|x| self.err(v, format!("{x:#}")))?;
                            let time = self
                                .double(e, "time")?
                                .ok_or_else(|| self.err(e, "<auv:Event> has no time"))?;
                            self.events.push(RawEvent {
                                time: Spanned::new(sp(), time),
                                set: Spanned::new(sp(), self.required(e, "set")?.to_string()),
                                value: Spanned::new(v.span.clone(), value),
                            });
                        }
                        "Probe" => self.probes.push(RawProbe {
                            name: Spanned::new(sp(), self.required(e, "name")?.to_string()),
                            expr: Spanned::new(sp(), self.required(e, "expr")?.to_string()),
                        }),
                        "Plot" => {
                            let plot = self.plot(e)?;
                            self.sc.plots.push(plot);
                        }
                        "Manoeuvre" => {
                            let text = |attr: &str| {
                                e.attr(attr).map(|v| Spanned::new(sp(), v.to_string()))
                            };
                            let check_angle =
                                match (self.double(e, "checkAngle")?, e.attr("checkAngleSignal")) {
                                    (Some(x), _) => Some(Value::Float(x)),
                                    (None, Some(s)) => Some(Value::Str(s.to_string())),
                                    (None, None) => None,
                                };
                            self.manoeuvres.push(RawManoeuvre {
                                kind: Spanned::new(sp(), self.required(e, "kind")?.to_string()),
                                name: text("name"),
                                x: text("x"),
                                y: text("y"),
                                heading: text("heading"),
                                angle: text("angle"),
                                command: text("command"),
                                check_angle: check_angle.map(|v| Spanned::new(sp(), v)),
                            });
                        }
                        "Metric" => self.sc.metrics.push(MetricSpec {
                            signal: Spanned::new(sp(), self.required(e, "signal")?.to_string()),
                            step_time: self
                                .double(e, "stepTime")?
                                .ok_or_else(|| self.err(e, "<auv:Metric> has no stepTime"))?,
                            target: self.double(e, "target")?,
                            band: self.double(e, "band")?.unwrap_or(0.02),
                        }),
                        _ => {
                            return Err(self
                                .err(
                                    e,
                                    format!("<{}> is not an auv-cosim scenario item", e.qname),
                                )
                                .into())
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

/// A scenario with nothing in it yet, whose errors point into `text` (the SSP and OSP-IS
/// imports fill it in).
pub(crate) fn empty(file: &Path, text: String) -> Scenario {
    Scenario {
        path: file.to_path_buf(),
        source: text,
        name: String::new(),
        description: None,
        start_time: 0.0,
        stop_time: 0.0,
        step: 0.0,
        tolerance: None,
        output_interval: None,
        // What libcosim, the master SSP files with a base step are written for, runs; our
        // own annotation names the scenario's algorithm.
        algorithm: Algorithm::Jacobi,
        start_span: 0..0,
        stop_span: 0..0,
        step_span: 0..0,
        connections: Vec::new(),
        instances: Vec::new(),
        events: Vec::new(),
        probes: Vec::new(),
        metrics: Vec::new(),
        manoeuvres: Vec::new(),
        metric_variables: Vec::new(),
        plots: Vec::new(),
        sweep: None,
    }
}

/// The `ssc:Annotation` children of type `t` of an `ssd:Annotations` element (or of an element
/// that holds one).
fn annotations<'a>(el: &'a Element, t: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
    let list: Vec<&Element> = if el.is(SSD_NS, "Annotations") {
        vec![el]
    } else {
        el.children_named(SSD_NS, "Annotations").collect()
    };
    list.into_iter()
        .flat_map(|l| l.children_named(SSC_NS, "Annotation"))
        .filter(move |a| a.attr("type") == Some(t))
}

fn osp_annotations(el: &Element) -> impl Iterator<Item = &Element> + '_ {
    annotations(el, OSP_ANNOTATION)
}
