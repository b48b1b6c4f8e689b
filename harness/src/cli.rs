//! The `auv-cosim` command line (clap).
//!
//! - `run SCENARIO [--rrd FILE] [--no-rrd] [--csv FILE] [--stop T]`: a scenario; the project's
//!   FMUs are built and packaged first when missing or stale. Writes `<scenario name>.rrd` in the
//!   current directory unless `--rrd`/`--no-rrd` say otherwise.
//! - `run-single FMU [--stop T] [--step H] [--csv FILE] [--rrd FILE]`: one FMU alone, like
//!   `fmpy.simulate_fmu(FMU, output_interval=H)` (default experiment, inputs at start values,
//!   outputs recorded at t0 after initialization and after every step).
//! - `inspect FMU`: variables, units, capabilities.
//! - `package`: build every FMU crate and write `target/fmu/<Id>.fmu`.
//!
//! Every run ends with one summary line on stderr: simulated time, wall time, steps, files.

use crate::master::{Master, RunError, RunStats, Sink};
use crate::metrics::MetricsCollector;
use crate::model_description::ModelDescription;
use crate::{csv::CsvWriter, importer::Fmu, package, recording::RerunRecorder};
use anyhow::Result;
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

#[derive(Subcommand)]
enum Command {
    /// Run a scenario file.
    Run {
        scenario: PathBuf,
        /// Rerun recording to write (default: <scenario name>.rrd).
        #[arg(long)]
        rrd: Option<PathBuf>,
        /// Do not write a Rerun recording.
        #[arg(long, conflicts_with = "rrd")]
        no_rrd: bool,
        /// CSV file to write (one row per base step).
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Override the scenario's stop time [s].
        #[arg(long)]
        stop: Option<f64>,
    },
    /// Run one FMU with its default experiment, as fmpy.simulate_fmu would.
    RunSingle {
        fmu: PathBuf,
        #[arg(long)]
        stop: Option<f64>,
        /// Communication step [s] (default: DefaultExperiment stepSize).
        #[arg(long)]
        step: Option<f64>,
        #[arg(long)]
        csv: Option<PathBuf>,
        #[arg(long)]
        rrd: Option<PathBuf>,
    },
    /// Show an FMU's variables, units and capabilities.
    Inspect { fmu: PathBuf },
    /// Build the workspace's FMU crates and write target/fmu/<Id>.fmu.
    Package,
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
    /// Write a scenario as an SSP 1.0 archive and/or an OSP-IS folder (libcosim).
    Export(crate::ssp::ExportArgs),
    /// Compute autopilot gains and print them as scenario TOML.
    Design {
        #[command(subcommand)]
        what: crate::design::DesignCommand,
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
    let cli = Cli::parse();
    match dispatch(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn dispatch(cmd: Command) -> Result<()> {
    match cmd {
        Command::Run {
            scenario,
            rrd,
            no_rrd,
            csv,
            stop,
        } => {
            let (sc, _ssp) = crate::ssp::load_scenario(&scenario)?;
            let rrd = if no_rrd {
                None
            } else {
                Some(rrd.unwrap_or_else(|| PathBuf::from(format!("{}.rrd", sc.name))))
            };
            let mut master = Master::from_scenario(&sc, &package::ensure_project_fmu, stop)?;
            let plots = crate::plots::resolve(&sc, master.layout())?;
            let rrd = rrd.as_deref();
            run_with_plots(&mut master, rrd, csv.as_deref(), &sc.metrics, &plots)
        }
        Command::RunSingle {
            fmu,
            stop,
            step,
            csv,
            rrd,
        } => {
            let mut master = Master::single(&fmu, stop, step)?;
            run_with_sinks(&mut master, rrd.as_deref(), csv.as_deref(), &[])
        }
        Command::Inspect { fmu } => {
            let f = Fmu::load(&fmu)?;
            print!("{}", describe(&f.md, &f.types_platform()));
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
        Command::Design { what } => crate::design::run(what),
        Command::Export(a) => crate::ssp::export(a),
        Command::Package => {
            let crates = package::fmu_crates()?;
            if crates.is_empty() {
                eprintln!("no workspace crate has [package.metadata.fmu] model-identifier");
            }
            for a in package::package(&crates)? {
                println!("{}", a.display());
            }
            Ok(())
        }
    }
}

/// Run `master` into the requested files, print metrics and the summary line; the recording
/// opens on the default plots.
pub fn run_with_sinks(
    master: &mut Master,
    rrd: Option<&Path>,
    csv: Option<&Path>,
    metrics: &[crate::scenario::MetricSpec],
) -> Result<()> {
    run_with_plots(master, rrd, csv, metrics, &[])
}

/// [`run_with_sinks`] with the recording opening on `plots` (empty: the defaults).
pub fn run_with_plots(
    master: &mut Master,
    rrd: Option<&Path>,
    csv: Option<&Path>,
    metrics: &[crate::scenario::MetricSpec],
    plots: &[crate::plots::Plot],
) -> Result<()> {
    let layout = master.layout().clone();
    let mut rec = match rrd {
        Some(p) => Some(RerunRecorder::create(p, &layout, plots)?),
        None => None,
    };
    let mut csvw = match csv {
        Some(p) => Some(CsvWriter::create(p, &layout)?),
        None => None,
    };
    let mut mc = MetricsCollector::new(metrics, &layout);
    let mut sinks: Vec<&mut dyn Sink> = Vec::new();
    if let Some(r) = rec.as_mut() {
        sinks.push(r);
    }
    if let Some(c) = csvw.as_mut() {
        sinks.push(c);
    }
    sinks.push(&mut mc);

    let bar = indicatif::ProgressBar::new(layout.steps);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} steps  {elapsed} (eta {eta})",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    if layout.steps < 20_000 {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let wall = Instant::now();
    let result = master.run(&mut sinks, &mut |n| bar.set_position(n));
    bar.finish_and_clear();
    drop(sinks);
    drop(rec); // finalizes the .rrd (finish() already ran; this is a no-op then)
    let elapsed = wall.elapsed().as_secs_f64();
    let mut files: Vec<String> = Vec::new();
    files.extend(rrd.map(|p| p.display().to_string()));
    files.extend(csv.map(|p| p.display().to_string()));
    let files = if files.is_empty() {
        "no files".to_string()
    } else {
        format!("wrote {}", files.join(", "))
    };
    let summary = |s: &RunStats, what: &str| {
        eprintln!(
            "{what}: simulated {:.3} s in {:.3} s wall ({} base steps, {} FMU steps); {files}",
            s.end_time - layout.start_time,
            elapsed,
            s.base_steps,
            s.fmu_steps
        )
    };
    match result {
        Ok(s) => {
            for line in mc.report() {
                println!("{line}");
            }
            summary(&s, "done");
            Ok(())
        }
        Err(RunError { stats, error }) => {
            summary(&stats, "FAILED");
            Err(error)
        }
    }
}

/// Text for `inspect`.
pub fn describe(md: &ModelDescription, platform: &str) -> String {
    let mut s = String::new();
    let cs = &md.co_simulation;
    s.push_str(&format!(
        "{} (model identifier {}, FMI {}, types platform {platform})\nGUID {}\n",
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
    let n_ft = md
        .outputs
        .iter()
        .filter(|u| u.dependencies.as_ref().is_none_or(|d| !d.is_empty()))
        .count();
    s.push_str(&format!(
        "\n{} outputs, {} with direct feedthrough\n",
        md.outputs.len(),
        n_ft
    ));
    s
}
