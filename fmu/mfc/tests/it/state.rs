//! Serialized FMU state restores into a fresh instance and continues bit for bit.

use auv_mfc::Mfc;
use fmi2::testing::serialized_state_continues_identically;

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    serialized_state_continues_identically::<Mfc>(
        &[("z", 1.0), ("w", 0.1), ("q", 0.01), ("theta", 0.02)],
        0.1,
        10,
        20,
    )
    .unwrap();
}

#[test]
fn thirty_state_serialized_state_continues_identically() {
    serialized_state_continues_identically::<Mfc>(
        &[
            ("design_states", 30.0),
            ("control_penalty", 2.0),
            ("z", 1.0),
            ("v", 0.05),
            ("w", 0.1),
            ("q", 0.01),
            ("r", 0.02),
            ("phi", 0.03),
            ("theta", 0.02),
        ],
        0.1,
        10,
        20,
    )
    .unwrap();
}
