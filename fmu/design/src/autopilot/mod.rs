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
//! per design, which every design function calls first. Each input's domain is one constant
//! here ([`SAMPLE_TIME`], [`WEIGHT`], [`POSITIVE`], [`DISCRETE_POLE`], [`NONZERO`], [`FINITE`]),
//! the one the FMU's variable table declares for the parameter that carries it, and a value
//! outside is refused in the layer's words ([`InvalidParameter`]: `parameter R = 0 must be > 0`),
//! so the FMU's error and the command line's error are the same sentence.

pub mod heading;
pub mod lqg;
pub mod pid;

use fmi2_schema::{refusal, Domain};
use nalgebra::Complex;
use std::fmt;

/// Every sample time: at least 1 µs ([`fmi2_schema::SAMPLE_TIME`], the FMUs' domain too).
pub const SAMPLE_TIME: Domain = fmi2_schema::SAMPLE_TIME;
/// A state or process-noise weight (`Q_i`, `W_i`): ≥ 0.
pub const WEIGHT: Domain = Domain::at_least(0.0);
/// A weight that must be positive definite (`R`, `V_i`), or any other strictly positive input.
pub const POSITIVE: Domain = Domain::positive();
/// A real discrete pole (`observer_pole_i`): strictly inside the unit circle.
pub const DISCRETE_POLE: Domain = Domain::inside(-1.0, 1.0);
/// A gain the design divides by (`depth_gain`): not 0.
pub const NONZERO: Domain = Domain::nonzero();
/// Any finite number (model entries, `b_scale`, `pitch_rate_weight`).
pub const FINITE: Domain = Domain::FINITE;

/// A design input outside its domain, named as the FMU parameter that carries it.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    /// The FMU parameter name (`Q_1`, `observer_pole_2`, `sample_time`, ...).
    pub name: String,
    pub value: f64,
    /// Why the value is refused, as the layer says it: "must be > 0", ...
    pub requirement: String,
}

impl fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&refusal(
            "parameter ",
            &self.name,
            self.value,
            &self.requirement,
        ))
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

/// `x`, if it lies in `domain`; else the input `name` as invalid.
pub fn in_domain(name: &str, x: f64, domain: Domain) -> Result<f64, InvalidParameter> {
    match domain.violation(x) {
        None => Ok(x),
        Some(requirement) => Err(InvalidParameter {
            name: name.to_string(),
            value: x,
            requirement,
        }),
    }
}

/// Not strictly inside the unit circle (with a 1e-9 margin), or NaN: the stability test of the
/// discrete designs.
pub fn outside_unit_circle(z: &Complex<f64>) -> bool {
    let r = z.norm();
    r.is_nan() || r >= 1.0 - 1e-9
}

/// Each of `values` checked against `domain` under the name `prefix_<i+1>` (`Q_1`, `Q_2`, ...).
fn each<const N: usize>(
    prefix: &str,
    values: &[f64; N],
    domain: Domain,
) -> Result<(), InvalidParameter> {
    for (i, x) in values.iter().enumerate() {
        in_domain(&format!("{prefix}_{}", i + 1), *x, domain)?;
    }
    Ok(())
}

/// Every entry of the design model's `Ac` and `Bc` finite, named `Ac[i,j]`, `Bc[i]` (1-based,
/// as the FMUs' parameters).
fn finite_model<const R: usize, const C: usize>(
    ac: &[[f64; C]; R],
    bc: &[f64; R],
) -> Result<(), InvalidParameter> {
    for (i, row) in ac.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            in_domain(&format!("Ac[{},{}]", i + 1, j + 1), *x, FINITE)?;
        }
    }
    for (i, x) in bc.iter().enumerate() {
        in_domain(&format!("Bc[{}]", i + 1), *x, FINITE)?;
    }
    Ok(())
}
