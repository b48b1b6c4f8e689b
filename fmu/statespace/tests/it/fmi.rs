//! StateSpace through its C entry points, as an importer calls it, against auv_design.

use auv_design::{dstep, step_response, zoh, DMatrix};
use auv_statespace::fmi2_exports::*;
use auv_statespace::{variables::VARIABLES, StateSpace};
use fmi2::types::{Component, Status};
use fmi2::vr;
use std::ptr::null_mut;

/// A system into the parameters: sizes, matrices (1-based names).
fn load(c: Component, a: &DMatrix<f64>, b: &DMatrix<f64>, cm: &DMatrix<f64>, mode: i32) {
    C_ABI.set_ok(c, "nx", a.nrows() as f64);
    C_ABI.set_ok(c, "nu", b.ncols() as f64);
    C_ABI.set_ok(c, "ny", cm.nrows() as f64);
    C_ABI.set_ok(c, "mode", f64::from(mode));
    for (name, m) in [("A", a), ("B", b), ("C", cm)] {
        for i in 0..m.nrows() {
            for j in 0..m.ncols() {
                C_ABI.set_ok(c, &format!("{name}[{},{}]", i + 1, j + 1), m[(i, j)]);
            }
        }
    }
}

/// Seed 002 eq. 59 (states q θ z, stern plane input, C = I).
fn eq59() -> auv_design::StateSpace {
    auv_design::StateSpace::new(
        DMatrix::from_row_slice(
            3,
            3,
            &[-0.1472, -0.2397, 0.0, 1.0, 0.0, 0.0, 0.0, -3.0, 0.0],
        ),
        DMatrix::from_row_slice(3, 1, &[0.0589, 0.0, 0.0]),
        DMatrix::identity(3, 3),
        DMatrix::zeros(3, 1),
    )
}

#[test]
fn continuous_eq59_step_matches_step_response() {
    let sys = eq59();
    let (h, t_end) = (0.05, 20.0);
    let c = C_ABI.instantiate("ss");
    load(c, &sys.a, &sys.b, &sys.c, 1);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    C_ABI.set_ok(c, "u[1]", 1.0);
    let expected: Vec<Vec<f64>> = (0..3)
        .map(|o| step_response(&sys, 0, o, t_end, h).1)
        .collect();
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        assert_eq!(unsafe { fmi2DoStep(c, k as f64 * h, h, 1) }, Status::Ok);
        for (o, e) in expected.iter().enumerate() {
            let y = C_ABI.get_real(c, &format!("y[{}]", o + 1));
            assert!(
                (y - e[k + 1]).abs() <= 1e-12 * (1.0 + e[k + 1].abs()),
                "y{o} at step {k}: {y} vs {}",
                e[k + 1]
            );
            assert_eq!(y, C_ABI.get_real(c, &format!("x[{}]", o + 1)), "C = I");
        }
    }
    // Unused outputs and states read zero; the depth has gone negative (nose up, rising).
    assert_eq!(C_ABI.get_real(c, "y[4]"), 0.0);
    assert_eq!(C_ABI.get_real(c, "x[12]"), 0.0);
    assert!(C_ABI.get_real(c, "y[3]") < -1.0);
    // A different step size recomputes the ZOH: two half steps equal one full step.
    let x: Vec<f64> = (1..=3)
        .map(|i| C_ABI.get_real(c, &format!("x[{i}]")))
        .collect();
    let (ad, bd) = zoh(&sys.a, &sys.b, 2.0 * h).unwrap();
    let next = &ad * DMatrix::from_column_slice(3, 1, &x) + &bd;
    let t = steps as f64 * h;
    unsafe {
        assert_eq!(fmi2DoStep(c, t, h / 2.0, 1), Status::Ok);
        assert_eq!(fmi2DoStep(c, t + h / 2.0, h / 2.0, 1), Status::Ok);
        assert_eq!(fmi2DoStep(c, t + h, h, 1), Status::Ok);
    }
    for i in 0..3 {
        let xi = C_ABI.get_real(c, &format!("x[{}]", i + 1));
        assert!(
            (xi - next[i]).abs() < 1e-12 * (1.0 + xi.abs()),
            "x{i}: {xi} vs {}",
            next[i]
        );
    }
    unsafe { fmi2FreeInstance(c) };
}

/// Seed 001 ch. VI: Asys, Bsys as printed, Ts = 0.2 s.
fn seed001() -> auv_design::StateSpace {
    auv_design::StateSpace::new(
        DMatrix::from_row_slice(
            3,
            3,
            &[0.6873, 0.0, 0.0, 0.1668, 1.0, 0.0, -0.0372, -0.42, 1.0],
        ),
        DMatrix::from_row_slice(3, 1, &[0.2419, 0.0257, -0.0037]),
        DMatrix::from_row_slice(1, 3, &[0.0, 0.0, 3.08]),
        DMatrix::zeros(1, 1),
    )
}

#[test]
fn discrete_seed001_matches_dstep() {
    let sys = seed001();
    let ts = 0.2;
    let steps = 50;
    let (_, expected) = dstep(&sys, 0, 0, steps, ts);
    // One communication step per sample, then two per sample.
    for per_sample in [1usize, 2] {
        let c = C_ABI.instantiate("ss");
        load(c, &sys.a, &sys.b, &sys.c, 2);
        C_ABI.set_ok(c, "Ts", ts);
        assert_eq!(C_ABI.initialize(c), Status::Ok);
        assert_eq!(C_ABI.get_real(c, "y[1]"), 0.0);
        C_ABI.set_ok(c, "u[1]", 1.0);
        let h = ts / per_sample as f64;
        for k in 0..steps * per_sample {
            assert_eq!(unsafe { fmi2DoStep(c, k as f64 * h, h, 1) }, Status::Ok);
            let sample = (k + 1) / per_sample;
            let y = C_ABI.get_real(c, "y[1]");
            assert!(
                (y - expected[sample]).abs() <= 1e-12 * (1.0 + y.abs()),
                "k {k}: {y} vs {}",
                expected[sample]
            );
        }
        unsafe { fmi2FreeInstance(c) };
    }
}

#[test]
fn direct_feedthrough_and_initial_state() {
    // x' = -x + u, y = [x; 2u], x0 = 3.
    let c = C_ABI.instantiate("ss");
    load(
        c,
        &DMatrix::from_element(1, 1, -1.0),
        &DMatrix::from_element(1, 1, 1.0),
        &DMatrix::from_row_slice(2, 1, &[1.0, 0.0]),
        1,
    );
    C_ABI.set_ok(c, "D[2,1]", 2.0);
    C_ABI.set_ok(c, "x0[1]", 3.0);
    C_ABI.set_ok(c, "u[1]", 0.5);
    assert_eq!(C_ABI.initialize(c), Status::Ok);
    assert_eq!(
        (C_ABI.get_real(c, "y[1]"), C_ABI.get_real(c, "y[2]")),
        (3.0, 1.0)
    );
    unsafe { assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), Status::Ok) };
    let x = 0.5 + 2.5 * (-1f64).exp();
    assert!((C_ABI.get_real(c, "x[1]") - x).abs() < 1e-14);
    assert_eq!(C_ABI.get_real(c, "y[2]"), 1.0);
    // A new input is seen through D at once, before the next step.
    C_ABI.set_ok(c, "u[1]", -2.0);
    assert_eq!(C_ABI.get_real(c, "y[2]"), -4.0);
    assert!(
        (C_ABI.get_real(c, "y[1]") - x).abs() < 1e-14,
        "the state does not move"
    );
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn bad_parameters_are_errors_naming_them() {
    use fmi2::instance::Instance;
    use fmi2::variables::{Kind, Value};
    let cases: [(&str, Kind, Value, &str); 6] = [
        ("nx", Kind::Integer, Value::Integer(13), "nx = 13"),
        ("nx", Kind::Integer, Value::Integer(-1), "nx = -1"),
        ("nu", Kind::Integer, Value::Integer(7), "nu = 7"),
        ("ny", Kind::Integer, Value::Integer(13), "ny = 13"),
        ("mode", Kind::Integer, Value::Integer(3), "mode = 3"),
        ("Ts", Kind::Real, Value::Real(0.0), "Ts = 0"),
    ];
    for (name, kind, value, expected) in cases {
        let mut inst = Instance::<StateSpace>::new(
            fmi2::Logger::new(None, null_mut(), "ss", false),
            1,
            C_ABI.guid().to_str().unwrap(),
        )
        .unwrap();
        inst.set(
            "fmi2SetInteger",
            Kind::Integer,
            &[vr(VARIABLES, "mode")],
            &[Value::Integer(2)],
        )
        .unwrap();
        // The table's bounds refuse them when they are set.
        let e = inst
            .set("fmi2Set", kind, &[vr(VARIABLES, name)], &[value])
            .unwrap_err();
        assert!(e.message.contains(expected), "{name}: {}", e.message);
    }
    // Non-finite matrix entries never get in.
    let c = C_ABI.instantiate("ss");
    assert_eq!(C_ABI.set_real(c, "A[1,1]", f64::NAN), Status::Error);
    unsafe { fmi2FreeInstance(c) };
}
