//! The checked-in modelDescription/ModelFollowingAutopilot.xml is generated from the table.

use auv_mfc::Mfc;
use fmi2::{description, Model};

#[test]
fn checked_in_model_description_matches_the_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/ModelFollowingAutopilot.xml");
    description::check_checked_in(&path, &Mfc::INFO, Mfc::VARIABLES).unwrap();
}

#[test]
fn table_passes_the_strict_checks() {
    assert_eq!(description::lint(Mfc::VARIABLES), Vec::<String>::new());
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
