//! The parallel PID with a first-order derivative filter of seed 002 (MATLAB/Simulink "PID
//! Controller" block, parallel form):
//!
//! ```text
//! C(s) = Kp + Ki/s + Kd · N s/(s + N)
//! ```
//!
//! realized with two states — the integrator `x_i' = e` and the filter `x_f' = −N x_f + e` —
//! using `N s/(s+N) = N − N²/(s+N)`:
//! `u = Ki x_i − Kd N² x_f + (Kp + Kd N) e`.
//! The pitch loop and the depth cascade of seed 002 sec. 4.3–4.5 are built from it.

use crate::ss::StateSpace;

/// Parallel PID gains with derivative filter coefficient `n` (rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pid {
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain.
    pub ki: f64,
    /// Derivative gain.
    pub kd: f64,
    /// Derivative filter coefficient `N` (the filter pole is at `−N`).
    pub n: f64,
}

/// Shorthand constructor.
pub fn pid(kp: f64, ki: f64, kd: f64, n: f64) -> Pid {
    Pid { kp, ki, kd, n }
}

impl Pid {
    /// The controller as a state-space block from error `e` to command `u`
    /// (states `[x_i, x_f]`).
    pub fn state_space(&self) -> StateSpace {
        use nalgebra::DMatrix;
        let n = self.n;
        StateSpace::new(
            DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, -n]),
            DMatrix::from_row_slice(2, 1, &[1.0, 1.0]),
            DMatrix::from_row_slice(1, 2, &[self.ki, -self.kd * n * n]),
            DMatrix::from_element(1, 1, self.kp + self.kd * n),
        )
    }

    /// Unity-feedback loop of this PID around output `output` of `plant` (single input):
    /// reference → all plant outputs.
    pub fn close_loop(&self, plant: &StateSpace, output: usize) -> Option<StateSpace> {
        StateSpace::feedback(&self.state_space(), plant, output)
    }
}

/// The seed 002 depth cascade (Fig. 20): the inner PID loop on pitch (`pitch_output` of
/// `plant`), and an outer proportional depth loop `θ_ref = Kpd (z_ref − z)` on `depth_output`.
/// Returns the system from `z_ref` to all plant outputs.
pub fn depth_cascade(
    inner: &Pid,
    kpd: f64,
    plant: &StateSpace,
    pitch_output: usize,
    depth_output: usize,
) -> Option<StateSpace> {
    let inner_loop = inner.close_loop(plant, pitch_output)?;
    StateSpace::feedback(&StateSpace::gain(kpd), &inner_loop, depth_output)
}
