//! The checked-in modelDescription/ZigzagPilot.xml is generated from the table, and the table
//! passes the strict checks.

#[test]
fn checked_in_model_description_matches_the_clean_table() {
    fmi2::testing::description_is_checked_in_and_clean::<auv_zigzag::ZigzagPilot>(env!(
        "CARGO_MANIFEST_DIR"
    ))
    .unwrap();
}
