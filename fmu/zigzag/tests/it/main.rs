//! The tests of `auv-zigzag` in one binary: a module per concern, each saying what it checks. An
//! FMU crate exports the FMI functions by name, so no other FMU's tests can share it.

mod description;
mod fmi;
mod state;
