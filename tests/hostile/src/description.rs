//! What the suite needs from a `modelDescription.xml`, FMI 2.0 or 3.0: identifiers, the default
//! step, capability flags and each variable's reference, type and causality. The files are read
//! into the schema crates' document types (the ones the FMUs' files are written from and the
//! master reads), then cut down to these few fields, so the suite has no XML reader of its own.
//! [`open`] unzips an archive's description and binary for either version.

use std::io::Read;
use std::path::Path;

/// A variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    /// The type element: FMI 2.0 `Real`, `Integer`, `Boolean`, `String`, `Enumeration`;
    /// FMI 3.0 `Float64`, `Int32`, `Enumeration`, `Boolean`, `String`, ….
    pub kind: String,
    pub causality: String,
    pub variability: String,
    /// The start value as text (`true`/`false` for a Boolean), the first element's of an array.
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For a state derivative: FMI 2.0 the 1-based index of its state in ModelVariables,
    /// FMI 3.0 its state's value reference.
    pub derivative: Option<u32>,
}

#[derive(Clone, Debug)]
pub struct Description {
    pub model_identifier: String,
    /// FMI 2.0's `guid`, FMI 3.0's `instantiationToken`: what instantiation is passed.
    pub token: String,
    pub step_size: f64,
    pub provides_directional_derivatives: bool,
    /// The FMU declares `<ModelExchange>` too.
    pub model_exchange: bool,
    /// How many event indicators a Model Exchange instance has: FMI 2.0's
    /// `numberOfEventIndicators`, FMI 3.0's `<EventIndicator>` elements.
    pub event_indicators: usize,
    /// FMI 2.0: in document order (what `derivative` counts in); FMI 3.0: by value reference.
    pub variables: Vec<Var>,
}

/// The FMI version of an archive: which description and which binary directory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

impl Version {
    /// The folder name the binary's copy is written under (see `fmi::dlopen_bytes`).
    pub fn tag(self) -> &'static str {
        match self {
            Version::Fmi2 => "fmi2",
            Version::Fmi3 => "fmi3",
        }
    }

    fn platform(self) -> &'static str {
        match self {
            Version::Fmi2 => "linux64",
            Version::Fmi3 => "x86_64-linux",
        }
    }
}

fn text<T: ToString>(x: Option<T>) -> Option<String> {
    x.map(|x| x.to_string())
}

impl Description {
    /// An FMI 2.0 description, read with `fmi2-schema`.
    pub fn from_fmi2(xml: &str) -> Result<Self, String> {
        use fmi2_schema::description::VariableKind as K;
        let md = fmi2_schema::ModelDescription::read(xml).map_err(|e| e.to_string())?;
        let cs = md.co_simulation.as_ref().ok_or("no CoSimulation")?;
        let variables = md.model_variables.variables.iter().map(|v| {
            let (start, min, max, derivative) = match &v.kind {
                K::Real(r) => (text(r.start), r.min, r.max, r.derivative),
                K::Integer(i) => (
                    text(i.start),
                    i.min.map(f64::from),
                    i.max.map(f64::from),
                    None,
                ),
                K::Enumeration(e) => (
                    text(e.start),
                    e.min.map(f64::from),
                    e.max.map(f64::from),
                    None,
                ),
                K::Boolean(b) => (text(b.start), None, None, None),
                K::String(s) => (s.start.clone(), None, None, None),
            };
            Var {
                name: v.name.clone(),
                vr: v.value_reference,
                kind: v.kind.variable_type().as_str().into(),
                causality: v.causality().as_str().into(),
                variability: v.variability().as_str().into(),
                start,
                min,
                max,
                derivative,
            }
        });
        Ok(Description {
            model_identifier: cs.model_identifier.clone(),
            token: md.guid.clone(),
            step_size: step_size(md.default_experiment)?,
            provides_directional_derivatives: cs.provides_directional_derivative,
            model_exchange: md.model_exchange.is_some(),
            event_indicators: md.number_of_event_indicators.unwrap_or(0) as usize,
            variables: variables.collect(),
        })
    }

    /// An FMI 3.0 description, read with `fmi3-schema`.
    pub fn from_fmi3(xml: &str) -> Result<Self, String> {
        use fmi3_schema::Start;
        let md = fmi3_schema::ModelDescription::read(xml).map_err(|e| e.to_string())?;
        let cs = md.co_simulation.as_ref().ok_or("no CoSimulation")?;
        let variables = md.model_variables.variables.iter().map(|v| {
            let start = match v.start() {
                Start::Float(x) => text(x.first()),
                Start::Int(x) => text(x.first()),
                Start::UInt(x) => text(x.first()),
                Start::Boolean(x) => text(x.first()),
                Start::Text(x) => x.first().cloned(),
                Start::None => None,
            };
            let (min, max) = v.bounds();
            Var {
                name: v.name().into(),
                vr: v.value_reference(),
                kind: v.variable_type().as_str().into(),
                causality: v.causality().as_str().into(),
                variability: v.variability().as_str().into(),
                start,
                min,
                max,
                derivative: v.derivative(),
            }
        });
        let mut variables: Vec<Var> = variables.collect();
        variables.sort_by_key(|v| v.vr);
        Ok(Description {
            model_identifier: cs.model_identifier.clone(),
            token: md.instantiation_token.clone(),
            step_size: step_size(md.default_experiment)?,
            provides_directional_derivatives: cs.provides_directional_derivatives,
            model_exchange: md.model_exchange.is_some(),
            event_indicators: md.model_structure.event_indicators.len(),
            variables,
        })
    }

    /// How many continuous states a Model Exchange instance has: one per state derivative.
    pub fn continuous_states(&self) -> usize {
        self.variables
            .iter()
            .filter(|v| v.derivative.is_some())
            .count()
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

    /// The first variable of type `kind` that may be set in the state where `tunable_only`
    /// says whether only tunable parameters are (after a step): an input, or a parameter. Its
    /// start value as a number (0 when it has none).
    pub fn settable(&self, kind: &str, tunable_only: bool) -> Option<(u32, f64)> {
        self.variables
            .iter()
            .filter(|v| v.kind == kind)
            .find(|v| {
                v.causality == "input"
                    || (v.causality == "parameter" && (!tunable_only || v.variability == "tunable"))
            })
            .map(|v| {
                let x = match v.start.as_deref().unwrap_or("0") {
                    "true" => 1.0,
                    "false" => 0.0,
                    s => s.parse().unwrap_or(0.0),
                };
                (v.vr, x)
            })
    }
}

fn step_size(
    experiment: Option<fmi2_schema::description::DefaultExperiment>,
) -> Result<f64, String> {
    experiment
        .and_then(|e| e.step_size)
        .ok_or_else(|| "modelDescription.xml has no stepSize".to_string())
}

/// Unzip `path`'s description and its binary for this platform (of `version`), and `dlopen`
/// the binary: what [`crate::fmi::load`] then resolves the version's functions from.
pub fn open(path: &Path, version: Version) -> Result<(Description, *mut std::ffi::c_void), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let file = std::fs::File::open(path).map_err(|e| err(&e))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| err(&e))?;
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .map_err(|e| err(&e))?
        .read_to_string(&mut xml)
        .map_err(|e| err(&e))?;
    let description = match version {
        Version::Fmi2 => Description::from_fmi2(&xml),
        Version::Fmi3 => Description::from_fmi3(&xml),
    }
    .map_err(|e| err(&e))?;
    let so = format!(
        "binaries/{}/{}.so",
        version.platform(),
        description.model_identifier
    );
    let mut bytes = Vec::new();
    zip.by_name(&so)
        .map_err(|e| err(&format!("{so}: {e}")))?
        .read_to_end(&mut bytes)
        .map_err(|e| err(&e))?;
    let handle = crate::fmi::dlopen_bytes(&description.model_identifier, version.tag(), &bytes)
        .map_err(|e| err(&e))?;
    Ok((description, handle))
}
