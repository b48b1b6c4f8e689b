//! The `auv-cosim` command line (clap).
//!
//! - `run SCENARIO [--rrd FILE] [--no-rrd] [--csv FILE] [--output-interval T] [--stop T]
//!   [--max-steps N] [--realtime [FACTOR]] [--stats FILE.json]`: a scenario; the project's
//!   FMUs are built and packaged first when missing or stale. Writes `<scenario name>.rrd` in the current directory unless
//!   `--rrd`/`--no-rrd` say otherwise; both files get a row every output interval.
//! - `run-single FMU [--stop T] [--step H] [--csv FILE] [--rrd FILE] [--output-interval T]
//!   [--max-steps N]`: one FMU
//!   alone, like `fmpy.simulate_fmu(FMU, output_interval=H)` (default experiment, inputs at
//!   start values, outputs recorded at t0 after initialization and after every step).
//! - `inspect FMU`: variables, units, capabilities.
//! - `package`: build every FMU crate and write `target/fmu/<Id>.fmu`.
//! - `sweep SCENARIO [--samples N] [--seed S] [--threads K] [--out FILE] [--rrd FILE
//!   [--output-interval T]]`: the
//!   scenario's `[sweep]` campaign (`sweep`).
//!
//! A run loses nothing: outputs that are an input or each other are refused and every output
//! is checked writable before the first is created ([`outputs`]); infinite times and runs
//! above 10^8 base steps without `--max-steps` are refused ([`times`]); SIGINT, SIGTERM and
//! SIGHUP stop the run at the next step with both files finished, a burst of them counting
//! as one ([`interrupt`]). Every run ends with one summary line on stderr: the time reached,
//! wall time, steps, files; `run` follows it with the pacing figures (with `--realtime`) and
//! a table of per-instance statistics. These lines are written with [`say`], which a closed stderr (a
//! terminal that hung up) does not turn into a panic.
//!
//! Exit codes: 0 success, 1 error, 2 bad command line (clap), 130 / 143 / 129 interrupted by
//! SIGINT / SIGTERM / SIGHUP.

mod allocator;
mod design;
mod export;
pub mod interrupt;
mod progress;
mod sweep;
pub mod times;

pub use crate::errors::error_text;
pub use crate::timefmt::format_time;

use crate::manoeuvre::ManoeuvreCollector;
use crate::master::{
    pace, Master, Report, RunError, RunOptions, RunStats, Sink, DEFAULT_MAX_STEPS,
};
use crate::metrics::MetricsCollector;
use crate::model_description::{Causality, ModelDescription};
use crate::outputs::{self, Named};
use crate::recording::{live::Viewer, RerunRecorder};
use crate::{csv::CsvWriter, importer::Fmu, package};
use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "auv-cosim",
    version,
    about = "FMI 2.0 co-simulation master for the AUV FMUs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// `auv-cosim run`'s arguments.
#[derive(clap::Args)]
struct RunArgs {
    /// A scenario: `.toml`, an SSP 1.0 archive (`.ssp`), or an OSP-IS folder (or its
    /// `OspSystemStructure.xml`).
    scenario: PathBuf,
    /// Rerun recording to write (default: <scenario name>.rrd, none with --spawn or
    /// --connect).
    #[arg(long)]
    rrd: Option<PathBuf>,
    /// Do not write a Rerun recording.
    #[arg(long, conflicts_with = "rrd")]
    no_rrd: bool,
    /// Start the Rerun viewer found on PATH and stream the recording to it as it runs.
    #[arg(long, conflicts_with_all = ["connect", "no_rrd"])]
    spawn: bool,
    /// The address the viewer that --spawn starts listens on.
    #[arg(
        long,
        value_name = "ADDR",
        requires = "spawn",
        default_value = "127.0.0.1"
    )]
    bind: String,
    /// Stream the recording to a running Rerun viewer as it runs.
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = rerun::DEFAULT_CONNECT_URL, conflicts_with = "no_rrd")]
    connect: Option<String>,
    /// CSV file to write (one row per base step, or per output interval).
    #[arg(long)]
    csv: Option<PathBuf>,
    /// One row every T seconds in the CSV and the recording (a multiple of the scenario's
    /// step; overrides its output_interval). Metrics use every base step.
    #[arg(long, value_name = "T", allow_negative_numbers = true, value_parser = times::parse_time)]
    output_interval: Option<f64>,
    /// Override the scenario's stop time [s] (finite).
    #[arg(long, allow_negative_numbers = true, value_parser = times::parse_time)]
    stop: Option<f64>,
    /// Allow up to N base steps (needed above 10^8).
    #[arg(long, value_name = "N")]
    max_steps: Option<u64>,
    /// Hold the run to FACTOR simulated seconds per wall-clock second (default 1).
    #[arg(long, value_name = "FACTOR", num_args = 0..=1, default_missing_value = "1", allow_negative_numbers = true)]
    realtime: Option<f64>,
    /// Write the per-instance statistics (DoStep calls and times, get/set times, shares,
    /// the real-time factor) as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    stats: Option<PathBuf>,
    #[command(flatten)]
    isolation: Isolation,
}

/// `--isolate` and `--call-timeout` of `run` and `sweep`, where the scenario may isolate
/// instances itself.
#[derive(clap::Args)]
pub struct Isolation {
    /// Run every FMU in a child process of its own, as `isolate = true` on each instance.
    #[arg(long)]
    isolate: bool,
    /// Wall-clock limit of each FMI call of an isolated FMU [s] (default 60; overrides the
    /// scenario's call_timeout).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true, value_parser = times::parse_call_timeout)]
    call_timeout: Option<f64>,
}

impl Isolation {
    /// `options` with these flags in.
    pub fn apply(&self, options: RunOptions) -> RunOptions {
        RunOptions {
            isolate: self.isolate,
            call_timeout: self.call_timeout,
            ..options
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario file.
    Run(RunArgs),
    /// Run one FMU with its default experiment, as fmpy.simulate_fmu would.
    RunSingle {
        /// The .fmu archive.
        fmu: PathBuf,
        /// Stop time [s] (default: DefaultExperiment stopTime, else start + 1 s).
        #[arg(long, allow_negative_numbers = true, value_parser = times::parse_time)]
        stop: Option<f64>,
        /// Communication step [s] (default: DefaultExperiment stepSize, else the step
        /// fmpy.simulate_fmu takes; the run says which).
        #[arg(long, value_parser = times::parse_step)]
        step: Option<f64>,
        /// CSV file to write: the outputs at t0 and after every step.
        #[arg(long)]
        csv: Option<PathBuf>,
        /// One row every T seconds in the CSV and the recording (a multiple of the step).
        #[arg(long, value_name = "T", allow_negative_numbers = true, value_parser = times::parse_time)]
        output_interval: Option<f64>,
        /// Rerun recording to write (none by default).
        #[arg(long)]
        rrd: Option<PathBuf>,
        /// Allow up to N steps (needed above 10^8).
        #[arg(long, value_name = "N")]
        max_steps: Option<u64>,
        /// Run the FMU in a child process of its own: a crash or a hang of it becomes an
        /// error naming the call, and the files written so far stay valid.
        #[arg(long)]
        isolate: bool,
        /// Wall-clock limit of each FMI call of the isolated FMU [s] (default 60).
        #[arg(
            long,
            value_name = "SECONDS",
            allow_negative_numbers = true,
            requires = "isolate",
            value_parser = times::parse_call_timeout
        )]
        call_timeout: Option<f64>,
    },
    /// Show an FMU's variables, units and capabilities.
    Inspect { fmu: PathBuf },
    /// Build the workspace's FMU crates and write target/fmu/<Id>.fmu.
    Package,
    /// Write the compatibility information into DIR (new or empty): per archive (FMI 2.0 and
    /// 3.0) and interface (co-simulation, Model Exchange) a folder with the archive, its
    /// reference result over the default experiment, its inputs, the options and a ReadMe.txt.
    Compat { dir: PathBuf },
    /// Print A and B of an FMU that provides directional derivatives, at its initial state.
    Linearize {
        fmu: PathBuf,
        /// Straight, level flight at this surge speed [m/s] (sets u_start and the steady n_cmd).
        #[arg(long)]
        speed: Option<f64>,
        /// Set a parameter or input start value first (repeatable).
        #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_setting)]
        settings: Vec<(String, f64)>,
        /// Print JSON: {"states", "inputs", "A", "B", "x0"} with names and units.
        #[arg(long)]
        json: bool,
    },
    /// Run a campaign: a scenario's [sweep] table on every core, one CSV row per sample.
    Sweep(sweep::SweepArgs),
    /// Write a scenario as an SSP 1.0 archive and/or an OSP-IS folder (libcosim).
    Export(export::ExportArgs),
    /// Compute autopilot gains and print them as scenario TOML.
    Design {
        #[command(subcommand)]
        what: design::DesignCommand,
    },
}

fn parse_setting(s: &str) -> Result<(String, f64), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("{s:?}: expected NAME=VALUE"))?;
    let value = value.parse::<f64>().map_err(|e| format!("{s:?}: {e}"))?;
    Ok((name.to_string(), value))
}

/// Entry point of the binary.
pub fn main() -> ExitCode {
    allocator::keep_freed_memory();
    let cli = Cli::parse();
    let interrupted = |signal: i32| ExitCode::from((128 + signal).clamp(0, 255) as u8);
    match dispatch(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => match e.downcast_ref::<interrupt::Interrupted>() {
            // The summary line has said it.
            Some(i) => interrupted(i.signal),
            None => {
                say(format_args!("error: {}", error_text(&e)));
                // A failure after a signal (a build that the terminal's Ctrl-C also stopped).
                interrupt::received().map_or(ExitCode::FAILURE, interrupted)
            }
        },
    }
}

/// One line on stderr, whole (the signal handler's own line, see [`interrupt`], cannot land
/// inside it).
pub use auv_cosim_core::stderr::say;

/// Refuse outputs that are the FMU or each other, or cannot be written (`run-single`).
fn check_single_outputs(fmu: &Path, rrd: Option<&Path>, csv: Option<&Path>) -> Result<()> {
    let outs: Vec<Named> = [("--rrd", rrd), ("--csv", csv)]
        .into_iter()
        .filter_map(|(r, p)| p.map(|p| Named::new(r, p)))
        .collect();
    outputs::check_distinct(&[Named::new("FMU", fmu)], &outs)?;
    outs.iter().try_for_each(outputs::check_writable)
}

fn dispatch(cmd: Command) -> Result<()> {
    match cmd {
        Command::Run(args) => run_scenario(args),
        Command::RunSingle {
            fmu,
            stop,
            step,
            csv,
            output_interval,
            rrd,
            max_steps,
            isolate,
            call_timeout,
        } => {
            interrupt::install()?;
            check_single_outputs(&fmu, rrd.as_deref(), csv.as_deref())?;
            let options = RunOptions {
                stop,
                max_steps: max_steps.unwrap_or(DEFAULT_MAX_STEPS),
                output_interval,
                isolate,
                call_timeout,
                ..RunOptions::default()
            };
            let mut master = Master::single_with(&fmu, step, &options)?;
            if let Some(choice) = master.step_choice() {
                say(format_args!("{}: {choice}", fmu.display()));
            }
            run_with_sinks(&mut master, rrd.as_deref(), csv.as_deref(), &[])
        }
        Command::Inspect { fmu } => {
            let f = Fmu::load(&fmu)?;
            print!("{}", describe(&f.md, f.types_platform().as_deref()));
            Ok(())
        }
        Command::Linearize {
            fmu,
            speed,
            mut settings,
            json,
        } => {
            if let Some(u) = speed {
                settings.splice(0..0, crate::linearize::speed_settings(u));
            }
            let l = crate::linearize::linearize(&fmu, &settings)?;
            if json {
                println!("{}", serde_json::to_string(&l)?);
            } else {
                print!("{}", crate::linearize::render(&l));
            }
            Ok(())
        }
        Command::Design { what } => design::run(what),
        Command::Export(a) => export::export(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Package => {
            let crates = package::fmu_crates()?;
            if crates.is_empty() {
                say(format_args!(
                    "no workspace crate has [package.metadata.fmu] model-identifier"
                ));
            }
            for a in package::package(&crates)? {
                println!("{}", a.display());
            }
            println!("{}", package::package_host()?.display());
            Ok(())
        }
        Command::Compat { dir } => compat(&dir),
    }
}

/// `auv-cosim run`: load the scenario, check its outputs, run it with the files, the stream,
/// the pacing and the statistics it asks for.
fn run_scenario(args: RunArgs) -> Result<()> {
    let RunArgs {
        scenario,
        rrd,
        no_rrd,
        csv,
        output_interval,
        stop,
        max_steps,
        realtime,
        stats,
        spawn,
        bind,
        connect,
        isolation,
    } = args;
    interrupt::install()?;
    let realtime = realtime
        .map(|f| pace::check_factor(f, "--realtime"))
        .transpose()?;
    let (sc, _ssp) = crate::ssp::load_scenario(&scenario)?;
    let stream = match (spawn, connect) {
        (true, _) => Some(Stream::Spawn { bind }),
        (false, Some(url)) => Some(Stream::Connect(url)),
        (false, None) => None,
    };
    let rrd = match (no_rrd, &stream) {
        (true, _) => None,
        (false, Some(_)) => rrd,
        (false, None) => Some(rrd.unwrap_or_else(|| PathBuf::from(format!("{}.rrd", sc.name)))),
    };
    outputs::guard(
        &sc,
        &[
            ("--rrd", rrd.as_deref()),
            ("--csv", csv.as_deref()),
            ("--stats", stats.as_deref()),
        ],
    )?;
    let options = isolation.apply(RunOptions {
        stop,
        max_steps: max_steps.unwrap_or(DEFAULT_MAX_STEPS),
        output_interval,
        ..RunOptions::default()
    });
    let mut master = Master::from_scenario_with(&sc, &package::ensure_project_fmu, &options)?;
    let plots = crate::plots::resolve(&sc, master.layout())?;
    let extras = Extras {
        plots,
        realtime,
        stats,
        stream,
    };
    run_with_extras(
        &mut master,
        rrd.as_deref(),
        csv.as_deref(),
        &sc.metrics,
        &sc.manoeuvres,
        &extras,
    )
}

/// `auv-cosim compat DIR`: the compatibility folders of every archive the FMUs offer.
fn compat(dir: &Path) -> Result<()> {
    let crates = package::fmu_crates()?;
    let stale: Vec<_> = crates.iter().filter(|c| c.is_stale()).cloned().collect();
    package::package(&stale)?;
    let mut archives = Vec::new();
    for kind in crate::compat::ARCHIVES {
        for c in &crates {
            let p = package::fmu_dir()
                .join(kind.dir)
                .join(format!("{}.fmu", c.model_identifier));
            if p.is_file() && crate::compat::offers(&p, kind.interface)? {
                archives.push((kind, p));
            }
        }
    }
    let page = package::workspace_root()
        .join("docs")
        .join("compatibility.md");
    let page = std::fs::read_to_string(page).unwrap_or_default();
    for folder in crate::compat::write_package(dir, &archives, &page)? {
        println!("{}", folder.display());
    }
    Ok(())
}

/// Run `master` into the requested files, print metrics and the summary line; the recording
/// opens on the default plots.
///
/// Every output is checked writable before the first is created, and a file this call created
/// is removed again when the run cannot start. A run stopped by a signal (see [`interrupt`])
/// ends with an [`interrupt::Interrupted`] error after both files are finished; a signal that
/// came before the files were created leaves them uncreated.
pub fn run_with_sinks(
    master: &mut Master,
    rrd: Option<&Path>,
    csv: Option<&Path>,
    metrics: &[crate::scenario::MetricSpec],
) -> Result<()> {
    run_with_extras(master, rrd, csv, metrics, &[], &Extras::default())
}

/// What `run` adds to [`run_with_sinks`].
#[derive(Default)]
pub struct Extras {
    /// The plots the recording opens on (empty: the defaults).
    pub plots: Vec<crate::plots::Plot>,
    /// Real-time pacing at this factor ([`pace`]).
    pub realtime: Option<f64>,
    /// Write the statistics [`Report`] as JSON here.
    pub stats: Option<PathBuf>,
    /// Stream the recording to this viewer too.
    pub stream: Option<Stream>,
}

/// The viewer a run streams to.
pub enum Stream {
    /// Start the viewer on PATH, listening on this address.
    Spawn { bind: String },
    /// A running viewer at this URL.
    Connect(String),
}

/// [`run_with_sinks`] with the `[[manoeuvre]]` figures printed too and `extras`; the
/// per-instance statistics table follows the summary.
pub fn run_with_extras(
    master: &mut Master,
    rrd: Option<&Path>,
    csv: Option<&Path>,
    metrics: &[crate::scenario::MetricSpec],
    manoeuvres: &[crate::manoeuvre::ManoeuvreSpec],
    extras: &Extras,
) -> Result<()> {
    let plots = &extras.plots[..];
    let layout = master.layout().clone();
    for (role, p) in [
        ("--rrd", rrd),
        ("--csv", csv),
        ("--stats", extras.stats.as_deref()),
    ] {
        if let Some(p) = p {
            outputs::check_writable(&Named::new(role, p))?;
        }
    }
    let viewer = match &extras.stream {
        Some(Stream::Spawn { bind }) => Some(Viewer::spawn(bind)?),
        Some(Stream::Connect(url)) => Some(Viewer::connect(url)?),
        None => None,
    };
    let streamed = viewer.as_ref().map(|v| v.url().to_string());
    interrupt::before_start()?;
    let mut created = outputs::Created::default();
    let mut csvw = match csv {
        Some(p) => {
            created.note(p);
            Some(CsvWriter::create(p, &layout)?)
        }
        None => None,
    };
    if let Some(p) = rrd {
        created.note(p);
    }
    let mut rec = match (rrd, viewer) {
        (None, None) => None,
        (p, v) => {
            Some(RerunRecorder::open(p, v, &layout, plots)?.with_manoeuvres(manoeuvres, &layout))
        }
    };
    created.keep();
    let mut mc = MetricsCollector::new(metrics, &layout);
    let mut manoeuvre = ManoeuvreCollector::new(manoeuvres, &layout);
    let mut stop = interrupt::Interrupt;
    // The interrupt check first: the row at which a signal is seen reaches no file.
    let mut sinks: Vec<&mut dyn Sink> = vec![&mut stop];
    // The pacer next: the files get each row when it is due.
    let mut pacer = extras.realtime.map(|factor| {
        pace::Pacer::new(
            factor,
            layout.step,
            Box::new(|| interrupt::received().is_some()),
        )
    });
    if let Some(p) = pacer.as_mut() {
        sinks.push(p);
    }
    if let Some(r) = rec.as_mut() {
        sinks.push(r);
    }
    if let Some(c) = csvw.as_mut() {
        sinks.push(c);
    }
    sinks.push(&mut mc);
    sinks.push(&mut manoeuvre);

    let mut progress = progress::Progress::new(layout.steps, layout.start_time, layout.step);
    let wall = Instant::now();
    let result = master.run_with(&mut sinks, &mut |n| progress.update(n), true);
    progress.finish();
    drop(sinks);
    drop(rec); // finalizes the .rrd (finish() already ran; this is a no-op then)
    drop(csvw);
    let elapsed = wall.elapsed().as_secs_f64();
    let files = written(rrd, csv, streamed.as_deref(), master.delayed_connections());
    let summary = |s: &RunStats, what: &str| {
        say(format_args!(
            "{what}: simulated to t = {} s in {:.3} s wall ({} base steps, {} FMU steps); {files}",
            format_time(s.end_time, layout.step),
            elapsed,
            s.base_steps,
            s.fmu_steps
        ))
    };
    let pacing = pacer.as_ref().map(pace::Pacer::pacing);
    let run_stats = match &result {
        Ok(s) => s,
        Err(e) => &e.stats,
    };
    let report = Report::new(&layout, run_stats);
    let after = || pacing_and_statistics(pacing.as_ref(), report.as_ref(), extras.stats.as_deref());
    match result {
        Ok(s) => {
            for line in mc.report().into_iter().chain(manoeuvre.report()) {
                println!("{line}");
            }
            match &s.terminated {
                Some(end) => summary(&s, &ended_by_fmu(&layout, end)),
                None => summary(&s, "done"),
            }
            after()
        }
        Err(RunError { stats, error }) => match error.downcast_ref::<interrupt::Interrupted>() {
            Some(&why) => {
                summary(&stats, &why.to_string());
                after()?;
                Err(why.into())
            }
            None => {
                summary(&stats, "FAILED");
                after()?;
                Err(error)
            }
        },
    }
}

/// What the summary says the run wrote: its files, the viewer it streamed to, and the
/// connections of algebraic loops it cut.
fn written(
    rrd: Option<&Path>,
    csv: Option<&Path>,
    streamed: Option<&str>,
    delayed: &[String],
) -> String {
    let files: Vec<String> = [rrd, csv]
        .into_iter()
        .flatten()
        .map(|p| p.display().to_string())
        .collect();
    let mut text = if files.is_empty() {
        "no files".to_string()
    } else {
        format!("wrote {}", files.join(", "))
    };
    if let Some(url) = streamed {
        text += &format!("; streamed to {url}");
    }
    if !delayed.is_empty() {
        text += &format!(
            "; algebraic loops cut by a one-step delay on {}",
            delayed.join(", ")
        );
    }
    text
}

/// After the summary: the pacing line, the statistics table, and `--stats FILE`.
fn pacing_and_statistics(
    pacing: Option<&pace::Pacing>,
    report: Option<&Report>,
    stats: Option<&Path>,
) -> Result<()> {
    if let Some(p) = pacing {
        say(format_args!("{}", pace::summary(p)));
    }
    if let Some(r) = report {
        say(format_args!("{}", r.table().trim_end()));
        if let Some(path) = stats {
            let text = serde_json::to_string_pretty(r)?;
            std::fs::write(path, text + "\n")
                .with_context(|| format!("--stats {}: cannot write", path.display()))?;
        }
    }
    Ok(())
}

/// The summary's opening words for a run an FMU ended: which instance of which FMU, when,
/// and what it said.
fn ended_by_fmu(layout: &crate::master::Layout, end: &crate::master::Termination) -> String {
    let inst = &layout.instances[end.instance];
    let said = end
        .message
        .as_ref()
        .map(|m| format!(" (FMU said: {m})"))
        .unwrap_or_default();
    format!(
        "done, instance '{}' ({}) terminated the simulation at t = {} s{said}",
        inst.name,
        inst.model_identifier,
        crate::timefmt::format_instant(end.time, layout.step)
    )
}

/// Text for `inspect`.
pub fn describe(md: &ModelDescription, platform: Option<&str>) -> String {
    let mut s = String::new();
    let cs = &md.co_simulation;
    let platform = platform
        .map(|p| format!(", types platform {p}"))
        .unwrap_or_default();
    let token = if md.fmi_version.starts_with("3.") {
        "instantiationToken"
    } else {
        "GUID"
    };
    s.push_str(&format!(
        "{} (model identifier {}, FMI {}{platform})\n{token} {}\n",
        md.model_name, cs.model_identifier, md.fmi_version, md.guid
    ));
    if let Some(d) = &md.description {
        s.push_str(&format!("{d}\n"));
    }
    s.push_str("\nCo-simulation capabilities:\n");
    for (k, v) in cs.flags() {
        s.push_str(&format!("  {k:<40} {v}\n"));
    }
    if let Some(de) = md.default_experiment {
        s.push_str(&format!(
            "\nDefault experiment: start {:?} stop {:?} step {:?} tolerance {:?}\n",
            de.start_time, de.stop_time, de.step_size, de.tolerance
        ));
    }
    if !md.units.is_empty() {
        s.push_str("\nUnits:");
        for u in &md.units {
            s.push_str(&format!(" {}", u.name));
        }
        s.push('\n');
    }
    s.push_str(&format!(
        "\n{:<22} {:<11} {:<10} {:<8} {:<7} {:<12} description\n",
        "variable", "causality", "variability", "type", "unit", "start"
    ));
    for v in &md.variables {
        s.push_str(&format!(
            "{:<22} {:<11} {:<10} {:<8} {:<7} {:<12} {}\n",
            v.name,
            v.causality.as_str(),
            v.variability.as_str(),
            v.var_type.as_str(),
            v.unit.as_deref().unwrap_or("-"),
            v.start.as_deref().unwrap_or("-"),
            v.description.as_deref().unwrap_or("")
        ));
    }
    // Direct feedthrough: an output that depends on an input (an omitted list means on all);
    // dependencies on states (AuvPlant's sensors) are not feedthrough.
    let n_ft = md
        .outputs
        .iter()
        .filter(|u| {
            u.dependencies.as_ref().is_none_or(|d| {
                d.iter()
                    .any(|&i| md.variables[i].causality == Causality::Input)
            })
        })
        .count();
    s.push_str(&format!(
        "\n{} outputs, {} with direct feedthrough\n",
        md.outputs.len(),
        n_ft
    ));
    s
}
