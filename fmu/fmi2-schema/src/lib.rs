//! The FMI 2.0 vocabulary and document type, written once.
//!
//! Both sides of the C ABI speak it: the export layer (`fmi2`), which turns a model into an
//! FMU and writes its `modelDescription.xml`, and the importer in the harness, which loads FMUs
//! it has never seen and reads theirs. Like rust-fmi's `fmi-schema`, this crate holds only
//! definitions (no `export_fmu!`, no C symbols), so the harness can depend on it without
//! linking an FMU's entry points into itself.
//!
//! - [`c`]: the C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h` and the callbacks.
//! - [`Status`], [`StatusKind`], [`Type`]: the enums the functions pass.
//! - [`Causality`], [`Variability`], [`Initial`], [`VariableType`], [`ValueType`]: the
//!   attributes of a `<ScalarVariable>`, with their XML spelling.
//! - [`CoSimulation`], [`ModelExchange`]: the interface-type elements and their flags.
//! - [`ModelDescription`]: the whole `modelDescription.xml` as a serde type
//!   ([`description`]), read and written through [`xml`], which `fmi3-schema` shares.
//! - [`Domain`], [`Rule`], [`refusal`]: the values a variable (or a design input) may take,
//!   and the one wording of a refused value; [`SAMPLE_TIME`], the domain of every sample time.

pub mod c;
pub mod description;
mod domain;
mod interface;
mod status;
mod variable;
pub mod xml;

pub use description::ModelDescription;
pub use domain::{refusal, Domain, Rule, MIN_SAMPLE_TIME, SAMPLE_TIME};
pub use interface::{CoSimulation, FlagText, ModelExchange};
pub use status::{InvalidStatus, Status, StatusKind, Type};
pub use variable::{Causality, Initial, UnknownValue, ValueType, Variability, VariableType};
