//! Zero-order-hold discretization.
//!
//! With the input held constant over each sample, `x((k+1)T) = e^{AT} x(kT) + (∫₀ᵀ e^{Aτ}dτ) B u(kT)`
//! (seed 001 eq. 3.9). Both terms come from one exponential of the block matrix
//! `[[A, B], [0, 0]]·T`, whose top row is `[Ad, Bd]`; this avoids inverting `A` (singular for the
//! AUV: depth and heading are pure integrators) and is what Matrix-x `DISCRETIZE` and MATLAB
//! `c2d(…, 'zoh')` compute.

use nalgebra::DMatrix;

/// Padé [13/13] coefficients (Higham 2005, "The scaling and squaring method for the matrix
/// exponential revisited").
const B13: [f64; 14] = [
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
];
/// Largest 1-norm for which the [13/13] approximant is accurate to unit round-off.
const THETA13: f64 = 5.371920351148152;

fn norm1(a: &DMatrix<f64>) -> f64 {
    (0..a.ncols())
        .map(|j| a.column(j).iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Matrix exponential by scaling and squaring with a [13/13] Padé approximant.
///
/// Written here (rather than using nalgebra's `exp`) so the algorithm and its accuracy bound are
/// explicit: the matrix is scaled by `2⁻ˢ` until `‖A‖₁ ≤ θ₁₃`, the Padé approximant is formed with
/// six matrix products and one LU solve, and the result is squared `s` times.
///
/// # Panics
/// If `a` is not square.
pub fn expm(a: &DMatrix<f64>) -> DMatrix<f64> {
    assert_eq!(a.nrows(), a.ncols(), "expm: matrix must be square");
    let n = a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    if n == 0 {
        return id;
    }
    let nrm = norm1(a);
    let s = if nrm > THETA13 {
        (nrm / THETA13).log2().ceil().max(0.0) as i32
    } else {
        0
    };
    let a = a * 2f64.powi(-s);
    let b = &B13;
    let a2 = &a * &a;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let u_inner = &a6 * (&a6 * b[13] + &a4 * b[11] + &a2 * b[9])
        + &a6 * b[7]
        + &a4 * b[5]
        + &a2 * b[3]
        + &id * b[1];
    let u = &a * u_inner;
    let v = &a6 * (&a6 * b[12] + &a4 * b[10] + &a2 * b[8])
        + &a6 * b[6]
        + &a4 * b[4]
        + &a2 * b[2]
        + &id * b[0];
    let num = &v + &u;
    let den = &v - &u;
    let mut r = den
        .lu()
        .solve(&num)
        .expect("expm: Padé denominator is nonsingular for ‖A‖₁ ≤ θ₁₃");
    for _ in 0..s {
        r = &r * &r;
    }
    r
}

/// Zero-order-hold discretization of `x' = A x + B u` with sample time `t`: returns `(Ad, Bd)`
/// with `Ad = e^{At}` and `Bd = ∫₀ᵗ e^{Aτ} dτ · B`.
///
/// # Panics
/// If the dimensions of `a` and `b` do not agree or `t` is not positive and finite.
pub fn zoh(a: &DMatrix<f64>, b: &DMatrix<f64>, t: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = a.nrows();
    let m = b.ncols();
    assert_eq!(a.ncols(), n, "zoh: A must be square");
    assert_eq!(b.nrows(), n, "zoh: B must have as many rows as A");
    assert!(
        t.is_finite() && t > 0.0,
        "zoh: sample time must be positive"
    );
    let mut blk = DMatrix::<f64>::zeros(n + m, n + m);
    blk.view_mut((0, 0), (n, n)).copy_from(&(a * t));
    blk.view_mut((0, n), (n, m)).copy_from(&(b * t));
    let e = expm(&blk);
    (
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
    )
}
