//! State space → transfer function, and the polynomial helpers the design modules share.
//!
//! Polynomials are `Vec<f64>` of coefficients, **highest power first** (MATLAB's convention, so
//! `[1.0, 0.1472, 0.2397]` is `s² + 0.1472 s + 0.2397`, as printed in seed 002 eq. 60-62).

use nalgebra::{Complex, DMatrix};

use crate::eig::eigenvalues;

/// `p(x)` by Horner's rule.
pub fn polyval(p: &[f64], x: f64) -> f64 {
    p.iter().fold(0.0, |acc, &c| acc * x + c)
}

/// `p(z)` for complex `z`.
pub fn polyval_complex(p: &[f64], z: Complex<f64>) -> Complex<f64> {
    p.iter().fold(Complex::new(0.0, 0.0), |acc, &c| {
        acc * z + Complex::new(c, 0.0)
    })
}

/// Matrix polynomial `p(A)` by Horner's rule (Ackermann's formula needs the desired
/// characteristic polynomial evaluated at `A`).
pub fn polyval_matrix(p: &[f64], a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    p.iter()
        .fold(DMatrix::zeros(n, n), |acc, &c| acc * a + &id * c)
}

/// Product of two polynomials.
pub fn polymul(a: &[f64], b: &[f64]) -> Vec<f64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// Sum of two polynomials (aligned at the constant term).
pub fn polyadd(a: &[f64], b: &[f64]) -> Vec<f64> {
    let n = a.len().max(b.len());
    let mut out = vec![0.0; n];
    for (i, &x) in a.iter().rev().enumerate() {
        out[n - 1 - i] += x;
    }
    for (i, &x) in b.iter().rev().enumerate() {
        out[n - 1 - i] += x;
    }
    out
}

/// Drop leading coefficients with `|c| ≤ tol · max|c|` (keeps at least one coefficient).
pub fn trim(p: &[f64], tol: f64) -> Vec<f64> {
    let m = p.iter().map(|c| c.abs()).fold(0.0, f64::max);
    let first = p
        .iter()
        .position(|c| c.abs() > tol * m)
        .unwrap_or(p.len().saturating_sub(1));
    p[first..].to_vec()
}

/// Monic real polynomial with the given roots. Complex roots must come in conjugate pairs
/// (checked to a relative 1e-9); returns `None` otherwise.
pub fn poly_from_roots(roots: &[Complex<f64>]) -> Option<Vec<f64>> {
    let mut c = vec![Complex::new(1.0, 0.0)];
    for &r in roots {
        let mut next = vec![Complex::new(0.0, 0.0); c.len() + 1];
        for (i, &ci) in c.iter().enumerate() {
            next[i] += ci;
            next[i + 1] -= ci * r;
        }
        c = next;
    }
    let scale = c.iter().map(|z| z.norm()).fold(1.0, f64::max);
    if c.iter().any(|z| z.im.abs() > 1e-9 * scale) {
        return None;
    }
    Some(c.iter().map(|z| z.re).collect())
}

/// Roots of a polynomial, as eigenvalues of its companion matrix.
pub fn roots(p: &[f64]) -> Vec<Complex<f64>> {
    let p = trim(p, 0.0);
    let n = p.len().saturating_sub(1);
    if n == 0 {
        return Vec::new();
    }
    let mut comp = DMatrix::<f64>::zeros(n, n);
    for j in 0..n {
        comp[(0, j)] = -p[j + 1] / p[0];
    }
    for i in 1..n {
        comp[(i, i - 1)] = 1.0;
    }
    eigenvalues(&comp).unwrap_or_default()
}

/// Characteristic polynomial `det(sI − A)` and the adjugate coefficients, by the
/// Faddeev–LeVerrier recursion: `adj(sI − A) = Σₖ Nₖ s^{n−1−k}` with `N₀ = I`,
/// `cₖ = −tr(A Nₖ₋₁)/k`, `Nₖ = A Nₖ₋₁ + cₖ I`.
///
/// Chosen because it gives numerator and denominator of every channel at once, with exact zero
/// coefficients where the structure has them (no eigenvalue round-off). Its round-off grows with
/// the order and the spread of the eigenvalues, so it is meant for the low-order (n ≲ 10),
/// reasonably scaled models of the seeds; [`roots`] / [`poly_from_roots`] are the alternative.
pub fn faddeev_leverrier(a: &DMatrix<f64>) -> (Vec<f64>, Vec<DMatrix<f64>>) {
    let n = a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    let mut coeffs = vec![1.0];
    let mut adj = Vec::with_capacity(n);
    let mut nk = id.clone();
    for k in 1..=n {
        let an = a * &nk;
        let ck = -an.trace() / k as f64;
        coeffs.push(ck + 0.0); // `+ 0.0` turns a -0.0 into 0.0 for printing
        adj.push(nk);
        nk = an + &id * ck;
    }
    (coeffs, adj)
}

/// A SISO transfer function `num(s)/den(s)` (or `num(z)/den(z)`), highest power first.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    /// Numerator coefficients.
    pub num: Vec<f64>,
    /// Denominator coefficients (monic).
    pub den: Vec<f64>,
}

impl TransferFunction {
    /// Value at complex frequency `s`.
    pub fn eval(&self, s: Complex<f64>) -> Complex<f64> {
        polyval_complex(&self.num, s) / polyval_complex(&self.den, s)
    }
}

/// Indices of the states structurally connected to input `j` *and* output `i` (the
/// structural minimal realization, like MATLAB `sminreal`, which `tf(ss)` applies per channel:
/// that is why seed 002 prints second-order `q/δ` and `θ/δ` from the third-order model). Exact —
/// it only looks at which entries are exactly zero.
pub fn structural_states(a: &DMatrix<f64>, b_col: &[f64], c_row: &[f64]) -> Vec<usize> {
    let n = a.nrows();
    let mut reach: Vec<bool> = (0..n).map(|k| b_col[k] != 0.0).collect();
    let mut obs: Vec<bool> = (0..n).map(|k| c_row[k] != 0.0).collect();
    loop {
        let mut changed = false;
        for i in 0..n {
            for k in 0..n {
                if a[(i, k)] != 0.0 {
                    if reach[k] && !reach[i] {
                        reach[i] = true;
                        changed = true;
                    }
                    if obs[i] && !obs[k] {
                        obs[k] = true;
                        changed = true;
                    }
                }
            }
        }
        if !changed {
            break;
        }
    }
    (0..n).filter(|&k| reach[k] && obs[k]).collect()
}

/// Transfer function from input `input` to every output of `x' = Ax + Bu, y = Cx + Du`
/// (continuous `s` or discrete `z` alike). `structural = true` first removes the states not
/// structurally connected to that input/output pair (MATLAB `tf(ss)` behaviour), so a channel is
/// not padded with cancelled pole-zero pairs; `false` keeps the full order `n`.
///
/// # Panics
/// On inconsistent dimensions.
pub fn ss2tf(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    d: &DMatrix<f64>,
    input: usize,
    structural: bool,
) -> Vec<TransferFunction> {
    let n = a.nrows();
    assert!(
        a.ncols() == n && b.nrows() == n && c.ncols() == n,
        "ss2tf: dimensions"
    );
    assert!(
        d.nrows() == c.nrows() && d.ncols() == b.ncols(),
        "ss2tf: D dimensions"
    );
    (0..c.nrows())
        .map(|out| {
            let bcol: Vec<f64> = b.column(input).iter().cloned().collect();
            let crow: Vec<f64> = c.row(out).iter().cloned().collect();
            let keep: Vec<usize> = if structural {
                structural_states(a, &bcol, &crow)
            } else {
                (0..n).collect()
            };
            let k = keep.len();
            let ar = DMatrix::from_fn(k, k, |i, j| a[(keep[i], keep[j])]);
            let br: Vec<f64> = keep.iter().map(|&i| bcol[i]).collect();
            let cr: Vec<f64> = keep.iter().map(|&i| crow[i]).collect();
            let (den, adj) = faddeev_leverrier(&ar);
            let dd = d[(out, input)];
            // num(s) = C adj(sI−A) B + D det(sI−A)
            let mut num = vec![0.0; k + 1];
            for (p, nk) in adj.iter().enumerate() {
                let mut v = 0.0;
                for i in 0..k {
                    for j in 0..k {
                        v += cr[i] * nk[(i, j)] * br[j];
                    }
                }
                num[p + 1] = v;
            }
            for (p, &dc) in den.iter().enumerate() {
                num[p] += dd * dc;
            }
            TransferFunction {
                num: trim(&num, 0.0),
                den,
            }
        })
        .collect()
}
