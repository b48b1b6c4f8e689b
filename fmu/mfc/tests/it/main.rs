//! The tests of `auv-mfc` in one binary: a module per concern, each saying what it checks.

mod description;
mod design;
mod robustness;
mod state;
