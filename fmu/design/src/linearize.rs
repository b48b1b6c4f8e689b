//! Linearization of the nonlinear plant about straight, level flight (seed 000 eq. 3.7-3.9).
//!
//! Reserved: the lead adds this module (the 12-state `A` and 12×6 `B` built from the exact
//! derivatives the plant crate provides, with input ordering and SI units documented). It is kept
//! here, empty, so the design functions in the sibling modules have a single obvious place to get
//! their linear models from.
