//! The sensor rule: noise held between draws at `t0 + k·sensor_period`, the same draws in
//! co-simulation (a draw per instant a step reaches) and in Model Exchange (a time event per
//! instant, announced as the next event time).

use auv_plant::AuvPlant;
use fmi2::instance::Instance;
use fmi2::testing::{get_real, set_by_name};
use fmi2::{Logger, Model};

const SETTINGS: &[(&str, f64)] = &[("depth_noise", 0.1), ("sensor_period", 0.05)];

fn instance(fmu_type: i32) -> Instance<AuvPlant> {
    let logger = Logger::new(None, std::ptr::null_mut(), "sensors", false);
    let guid = fmi2::description::guid(&AuvPlant::INFO, AuvPlant::VARIABLES);
    let mut inst = Instance::new(logger, fmu_type, &guid).unwrap();
    set_by_name(&mut inst, SETTINGS).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

/// The depth cell's noise now: depth_meas - z (the bias is 0).
fn noise(inst: &mut Instance<AuvPlant>) -> f64 {
    get_real(inst, "depth_meas") - get_real(inst, "z")
}

#[test]
fn model_exchange_draws_at_the_same_instants_as_co_simulation() {
    // Co-simulation: 0.01 s steps to 0.2 s.
    let mut cs = instance(1);
    let mut expected = vec![noise(&mut cs)];
    for k in 0..20 {
        cs.do_step(k as f64 * 0.01, 0.01).unwrap();
        expected.push(noise(&mut cs));
    }
    // Held over each 0.05 s, drawn anew at each instant.
    assert_eq!(expected[1], expected[0]);
    assert_eq!(expected[4], expected[0]);
    assert_ne!(expected[5], expected[4]);
    assert_eq!(expected[9], expected[5]);
    // Model Exchange: the importer's event loop at the announced times, states held.
    let mut me = instance(0);
    let mut got = vec![noise(&mut me)];
    let mut next = me.update_discrete_states().unwrap().next_event_time;
    assert_eq!(next, Some(0.05));
    me.enter_continuous_time_mode().unwrap();
    for k in 1..=20 {
        let t = k as f64 * 0.01;
        let at_event = next.is_some_and(|e| (t - e).abs() < 1e-12);
        me.set_time(t).unwrap();
        if at_event {
            me.enter_event_mode().unwrap();
            next = me.update_discrete_states().unwrap().next_event_time;
            me.enter_continuous_time_mode().unwrap();
        }
        got.push(noise(&mut me));
    }
    assert_eq!(next, Some(0.25));
    // The states differ (the Model Exchange run was not integrated), the noise does not.
    for (k, (g, e)) in got.iter().zip(&expected).enumerate() {
        assert!((g - e).abs() < 1e-9, "t = {}: {g} vs {e}", k as f64 * 0.01);
    }
}
