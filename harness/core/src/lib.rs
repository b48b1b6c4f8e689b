//! `auv-cosim-core`: an FMI 2.0 co-simulation master for the AUV FMUs (and anyone else's),
//! without a user interface.
//!
//! Data flow: a [`scenario`] file names FMUs and how to wire them; [`package`] builds the
//! project's own FMUs on demand; the [`importer`] loads each `.fmu` through the C ABI (with the
//! C [`logger`] shim for FMU messages); the [`master`] steps the instances and feeds every
//! communication point to its [`master::Sink`]s ([`csv`], [`metrics`], and the tool's Rerun
//! recording). [`sweep`] runs campaigns of such runs, [`ssp`] reads and writes SSP 1.0 and
//! OSP-IS, [`design`] computes autopilot gains from the plant FMU's [`linearize`]ation,
//! [`outputs`] checks the files a run will write.
//!
//! This crate exists so that every front end shares one master: the `auv-cosim` tool
//! (`auv-harness`: command line, Rerun recording, progress) and the Python extension
//! (`auv_cosim`) both build on it. It must not depend on clap, indicatif or the Rerun SDK
//! (`tests/run.sh` checks `cargo tree -p auv-cosim-core`): the Python extension installs in
//! minutes only because it does not compile the SDK.

pub mod blocks;
pub mod compat;
pub mod csv;
pub mod design;
pub mod docs;
pub mod errors;
pub mod importer;
pub mod leftovers;
pub mod linearize;
pub mod logger;
pub mod manoeuvre;
pub mod master;
pub mod metrics;
pub mod model_description;
pub mod outputs;
pub mod package;
pub mod plots;
pub mod scenario;
pub mod ssp;
pub mod stderr;
pub mod sweep;
pub mod timefmt;
pub mod unzip;

/// Library crates without a test binary of their own run their tests (kept in their own
/// `tests/it`) in this crate's unit-test build, which keeps the workspace's test executables
/// few: the design library with `npsauv`'s plant equations, and the FMI 3.0 layer with its
/// vocabulary.
#[cfg(test)]
#[path = "../../../fmu/design/tests/it/main.rs"]
mod design_tests;
#[cfg(test)]
#[path = "../../../fmu/fmi3/tests/it/main.rs"]
mod fmi3_tests;
