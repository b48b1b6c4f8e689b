//! Continuous (CARE) and discrete (DARE) algebraic Riccati equations and LQR gains.
//!
//! # Method, and why
//!
//! The model-following composite systems of seed 000 (eq. 4.26: plant, reference model and
//! constant model commands in one state vector) have *exactly uncontrollable* modes — the whole
//! reference model and the command states, which include repeated eigenvalues at zero. Their
//! Hamiltonian (or symplectic pencil) then has eigenvalues on the imaginary axis (unit circle), so
//! the n-dimensional stable invariant subspace that the eigenvector method of seed 000 eq. 4.7
//! needs does not exist; seed 000 ch. V.C perturbed the zeros to `-λᵢ` to get distinct
//! eigenvalues, which makes the problem solvable but extremely ill-conditioned (the cost of the
//! command states grows like `1/λ`) and changes the answer by `O(λ)`.
//!
//! Here the uncontrollable part (and the unobservable part of the controllable one) is removed
//! *exactly* instead:
//!
//! 1. An orthogonal controllability staircase ([`crate::linalg::controllability_staircase`])
//!    gives `Uᵀ A U = [[Ac, A12], [0, Au]]`, `Uᵀ B = [Bc; 0]` with `(Ac, Bc)` controllable.
//!    Structural zeros stay exact zeros, so the composite's model and command states are
//!    deflated without any tolerance games.
//! 2. *Observability deflation of the controllable part.* Unweighted modes that nothing weighted
//!    depends on (seed 000: the plant's `x y ψ`, with a Jordan chain `ψ → y` at zero) are
//!    controllable but unobservable from the cost. On the imaginary axis (unit circle) they are
//!    the critical case in which the Hamiltonian has no stable invariant subspace and the
//!    doubling iteration stalls (the 19-state composite reported `NotConverged`). They are removed
//!    exactly, too: the orthogonal observability staircase ([`observability_staircase`], the
//!    controllability staircase of the dual pair `(Acᵀ, Qcc^{1/2})`) splits the controllable
//!    coordinates as `Vᵀ Ac V = [[Aco, 0], [A21, Acn]]`, `Qcc^{1/2} V = [Cco, 0]`, the last block
//!    spanning `N`, the largest `Ac`-invariant subspace in `ker Qcc`. The cost of a trajectory
//!    does not depend on the component of the initial state in `N`, so the value function does
//!    not either: `P` is zero on `N` (`P v = 0` for `v ∈ N`, including the cross block `Pcu`), and
//!    `K v = 0`. The Riccati equation is then solved for `(Aco, Bco, Qco, R)` only and
//!    `Pcc = Vo Pco Voᵀ`; in closed loop the modes of `N` keep their open-loop eigenvalues
//!    (`σ(A − BK) = σ(Aco − Bco Kco) ∪ σ(Acn) ∪ σ(Au)`).
//!    This is done only when every eigenvalue of `Acn` lies in the closed left half plane
//!    (closed unit disk), up to [`UNOBSERVABLE_TOL`]; the result is then the maximal solution,
//!    the one whose closed loop has its spectrum in the closed left half plane (unit disk), and
//!    for stable unobservable modes it is the ordinary stabilizing solution. If an unobservable
//!    mode is unstable nothing is deflated (zero `P` and `K` on it would leave it unstable; the
//!    stabilizing solution would have to move it to its mirror image). The doubling iteration
//!    needs `(A, Q)` detectable for that and does not find it either, so such problems end in
//!    [`RiccatiError::NoStabilizingSolution`] (as before this deflation existed).
//!    Known limitation: on the ZOH (0.1 s) of the seed 000 19-state composite the staircase of
//!    the sampled `Ac` finds only one of the three unobservable modes at one and `dlqr` does not
//!    meet the residual bound; the discrete unobservable-chain test (`tests/it/riccati.rs`) passes.
//!    The staircase runs on the controllable part, after step 1, so that the exact structural
//!    zeros step 1 relies on are not rotated into round-off (an orthogonal observability
//!    deflation of the whole composite mixes plant and model coordinates: seed 000's common depth
//!    offset `z + z_m` and bow-plane command difference `δbp − δbs` are unobservable as well).
//! 3. The Riccati equation of the (observable part of the) controllable part
//!    `(Aco, Bco, Qco, R)` is solved with the structure-preserving doubling algorithm (SDA; Chu,
//!    Fan, Lin 2005 for the continuous case via a Cayley transform, and the classic doubling for
//!    the discrete case). SDA only needs LU
//!    solves, preserves the Hamiltonian/symplectic structure, converges quadratically, and still
//!    converges (linearly) in the critical case of unobservable modes on the stability boundary.
//!    One or two Newton–Kleinman (continuous) / Hewer (discrete) steps then polish the solution,
//!    accepted only if they lower the residual.
//! 4. The gain columns of the uncontrollable coordinates follow from a *linear* equation: the
//!    cross block `Pcu` solves the Sylvester equation `Fᵀ Pcu + Pcu Au = −(Pcc A12 + Qcu)`
//!    (discrete: the Stein equation `Pcu − Fᵀ Pcu Au = Fᵀ Pcc A12 + Qcu`), `F` the closed-loop
//!    matrix of the controllable part. After a deflation (step 2) its rows on `N` are zero and
//!    only the observable rows are solved, with the stable `Fo = Aco − Bco Kco` in place of `F`
//!    (the full equation is singular when modes of `N` and of `Au` are both at zero). It is
//!    uniquely solvable whenever the uncontrollable modes are not mirror images of closed-loop
//!    poles — in particular for modes at zero (on the unit circle), which is exactly the seed 000
//!    situation.
//! 5. The uncontrollable block `Puu` solves a Lyapunov (Stein) equation that is singular for
//!    modes at zero (on the unit circle). Its minimum-norm least-squares solution is taken; if
//!    the whole Riccati equation is then satisfied (e.g. the modes are weighted zero) `P` is a
//!    genuine solution ([`Lqr::complete`]; for marginal modes it need not be their cost, which
//!    may be infinite). Otherwise no finite `P` exists, but the optimal gain still does:
//!    [`lqr`]/[`dlqr`] return it with `complete = false`, while [`care`]/[`dare`] report
//!    [`RiccatiError::NoFiniteSolution`].
//!
//! # What "stabilizing" means here
//!
//! With `Vo` the observable coordinates of the controllable subspace (all of it when nothing is
//! deflated): the closed loop `Voᵀ (Ac − Bc Kc) Vo` of the controllable, observable part has all
//! its eigenvalues in the open left half plane (inside the unit circle), up to a round-off tolerance
//! of `1e-8 (1 + ‖Ac‖_F)` (`1 + 1e-8`), else [`RiccatiError::NoStabilizingSolution`]. The
//! remaining closed-loop eigenvalues are the open-loop eigenvalues of the uncontrollable modes
//! (required in the closed left half plane / unit disk, else [`RiccatiError::NotStabilizable`])
//! and of the deflated unobservable modes (in the closed left half plane / unit disk by
//! construction): modes at zero (at one) stay there. `K` is zero on the deflated unobservable
//! subspace ([`Lqr::unobservable`] is its dimension), and on the uncontrollable coordinates it is
//! the optimal feedforward of step 4.
//!
//! Every result is checked: the relative residual (see [`care_residual`], [`dare_residual`]) of
//! the equations that determine `K` (all of the Riccati equation when `P` is complete) must be
//! below [`ACCEPT_RESIDUAL`], else an error is returned.

use std::fmt;

use nalgebra::{Complex, DMatrix};

use crate::eig::eigenvalues;
use crate::linalg::{controllability_staircase, fro, in_range, stein, sylvester, symmetrize};
use crate::linalg::{OutOfRange, Solved};

/// Relative residual above which a solution is rejected.
pub const ACCEPT_RESIDUAL: f64 = 1e-8;
/// Relative rank tolerance of the controllability and observability staircases.
pub const STAIRCASE_TOL: f64 = 1e-11;
/// Tolerance of the test "the unobservable modes lie in the closed left half plane (unit disk)"
/// that decides the observability deflation: real part `≤ tol · (1 + ‖An‖_F)` (modulus
/// `≤ 1 + tol`). It is loose on purpose: the computed eigenvalues of a Jordan chain of length `k`
/// at zero scatter like `ε^{1/k}` (`~1e-8` for `ψ → y`).
pub const UNOBSERVABLE_TOL: f64 = 1e-6;
const MAX_DOUBLING: usize = 120;

/// Why a Riccati equation or LQR problem could not be solved.
#[derive(Debug, Clone, PartialEq)]
pub enum RiccatiError {
    /// Matrix sizes do not agree; the message names the offending matrix.
    Dimensions(String),
    /// An input (or an intermediate matrix it leads to) has an entry that is not finite or too
    /// large for the decompositions ([`crate::linalg::MAX_ENTRY`]).
    OutOfRange(OutOfRange),
    /// `Q` or `R` is not symmetric.
    NotSymmetric(&'static str),
    /// `R` is not positive definite (Cholesky failed).
    RNotPositiveDefinite,
    /// The doubling iteration did not converge (or produced non-finite numbers).
    NotConverged {
        /// Iterations performed.
        iterations: usize,
    },
    /// The controllable part has no stabilizing solution (an unstable closed-loop pole remained:
    /// typically an unobservable unstable mode, or a numerically uncontrollable one).
    NoStabilizingSolution {
        /// Largest closed-loop real part (continuous) or modulus (discrete).
        worst_pole: f64,
    },
    /// An exactly uncontrollable mode is strictly unstable (outside the closed left half plane /
    /// unit disk): no gain can stabilize it. Modes *on* the boundary (the integrators and
    /// constant commands of model-following composites) are accepted.
    NotStabilizable {
        /// Worst uncontrollable pole: real part (continuous) or modulus (discrete).
        worst_pole: f64,
    },
    /// The cross block `Pcu` (which the gain needs) has no solution: an uncontrollable mode is
    /// the mirror image of a closed-loop pole (λ = −μ, or λμ = 1 in discrete time).
    SingularCoupling,
    /// No finite `P` exists (uncontrollable modes on the stability boundary carry a nonzero
    /// weight: the optimal cost is infinite). The LQR gain still exists: use [`lqr`]/[`dlqr`].
    NoFiniteSolution {
        /// Relative residual of the best (least-squares) uncontrollable block.
        residual: f64,
    },
    /// The final relative residual exceeded [`ACCEPT_RESIDUAL`].
    Inaccurate {
        /// The relative residual obtained.
        relative_residual: f64,
    },
}

impl fmt::Display for RiccatiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RiccatiError::Dimensions(m) => write!(f, "Riccati: inconsistent dimensions: {m}"),
            RiccatiError::OutOfRange(e) => write!(f, "Riccati: {e}"),
            RiccatiError::NotSymmetric(w) => write!(f, "Riccati: {w} is not symmetric"),
            RiccatiError::RNotPositiveDefinite => write!(f, "Riccati: R is not positive definite"),
            RiccatiError::NotConverged { iterations } => write!(
                f,
                "Riccati: doubling iteration did not converge in {iterations} steps"
            ),
            RiccatiError::NoStabilizingSolution { worst_pole } => write!(
                f,
                "Riccati: no stabilizing solution (worst closed-loop pole {worst_pole:.3e}); \
                 is (A, Q) detectable on the controllable subspace?"
            ),
            RiccatiError::NotStabilizable { worst_pole } => write!(
                f,
                "Riccati: (A, B) is not stabilizable: an uncontrollable mode is unstable \
                 ({worst_pole:.3e})"
            ),
            RiccatiError::SingularCoupling => write!(
                f,
                "Riccati: the Sylvester equation coupling uncontrollable modes is singular \
                 (an uncontrollable mode mirrors a closed-loop pole)"
            ),
            RiccatiError::NoFiniteSolution { residual } => write!(
                f,
                "Riccati: no finite solution: weighted uncontrollable modes on the stability \
                 boundary (least-squares residual {residual:.3e}); the LQR gain exists, use lqr/dlqr"
            ),
            RiccatiError::Inaccurate { relative_residual } => write!(
                f,
                "Riccati: relative residual {relative_residual:.3e} exceeds {ACCEPT_RESIDUAL:.0e}"
            ),
        }
    }
}

impl std::error::Error for RiccatiError {}

impl From<OutOfRange> for RiccatiError {
    fn from(e: OutOfRange) -> Self {
        RiccatiError::OutOfRange(e)
    }
}

/// An LQR design: `u = −K x` minimizing `∫ xᵀQx + uᵀRu` (continuous) or `Σ xᵀQx + uᵀRu`
/// (discrete).
#[derive(Debug, Clone)]
pub struct Lqr {
    /// The gain, `m × n`.
    pub k: DMatrix<f64>,
    /// The Riccati solution. When [`Lqr::complete`] is false, its part on the uncontrollable
    /// subspace is only a least-squares value (no finite solution exists there); `K` does not
    /// depend on it.
    pub p: DMatrix<f64>,
    /// Whether `p` solves the whole Riccati equation.
    pub complete: bool,
    /// Relative residual of the equations that determine `K` (the whole equation if complete).
    pub residual: f64,
    /// Dimension of the uncontrollable subspace of `(A, B)` (staircase rank decision), whether
    /// its modes were deflated as uncontrollable or (being also unobservable) as unobservable.
    pub uncontrollable: usize,
    /// Dimension of the unobservable subspace of `(A, Q^{1/2})` that was deflated (`P` and `K`
    /// vanish on it; see the module documentation). Zero when it was not deflated.
    pub unobservable: usize,
    /// Eigenvalues of `A − B K`, sorted.
    pub poles: Vec<Complex<f64>>,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Time {
    Continuous,
    Discrete,
}

/// One LQR problem: the dynamics `(A, B)` and the weights `Q`, `R`. The steps of [`solve`] take
/// the whole problem, its controllable part or the observable coordinates of that part.
#[derive(Clone, Copy)]
struct Problem<'a> {
    a: &'a DMatrix<f64>,
    b: &'a DMatrix<f64>,
    q: &'a DMatrix<f64>,
    r: &'a DMatrix<f64>,
}

/// The sizes, ranges and symmetry of the problem's matrices and `R > 0`; `Q` and `R` symmetrized.
fn check_inputs(lq: Problem) -> Result<(DMatrix<f64>, DMatrix<f64>), RiccatiError> {
    let Problem { a, b, q, r } = lq;
    let n = a.nrows();
    let m = b.ncols();
    if a.ncols() != n {
        return Err(RiccatiError::Dimensions(format!(
            "A is {}×{}",
            n,
            a.ncols()
        )));
    }
    if b.nrows() != n {
        return Err(RiccatiError::Dimensions(format!(
            "B has {} rows, A has {n}",
            b.nrows()
        )));
    }
    if q.nrows() != n || q.ncols() != n {
        return Err(RiccatiError::Dimensions(format!(
            "Q is {}×{}, expected {n}×{n}",
            q.nrows(),
            q.ncols()
        )));
    }
    if r.nrows() != m || r.ncols() != m {
        return Err(RiccatiError::Dimensions(format!(
            "R is {}×{}, expected {m}×{m}",
            r.nrows(),
            r.ncols()
        )));
    }
    in_range("A", a)?;
    in_range("B", b)?;
    in_range("Q", q)?;
    in_range("R", r)?;
    let asym = |x: &DMatrix<f64>| fro(&(x - x.transpose())) > 1e-10 * fro(x).max(1e-300);
    if asym(q) {
        return Err(RiccatiError::NotSymmetric("Q"));
    }
    if asym(r) {
        return Err(RiccatiError::NotSymmetric("R"));
    }
    let r = symmetrize(r);
    if m > 0 && r.clone().cholesky().is_none() {
        return Err(RiccatiError::RNotPositiveDefinite);
    }
    Ok((symmetrize(q), r))
}

fn r_inv_times(r: &DMatrix<f64>, x: &DMatrix<f64>) -> DMatrix<f64> {
    r.clone()
        .cholesky()
        .expect("R checked positive definite")
        .solve(x)
}

impl Problem<'_> {
    /// `K` from `P`: `R⁻¹ Bᵀ P` (continuous), `(R + Bᵀ P B)⁻¹ Bᵀ P A` (discrete).
    fn gain(self, t: Time, p: &DMatrix<f64>) -> DMatrix<f64> {
        let Problem { a, b, r, .. } = self;
        match t {
            Time::Continuous => r_inv_times(r, &(b.transpose() * p)),
            Time::Discrete => {
                let s = symmetrize(&(r + b.transpose() * p * b));
                s.cholesky()
                    .map(|c| c.solve(&(b.transpose() * p * a)))
                    .unwrap_or_else(|| DMatrix::from_element(b.ncols(), a.ncols(), f64::NAN))
            }
        }
    }

    /// The Riccati residual matrix (the CARE's is [`care_residual_matrix`]) and the
    /// size of the terms that cancel in it (the relative residual's divisor, see
    /// [`care_residual`], [`dare_residual`]).
    fn residual(self, t: Time, p: &DMatrix<f64>) -> (DMatrix<f64>, f64) {
        let Problem { a, b, q, r } = self;
        match t {
            Time::Continuous => {
                let g = b * r_inv_times(r, &b.transpose());
                let np = fro(p);
                let scale = fro(q) + 2.0 * fro(a) * np + fro(&g) * np * np;
                (
                    a.transpose() * p + p * a - p * &g * p + q,
                    scale.max(f64::MIN_POSITIVE),
                )
            }
            Time::Discrete => {
                let s = r + b.transpose() * p * b;
                let bpa = b.transpose() * p * a;
                let corr = bpa.transpose()
                    * s.lu().solve(&bpa).unwrap_or_else(|| {
                        DMatrix::from_element(bpa.nrows(), bpa.ncols(), f64::NAN)
                    });
                let na = fro(a);
                let scale = fro(q) + fro(p) + na * na * fro(p) + fro(&corr);
                (
                    a.transpose() * p * a - p - corr + q,
                    scale.max(f64::MIN_POSITIVE),
                )
            }
        }
    }

    /// The relative residual ([`care_residual`], [`dare_residual`]).
    fn relative_residual(self, t: Time, p: &DMatrix<f64>) -> f64 {
        let (m, scale) = self.residual(t, p);
        fro(&m) / scale
    }
}

/// `Aᵀ P + P A − P B R⁻¹ Bᵀ P + Q`.
pub fn care_residual_matrix(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> DMatrix<f64> {
    Problem { a, b, q, r }.residual(Time::Continuous, p).0
}

/// Relative CARE residual
/// `‖Aᵀ P + P A − P G P + Q‖_F / (‖Q‖_F + 2‖A‖_F‖P‖_F + ‖G‖_F‖P‖_F²)`, `G = B R⁻¹ Bᵀ`:
/// the residual measured against the size of the terms that cancel in it, so it is ~ machine
/// precision for a backward-stable solution regardless of the scaling of the problem.
pub fn care_residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> f64 {
    Problem { a, b, q, r }.relative_residual(Time::Continuous, p)
}

/// Relative DARE residual
/// `‖AᵀPA − P − AᵀPB(R+BᵀPB)⁻¹BᵀPA + Q‖_F / (‖Q‖_F + ‖P‖_F + ‖A‖_F²‖P‖_F + ‖AᵀPB(R+BᵀPB)⁻¹BᵀPA‖_F)`.
pub fn dare_residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> f64 {
    Problem { a, b, q, r }.relative_residual(Time::Discrete, p)
}

/// The doubling iteration on a pencil in standard symplectic form
/// `M = [[A, 0], [−H, I]]`, `L = [[I, G], [0, Aᵀ]]`; `H_k` converges to the stabilizing
/// solution. Returns `(H_∞, iterations)`.
fn doubling(
    mut a: DMatrix<f64>,
    mut g: DMatrix<f64>,
    mut h: DMatrix<f64>,
) -> Result<DMatrix<f64>, RiccatiError> {
    let n = a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    for it in 0..MAX_DOUBLING {
        let w = &id + &g * &h;
        let lu = w.lu();
        let (wa, wg) = match (lu.solve(&a), lu.solve(&g)) {
            (Some(x), Some(y)) => (x, y),
            _ => return Err(RiccatiError::NotConverged { iterations: it }),
        };
        let at = a.transpose();
        let a1 = &a * &wa;
        let g1 = &g + &a * wg * &at;
        let dh = &at * &h * &wa;
        let h1 = &h + &dh;
        a = a1;
        g = symmetrize(&g1);
        h = symmetrize(&h1);
        if !h.iter().all(|x| x.is_finite()) || !a.iter().all(|x| x.is_finite()) {
            return Err(RiccatiError::NotConverged { iterations: it + 1 });
        }
        if fro(&dh) <= 1e-15 * fro(&h) || fro(&dh) == 0.0 {
            return Ok(h);
        }
    }
    Err(RiccatiError::NotConverged {
        iterations: MAX_DOUBLING,
    })
}

/// SDA for `Aᵀ X + X A − X G X + H = 0` (Chu, Fan & Lin 2005): the Cayley transform
/// `(ℋ + γI)(ℋ − γI)⁻¹` of the Hamiltonian maps the open left half plane into the unit disk and
/// is brought to standard symplectic form with
/// `Aγ = A − γI`, `Kγ = Aγ + G Aγ⁻ᵀ H`,
/// `A₀ = I + 2γ Kγ⁻¹`, `G₀ = 2γ Aγ⁻¹ G Kγ⁻ᵀ`, `H₀ = 2γ Kγ⁻ᵀ H Aγ⁻¹`.
/// `γ = 1.01 (‖A‖_F + √(‖G‖_F‖H‖_F))` exceeds the spectral radius of ℋ, so `ℋ − γI`
/// (hence `Aγ` and `Kγ`) is nonsingular.
fn sda_care(
    a: &DMatrix<f64>,
    g: &DMatrix<f64>,
    h: &DMatrix<f64>,
) -> Result<DMatrix<f64>, RiccatiError> {
    let n = a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    let mut gamma = 1.01 * (fro(a) + (fro(g) * fro(h)).sqrt());
    if gamma <= 0.0 || !gamma.is_finite() {
        gamma = 1.0;
    }
    let a_g = a - &id * gamma;
    let a_g_inv = a_g
        .clone()
        .lu()
        .try_inverse()
        .ok_or(RiccatiError::NotConverged { iterations: 0 })?;
    let k_g = &a_g + g * a_g_inv.transpose() * h;
    let k_g_inv = k_g
        .lu()
        .try_inverse()
        .ok_or(RiccatiError::NotConverged { iterations: 0 })?;
    let a0 = &id + &k_g_inv * (2.0 * gamma);
    let g0 = symmetrize(&(&a_g_inv * g * k_g_inv.transpose() * (2.0 * gamma)));
    let h0 = symmetrize(&(k_g_inv.transpose() * h * &a_g_inv * (2.0 * gamma)));
    doubling(a0, g0, h0)
}

impl Time {
    /// Worst pole of `f`: max real part (continuous) or max modulus (discrete).
    fn worst_pole(self, f: &DMatrix<f64>) -> f64 {
        let ev = eigenvalues(f).unwrap_or_default();
        match self {
            Time::Continuous => ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max),
            Time::Discrete => ev
                .iter()
                .map(|z| z.norm())
                .fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// Is a worst pole `w` strictly stable (real part < 0, modulus < 1)?
    fn strictly_stable(self, w: f64) -> bool {
        match self {
            Time::Continuous => w < 0.0,
            Time::Discrete => w < 1.0,
        }
    }

    /// The worst pole of `f` if it lies beyond the stability boundary or is NaN; the boundary
    /// allows `tol (1 + ‖m‖_F)` (continuous) or a modulus `1 + tol` (discrete).
    fn beyond_boundary(self, f: &DMatrix<f64>, tol: f64, m: &DMatrix<f64>) -> Option<f64> {
        let w = self.worst_pole(f);
        let boundary = match self {
            Time::Continuous => tol * (1.0 + fro(m)),
            Time::Discrete => 1.0 + tol,
        };
        (w.is_nan() || w > boundary).then_some(w)
    }

    /// The Lyapunov-type equation of the time domain: `ml X + X mr = −rhs` (continuous,
    /// Sylvester) or `X − ml X mr = rhs` (discrete, Stein).
    fn lyapunov(
        self,
        ml: &DMatrix<f64>,
        mr: &DMatrix<f64>,
        rhs: &DMatrix<f64>,
    ) -> Result<(DMatrix<f64>, Solved), OutOfRange> {
        match self {
            Time::Continuous => sylvester("the Sylvester equation of P", ml, mr, &(-rhs)),
            Time::Discrete => stein("the Stein equation of P", ml, mr, rhs),
        }
    }
}

/// Stabilizing solution of the Riccati equation of a controllable `(A, B)`, SDA + Newton polish.
fn solve_controllable(t: Time, lq: Problem) -> Result<DMatrix<f64>, RiccatiError> {
    let Problem { a, b, q, r } = lq;
    let g = symmetrize(&(b * r_inv_times(r, &b.transpose())));
    let mut p = match t {
        Time::Continuous => sda_care(a, &g, q)?,
        Time::Discrete => doubling(a.clone(), g.clone(), q.clone())?,
    };
    let mut res = lq.relative_residual(t, &p);
    // Newton–Kleinman / Hewer polish: one Lyapunov (Stein) solve with the current closed loop.
    for _ in 0..2 {
        if res < 1e-15 {
            break;
        }
        let k = lq.gain(t, &p);
        let f = a - b * &k;
        if !t.strictly_stable(t.worst_pole(&f)) {
            break;
        }
        let rhs = q + k.transpose() * r * &k;
        // A polish out of range (overflow in the closed loop) is no polish.
        let Ok((p1, s)) = t.lyapunov(&f.transpose(), &f, &rhs) else {
            break;
        };
        if s.singular {
            break;
        }
        let p1 = symmetrize(&p1);
        let res1 = lq.relative_residual(t, &p1);
        if res1 < res {
            p = p1;
            res = res1;
        } else {
            break;
        }
    }
    Ok(p)
}

/// Orthogonal observability staircase of `(A, Q^{1/2})`, computed as the controllability staircase
/// of the dual pair `(Aᵀ, Q^{1/2})`: an orthogonal `v` with
///
/// ```text
/// vᵀ a v = [ Ao   0  ]     Q^{1/2} v = [ Co  0 ]
///          [ A21  An ]
/// ```
///
/// and `(Ao, Co)` observable (the first `no` columns of `v`). The last `n − no` columns span the
/// unobservable subspace: the largest `A`-invariant subspace inside `ker Q`. `Q^{1/2}` is built
/// from the symmetric eigendecomposition of `Q` with eigenvalues below `n · 1e3 · ε · ‖Q‖₂` set to
/// zero (the rank decision on the weights is made on `Q` itself, at round-off level, so a
/// rank-deficient `Q` given in rotated coordinates is recognized). Returns `(v, no)`.
///
/// `a` or `q` out of range ([`in_range`]) is an error.
pub fn observability_staircase(
    a: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, usize), OutOfRange> {
    let n = a.nrows();
    in_range("A", a)?;
    in_range("Q", q)?;
    let e = symmetrize(q).symmetric_eigen();
    let lmax = e.eigenvalues.iter().fold(0.0f64, |m, l| m.max(l.abs()));
    let cut = (n.max(1) as f64) * 1e3 * f64::EPSILON * lmax;
    // Cᵀ = V diag(√|λ|): Cᵀ C = V |Λ| Vᵀ (= Q for positive semidefinite Q), same kernel as Q.
    let mut ct = e.eigenvectors.clone();
    for (j, &l) in e.eigenvalues.iter().enumerate() {
        let w = if l.abs() > cut { l.abs().sqrt() } else { 0.0 };
        ct.column_mut(j).scale_mut(w);
    }
    controllability_staircase(&a.transpose(), &ct, STAIRCASE_TOL)
}

/// Step 2 of the module docs: the unobservable subspace of the controllable part
/// `(Ac, Qcc^{1/2})`, if it is not trivial and all its modes lie in the closed left half plane
/// (closed unit disk) within [`UNOBSERVABLE_TOL`]. Returns the orthonormal basis `Vo` of its
/// orthogonal complement (the observable coordinates). `None` means "no deflation": nothing is
/// unobservable, or an unobservable mode is unstable (zero `P` and `K` would leave it unstable).
fn unobservable_deflation(
    t: Time,
    ac: &DMatrix<f64>,
    qcc: &DMatrix<f64>,
) -> Result<Option<DMatrix<f64>>, OutOfRange> {
    let nc = ac.nrows();
    if nc == 0 {
        return Ok(None);
    }
    let (v, no) = observability_staircase(ac, qcc)?;
    if no == nc {
        return Ok(None);
    }
    let vn = v.columns(no, nc - no).into_owned();
    let an = vn.transpose() * ac * &vn;
    if t.beyond_boundary(&an, UNOBSERVABLE_TOL, &an).is_some() {
        return Ok(None);
    }
    Ok(Some(v.columns(0, no).into_owned()))
}

/// Step 1: `(A, B, Q)` in the coordinates of the controllability staircase, in blocks
/// (`c` controllable, `u` uncontrollable).
struct Staircase {
    /// The orthogonal transformation: `Uᵀ A U = [[Ac, A12], [0, Au]]`.
    u: DMatrix<f64>,
    ac: DMatrix<f64>,
    a12: DMatrix<f64>,
    au: DMatrix<f64>,
    bc: DMatrix<f64>,
    qcc: DMatrix<f64>,
    qcu: DMatrix<f64>,
    quu: DMatrix<f64>,
}

impl Staircase {
    fn new(a: &DMatrix<f64>, b: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<Self, OutOfRange> {
        let n = a.nrows();
        let m = b.ncols();
        let (u, nc) = controllability_staircase(a, b, STAIRCASE_TOL)?;
        let nu = n - nc;
        let ut = u.transpose();
        let at = &ut * a * &u;
        let bt = &ut * b;
        let qt = symmetrize(&(&ut * q * &u));
        Ok(Staircase {
            ac: at.view((0, 0), (nc, nc)).into_owned(),
            a12: at.view((0, nc), (nc, nu)).into_owned(),
            au: at.view((nc, nc), (nu, nu)).into_owned(),
            bc: bt.view((0, 0), (nc, m)).into_owned(),
            qcc: qt.view((0, 0), (nc, nc)).into_owned(),
            qcu: qt.view((0, nc), (nc, nu)).into_owned(),
            quu: qt.view((nc, nc), (nu, nu)).into_owned(),
            u,
        })
    }

    fn nc(&self) -> usize {
        self.ac.nrows()
    }

    fn nu(&self) -> usize {
        self.au.nrows()
    }

    /// The problem of the controllable part: `(Ac, Bc, Qcc, R)`.
    fn controllable<'a>(&'a self, r: &'a DMatrix<f64>) -> Problem<'a> {
        Problem {
            a: &self.ac,
            b: &self.bc,
            q: &self.qcc,
            r,
        }
    }

    /// The uncontrollable modes must lie in the closed stable region (no gain moves them).
    fn check_stabilizable(&self, t: Time) -> Result<(), RiccatiError> {
        if self.nu() > 0 {
            if let Some(w) = t.beyond_boundary(&self.au, 1e-8, &self.au) {
                return Err(RiccatiError::NotStabilizable { worst_pole: w });
            }
        }
        Ok(())
    }
}

/// Steps 2-3: `Pcc` of the controllable part `ctrl`, after deflating its unobservable subspace
/// (`defl`, from [`unobservable_deflation`]).
fn controllable_solution(
    t: Time,
    ctrl: Problem,
    defl: Option<&DMatrix<f64>>,
) -> Result<DMatrix<f64>, RiccatiError> {
    let nc = ctrl.a.nrows();
    Ok(match defl {
        Some(vo) if vo.ncols() > 0 => {
            let aco = vo.transpose() * ctrl.a * vo;
            let bco = vo.transpose() * ctrl.b;
            let qco = symmetrize(&(vo.transpose() * ctrl.q * vo));
            let observable = Problem {
                a: &aco,
                b: &bco,
                q: &qco,
                r: ctrl.r,
            };
            let pco = solve_controllable(t, observable)?;
            symmetrize(&(vo * pco * vo.transpose()))
        }
        Some(_) => DMatrix::zeros(nc, nc),
        None if nc > 0 => solve_controllable(t, ctrl)?,
        None => DMatrix::zeros(0, 0),
    })
}

/// The controllable part restricted to its observable coordinates `vo` (all of it without a
/// deflation): the closed loop `Fo`, `Pco`, and the coupling blocks `A12o`, `Qcuo`.
struct Observable {
    vo: DMatrix<f64>,
    fo: DMatrix<f64>,
    pco: DMatrix<f64>,
    a12o: DMatrix<f64>,
    qcuo: DMatrix<f64>,
}

impl Observable {
    fn new(
        s: &Staircase,
        f: &DMatrix<f64>,
        pcc: &DMatrix<f64>,
        defl: Option<&DMatrix<f64>>,
    ) -> Self {
        match defl {
            Some(vo) => Observable {
                fo: vo.transpose() * f * vo,
                pco: symmetrize(&(vo.transpose() * pcc * vo)),
                a12o: vo.transpose() * &s.a12,
                qcuo: vo.transpose() * &s.qcu,
                vo: vo.clone(),
            },
            None => Observable {
                fo: f.clone(),
                pco: pcc.clone(),
                a12o: s.a12.clone(),
                qcuo: s.qcu.clone(),
                vo: DMatrix::identity(s.nc(), s.nc()),
            },
        }
    }

    /// The closed loop on the observable part must be stable (the deflated unobservable modes
    /// keep their open-loop eigenvalues).
    fn check_stabilizing(&self, t: Time, s: &Staircase) -> Result<(), RiccatiError> {
        if self.fo.nrows() > 0 {
            if let Some(w) = t.beyond_boundary(&self.fo, 1e-8, &s.ac) {
                return Err(RiccatiError::NoStabilizingSolution { worst_pole: w });
            }
        }
        Ok(())
    }
}

/// Step 4: the cross block `Pcu` and the gain `Ku` on the uncontrollable coordinates.
///
/// With a deflation, the rows of Pcu on the unobservable coordinates vanish (P is zero on the
/// unobservable subspace) and the equation is solved on the observable rows only:
/// `Foᵀ X + X Au = −(Pco A12o + Qcuo)` (Stein: `X − Foᵀ X Au = Foᵀ Pco A12o + Qcuo`),
/// `Pcu = Vo X`. (The full equation is singular there: the unobservable modes of `F` at zero
/// meet the uncontrollable ones at zero.)
fn cross_block(
    t: Time,
    s: &Staircase,
    o: &Observable,
    pcc: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, DMatrix<f64>), RiccatiError> {
    let (nc, nu, m) = (s.nc(), s.nu(), s.bc.ncols());
    if nu == 0 || nc == 0 {
        return Ok((DMatrix::zeros(nc, nu), DMatrix::zeros(m, nu)));
    }
    let rhs = match t {
        Time::Continuous => &o.pco * &o.a12o + &o.qcuo,
        Time::Discrete => o.fo.transpose() * &o.pco * &o.a12o + &o.qcuo,
    };
    let (x, solved) = t.lyapunov(&o.fo.transpose(), &s.au, &rhs)?;
    if solved.singular && solved.residual > 1e-10 {
        return Err(RiccatiError::SingularCoupling);
    }
    let pcu = &o.vo * x;
    let ku = match t {
        Time::Continuous => r_inv_times(r, &(s.bc.transpose() * &pcu)),
        Time::Discrete => {
            let sm = symmetrize(&(r + s.bc.transpose() * pcc * &s.bc));
            sm.cholesky()
                .ok_or(RiccatiError::RNotPositiveDefinite)?
                .solve(&(s.bc.transpose() * (pcc * &s.a12 + &pcu * &s.au)))
        }
    };
    Ok((pcu, ku))
}

/// Step 5: the uncontrollable block `Puu` (does not influence K). Its Lyapunov/Stein equation
/// is singular for modes at zero (on the unit circle); the minimum-norm least-squares solution
/// is taken, and whether it is a genuine solution is decided on the residual of the whole
/// Riccati equation ([`accepted_residual`]; a relative test on this sub-equation alone would
/// misjudge round-off-sized right-hand sides).
fn uncontrollable_block(
    t: Time,
    s: &Staircase,
    pcc: &DMatrix<f64>,
    pcu: &DMatrix<f64>,
    ku: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, OutOfRange> {
    if s.nu() == 0 {
        return Ok(DMatrix::zeros(0, 0));
    }
    let (a12, au) = (&s.a12, &s.au);
    let rhs = match t {
        Time::Continuous => {
            let g = symmetrize(&(&s.bc * r_inv_times(r, &s.bc.transpose())));
            &s.quu + a12.transpose() * pcu + pcu.transpose() * a12 - pcu.transpose() * &g * pcu
        }
        Time::Discrete => {
            let mm = a12 - &s.bc * ku;
            mm.transpose() * pcc * &mm
                + au.transpose() * pcu.transpose() * &mm
                + mm.transpose() * pcu * au
                + ku.transpose() * r * ku
                + &s.quu
        }
    };
    let (x, _) = t.lyapunov(&au.transpose(), au, &rhs)?;
    Ok(symmetrize(&x))
}

/// `P` and `K` back in the original coordinates from the blocks.
fn assemble(
    s: &Staircase,
    pcc: &DMatrix<f64>,
    pcu: &DMatrix<f64>,
    puu: &DMatrix<f64>,
    kc: &DMatrix<f64>,
    ku: &DMatrix<f64>,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let (nc, nu, m) = (s.nc(), s.nu(), s.bc.ncols());
    let n = nc + nu;
    let ut = s.u.transpose();
    let mut pt = DMatrix::<f64>::zeros(n, n);
    pt.view_mut((0, 0), (nc, nc)).copy_from(pcc);
    pt.view_mut((0, nc), (nc, nu)).copy_from(pcu);
    pt.view_mut((nc, 0), (nu, nc)).copy_from(&pcu.transpose());
    pt.view_mut((nc, nc), (nu, nu)).copy_from(puu);
    let p = symmetrize(&(&s.u * pt * &ut));
    let mut kt = DMatrix::<f64>::zeros(m, n);
    kt.view_mut((0, 0), (m, nc)).copy_from(kc);
    kt.view_mut((0, nc), (m, nu)).copy_from(ku);
    (p, kt * &ut)
}

/// Whether `P` solves the whole equation (`complete`) and the relative residual of the
/// equations that determine `K` (all of them if complete, else the controllable rows); an
/// error above [`ACCEPT_RESIDUAL`].
fn accepted_residual(
    t: Time,
    s: &Staircase,
    lq: Problem,
    p: &DMatrix<f64>,
) -> Result<(bool, f64), RiccatiError> {
    let (res_m, scale) = lq.residual(t, p);
    let full = fro(&res_m) / scale;
    let complete = full <= ACCEPT_RESIDUAL;
    let residual = if complete {
        full
    } else {
        let rt = s.u.transpose() * res_m * &s.u;
        fro(&rt.rows(0, s.nc()).into_owned()) / scale
    };
    if residual.is_nan() || residual > ACCEPT_RESIDUAL {
        return Err(RiccatiError::Inaccurate {
            relative_residual: residual,
        });
    }
    Ok((complete, residual))
}

/// The LQR problem, step by step (module docs).
fn solve(t: Time, given: Problem) -> Result<Lqr, RiccatiError> {
    let (q, r) = check_inputs(given)?;
    let lq = Problem {
        q: &q,
        r: &r,
        ..given
    };
    let (a, b) = (lq.a, lq.b);
    let s = Staircase::new(a, b, &q)?;
    s.check_stabilizable(t)?;
    let defl = unobservable_deflation(t, &s.ac, &s.qcc)?;
    let vo = defl.as_ref();
    let ctrl = s.controllable(&r);
    let pcc = controllable_solution(t, ctrl, vo)?;
    let kc = ctrl.gain(t, &pcc);
    let f = &s.ac - &s.bc * &kc;
    let o = Observable::new(&s, &f, &pcc, vo);
    o.check_stabilizing(t, &s)?;
    let (pcu, ku) = cross_block(t, &s, &o, &pcc, &r)?;
    let puu = uncontrollable_block(t, &s, &pcc, &pcu, &ku, &r)?;
    let (p, k) = assemble(&s, &pcc, &pcu, &puu, &kc, &ku);
    let (complete, residual) = accepted_residual(t, &s, lq, &p)?;
    let poles = eigenvalues(&(a - b * &k)).unwrap_or_default();
    Ok(Lqr {
        k,
        p,
        complete,
        residual,
        uncontrollable: s.nu(),
        unobservable: vo.map_or(0, |vo| s.nc() - vo.ncols()),
        poles,
    })
}

/// Continuous LQR: `u = −K x`, `K = R⁻¹ Bᵀ P`, `P` from the CARE
/// `Aᵀ P + P A − P B R⁻¹ Bᵀ P + Q = 0`. Exactly uncontrollable modes (also on the imaginary
/// axis) are deflated first; see the module documentation.
pub fn lqr(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<Lqr, RiccatiError> {
    solve(Time::Continuous, Problem { a, b, q, r })
}

/// Discrete LQR: `u_k = −K x_k`, `K = (R + Bᵀ P B)⁻¹ Bᵀ P A`, `P` from the DARE
/// `P = Aᵀ P A − Aᵀ P B (R + Bᵀ P B)⁻¹ Bᵀ P A + Q` (MATLAB `dlqr`, Matrix-x `DREGULATOR`).
pub fn dlqr(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<Lqr, RiccatiError> {
    solve(Time::Discrete, Problem { a, b, q, r })
}

/// Solution `P` of the CARE (symmetric, stabilizing on the controllable subspace). Fails with
/// [`RiccatiError::NoFiniteSolution`] when weighted uncontrollable modes on the imaginary axis
/// make the cost infinite.
pub fn care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, RiccatiError> {
    solution(Time::Continuous, Problem { a, b, q, r })
}

/// Solution `P` of the DARE; see [`care`].
pub fn dare(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, RiccatiError> {
    solution(Time::Discrete, Problem { a, b, q, r })
}

/// `P` of the LQR problem when it solves the whole Riccati equation ([`Lqr::complete`]).
fn solution(t: Time, lq: Problem) -> Result<DMatrix<f64>, RiccatiError> {
    let s = solve(t, lq)?;
    if s.complete {
        Ok(s.p)
    } else {
        Err(RiccatiError::NoFiniteSolution {
            residual: lq.relative_residual(t, &s.p),
        })
    }
}
