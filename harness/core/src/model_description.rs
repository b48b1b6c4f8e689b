//! The master's version-neutral view of a model description.
//!
//! The XML is read into the document type of its FMI version (`fmi2_schema::ModelDescription`
//! or `fmi3_schema::ModelDescription`), then converted into [`ModelDescription`], which is what
//! the rest of the harness uses whatever the version: enums instead of strings, the unit
//! resolved through `declaredType`, the C type each value crosses as ([`Wire`]), and the
//! ModelStructure dependencies (FMI 2.0: by index; FMI 3.0: by value reference) turned into
//! variable indices. An FMI 3.0 array variable (`<Dimension>`s) becomes one [`Variable`] per
//! element, named `name[i]` (`name[i,j]` for two dimensions; 1-based, row-major as the values
//! cross the ABI), each knowing its place in the array ([`Element`]): the array's value
//! reference moves all its values in one call, so the master reads and sets whole arrays. The
//! conversion is where we reject what a master cannot work with (no CoSimulation element,
//! duplicate names, bad references, array sizes it cannot resolve), so the importer and the
//! master never have to re-validate.

use anyhow::{anyhow, bail, Result};
use fmi2_schema::xml::{self, XsValue};
use std::collections::HashMap;

/// The kind of a variable in FMI 2.0 terms (the harness's short name for it): an FMI 3.0
/// float is a Real, an FMI 3.0 integer of any width an Integer.
pub use fmi2_schema::VariableType as VarType;
pub use fmi2_schema::{Causality, CoSimulation, Initial, ValueType, Variability};

/// The C type a variable's value crosses the ABI as: which get/set function moves it. FMI 2.0
/// has four (Real as Float64, Integer and Enumeration as Int32, Boolean, String); FMI 3.0 has
/// one per element. Ordered as the master batches them (FMI 2.0: Real, Integer, Boolean).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Wire {
    Float64,
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Clock,
}

impl Wire {
    /// The wire of an FMI 2.0 variable.
    pub fn of_fmi2(t: VarType) -> Self {
        match t.value_type() {
            ValueType::Real => Wire::Float64,
            ValueType::Integer => Wire::Int32,
            ValueType::Boolean => Wire::Boolean,
            ValueType::String => Wire::String,
        }
    }

    /// Whether the master can hold its values as numbers (everything but String, Binary,
    /// Clock).
    pub fn is_number(self) -> bool {
        !matches!(self, Wire::String | Wire::Binary | Wire::Clock)
    }
}

/// One variable (an FMI 2.0 `<ScalarVariable>`, an FMI 3.0 variable element).
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub var_type: VarType,
    /// How its value crosses the ABI.
    pub wire: Wire,
    /// The start value as written in the XML (typed parsing happens where it is used).
    pub start: Option<String>,
    /// The unit, from the variable or else from its `declaredType`.
    pub unit: Option<String>,
    /// For a state derivative: the 1-based index (in `variables`) of the state it is the
    /// derivative of.
    pub derivative: Option<usize>,
    /// The declared `min` / `max` (Real, Integer, Enumeration), for checks at load time.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For an element of an FMI 3.0 array: where it sits in the array.
    pub element: Option<Element>,
}

/// One element of an FMI 3.0 array variable: the array's value reference moves all `len`
/// values at once (row-major), this one at `index` (0-based); the elements are consecutive
/// in `variables`, from `first`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Element {
    pub index: usize,
    pub len: usize,
    pub first: usize,
}

impl Variable {
    /// The indices (in `variables`) of every variable its value reference moves: itself, or
    /// all the elements of its array.
    pub fn moved_with(&self, own: usize) -> std::ops::Range<usize> {
        match self.element {
            Some(e) => e.first..e.first + e.len,
            None => own..own + 1,
        }
    }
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

/// The parsed model description, whatever its FMI version.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub generation_tool: Option<String>,
    pub co_simulation: CoSimulation,
    /// FMI 3.0 `CoSimulation/@fixedInternalStepSize`: the FMU's internal step when it has a
    /// fixed one (FMI 2.0 has no such attribute).
    pub fixed_internal_step_size: Option<f64>,
    pub units: Vec<UnitDef>,
    pub default_experiment: Option<DefaultExperiment>,
    pub log_categories: Vec<String>,
    pub variables: Vec<Variable>,
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    by_name: HashMap<String, usize>,
    /// FMI 3.0 arrays by their own name: the index of the first element.
    arrays: HashMap<String, usize>,
}

impl ModelDescription {
    /// Parse a `modelDescription.xml` as read from disk, decoded per its XML declaration.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self> {
        let text = xml::decode(bytes, "modelDescription.xml").map_err(|e| anyhow!("{e}"))?;
        Self::parse(&text)
    }

    /// Parse the XML text of a `modelDescription.xml`: into the document type of the FMI
    /// version its `fmiVersion` names, then into this view. A version this master does not
    /// run is refused in one sentence that says which it is and which one we run.
    pub fn parse(text: &str) -> Result<Self> {
        const RUN: &str = "this master runs FMI 2.0 and FMI 3.0 co-simulation FMUs";
        let version = xml::root_attribute(text, "fmiVersion").ok_or_else(|| {
            anyhow!("modelDescription.xml has no fmiVersion attribute on its root element")
        })?;
        match version.trim() {
            "2.0" => {
                let doc = fmi2_schema::ModelDescription::read(text)
                    .map_err(|e| anyhow!("modelDescription.xml is not valid FMI 2.0 XML: {e}"))?;
                Self::from_fmi2(doc)
            }
            v if v.starts_with("3.") => {
                let doc = fmi3_schema::ModelDescription::read(text)
                    .map_err(|e| anyhow!("modelDescription.xml is not valid FMI 3.0 XML: {e}"))?;
                Self::from_fmi3(doc)
            }
            v => bail!(
                "modelDescription.xml declares FMI {v} (fmiVersion=\"{v}\"), and {RUN}; \
                 export the model as FMI 2.0 or 3.0 co-simulation"
            ),
        }
    }

    /// Index of the variable called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// The elements (indices into `variables`) of the FMI 3.0 array called `name`.
    pub fn array(&self, name: &str) -> Option<std::ops::Range<usize>> {
        let first = *self.arrays.get(name)?;
        Some(self.variables[first].moved_with(first))
    }

    /// Why `name` is no variable when it looks like an element of an array (`a[9]` of a
    /// three-element `a`): the sentence for an error message.
    pub fn bad_element(&self, name: &str) -> Option<String> {
        let base = name.strip_suffix(']')?.split_once('[')?.0;
        let range = self.array(base)?;
        let (first, last) = (&self.variables[range.start], &self.variables[range.end - 1]);
        Some(format!(
            "'{name}' is not an element of array '{base}', whose {} elements are {} .. {}",
            range.len(),
            first.name,
            last.name
        ))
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
        for v in doc.model_variables.variables {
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
            variables.push(Variable {
                name: v.name,
                value_reference: v.value_reference,
                description: v.description,
                causality,
                variability,
                initial: v.initial,
                var_type,
                wire: Wire::of_fmi2(var_type),
                start,
                unit,
                derivative,
                min,
                max,
                element: None,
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

        let by_name = names(&variables)?;
        Ok(Self {
            fmi_version: doc.fmi_version,
            model_name: doc.model_name,
            guid: doc.guid,
            description: doc.description,
            generation_tool: doc.generation_tool,
            co_simulation,
            fixed_internal_step_size: None,
            units: units(doc.unit_definitions),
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
            arrays: HashMap::new(),
        })
    }

    fn from_fmi3(doc: fmi3_schema::ModelDescription) -> Result<Self> {
        use fmi3_schema::{Causality as C3, Start, VariableType as T3};
        let cs = doc.co_simulation.ok_or_else(|| {
            anyhow!("the FMU has no <CoSimulation> element (model exchange or scheduled execution only FMUs are not supported)")
        })?;
        let fixed_internal_step_size = cs.fixed_internal_step_size;
        let co_simulation = CoSimulation {
            model_identifier: cs.model_identifier,
            needs_execution_tool: cs.needs_execution_tool,
            can_handle_variable_communication_step_size: cs
                .can_handle_variable_communication_step_size,
            max_output_derivative_order: cs.max_output_derivative_order,
            can_be_instantiated_only_once_per_process: cs.can_be_instantiated_only_once_per_process,
            can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
            can_serialize_fmu_state: cs.can_serialize_fmu_state,
            provides_directional_derivative: cs.provides_directional_derivatives,
            ..CoSimulation::default()
        };
        let types = doc.type_definitions.map(|t| t.types).unwrap_or_default();
        let type_unit = |name: &str| {
            let t = types.iter().find(|t| t.name() == name)?;
            t.unit().map(str::to_string)
        };
        let docs = doc.model_variables.variables;
        let mut variables = Vec::with_capacity(docs.len());
        // Per document variable: the indices of the variables it became (one, or its elements).
        let mut became: Vec<std::ops::Range<usize>> = Vec::with_capacity(docs.len());
        let mut arrays = HashMap::new();
        for v in &docs {
            let (var_type, wire) = match v.variable_type() {
                T3::Float64 => (VarType::Real, Wire::Float64),
                T3::Float32 => (VarType::Real, Wire::Float32),
                T3::Int8 => (VarType::Integer, Wire::Int8),
                T3::UInt8 => (VarType::Integer, Wire::UInt8),
                T3::Int16 => (VarType::Integer, Wire::Int16),
                T3::UInt16 => (VarType::Integer, Wire::UInt16),
                T3::Int32 => (VarType::Integer, Wire::Int32),
                T3::UInt32 => (VarType::Integer, Wire::UInt32),
                T3::Int64 => (VarType::Integer, Wire::Int64),
                T3::UInt64 => (VarType::Integer, Wire::UInt64),
                T3::Boolean => (VarType::Boolean, Wire::Boolean),
                T3::Enumeration => (VarType::Enumeration, Wire::Int64),
                // Neither is a number the master can hold: kept for `inspect`, never moved.
                T3::String => (VarType::String, Wire::String),
                T3::Binary => (VarType::String, Wire::Binary),
                T3::Clock => (VarType::String, Wire::Clock),
            };
            let causality = match v.causality() {
                C3::Parameter => Causality::Parameter,
                C3::CalculatedParameter => Causality::CalculatedParameter,
                C3::Input => Causality::Input,
                C3::Output => Causality::Output,
                C3::Local => Causality::Local,
                C3::Independent => Causality::Independent,
                // Set only in Configuration Mode, which this master does not enter.
                C3::StructuralParameter => Causality::CalculatedParameter,
            };
            let starts: Vec<String> = match v.start() {
                Start::Float(x) => x.iter().map(|x| x.xs()).collect(),
                Start::Int(x) => x.iter().map(|x| x.to_string()).collect(),
                Start::UInt(x) => x.iter().map(|x| x.to_string()).collect(),
                Start::Boolean(x) => x.iter().map(|x| x.to_string()).collect(),
                Start::Text(x) => x.clone(),
                Start::None => Vec::new(),
            };
            let (min, max) = v.bounds();
            let unit = v
                .unit()
                .map(str::to_string)
                .or_else(|| v.declared_type().and_then(type_unit));
            let scalar = Variable {
                name: v.name().to_string(),
                value_reference: v.value_reference(),
                description: v.description().map(str::to_string),
                causality,
                variability: v.variability(),
                initial: v.initial(),
                var_type,
                wire,
                start: starts.first().cloned(),
                unit,
                derivative: None,
                min,
                max,
                element: None,
            };
            let first = variables.len();
            if v.dimensions().is_empty() {
                variables.push(scalar);
            } else {
                let what = format!("{} '{}'", v.variable_type(), v.name());
                let dims = v
                    .dimensions()
                    .iter()
                    .map(|d| dimension(d, &docs, &what))
                    .collect::<Result<Vec<usize>>>()?;
                let len: usize = dims.iter().product();
                if starts.len() > 1 && starts.len() != len {
                    bail!(
                        "{what} has {} start values for its {len} elements",
                        starts.len()
                    );
                }
                for index in 0..len {
                    variables.push(Variable {
                        name: format!("{}[{}]", v.name(), element_name(&dims, index)),
                        start: starts.get(index).or(starts.first()).cloned(),
                        element: Some(Element { index, len, first }),
                        ..scalar.clone()
                    });
                }
                if len > 0 {
                    arrays.insert(v.name().to_string(), first);
                }
            }
            became.push(first..variables.len());
        }
        let mut by_vr: HashMap<u32, std::ops::Range<usize>> = HashMap::new();
        for (v, range) in docs.iter().zip(&became) {
            by_vr.insert(v.value_reference(), range.clone());
        }
        let index = |vr: u32, what: &str| -> Result<std::ops::Range<usize>> {
            by_vr
                .get(&vr)
                .cloned()
                .ok_or_else(|| anyhow!("{what}: valueReference {vr} is not a variable"))
        };
        for (v, range) in docs.iter().zip(&became) {
            if let Some(of) = v.derivative() {
                let what = format!("{} '{}' @derivative", v.variable_type(), v.name());
                let states = index(of, &what)?;
                for (k, i) in range.clone().enumerate() {
                    // Element k of a derivative array is that of element k of its state array.
                    let state = states.clone().nth(k).unwrap_or(states.start);
                    variables[i].derivative = Some(state + 1);
                }
            }
        }
        let convert = |list: &[fmi3_schema::Unknown], what: &str| -> Result<Vec<Unknown>> {
            let what = format!("ModelStructure/{what}");
            let mut out = Vec::new();
            for u in list {
                let dependencies = match &u.dependencies {
                    None => None,
                    Some(d) => {
                        let mut all = Vec::new();
                        for &vr in d {
                            all.extend(index(vr, &what)?);
                        }
                        Some(all)
                    }
                };
                // An array unknown: each element with the array's dependencies.
                for variable in index(u.value_reference, &what)? {
                    out.push(Unknown {
                        variable,
                        dependencies: dependencies.clone(),
                    });
                }
            }
            Ok(out)
        };
        let ms = &doc.model_structure;
        let outputs = convert(&ms.outputs, "Output")?;
        let derivatives = convert(
            &ms.continuous_state_derivatives,
            "ContinuousStateDerivative",
        )?;
        let initial_unknowns = convert(&ms.initial_unknowns, "InitialUnknown")?;
        let by_name = names(&variables)?;
        Ok(Self {
            fmi_version: doc.fmi_version,
            model_name: doc.model_name,
            guid: doc.instantiation_token,
            description: doc.description,
            generation_tool: doc.generation_tool,
            co_simulation,
            fixed_internal_step_size,
            units: units(doc.unit_definitions),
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
            arrays,
        })
    }
}

/// The size of one `<Dimension>` of the variable `what`: its `start`, or the start value of
/// the structural parameter its `valueReference` names.
fn dimension(
    d: &fmi3_schema::Dimension,
    docs: &[fmi3_schema::Variable],
    what: &str,
) -> Result<usize> {
    if let Some(n) = d.start {
        return usize::try_from(n)
            .map_err(|_| anyhow!("{what}: <Dimension start=\"{n}\"> is too large"));
    }
    let Some(vr) = d.value_reference else {
        bail!("{what}: a <Dimension> has neither start nor valueReference");
    };
    let sized_by = docs.iter().find(|p| p.value_reference() == vr);
    let start = sized_by.and_then(|p| match p.start() {
        fmi3_schema::Start::Int(x) => x.first().and_then(|&n| usize::try_from(n).ok()),
        fmi3_schema::Start::UInt(x) => x.first().and_then(|&n| usize::try_from(n).ok()),
        _ => None,
    });
    start.ok_or_else(|| {
        anyhow!(
            "{what}: <Dimension valueReference=\"{vr}\"> names no integer variable with a \
             start value (the structural parameter that gives the array's size)"
        )
    })
}

/// The `i,j,..` (1-based) of element `index` (0-based, row-major) of an array of `dims`.
fn element_name(dims: &[usize], mut index: usize) -> String {
    let mut at = vec![0; dims.len()];
    for (k, &n) in dims.iter().enumerate().rev() {
        at[k] = index % n + 1;
        index /= n;
    }
    at.iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(",")
}

/// Each variable's index by name; a name used twice is an error.
fn names(variables: &[Variable]) -> Result<HashMap<String, usize>> {
    let mut by_name = HashMap::new();
    for (i, v) in variables.iter().enumerate() {
        if by_name.insert(v.name.clone(), i).is_some() {
            bail!("duplicate variable name '{}'", v.name);
        }
    }
    Ok(by_name)
}

/// `<UnitDefinitions>` as names with their base units written out.
fn units(definitions: Option<fmi2_schema::description::UnitDefinitions>) -> Vec<UnitDef> {
    definitions
        .map(|u| u.units)
        .unwrap_or_default()
        .into_iter()
        .map(|u| UnitDef {
            name: u.name,
            base_unit: u.base_unit.map(|b| b.describe()),
        })
        .collect()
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
    fn a_version_we_do_not_run_is_named_in_one_sentence() {
        let v1 = XML.replace(r#"fmiVersion="2.0""#, r#"fmiVersion="1.0""#);
        let e = format!("{:#}", ModelDescription::parse(&v1).unwrap_err());
        assert_eq!(
            e,
            "modelDescription.xml declares FMI 1.0 (fmiVersion=\"1.0\"), and this master runs \
             FMI 2.0 and FMI 3.0 co-simulation FMUs; export the model as FMI 2.0 or 3.0 \
             co-simulation"
        );
        let none = XML.replace(r#"fmiVersion="2.0" "#, "");
        let e = format!("{:#}", ModelDescription::parse(&none).unwrap_err());
        assert!(e.contains("no fmiVersion attribute"), "{e}");
    }

    const XML3: &str = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">
  <CoSimulation modelIdentifier="Stair" canHandleVariableCommunicationStepSize="true" providesDirectionalDerivatives="true"/>
  <TypeDefinitions><Float64Type name="Length" unit="m"/></TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float32 name="u" valueReference="7" causality="input" start="0.5"/>
    <Float64 name="x" valueReference="3" causality="output" declaredType="Length" initial="exact" start="1"/>
    <Float64 name="der(x)" valueReference="4" derivative="3"/>
    <UInt64 name="n" valueReference="5" causality="parameter" variability="fixed" start="18446744073709551615"/>
    <Enumeration name="mode" valueReference="6" causality="parameter" variability="fixed" declaredType="Mode" start="2"/>
    <Binary name="blob" valueReference="8" causality="output"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="8"/>
    <ContinuousStateDerivative valueReference="4" dependencies="3 7"/>
  </ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn an_fmi3_description_becomes_the_same_view() {
        let md = ModelDescription::parse(XML3).unwrap();
        assert_eq!(md.fmi_version, "3.0");
        assert_eq!(md.guid, "{t}");
        assert!(md.co_simulation.provides_directional_derivative);
        assert_eq!(md.variables[0].causality, Causality::Independent);
        let u = md.variable("u").unwrap();
        assert_eq!((u.var_type, u.wire), (VarType::Real, Wire::Float32));
        assert_eq!(u.start.as_deref(), Some("0.5"));
        let x = md.variable("x").unwrap();
        assert_eq!(x.unit.as_deref(), Some("m"), "through its declared type");
        assert_eq!(
            md.variable("der(x)").unwrap().derivative,
            Some(3),
            "x is variable 3"
        );
        let n = md.variable("n").unwrap();
        assert_eq!((n.var_type, n.wire), (VarType::Integer, Wire::UInt64));
        assert_eq!(n.start.as_deref(), Some("18446744073709551615"));
        let mode = md.variable("mode").unwrap();
        assert_eq!(
            (mode.var_type, mode.wire),
            (VarType::Enumeration, Wire::Int64)
        );
        assert_eq!(md.variable("blob").unwrap().wire, Wire::Binary);
        assert_eq!(md.output_dependencies(2), Vec::<usize>::new());
        assert_eq!(md.derivatives[0].dependencies, Some(vec![2, 1]));
        let bad = XML3.replace(r#"dependencies="3 7""#, r#"dependencies="3 9""#);
        let e = format!("{:#}", ModelDescription::parse(&bad).unwrap_err());
        assert!(
            e.contains(
                "ModelStructure/ContinuousStateDerivative: valueReference 9 is not a variable"
            ),
            "{e}"
        );
        let array = XML3.replace(
            r#"start="0.5"/>"#,
            r#"start="0.5 1 2 3 4 5"><Dimension start="2"/><Dimension valueReference="5"/></Float32>"#,
        )
        .replace(r#"start="18446744073709551615""#, r#"start="3""#)
        .replace(r#"dependencies="3 7""#, r#"dependencies="7""#);
        let md = ModelDescription::parse(&array).unwrap();
        let range = md.array("u").unwrap();
        assert_eq!(range.len(), 6);
        let names: Vec<&str> = range
            .clone()
            .map(|i| md.variables[i].name.as_str())
            .collect();
        assert_eq!(
            names,
            ["u[1,1]", "u[1,2]", "u[1,3]", "u[2,1]", "u[2,2]", "u[2,3]"]
        );
        let u5 = md.variable("u[2,2]").unwrap();
        assert_eq!(u5.value_reference, 7);
        assert_eq!(
            u5.start.as_deref(),
            Some("4.0"),
            "an element's start, as xs:double"
        );
        assert_eq!(u5.element.map(|e| (e.index, e.len)), Some((4, 6)));
        assert_eq!(
            md.derivatives[0].dependencies,
            Some(range.collect::<Vec<_>>())
        );
        let e = md.bad_element("u[3,1]").unwrap();
        assert!(e.contains("u[1,1] .. u[2,3]"), "{e}");
        let short = array.replace("0.5 1 2 3 4 5", "0.5 1");
        let e = format!("{:#}", ModelDescription::parse(&short).unwrap_err());
        assert!(
            e.contains("Float32 'u' has 2 start values for its 6 elements"),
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
