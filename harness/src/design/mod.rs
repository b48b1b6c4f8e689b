//! `auv-cosim design ...`: compute autopilot gains with the design functions of
//! [`auv_design::autopilot`] (the ones the FMUs call at initialization) and print them as TOML
//! a scenario can paste into an instance's `parameters`.
//!
//! One module per autopilot; each adds one variant to [`DesignCommand`]. What lives here is the
//! command line: options, the plant's linearization as the design's input, the printout.

use anyhow::{anyhow, Result};
use auv_design::autopilot::DesignError;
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

/// A design error as the command prints it: a bad input with the option that set it
/// (`--q: parameter Q_1 = -1 is outside [0, inf]`, the FMU's own message after the option), a
/// failed design step with the autopilot it belongs to.
fn option_error(e: DesignError, option: impl Fn(&str) -> String, what: &str) -> anyhow::Error {
    match e {
        DesignError::Invalid(p) => anyhow!("{}: {p}", option(&p.name)),
        DesignError::Failed(m) => anyhow!("{what}: {m}"),
    }
}
