//! The NPS AUV II linearization about straight, level flight: operating point, exact derivatives
//! against central differences, and the structure of A and B.

use auv_design::linearize::{iu, linearize, propeller_rpm, LinearizeError, INPUTS, STATES};
use auv_design::DMatrix;
use npsauv::{ix, Actuators, Inputs, Plant, Vehicle, N_STATES};

fn plant() -> Plant {
    Plant::new(Vehicle::nps_auv_ii(), Actuators::default()).unwrap()
}

/// The 17-state point and δB for a linearization state/input perturbation.
fn point(speed: f64) -> [f64; N_STATES] {
    let mut x = [0.0; N_STATES];
    x[ix::U] = speed;
    x[ix::N] = propeller_rpm(speed);
    x
}

fn f(p: &Plant, x: &[f64; N_STATES], db: f64) -> [f64; N_STATES] {
    let mut inp = Inputs::commands(std::array::from_fn(|i| x[ix::DELTA_R + i]));
    inp.buoyancy_change = db;
    p.derivatives(x, &inp)
}

#[test]
fn operating_point_is_steady_straight_flight() {
    let p = plant();
    for speed in [0.5, 1.0, 1.83, 1.88] {
        let l = linearize(&p, speed).unwrap();
        assert!((l.rpm - speed * 60.0 / (0.024 * std::f64::consts::PI)).abs() < 1e-9);
        assert!(
            l.drift[ix::U].abs() < 1e-10,
            "u̇ = {} at {speed} m/s",
            l.drift[ix::U]
        );
        for (i, d) in l.drift.iter().enumerate() {
            let expected = if i == ix::X { speed } else { 0.0 };
            assert!(
                (d - expected).abs() < 1e-10,
                "drift of {} = {d}",
                STATES[i].name
            );
        }
    }
    // 1456.3 rpm at the seed 000 baseline of 6 ft/s.
    assert!((propeller_rpm(1.83) - 1456.2677).abs() < 1e-4);
}

#[test]
fn speeds_outside_the_propeller_range_are_refused() {
    let p = plant();
    assert_eq!(linearize(&p, 0.0), Err(LinearizeError::Speed(0.0)));
    assert!(matches!(
        linearize(&p, f64::NAN),
        Err(LinearizeError::Speed(_))
    ));
    let e = linearize(&p, 2.0).unwrap_err();
    assert!(
        matches!(e, LinearizeError::RpmLimit { limit, .. } if limit == 1500.0),
        "{e}"
    );
    assert!(e.to_string().contains("1591.5 rpm"), "{e}");
}

#[test]
fn a_and_b_match_central_differences() {
    let p = plant();
    for speed in [1.0, 1.83] {
        let l = linearize(&p, speed).unwrap();
        assert!(l.a.iter().chain(l.b.iter()).all(|v| v.is_finite()));
        let x0 = point(speed);
        // Columns: the 12 states, the 5 actuator positions, then δB.
        for k in 0..18 {
            let (mut xp, mut xm, mut dbp, mut dbm) = (x0, x0, 0.0, 0.0);
            let h = match k {
                16 => 1e-2,
                17 => 1e-1,
                // The crossflow is ∝ |v|·v: a central difference errs by O(h) there.
                _ => 1e-7,
            };
            if k < N_STATES {
                xp[k] += h;
                xm[k] -= h;
            } else {
                dbp = h;
                dbm = -h;
            }
            let (fp, fm) = (f(&p, &xp, dbp), f(&p, &xm, dbm));
            for i in 0..12 {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                let exact = if k < 12 {
                    l.a[(i, k)]
                } else {
                    l.b[(i, k - 12)]
                };
                assert!(
                    (exact - fd).abs() < 1e-7 * (1.0 + fd.abs()),
                    "∂f{i}/∂{k} at {speed} m/s: {exact} vs {fd}"
                );
            }
        }
    }
}

const LONGITUDINAL: [usize; 6] = [ix::U, ix::W, ix::Q, ix::X, ix::Z, ix::THETA];
const LATERAL: [usize; 6] = [ix::V, ix::P, ix::R, ix::Y, ix::PHI, ix::PSI];
const LONG_INPUTS: [usize; 5] = [iu::DELTA_S, iu::DELTA_BP, iu::DELTA_BS, iu::N, iu::DELTA_B];

fn max_abs_block(m: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> f64 {
    rows.iter()
        .flat_map(|&i| cols.iter().map(move |&j| m[(i, j)].abs()))
        .fold(0.0, f64::max)
}

/// Which blocks are exactly zero at straight flight.
#[test]
fn structure_at_straight_flight() {
    let speed = 1.83;
    let l = linearize(&plant(), speed).unwrap();
    // Kinematics exactly: ẋ = u, ẏ = v + U ψ, ż = w − U θ, φ̇ = p, θ̇ = q, ψ̇ = r.
    let mut kin = DMatrix::<f64>::zeros(6, 12);
    for i in 0..6 {
        kin[(i, i)] = 1.0;
    }
    kin[(1, ix::PSI)] = speed;
    kin[(2, ix::THETA)] = -speed;
    assert_eq!(l.a.rows(6, 6), kin);
    assert_eq!(
        l.b.rows(6, 6),
        DMatrix::<f64>::zeros(6, 6),
        "controls act on ν only"
    );
    // Positions never enter; ψ enters only through ẏ.
    for j in [ix::X, ix::Y, ix::Z] {
        assert!(
            l.a.column(j).iter().all(|&v| v == 0.0),
            "column {}",
            STATES[j].name
        );
    }
    assert!((0..12).all(|i| i == ix::Y || l.a[(i, ix::PSI)] == 0.0));

    // The forces and moments M ν̇ = τ decouple exactly into the longitudinal (X Z M) and lateral
    // (Y K N) planes; ν̇ = M⁻¹ τ couples them (weakly) through the products of inertia Ixy, Iyz.
    let m = Vehicle::nps_auv_ii().mass_matrix();
    let m = DMatrix::from_fn(6, 6, |i, j| m[i][j]);
    let tau_x = &m * l.a.rows(0, 6);
    let tau_u = &m * l.b.rows(0, 6);
    let (nu_long, nu_lat) = ([0, 2, 4], [1, 3, 5]);
    let scale = tau_x.abs().max();
    assert!(max_abs_block(&tau_x, &nu_long, &LATERAL) < 1e-12 * scale);
    assert!(max_abs_block(&tau_x, &nu_lat, &LONGITUDINAL) < 1e-12 * scale);
    let scale = tau_u.abs().max();
    assert!(max_abs_block(&tau_u, &nu_long, &[iu::DELTA_R]) < 1e-12 * scale);
    assert!(max_abs_block(&tau_u, &nu_lat, &LONG_INPUTS) < 1e-12 * scale);
    let coupling =
        max_abs_block(&l.a, &nu_lat, &LONGITUDINAL).max(max_abs_block(&l.a, &nu_long, &LATERAL));
    assert!(
        coupling > 0.0 && coupling < 1e-2,
        "coupling through M⁻¹: {coupling}"
    );

    // Without the products of inertia M is block diagonal and so are A and B, exactly.
    let mut v = Vehicle::nps_auv_ii();
    (v.ixy, v.iyz) = (0.0, 0.0);
    let l0 = linearize(&Plant::new(v, Actuators::default()).unwrap(), speed).unwrap();
    assert_eq!(max_abs_block(&l0.a, &LONGITUDINAL, &LATERAL), 0.0);
    assert_eq!(max_abs_block(&l0.a, &LATERAL, &LONGITUDINAL), 0.0);
    assert_eq!(max_abs_block(&l0.b, &LONGITUDINAL, &[iu::DELTA_R]), 0.0);
    assert_eq!(max_abs_block(&l0.b, &LATERAL, &LONG_INPUTS), 0.0);
    // Buoyancy acts in heave only (centre of buoyancy at the origin), through M⁻¹.
    assert!(l0.b[(ix::W, iu::DELTA_B)] < 0.0, "lighter: rises (w < 0)");
}

#[test]
fn names_units_and_the_pitch_plane() {
    let l = linearize(&plant(), 1.83).unwrap();
    assert_eq!(
        l.states.iter().map(|s| s.name).collect::<Vec<_>>(),
        ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]
    );
    assert_eq!(l.inputs, INPUTS.to_vec());
    assert_eq!(INPUTS[iu::N].unit, "rpm");
    assert_eq!(INPUTS[iu::DELTA_B].unit, "N");
    let pp = l.pitch_plane();
    assert_eq!(
        pp.states.iter().map(|s| s.name).collect::<Vec<_>>(),
        ["w", "q", "z", "theta"]
    );
    assert_eq!(
        pp.inputs.iter().map(|s| s.name).collect::<Vec<_>>(),
        ["delta_s", "delta_bp", "delta_bs"]
    );
    assert_eq!(pp.a[(1, 3)], l.a[(ix::Q, ix::THETA)]);
    assert_eq!(pp.a[(2, 3)], -1.83);
    assert_eq!(pp.b[(1, 0)], l.b[(ix::Q, iu::DELTA_S)]);
    // Stern plane down (positive) pitches nose down: q̇ < 0; both bow planes act alike.
    assert!(pp.b[(1, 0)] < 0.0 && pp.b[(1, 1)] > 0.0);
    assert_eq!(pp.b.column(1), pp.b.column(2));
    let ss = pp.state_space();
    assert_eq!((ss.states(), ss.inputs(), ss.outputs()), (4, 3, 4));
}
