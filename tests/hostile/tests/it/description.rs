//! What the suite reads from a model description (through the schema crates).

use auv_hostile::description::*;

#[test]
fn reads_the_attributes_the_suite_uses() {
    let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="M" providesDirectionalDerivative="false"/>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.05"/>
  <ModelVariables>
<ScalarVariable name="a&amp;b" valueReference="3" causality="input" variability="continuous">
  <Real unit="m" start="1.5" min="0.0"/>
</ScalarVariable>
<ScalarVariable name="k" valueReference="4" causality="parameter" variability="fixed" initial="exact">
  <Integer start="2" min="1" max="2"/>
</ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;
    let d = Description::from_fmi2(xml).unwrap();
    assert_eq!(
        (d.model_identifier.as_str(), d.token.as_str()),
        ("M", "{g}")
    );
    assert_eq!(d.step_size, 0.05);
    let a = d.var("a&b").unwrap();
    assert_eq!(
        (a.vr, a.kind.as_str(), a.min, a.max),
        (3, "Real", Some(0.0), None)
    );
    assert_eq!(a.start.as_deref(), Some("1.5"));
    let k = d.var("k").unwrap();
    assert_eq!((k.kind.as_str(), k.max), ("Integer", Some(2.0)));
    assert_eq!(d.vr_end(), 5);
}

#[test]
fn an_fmi3_description_gives_the_token_the_elements_and_vr_order() {
    let xml = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M" providesDirectionalDerivatives="true"/>
  <DefaultExperiment stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <String name="s" valueReference="7" causality="parameter" variability="fixed"><Start value="x&lt;y"/></String>
    <Boolean name="b" valueReference="5" causality="input" variability="discrete" start="true"/>
    <Float64 name="x" valueReference="2" causality="output" initial="calculated"/>
    <Float64 name="dx" valueReference="3" derivative="2"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="2"/></ModelStructure>
</fmiModelDescription>"#;
    let d = Description::from_fmi3(xml).unwrap();
    assert_eq!(
        (d.model_identifier.as_str(), d.token.as_str()),
        ("M", "{t}")
    );
    assert!(d.provides_directional_derivatives);
    let vrs: Vec<u32> = d.variables.iter().map(|v| v.vr).collect();
    assert_eq!(vrs, [0, 2, 3, 5, 7]);
    assert_eq!(d.var("s").unwrap().start.as_deref(), Some("x<y"));
    assert_eq!(d.var("b").unwrap().start.as_deref(), Some("true"));
    assert_eq!(d.var("dx").unwrap().derivative, Some(2));
    assert_eq!(d.var("x").unwrap().kind, "Float64");
    assert_eq!(d.settable("Boolean", true), Some((5, 1.0)));
}
