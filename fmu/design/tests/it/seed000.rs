//! Seed 000 (Boncal): the 19-state model-following composite of ch. IV (eq. 4.16-4.28) and VI,
//! built from our NPS AUV II linearization at the 6 ft/s (1.83 m/s) baseline.
//!
//! * Plant `(A_p, B_p)`: the 12-state, 6-input linearization (`linearize`).
//! * Reference model `(A_m, B_m)`: its heave/pitch plane, states `w_m q_m z_m θ_m`, inputs
//!   `δs δbp δbs` (ch. VI: "4 model states relating to the pitch plane ... and the three control
//!   inputs for this plane").
//! * Composite (eq. 4.26), states `[x_p (1-12); x_m (13-16); u_m (17-19)]`:
//!   `A = [[A_p, 0, 0], [0, A_m, B_m], [0, 0, 0]]`, `B = [B_p; 0; 0]`.
//! * Weights: Table 1 as printed (1-based composite indices): heave rate error `Q(3,3) = Q(13,13)
//!   = 1`, `Q(3,13) = −1`; pitch rate `Q(5,5) = Q(14,14) = 0.6`, `Q(5,14) = −0.6`; depth
//!   `Q(9,9) = Q(15,15) = 60`, `Q(9,15) = −60`; pitch angle `Q(11,11) = Q(16,16) = 2.5`,
//!   `Q(11,16) = −2.5`. Table 2: rudder 1e4, stern and both bow planes 1e3, rpm and buoyancy 1e6,
//!   here in our input order `δr δs δbp δbs n δB`. The seed applied them to its English-unit
//!   model (ft, rad, rpm, lbf); we apply the same numbers to the SI model, so the gains are not the
//!   seed's (Table 3 is not legible anyway), only the structure and the difficulty are.
//!
//! The composite has eight eigenvalues at zero: plant `x y z ψ`, model `z_m` and the three
//! constant commands. The model and command states (7) are exactly uncontrollable — `lqr` deflates
//! them exactly (seed 000 ch. V.C shifted the zeros to `−λ` instead). Plant `x y ψ` are unweighted
//! integrators that nothing else depends on (the `x`, `y` columns of `A_p` are zero, `ψ` enters
//! only `ẏ`, a Jordan chain `ψ → y` at zero): they are controllable but unobservable from the
//! cost, and `lqr` deflates them too (the observability staircase of the controllable part), so
//! `P` and `K` vanish on them and they stay at zero in closed loop. The 19-state problem is solved
//! directly; the 16-state problem without `x y ψ`, embedded, is the cross-check.

use auv_design::linearize::{linearize, Linearization};
use auv_design::mfc::{self, Weights, FREE, NC, NM};
use auv_design::{eigenvalues, lqr, DMatrix, DVector};
use npsauv::{ix, Actuators, Plant, Vehicle};

fn baseline() -> Linearization {
    let plant = Plant::new(Vehicle::nps_auv_ii(), Actuators::default()).unwrap();
    linearize(&plant, 1.83).unwrap()
}

/// Eq. 4.26 with Table 1-2 weights as printed for the plant `lin` (12 states, or fewer
/// selected): the library's composite.
fn composite(lin: &Linearization) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    mfc::composite(
        lin,
        &baseline().pitch_plane(),
        &Weights::SEED000_ENGLISH,
        false,
    )
}

/// Insert zero rows/columns at the plant's `FREE` states: 16-state indices → 19-state.
fn embed(keep: &[usize], m: &DMatrix<f64>, rows: bool, cols: bool) -> DMatrix<f64> {
    let map = |i: usize| {
        if i < keep.len() {
            keep[i]
        } else {
            i + FREE.len()
        }
    };
    let (nr, nc) = (
        m.nrows() + if rows { 3 } else { 0 },
        m.ncols() + if cols { 3 } else { 0 },
    );
    let mut out = DMatrix::zeros(nr, nc);
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            out[(if rows { map(i) } else { i }, if cols { map(j) } else { j })] = m[(i, j)];
        }
    }
    out
}

#[test]
fn nineteen_state_composite_lqr() {
    let full = baseline();
    let (a, b, q, r) = composite(&full);
    assert_eq!(a.nrows(), 19);
    // Table 1 as printed (1-based composite indices): plant state, model state, weight; the
    // rest of Q is zero. Table 2 on the diagonal of R.
    let model = full.pitch_plane();
    let mut table1 = DMatrix::<f64>::zeros(19, 19);
    for (p, m, w) in [(3, 13, 1.0), (5, 14, 0.6), (9, 15, 60.0), (11, 16, 2.5)] {
        assert_eq!(full.states[p - 1].name, model.states[m - 13].name);
        let (p, m) = (p - 1, m - 1);
        table1[(p, p)] = w;
        table1[(m, m)] = w;
        table1[(p, m)] = -w;
        table1[(m, p)] = -w;
    }
    assert_eq!(q, table1);
    assert_eq!(
        r,
        DMatrix::from_diagonal(&DVector::from_column_slice(&[1e4, 1e3, 1e3, 1e3, 1e6, 1e6]))
    );
    let zeros = eigenvalues(&a)
        .unwrap()
        .iter()
        .filter(|z| z.norm() < 1e-4)
        .count();
    assert_eq!(zeros, 8, "x y z ψ, z_m and three commands");
    // x y ψ: nothing depends on them and they are not weighted.
    for j in FREE {
        assert!((0..19).all(|i| a[(i, j)] == 0.0 || (j == ix::PSI && i == ix::Y)));
        assert!(q.row(j).iter().all(|&v| v == 0.0));
    }

    // The direct solve of the raw 19-state composite.
    let s19 = lqr(&a, &b, &q, &r).unwrap();
    assert_eq!(s19.uncontrollable, NM + NC);
    assert_eq!(s19.unobservable, FREE.len(), "x y ψ");
    assert!(s19.residual < 1e-9, "relative residual {}", s19.residual);
    let k = s19.k.clone();
    let p = s19.p.clone();
    // No gain and no cost on x y ψ (P rows/columns and K columns vanish to round-off).
    for j in FREE {
        assert!(k.column(j).norm() < 1e-12 * k.norm(), "K column {j}");
        assert!(p.column(j).norm() < 1e-12 * p.norm(), "P column {j}");
    }
    // The equations that determine K (the plant rows) hold to the same relative accuracy.
    let rinv = r.clone().try_inverse().unwrap();
    let rel = mfc::plant_rows_residual((&a, &b, &q, &r), &p).unwrap();
    assert!(
        rel < 1e-9,
        "19-state relative residual of the gain equations {rel}"
    );
    assert!((&k - &rinv * b.transpose() * &p).norm() < 1e-9 * k.norm());

    // Cross-check: the 16-state composite without x y ψ, embedded.
    let keep: Vec<usize> = (0..12).filter(|j| !FREE.contains(j)).collect();
    let reduced = full.select(&keep, &(0..6).collect::<Vec<_>>());
    let (a16, b16, q16, _) = composite(&reduced);
    let s16 = lqr(&a16, &b16, &q16, &r).unwrap();
    assert_eq!(s16.uncontrollable, NM + NC);
    assert_eq!(s16.unobservable, 0);
    assert!(s16.residual < 1e-9, "relative residual {}", s16.residual);
    let k16 = embed(&keep, &s16.k, false, true);
    let p16 = embed(&keep, &s16.p, true, true);
    let dk = (&k - &k16).norm() / k.norm();
    assert!(
        dk < 1e-9,
        "19- and 16-state gains differ by {dk:e} (relative)"
    );
    // P is unique on the plant rows (the uncontrollable block is only least-squares).
    let dp = (p.rows(0, 12) - p16.rows(0, 12)).norm() / p.rows(0, 12).norm();
    assert!(
        dp < 1e-9,
        "19- and 16-state P (plant rows) differ by {dp:e}"
    );

    // Eq. 4.28: K = [K3 K2 K1]; the plant loop A_p − B_p K3 keeps x y ψ at zero (no gain on
    // them) and is stable otherwise.
    let k3 = k.columns(0, 12).into_owned();
    let acl = &full.a - &full.b * &k3;
    let all = eigenvalues(&acl).unwrap();
    assert_eq!(all.iter().filter(|z| z.norm() < 1e-6).count(), 3, "{all:?}");
    let poles = eigenvalues(&acl.select_rows(&keep).select_columns(&keep)).unwrap();
    let max_re = poles.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
    // The whole composite closed loop: x y ψ, z_m and the three commands at zero (7), the model's
    // own poles, and the stable plant poles.
    let zeros19 = s19.poles.iter().filter(|z| z.norm() < 1e-6).count();
    assert_eq!(zeros19, 7, "{:?}", s19.poles);
    println!(
        "relative residual: 19-state {:e} (complete: {}), its gain equations {rel:e}, \
         16-state {:e}; gain difference {dk:e}",
        s19.residual, s19.complete, s16.residual
    );
    println!("closed-loop plant poles without x y ψ: {poles:.4?}\nmax real part {max_re:e}");
    println!("19-state closed-loop poles: {:.4?}", s19.poles);
    println!(
        "K3 (δr δs δbp δbs n δB × 12):\n{k3:.3e}K2:\n{:.3e}K1:\n{:.3e}",
        k.columns(12, NM),
        k.columns(16, NC)
    );
    assert!(max_re < -0.01, "max real part {max_re}");
}
