//! The tests of `fmi3` and of the FMI 3.0 vocabulary it writes (`fmi3-schema`), a module per
//! concern. They run in `auv-cosim-core`'s unit-test binary (`cargo test -p auv-cosim-core
//! fmi3_tests`): neither crate has a test binary of its own, which keeps the workspace's test
//! executables few. [`abi`] exports its probe model's C symbols, so no other module of that
//! binary may export a model.

mod abi;
mod access;
mod description;
mod fmi3_schema;
