//! `auv-cosim design ...`: compute autopilot gains with `auv-design` and
//! print them as TOML a scenario can paste into an instance's `parameters`.
//!
//! One module per autopilot; each adds one variant to [`DesignCommand`].

use anyhow::Result;
use clap::Subcommand;

#[derive(Subcommand)]
pub enum DesignCommand {}

/// Run one design subcommand.
pub fn run(cmd: DesignCommand) -> Result<()> {
    match cmd {}
}
