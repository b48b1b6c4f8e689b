//! Compatibility information, as the FMI project asks each exporter to publish it: per FMU a
//! folder with `<Model>.fmu`, its reference result `<Model>_ref.csv` over the default
//! experiment, the inputs that drive it `<Model>_in.csv`, the options `<Model>_ref.opt` and a
//! `ReadMe.txt`. The same reference goes into every archive `package` writes, under
//! `extra/org.fmi-standard.fmi-ls-ref/` with its `fmi-ls-manifest.xml` (the layered standard
//! FMI-LS-REF), so the result travels with the FMU.
//!
//! The reference is the master's own run of the FMU alone: [`KEY_VARIABLES`] says which outputs
//! (at most 10) and which input steps each model gets; a model without an entry gets its first
//! ten outputs and its inputs at their start values. [`ARCHIVES`] lists the kinds of archive
//! the package covers (FMI 2.0 and 3.0, co-simulation and Model Exchange): one folder per
//! archive and kind, named so that the version and the interface show.
//!
//! Which importers reproduced each reference is read from `docs/compatibility.md`, the page the
//! CI run that re-runs every reference in fmpy, libcosim and Ecos writes.

use crate::importer::Fmu;
use crate::master::{Master, Row, Sink};
use crate::model_description::{Causality, ModelDescription, VarType};
use crate::scenario::Scenario;
use anyhow::{bail, Context, Result};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The layered standard's name and the directory it owns in an archive.
pub const LS_NAME: &str = "org.fmi-standard.fmi-ls-ref";
/// The manifest's `fmi-ls:fmi-ls-version`.
pub const LS_VERSION: &str = "1.0.0-alpha.1";
/// The largest `_ref.csv` the compatibility rules accept.
pub const MAX_CSV_BYTES: usize = 1 << 20;
/// The relative tolerance written to `_ref.opt` when the default experiment names none.
pub const DEFAULT_REL_TOL: f64 = 1e-6;

/// One input step of a reference run: from `time` on, `variable` holds `value`.
#[derive(Debug, Clone, Copy)]
pub struct InputStep {
    pub time: f64,
    pub variable: &'static str,
    pub value: f64,
}

const fn step(time: f64, variable: &'static str, value: f64) -> InputStep {
    InputStep {
        time,
        variable,
        value,
    }
}

/// What a model's reference records and what drives it.
pub struct KeyVariables {
    pub model: &'static str,
    /// The recorded outputs, in this order (at most 10).
    pub outputs: &'static [&'static str],
    /// The input steps, in time order.
    pub inputs: &'static [InputStep],
}

/// The project's models. Outputs without direct feed-through, so that every importer records
/// the same value at an input step whatever its convention for the instant of a change.
pub const KEY_VARIABLES: &[KeyVariables] = &[
    KeyVariables {
        model: "AuvPlant",
        outputs: &[
            "u", "w", "q", "z", "theta", "psi", "delta_s", "delta_r", "n", "U",
        ],
        inputs: &[
            step(2.0, "delta_s_cmd", 0.0872665),
            step(8.0, "delta_r_cmd", 0.1),
        ],
    },
    KeyVariables {
        model: "HeadingAutopilot",
        outputs: &["delta_r_cmd", "v_hat", "r_hat", "psi_hat"],
        inputs: &[step(1.0, "psi_ref", 0.5), step(6.0, "heading_meas", 0.2)],
    },
    KeyVariables {
        model: "LqgAutopilot",
        outputs: &[
            "delta_s_cmd",
            "delta_bp_cmd",
            "q_hat",
            "theta_hat",
            "z_hat",
            "disturbance_hat",
        ],
        inputs: &[step(1.0, "z_ref", 5.0), step(6.0, "depth_meas", 1.0)],
    },
    KeyVariables {
        model: "ModelFollowingAutopilot",
        outputs: &[
            "delta_s_cmd",
            "w_model",
            "q_model",
            "z_model",
            "theta_model",
            "maneuver_phase",
        ],
        inputs: &[step(20.0, "z", 2.0)],
    },
    KeyVariables {
        model: "OceanCurrent",
        outputs: &[
            "current_speed",
            "current_direction",
            "current_w",
            "speed_perturbation",
            "direction_perturbation",
            "tide",
        ],
        // The profile is read at the vehicle's depth: a dive moves the reading.
        inputs: &[step(100.0, "z", 20.0), step(300.0, "z", 50.0)],
    },
    KeyVariables {
        model: "PidAutopilot",
        outputs: &[
            "delta_s_cmd",
            "delta_r_cmd",
            "theta_ref",
            "pitch_integral",
            "heading_integral",
        ],
        inputs: &[
            step(1.0, "z_ref", 10.0),
            step(4.0, "psi_ref", 0.5),
            step(10.0, "z", 2.0),
        ],
    },
    KeyVariables {
        model: "StateSpace",
        outputs: &["x[1]", "x[2]", "x[3]"],
        inputs: &[step(1.0, "u[1]", 1.0)],
    },
    KeyVariables {
        model: "ZigzagPilot",
        outputs: &["command", "angle_change", "executes"],
        // The angle passes the check angle (20 deg) one way after the execute (10 s), then the
        // other: the deflection is given, then reversed twice.
        inputs: &[step(20.0, "angle", 0.4), step(35.0, "angle", -0.4)],
    },
];

/// The FMI interface type a folder exercises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    /// The element of `modelDescription.xml` that declares it.
    pub fn element(self) -> &'static str {
        match self {
            Interface::CoSimulation => "CoSimulation",
            Interface::ModelExchange => "ModelExchange",
        }
    }
}

/// A kind of archive the package covers: where `package` writes it, which of its interfaces
/// the folder is about and how the folder is named (`<Model><suffix>`).
pub struct ArchiveKind {
    pub what: &'static str,
    /// The directory below `target/fmu` (empty: `target/fmu` itself).
    pub dir: &'static str,
    pub interface: Interface,
    pub suffix: &'static str,
    /// The `RelTol` of `_ref.opt` when the importer integrates (Model Exchange): tight enough
    /// that its solver's error stays well below the reference's own; `None`: the default
    /// experiment's tolerance.
    pub solver_rel_tol: Option<f64>,
    /// How closely an importer's run matched the reference for `ReadMe.txt` to list it (the
    /// rule `tests/python/compat_importers.py` applies).
    pub agreement: &'static str,
}

/// The agreement of a co-simulation run, whose importer only exchanges values.
const SAME_STEPS: &str = "relative difference at most 1e-6 at every row";
/// The agreement of a Model Exchange run: its solver and the FMU's own integration differ by
/// their truncation errors.
const SOLVER: &str = "difference at most 1e-5 of the column's peak at every row";

/// The archives the compatibility package covers. A Model Exchange kind covers the archives
/// that declare `<ModelExchange>`; its reference is the co-simulation run of the same archive
/// (the same equations, which the FMU integrates itself in co-simulation), since the master
/// imports co-simulation only.
pub const ARCHIVES: &[ArchiveKind] = &[
    ArchiveKind {
        what: "FMI 2.0 co-simulation",
        dir: "",
        interface: Interface::CoSimulation,
        suffix: "",
        solver_rel_tol: None,
        agreement: SAME_STEPS,
    },
    ArchiveKind {
        what: "FMI 3.0 co-simulation",
        dir: "fmi3",
        interface: Interface::CoSimulation,
        suffix: "_fmi3",
        solver_rel_tol: None,
        agreement: SAME_STEPS,
    },
    ArchiveKind {
        what: "FMI 2.0 Model Exchange",
        dir: "",
        interface: Interface::ModelExchange,
        suffix: "_me",
        solver_rel_tol: Some(1e-8),
        agreement: SOLVER,
    },
    ArchiveKind {
        what: "FMI 3.0 Model Exchange",
        dir: "fmi3",
        interface: Interface::ModelExchange,
        suffix: "_fmi3_me",
        solver_rel_tol: Some(1e-8),
        agreement: SOLVER,
    },
];

/// An interface element's capability flags: (XML attribute name, value).
type Flags = Vec<(&'static str, String)>;

/// The interface elements `xml` (a `modelDescription.xml` of FMI 2.0 or 3.0) declares, each
/// with its capability flags under their XML names in that version.
fn interfaces(xml: &str) -> Result<Vec<(Interface, Flags)>> {
    let version = fmi2_schema::xml::root_attribute(xml, "fmiVersion").unwrap_or_default();
    let (cs, me) = if version.starts_with("3.") {
        let doc = fmi3_schema::ModelDescription::read(xml).map_err(|e| anyhow::anyhow!("{e}"))?;
        (
            doc.co_simulation.map(|c| c.flags()),
            doc.model_exchange.map(|m| m.flags()),
        )
    } else {
        let doc = fmi2_schema::ModelDescription::read(xml).map_err(|e| anyhow::anyhow!("{e}"))?;
        (
            doc.co_simulation.map(|c| c.flags()),
            doc.model_exchange.map(|m| m.flags()),
        )
    };
    Ok([
        (Interface::CoSimulation, cs),
        (Interface::ModelExchange, me),
    ]
    .into_iter()
    .filter_map(|(i, f)| f.map(|f| (i, f)))
    .collect())
}

/// The `modelDescription.xml` of the archive at `archive`, read from the zip.
fn archive_description(archive: &Path) -> Result<String> {
    let file = std::fs::File::open(archive)
        .with_context(|| format!("cannot open {}", archive.display()))?;
    let mut z = zip::ZipArchive::new(file)
        .with_context(|| format!("{} is not a zip archive", archive.display()))?;
    let mut member = z
        .by_name("modelDescription.xml")
        .with_context(|| format!("{}: no modelDescription.xml", archive.display()))?;
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut member, &mut bytes)?;
    fmi2_schema::xml::decode(&bytes, "modelDescription.xml").map_err(|e| anyhow::anyhow!("{e}"))
}

/// Does the archive at `archive` declare `interface`?
pub fn offers(archive: &Path, interface: Interface) -> Result<bool> {
    let xml = archive_description(archive)?;
    let declared = interfaces(&xml).with_context(|| format!("{}", archive.display()))?;
    Ok(declared.iter().any(|(i, _)| *i == interface))
}

/// A table as the compatibility rules want a CSV: time first, names as in
/// modelDescription.xml.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// Comma-separated, the names in double quotes, numbers in their shortest round-trip form
    /// (booleans as 0 and 1).
    pub fn to_csv(&self) -> String {
        let mut s = String::new();
        let quoted: Vec<String> = self.header.iter().map(|h| format!("\"{h}\"")).collect();
        s.push_str(&quoted.join(","));
        s.push('\n');
        for row in &self.rows {
            for (i, x) in row.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                crate::csv::fmt_f64(*x, &mut s);
            }
            s.push('\n');
        }
        s
    }
}

/// The default experiment a reference runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub rel_tol: f64,
}

impl Experiment {
    fn of(md: &ModelDescription) -> Result<Self> {
        let de = md.default_experiment.unwrap_or_default();
        let start = de.start_time.unwrap_or(0.0);
        Ok(Self {
            start,
            stop: de.stop_time.unwrap_or(start + 1.0),
            step: de
                .step_size
                .context("the DefaultExperiment has no stepSize")?,
            rel_tol: de.tolerance.unwrap_or(DEFAULT_REL_TOL),
        })
    }

    /// `<Model>_ref.opt`.
    pub fn to_opt(&self) -> String {
        format!(
            "StartTime, {:?}\nStopTime, {:?}\nStepSize, {:?}\nRelTol, {:?}\n",
            self.start, self.stop, self.step, self.rel_tol
        )
    }
}

/// A model's reference: the experiment, the result and the inputs that drove it.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    pub model: String,
    pub experiment: Experiment,
    pub result: Table,
    /// `None` when no input changes (the inputs stay at their start values).
    pub inputs: Option<Table>,
}

impl Reference {
    /// `<Model>_ref.csv` and, with inputs, `<Model>_in.csv`: (file name, text).
    pub fn files(&self) -> Vec<(String, String)> {
        let mut files = vec![(format!("{}_ref.csv", self.model), self.result.to_csv())];
        if let Some(inputs) = &self.inputs {
            files.push((format!("{}_in.csv", self.model), inputs.to_csv()));
        }
        files
    }
}

/// What the reference of `md`'s model records and drives.
fn key_variables(md: &ModelDescription) -> (Vec<String>, Vec<InputStep>) {
    let id = &md.co_simulation.model_identifier;
    match KEY_VARIABLES.iter().find(|k| k.model == id.as_str()) {
        Some(k) => (
            k.outputs.iter().map(|s| s.to_string()).collect(),
            k.inputs.to_vec(),
        ),
        None => {
            let outputs = md
                .with_causality(Causality::Output)
                .filter(|&i| md.variables[i].var_type != VarType::String)
                .take(10)
                .map(|i| md.variables[i].name.clone())
                .collect();
            (outputs, Vec::new())
        }
    }
}

/// The rows a run hands out, the wanted columns only.
struct Collect {
    columns: Vec<usize>,
    rows: Vec<Vec<f64>>,
}

impl Sink for Collect {
    fn row(&mut self, row: &Row) -> Result<()> {
        let mut r = vec![row.time];
        r.extend(self.columns.iter().map(|&c| row.values[c]));
        self.rows.push(r);
        Ok(())
    }
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// A TOML basic string.
fn toml_string(s: &str) -> String {
    format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
}

/// Run the FMU at `archive` alone over its default experiment, driven by its input steps, and
/// return its reference.
pub fn reference(archive: &Path) -> Result<Reference> {
    let fmu = Fmu::load(archive)?;
    let md = &fmu.md;
    let model = md.co_simulation.model_identifier.clone();
    let experiment = Experiment::of(md).with_context(|| model.clone())?;
    let (outputs, inputs) = key_variables(md);
    if outputs.len() > 10 {
        bail!("{model}: {} key variables, at most 10", outputs.len());
    }
    let mut text = String::new();
    let e = experiment;
    let _ = writeln!(
        text,
        "start_time = {:?}\nstop_time = {:?}\nstep = {:?}\ntolerance = {:?}",
        e.start, e.stop, e.step, e.rel_tol
    );
    let _ = writeln!(
        text,
        "[instances.m]\nfmu = {}",
        toml_string(&archive.display().to_string())
    );
    let record: Vec<String> = outputs.iter().map(|o| toml_string(o)).collect();
    let _ = writeln!(text, "record = [{}]", record.join(", "));
    for s in &inputs {
        let _ = writeln!(
            text,
            "[[events]]\ntime = {:?}\nset = {}\nvalue = {:?}",
            s.time,
            toml_string(&format!("m.{}", s.variable)),
            s.value
        );
    }
    let sc = Scenario::parse(&archive.with_extension("toml"), text)
        .map_err(|e| anyhow::anyhow!("{model}: the reference run: {e}"))?;
    let no_project = |id: &str| -> Result<PathBuf> { bail!("no project FMU {id} here") };
    let mut master = Master::from_scenario(&sc, &no_project, None)?;
    let layout = master.layout().clone();
    let columns = outputs
        .iter()
        .map(|o| {
            layout
                .column(&format!("m.{o}"))
                .with_context(|| format!("{model} has no output {o}"))
        })
        .collect::<Result<Vec<_>>>()?;
    let mut collect = Collect {
        columns,
        rows: Vec::new(),
    };
    master
        .run(&mut [&mut collect], &mut |_| {})
        .map_err(|e| anyhow::anyhow!("{model}: the reference run: {e}"))?;
    let mut header = vec!["time".to_string()];
    header.extend(outputs);
    let result = Table {
        header,
        rows: collect.rows,
    };
    Ok(Reference {
        inputs: input_table(md, &inputs, &experiment)?,
        model,
        experiment,
        result,
    })
}

/// The input steps as a table: the start values at the start, two rows at each step (before
/// and after it), the last values at the stop time.
fn input_table(
    md: &ModelDescription,
    steps: &[InputStep],
    e: &Experiment,
) -> Result<Option<Table>> {
    if steps.is_empty() {
        return Ok(None);
    }
    let mut names: Vec<&str> = steps.iter().map(|s| s.variable).collect();
    names.sort_unstable();
    names.dedup();
    let mut now = Vec::new();
    for n in &names {
        let v = md
            .index_of(n)
            .map(|i| &md.variables[i])
            .with_context(|| format!("no input {n}"))?;
        let start = v.start.as_deref().unwrap_or("0");
        now.push(crate::importer::parse_start(start)?);
    }
    let row = |t: f64, now: &[f64]| {
        let mut r = vec![t];
        r.extend_from_slice(now);
        r
    };
    let mut rows = vec![row(e.start, &now)];
    for s in steps {
        rows.push(row(s.time, &now));
        let i = names.iter().position(|n| *n == s.variable).unwrap_or(0);
        now[i] = s.value;
        rows.push(row(s.time, &now));
    }
    rows.push(row(e.stop, &now));
    let mut header = vec!["time".to_string()];
    header.extend(names.iter().map(|n| n.to_string()));
    Ok(Some(Table { header, rows }))
}

/// The result's name inside an archive, as the Reference-FMUs name theirs.
fn out_csv(model: &str) -> String {
    format!("{model}_out.csv")
}

/// `extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml`, whose one `Related` names the
/// result (the form the Reference-FMUs' archives carry).
pub fn manifest(reference: &Reference) -> Result<String> {
    use quick_xml::events::{BytesDecl, BytesStart, Event};
    let mut w = quick_xml::Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let mut root = BytesStart::new("fmiReferences");
    root.push_attribute(("xmlns:fmi-ls", "http://fmi-standard.org/fmi-ls-manifest"));
    root.push_attribute(("fmi-ls:fmi-ls-name", LS_NAME));
    root.push_attribute(("fmi-ls:fmi-ls-version", LS_VERSION));
    w.write_event(Event::Start(root.borrow()))?;
    let source = out_csv(&reference.model);
    let mut r = BytesStart::new("Related");
    r.push_attribute(("type", "text/csv"));
    r.push_attribute(("source", source.as_str()));
    r.push_attribute(("role", "result"));
    r.push_attribute(("description", "Output of the default experiment"));
    w.write_event(Event::Empty(r))?;
    w.write_event(Event::End(root.to_end()))?;
    let mut xml = String::from_utf8(w.into_inner())?;
    xml.push('\n');
    Ok(xml)
}

/// Add the reference of the archive at `archive` to it, under `extra/<LS_NAME>/`: the result
/// as `<Model>_out.csv` (the `_ref.csv` of the compatibility package, byte for byte), the
/// inputs that drove it as `<Model>_in.csv`, and the manifest.
pub fn embed_reference(archive: &Path) -> Result<Reference> {
    let reference = reference(archive)?;
    embed(archive, &reference)?;
    Ok(reference)
}

/// Add `reference` to the archive at `archive`, as [`embed_reference`] does.
pub fn embed(archive: &Path, reference: &Reference) -> Result<()> {
    let manifest = manifest(reference)?;
    let file = std::fs::OpenOptions::new()
        .read(true)
        .write(true)
        .open(archive)?;
    let mut z = zip::ZipWriter::new_append(file)?;
    let opt = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    z.add_directory("extra/", opt)?;
    z.add_directory(format!("extra/{LS_NAME}/"), opt)?;
    let mut files = vec![(out_csv(&reference.model), reference.result.to_csv())];
    if let Some(inputs) = &reference.inputs {
        files.push((format!("{}_in.csv", reference.model), inputs.to_csv()));
    }
    files.push(("fmi-ls-manifest.xml".to_string(), manifest));
    for (name, text) in files {
        z.start_file(format!("extra/{LS_NAME}/{name}"), opt)?;
        z.write_all(text.as_bytes())?;
    }
    z.finish()?;
    Ok(())
}

/// The importers that reproduced `folder`'s reference, as `docs/compatibility.md` (the page the
/// CI run writes) lists them: "importer version" per line.
fn reproduced_by(page: &str, folder: &str) -> Vec<String> {
    page.lines()
        .filter_map(|l| {
            let cells: Vec<&str> = l
                .trim()
                .trim_matches('|')
                .split('|')
                .map(str::trim)
                .collect();
            match cells.as_slice() {
                [model, importer, version, result, ..]
                    if *model == format!("`{folder}`") && result.starts_with("reproduced") =>
                {
                    Some(format!("{importer} {version}"))
                }
                _ => None,
            }
        })
        .collect()
}

/// The features of `md` an importer must handle through `kind`'s interface, whose flags (as
/// the archive's description names them) are `flags`.
fn features(
    md: &ModelDescription,
    kind: &ArchiveKind,
    flags: &[(&'static str, String)],
    reference: &Reference,
) -> Vec<String> {
    let mut f = vec![format!(
        "{} ({} variables: {} inputs, {} outputs, {} parameters)",
        kind.what,
        md.variables.len(),
        md.with_causality(Causality::Input).count(),
        md.with_causality(Causality::Output).count(),
        md.with_causality(Causality::Parameter).count()
    )];
    let mut types: Vec<&str> = md.variables.iter().map(|v| v.var_type.as_str()).collect();
    types.sort_unstable();
    types.dedup();
    f.push(format!("variable types: {}", types.join(", ")));
    if kind.interface == Interface::ModelExchange {
        f.push(format!(
            "{} continuous states integrated by the importer (ModelStructure lists their derivatives)",
            md.derivatives.len()
        ));
    }
    for (flag, on) in flags {
        if on == "true" {
            f.push(flag.to_string());
        }
    }
    if reference.inputs.is_some() {
        f.push("inputs driven by step changes (_in.csv)".to_string());
    }
    f
}

/// `ReadMe.txt` of a folder.
fn readme(
    md: &ModelDescription,
    reference: &Reference,
    kind: &ArchiveKind,
    flags: &[(&'static str, String)],
    by: &[String],
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{} ({})", reference.model, kind.what);
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "{}",
        md.description.as_deref().unwrap_or("(no description)")
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "Exported by {}; validated by fmpy validate (no problems).",
        md.generation_tool.as_deref().unwrap_or("auv-cosim")
    );
    let _ = writeln!(s);
    let _ = writeln!(s, "FMI features it exercises:");
    for f in features(md, kind, flags, reference) {
        let _ = writeln!(s, "- {f}");
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "Reference: {}_ref.csv, the default experiment ({}_ref.opt) with the key variables {}.",
        reference.model,
        reference.model,
        reference.result.header[1..].join(", ")
    );
    if kind.interface == Interface::ModelExchange {
        let _ = writeln!(
            s,
            "It is the co-simulation run of the same archive, in which the FMU integrates \
             these equations itself; a Model Exchange importer's solver reproduces it within \
             the tolerance below."
        );
    }
    if let Some(inputs) = &reference.inputs {
        let _ = writeln!(
            s,
            "Inputs: {}_in.csv steps {}; every other input stays at its start value.",
            reference.model,
            inputs.header[1..].join(", ")
        );
    }
    let _ = writeln!(s);
    if by.is_empty() {
        let _ = writeln!(s, "Reproduced by: no importer run recorded yet.");
    } else {
        let _ = writeln!(s, "Reproduced by ({}): {}.", kind.agreement, by.join(", "));
    }
    s
}

/// Write the compatibility package into `dir` (refused unless missing or empty): one folder
/// per archive in `archives` (kind, path). `page` is the text of docs/compatibility.md (which
/// importers reproduced each reference). Returns the folders written.
pub fn write_package(
    dir: &Path,
    archives: &[(&ArchiveKind, PathBuf)],
    page: &str,
) -> Result<Vec<PathBuf>> {
    if dir.exists() {
        let mut entries = std::fs::read_dir(dir)
            .with_context(|| format!("{} exists and is not a readable directory", dir.display()))?;
        if entries.next().is_some() {
            bail!(
                "{} exists and is not empty: give a new or empty directory",
                dir.display()
            );
        }
    }
    let mut written = Vec::new();
    for (kind, archive) in archives {
        let fmu = Fmu::load(archive)?;
        let xml = archive_description(archive)?;
        let Some((_, flags)) = interfaces(&xml)
            .with_context(|| format!("{}", archive.display()))?
            .into_iter()
            .find(|(i, _)| *i == kind.interface)
        else {
            bail!(
                "{} declares no <{}>: it has no {} folder",
                archive.display(),
                kind.interface.element(),
                kind.what
            );
        };
        let reference = reference(archive)?;
        let folder_name = format!("{}{}", reference.model, kind.suffix);
        let folder = dir.join(&folder_name);
        std::fs::create_dir_all(&folder)
            .with_context(|| format!("cannot create {}", folder.display()))?;
        std::fs::copy(archive, folder.join(format!("{}.fmu", reference.model)))
            .with_context(|| format!("copying {}", archive.display()))?;
        let csv = reference.result.to_csv();
        if csv.len() > MAX_CSV_BYTES {
            bail!(
                "{}_ref.csv would be {} bytes, more than the {MAX_CSV_BYTES} the rules allow",
                reference.model,
                csv.len()
            );
        }
        let mut files = reference.files();
        let experiment = Experiment {
            rel_tol: kind.solver_rel_tol.unwrap_or(reference.experiment.rel_tol),
            ..reference.experiment
        };
        files.push((format!("{}_ref.opt", reference.model), experiment.to_opt()));
        let by = reproduced_by(page, &folder_name);
        files.push((
            "ReadMe.txt".into(),
            readme(&fmu.md, &reference, kind, &flags, &by),
        ));
        for (name, text) in files {
            let p = folder.join(&name);
            std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))?;
        }
        written.push(folder);
    }
    Ok(written)
}
