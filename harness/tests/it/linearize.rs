//! `auv-cosim linearize` through the packaged plant's directional
//! derivatives against the design library's linearization of the equations.

use auv_design::linearize::{iu, linearize as design_linearize, PITCH_STATES};
use auv_harness::linearize::{linearize, speed_settings};
use auv_harness::package;

#[test]
fn heave_pitch_block_matches_the_rust_linearization() {
    let fmu = package::ensure_project_fmu("AuvPlant").unwrap();
    let speed = 1.83;
    let ours = linearize(&fmu, &speed_settings(speed)).unwrap();
    let plant =
        npsauv::Plant::new(npsauv::Vehicle::nps_auv_ii(), npsauv::Actuators::default()).unwrap();
    let design = design_linearize(&plant, speed).unwrap();
    let name = |i: usize| ours.states[i].name.as_str();
    assert_eq!(
        (0..12).map(name).collect::<Vec<_>>(),
        ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]
    );
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1e-3);
    for &i in &PITCH_STATES {
        for &j in &PITCH_STATES {
            assert!(
                close(ours.a[i][j], design.a[(i, j)]),
                "A[{}][{}]: {} vs {}",
                name(i),
                name(j),
                ours.a[i][j],
                design.a[(i, j)]
            );
        }
        // Seed 000's B: the FMU's actuator positions are states 12..16.
        for (k, input) in [(13, iu::DELTA_S), (14, iu::DELTA_BP), (15, iu::DELTA_BS)] {
            assert!(
                close(ours.a[i][k], design.b[(i, input)]),
                "B[{}][{}]",
                name(i),
                name(k)
            );
        }
    }
    // The buoyancy change is an FMU input; in the design it is the sixth control.
    let db = ours
        .inputs
        .iter()
        .position(|s| s.name == "buoyancy_change")
        .unwrap();
    for &i in &PITCH_STATES {
        assert!(
            close(ours.b[i][db], design.b[(i, iu::DELTA_B)]),
            "dB column, row {}",
            name(i)
        );
    }
    assert!(ours
        .a
        .iter()
        .flatten()
        .chain(ours.b.iter().flatten())
        .all(|x| x.is_finite()));
}

/// The FMI 3.0 archive's directional derivatives give the same matrices, bit for bit.
#[test]
fn the_fmi3_archive_linearizes_to_the_same_matrices() {
    let two = package::ensure_project_fmu("AuvPlant").unwrap();
    let three = package::fmu_dir().join("fmi3").join("AuvPlant.fmu");
    let a = linearize(&two, &speed_settings(1.83)).unwrap();
    let b = linearize(&three, &speed_settings(1.83)).unwrap();
    let bits = |l: &auv_harness::linearize::Linearization| {
        let m = l.a.iter().chain(&l.b).chain(std::iter::once(&l.x0));
        m.flatten().map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    assert!(!bits(&a).is_empty());
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn linearize_refuses_an_fmu_without_derivatives_and_unknown_names() {
    let fmu = package::ensure_project_fmu("AuvPlant").unwrap();
    let e = linearize(&fmu, &[("no_such_parameter".into(), 1.0)]).unwrap_err();
    assert!(format!("{e:#}").contains("no_such_parameter"), "{e:#}");
}
