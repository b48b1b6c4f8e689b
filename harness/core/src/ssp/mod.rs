//! Portable scenarios: SSP 1.0 and OSP-IS export and import.
//!
//! A scenario exists as our TOML; other tools read whole systems as an SSP 1.0 archive (`.ssp`:
//! `SystemStructure.ssd` plus the FMUs under `resources/`; libcosim, OMSimulator, fmpy) or as
//! the Open Simulation Platform's `OspSystemStructure.xml` folder (libcosim / cosim-cli).
//!
//! - [`export`] writes a [`Scenario`] as an `.ssp` ([`export::write_ssp`]) and/or an OSP folder
//!   with a libcosim scenario file for the events ([`osp::write_osp`]).
//! - [`import`] reads an `.ssp` into the same [`Scenario`] value the TOML parser produces, so
//!   `auv-cosim run FILE.ssp` goes through the same checks and master. Errors point into
//!   `FILE.ssp!/SystemStructure.ssd:line:col`.
//! - [`osp_import`] reads an OSP-IS folder (`OspSystemStructure.xml`, the variable groups of
//!   `<model>_OspModelDescription.xml`) into the same value: `auv-cosim run DIR`.
//!
//! What SSP 1.0 cannot say (the per-instance step, the base step, what to record, the
//! tolerance, events, probes, metrics, plots) travels in annotations: libcosim's
//! `com.opensimulationplatform` (`osp:StepSizeHint` per component, `osp:FixedStepAlgorithm
//! baseStepSize` in the default experiment) and ours, `org.auv-cosim` (record lists,
//! tolerance, events, probes, metrics, plots), which other tools ignore. The round trip TOML → SSP → our master therefore gives the same CSV bit for bit.

pub mod export;
pub mod import;
pub mod osp;
pub mod osp_import;
pub mod xml;

use crate::model_description::{ModelDescription, VarType};
use crate::scenario::{ConnectionSpec, Scenario, Value};
use anyhow::{bail, Context, Result};
use std::io::Read;
use std::path::{Path, PathBuf};

pub const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// The namespace OSP tools bind to the `osp` prefix (libcosim matches the prefix itself).
pub const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// The annotation type libcosim reads.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// The namespace of `OspSystemStructure.xml` (libcosim's OspSystemStructure.xsd, version 0.1).
pub const OSP_IS_NS: &str = "http://opensimulationplatform.com/MSMI/OSPSystemStructure";
/// Our annotations: record lists, tolerance, events, probes, metrics, plots.
pub const AUV_NS: &str = "urn:auv-cosim:ssp:1";
pub const AUV_ANNOTATION: &str = "org.auv-cosim";

/// Load a scenario by what `path` is: an `.ssp` through [`import`], an OSP-IS folder or
/// `.xml` file (its `OspSystemStructure.xml`) through [`osp_import`], anything else as TOML.
/// The guard holds the extracted archive (the FMUs) and must live until the master is built.
pub fn load_scenario(path: &Path) -> Result<(Scenario, Option<tempfile::TempDir>)> {
    let ext = |x: &str| path.extension().is_some_and(|e| e.eq_ignore_ascii_case(x));
    if ext("ssp") {
        let i = import::load(path)?;
        Ok((i.scenario, Some(i.dir)))
    } else if path.is_dir() || ext("xml") {
        Ok((osp_import::load(path)?, None))
    } else {
        Ok((Scenario::load(path)?, None))
    }
}

/// The archive an instance runs, resolved like the master does (project FMUs are packaged).
pub fn fmu_path(
    sc: &Scenario,
    spec: &crate::scenario::InstanceSpec,
    resolve: &dyn Fn(&str) -> Result<PathBuf>,
) -> Result<PathBuf> {
    sc.archive(spec, resolve).map_err(|e| anyhow::anyhow!(e))
}

/// `modelDescription.xml` of an archive, without loading its binary.
pub fn read_model_description(fmu: &Path) -> Result<ModelDescription> {
    let ctx = || format!("reading the model description of {}", fmu.display());
    let f = std::fs::File::open(fmu).with_context(ctx)?;
    let mut z = zip::ZipArchive::new(f).with_context(ctx)?;
    let mut xml = String::new();
    z.by_name("modelDescription.xml")
        .with_context(ctx)?
        .read_to_string(&mut xml)
        .with_context(ctx)?;
    ModelDescription::parse(&xml).with_context(ctx)
}

/// A step size of `step_size` seconds as a whole number of base steps of `base` seconds (the
/// decimation), or why it is not one: a step that is not a multiple is refused, since the run
/// would not be the one the file describes.
pub fn decimation(step_size: f64, base: f64) -> Result<u32, String> {
    let k = (step_size / base).round();
    if !(k >= 1.0 && k <= u32::MAX as f64 && ((step_size - k * base) / step_size).abs() < 1e-9) {
        return Err(format!(
            "step size {step_size} s is not a whole multiple of the base step {base} s"
        ));
    }
    Ok(k as u32)
}

/// A connection's start instance, start variable, end instance and end variable.
pub fn connection_names(c: &ConnectionSpec) -> [&str; 4] {
    [
        &c.from.instance,
        &c.from.variable,
        &c.to.instance,
        &c.to.variable,
    ]
}

/// A number as `xs:double` text: the shortest decimal that reads back to the same bits.
pub fn xs_double(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.into()
    } else {
        format!("{x}")
    }
}

/// A value as SSP/OSP type element name (`Real`, `Integer`, ...) and text, of its own kind.
/// SSP 1.0 has no arrays: an array is written element by element by the caller.
pub fn own_kind(value: &Value) -> Result<(&'static str, String)> {
    Ok(match value {
        Value::Float(x) => ("Real", xs_double(*x)),
        Value::Int(i) => ("Integer", i.to_string()),
        Value::Bool(b) => ("Boolean", b.to_string()),
        Value::Str(s) => ("String", s.clone()),
        Value::Array(_) => {
            bail!("an array value has no SSP 1.0 type (set its elements one by one)")
        }
    })
}

/// A parameter value for a variable of type `var_type`: a TOML integer given for a Real
/// variable becomes a Real (the master reads both the same way; libcosim would drop an Integer
/// value for a Real variable); anything else keeps its own kind, so a mismatch is reported by
/// the master exactly as for the TOML file.
pub fn typed(value: &Value, var_type: VarType) -> Result<(&'static str, String)> {
    match (value, var_type) {
        (Value::Int(i), VarType::Real) => Ok(("Real", xs_double(*i as f64))),
        _ => own_kind(value),
    }
}

/// `<prefix:Type value="..."/>` for a value of its own kind (events in our annotation).
pub fn value_element(w: &mut xml::Writer, prefix: &str, value: &Value) -> Result<()> {
    let (t, v) = own_kind(value)?;
    w.empty(&format!("{prefix}{t}"), &[("value", &v)])
}

/// The inverse of [`value_element`]: a `Real|Integer|Boolean|String` element's value.
pub fn parse_value(el: &xml::Element) -> Result<Value> {
    let v = el
        .attr("value")
        .with_context(|| format!("<{}> has no value attribute", el.qname))?;
    let bad = |e: &dyn std::fmt::Display| anyhow::anyhow!("<{}> value '{v}': {e}", el.qname);
    Ok(match el.name.as_str() {
        "Real" => Value::Float(v.trim().parse::<f64>().map_err(|e| bad(&e))?),
        "Integer" => Value::Int(v.trim().parse::<i64>().map_err(|e| bad(&e))?),
        "Boolean" => Value::Bool(match v.trim() {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => bail!("<{}> value '{v}' is not an xs:boolean", el.qname),
        }),
        "String" => Value::Str(v.to_string()),
        other => bail!(
            "<{}>: {other} values are not supported (Real, Integer, Boolean, String are)",
            el.qname
        ),
    })
}

/// Percent-encode a relative URI path (RFC 3986 unreserved characters and `/` kept).
pub fn uri_encode(s: &str) -> String {
    let mut out = String::new();
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Decode `%XX` escapes of a relative URI path.
pub fn uri_decode(s: &str) -> Result<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = s
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .with_context(|| format!("bad percent escape in URI '{s}'"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).with_context(|| format!("URI '{s}' is not UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubles_read_back_to_the_same_bits() {
        for x in [0.3490658503988659, 1500.0, -1e-300, 0.1 + 0.2, 5e-324] {
            assert_eq!(xs_double(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
        assert_eq!(xs_double(f64::NEG_INFINITY), "-INF");
    }

    #[test]
    fn uris() {
        let s = "resources/My FMU+1.fmu";
        assert_eq!(uri_encode(s), "resources/My%20FMU%2B1.fmu");
        assert_eq!(uri_decode(&uri_encode(s)).unwrap(), s);
        assert!(uri_decode("a%2").is_err());
    }
}
