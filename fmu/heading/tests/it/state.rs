//! Serialized FMU state restores into a fresh instance and continues bit for bit.

use auv_heading::HeadingAutopilot;
use fmi2::testing::serialized_state_continues_identically;

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    serialized_state_continues_identically::<HeadingAutopilot>(
        &[("psi_ref", 0.5), ("heading_meas", 0.1)],
        0.2,
        10,
        20,
    )
    .unwrap();
}
