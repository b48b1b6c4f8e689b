//! Pole placement (SISO), observers by duality, the setpoint gain, and the
//! disturbance-augmented observer of seed 001 ch. IV.

use std::fmt;

use nalgebra::{Complex, DMatrix};

use crate::eig::eigenvalues;
use crate::linalg::{in_range, OutOfRange};
use crate::tf::{poly_from_roots, polyval_matrix};

/// Why a placement could not be done.
#[derive(Debug, Clone, PartialEq)]
pub enum PlaceError {
    /// Sizes do not agree (message names the matrix).
    Dimensions(String),
    /// `A`, `B` or the controllability matrix built from them has an entry that is not finite
    /// or too large for the SVD ([`crate::linalg::MAX_ENTRY`]).
    OutOfRange(OutOfRange),
    /// Only single-input placement (single-output observers) is implemented.
    NotSiso,
    /// The number of poles differs from the number of states.
    PoleCount {
        /// States.
        states: usize,
        /// Poles given.
        poles: usize,
    },
    /// Complex poles must come in conjugate pairs.
    NotConjugate,
    /// `(A, B)` is (numerically) uncontrollable: reciprocal condition number of the
    /// controllability matrix.
    Uncontrollable {
        /// `σ_min/σ_max` of the controllability matrix.
        rcond: f64,
    },
    /// The achieved closed-loop poles differ from the requested ones by more than 1e-6
    /// (relative): Ackermann's formula lost too much accuracy for this problem.
    Inaccurate {
        /// Largest pole error found.
        error: f64,
    },
    /// A matrix that must be inverted is singular (setpoint gain: the closed loop has a pole
    /// at 1 (discrete) or 0 (continuous), or a transmission zero there).
    Singular,
}

impl fmt::Display for PlaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlaceError::Dimensions(m) => write!(f, "place: inconsistent dimensions: {m}"),
            PlaceError::OutOfRange(e) => write!(f, "place: {e}"),
            PlaceError::NotSiso => write!(f, "place: only single-input (single-output) systems"),
            PlaceError::PoleCount { states, poles } => {
                write!(f, "place: {poles} poles given for {states} states")
            }
            PlaceError::NotConjugate => {
                write!(f, "place: complex poles must come in conjugate pairs")
            }
            PlaceError::Uncontrollable { rcond } => write!(
                f,
                "place: (A, B) is not controllable (controllability matrix rcond {rcond:.2e})"
            ),
            PlaceError::Inaccurate { error } => write!(
                f,
                "place: achieved poles deviate by {error:.2e}; the problem is too ill-conditioned \
                 for Ackermann's formula"
            ),
            PlaceError::Singular => write!(f, "place: singular matrix in setpoint gain"),
        }
    }
}

impl std::error::Error for PlaceError {}

impl From<OutOfRange> for PlaceError {
    fn from(e: OutOfRange) -> Self {
        PlaceError::OutOfRange(e)
    }
}

/// Largest distance between the requested and achieved poles, each matched to its nearest
/// unused partner, relative to `1 + |pole|`.
fn pole_error(want: &[Complex<f64>], got: &[Complex<f64>]) -> f64 {
    let mut used = vec![false; got.len()];
    let mut worst: f64 = 0.0;
    for w in want {
        let mut best = (f64::INFINITY, usize::MAX);
        for (j, g) in got.iter().enumerate() {
            if !used[j] {
                let d = (w - g).norm();
                if d < best.0 {
                    best = (d, j);
                }
            }
        }
        if best.1 == usize::MAX {
            return f64::INFINITY;
        }
        used[best.1] = true;
        worst = worst.max(best.0 / (1.0 + w.norm()));
    }
    worst
}

/// State-feedback gain `K` (1×n) such that `A − B K` has the given poles (single input),
/// by Ackermann's formula `K = e_nᵀ 𝒞⁻¹ φ(A)`, `𝒞 = [B, AB, …, Aⁿ⁻¹B]`, `φ` the desired
/// characteristic polynomial. Works for continuous and discrete systems alike (Matrix-x
/// `POLEPLACE`, MATLAB `acker`).
///
/// Conditioning: `𝒞` has condition number growing roughly geometrically with `n`, so Ackermann
/// is only used for the small models it is meant for (n ≲ 6–8); `e_nᵀ𝒞⁻¹` is obtained by an LU
/// solve with `𝒞ᵀ` (no explicit inverse), the controllability matrix's reciprocal condition
/// number is checked, and the achieved poles are verified against the requested ones, so an
/// inaccurate gain is an error rather than a silent surprise.
pub fn place(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    poles: &[Complex<f64>],
) -> Result<DMatrix<f64>, PlaceError> {
    let n = a.nrows();
    if a.ncols() != n {
        return Err(PlaceError::Dimensions("A is not square".into()));
    }
    if b.nrows() != n {
        return Err(PlaceError::Dimensions(format!(
            "B has {} rows, A has {n}",
            b.nrows()
        )));
    }
    if b.ncols() != 1 {
        return Err(PlaceError::NotSiso);
    }
    if poles.len() != n {
        return Err(PlaceError::PoleCount {
            states: n,
            poles: poles.len(),
        });
    }
    in_range("A", a)?;
    in_range("B", b)?;
    let phi = poly_from_roots(poles).ok_or(PlaceError::NotConjugate)?;
    let mut ctrb = DMatrix::<f64>::zeros(n, n);
    let mut col = b.clone();
    for j in 0..n {
        ctrb.set_column(j, &col.column(0));
        col = a * col;
    }
    in_range("the controllability matrix [B, AB, ...]", &ctrb)?;
    let sv = ctrb.clone().singular_values();
    let smax = sv.iter().cloned().fold(0.0, f64::max);
    let smin = sv.iter().cloned().fold(f64::INFINITY, f64::min);
    let rcond = if smax > 0.0 { smin / smax } else { 0.0 };
    if rcond < 1e-13 {
        return Err(PlaceError::Uncontrollable { rcond });
    }
    let mut en = DMatrix::<f64>::zeros(n, 1);
    en[(n - 1, 0)] = 1.0;
    let w = ctrb
        .transpose()
        .lu()
        .solve(&en)
        .ok_or(PlaceError::Uncontrollable { rcond })?;
    let k = w.transpose() * polyval_matrix(&phi, a);
    let got = eigenvalues(&(a - b * &k)).unwrap_or_default();
    let err = pole_error(poles, &got);
    if err.is_nan() || err > 1e-6 {
        return Err(PlaceError::Inaccurate { error: err });
    }
    Ok(k)
}

/// Observer gain `L` (n×1) such that `A − L C` has the given poles (single output), by duality:
/// `L = place(Aᵀ, Cᵀ, poles)ᵀ` (Matrix-x `POLEPLACE(A', C', POLES)'`).
pub fn place_observer(
    a: &DMatrix<f64>,
    c: &DMatrix<f64>,
    poles: &[Complex<f64>],
) -> Result<DMatrix<f64>, PlaceError> {
    if c.nrows() != 1 {
        return Err(PlaceError::NotSiso);
    }
    if c.ncols() != a.nrows() {
        return Err(PlaceError::Dimensions(format!(
            "C has {} columns, A has {} states",
            c.ncols(),
            a.nrows()
        )));
    }
    Ok(place(&a.transpose(), &c.transpose(), poles)?.transpose())
}

/// Discrete setpoint gain `N = {C [I − (Ad − Bd K)]⁻¹ Bd}⁻¹` (seed 001 eq. 3.10 and ch. IV.D:
/// `u = −K x + N r` gives `y_ss = r` at steady state `x = (Ad − Bd K) x + Bd N r`).
pub fn setpoint_gain(
    ad: &DMatrix<f64>,
    bd: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
) -> Result<DMatrix<f64>, PlaceError> {
    let n = ad.nrows();
    check_setpoint_dims(ad, bd, c, k)?;
    let m = DMatrix::<f64>::identity(n, n) - (ad - bd * k);
    let x = m.lu().solve(bd).ok_or(PlaceError::Singular)?;
    (c * x).try_inverse().ok_or(PlaceError::Singular)
}

/// Continuous setpoint gain `N = −{C (A − B K)⁻¹ B}⁻¹` (steady state `0 = (A − BK) x + B N r`).
pub fn setpoint_gain_continuous(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
) -> Result<DMatrix<f64>, PlaceError> {
    check_setpoint_dims(a, b, c, k)?;
    let x = (a - b * k).lu().solve(b).ok_or(PlaceError::Singular)?;
    (-(c * x)).try_inverse().ok_or(PlaceError::Singular)
}

fn check_setpoint_dims(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
) -> Result<(), PlaceError> {
    let n = a.nrows();
    let ok = a.ncols() == n
        && b.nrows() == n
        && c.ncols() == n
        && k.nrows() == b.ncols()
        && k.ncols() == n
        && c.nrows() == b.ncols();
    if ok {
        Ok(())
    } else {
        Err(PlaceError::Dimensions(
            "setpoint gain needs A n×n, B n×m, C m×n, K m×n".into(),
        ))
    }
}

/// The disturbance-augmented observer of seed 001 ch. IV (eq. 4.1–4.4): a constant disturbance
/// `w` entering through `E` is an extra state (`w_{k+1} = w_k`), and one observer estimates both
/// from the measured output:
///
/// ```text
/// [x̂; ŵ]_{k+1} = AO [x̂; ŵ]_k + BO u_k + L (y_k − CO [x̂; ŵ]_k),
/// AO = [[Ad, E], [0, 1]],  BO = [Bd; 0],  CO = [C, 0],
/// u_k = −K x̂_k − M ŵ_k + N r.
/// ```
///
/// `L = [Ko; K1]` are the state- and disturbance-observer gains (the DISTPOLE listing's
/// `KO = POLEPLACE(AO', CO', OPOLES)`), and `M` cancels the disturbance's steady-state effect
/// (`B M = E`, seed 001 eq. 4.5; `M = 1` when the disturbance is lumped at the input, `E = B`).
#[derive(Debug, Clone)]
pub struct DisturbanceObserver {
    /// `AO`, (n+1)×(n+1).
    pub ao: DMatrix<f64>,
    /// `BO`, (n+1)×1.
    pub bo: DMatrix<f64>,
    /// `CO`, 1×(n+1).
    pub co: DMatrix<f64>,
    /// Full observer gain `L`, (n+1)×1.
    pub l: DMatrix<f64>,
    /// State part `Ko` of `L` (first n entries), n×1.
    pub state_gain: DMatrix<f64>,
    /// Disturbance part `K1` of `L` (last entry).
    pub disturbance_gain: f64,
    /// Disturbance compensation gain `M = (BᵀB)⁻¹ Bᵀ E` (exact when `E` is in the range of `B`).
    pub m: f64,
}

/// Build the disturbance-augmented observer for `x_{k+1} = Ad x + Bd u + E w`, `y = C x`
/// (single input, single output, scalar constant `w`) with observer poles `poles` (n+1 of them).
pub fn disturbance_observer(
    ad: &DMatrix<f64>,
    bd: &DMatrix<f64>,
    e: &DMatrix<f64>,
    c: &DMatrix<f64>,
    poles: &[Complex<f64>],
) -> Result<DisturbanceObserver, PlaceError> {
    let n = ad.nrows();
    if bd.ncols() != 1 || e.ncols() != 1 || c.nrows() != 1 {
        return Err(PlaceError::NotSiso);
    }
    if ad.ncols() != n || bd.nrows() != n || e.nrows() != n || c.ncols() != n {
        return Err(PlaceError::Dimensions(
            "disturbance observer needs Ad n×n, Bd n×1, E n×1, C 1×n".into(),
        ));
    }
    let mut ao = DMatrix::<f64>::zeros(n + 1, n + 1);
    ao.view_mut((0, 0), (n, n)).copy_from(ad);
    ao.view_mut((0, n), (n, 1)).copy_from(e);
    ao[(n, n)] = 1.0;
    let mut bo = DMatrix::<f64>::zeros(n + 1, 1);
    bo.view_mut((0, 0), (n, 1)).copy_from(bd);
    let mut co = DMatrix::<f64>::zeros(1, n + 1);
    co.view_mut((0, 0), (1, n)).copy_from(c);
    let l = place_observer(&ao, &co, poles)?;
    let btb = (bd.transpose() * bd)[(0, 0)];
    if btb == 0.0 {
        return Err(PlaceError::Singular);
    }
    let m = (bd.transpose() * e)[(0, 0)] / btb;
    Ok(DisturbanceObserver {
        state_gain: l.rows(0, n).into_owned(),
        disturbance_gain: l[(n, 0)],
        ao,
        bo,
        co,
        l,
        m,
    })
}
