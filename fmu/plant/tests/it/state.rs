//! Serialized FMU state restores into a fresh instance and continues bit for bit.

use auv_plant::AuvPlant;
use fmi2::testing::serialized_state_continues_identically;

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    serialized_state_continues_identically::<AuvPlant>(
        &[
            ("delta_s_cmd", 0.1),
            ("delta_r_cmd", 0.2),
            ("depth_noise", 0.01),
        ],
        0.05,
        40,
        40,
    )
    .unwrap();
}
