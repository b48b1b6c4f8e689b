//! OceanCurrent through the safe instance API: the profile read at the depth set between steps,
//! the shear, the tide and its reversal, the Gauss–Markov statistics at two communication steps,
//! seeds, and parameters refused with their names.

use auv_ocean::OceanCurrent;
use fmi2::instance::Instance;
use fmi2::testing::{get_real as get, set_value as set};
use std::f64::consts::PI;

fn initialized(settings: &[(&str, f64)]) -> Instance<OceanCurrent> {
    fmi2::testing::initialized(settings).unwrap()
}

/// An instance initialized for an experiment that starts at `t0`.
fn starting_at(t0: f64, settings: &[(&str, f64)]) -> Instance<OceanCurrent> {
    use fmi2::Model;
    let logger = fmi2::Logger::new(None, std::ptr::null_mut(), "test", false);
    let guid = fmi2::description::guid(&OceanCurrent::INFO, OceanCurrent::VARIABLES);
    let mut c = Instance::<OceanCurrent>::new(logger, fmi2::types::CO_SIMULATION, &guid).unwrap();
    fmi2::testing::set_by_name(&mut c, settings).unwrap();
    c.setup_experiment(t0, None).unwrap();
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    c
}

const THREE_POINTS: &[(&str, f64)] = &[
    ("points", 3.0),
    ("depth[1]", 0.0),
    ("depth[2]", 10.0),
    ("depth[3]", 30.0),
    ("speed[1]", 0.5),
    ("speed[2]", 0.3),
    ("speed[3]", 0.1),
    ("direction[1]", 0.0),
    ("direction[2]", 1.0),
    ("direction[3]", 3.0),
    // Unused rows: beyond `points`, never read (and not sorted).
    ("depth[4]", -5.0),
    ("speed[4]", 9.0),
];

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}

#[test]
fn the_profile_is_read_at_the_depth_set_between_steps() {
    let mut c = initialized(THREE_POINTS);
    let mut t = 0.0;
    for (z, speed, direction) in [
        (-3.0, 0.5, 0.0),
        (0.0, 0.5, 0.0),
        (5.0, 0.4, 0.5),
        (20.0, 0.2, 2.0),
        (30.0, 0.1, 3.0),
        (400.0, 0.1, 3.0),
    ] {
        set(&mut c, "z", z);
        assert!(close(get(&mut c, "current_speed"), speed), "z = {z}");
        assert!(
            close(get(&mut c, "current_direction"), direction),
            "z = {z}"
        );
        // A step holds the depth the master set.
        c.do_step(t, 0.5).unwrap();
        t += 0.5;
        assert!(
            close(get(&mut c, "current_speed"), speed),
            "z = {z} after a step"
        );
    }
    set(&mut c, "x", 1e4);
    set(&mut c, "y", -1e4);
    assert!(
        close(get(&mut c, "current_speed"), 0.1),
        "horizontally uniform"
    );
    assert_eq!(get(&mut c, "current_w"), 0.0);
}

#[test]
fn initialization_reads_the_depth_too() {
    let mut c = fmi2::testing::in_initialization::<OceanCurrent>(THREE_POINTS).unwrap();
    set(&mut c, "z", 20.0);
    assert!(close(get(&mut c, "current_speed"), 0.2));
    c.exit_initialization_mode().unwrap();
    assert!(close(get(&mut c, "current_direction"), 2.0));
}

#[test]
fn shear_vertical_current_and_a_reversal_below_the_crossing() {
    let mut c = initialized(&[
        ("depth[1]", 5.0),
        ("speed[1]", 0.4),
        ("direction[1]", 0.5),
        ("shear", -0.01),
        ("vertical_current", 0.02),
    ]);
    set(&mut c, "z", 25.0);
    assert!(close(get(&mut c, "current_speed"), 0.2));
    assert!(close(get(&mut c, "current_direction"), 0.5));
    // 0.4 − 0.01·(65 − 5) = −0.2: 0.2 m/s the other way.
    set(&mut c, "z", 65.0);
    assert!(close(get(&mut c, "current_speed"), 0.2));
    assert!(close(get(&mut c, "current_direction"), 0.5 + PI));
    assert_eq!(get(&mut c, "current_w"), 0.02);
}

#[test]
fn the_tide_runs_from_the_first_communication_point() {
    let (amplitude, period, phase) = (0.3, 40.0, 0.25);
    let t0 = 100.0;
    let mut c = starting_at(
        t0,
        &[
            ("speed[1]", 0.1),
            ("tide_amplitude", amplitude),
            ("tide_period", period),
            ("tide_phase", phase),
        ],
    );
    let h = 0.7;
    let mut reversed = 0;
    for k in 0..200 {
        let t = t0 + k as f64 * h;
        let s = 0.1 + amplitude * (2.0 * PI * (t - t0) / period + phase).sin();
        assert!(close(get(&mut c, "tide"), s - 0.1), "t = {t}");
        assert!(close(get(&mut c, "current_speed"), s.abs()), "t = {t}");
        let flipped = if s < 0.0 { PI } else { 0.0 };
        assert_eq!(get(&mut c, "current_direction"), flipped, "t = {t}");
        reversed += (s < 0.0) as usize;
        c.do_step(t, h).unwrap();
    }
    assert!(
        reversed > 20,
        "the ebb reverses the current ({reversed} points)"
    );
}

/// Variance and autocorrelation at lag `tau` of the speed perturbation, from runs of
/// `duration` seconds with the seeds `seeds`, each in steps of `h`.
fn statistics(h: f64, duration: f64, seeds: std::ops::Range<i32>) -> (f64, f64) {
    let (sigma, tau) = (0.2, 10.0);
    let lag = (tau / h).round() as usize;
    let (mut sq, mut cross, mut n) = (0.0, 0.0, 0.0);
    for seed in seeds {
        let mut c = initialized(&[
            ("speed_sigma", sigma),
            ("speed_time_constant", tau),
            ("direction_sigma", 0.5),
            ("seed", seed as f64),
        ]);
        let steps = (duration / h).round() as usize;
        let mut path = Vec::with_capacity(steps + 1);
        path.push(get(&mut c, "speed_perturbation"));
        for k in 0..steps {
            c.do_step(k as f64 * h, h).unwrap();
            path.push(get(&mut c, "speed_perturbation"));
        }
        for k in 0..path.len() - lag {
            sq += path[k] * path[k];
            cross += path[k] * path[k + lag];
            n += 1.0;
        }
    }
    (sq / n / (sigma * sigma), cross / sq)
}

/// The same process at communication steps of 0.5 s and 5 s: the variance is σ² and the
/// autocorrelation after one time constant e⁻¹ = 0.368 at both, within the sampling error of
/// 5 runs of 2000 time constants each (standard errors ≈ 2 % on the variance, 0.015 on the
/// correlation).
#[test]
fn gauss_markov_statistics_do_not_depend_on_the_communication_step() {
    for h in [0.5, 5.0] {
        let (variance, rho) = statistics(h, 20_000.0, 1..6);
        eprintln!("h = {h}: variance / σ² = {variance:.4}, ρ(τ) = {rho:.4}");
        assert!(
            (variance - 1.0).abs() < 0.06,
            "h = {h}: variance / σ² = {variance}"
        );
        assert!((rho - (-1f64).exp()).abs() < 0.045, "h = {h}: ρ(τ) = {rho}");
    }
}

#[test]
fn the_first_values_are_drawn_from_the_stationary_law() {
    let sigma = 0.3;
    // In Initialization Mode every read initializes anew from the values set.
    let mut c =
        fmi2::testing::in_initialization::<OceanCurrent>(&[("direction_sigma", sigma)]).unwrap();
    let values: Vec<f64> = (0..4000)
        .map(|seed| {
            set(&mut c, "seed", seed as f64);
            get(&mut c, "direction_perturbation")
        })
        .collect();
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let std = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    assert!(mean.abs() < 0.02, "mean {mean}");
    assert!((std / sigma - 1.0).abs() < 0.04, "std {std}");
}

#[test]
fn equal_seeds_give_equal_runs() {
    let run = |seed: f64| {
        let mut c = initialized(&[
            ("speed_sigma", 0.1),
            ("direction_sigma", 0.1),
            ("seed", seed),
        ]);
        (0..50)
            .map(|k| {
                c.do_step(k as f64, 1.0).unwrap();
                [
                    get(&mut c, "current_speed"),
                    get(&mut c, "current_direction"),
                ]
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(run(3.0), run(3.0));
    assert_ne!(run(3.0), run(4.0));
}

#[test]
fn parameters_are_checked_with_their_names() {
    let refusal = |settings: &[(&str, f64)]| {
        fmi2::testing::initialized::<OceanCurrent>(settings)
            .err()
            .expect("refused")
    };
    let e = refusal(&[("points", 3.0), ("depth[2]", 10.0), ("depth[3]", 10.0)]);
    assert!(
        e.contains("depth[3] = 10 is not below depth[2] = 10"),
        "{e}"
    );
    for (name, x, why) in [
        ("speed_sigma", -0.1, "is outside [0, inf]"),
        ("direction_sigma", -1e-9, "is outside [0, inf]"),
        ("speed_time_constant", 0.0, "must be > 0"),
        ("direction_time_constant", -5.0, "must be > 0"),
        ("tide_period", 0.0, "must be > 0"),
        ("points", 0.0, "is outside [1, 16]"),
        ("points", 17.0, "is outside [1, 16]"),
    ] {
        let e = refusal(&[(name, x)]);
        assert!(
            e.contains(&format!("parameter {name} = {x} {why}")),
            "{name}: {e}"
        );
    }
}
