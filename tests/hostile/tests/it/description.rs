//! The suite's own model-description reader.

use auv_hostile::description::*;

#[test]
fn reads_the_attributes_the_suite_uses() {
    let xml = r#"<fmiModelDescription fmiVersion="2.0" guid="{g}">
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
</fmiModelDescription>"#;
    let d = Description::parse(xml).unwrap();
    assert_eq!((d.model_identifier.as_str(), d.guid.as_str()), ("M", "{g}"));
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
