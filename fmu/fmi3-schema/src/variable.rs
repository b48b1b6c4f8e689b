//! The variable elements of FMI 3.0 (`fmi3Variable.xsd`) and the type definitions they may
//! refer to (`fmi3Type.xsd`).
//!
//! Every variable element shares the attributes of `fmi3AbstractVariable` and its arrayable,
//! typed and initializable extensions; [`variable!`] declares them once, in front of each
//! type's own attributes. A variable and the type definition of its kind have the kind's
//! attributes in common, which [`kind!`] declares once for both. Numbers are typed per element
//! (`Float<f32>`, `Int<u16>`), so a value outside the element's type is an error at the place it
//! is written.

use fmi2_schema::xml::{self, XsValue};
use fmi2_schema::{Initial, Variability};
use serde::{Deserialize, Serialize};

fmi2_schema::xml_enum! {
    /// `causality` (FMI 3.0 §2.4.7.4; default `local`). FMI 3.0 adds `structuralParameter`,
    /// which only Configuration Mode may set.
    Causality, "causality" {
        Parameter = "parameter",
        CalculatedParameter = "calculatedParameter",
        Input = "input",
        Output = "output",
        Local = "local",
        Independent = "independent",
        StructuralParameter = "structuralParameter",
    }
}

fmi2_schema::xml_enum! {
    /// The variable elements, by their XML names.
    VariableType, "variable type" {
        Float32 = "Float32",
        Float64 = "Float64",
        Int8 = "Int8",
        UInt8 = "UInt8",
        Int16 = "Int16",
        UInt16 = "UInt16",
        Int32 = "Int32",
        UInt32 = "UInt32",
        Int64 = "Int64",
        UInt64 = "UInt64",
        Boolean = "Boolean",
        String = "String",
        Binary = "Binary",
        Enumeration = "Enumeration",
        Clock = "Clock",
    }
}

fmi2_schema::xml_enum! {
    /// `intervalVariability` of a Clock.
    IntervalVariability, "intervalVariability" {
        Constant = "constant",
        Fixed = "fixed",
        Tunable = "tunable",
        Changing = "changing",
        Countdown = "countdown",
        Triggered = "triggered",
    }
}

/// `<Dimension>`: the size of one array dimension, fixed (`start`) or given by a structural
/// parameter (`valueReference`).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Dimension {
    #[serde(rename = "@start", default)]
    pub start: Option<u64>,
    #[serde(rename = "@valueReference", default)]
    pub value_reference: Option<u32>,
}

/// `<Alias>`: another name for the same variable.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Alias {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    #[serde(rename = "@displayUnit", default)]
    pub display_unit: Option<String>,
}

/// `<Start value="..."/>`: one start value of a String or Binary (hex) variable.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StartValue {
    #[serde(rename = "@value")]
    pub value: String,
}

/// An element of this module with a name: `name`, the attributes (`$attrs`), `<Annotations>`
/// (read past), then the child elements (`$children`). Attributes must precede elements in
/// the struct: quick-xml writes a field after an element field as an element.
macro_rules! element {
    (
        $(#[$meta:meta])* $name:ident $(<$t:ident>)?
        attributes { $($attrs:tt)* }
        children { $($children:tt)* }
    ) => {
        #[serde_with::skip_serializing_none]
        #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
        $(#[$meta])*
        pub struct $name $(<$t>)? {
            #[serde(rename = "@name")]
            pub name: String,
            $($attrs)*
            #[serde(rename = "Annotations", default, skip_serializing)]
            #[serde(deserialize_with = "xml::skip")]
            pub annotations: (),
            $($children)*
        }
    };
}

/// A variable element: the attributes every variable has, then `$attrs` (the element's own),
/// then the children in XSD order (Dimension, `$children`, Alias).
macro_rules! variable {
    (
        $(#[$meta:meta])* $name:ident $(<$t:ident>)?
        attributes { $($attrs:tt)* }
        children { $($children:tt)* }
    ) => {
        element! {
            $(#[$meta])* $name $(<$t>)?
            attributes {
                #[serde(rename = "@valueReference")]
                pub value_reference: u32,
                #[serde(rename = "@description", default)]
                pub description: Option<String>,
                /// Absent means `local`.
                #[serde(rename = "@causality", default)]
                pub causality: Option<Causality>,
                /// Absent means `continuous` for a float, else `discrete`.
                #[serde(rename = "@variability", default)]
                pub variability: Option<Variability>,
                #[serde(rename = "@canHandleMultipleSetPerTimeInstant", default)]
                pub can_handle_multiple_set_per_time_instant: Option<bool>,
                /// Value references of the clocks this variable belongs to.
                #[serde(rename = "@clocks", default)]
                pub clocks: Option<Vec<u32>>,
                #[serde(rename = "@declaredType", default)]
                pub declared_type: Option<String>,
                #[serde(rename = "@initial", default)]
                pub initial: Option<Initial>,
                #[serde(rename = "@intermediateUpdate", default)]
                pub intermediate_update: Option<bool>,
                /// For a clocked state: the value reference of its previous value.
                #[serde(rename = "@previous", default)]
                pub previous: Option<u32>,
                $($attrs)*
            }
            children {
                /// One per array dimension; none for a scalar.
                #[serde(rename = "Dimension", default)]
                pub dimensions: Vec<Dimension>,
                $($children)*
                #[serde(rename = "Alias", default)]
                pub aliases: Vec<Alias>,
            }
        }
    };
}

/// A variable and the type definition of its kind, which share the kind's attributes
/// (`shared`, an attribute group of `fmi3Type.xsd`): the variable has them before its own
/// (`variable`) and its `children`, the type definition (a `description` and those) before its
/// `type_children`.
macro_rules! kind {
    (
        $(#[$meta:meta])* $variable:ident / $type:ident $(<$t:ident>)?
        shared { $($shared:tt)* }
        variable { $($attrs:tt)* }
        children { $($children:tt)* }
        type_children { $($type_children:tt)* }
    ) => {
        variable! {
            $(#[$meta])* $variable $(<$t>)?
            attributes { $($shared)* $($attrs)* }
            children { $($children)* }
        }
        element! {
            $(#[$meta])* $type $(<$t>)?
            attributes {
                #[serde(rename = "@description", default)]
                pub description: Option<String>,
                $($shared)*
            }
            children { $($type_children)* }
        }
    };
}

kind! {
    /// `<Float32>` / `<Float64>`, and the type definitions `<Float32Type>` / `<Float64Type>`.
    #[serde(bound(serialize = "T: Serialize + XsValue", deserialize = "T: Deserialize<'de>"))]
    Float / FloatType<T>
    shared {
        #[serde(rename = "@quantity", default)]
        pub quantity: Option<String>,
        #[serde(rename = "@unit", default)]
        pub unit: Option<String>,
        #[serde(rename = "@displayUnit", default)]
        pub display_unit: Option<String>,
        #[serde(rename = "@relativeQuantity", default)]
        pub relative_quantity: Option<bool>,
        #[serde(rename = "@unbounded", default)]
        pub unbounded: Option<bool>,
        #[serde(rename = "@min", default, serialize_with = "xml::opt")]
        pub min: Option<T>,
        #[serde(rename = "@max", default, serialize_with = "xml::opt")]
        pub max: Option<T>,
        #[serde(rename = "@nominal", default, serialize_with = "xml::opt")]
        pub nominal: Option<T>,
    }
    variable {
        /// One value per element (a scalar has one); empty when absent.
        #[serde(rename = "@start", default, serialize_with = "xml::list")]
        #[serde(skip_serializing_if = "Vec::is_empty")]
        pub start: Vec<T>,
        /// For a state derivative: the value reference of its state.
        #[serde(rename = "@derivative", default)]
        pub derivative: Option<u32>,
        #[serde(rename = "@reinit", default)]
        pub reinit: Option<bool>,
    }
    children {}
    type_children {}
}

kind! {
    /// `<Int8>` … `<UInt64>`, and the type definitions `<Int8Type>` … `<UInt64Type>`.
    #[serde(bound(serialize = "T: Serialize + XsValue", deserialize = "T: Deserialize<'de>"))]
    Int / IntType<T>
    shared {
        #[serde(rename = "@quantity", default)]
        pub quantity: Option<String>,
        #[serde(rename = "@min", default, serialize_with = "xml::opt")]
        pub min: Option<T>,
        #[serde(rename = "@max", default, serialize_with = "xml::opt")]
        pub max: Option<T>,
    }
    variable {
        #[serde(rename = "@start", default, serialize_with = "xml::list")]
        #[serde(skip_serializing_if = "Vec::is_empty")]
        pub start: Vec<T>,
    }
    children {}
    type_children {}
}

variable! {
    /// `<Boolean>`.
    Boolean
    attributes {
        #[serde(rename = "@start", default, skip_serializing_if = "Vec::is_empty")]
        pub start: Vec<bool>,
    }
    children {}
}

variable! {
    /// `<String>`: start values are child elements.
    StringVariable
    attributes {}
    children {
        #[serde(rename = "Start", default)]
        pub start: Vec<StartValue>,
    }
}

kind! {
    /// `<Binary>`, whose start values are hex-encoded child elements, and the type definition
    /// `<BinaryType>`.
    Binary / BinaryType
    shared {
        #[serde(rename = "@mimeType", default)]
        pub mime_type: Option<String>,
        #[serde(rename = "@maxSize", default)]
        pub max_size: Option<u64>,
    }
    variable {}
    children {
        #[serde(rename = "Start", default)]
        pub start: Vec<StartValue>,
    }
    type_children {}
}

kind! {
    /// `<Enumeration>`, whose `declaredType` (required) names its `<EnumerationType>`, and that
    /// type definition with its items.
    Enumeration / EnumerationType
    shared {
        #[serde(rename = "@quantity", default)]
        pub quantity: Option<String>,
        #[serde(rename = "@min", default)]
        pub min: Option<i64>,
        #[serde(rename = "@max", default)]
        pub max: Option<i64>,
    }
    variable {
        #[serde(rename = "@start", default, skip_serializing_if = "Vec::is_empty")]
        pub start: Vec<i64>,
    }
    children {}
    type_children {
        #[serde(rename = "Item", default)]
        pub items: Vec<crate::Item>,
    }
}

kind! {
    /// `<Clock>`, and the type definition `<ClockType>`.
    Clock / ClockType
    shared {
        #[serde(rename = "@canBeDeactivated", default)]
        pub can_be_deactivated: Option<bool>,
        #[serde(rename = "@priority", default)]
        pub priority: Option<u32>,
        /// Required by the XSD.
        #[serde(rename = "@intervalVariability", default)]
        pub interval_variability: Option<IntervalVariability>,
        #[serde(rename = "@intervalDecimal", default, serialize_with = "xml::opt")]
        pub interval_decimal: Option<f32>,
        #[serde(rename = "@shiftDecimal", default, serialize_with = "xml::opt")]
        pub shift_decimal: Option<f32>,
        #[serde(rename = "@supportsFraction", default)]
        pub supports_fraction: Option<bool>,
        #[serde(rename = "@resolution", default)]
        pub resolution: Option<u64>,
        #[serde(rename = "@intervalCounter", default)]
        pub interval_counter: Option<u64>,
        #[serde(rename = "@shiftCounter", default)]
        pub shift_counter: Option<u64>,
    }
    variable {}
    children {}
    type_children {}
}

/// One variable element of `<ModelVariables>`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Variable {
    Float32(Float<f32>),
    Float64(Float<f64>),
    Int8(Int<i8>),
    UInt8(Int<u8>),
    Int16(Int<i16>),
    UInt16(Int<u16>),
    Int32(Int<i32>),
    UInt32(Int<u32>),
    Int64(Int<i64>),
    UInt64(Int<u64>),
    Boolean(Boolean),
    String(StringVariable),
    Binary(Binary),
    Enumeration(Enumeration),
    Clock(Clock),
}

/// `$v` bound to the element's struct, whichever variant `$self` is.
macro_rules! each {
    ($self:expr, $v:ident => $e:expr) => {
        match $self {
            Variable::Float32($v) => $e,
            Variable::Float64($v) => $e,
            Variable::Int8($v) => $e,
            Variable::UInt8($v) => $e,
            Variable::Int16($v) => $e,
            Variable::UInt16($v) => $e,
            Variable::Int32($v) => $e,
            Variable::UInt32($v) => $e,
            Variable::Int64($v) => $e,
            Variable::UInt64($v) => $e,
            Variable::Boolean($v) => $e,
            Variable::String($v) => $e,
            Variable::Binary($v) => $e,
            Variable::Enumeration($v) => $e,
            Variable::Clock($v) => $e,
        }
    };
}

/// The start values of a variable, typed by its element (integers widened, floats as f64).
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Float(Vec<f64>),
    Int(Vec<i64>),
    UInt(Vec<u64>),
    Boolean(Vec<bool>),
    /// String values, or Binary values as hex text.
    Text(Vec<String>),
    /// A Clock has no start value.
    None,
}

impl Variable {
    pub fn name(&self) -> &str {
        each!(self, v => &v.name)
    }

    pub fn value_reference(&self) -> u32 {
        each!(self, v => v.value_reference)
    }

    pub fn description(&self) -> Option<&str> {
        each!(self, v => v.description.as_deref())
    }

    /// The causality, with the XSD's default `local`.
    pub fn causality(&self) -> Causality {
        each!(self, v => v.causality).unwrap_or(Causality::Local)
    }

    /// The variability, with the default: `continuous` for a float, else `discrete`.
    pub fn variability(&self) -> Variability {
        let default = match self {
            Self::Float32(_) | Self::Float64(_) => Variability::Continuous,
            _ => Variability::Discrete,
        };
        each!(self, v => v.variability).unwrap_or(default)
    }

    pub fn initial(&self) -> Option<Initial> {
        each!(self, v => v.initial)
    }

    pub fn declared_type(&self) -> Option<&str> {
        each!(self, v => v.declared_type.as_deref())
    }

    /// The `<Dimension>`s: empty for a scalar.
    pub fn dimensions(&self) -> &[Dimension] {
        each!(self, v => &v.dimensions)
    }

    pub fn aliases(&self) -> &[Alias] {
        each!(self, v => &v.aliases)
    }

    /// Which element this is.
    pub fn variable_type(&self) -> VariableType {
        match self {
            Self::Float32(_) => VariableType::Float32,
            Self::Float64(_) => VariableType::Float64,
            Self::Int8(_) => VariableType::Int8,
            Self::UInt8(_) => VariableType::UInt8,
            Self::Int16(_) => VariableType::Int16,
            Self::UInt16(_) => VariableType::UInt16,
            Self::Int32(_) => VariableType::Int32,
            Self::UInt32(_) => VariableType::UInt32,
            Self::Int64(_) => VariableType::Int64,
            Self::UInt64(_) => VariableType::UInt64,
            Self::Boolean(_) => VariableType::Boolean,
            Self::String(_) => VariableType::String,
            Self::Binary(_) => VariableType::Binary,
            Self::Enumeration(_) => VariableType::Enumeration,
            Self::Clock(_) => VariableType::Clock,
        }
    }

    /// The start values, one per array element (empty when the attribute is absent).
    pub fn start(&self) -> Start {
        fn widen<T: Copy + Into<W>, W>(v: &[T]) -> Vec<W> {
            v.iter().map(|&x| x.into()).collect()
        }
        match self {
            Self::Float32(v) => Start::Float(widen(&v.start)),
            Self::Float64(v) => Start::Float(v.start.clone()),
            Self::Int8(v) => Start::Int(widen(&v.start)),
            Self::UInt8(v) => Start::UInt(widen(&v.start)),
            Self::Int16(v) => Start::Int(widen(&v.start)),
            Self::UInt16(v) => Start::UInt(widen(&v.start)),
            Self::Int32(v) => Start::Int(widen(&v.start)),
            Self::UInt32(v) => Start::UInt(widen(&v.start)),
            Self::Int64(v) => Start::Int(v.start.clone()),
            Self::UInt64(v) => Start::UInt(v.start.clone()),
            Self::Boolean(v) => Start::Boolean(v.start.clone()),
            Self::String(v) => Start::Text(v.start.iter().map(|s| s.value.clone()).collect()),
            Self::Binary(v) => Start::Text(v.start.iter().map(|s| s.value.clone()).collect()),
            Self::Enumeration(v) => Start::Int(v.start.clone()),
            Self::Clock(_) => Start::None,
        }
    }

    /// The declared `min` and `max` of a numeric variable, as f64.
    pub fn bounds(&self) -> (Option<f64>, Option<f64>) {
        fn pair<T: Copy + XsValue>(min: Option<T>, max: Option<T>) -> (Option<f64>, Option<f64>) {
            let f = |x: Option<T>| x.and_then(|x| x.xs().parse().ok());
            (f(min), f(max))
        }
        match self {
            Self::Float32(v) => pair(v.min, v.max),
            Self::Float64(v) => pair(v.min, v.max),
            Self::Int8(v) => pair(v.min, v.max),
            Self::UInt8(v) => pair(v.min, v.max),
            Self::Int16(v) => pair(v.min, v.max),
            Self::UInt16(v) => pair(v.min, v.max),
            Self::Int32(v) => pair(v.min, v.max),
            Self::UInt32(v) => pair(v.min, v.max),
            Self::Int64(v) => pair(v.min, v.max),
            Self::UInt64(v) => pair(v.min, v.max),
            Self::Enumeration(v) => pair(v.min, v.max),
            Self::Boolean(_) | Self::String(_) | Self::Binary(_) | Self::Clock(_) => (None, None),
        }
    }

    /// The unit of a float variable as written on it (not through its declared type).
    pub fn unit(&self) -> Option<&str> {
        match self {
            Self::Float32(v) => v.unit.as_deref(),
            Self::Float64(v) => v.unit.as_deref(),
            _ => None,
        }
    }

    /// For a state derivative: the value reference of its state.
    pub fn derivative(&self) -> Option<u32> {
        match self {
            Self::Float32(v) => v.derivative,
            Self::Float64(v) => v.derivative,
            _ => None,
        }
    }
}

element! {
    /// `<BooleanType>` / `<StringType>`: a name only.
    TypeBase
    attributes {
        #[serde(rename = "@description", default)]
        pub description: Option<String>,
    }
    children {}
}

/// One element of `<TypeDefinitions>`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TypeDefinition {
    Float32Type(FloatType<f32>),
    Float64Type(FloatType<f64>),
    Int8Type(IntType<i8>),
    UInt8Type(IntType<u8>),
    Int16Type(IntType<i16>),
    UInt16Type(IntType<u16>),
    Int32Type(IntType<i32>),
    UInt32Type(IntType<u32>),
    Int64Type(IntType<i64>),
    UInt64Type(IntType<u64>),
    BooleanType(TypeBase),
    StringType(TypeBase),
    BinaryType(BinaryType),
    EnumerationType(EnumerationType),
    ClockType(ClockType),
}

impl TypeDefinition {
    /// The name variables refer to in `declaredType`.
    pub fn name(&self) -> &str {
        match self {
            Self::Float32Type(t) => &t.name,
            Self::Float64Type(t) => &t.name,
            Self::Int8Type(t) => &t.name,
            Self::UInt8Type(t) => &t.name,
            Self::Int16Type(t) => &t.name,
            Self::UInt16Type(t) => &t.name,
            Self::Int32Type(t) => &t.name,
            Self::UInt32Type(t) => &t.name,
            Self::Int64Type(t) => &t.name,
            Self::UInt64Type(t) => &t.name,
            Self::BooleanType(t) | Self::StringType(t) => &t.name,
            Self::BinaryType(t) => &t.name,
            Self::EnumerationType(t) => &t.name,
            Self::ClockType(t) => &t.name,
        }
    }

    /// The unit of a float type.
    pub fn unit(&self) -> Option<&str> {
        match self {
            Self::Float32Type(t) => t.unit.as_deref(),
            Self::Float64Type(t) => t.unit.as_deref(),
            _ => None,
        }
    }
}

/// `<TypeDefinitions>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "$value", default)]
    pub types: Vec<TypeDefinition>,
}
