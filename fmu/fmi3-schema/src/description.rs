//! The root element, the interface types and the model structure of an FMI 3.0
//! `modelDescription.xml` (`fmi3ModelDescription.xsd`, `fmi3InterfaceType.xsd`,
//! `fmi3VariableDependency.xsd`).

use crate::{TypeDefinitions, Variable};
use fmi2_schema::xml;
use serde::{Deserialize, Serialize};

/// An FMI 3.0 interface-type element: the attributes of `fmi3InterfaceType`, which all three
/// have, then the element's own.
macro_rules! interface_type {
    ($(#[$meta:meta])* $name:ident { $($own:tt)* }) => {
        fmi2_schema::capabilities! {
            $(#[$meta])*
            $name {
                needs_execution_tool: bool = "@needsExecutionTool",
                can_be_instantiated_only_once_per_process: bool = "@canBeInstantiatedOnlyOncePerProcess",
                can_get_and_set_fmu_state: bool = "@canGetAndSetFMUState",
                can_serialize_fmu_state: bool = "@canSerializeFMUState",
                provides_directional_derivatives: bool = "@providesDirectionalDerivatives",
                provides_adjoint_derivatives: bool = "@providesAdjointDerivatives",
                provides_per_element_dependencies: bool = "@providesPerElementDependencies",
                $($own)*
            }
        }
    };
}

interface_type! {
    /// `<ModelExchange>` (FMI 3.0).
    ModelExchange {
        needs_completed_integrator_step: bool = "@needsCompletedIntegratorStep",
        provides_evaluate_discrete_states: bool = "@providesEvaluateDiscreteStates",
    }
}

interface_type! {
    /// `<CoSimulation>` (FMI 3.0).
    CoSimulation {
        can_handle_variable_communication_step_size: bool = "@canHandleVariableCommunicationStepSize",
        /// The FMU's internal step, when it has a fixed one.
        #[serde(serialize_with = "xml::opt", skip_serializing_if = "Option::is_none")]
        fixed_internal_step_size: Option<f64> = "@fixedInternalStepSize",
        max_output_derivative_order: u32 = "@maxOutputDerivativeOrder",
        recommended_intermediate_input_smoothness: i32 = "@recommendedIntermediateInputSmoothness",
        provides_intermediate_update: bool = "@providesIntermediateUpdate",
        might_return_early_from_do_step: bool = "@mightReturnEarlyFromDoStep",
        can_return_early_after_intermediate_update: bool = "@canReturnEarlyAfterIntermediateUpdate",
        /// The FMU can enter Event Mode between steps (an importer that asks for it).
        has_event_mode: bool = "@hasEventMode",
        provides_evaluate_discrete_states: bool = "@providesEvaluateDiscreteStates",
    }
}

interface_type! {
    /// `<ScheduledExecution>` (FMI 3.0).
    ScheduledExecution {}
}

fmi2_schema::model_description! {
    /// `<fmiModelDescription>` (FMI 3.0).
    token {
        /// Passed to `fmi3Instantiate*`: ties the binary to this file.
        #[serde(rename = "@instantiationToken")]
        pub instantiation_token: String,
    }
    attributes {}
    interfaces {
        #[serde(rename = "ScheduledExecution", default)]
        pub scheduled_execution: Option<ScheduledExecution>,
    }
}

/// `<ModelVariables>`: the variable elements in document order.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "$value", default)]
    pub variables: Vec<Variable>,
}

/// `<ModelStructure>`: each list refers to variables by value reference.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Output", default)]
    pub outputs: Vec<Unknown>,
    #[serde(rename = "ContinuousStateDerivative", default)]
    pub continuous_state_derivatives: Vec<Unknown>,
    #[serde(rename = "ClockedState", default)]
    pub clocked_states: Vec<Unknown>,
    #[serde(rename = "InitialUnknown", default)]
    pub initial_unknowns: Vec<Unknown>,
    #[serde(rename = "EventIndicator", default)]
    pub event_indicators: Vec<Unknown>,
}

/// An element of `<ModelStructure>`: a variable and what it depends on.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Value references of the knowns; `None` (absent) means "depends on all knowns",
    /// `Some(vec![])` on none.
    #[serde(rename = "@dependencies", default)]
    pub dependencies: Option<Vec<u32>>,
    #[serde(rename = "@dependenciesKind", default)]
    pub dependencies_kind: Option<Vec<String>>,
    #[serde(rename = "Annotations", default, skip_serializing)]
    #[serde(deserialize_with = "xml::skip")]
    pub annotations: (),
}
