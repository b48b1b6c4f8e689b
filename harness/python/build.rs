//! `auv_cosim/fmu` links to the workspace's `target/fmu`, the archives `auv-cosim package`
//! writes, so that maturin packs them into the wheel; maturin refuses a link that leads
//! nowhere, so the directory is made here when it is missing (a fresh clone's
//! `pip install ./harness/python`, before anything was packaged: a wheel without FMUs).

fn main() {
    let manifest = std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let fmu = std::path::Path::new(&manifest).join("../../target/fmu");
    if let Err(e) = std::fs::create_dir_all(&fmu) {
        panic!("cannot make {}: {e}", fmu.display());
    }
    println!("cargo:rerun-if-changed={}", fmu.display());
}
