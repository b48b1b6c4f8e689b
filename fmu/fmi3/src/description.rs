//! The FMI 3.0 `modelDescription.xml` of a model, written from the same [`ModelInfo`] and
//! variable table as its FMI 2.0 one into the FMI 3.0 document type ([`fmi3_schema`]), and the
//! instantiation token that ties a binary to that text.
//!
//! What FMI 3.0 declares differently: typed elements (`Float64`, `Int32`, `Boolean`,
//! `String`, and `Enumeration` for an Integer with named [`fmi2::Choices`], with its
//! `EnumerationType`); the independent variable `time`, at the first value reference after the
//! table's; `ModelStructure` by value reference; the capability flags of the 3.0 interface
//! elements.

use crate::access::{time_vr, Access};
use fmi2::description::{is_initial_unknown, lint, log_categories, unit_definitions};
use fmi2::variables::{Causality, Start};
use fmi2::{ModelInfo, Variable, Vr};
use fmi3_schema as x;

/// The description text with the given instantiation token.
fn document(info: &ModelInfo, table: &[Variable], token: &str) -> x::ModelDescription {
    let mut enumerations: Vec<&fmi2::Choices> = Vec::new();
    for c in table.iter().filter_map(|v| v.choices) {
        if !enumerations.iter().any(|e| e.name == c.name) {
            enumerations.push(c);
        }
    }
    x::ModelDescription {
        fmi_version: "3.0".into(),
        model_name: info.model_name.into(),
        instantiation_token: token.into(),
        description: Some(info.description.into()),
        generation_tool: Some(format!("auv-cosim fmi3 {}", env!("CARGO_PKG_VERSION"))),
        variable_naming_convention: Some("flat".into()),
        model_exchange: info.model_exchange.then(|| x::ModelExchange {
            model_identifier: info.model_identifier.into(),
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: info.provides_directional_derivative,
            ..Default::default()
        }),
        co_simulation: Some(x::CoSimulation {
            model_identifier: info.model_identifier.into(),
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: info.provides_directional_derivative,
            can_handle_variable_communication_step_size: info
                .can_handle_variable_communication_step_size,
            ..Default::default()
        }),
        unit_definitions: unit_definitions(table),
        type_definitions: (!enumerations.is_empty()).then(|| x::TypeDefinitions {
            types: enumerations
                .iter()
                .map(|c| {
                    x::TypeDefinition::EnumerationType(x::EnumerationType {
                        name: c.name.into(),
                        items: c
                            .items
                            .iter()
                            .map(|i| x::Item {
                                name: i.name.into(),
                                value: i.value as i64,
                                description: (!i.description.is_empty())
                                    .then(|| i.description.into()),
                            })
                            .collect(),
                        ..Default::default()
                    })
                })
                .collect(),
        }),
        log_categories: Some(log_categories("fmi3")),
        default_experiment: Some(info.default_experiment.into()),
        model_variables: x::ModelVariables {
            variables: std::iter::once(time(table))
                .chain(
                    table
                        .iter()
                        .enumerate()
                        .map(|(i, v)| variable(table, i as Vr, v)),
                )
                .collect(),
        },
        model_structure: structure(table),
        ..Default::default()
    }
}

/// The independent variable.
fn time(table: &[Variable]) -> x::Variable {
    x::Variable::Float64(x::Float {
        name: "time".into(),
        value_reference: time_vr(table),
        description: Some("Simulation time".into()),
        causality: Some(x::Causality::Independent),
        variability: Some(x::Variability::Continuous),
        unit: Some("s".into()),
        ..Default::default()
    })
}

fn causality(c: Causality) -> x::Causality {
    match c {
        Causality::Parameter => x::Causality::Parameter,
        Causality::CalculatedParameter => x::Causality::CalculatedParameter,
        Causality::Input => x::Causality::Input,
        Causality::Output => x::Causality::Output,
        Causality::Local => x::Causality::Local,
        Causality::Independent => x::Causality::Independent,
    }
}

/// The value reference of the variable called `name`.
fn vr_of(table: &[Variable], name: &str) -> Vr {
    fmi2::variables::vr_by_name(table, name)
        .unwrap_or_else(|| panic!("variable table refers to unknown variable {name:?}"))
}

/// One table variable as its FMI 3.0 element.
fn variable(table: &[Variable], vr: Vr, v: &Variable) -> x::Variable {
    /// The attributes every element has, then the element's own (`$rest`).
    macro_rules! element {
        ($variant:ident, $ty:ident { $($rest:tt)* }) => {
            x::Variable::$variant(x::$ty {
                name: v.name.into(),
                value_reference: vr,
                description: (!v.description.is_empty()).then(|| v.description.into()),
                causality: Some(causality(v.causality)),
                variability: Some(v.variability),
                initial: v.initial,
                $($rest)*
                ..Default::default()
            })
        };
    }
    let int = |b: Option<f64>| b.map(|m| m as i32);
    match (Access::of(v), v.start) {
        (Access::Float64, start) => element!(
            Float64,
            Float {
                unit: v.unit.map(Into::into),
                min: v.min,
                max: v.max,
                start: match start {
                    Start::Real(s) => vec![s],
                    _ => vec![],
                },
                derivative: v.derivative_of.map(|of| vr_of(table, of)),
            }
        ),
        (Access::Int64, start) => element!(
            Enumeration,
            Enumeration {
                declared_type: v.choices.map(|c| c.name.into()),
                start: match start {
                    Start::Integer(s) => vec![s as i64],
                    _ => vec![],
                },
            }
        ),
        (Access::Int32, start) => element!(
            Int32,
            Int {
                min: int(v.min),
                max: int(v.max),
                start: match start {
                    Start::Integer(s) => vec![s],
                    _ => vec![],
                },
            }
        ),
        (Access::Boolean, start) => element!(
            Boolean,
            Boolean {
                start: match start {
                    Start::Boolean(s) => vec![s],
                    _ => vec![],
                },
            }
        ),
        (_, start) => element!(
            String,
            StringVariable {
                start: match start {
                    Start::String(s) => vec![x::StartValue { value: s.into() }],
                    _ => vec![],
                },
            }
        ),
    }
}

/// `<ModelStructure>`: the outputs with their dependencies, the state derivatives, and the
/// initial unknowns (the calculated outputs, calculated parameters and derivatives), each by
/// value reference.
fn structure(table: &[Variable]) -> x::ModelStructure {
    let unknown = |vr: usize, dependencies: Option<Vec<Vr>>| x::Unknown {
        value_reference: vr as Vr,
        dependencies,
        ..Default::default()
    };
    let each = |keep: &dyn Fn(&Variable) -> bool| -> Vec<x::Unknown> {
        table
            .iter()
            .enumerate()
            .filter(|(_, v)| keep(v))
            .map(|(i, _)| unknown(i, None))
            .collect()
    };
    x::ModelStructure {
        outputs: table
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, v)| {
                let deps = v
                    .dependencies
                    .map(|d| d.iter().map(|name| vr_of(table, name)).collect());
                unknown(i, deps)
            })
            .collect(),
        continuous_state_derivatives: each(&|v| v.derivative_of.is_some()),
        initial_unknowns: each(&is_initial_unknown),
        ..Default::default()
    }
}

/// The text of the document with `token`.
fn render(info: &ModelInfo, table: &[Variable], token: &str) -> String {
    document(info, table, token)
        .write()
        .expect("a description built from a variable table is writable")
}

/// The instantiation token: a hash of the description itself (as the FMI 2.0 GUID is of its
/// text), so a binary paired with the description of another table is refused at
/// instantiation.
pub fn instantiation_token(info: &ModelInfo, table: &[Variable]) -> String {
    fmi2::description::guid_of(&render(info, table, ""))
}

/// The complete FMI 3.0 `modelDescription.xml`.
pub fn model_description(info: &ModelInfo, table: &[Variable]) -> String {
    render(info, table, &instantiation_token(info, table))
}

/// The description tests every model crate has, written once: `checked_in_descriptions!(Model)`
/// in a crate's `tests/it/description.rs` checks that its FMI 2.0 table passes the strict lint
/// and that both checked-in files, `modelDescription/<id>.xml` and
/// `modelDescription/fmi3/<id>.xml`, are the text the table generates (`AUV_BLESS=1`
/// regenerates them). `CARGO_MANIFEST_DIR` is the calling crate's.
#[macro_export]
macro_rules! checked_in_descriptions {
    ($model:ty) => {
        #[test]
        fn checked_in_model_description_matches_the_clean_table() {
            ::fmi2::testing::description_is_checked_in_and_clean::<$model>(env!(
                "CARGO_MANIFEST_DIR"
            ))
            .unwrap();
        }

        #[test]
        fn checked_in_fmi3_model_description_matches_the_table() {
            $crate::description::is_checked_in::<$model>(env!("CARGO_MANIFEST_DIR")).unwrap();
        }
    };
}

/// A model crate's FMI 3.0 description check: the table passes the layer's strict checks,
/// and the checked-in `modelDescription/fmi3/<modelIdentifier>.xml` (beside the crate's
/// `fmu/<crate>` folder, `manifest_dir` its `CARGO_MANIFEST_DIR`) is the text it generates;
/// `AUV_BLESS=1` rewrites it instead.
pub fn is_checked_in<M: fmi2::Model>(manifest_dir: &str) -> Result<(), String> {
    let path = std::path::Path::new(manifest_dir)
        .join("../../modelDescription/fmi3")
        .join(format!("{}.xml", M::INFO.model_identifier));
    let mut problems = lint(M::VARIABLES);
    if M::VARIABLES.iter().any(|v| v.name == "time") {
        problems.push("a table variable is called time, FMI 3.0's independent variable".into());
    }
    let text = model_description(&M::INFO, M::VARIABLES);
    problems.extend(fmi2::description::matches_checked_in(&path, &text).err());
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("\n"))
    }
}
