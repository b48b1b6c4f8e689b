//! Control design for the AUV co-simulation: the linear-systems mathematics the autopilot FMUs and
//! the harness use to compute their gains from the plant the user actually runs.
//!
//! Everything here is plain functions over plain data (`nalgebra::DMatrix<f64>`), so a design can
//! be reproduced line by line against the seeds' own listings (Matrix-x `DISCRETIZE`,
//! `POLEPLACE`, MATLAB `tf`, `stepinfo`, ...):
//!
//! * [`zoh`](mod@zoh) — zero-order-hold discretization through the block matrix exponential;
//! * [`riccati`] — continuous and discrete algebraic Riccati equations, `lqr` and `dlqr`, robust for
//!   the model-following composite systems of seed 000 (uncontrollable modes at zero, and
//!   unweighted, unobservable integrators such as `x y ψ`);
//! * [`place`](mod@place) — SISO pole placement, observers by duality, the setpoint gain N and the
//!   disturbance-augmented observer of seed 001 ch. IV;
//! * [`tf`] — state space to transfer function and polynomial helpers;
//! * [`ss`] — a small state-space container with series / feedback interconnections;
//! * [`pid`](mod@pid) — the parallel PID with derivative filter of seed 002 and its loops;
//! * [`metrics`] — step responses and rise / settling / overshoot metrics;
//! * [`eig`] — eigenvalues for reporting (closed-loop poles);
//! * [`linearize`](mod@linearize) — the exact (dual-number) linearization of the NPS AUV II plant about
//!   straight, level flight (seed 000 eq. 3.7-3.9), with named states and inputs;
//! * [`autopilot`] — each autopilot's design (LQG depth, heading, PID placement) as the one
//!   function both its FMU and `auv-cosim design` call;
//! * [`linalg`] — Sylvester/Stein solvers and the orthogonal controllability staircase used by
//!   [`riccati`] (which also runs it on the dual pair as an observability staircase);
//! * [`testing`] — the agreement-with-a-printed-figure check of the seed reproductions, shared by
//!   this crate's tests and the autopilot FMUs'.

pub mod autopilot;
pub mod eig;
pub mod linalg;
pub mod linearize;
pub mod metrics;
pub mod mfc;
pub mod pid;
pub mod place;
pub mod riccati;
pub mod ss;
pub mod testing;
pub mod tf;
pub mod zoh;

pub use nalgebra::{Complex, DMatrix, DVector};

pub use eig::{closed_loop_poles, eigenvalues};
pub use linearize::{
    iu, linearize, propeller_rpm, Linearization, LinearizeError, Signal, INPUTS, PITCH_INPUTS,
    PITCH_STATES, STATES,
};
pub use metrics::{dc_gain, dstep, step_metrics, step_response, StepMetrics, SETTLING_BAND};
pub use pid::{depth_cascade, pid, Pid};
pub use place::{
    disturbance_observer, place, place_observer, setpoint_gain, setpoint_gain_continuous,
    DisturbanceObserver, PlaceError,
};
pub use riccati::{care, care_residual, dare, dare_residual, dlqr, lqr, Lqr, RiccatiError};
pub use ss::StateSpace;
pub use tf::{ss2tf, TransferFunction};
pub use zoh::{expm, zoh, ZohCache, ZohError};
