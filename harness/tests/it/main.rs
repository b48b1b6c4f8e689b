//! The tests of `auv-harness` (the `auv-cosim` tool and the core it is built on) in one
//! binary: a module per concern, each saying what it checks; [`common`] and [`variant`] are
//! the helpers they share.

mod algorithms;
mod bad_inputs;
mod cli;
mod common;
mod compat;
mod docs;
mod faults;
mod fixtures;
mod initialization;
mod isolate;
mod layout;
mod linearize;
mod lqg;
mod manoeuvre;
mod mfc;
mod ocean;
mod output_interval;
mod pid;
mod plant;
mod plots;
mod recording_parts;
mod reference_behaviour;
mod scenario_checks;
mod ssp;
mod state_table;
mod sweep;
mod test_targets;
mod variant;
