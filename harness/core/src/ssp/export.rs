//! Scenario → SSP 1.0 archive.
//!
//! One `ssd:Component` per instance (source `resources/<file>.fmu`), with typed `ssd:Connector`s
//! for every output and for every connected input, one inline parameter binding with the
//! scenario's parameters and start values, the connections, and the default experiment's start
//! and stop. Unconnected inputs get no connector on purpose: fmpy's SSP master writes every
//! input connector at every step (0 unless connected), which would overwrite their start values;
//! the SSP standard lets parameter bindings set any variable's start value without a connector.

use super::{
    fmu_path, read_model_description, typed, uri_encode, value_element, xml::esc, xs_double,
};
use super::{AUV_ANNOTATION, AUV_NS, OSP_ANNOTATION, OSP_NS, SSC_NS, SSD_NS, SSV_NS};
use crate::model_description::{Causality, ModelDescription, VarType};
use crate::scenario::Scenario;
use anyhow::{anyhow, bail, Context, Result};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// An FMU archive the system uses, and its file name in the exported package.
pub struct FmuFile {
    pub path: PathBuf,
    pub file_name: String,
}

/// One instance as the export formats need it.
pub struct Instance {
    pub name: String,
    /// Index into [`System::fmus`].
    pub fmu: usize,
    pub md: ModelDescription,
    pub decimation: u32,
    /// Parameters and start values: name, type element name, value text (in the variable's type).
    pub parameters: Vec<(String, &'static str, String)>,
    /// Connected inputs (they get connectors).
    pub connected_inputs: Vec<String>,
    pub record: Vec<String>,
    pub debug_logging: bool,
}

/// A scenario with its FMUs resolved and its parameters typed from the model descriptions.
pub struct System<'a> {
    pub sc: &'a Scenario,
    pub fmus: Vec<FmuFile>,
    pub instances: Vec<Instance>,
}

impl<'a> System<'a> {
    pub fn new(sc: &'a Scenario, resolve: &dyn Fn(&str) -> Result<PathBuf>) -> Result<Self> {
        let mut fmus: Vec<FmuFile> = Vec::new();
        let mut instances = Vec::new();
        for (name, spec) in &sc.instances {
            let at = |msg: String| anyhow!(sc.error(spec.fmu.span(), msg));
            let path = fmu_path(sc, spec, resolve).map_err(|e| at(format!("{e:#}")))?;
            let key = path.canonicalize().unwrap_or(path.clone());
            let fmu = match fmus.iter().position(|f| f.path == key) {
                Some(i) => i,
                None => {
                    let stem = key
                        .file_stem()
                        .map(|s| s.to_string_lossy().into_owned())
                        .unwrap_or_else(|| "fmu".into());
                    let mut file_name = format!("{stem}.fmu");
                    let mut n = 1;
                    while fmus.iter().any(|f| f.file_name == file_name) {
                        n += 1;
                        file_name = format!("{stem}-{n}.fmu");
                    }
                    fmus.push(FmuFile {
                        path: key,
                        file_name,
                    });
                    fmus.len() - 1
                }
            };
            let md = read_model_description(&fmus[fmu].path).map_err(|e| at(format!("{e:#}")))?;
            let mut parameters = Vec::new();
            for (k, v) in &spec.parameters {
                let var = md.variable(k.get_ref()).ok_or_else(|| {
                    anyhow!(sc.error(
                        k.span(),
                        format!(
                            "unknown variable '{}' in instance '{}' (FMU {} has no such variable)",
                            k.get_ref(),
                            name.get_ref(),
                            md.co_simulation.model_identifier
                        )
                    ))
                })?;
                let (t, text) = typed(v.get_ref(), var.var_type);
                parameters.push((k.get_ref().clone(), t, text));
            }
            let connected_inputs = sc
                .connections
                .iter()
                .filter(|c| &c.to.instance == name.get_ref())
                .map(|c| c.to.variable.clone())
                .collect();
            instances.push(Instance {
                name: name.get_ref().clone(),
                fmu,
                md,
                decimation: *spec.decimation.get_ref(),
                parameters,
                connected_inputs,
                record: match &spec.record {
                    Some(r) => r.iter().map(|s| s.get_ref().clone()).collect(),
                    None => vec!["@outputs".into()],
                },
                debug_logging: spec.debug_logging,
            });
        }
        for c in &sc.connections {
            for end in [&c.from, &c.to] {
                if !instances.iter().any(|i| i.name == end.instance) {
                    bail!(sc.error(
                        c.span.clone(),
                        format!("unknown instance '{}' in connection", end.instance)
                    ));
                }
            }
        }
        Ok(Self {
            sc,
            fmus,
            instances,
        })
    }

    /// Instance `i`'s communication step: decimation × base step.
    pub fn step_of(&self, i: &Instance) -> f64 {
        i.decimation as f64 * self.sc.step
    }
}

/// The SSD text of `sys`.
pub fn ssd(sys: &System) -> Result<String> {
    let sc = sys.sc;
    let mut s = String::new();
    writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>")?;
    writeln!(
        s,
        "<ssd:SystemStructureDescription xmlns:ssd=\"{SSD_NS}\" xmlns:ssc=\"{SSC_NS}\" xmlns:ssv=\"{SSV_NS}\" xmlns:osp=\"{OSP_NS}\" xmlns:auv=\"{AUV_NS}\" version=\"1.0\" name=\"{}\" generationTool=\"auv-cosim\">",
        esc(&sc.name)
    )?;
    let desc = sc
        .description
        .as_ref()
        .map(|d| format!(" description=\"{}\"", esc(d)))
        .unwrap_or_default();
    writeln!(s, "  <ssd:System name=\"{}\"{desc}>", esc(&sc.name))?;
    writeln!(s, "    <ssd:Elements>")?;
    for i in &sys.instances {
        component(&mut s, sys, i)?;
    }
    writeln!(s, "    </ssd:Elements>")?;
    super::write_list(
        &mut s,
        &sc.connections,
        ("    <ssd:Connections>", "    </ssd:Connections>"),
        |c| {
            let [a, b, c, d] = super::connection_names(c);
            format!("      <ssd:Connection startElement=\"{a}\" startConnector=\"{b}\" endElement=\"{c}\" endConnector=\"{d}\"/>")
        },
    )?;
    scenario_annotation(&mut s, sc)?;
    writeln!(s, "  </ssd:System>")?;
    writeln!(
        s,
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">",
        xs_double(sc.start_time),
        xs_double(sc.stop_time)
    )?;
    writeln!(
        s,
        "    <ssd:Annotations><ssc:Annotation type=\"{OSP_ANNOTATION}\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/></osp:Algorithm></ssc:Annotation></ssd:Annotations>",
        xs_double(sc.step)
    )?;
    writeln!(s, "  </ssd:DefaultExperiment>")?;
    writeln!(s, "</ssd:SystemStructureDescription>")?;
    Ok(s)
}

fn component(s: &mut String, sys: &System, i: &Instance) -> Result<()> {
    writeln!(
        s,
        "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}\">",
        esc(&i.name),
        uri_encode(&sys.fmus[i.fmu].file_name)
    )?;
    let connectors: Vec<_> =
        i.md.variables
            .iter()
            .filter(|v| {
                v.causality == Causality::Output
                    || (v.causality == Causality::Input && i.connected_inputs.contains(&v.name))
            })
            .collect();
    if !connectors.is_empty() {
        writeln!(s, "        <ssd:Connectors>")?;
        for v in connectors {
            let t = match v.var_type {
                VarType::Real => "Real",
                VarType::Integer => "Integer",
                VarType::Boolean => "Boolean",
                VarType::String => "String",
                VarType::Enumeration => bail!(
                    "instance '{}': {} is an Enumeration, which the export does not write",
                    i.name,
                    v.name
                ),
            };
            writeln!(
                s,
                "          <ssd:Connector name=\"{}\" kind=\"{}\"><ssc:{t}/></ssd:Connector>",
                esc(&v.name),
                v.causality.as_str()
            )?;
        }
        writeln!(s, "        </ssd:Connectors>")?;
    }
    let open = format!(
        "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n              <ssv:ParameterSet version=\"1.0\" name=\"{}\">\n                <ssv:Parameters>",
        esc(&i.name)
    );
    let close = "                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>";
    super::write_list(s, &i.parameters, (&open, close), |(name, t, v)| {
        format!(
            "                  <ssv:Parameter name=\"{}\"><ssv:{t} value=\"{}\"/></ssv:Parameter>",
            esc(name),
            esc(v)
        )
    })?;
    writeln!(s, "        <ssd:Annotations>")?;
    writeln!(
        s,
        "          <ssc:Annotation type=\"{OSP_ANNOTATION}\"><osp:StepSizeHint value=\"{}\"/></ssc:Annotation>",
        xs_double(sys.step_of(i))
    )?;
    write!(
        s,
        "          <ssc:Annotation type=\"{AUV_ANNOTATION}\"><auv:Instance debugLogging=\"{}\">",
        i.debug_logging
    )?;
    for r in &i.record {
        write!(s, "<auv:Record variable=\"{}\"/>", esc(r))?;
    }
    writeln!(s, "</auv:Instance></ssc:Annotation>")?;
    writeln!(s, "        </ssd:Annotations>")?;
    writeln!(s, "      </ssd:Component>")?;
    Ok(())
}

/// The tolerance, output interval, events, probes, metrics, manoeuvres and plots (no SSP 1.0
/// equivalent) in our annotation on the system.
fn scenario_annotation(s: &mut String, sc: &Scenario) -> Result<()> {
    if sc.events.is_empty()
        && sc.probes.is_empty()
        && sc.metrics.is_empty()
        && sc.manoeuvres.is_empty()
        && sc.plots.is_empty()
        && sc.tolerance.is_none()
        && sc.output_interval.is_none()
    {
        return Ok(());
    }
    let tolerance = sc
        .tolerance
        .map(|t| format!(" tolerance=\"{}\"", xs_double(t)))
        .unwrap_or_default();
    let interval = sc
        .output_interval
        .as_ref()
        .map(|t| format!(" outputInterval=\"{}\"", xs_double(*t.get_ref())))
        .unwrap_or_default();
    writeln!(
        s,
        "    <ssd:Annotations><ssc:Annotation type=\"{AUV_ANNOTATION}\"><auv:Scenario{tolerance}{interval}>"
    )?;
    for e in &sc.events {
        writeln!(
            s,
            "      <auv:Event time=\"{}\" set=\"{}\">{}</auv:Event>",
            xs_double(*e.time.get_ref()),
            esc(&e.target.to_string()),
            value_element("ssv:", e.value.get_ref())
        )?;
    }
    for p in &sc.probes {
        writeln!(
            s,
            "      <auv:Probe name=\"{}\" expr=\"{}\"/>",
            esc(p.name.get_ref()),
            esc(&p.expr.to_string())
        )?;
    }
    for m in &sc.metrics {
        let target = m
            .target
            .map(|t| format!(" target=\"{}\"", xs_double(t)))
            .unwrap_or_default();
        writeln!(
            s,
            "      <auv:Metric signal=\"{}\" stepTime=\"{}\"{target} band=\"{}\"/>",
            esc(m.signal.get_ref()),
            xs_double(m.step_time),
            xs_double(m.band)
        )?;
    }
    for m in &sc.manoeuvres {
        write!(
            s,
            "      <auv:Manoeuvre kind=\"{}\" name=\"{}\"",
            m.kind.name(),
            esc(&m.name)
        )?;
        let roles = crate::manoeuvre::ManoeuvreSpec::roles(m.kind);
        for (role, (signal, _)) in roles.iter().zip(&m.signals) {
            write!(s, " {role}=\"{}\"", esc(signal))?;
        }
        match &m.check_angle {
            Some(crate::manoeuvre::CheckAngle::Value(x)) => {
                write!(s, " checkAngle=\"{}\"", xs_double(*x))?
            }
            Some(crate::manoeuvre::CheckAngle::Signal(signal)) => {
                write!(s, " checkAngleSignal=\"{}\"", esc(signal))?
            }
            None => {}
        }
        writeln!(s, "/>")?;
    }
    for p in &sc.plots {
        let unit = p
            .unit
            .as_ref()
            .map(|u| format!(" unit=\"{}\"", esc(u.get_ref())))
            .unwrap_or_default();
        write!(
            s,
            "      <auv:Plot title=\"{}\"{unit}>",
            esc(p.title.get_ref())
        )?;
        let labels = p.labels.as_ref().map(|l| l.get_ref().as_slice());
        for (k, series) in p.series.get_ref().iter().enumerate() {
            let label = labels
                .and_then(|l| l.get(k))
                .map(|l| format!(" label=\"{}\"", esc(l)))
                .unwrap_or_default();
            write!(s, "<auv:Series name=\"{}\"{label}/>", esc(series.get_ref()))?;
        }
        writeln!(s, "</auv:Plot>")?;
    }
    writeln!(s, "    </auv:Scenario></ssc:Annotation></ssd:Annotations>")?;
    Ok(())
}

/// Write `sys` as an SSP archive at `out`.
pub fn write_ssp(sys: &System, out: &Path) -> Result<()> {
    let ctx = || format!("writing {}", out.display());
    let ssd = ssd(sys)?;
    let f = std::fs::File::create(out).with_context(ctx)?;
    let mut z = zip::ZipWriter::new(f);
    let opt = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    z.start_file("SystemStructure.ssd", opt).with_context(ctx)?;
    z.write_all(ssd.as_bytes()).with_context(ctx)?;
    for f in &sys.fmus {
        let bytes =
            std::fs::read(&f.path).with_context(|| format!("reading {}", f.path.display()))?;
        // The FMU is already compressed: store it.
        let stored = opt.compression_method(zip::CompressionMethod::Stored);
        z.start_file(format!("resources/{}", f.file_name), stored)
            .with_context(ctx)?;
        z.write_all(&bytes).with_context(ctx)?;
    }
    z.finish().with_context(ctx)?;
    Ok(())
}
