//! Scenario → OSP-IS folder for libcosim / cosim-cli.
//!
//! `DIR/OspSystemStructure.xml` (version 0.1: StartTime, EndTime, BaseStepSize, Algorithm
//! fixedStep, one Simulator per instance with its FMU, stepSize = decimation × base step and
//! InitialValues, the VariableConnections) beside copies of the FMUs, and the scenario's events
//! as `DIR/<name>.scenario.json`, the format libcosim's scenario parser reads (cosim-cli
//! `--scenario`, libcosimpy `CosimExecution.load_scenario`). Event times there are relative to
//! the time the scenario is loaded (load it before the first step); `end` keeps the overrides in
//! force to the stop time (libcosim resets them when a scenario ends). Probes, metrics, plots
//! and record lists have no OSP form and are left out.

use super::export::System;
use super::xml::Writer;
use super::{xs_double, OSP_IS_NS};
use anyhow::{Context, Result};
use std::path::Path;

/// The `OspSystemStructure.xml` text of `sys`.
pub fn system_structure(sys: &System) -> Result<String> {
    let sc = sys.sc;
    let mut w = Writer::new()?;
    w.element(
        "OspSystemStructure",
        &[("xmlns", OSP_IS_NS), ("version", "0.1")],
        |w| {
            w.text("StartTime", &xs_double(sc.start_time))?;
            w.text("EndTime", &xs_double(sc.stop_time))?;
            w.text("BaseStepSize", &xs_double(sc.step))?;
            w.text("Algorithm", "fixedStep")?;
            w.element("Simulators", &[], |w| {
                sys.instances.iter().try_for_each(|i| {
                    let source = super::uri_encode(&sys.fmus[i.fmu].file_name);
                    let step = xs_double(sys.step_of(i));
                    let attrs = [
                        ("name", i.name.as_str()),
                        ("source", &source),
                        ("stepSize", &step),
                    ];
                    w.element("Simulator", &attrs, |w| {
                        w.list("InitialValues", &i.parameters, |w, (name, t, v)| {
                            w.element("InitialValue", &[("variable", name)], |w| {
                                w.empty(t, &[("value", v)])
                            })
                        })
                    })
                })
            })?;
            w.list("Connections", &sc.connections, |w, c| {
                let [a, b, c, d] = super::connection_names(c);
                w.element("VariableConnection", &[], |w| {
                    w.empty("Variable", &[("simulator", a), ("name", b)])?;
                    w.empty("Variable", &[("simulator", c), ("name", d)])
                })
            })
        },
    )?;
    w.finish()
}

/// The libcosim scenario (JSON) with the events as overrides.
pub fn scenario_json(sys: &System) -> serde_json::Value {
    let sc = sys.sc;
    let mut events = Vec::new();
    for e in &sc.events {
        let r = &e.target;
        let value = json_of(e.value.get_ref());
        events.push(serde_json::json!({
            "time": e.time.get_ref() - sc.start_time,
            "model": r.instance,
            "variable": r.variable,
            "action": "override",
            "value": value,
        }));
    }
    serde_json::json!({
        "description": format!("events of auv-cosim scenario {}", sc.name),
        "events": events,
        "end": sc.stop_time - sc.start_time,
    })
}

/// A scenario value as JSON.
fn json_of(value: &crate::scenario::Value) -> serde_json::Value {
    use crate::scenario::Value;
    match value {
        Value::Bool(b) => serde_json::json!(b),
        Value::Int(i) => serde_json::json!(i),
        Value::Float(x) => serde_json::json!(x),
        Value::Str(s) => serde_json::json!(s),
        Value::Array(a) => a.iter().map(json_of).collect(),
    }
}

/// Write the OSP folder `dir` (created if missing).
pub fn write_osp(sys: &System, dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))
    };
    write("OspSystemStructure.xml", &system_structure(sys)?)?;
    write(
        &format!("{}.scenario.json", sys.sc.name),
        &serde_json::to_string_pretty(&scenario_json(sys))?,
    )?;
    for f in &sys.fmus {
        let to = dir.join(&f.file_name);
        std::fs::copy(&f.path, &to)
            .with_context(|| format!("copying {} to {}", f.path.display(), to.display()))?;
    }
    Ok(())
}
