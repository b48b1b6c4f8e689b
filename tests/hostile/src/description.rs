//! What the suite needs from a `modelDescription.xml`: identifiers, the
//! default step, capability flags and each variable's reference, type and
//! causality. A plain attribute scan: the files are the layer's own output.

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
    /// The FMU declares `<ModelExchange>` too.
    pub model_exchange: bool,
    pub variables: Vec<Var>,
}

/// The value of `key="..."` in `tag` (the text of one start tag).
fn attr(tag: &str, key: &str) -> Option<String> {
    let pat = format!(" {key}=\"");
    let at = tag.find(&pat)? + pat.len();
    let end = tag[at..].find('"')?;
    Some(
        tag[at..at + end]
            .replace("&quot;", "\"")
            .replace("&apos;", "'")
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&amp;", "&"),
    )
}

/// The first start tag `<name ...>` of the text.
fn first_tag<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    let at = xml.find(&format!("<{name} "))?;
    let end = xml[at..].find('>').map_or(xml.len(), |e| at + e);
    Some(&xml[at..end])
}

impl Description {
    pub fn parse(xml: &str) -> Result<Self, String> {
        let need = |tag: Option<&str>, key: &str| -> Result<String, String> {
            tag.and_then(|t| attr(t, key))
                .ok_or_else(|| format!("modelDescription.xml has no {key}"))
        };
        let root = first_tag(xml, "fmiModelDescription");
        let cs = first_tag(xml, "CoSimulation");
        let experiment = first_tag(xml, "DefaultExperiment");
        let mut variables = Vec::new();
        for (at, _) in xml.match_indices("<ScalarVariable ") {
            let body_end = xml[at..]
                .find("</ScalarVariable>")
                .ok_or("unterminated ScalarVariable")?;
            let body = &xml[at..at + body_end];
            let head = &body[..body.find('>').ok_or("bad ScalarVariable")?];
            let inner = &body[head.len() + 1..];
            let lt = inner.find('<').ok_or("ScalarVariable without a type")?;
            let kind_tag = &inner[lt + 1..];
            let kind: String = kind_tag
                .chars()
                .take_while(|c| c.is_ascii_alphabetic())
                .collect();
            let type_tag = &kind_tag[..kind_tag.find('>').unwrap_or(kind_tag.len())];
            let type_tag = format!(" {type_tag}");
            let number = |k: &str| attr(&type_tag, k).and_then(|x| x.parse::<f64>().ok());
            variables.push(Var {
                name: attr(head, "name").ok_or("variable without a name")?,
                vr: attr(head, "valueReference")
                    .and_then(|x| x.parse().ok())
                    .ok_or("variable without a valueReference")?,
                kind,
                causality: attr(head, "causality").unwrap_or_else(|| "local".into()),
                variability: attr(head, "variability").unwrap_or_else(|| "continuous".into()),
                start: attr(&type_tag, "start"),
                min: number("min"),
                max: number("max"),
                derivative: number("derivative").map(|x| x as usize),
            });
        }
        Ok(Description {
            model_identifier: need(cs, "modelIdentifier")?,
            guid: need(root, "guid")?,
            step_size: need(experiment, "stepSize")?
                .parse()
                .map_err(|_| "stepSize is not a number")?,
            provides_directional_derivative: need(cs, "providesDirectionalDerivative")? == "true",
            model_exchange: first_tag(xml, "ModelExchange").is_some(),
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
