//! Seed 001 (NPS AUV prototype, vertical plane), ch. VI and the DISTPOLE listing (App. M).
//!
//! Continuous model (seed 001 eq. 3.4, the 3-state `[q θ z]` reduction of eq. 2.1–2.6 with
//! `w` and the tether terms dropped; POLE.MX / DISTPOLE.MX listings):
//!
//! ```text
//! q' = (MQ·Ux/(L·Iyy)) q + (MD·Ux²/(L²·Iyy)) δ      (A22, B21 of the listings)
//! θ' = q
//! z' = −Ux θ
//! ```
//!
//! at Ux = 2.1 ft/s, MQ = −0.15, MD = 0.1289 (ch. VI.D.1, the radio-link corrected value),
//! Iyy = 0.072, L = 28/12 ft, sampled at 0.2 s (`DISCRETIZE(S,3,.2)`).
//!
//! Which matrices reproduce which printed number (worked out here, see each test):
//! * `Asys`, `Bsys`: the ZOH of the model above, unscaled B.
//! * `K`, controller poles: discrete LQR with Q = I₃, R = 1 on `(Asys, 1.5·Bsys)` — the DISTPOLE
//!   listing scales `B` by 1.5 right after `SPLIT`. The text's "control weight of 0.1" gives
//!   K = [1.82, 4.51, −1.58] (with 1.5 B) or [2.31, 5.72, −1.92] (with B) and is not what was used.
//! * `N`: `{C_z [I − (Asys − 1.5·Bsys·K)]⁻¹ (1.5·Bsys)}⁻¹` with `C_z = [0 0 3.08]` (the last row of
//!   `Csys` in ch. VI; the listing's `[0 0 3]` gives −0.2521). Because `z` is a pure integrator,
//!   N = K₃/3.08 exactly, so the scaling of B cancels as long as the same B is used in `AC` and
//!   in the inverse.
//! * observer gains: poles [.3 .31 .32] on `(Asys, C_z = [0 0 3.08])` ([0 0 3] gives
//!   [−.306, −.670, .586]).

use auv_design::testing::assert_printed;
use auv_design::*;

fn c(re: f64, im: f64) -> Complex<f64> {
    Complex::new(re, im)
}

fn continuous_model() -> (DMatrix<f64>, DMatrix<f64>) {
    let (mq, md, iyy, l, ux) = (-0.15, 0.1289, 0.072, 28.0 / 12.0, 2.1);
    let a22 = mq * ux / l / iyy;
    let b21 = md * ux * ux / l / l / iyy;
    let a = DMatrix::from_row_slice(3, 3, &[a22, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -ux, 0.0]);
    let b = DMatrix::from_row_slice(3, 1, &[b21, 0.0, 0.0]);
    (a, b)
}

fn sys() -> (DMatrix<f64>, DMatrix<f64>) {
    let (a, b) = continuous_model();
    zoh(&a, &b, 0.2).unwrap()
}

/// The DISTPOLE model `(Ad, 1.5 Bd)` and its discrete LQR with `Q = I` and control weight `r`.
fn seed_lqr(r: f64) -> (DMatrix<f64>, DMatrix<f64>, Lqr) {
    let (ad, bd) = sys();
    let b15 = &bd * 1.5;
    let q = DMatrix::identity(3, 3);
    let s = dlqr(&ad, &b15, &q, &DMatrix::from_element(1, 1, r)).unwrap();
    (ad, b15, s)
}

#[test]
fn zoh_reproduces_asys_bsys() {
    let (ad, bd) = sys();
    let asys = [
        [0.6873, 0.0, 0.0],
        [0.1668, 1.0, 0.0],
        [-0.0372, -0.42, 1.0],
    ];
    for i in 0..3 {
        for j in 0..3 {
            assert_printed(&format!("Asys[{i}][{j}]"), ad[(i, j)], asys[i][j], 4);
        }
    }
    for (i, p) in [0.2419, 0.0257, -0.0037].iter().enumerate() {
        assert_printed(&format!("Bsys[{i}]"), bd[(i, 0)], *p, 4);
    }
}

#[test]
fn dlqr_reproduces_gains_and_poles() {
    let (ad, b15, s) = seed_lqr(1.0);
    assert!(s.residual < 1e-12);
    // K = [1.0429, 2.5732, -0.7562] (eq. 6.4). We get [1.042921, 2.573256, -0.756170]:
    // k1, k3 round to the printed digits. k2 rounds to 2.5733, 0.56 units of the last digit above
    // the print. Not a rounding-vs-truncation artefact (truncating would turn k3 into -0.7561 and
    // the pole .570895 into .5708, both contradicting the print); the DARE is solved to 1e-16
    // relative, and the discrepancy is of the size of a 1e-5 relative error in Matrix-x's
    // discretization/Riccati iteration, which we cannot reconstruct. So k2 is checked to one unit
    // of the last printed digit, the others to half a unit.
    assert_printed("k1", s.k[(0, 0)], 1.0429, 4);
    assert!((s.k[(0, 1)] - 2.5732).abs() <= 1e-4, "k2 = {}", s.k[(0, 1)]);
    assert_printed("k3", s.k[(0, 2)], -0.7562, 4);
    // Controller poles [.5709, .8173 ± j.1426] (eq. 6.3).
    let p = &s.poles;
    assert_eq!(p.len(), 3);
    let real = p.iter().find(|z| z.im == 0.0).expect("one real pole");
    assert_printed("real pole", real.re, 0.5709, 4);
    let cplx: Vec<_> = p.iter().filter(|z| z.im != 0.0).collect();
    assert_eq!(cplx.len(), 2);
    for z in cplx {
        assert_printed("complex pole re", z.re, 0.8173, 4);
        assert_printed("complex pole |im|", z.im.abs(), 0.1426, 4);
    }
    // The same poles from the eigenvalue helper.
    let again = closed_loop_poles(&ad, &b15, &s.k).unwrap();
    for (x, y) in again.iter().zip(p) {
        assert!((x - y).norm() < 1e-12);
    }
    // The text's "control weight 0.1" does not reproduce eq. 6.4 (documented above).
    let (_, _, s01) = seed_lqr(0.1);
    assert!((s01.k[(0, 0)] - 1.0429).abs() > 0.5);
}

#[test]
fn setpoint_gain_reproduces_n() {
    let (ad, b15, s) = seed_lqr(1.0);
    let k = s.k;
    let cz = DMatrix::from_row_slice(1, 3, &[0.0, 0.0, 3.08]);
    let n = setpoint_gain(&ad, &b15, &cz, &k).unwrap()[(0, 0)];
    // Seed 001 ch. VI: N = -0.2455 (ch. VI prints -.24552). We get -0.245510: the 4-digit value
    // reproduces; the fifth digit of "-.24552" is K3/3.08 with the *printed* K3 = -0.7562
    // (-0.7562/3.08 = -0.245519), whereas our K3 = -0.756170 gives -0.245510.
    assert_printed("N", n, -0.2455, 4);
    assert!(
        (n - k[(0, 2)] / 3.08).abs() < 1e-12,
        "N = K3/3.08 for an integrating output"
    );
    assert!((-0.7562f64 / 3.08 - (-0.24552)).abs() < 5e-6);
    // With the listing's [0 0 3] the value would be -0.2521: not the printed one.
    let n3 = setpoint_gain(
        &ad,
        &b15,
        &DMatrix::from_row_slice(1, 3, &[0.0, 0.0, 3.0]),
        &k,
    )
    .unwrap()[(0, 0)];
    assert!((n3 - -0.2455).abs() > 5e-3);
    // Zero steady-state error: closed loop x+ = (A - BK) x + B N r, y = Cz x -> r.
    let acl = &ad - &b15 * &k;
    let mut x = DMatrix::<f64>::zeros(3, 1);
    for _ in 0..400 {
        x = &acl * &x + &b15 * n;
    }
    assert!(((&cz * &x)[(0, 0)] - 1.0).abs() < 1e-9);
}

#[test]
fn observer_gains_reproduce_ko_and_aest() {
    let (ad, bd) = sys();
    let cz = DMatrix::from_row_slice(1, 3, &[0.0, 0.0, 3.08]);
    let l = place_observer(&ad, &cz, &[c(0.3, 0.0), c(0.31, 0.0), c(0.32, 0.0)]).unwrap();
    for (i, p) in [-0.298, -0.653, 0.571].iter().enumerate() {
        assert_printed(&format!("ko[{i}]"), l[(i, 0)], *p, 3);
    }
    // AEST = Asys - ko·Cz (ch. VI.D.2): third column [.919, 2.011, -.757] (the first print of
    // AEST has 2.001, an OCR/typing slip: the "final" AEST prints 2.011, which is what
    // 0.65282·3.08 gives), and BEST = [Bsys, ko] to three digits.
    let aest = &ad - &l * &cz;
    for (i, p) in [0.919, 2.011, -0.757].iter().enumerate() {
        assert_printed(&format!("AEST[{i}][2]"), aest[(i, 2)], *p, 3);
    }
    for (i, p) in [0.242, 0.026, -0.004].iter().enumerate() {
        assert_printed(&format!("BEST[{i}][0]"), bd[(i, 0)], *p, 3);
    }
    // The "final" BEST first column [.363 .039 -.006] is 1.5·Bsys, consistent with DISTPOLE.
    for (i, p) in [0.363, 0.039, -0.006].iter().enumerate() {
        assert_printed(&format!("1.5 Bsys[{i}]"), 1.5 * bd[(i, 0)], *p, 3);
    }
    let poles = eigenvalues(&aest).unwrap();
    for (z, want) in poles.iter().zip([0.3, 0.31, 0.32]) {
        assert!((z.re - want).abs() < 1e-9 && z.im.abs() < 1e-9);
    }
}

/// DISTPOLE (App. M, ch. IV): the disturbance-augmented observer `AO = [[A, B], [0 0 0 1]]`,
/// `CO = [0 0 3 0]`, poles [.3 .31 .32 .33], controller K from LQR, `u = −K x̂ − M ŵ + N r` with
/// `M = 1` (disturbance lumped at the input, E = B). The seed prints no numbers for it, so this
/// checks what the chapter claims: the observer poles are placed, the disturbance estimate
/// converges to the true constant disturbance, and the depth has no steady-state error.
#[test]
fn disturbance_observer_rejects_constant_disturbance() {
    let (ad, b, s) = seed_lqr(1.0);
    let cz = DMatrix::from_row_slice(1, 3, &[0.0, 0.0, 3.0]);
    let k = s.k;
    let n = setpoint_gain(&ad, &b, &cz, &k).unwrap()[(0, 0)];
    let opoles = [c(0.3, 0.0), c(0.31, 0.0), c(0.32, 0.0), c(0.33, 0.0)];
    let obs = disturbance_observer(&ad, &b, &b, &cz, &opoles).unwrap();
    assert!((obs.m - 1.0).abs() < 1e-14);
    let aoc = &obs.ao - &obs.l * &obs.co;
    let ev = eigenvalues(&aoc).unwrap();
    for (z, want) in ev.iter().zip([0.3, 0.31, 0.32, 0.33]) {
        assert!((z.re - want).abs() < 1e-8 && z.im.abs() < 1e-8, "{ev:?}");
    }
    // Closed loop with true disturbance w = -0.2 (App. M run), command r = 1.
    let (w, r) = (-0.2, 1.0);
    let mut x = DMatrix::<f64>::zeros(3, 1);
    let mut xh = DMatrix::<f64>::zeros(4, 1);
    for _ in 0..300 {
        let u = -(&k * xh.rows(0, 3))[(0, 0)] - obs.m * xh[(3, 0)] + n * r;
        let y = (&cz * &x)[(0, 0)];
        let innov = y - (&obs.co * &xh)[(0, 0)];
        x = &ad * &x + &b * (u + w);
        xh = &obs.ao * &xh + &obs.bo * u + &obs.l * innov;
    }
    assert!((xh[(3, 0)] - w).abs() < 1e-9, "ŵ = {}", xh[(3, 0)]);
    assert!(((&cz * &x)[(0, 0)] - r).abs() < 1e-9);
}
