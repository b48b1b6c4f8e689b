//! The model-following design (`auv_design::mfc`): the full 30-state composite
//! (`design_states = 30`: Riccati residual, stable fed-back closed loop, the structure of its
//! gain), the 19-state default, and the parameters by name.

use auv_design::eigenvalues;
use auv_design::mfc::{self as design, Composite, Params, Penalty, FREE, N30, NP};

fn params(composite: Composite, penalty: Penalty) -> Params {
    Params {
        composite,
        penalty,
        ..Params::default()
    }
}

/// Largest real part of `A_p − B_p K3` restricted to the rows in `rows`, without the
/// `FREE.len()` structural zeros (smallest magnitude).
fn max_fed_back(d: &design::Design, rows: &[usize]) -> (f64, Vec<f64>) {
    let k3 = d.k.columns(0, NP).select_rows(rows);
    let acl = &d.plant.a - d.plant.b.select_columns(rows) * k3;
    let mut ev = eigenvalues(&acl).unwrap();
    ev.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    let zeros: Vec<f64> = ev[..FREE.len()].iter().map(|z| z.norm()).collect();
    let max = ev[FREE.len()..]
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max);
    (max, zeros)
}

#[test]
fn thirty_state_design_has_a_small_residual_and_a_stable_fed_back_loop() {
    for penalty in [Penalty::Input, Penalty::Deviation] {
        let d = design::design(&params(Composite::Full30, penalty)).unwrap();
        assert_eq!(d.composite.states(), N30);
        assert_eq!((d.a.nrows(), d.k.nrows(), d.k.ncols()), (30, 6, 30));
        println!(
            "{penalty:?}: residual {:.3e} (24-state CARE), {:.3e} (gain rows of the 30-state CARE), max fed-back real part {:.6}",
            d.residual,
            d.residual19,
            d.max_real_part()
        );
        assert!(d.residual < 1e-9, "{}", d.residual);
        assert!(d.residual19 < 1e-9, "{}", d.residual19);
        assert!(d.max_real_part() < 0.0, "{:?}", d.plant_poles);
        // No gain on plant or model x y ψ.
        for j in FREE {
            assert!(d.k.column(j).iter().all(|&v| v == 0.0));
            assert!(d.k.column(NP + j).iter().all(|&v| v == 0.0));
        }
        // The rudder row is live: the lateral states are fed back.
        assert!(d.k[(0, npsauv::ix::R)] != 0.0);
        // The loop the FMU closes (rudder and planes; rpm and buoyancy rows not applied) is
        // stable too; the three structural zeros are exact to round-off.
        let (all, z6) = max_fed_back(&d, &[0, 1, 2, 3, 4, 5]);
        let (applied, z4) = max_fed_back(&d, &[0, 1, 2, 3]);
        println!("  fed back, all six rows: {all:.6}; rudder + planes: {applied:.6}; |structural zeros| {z6:?} {z4:?}");
        assert!(all < 0.0 && applied < 0.0);
        assert_eq!(applied, d.applied_max_real_part);
        assert!(z6.iter().chain(&z4).all(|z| *z < 1e-6));
    }
}

#[test]
fn nineteen_state_default_is_unchanged_by_the_option() {
    let d = design::design(&Params::default()).unwrap();
    assert_eq!(d.composite.states(), 19);
    assert_eq!(
        max_fed_back(&d, Composite::Pitch19.applied_rows()).0,
        d.applied_max_real_part
    );
    assert_eq!(
        d.k2(),
        d.k.select_rows(&[1, 2, 3]).columns(12, 4).into_owned()
    );
    assert_eq!(
        d.k1(),
        d.k.select_rows(&[1, 2, 3]).columns(16, 3).into_owned()
    );
}

#[test]
fn parameters_are_set_by_their_fmu_names_and_bad_ones_are_named() {
    let mut p = Params::default();
    p.set("design_states", 30.0).unwrap();
    p.set("r_bow", 7.0).unwrap();
    p.set("rigid_body_signs", 2.0).unwrap();
    assert_eq!(p.composite, Composite::Full30);
    assert_eq!((p.weights.r[2], p.weights.r[3]), (7.0, 7.0));
    assert_eq!(p.rigid_body, npsauv::RigidBodySigns::Dtnsrdc);
    let e = p.set("design_states", 20.0).unwrap_err();
    assert!(e.contains("design_states = 20"), "{e}");
    let e = p.set("q_nope", 1.0).unwrap_err();
    assert!(e.contains("q_nope") && e.contains("q_theta"), "{e}");
    for name in Params::NAMES {
        let value = if name == "design_states" { 19.0 } else { 1.0 };
        p.set(name, value).unwrap();
    }
    let e = design::design(&Params {
        speed: -1.0,
        ..Params::default()
    })
    .unwrap_err();
    assert!(e.contains("model_speed = -1"), "{e}");
}

#[test]
fn gains_are_named_as_the_fmu_publishes_them() {
    let d = design::design(&Params::default()).unwrap();
    let g = d.gains();
    assert_eq!(g.len(), 57);
    assert_eq!(g[0].0, "K3_delta_s_u");
    assert_eq!(g[36].0, "K2_delta_s_w_model");
    assert_eq!(g[56].0, "K1_delta_bs_delta_bs_model");
    assert_eq!(g[4].1, d.k3()[(0, 4)]);
    assert_eq!(g[56].1, d.k1()[(2, 2)]);
}
