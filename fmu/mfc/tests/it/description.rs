//! The checked-in model descriptions (FMI 2.0 and 3.0) are the text of the variable table, the
//! table passes the strict checks, no output depends on an input, and the maneuver choices are
//! the bag's.

use auv_mfc::Mfc;
use fmi2::Model;

fmi3::checked_in_descriptions!(Mfc);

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
