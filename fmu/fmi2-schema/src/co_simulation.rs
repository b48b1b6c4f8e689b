//! The `<CoSimulation>` element: the model identifier and the capability flags, declared once
//! with their XML names so that writing them (exporter), reading them (importer) and listing
//! them (`inspect`, docs) cannot drift apart.

use std::fmt;

/// A capability attribute whose value is not of its type (`canRunAsynchronuously="yes"`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BadAttribute {
    pub name: &'static str,
    pub value: String,
    pub expected: &'static str,
}

impl fmt::Display for BadAttribute {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "CoSimulation attribute {}=\"{}\" is not {}",
            self.name, self.value, self.expected
        )
    }
}

impl std::error::Error for BadAttribute {}

/// The XSD types of the capability attributes.
trait AttributeValue: Sized + ToString {
    const EXPECTED: &'static str;
    fn parse(s: &str) -> Option<Self>;
}

impl AttributeValue for bool {
    const EXPECTED: &'static str = "a boolean (true, false, 1 or 0)";
    /// `xs:boolean`.
    fn parse(s: &str) -> Option<Self> {
        match s.trim() {
            "true" | "1" => Some(true),
            "false" | "0" => Some(false),
            _ => None,
        }
    }
}

impl AttributeValue for u32 {
    const EXPECTED: &'static str = "an unsigned integer";
    fn parse(s: &str) -> Option<Self> {
        s.trim().parse().ok()
    }
}

macro_rules! co_simulation {
    ($($(#[doc = $doc:literal])* $field:ident: $ty:ty = $xml:literal,)*) => {
        /// `<CoSimulation>`. `Default` is what the XSD says an absent attribute means.
        #[derive(Clone, Debug, Default, PartialEq, Eq)]
        pub struct CoSimulation {
            pub model_identifier: String,
            $($(#[doc = $doc])* pub $field: $ty,)*
        }

        impl CoSimulation {
            /// (XML name, value) of every capability attribute, in XSD order.
            pub fn flags(&self) -> Vec<(&'static str, String)> {
                vec![$(($xml, self.$field.to_string()),)*]
            }

            /// Set the capability attribute called `name` from its XML text. `Ok(false)`: not
            /// a capability attribute (the caller decides whether that matters).
            pub fn set_flag(&mut self, name: &str, value: &str) -> Result<bool, BadAttribute> {
                match name {
                    $($xml => {
                        self.$field = AttributeValue::parse(value).ok_or_else(|| BadAttribute {
                            name: $xml,
                            value: value.to_string(),
                            expected: <$ty as AttributeValue>::EXPECTED,
                        })?;
                    })*
                    _ => return Ok(false),
                }
                Ok(true)
            }
        }
    };
}

co_simulation! {
    /// The FMU needs its tool running beside it (a tool coupling).
    needs_execution_tool: bool = "needsExecutionTool",
    can_handle_variable_communication_step_size: bool = "canHandleVariableCommunicationStepSize",
    can_interpolate_inputs: bool = "canInterpolateInputs",
    max_output_derivative_order: u32 = "maxOutputDerivativeOrder",
    /// fmi2DoStep may return fmi2Pending, but only if the master passed a stepFinished
    /// callback (the standard's spelling).
    can_run_asynchronuously: bool = "canRunAsynchronuously",
    can_be_instantiated_only_once_per_process: bool = "canBeInstantiatedOnlyOncePerProcess",
    can_not_use_memory_management_functions: bool = "canNotUseMemoryManagementFunctions",
    can_get_and_set_fmu_state: bool = "canGetAndSetFMUstate",
    can_serialize_fmu_state: bool = "canSerializeFMUstate",
    provides_directional_derivative: bool = "providesDirectionalDerivative",
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_flag_reads_back_what_it_lists() {
        let mut cs = CoSimulation::default();
        let names: Vec<_> = cs.flags().into_iter().map(|(n, _)| n).collect();
        assert_eq!(names.len(), 10);
        for n in &names {
            let v = if *n == "maxOutputDerivativeOrder" {
                "2"
            } else {
                "1"
            };
            assert_eq!(cs.set_flag(n, v), Ok(true), "{n}");
        }
        assert!(cs.flags().iter().all(|(_, v)| v == "true" || v == "2"));
        assert_eq!(cs.set_flag("modelIdentifier", "x"), Ok(false));
        let e = cs.set_flag("canRunAsynchronuously", "yes").unwrap_err();
        assert_eq!(
            e.to_string(),
            "CoSimulation attribute canRunAsynchronuously=\"yes\" is not a boolean (true, false, 1 or 0)"
        );
    }
}
