//! ModelFollowingAutopilot under a hostile caller, through its C entry points: a
//! step whose reference-model ZOH overflows is refused before anything changes, and a step
//! below the resolution of t is refused by the layer with fmi2Error and changes nothing (it once reached `zoh` with h = 0 and panicked).

use auv_mfc::fmi2_exports::C_ABI;
use auv_mfc::variables::VARIABLES;
use fmi2::types::{Component, Status};
use fmi2::variables::Kind;

fn initialized(design_states: i32) -> Component {
    C_ABI.initialized(
        "mfc",
        &[("design_states", design_states.into()), ("z", 1.0)],
    )
}

/// Every Real output.
fn outputs(c: Component) -> Vec<f64> {
    VARIABLES
        .iter()
        .filter(|v| v.kind == Kind::Real && v.causality == fmi2::variables::Causality::Output)
        .map(|v| C_ABI.get_real(c, v.name))
        .collect()
}

#[test]
fn do_step_of_1_7e308_is_refused_not_run() {
    for states in [19, 30] {
        let c = initialized(states);
        assert_eq!(C_ABI.do_step(c, 0.0, 0.01), Status::Ok);
        let before = outputs(c);
        assert_eq!(
            C_ABI.do_step(c, 0.01, 1.7e308),
            Status::Discard,
            "{states} states"
        );
        assert_eq!(outputs(c), before);
        C_ABI.free_instance(c);
    }
}

#[test]
fn a_step_below_the_resolution_of_t_is_refused_and_changes_nothing() {
    let c = initialized(19);
    let mut t = 0.0;
    for _ in 0..3 {
        assert_eq!(C_ABI.do_step(c, t, 0.01), Status::Ok);
        t += 0.01;
    }
    let before = outputs(c);
    assert_eq!(C_ABI.do_step(c, t, 5e-324), Status::Error);
    assert_eq!(outputs(c), before);
    assert_eq!(C_ABI.do_step(c, t, 0.01), Status::Ok);
    C_ABI.free_instance(c);
}
