//! A hostile FMI 2.0 importer for the project's packaged FMUs.
//!
//! It loads each `target/fmu/<Id>.fmu` as any importer would (unzip, dlopen,
//! the 34 C symbols) and calls the entry points directly, so what it checks
//! is the binary a user gets, not the Rust API behind it:
//!
//! - [`matrix`]: every function in every state an FMU can reach, against the
//!   FMI 2.0 co-simulation state table;
//! - [`fuzz`]: seeded random call sequences with invalid arguments and
//!   corrupted FMU states;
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
pub mod frame;
pub mod fuzz;
pub mod matrix;
pub mod regress;
pub mod tally;
