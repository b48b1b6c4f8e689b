//! The FMU runs the library's design (`auv_design::mfc::design`, what `auv-cosim design mfc`
//! prints): its parameter starts are the design's defaults, and what it publishes after
//! initialization is the design's, entry by entry.

use auv_design::mfc::{design, Params};
use auv_mfc::Mfc;
use fmi2::testing::get_real as get;
use fmi2::variables::{vr_by_name, Kind};
use fmi2::{Model, Store};

#[test]
fn parameter_starts_are_the_design_defaults() {
    let store = Store::from_table(Mfc::VARIABLES);
    let mut p = Params::default();
    for name in Params::NAMES {
        let vr = vr_by_name(Mfc::VARIABLES, name).unwrap_or_else(|| panic!("no {name}"));
        let start = match Mfc::VARIABLES[vr as usize].kind {
            Kind::Integer => store.integer(vr) as f64,
            _ => store.real(vr),
        };
        p.set(name, start).unwrap();
    }
    assert_eq!(p, Params::default());
}

#[test]
fn the_fmu_publishes_the_library_design() {
    for (settings, states) in [(vec![], 19.0), (vec![("design_states", 30.0)], 30.0)] {
        let mut inst = fmi2::testing::initialized::<Mfc>(&settings).unwrap();
        let mut p = Params::default();
        for &(name, v) in &settings {
            p.set(name, v).unwrap();
        }
        let d = design(&p).unwrap();
        assert_eq!(d.composite.states() as f64, states);
        for (name, v) in d.gains() {
            assert_eq!(get(&mut inst, &name), v, "{name}");
        }
        assert_eq!(get(&mut inst, "riccati_residual"), d.residual);
        assert_eq!(
            get(&mut inst, "applied_max_pole_real_part"),
            d.applied_max_real_part
        );
        assert_eq!(
            get(&mut inst, "model_pole_max_real_part"),
            d.model_max_real_part
        );
        assert_eq!(get(&mut inst, "pole_12_re"), d.plant_poles[11].re);
    }
}
