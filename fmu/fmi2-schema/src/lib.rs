//! The FMI 2.0 vocabulary, written once.
//!
//! Both sides of the C ABI speak it: the export layer (`fmi2`), which turns a model into an
//! FMU, and the importer in the harness, which loads FMUs it has never seen. Like rust-fmi's
//! `fmi-schema`, this crate holds only definitions (no `export_fmu!`, no C symbols), so the
//! harness can depend on it without linking an FMU's entry points into itself.
//!
//! - [`c`]: the C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h` and the callbacks.
//! - [`Status`], [`StatusKind`], [`Type`]: the enums the functions pass.
//! - [`Causality`], [`Variability`], [`Initial`], [`VariableType`], [`ValueType`]: the
//!   attributes of a `<ScalarVariable>`, with their XML spelling.
//! - [`CoSimulation`]: the `<CoSimulation>` element and its capability flags.
//! - [`Domain`], [`Rule`], [`refusal`]: the values a variable (or a design input) may take,
//!   and the one wording of a refused value; [`SAMPLE_TIME`], the domain of every sample time.

pub mod c;
mod co_simulation;
mod domain;
mod status;
mod variable;

pub use co_simulation::{BadAttribute, CoSimulation};
pub use domain::{refusal, Domain, Rule, MIN_SAMPLE_TIME, SAMPLE_TIME};
pub use status::{InvalidStatus, Status, StatusKind, Type};
pub use variable::{Causality, Initial, UnknownValue, ValueType, Variability, VariableType};
