//! The checked-in modelDescription/ModelFollowingAutopilot.xml is generated from the table, and the table
//! passes the strict checks.

use auv_mfc::Mfc;
use fmi2::Model;

#[test]
fn checked_in_model_description_matches_the_clean_table() {
    fmi2::testing::description_is_checked_in_and_clean::<Mfc>(env!("CARGO_MANIFEST_DIR")).unwrap();
}

#[test]
fn no_output_depends_on_an_input() {
    use fmi2::variables::Causality;
    for v in Mfc::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        assert_eq!(v.dependencies, Some(&[][..]), "{}", v.name);
    }
}
