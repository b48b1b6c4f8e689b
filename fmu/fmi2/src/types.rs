//! The C types that cross the ABI, from the shared FMI 2.0 vocabulary ([`fmi2_schema`]),
//! plus the status kinds and instance type as the `c_int`s the entry points receive.

pub use fmi2_schema::c::*;
pub use fmi2_schema::Status;
use fmi2_schema::{StatusKind, Type};
use std::ffi::c_int;

/// `fmi2StatusKind`s the layer answers, as the `c_int` argument of `fmi2Get*Status`.
pub const LAST_SUCCESSFUL_TIME: c_int = StatusKind::LastSuccessfulTime as c_int;
pub const TERMINATED: c_int = StatusKind::Terminated as c_int;

/// `fmi2Type` fmi2CoSimulation, as the `c_int` argument of `fmi2Instantiate`.
pub const CO_SIMULATION: c_int = Type::CoSimulation as c_int;
/// `fmi2Type` fmi2ModelExchange.
pub const MODEL_EXCHANGE: c_int = Type::ModelExchange as c_int;
