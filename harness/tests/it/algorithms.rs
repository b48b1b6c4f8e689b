//! The master's two algorithms on a real algebraic loop: the gain fixture (`ctrl`, y = k·u)
//! and the feedlag fixture (`plant`, y = x + d·u, τ·x' = u + b − x) coupled both ways, each
//! output depending directly on the input the other drives. The CSV is compared with the
//! recursions each algorithm means, written out here.

use crate::common::*;

const K: f64 = 0.5;
const D: f64 = 0.4;
const B: f64 = 1.0;
const TAU: f64 = 0.3;
const H: f64 = 0.1;
const STEPS: usize = 20;

fn ring(algorithm: Option<&str>) -> String {
    let algorithm = algorithm
        .map(|a| format!("algorithm = \"{a}\"\n"))
        .unwrap_or_default();
    format!(
        r#"stop_time = 2.0
step = 0.1
{algorithm}connections = ["plant.y -> ctrl.u", "ctrl.y -> plant.u"]
[instances.ctrl]
fmu = "{{gain}}"
record = ["@outputs", "@inputs"]
[instances.ctrl.parameters]
k = {K:?}
[instances.plant]
fmu = "{{feedlag}}"
record = ["@outputs", "@inputs", "x"]
[instances.plant.parameters]
d = {D:?}
b = {B:?}
tau = {TAU:?}
"#
    )
}

/// One step of the lag from `x` with input `u`, as the fixture computes it.
fn lag(x: f64, u: f64) -> f64 {
    let target = u + B;
    target + (x - target) * (-H / TAU).exp()
}

/// The columns `ctrl.u ctrl.y plant.u plant.y plant.x` of every row, as the master wrote them.
fn run(name: &str, algorithm: Option<&str>) -> Vec<[f64; 5]> {
    let (h, rows) = run_csv_of(name, &ring(algorithm));
    let cols = ["ctrl.u", "ctrl.y", "plant.u", "plant.y", "plant.x"].map(|c| column(&h, &rows, c));
    (0..rows.len())
        .map(|n| [0, 1, 2, 3, 4].map(|c| cols[c][n]))
        .collect()
}

fn run_csv_of(name: &str, text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let p = scenario_file(&format!("{name}.toml"), text);
    let sc = auv_harness::scenario::Scenario::load(&p).unwrap_or_else(|e| panic!("{e:#}"));
    run_to_csv(&sc, &|id| anyhow::bail!("no project FMU {id}"), name)
}

fn assert_rows(got: &[[f64; 5]], want: &[[f64; 5]]) {
    assert_eq!(got.len(), want.len());
    for (n, (g, w)) in got.iter().zip(want).enumerate() {
        for c in 0..5 {
            assert!(
                (g[c] - w[c]).abs() <= 1e-15 * w[c].abs().max(1.0),
                "row {n} column {c}: {g:?} != {w:?}"
            );
        }
    }
}

#[test]
fn gauss_seidel_cuts_the_loop_at_the_input_of_the_first_instance() {
    // The cut is plant.y -> ctrl.u (ctrl comes first): at each point ctrl takes the plant's
    // output of the previous point, the plant takes ctrl's output of this point.
    let mut want = Vec::new();
    let (mut x, mut plant_y) = (0.0, 0.0); // initialization settles at zero
    for _ in 0..=STEPS {
        let ctrl_u = plant_y;
        let ctrl_y = K * ctrl_u;
        let plant_u = ctrl_y;
        plant_y = x + D * plant_u;
        want.push([ctrl_u, ctrl_y, plant_u, plant_y, x]);
        x = lag(x, plant_u);
    }
    assert!(
        want[STEPS][3] > 0.5,
        "the bias drives the loop: {:?}",
        want[STEPS]
    );
    assert_rows(&run("ring_gs", None), &want);
    assert_rows(&run("ring_gs_named", Some("gauss-seidel")), &want);
}

#[test]
fn jacobi_steps_every_instance_on_the_previous_points_values() {
    // Outputs are read before any input is written, and so is the row: an input column shows
    // the value the instance stepped on to get here, as libcosim's observers show it.
    let mut want = Vec::new();
    let (mut x, mut ctrl_u, mut plant_u) = (0.0, 0.0, 0.0);
    for _ in 0..=STEPS {
        let ctrl_y = K * ctrl_u;
        let plant_y = x + D * plant_u;
        want.push([ctrl_u, ctrl_y, plant_u, plant_y, x]);
        (ctrl_u, plant_u) = (plant_y, ctrl_y);
        x = lag(x, plant_u);
    }
    let got = run("ring_jacobi", Some("jacobi"));
    assert_rows(&got, &want);
    let gs = run("ring_gs_vs_jacobi", None);
    assert!(
        (got[STEPS][3] - gs[STEPS][3]).abs() > 1e-3,
        "the two algorithms differ on a loop"
    );
}

#[test]
fn the_summary_names_the_connections_gauss_seidel_delays() {
    let p = scenario_file("ring_summary.toml", &ring(None));
    let out = auv_cosim(&scratch(), &["run", p.to_str().unwrap(), "--no-rrd"]);
    let err = stderr(&out);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("algebraic loops cut by a one-step delay on plant.y -> ctrl.u"),
        "{err}"
    );
    let p = scenario_file("ring_summary_jacobi.toml", &ring(Some("jacobi")));
    let out = auv_cosim(&scratch(), &["run", p.to_str().unwrap(), "--no-rrd"]);
    let err = stderr(&out);
    assert!(out.status.success(), "{err}");
    assert!(!err.contains("one-step delay"), "{err}");
}

#[test]
fn an_algorithm_the_master_does_not_run_is_an_error_naming_the_ones_it_does() {
    let text = ring(Some("ecco"));
    let p = scenario_file("ring_ecco.toml", &text);
    let e = auv_harness::scenario::Scenario::load(&p).unwrap_err();
    assert_scenario_error(
        &format!("{e:#}"),
        "ring_ecco.toml",
        3,
        &["algorithm 'ecco'", "\"gauss-seidel\" and \"jacobi\""],
    );
}

#[test]
fn the_algorithm_travels_through_an_exported_ssp() {
    use auv_harness::scenario::{Algorithm, Scenario};
    use auv_harness::ssp::{self, export};
    for (name, algorithm) in [("ring_ssp_gs", None), ("ring_ssp_jacobi", Some("jacobi"))] {
        let sc = Scenario::load(&scenario_file(&format!("{name}.toml"), &ring(algorithm))).unwrap();
        let out = scratch().join(format!("{name}.ssp"));
        let sys = export::System::new(&sc, &|id| anyhow::bail!("no project FMU {id}")).unwrap();
        export::write_ssp(&sys, &out).unwrap();
        let (back, _guard) = ssp::load_scenario(&out).unwrap();
        let want = if algorithm.is_some() {
            Algorithm::Jacobi
        } else {
            Algorithm::GaussSeidel
        };
        assert_eq!((sc.algorithm, back.algorithm), (want, want), "{name}");
        let resolve = |id: &str| anyhow::bail!("no project FMU {id}");
        let a = run_to_csv(&sc, &resolve, &format!("{name}_toml"));
        let b = run_to_csv(&back, &resolve, &format!("{name}_back"));
        assert_eq!(a, b, "{name}: the run through SSP differs");
    }
}

/// The loop as an OSP-IS folder (tests/fixtures/osp/ring): one VariableGroupConnection of the
/// two fixtures' nested Force/LinearVelocity groups, the built fixtures copied beside it.
pub fn osp_ring(name: &str) -> std::path::PathBuf {
    let dir = scratch().join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for entry in std::fs::read_dir(fixtures_dir().join("osp/ring")).unwrap() {
        let p = entry.unwrap().path();
        std::fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
    }
    for fixture in ["gain", "feedlag"] {
        std::fs::copy(fixture_fmu(fixture), dir.join(format!("{fixture}.fmu"))).unwrap();
    }
    dir
}

#[test]
fn an_osp_folder_couples_the_loop_through_a_variable_group_as_the_jacobi_toml_does() {
    use auv_harness::scenario::Algorithm;
    let dir = osp_ring("osp_ring");
    let (sc, _) = auv_harness::ssp::load_scenario(&dir).unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(
        sc.algorithm,
        Algorithm::Jacobi,
        "fixedStep is libcosim's Jacobi"
    );
    let mut links: Vec<String> = sc
        .connections
        .iter()
        .map(|c| format!("{} -> {}", c.from, c.to))
        .collect();
    links.sort();
    assert_eq!(links, ["ctrl.y -> plant.u", "plant.y -> ctrl.u"]);
    let resolve = |id: &str| anyhow::bail!("no project FMU {id}");
    let (h, rows) = run_to_csv(&sc, &resolve, "osp_ring");
    let (h0, rows0) = run_csv_of("osp_ring_toml", &ring(Some("jacobi")));
    assert_eq!(rows.len(), STEPS + 1);
    for name in ["ctrl.y", "plant.y"] {
        let (a, b) = (column(&h, &rows, name), column(&h0, &rows0, name));
        assert!(
            a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()),
            "{name}: {a:?} {b:?}"
        );
    }
    assert!(
        column(&h, &rows, "plant.y")[STEPS] > 0.5,
        "the bias drives the loop"
    );
}

#[test]
fn a_variable_group_connection_needs_groups_of_the_same_shape() {
    let dir = osp_ring("osp_ring_bad");
    let md = dir.join("feedlag_OspModelDescription.xml");
    let text = std::fs::read_to_string(&md).unwrap();
    std::fs::write(&md, text.replace("<Variable ref=\"y\"/>", "")).unwrap();
    let e = format!("{:#}", auv_harness::ssp::load_scenario(&dir).unwrap_err());
    assert_scenario_error(
        &e,
        "OspSystemStructure.xml",
        34,
        &["ctrl:velocity has 1 variables", "plant:velocity has 0"],
    );
    std::fs::remove_file(&md).unwrap();
    let e = format!("{:#}", auv_harness::ssp::load_scenario(&dir).unwrap_err());
    assert!(e.contains("no feedlag_OspModelDescription.xml"), "{e}");
}
