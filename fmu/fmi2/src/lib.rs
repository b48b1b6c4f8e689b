//! A generic FMI 2.0 co-simulation export layer.
//!
//! Split as in the Modelica Reference-FMUs: this crate knows the C ABI, the
//! state machine, value references, logging and FMU state bytes; a model
//! knows only its variable table and equations. A model crate implements
//! [`Model`] and calls [`export_fmu!`] once in its `cdylib`.
//!
//! - [`variables`]: the declarative variable table and the value store.
//! - [`description`]: `modelDescription.xml` and the GUID, from the table.
//! - [`instance`]: the state machine around one model instance.
//! - [`abi`]: the 34 C entry points as generic functions.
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
