//! The FMI 3.0 `modelDescription.xml` of a model, from the same [`ModelInfo`] and variable
//! table as its FMI 2.0 one, and the instantiation token that ties a binary to them.

use fmi2::{ModelInfo, Variable};

/// The instantiation token: a hash of everything the FMI 3.0 interface is made from (this
/// layer's version, the model's info and its whole table, named choices included), so a
/// binary paired with the description of another table is refused at instantiation.
pub fn instantiation_token(info: &ModelInfo, table: &[Variable]) -> String {
    fmi2::description::guid_of(&format!(
        "fmi3 {} {info:?} {table:?}",
        env!("CARGO_PKG_VERSION")
    ))
}
