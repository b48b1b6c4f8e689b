//! The model-following autopilot design of seed 000 ch. IV (eq. 4.16-4.28) and ch. VI, as the
//! `ModelFollowingAutopilot` FMU computes it at initialization and `auv-cosim design mfc` prints
//! it: one function, [`design`], from the parameters ([`Params`]) to the gains and every figure
//! the FMU publishes.
//!
//! Two composites ([`Composite`]): the 19-state pitch plane of the seed's ch. VI, and the full
//! 30-state composite the seed proposes (ch. VI, VII) as an option.
//!
//! * Plant `(A_p, B_p)`: NPS AUV II linearized about straight, level flight at the model speed
//!   ([`crate::linearize`](mod@crate::linearize)), 12 states `u v w p q r x y z φ θ ψ`, 6 inputs
//!   `δr δs δbp δbs n δB`.
//! * Reference model `(A_m, B_m)`: its heave/pitch plane, states `w_m q_m z_m θ_m`, inputs
//!   `δs δbp δbs` (the model commands `u_m`); with [`Composite::Full30`] the whole plant.
//! * Composite (eq. 4.26), states `[x_p (12); x_m (4); u_m (3)]`:
//!   `A = [[A_p, 0, 0], [0, A_m, B_m], [0, 0, 0]]`, `B = [B_p; 0; 0]`; `u_p = −K x`,
//!   `K = [K3 K2 K1]` (eq. 4.28).
//! * Weights: Table 1 couples each pitch-plane plant state with its model state
//!   (`Q(p,p) = Q(m,m) = w`, `Q(p,m) = −w`: the cost is `w (x_p − x_m)²`); Table 2 weights the
//!   six inputs. [`Weights::seed000_si`] expresses the *same cost functional* in SI units: the
//!   seed's heave rate and depth are in ft/s and ft, so their weights are divided by
//!   0.3048² (1 ft² of error costs what 0.3048² m² does); pitch rate and pitch in rad are
//!   unchanged; plane and rpm weights (rad, rpm) are unchanged; the buoyancy weight (lbf) is
//!   divided by 4.448222² to apply to newtons.
//!
//! The model and command states are exactly uncontrollable and are deflated by `lqr`. Plant
//! `x y ψ` are unweighted integrators nothing else depends on: exactly unobservable, so the
//! design is made on the other 16 states and `K` is embedded with zero columns there (as in
//! `fmu/design/tests/it/seed000.rs`).

use crate::linearize::{linearize, Linearization, INPUTS, PITCH_INPUTS, PITCH_STATES, STATES};
use crate::riccati::care_residual_matrix;
use crate::{eigenvalues, lqr, Lqr};
use nalgebra::{Complex, DMatrix, DVector};
use npsauv::{ix, Actuators, Plant, RigidBodySigns, Vehicle};

/// Plant states in the composite.
pub const NP: usize = 12;
/// Model states `w_m q_m z_m θ_m`.
pub const NM: usize = 4;
/// Model commands `δs δbp δbs`.
pub const NC: usize = 3;
/// Composite dimension.
pub const N: usize = NP + NM + NC;
/// Plant inputs `δr δs δbp δbs n δB`.
pub const NU: usize = 6;
/// The unweighted, unobservable plant integrators.
pub const FREE: [usize; 3] = [ix::X, ix::Y, ix::PSI];

const FT: f64 = 0.3048;
const LBF: f64 = 4.448_221_615_260_5;

/// Table 1-2 weights: error weights of the four pitch-plane states and the six input weights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weights {
    /// Heave rate error `w − w_m` [1/(m/s)²].
    pub w: f64,
    /// Pitch rate error `q − q_m` [1/(rad/s)²].
    pub q: f64,
    /// Depth error `z − z_m` [1/m²].
    pub z: f64,
    /// Pitch error `θ − θ_m` [1/rad²].
    pub theta: f64,
    /// Inputs `δr δs δbp δbs n δB` (rad, rad, rad, rad, rpm, N).
    pub r: [f64; NU],
}

impl Weights {
    /// Tables 1-2 as printed (the seed's English units).
    pub const SEED000_ENGLISH: Weights = Weights {
        w: 1.0,
        q: 0.6,
        z: 60.0,
        theta: 2.5,
        r: [1e4, 1e3, 1e3, 1e3, 1e6, 1e6],
    };

    /// Tables 1-2 as the same cost in SI units (see the module documentation).
    pub fn seed000_si() -> Weights {
        let e = Self::SEED000_ENGLISH;
        Weights {
            w: e.w / (FT * FT),
            z: e.z / (FT * FT),
            r: [e.r[0], e.r[1], e.r[2], e.r[3], e.r[4], e.r[5] / (LBF * LBF)],
            ..e
        }
    }
}

/// What the input weights `R` penalize.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Penalty {
    /// The plant input `u_p` itself (seed 000 eq. 4.25): `u_p = −K x`.
    Input,
    /// The correction `v = u_p − S u_m` beyond the model commands (the composite's plant rows get
    /// `B_p S` in the `u_m` columns): `u_p = S u_m − K x`; with `K = 0` this is the predictor.
    Deviation,
}

/// Which composite the design is made on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Composite {
    /// Seed 000 ch. VI: 12 plant states, the model's pitch plane `w q z θ`, the three plane
    /// commands `δs δbp δbs` (19 states); the planes are fed back.
    Pitch19,
    /// The full design: 12 plant states, the whole 12-state model, all six commands (30 states);
    /// the rudder is fed back too.
    Full30,
}

impl Composite {
    /// Composite dimension: 19 or 30.
    pub const fn states(self) -> usize {
        match self {
            Composite::Pitch19 => N,
            Composite::Full30 => N30,
        }
    }
    /// Reference-model states: 4 (`w q z θ`) or 12 (those of the plant).
    pub const fn model_states(self) -> usize {
        match self {
            Composite::Pitch19 => NM,
            Composite::Full30 => NP,
        }
    }
    /// Model commands: 3 (`δs δbp δbs`) or 6 (the plant inputs).
    pub const fn commands(self) -> usize {
        match self {
            Composite::Pitch19 => NC,
            Composite::Full30 => NU,
        }
    }
    /// Where the model's pitch-plane state `k` (0..4 = `w q z θ`) is in the model state.
    pub const fn pitch_state(self, k: usize) -> usize {
        match self {
            Composite::Pitch19 => k,
            Composite::Full30 => PITCH_STATES[k],
        }
    }
    /// Where plane command `k` (0..3 = `δs δbp δbs`) is in the model commands.
    pub const fn plane_command(self, k: usize) -> usize {
        match self {
            Composite::Pitch19 => k,
            Composite::Full30 => PITCH_INPUTS[k],
        }
    }
    /// The rows of `K` (plant inputs) the autopilot applies: the planes, and the rudder when 30.
    pub const fn applied_rows(self) -> &'static [usize] {
        match self {
            Composite::Pitch19 => &PITCH_INPUTS,
            Composite::Full30 => &[0, 1, 2, 3],
        }
    }
    /// The model states without their integrators, whose subsystem must be stable:
    /// `w q θ` (19); `u v w p q r φ θ` (30).
    const fn stable_states(self) -> &'static [usize] {
        match self {
            Composite::Pitch19 => &[0, 1, 3],
            Composite::Full30 => &[0, 1, 2, 3, 4, 5, 9, 10],
        }
    }
    /// Their names, for the error message.
    const fn stable_names(self) -> &'static str {
        match self {
            Composite::Pitch19 => "w q theta",
            Composite::Full30 => "u v w p q r phi theta",
        }
    }
    /// The composite column of model state `k` (0..4 = `w q z θ`).
    fn model_column(self, k: usize) -> usize {
        NP + self.pitch_state(k)
    }
    /// The composite column of plane command `k` (0..3 = `δs δbp δbs`).
    fn command_column(self, k: usize) -> usize {
        NP + self.model_states() + self.plane_command(k)
    }
}

/// Everything the design depends on: the `ModelFollowingAutopilot` parameters of the same names
/// ([`Params::NAMES`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// `model_speed` [m/s]: the straight flight the plant is linearized at.
    pub speed: f64,
    /// `rigid_body_signs`: the plant equations linearized.
    pub rigid_body: RigidBodySigns,
    pub weights: Weights,
    /// 30-state only.
    pub extra: ExtraWeights,
    pub penalty: Penalty,
    pub composite: Composite,
}

impl Default for Params {
    /// Seed 000: 6 ft/s (1.8288 m/s), MSS signs, Tables 1-2 in SI, `R` on `u_p`, the 19-state composite.
    fn default() -> Self {
        Params {
            speed: 1.8288,
            rigid_body: RigidBodySigns::Mss,
            weights: Weights::seed000_si(),
            extra: ExtraWeights::analogues_si(),
            penalty: Penalty::Input,
            composite: Composite::Pitch19,
        }
    }
}

impl Params {
    /// The parameter names [`Params::set`] knows: those of the FMU.
    pub const NAMES: [&'static str; 18] = [
        "model_speed",
        "rigid_body_signs",
        "control_penalty",
        "design_states",
        "q_w",
        "q_q",
        "q_z",
        "q_theta",
        "r_rudder",
        "r_stern",
        "r_bow",
        "r_rpm",
        "r_buoyancy",
        "q_u",
        "q_v",
        "q_p",
        "q_r",
        "q_phi",
    ];

    /// Set the parameter `name` (one of [`Params::NAMES`]; integers as numbers). An error names
    /// an unknown parameter or an integer choice that does not exist.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        let choice = |options: &str| format!("parameter {name} = {value} must be {options}");
        let (w, e) = (&mut self.weights, &mut self.extra);
        match name {
            "model_speed" => self.speed = value,
            "rigid_body_signs" => {
                self.rigid_body = match value {
                    1.0 => RigidBodySigns::Mss,
                    2.0 => RigidBodySigns::Dtnsrdc,
                    _ => return Err(choice("1 (MSS) or 2 (DTNSRDC)")),
                }
            }
            "control_penalty" => {
                self.penalty = match value {
                    1.0 => Penalty::Input,
                    2.0 => Penalty::Deviation,
                    _ => return Err(choice("1 (u_p, eq. 4.25) or 2 (u_p - u_m)")),
                }
            }
            "design_states" => {
                self.composite = match value {
                    19.0 => Composite::Pitch19,
                    30.0 => Composite::Full30,
                    _ => return Err(choice("19 (pitch plane) or 30 (full design)")),
                }
            }
            "q_w" => w.w = value,
            "q_q" => w.q = value,
            "q_z" => w.z = value,
            "q_theta" => w.theta = value,
            "r_rudder" => w.r[0] = value,
            "r_stern" => w.r[1] = value,
            "r_bow" => (w.r[2], w.r[3]) = (value, value),
            "r_rpm" => w.r[4] = value,
            "r_buoyancy" => w.r[5] = value,
            "q_u" => e.u = value,
            "q_v" => e.v = value,
            "q_p" => e.p = value,
            "q_r" => e.r = value,
            "q_phi" => e.phi = value,
            _ => {
                return Err(format!(
                    "no model-following design parameter {name:?} (known: {})",
                    Self::NAMES.join(", ")
                ))
            }
        }
        Ok(())
    }

    /// The plant the design linearizes: NPS AUV II with these signs. The autopilot does not
    /// command rpm, so the propeller limit is lifted out of the way of high model speeds.
    fn plant(&self) -> Result<Plant, String> {
        let vehicle = Vehicle {
            rigid_body: self.rigid_body,
            ..Vehicle::nps_auv_ii()
        };
        let mut actuators = Actuators::default();
        actuators.limits[4] = f64::INFINITY;
        Plant::new(vehicle, actuators)
    }
}

/// A finished design.
#[derive(Debug, Clone)]
pub struct Design {
    /// The 12-state plant linearization at the model speed.
    pub plant: Linearization,
    /// The reference model: its pitch plane.
    pub model: Linearization,
    /// Composite `A`, `B`, `Q`, `R` (19 or 30 states, 6 inputs).
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub q: DMatrix<f64>,
    pub r: DMatrix<f64>,
    /// `K = [K3 K2 K1]`, 6 × 19 (or 30), `u_p = −K x`.
    pub k: DMatrix<f64>,
    /// Relative residual of the 16-state Riccati equation that was solved.
    pub residual: f64,
    /// Relative residual of the gain-determining (plant) rows of the 19-state CARE with the
    /// embedded `P`, scaled as `care_residual` scales (‖Q‖ + 2‖A‖‖P‖ + ‖BR⁻¹Bᵀ‖‖P‖²).
    pub residual19: f64,
    /// Eigenvalues of `A_p − B_p K3` (12, sorted by real part, largest last); three are the
    /// `x y ψ` integrators at zero (no gain on them by design).
    pub plant_poles: Vec<Complex<f64>>,
    /// Eigenvalues of the whole closed-loop composite `A − B K` (19).
    pub composite_poles: Vec<Complex<f64>>,
    pub penalty: Penalty,
    pub composite: Composite,
    /// The pitch plane of the reference model (`w q z θ`; `δs δbp δbs`): the model the maneuver
    /// logic predicts with. For the 19-state design this is `model`.
    pub pitch_model: Linearization,
    /// Largest real part of the reference model without its integrators (negative: checked).
    pub model_max_real_part: f64,
    /// Largest real part of `A_p − B_p K3` with only the [`Composite::applied_rows`] of `K`, without
    /// the `x y ψ` structural zeros.
    pub applied_max_real_part: f64,
}

/// The design for `params`: linearize the plant, solve the LQR on the composite, and check the
/// reference model and the applied closed loop.
pub fn design(params: &Params) -> Result<Design, String> {
    if !(params.speed > 0.0 && params.speed.is_finite()) {
        return Err(format!(
            "parameter model_speed = {} must be positive",
            params.speed
        ));
    }
    let plant = params.plant()?;
    let (speed, w, penalty) = (params.speed, &params.weights, params.penalty);
    match params.composite {
        Composite::Pitch19 => design19(&plant, speed, w, penalty),
        Composite::Full30 => design30(&plant, speed, w, &params.extra, penalty),
    }
}

/// Largest real part of `A_p − B_p K3` with only the input `rows` of `K` applied, without the
/// `x y ψ` structural zeros.
fn max_real_part_with(plant: &Linearization, k: &DMatrix<f64>, rows: &[usize]) -> Option<f64> {
    let k3 = k.columns(0, NP).select_rows(rows);
    let acl = &plant.a - plant.b.select_columns(rows) * k3;
    let mut ev = eigenvalues(&acl)?;
    ev.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    Some(
        ev[FREE.len()..]
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max),
    )
}

/// The checks every design ends with: the reference model without its integrators is stable,
/// and the loop the autopilot closes. Returns (`model_max_real_part`, `applied_max_real_part`).
fn check_loops(
    plant: &Linearization,
    model: &Linearization,
    k: &DMatrix<f64>,
    c: Composite,
) -> Result<(f64, f64), String> {
    let stable = c.stable_states();
    let reduced = model.a.select_rows(stable).select_columns(stable);
    let model_max = eigenvalues(&reduced)
        .ok_or("eigenvalues of the model did not converge")?
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max);
    if model_max >= 0.0 {
        return Err(format!(
            "the reference model's {} subsystem is not stable at model_speed = {} (max real part {model_max})",
            c.stable_names(),
            plant.speed
        ));
    }
    let applied = max_real_part_with(plant, k, c.applied_rows())
        .ok_or("eigenvalues of the applied closed loop did not converge")?;
    Ok((model_max, applied))
}

impl Design {
    /// `K3` restricted to the rows of the three plane commands (3 × 12).
    pub fn k3(&self) -> DMatrix<f64> {
        self.k
            .select_rows(&PITCH_INPUTS)
            .columns(0, NP)
            .into_owned()
    }
    /// `K2` (3 × 4) on the model's `w q z θ` (for the 30-state design, those of its 12 model
    /// columns).
    pub fn k2(&self) -> DMatrix<f64> {
        let cols: Vec<usize> = (0..NM).map(|k| self.composite.model_column(k)).collect();
        self.k.select_rows(&PITCH_INPUTS).select_columns(&cols)
    }
    /// `K1` (3 × 3) on the plane commands.
    pub fn k1(&self) -> DMatrix<f64> {
        let cols: Vec<usize> = (0..NC).map(|k| self.composite.command_column(k)).collect();
        self.k.select_rows(&PITCH_INPUTS).select_columns(&cols)
    }
    /// Every entry of `K3`, `K2`, `K1` named as the FMU publishes it: `K3_<input>_<state>`,
    /// `K2_<input>_<state>_model`, `K1_<input>_<command>_model`, rows the plane commands.
    pub fn gains(&self) -> Vec<(String, f64)> {
        let rows = PITCH_INPUTS.map(|i| INPUTS[i].name);
        let model = PITCH_STATES.map(|i| STATES[i].name);
        let mut out = Vec::with_capacity(NC * (NP + NM + NC));
        for (k, cols, gain) in [
            ("K3", STATES.map(|s| s.name.to_string()).to_vec(), self.k3()),
            (
                "K2",
                model.map(|s| format!("{s}_model")).to_vec(),
                self.k2(),
            ),
            ("K1", rows.map(|s| format!("{s}_model")).to_vec(), self.k1()),
        ] {
            for (i, row) in rows.iter().enumerate() {
                for (j, col) in cols.iter().enumerate() {
                    out.push((format!("{k}_{row}_{col}"), gain[(i, j)]));
                }
            }
        }
        out
    }
    /// The poles of `A_p − B_p K3` on the fed-back states (without `x y ψ`).
    pub fn feedback_poles(&self) -> Vec<Complex<f64>> {
        let mut v = self.plant_poles.clone();
        for _ in FREE {
            if let Some(i) = v
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
                .map(|(i, _)| i)
            {
                v.remove(i);
            }
        }
        v
    }
    /// Largest real part of [`Design::feedback_poles`].
    pub fn max_real_part(&self) -> f64 {
        self.feedback_poles()
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Seed 000 eq. 4.26: the composite of the plant `lin` (its 12 states, or fewer selected), the
/// pitch-plane reference `model` and the three plane commands, `A = [[A_p, 0, 0], [0, A_m, B_m],
/// [0, 0, 0]]`, `B = [B_p; 0; 0]` (with `deviation`, `B_p S` in the plant rows' `u_m` columns),
/// `Q` the Table 1 error weights `w (x_p − x_m)²` on `w q z θ`, `R = diag(Table 2)`.
pub fn composite(
    lin: &Linearization,
    model: &Linearization,
    w: &Weights,
    deviation: bool,
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let pairs = [("w", w.w), ("q", w.q), ("z", w.z), ("theta", w.theta)];
    let (a, b, q) = composite_of(lin, model, &PITCH_INPUTS, &pairs, deviation);
    let r = DMatrix::from_diagonal(&DVector::from_column_slice(&w.r));
    (a, b, q, r)
}

/// State weights must be ≥ 0 and input weights > 0, all finite.
fn check_weights(states: &[(&str, f64)], inputs: &[f64]) -> Result<(), String> {
    if let Some((name, v)) = states.iter().find(|(_, v)| !(*v >= 0.0 && v.is_finite())) {
        return Err(format!("weight on {name} = {v} must be ≥ 0"));
    }
    if let Some(r) = inputs.iter().find(|r| !(**r > 0.0 && r.is_finite())) {
        return Err(format!("input weight {r} must be positive"));
    }
    Ok(())
}

/// The relative CARE residual of the plant rows of a composite `(a, b, q, r)` at `p`: the
/// equations that determine `K` (the plant coordinates span the controllable subspace), scaled by
/// the terms that cancel in them, `‖Q‖ + 2‖A‖‖P‖ + ‖B R⁻¹ Bᵀ‖‖P‖²` (Frobenius norms).
pub fn plant_rows_residual(
    (a, b, q, r): (&DMatrix<f64>, &DMatrix<f64>, &DMatrix<f64>, &DMatrix<f64>),
    p: &DMatrix<f64>,
) -> Result<f64, String> {
    let res = care_residual_matrix(a, b, q, r, p);
    let rinv = r.clone().try_inverse().ok_or("R is singular")?;
    let g = b * &rinv * b.transpose();
    let scale = q.norm() + 2.0 * a.norm() * p.norm() + g.norm() * p.norm().powi(2);
    Ok(res.rows(0, NP).norm() / scale)
}

/// A reduced LQR solution put back into the full `n`-state composite.
struct Embedded {
    k: DMatrix<f64>,
    /// Relative CARE residual of the plant rows of the full composite.
    residual: f64,
    /// Eigenvalues of `A_p − B_p K3` and of the composite `A − B K`, sorted.
    plant_poles: Vec<Complex<f64>>,
    composite_poles: Vec<Complex<f64>>,
}

/// Embed `s` (solved without the unweighted, unobservable `x y ψ`; `map` takes a reduced index
/// to the full one, zero rows and columns elsewhere) into the full composite `(a, b, q, r)`, and
/// check it there: the residual of the full Riccati equation's plant rows, and the poles.
fn embed(
    s: &Lqr,
    map: impl Fn(usize) -> usize,
    n: usize,
    (a, b, q, r): (&DMatrix<f64>, &DMatrix<f64>, &DMatrix<f64>, &DMatrix<f64>),
    plant: &Linearization,
) -> Result<Embedded, String> {
    let mut k = DMatrix::zeros(NU, n);
    for i in 0..NU {
        for j in 0..s.k.ncols() {
            k[(i, map(j))] = s.k[(i, j)];
        }
    }
    let mut p = DMatrix::zeros(n, n);
    for i in 0..s.p.nrows() {
        for j in 0..s.p.ncols() {
            p[(map(i), map(j))] = s.p[(i, j)];
        }
    }
    let residual = plant_rows_residual((a, b, q, r), &p)?;
    let k3 = k.columns(0, NP).into_owned();
    let by_real_part =
        |x: &Complex<f64>, y: &Complex<f64>| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im));
    let mut plant_poles = eigenvalues(&(&plant.a - &plant.b * &k3))
        .ok_or("eigenvalues of A_p - B_p K3 did not converge")?;
    plant_poles.sort_by(by_real_part);
    let mut composite_poles =
        eigenvalues(&(a - b * &k)).ok_or("eigenvalues of A - B K did not converge")?;
    composite_poles.sort_by(by_real_part);
    Ok(Embedded {
        k,
        residual,
        plant_poles,
        composite_poles,
    })
}

/// The 19-state model-following design for `plant` at the model speed `speed` [m/s].
fn design19(
    plant: &Plant,
    speed: f64,
    weights: &Weights,
    penalty: Penalty,
) -> Result<Design, String> {
    let deviation = penalty == Penalty::Deviation;
    check_weights(
        &[
            ("w", weights.w),
            ("q", weights.q),
            ("z", weights.z),
            ("theta", weights.theta),
        ],
        &weights.r,
    )?;
    let full = linearize(plant, speed).map_err(|e| e.to_string())?;
    let model = full.pitch_plane();
    let (a, b, q, r) = composite(&full, &model, weights, deviation);

    let keep: Vec<usize> = (0..NP).filter(|j| !FREE.contains(j)).collect();
    let reduced = full.select(&keep, &(0..NU).collect::<Vec<_>>());
    let (a16, b16, q16, _) = composite(&reduced, &model, weights, deviation);
    let s = lqr(&a16, &b16, &q16, &r).map_err(|e| format!("LQR on the composite: {e}"))?;

    // Embed: 16-state indices → 19-state (zero rows/columns at x y ψ).
    let map = |i: usize| {
        if i < keep.len() {
            keep[i]
        } else {
            i + FREE.len()
        }
    };
    finish(
        Composite::Pitch19,
        full,
        model,
        (a, b, q, r),
        &s,
        map,
        penalty,
    )
}

/// The design of `composite` from its matrices `(a, b, q, r)` and the LQR `s` of the reduced
/// composite (`map` takes a reduced index to the full one): `K` embedded and checked there, the
/// model and the applied loop checked.
fn finish(
    composite: Composite,
    plant: Linearization,
    model: Linearization,
    (a, b, q, r): (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>),
    s: &Lqr,
    map: impl Fn(usize) -> usize,
    penalty: Penalty,
) -> Result<Design, String> {
    let e = embed(s, map, composite.states(), (&a, &b, &q, &r), &plant)?;
    let (model_max_real_part, applied_max_real_part) =
        check_loops(&plant, &model, &e.k, composite)?;
    Ok(Design {
        pitch_model: plant.pitch_plane(),
        model,
        plant,
        a,
        b,
        q,
        r,
        k: e.k,
        residual: s.residual,
        residual19: e.residual,
        plant_poles: e.plant_poles,
        composite_poles: e.composite_poles,
        penalty,
        composite,
        model_max_real_part,
        applied_max_real_part,
    })
}

/// Composite dimension of the full design: 12 plant + 12 model states + 6 model commands.
pub const N30: usize = NP + NP + NU;

/// Error weights of the states the 19-state design leaves to themselves, for [`Composite::Full30`].
///
/// Seed 000 never ran its 30-state design and gives no weights for it (Tables 1-2 hold the 19-state
/// baseline only). These are a documented choice: each state gets the Table 1 weight of its
/// pitch-plane analogue, in the same seed units and converted to SI the same way — `u` and `v` as
/// the heave rate `w` (1 per (ft/s)²), `p` and `r` as the pitch rate `q` (0.6 per (rad/s)²),
/// `φ` as the pitch `θ` (2.5 per rad²). `x y ψ` stay unweighted (integrators nothing else depends
/// on: unobservable, no gain), as in the 19-state design. The six input weights are Table 2's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtraWeights {
    /// Surge error `u − u_m` [1/(m/s)²].
    pub u: f64,
    /// Sway error `v − v_m` [1/(m/s)²].
    pub v: f64,
    /// Roll rate error `p − p_m` [1/(rad/s)²].
    pub p: f64,
    /// Yaw rate error `r − r_m` [1/(rad/s)²].
    pub r: f64,
    /// Roll error `φ − φ_m` [1/rad²].
    pub phi: f64,
}

impl ExtraWeights {
    /// The analogues of the Table 1 weights, in SI (see the type documentation).
    pub fn analogues_si() -> ExtraWeights {
        let e = Weights::SEED000_ENGLISH;
        ExtraWeights {
            u: e.w / (FT * FT),
            v: e.w / (FT * FT),
            p: e.q,
            r: e.q,
            phi: e.theta,
        }
    }
}

/// The composite of the plant `lin`, a reference `model` and its commands `u_m` (the plant inputs
/// `commands`, one per column of `B_m`): `A = [[A_p, 0, 0], [0, A_m, B_m], [0, 0, 0]]`,
/// `B = [B_p; 0; 0]`; with `deviation` (`u_p = S u_m + v`) each model command also drives the
/// plant input it names (`B_p S` in the plant rows' `u_m` columns). `Q` is the tracking error
/// `Σ w (x_p − x_m)²` over `pairs` (state name, weight) for the states both have.
fn composite_of(
    lin: &Linearization,
    model: &Linearization,
    commands: &[usize],
    pairs: &[(&str, f64)],
    deviation: bool,
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let (np, nm, nc) = (lin.a.nrows(), model.a.nrows(), model.b.ncols());
    let n = np + nm + nc;
    let mut a = DMatrix::<f64>::zeros(n, n);
    a.view_mut((0, 0), (np, np)).copy_from(&lin.a);
    a.view_mut((np, np), (nm, nm)).copy_from(&model.a);
    a.view_mut((np, np + nm), (nm, nc)).copy_from(&model.b);
    let mut b = DMatrix::<f64>::zeros(n, NU);
    b.view_mut((0, 0), (np, NU)).copy_from(&lin.b);
    if deviation {
        let bs = lin.b.select_columns(commands);
        a.view_mut((0, np + nm), (np, nc)).copy_from(&bs);
    }
    let mut q = DMatrix::<f64>::zeros(n, n);
    for &(name, wt) in pairs {
        let p = lin.states.iter().position(|s| s.name == name);
        let m = model.states.iter().position(|s| s.name == name);
        let (Some(p), Some(m)) = (p, m) else {
            continue;
        };
        let m = np + m;
        q[(p, p)] += wt;
        q[(m, m)] += wt;
        q[(p, m)] -= wt;
        q[(m, p)] -= wt;
    }
    (a, b, q)
}

/// The full 30-state model-following design (seed 000 eq. 4.16-4.28 with all 12 states and all
/// six inputs, the design ch. VI and VII propose): plant `(A_p, B_p)` and reference model
/// `(A_m, B_m) = (A_p, B_p)`, both NPS AUV II linearized at `speed`; composite states
/// `[x_p (12); x_m (12); u_m (6)]`, `A = [[A_p, 0, 0], [0, A_m, B_m], [0, 0, 0]]`,
/// `B = [B_p; 0; 0]` (with [`Penalty::Deviation`], `B_p` also in the plant rows' `u_m` columns).
/// Cost: Table 1 on `w q z θ` errors, [`ExtraWeights`] on `u v p r φ` errors, Table 2 on the
/// inputs. The unweighted `x y ψ` of plant *and* model are unobservable; the CARE is solved on the
/// other 24 states and `K` (6 × 30) is embedded with zero columns there.
fn design30(
    plant: &Plant,
    speed: f64,
    weights: &Weights,
    extra: &ExtraWeights,
    penalty: Penalty,
) -> Result<Design, String> {
    let deviation = penalty == Penalty::Deviation;
    let pairs = [
        ("u", extra.u),
        ("v", extra.v),
        ("w", weights.w),
        ("p", extra.p),
        ("q", weights.q),
        ("r", extra.r),
        ("z", weights.z),
        ("phi", extra.phi),
        ("theta", weights.theta),
    ];
    check_weights(&pairs, &weights.r)?;
    let full = linearize(plant, speed).map_err(|e| e.to_string())?;
    let all_inputs: Vec<usize> = (0..NU).collect();
    let (a, b, q) = composite_of(&full, &full, &all_inputs, &pairs, deviation);
    let r = DMatrix::from_diagonal(&DVector::from_column_slice(&weights.r));

    let keep: Vec<usize> = (0..NP).filter(|j| !FREE.contains(j)).collect();
    let reduced = full.select(&keep, &all_inputs);
    let (a24, b24, q24) = composite_of(&reduced, &reduced, &all_inputs, &pairs, deviation);
    let s = lqr(&a24, &b24, &q24, &r).map_err(|e| format!("LQR on the 30-state composite: {e}"))?;

    // Embed: 24-state indices → 30-state (zero rows/columns at plant and model x y ψ).
    let nk = keep.len();
    let map = |i: usize| {
        if i < nk {
            keep[i]
        } else if i < 2 * nk {
            NP + keep[i - nk]
        } else {
            i - 2 * nk + 2 * NP
        }
    };
    finish(
        Composite::Full30,
        full.clone(),
        full,
        (a, b, q, r),
        &s,
        map,
        penalty,
    )
}
