//! The tests of `auv-plant` in one binary: a module per concern, each saying what it checks.

mod behaviour;
mod description;
mod fmi;
mod robustness;
mod sensors;
mod state;
