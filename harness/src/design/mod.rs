//! `auv-cosim design ...`: compute autopilot gains with `auv-design` and
//! print them as TOML a scenario can paste into an instance's `parameters`.
//!
//! One module per autopilot; each adds one variant to [`DesignCommand`].

use anyhow::Result;
use clap::Subcommand;

pub mod lqg;
pub mod mfc;
pub mod pid;

#[derive(Subcommand)]
pub enum DesignCommand {
    /// PidAutopilot gains for AuvPlant from its linearization (seed 002 structure).
    Pid(pid::PidArgs),
    /// LqgAutopilot (depth) and HeadingAutopilot gains from the AuvPlant's linearization.
    Lqg(lqg::LqgArgs),
    /// ModelFollowingAutopilot (seed 000): composite Riccati residual, closed-loop poles, gains.
    Mfc(mfc::MfcArgs),
}

/// Run one design subcommand.
pub fn run(cmd: DesignCommand) -> Result<()> {
    match cmd {
        DesignCommand::Pid(args) => pid::run(args),
        DesignCommand::Lqg(args) => lqg::run(&args),
        DesignCommand::Mfc(args) => mfc::run(args),
    }
}
