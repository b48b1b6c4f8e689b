//! The FMI 3.0 `modelDescription.xml` as one serde document type.
//!
//! The FMI 3.0 export layer writes its FMUs' files from it and the importer reads any tool's
//! files into it, as `fmi2-schema` does for FMI 2.0 (whose XML reader and writer, and the
//! elements FMI 3.0 did not change, this crate uses).
//!
//! - [`ModelDescription`]: the root, with [`ModelExchange`], [`CoSimulation`] and
//!   [`ScheduledExecution`] and their capability flags.
//! - [`Variable`]: one of the fifteen variable elements (`Float32` … `UInt64`, `Boolean`,
//!   `String`, `Binary`, `Enumeration`, `Clock`), each with its typed attributes, its
//!   `<Dimension>`s (arrays) and its `<Alias>`es.
//! - [`TypeDefinition`], [`ModelStructure`] (by value reference).
//!
//! `<Annotations>` are read past wherever the XSD allows them.

mod description;
mod variable;

pub use description::{
    CoSimulation, ModelDescription, ModelExchange, ModelStructure, ModelVariables,
    ScheduledExecution, Unknown,
};
pub use fmi2_schema::description::{
    BaseUnit, Category, DefaultExperiment, DisplayUnit, Item, LogCategories, Unit, UnitDefinitions,
};
pub use fmi2_schema::xml::XmlError;
pub use fmi2_schema::{Initial, UnknownValue, Variability};
pub use variable::{
    Alias, Binary, BinaryType, Boolean, Causality, Clock, ClockType, Dimension, Enumeration,
    EnumerationType, Float, FloatType, Int, IntType, IntervalVariability, Start, StartValue,
    StringVariable, TypeBase, TypeDefinition, TypeDefinitions, Variable, VariableType,
};
