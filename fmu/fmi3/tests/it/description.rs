//! The FMI 3.0 `modelDescription.xml` generated from a variable table reads back whole.

use fmi2::{Choice, Choices, Experiment, ModelInfo, Variable};
use fmi3::description::{instantiation_token, model_description};
use fmi3_schema as x;

const MODES: Choices = Choices {
    name: "Mode",
    items: &[Choice::new(1, "a", "first"), Choice::new(2, "b", "")],
};
const TABLE: &[Variable] = &[
    Variable::input("u", 0.5).unit("m"),
    Variable::parameter_integer("mode", 2)
        .one_of(&[1, 2])
        .choices(&MODES),
    Variable::state("x").unit("m"),
    Variable::output("y", &["u", "x"]),
    Variable::derivative("der(x)", "x").unit("m/s"),
];
const INFO: ModelInfo = ModelInfo::new("T", "t", Experiment::new(0.0, 1.0, 0.1));

#[test]
fn the_description_reads_back_with_time_enumerations_and_value_references() {
    let text = model_description(&INFO, TABLE);
    let doc = x::ModelDescription::read(&text).unwrap();
    assert_eq!(doc.instantiation_token, instantiation_token(&INFO, TABLE));
    assert!(doc.model_exchange.is_none());
    let vars = &doc.model_variables.variables;
    assert_eq!((vars[0].name(), vars[0].value_reference()), ("time", 5));
    assert_eq!(vars[0].causality(), x::Causality::Independent);
    assert_eq!(vars[2].variable_type(), x::VariableType::Enumeration);
    assert_eq!(vars[2].declared_type(), Some("Mode"));
    assert_eq!(
        vars[5].derivative(),
        Some(2),
        "der(x) names x by value reference"
    );
    let outputs = &doc.model_structure.outputs;
    assert_eq!(outputs[0].dependencies, Some(vec![]), "x: none");
    assert_eq!(outputs[1].dependencies, Some(vec![0, 2]), "y: u and x");
    assert_eq!(
        doc.model_structure.continuous_state_derivatives[0].value_reference,
        4
    );
    assert!(text.contains(r#"dependencies="""#), "{text}");
}
