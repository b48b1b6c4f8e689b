//! `auv-fmu-host`: one FMU instance in a process of its own, driven by the master over pipes
//! (see `auv_cosim_core::importer::isolated`). Part of the core so that it links no CLI and
//! no Rerun SDK: it is small, and the Python wheel ships it beside the FMUs.

fn main() -> std::process::ExitCode {
    auv_cosim_core::importer::isolated::host::main()
}
