//! The attributes of a `<ScalarVariable>`: causality, variability, initial and its type
//! element, each with the spelling the XML schema gives it.

use std::fmt;

/// An attribute value the FMI 2.0 schema does not define (`unknown causality 'x'`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownValue {
    pub attribute: &'static str,
    pub value: String,
}

impl fmt::Display for UnknownValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown {} '{}'", self.attribute, self.value)
    }
}

impl std::error::Error for UnknownValue {}

/// An enum spelled in the XML as one of a fixed list of names: `as_str`, `FromStr`, `Display`,
/// and serde as that name (so a document type can hold it as an attribute). Exported for the
/// FMI 3.0 vocabulary, whose attributes are spelled the same way.
#[macro_export]
macro_rules! xml_enum {
    ($(#[$meta:meta])* $name:ident, $attribute:literal { $($variant:ident = $xml:literal,)* }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $($variant,)*
        }

        impl $name {
            /// The spelling used in the XML (and in messages and documentation).
            pub const fn as_str(self) -> &'static str {
                match self {
                    $(Self::$variant => $xml,)*
                }
            }
        }

        impl ::std::str::FromStr for $name {
            type Err = $crate::UnknownValue;
            fn from_str(s: &str) -> Result<Self, $crate::UnknownValue> {
                match s {
                    $($xml => Ok(Self::$variant),)*
                    _ => Err($crate::UnknownValue { attribute: $attribute, value: s.to_string() }),
                }
            }
        }

        impl ::std::fmt::Display for $name {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl ::serde::Serialize for $name {
            fn serialize<S: ::serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.as_str())
            }
        }

        impl<'de> ::serde::Deserialize<'de> for $name {
            fn deserialize<D: ::serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let text = <::std::string::String as ::serde::Deserialize>::deserialize(d)?;
                text.parse().map_err(<D::Error as ::serde::de::Error>::custom)
            }
        }
    };
}

xml_enum! {
    /// `causality` (FMI 2.0 §2.2.7; default `local`).
    Causality, "causality" {
        Parameter = "parameter",
        CalculatedParameter = "calculatedParameter",
        Input = "input",
        Output = "output",
        Local = "local",
        Independent = "independent",
    }
}

impl Causality {
    /// With its indefinite article, for messages: "an input", "a parameter".
    pub const fn with_article(self) -> &'static str {
        match self {
            Self::Parameter => "a parameter",
            Self::CalculatedParameter => "a calculatedParameter",
            Self::Input => "an input",
            Self::Output => "an output",
            Self::Local => "a local",
            Self::Independent => "an independent",
        }
    }
}

xml_enum! {
    /// `variability` (default `continuous`, which only a Real may have).
    Variability, "variability" {
        Constant = "constant",
        Fixed = "fixed",
        Tunable = "tunable",
        Discrete = "discrete",
        Continuous = "continuous",
    }
}

xml_enum! {
    /// `initial`: how the start value is meant.
    Initial, "initial" {
        Exact = "exact",
        Approx = "approx",
        Calculated = "calculated",
    }
}

xml_enum! {
    /// The type element of a variable. Enumerations are exchanged as Integer (§2.2.7).
    VariableType, "variable type" {
        Real = "Real",
        Integer = "Integer",
        Boolean = "Boolean",
        String = "String",
        Enumeration = "Enumeration",
    }
}

xml_enum! {
    /// The four value types of the C API, one `fmi2Get*`/`fmi2Set*` pair each.
    ValueType, "value type" {
        Real = "Real",
        Integer = "Integer",
        Boolean = "Boolean",
        String = "String",
    }
}

impl VariableType {
    /// The value type whose get/set functions move this variable.
    pub const fn value_type(self) -> ValueType {
        match self {
            Self::Real => ValueType::Real,
            Self::Integer | Self::Enumeration => ValueType::Integer,
            Self::Boolean => ValueType::Boolean,
            Self::String => ValueType::String,
        }
    }
}

impl ValueType {
    /// `fmi2GetReal`, `fmi2GetInteger`, ...
    pub const fn get_function(self) -> &'static str {
        match self {
            Self::Real => "fmi2GetReal",
            Self::Integer => "fmi2GetInteger",
            Self::Boolean => "fmi2GetBoolean",
            Self::String => "fmi2GetString",
        }
    }

    /// `fmi2SetReal`, `fmi2SetInteger`, ...
    pub const fn set_function(self) -> &'static str {
        match self {
            Self::Real => "fmi2SetReal",
            Self::Integer => "fmi2SetInteger",
            Self::Boolean => "fmi2SetBoolean",
            Self::String => "fmi2SetString",
        }
    }
}
