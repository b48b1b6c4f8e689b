//! The tests of `fmi2` beyond its unit tests, compiled into the library's unit-test build (see
//! the end of `src/lib.rs`), so the crate has one test binary: [`rules`], what the layer
//! enforces for every model, and [`fmi2_schema`], the tests of the vocabulary crate under it.
//!
//! A model exported with `export_fmu!` defines the C symbols of its test binary, so one binary
//! holds one such model: the panicking model's test is in the `auv-hostile` suite.

mod fmi2_schema;
mod rules;
