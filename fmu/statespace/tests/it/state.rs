//! Serialized FMU state restores into a fresh instance and continues bit for bit.

use auv_statespace::StateSpace;
use fmi2::testing::serialized_state_continues_identically;

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    serialized_state_continues_identically::<StateSpace>(
        &[
            ("A[1,1]", -1.0),
            ("B[1,1]", 1.0),
            ("C[1,1]", 1.0),
            ("u[1]", 1.0),
        ],
        0.1,
        10,
        20,
    )
    .unwrap();
}
