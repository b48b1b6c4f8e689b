//! The Gauss–Markov process alone: steps compose (the law of one step of h is that of two of
//! h/2) and keep the stationary variance; the seeded normals have unit variance.

use auv_ocean::gauss_markov::{Normals, Process};

/// The mean factor and the added variance of one step of `h` (the draw's coefficient
/// squared), from the process itself.
fn law(p: &Process, h: f64) -> (f64, f64) {
    let a = p.advance(1.0, h, 0.0);
    let b = p.advance(0.0, h, 1.0);
    (a, b * b)
}

/// Two steps of h/2 have the law of one step of h (mean factor and variance), so the
/// values at the communication points do not depend on how the time was cut; and the
/// stationary variance σ² is kept by every step, down to steps far below τ.
#[test]
fn steps_compose_and_keep_the_stationary_variance() {
    let p = Process {
        tau: 20.0,
        sigma: 0.3,
    };
    for h in [1e-9, 1e-3, 0.05, 2.0, 20.0, 500.0] {
        let (a, v) = law(&p, h);
        let (a2, v2) = law(&p, h / 2.0);
        assert!((a2 * a2 - a).abs() <= 1e-15, "h = {h}: mean factor");
        let composed = v2 * a2 * a2 + v2;
        assert!(
            (composed - v).abs() <= 1e-14 * v,
            "h = {h}: {composed} vs {v}"
        );
        let stationary = a * a * p.sigma * p.sigma + v;
        assert!(
            (stationary / (p.sigma * p.sigma) - 1.0).abs() < 1e-14,
            "h = {h}"
        );
    }
    // A step far below τ adds σ² 2h/τ of variance, to full precision.
    let (_, v) = law(&p, 1e-9);
    assert!((v / (0.09 * 2e-9 / 20.0) - 1.0).abs() < 1e-8, "{v}");
}

#[test]
fn normals_have_unit_variance_and_the_pair_is_uncorrelated() {
    let mut g = Normals::new(5);
    let n = 200_000;
    let (mut s, mut c, mut sc) = (0.0, 0.0, 0.0);
    for _ in 0..n {
        let [a, b] = g.pair();
        s += a * a;
        c += b * b;
        sc += a * b;
    }
    let n = n as f64;
    // Standard errors: √(2/n) = 0.0032 on each variance, 1/√n = 0.0022 on the correlation.
    assert!(
        (s / n - 1.0).abs() < 0.012 && (c / n - 1.0).abs() < 0.012,
        "{} {}",
        s / n,
        c / n
    );
    assert!((sc / n).abs() < 0.008, "{}", sc / n);
}
