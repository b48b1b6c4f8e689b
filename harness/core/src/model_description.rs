//! The master's version-neutral view of a model description.
//!
//! The XML is read into the document type of its FMI version (`fmi2_schema::ModelDescription`),
//! then converted into [`ModelDescription`], which is what the rest of the harness uses: enums
//! instead of strings, the unit resolved through `declaredType`, and the ModelStructure
//! dependencies turned into variable indices. The conversion is where we reject what a master
//! cannot work with (no CoSimulation element, duplicate names, bad indices), so the importer and
//! the master never have to re-validate.

use anyhow::{anyhow, bail, Result};
use fmi2_schema::xml::{self, XsValue};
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

/// `<DefaultExperiment>` (the same element in every FMI version).
pub use fmi2_schema::description::DefaultExperiment;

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
        let text = xml::decode(bytes, "modelDescription.xml").map_err(|e| anyhow!("{e}"))?;
        Self::parse(&text)
    }

    /// Parse the XML text of a `modelDescription.xml`.
    pub fn parse(text: &str) -> Result<Self> {
        let doc = fmi2_schema::ModelDescription::read(text)
            .map_err(|e| anyhow!("modelDescription.xml is not valid FMI 2.0 XML: {e}"))?;
        Self::from_fmi2(doc)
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

    fn from_fmi2(doc: fmi2_schema::ModelDescription) -> Result<Self> {
        use fmi2_schema::description::{TypeKind, VariableKind};
        if doc.fmi_version != "2.0" {
            bail!(
                "fmiVersion is '{}', only FMI 2.0 is supported",
                doc.fmi_version
            );
        }
        let co_simulation = doc.co_simulation.ok_or_else(|| {
            anyhow!("the FMU has no <CoSimulation> element (model exchange only FMUs are not supported)")
        })?;

        let type_units: HashMap<String, String> = doc
            .type_definitions
            .map(|t| t.simple_types)
            .unwrap_or_default()
            .into_iter()
            .filter_map(|s| match s.kind {
                TypeKind::Real(r) => Some((s.name, r.unit?)),
                _ => None,
            })
            .collect();

        let mut variables = Vec::with_capacity(doc.model_variables.variables.len());
        let mut by_name = HashMap::new();
        for (i, v) in doc.model_variables.variables.into_iter().enumerate() {
            let (causality, variability) = (v.causality(), v.variability());
            let var_type = v.kind.variable_type();
            let declared = v.kind.declared_type().map(str::to_string);
            let number = |x: Option<i32>| x.map(f64::from);
            let (start, unit, derivative, min, max) = match v.kind {
                VariableKind::Real(r) => (
                    r.start.map(|x| x.xs()),
                    r.unit,
                    r.derivative.map(|d| d as usize),
                    r.min,
                    r.max,
                ),
                VariableKind::Integer(k) => (
                    k.start.map(|x| x.xs()),
                    None,
                    None,
                    number(k.min),
                    number(k.max),
                ),
                VariableKind::Enumeration(k) => (
                    k.start.map(|x| x.xs()),
                    None,
                    None,
                    number(k.min),
                    number(k.max),
                ),
                VariableKind::Boolean(b) => (b.start.map(|x| x.xs()), None, None, None, None),
                VariableKind::String(t) => (t.start, None, None, None, None),
            };
            let unit = unit.or_else(|| declared.and_then(|t| type_units.get(&t).cloned()));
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
                start,
                unit,
                derivative,
                min,
                max,
            });
        }

        let n = variables.len();
        let convert = |list: &[fmi2_schema::description::Unknown],
                       what: &str|
         -> Result<Vec<Unknown>> {
            let check = |idx: u32| -> Result<usize> {
                let idx = idx as usize;
                if idx == 0 || idx > n {
                    bail!("ModelStructure/{what}: index {idx} is not a variable (1..={n})");
                }
                Ok(idx - 1)
            };
            list.iter()
                .map(|u| {
                    Ok(Unknown {
                        variable: check(u.index)?,
                        dependencies: match &u.dependencies {
                            None => None,
                            Some(d) => Some(d.iter().map(|&i| check(i)).collect::<Result<_>>()?),
                        },
                    })
                })
                .collect()
        };
        let [(o, outputs), (d, derivatives), (iu, initial_unknowns)] = doc.model_structure.lists();
        let outputs = convert(outputs, o)?;
        let derivatives = convert(derivatives, d)?;
        let initial_unknowns = convert(initial_unknowns, iu)?;

        Ok(Self {
            fmi_version: doc.fmi_version,
            model_name: doc.model_name,
            guid: doc.guid,
            description: doc.description,
            generation_tool: doc.generation_tool,
            co_simulation,
            units: doc
                .unit_definitions
                .map(|u| u.units)
                .unwrap_or_default()
                .into_iter()
                .map(|u| UnitDef {
                    name: u.name,
                    base_unit: u.base_unit.map(|b| b.describe()),
                })
                .collect(),
            default_experiment: doc.default_experiment,
            log_categories: doc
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
            e.contains("CoSimulation/@canNotUseMemoryManagementFunctions: invalid type: string \"yes\", expected a boolean"),
            "{e}"
        );
    }

    #[test]
    fn rejects_bad_index() {
        let bad = XML.replace(r#"<Unknown index="3"/>"#, r#"<Unknown index="9"/>"#);
        let e = ModelDescription::parse(&bad).unwrap_err();
        assert!(format!("{e:#}").contains("index 9"), "{e:#}");
    }
}
