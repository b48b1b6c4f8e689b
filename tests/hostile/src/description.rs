//! What the suite needs from a `modelDescription.xml`: identifiers, the
//! default step, capability flags and each variable's reference, type and
//! causality, read with the FMI 2.0 document type the layer writes them from.

/// A scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    /// `Real`, `Integer`, `Boolean` or `String`.
    pub kind: String,
    pub causality: String,
    pub variability: String,
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For a state derivative: the 1-based index of its state.
    pub derivative: Option<usize>,
}

#[derive(Clone, Debug)]
pub struct Description {
    pub model_identifier: String,
    pub guid: String,
    pub step_size: f64,
    pub provides_directional_derivative: bool,
    pub variables: Vec<Var>,
}

impl Description {
    /// The suite's view of a `modelDescription.xml`, read through the FMI 2.0 document type.
    pub fn parse(xml: &str) -> Result<Self, String> {
        use fmi2_schema::description::VariableKind;
        use fmi2_schema::xml::XsValue;
        let md = fmi2_schema::ModelDescription::read(xml).map_err(|e| e.to_string())?;
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or("modelDescription.xml has no CoSimulation")?;
        let step_size = md
            .default_experiment
            .and_then(|e| e.step_size)
            .ok_or("modelDescription.xml has no stepSize")?;
        let variables = md
            .model_variables
            .variables
            .iter()
            .map(|v| {
                let integer = |x: Option<i32>| x.map(f64::from);
                let (start, min, max, derivative) = match &v.kind {
                    VariableKind::Real(r) => (
                        r.start.map(|x| x.xs()),
                        r.min,
                        r.max,
                        r.derivative.map(|d| d as usize),
                    ),
                    VariableKind::Integer(k) => (
                        k.start.map(|x| x.xs()),
                        integer(k.min),
                        integer(k.max),
                        None,
                    ),
                    VariableKind::Enumeration(k) => (
                        k.start.map(|x| x.xs()),
                        integer(k.min),
                        integer(k.max),
                        None,
                    ),
                    VariableKind::Boolean(b) => (b.start.map(|x| x.xs()), None, None, None),
                    VariableKind::String(t) => (t.start.clone(), None, None, None),
                };
                Var {
                    name: v.name.clone(),
                    vr: v.value_reference,
                    kind: v.kind.variable_type().as_str().to_string(),
                    causality: v.causality().as_str().to_string(),
                    variability: v.variability().as_str().to_string(),
                    start,
                    min,
                    max,
                    derivative,
                }
            })
            .collect();
        Ok(Description {
            model_identifier: cs.model_identifier.clone(),
            guid: md.guid.clone(),
            step_size,
            provides_directional_derivative: cs.provides_directional_derivative,
            variables,
        })
    }

    pub fn var(&self, name: &str) -> Option<&Var> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Variables of type `kind` and causality `causality`.
    pub fn of<'a>(
        &'a self,
        kind: &'a str,
        causality: &'a str,
    ) -> impl Iterator<Item = &'a Var> + 'a {
        self.variables
            .iter()
            .filter(move |v| v.kind == kind && v.causality == causality)
    }

    /// The largest value reference plus one.
    pub fn vr_end(&self) -> u32 {
        self.variables.iter().map(|v| v.vr + 1).max().unwrap_or(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
