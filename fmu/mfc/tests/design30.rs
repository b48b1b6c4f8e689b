//! The full 30-state composite (`design_states = 30`): Riccati residual, stable fed-back
//! closed loop, and the structure of its gain.

use auv_design::eigenvalues;
use auv_mfc::design::{self, ExtraWeights, Penalty, Weights, FREE, N30, NP};
use npsauv::{Actuators, Plant, Vehicle};

fn plant() -> Plant {
    let mut actuators = Actuators::default();
    actuators.limits[4] = f64::INFINITY;
    Plant::new(Vehicle::nps_auv_ii(), actuators).unwrap()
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
        let d = design::design30(
            &plant(),
            1.8288,
            &Weights::seed000_si(),
            &ExtraWeights::analogues_si(),
            penalty,
        )
        .unwrap();
        assert_eq!(d.states, N30);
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
        assert!(z6.iter().chain(&z4).all(|z| *z < 1e-6));
    }
}

#[test]
fn nineteen_state_default_is_unchanged_by_the_option() {
    let d = design::design(&plant(), 1.8288, &Weights::seed000_si(), Penalty::Input).unwrap();
    assert_eq!(d.states, 19);
    assert_eq!(
        d.k2(),
        d.k.select_rows(&[1, 2, 3]).columns(12, 4).into_owned()
    );
    assert_eq!(
        d.k1(),
        d.k.select_rows(&[1, 2, 3]).columns(16, 3).into_owned()
    );
}
