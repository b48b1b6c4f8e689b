//! `auv-cosim design ...`: compute autopilot gains with `auv-design` and
//! print them as TOML a scenario can paste into an instance's `parameters`.
//!
//! One module per autopilot; each adds one variant to [`DesignCommand`].

use anyhow::Result;
use clap::Subcommand;

pub mod mfc;

#[derive(Subcommand)]
pub enum DesignCommand {
    /// ModelFollowingAutopilot (seed 000): composite Riccati residual, closed-loop poles, gains.
    Mfc(mfc::MfcArgs),
}

/// Run one design subcommand.
pub fn run(cmd: DesignCommand) -> Result<()> {
    match cmd {
        DesignCommand::Mfc(args) => mfc::run(args),
    }
}
