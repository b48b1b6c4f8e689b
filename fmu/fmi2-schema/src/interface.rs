//! The interface-type elements `<ModelExchange>` and `<CoSimulation>`: the model identifier
//! and the capability flags, declared once with their XML names so that writing them
//! (exporter), reading them (importer) and listing them (`inspect`, docs) cannot drift apart.

use crate::xml::XsValue;

/// A capability attribute's value as text for a listing; `None` when it is absent.
pub trait FlagText {
    fn flag_text(&self) -> Option<String>;
}

/// A flag or number, as the XML spells it.
impl<T: XsValue> FlagText for T {
    fn flag_text(&self) -> Option<String> {
        Some(self.xs())
    }
}

impl FlagText for Option<f64> {
    fn flag_text(&self) -> Option<String> {
        self.map(|x| x.xs())
    }
}

/// An interface-type element: `modelIdentifier` and its capability attributes, each with its
/// XML name (`"@canGetAndSetFMUstate"`), read and written with serde. `Default` is what the XSD
/// says an absent attribute means. Child elements (`<SourceFiles>`, `<Annotations>`) are not
/// kept. Exported for the FMI 3.0 interface types.
#[macro_export]
macro_rules! capabilities {
    ($(#[$meta:meta])* $name:ident {
        $($(#[doc = $doc:literal])* $(#[serde($($serde:tt)*)])* $field:ident: $ty:ty = $xml:literal,)*
    }) => {
        $(#[$meta])*
        #[derive(Clone, Debug, Default, PartialEq, ::serde::Serialize, ::serde::Deserialize)]
        pub struct $name {
            #[serde(rename = "@modelIdentifier")]
            pub model_identifier: String,
            $(
                $(#[doc = $doc])*
                #[serde(rename = $xml, default)]
                $(#[serde($($serde)*)])*
                pub $field: $ty,
            )*
        }

        impl $name {
            /// (XML name, value) of every capability attribute that has a value, in XSD order.
            pub fn flags(&self) -> Vec<(&'static str, String)> {
                let mut flags = Vec::new();
                $(
                    if let Some(v) = $crate::FlagText::flag_text(&self.$field) {
                        flags.push((&$xml[1..], v));
                    }
                )*
                flags
            }
        }
    };
}

capabilities! {
    /// `<CoSimulation>` (FMI 2.0).
    CoSimulation {
        /// The FMU needs its tool running beside it (a tool coupling).
        needs_execution_tool: bool = "@needsExecutionTool",
        can_handle_variable_communication_step_size: bool = "@canHandleVariableCommunicationStepSize",
        can_interpolate_inputs: bool = "@canInterpolateInputs",
        max_output_derivative_order: u32 = "@maxOutputDerivativeOrder",
        /// fmi2DoStep may return fmi2Pending, but only if the master passed a stepFinished
        /// callback (the standard's spelling).
        can_run_asynchronuously: bool = "@canRunAsynchronuously",
        can_be_instantiated_only_once_per_process: bool = "@canBeInstantiatedOnlyOncePerProcess",
        can_not_use_memory_management_functions: bool = "@canNotUseMemoryManagementFunctions",
        can_get_and_set_fmu_state: bool = "@canGetAndSetFMUstate",
        can_serialize_fmu_state: bool = "@canSerializeFMUstate",
        provides_directional_derivative: bool = "@providesDirectionalDerivative",
    }
}

capabilities! {
    /// `<ModelExchange>` (FMI 2.0). The flags whose absence already means false are written
    /// only when true.
    ModelExchange {
        #[serde(skip_serializing_if = "std::ops::Not::not")]
        needs_execution_tool: bool = "@needsExecutionTool",
        /// The importer need not call fmi2CompletedIntegratorStep.
        #[serde(skip_serializing_if = "std::ops::Not::not")]
        completed_integrator_step_not_needed: bool = "@completedIntegratorStepNotNeeded",
        #[serde(skip_serializing_if = "std::ops::Not::not")]
        can_be_instantiated_only_once_per_process: bool = "@canBeInstantiatedOnlyOncePerProcess",
        can_not_use_memory_management_functions: bool = "@canNotUseMemoryManagementFunctions",
        can_get_and_set_fmu_state: bool = "@canGetAndSetFMUstate",
        can_serialize_fmu_state: bool = "@canSerializeFMUstate",
        provides_directional_derivative: bool = "@providesDirectionalDerivative",
    }
}
