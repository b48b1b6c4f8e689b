//! Zero-order-hold discretization.
//!
//! With the input held constant over each sample, `x((k+1)T) = e^{AT} x(kT) + (∫₀ᵀ e^{Aτ}dτ) B u(kT)`
//! (seed 001 eq. 3.9). Both terms come from one exponential of the block matrix
//! `[[A, B], [0, 0]]·T`, whose top row is `[Ad, Bd]`; this avoids inverting `A` (singular for the
//! AUV: depth and heading are pure integrators) and is what Matrix-x `DISCRETIZE` and MATLAB
//! `c2d(…, 'zoh')` compute.

use nalgebra::DMatrix;
use std::fmt;

/// Why a matrix exponential or ZOH cannot be computed. Every input gives a
/// result or one of these, never a panic or an endless loop (the FMUs call
/// [`zoh`] with whatever step a master asks for).
#[derive(Debug, Clone, PartialEq)]
pub enum ZohError {
    /// The matrix to exponentiate is not square.
    NotSquare { rows: usize, cols: usize },
    /// `B` does not have as many rows as `A`.
    Dimensions { a: usize, b: usize },
    /// The sample time is negative or not finite.
    SampleTime(f64),
    /// An entry of `A·t`, `B·t` or of the exponential is not finite (overflow).
    NotFinite,
}

impl fmt::Display for ZohError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ZohError::NotSquare { rows, cols } => {
                write!(f, "the matrix is {rows}×{cols}, not square")
            }
            ZohError::Dimensions { a, b } => {
                write!(f, "B has {b} rows, A has {a}")
            }
            ZohError::SampleTime(t) => {
                write!(f, "the sample time {t} is negative or not finite")
            }
            ZohError::NotFinite => write!(
                f,
                "the exponential is not finite (A·t, B·t or e^(A·t) overflows)"
            ),
        }
    }
}

impl std::error::Error for ZohError {}

fn all_finite(m: &DMatrix<f64>) -> bool {
    m.iter().all(|x| x.is_finite())
}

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
/// An error if `a` is not square or the input or result is not finite; the
/// number of squarings is at most about 1030 (the exponent range of `f64`).
pub fn expm(a: &DMatrix<f64>) -> Result<DMatrix<f64>, ZohError> {
    if a.nrows() != a.ncols() {
        return Err(ZohError::NotSquare {
            rows: a.nrows(),
            cols: a.ncols(),
        });
    }
    if !all_finite(a) {
        return Err(ZohError::NotFinite);
    }
    let n = a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    if n == 0 {
        return Ok(id);
    }
    let nrm = norm1(a);
    if !nrm.is_finite() {
        return Err(ZohError::NotFinite);
    }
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
    // Nonsingular for ‖A‖₁ ≤ θ₁₃ (Higham 2005); refused rather than trusted.
    let mut r = den.lu().solve(&num).ok_or(ZohError::NotFinite)?;
    for _ in 0..s {
        r = &r * &r;
        if !all_finite(&r) {
            return Err(ZohError::NotFinite);
        }
    }
    Ok(r)
}

/// Zero-order-hold discretization of `x' = A x + B u` with sample time `t`: returns `(Ad, Bd)`
/// with `Ad = e^{At}` and `Bd = ∫₀ᵗ e^{Aτ} dτ · B`; `t = 0` gives `(I, 0)`.
/// An error if the dimensions of `a` and `b` do not agree, `t` is negative or
/// not finite, or the result overflows.
pub fn zoh(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    t: f64,
) -> Result<(DMatrix<f64>, DMatrix<f64>), ZohError> {
    let n = a.nrows();
    let m = b.ncols();
    if a.ncols() != n {
        return Err(ZohError::NotSquare {
            rows: n,
            cols: a.ncols(),
        });
    }
    if b.nrows() != n {
        return Err(ZohError::Dimensions { a: n, b: b.nrows() });
    }
    if !(t.is_finite() && t >= 0.0) {
        return Err(ZohError::SampleTime(t));
    }
    let mut blk = DMatrix::<f64>::zeros(n + m, n + m);
    blk.view_mut((0, 0), (n, n)).copy_from(&(a * t));
    blk.view_mut((0, n), (n, m)).copy_from(&(b * t));
    let e = expm(&blk)?;
    Ok((
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
    ))
}

/// The ZOHs of the last few distinct step sizes, each kept for its exact `h` (its bits), in
/// whatever form the caller steps with (`(Ad, Bd)` matrices, fixed-size arrays for a hot loop).
///
/// The FMI layer hands a model `h` as the difference of two communication times `t0 + n·h`,
/// so a master's fixed step arrives as a handful of values a few ulps apart (16 distinct ones
/// over a 200 s run at 0.01 s, a few at a time as t grows). A cache of the last step alone
/// missed on most steps and recomputed the matrix exponential every time. Since every entry
/// is the ZOH of exactly its `h`, results are bit for bit those of computing it each step.
#[derive(Clone, Debug)]
pub struct ZohCache<T> {
    entries: Vec<(u64, T)>,
    /// The slot the next new step size replaces once the cache is full.
    next: usize,
}

impl<T> Default for ZohCache<T> {
    fn default() -> Self {
        ZohCache {
            entries: Vec::new(),
            next: 0,
        }
    }
}

impl<T> ZohCache<T> {
    /// Distinct step sizes kept.
    pub const SIZE: usize = 8;

    /// The slot holding the entry for exactly `h`, built by `make(h)` if it is not there; an
    /// error (e.g. the exponential overflows at a huge `h`) leaves the cache as it was.
    pub fn prepare(
        &mut self,
        h: f64,
        make: impl FnOnce(f64) -> Result<T, ZohError>,
    ) -> Result<usize, ZohError> {
        let bits = h.to_bits();
        if let Some(i) = self.entries.iter().position(|(b, _)| *b == bits) {
            return Ok(i);
        }
        let entry = (bits, make(h)?);
        if self.entries.len() < Self::SIZE {
            self.entries.push(entry);
            Ok(self.entries.len() - 1)
        } else {
            let i = self.next;
            self.entries[i] = entry;
            self.next = (i + 1) % Self::SIZE;
            Ok(i)
        }
    }

    /// The entry in `slot` (from [`ZohCache::prepare`]).
    pub fn entry(&self, slot: usize) -> &T {
        &self.entries[slot].1
    }
}
