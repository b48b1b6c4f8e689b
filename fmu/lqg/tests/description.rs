//! The checked-in modelDescription/LqgAutopilot.xml is generated from the table.

use auv_lqg::LqgAutopilot;
use fmi2::{description, Model};

#[test]
fn checked_in_model_description_matches_the_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/LqgAutopilot.xml");
    description::check_checked_in(&path, &LqgAutopilot::INFO, LqgAutopilot::VARIABLES).unwrap();
}

#[test]
fn table_passes_the_strict_checks() {
    assert_eq!(
        description::lint(LqgAutopilot::VARIABLES),
        Vec::<String>::new()
    );
}
