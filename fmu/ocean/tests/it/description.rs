//! The checked-in modelDescription/OceanCurrent.xml is generated from the table, and the table
//! passes the strict checks.

#[test]
fn checked_in_model_description_matches_the_clean_table() {
    fmi2::testing::description_is_checked_in_and_clean::<auv_ocean::OceanCurrent>(env!(
        "CARGO_MANIFEST_DIR"
    ))
    .unwrap();
}

/// The checked-in modelDescription/fmi3 file is the FMI 3.0 text of the same table.
#[test]
fn checked_in_fmi3_model_description_matches_the_table() {
    fmi3::description::is_checked_in::<auv_ocean::OceanCurrent>(env!("CARGO_MANIFEST_DIR"))
        .unwrap();
}
