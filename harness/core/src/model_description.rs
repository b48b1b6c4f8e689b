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

/// The type element of a variable (the harness's short name for it).
pub use fmi2_schema::VariableType as VarType;
pub use fmi2_schema::{Causality, CoSimulation, Initial, ValueType, Variability};

/// One `<ScalarVariable>`.
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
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
    /// Parse a `modelDescription.xml` as read from disk, decoded per its XML declaration.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self> {
        Self::parse(&decode(bytes)?)
    }

    /// Parse the XML text of a `modelDescription.xml`.
    pub fn parse(xml: &str) -> Result<Self> {
        // The error's Display already includes its sources: as a context it would print its
        // cause three times.
        let raw: RawModelDescription = quick_xml::de::from_str(xml)
            .map_err(|e| anyhow!("modelDescription.xml is not valid FMI 2.0 XML: {e}"))?;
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
        let co_simulation = cs.0;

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
            let causality: Causality = v
                .causality
                .as_deref()
                .unwrap_or("local")
                .parse()
                .with_context(ctx)?;
            let variability = match v.variability.as_deref() {
                Some(s) => s.parse().with_context(ctx)?,
                // FMI 2.0 default is continuous, which is only legal for Real.
                None if var_type == VarType::Real => Variability::Continuous,
                None => Variability::Discrete,
            };
            let unit = attrs.unit.or_else(|| {
                attrs
                    .declared_type
                    .and_then(|t| type_units.get(&t).cloned())
            });
            let initial = match v.initial.as_deref() {
                Some(s) => Some(s.parse::<Initial>().with_context(ctx)?),
                None => None,
            };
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
                initial,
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

/// The text of an XML document in the encoding its declaration names: UTF-8 (also when it
/// names none, as XML 1.0 says) or ISO-8859-1, which maps each byte to the code point of the
/// same number. Tools such as Dymola have written the latter.
fn decode(bytes: &[u8]) -> Result<String> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let declared = declared_encoding(bytes);
    match declared.as_deref().map(str::to_ascii_uppercase).as_deref() {
        None | Some("UTF-8" | "UTF8" | "US-ASCII" | "ASCII") => String::from_utf8(bytes.to_vec())
            .map_err(|e| {
                anyhow!(
                    "modelDescription.xml is not valid UTF-8 (byte {}) and its XML declaration names no other encoding",
                    e.utf8_error().valid_up_to()
                )
            }),
        Some("ISO-8859-1" | "ISO8859-1" | "ISO_8859-1" | "LATIN1" | "LATIN-1" | "L1") => {
            Ok(bytes.iter().map(|&b| char::from(b)).collect())
        }
        Some(_) => bail!(
            "modelDescription.xml is encoded as '{}'; only UTF-8 and ISO-8859-1 can be read",
            declared.unwrap_or_default()
        ),
    }
}

/// The `encoding` of an `<?xml ...?>` declaration at the start of `bytes`, if there is one.
fn declared_encoding(bytes: &[u8]) -> Option<String> {
    let head = bytes.strip_prefix(b"<?xml")?;
    let decl = &head[..head.windows(2).position(|w| w == b"?>")?];
    let decl = std::str::from_utf8(decl).ok()?;
    let rest = decl[decl.find("encoding")? + "encoding".len()..].trim_start();
    let rest = rest.strip_prefix('=')?.trim_start();
    let quote = rest.chars().next().filter(|c| *c == '"' || *c == '\'')?;
    let value = &rest[1..];
    Some(value[..value.find(quote)?].to_string())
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

/// `<CoSimulation>`, read attribute by attribute into the shared [`CoSimulation`] (whose
/// attribute names live in `fmi2-schema`); child elements such as `<SourceFiles>` are skipped.
struct RawCoSimulation(CoSimulation);

impl<'de> Deserialize<'de> for RawCoSimulation {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = RawCoSimulation;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a <CoSimulation> element")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<Self::Value, A::Error> {
                use serde::de::Error;
                let mut cs = CoSimulation::default();
                let mut identifier = None;
                while let Some(key) = map.next_key::<String>()? {
                    match key.strip_prefix('@') {
                        Some("modelIdentifier") => identifier = Some(map.next_value::<String>()?),
                        Some(name) => {
                            let value = map.next_value::<String>()?;
                            cs.set_flag(name, &value).map_err(A::Error::custom)?;
                        }
                        None => {
                            map.next_value::<serde::de::IgnoredAny>()?;
                        }
                    }
                }
                cs.model_identifier =
                    identifier.ok_or_else(|| A::Error::missing_field("@modelIdentifier"))?;
                Ok(RawCoSimulation(cs))
            }
        }
        d.deserialize_map(Visitor)
    }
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
    fn co_simulation_flags_are_read_and_children_skipped() {
        let xml = XML.replace(
            r#"canNotUseMemoryManagementFunctions="true"/>"#,
            r#"canRunAsynchronuously="1" maxOutputDerivativeOrder="2"><SourceFiles><File name="m.c"/></SourceFiles></CoSimulation>"#,
        );
        let cs = ModelDescription::parse(&xml).unwrap().co_simulation;
        assert!(cs.can_run_asynchronuously && cs.can_handle_variable_communication_step_size);
        assert!(
            !cs.can_not_use_memory_management_functions,
            "absent means false"
        );
        assert_eq!(cs.max_output_derivative_order, 2);
        let bad = XML.replace(
            r#"canNotUseMemoryManagementFunctions="true""#,
            r#"canNotUseMemoryManagementFunctions="yes""#,
        );
        let e = format!("{:#}", ModelDescription::parse(&bad).unwrap_err());
        assert!(
            e.contains(r#"canNotUseMemoryManagementFunctions="yes" is not a boolean"#),
            "{e}"
        );
    }

    #[test]
    fn the_declared_encoding_decides_how_bytes_are_read() {
        assert_eq!(
            declared_encoding(br#"<?xml version="1.0" encoding='latin1'?><a/>"#).as_deref(),
            Some("latin1")
        );
        assert_eq!(
            declared_encoding(br#"<?xml version="1.0"?><a encoding="x"/>"#),
            None
        );
        assert_eq!(
            decode(b"<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\xe9")
                .unwrap()
                .chars()
                .last(),
            Some('é')
        );
        assert_eq!(decode(b"\xEF\xBB\xBF<a>\xc3\xa9</a>").unwrap(), "<a>é</a>");
        assert!(decode(b"<a>\xe9</a>").is_err());
    }

    #[test]
    fn rejects_bad_index() {
        let bad = XML.replace(r#"<Unknown index="3"/>"#, r#"<Unknown index="9"/>"#);
        let e = ModelDescription::parse(&bad).unwrap_err();
        assert!(format!("{e:#}").contains("index 9"), "{e:#}");
    }
}
