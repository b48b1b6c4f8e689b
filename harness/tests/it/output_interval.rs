//! The output interval: the CSV and the recording get one row every k base steps (and the
//! last), the metrics and a campaign's outputs still every base step; an interval that is not a
//! multiple of the step is refused naming both.

use crate::common;
use auv_harness::csv::CsvWriter;
use auv_harness::master::{Master, RunOptions, Sink};
use auv_harness::metrics::MetricsCollector;
use auv_harness::scenario::Scenario;
use common::*;

fn no_project(id: &str) -> anyhow::Result<std::path::PathBuf> {
    anyhow::bail!("no project FMUs in this test ({id})")
}

/// A fast lag driving a gain that steps every 5 base steps, a probe and a metric; 1.2 s at
/// 0.1 s (13 rows), with `extra` top-level keys.
fn scenario(file: &str, extra: &str) -> Scenario {
    let text = format!(
        "stop_time = 1.2\nstep = 0.1\n{extra}\nconnections = [\"lag.y -> gain.u\"]\n\
         [instances.lag]\nfmu = \"{{lag}}\"\n[instances.lag.parameters]\nu = 1.0\ntau = 0.3\n\
         [instances.gain]\nfmu = \"{{gain}}\"\ndecimation = 5\n\
         [[probes]]\nname = \"diff\"\nexpr = \"gain.y - lag.y\"\n\
         [[metrics]]\nsignal = \"lag.y\"\nstep_time = 0.0\n"
    );
    Scenario::load(&scenario_file(file, &text)).unwrap_or_else(|e| panic!("{e:#}"))
}

/// Run `sc` with `options` into a CSV and the metrics; the CSV rows and the metrics report.
fn run(sc: &Scenario, options: &RunOptions, name: &str) -> (Vec<Vec<f64>>, Vec<String>) {
    let mut m =
        Master::from_scenario_with(sc, &no_project, options).unwrap_or_else(|e| panic!("{e:#}"));
    let layout = m.layout().clone();
    let path = scratch().join(format!("{name}.csv"));
    let mut csv = CsvWriter::create(&path, &layout).unwrap();
    let mut metrics = MetricsCollector::new(&sc.metrics, &layout);
    let sinks: &mut [&mut dyn Sink] = &mut [&mut csv, &mut metrics];
    m.run(sinks, &mut |_| {})
        .unwrap_or_else(|e| panic!("{e:#}"));
    (read_csv(&path).1, metrics.report())
}

#[test]
fn the_files_get_every_kth_row_and_the_metrics_every_step() {
    let every = scenario("oi_every.toml", "");
    let (all, metrics) = run(&every, &RunOptions::default(), "oi_every");
    assert_eq!(all.len(), 13);
    // 0.5 s = 5 base steps, and 0.5 does not divide 1.2: rows 0, 5, 10 and the last, 12.
    let sparse = scenario("oi_key.toml", "output_interval = 0.5");
    let (rows, sparse_metrics) = run(&sparse, &RunOptions::default(), "oi_key");
    let want: Vec<Vec<f64>> = [0, 5, 10, 12].iter().map(|&n| all[n].clone()).collect();
    assert_eq!(rows, want, "the same values at the output rows");
    assert_eq!(sparse_metrics, metrics, "metrics over every base step");
    assert!(metrics[0].contains("rise="), "{metrics:?}");
    // --output-interval overrides the file's key.
    let options = RunOptions {
        output_interval: Some(0.3),
        ..RunOptions::default()
    };
    let (rows, _) = run(&sparse, &options, "oi_option");
    let want: Vec<Vec<f64>> = [0, 3, 6, 9, 12].iter().map(|&n| all[n].clone()).collect();
    assert_eq!(rows, want);
}

#[test]
fn an_interval_that_is_not_a_multiple_of_the_step_is_refused_naming_both() {
    let file = "oi_bad.toml";
    let text = format!(
        "stop_time = 1.2\nstep = 0.1\noutput_interval = 0.15\n[instances.lag]\nfmu = \"{}\"\n",
        fixture_fmu("lag").display()
    );
    let sc = Scenario::load(&scenario_file(file, &text)).unwrap();
    let e = match Master::from_scenario_with(&sc, &no_project, &RunOptions::default()) {
        Ok(_) => panic!("an output interval of 1.5 steps was accepted"),
        Err(e) => format!("{e:#}"),
    };
    assert_scenario_error(
        &e,
        file,
        3,
        &["output_interval 0.15 s is not a multiple of the step 0.1 s"],
    );
    for (t, needle) in [
        (
            0.25,
            "--output-interval 0.25 s is not a multiple of the step 0.1 s",
        ),
        (
            0.05,
            "--output-interval 0.05 s is not a multiple of the step 0.1 s",
        ),
        (
            0.0,
            "--output-interval 0 is not a positive number of seconds",
        ),
        (
            -0.1,
            "--output-interval -0.1 is not a positive number of seconds",
        ),
    ] {
        let options = RunOptions {
            output_interval: Some(t),
            ..RunOptions::default()
        };
        let e = match Master::from_scenario_with(&sc, &no_project, &options) {
            Ok(_) => panic!("--output-interval {t} was accepted"),
            Err(e) => format!("{e:#}"),
        };
        assert!(e.contains(needle), "{e}");
    }
    let e = match Master::single_with(&fixture_fmu("lag"), Some(0.1), &{
        RunOptions {
            output_interval: Some(0.15),
            ..RunOptions::default()
        }
    }) {
        Ok(_) => panic!("run-single accepted --output-interval 0.15 on a 0.1 s step"),
        Err(e) => format!("{e:#}"),
    };
    assert!(
        e.contains("--output-interval 0.15 s is not a multiple of the step 0.1 s"),
        "{e}"
    );
}

#[test]
fn a_slow_instance_is_recorded_at_the_output_rows_after_its_communication_points() {
    // The gain steps at base steps 0, 5 and 10; the output rows are 0, 3, 6, 9, 12: its series
    // gets the rows 0, 6 and 12 (a communication point since the row before), the lag and
    // the probe all five.
    let sc = scenario("oi_rates.toml", "output_interval = 0.3");
    let mut m = Master::from_scenario(&sc, &no_project, None).unwrap();
    let rrd = scratch().join("oi_rates.rrd");
    auv_harness::cli::run_with_sinks(&mut m, Some(&rrd), None, &sc.metrics).unwrap();
    let c = rrd_sample_counts(&rrd);
    assert_eq!(c.get("/plots/lag\\ outputs"), Some(&5), "{c:?}");
    assert_eq!(c.get("/plots/gain\\ outputs/gain"), Some(&3), "{c:?}");
    assert_eq!(c.get("/plots/probes"), Some(&5), "{c:?}");
    assert!(rerun_verify(&rrd));
}
