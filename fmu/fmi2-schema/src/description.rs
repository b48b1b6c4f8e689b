//! The FMI 2.0 `modelDescription.xml` as one serde document type, for the exporter, which
//! writes its FMUs' files from it, and the importer, which reads any tool's files into it.
//!
//! The types mirror the FMI 2.0 XSD (`fmi2ModelDescription.xsd` and the files it includes):
//! attributes are `@name` fields in XSD order, optional attributes are `Option`s that are
//! written only when present, and numbers are typed. What an importer never needs is read
//! past: `<VendorAnnotations>`, `<Annotations>` and `<SourceFiles>`.
//!
//! The elements FMI 3.0 kept are defined here for both versions, and so is the part of the
//! root element they share ([`model_description!`](crate::model_description)).

use crate::{Causality, CoSimulation, Initial, ModelExchange, Variability, VariableType};
use serde::{Deserialize, Serialize};

/// `<fmiModelDescription>`, the root element, with what FMI 2.0 and 3.0 both give it:
/// `fmiVersion`, `modelName`, the attribute that ties a binary to the file (`token`: FMI 2.0's
/// `guid`, FMI 3.0's `instantiationToken`), the shared attributes, then the version's own
/// (`attributes`), and the elements, of which the interface types after `<CoSimulation>`
/// (`interfaces`) are the version's own; with `read` and `write`. `ModelExchange`,
/// `CoSimulation`, `TypeDefinitions`, `ModelVariables` and `ModelStructure` are the version's,
/// in scope where it is invoked. Exported for the FMI 3.0 root.
#[macro_export]
macro_rules! model_description {
    (
        $(#[$meta:meta])*
        token { $($token:tt)* }
        attributes { $($attrs:tt)* }
        interfaces { $($interfaces:tt)* }
    ) => {
        $(#[$meta])*
        #[::serde_with::skip_serializing_none]
        #[derive(Clone, Debug, Default, PartialEq, ::serde::Serialize, ::serde::Deserialize)]
        pub struct ModelDescription {
            #[serde(rename = "@fmiVersion")]
            pub fmi_version: String,
            #[serde(rename = "@modelName")]
            pub model_name: String,
            $($token)*
            #[serde(rename = "@description", default)]
            pub description: Option<String>,
            #[serde(rename = "@author", default)]
            pub author: Option<String>,
            #[serde(rename = "@version", default)]
            pub version: Option<String>,
            #[serde(rename = "@copyright", default)]
            pub copyright: Option<String>,
            #[serde(rename = "@license", default)]
            pub license: Option<String>,
            #[serde(rename = "@generationTool", default)]
            pub generation_tool: Option<String>,
            #[serde(rename = "@generationDateAndTime", default)]
            pub generation_date_and_time: Option<String>,
            /// `flat` (the default) or `structured`.
            #[serde(rename = "@variableNamingConvention", default)]
            pub variable_naming_convention: Option<String>,
            $($attrs)*
            #[serde(rename = "ModelExchange", default)]
            pub model_exchange: Option<ModelExchange>,
            #[serde(rename = "CoSimulation", default)]
            pub co_simulation: Option<CoSimulation>,
            $($interfaces)*
            #[serde(rename = "UnitDefinitions", default)]
            pub unit_definitions: Option<$crate::description::UnitDefinitions>,
            #[serde(rename = "TypeDefinitions", default)]
            pub type_definitions: Option<TypeDefinitions>,
            #[serde(rename = "LogCategories", default)]
            pub log_categories: Option<$crate::description::LogCategories>,
            #[serde(rename = "DefaultExperiment", default)]
            pub default_experiment: Option<$crate::description::DefaultExperiment>,
            #[serde(rename = "ModelVariables")]
            pub model_variables: ModelVariables,
            #[serde(rename = "ModelStructure", default)]
            pub model_structure: ModelStructure,
        }

        impl ModelDescription {
            /// The root element's name.
            pub const ROOT: &'static str = "fmiModelDescription";

            /// Read a document from its text (decoded already: `fmi2_schema::xml::decode`).
            pub fn read(text: &str) -> Result<Self, $crate::xml::XmlError> {
                $crate::xml::read(text)
            }

            /// The document's text, with the XML declaration.
            pub fn write(&self) -> Result<String, $crate::xml::XmlError> {
                $crate::xml::write(Self::ROOT, self)
            }
        }
    };
}

crate::model_description! {
    /// `<fmiModelDescription>` (FMI 2.0).
    token {
        #[serde(rename = "@guid")]
        pub guid: String,
    }
    attributes {
        #[serde(rename = "@numberOfEventIndicators", default)]
        pub number_of_event_indicators: Option<u32>,
    }
    interfaces {}
}

/// `<UnitDefinitions>` (the same element in FMI 2.0 and 3.0).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

/// `<Unit>` (the same element in FMI 2.0 and 3.0): a name and, optionally, its SI base-unit exponents and display units.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit", default)]
    pub base_unit: Option<BaseUnit>,
    #[serde(rename = "DisplayUnit", default)]
    pub display_units: Vec<DisplayUnit>,
}

/// `<BaseUnit>`: `value_SI = factor * value + offset`, in `kg^kg · m^m · ...` (the same element
/// in FMI 2.0 and 3.0). Absent exponents are 0, absent factor 1 and offset 0.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BaseUnit {
    #[serde(rename = "@kg", default)]
    pub kg: Option<i32>,
    #[serde(rename = "@m", default)]
    pub m: Option<i32>,
    #[serde(rename = "@s", default)]
    pub s: Option<i32>,
    #[serde(rename = "@A", default)]
    pub a: Option<i32>,
    #[serde(rename = "@K", default)]
    pub k: Option<i32>,
    #[serde(rename = "@mol", default)]
    pub mol: Option<i32>,
    #[serde(rename = "@cd", default)]
    pub cd: Option<i32>,
    #[serde(rename = "@rad", default)]
    pub rad: Option<i32>,
    #[serde(rename = "@factor", default, serialize_with = "crate::xml::opt")]
    pub factor: Option<f64>,
    #[serde(rename = "@offset", default, serialize_with = "crate::xml::opt")]
    pub offset: Option<f64>,
}

impl BaseUnit {
    /// A compact human form such as `kg·m·s^-2` (factor and offset shown when not trivial).
    pub fn describe(&self) -> String {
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

/// `<DisplayUnit>`: `value_unit = factor * value_display + offset` (the same element in FMI
/// 2.0 and 3.0; `inverse` exists only in 3.0).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor", default, serialize_with = "crate::xml::opt")]
    pub factor: Option<f64>,
    #[serde(rename = "@offset", default, serialize_with = "crate::xml::opt")]
    pub offset: Option<f64>,
    /// FMI 3.0: `value_unit = 1 / value_display` (then factor and offset are not used).
    #[serde(rename = "@inverse", default)]
    pub inverse: Option<bool>,
}

/// `<TypeDefinitions>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<SimpleType>,
}

/// `<SimpleType>`: a named type a variable refers to by `declaredType`.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    #[serde(rename = "$value")]
    pub kind: TypeKind,
}

/// The type element of a `<SimpleType>`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TypeKind {
    Real(RealType),
    Integer(IntegerType),
    Boolean(Empty),
    String(Empty),
    Enumeration(EnumerationType),
}

/// An element without attributes (`<Boolean/>` in a SimpleType).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Empty {}

/// `<Real>` of a SimpleType: the attributes a Real variable may inherit.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RealType {
    #[serde(rename = "@quantity", default)]
    pub quantity: Option<String>,
    #[serde(rename = "@unit", default)]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit", default)]
    pub display_unit: Option<String>,
    #[serde(rename = "@relativeQuantity", default)]
    pub relative_quantity: Option<bool>,
    #[serde(rename = "@min", default, serialize_with = "crate::xml::opt")]
    pub min: Option<f64>,
    #[serde(rename = "@max", default, serialize_with = "crate::xml::opt")]
    pub max: Option<f64>,
    #[serde(rename = "@nominal", default, serialize_with = "crate::xml::opt")]
    pub nominal: Option<f64>,
    #[serde(rename = "@unbounded", default)]
    pub unbounded: Option<bool>,
}

/// `<Integer>` of a SimpleType.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IntegerType {
    #[serde(rename = "@quantity", default)]
    pub quantity: Option<String>,
    #[serde(rename = "@min", default)]
    pub min: Option<i32>,
    #[serde(rename = "@max", default)]
    pub max: Option<i32>,
}

/// `<Enumeration>` of a SimpleType: its items.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationType {
    #[serde(rename = "@quantity", default)]
    pub quantity: Option<String>,
    #[serde(rename = "Item", default)]
    pub items: Vec<Item>,
}

/// `<Item>` of an enumeration type (the same element in FMI 2.0 and 3.0).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Item {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i64,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
}

/// `<LogCategories>` (the same element in FMI 2.0 and 3.0).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// `<Category>` (the same element in FMI 2.0 and 3.0).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
}

/// `<DefaultExperiment>` (the same element in FMI 2.0 and 3.0).
#[serde_with::skip_serializing_none]
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", default, serialize_with = "crate::xml::opt")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", default, serialize_with = "crate::xml::opt")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@tolerance", default, serialize_with = "crate::xml::opt")]
    pub tolerance: Option<f64>,
    #[serde(rename = "@stepSize", default, serialize_with = "crate::xml::opt")]
    pub step_size: Option<f64>,
}

/// `<ModelVariables>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// `<ScalarVariable>`: its attributes and its type element.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    /// Absent means `local`.
    #[serde(rename = "@causality", default)]
    pub causality: Option<Causality>,
    /// Absent means `continuous` (legal only for a Real).
    #[serde(rename = "@variability", default)]
    pub variability: Option<Variability>,
    #[serde(rename = "@initial", default)]
    pub initial: Option<Initial>,
    #[serde(rename = "@canHandleMultipleSetPerTimeInstant", default)]
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    #[serde(rename = "$value")]
    pub kind: VariableKind,
    /// `<Annotations>` are read past (without this field they would be taken for the type).
    #[serde(rename = "Annotations", default, skip_serializing)]
    #[serde(deserialize_with = "crate::xml::skip")]
    pub annotations: (),
}

impl ScalarVariable {
    /// The causality, with the XSD's default.
    pub fn causality(&self) -> Causality {
        self.causality.unwrap_or(Causality::Local)
    }

    /// The variability, with the XSD's default (`continuous` for a Real, else `discrete`,
    /// the only variability a non-Real may have without saying so).
    pub fn variability(&self) -> Variability {
        self.variability.unwrap_or(match self.kind {
            VariableKind::Real(_) => Variability::Continuous,
            _ => Variability::Discrete,
        })
    }
}

/// The type element of a `<ScalarVariable>` and its attributes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum VariableKind {
    Real(Real),
    Integer(Integer),
    Boolean(Boolean),
    String(StringVariable),
    Enumeration(Enumeration),
}

impl VariableKind {
    /// Which type element this is.
    pub fn variable_type(&self) -> VariableType {
        match self {
            Self::Real(_) => VariableType::Real,
            Self::Integer(_) => VariableType::Integer,
            Self::Boolean(_) => VariableType::Boolean,
            Self::String(_) => VariableType::String,
            Self::Enumeration(_) => VariableType::Enumeration,
        }
    }

    /// `declaredType`, the name of a [`SimpleType`].
    pub fn declared_type(&self) -> Option<&str> {
        match self {
            Self::Real(r) => r.declared_type.as_deref(),
            Self::Integer(i) => i.declared_type.as_deref(),
            Self::Boolean(b) => b.declared_type.as_deref(),
            Self::String(s) => s.declared_type.as_deref(),
            Self::Enumeration(e) => Some(&e.declared_type),
        }
    }
}

/// `<Real>` of a ScalarVariable.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Real {
    #[serde(rename = "@declaredType", default)]
    pub declared_type: Option<String>,
    #[serde(rename = "@quantity", default)]
    pub quantity: Option<String>,
    #[serde(rename = "@unit", default)]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit", default)]
    pub display_unit: Option<String>,
    #[serde(rename = "@relativeQuantity", default)]
    pub relative_quantity: Option<bool>,
    #[serde(rename = "@min", default, serialize_with = "crate::xml::opt")]
    pub min: Option<f64>,
    #[serde(rename = "@max", default, serialize_with = "crate::xml::opt")]
    pub max: Option<f64>,
    #[serde(rename = "@nominal", default, serialize_with = "crate::xml::opt")]
    pub nominal: Option<f64>,
    #[serde(rename = "@unbounded", default)]
    pub unbounded: Option<bool>,
    #[serde(rename = "@start", default, serialize_with = "crate::xml::opt")]
    pub start: Option<f64>,
    /// For a state derivative: the 1-based index of its state in ModelVariables.
    #[serde(rename = "@derivative", default)]
    pub derivative: Option<u32>,
    #[serde(rename = "@reinit", default)]
    pub reinit: Option<bool>,
}

/// `<Integer>` of a ScalarVariable.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Integer {
    #[serde(rename = "@declaredType", default)]
    pub declared_type: Option<String>,
    #[serde(rename = "@quantity", default)]
    pub quantity: Option<String>,
    #[serde(rename = "@min", default)]
    pub min: Option<i32>,
    #[serde(rename = "@max", default)]
    pub max: Option<i32>,
    #[serde(rename = "@start", default)]
    pub start: Option<i32>,
}

/// `<Boolean>` of a ScalarVariable.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Boolean {
    #[serde(rename = "@declaredType", default)]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default)]
    pub start: Option<bool>,
}

/// `<String>` of a ScalarVariable.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StringVariable {
    #[serde(rename = "@declaredType", default)]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default)]
    pub start: Option<String>,
}

/// `<Enumeration>` of a ScalarVariable (its items are in the declared type).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Enumeration {
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    #[serde(rename = "@quantity", default)]
    pub quantity: Option<String>,
    #[serde(rename = "@min", default)]
    pub min: Option<i32>,
    #[serde(rename = "@max", default)]
    pub max: Option<i32>,
    #[serde(rename = "@start", default)]
    pub start: Option<i32>,
}

/// `<ModelStructure>`: each list refers to variables by their 1-based index.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", default)]
    pub outputs: Option<Unknowns>,
    #[serde(rename = "Derivatives", default)]
    pub derivatives: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", default)]
    pub initial_unknowns: Option<Unknowns>,
}

/// A list of `<Unknown>`s.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// `<Unknown>`: a variable and what it depends on.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: u32,
    /// `None`: the attribute is absent, meaning "depends on all knowns"; `Some(vec![])`: on
    /// none (no direct feed-through).
    #[serde(
        rename = "@dependencies",
        default,
        serialize_with = "crate::xml::opt_list"
    )]
    pub dependencies: Option<Vec<u32>>,
    #[serde(rename = "@dependenciesKind", default)]
    pub dependencies_kind: Option<Vec<String>>,
}

impl ModelStructure {
    /// The outputs, derivatives and initial unknowns, each as a (possibly empty) slice.
    pub fn lists(&self) -> [(&'static str, &[Unknown]); 3] {
        fn of(l: &Option<Unknowns>) -> &[Unknown] {
            l.as_ref().map_or(&[], |l| &l.unknowns)
        }
        [
            ("Outputs", of(&self.outputs)),
            ("Derivatives", of(&self.derivatives)),
            ("InitialUnknowns", of(&self.initial_unknowns)),
        ]
    }
}
