//! The checked-in modelDescription/HeadingAutopilot.xml is generated from the table.

use auv_heading::HeadingAutopilot;
use fmi2::{description, Model};

#[test]
fn checked_in_model_description_matches_the_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/HeadingAutopilot.xml");
    description::check_checked_in(&path, &HeadingAutopilot::INFO, HeadingAutopilot::VARIABLES)
        .unwrap();
}

#[test]
fn table_passes_the_strict_checks() {
    assert_eq!(
        description::lint(HeadingAutopilot::VARIABLES),
        Vec::<String>::new()
    );
}
