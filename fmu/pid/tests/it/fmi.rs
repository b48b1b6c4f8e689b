//! PidAutopilot through its C entry points, as an importer calls it: the discrete control law,
//! limits and anti-windup, sign conventions, timing, parameter errors, and the seed 002 Table 7
//! pitch loop closed around an exact ZOH of eq. 59.

use auv_design::{step_metrics, zoh, DMatrix, DVector, SETTLING_BAND};
use auv_numerics::angle::wrap;
use auv_pid::fmi2_exports::*;
use auv_pid::variables::VARIABLES;
use fmi2::types::{Component, FmuStatePtr, Status};
use fmi2::{vr, Store};
use std::ptr::null_mut;

fn step(c: Component, t: f64, h: f64) -> Status {
    unsafe { fmi2DoStep(c, t, h, 1) }
}

fn free(c: Component) {
    unsafe { fmi2FreeInstance(c) }
}

/// Pitch autopilot alone (no depth loop), seed sign, given gains and Ts.
fn pitch_only(kp: f64, ki: f64, kd: f64, n: f64, ts: f64) -> Component {
    let c = C_ABI.instantiate("pid");
    C_ABI.set_ok(c, "depth_loop", 0.0);
    C_ABI.set_ok(c, "plane_sign", 1.0);
    C_ABI.set_ok(c, "sample_time", ts);
    for (k, x) in ["kp_pitch", "ki_pitch", "kd_pitch", "n_pitch"]
        .iter()
        .zip([kp, ki, kd, n])
    {
        C_ABI.set_ok(c, k, x);
    }
    c
}

/// The discrete law, written out independently of the implementation, for a constant error
/// `e` applied from sample 0 after a zero error at initialization.
#[test]
fn open_loop_samples_follow_the_documented_difference_equations() {
    let (kp, ki, kd, n, ts) = (2.0, 0.5, 0.3, 10.0, 0.05);
    let c = pitch_only(kp, ki, kd, n, ts);
    C_ABI.set_ok(c, "delta_s_max", 100.0);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    assert_eq!(
        C_ABI.get_real(c, "delta_s_cmd"),
        0.0,
        "no command before the first sample"
    );
    let e = 0.1;
    C_ABI.set_ok(c, "theta_ref_in", e);
    let (mut integral, mut d, mut e_prev) = (0.0, 0.0, 0.0);
    for k in 0..20 {
        assert_eq!(step(c, k as f64 * ts, ts), Status::Ok);
        d = (d + kd * n * (e - e_prev)) / (1.0 + n * ts);
        let u = kp * e + integral + d;
        integral += ki * ts * e;
        e_prev = e;
        let got = C_ABI.get_real(c, "delta_s_cmd");
        assert!((got - u).abs() <= 1e-14, "sample {k}: {got} vs {u}");
        assert_eq!(C_ABI.get_real(c, "theta_ref"), e);
        assert!((C_ABI.get_real(c, "pitch_integral") - integral).abs() <= 1e-15);
    }
    free(c);
}

#[test]
fn plane_and_rudder_signs_flip_the_commands() {
    let run = |plane: i32, rudder: i32| {
        let c = C_ABI.instantiate("pid");
        C_ABI.set_ok(c, "depth_loop", 0.0);
        C_ABI.set_ok(c, "plane_sign", f64::from(plane));
        C_ABI.set_ok(c, "rudder_sign", f64::from(rudder));
        assert_eq!(C_ABI.initialize(c), Status::Ok);
        C_ABI.set_ok(c, "theta_ref_in", 0.05);
        C_ABI.set_ok(c, "psi_ref", 0.05);
        assert_eq!(step(c, 0.0, 0.05), Status::Ok);
        let out = (
            C_ABI.get_real(c, "delta_s_cmd"),
            C_ABI.get_real(c, "delta_r_cmd"),
        );
        free(c);
        out
    };
    let (s1, r1) = run(1, 1);
    let (s2, r2) = run(-1, -1);
    assert!(s1 != 0.0 && r1 != 0.0);
    assert_eq!(s1, -s2);
    assert_eq!(r1, -r2);
    // AuvPlant defaults: a nose-up demand gives a negative (nose-up) stern plane, a
    // starboard turn (psi increasing) a negative rudder.
    assert!(s2 < 0.0 && r2 < 0.0, "{s2} {r2}");
}

#[test]
fn depth_loop_gives_theta_ref_and_clamps_it() {
    let c = C_ABI.instantiate("pid");
    C_ABI.set_ok(c, "kpd", -0.2);
    C_ABI.set_ok(c, "theta_ref_max", 0.3);
    C_ABI.set_ok(c, "z_ref", 1.0);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    assert!((C_ABI.get_real(c, "theta_ref") + 0.2).abs() < 1e-15);
    C_ABI.set_ok(c, "z_ref", 10.0);
    assert_eq!(step(c, 0.0, 0.05), Status::Ok);
    assert_eq!(C_ABI.get_real(c, "theta_ref"), -0.3);
    C_ABI.set_ok(c, "z", 9.5);
    assert_eq!(step(c, 0.05, 0.05), Status::Ok);
    assert!((C_ABI.get_real(c, "theta_ref") + 0.1).abs() < 1e-15);
    free(c);
}

#[test]
fn outputs_are_limited_and_the_integral_does_not_wind_up() {
    let c = pitch_only(1.0, 1.0, 0.0, 10.0, 0.05);
    C_ABI.set_ok(c, "delta_s_max", 0.2);
    C_ABI.set_ok(c, "bow_plane_ratio", 2.0);
    C_ABI.set_ok(c, "delta_b_max", 0.3);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    C_ABI.set_ok(c, "theta_ref_in", 0.3); // Kp e alone exceeds the limit
    for k in 0..100 {
        assert_eq!(step(c, k as f64 * 0.05, 0.05), Status::Ok);
        assert_eq!(C_ABI.get_real(c, "delta_s_cmd"), 0.2);
        assert_eq!(C_ABI.get_real(c, "delta_bp_cmd"), 0.3);
        assert_eq!(C_ABI.get_real(c, "delta_bs_cmd"), 0.3);
    }
    assert_eq!(
        C_ABI.get_real(c, "pitch_integral"),
        0.0,
        "clamped: no integration"
    );
    // The error reverses: the output leaves the limit at once.
    C_ABI.set_ok(c, "theta_ref_in", -0.1);
    assert_eq!(step(c, 5.0, 0.05), Status::Ok);
    assert!((C_ABI.get_real(c, "delta_s_cmd") + 0.1).abs() < 1e-15);
    assert!((C_ABI.get_real(c, "pitch_integral") + 0.1 * 0.05).abs() < 1e-15);
    free(c);
}

#[test]
fn heading_error_is_wrapped() {
    let c = C_ABI.instantiate("pid");
    C_ABI.set_ok(c, "kd_heading", 0.0);
    C_ABI.set_ok(c, "rudder_sign", 1.0);
    C_ABI.set_ok(c, "psi", -3.1);
    C_ABI.set_ok(c, "psi_ref", -3.1);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    C_ABI.set_ok(c, "psi_ref", 3.1); // 0.083 rad to port across ±pi, not 6.2 rad to starboard
    assert_eq!(step(c, 0.0, 0.05), Status::Ok);
    let expected = wrap(6.2);
    assert!(expected < 0.0);
    assert!((C_ABI.get_real(c, "delta_r_cmd") - expected).abs() < 1e-12);
    free(c);
}

#[test]
fn a_step_of_m_samples_equals_m_steps_of_one() {
    let run = |h: f64, steps: usize| {
        let c = pitch_only(2.0, 0.5, 0.3, 10.0, 0.01);
        assert_eq!(C_ABI.initialize(c), Status::Ok);
        C_ABI.set_ok(c, "theta_ref_in", 0.1);
        for k in 0..steps {
            assert_eq!(step(c, k as f64 * h, h), Status::Ok);
        }
        let out = C_ABI.get_real(c, "delta_s_cmd");
        free(c);
        out
    };
    assert_eq!(run(0.03, 4), run(0.01, 12));
    // Not a multiple: the samples inside each step run (0, 0.01 | 0.02 | 0.03, 0.04 | ...).
    assert_eq!(run(0.015, 8), run(0.01, 12));
}

#[test]
fn bad_parameters_are_refused_by_the_table() {
    for (name, x) in [
        ("sample_time", -0.05),
        ("sample_time", 0.0),
        ("n_pitch", 0.0),
        ("theta_ref_max", 0.0),
        ("delta_s_max", 0.0),
        ("kp_pitch", f64::NAN),
    ] {
        C_ABI.assert_set_refused("pid", name, x);
    }
    let c = C_ABI.instantiate("pid");
    assert_eq!(C_ABI.set_integer(c, "plane_sign", 0), Status::Error);
    free(c);
    // What the layer checks before initialization, with messages naming the parameter.
    for (name, x, why) in [
        ("kp_pitch", f64::NAN, "not a finite number"),
        ("sample_time", -1.0, "outside [0.000001"),
        ("kd_heading", f64::INFINITY, "not a finite number"),
    ] {
        let mut store = Store::from_table(VARIABLES);
        store.set_real(vr(VARIABLES, name), x);
        let err = store.check_settable(VARIABLES).unwrap_err();
        assert!(err.contains(name) && err.contains(why), "{err}");
    }
}

#[test]
fn fmu_state_round_trips() {
    let c = pitch_only(2.0, 0.5, 0.3, 10.0, 0.05);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    C_ABI.set_ok(c, "theta_ref_in", 0.1);
    for k in 0..5 {
        assert_eq!(step(c, k as f64 * 0.05, 0.05), Status::Ok);
    }
    let mut s: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut s) }, Status::Ok);
    let mut outs = Vec::new();
    for round in 0..2 {
        if round == 1 {
            assert_eq!(unsafe { fmi2SetFMUstate(c, s) }, Status::Ok);
        }
        for k in 5..10 {
            assert_eq!(step(c, k as f64 * 0.05, 0.05), Status::Ok);
        }
        outs.push(C_ABI.get_real(c, "delta_s_cmd"));
    }
    assert_eq!(outs[0].to_bits(), outs[1].to_bits());
    unsafe { fmi2FreeFMUstate(c, &mut s) };
    free(c);
}

/// Seed 002 Table 7, tuning 3, with the FMU's discrete law at Ts = 1 ms around the exact ZOH of
/// eq. 59 (the pitch subsystem), as the master runs them: plant stepped with the command the
/// autopilot published at the previous communication point.
#[test]
fn pitch_loop_at_1ms_reproduces_table_7_tuning_3() {
    let ts = 1e-3;
    let a = DMatrix::from_row_slice(2, 2, &[-0.1472, -0.2397, 1.0, 0.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0589, 0.0]);
    let (ad, bd) = zoh(&a, &b, ts).unwrap();
    let bd = DVector::from_column_slice(bd.as_slice());
    let c = pitch_only(17.958, 3.7848, 21.242, 172.18, ts);
    C_ABI.set_ok(c, "delta_s_max", 1e6);
    C_ABI.set_ok(c, "theta_ref_max", 10.0);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    C_ABI.set_ok(c, "theta_ref_in", 1.0);
    let mut x = DVector::zeros(2);
    let (mut t, mut y) = (Vec::new(), Vec::new());
    for k in 0..=40_000 {
        t.push(k as f64 * ts);
        y.push(x[1]);
        C_ABI.set_ok(c, "theta", x[1]);
        let u = C_ABI.get_real(c, "delta_s_cmd");
        assert_eq!(step(c, k as f64 * ts, ts), Status::Ok);
        x = &ad * &x + &bd * u;
    }
    free(c);
    let m = step_metrics(&t, &y, 0.0, Some(1.0), SETTLING_BAND).unwrap();
    let within = |what: &str, x: f64, printed: f64| {
        assert!(
            (x - printed).abs() <= 0.02 * printed,
            "{what}: {x:.4} vs Table 7 {printed}"
        );
    };
    within("rise", m.rise_time.unwrap(), 0.961);
    within("settling", m.settling_time.unwrap(), 12.8);
    within("overshoot", m.overshoot_percent, 10.6);
}
