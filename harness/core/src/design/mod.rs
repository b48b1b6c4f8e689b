//! `auv-cosim design ...`: compute autopilot gains with the design functions of
//! [`auv_design::autopilot`] (the ones the FMUs call at initialization) and print them as TOML
//! a scenario can paste into an instance's `parameters`.
//!
//! One module per autopilot. What lives here is what the command does: its options as plain
//! data, the plant's linearization as the design's input, the printout. The command line that
//! fills the options (clap) is the tool's (`auv_harness::cli`).

use anyhow::anyhow;
use auv_design::autopilot::DesignError;

pub mod lqg;
pub mod mfc;
pub mod pid;

/// A design error as the command prints it: a bad input with the option that set it
/// (`--q: parameter Q_1 = -1 is outside [0, inf]`, the FMU's own message after the option), a
/// failed design step with the autopilot it belongs to.
fn option_error(e: DesignError, option: impl Fn(&str) -> String, what: &str) -> anyhow::Error {
    match e {
        DesignError::Invalid(p) => anyhow!("{}: {p}", option(&p.name)),
        DesignError::Failed(m) => anyhow!("{what}: {m}"),
    }
}
