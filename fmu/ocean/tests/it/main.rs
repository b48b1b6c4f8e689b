//! The tests of `auv-ocean` in one binary: a module per concern, each saying what it checks. An
//! FMU crate exports the FMI functions by name, so no other FMU's tests can share it.

mod description;
mod fmi;
mod gauss_markov;
mod profile;
mod state;
