//! ZigzagPilot through the safe instance API, closed around a first-order yaw model: the
//! execute, each reversal one step after the angle passes the check angle, the signs, and
//! parameters refused with their names.

use auv_zigzag::ZigzagPilot;
use fmi2::instance::Instance;
use fmi2::testing::{get_real as get, set_value as set};

fn initialized(settings: &[(&str, f64)]) -> Instance<ZigzagPilot> {
    fmi2::testing::initialized(settings).unwrap()
}

/// The pilot on `ψ̇ = gain·δ` (gain < 0: AuvPlant's rudder, positive turns to port) from
/// `psi0`, in steps of `h` to `stop`: for each step, (t, ψ, command, executes).
fn closed_loop(settings: &[(&str, f64)], gain: f64, psi0: f64, h: f64, stop: f64) -> Vec<[f64; 4]> {
    let mut p = initialized(settings);
    let mut psi = psi0;
    let mut rows = Vec::new();
    let steps = (stop / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        let delta = get(&mut p, "command");
        rows.push([t, psi, delta, get(&mut p, "executes")]);
        set(&mut p, "angle", psi);
        p.do_step(t, h).unwrap();
        psi += gain * delta * h;
    }
    rows
}

#[test]
fn reverses_one_step_after_the_angle_passes_the_check_angle() {
    let (delta, check, h) = (0.2, 0.1, 0.01);
    // ψ̇ = −0.5 δ: +δ turns to port, so a starboard-first zigzag starts at −δ.
    let rows = closed_loop(
        &[
            ("deflection", delta),
            ("check_angle", check),
            ("execute_time", 1.0),
        ],
        -0.5,
        2.0,
        h,
        20.0,
    );
    let psi0 = 2.0;
    let mut last = rows[0];
    assert_eq!(last[2], 0.0);
    let mut changes = Vec::new();
    for &row in &rows[1..] {
        if row[2] != last[2] {
            changes.push((row[0], last[1], row[2], row[3]));
        }
        last = row;
    }
    // The execute at 1 s, to starboard (ψ increasing) with the negative rudder.
    assert!((changes[0].0 - 1.0).abs() < 1e-9, "{changes:?}");
    assert_eq!(changes[0].2, -delta);
    assert_eq!(changes[0].3, 1.0);
    // Reversals: each when the angle read one step before had passed ±check.
    for (k, &(t, psi_before, command, executes)) in changes.iter().enumerate().skip(1) {
        let side = if k % 2 == 1 { 1.0 } else { -1.0 };
        assert!(
            side * (psi_before - psi0) >= check,
            "reversal {k} at {t}: {psi_before}"
        );
        assert_eq!(command, side * delta, "reversal {k}");
        assert_eq!(executes, k as f64 + 1.0);
        // And the step before that, the angle had not yet passed it.
        let i = rows.iter().position(|r| r[0] >= t - 1.5 * h).unwrap();
        assert!(
            side * (rows[i - 1][1] - psi0) < check,
            "reversal {k} came late"
        );
    }
    // |ψ̇| = 0.1 rad/s: 1 s from the execute to +0.1, then 2 s per half cycle from +0.1 to
    // −0.1, each lengthened by the few steps the angle runs on past the check before the
    // reversal reaches it; every half cycle alike.
    assert!(changes.len() >= 9, "{}", changes.len());
    let first = changes[1].0 - changes[0].0;
    assert!(first > 1.0 && first < 1.0 + 5.0 * h, "{first}");
    let half = changes[2].0 - changes[1].0;
    assert!(half > 2.0 && half < 2.0 + 5.0 * h, "{half}");
    for k in 3..changes.len() {
        let next = changes[k].0 - changes[k - 1].0;
        assert!(
            (next - half).abs() < 0.5 * h,
            "half cycle {k}: {next} vs {half}"
        );
    }
}

#[test]
fn first_direction_and_command_sign_mirror_the_manoeuvre() {
    let base = [
        ("deflection", 0.2),
        ("check_angle", 0.1),
        ("execute_time", 0.5),
    ];
    let a = closed_loop(&base, -0.5, 0.0, 0.01, 8.0);
    let mut mirrored = base.to_vec();
    mirrored.push(("first_direction", -1.0));
    let b = closed_loop(&mirrored, -0.5, 0.0, 0.01, 8.0);
    let mut flipped = base.to_vec();
    flipped.push(("command_sign", 1.0));
    let c = closed_loop(&flipped, 0.5, 0.0, 0.01, 8.0);
    for ((ra, rb), rc) in a.iter().zip(&b).zip(&c) {
        assert_eq!(ra[1], -rb[1], "t = {}", ra[0]);
        assert_eq!(ra[2], -rb[2], "t = {}", ra[0]);
        assert_eq!(ra[1], rc[1], "t = {}", ra[0]);
        assert_eq!(ra[2], -rc[2], "t = {}", ra[0]);
    }
}

#[test]
fn the_angle_change_is_wrapped_across_north() {
    let mut p = initialized(&[("execute_time", 0.0), ("check_angle", 0.5)]);
    let heading = std::f64::consts::PI - 0.05;
    set(&mut p, "angle", heading);
    p.do_step(0.0, 0.1).unwrap();
    // Across ±π: a heading of −π + 0.05 is 0.1 rad to starboard of π − 0.05.
    set(&mut p, "angle", -heading);
    p.do_step(0.1, 0.1).unwrap();
    assert!((get(&mut p, "angle_change") - 0.1).abs() < 1e-12);
    assert_eq!(get(&mut p, "executes"), 1.0);
}

#[test]
fn parameters_are_refused_with_their_names() {
    for (name, x, why) in [
        ("deflection", 0.0, "must be > 0"),
        ("check_angle", -0.1, "must be > 0"),
        ("command_sign", 0.0, "must be one of -1, 1"),
        ("first_direction", 2.0, "must be one of -1, 1"),
    ] {
        let e = fmi2::testing::initialized::<ZigzagPilot>(&[(name, x)])
            .err()
            .expect("refused");
        assert!(
            e.contains(&format!("parameter {name} = {x} {why}")),
            "{name}: {e}"
        );
    }
}
