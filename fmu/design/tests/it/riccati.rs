//! Riccati solvers: residuals on random stabilizable systems, on systems with exactly
//! uncontrollable modes at zero (weighted zero → complete solution; weighted, as in a
//! model-following composite → gain only), and error reporting.

use auv_design::riccati::{care_residual, dare_residual};
use auv_design::*;

/// Tiny LCG (Knuth MMIX constants), uniform in [-1, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    fn mat(&mut self, r: usize, c: usize) -> DMatrix<f64> {
        DMatrix::from_fn(r, c, |_, _| self.next())
    }
    fn spd(&mut self, n: usize, shift: f64) -> DMatrix<f64> {
        let m = self.mat(n, n);
        &m * m.transpose() + DMatrix::identity(n, n) * shift
    }
    fn psd(&mut self, n: usize, rank: usize) -> DMatrix<f64> {
        let m = self.mat(rank, n);
        m.transpose() * m
    }
    fn orthogonal(&mut self, n: usize) -> DMatrix<f64> {
        self.mat(n, n).qr().q()
    }
}

fn max_re(z: &[Complex<f64>]) -> f64 {
    z.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
}
fn max_abs(z: &[Complex<f64>]) -> f64 {
    z.iter().map(|z| z.norm()).fold(f64::NEG_INFINITY, f64::max)
}

/// A test problem: dynamics `(A, B)`, weights `Q`, `R`.
struct Problem {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    q: DMatrix<f64>,
    r: DMatrix<f64>,
}

impl Problem {
    /// `lqr` (`dlqr` if `discrete`), checked: a complete solution, a relative Riccati residual
    /// below `1e-9` and a closed loop strictly inside the stability region.
    fn complete_lqr(&self, discrete: bool, what: &str) -> Lqr {
        let Problem { a, b, q, r } = self;
        let (residual, worst, boundary, s) = if discrete {
            let s = dlqr(a, b, q, r).unwrap();
            (dare_residual(a, b, q, r, &s.p), max_abs(&s.poles), 1.0, s)
        } else {
            let s = lqr(a, b, q, r).unwrap();
            (care_residual(a, b, q, r, &s.p), max_re(&s.poles), 0.0, s)
        };
        assert!(s.complete, "{what}");
        assert!(residual < 1e-9, "{what}: residual {residual:e}");
        assert!(worst < boundary, "{what}: closed loop unstable ({worst})");
        s
    }
}

#[test]
fn random_controllable_care_and_dare() {
    let mut g = Lcg(12345);
    for trial in 0..40 {
        let n = 2 + trial % 7;
        let m = 1 + trial % 3;
        let a = g.mat(n, n) * 1.5;
        let b = g.mat(n, m);
        let q = g.psd(n, 1 + trial % n) + DMatrix::identity(n, n) * 1e-3;
        let r = g.spd(m, 0.1);
        let lq = Problem { a, b, q, r };
        let s = lq.complete_lqr(false, &format!("trial {trial}"));
        let Problem { a, b, q, r } = &lq;
        assert!((&s.p - s.p.transpose()).norm() < 1e-12 * s.p.norm());
        assert!(s.p.symmetric_eigenvalues().min() > -1e-9 * s.p.norm());
        // K = R⁻¹BᵀP.
        let k2 = r.clone().lu().solve(&(b.transpose() * &s.p)).unwrap();
        assert!((&k2 - &s.k).norm() < 1e-9 * (1.0 + s.k.norm()));
        assert!((care(a, b, q, r).unwrap() - &s.p).norm() < 1e-12 * (1.0 + s.p.norm()));

        let d = lq.complete_lqr(true, &format!("trial {trial} (discrete)"));
        let sm = r + b.transpose() * &d.p * b;
        let kd = sm.lu().solve(&(b.transpose() * &d.p * a)).unwrap();
        assert!((&kd - &d.k).norm() < 1e-9 * (1.0 + d.k.norm()));
    }
}

/// Stabilizable but not controllable: a stable uncontrollable block, hidden by a random
/// orthogonal change of coordinates (so the staircase must find it from rounded data).
#[test]
fn random_stabilizable_with_hidden_uncontrollable_modes() {
    let mut g = Lcg(777);
    for trial in 0..20 {
        let (nc, nu, m) = (2 + trial % 4, 1 + trial % 3, 1 + trial % 2);
        let n = nc + nu;
        let mut a = DMatrix::<f64>::zeros(n, n);
        a.view_mut((0, 0), (nc, nc)).copy_from(&g.mat(nc, nc));
        a.view_mut((0, nc), (nc, nu)).copy_from(&g.mat(nc, nu));
        // Stable uncontrollable part (discrete-stable too: eigenvalues of -(0.2..0.7)).
        let au = -(g.spd(nu, 0.2) * 0.1);
        a.view_mut((nc, nc), (nu, nu)).copy_from(&au);
        let mut b = DMatrix::<f64>::zeros(n, m);
        b.view_mut((0, 0), (nc, m)).copy_from(&g.mat(nc, m));
        let t = g.orthogonal(n);
        let a = t.transpose() * a * &t;
        let b = t.transpose() * b;
        let q = g.spd(n, 0.01);
        let r = g.spd(m, 0.5);
        let lq = Problem { a, b, q, r };
        let s = lq.complete_lqr(false, &format!("trial {trial}"));
        assert_eq!(s.uncontrollable, nu, "trial {trial}");
        lq.complete_lqr(true, &format!("trial {trial} (discrete)"));
    }
}

/// Uncontrollable modes exactly at zero (continuous) / one (discrete) that are weighted zero:
/// the Hamiltonian has a repeated zero eigenvalue, no stabilizing solution exists, yet the CARE
/// has a perfectly good solution (zero on those modes) and the gain ignores them.
#[test]
fn zero_weighted_uncontrollable_modes_at_zero() {
    let mut g = Lcg(4242);
    // Plant: seed 002 eq. 59 (contains its own integrator z, controllable).
    let ap = DMatrix::from_row_slice(
        3,
        3,
        &[-0.1472, -0.2397, 0.0, 1.0, 0.0, 0.0, 0.0, -3.0, 0.0],
    );
    let bp = DMatrix::from_row_slice(3, 1, &[0.0589, 0.0, 0.0]);
    let n = 6;
    let mut a = DMatrix::<f64>::zeros(n, n);
    a.view_mut((0, 0), (3, 3)).copy_from(&ap);
    // Uncontrollable: a Jordan block at zero (x5' = x6, x6' = 0) and a simple zero.
    a[(4, 5)] = 1.0;
    let mut b = DMatrix::<f64>::zeros(n, 1);
    b.view_mut((0, 0), (3, 1)).copy_from(&bp);
    let mut q = DMatrix::<f64>::zeros(n, n);
    q.view_mut((0, 0), (3, 3))
        .copy_from(&DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(
            &[1.0, 10.0, 1.0],
        )));
    let r = DMatrix::from_element(1, 1, 1.0);
    for rotate in [false, true] {
        let t = if rotate {
            g.orthogonal(n)
        } else {
            DMatrix::identity(n, n)
        };
        let (a, b, q) = (
            t.transpose() * &a * &t,
            t.transpose() * &b,
            t.transpose() * &q * &t,
        );
        let s = lqr(&a, &b, &q, &r).unwrap();
        assert_eq!(s.uncontrollable, 3);
        assert!(s.complete, "zero-weighted modes: P exists");
        assert!(
            care_residual(&a, &b, &q, &r, &s.p) < 1e-9,
            "rotate={rotate}: {}",
            s.residual
        );
        // The gain on the plant equals the plant-only LQR (the extra modes are irrelevant).
        let sp = lqr(&ap, &bp, &q.view((0, 0), (3, 3)).into_owned(), &r).unwrap();
        if !rotate {
            assert!((s.k.columns(0, 3) - &sp.k).norm() < 1e-9);
            assert!(s.k.columns(3, 3).norm() < 1e-9);
        }
        // Three closed-loop poles at zero (marginal, uncontrollable), the rest stable.
        let zeros = s.poles.iter().filter(|z| z.norm() < 1e-6).count();
        assert_eq!(zeros, 3, "{:?}", s.poles);
        // Discrete: ZOH of the same system, modes at z = 1.
        let (ad, bd) = zoh(&a, &b, 0.1).unwrap();
        let d = dlqr(&ad, &bd, &q, &r).unwrap();
        assert!(d.complete);
        assert!(
            dare_residual(&ad, &bd, &q, &r, &d.p) < 1e-9,
            "rotate={rotate}"
        );
    }
}

/// Seed 000 eq. 4.26: model-following composite `[x_p; x_m; u_m]` with
/// `A = [[Ap, 0, 0], [0, Am, Bm], [0, 0, 0]]`, `B = [Bp; 0; 0]`, and the error
/// `ε = Cm x_m − Cp x_p` weighted (`Q = Hᵀ Qe H`, `H = [−Cp, Cm, 0]`). The reference model is a
/// faster version of the plant with its own depth integrator, so the composite has a triple zero
/// eigenvalue (plant z: controllable; model z and the command u_m: uncontrollable) — the case
/// seed 000 ch. V.C handled by shifting the zeros to −λ. (A constant command makes the model's
/// depth ramp, so the cost of those modes is infinite; the algebraic equation for their block may
/// or may not have a solution, either way the gain is defined by the first block rows.)
#[test]
fn model_following_composite_with_integrators() {
    let ap = DMatrix::from_row_slice(
        3,
        3,
        &[-0.1472, -0.2397, 0.0, 1.0, 0.0, 0.0, 0.0, -3.0, 0.0],
    );
    let bp = DMatrix::from_row_slice(3, 1, &[0.0589, 0.0, 0.0]);
    let am = DMatrix::from_row_slice(3, 3, &[-1.2, -0.8, 0.0, 1.0, 0.0, 0.0, 0.0, -3.0, 0.0]);
    let bm = DMatrix::from_row_slice(3, 1, &[0.8, 0.0, 0.0]);
    // Tracked outputs θ and z.
    let cy = DMatrix::from_row_slice(2, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    let qe = DMatrix::from_row_slice(2, 2, &[10.0, 0.0, 0.0, 1.0]);
    let build = |lam: f64| {
        let n = 7;
        let mut a = DMatrix::<f64>::zeros(n, n);
        a.view_mut((0, 0), (3, 3)).copy_from(&ap);
        a.view_mut((3, 3), (3, 3)).copy_from(&am);
        a.view_mut((3, 6), (3, 1)).copy_from(&bm);
        // seed 000's trick: -λ on the diagonal of the uncontrollable zero modes.
        a[(5, 5)] -= lam;
        a[(6, 6)] -= lam;
        let mut b = DMatrix::<f64>::zeros(n, 1);
        b.view_mut((0, 0), (3, 1)).copy_from(&bp);
        let mut h = DMatrix::<f64>::zeros(2, n);
        h.view_mut((0, 0), (2, 3)).copy_from(&(-&cy));
        h.view_mut((0, 3), (2, 3)).copy_from(&cy);
        let q = h.transpose() * &qe * h;
        (a, b, q)
    };
    let r = DMatrix::from_element(1, 1, 0.5);
    let (a, b, q) = build(0.0);
    let ev = eigenvalues(&a).unwrap();
    assert_eq!(
        ev.iter().filter(|z| z.norm() < 1e-12).count(),
        3,
        "triple zero: {ev:?}"
    );
    let s = lqr(&a, &b, &q, &r).unwrap();
    assert_eq!(s.uncontrollable, 4);
    assert!(s.residual < 1e-9, "gain equations residual {}", s.residual);
    if s.complete {
        assert!(care_residual(&a, &b, &q, &r, &s.p) < 1e-9);
    } else {
        assert!(matches!(
            care(&a, &b, &q, &r),
            Err(RiccatiError::NoFiniteSolution { .. })
        ));
    }
    // The plant part is stabilized; the model/command modes stay where they are.
    let plant_poles = eigenvalues(&(&ap - &bp * s.k.columns(0, 3))).unwrap();
    assert!(max_re(&plant_poles) < 0.0);
    // Seed 000's shift gives a finite (huge, ill-conditioned) P and a gain that converges to
    // ours as λ → 0, with an O(λ) error: our result is the exact limit.
    let mut prev = f64::INFINITY;
    for lam in [1e-2, 1e-3, 1e-4] {
        let (al, bl, ql) = build(lam);
        let sl = lqr(&al, &bl, &ql, &r).unwrap();
        assert!(sl.complete);
        assert!(care_residual(&al, &bl, &ql, &r, &sl.p) < 1e-9);
        let err = (&sl.k - &s.k).norm() / s.k.norm();
        assert!(err < 50.0 * lam, "λ = {lam}: gain error {err}");
        assert!(err < prev);
        prev = err;
    }
    // Discrete version (ZOH at 0.1 s): modes at z = 1.
    let (ad, bd) = zoh(&a, &b, 0.1).unwrap();
    let d = dlqr(&ad, &bd, &q, &r).unwrap();
    assert!(d.residual < 1e-9);
    if d.complete {
        assert!(dare_residual(&ad, &bd, &q, &r, &d.p) < 1e-9);
    }
    assert!(
        max_abs(
            &eigenvalues(&(ad.view((0, 0), (3, 3)) - bd.rows(0, 3) * d.k.columns(0, 3))).unwrap()
        ) < 1.0
    );
}

/// An uncontrollable integrator that *is* weighted: `0·p + p·0 + q = 0` has no solution, so no
/// finite P exists; `care` says so, `lqr` still returns the (well-defined) gain.
#[test]
fn weighted_uncontrollable_integrator_has_no_finite_p_but_a_gain() {
    let ap = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, -0.3]);
    let bp = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let mut a = DMatrix::<f64>::zeros(3, 3);
    a.view_mut((0, 0), (2, 2)).copy_from(&ap);
    let mut b = DMatrix::<f64>::zeros(3, 1);
    b.view_mut((0, 0), (2, 1)).copy_from(&bp);
    // Error x1 − x3 weighted: the plant tracks the constant third state.
    let h = DMatrix::from_row_slice(1, 3, &[1.0, 0.0, -1.0]);
    let q = h.transpose() * h
        + DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[0.0, 0.1, 0.0]));
    let r = DMatrix::from_element(1, 1, 1.0);
    let s = lqr(&a, &b, &q, &r).unwrap();
    assert!(!s.complete);
    assert_eq!(s.uncontrollable, 1);
    assert!(s.residual < 1e-9);
    assert!(matches!(
        care(&a, &b, &q, &r),
        Err(RiccatiError::NoFiniteSolution { .. })
    ));
    // The plant-part gain is the plant-only LQR with the plant part of Q.
    let sp = lqr(&ap, &bp, &q.view((0, 0), (2, 2)).into_owned(), &r).unwrap();
    assert!((s.k.columns(0, 2) - &sp.k).norm() < 1e-9);
    // Tracking: in closed loop with u = −K x the plant settles where the feedforward puts it;
    // the shifted (seed 000) problem converges to the same gain.
    let mut al = a.clone();
    al[(2, 2)] = -1e-4;
    let sl = lqr(&al, &b, &q, &r).unwrap();
    assert!((&sl.k - &s.k).norm() < 1e-2 * s.k.norm());
}

#[test]
fn errors_are_reported() {
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let q = DMatrix::<f64>::identity(2, 2);
    // R not positive definite.
    assert!(matches!(
        lqr(&a, &b, &q, &DMatrix::from_element(1, 1, -1.0)),
        Err(RiccatiError::RNotPositiveDefinite)
    ));
    // Wrong sizes.
    assert!(matches!(
        lqr(
            &a,
            &b,
            &DMatrix::identity(3, 3),
            &DMatrix::from_element(1, 1, 1.0)
        ),
        Err(RiccatiError::Dimensions(_))
    ));
    // Entries the decompositions cannot take are named, not a panic (an SVD of NaN).
    for (x, what) in [(f64::NAN, "Q"), (1.7e308, "Q"), (f64::INFINITY, "Q")] {
        let mut q = q.clone();
        q[(0, 0)] = x;
        match dlqr(&a, &b, &q, &DMatrix::from_element(1, 1, 1.0)) {
            Err(RiccatiError::OutOfRange(e)) => assert_eq!(e.what, what, "{e}"),
            other => panic!("Q[0,0] = {x}: {other:?}"),
        }
    }
    let mut huge_a = a.clone();
    huge_a[(0, 1)] = -1e300;
    assert!(matches!(
        lqr(&huge_a, &b, &q, &DMatrix::from_element(1, 1, 1.0)),
        Err(RiccatiError::OutOfRange(_))
    ));
    // Unstable uncontrollable mode: not stabilizable.
    let a2 = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, 0.5]);
    let b2 = DMatrix::from_row_slice(2, 1, &[1.0, 0.0]);
    assert!(matches!(
        lqr(&a2, &b2, &q, &DMatrix::from_element(1, 1, 1.0)),
        Err(RiccatiError::NotStabilizable { .. })
    ));
    // A controllable but unweighted (unobservable) mode *on the axis* is the critical case:
    // accepted, and the optimal gain leaves it marginal (K = 0, P = 0).
    let a3 = DMatrix::from_row_slice(1, 1, &[0.0]);
    let b3 = DMatrix::from_row_slice(1, 1, &[1.0]);
    let s3 = lqr(&a3, &b3, &DMatrix::zeros(1, 1), &DMatrix::identity(1, 1)).unwrap();
    assert!(s3.k[(0, 0)].abs() < 1e-12 && s3.p[(0, 0)].abs() < 1e-12);
}

/// Scalar checks with closed-form answers (CARE: p = r(a + √(a² + b²q/r))/b²).
#[test]
fn scalar_closed_forms() {
    for (a, b, q, r) in [
        (1.0, 1.0, 1.0, 1.0),
        (-2.0, 0.5, 3.0, 0.1),
        (0.0, 2.0, 1.0, 4.0),
    ] {
        let [ma, mb, mq, mr] = [a, b, q, r].map(|x| DMatrix::from_element(1, 1, x));
        let p = care(&ma, &mb, &mq, &mr).unwrap()[(0, 0)];
        let exact = r * (a + (a * a + b * b * q / r).sqrt()) / (b * b);
        assert!(
            (p - exact).abs() < 1e-12 * exact.abs().max(1.0),
            "{p} vs {exact}"
        );
        // DARE: p = q + a²p − a²b²p²/(r + b²p)  →  b²p² + (r − a²r − q b²)p − q r = 0.
        let pd = dare(&ma, &mb, &mq, &mr).unwrap()[(0, 0)];
        let (qa, qb, qc) = (b * b, r - a * a * r - q * b * b, -q * r);
        let exact_d = (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        assert!(
            (pd - exact_d).abs() < 1e-12 * exact_d.abs().max(1.0),
            "{pd} vs {exact_d}"
        );
    }
}

/// The sway-yaw-heading-position model of the unobservable-chain tests: states `v r ψ y`,
/// input δ, weights on `v r` only, so `ψ, y` form an unobservable Jordan chain at zero.
fn sway_yaw_chain() -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let u0 = 1.83;
    let a = DMatrix::from_row_slice(
        4,
        4,
        &[
            -0.5, 0.2, 0.0, 0.0, //
            -0.1, -0.8, 0.0, 0.0, //
            0.0, 1.0, 0.0, 0.0, //
            1.0, 0.0, u0, 0.0,
        ],
    );
    let b = DMatrix::from_row_slice(4, 1, &[0.3, 1.0, 0.0, 0.0]);
    let mut q = DMatrix::<f64>::zeros(4, 4);
    q[(0, 0)] = 2.0;
    q[(1, 1)] = 5.0;
    q[(0, 1)] = 0.5;
    q[(1, 0)] = 0.5;
    let r = DMatrix::from_element(1, 1, 0.7);
    (a, b, q, r)
}

/// A controllable but unobservable (unweighted) Jordan chain at zero, like the plant's `ψ → y`
/// in the seed 000 composite: `ψ̇ = r`, `ẏ = v + U ψ`, nothing depends on `ψ` or `y` and neither
/// is weighted. The doubling iteration alone stalls on it (critical case, Jordan block); the
/// observability deflation removes it exactly: `P` and `K` vanish on `ψ, y`, the closed loop
/// keeps them at zero, the rest equals the LQR of the `(v, r)` subsystem. Also in rotated
/// coordinates (the staircase must find the chain from rounded data) and discrete (ZOH, modes at
/// one).
#[test]
fn unobservable_jordan_chain_at_zero() {
    let mut g = Lcg(2024);
    let (a, b, q, r) = sway_yaw_chain();
    let sub = |m: &DMatrix<f64>| m.view((0, 0), (2, 2)).into_owned();
    let s2 = lqr(&sub(&a), &b.rows(0, 2).into_owned(), &sub(&q), &r).unwrap();
    let (ad, bd) = zoh(&a, &b, 0.1).unwrap();
    let d2 = dlqr(&sub(&ad), &bd.rows(0, 2).into_owned(), &sub(&q), &r).unwrap();
    assert!(
        ad.view((0, 2), (2, 2)).norm() == 0.0,
        "v r do not depend on ψ y"
    );
    for rotate in [false, true] {
        let t = if rotate {
            g.orthogonal(4)
        } else {
            DMatrix::identity(4, 4)
        };
        let tr = |m: &DMatrix<f64>| t.transpose() * m * &t;
        // Continuous.
        let s = lqr(&tr(&a), &(t.transpose() * &b), &tr(&q), &r).unwrap();
        assert_eq!(
            (s.uncontrollable, s.unobservable),
            (0, 2),
            "rotate={rotate}"
        );
        assert!(s.complete);
        assert!(
            care_residual(&tr(&a), &(t.transpose() * &b), &tr(&q), &r, &s.p) < 1e-12,
            "rotate={rotate}: {}",
            s.residual
        );
        // Back in v r ψ y coordinates.
        let k = &s.k * t.transpose();
        let p = &t * &s.p * t.transpose();
        assert!(
            (k.columns(0, 2) - &s2.k).norm() < 1e-10 * s2.k.norm(),
            "{k}"
        );
        assert!(k.columns(2, 2).norm() < 1e-12 * s2.k.norm(), "{k}");
        assert!((sub(&p) - &s2.p).norm() < 1e-10 * s2.p.norm());
        assert!(p.columns(2, 2).norm() < 1e-12 * s2.p.norm());
        // Closed loop: ψ y at zero (Jordan chain: computed eigenvalues ~√ε), the rest stable.
        let zeros: Vec<_> = s.poles.iter().filter(|z| z.norm() < 1e-6).collect();
        assert_eq!(zeros.len(), 2, "{:?}", s.poles);
        assert!(s
            .poles
            .iter()
            .filter(|z| z.norm() >= 1e-6)
            .all(|z| z.re < -0.1));
        assert!((care(&tr(&a), &(t.transpose() * &b), &tr(&q), &r).unwrap() - &s.p).norm() < 1e-12);

        // Discrete.
        let d = dlqr(&tr(&ad), &(t.transpose() * &bd), &tr(&q), &r).unwrap();
        assert_eq!(d.unobservable, 2);
        assert!(d.complete);
        assert!(dare_residual(&tr(&ad), &(t.transpose() * &bd), &tr(&q), &r, &d.p) < 1e-12);
        let kd = &d.k * t.transpose();
        assert!(
            (kd.columns(0, 2) - &d2.k).norm() < 1e-10 * d2.k.norm(),
            "{kd}"
        );
        assert!(kd.columns(2, 2).norm() < 1e-12 * d2.k.norm());
        let ones = d.poles.iter().filter(|z| (*z - 1.0).norm() < 1e-6).count();
        assert_eq!(ones, 2, "{:?}", d.poles);
        assert!(d
            .poles
            .iter()
            .filter(|z| (*z - 1.0).norm() >= 1e-6)
            .all(|z| z.norm() < 0.999));
    }
}

/// Model-following style: a constant command c (uncontrollable, at zero) that v must track,
/// `(v − c)²` weighted. ψ y are still unobservable, now next to an uncontrollable mode at zero
/// (the full cross-block equation would be singular).
#[test]
fn unobservable_chain_beside_an_uncontrollable_command() {
    let (a, b, q, r) = sway_yaw_chain();
    let mut a5 = DMatrix::<f64>::zeros(5, 5);
    a5.view_mut((0, 0), (4, 4)).copy_from(&a);
    let mut b5 = DMatrix::<f64>::zeros(5, 1);
    b5.view_mut((0, 0), (4, 1)).copy_from(&b);
    let mut q5 = DMatrix::<f64>::zeros(5, 5);
    q5.view_mut((0, 0), (4, 4)).copy_from(&q);
    q5[(4, 4)] = 2.0;
    q5[(0, 4)] = -2.0;
    q5[(4, 0)] = -2.0;
    let s5 = lqr(&a5, &b5, &q5, &r).unwrap();
    assert_eq!((s5.uncontrollable, s5.unobservable), (1, 2));
    assert!(s5.residual < 1e-12);
    assert!(s5.k.columns(2, 2).norm() < 1e-12 * s5.k.norm());
    // Reference: the same problem without ψ y.
    let keep = [0, 1, 4];
    let s3 = lqr(
        &a5.select_rows(&keep).select_columns(&keep),
        &b5.select_rows(&keep),
        &q5.select_rows(&keep).select_columns(&keep),
        &r,
    )
    .unwrap();
    assert!((s5.k.select_columns(&keep) - &s3.k).norm() < 1e-10 * s3.k.norm());
}

/// An unstable unobservable mode (v̇ = 0.4 v, unweighted) is not deflated. Its stabilizing
/// solution (K = 0.8, pole −0.4) is not what the doubling iteration finds without
/// detectability: it is reported, not silently left unstable.
#[test]
fn an_unstable_unobservable_mode_is_reported() {
    assert!(matches!(
        lqr(
            &DMatrix::from_element(1, 1, 0.4),
            &DMatrix::from_element(1, 1, 1.0),
            &DMatrix::zeros(1, 1),
            &DMatrix::from_element(1, 1, 1.0),
        ),
        Err(RiccatiError::NoStabilizingSolution { .. })
    ));
}
