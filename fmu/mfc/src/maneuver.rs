//! The bag of stored reflexive maneuvers (seed 000 Appendix B, DYNAMIC section) that drives
//! the reference model.
//!
//! A maneuver is a row of [`BAG`]: its `maneuver` number, a name and the logic that turns the
//! reference model's state into the model commands `u_m = (δs, δbp, δbs)` at every
//! communication point. Adding a maneuver is adding a row (and, for new logic, a [`Logic`]
//! variant).
//!
//! The depth change logic (seed 000 DYNAMIC; dive and rise are its two directions):
//! 1. *Deflect*: stern and bow planes at `dive_plane_angle`, each with the sign that pitches the
//!    model nose down (dive) or up (rise) — the signs come from the model's `B_m`, so they are
//!    right whatever the plane conventions.
//! 2. *Hold*: when `|θ_m|` exceeds `pitch_limit`, the planes are set to the trim that holds that
//!    pitch (bow planes zero, stern plane and heave velocity from `ẇ_m = q̇_m = 0` at `q_m = 0`;
//!    the seed used a fixed 2.05° stern plane, the trim of its own vehicle).
//! 3. *Pull out*: when the *predicted* depth change reaches the ordered one, all planes are
//!    reversed at `pullout_angle`. The prediction simulates the linear model from its current
//!    state through the pull-out (until the pitch is back within `pitch_tolerance` of level) and
//!    adds the exact settling depth after the planes are zeroed (`−c A_r⁻¹ x_r`, the integral of
//!    `ż_m` for the stable `w q θ` subsystem). It is checked in phases 1 and 2 (the seed checked
//!    it only while holding; a vehicle whose model never reaches the pitch limit must still pull
//!    out).
//! 4. *Level*: when the pitch is back within `pitch_tolerance` of level, the planes are zeroed
//!    and stay zero; the model settles at the ordered depth.

use nalgebra::{Matrix2, Matrix3, RowVector3, Vector2, Vector3};

/// What a maneuver does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Logic {
    /// Change depth by `depth_change` in `direction` (+1 down, −1 up).
    DepthChange { direction: i8 },
}

/// One stored maneuver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Entry {
    /// Value of the `maneuver` input that selects it.
    pub id: i32,
    pub name: &'static str,
    pub logic: Logic,
}

/// The bag.
pub const BAG: &[Entry] = &[
    Entry {
        id: 1,
        name: "dive",
        logic: Logic::DepthChange { direction: 1 },
    },
    Entry {
        id: 2,
        name: "rise",
        logic: Logic::DepthChange { direction: -1 },
    },
];

/// The entry selected by `id`.
pub fn lookup(id: i32) -> Option<&'static Entry> {
    BAG.iter().find(|e| e.id == id)
}

/// The maneuver logic's settings (SI; angles in rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub plane_limit: f64,
    pub dive_plane_angle: f64,
    pub pitch_limit: f64,
    pub pullout_angle: f64,
    pub pitch_tolerance: f64,
}

/// Phase of a running maneuver (the `maneuver_phase` output).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Idle = 0,
    Deflect = 1,
    Hold = 2,
    PullOut = 3,
    Level = 4,
}

impl Phase {
    pub fn from_i32(k: i32) -> Option<Phase> {
        [
            Phase::Idle,
            Phase::Deflect,
            Phase::Hold,
            Phase::PullOut,
            Phase::Level,
        ]
        .into_iter()
        .find(|p| *p as i32 == k)
    }
}

/// The linear reference model (`w q z θ`, inputs `δs δbp δbs`) as the logic needs it.
#[derive(Debug, Clone)]
pub struct ModelData {
    pub a: [[f64; 4]; 4],
    pub b: [[f64; 3]; 4],
    /// ZOH of the model at the predictor step.
    pub ad: [[f64; 4]; 4],
    pub bd: [[f64; 3]; 4],
    /// Predictor step \[s\].
    pub dt: f64,
    /// `c A_r⁻¹` of [`ModelData::settling_depth`] (none when `A_r` is singular), computed once:
    /// the prediction runs at every communication point of a maneuver.
    settling: Option<RowVector3<f64>>,
}

pub const W: usize = 0;
pub const Q: usize = 1;
pub const Z: usize = 2;
pub const TH: usize = 3;

/// `Bd u`, row by row, as a step `Ad x + Bd u` sums it.
fn input_term(bd: &[[f64; 3]; 4], u: &[f64; 3]) -> [f64; 4] {
    std::array::from_fn(|i| (0..3).map(|j| bd[i][j] * u[j]).sum::<f64>())
}

/// `Ad x + bu`, with `bu` the [`input_term`] of a held command.
fn step_held(ad: &[[f64; 4]; 4], bu: &[f64; 4], x: &[f64; 4]) -> [f64; 4] {
    std::array::from_fn(|i| (0..4).map(|j| ad[i][j] * x[j]).sum::<f64>() + bu[i])
}

impl ModelData {
    pub fn new(
        a: [[f64; 4]; 4],
        b: [[f64; 3]; 4],
        ad: [[f64; 4]; 4],
        bd: [[f64; 3]; 4],
        dt: f64,
    ) -> Self {
        let r = [W, Q, TH];
        let ar = Matrix3::from_fn(|i, j| a[r[i]][r[j]]);
        let c = Vector3::from_fn(|j, _| a[Z][r[j]]);
        let settling = ar.try_inverse().map(|inv| c.transpose() * inv);
        ModelData {
            a,
            b,
            ad,
            bd,
            dt,
            settling,
        }
    }

    /// Plane deflections that pitch the model nose down (`direction` +1) or up (−1) at `angle`.
    pub fn pitching(&self, direction: f64, angle: f64) -> [f64; 3] {
        std::array::from_fn(|j| -direction * self.b[Q][j].signum() * angle)
    }

    /// Depth the model still travels after the planes are zeroed at state `x`:
    /// `−c A_r⁻¹ x_r` over the `w q θ` subsystem.
    pub fn settling_depth(&self, x: &[f64; 4]) -> Option<f64> {
        let xr = Vector3::new(x[W], x[Q], x[TH]);
        Some(-(self.settling? * xr)[0])
    }

    /// The stern-plane trim holding pitch `theta` (bow planes zero): `[δs, δbp, δbs]`.
    pub fn hold(&self, theta: f64) -> [f64; 3] {
        let m = Matrix2::new(self.a[W][W], self.b[W][0], self.a[Q][W], self.b[Q][0]);
        let rhs = Vector2::new(-self.a[W][TH] * theta, -self.a[Q][TH] * theta);
        match m.lu().solve(&rhs) {
            Some(s) if s[1].is_finite() => [s[1], 0.0, 0.0],
            _ => [0.0; 3],
        }
    }

    /// Depth at which the model ends if it pulls out now from `x`.
    pub fn predicted_final_depth(&self, x: &[f64; 4], s: &Settings, direction: f64) -> f64 {
        let bu = input_term(&self.bd, &self.pitching(-direction, s.pullout_angle));
        let mut x = *x;
        for _ in 0..20_000 {
            if direction * x[TH] >= -s.pitch_tolerance {
                break;
            }
            x = step_held(&self.ad, &bu, &x);
        }
        x[Z] + self.settling_depth(&x).unwrap_or(0.0)
    }
}

/// A running maneuver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Run {
    pub entry: Entry,
    pub phase: Phase,
    /// Ordered depth of the model \[m\].
    pub target: f64,
    /// Last prediction of the final depth \[m\].
    pub predicted: f64,
}

impl Run {
    /// Start `entry` from model state `x` with ordered change `change` [m, magnitude].
    pub fn start(entry: Entry, x: &[f64; 4], change: f64) -> Run {
        let Logic::DepthChange { direction } = entry.logic;
        Run {
            entry,
            phase: Phase::Deflect,
            target: x[Z] + direction as f64 * change.abs(),
            predicted: x[Z],
        }
    }

    /// Advance the phase for model state `x` and give the model commands.
    pub fn command(&mut self, m: &ModelData, x: &[f64; 4], s: &Settings) -> [f64; 3] {
        let Logic::DepthChange { direction } = self.entry.logic;
        let dir = direction as f64;
        if matches!(self.phase, Phase::Deflect | Phase::Hold) {
            self.predicted = m.predicted_final_depth(x, s, dir);
            if dir * (self.predicted - self.target) >= 0.0 {
                self.phase = Phase::PullOut;
            } else if self.phase == Phase::Deflect && x[TH].abs() > s.pitch_limit {
                self.phase = Phase::Hold;
            }
        }
        if self.phase == Phase::PullOut && dir * x[TH] >= -s.pitch_tolerance {
            self.phase = Phase::Level;
        }
        let u = match self.phase {
            Phase::Idle | Phase::Level => [0.0; 3],
            Phase::Deflect => m.pitching(dir, s.dive_plane_angle),
            Phase::Hold => m.hold(x[TH]),
            Phase::PullOut => m.pitching(-dir, s.pullout_angle),
        };
        u.map(|v| v.clamp(-s.plane_limit, s.plane_limit))
    }
}
