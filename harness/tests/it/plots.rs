//! `[[plots]]` against what the master records (the C fixture FMUs): declared plots resolve to
//! the recorded columns in order, and each mistake is one `file:line` error naming the plot and
//! the series. (Shape errors found at parse time are unit tests in `src/plots.rs`; the recording's
//! blueprint is checked from the `.rrd` by `tests/python/test_recording.py`.)

use crate::common;
use auv_harness::master::Master;
use auv_harness::plots::{defaults, resolve, Plot};
use auv_harness::scenario::Scenario;
use common::*;

fn no_project(id: &str) -> anyhow::Result<std::path::PathBuf> {
    anyhow::bail!("no project FMUs in this test ({id})")
}

/// Ten lines: the lag feeds the gain, one probe. Plots start at line 11.
const BASE: &str = "stop_time = 1.0\nstep = 0.1\nconnections = [\"lag.y -> gain.u\"]\n[instances.lag]\nfmu = \"{lag}\"\n[instances.gain]\nfmu = \"{gain}\"\n[[probes]]\nname = \"diff\"\nexpr = \"gain.y - lag.y\"\n";

fn resolved(file: &str, plots: &str) -> Result<(Vec<Plot>, Master), String> {
    let p = scenario_file(file, &format!("{BASE}{plots}"));
    let sc = Scenario::load(&p).map_err(|e| format!("{e:#}"))?;
    let m = Master::from_scenario(&sc, &no_project, None).map_err(|e| format!("{e:#}"))?;
    let plots = resolve(&sc, m.layout()).map_err(|e| e.to_string())?;
    Ok((plots, m))
}

fn error(file: &str, plots: &str, line: usize, needles: &[&str]) {
    let e = match resolved(file, plots) {
        Ok(_) => panic!("{file} was accepted"),
        Err(e) => e,
    };
    assert!(
        e.contains(&format!("{file}:{line}:")),
        "expected line {line}: {e}"
    );
    for n in needles {
        assert!(e.contains(n), "expected '{n}' in: {e}");
    }
}

#[test]
fn declared_plots_resolve_to_recorded_columns_in_order() {
    let (plots, m) = resolved(
        "plots_ok.toml",
        "[[plots]]\ntitle = \"outputs\"\nseries = [\"gain.y\", \"lag.y\"]\nlabels = [\"gain\", \"lag\"]\n\
         [[plots]]\ntitle = \"difference\"\nseries = [\"diff\"]\nunit = \"m\"\n\
         [[plots]]\ntitle = \"steps\"\nseries = [\"lag.steps\"]\n",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let l = m.layout();
    let names: Vec<&str> = plots.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["outputs [m]", "difference [m]", "steps"]);
    assert_eq!(
        plots[0].series,
        [l.column("gain.y").unwrap(), l.column("lag.y").unwrap()]
    );
    assert_eq!(plots[0].labels, [Some("gain".into()), Some("lag".into())]);
    assert_eq!(plots[1].series, [l.column("diff").unwrap()]);
    let legend = auv_harness::plots::legend_names(l, &plots);
    assert_eq!(legend[l.column("lag.y").unwrap()], "lag");
    assert_eq!(legend[l.column("lag.steps").unwrap()], "lag.steps");
}

#[test]
fn a_series_that_is_not_recorded_names_the_plot_the_series_and_the_fix() {
    // gain.u is an input: not in the default record list.
    let t = "[[plots]]\ntitle = \"inputs\"\nseries = [\"lag.y\", \"gain.u\"]\n";
    error(
        "plots_unrecorded.toml",
        t,
        13,
        &[
            "plot 'inputs'",
            "'gain.u'",
            "[instances.gain] record",
            "@inputs",
        ],
    );
    let t = "[[plots]]\ntitle = \"typo\"\nseries = [\"lag.yy\"]\n";
    error("plots_typo.toml", t, 13, &["plot 'typo'", "'lag.yy'"]);
    let t = "[[plots]]\ntitle = \"nobody\"\nseries = [\"ctl.y\"]\n";
    error(
        "plots_instance.toml",
        t,
        13,
        &["plot 'nobody'", "'ctl.y'", "unknown instance 'ctl'"],
    );
}

#[test]
fn a_declared_unit_must_match_the_variables() {
    let t = "[[plots]]\ntitle = \"timing\"\nseries = [\"lag.last_h\"]\nunit = \"m\"\n";
    error(
        "plots_unit.toml",
        t,
        14,
        &["plot 'timing'", "unit 'm' but lag.last_h is in 's'"],
    );
}

#[test]
fn a_series_keeps_one_legend_name() {
    let t = "[[plots]]\ntitle = \"a\"\nseries = [\"lag.y\"]\nlabels = [\"lag\"]\n\
             [[plots]]\ntitle = \"b\"\nseries = [\"lag.y\"]\nlabels = [\"filter\"]\n";
    error(
        "plots_labels.toml",
        t,
        18,
        &["plot 'b'", "'lag.y'", "'filter'", "'lag' in plot 'a'"],
    );
}

#[test]
fn defaults_without_a_vehicle_show_each_instance_then_the_probes() {
    let (_, m) = resolved("plots_none.toml", "").unwrap_or_else(|e| panic!("{e}"));
    let d = defaults(m.layout());
    let names: Vec<&str> = d.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["gain outputs [m]", "lag outputs", "probes"]);
    assert_eq!(d[2].series, [m.layout().column("diff").unwrap()]);
}
