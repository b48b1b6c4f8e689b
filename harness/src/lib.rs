//! `auv-harness`: an FMI 2.0 co-simulation master for the AUV FMUs (and anyone else's).
//!
//! Data flow: a [`scenario`] file names FMUs and how to wire them; [`package`] builds the
//! project's own FMUs on demand; the [`importer`] loads each `.fmu` through the C ABI (with the
//! C [`logger`] shim for FMU messages); the [`master`] steps the instances and feeds every
//! communication point to the sinks ([`recording`] for Rerun `.rrd`, [`csv`], [`metrics`]).
//! [`cli`] is the `auv-cosim` command line; [`design`] its gain-design subcommands.
//!
//! The Rerun SDK is the cargo feature `rerun` (on by default): [`recording`] and [`cli`] need
//! it; everything else (scenarios, the master, CSV, metrics, SSP) builds without it, which is
//! what the Python extension `auv_cosim` links.

mod blocks;
#[cfg(feature = "rerun")]
pub mod cli;
pub mod csv;
pub mod design;
pub mod docs;
pub mod errors;
pub mod importer;
pub mod linearize;
pub mod logger;
pub mod manoeuvre;
pub mod master;
pub mod metrics;
pub mod model_description;
pub mod package;
pub mod plots;
#[cfg(feature = "rerun")]
pub mod recording;
pub mod scenario;
pub mod ssp;
pub mod sweep;
pub mod timefmt;
