//! Serialized FMU state restores into a fresh instance and continues bit for bit: the
//! perturbations, the generator's position and the tide's clock are all saved.

use auv_ocean::OceanCurrent;
use fmi2::testing::serialized_state_continues_identically;

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    serialized_state_continues_identically::<OceanCurrent>(
        &[
            ("speed_sigma", 0.1),
            ("direction_sigma", 0.2),
            ("speed_time_constant", 5.0),
            ("tide_amplitude", 0.3),
            ("tide_period", 40.0),
            ("seed", 11.0),
        ],
        0.5,
        10,
        20,
    )
    .unwrap();
}
