//! A hostile FMI 2.0 and FMI 3.0 importer for the project's packaged FMUs.
//!
//! It loads each `target/fmu/<Id>.fmu` and `target/fmu/fmi3/<Id>.fmu` as any importer
//! would (unzip, dlopen, every `fmi2*` or `fmi3*` symbol) and calls the entry points
//! directly, so what it checks is the binary a user gets, not the Rust API behind it:
//!
//! - [`matrix`], [`matrix3`]: every function in every state an FMU can reach, against the
//!   co-simulation state table ([`fmi3`]: the FMI 3.0 entry points);
//! - [`fuzz`], [`fuzz3`]: seeded random call sequences with invalid arguments and
//!   corrupted FMU states; [`me`]: the same on Model Exchange instances, with the Model
//!   Exchange calls and their state table;
//! - [`regress`]: the regression cases, by name.
//!
//! Each case runs in a forked child ([`child`]) under a timeout, so a crash
//! or a hang of the FMU is caught and counted, never taken down with the
//! suite. The runner is single-threaded (the `auv-hostile` binary), which
//! makes `fork` safe; the integration tests run that binary.

pub mod child;
pub mod description;
pub mod driver;
pub mod fmi;
pub mod fmi3;
pub mod frame;
pub mod fuzz;
pub mod fuzz3;
pub mod matrix;
pub mod matrix3;
pub mod me;
pub mod regress;
pub mod tally;
