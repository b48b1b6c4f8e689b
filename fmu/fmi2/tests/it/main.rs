//! The tests of `fmi2` beyond its unit tests, compiled into the library's unit-test build (see
//! the end of `src/lib.rs`), so the crate has one test binary: [`rules`], what the layer
//! enforces for every model, and [`fmi3_schema`], the FMI 3.0 vocabulary (`fmi3-schema` has no
//! test binary of its own; few test executables keep CI's links short).
//!
//! A model exported with `export_fmu!` here defines the C symbols of the binary, so only one
//! module may export one: the panicking model's test is in the `auv-hostile` suite.

mod fmi3_schema;
mod rules;
