//! `auv-cosim`: see `auv_harness::cli` for the commands.
fn main() -> std::process::ExitCode {
    auv_harness::cli::main()
}
