//! LqgAutopilot through the safe instance API: seed 001 ch. VI gains read back as
//! calculatedParameters, closed loops with the discrete prototype model, bad parameters.

use auv_design::autopilot::lqg as design;
use auv_design::testing::assert_printed;
use auv_design::{zoh, DMatrix};
use auv_lqg::LqgAutopilot;
use fmi2::instance::Instance;
use fmi2::testing::{get_real as get, set_by_name, set_value as set};

const FT: f64 = 0.3048;

enum Set {
    R(&'static str, f64),
    B(&'static str, bool),
    I(&'static str, i32),
}
use Set::*;

/// The settings as the numbers `fmi2::testing` takes (Booleans and Integers as numbers).
fn numbers(settings: &[Set]) -> Vec<(&'static str, f64)> {
    settings
        .iter()
        .map(|s| match *s {
            R(n, x) => (n, x),
            B(n, b) => (n, if b { 1.0 } else { 0.0 }),
            I(n, k) => (n, k as f64),
        })
        .collect()
}

fn instance(settings: &[Set]) -> Instance<LqgAutopilot> {
    fmi2::testing::in_initialization(&numbers(settings)).unwrap()
}

fn init(settings: &[Set]) -> Instance<LqgAutopilot> {
    let mut p = instance(settings);
    p.exit_initialization_mode().unwrap();
    p
}

fn init_error(settings: &[Set]) -> String {
    let mut p = instance(settings);
    p.exit_initialization_mode().unwrap_err().message
}

/// Seed 001 ch. VI inputs in SI at the interface: 2.1 ft/s, L = 28 in, MD = 0.1289,
/// MQ = -0.15, Iyy = 0.072, B x 1.5, Q = I, R = 1, depth output 3.08 per ft, 0.2 s.
fn seed001(disturbance: bool) -> Vec<Set> {
    vec![
        I("model_form", 1),
        R("speed", 2.1 * FT),
        R("hull_length", 28.0 / 12.0 * FT),
        R("MD", 0.1289),
        R("MQ", -0.15),
        R("Iyy", 0.072),
        R("b_scale", 1.5),
        R("length_unit", FT),
        R("depth_gain", 3.08),
        R("Q_1", 1.0),
        R("Q_2", 1.0),
        R("Q_3", 1.0),
        R("R", 1.0),
        R("observer_pole_1", 0.3),
        R("observer_pole_2", 0.31),
        R("observer_pole_3", 0.32),
        R("observer_pole_4", 0.33),
        R("sample_time", 0.2),
        B("use_disturbance_observer", disturbance),
    ]
}

#[test]
fn calculated_parameters_reproduce_seed001_ch6() {
    // Read during initialization mode (calculatedParameters are available there) and after.
    let mut p = instance(&seed001(false));
    let k1_init = get(&mut p, "K_1");
    p.exit_initialization_mode().unwrap();
    assert_eq!(k1_init, get(&mut p, "K_1"));
    assert_printed("K_1", get(&mut p, "K_1"), 1.0429, 4);
    // k2: auv-design gets 2.573256 (see fmu/design/tests/it/seed001.rs): one unit of the last digit.
    assert!((get(&mut p, "K_2") - 2.5732).abs() <= 1e-4, "K_2");
    assert_printed("K_3", get(&mut p, "K_3"), -0.7562, 4);
    assert_printed("N", get(&mut p, "N"), -0.2455, 4);
    for (name, printed) in [("L_1", -0.298), ("L_2", -0.653), ("L_3", 0.571)] {
        assert_printed(name, get(&mut p, name), printed, 3);
    }
    assert_eq!(get(&mut p, "L_4"), 0.0);
    assert_eq!(get(&mut p, "M"), 0.0);
    // The discretized model: Asys and 1.5 Bsys of ch. VI.
    assert_printed("Ad[1,1]", get(&mut p, "Ad[1,1]"), 0.6873, 4);
    assert_printed("Ad[3,2]", get(&mut p, "Ad[3,2]"), -0.42, 4);
    assert_printed("Bd[1]", get(&mut p, "Bd[1]"), 1.5 * 0.2419, 3);
}

/// Simulate the FMU against the discrete prototype `x+ = Ad x + 1.5 Bd (u + w)` (ft), the
/// depth cell in metres; returns (t, z [m], w_hat, z_hat [m]) per sample.
fn closed_loop(
    p: &mut Instance<LqgAutopilot>,
    h: f64,
    steps: usize,
    w_on: usize,
    w: f64,
    z_ref: f64,
) -> Vec<(f64, f64, f64, f64)> {
    let (mq, md, iyy, l, ux) = (-0.15, 0.1289, 0.072, 28.0 / 12.0, 2.1);
    let a = DMatrix::from_row_slice(
        3,
        3,
        &[mq * ux / l / iyy, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -ux, 0.0],
    );
    let b = DMatrix::from_row_slice(3, 1, &[md * ux * ux / l / l / iyy, 0.0, 0.0]);
    let (ad, bd) = zoh(&a, &b, 0.2).unwrap();
    let bd = bd * 1.5;
    let per = (0.2 / h).round() as usize;
    let mut x = DMatrix::<f64>::zeros(3, 1);
    let mut out = Vec::new();
    set(p, "z_ref", z_ref);
    let mut t = 0.0;
    for k in 0..steps * per {
        let sample = k % per == 0;
        let u = get(p, "delta_s_cmd");
        if sample {
            set(p, "depth_meas", x[(2, 0)] * FT);
            // Read only with use_pitch_rate; q is in rad/s in both unit systems.
            set(p, "pitch_rate_meas", x[(0, 0)]);
        }
        p.do_step(t, h).unwrap();
        t += h;
        if sample {
            let wk = if k / per >= w_on { w } else { 0.0 };
            x = &ad * &x + &bd * (u + wk);
        }
        if k % per == per - 1 {
            out.push((
                t,
                x[(2, 0)] * FT,
                get(p, "disturbance_hat"),
                get(p, "z_hat"),
            ));
        }
    }
    out
}

#[test]
fn disturbance_observer_converges_and_depth_returns_to_reference() {
    let mut p = init(&seed001(true));
    assert_eq!(get(&mut p, "M"), 1.0);
    let run = closed_loop(&mut p, 0.2, 400, 150, 0.2, 1.0);
    let (_, z, w_hat, z_hat) = *run.last().unwrap();
    assert!((w_hat - 0.2).abs() < 1e-6, "w_hat = {w_hat}");
    assert!((z - 1.0).abs() < 1e-6, "z = {z}");
    assert!((z_hat - z).abs() < 1e-6);
    // Without the disturbance observer the same disturbance leaves an offset.
    let mut q = init(&seed001(false));
    let (_, z, w_hat, _) = *closed_loop(&mut q, 0.2, 400, 150, 0.2, 1.0).last().unwrap();
    assert_eq!(w_hat, 0.0);
    assert!((z - 1.0).abs() > 0.05, "z = {z}");
}

/// With the pitch-rate gyro as a second observer input the design changes (other observer
/// gains), the loop still settles on the reference and the estimate agrees with the truth.
#[test]
fn pitch_rate_measurement_feeds_the_observer() {
    let mut depth_only = init(&seed001(true));
    let mut settings = seed001(true);
    settings.push(B("use_pitch_rate", true));
    let mut with_rate = init(&settings);
    let l = |p: &mut Instance<LqgAutopilot>| {
        (1..=4)
            .map(|i| get(p, &format!("L_{i}")))
            .collect::<Vec<_>>()
    };
    let (l0, l1) = (l(&mut depth_only), l(&mut with_rate));
    assert!(
        l0.iter().zip(&l1).any(|(a, b)| (a - b).abs() > 1e-6),
        "{l0:?} vs {l1:?}"
    );
    let run = closed_loop(&mut with_rate, 0.2, 400, 150, 0.2, 1.0);
    let (_, z, w_hat, z_hat) = *run.last().unwrap();
    assert!((z - 1.0).abs() < 1e-6, "z = {z}");
    assert!((w_hat - 0.2).abs() < 1e-6, "w_hat = {w_hat}");
    assert!((z_hat - z).abs() < 1e-6);
}

#[test]
fn sub_multiple_communication_steps_give_the_same_samples() {
    let mut a = init(&seed001(true));
    let mut b = init(&seed001(true));
    let ra = closed_loop(&mut a, 0.2, 60, 20, 0.2, 1.0);
    let rb = closed_loop(&mut b, 0.05, 60, 20, 0.2, 1.0);
    for (x, y) in ra.iter().zip(&rb) {
        assert!(
            (x.1 - y.1).abs() < 1e-12 && (x.2 - y.2).abs() < 1e-12,
            "{x:?} {y:?}"
        );
    }
}

#[test]
fn saturation_limits_the_command() {
    let mut s = seed001(true);
    s.push(R("delta_max", 0.1));
    s.push(R("z_ref", 100.0));
    s.push(R("bow_plane_ratio", -0.5));
    let mut p = init(&s);
    assert_eq!(get(&mut p, "delta_s_cmd"), -0.1);
    assert_eq!(get(&mut p, "delta_bp_cmd"), 0.05);
}

#[test]
fn explicit_gains_are_used_and_echoed() {
    let mut d = init(&seed001(true));
    let names = [
        "K_1", "K_2", "K_3", "N", "M", "L_1", "L_2", "L_3", "L_4", "L_5", "L_6", "L_7", "L_8",
    ];
    let designed: Vec<f64> = names.iter().map(|n| get(&mut d, n)).collect();
    let mut s = seed001(true);
    s.push(B("explicit_gains", true));
    // Perturb the designed gains slightly: the echo must be the given values.
    let given: Vec<f64> = designed.iter().map(|x| x * 1.01).collect();
    let given_names: Vec<String> = names.iter().map(|n| format!("given_{n}")).collect();
    let mut p = instance(&s);
    for (n, x) in given_names.iter().zip(&given) {
        set(&mut p, n, *x);
    }
    p.exit_initialization_mode().unwrap();
    for (n, x) in names.iter().zip(&given) {
        assert_eq!(get(&mut p, n), *x, "{n}");
    }
    // Destabilizing explicit gains are refused.
    let mut s = seed001(true);
    s.push(B("explicit_gains", true));
    s.push(R("given_K_3", 5.0));
    let e = init_error(&s);
    assert!(e.contains("K_1..K_3") && e.contains("unit circle"), "{e}");
}

/// The message of the refused set of `name` to `x` after `settings`.
fn set_error(settings: &[Set], name: &str, x: f64) -> String {
    let mut p = instance(settings);
    set_by_name(&mut p, &[(name, x)]).unwrap_err()
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    // Checks of one parameter come from the table, when it is set, in the words of the design
    // library's check (what `auv-cosim design lqg` prints for the same value).
    let e = set_error(&seed001(true), "observer_pole_2", 1.2);
    assert!(
        e.contains("observer_pole_2") && e.contains("inside (-1, 1)"),
        "{e}"
    );
    let spec = design::Spec {
        sample_time: 0.2,
        b_scale: 1.5,
        depth_gain: 3.08,
        q: [1.0; 3],
        r: 0.0,
        poles: [0.3, 0.31, 0.32, 0.33],
        disturbance_observer: true,
        pitch_rate: None,
    };
    let library = design::validate_spec(&spec).unwrap_err().to_string();
    assert_eq!(library, "parameter R = 0 must be > 0");
    let e = set_error(&seed001(true), "R", 0.0);
    assert!(e.ends_with(&library), "{e}");
    let e = set_error(&seed001(true), "model_form", 7.0);
    assert!(e.contains("model_form") && e.contains("one of 1, 2"), "{e}");
    let e = set_error(&seed001(true), "depth_gain", 0.0);
    assert!(e.contains("depth_gain") && e.contains("not be 0"), "{e}");
    // NaN never reaches the model.
    let e = set_error(&seed001(true), "MD", f64::NAN);
    assert!(e.contains("MD"), "{e}");

    // What relates several parameters fails initialization. No control authority:
    // B = 0 cannot stabilize the depth integrator.
    let mut s = seed001(true);
    s.push(I("model_form", 2));
    s.push(R("Ac[3,2]", -2.1));
    let e = init_error(&s);
    assert!(e.contains("stabiliz") || e.contains("LQR"), "{e}");
}
