//! Reading third-party FMI 3.0 descriptions whole, and writing ours so that they read back.

use fmi3_schema::*;

/// What an FMI 3.0 importer may meet from another tool: all three interface types, every
/// variable element, arrays (fixed and structural), aliases, annotations, type definitions of
/// every kind, display units, a clocked model structure.
const THIRD_PARTY: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Everything" instantiationToken="{1234}" description="all &amp; more" generationTool="t" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Everything" needsCompletedIntegratorStep="true" providesDirectionalDerivatives="true"/>
  <CoSimulation modelIdentifier="Everything" canHandleVariableCommunicationStepSize="true" fixedInternalStepSize="0.001" hasEventMode="true" canGetAndSetFMUState="true" recommendedIntermediateInputSmoothness="-1"><Annotations><Annotation type="x"/></Annotations></CoSimulation>
  <ScheduledExecution modelIdentifier="Everything"/>
  <UnitDefinitions>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="0.2777777777777778"/><DisplayUnit name="s/m" inverse="true"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Speed" unit="m/s" min="0"/>
    <Float32Type name="Small" nominal="0.5"/>
    <Int16Type name="Count" min="-5" max="5"/>
    <UInt64Type name="Big" max="18446744073709551615"/>
    <BooleanType name="Flag"/>
    <StringType name="Text"/>
    <BinaryType name="Blob" mimeType="application/octet-stream" maxSize="16"/>
    <EnumerationType name="Mode"><Item name="off" value="0"/><Item name="on" value="1" description="running"/></EnumerationType>
    <ClockType name="Tick" intervalVariability="constant" intervalDecimal="0.1"/>
  </TypeDefinitions>
  <LogCategories><Category name="logEvents" description="events"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="1e-3"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float32 name="f32" valueReference="1" causality="input" start="1.5" declaredType="Small"><Annotations><Annotation type="y"/></Annotations></Float32>
    <Float64 name="v" valueReference="2" causality="output" declaredType="Speed" initial="calculated"><Alias name="speed" displayUnit="km/h"/></Float64>
    <Float64 name="der(v)" valueReference="3" derivative="2"/>
    <Int8 name="i8" valueReference="4" causality="input" start="-128"/>
    <UInt8 name="u8" valueReference="5" causality="input" start="255"/>
    <Int16 name="i16" valueReference="6" causality="input" start="-3" declaredType="Count"/>
    <UInt16 name="u16" valueReference="7" causality="input" start="65535"/>
    <Int32 name="i32" valueReference="8" causality="input" start="-2147483648"/>
    <UInt32 name="u32" valueReference="9" causality="input" start="4294967295"/>
    <Int64 name="i64" valueReference="10" causality="input" start="-9223372036854775808"/>
    <UInt64 name="u64" valueReference="11" causality="input" start="18446744073709551615" declaredType="Big"/>
    <Boolean name="b" valueReference="12" causality="input" start="true"/>
    <String name="s" valueReference="13" causality="parameter" variability="fixed"><Start value="a &lt;b&gt;"/></String>
    <Binary name="bin" valueReference="14" causality="parameter" variability="fixed" maxSize="4"><Start value="0fa1"/></Binary>
    <Enumeration name="mode" valueReference="15" causality="parameter" variability="tunable" declaredType="Mode" start="1"/>
    <Clock name="tick" valueReference="16" causality="input" declaredType="Tick" intervalVariability="constant"/>
    <UInt64 name="n" valueReference="17" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="A" valueReference="18" causality="parameter" variability="tunable" start="1 0 0 0 1 0 0 0 1"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Float64 name="x" valueReference="19" causality="output" variability="discrete" clocks="16" initial="approx" start="0 0 0"><Dimension valueReference="17"/></Float64>
    <Boolean name="flags" valueReference="20" causality="input" start="1 0"><Dimension start="2"/></Boolean>
    <String name="names" valueReference="21" causality="parameter" variability="fixed"><Dimension start="2"/><Start value="a"/><Start value="b"/></String>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies="1 4" dependenciesKind="dependent constant"/>
    <Output valueReference="19" dependencies=""/>
    <ContinuousStateDerivative valueReference="3"/>
    <ClockedState valueReference="19"/>
    <InitialUnknown valueReference="2"/>
    <EventIndicator valueReference="2"/>
  </ModelStructure>
  <Annotations><Annotation type="z"><Anything/></Annotation></Annotations>
</fmiModelDescription>"#;

#[test]
fn a_third_party_description_is_read_whole() {
    let md = ModelDescription::read(THIRD_PARTY).unwrap();
    assert_eq!(md.instantiation_token, "{1234}");
    assert_eq!(md.description.as_deref(), Some("all & more"));
    let cs = md.co_simulation.as_ref().unwrap();
    assert!(cs.has_event_mode && cs.can_get_and_set_fmu_state);
    assert_eq!(cs.fixed_internal_step_size, Some(0.001));
    assert_eq!(cs.recommended_intermediate_input_smoothness, -1);
    assert!(
        md.model_exchange
            .as_ref()
            .unwrap()
            .needs_completed_integrator_step
    );
    assert_eq!(
        md.scheduled_execution.as_ref().unwrap().model_identifier,
        "Everything"
    );
    let unit = &md.unit_definitions.as_ref().unwrap().units[0];
    assert_eq!(unit.display_units[1].inverse, Some(true));
    let types = &md.type_definitions.as_ref().unwrap().types;
    assert_eq!(types.len(), 9);
    assert_eq!(types[0].unit(), Some("m/s"));
    assert!(matches!(&types[3], TypeDefinition::UInt64Type(t) if t.max == Some(u64::MAX)));
    assert!(matches!(&types[7], TypeDefinition::EnumerationType(t) if t.items[1].name == "on"));
    assert!(
        matches!(&types[8], TypeDefinition::ClockType(t) if t.interval_variability == Some(IntervalVariability::Constant))
    );

    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), 22);
    let kinds: Vec<&str> = vars.iter().map(|v| v.variable_type().as_str()).collect();
    for t in [
        "Float32",
        "Float64",
        "Int8",
        "UInt8",
        "Int16",
        "UInt16",
        "Int32",
        "UInt32",
        "Int64",
        "UInt64",
        "Boolean",
        "String",
        "Binary",
        "Enumeration",
        "Clock",
    ] {
        assert!(kinds.contains(&t), "{t} missing");
    }
    assert_eq!(vars[0].causality(), Causality::Independent);
    assert_eq!(vars[1].start(), Start::Float(vec![1.5]));
    assert_eq!(vars[2].aliases()[0].name, "speed");
    assert_eq!(vars[3].derivative(), Some(2));
    assert_eq!(vars[3].causality(), Causality::Local);
    assert_eq!(vars[3].variability(), Variability::Continuous);
    assert_eq!(vars[4].start(), Start::Int(vec![-128]));
    assert_eq!(vars[10].start(), Start::Int(vec![i64::MIN]));
    assert_eq!(vars[11].start(), Start::UInt(vec![u64::MAX]));
    assert_eq!(
        vars[6].bounds(),
        (None, None),
        "bounds on the type, not the variable"
    );
    assert_eq!(vars[12].start(), Start::Boolean(vec![true]));
    assert_eq!(vars[12].variability(), Variability::Discrete);
    assert_eq!(vars[13].start(), Start::Text(vec!["a <b>".into()]));
    assert_eq!(vars[14].start(), Start::Text(vec!["0fa1".into()]));
    assert_eq!(vars[15].start(), Start::Int(vec![1]));
    assert_eq!(vars[16].start(), Start::None);
    assert_eq!(vars[17].causality(), Causality::StructuralParameter);
    assert_eq!(vars[18].dimensions().len(), 2);
    assert_eq!(vars[18].dimensions()[0].start, Some(3));
    assert!(matches!(&vars[18].start(), Start::Float(a) if a.len() == 9));
    assert_eq!(vars[19].dimensions()[0].value_reference, Some(17));
    assert!(matches!(&vars[19], Variable::Float64(v) if v.clocks == Some(vec![16])));
    assert_eq!(vars[20].start(), Start::Boolean(vec![true, false]));
    assert_eq!(vars[21].start(), Start::Text(vec!["a".into(), "b".into()]));

    let ms = &md.model_structure;
    assert_eq!(ms.outputs[0].dependencies, Some(vec![1, 4]));
    assert_eq!(ms.outputs[1].dependencies, Some(vec![]));
    assert_eq!(ms.continuous_state_derivatives[0].dependencies, None);
    assert_eq!(ms.clocked_states.len(), 1);
    assert_eq!(ms.initial_unknowns.len(), 1);
    assert_eq!(ms.event_indicators.len(), 1);
    assert_eq!(md.default_experiment.unwrap().step_size, Some(1e-3));
}

#[test]
fn what_is_written_reads_back_equal() {
    let md = ModelDescription::read(THIRD_PARTY).unwrap();
    let text = md.write().unwrap();
    assert!(text.contains(r#"<Float32 name="f32" valueReference="1" causality="input" declaredType="Small" start="1.5"/>"#), "{text}");
    assert!(
        text.contains(r#"start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0">"#),
        "{text}"
    );
    assert!(text.contains(r#"<Start value="a &lt;b&gt;"/>"#), "{text}");
    // String arrays: Dimension before Start, as the XSD's sequence orders them.
    let names = &text[text.find(r#"name="names""#).unwrap()..];
    assert!(names.find("<Dimension").unwrap() < names.find("<Start").unwrap());
    assert!(!text.contains("Annotation"));
    assert_eq!(ModelDescription::read(&text).unwrap(), md);
}

#[test]
fn ours_is_built_from_the_types_and_written() {
    let md = ModelDescription {
        fmi_version: "3.0".into(),
        model_name: "M".into(),
        instantiation_token: "{t}".into(),
        co_simulation: Some(CoSimulation {
            model_identifier: "M".into(),
            can_handle_variable_communication_step_size: true,
            ..CoSimulation::default()
        }),
        model_variables: ModelVariables {
            variables: vec![
                Variable::Float64(Float {
                    name: "time".into(),
                    causality: Some(Causality::Independent),
                    variability: Some(Variability::Continuous),
                    ..Float::default()
                }),
                Variable::Int32(Int {
                    name: "k".into(),
                    value_reference: 1,
                    causality: Some(Causality::Output),
                    start: vec![2],
                    ..Int::default()
                }),
            ],
        },
        model_structure: ModelStructure {
            outputs: vec![Unknown {
                value_reference: 1,
                dependencies: Some(vec![]),
                ..Unknown::default()
            }],
            ..ModelStructure::default()
        },
        ..ModelDescription::default()
    };
    let text = md.write().unwrap();
    let expected = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="false" canSerializeFMUState="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" recommendedIntermediateInputSmoothness="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Int32 name="k" valueReference="1" causality="output" start="2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
"#;
    assert_eq!(text, expected);
    let flags = md.co_simulation.as_ref().unwrap().flags();
    assert!(
        !flags.iter().any(|(n, _)| *n == "fixedInternalStepSize"),
        "absent: not listed"
    );
}

#[test]
fn bad_input_is_named_by_its_place() {
    let bad = THIRD_PARTY.replace(r#"start="-128""#, r#"start="-129""#);
    let e = ModelDescription::read(&bad).unwrap_err();
    assert!(e.path.starts_with("ModelVariables/Int8[5]/@start"), "{e}");
    let bad = THIRD_PARTY.replace(
        r#"<Dimension start="2"/><Start"#,
        r#"<Dimension start="two"/><Start"#,
    );
    let e = ModelDescription::read(&bad).unwrap_err();
    assert_eq!(
        e.path, "ModelVariables/String[22]/Dimension[1]/@start",
        "{e}"
    );
    let bad = THIRD_PARTY.replace(r#"instantiationToken="{1234}" "#, "");
    let e = ModelDescription::read(&bad).unwrap_err();
    assert_eq!(e.to_string(), "missing field `@instantiationToken`");
    let bad = THIRD_PARTY
        .replace("<Int8 ", "<Int7 ")
        .replace("</Int8>", "</Int7>");
    assert!(
        ModelDescription::read(&bad).is_err(),
        "an unknown variable element"
    );
}
