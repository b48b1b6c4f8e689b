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

/// The FMI 3.0 Enumeration of `maneuver` names the bag's maneuvers, by their numbers.
#[test]
fn maneuver_choices_are_the_bag() {
    let named: Vec<(i32, &str)> = auv_mfc::variables::MANEUVER_CHOICES
        .items
        .iter()
        .map(|c| (c.value, c.name))
        .collect();
    let bag: Vec<(i32, &str)> = auv_mfc::maneuver::BAG
        .iter()
        .map(|e| (e.id, e.name))
        .collect();
    assert_eq!(named, bag);
}

/// The checked-in modelDescription/fmi3 file is the FMI 3.0 text of the same table.
#[test]
fn checked_in_fmi3_model_description_matches_the_table() {
    fmi3::description::is_checked_in::<auv_mfc::Mfc>(env!("CARGO_MANIFEST_DIR")).unwrap();
}
