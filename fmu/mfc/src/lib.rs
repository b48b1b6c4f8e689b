//! The `ModelFollowingAutopilot` FMU: seed 000's (Boncal 1987) LQR model-following maneuvering
//! autopilot for NPS AUV II, `u_p = −(K3 x_p + K2 x_m + K1 u_m)` (eq. 4.21, 4.28).
//!
//! * The design ([`auv_design::mfc::design`], the same function `auv-cosim design mfc` prints):
//!   the 19-state pitch-plane composite and its LQR gains, computed at initialization from the
//!   plant linearized at `model_speed`; with `design_states = 30` the full 30-state composite
//!   ([`Composite::Full30`]): the reference model is the whole 12-state
//!   linearization (its extra states are the outputs `u_model v_model p_model r_model y_model
//!   phi_model psi_model`, and `x_model` adds its deviation from the nominal path), the model
//!   commands are all six inputs (the stored maneuvers command the planes; rudder, rpm and
//!   buoyancy commands stay 0), and the rudder row of `K` is fed back as `delta_r_cmd`. As in
//!   the 19-state design, the rpm and buoyancy rows are computed but not output (the plant's
//!   propeller runs at its own `n_cmd`). The maneuver logic predicts with the model's pitch plane
//!   `(w q z θ; δs δbp δbs)`, a block of the full model.
//! * [`maneuver`]: the bag of stored maneuvers (dive, rise) that generates the model commands.
//! * The reference model `(A_m, B_m)` (`w q z θ`; `δs δbp δbs`, or the full model) integrates at
//!   the FMU's communication step with its exact ZOH (computed once per distinct step size), so a
//!   step of any length costs one ZOH; a step whose ZOH overflows (e.g. h = 1e308 s) is refused
//!   with fmi2Discard before anything changes, and a step that does not advance time (h below the
//!   resolution of t) is a no-op.
//!
//! **Timing and dependencies.** The FMI layer (`fmi2`) computes outputs only in `do_step` (and
//! during initialization), not when an input is set between steps, so a direct feedthrough
//! `x_p → u_p` cannot be offered. Instead every output is *discrete* with
//! `dependencies=""`: the step from `t` to `t + h` advances the model, runs the maneuver logic at
//! `t + h`, and publishes `u_p(t + h) = −(K3 x_p(t) + K2 x_m(t + h) + K1 u_m(t + h))`, with the
//! plant states set at `t`. The feedback therefore lags one communication step (0.01 s in the
//! shipped scenarios, a tenth of the plant's actuator time constant). Plant → autopilot →
//! plant is no algebraic loop, and the master's ordering needs nothing special.
//!
//! Plant-state deviations are taken about the design point: `u − model_speed`, the other states
//! as they are (the reference model starts at the plant's depth at initialization, level and at
//! rest). `K` has zero columns at `x y ψ` (unobservable, see [`auv_design::mfc`]).

pub mod maneuver;
pub mod variables;

use std::sync::Arc;

use auv_design::mfc::{self, Composite, Design, Params, NP, NU};
use auv_design::{zoh, DMatrix, ZohCache, ZohError};
use fmi2::variables::{vr_by_name, Kind};
use fmi2::{Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use maneuver::{ModelData, Phase, Run, Settings};
use npsauv::ix;
use variables::*;

/// Step of the pull-out predictor \[s\].
pub const PREDICTOR_STEP: f64 = 0.05;

/// What initialization computes.
struct Designed {
    params: Params,
    design: Design,
    /// The model's pitch plane, for the maneuver logic.
    model: ModelData,
    /// The applied rows of K ([`Composite::applied_rows`]) by column: `kt[j][r]` is row `r`'s
    /// gain on composite state `j`, over all composite columns (see [`rows_times`]).
    kt: Vec<[f64; MAX_APPLIED]>,
}

/// The most rows of K a composite applies (the 30-state design's rudder and three planes).
const MAX_APPLIED: usize = 4;
const _: () = assert!(
    Composite::Pitch19.applied_rows().len() <= MAX_APPLIED
        && Composite::Full30.applied_rows().len() <= MAX_APPLIED
);

/// `acc[r] += Σ_j m[j][r]·x[j]` for every row `r` at once, column after column: each row sums
/// in the order `Iterator::sum` does (from −0.0, `j = 0, 1, …`), so every result is the same
/// to the bit as that row's own sum, but the rows' additions are independent and overlap
/// instead of each waiting for the one before (the latency of the chained additions was most
/// of the 30-state step's feedback and model update). `m` holds a matrix column by column.
fn rows_times<const R: usize>(m: &[[f64; R]], x: &[f64]) -> [f64; R] {
    let mut acc = [-0.0; R];
    for (column, &xj) in m.iter().zip(x) {
        for (a, &mjr) in acc.iter_mut().zip(column) {
            *a += mjr * xj;
        }
    }
    acc
}

/// The reference model's exact ZOH at one communication step `h`: `x ← Ad x + Bd u`, over the
/// composite's model states and commands (the leading `n × n` and `n × m` blocks), held column
/// by column for [`rows_times`]: `ad[j][i]` is `Ad[i, j]`, `bd[j][i]` is `Bd[i, j]`.
#[derive(Clone)]
struct Zoh {
    ad: [[f64; NP]; NP],
    bd: [[f64; NP]; NU],
}

impl Zoh {
    fn new(model: &auv_design::Linearization, h: f64) -> Result<Zoh, ZohError> {
        let (ad, bd) = zoh(&model.a, &model.b, h)?;
        let mut z = Zoh {
            ad: [[0.0; NP]; NP],
            bd: [[0.0; NP]; NU],
        };
        for i in 0..ad.nrows() {
            for j in 0..ad.ncols() {
                z.ad[j][i] = ad[(i, j)];
            }
            for j in 0..bd.ncols() {
                z.bd[j][i] = bd[(i, j)];
            }
        }
        Ok(z)
    }

    /// One step of the `composite`'s model from `x` under the commands `u`.
    /// Row `i < n` is `Σ_j Ad[i, j] x[j] + Σ_j Bd[i, j] u[j]`, each sum in `j` order; the
    /// rows from `n` on are 0.
    fn step(&self, composite: Composite, x: &[f64; NP], u: &[f64; NU]) -> [f64; NP] {
        let (n, m) = (composite.model_states(), composite.commands());
        let ax = rows_times(&self.ad[..n], &x[..n]);
        let bu = rows_times(&self.bd[..m], &u[..m]);
        let mut next = [0.0; NP];
        for i in 0..n {
            next[i] = ax[i] + bu[i];
        }
        next
    }
}

#[derive(Clone)]
pub struct Mfc {
    designed: Option<Arc<Designed>>,
    /// ZOHs of the model at the communication steps seen.
    zoh: ZohCache<Zoh>,
    /// The reference model's state: `w q z θ` (19-state design) or all 12 states (30); the
    /// rest is zero.
    xm: [f64; NP],
    /// The plane commands `δs δbp δbs` of the maneuver logic.
    um: [f64; 3],
    y_origin: f64,
    run: Option<Run>,
    last_trigger: i32,
    x_origin: f64,
    /// Time of the first step (origin of the model's nominal path).
    t0: Option<f64>,
}

/// The plant state `i` (an [`npsauv::ix`] index) at the autopilot's inputs.
fn plant_state(store: &Store, i: usize) -> f64 {
    store.real(U + i as Vr)
}

/// The design parameters in the store ([`Params::NAMES`] are FMU parameters).
fn params(store: &Store) -> Result<Params, String> {
    let mut p = Params::default();
    for name in Params::NAMES {
        let vr = vr_by_name(VARIABLES, name).ok_or_else(|| format!("no parameter {name}"))?;
        let value = match VARIABLES[vr as usize].kind {
            Kind::Integer => store.integer(vr) as f64,
            _ => store.real(vr),
        };
        p.set(name, value)?;
    }
    Ok(p)
}

fn to4x4(m: &DMatrix<f64>) -> [[f64; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}
fn to4x3(m: &DMatrix<f64>) -> [[f64; 3]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

/// The design for `params`; the layer has checked each parameter against the table (positive
/// speed and input weights, state weights not negative, `rigid_body_signs` and
/// `control_penalty` 1 or 2, `design_states` 19 or 30).
fn build(params: Params) -> Result<Designed, String> {
    let d = mfc::design(&params)?;
    let am = &d.pitch_model.a;
    let bm = &d.pitch_model.b;
    let (ad, bd) = zoh(am, bm, PREDICTOR_STEP)
        .map_err(|e| format!("the ZOH of the reference model at the predictor step: {e}"))?;
    let model = ModelData::new(to4x4(am), to4x3(bm), to4x4(&ad), to4x3(&bd), PREDICTOR_STEP);
    let rows = d.composite.applied_rows();
    let kt = (0..d.composite.states())
        .map(|j| {
            let mut column = [0.0; MAX_APPLIED];
            for (g, &r) in column.iter_mut().zip(rows) {
                *g = d.k[(r, j)];
            }
            column
        })
        .collect();
    Ok(Designed {
        params,
        design: d,
        model,
        kt,
    })
}

fn settings(store: &Store) -> Settings {
    let at = |k: Vr| store.real(PLANE_LIMIT + k);
    Settings {
        plane_limit: at(0),
        dive_plane_angle: at(1),
        pitch_limit: at(2),
        pullout_angle: at(3),
        pitch_tolerance: at(4),
    }
}

impl Mfc {
    /// Design for the parameters in the store unless the design at hand is for them already
    /// (they can change during initialization, not after: none is tunable).
    fn ensure_designed(&mut self, store: &Store, log: &Logger) -> Result<(), String> {
        let p = params(store)?;
        if self.designed.as_ref().is_none_or(|d| d.params != p) {
            let d = build(p)?;
            log.event(&format!(
                "ModelFollowingAutopilot designed at {} m/s: Riccati residual {:.2e} ({}-state gain rows {:.2e}), max closed-loop real part {:.4} 1/s",
                p.speed,
                d.design.composite.states(),
                d.design.residual,
                d.design.residual19,
                d.design.max_real_part()
            ));
            self.designed = Some(Arc::new(d));
        }
        Ok(())
    }

    fn designed(&self) -> &Designed {
        self.designed.as_ref().expect("designed at initialization")
    }

    fn composite(&self) -> Composite {
        self.designed().design.composite
    }

    /// The model's `w q z θ`.
    fn pitch(&self) -> [f64; 4] {
        let c = self.composite();
        std::array::from_fn(|k| self.xm[c.pitch_state(k)])
    }

    /// The six plant inputs `δr δs δbp δbs n δB` the model commands (the maneuvers command the
    /// planes).
    fn um6(&self) -> [f64; NU] {
        [0.0, self.um[0], self.um[1], self.um[2], 0.0, 0.0]
    }

    /// The composite's model commands (3 or 6) at the head of an input vector.
    fn model_commands(&self) -> [f64; NU] {
        let c = self.composite();
        let mut u = [0.0; NU];
        for (k, &v) in self.um.iter().enumerate() {
            u[c.plane_command(k)] = v;
        }
        u
    }

    /// Rudder and plane commands from the plant states in the store and the model:
    /// `(rudder, planes)`; the rudder is 0 unless the composite feeds it back.
    fn plane_commands(&self, store: &Store) -> (f64, [f64; 3]) {
        let limit = store.real(PLANE_LIMIT);
        if !store.boolean(FEEDBACK_ENABLED) {
            return (0.0, self.um.map(|v| v.clamp(-limit, limit)));
        }
        let d = self.designed();
        let c = d.design.composite;
        let (n, m) = (c.model_states(), c.commands());
        let feedforward = d.design.penalty == mfc::Penalty::Deviation;
        let mut x = [0.0; mfc::N30];
        for (i, xi) in x.iter_mut().enumerate().take(NP) {
            *xi = plant_state(store, i);
        }
        x[ix::U] -= d.params.speed;
        x[NP..NP + n].copy_from_slice(&self.xm[..n]);
        x[NP + n..NP + n + m].copy_from_slice(&self.model_commands()[..m]);
        let um = self.um6();
        let kx = rows_times(&d.kt, &x);
        let mut out = [0.0; NU];
        for (&row, kx) in c.applied_rows().iter().zip(kx) {
            let ff = if feedforward { um[row] } else { 0.0 };
            let v: f64 = ff - kx;
            out[row] = v.clamp(-limit, limit);
        }
        (out[0], [out[1], out[2], out[3]])
    }

    /// The model's 12-state deviation from straight flight: the state itself (30-state design),
    /// zero outside the pitch plane (19).
    fn full_model(&self) -> [f64; NP] {
        match self.composite() {
            Composite::Full30 => self.xm,
            Composite::Pitch19 => [0.0; NP],
        }
    }

    fn publish(&self, store: &mut Store, t: f64) {
        let (rudder, up) = self.plane_commands(store);
        for (i, &v) in up.iter().enumerate() {
            store.set_real(DELTA_S_CMD + i as Vr, v);
        }
        store.set_real(DELTA_R_CMD, rudder);
        let speed = self.designed().params.speed;
        let f = self.full_model();
        store.set_real(U_MODEL, speed + f[ix::U]);
        store.set_real(V_MODEL, f[ix::V]);
        store.set_real(P_MODEL, f[ix::P]);
        store.set_real(R_MODEL, f[ix::R]);
        store.set_real(Y_MODEL, self.y_origin + f[ix::Y]);
        store.set_real(PHI_MODEL, f[ix::PHI]);
        store.set_real(PSI_MODEL, f[ix::PSI]);
        store.set_real(DELTA_R_MODEL, 0.0);
        let pitch = self.pitch();
        for (i, &v) in pitch.iter().enumerate() {
            store.set_real(W_MODEL + i as Vr, v);
        }
        // The nominal path is never -0, so adding the zero deviation of the 19-state design
        // leaves it as it is.
        let x_nominal = self.x_origin + speed * (t - self.t0.unwrap_or(t));
        store.set_real(X_MODEL, x_nominal + f[ix::X]);
        for (i, &v) in self.um.iter().enumerate() {
            store.set_real(DELTA_S_MODEL + i as Vr, v);
        }
        let (pred, target, phase) = match &self.run {
            Some(r) => (r.predicted, r.target, r.phase),
            None => (pitch[maneuver::Z], pitch[maneuver::Z], Phase::Idle),
        };
        store.set_real(PREDICTED_DEPTH, pred);
        store.set_real(TARGET_DEPTH, target);
        store.set_real(MANEUVER_PHASE, phase as i32 as f64);
    }

    fn commands(&mut self, store: &Store) -> [f64; 3] {
        let s = settings(store);
        let pitch = self.pitch();
        let d = self
            .designed
            .as_deref()
            .expect("designed at initialization");
        match &mut self.run {
            Some(r) => r.command(&d.model, &pitch, &s),
            None => [0.0; 3],
        }
    }
}

impl Model for Mfc {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    /// 2: the reference model is saved as 12 states (`xm`), no longer 4 + 12.
    const STATE_VERSION: u32 = 2;

    fn new(_store: &Store) -> Self {
        Mfc {
            designed: None,
            zoh: ZohCache::default(),
            xm: [0.0; NP],
            um: [0.0; 3],
            y_origin: 0.0,
            run: None,
            last_trigger: 0,
            x_origin: 0.0,
            t0: None,
        }
    }

    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String> {
        self.ensure_designed(store, log)?;
        let entry = store.integer(MANEUVER);
        if maneuver::lookup(entry).is_none() {
            return Err(format!(
                "maneuver = {entry} is not in the bag ({})",
                maneuver::BAG
                    .iter()
                    .map(|e| format!("{} = {}", e.id, e.name))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        let d = Arc::clone(self.designed.as_ref().expect("designed above"));
        let ds = &d.design;
        store.set_real(RICCATI_RESIDUAL, ds.residual);
        store.set_real(RICCATI_RESIDUAL_19, ds.residual19);
        store.set_real(MAX_POLE_REAL_PART, ds.max_real_part());
        store.set_real(MODEL_RPM, ds.plant.rpm);
        store.set_real(PREDICTOR_STEP_VR, PREDICTOR_STEP);
        store.set_real(MODEL_POLE_MAX_REAL_PART, ds.model_max_real_part);
        // K3, K2, K1 are contiguous in the table, in the order the design names them.
        for (i, (_, v)) in ds.gains().iter().enumerate() {
            store.set_real(K3_FIRST + i as Vr, *v);
        }
        for (i, z) in ds.plant_poles.iter().enumerate() {
            store.set_real(POLE_FIRST + 2 * i as Vr, z.re);
            store.set_real(POLE_FIRST + 2 * i as Vr + 1, z.im);
        }
        store.set_real(STRUCTURAL_ZERO_POLES, mfc::FREE.len() as f64);
        store.set_real(APPLIED_MAX_POLE, ds.applied_max_real_part);
        // The reference model starts level, at rest, at the plant's depth.
        self.xm = [0.0; NP];
        self.xm[ds.composite.pitch_state(maneuver::Z)] = plant_state(store, ix::Z);
        self.um = [0.0; 3];
        self.zoh = ZohCache::default();
        self.y_origin = plant_state(store, ix::Y);
        self.run = None;
        self.last_trigger = store.integer(MANEUVER_START);
        self.x_origin = plant_state(store, ix::X);
        self.t0 = None;
        self.publish(store, 0.0);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, log: &Logger) -> Result<Step, String> {
        // The design's parameters are fixed after initialization; only an instance restored
        // from serialized FMU state (which carries no design) arrives here without one.
        if self.designed.is_none() {
            self.ensure_designed(store, log)?;
        }
        if h == 0.0 {
            return Ok(Step::Done);
        }
        // Before anything changes: a step whose ZOH overflows is refused.
        let model = &self.designed.as_ref().expect("designed above").design.model;
        let slot = match self.zoh.prepare(h, |h| Zoh::new(model, h)) {
            Ok(slot) => slot,
            Err(e) => {
                return Ok(Step::Discard {
                    reached: t,
                    reason: format!(
                        "the ZOH of the reference model over a communication step of h = {h} s: {e}: use a shorter step"
                    ),
                })
            }
        };
        if self.t0.is_none() {
            self.t0 = Some(t);
        }
        let trigger = store.integer(MANEUVER_START);
        if trigger != self.last_trigger {
            self.last_trigger = trigger;
            let id = store.integer(MANEUVER);
            let entry = *maneuver::lookup(id)
                .ok_or_else(|| format!("maneuver = {id} is not in the bag (1 = dive, 2 = rise)"))?;
            let change = store.real(DEPTH_CHANGE);
            let run = Run::start(entry, &self.pitch(), change);
            log.event(&format!(
                "t = {t}: maneuver {id} ({}) started, ordered depth {:.3} m",
                entry.name, run.target
            ));
            self.run = Some(run);
            self.um = self.commands(store);
        }
        let (composite, u) = (self.composite(), self.model_commands());
        self.xm = self.zoh.entry(slot).step(composite, &self.xm, &u);
        let before = self.run.map(|r| r.phase);
        self.um = self.commands(store);
        if let Some(r) = &self.run {
            if Some(r.phase) != before {
                let pitch = self.pitch();
                log.event(&format!(
                    "t = {}: {} phase {:?} (model z = {:.3} m, theta = {:.2} deg, predicted final depth {:.3} m)",
                    t + h,
                    r.entry.name,
                    r.phase,
                    pitch[maneuver::Z],
                    pitch[maneuver::TH].to_degrees(),
                    r.predicted
                ));
            }
        }
        self.publish(store, t + h);
        Ok(Step::Done)
    }

    fn save(&self, out: &mut Writer) {
        out.f64s(&self.xm);
        out.f64s(&self.um);
        out.f64(self.y_origin);
        out.u32(self.last_trigger as u32);
        out.f64(self.x_origin);
        out.f64(self.t0.unwrap_or(f64::NAN));
        match &self.run {
            None => out.u8(0),
            Some(r) => {
                out.u8(1);
                out.u32(r.entry.id as u32);
                out.u8(r.phase as u8);
                out.f64(r.target);
                out.f64(r.predicted);
            }
        }
    }

    fn restore(&mut self, _: &Store, input: &mut Reader) -> Result<(), String> {
        input.f64s(&mut self.xm)?;
        input.f64s(&mut self.um)?;
        self.y_origin = input.f64()?;
        self.last_trigger = input.u32()? as i32;
        self.x_origin = input.f64()?;
        self.t0 = Some(input.f64()?).filter(|t| !t.is_nan());
        self.run = match input.u8()? {
            0 => None,
            _ => {
                let id = input.u32()? as i32;
                let entry = *maneuver::lookup(id).ok_or("bad maneuver in FMU state")?;
                let phase = Phase::from_i32(input.u8()? as i32).ok_or("bad phase in FMU state")?;
                Some(Run {
                    entry,
                    phase,
                    target: input.f64()?,
                    predicted: input.f64()?,
                })
            }
        };
        Ok(())
    }
}

fmi2::export_fmu!(Mfc);
fmi3::export_fmu!(Mfc);

#[cfg(test)]
mod tests {
    use super::*;

    /// `rows_times` is each row's own `Iterator::sum`, to the bit: signed zeros, round-off
    /// that depends on the order, and rows of zeros included.
    #[test]
    fn rows_times_is_each_rows_sum_to_the_bit() {
        let x: [f64; 7] = [1e16, 1.0, -1e16, -0.0, 3.0, 0.1, -0.0];
        // Row 3's products are all -0, so its sum is -0 only from a start of -0.
        let m: Vec<[f64; 4]> = (0..x.len())
            .map(|j| {
                let z = if x[j].is_sign_negative() { 0.0 } else { -0.0 };
                let j = j as f64;
                [(j - 3.0) * 0.7, -0.0, 1.0 / (j + 1.0), z]
            })
            .collect();
        let got = rows_times(&m, &x);
        for (r, &got) in got.iter().enumerate() {
            let sum: f64 = m.iter().zip(&x).map(|(c, xj)| c[r] * xj).sum();
            assert_eq!(got.to_bits(), sum.to_bits(), "row {r}: {got} vs {sum}");
        }
        assert!(got[3].is_sign_negative(), "a row of -0 products is -0");
    }
}

/// The tests in `tests/it` run in this crate's unit-test build (`autotests = false`), so the
/// crate has one test binary although the test above reads private state; in them,
/// `auv_mfc::` names this crate.
#[cfg(test)]
extern crate self as auv_mfc;
#[cfg(test)]
#[path = "../tests/it/main.rs"]
mod it;
