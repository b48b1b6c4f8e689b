//! Scenario → SSP 1.0 archive.
//!
//! One `ssd:Component` per instance (source `resources/<file>.fmu`), with typed `ssd:Connector`s
//! for every output and for every connected input, one inline parameter binding with the
//! scenario's parameters and start values (every component's set named after the scenario, so
//! that a master that applies one named set per run, as Ecos does, configures them all), the
//! connections, and the default experiment's start and stop. Unconnected inputs get no connector on purpose: fmpy's SSP master writes every
//! input connector at every step (0 unless connected), which would overwrite their start values;
//! the SSP standard lets parameter bindings set any variable's start value without a connector.

use super::{
    fmu_path, read_model_description, typed, uri_encode, value_element, xml::Writer, xs_double,
};
use super::{AUV_ANNOTATION, AUV_NS, OSP_ANNOTATION, OSP_NS, SSC_NS, SSD_NS, SSV_NS};
use crate::model_description::{Causality, ModelDescription, VarType};
use crate::scenario::{Scenario, Value};
use anyhow::{anyhow, bail, Context, Result};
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
                if let (Some(elements), Value::Array(items)) = (md.array(k.get_ref()), v.get_ref())
                {
                    // SSP 1.0 has no arrays: one parameter per element, `name[i]`.
                    if items.len() != elements.len() {
                        let msg = format!(
                            "{}.{} is an array of {} elements, the value has {}",
                            name.get_ref(),
                            k.get_ref(),
                            elements.len(),
                            items.len()
                        );
                        bail!(sc.error(v.span(), msg));
                    }
                    for (ix, item) in elements.zip(items) {
                        let var = &md.variables[ix];
                        let (t, text) =
                            typed(item, var.var_type).map_err(|e| at(format!("{e:#}")))?;
                        parameters.push((var.name.clone(), t, text));
                    }
                    continue;
                }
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
                let (t, text) = typed(v.get_ref(), var.var_type).map_err(|e| {
                    anyhow!(sc.error(
                        v.span(),
                        format!("{}.{}: {e:#}", name.get_ref(), k.get_ref())
                    ))
                })?;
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
    let mut w = Writer::new()?;
    let root = [
        ("xmlns:ssd", SSD_NS),
        ("xmlns:ssc", SSC_NS),
        ("xmlns:ssv", SSV_NS),
        ("xmlns:osp", OSP_NS),
        ("xmlns:auv", AUV_NS),
        ("version", "1.0"),
        ("name", &sc.name),
        ("generationTool", "auv-cosim"),
    ];
    w.element("ssd:SystemStructureDescription", &root, |w| {
        let mut system = vec![("name", sc.name.as_str())];
        system.extend(sc.description.as_deref().map(|d| ("description", d)));
        w.element("ssd:System", &system, |w| {
            w.element("ssd:Elements", &[], |w| {
                sys.instances.iter().try_for_each(|i| component(w, sys, i))
            })?;
            w.list("ssd:Connections", &sc.connections, |w, c| {
                let [a, b, c, d] = super::connection_names(c);
                w.empty(
                    "ssd:Connection",
                    &[
                        ("startElement", a),
                        ("startConnector", b),
                        ("endElement", c),
                        ("endConnector", d),
                    ],
                )
            })?;
            scenario_annotation(w, sc)
        })?;
        let (start, stop) = (xs_double(sc.start_time), xs_double(sc.stop_time));
        w.element(
            "ssd:DefaultExperiment",
            &[("startTime", &start), ("stopTime", &stop)],
            |w| {
                annotation(w, OSP_ANNOTATION, |w| {
                    w.element("osp:Algorithm", &[], |w| {
                        let base = xs_double(sc.step);
                        w.empty("osp:FixedStepAlgorithm", &[("baseStepSize", &base)])
                    })
                })
            },
        )
    })?;
    w.finish()
}

/// `<ssd:Annotations><ssc:Annotation type="...">` around what `body` writes.
fn annotation(
    w: &mut Writer,
    kind: &str,
    body: impl FnOnce(&mut Writer) -> Result<()>,
) -> Result<()> {
    w.element("ssd:Annotations", &[], |w| {
        w.element("ssc:Annotation", &[("type", kind)], body)
    })
}

fn component(w: &mut Writer, sys: &System, i: &Instance) -> Result<()> {
    let source = format!("resources/{}", uri_encode(&sys.fmus[i.fmu].file_name));
    let attrs = [
        ("name", i.name.as_str()),
        ("type", "application/x-fmu-sharedlibrary"),
        ("source", &source),
    ];
    w.element("ssd:Component", &attrs, |w| {
        let connectors: Vec<_> =
            i.md.variables
                .iter()
                .filter(|v| {
                    v.causality == Causality::Output
                        || (v.causality == Causality::Input && i.connected_inputs.contains(&v.name))
                })
                .collect();
        w.list("ssd:Connectors", &connectors, |w, v| {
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
            let attrs = [("name", v.name.as_str()), ("kind", v.causality.as_str())];
            w.element("ssd:Connector", &attrs, |w| {
                w.empty(&format!("ssc:{t}"), &[])
            })
        })?;
        if !i.parameters.is_empty() {
            w.element("ssd:ParameterBindings", &[], |w| {
                w.element("ssd:ParameterBinding", &[], |w| {
                    w.element("ssd:ParameterValues", &[], |w| {
                        // One set name for the whole system: a master that applies one named
                        // set per run (Ecos) then configures every component with it.
                        let set = [("version", "1.0"), ("name", sys.sc.name.as_str())];
                        w.element("ssv:ParameterSet", &set, |w| {
                            w.list("ssv:Parameters", &i.parameters, |w, (name, t, v)| {
                                w.element("ssv:Parameter", &[("name", name)], |w| {
                                    w.empty(&format!("ssv:{t}"), &[("value", v)])
                                })
                            })
                        })
                    })
                })
            })?;
        }
        w.element("ssd:Annotations", &[], |w| {
            w.element("ssc:Annotation", &[("type", OSP_ANNOTATION)], |w| {
                let step = xs_double(sys.step_of(i));
                w.empty("osp:StepSizeHint", &[("value", &step)])
            })?;
            w.element("ssc:Annotation", &[("type", AUV_ANNOTATION)], |w| {
                let debug = i.debug_logging.to_string();
                w.element("auv:Instance", &[("debugLogging", &debug)], |w| {
                    i.record
                        .iter()
                        .try_for_each(|r| w.empty("auv:Record", &[("variable", r)]))
                })
            })
        })
    })
}

/// The algorithm, tolerance, output interval, events, probes, metrics, manoeuvres and plots (no SSP 1.0
/// equivalent) in our annotation on the system. It is always written, if only for the
/// algorithm: an SSP without it is read as another tool's, which runs Jacobi.
fn scenario_annotation(w: &mut Writer, sc: &Scenario) -> Result<()> {
    let tolerance = sc.tolerance.map(xs_double);
    let interval = sc.output_interval.as_ref().map(|t| xs_double(*t.get_ref()));
    let mut attrs: Vec<(&str, &str)> = vec![("algorithm", sc.algorithm.as_str())];
    attrs.extend(tolerance.iter().map(|t| ("tolerance", t.as_str())));
    attrs.extend(interval.iter().map(|t| ("outputInterval", t.as_str())));
    annotation(w, AUV_ANNOTATION, |w| {
        w.element("auv:Scenario", &attrs, |w| {
            for e in &sc.events {
                let (time, target) = (xs_double(*e.time.get_ref()), e.target.to_string());
                w.element("auv:Event", &[("time", &time), ("set", &target)], |w| {
                    value_element(w, "ssv:", e.value.get_ref())
                })?;
            }
            for p in &sc.probes {
                let expr = p.expr.to_string();
                w.empty("auv:Probe", &[("name", p.name.get_ref()), ("expr", &expr)])?;
            }
            for m in &sc.metrics {
                let (step, band) = (xs_double(m.step_time), xs_double(m.band));
                let target = m.target.map(xs_double);
                let mut attrs = vec![("signal", m.signal.get_ref().as_str()), ("stepTime", &step)];
                attrs.extend(target.as_deref().map(|t| ("target", t)));
                attrs.push(("band", &band));
                w.empty("auv:Metric", &attrs)?;
            }
            for m in &sc.manoeuvres {
                let roles = crate::manoeuvre::ManoeuvreSpec::roles(m.kind);
                let mut attrs = vec![("kind", m.kind.name()), ("name", m.name.as_str())];
                attrs.extend(
                    roles
                        .iter()
                        .zip(&m.signals)
                        .map(|(role, (signal, _))| (*role, signal.as_str())),
                );
                let check = match &m.check_angle {
                    Some(crate::manoeuvre::CheckAngle::Value(x)) => {
                        Some(("checkAngle", xs_double(*x)))
                    }
                    Some(crate::manoeuvre::CheckAngle::Signal(signal)) => {
                        Some(("checkAngleSignal", signal.clone()))
                    }
                    None => None,
                };
                attrs.extend(check.as_ref().map(|(k, v)| (*k, v.as_str())));
                w.empty("auv:Manoeuvre", &attrs)?;
            }
            for p in &sc.plots {
                let mut attrs = vec![("title", p.title.get_ref().as_str())];
                attrs.extend(p.unit.as_ref().map(|u| ("unit", u.get_ref().as_str())));
                let labels = p.labels.as_ref().map(|l| l.get_ref().as_slice());
                w.element("auv:Plot", &attrs, |w| {
                    for (k, series) in p.series.get_ref().iter().enumerate() {
                        let mut attrs = vec![("name", series.get_ref().as_str())];
                        attrs.extend(labels.and_then(|l| l.get(k)).map(|l| ("label", l.as_str())));
                        w.empty("auv:Series", &attrs)?;
                    }
                    Ok(())
                })?;
            }
            Ok(())
        })
    })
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
