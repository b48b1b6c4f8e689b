//! The checked-in modelDescription/PidAutopilot.xml is generated from the table.

use auv_pid::PidAutopilot;
use fmi2::{description, Model};

#[test]
fn checked_in_model_description_matches_the_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/PidAutopilot.xml");
    description::check_checked_in(&path, &PidAutopilot::INFO, PidAutopilot::VARIABLES).unwrap();
}

#[test]
fn table_passes_the_strict_checks() {
    assert_eq!(
        description::lint(PidAutopilot::VARIABLES),
        Vec::<String>::new()
    );
}
