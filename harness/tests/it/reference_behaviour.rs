//! What third-party FMUs exercise in an importer, on our own C fixtures (tests/fixtures, each
//! header says what it covers): an FMU that ends the simulation itself, state events, every
//! variable type, resources, direct feed-through chains, and the FMI 2.0 state table that
//! every fixture enforces.

use crate::common;
use auv_harness::master::{Master, RunStats, Sink};
use auv_harness::scenario::Scenario;
use auv_harness::sweep::Campaign;
use common::*;

fn no_project(id: &str) -> anyhow::Result<std::path::PathBuf> {
    anyhow::bail!("no project FMUs in this test ({id})")
}

/// A scenario text with `{name}` replaced by the path of fixture `name`, for these fixtures.
fn with_fixtures(text: &str) -> String {
    let mut text = text.to_string();
    for name in ["counter", "bouncing", "types", "resource", "chain"] {
        let key = format!("{{{name}}}");
        if text.contains(&key) {
            text = text.replace(&key, &fixture_fmu(name).display().to_string());
        }
    }
    text
}

/// Run a scenario to a CSV; the stats and the CSV read back.
fn run(file: &str, text: &str) -> (RunStats, Vec<String>, Vec<Vec<f64>>) {
    let p = scenario_file(file, &with_fixtures(text));
    let sc = Scenario::load(&p).unwrap_or_else(|e| panic!("{e:#}"));
    let mut m = Master::from_scenario(&sc, &no_project, None).unwrap_or_else(|e| panic!("{e:#}"));
    let csv = scratch().join(format!("{file}.csv"));
    let mut w = auv_harness::csv::CsvWriter::create(&csv, m.layout()).unwrap();
    let stats = {
        let mut sinks: Vec<&mut dyn Sink> = vec![&mut w];
        m.run(&mut sinks, &mut |_| {})
            .unwrap_or_else(|e| panic!("{e:#}"))
    };
    drop(w);
    let (h, rows) = read_csv(&csv);
    (stats, h, rows)
}

fn cli(args: &[&str]) -> std::process::Output {
    auv_cosim(&scratch(), args)
}

#[test]
fn an_fmu_that_ends_the_simulation_ends_the_run_normally_at_its_last_successful_time() {
    let (stats, h, rows) = run(
        "counter.toml",
        "stop_time = 5.0\nstep = 0.1\n[instances.c]\nfmu = \"{counter}\"\n",
    );
    let end = stats.terminated.expect("the counter ended the run");
    assert_eq!((end.instance, end.time), (0, 3.0));
    assert!(
        end.message
            .as_deref()
            .unwrap_or("")
            .contains("count_max = 6"),
        "{end:?}"
    );
    assert_eq!(stats.end_time, 3.0);
    let t = column(&h, &rows, "time");
    assert_eq!(t.len(), 31, "0 .. 3 s at 0.1 s, the last row at the event");
    assert_eq!(*t.last().unwrap(), 3.0);
    assert_eq!(*column(&h, &rows, "c.count").last().unwrap(), 6.0);
    assert_eq!(*column(&h, &rows, "c.last_event").last().unwrap(), 3.0);
}

#[test]
fn an_event_off_the_grid_ends_the_run_between_communication_points() {
    // Ticks every 0.25 s, the 3rd at 0.75 s inside the step from 0.7 to 0.8.
    let (stats, h, rows) = run(
        "counter_off_grid.toml",
        "stop_time = 2.0\nstep = 0.1\n[instances.c]\nfmu = \"{counter}\"\n\
         [instances.c.parameters]\nperiod = 0.25\ncount_max = 3\n",
    );
    assert_eq!(stats.terminated.unwrap().time, 0.75);
    let t = column(&h, &rows, "time");
    assert_eq!(&t[t.len() - 2..], [0.7000000000000001, 0.75]);
    assert_eq!(*column(&h, &rows, "c.count").last().unwrap(), 3.0);
}

#[test]
fn the_other_instances_make_the_last_step_and_are_in_the_last_row() {
    let (stats, h, rows) = run(
        "counter_and_lag.toml",
        &format!(
            "stop_time = 5.0\nstep = 0.5\n[instances.c]\nfmu = \"{{counter}}\"\n\
             [instances.c.parameters]\ncount_max = 2\n\
             [instances.l]\nfmu = \"{}\"\n[instances.l.parameters]\nu = 1.0\n",
            fixture_fmu("lag").display()
        ),
    );
    assert_eq!(stats.terminated.unwrap().instance, 0);
    assert_eq!(column(&h, &rows, "time"), [0.0, 0.5, 1.0]);
    let y = column(&h, &rows, "l.y");
    assert!((y[2] - (1.0 - (-1.0f64).exp())).abs() < 1e-15, "{y:?}");
}

#[test]
fn run_single_of_an_fmu_that_ends_the_simulation_exits_0_naming_it() {
    let counter = fixture_fmu("counter");
    let csv = scratch().join("single_counter.csv");
    let rrd = scratch().join("single_counter.rrd");
    let o = cli(&args!["run-single", counter, "--csv", csv, "--rrd", rrd]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        err.contains("instance 'counter' (counter) terminated the simulation at t = 3 s"),
        "{err}"
    );
    assert!(err.contains("simulated to t = 3 s"), "{err}");
    let (h, rows) = read_csv(&csv);
    assert_eq!(*column(&h, &rows, "time").last().unwrap(), 3.0);
    for (entity, n) in rrd_sample_counts(&rrd) {
        if entity.ends_with("/count") {
            assert_eq!(n, 31, "{entity}: every row, the last one at 3 s included");
        }
    }
}

#[test]
fn a_sweep_sample_whose_fmu_ends_the_simulation_is_terminated() {
    let p = scenario_file(
        "counter_sweep.toml",
        &with_fixtures(
            "stop_time = 5.0\nstep = 0.1\n[instances.c]\nfmu = \"{counter}\"\n\
             [sweep]\noutputs = [\"final(c.count)\"]\n\
             [[sweep.vary]]\nset = \"c.count_max\"\ngrid = [4, 100]\n",
        ),
    );
    let campaign = Campaign::load(&p).unwrap_or_else(|e| panic!("{e:#}"));
    let rows = campaign
        .run(0..2, 1, &|_| {})
        .unwrap_or_else(|e| panic!("{e:#}"));
    let summary: Vec<(&str, f64)> = rows
        .iter()
        .map(|r| (r.status.as_str(), r.end_time))
        .collect();
    assert_eq!(summary, [("terminated", 2.0), ("ok", 5.0)]);
    assert_eq!(rows[0].values.last(), Some(&4.0), "final(c.count)");
}

#[test]
fn a_bouncing_ball_bounces_inside_the_steps_and_comes_to_rest() {
    let (stats, h, rows) = run(
        "bouncing.toml",
        "stop_time = 3.0\nstep = 0.01\n[instances.b]\nfmu = \"{bouncing}\"\n",
    );
    assert!(stats.terminated.is_none());
    let (x, v) = (column(&h, &rows, "b.h"), column(&h, &rows, "b.v"));
    let bounces = column(&h, &rows, "b.bounces");
    // The first impact, from 1 m at rest: t = sqrt(2/g) = 0.4515 s, inside the step from 0.45.
    let first = bounces.iter().position(|&b| b == 1.0).unwrap();
    assert_eq!(column(&h, &rows, "time")[first], 0.46);
    let tau = (2.0f64 / 9.81).sqrt();
    let up = 0.7 * 9.81 * tau;
    let dt = 0.46 - tau;
    assert!(
        (x[first] - (up * dt - 0.5 * 9.81 * dt * dt)).abs() < 1e-12,
        "{}",
        x[first]
    );
    assert!((v[first] - (up - 9.81 * dt)).abs() < 1e-12, "{}", v[first]);
    assert!(x.iter().all(|&x| x >= 0.0), "never below the floor");
    assert_eq!(*bounces.last().unwrap(), 11.0);
    assert_eq!(
        (*x.last().unwrap(), *v.last().unwrap()),
        (0.0, 0.0),
        "at rest"
    );
}

#[test]
fn every_variable_type_moves_through_its_own_functions() {
    let (_, h, rows) = run(
        "types.toml",
        "stop_time = 0.3\nstep = 0.1\n\
         [instances.t]\nfmu = \"{types}\"\nrecord = [\"@outputs\", \"@inputs\", \"@parameters\"]\n\
         [instances.t.parameters]\nreal_param = -0.25\nint_param = 7\nbool_param = false\n\
         level_param = 1\ntext_param = \"αβγ\"\ntext_in = \"xy\"\n\
         [[events]]\ntime = 0.1\nset = \"t.real_in\"\nvalue = 2.0\n\
         [[events]]\ntime = 0.1\nset = \"t.int_in\"\nvalue = -3\n\
         [[events]]\ntime = 0.2\nset = \"t.bool_in\"\nvalue = true\n\
         [[events]]\ntime = 0.2\nset = \"t.level_in\"\nvalue = 3\n\
         [[events]]\ntime = 0.2\nset = \"t.real_param\"\nvalue = 1.0\n",
    );
    let col = |n: &str| column(&h, &rows, &format!("t.{n}"));
    assert_eq!(col("real_out"), [-0.25, 1.75, 3.0, 3.0]);
    assert_eq!(col("int_out"), [0.0, -21.0, -21.0, -21.0]);
    assert_eq!(col("bool_out"), [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(col("level_out"), [1.0, 1.0, 3.0, 3.0]);
    // "αβγ" is 6 bytes of UTF-8, then "xy".
    assert_eq!(col("text_length"), [8.0; 4]);
}

#[test]
fn a_model_reads_its_resources_through_the_resource_location() {
    let (_, h, rows) = run(
        "resource.toml",
        "stop_time = 2.0\nstep = 0.05\n[instances.r]\nfmu = \"{resource}\"\n",
    );
    let (t, y) = (column(&h, &rows, "time"), column(&h, &rows, "r.y"));
    assert_eq!(column(&h, &rows, "r.rows"), vec![4.0; t.len()]);
    let table = [(0.0, 1.5), (0.35, -2.25), (1.0, 4.0), (1.5, 0.125)];
    for (t, y) in t.iter().zip(&y) {
        let want = table.iter().rev().find(|r| r.0 <= t + 1e-12).unwrap().1;
        assert_eq!(*y, want, "t = {t}");
    }
}

#[test]
fn initialization_moves_values_along_a_feedthrough_chain_declared_backwards() {
    // c <- b <- a, declared in the opposite order: at t0 every output already holds the chain's
    // value, which needs the exchange in Initialization Mode in dependency order.
    let (_, h, rows) = run(
        "chain.toml",
        "stop_time = 0.2\nstep = 0.1\n\
         connections = [\"b.y -> c.u\", \"a.y -> b.u\"]\n\
         [instances.c]\nfmu = \"{chain}\"\n[instances.c.parameters]\nk = 0.5\n\
         [instances.b]\nfmu = \"{chain}\"\n[instances.b.parameters]\nk = 1.5\nb = -1.0\n\
         [instances.a]\nfmu = \"{chain}\"\n[instances.a.parameters]\nu = 2.0\n\
         [[events]]\ntime = 0.1\nset = \"a.u\"\nvalue = -1.0\n",
    );
    let chain = |u: f64| {
        let a = 2.0 * u + 0.5;
        let b = 3.0 * a - 1.0;
        (a, b, 1.0 * b + 0.5)
    };
    for (row, u) in [(0, 2.0), (1, -1.0), (2, -1.0)] {
        let (a, b, c) = chain(u);
        assert_eq!(column(&h, &rows, "a.y")[row], a);
        assert_eq!(column(&h, &rows, "b.y")[row], b);
        assert_eq!(column(&h, &rows, "c.y")[row], c, "row {row}");
        assert_eq!(column(&h, &rows, "c.z")[row], c - b);
    }
}
