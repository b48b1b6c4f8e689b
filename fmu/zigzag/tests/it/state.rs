//! Serialized FMU state restores into a fresh instance and continues bit for bit.

use auv_zigzag::ZigzagPilot;
use fmi2::testing::serialized_state_continues_identically;

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    serialized_state_continues_identically::<ZigzagPilot>(
        &[("execute_time", 0.5), ("angle", 0.3)],
        0.1,
        10,
        20,
    )
    .unwrap();
}
