//! The checked-in modelDescription/StateSpace.xml is generated from the table.

use auv_statespace::StateSpace;
use fmi2::{description, Model};

#[test]
fn checked_in_model_description_matches_the_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/StateSpace.xml");
    description::check_checked_in(&path, &StateSpace::INFO, StateSpace::VARIABLES).unwrap();
}

#[test]
fn table_passes_the_strict_checks() {
    assert_eq!(
        description::lint(StateSpace::VARIABLES),
        Vec::<String>::new()
    );
}
