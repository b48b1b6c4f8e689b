//! The ZOH cache and the exact discretization at degenerate inputs.

use auv_design::zoh::*;
use auv_design::DMatrix;

#[test]
fn the_cache_keeps_each_exact_step_and_replaces_the_oldest() {
    let mut cache = ZohCache::default();
    let mut built = Vec::new();
    let mut get = |cache: &mut ZohCache<f64>, h: f64| {
        let slot = cache
            .prepare(h, |h| {
                built.push(h);
                Ok(h * 2.0)
            })
            .unwrap();
        *cache.entry(slot)
    };
    let h = 0.01f64;
    let near = f64::from_bits(h.to_bits() + 1);
    assert_eq!(get(&mut cache, h), 0.02);
    assert_eq!(get(&mut cache, near), near * 2.0);
    assert_eq!(get(&mut cache, h), 0.02);
    let size = ZohCache::<f64>::SIZE;
    for k in 2..size {
        get(&mut cache, k as f64);
    }
    get(&mut cache, h);
    get(&mut cache, 100.0);
    get(&mut cache, near);
    get(&mut cache, h);
    assert_eq!(
        built,
        [
            &[h, near][..],
            &(2..size).map(|k| k as f64).collect::<Vec<_>>(),
            &[100.0, h]
        ]
        .concat(),
        "each exact h built once, until the oldest (h) is replaced when full"
    );
    let failed = cache.prepare(1e9, |_| Err(ZohError::NotFinite));
    assert_eq!(failed, Err(ZohError::NotFinite));
}

#[test]
fn degenerate_input_gives_an_error_or_the_exact_limit_never_a_panic() {
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, -1.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let (ad, bd) = zoh(&a, &b, 0.0).unwrap();
    assert_eq!(ad, DMatrix::identity(2, 2));
    assert_eq!(bd, DMatrix::zeros(2, 1));
    assert!(zoh(&a, &b, 5e-324).is_ok());
    for t in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(zoh(&a, &b, t), Err(ZohError::SampleTime(_))),
            "t = {t}"
        );
    }
    // A·t overflows, or e^(A·t) does: errors, quickly.
    assert_eq!(zoh(&a, &b, 1.7e308), Err(ZohError::NotFinite));
    let big = DMatrix::from_element(2, 2, 1e300);
    assert_eq!(zoh(&big, &b, 0.01), Err(ZohError::NotFinite));
    assert_eq!(
        expm(&DMatrix::from_element(1, 1, f64::NAN)),
        Err(ZohError::NotFinite)
    );
    assert!(matches!(
        zoh(&a, &DMatrix::zeros(3, 1), 0.1),
        Err(ZohError::Dimensions { a: 2, b: 3 })
    ));
    assert!(matches!(
        expm(&DMatrix::zeros(2, 3)),
        Err(ZohError::NotSquare { rows: 2, cols: 3 })
    ));
}
