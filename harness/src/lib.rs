//! `auv-harness`: the `auv-cosim` tool, the user interface of the co-simulation master.
//!
//! [`cli`] is the command line (clap), [`recording`] the Rerun `.rrd` sink and its blueprint,
//! and the progress display lives in the CLI. Everything else (importer, scenarios, the master
//! and its sink interface, sweeps, SSP/OSP, packaging, CSV, metrics, designs) is the library
//! `auv-cosim-core`, re-exported here so `auv_harness::sweep::Campaign` and every other
//! `auv_harness::` path name the same items as `auv_cosim_core::`.
//!
//! This crate is the place for what needs clap, indicatif or the Rerun SDK; nothing in the
//! core may depend on it.

pub use auv_cosim_core::{
    blocks, compat, csv, design, docs, errors, importer, linearize, logger, manoeuvre, master,
    metrics, model_description, outputs, package, plots, scenario, ssp, sweep, timefmt,
};

pub mod cli;
pub mod recording;
