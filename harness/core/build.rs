//! Compiles the C logger shim (see src/logger_shim.c for why it exists).
fn main() {
    println!("cargo:rerun-if-changed=src/logger_shim.c");
    cc::Build::new()
        .file("src/logger_shim.c")
        .warnings(true)
        .compile("auv_logger_shim");
}
