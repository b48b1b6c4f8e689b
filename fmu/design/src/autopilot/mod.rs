//! Each autopilot's design, in one function, for both of its callers: the FMU computes its gains
//! with it at initialization and `auv-cosim design` prints them, so one change moves both.
//!
//! * [`lqg`] — `LqgAutopilot`: seed 001's discrete depth LQR, setpoint gain and
//!   (disturbance-augmented) observer by pole placement;
//! * [`heading`] — `HeadingAutopilot`: seed 001 ch. V's sway/yaw LQR and steady-state Kalman
//!   predictor;
//! * [`pid`] — `PidAutopilot`: pole placement of seed 002's PID structure on a plant's
//!   linearization (the FMU takes the gains as parameters; `auv-cosim design pid` computes them).
//!
//! Inputs are typed (a model and a spec per autopilot) and checked by one `validate` function
//! per design, which every design function calls first. Its errors name the input by the FMU
//! parameter that carries it ([`InvalidParameter`]), so the FMU's initialization error and the
//! command line's error are the same sentence.

pub mod heading;
pub mod lqg;
pub mod pid;

use nalgebra::Complex;
use std::fmt;

/// A design input outside its domain, named as the FMU parameter that carries it.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    /// The FMU parameter name (`Q_1`, `observer_pole_2`, `sample_time`, ...).
    pub name: String,
    pub value: f64,
    /// What it must be: "must be positive", ...
    pub requirement: &'static str,
}

impl fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter {} = {} {}",
            self.name, self.value, self.requirement
        )
    }
}

impl std::error::Error for InvalidParameter {}

/// Why a design failed: a bad input, or a design step that found no answer (the message names
/// the parameters involved).
#[derive(Debug, Clone, PartialEq)]
pub enum DesignError {
    Invalid(InvalidParameter),
    Failed(String),
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DesignError::Invalid(p) => p.fmt(f),
            DesignError::Failed(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for DesignError {}

impl From<InvalidParameter> for DesignError {
    fn from(p: InvalidParameter) -> Self {
        DesignError::Invalid(p)
    }
}

impl From<String> for DesignError {
    fn from(m: String) -> Self {
        DesignError::Failed(m)
    }
}

impl From<&str> for DesignError {
    fn from(m: &str) -> Self {
        DesignError::Failed(m.to_string())
    }
}

fn invalid(name: &str, value: f64, requirement: &'static str) -> InvalidParameter {
    InvalidParameter {
        name: name.to_string(),
        value,
        requirement,
    }
}

/// `x`, if finite.
pub fn finite(name: &str, x: f64) -> Result<f64, InvalidParameter> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(invalid(name, x, "must be finite"))
    }
}

/// `x`, if finite and > 0.
pub fn positive(name: &str, x: f64) -> Result<f64, InvalidParameter> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(invalid(name, x, "must be positive"))
    }
}

/// `x`, if finite and ≥ 0.
pub fn non_negative(name: &str, x: f64) -> Result<f64, InvalidParameter> {
    if finite(name, x)? < 0.0 {
        Err(invalid(name, x, "must not be negative"))
    } else {
        Ok(x)
    }
}

/// `x`, if finite and not 0.
pub fn nonzero(name: &str, x: f64) -> Result<f64, InvalidParameter> {
    if finite(name, x)? == 0.0 {
        Err(invalid(name, x, "must not be 0"))
    } else {
        Ok(x)
    }
}

/// `p`, a real discrete pole strictly inside the unit circle.
pub fn inside_unit_circle(name: &str, p: f64) -> Result<f64, InvalidParameter> {
    if finite(name, p)?.abs() >= 1.0 {
        Err(invalid(name, p, "is not inside the unit circle (|p| < 1)"))
    } else {
        Ok(p)
    }
}

/// Not strictly inside the unit circle (with a 1e-9 margin), or NaN: the stability test of the
/// discrete designs.
pub fn outside_unit_circle(z: &Complex<f64>) -> bool {
    let r = z.norm();
    r.is_nan() || r >= 1.0 - 1e-9
}

/// Each of `values` checked by `check` under the name `prefix_<i+1>` (`Q_1`, `Q_2`, ...).
fn each<const N: usize>(
    prefix: &str,
    values: &[f64; N],
    check: fn(&str, f64) -> Result<f64, InvalidParameter>,
) -> Result<(), InvalidParameter> {
    for (i, x) in values.iter().enumerate() {
        check(&format!("{prefix}_{}", i + 1), *x)?;
    }
    Ok(())
}

/// Every entry of the matrix `name` finite, named `name[i,j]` (1-based, as the FMUs' variables).
fn finite_matrix<const R: usize, const C: usize>(
    name: &str,
    m: &[[f64; C]; R],
) -> Result<(), InvalidParameter> {
    for (i, row) in m.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            finite(&format!("{name}[{},{}]", i + 1, j + 1), *x)?;
        }
    }
    Ok(())
}

/// Every entry of the vector `name` finite, named `name[i]`.
fn finite_vector<const N: usize>(name: &str, v: &[f64; N]) -> Result<(), InvalidParameter> {
    for (i, x) in v.iter().enumerate() {
        finite(&format!("{name}[{}]", i + 1), *x)?;
    }
    Ok(())
}
