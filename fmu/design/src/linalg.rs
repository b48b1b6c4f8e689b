//! Small dense linear-algebra building blocks shared by the design modules: Sylvester and Stein
//! equations through their Kronecker form, a least-squares fallback, and the orthogonal
//! controllability staircase used to deflate uncontrollable modes before a Riccati solve.
//!
//! The Kronecker form costs O((p·q)³); the design problems here are at most a few tens of states
//! (the 19-state composite of seed 000 gives 12·7 = 84 unknowns), where it is both the simplest
//! and an accurate choice (LU with partial pivoting on a well-posed linear system).

use nalgebra::{DMatrix, DVector};
use std::fmt;

/// Machine epsilon for `f64`.
pub const EPS: f64 = f64::EPSILON;

/// Largest entry magnitude the decompositions here accept. nalgebra's SVD and symmetric
/// eigensolver panic (or iterate forever) on NaN, and a product of two entries beyond `1e154`
/// overflows; at `1e150` squares, norms and the few products of the staircase stay finite. Any
/// physically meaningful design is many orders of magnitude inside it.
pub const MAX_ENTRY: f64 = 1e150;

/// A matrix the decompositions here cannot take: an entry that is not finite or beyond
/// [`MAX_ENTRY`]. `what` names the matrix as the caller knows it (`"Q"`, `"A"`, ...).
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfRange {
    pub what: &'static str,
    pub value: f64,
}

impl fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} has an entry {:e}; the decompositions take finite entries up to {MAX_ENTRY:e} in magnitude",
            self.what, self.value
        )
    }
}

impl std::error::Error for OutOfRange {}

/// `Ok` when every entry of `m` is finite and at most [`MAX_ENTRY`] in magnitude: checked before
/// every SVD or symmetric eigendecomposition, so no input reaches one as NaN.
pub fn in_range(what: &'static str, m: &DMatrix<f64>) -> Result<(), OutOfRange> {
    match m.iter().find(|x| x.is_nan() || x.abs() > MAX_ENTRY) {
        Some(&value) => Err(OutOfRange { what, value }),
        None => Ok(()),
    }
}

/// Frobenius norm.
pub fn fro(a: &DMatrix<f64>) -> f64 {
    a.norm()
}

/// `(a + aᵀ)/2`: Riccati and Lyapunov solutions are symmetric in exact arithmetic; iterations
/// drift by round-off, which is removed here.
pub fn symmetrize(a: &DMatrix<f64>) -> DMatrix<f64> {
    (a + a.transpose()) * 0.5
}

/// Outcome of a linear solve that may be singular.
pub struct Solved {
    /// The solution (the minimum-norm least-squares one when the system is singular).
    pub x: DVector<f64>,
    /// `true` if the system matrix was numerically singular and the least-squares fallback
    /// was used; `x` then solves the system only if it was consistent (see `residual`).
    pub singular: bool,
    /// `‖M x − rhs‖ / max(‖M‖‖x‖ + ‖rhs‖, tiny)`.
    pub residual: f64,
}

/// Solve `m x = rhs`: LU first, and a truncated-SVD minimum-norm least-squares solution when `m`
/// is numerically singular (rank tolerance `max(dim)·1e3·eps·σ_max`). The singular case arises by
/// design for Lyapunov equations of uncontrollable modes at zero (λᵢ + λⱼ = 0): the equation is
/// then either consistent (the modes are weighted zero; any solution will do and the minimum-norm
/// one is the natural choice) or inconsistent (no finite solution; the caller reports it).
/// `m` and `rhs` out of range ([`in_range`]) are an error, named `what`.
pub fn solve_robust(
    what: &'static str,
    m: &DMatrix<f64>,
    rhs: &DVector<f64>,
) -> Result<Solved, OutOfRange> {
    in_range(what, m)?;
    in_range(
        what,
        &DMatrix::from_column_slice(rhs.len(), 1, rhs.as_slice()),
    )?;
    let n = m.nrows();
    if n == 0 || m.ncols() == 0 {
        return Ok(Solved {
            x: DVector::zeros(m.ncols()),
            singular: false,
            residual: 0.0,
        });
    }
    let scale = |x: &DVector<f64>| (fro(m) * x.norm() + rhs.norm()).max(f64::MIN_POSITIVE);
    if m.ncols() == n {
        // LU first; accept it when the pivots do not reveal near-singularity and the solution
        // actually satisfies the system. The SVD is only paid for in the singular case.
        let lu = m.clone().lu();
        let uu = lu.u();
        let d: Vec<f64> = (0..n).map(|i| uu[(i, i)].abs()).collect();
        let dmax = d.iter().cloned().fold(0.0, f64::max);
        let dmin = d.iter().cloned().fold(f64::INFINITY, f64::min);
        if dmin > (n as f64) * 1e3 * EPS * dmax {
            if let Some(x) = lu.solve(rhs) {
                let residual = (m * &x - rhs).norm() / scale(&x);
                if residual < 1e-12 {
                    return Ok(Solved {
                        x,
                        singular: false,
                        residual,
                    });
                }
            }
        }
    }
    let svd = m.clone().svd(true, true);
    let smax = svd.singular_values.iter().cloned().fold(0.0, f64::max);
    let tol = (n.max(1) as f64) * 1e3 * EPS * smax;
    let singular = svd.singular_values.iter().any(|&s| s <= tol);
    let x = svd
        .solve(rhs, tol)
        .unwrap_or_else(|_| DVector::zeros(m.ncols()));
    let residual = (m * &x - rhs).norm() / scale(&x);
    Ok(Solved {
        x,
        singular,
        residual,
    })
}

/// `vec` (column-major stacking) of a matrix.
fn vec_of(a: &DMatrix<f64>) -> DVector<f64> {
    DVector::from_column_slice(a.as_slice())
}

fn unvec(x: &DVector<f64>, rows: usize, cols: usize) -> DMatrix<f64> {
    DMatrix::from_column_slice(rows, cols, x.as_slice())
}

/// Solve the Sylvester equation `a X + X b = c` (`a` p×p, `b` q×q, `c` p×q); `what` names it in
/// an [`OutOfRange`] error.
pub fn sylvester(
    what: &'static str,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, Solved), OutOfRange> {
    let (p, q) = (a.nrows(), b.nrows());
    // vec(aX) = (I_q ⊗ a) vec X, vec(Xb) = (bᵀ ⊗ I_p) vec X.
    let mut m = DMatrix::<f64>::zeros(p * q, p * q);
    for j in 0..q {
        for i in 0..p {
            let row = i + j * p;
            for k in 0..p {
                m[(row, k + j * p)] += a[(i, k)];
            }
            for l in 0..q {
                m[(row, i + l * p)] += b[(l, j)];
            }
        }
    }
    let s = solve_robust(what, &m, &vec_of(c))?;
    Ok((unvec(&s.x, p, q), s))
}

/// Solve the Stein (discrete Sylvester) equation `X − a X b = c` (`a` p×p, `b` q×q); `what`
/// names it in an [`OutOfRange`] error.
pub fn stein(
    what: &'static str,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, Solved), OutOfRange> {
    let (p, q) = (a.nrows(), b.nrows());
    // vec(aXb) = (bᵀ ⊗ a) vec X.
    let mut m = DMatrix::<f64>::identity(p * q, p * q);
    for j in 0..q {
        for i in 0..p {
            let row = i + j * p;
            for l in 0..q {
                let blj = b[(l, j)];
                if blj == 0.0 {
                    continue;
                }
                for k in 0..p {
                    m[(row, k + l * p)] -= a[(i, k)] * blj;
                }
            }
        }
    }
    let s = solve_robust(what, &m, &vec_of(c))?;
    Ok((unvec(&s.x, p, q), s))
}

/// Orthogonal controllability staircase (Van Dooren / Varga): an orthogonal `u` such that
///
/// ```text
/// uᵀ a u = [ Ac  A12 ]     uᵀ b = [ Bc ]
///          [ 0   Au  ]            [ 0  ]
/// ```
///
/// with `(Ac, Bc)` controllable (the first `nc` coordinates). Each step compresses the newest
/// sub-diagonal block with an SVD, so no powers of `a` (Krylov matrices) are ever formed: rank
/// decisions are made on well-scaled data. Returns `(u, nc)`.
///
/// `rel_tol` is relative to `max(‖a‖_F, ‖b‖_F)`; singular values below it count as zero. Modes
/// that are *exactly* uncontrollable by structure (the reference-model and command states of a
/// model-following composite) produce exact zeros and are always deflated.
///
/// `a` and `b` out of range ([`in_range`]) are an error naming them `"A"` and `"B"`; the
/// orthogonal steps keep every later block in range.
pub fn controllability_staircase(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    rel_tol: f64,
) -> Result<(DMatrix<f64>, usize), OutOfRange> {
    in_range("A", a)?;
    in_range("B", b)?;
    let n = a.nrows();
    let mut at = a.clone();
    let mut u = DMatrix::<f64>::identity(n, n);
    let scale = fro(a).max(fro(b)).max(f64::MIN_POSITIVE);
    let tol = rel_tol * scale;
    let mut row0 = 0usize;
    // The block whose column space (restricted to rows row0..n) is compressed next.
    let mut block = b.clone();
    loop {
        let p = n - row0;
        if p == 0 || block.ncols() == 0 {
            break;
        }
        let sub = block.rows(row0, p).into_owned();
        // Pad with p zero columns so the thin SVD returns a full p×p orthogonal U.
        let mut padded = DMatrix::<f64>::zeros(p, sub.ncols() + p);
        padded.columns_mut(0, sub.ncols()).copy_from(&sub);
        in_range("a block of the controllability staircase", &padded)?;
        let svd = padded.svd(true, false);
        let uu = svd.u.expect("svd u");
        let sv = svd.singular_values;
        let mut idx: Vec<usize> = (0..sv.len()).collect();
        idx.sort_by(|&i, &j| {
            sv[j]
                .partial_cmp(&sv[i])
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let r = idx.iter().filter(|&&i| sv[i] > tol).count();
        if r == 0 {
            break;
        }
        let mut us = DMatrix::<f64>::zeros(p, p);
        for (k, &i) in idx.iter().enumerate().take(p) {
            us.set_column(k, &uu.column(i));
        }
        let mut t = DMatrix::<f64>::identity(n, n);
        t.view_mut((row0, row0), (p, p)).copy_from(&us);
        at = t.transpose() * &at * &t;
        u = &u * &t;
        let prev = row0;
        row0 += r;
        if row0 >= n {
            break;
        }
        block = DMatrix::<f64>::zeros(n, r);
        block
            .view_mut((0, 0), (n, r))
            .copy_from(&at.columns(prev, r));
    }
    Ok((u, row0))
}
