//! The tests of `auv-lqg` in one binary: a module per concern, each saying what it checks.

mod description;
mod fmi;
mod robustness;
mod state;
