//! Which FMI 3.0 get/set family moves each variable of a table.

use fmi2::{Choice, Choices, Variable};
use fmi3::access::*;

const MODES: Choices = Choices {
    name: "Mode",
    items: &[Choice::new(1, "a", ""), Choice::new(2, "b", "")],
};
const TABLE: &[Variable] = &[
    Variable::input("x", 0.0),
    Variable::parameter_integer("n", 1),
    Variable::parameter_integer("mode", 1)
        .one_of(&[1, 2])
        .choices(&MODES),
    Variable::parameter_boolean("on", true),
];

#[test]
fn each_variable_has_one_family_and_time_is_a_float64() {
    let families: Vec<Access> = TABLE.iter().map(Access::of).collect();
    assert_eq!(
        families,
        [
            Access::Float64,
            Access::Int32,
            Access::Int64,
            Access::Boolean
        ]
    );
    assert_eq!(time_vr(TABLE), 4);
    assert_eq!(mismatch(TABLE, 4, Access::Float64), None);
    assert_eq!(
        mismatch(TABLE, 2, Access::Int32).as_deref(),
        Some("value reference 2 (mode) is an Enumeration, not an Int32")
    );
    assert_eq!(
        mismatch(TABLE, 0, Access::Float32).as_deref(),
        Some("value reference 0 (x) is a Float64, not a Float32")
    );
    assert_eq!(
        mismatch(TABLE, 9, Access::Boolean).as_deref(),
        Some("unknown value reference 9")
    );
}
