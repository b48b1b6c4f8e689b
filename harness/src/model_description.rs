//! Typed view of an FMI 2.0 `modelDescription.xml`.
//!
//! The XML is deserialized with serde + quick-xml into "raw" structs that mirror the schema
//! (attributes are `@name`), then converted into [`ModelDescription`], which is what the rest of
//! the harness uses: enums instead of strings, the unit resolved through `declaredType`, and the
//! ModelStructure dependencies turned into variable indices. The conversion is where we reject
//! what a master cannot work with (no CoSimulation element, duplicate names, bad indices), so the
//! importer and the master never have to re-validate.

use anyhow::{anyhow, bail, Context, Result};
use serde::Deserialize;
use std::collections::HashMap;

/// FMI 2.0 causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    fn parse(s: &str) -> Result<Self> {
        Ok(match s {
            "parameter" => Self::Parameter,
            "calculatedParameter" => Self::CalculatedParameter,
            "input" => Self::Input,
            "output" => Self::Output,
            "local" => Self::Local,
            "independent" => Self::Independent,
            _ => bail!("unknown causality '{s}'"),
        })
    }

    /// The spelling used in the XML (and in our error messages and documentation).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
            Self::Independent => "independent",
        }
    }
}

/// FMI 2.0 variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    fn parse(s: &str) -> Result<Self> {
        Ok(match s {
            "constant" => Self::Constant,
            "fixed" => Self::Fixed,
            "tunable" => Self::Tunable,
            "discrete" => Self::Discrete,
            "continuous" => Self::Continuous,
            _ => bail!("unknown variability '{s}'"),
        })
    }

    /// The spelling used in the XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

/// The base type of a scalar variable. Enumerations are exchanged as Integer (FMI 2.0 §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl VarType {
    /// The spelling used in the XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Real => "Real",
            Self::Integer => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
            Self::Enumeration => "Enumeration",
        }
    }

    /// The FMI get/set function family that moves values of this type.
    pub fn wire_type(self) -> VarType {
        match self {
            Self::Enumeration => Self::Integer,
            t => t,
        }
    }
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<String>,
    pub var_type: VarType,
    /// The start value as written in the XML (typed parsing happens where it is used).
    pub start: Option<String>,
    /// The unit, from the variable or else from its `declaredType`.
    pub unit: Option<String>,
    /// For a state derivative: the 1-based index of the state it is the derivative of.
    pub derivative: Option<usize>,
    /// The declared `min` / `max` (Real, Integer, Enumeration), for checks at load time.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// One `<Unknown>` of the ModelStructure, with 0-based indices into `variables`.
#[derive(Debug, Clone)]
pub struct Unknown {
    pub variable: usize,
    /// `None`: the attribute was omitted, meaning "depends on all knowns" (FMI 2.0 §2.2.8).
    /// `Some(vec![])`: explicitly no dependencies (no direct feedthrough).
    pub dependencies: Option<Vec<usize>>,
}

/// The `<CoSimulation>` element: model identifier and capability flags.
#[derive(Debug, Clone, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

impl CoSimulation {
    /// (name, value) of every boolean capability flag, in XSD order, for `inspect` and docs.
    pub fn flags(&self) -> Vec<(&'static str, String)> {
        vec![
            ("needsExecutionTool", self.needs_execution_tool.to_string()),
            (
                "canHandleVariableCommunicationStepSize",
                self.can_handle_variable_communication_step_size.to_string(),
            ),
            (
                "canInterpolateInputs",
                self.can_interpolate_inputs.to_string(),
            ),
            (
                "maxOutputDerivativeOrder",
                self.max_output_derivative_order.to_string(),
            ),
            (
                "canRunAsynchronuously",
                self.can_run_asynchronuously.to_string(),
            ),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                self.can_be_instantiated_only_once_per_process.to_string(),
            ),
            (
                "canNotUseMemoryManagementFunctions",
                self.can_not_use_memory_management_functions.to_string(),
            ),
            (
                "canGetAndSetFMUstate",
                self.can_get_and_set_fmu_state.to_string(),
            ),
            (
                "canSerializeFMUstate",
                self.can_serialize_fmu_state.to_string(),
            ),
            (
                "providesDirectionalDerivative",
                self.provides_directional_derivative.to_string(),
            ),
        ]
    }
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// A `<Unit>` of `<UnitDefinitions>` (the BaseUnit exponents are kept as text for display).
#[derive(Debug, Clone)]
pub struct UnitDef {
    pub name: String,
    pub base_unit: Option<String>,
}

/// The parsed model description.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub generation_tool: Option<String>,
    pub co_simulation: CoSimulation,
    pub units: Vec<UnitDef>,
    pub default_experiment: Option<DefaultExperiment>,
    pub log_categories: Vec<String>,
    pub variables: Vec<Variable>,
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    /// Parse the XML text of a `modelDescription.xml`.
    pub fn parse(xml: &str) -> Result<Self> {
        let raw: RawModelDescription = quick_xml::de::from_str(xml)
            .context("modelDescription.xml is not valid FMI 2.0 XML")?;
        Self::from_raw(raw)
    }

    /// Index of the variable called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.index_of(name).map(|i| &self.variables[i])
    }

    /// Indices of the variables with the given causality, in ModelVariables order.
    pub fn with_causality(&self, c: Causality) -> impl Iterator<Item = usize> + '_ {
        self.variables
            .iter()
            .enumerate()
            .filter(move |(_, v)| v.causality == c)
            .map(|(i, _)| i)
    }

    /// The direct-feedthrough dependencies of output variable `var` (0-based index), as
    /// 0-based variable indices. An output missing from ModelStructure, or whose
    /// `dependencies` attribute is omitted, depends on every input (the spec's default).
    pub fn output_dependencies(&self, var: usize) -> Vec<usize> {
        match self.outputs.iter().find(|u| u.variable == var) {
            Some(Unknown {
                dependencies: Some(d),
                ..
            }) => d.clone(),
            _ => self.with_causality(Causality::Input).collect(),
        }
    }

    fn from_raw(raw: RawModelDescription) -> Result<Self> {
        if raw.fmi_version != "2.0" {
            bail!(
                "fmiVersion is '{}', only FMI 2.0 is supported",
                raw.fmi_version
            );
        }
        let cs = raw.co_simulation.ok_or_else(|| {
            anyhow!("the FMU has no <CoSimulation> element (model exchange only FMUs are not supported)")
        })?;
        let co_simulation = CoSimulation {
            model_identifier: cs.model_identifier,
            needs_execution_tool: cs.needs_execution_tool.unwrap_or(false),
            can_handle_variable_communication_step_size: cs
                .can_handle_variable_communication_step_size
                .unwrap_or(false),
            can_interpolate_inputs: cs.can_interpolate_inputs.unwrap_or(false),
            max_output_derivative_order: cs.max_output_derivative_order.unwrap_or(0),
            can_run_asynchronuously: cs.can_run_asynchronuously.unwrap_or(false),
            can_be_instantiated_only_once_per_process: cs
                .can_be_instantiated_only_once_per_process
                .unwrap_or(false),
            can_not_use_memory_management_functions: cs
                .can_not_use_memory_management_functions
                .unwrap_or(false),
            can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state.unwrap_or(false),
            can_serialize_fmu_state: cs.can_serialize_fmu_state.unwrap_or(false),
            provides_directional_derivative: cs.provides_directional_derivative.unwrap_or(false),
        };

        let type_units: HashMap<String, String> = raw
            .type_definitions
            .map(|t| t.simple_types)
            .unwrap_or_default()
            .into_iter()
            .filter_map(|s| Some((s.name, s.real?.unit?)))
            .collect();

        let mut variables = Vec::with_capacity(raw.model_variables.variables.len());
        let mut by_name = HashMap::new();
        for (i, v) in raw.model_variables.variables.into_iter().enumerate() {
            let ctx = || format!("ScalarVariable #{} '{}'", i + 1, v.name);
            let (var_type, attrs) = if let Some(a) = v.real {
                (VarType::Real, a)
            } else if let Some(a) = v.integer {
                (VarType::Integer, a)
            } else if let Some(a) = v.boolean {
                (VarType::Boolean, a)
            } else if let Some(a) = v.string {
                (VarType::String, a)
            } else if let Some(a) = v.enumeration {
                (VarType::Enumeration, a)
            } else {
                bail!("{} has no type element (Real, Integer, ...)", ctx());
            };
            let causality =
                Causality::parse(v.causality.as_deref().unwrap_or("local")).with_context(ctx)?;
            let variability = match v.variability.as_deref() {
                Some(s) => Variability::parse(s).with_context(ctx)?,
                // FMI 2.0 default is continuous, which is only legal for Real.
                None if var_type == VarType::Real => Variability::Continuous,
                None => Variability::Discrete,
            };
            let unit = attrs.unit.or_else(|| {
                attrs
                    .declared_type
                    .and_then(|t| type_units.get(&t).cloned())
            });
            let min = attrs.min.as_deref().map(|m| bound(m, "min"));
            let min = min.transpose().with_context(ctx)?;
            let max = attrs.max.as_deref().map(|m| bound(m, "max"));
            let max = max.transpose().with_context(ctx)?;
            if by_name.insert(v.name.clone(), i).is_some() {
                bail!("duplicate variable name '{}'", v.name);
            }
            variables.push(Variable {
                name: v.name,
                value_reference: v.value_reference,
                description: v.description,
                causality,
                variability,
                initial: v.initial,
                var_type,
                start: attrs.start,
                unit,
                derivative: attrs.derivative,
                min,
                max,
            });
        }

        let n = variables.len();
        let convert = |list: Option<RawUnknownList>, what: &str| -> Result<Vec<Unknown>> {
            let mut out = Vec::new();
            for u in list.map(|l| l.unknowns).unwrap_or_default() {
                let check = |idx: usize| -> Result<usize> {
                    if idx == 0 || idx > n {
                        bail!("ModelStructure/{what}: index {idx} is not a variable (1..={n})");
                    }
                    Ok(idx - 1)
                };
                let variable = check(u.index)?;
                let dependencies = match u.dependencies {
                    None => None,
                    Some(s) => Some(
                        s.split_whitespace()
                            .map(|t| {
                                t.parse::<usize>()
                                    .map_err(|_| anyhow!("ModelStructure/{what}: bad index '{t}'"))
                                    .and_then(check)
                            })
                            .collect::<Result<Vec<_>>>()?,
                    ),
                };
                out.push(Unknown {
                    variable,
                    dependencies,
                });
            }
            Ok(out)
        };
        let ms = raw.model_structure.unwrap_or_default();
        let outputs = convert(ms.outputs, "Outputs")?;
        let derivatives = convert(ms.derivatives, "Derivatives")?;
        let initial_unknowns = convert(ms.initial_unknowns, "InitialUnknowns")?;

        Ok(Self {
            fmi_version: raw.fmi_version,
            model_name: raw.model_name,
            guid: raw.guid,
            description: raw.description,
            generation_tool: raw.generation_tool,
            co_simulation,
            units: raw
                .unit_definitions
                .map(|u| u.units)
                .unwrap_or_default()
                .into_iter()
                .map(|u| UnitDef {
                    name: u.name,
                    base_unit: u.base_unit.map(|b| b.describe()),
                })
                .collect(),
            default_experiment: raw.default_experiment.map(|d| DefaultExperiment {
                start_time: d.start_time,
                stop_time: d.stop_time,
                tolerance: d.tolerance,
                step_size: d.step_size,
            }),
            log_categories: raw
                .log_categories
                .map(|l| l.categories.into_iter().map(|c| c.name).collect())
                .unwrap_or_default(),
            variables,
            outputs,
            derivatives,
            initial_unknowns,
            by_name,
        })
    }
}

// ---- raw serde mirror of the XSD (only what we use; unknown elements are ignored) ----

#[derive(Deserialize)]
struct RawModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@generationTool")]
    generation_tool: Option<String>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<RawCoSimulation>,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: Option<RawUnitDefinitions>,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: Option<RawTypeDefinitions>,
    #[serde(rename = "LogCategories")]
    log_categories: Option<RawLogCategories>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<RawDefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    model_variables: RawModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: Option<RawModelStructure>,
}

#[derive(Deserialize)]
struct RawCoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: Option<bool>,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: Option<bool>,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: Option<bool>,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: Option<u32>,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: Option<bool>,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: Option<bool>,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: Option<bool>,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: Option<bool>,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: Option<bool>,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: Option<bool>,
}

#[derive(Deserialize)]
struct RawUnitDefinitions {
    #[serde(rename = "Unit", default)]
    units: Vec<RawUnit>,
}

#[derive(Deserialize)]
struct RawUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base_unit: Option<RawBaseUnit>,
}

#[derive(Deserialize)]
struct RawBaseUnit {
    #[serde(rename = "@kg")]
    kg: Option<i32>,
    #[serde(rename = "@m")]
    m: Option<i32>,
    #[serde(rename = "@s")]
    s: Option<i32>,
    #[serde(rename = "@A")]
    a: Option<i32>,
    #[serde(rename = "@K")]
    k: Option<i32>,
    #[serde(rename = "@mol")]
    mol: Option<i32>,
    #[serde(rename = "@cd")]
    cd: Option<i32>,
    #[serde(rename = "@rad")]
    rad: Option<i32>,
    #[serde(rename = "@factor")]
    factor: Option<f64>,
    #[serde(rename = "@offset")]
    offset: Option<f64>,
}

impl RawBaseUnit {
    /// A compact human form such as `kg·m·s^-2` (factor/offset appended when not trivial).
    fn describe(&self) -> String {
        let mut parts = Vec::new();
        for (sym, e) in [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("K", self.k),
            ("mol", self.mol),
            ("cd", self.cd),
            ("rad", self.rad),
        ] {
            match e {
                Some(0) | None => {}
                Some(1) => parts.push(sym.to_string()),
                Some(e) => parts.push(format!("{sym}^{e}")),
            }
        }
        let mut s = if parts.is_empty() {
            "1".to_string()
        } else {
            parts.join("·")
        };
        if let Some(f) = self.factor.filter(|f| *f != 1.0) {
            s = format!("{f}·{s}");
        }
        if let Some(o) = self.offset.filter(|o| *o != 0.0) {
            s = format!("{s} + {o}");
        }
        s
    }
}

#[derive(Deserialize)]
struct RawTypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    simple_types: Vec<RawSimpleType>,
}

#[derive(Deserialize)]
struct RawSimpleType {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Real")]
    real: Option<RawTypeAttrs>,
}

#[derive(Deserialize)]
struct RawLogCategories {
    #[serde(rename = "Category", default)]
    categories: Vec<RawCategory>,
}

#[derive(Deserialize)]
struct RawCategory {
    #[serde(rename = "@name")]
    name: String,
}

#[derive(Deserialize)]
struct RawDefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    stop_time: Option<f64>,
    #[serde(rename = "@tolerance")]
    tolerance: Option<f64>,
    #[serde(rename = "@stepSize")]
    step_size: Option<f64>,
}

#[derive(Deserialize)]
struct RawModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<RawScalarVariable>,
}

#[derive(Deserialize)]
struct RawScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@causality")]
    causality: Option<String>,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "@initial")]
    initial: Option<String>,
    #[serde(rename = "Real")]
    real: Option<RawTypeAttrs>,
    #[serde(rename = "Integer")]
    integer: Option<RawTypeAttrs>,
    #[serde(rename = "Boolean")]
    boolean: Option<RawTypeAttrs>,
    #[serde(rename = "String")]
    string: Option<RawTypeAttrs>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<RawTypeAttrs>,
}

#[derive(Deserialize)]
struct RawTypeAttrs {
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
    #[serde(rename = "@derivative")]
    derivative: Option<usize>,
    #[serde(rename = "@min")]
    min: Option<String>,
    #[serde(rename = "@max")]
    max: Option<String>,
}

/// A `min` / `max` attribute as a number.
fn bound(s: &str, what: &str) -> Result<f64> {
    s.trim()
        .parse()
        .map_err(|_| anyhow!("{what} = '{s}' is not a number"))
}

#[derive(Deserialize, Default)]
struct RawModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Option<RawUnknownList>,
    #[serde(rename = "Derivatives")]
    derivatives: Option<RawUnknownList>,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Option<RawUnknownList>,
}

#[derive(Deserialize)]
struct RawUnknownList {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<RawUnknown>,
}

#[derive(Deserialize)]
struct RawUnknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}" generationTool="t">
  <CoSimulation modelIdentifier="m" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit><Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Speed"><Real unit="m/s"/></SimpleType></TypeDefinitions>
  <LogCategories><Category name="logAll"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real declaredType="Speed" start="1"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="1" causality="output" initial="exact"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed"><Integer start="3"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies=""/><Unknown index="3"/></Outputs>
  </ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_variables_units_and_dependencies() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.co_simulation.model_identifier, "m");
        assert!(md.co_simulation.can_handle_variable_communication_step_size);
        assert_eq!(md.variables.len(), 4);
        assert_eq!(md.variable("u").unwrap().unit.as_deref(), Some("m/s"));
        assert_eq!(md.variable("n").unwrap().var_type, VarType::Integer);
        assert_eq!(md.variable("n").unwrap().variability, Variability::Fixed);
        assert_eq!(md.output_dependencies(1), Vec::<usize>::new());
        assert_eq!(md.output_dependencies(2), vec![0]);
        assert_eq!(md.default_experiment.unwrap().step_size, Some(0.01));
        assert_eq!(md.units[1].base_unit.as_deref(), Some("m·s^-1"));
    }

    #[test]
    fn rejects_bad_index() {
        let bad = XML.replace(r#"<Unknown index="3"/>"#, r#"<Unknown index="9"/>"#);
        let e = ModelDescription::parse(&bad).unwrap_err();
        assert!(format!("{e:#}").contains("index 9"), "{e:#}");
    }
}
