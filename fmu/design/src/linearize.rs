//! Linearization of the nonlinear plant about straight, level flight (seed 000 eq. 3.7-3.9).
//!
//! # The operating point
//!
//! Straight, level flight at surge speed `U` \[m/s\]: `ν = (U, 0, 0, 0, 0, 0)`, `η = 0`, all control
//! surfaces at zero, neutral buoyancy, still water, and the propeller at the speed for which thrust
//! equals drag. In the MSS propulsion model (`npsauv`, "η = 0.012 n / u") that is advance ratio
//! η = 1, i.e. `u = 0.012 · n · 2π/60`, so
//! `n₀ = U / (0.012 · 2π/60)` rpm ([`propeller_rpm`]; 1456.3 rpm at 1.83 m/s = 6 ft/s, the seed 000
//! baseline). At that point every velocity derivative vanishes up to MSS's `1e-10` guard on `u`
//! (`|u̇| ≈ 3e-12 m/s²` at 1.83 m/s; [`Linearization::drift`] holds the values) and of the
//! kinematics only `ẋ = U` is non-zero: the nominal path is `x = U t` (seed 000 eq. 3.10), so the
//! linear model is that of the deviations from it.
//!
//! # States and inputs
//!
//! States, in this order and SI units (seed 000 eq. 3.7, `npsauv::ix` order): `u v w` \[m/s\],
//! `p q r` \[rad/s\], `x y z` \[m, NED\], `φ θ ψ` \[rad\]. Inputs ([`INPUTS`]): `δr δs δbp δbs` \[rad\]
//! (rudder, stern plane, port and starboard bow plane: the plant's actuator *positions*, its states
//! 12..15), `n` \[rpm\] (its state 16) and `δB` \[N\] (added buoyancy,
//! `npsauv::Inputs::buoyancy_change`, positive lighter) — seed 000's six controls (eq. 2.7). The
//! plant's actuator lags are not part of this model: `B = ∂ẋ/∂(actuator positions)`.
//!
//! # Exact derivatives
//!
//! `A = ∂f/∂x` and `B = ∂f/∂u` are evaluated by forward-mode dual numbers (`npsauv::Dual`)
//! through `npsauv::Plant::derivatives`, one evaluation per column, so they are exact to
//! round-off. One point needs care: at straight flight the crossflow speed `√(v_l² + w_l²)` of
//! every hull strip is the square root of zero with zero derivative. `npsauv::Dual::sqrt` keeps a
//! zero tangent zero there (instead of the chain rule's `0/0`); this is exact, because the
//! crossflow speed only ever multiplies (or divides) terms that are quadratic in the strip
//! velocities, whose value and derivative both vanish there: the crossflow contributes exactly
//! nothing to `A` at straight flight, whatever finite derivative the square root is given.

use std::f64::consts::PI;

use nalgebra::DMatrix;
use npsauv::{ix, Dual, Inputs, Plant, N_STATES};

use crate::ss::StateSpace;

/// A named signal with its SI unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Signal {
    pub name: &'static str,
    pub unit: &'static str,
}

const fn s(name: &'static str, unit: &'static str) -> Signal {
    Signal { name, unit }
}

/// The 12 states of seed 000 eq. 3.7, in `npsauv::ix` order.
pub const STATES: [Signal; 12] = [
    s("u", "m/s"),
    s("v", "m/s"),
    s("w", "m/s"),
    s("p", "rad/s"),
    s("q", "rad/s"),
    s("r", "rad/s"),
    s("x", "m"),
    s("y", "m"),
    s("z", "m"),
    s("phi", "rad"),
    s("theta", "rad"),
    s("psi", "rad"),
];

/// The 6 inputs of seed 000 eq. 2.7: the actuator positions, then the buoyancy change.
pub const INPUTS: [Signal; 6] = [
    s("delta_r", "rad"),
    s("delta_s", "rad"),
    s("delta_bp", "rad"),
    s("delta_bs", "rad"),
    s("n", "rpm"),
    s("delta_B", "N"),
];

/// Index of each input in [`INPUTS`] (the states use `npsauv::ix`).
pub mod iu {
    pub const DELTA_R: usize = 0;
    pub const DELTA_S: usize = 1;
    pub const DELTA_BP: usize = 2;
    pub const DELTA_BS: usize = 3;
    pub const N: usize = 4;
    pub const DELTA_B: usize = 5;
}

/// The heave/pitch plane of seed 000 ch. VI: states `w q z θ`.
pub const PITCH_STATES: [usize; 4] = [ix::W, ix::Q, ix::Z, ix::THETA];
/// The heave/pitch plane's controls: `δs δbp δbs`.
pub const PITCH_INPUTS: [usize; 3] = [iu::DELTA_S, iu::DELTA_BP, iu::DELTA_BS];

/// Propeller speed \[rpm\] of steady straight flight at `speed` \[m/s\] (η = 1 in the MSS propulsion
/// model: `u = 0.012 · n · 2π/60`).
pub fn propeller_rpm(speed: f64) -> f64 {
    speed / (0.012 * 2.0 * PI / 60.0)
}

/// A linear model `ẋ = A x + B u` of deviations from an operating point, with named signals.
#[derive(Debug, Clone, PartialEq)]
pub struct Linearization {
    /// Surge speed of the operating point \[m/s\].
    pub speed: f64,
    /// Propeller speed of the operating point \[rpm\].
    pub rpm: f64,
    pub states: Vec<Signal>,
    pub inputs: Vec<Signal>,
    /// `∂f/∂x`, states × states.
    pub a: DMatrix<f64>,
    /// `∂f/∂u`, states × inputs.
    pub b: DMatrix<f64>,
    /// `f` at the operating point: zero up to round-off except `ẋ = U`.
    pub drift: Vec<f64>,
}

/// Why a linearization could not be made.
#[derive(Debug, Clone, PartialEq)]
pub enum LinearizeError {
    /// The speed is not positive and finite.
    Speed(f64),
    /// The propeller speed of the operating point is at or beyond the plant's rpm limit, where
    /// the thrust is saturated (no derivative with respect to `n`).
    RpmLimit { rpm: f64, limit: f64 },
}

impl std::fmt::Display for LinearizeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LinearizeError::Speed(u) => write!(f, "speed {u} m/s must be positive and finite"),
            LinearizeError::RpmLimit { rpm, limit } => write!(
                f,
                "straight flight needs {rpm:.1} rpm, at or beyond the propeller limit of {limit} rpm"
            ),
        }
    }
}

impl std::error::Error for LinearizeError {}

/// Seed 000 eq. 3.7-3.9: the 12-state `A` and 12×6 `B` of `plant` about straight, level flight at
/// `speed` \[m/s\]. States [`STATES`], inputs [`INPUTS`] (see the module documentation for the
/// operating point, ordering and units).
pub fn linearize(plant: &Plant, speed: f64) -> Result<Linearization, LinearizeError> {
    if !(speed > 0.0 && speed.is_finite()) {
        return Err(LinearizeError::Speed(speed));
    }
    let rpm = propeller_rpm(speed);
    let limit = plant.actuators.limits[4];
    if rpm >= limit {
        return Err(LinearizeError::RpmLimit { rpm, limit });
    }
    let mut x0 = [0.0; N_STATES];
    x0[ix::U] = speed;
    x0[ix::N] = rpm;
    // Column k: seed state k (k < 17: the 12 states and the 5 actuator positions) or δB (k = 17).
    let column = |k: usize| {
        let mut x = x0.map(|v| Dual::new(v, 0.0));
        let mut db = Dual::new(0.0, 0.0);
        if k < N_STATES {
            x[k].d = 1.0;
        } else {
            db.d = 1.0;
        }
        // The commands hold the actuators where they are (they only enter the actuator rows).
        let command = std::array::from_fn(|i| Dual::new(x0[ix::DELTA_R + i], 0.0));
        let mut inputs = Inputs::commands(command);
        inputs.buoyancy_change = db;
        plant.derivatives(&x, &inputs)
    };
    let (n, m) = (STATES.len(), INPUTS.len());
    let mut a = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, m);
    let mut drift = vec![0.0; n];
    for k in 0..n + m {
        let f = column(if k < n { k } else { ix::DELTA_R + k - n });
        for i in 0..n {
            if k < n {
                a[(i, k)] = f[i].d;
            } else {
                b[(i, k - n)] = f[i].d;
            }
            drift[i] = f[i].v;
        }
    }
    Ok(Linearization {
        speed,
        rpm,
        states: STATES.to_vec(),
        inputs: INPUTS.to_vec(),
        a,
        b,
        drift,
    })
}

impl Linearization {
    /// The subsystem of the listed states and inputs (indices into `self.states`, `self.inputs`),
    /// in the order given.
    pub fn select(&self, states: &[usize], inputs: &[usize]) -> Linearization {
        Linearization {
            speed: self.speed,
            rpm: self.rpm,
            states: states.iter().map(|&i| self.states[i]).collect(),
            inputs: inputs.iter().map(|&j| self.inputs[j]).collect(),
            a: self.a.select_rows(states).select_columns(states),
            b: self.b.select_rows(states).select_columns(inputs),
            drift: states.iter().map(|&i| self.drift[i]).collect(),
        }
    }

    /// The heave/pitch plane of seed 000 ch. VI: states `w q z θ`, inputs `δs δbp δbs` — the
    /// reference model `(A_m, B_m)` of the 19-state model-following design. It is a block of the
    /// full model, not a decoupled subsystem: the products of inertia couple every velocity row
    /// to the lateral states through `M⁻¹` (weakly).
    pub fn pitch_plane(&self) -> Linearization {
        self.select(&PITCH_STATES, &PITCH_INPUTS)
    }

    /// As a [`StateSpace`] whose outputs are the states (`C = I`, `D = 0`).
    pub fn state_space(&self) -> StateSpace {
        let (n, m) = (self.a.nrows(), self.b.ncols());
        StateSpace::new(
            self.a.clone(),
            self.b.clone(),
            DMatrix::identity(n, n),
            DMatrix::zeros(n, m),
        )
    }
}
