//! The OceanCurrent FMU behind AuvPlant (`scenarios/dive_mfc_current.toml`): the wiring has no
//! algebraic loop (the plant's position does not depend on its inputs, the current depends on
//! the depth alone), the current is read at the depth of the same communication point, and the
//! water's own acceleration, which AuvPlant leaves out, is negligible for the shipped settings.

use crate::common;
use auv_harness::importer::Fmu;
use auv_harness::master::Master;
use auv_harness::package;
use auv_harness::scenario::{Scenario, Value};
use common::*;
use std::path::PathBuf;

fn dive_mfc_current() -> PathBuf {
    package::workspace_root().join("scenarios/dive_mfc_current.toml")
}

/// The names an output of `fmu` depends on directly.
fn dependencies(fmu: &str, output: &str) -> Vec<String> {
    let f = Fmu::load(&package::ensure_project_fmu(fmu).unwrap()).unwrap();
    let md = &f.md;
    let u = md
        .outputs
        .iter()
        .find(|u| md.variables[u.variable].name == output)
        .unwrap_or_else(|| panic!("{fmu} has no output {output}"));
    let deps = u.dependencies.as_ref().expect("declared");
    deps.iter().map(|&i| md.variables[i].name.clone()).collect()
}

#[test]
fn the_wiring_has_no_algebraic_loop() {
    for v in ["x", "y", "z"] {
        assert!(
            dependencies("AuvPlant", v).is_empty(),
            "AuvPlant.{v} is a state"
        );
    }
    for v in ["current_speed", "current_direction"] {
        assert_eq!(dependencies("OceanCurrent", v), ["z"], "OceanCurrent.{v}");
    }
    assert!(dependencies("OceanCurrent", "current_w").is_empty());
    let sc = Scenario::load(&dive_mfc_current()).unwrap();
    let shipped = Master::from_scenario(&sc, &package::ensure_project_fmu, Some(0.1))
        .unwrap_or_else(|e| panic!("the shipped wiring is refused: {e:#}"));
    assert!(
        shipped.delayed_connections().is_empty(),
        "the shipped wiring needs no delay: {:?}",
        shipped.delayed_connections()
    );
    // The same analysis finds a real loop: the field's speed fed back as its depth through a
    // StateSpace block with direct feedthrough (y = D u), which the master cuts with a
    // one-step delay that it names.
    let looped = "stop_time = 1.0\nstep = 0.1\n\
                  connections = [\"a.current_speed -> d.u[1]\", \"d.y[1] -> a.z\"]\n\
                  [instances.a]\nfmu = \"OceanCurrent\"\n\
                  [instances.d]\nfmu = \"StateSpace\"\n[instances.d.parameters]\n\
                  nu = 1\nny = 1\n\"D[1,1]\" = 2.0\n";
    let path = scratch().join("looped.toml");
    std::fs::write(&path, looped).unwrap();
    let sc = Scenario::load(&path).unwrap();
    let looped = Master::from_scenario(&sc, &package::ensure_project_fmu, None)
        .unwrap_or_else(|e| panic!("a loop is cut, not refused: {e:#}"));
    assert_eq!(
        looped.delayed_connections().len(),
        1,
        "{:?}",
        looped.delayed_connections()
    );
}

/// The profile of dive_mfc_current.toml at depth `z`: speed and direction (3 points).
fn profile(z: f64) -> (f64, f64) {
    let pts = [
        (0.0, 0.4, std::f64::consts::PI),
        (10.0, 0.35, std::f64::consts::PI),
        (40.0, 0.1, std::f64::consts::PI - 0.8),
    ];
    if z <= pts[0].0 {
        return (pts[0].1, pts[0].2);
    }
    for w in pts.windows(2) {
        if z <= w[1].0 {
            let f = (z - w[0].0) / (w[1].0 - w[0].0);
            return (
                w[0].1 + f * (w[1].1 - w[0].1),
                w[0].2 + f * (w[1].2 - w[0].2),
            );
        }
    }
    (pts[2].1, pts[2].2)
}

#[test]
fn the_plant_gets_the_current_at_its_depth_of_the_same_step() {
    let sc = Scenario::load(&dive_mfc_current()).unwrap();
    let (h, rows) = run_to_csv(&sc, &package::ensure_project_fmu, "dive_mfc_current");
    let col = |n: &str| column(&h, &rows, n);
    let (z, speed, direction) = (
        col("plant.z"),
        col("plant.current_speed"),
        col("plant.current_direction"),
    );
    let (ds, dd) = (
        col("ocean.speed_perturbation"),
        col("ocean.direction_perturbation"),
    );
    for k in 0..rows.len() {
        let (s, d) = profile(z[k]);
        assert!(
            (speed[k] - (s + ds[k])).abs() < 1e-12,
            "row {k}: {} vs {}",
            speed[k],
            s + ds[k]
        );
        assert!((direction[k] - (d + dd[k])).abs() < 1e-12, "row {k}");
    }
    assert!(z[rows.len() - 1] > 30.0, "the dive reaches its depth");
    assert!(
        speed[0] > 0.35 && speed[rows.len() - 1] < 0.2,
        "through the shear"
    );
}

/// Peak |z − z_model|, the depth and pitch series of the dive with the drift's σ set to
/// `(speed, direction)`.
fn dive_with_drift(sigma: (f64, f64), file: &str) -> (f64, Vec<f64>, Vec<f64>) {
    let mut sc = Scenario::load(&dive_mfc_current()).unwrap();
    sc.set_start_value("ocean.speed_sigma", Value::Float(sigma.0))
        .unwrap();
    sc.set_start_value("ocean.direction_sigma", Value::Float(sigma.1))
        .unwrap();
    let (h, rows) = run_to_csv(&sc, &package::ensure_project_fmu, file);
    let col = |n: &str| column(&h, &rows, n);
    let peak = col("depth_error")
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    (peak, col("plant.z"), col("plant.theta"))
}

/// The water's acceleration ∂v_c/∂t at a fixed point comes from the drift alone here (no tide;
/// a steady profile has none). For a current uniform in space that term is what makes depth
/// and pitch independent of the current's changes in time, so the drift's whole effect on
/// depth and pitch is the size of the term AuvPlant leaves out: compared against the same dive
/// without drift, at the shipped σ and at the largest σ montecarlo_sea.toml draws.
#[test]
fn the_drift_and_so_the_water_acceleration_barely_moves_the_dive() {
    let (still, z0, theta0) = dive_with_drift((0.0, 0.0), "no_drift");
    for (sigma, depth_tol, pitch_tol, peak_tol) in [
        ((0.02, 0.05), 0.02, 0.004, 0.02),
        ((0.05, 0.1), 0.05, 0.01, 0.05),
    ] {
        let (peak, z, theta) = dive_with_drift(sigma, &format!("drift_{}", sigma.0));
        let dz = z
            .iter()
            .zip(&z0)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let dtheta = theta
            .iter()
            .zip(&theta0)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        eprintln!(
            "drift sigma = {sigma:?}: peak |z - z_model| {peak:.4} m (no drift {still:.4} m); \
             max |dz| {dz:.4} m, max |dtheta| {:.4} deg",
            dtheta.to_degrees()
        );
        assert!(dz < depth_tol, "{sigma:?}: depth moved {dz} m");
        assert!(dtheta < pitch_tol, "{sigma:?}: pitch moved {dtheta} rad");
        assert!(
            (peak - still).abs() < peak_tol,
            "{sigma:?}: peak {peak} vs {still}"
        );
    }
}
