//! Unit-level checks of ZOH, placement with complex poles, and polynomial helpers.

use auv_design::tf::{poly_from_roots, polymul, roots};
use auv_design::*;

#[test]
fn expm_matches_closed_forms() {
    // Rotation generator: exp([[0, w], [−w, 0]] t) = [[cos, sin], [−sin, cos]], large norm
    // to exercise scaling and squaring.
    let w = 37.0;
    let e = expm(&DMatrix::from_row_slice(2, 2, &[0.0, w, -w, 0.0])).unwrap();
    let want = DMatrix::from_row_slice(2, 2, &[w.cos(), w.sin(), -w.sin(), w.cos()]);
    assert!((e - want).norm() < 1e-12);
    // Nilpotent: exp(N) = I + N + N²/2.
    let n = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 2.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0]);
    let want = DMatrix::identity(3, 3) + &n + &n * &n * 0.5;
    assert!((expm(&n).unwrap() - want).norm() < 1e-14);
}

#[test]
fn zoh_of_double_integrator() {
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let t = 0.3;
    let (ad, bd) = zoh(&a, &b, t).unwrap();
    assert!((ad - DMatrix::from_row_slice(2, 2, &[1.0, t, 0.0, 1.0])).norm() < 1e-15);
    assert!((bd - DMatrix::from_row_slice(2, 1, &[t * t / 2.0, t])).norm() < 1e-15);
}

#[test]
fn place_complex_pairs_and_errors() {
    let a = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -1.0, -2.0, 0.5]);
    let b = DMatrix::from_row_slice(3, 1, &[0.0, 0.0, 1.0]);
    let poles = [
        Complex::new(-1.0, 2.0),
        Complex::new(-1.0, -2.0),
        Complex::new(-3.0, 0.0),
    ];
    let k = place(&a, &b, &poles).unwrap();
    let got = closed_loop_poles(&a, &b, &k).unwrap();
    for p in &poles {
        assert!(got.iter().any(|g| (g - p).norm() < 1e-9), "{got:?}");
    }
    // Unpaired complex pole.
    assert_eq!(
        place(
            &a,
            &b,
            &[
                Complex::new(-1.0, 2.0),
                Complex::new(-1.0, 1.0),
                Complex::new(-3.0, 0.0)
            ]
        ),
        Err(PlaceError::NotConjugate)
    );
    // Uncontrollable.
    let b0 = DMatrix::from_row_slice(3, 1, &[1.0, 0.0, 0.0]);
    let a0 = DMatrix::from_diagonal(&DVector::from_row_slice(&[-1.0, -2.0, -3.0]));
    assert!(matches!(
        place(&a0, &b0, &poles),
        Err(PlaceError::Uncontrollable { .. })
    ));
    // A controllability matrix that overflows is named, not an SVD of NaN.
    let a_huge = DMatrix::from_diagonal(&DVector::from_row_slice(&[1e120, -2.0, -3.0]));
    let b1 = DMatrix::from_row_slice(3, 1, &[1.0, 1.0, 1.0]);
    match place(&a_huge, &b1, &poles) {
        Err(PlaceError::OutOfRange(e)) => assert!(e.what.contains("controllability"), "{e}"),
        other => panic!("{other:?}"),
    }
    // Observer duality.
    let c = DMatrix::from_row_slice(1, 3, &[1.0, 0.0, 0.0]);
    let l = place_observer(&a, &c, &poles).unwrap();
    let got = eigenvalues(&(&a - &l * &c)).unwrap();
    for p in &poles {
        assert!(got.iter().any(|g| (g - p).norm() < 1e-9));
    }
}

#[test]
fn polynomials() {
    let p = poly_from_roots(&[Complex::new(1.0, 0.0), Complex::new(-2.0, 0.0)]).unwrap();
    assert_eq!(p, vec![1.0, 1.0, -2.0]);
    assert_eq!(polymul(&[1.0, 1.0], &[1.0, -1.0]), vec![1.0, 0.0, -1.0]);
    let r = roots(&[1.0, 0.1472, 0.2397]);
    for z in r {
        assert!(auv_design::tf::polyval_complex(&[1.0, 0.1472, 0.2397], z).norm() < 1e-12);
    }
}
