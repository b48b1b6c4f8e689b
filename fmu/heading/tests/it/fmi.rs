//! HeadingAutopilot through the safe instance API: a closed loop on its own discrete model
//! reaches the commanded heading; bad parameters are refused with their name.

use auv_design::autopilot::heading as design;
use auv_heading::{design_from_store, variables::VARIABLES, HeadingAutopilot};
use fmi2::instance::Instance;
use fmi2::testing::{get_real as get, set_value as set};

fn instance(settings: &[(&str, f64)]) -> Instance<HeadingAutopilot> {
    fmi2::testing::in_initialization(settings).unwrap()
}

#[test]
fn closed_loop_on_the_seed001_ch5_model_reaches_the_heading() {
    let mut p = instance(&[("psi_ref", 0.5)]);
    p.exit_initialization_mode().unwrap();
    let d = design_from_store(&fmi2::variables::Store::from_table(VARIABLES)).unwrap();
    let mut x = [0.0f64; 3];
    let mut t = 0.0;
    for _ in 0..300 {
        let u = get(&mut p, "delta_r_cmd");
        set(&mut p, "yaw_rate_meas", x[1]);
        set(&mut p, "heading_meas", x[2]);
        p.do_step(t, 0.2).unwrap();
        t += 0.2;
        x = std::array::from_fn(|i| {
            (0..3).map(|j| d.ad[(i, j)] * x[j]).sum::<f64>() + d.bd[(i, 0)] * u
        });
    }
    assert!((x[2] - 0.5).abs() < 1e-6, "psi = {}", x[2]);
    assert!((get(&mut p, "v_hat") - x[0]).abs() < 1e-6, "sway estimated");
    assert!(get(&mut p, "K_3").abs() > 0.0);
}

#[test]
fn bad_parameters_are_refused_in_the_design_librarys_words() {
    // What `auv-cosim design lqg --heading-...` prints for the same value.
    let spec = design::Spec {
        sample_time: 0.2,
        q: [0.0, 1.0, 1.0],
        r: 1.0,
        w: design::DEFAULT_W,
        v: [0.0, design::DEFAULT_V[1]],
    };
    let library = design::validate_spec(&spec).unwrap_err().to_string();
    assert_eq!(library, "parameter V_1 = 0 must be > 0");
    let mut p = instance(&[]);
    let e = fmi2::testing::set_by_name(&mut p, &[("V_1", 0.0)]).unwrap_err();
    assert!(e.ends_with(&library), "{e}");
    let mut p = instance(&[("Bc[1]", 0.0), ("Bc[2]", 0.0)]);
    let e = p.exit_initialization_mode().unwrap_err().message;
    assert!(e.contains("stabiliz") || e.contains("LQR"), "{e}");
}

/// The design is kept between reads in Initialization Mode, and a changed parameter is
/// designed again: the calculated gains follow every change, back and forth.
#[test]
fn initialization_mode_reads_follow_the_parameters() {
    let mut p = instance(&[]);
    let k3 = get(&mut p, "K_3");
    assert_eq!(get(&mut p, "K_3").to_bits(), k3.to_bits());
    set(&mut p, "Q_3", 4.0);
    let k3_heavier = get(&mut p, "K_3");
    assert!(
        k3_heavier.abs() > k3.abs(),
        "Q_3 = 4: K_3 {k3_heavier} vs {k3}"
    );
    set(&mut p, "Q_3", 1.0);
    assert_eq!(get(&mut p, "K_3").to_bits(), k3.to_bits());
    set(&mut p, "psi_ref", 0.3);
    assert_eq!(get(&mut p, "K_3").to_bits(), k3.to_bits(), "an input");
    p.exit_initialization_mode().unwrap();
    assert_eq!(get(&mut p, "K_3").to_bits(), k3.to_bits());
}
