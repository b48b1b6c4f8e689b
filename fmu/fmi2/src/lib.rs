//! A generic FMI 2.0 export layer (co-simulation, and Model Exchange for models that have
//! it), and the core the FMI 3.0 layer (`fmi3`) shares.
//!
//! Split as in the Modelica Reference-FMUs: this crate knows the C ABI, the
//! state machine, value references, logging and FMU state bytes; a model
//! knows only its variable table and equations. A model crate implements
//! [`Model`] and calls [`export_fmu!`] once in its `cdylib` (and `fmi3::export_fmu!`
//! beside it, which drives the same [`instance::Instance`]).
//!
//! - [`variables`]: the declarative variable table and the value store.
//! - [`description`]: `modelDescription.xml` and the GUID, from the table.
//! - [`instance`]: the state machine around one model instance.
//! - [`abi`]: the 44 C entry points as generic functions (the bodies FMI 3.0 shares are
//!   named per version).
//! - [`logger`], [`snapshot`]: logging; FMU state serialization.
//! - [`pool`]: the FMU states an instance handed out (and frees with it).
//! - [`sampling`]: the clock of a sampled-data controller inside co-simulation steps.
//! - [`cache`]: what a model derives from its parameters, kept until one changes.
//! - [`testing`]: checks each model crate runs in its own tests.
//!
//! There is no global state: every instance owns all of its data, so any
//! number of instances may run on any number of threads.

pub mod abi;
pub mod cache;
pub mod description;
pub mod instance;
pub mod logger;
pub mod model;
pub mod observer;
pub mod pool;
pub mod sampling;
pub mod snapshot;
pub mod testing;
pub mod types;
pub mod variables;

pub use description::{model_description, Experiment, ModelInfo};
pub use logger::Logger;
pub use model::{Model, Step};
pub use snapshot::{Reader, Writer};
pub use variables::{vr, Choice, Choices, Domain, Rule, Store, Variable, Vr};

/// The tests in `tests/it` run in this crate's unit-test build (`autotests = false`), so the
/// crate has one test binary although the unit tests read private state; in them, `fmi2::`
/// names this crate.
#[cfg(test)]
extern crate self as fmi2;
#[cfg(test)]
#[path = "../tests/it/main.rs"]
mod it;
