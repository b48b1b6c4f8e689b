//! Nonlinear 6-DOF equations of motion of the NPS AUV II (Healey & Lienard
//! 1993), written once over a generic scalar so that the FMU integrates them
//! in `f64` and the control design differentiates them exactly.
//!
//! - [`vehicle`]: the vehicle's data (coefficients, mass, inertia).
//! - [`dynamics`]: the right-hand side ẋ = f(x, u).
//! - [`scalar`]: the scalar trait and the dual numbers.

pub mod dynamics;
pub mod scalar;
pub mod vehicle;

pub use dynamics::{ix, Actuators, Inputs, Plant, N_STATES};
pub use scalar::{Dual, Real};
pub use vehicle::{Crossflow, Hydro, RigidBodySigns, Vehicle, NPS_AUV_II};
