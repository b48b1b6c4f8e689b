//! `modelDescription.xml`, generated from the model's [`ModelInfo`] and its
//! variable table, and the GUID that ties a binary to that text.

use crate::variables::{Causality, Initial, Kind, Rule, Start, Variability, Variable};
use auv_numerics::hash::{fnv1a, FNV_OFFSET};
use fmi2_schema::description as md;
use fmi2_schema::{CoSimulation, ModelExchange};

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
    /// From `start_time` to `stop_time` \[s\] in communication steps of `step_size` \[s\].
    pub const fn new(start_time: f64, stop_time: f64, step_size: f64) -> Self {
        Experiment {
            start_time,
            stop_time,
            step_size,
        }
    }
}

/// `<DefaultExperiment>` (the same element in FMI 2.0 and 3.0), without a tolerance.
impl From<Experiment> for md::DefaultExperiment {
    fn from(e: Experiment) -> Self {
        md::DefaultExperiment {
            start_time: Some(e.start_time),
            stop_time: Some(e.stop_time),
            step_size: Some(e.step_size),
            tolerance: None,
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

/// `<LogCategories>` (the same element in FMI 2.0 and 3.0): [`LOG_CATEGORIES`], with the
/// functions their descriptions name spelled with `prefix`, the version's (`fmi2`, `fmi3`).
pub fn log_categories(prefix: &str) -> md::LogCategories {
    md::LogCategories {
        categories: LOG_CATEGORIES
            .iter()
            .map(|(name, description)| md::Category {
                name: name.to_string(),
                description: Some(description.replace("fmi2", prefix)),
            })
            .collect(),
    }
}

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
fn base_unit(unit: &str) -> Option<(i32, i32, i32, i32, f64)> {
    UNITS
        .iter()
        .find(|u| u.0 == unit)
        .map(|&(_, kg, m, s, rad, factor)| (kg, m, s, rad, factor))
}

/// Whether the layer can define `unit` in `UnitDefinitions`.
pub fn is_known_unit(unit: &str) -> bool {
    UNITS.iter().any(|u| u.0 == unit)
}

/// 1-based index of the variable called `name` (ModelStructure uses these).
fn index_of(table: &[Variable], name: &str) -> u32 {
    let i = table
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("variable table refers to unknown variable {name:?}"));
    i as u32 + 1
}

/// `<UnitDefinitions>` (the same element in FMI 2.0 and 3.0): each unit the table uses, sorted
/// by name, with its base units.
pub fn unit_definitions(table: &[Variable]) -> Option<md::UnitDefinitions> {
    let mut used: Vec<&str> = table.iter().filter_map(|v| v.unit).collect();
    used.sort_unstable();
    used.dedup();
    let units = used.into_iter().map(|name| md::Unit {
        name: name.to_string(),
        base_unit: base_unit(name).map(|(kg, m, s, rad, factor)| {
            let exponent = |e: i32| (e != 0).then_some(e);
            md::BaseUnit {
                kg: exponent(kg),
                m: exponent(m),
                s: exponent(s),
                rad: exponent(rad),
                factor: (factor != 1.0).then_some(factor),
                ..md::BaseUnit::default()
            }
        }),
        display_units: Vec::new(),
    });
    let units: Vec<md::Unit> = units.collect();
    (!units.is_empty()).then_some(md::UnitDefinitions { units })
}

/// The `<ScalarVariable>` of table entry `i`.
fn scalar_variable(table: &[Variable], i: usize) -> md::ScalarVariable {
    let v = &table[i];
    let bound = |b: Option<f64>| b.map(|m| m as i32);
    let start = v.start;
    let kind = match v.kind {
        Kind::Real => md::VariableKind::Real(md::Real {
            unit: v.unit.map(str::to_string),
            min: v.min,
            max: v.max,
            start: match start {
                Start::Real(x) => Some(x),
                _ => None,
            },
            derivative: v.derivative_of.map(|of| index_of(table, of)),
            ..md::Real::default()
        }),
        Kind::Integer => md::VariableKind::Integer(md::Integer {
            min: bound(v.min),
            max: bound(v.max),
            start: match start {
                Start::Integer(k) => Some(k),
                _ => None,
            },
            ..md::Integer::default()
        }),
        Kind::Boolean => md::VariableKind::Boolean(md::Boolean {
            start: match start {
                Start::Boolean(b) => Some(b),
                _ => None,
            },
            ..md::Boolean::default()
        }),
        Kind::String => md::VariableKind::String(md::StringVariable {
            start: match start {
                Start::String(s) => Some(s.to_string()),
                _ => None,
            },
            ..md::StringVariable::default()
        }),
    };
    md::ScalarVariable {
        name: v.name.to_string(),
        value_reference: i as u32,
        description: Some(v.description.to_string()),
        causality: Some(v.causality),
        variability: Some(v.variability),
        initial: v.initial,
        can_handle_multiple_set_per_time_instant: None,
        kind,
        annotations: (),
    }
}

/// Whether `v` is an initial unknown of `<ModelStructure>` (in FMI 2.0 and 3.0): a calculated
/// output, calculated parameter or derivative.
pub fn is_initial_unknown(v: &Variable) -> bool {
    v.initial == Some(Initial::Calculated)
        && (matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) || v.derivative_of.is_some())
}

/// `<ModelStructure>`: the outputs with their dependencies, the derivatives, and the initial
/// unknowns ([`is_initial_unknown`]).
fn model_structure(table: &[Variable]) -> md::ModelStructure {
    let list = |keep: &dyn Fn(&Variable) -> bool, with_dependencies: bool| {
        let unknowns: Vec<md::Unknown> = table
            .iter()
            .enumerate()
            .filter(|(_, v)| keep(v))
            .map(|(i, v)| md::Unknown {
                index: i as u32 + 1,
                dependencies: v
                    .dependencies
                    .filter(|_| with_dependencies)
                    .map(|deps| deps.iter().map(|d| index_of(table, d)).collect()),
                dependencies_kind: None,
            })
            .collect();
        (!unknowns.is_empty()).then_some(md::Unknowns { unknowns })
    };
    md::ModelStructure {
        outputs: list(&|v| v.causality == Causality::Output, true),
        derivatives: list(&|v| v.derivative_of.is_some(), false),
        initial_unknowns: list(&is_initial_unknown, false),
    }
}

/// The document with the given GUID.
pub fn document(info: &ModelInfo, table: &[Variable], guid: &str) -> md::ModelDescription {
    md::ModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_name.into(),
        guid: guid.into(),
        description: Some(info.description.into()),
        generation_tool: Some(format!("auv-cosim fmi2 {}", env!("CARGO_PKG_VERSION"))),
        variable_naming_convention: Some("flat".into()),
        number_of_event_indicators: Some(0),
        model_exchange: info.model_exchange.then(|| ModelExchange {
            model_identifier: info.model_identifier.to_string(),
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: info.provides_directional_derivative,
            ..ModelExchange::default()
        }),
        co_simulation: Some(CoSimulation {
            model_identifier: info.model_identifier.to_string(),
            can_handle_variable_communication_step_size: info
                .can_handle_variable_communication_step_size,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: info.provides_directional_derivative,
            ..CoSimulation::default()
        }),
        unit_definitions: unit_definitions(table),
        log_categories: Some(log_categories("fmi2")),
        default_experiment: Some(info.default_experiment.into()),
        model_variables: md::ModelVariables {
            variables: (0..table.len())
                .map(|i| scalar_variable(table, i))
                .collect(),
        },
        model_structure: model_structure(table),
        ..md::ModelDescription::default()
    }
}

/// The XML text with the given GUID. Writing our own types cannot fail but through a bug in
/// the serializer, which a model test would show at once.
fn xml_text(info: &ModelInfo, table: &[Variable], guid: &str) -> String {
    document(info, table, guid)
        .write()
        .unwrap_or_else(|e| panic!("modelDescription.xml of {}: {e}", info.model_identifier))
}

/// The GUID: a hash of the description itself, so any change to the table
/// (and so to the binary's behaviour at its interface) changes it, and an
/// archive that pairs a stale binary with a new XML is refused.
pub fn guid(info: &ModelInfo, table: &[Variable]) -> String {
    guid_of(&xml_text(info, table, ""))
}

/// A GUID-shaped hash of `text` (`{8-4-4-4-12}` hex digits).
pub fn guid_of(text: &str) -> String {
    let a = fnv1a(text.as_bytes(), FNV_OFFSET);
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
    xml_text(info, table, &guid(info, table))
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
    matches_checked_in(path, &model_description(info, table))
}

/// Compare the checked-in description at `path` with `text`, the one its table generates (of
/// either FMI version); with `AUV_BLESS=1` in the environment, write `text` there instead,
/// with any folder it needs.
pub fn matches_checked_in(path: &std::path::Path, text: &str) -> Result<(), String> {
    let failed = |e: std::io::Error| format!("{}: {e}", path.display());
    if std::env::var_os("AUV_BLESS").is_some_and(|v| v == "1") {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        return std::fs::write(path, text).map_err(failed);
    }
    let on_disk = std::fs::read_to_string(path).map_err(failed)?;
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
