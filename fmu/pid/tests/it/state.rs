//! Serialized FMU state restores into a fresh instance and continues bit for bit.

use auv_pid::PidAutopilot;
use fmi2::testing::serialized_state_continues_identically;

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    serialized_state_continues_identically::<PidAutopilot>(
        &[("z_ref", 5.0), ("psi_ref", 0.3), ("z", 1.0)],
        0.05,
        10,
        20,
    )
    .unwrap();
}
