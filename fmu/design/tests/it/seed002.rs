//! Seed 002 (NPS AUV II pitch/depth PID), sec. 4.
//!
//! Plant (eq. 58): states `[q θ z]`, input stern plane `δe`,
//! `q' = Mq/(Iyy−Mq̇) q − (zG−zB)W/(Iyy−Mq̇) θ + Mδ/(Iyy−Mq̇) δe`, `θ' = q`, `z' = −u₀ θ`, with
//! Mq = −2000, Mδ = 800, u₀ = 3 m/s and (Table 2) W = 53400 N, zG − zB = 0.061 m,
//! Iyy = 13587 N·m·s². Eq. 59's numbers follow with `Iyy − Mq̇ = 13587`, i.e. the added inertia
//! Mq̇ neglected (the tabulated Mq̇ = −1.7e−2 is nondimensional and was not applied).
//! Pitch is the second state; C = I in the seed's MATLAB call, so outputs are `[q, θ, z]`.
//!
//! The pitch loop (Fig. 13) is unity feedback of the parallel PID `Kp + Ki/s + Kd N s/(s+N)`
//! around `θ/δe` (eq. 61); the depth loop (Fig. 20) wraps it with `θ_ref = Kpd (z_ref − z)`.
//! Metrics are MATLAB `stepinfo`'s: 10–90 % rise, 2 % settling, overshoot, relative to the final
//! value (here the DC gain, 1; using the 40 s end value instead changes nothing at the printed
//! precision).

use auv_design::*;

fn plant() -> StateSpace {
    let (mq, md, u0, w, zgb, iyy) = (-2000.0, 800.0, 3.0, 53400.0, 0.061, 13587.0);
    let a = DMatrix::from_row_slice(
        3,
        3,
        &[mq / iyy, -zgb * w / iyy, 0.0, 1.0, 0.0, 0.0, 0.0, -u0, 0.0],
    );
    let b = DMatrix::from_row_slice(3, 1, &[md / iyy, 0.0, 0.0]);
    StateSpace::new(a, b, DMatrix::identity(3, 3), DMatrix::zeros(3, 1))
}

/// Eq. 59 as printed.
fn plant59() -> StateSpace {
    StateSpace::new(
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

/// The pitch subsystem `[q θ]` → θ (the transfer function of eq. 61).
fn pitch_plant() -> StateSpace {
    let p = plant59();
    StateSpace::new(
        p.a.view((0, 0), (2, 2)).into_owned(),
        p.b.rows(0, 2).into_owned(),
        DMatrix::from_row_slice(1, 2, &[0.0, 1.0]),
        DMatrix::zeros(1, 1),
    )
}

fn within(what: &str, x: f64, printed: f64, rel: f64) {
    assert!(
        (x - printed).abs() <= rel * printed.abs(),
        "{what}: computed {x:.4}, printed {printed} (±{:.0} %)",
        rel * 100.0
    );
}

#[test]
fn eq58_gives_eq59() {
    let (p, p59) = (plant(), plant59());
    for i in 0..3 {
        for j in 0..3 {
            assert!((p.a[(i, j)] - p59.a[(i, j)]).abs() <= 0.5e-4, "A[{i}][{j}]");
        }
        assert!((p.b[(i, 0)] - p59.b[(i, 0)]).abs() <= 0.5e-4, "B[{i}]");
    }
}

#[test]
fn eq59_gives_transfer_functions_60_to_62() {
    let p = plant59();
    let tfs = ss2tf(&p.a, &p.b, &p.c, &p.d, 0, true);
    let close = |x: &[f64], y: &[f64]| {
        x.len() == y.len() && x.iter().zip(y).all(|(a, b)| (a - b).abs() < 1e-12)
    };
    // (60) q/δ = 0.0589 s / (s² + 0.1472 s + 0.2397)
    assert!(close(&tfs[0].num, &[0.0589, 0.0]), "{:?}", tfs[0]);
    assert!(close(&tfs[0].den, &[1.0, 0.1472, 0.2397]), "{:?}", tfs[0]);
    // (61) θ/δ = 0.0589 / (s² + 0.1472 s + 0.2397)
    assert!(close(&tfs[1].num, &[0.0589]), "{:?}", tfs[1]);
    assert!(close(&tfs[1].den, &[1.0, 0.1472, 0.2397]), "{:?}", tfs[1]);
    // (62) z/δ = −0.1767 / (s³ + 0.1472 s² + 0.2397 s): −u₀·0.0589 = −0.1767 exactly.
    assert!(close(&tfs[2].num, &[-0.1767]), "{:?}", tfs[2]);
    assert!(
        close(&tfs[2].den, &[1.0, 0.1472, 0.2397, 0.0]),
        "{:?}",
        tfs[2]
    );
    // Without the structural reduction q and θ keep the (cancelling) pole at 0 of z.
    let full = ss2tf(&p.a, &p.b, &p.c, &p.d, 0, false);
    assert!(close(&full[0].num, &[0.0589, 0.0, 0.0]), "{:?}", full[0]);
    assert!(
        close(&full[1].den, &[1.0, 0.1472, 0.2397, 0.0]),
        "{:?}",
        full[1]
    );
    // And the transfer function agrees with C (sI − A)⁻¹ B at a test frequency.
    let s = Complex::new(0.3, 0.7);
    let m = DMatrix::<Complex<f64>>::identity(3, 3) * s - p.a.map(|x| Complex::new(x, 0.0));
    let g = m.lu().solve(&p.b.map(|x| Complex::new(x, 0.0))).unwrap();
    for (i, tfi) in tfs.iter().enumerate() {
        assert!((tfi.eval(s) - g[(i, 0)]).norm() < 1e-12);
    }
}

fn pitch_metrics(kp: f64, ki: f64, kd: f64, n: f64) -> StepMetrics {
    let cl = pid(kp, ki, kd, n).close_loop(&pitch_plant(), 0).unwrap();
    let (t, y) = step_response(&cl, 0, 0, 40.0, 1e-3);
    let fv = dc_gain(&cl, 0, 0).unwrap();
    assert!((fv - 1.0).abs() < 1e-12, "integral action: unit DC gain");
    step_metrics(&t, &y, 0.0, Some(fv), SETTLING_BAND).unwrap()
}

/// Table 7. All nine figures reproduce within 1 % (rise times come out 0.4–0.9 % shorter than
/// printed; Simulink measured on its variable-step output, we interpolate a 1 ms exact sampling).
#[test]
fn pid_tunings_reproduce_table_7() {
    let rows = [
        ((7.0, 3.0, 8.0, 100.0), (1.73, 21.3, 16.8)),
        ((8.77, 1.92, 9.98, 100.0), (1.63, 17.6, 7.04)),
        ((17.958, 3.7848, 21.242, 172.18), (0.961, 12.8, 10.6)),
    ];
    for ((kp, ki, kd, n), (rise, settle, os)) in rows {
        let m = pitch_metrics(kp, ki, kd, n);
        within(&format!("Kp={kp} rise"), m.rise_time.unwrap(), rise, 0.02);
        within(
            &format!("Kp={kp} settling"),
            m.settling_time.unwrap(),
            settle,
            0.02,
        );
        within(&format!("Kp={kp} overshoot"), m.overshoot_percent, os, 0.02);
    }
}

/// Table 12, depth column, with the Table 11 inner loop. The pitch column (rise 0.681 s,
/// settling 8.13 s, overshoot 37 %) is not a step-response figure we can reproduce: the pitch
/// angle's response to a depth step returns to a final value of 0 (it dips to about −0.2 rad
/// and recovers, Fig. 22), so "relative to the final value" is undefined; Simulink's
/// measurement on that signal used some other reference, which the seed does not state. We check
/// its qualitative claims instead (negative excursion, back to zero, settles with the depth).
#[test]
fn depth_cascade_reproduces_table_12() {
    let inner = pid(17.958, 3.784, 21.241, 172.177);
    let cl = depth_cascade(&inner, -0.267, &plant59(), 1, 2).unwrap();
    let (t, z) = step_response(&cl, 0, 2, 40.0, 1e-3);
    let fv = dc_gain(&cl, 0, 2).unwrap();
    assert!((fv - 1.0).abs() < 1e-12);
    let m = step_metrics(&t, &z, 0.0, Some(fv), SETTLING_BAND).unwrap();
    within("depth rise", m.rise_time.unwrap(), 1.55, 0.02);
    within("depth settling", m.settling_time.unwrap(), 8.83, 0.02);
    within("depth overshoot", m.overshoot_percent, 4.92, 0.02);
    let (_, th) = step_response(&cl, 0, 1, 40.0, 1e-3);
    let min = th.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(min < -0.1 && min > -0.5, "pitch dips nose-down: {min}");
    assert!(th.last().unwrap().abs() < 1e-3);
    assert!(dc_gain(&cl, 0, 1).unwrap().abs() < 1e-12);
    // The closed loop is stable (Table 12 "Stable").
    assert!(eigenvalues(&cl.a).unwrap().iter().all(|z| z.re < 0.0));
}
