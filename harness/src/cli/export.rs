//! `auv-cosim export SCENARIO [--ssp FILE.ssp] [--osp DIR]`: the options; the writers are
//! [`crate::ssp`].

use crate::scenario::Scenario;
use crate::ssp::{export, osp};
use anyhow::{bail, Result};
use std::path::PathBuf;

/// `auv-cosim export SCENARIO [--ssp FILE.ssp] [--osp DIR]`.
#[derive(clap::Args)]
pub struct ExportArgs {
    /// Scenario TOML to export.
    pub scenario: PathBuf,
    /// Write an SSP 1.0 archive (SystemStructure.ssd and the FMUs under resources/).
    #[arg(long)]
    pub ssp: Option<PathBuf>,
    /// Write an OSP-IS folder: OspSystemStructure.xml, the FMUs, <name>.scenario.json.
    #[arg(long)]
    pub osp: Option<PathBuf>,
}

/// Run the `export` subcommand.
pub fn export(a: ExportArgs) -> Result<()> {
    if a.ssp.is_none() && a.osp.is_none() {
        bail!("export: give --ssp FILE.ssp and/or --osp DIR");
    }
    let sc = Scenario::load(&a.scenario)?;
    let sys = export::System::new(&sc, &crate::package::ensure_project_fmu)?;
    if let Some(p) = &a.ssp {
        export::write_ssp(&sys, p)?;
        println!("{}", p.display());
    }
    if let Some(d) = &a.osp {
        osp::write_osp(&sys, d)?;
        println!("{}", d.join("OspSystemStructure.xml").display());
    }
    Ok(())
}
