//! Eigenvalues for reporting (closed-loop poles, open-loop modes).
//!
//! faer's dense eigen-solver (Hessenberg + multishift QR, LAPACK-grade) is used rather than a
//! hand-written QR iteration; the result is converted to `nalgebra::Complex` and sorted so reports
//! and tests are deterministic.

use nalgebra::{Complex, DMatrix};

/// All eigenvalues of the square matrix `a`, sorted by real part, then imaginary part
/// (so a conjugate pair appears as `re - j·im`, `re + j·im`).
///
/// Returns `None` if `a` is not square or the QR iteration did not converge.
pub fn eigenvalues(a: &DMatrix<f64>) -> Option<Vec<Complex<f64>>> {
    if a.nrows() != a.ncols() {
        return None;
    }
    let n = a.nrows();
    if n == 0 {
        return Some(Vec::new());
    }
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let ev = m.eigenvalues().ok()?;
    let mut v: Vec<Complex<f64>> = ev.iter().map(|z| Complex::new(z.re, z.im)).collect();
    // Conjugate pairs come out with tiny asymmetric round-off in the real part; clean exact
    // real eigenvalues' imaginary dust so sorting is stable.
    for z in v.iter_mut() {
        if z.im.abs() <= 1e-14 * (1.0 + z.re.abs()) {
            z.im = 0.0;
        }
    }
    v.sort_by(|x, y| {
        x.re.partial_cmp(&y.re)
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(x.im.partial_cmp(&y.im).unwrap_or(std::cmp::Ordering::Equal))
    });
    Some(v)
}

/// Poles of `A - B K` (state feedback `u = -K x`), continuous or discrete alike.
pub fn closed_loop_poles(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    k: &DMatrix<f64>,
) -> Option<Vec<Complex<f64>>> {
    if b.nrows() != a.nrows() || k.nrows() != b.ncols() || k.ncols() != a.ncols() {
        return None;
    }
    eigenvalues(&(a - b * k))
}
