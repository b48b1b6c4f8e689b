//! Serialized FMU state restores into a fresh instance and continues bit for bit.

use auv_lqg::LqgAutopilot;
use fmi2::testing::serialized_state_continues_identically;

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    serialized_state_continues_identically::<LqgAutopilot>(
        &[("z_ref", 5.0), ("depth_meas", 1.0)],
        0.2,
        10,
        20,
    )
    .unwrap();
}
