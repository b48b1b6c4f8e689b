//! The ModelFollowingAutopilot with the AuvPlant through the master: the shipped seed 000
//! scenarios (dive with feedback, predictor only, speed study) and `design mfc`.
//! The figures are printed (`cargo test -p auv-harness --test it mfc:: -- --nocapture`) for
//! the speed-study table of docs/design.md.

use crate::common;
use auv_harness::cli::run_with_sinks;
use auv_harness::design::mfc::{design, MfcArgs};
use auv_harness::master::Master;
use auv_harness::package;
use auv_harness::scenario::Scenario;
use common::*;

struct Run {
    time: Vec<f64>,
    z: Vec<f64>,
    z_model: Vec<f64>,
    u: Vec<f64>,
    planes: Vec<Vec<f64>>,
    rudder: Vec<f64>,
}

impl Run {
    fn peak_tracking(&self) -> f64 {
        self.z
            .iter()
            .zip(&self.z_model)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }
    fn final_depth(&self) -> f64 {
        *self.z.last().unwrap()
    }
    /// Within 0.5 m of the 100 ft target over the last 40 s, and every command in `commands`
    /// within the ±0.6 rad stops.
    fn assert_holds_target<'a>(&'a self, commands: impl Iterator<Item = &'a Vec<f64>>) {
        let n = self.time.len();
        let hold_from = self
            .time
            .iter()
            .position(|&t| t >= self.time[n - 1] - 40.0)
            .unwrap();
        for k in hold_from..n {
            assert!(
                (self.z[k] - TARGET).abs() <= 0.5,
                "t = {}: z = {} not within 0.5 m of {TARGET}",
                self.time[k],
                self.z[k]
            );
        }
        for p in commands {
            assert!(
                p.iter().all(|v| v.abs() <= 0.6 + 1e-12),
                "plane stop ±0.6 rad"
            );
        }
    }
}

fn run(file: &str) -> Run {
    let sc = Scenario::load(&package::workspace_root().join("scenarios").join(file)).unwrap();
    run_scenario(file, sc)
}

fn run_scenario(file: &str, sc: Scenario) -> Run {
    let mut m = Master::from_scenario(&sc, &package::ensure_project_fmu, None)
        .unwrap_or_else(|e| panic!("{file}: {e:#}"));
    let csv = scratch().join(file.replace(".toml", ".csv"));
    run_with_sinks(&mut m, None, Some(&csv), &sc.metrics)
        .unwrap_or_else(|e| panic!("{file}: {e:#}"));
    let (h, rows) = read_csv(&csv);
    let c = |n: &str| column(&h, &rows, n);
    let r = Run {
        time: c("time"),
        z: c("plant.z"),
        z_model: c("mfc.z_model"),
        u: c("plant.u"),
        planes: [
            "plant.delta_s_cmd",
            "plant.delta_bp_cmd",
            "plant.delta_bs_cmd",
        ]
        .iter()
        .map(|n| c(n))
        .collect(),
        rudder: c("plant.delta_r_cmd"),
    };
    assert_eq!(
        *r.time.last().unwrap(),
        sc.stop_time,
        "{file} runs to its end"
    );
    r
}

const TARGET: f64 = 30.48;

#[test]
fn dive_with_feedback_reaches_and_holds_100_ft_and_tracks_three_times_better() {
    let fb = run("dive_mfc.toml");
    let pred = run("dive_predictor_only.toml");
    // Reaches 30.48 m ± 0.5 m and holds it over the last 40 s.
    fb.assert_holds_target(fb.planes.iter());
    let (e_fb, e_pred) = (fb.peak_tracking(), pred.peak_tracking());
    let u0 = pred.u[0];
    let umin = pred.u.iter().cloned().fold(f64::INFINITY, f64::min);
    println!(
        "dive_mfc: final depth {:.3} m, peak |z - z_model| {e_fb:.3} m",
        fb.final_depth()
    );
    println!(
        "dive_predictor_only: final depth {:.3} m (model {:.3} m), peak |z - z_model| {e_pred:.3} m, speed {u0:.3} -> min {umin:.3} m/s ({:.1} % lost)",
        pred.final_depth(),
        pred.z_model.last().unwrap(),
        100.0 * (u0 - umin) / u0
    );
    assert!(
        e_fb <= e_pred / 3.0,
        "peak tracking error with feedback {e_fb} must be at most a third of the predictor's {e_pred}"
    );
    // The predictor alone falls short (the model does not lose speed, the vehicle does).
    assert!(pred.final_depth() < TARGET - 0.5, "{}", pred.final_depth());
}

#[test]
fn thirty_state_dive_reaches_and_holds_100_ft() {
    let fb = run("dive_mfc_30state.toml");
    println!(
        "dive_mfc, design_states = 30: final depth {:.3} m, peak |z - z_model| {:.3} m, max |delta_r_cmd| {:.2e} rad",
        fb.final_depth(),
        fb.peak_tracking(),
        fb.rudder.iter().fold(0.0f64, |m, v| m.max(v.abs()))
    );
    fb.assert_holds_target(fb.planes.iter().chain([&fb.rudder]));
}

#[test]
fn speed_study_runs_to_the_end() {
    println!("| vehicle speed | final depth [m] | final depth error [m] | peak abs(z - z_model) [m] | min u [m/s] |");
    for (fps, file) in [
        (3, "dive_mfc_speed_3fps.toml"),
        (6, "dive_mfc.toml"),
        (12, "dive_mfc_speed_12fps.toml"),
        (30, "dive_mfc_speed_30fps.toml"),
    ] {
        let r = run(file);
        let umin = r.u.iter().cloned().fold(f64::INFINITY, f64::min);
        println!(
            "| {fps} ft/s | {:.3} | {:+.3} | {:.3} | {umin:.3} |",
            r.final_depth(),
            r.final_depth() - TARGET,
            r.peak_tracking()
        );
        assert!(r.z.iter().all(|z| z.is_finite()));
        for p in &r.planes {
            assert!(
                p.iter().all(|v| v.abs() <= 0.6 + 1e-12),
                "{file}: plane stop"
            );
        }
    }
}

#[test]
fn design_mfc_prints_a_small_residual_and_stable_poles() {
    let args = MfcArgs {
        speed: 1.8288,
        control_penalty: 1,
        settings: vec![],
    };
    let d = design(&args).unwrap();
    println!(
        "residual {:e} / {:e}, max real part {}",
        d.residual, d.residual19, d.max_real_part
    );
    assert!(d.residual < 1e-9 && d.residual19 < 1e-9);
    assert!(d.max_real_part < 0.0);
    // Nine fed-back poles strictly stable; the three at zero are x y ψ (no gain on them).
    let stable = d.poles.iter().filter(|p| p.0 < -1e-6).count();
    assert_eq!(stable, 9, "{:?}", d.poles);
    assert!(d
        .gains
        .iter()
        .any(|(n, v)| n == "K3_delta_s_q" && *v != 0.0));
    assert!(auv_harness::design::mfc::render(&args, &d).contains("Riccati residual"));
}

#[test]
fn design_mfc_30_state_marks_the_structural_zeros_and_the_fed_back_poles_are_stable() {
    let args = MfcArgs {
        speed: 1.8288,
        control_penalty: 2,
        settings: vec![("design_states".to_string(), 30.0)],
    };
    let d = design(&args).unwrap();
    println!(
        "30-state: residual {:e} / {:e}, max fed-back real part {} (applied rows {})",
        d.residual, d.residual19, d.max_real_part, d.applied_max_real_part
    );
    assert_eq!(d.states, 30);
    assert!(d.residual < 1e-9 && d.residual19 < 1e-9);
    assert_eq!(d.structural_zeros, 3);
    assert!(d.max_real_part < 0.0 && d.applied_max_real_part < 0.0);
    assert_eq!(d.fed_back_max_real_part(), d.max_real_part);
    for (p, s) in d.poles.iter().zip(d.structural()) {
        assert_eq!(s, p.0.hypot(p.1) < 1e-6, "{p:?}");
    }
    let text = auv_harness::design::mfc::render(&args, &d);
    print!("{text}");
    assert_eq!(text.matches("structural zero (x y psi").count(), 3);
    assert_eq!(text.matches("fed back, stable").count(), 9);
    assert!(text.contains("30-state composite"));
}
