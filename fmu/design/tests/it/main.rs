//! The tests of `auv-design`, a module per concern, each saying what it checks; [`equations`]
//! checks the plant equations of `npsauv`, the crate every design linearizes. They run in
//! `auv-cosim-core`'s unit-test binary (`cargo test -p auv-cosim-core design_tests`): neither
//! library has a test binary of its own, which keeps the workspace's test executables few.

mod autopilot;
mod basics;
mod equations;
mod linearize;
mod mfc;
mod numerics;
mod riccati;
mod seed000;
mod seed001;
mod seed002;
mod zoh;
