//! Physical sanity of the packaged plant: speed, turn and dive directions,
//! mirror symmetry. Through the safe instance API, with the default table.

use auv_plant::AuvPlant;
use fmi2::instance::Instance;
use fmi2::testing::get_real as get;

fn plant(settings: &[(&str, f64)]) -> Instance<AuvPlant> {
    fmi2::testing::initialized(settings).unwrap()
}

fn simulate(p: &mut Instance<AuvPlant>, seconds: f64) {
    let h = 0.1;
    let n = (seconds / h).round() as usize;
    let t0 = get_time(p);
    for k in 0..n {
        p.do_step(t0 + k as f64 * h, h).unwrap();
    }
}

fn get_time(p: &Instance<AuvPlant>) -> f64 {
    p.last_successful_time()
}

#[test]
fn steady_flight_at_1500_rpm_stays_steady() {
    let u_expected = 0.012 * 1500.0 * 2.0 * std::f64::consts::PI / 60.0;
    // The default u_start (1.885) is this value rounded to 1 mm/s.
    let mut p = plant(&[("u_start", u_expected)]);
    simulate(&mut p, 60.0);
    assert!(
        (get(&mut p, "u") - u_expected).abs() < 1e-6,
        "u = {}",
        get(&mut p, "u")
    );
    assert!((get(&mut p, "x") - 60.0 * u_expected).abs() < 1e-4);
    for s in ["v", "w", "p", "q", "r", "y", "z", "phi", "theta", "psi"] {
        assert!(get(&mut p, s).abs() < 1e-9, "{s} = {}", get(&mut p, s));
    }
}

#[test]
fn speed_settles_at_0_012_n_from_another_speed() {
    let mut p = plant(&[("u_start", 1.0), ("n_cmd", 1000.0)]);
    simulate(&mut p, 300.0);
    let u_expected = 0.012 * 1000.0 * 2.0 * std::f64::consts::PI / 60.0;
    assert!(
        (get(&mut p, "u") - u_expected).abs() < 1e-3,
        "u = {} vs {u_expected}",
        get(&mut p, "u")
    );
}

#[test]
fn positive_rudder_turns_to_port_and_turns_mirror() {
    let mut port = plant(&[("delta_r_cmd", 0.2)]);
    let mut stbd = plant(&[("delta_r_cmd", -0.2)]);
    simulate(&mut port, 30.0);
    simulate(&mut stbd, 30.0);
    assert!(get(&mut port, "r") < -1e-3, "r = {}", get(&mut port, "r"));
    assert!(get(&mut port, "psi") < -0.1);
    for s in ["psi", "r", "y", "v"] {
        let (a, b) = (get(&mut port, s), get(&mut stbd, s));
        // Small asymmetry: the vehicle's products of inertia and z_G.
        assert!((a + b).abs() < 0.05 * a.abs().max(1e-3), "{s}: {a} vs {b}");
    }
    for s in ["u", "x"] {
        let (a, b) = (get(&mut port, s), get(&mut stbd, s));
        assert!((a - b).abs() < 0.01 * a.abs(), "{s}: {a} vs {b}");
    }
}

#[test]
fn positive_stern_plane_pitches_nose_down_and_dives() {
    let mut p = plant(&[("delta_s_cmd", 5f64.to_radians())]);
    simulate(&mut p, 20.0);
    assert!(
        get(&mut p, "theta") < -0.05,
        "theta = {}",
        get(&mut p, "theta")
    );
    assert!(get(&mut p, "z") > 1.0, "z = {}", get(&mut p, "z"));
    assert!(
        get(&mut p, "depth_meas") == get(&mut p, "z"),
        "no bias, no noise"
    );
}

#[test]
fn planes_never_pass_their_stops() {
    let mut p = plant(&[("delta_s_cmd", 1.0), ("delta_s_max", 0.3)]);
    for _ in 0..50 {
        simulate(&mut p, 0.2);
        assert!(get(&mut p, "delta_s") <= 0.3 + 1e-12);
    }
    assert!((get(&mut p, "delta_s") - 0.3).abs() < 1e-6);
}
