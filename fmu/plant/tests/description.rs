//! The checked-in modelDescription/AuvPlant.xml is generated from the table.

use auv_plant::AuvPlant;
use fmi2::{description, Model};

#[test]
fn checked_in_model_description_matches_the_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/AuvPlant.xml");
    description::check_checked_in(&path, &AuvPlant::INFO, AuvPlant::VARIABLES).unwrap();
}

#[test]
fn table_passes_the_strict_checks() {
    assert_eq!(description::lint(AuvPlant::VARIABLES), Vec::<String>::new());
}
