//! `fmi2Status`, `fmi2StatusKind` and `fmi2Type`.

use std::ffi::c_int;
use std::fmt;

/// `fmi2Status`. Ordered by severity, so `s >= Status::Error` reads as in the standard.
///
/// An importer must not receive this type from a foreign function (a broken FMU may return any
/// int, and an out-of-range enum is undefined behaviour): it receives a `c_int` and converts
/// with [`Status::from_raw`].
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// A return value outside `fmi2Status` (from a broken FMU).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InvalidStatus(pub c_int);

impl fmt::Display for InvalidStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid status {}", self.0)
    }
}

impl std::error::Error for InvalidStatus {}

impl Status {
    /// The status a C function returned, or the number if it is not one.
    pub fn from_raw(raw: c_int) -> Result<Self, InvalidStatus> {
        Ok(match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            x => return Err(InvalidStatus(x)),
        })
    }

    /// The name the standard gives the status (`fmi2OK`, ...), for log lines.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

/// The short name (`OK`, `Warning`, ...), as in "fmi2DoStep returned Error".
impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name()["fmi2".len()..])
    }
}

/// `fmi2StatusKind`: what `fmi2Get*Status` is asked about.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus = 0,
    PendingStatus = 1,
    LastSuccessfulTime = 2,
    Terminated = 3,
}

/// `fmi2Type`: what `fmi2Instantiate` is asked to create.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    ModelExchange = 0,
    CoSimulation = 1,
}
