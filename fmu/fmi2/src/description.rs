//! `modelDescription.xml`, generated from the model's [`ModelInfo`] and its
//! variable table, and the GUID that ties a binary to that text.

use crate::variables::{Causality, Initial, Kind, Rule, Start, Variability, Variable};
use fmi2_schema::CoSimulation;
use std::fmt::Write;

/// What a model says about itself besides its variables.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub default_experiment: Experiment,
    pub can_handle_variable_communication_step_size: bool,
    pub provides_directional_derivative: bool,
    /// The FMU also has the Model Exchange interface (its continuous states are the variables
    /// the table's derivatives name).
    pub model_exchange: bool,
}

impl ModelInfo {
    /// What every model of this project declares: its `modelName` is its `modelIdentifier`, it
    /// takes communication steps of any length (each model steps exactly to any `t + h`), and it
    /// provides no directional derivatives unless [`ModelInfo::with_directional_derivatives`].
    pub const fn new(
        model_identifier: &'static str,
        description: &'static str,
        default_experiment: Experiment,
    ) -> Self {
        ModelInfo {
            model_name: model_identifier,
            model_identifier,
            description,
            default_experiment,
            can_handle_variable_communication_step_size: true,
            provides_directional_derivative: false,
            model_exchange: false,
        }
    }

    /// The same, with the Model Exchange interface too.
    pub const fn with_model_exchange(self) -> Self {
        ModelInfo {
            model_exchange: true,
            ..self
        }
    }

    /// The same, providing `fmi2GetDirectionalDerivative`.
    pub const fn with_directional_derivatives(self) -> Self {
        ModelInfo {
            provides_directional_derivative: true,
            ..self
        }
    }
}

/// `DefaultExperiment`.
#[derive(Clone, Copy, Debug)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

impl Experiment {
    /// From `start_time` to `stop_time` [s] in communication steps of `step_size` [s].
    pub const fn new(start_time: f64, stop_time: f64, step_size: f64) -> Self {
        Experiment {
            start_time,
            stop_time,
            step_size,
        }
    }
}

/// The log categories every FMU of the layer declares, in XML order.
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "Initialization, parameter checks, maneuver and mode changes",
    ),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    (
        "logStatusDiscard",
        "Steps the model could not complete (fmi2Discard)",
    ),
    (
        "logStatusError",
        "Calls that return fmi2Error, including illegal call sequences",
    ),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logAll", "Everything above"),
];

/// SI units the layer knows, as FMI `BaseUnit` exponents and factor.
/// (name, kg, m, s, rad, factor)
const UNITS: [(&str, i32, i32, i32, i32, f64); 14] = [
    ("s", 0, 0, 1, 0, 1.0),
    ("m", 0, 1, 0, 0, 1.0),
    ("m/s", 0, 1, -1, 0, 1.0),
    ("m/s2", 0, 1, -2, 0, 1.0),
    ("rad", 0, 0, 0, 1, 1.0),
    ("rad/s", 0, 0, -1, 1, 1.0),
    ("rad/s2", 0, 0, -2, 1, 1.0),
    ("rpm", 0, 0, -1, 1, std::f64::consts::PI / 30.0),
    ("rpm/s", 0, 0, -2, 1, std::f64::consts::PI / 30.0),
    ("N", 1, 1, -2, 0, 1.0),
    ("N.m", 1, 2, -2, 0, 1.0),
    ("kg/m3", 1, -3, 0, 0, 1.0),
    ("1/s", 0, 0, -1, 0, 1.0),
    ("kg.m2", 1, 2, 0, 0, 1.0),
];

/// The `BaseUnit` of `unit` as the layer defines it: exponents of kg, m, s, rad and the factor.
pub fn base_unit(unit: &str) -> Option<(i32, i32, i32, i32, f64)> {
    UNITS
        .iter()
        .find(|u| u.0 == unit)
        .map(|&(_, kg, m, s, rad, factor)| (kg, m, s, rad, factor))
}

/// Whether the layer can define `unit` in `UnitDefinitions`.
pub fn is_known_unit(unit: &str) -> bool {
    UNITS.iter().any(|u| u.0 == unit)
}

fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

fn b(x: bool) -> &'static str {
    if x {
        "true"
    } else {
        "false"
    }
}

/// 1-based index of the variable called `name` (ModelStructure uses these).
fn index_of(table: &[Variable], name: &str) -> usize {
    table
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("variable table refers to unknown variable {name:?}"))
        + 1
}

/// The XML text with the given GUID.
fn render(info: &ModelInfo, table: &[Variable], guid: &str) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" generationTool="auv-cosim fmi2 {}" variableNamingConvention="flat" numberOfEventIndicators="0">"#,
        esc(info.model_name),
        guid,
        esc(info.description),
        env!("CARGO_PKG_VERSION"),
    );
    let co_simulation = CoSimulation {
        model_identifier: info.model_identifier.to_string(),
        can_handle_variable_communication_step_size: info
            .can_handle_variable_communication_step_size,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: info.provides_directional_derivative,
        ..CoSimulation::default()
    };
    if info.model_exchange {
        let _ = writeln!(
            x,
            r#"  <ModelExchange modelIdentifier="{}" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="{}"/>"#,
            esc(&co_simulation.model_identifier),
            b(info.provides_directional_derivative)
        );
    }
    let _ = write!(
        x,
        r#"  <CoSimulation modelIdentifier="{}""#,
        esc(&co_simulation.model_identifier)
    );
    for (name, value) in co_simulation.flags() {
        let _ = write!(x, r#" {name}="{value}""#);
    }
    x.push_str("/>\n");
    let mut used: Vec<&str> = table.iter().filter_map(|v| v.unit).collect();
    used.sort_unstable();
    used.dedup();
    if !used.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for name in used {
            match UNITS.iter().find(|u| u.0 == name) {
                Some(&(_, kg, m, s, rad, factor)) => {
                    let mut attrs = String::new();
                    for (k, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
                        if e != 0 {
                            let _ = write!(attrs, r#" {k}="{e}""#);
                        }
                    }
                    if factor != 1.0 {
                        let _ = write!(attrs, r#" factor="{factor:?}""#);
                    }
                    let _ = writeln!(
                        x,
                        r#"    <Unit name="{}"><BaseUnit{attrs}/></Unit>"#,
                        esc(name)
                    );
                }
                None => {
                    let _ = writeln!(x, r#"    <Unit name="{}"/>"#, esc(name));
                }
            }
        }
        x.push_str("  </UnitDefinitions>\n");
    }
    x.push_str("  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            esc(desc)
        );
    }
    x.push_str("  </LogCategories>\n");
    let e = info.default_experiment;
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{:?}" stopTime="{:?}" stepSize="{:?}"/>"#,
        e.start_time, e.stop_time, e.step_size
    );
    x.push_str("  <ModelVariables>\n");
    for (i, v) in table.iter().enumerate() {
        let (causality, variability) = (v.causality, v.variability);
        let initial = match v.initial {
            Some(i) => format!(r#" initial="{i}""#),
            None => String::new(),
        };
        let _ = writeln!(
            x,
            r#"    <!-- index {} -->
    <ScalarVariable name="{}" valueReference="{i}" description="{}" causality="{causality}" variability="{variability}"{initial}>"#,
            i + 1,
            esc(v.name),
            esc(v.description),
        );
        let mut attrs = String::new();
        if let Some(u) = v.unit {
            let _ = write!(attrs, r#" unit="{}""#, esc(u));
        }
        match v.start {
            Start::None => {}
            Start::Real(s) => {
                let _ = write!(attrs, r#" start="{s:?}""#);
            }
            Start::Integer(s) => {
                let _ = write!(attrs, r#" start="{s}""#);
            }
            Start::Boolean(s) => {
                let _ = write!(attrs, r#" start="{}""#, b(s));
            }
            Start::String(s) => {
                let _ = write!(attrs, r#" start="{}""#, esc(s));
            }
        }
        for (key, bound) in [("min", v.min), ("max", v.max)] {
            match (bound, v.kind) {
                (Some(m), Kind::Integer) => {
                    let _ = write!(attrs, r#" {key}="{}""#, m as i64);
                }
                (Some(m), _) => {
                    let _ = write!(attrs, r#" {key}="{m:?}""#);
                }
                (None, _) => {}
            }
        }
        if let Some(of) = v.derivative_of {
            let _ = write!(attrs, r#" derivative="{}""#, index_of(table, of));
        }
        let tag = v.kind;
        let _ = writeln!(x, "      <{tag}{attrs}/>\n    </ScalarVariable>");
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let outputs: Vec<(usize, &Variable)> = table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for (index, v) in &outputs {
            match v.dependencies {
                Some(deps) => {
                    let list: Vec<String> = deps
                        .iter()
                        .map(|d| index_of(table, d).to_string())
                        .collect();
                    let _ = writeln!(
                        x,
                        r#"      <Unknown index="{index}" dependencies="{}"/>"#,
                        list.join(" ")
                    );
                }
                None => {
                    let _ = writeln!(x, r#"      <Unknown index="{index}"/>"#);
                }
            }
        }
        x.push_str("    </Outputs>\n");
    }
    let derivatives: Vec<usize> = table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.derivative_of.is_some())
        .map(|(i, _)| i + 1)
        .collect();
    if !derivatives.is_empty() {
        x.push_str("    <Derivatives>\n");
        for index in &derivatives {
            let _ = writeln!(x, r#"      <Unknown index="{index}"/>"#);
        }
        x.push_str("    </Derivatives>\n");
    }
    // Exactly the calculated outputs, calculated parameters and derivatives.
    let initial_unknowns: Vec<usize> = table
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.initial == Some(Initial::Calculated)
                && (matches!(
                    v.causality,
                    Causality::Output | Causality::CalculatedParameter
                ) || v.derivative_of.is_some())
        })
        .map(|(i, _)| i + 1)
        .collect();
    if !initial_unknowns.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for index in &initial_unknowns {
            let _ = writeln!(x, r#"      <Unknown index="{index}"/>"#);
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// FNV-1a, 64 bit, from a chosen offset basis.
fn fnv1a(bytes: &[u8], basis: u64) -> u64 {
    bytes.iter().fold(basis, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The GUID: a hash of the description itself, so any change to the table
/// (and so to the binary's behaviour at its interface) changes it, and an
/// archive that pairs a stale binary with a new XML is refused.
pub fn guid(info: &ModelInfo, table: &[Variable]) -> String {
    guid_of(&render(info, table, ""))
}

/// A GUID-shaped hash of `text` (`{8-4-4-4-12}` hex digits).
pub fn guid_of(text: &str) -> String {
    let a = fnv1a(text.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let b = fnv1a(text.as_bytes(), 0x6c62_272e_07bb_0142);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// The complete `modelDescription.xml`.
pub fn model_description(info: &ModelInfo, table: &[Variable]) -> String {
    render(info, table, &guid(info, table))
}

/// Checks stricter than `fmpy validate`: it misses an `initial` on an input
/// and dependencies on parameters, and we want every unit defined.
pub fn lint(table: &[Variable]) -> Vec<String> {
    let mut problems = Vec::new();
    let is_state = |name: &str| table.iter().any(|v| v.derivative_of == Some(name));
    for (i, v) in table.iter().enumerate() {
        if table[..i].iter().any(|w| w.name == v.name) {
            problems.push(format!("{}: name is not unique", v.name));
        }
        if v.causality == Causality::Input && v.initial.is_some() {
            problems.push(format!(
                "{}: an input must not have an initial attribute",
                v.name
            ));
        }
        if matches!(v.causality, Causality::Input | Causality::Parameter) && v.start == Start::None
        {
            problems.push(format!(
                "{}: inputs and parameters need a start value",
                v.name
            ));
        }
        let start = match v.start {
            Start::Real(x) => Some(x),
            Start::Integer(k) => Some(k as f64),
            _ => None,
        };
        if let Some(why) = start.and_then(|x| v.violation(x)) {
            problems.push(format!("start value: {why}"));
        }
        let integral = |b: Option<f64>| b.is_none_or(|m| m.fract() == 0.0);
        if v.kind == Kind::Integer && !(integral(v.min) && integral(v.max)) {
            problems.push(format!(
                "{}: an Integer's min and max must be integers",
                v.name
            ));
        }
        if !matches!(v.kind, Kind::Real | Kind::Integer)
            && (v.min.is_some() || v.max.is_some() || v.rule != Rule::Any)
        {
            problems.push(format!("{}: only Reals and Integers have bounds", v.name));
        }
        if let Some(c) = v.choices {
            let mut named: Vec<i32> = c.items.iter().map(|i| i.value).collect();
            named.sort_unstable();
            let allowed = match v.rule {
                Rule::OneOf(set) => {
                    let mut set = set.to_vec();
                    set.sort_unstable();
                    Some(set)
                }
                _ => None,
            };
            if v.kind != Kind::Integer || allowed.as_ref() != Some(&named) {
                problems.push(format!(
                    "{}: named choices need an Integer whose one_of allows exactly their values",
                    v.name
                ));
            }
        }
        if matches!(v.rule, Rule::OneOf(_)) && v.kind != Kind::Integer {
            problems.push(format!("{}: one_of is for Integers", v.name));
        }
        if let Some(u) = v.unit {
            if !is_known_unit(u) {
                problems.push(format!("{}: unit {u:?} has no BaseUnit definition", v.name));
            }
        }
        if let Some(of) = v.derivative_of {
            match table.iter().find(|w| w.name == of) {
                Some(s) if s.kind == Kind::Real && s.variability == Variability::Continuous => {}
                _ => problems.push(format!(
                    "{}: derivative of {of:?}, which is not a continuous Real",
                    v.name
                )),
            }
        }
        match (v.causality, v.dependencies) {
            (Causality::Output, None) => problems.push(format!(
                "{}: an output must declare its dependencies",
                v.name
            )),
            (_, Some(deps)) => {
                for d in deps {
                    match table.iter().find(|w| w.name == *d) {
                        Some(w) if w.causality == Causality::Input || is_state(w.name) => {}
                        _ => problems.push(format!(
                            "{}: depends on {d:?}, which is not an input or a state",
                            v.name
                        )),
                    }
                }
            }
            _ => {}
        }
    }
    problems
}

/// Compare the checked-in `modelDescription/<id>.xml` with the table; with
/// `AUV_BLESS=1` in the environment, rewrite it instead. For model tests.
pub fn check_checked_in(
    path: &std::path::Path,
    info: &ModelInfo,
    table: &[Variable],
) -> Result<(), String> {
    let text = model_description(info, table);
    if std::env::var_os("AUV_BLESS").is_some_and(|v| v == "1") {
        return std::fs::write(path, &text).map_err(|e| format!("{}: {e}", path.display()));
    }
    let on_disk = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if on_disk != text {
        let line = on_disk
            .lines()
            .zip(text.lines())
            .position(|(a, b)| a != b)
            .map_or(0, |i| i + 1);
        return Err(format!(
            "{} differs from the variable table (first at line {line}); regenerate with AUV_BLESS=1 cargo test",
            path.display()
        ));
    }
    Ok(())
}
