//! How FMI 3.0 reaches a table variable: the get/set family of its type, and the value
//! reference of `time`.
//!
//! The table is the FMI 2.0 layer's ([`fmi2::Variable`]) and so are the value references (a
//! variable's position in it); FMI 3.0 adds the independent variable `time`, which gets the
//! first reference after the table.

use fmi2::variables::Kind;
use fmi2::{Variable, Vr};

/// The FMI 3.0 get/set families (`fmi3GetFloat64`, ...): one per variable type that has one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    Float32,
    Float64,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
}

impl Access {
    /// The family that moves `v`: Reals are Float64, Integers Int32 except those with named
    /// choices, which are Enumerations and move as Int64 (FMI 3.0 §2.4.7.5).
    pub const fn of(v: &Variable) -> Access {
        match v.kind {
            Kind::Real => Access::Float64,
            Kind::Integer if v.choices.is_some() => Access::Int64,
            Kind::Integer => Access::Int32,
            Kind::Boolean => Access::Boolean,
            Kind::String => Access::String,
        }
    }

    /// The element name of a variable moved by this family (`Enumeration` for Int64, the only
    /// Int64 variables the layer declares).
    pub const fn element(self) -> &'static str {
        match self {
            Access::Float32 => "Float32",
            Access::Float64 => "Float64",
            Access::Int8 => "Int8",
            Access::UInt8 => "UInt8",
            Access::Int16 => "Int16",
            Access::UInt16 => "UInt16",
            Access::Int32 => "Int32",
            Access::UInt32 => "UInt32",
            Access::Int64 => "Int64",
            Access::UInt64 => "UInt64",
            Access::Boolean => "Boolean",
            Access::String => "String",
            Access::Binary => "Binary",
        }
    }

    /// Whether this family moves every variable of its [`kind`](Access::kind) and nothing
    /// else (not so for Int32 and Int64, which share Integer and part it by named choices).
    pub const fn is_kind(self) -> bool {
        matches!(self, Access::Float64 | Access::Boolean | Access::String)
    }

    /// The layer's value type of the variables of this family (`None`: the layer has none).
    pub const fn kind(self) -> Option<Kind> {
        match self {
            Access::Float64 => Some(Kind::Real),
            Access::Int32 | Access::Int64 => Some(Kind::Integer),
            Access::Boolean => Some(Kind::Boolean),
            Access::String => Some(Kind::String),
            _ => None,
        }
    }
}

/// The value reference of `time`: the first after the table's.
pub const fn time_vr(table: &[Variable]) -> Vr {
    table.len() as Vr
}

/// Every one of `vrs` is moved by `access` in `table`, in one pass (the test of every get
/// and set): whether `time` is among them, or why the first that is not cannot be.
pub fn scan(table: &[Variable], vrs: &[Vr], access: Access) -> Result<bool, String> {
    let time = time_vr(table);
    let mut has_time = false;
    for &vr in vrs {
        match table.get(vr as usize) {
            Some(v) if Access::of(v) == access => {}
            None if vr == time && access == Access::Float64 => has_time = true,
            _ => return Err(mismatch(table, vr, access).unwrap_or_default()),
        }
    }
    Ok(has_time)
}

/// Why `vr` cannot be moved by `access` in `table` (`None`: it can; `time` only by Float64).
#[cold]
pub fn mismatch(table: &[Variable], vr: Vr, access: Access) -> Option<String> {
    if vr == time_vr(table) {
        return (access != Access::Float64).then(|| {
            format!(
                "value reference {vr} (time) is a Float64, not an {}",
                access.element()
            )
        });
    }
    match table.get(vr as usize) {
        None => Some(format!("unknown value reference {vr}")),
        Some(v) if Access::of(v) == access => None,
        Some(v) => {
            let element = match Access::of(v) {
                Access::Int64 => "Enumeration",
                a => a.element(),
            };
            Some(format!(
                "value reference {vr} ({}) is a{} {element}, not a{} {}",
                v.name,
                article(element),
                article(access.element()),
                access.element()
            ))
        }
    }
}

/// "n" before a vowel.
fn article(word: &str) -> &'static str {
    if word.starts_with(['A', 'E', 'I', 'O', 'U']) {
        "n"
    } else {
        ""
    }
}
