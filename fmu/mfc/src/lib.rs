//! The `ModelFollowingAutopilot` FMU: seed 000's (Boncal 1987) LQR model-following maneuvering
//! autopilot for NPS AUV II, `u_p = −(K3 x_p + K2 x_m + K1 u_m)` (eq. 4.21, 4.28).
//!
//! * [`design`]: the 19-state pitch-plane composite and its LQR gains, computed at
//!   initialization from the plant linearized at `model_speed`; with `design_states = 30` the
//!   full 30-state composite ([`design::design30`]): the reference model is the whole 12-state
//!   linearization (its extra states are the outputs `u_model v_model p_model r_model y_model
//!   phi_model psi_model`, and `x_model` adds its deviation from the nominal path), the model
//!   commands are all six inputs (the stored maneuvers command the planes; rudder, rpm and
//!   buoyancy commands stay 0), and the rudder row of `K` is fed back as `delta_r_cmd`. As in
//!   the 19-state design, the rpm and buoyancy rows are computed but not output (the plant's
//!   propeller runs at its own `n_cmd`). The maneuver logic predicts with the model's pitch plane
//!   `(w q z θ; δs δbp δbs)`, a block of the full model.
//! * [`maneuver`]: the bag of stored maneuvers (dive, rise) that generates the model commands.
//! * The reference model `(A_m, B_m)` (`w q z θ`; `δs δbp δbs`) integrates at the FMU's
//!   communication step with its exact ZOH (computed once per distinct step size), so a step of
//!   any length costs one ZOH; a step whose ZOH overflows (e.g. h = 1e308 s) is refused with
//!   fmi2Discard before anything changes, and a step that does not advance time (h below the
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
//! rest). `K` has zero columns at `x y ψ` (unobservable, see [`design`]).

pub mod design;
pub mod maneuver;
pub mod variables;

use std::sync::Arc;

use auv_design::{zoh, DMatrix, ZohError};
use fmi2::{Experiment, Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use maneuver::{ModelData, Phase, Run, Settings};
use npsauv::{Actuators, Plant, RigidBodySigns, Vehicle};
use variables::*;

/// Step of the pull-out predictor [s].
pub const PREDICTOR_STEP: f64 = 0.05;

/// The parameters the design depends on (the cache key).
#[derive(Clone, Copy, PartialEq, Debug)]
struct Key {
    speed: f64,
    signs: i32,
    weights: [f64; 9],
    penalty: i32,
    /// `design_states` (19 or 30) and the 30-state extra weights `q_u q_v q_p q_r q_phi`.
    states: i32,
    extra: [f64; 5],
}

/// What initialization computes.
struct Designed {
    key: Key,
    design: design::Design,
    model: ModelData,
    /// The rows of K the FMU outputs: the planes (19), rudder and planes (30), each over all
    /// composite columns.
    k: Vec<Vec<f64>>,
    rows: Vec<usize>,
}

/// A cached ZOH of the full (12-state, 6-input) model: (step, Ad, Bd).
type Zoh30 = (f64, DMatrix<f64>, DMatrix<f64>);

/// A cached ZOH of the model: (step, Ad, Bd).
type Zoh = (f64, [[f64; 4]; 4], [[f64; 3]; 4]);

#[derive(Clone)]
pub struct Mfc {
    designed: Option<Arc<Designed>>,
    /// ZOH of the model at the last communication step: (h, Ad, Bd).
    zoh: Option<Zoh>,
    xm: [f64; 4],
    um: [f64; 3],
    /// The full model's 12 states (30-state design only; zero otherwise). Its `w q z θ` are `xm`.
    xf: [f64; 12],
    zoh30: Option<Zoh30>,
    y_origin: f64,
    run: Option<Run>,
    last_trigger: i32,
    x_origin: f64,
    /// Time of the first step (origin of the model's nominal path).
    t0: Option<f64>,
}

fn key(store: &Store) -> Key {
    Key {
        speed: store.real(MODEL_SPEED),
        signs: store.integer(RIGID_BODY_SIGNS),
        weights: std::array::from_fn(|i| store.real(Q_W + i as Vr)),
        penalty: store.integer(CONTROL_PENALTY),
        states: store.integer(DESIGN_STATES),
        extra: std::array::from_fn(|i| store.real(Q_U + i as Vr)),
    }
}

fn to4x4(m: &DMatrix<f64>) -> [[f64; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}
fn to4x3(m: &DMatrix<f64>) -> [[f64; 3]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

/// The design of `k`; the layer has checked each parameter against the
/// table (positive speed and input weights, state weights not negative,
/// `rigid_body_signs` and `control_penalty` 1 or 2, `design_states` 19 or 30).
fn build(k: &Key) -> Result<Designed, String> {
    let mut vehicle = Vehicle::nps_auv_ii();
    vehicle.rigid_body = if k.signs == 1 {
        RigidBodySigns::Mss
    } else {
        RigidBodySigns::Dtnsrdc
    };
    let mut actuators = Actuators::default();
    // The linearization needs the operating rpm below the limit; the autopilot does not
    // command rpm, so lift the limit out of the way for high model speeds.
    actuators.limits[4] = f64::INFINITY;
    let plant = Plant::new(vehicle, actuators)?;
    let w = &k.weights;
    let weights = design::Weights {
        w: w[0],
        q: w[1],
        z: w[2],
        theta: w[3],
        r: [w[4], w[5], w[6], w[6], w[7], w[8]],
    };
    let penalty = if k.penalty == 1 {
        design::Penalty::Input
    } else {
        design::Penalty::Deviation
    };
    let d = if k.states == 30 {
        let e = &k.extra;
        let extra = design::ExtraWeights {
            u: e[0],
            v: e[1],
            p: e[2],
            r: e[3],
            phi: e[4],
        };
        design::design30(&plant, k.speed, &weights, &extra, penalty)?
    } else {
        design::design(&plant, k.speed, &weights, penalty)?
    };
    let am = &d.pitch_model.a;
    let bm = &d.pitch_model.b;
    let (ad, bd) = zoh(am, bm, PREDICTOR_STEP)
        .map_err(|e| format!("the ZOH of the reference model at the predictor step: {e}"))?;
    let model = ModelData {
        a: to4x4(am),
        b: to4x3(bm),
        ad: to4x4(&ad),
        bd: to4x3(&bd),
        dt: PREDICTOR_STEP,
    };
    let rows: Vec<usize> = if d.states == design::N30 {
        vec![0, 1, 2, 3]
    } else {
        auv_design::linearize::PITCH_INPUTS.to_vec()
    };
    let kk = rows
        .iter()
        .map(|&r| (0..d.states).map(|j| d.k[(r, j)]).collect())
        .collect();
    Ok(Designed {
        key: *k,
        design: d,
        model,
        k: kk,
        rows,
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
    /// Design for the parameters in the store unless the design at hand is
    /// for them already. Also runs on the first step of an instance restored
    /// from serialized FMU state, which carries no design.
    fn ensure_designed(&mut self, store: &Store, log: &Logger) -> Result<(), String> {
        let k = key(store);
        if self.designed.as_ref().is_none_or(|d| d.key != k) {
            let d = build(&k)?;
            log.event(&format!(
                "ModelFollowingAutopilot designed at {} m/s: Riccati residual {:.2e} ({}-state gain rows {:.2e}), max closed-loop real part {:.4} 1/s",
                k.speed,
                d.design.states,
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

    /// The six model commands `δr δs δbp δbs n δB` (the maneuvers command the planes).
    fn um6(&self) -> [f64; 6] {
        [0.0, self.um[0], self.um[1], self.um[2], 0.0, 0.0]
    }

    /// Plane commands (and, 30-state, the rudder command) from the plant states in the store
    /// and the model: `(rudder, planes)`.
    fn plane_commands(&self, store: &Store) -> (f64, [f64; 3]) {
        let limit = store.real(PLANE_LIMIT);
        if !store.boolean(FEEDBACK_ENABLED) {
            return (0.0, self.um.map(|v| v.clamp(-limit, limit)));
        }
        let d = self.designed();
        let feedforward = d.design.penalty == design::Penalty::Deviation;
        if d.design.states == design::N30 {
            let mut x = [0.0; design::N30];
            for (i, xi) in x.iter_mut().enumerate().take(design::NP) {
                *xi = store.real(U + i as Vr);
            }
            x[0] -= d.key.speed;
            x[design::NP..2 * design::NP].copy_from_slice(&self.xf);
            let um = self.um6();
            x[2 * design::NP..].copy_from_slice(&um);
            let out: Vec<f64> = d
                .rows
                .iter()
                .zip(&d.k)
                .map(|(&row, k)| {
                    let ff = if feedforward { um[row] } else { 0.0 };
                    let v: f64 = ff - (0..design::N30).map(|j| k[j] * x[j]).sum::<f64>();
                    v.clamp(-limit, limit)
                })
                .collect();
            return (out[0], [out[1], out[2], out[3]]);
        }
        let mut x = [0.0; design::N];
        for (i, xi) in x.iter_mut().enumerate().take(design::NP) {
            *xi = store.real(U + i as Vr);
        }
        x[0] -= d.key.speed;
        x[design::NP..design::NP + design::NM].copy_from_slice(&self.xm);
        x[design::NP + design::NM..].copy_from_slice(&self.um);
        (
            0.0,
            std::array::from_fn(|i| {
                let ff = if feedforward { self.um[i] } else { 0.0 };
                let v: f64 = ff - (0..design::N).map(|j| d.k[i][j] * x[j]).sum::<f64>();
                v.clamp(-limit, limit)
            }),
        )
    }

    fn publish(&self, store: &mut Store, t: f64) {
        let (rudder, up) = self.plane_commands(store);
        for (i, &v) in up.iter().enumerate() {
            store.set_real(DELTA_S_CMD + i as Vr, v);
        }
        store.set_real(DELTA_R_CMD, rudder);
        let speed = self.designed().key.speed;
        let f = &self.xf;
        use npsauv::ix;
        store.set_real(U_MODEL, speed + f[ix::U]);
        store.set_real(V_MODEL, f[ix::V]);
        store.set_real(P_MODEL, f[ix::P]);
        store.set_real(R_MODEL, f[ix::R]);
        store.set_real(Y_MODEL, self.y_origin + f[ix::Y]);
        store.set_real(PHI_MODEL, f[ix::PHI]);
        store.set_real(PSI_MODEL, f[ix::PSI]);
        store.set_real(DELTA_R_MODEL, 0.0);
        for (i, &v) in self.xm.iter().enumerate() {
            store.set_real(W_MODEL + i as Vr, v);
        }
        let x_nominal = self.x_origin + self.designed().key.speed * (t - self.t0.unwrap_or(t));
        store.set_real(
            X_MODEL,
            if self.designed().design.states == design::N30 {
                x_nominal + f[ix::X]
            } else {
                x_nominal
            },
        );
        for (i, &v) in self.um.iter().enumerate() {
            store.set_real(DELTA_S_MODEL + i as Vr, v);
        }
        let (pred, target, phase) = match &self.run {
            Some(r) => (r.predicted, r.target, r.phase),
            None => (self.xm[maneuver::Z], self.xm[maneuver::Z], Phase::Idle),
        };
        store.set_real(PREDICTED_DEPTH, pred);
        store.set_real(TARGET_DEPTH, target);
        store.set_real(MANEUVER_PHASE, phase as i32 as f64);
    }

    /// Fill the ZOH cache of the reference model for a step `h`: the full model (30-state
    /// design) or its pitch plane (19-state design). Computed once per distinct step size.
    fn prepare_zoh(&mut self, h: f64) -> Result<(), ZohError> {
        let d = Arc::clone(self.designed.as_ref().expect("designed at initialization"));
        let (a, b) = (&d.design.model.a, &d.design.model.b);
        if d.design.states == design::N30 {
            if !matches!(&self.zoh30, Some((hh, _, _)) if *hh == h) {
                let (ad, bd) = zoh(a, b, h)?;
                self.zoh30 = Some((h, ad, bd));
            }
        } else if !matches!(&self.zoh, Some((hh, _, _)) if *hh == h) {
            let (ad, bd) = zoh(a, b, h)?;
            self.zoh = Some((h, to4x4(&ad), to4x3(&bd)));
        }
        Ok(())
    }

    /// Advance the reference model over the step [`Mfc::prepare_zoh`] prepared, with the
    /// model commands held.
    fn advance_model(&mut self) {
        if self.designed().design.states == design::N30 {
            let (_, ad, bd) = self.zoh30.as_ref().expect("prepared for this step");
            let x = auv_design::DVector::from_column_slice(&self.xf);
            let u = auv_design::DVector::from_column_slice(&self.um6());
            let next = ad * x + bd * u;
            self.xf.copy_from_slice(next.as_slice());
            let ps = auv_design::linearize::PITCH_STATES;
            self.xm = std::array::from_fn(|i| self.xf[ps[i]]);
        } else {
            let (_, ad, bd) = self.zoh.as_ref().expect("prepared for this step");
            self.xm = maneuver::step(ad, bd, &self.xm, &self.um);
        }
    }

    fn commands(&mut self, store: &Store) -> [f64; 3] {
        let s = settings(store);
        let model = self.designed().model.clone();
        match &mut self.run {
            Some(r) => r.command(&model, &self.xm, &s),
            None => [0.0; 3],
        }
    }
}

impl Model for Mfc {
    const INFO: ModelInfo = ModelInfo {
        model_name: "ModelFollowingAutopilot",
        model_identifier: "ModelFollowingAutopilot",
        description: "Seed 000 (Boncal 1987) LQR model-following maneuvering autopilot for NPS AUV II: 19-state pitch-plane design (full 30-state design with design_states = 30), stored dive/rise maneuvers; SI units",
        default_experiment: Experiment { start_time: 0.0, stop_time: 60.0, step_size: 0.01 },
        can_handle_variable_communication_step_size: true,
        provides_directional_derivative: false,
    };
    const VARIABLES: &'static [Variable] = VARIABLES;
    const STATE_VERSION: u32 = 1;

    fn new(_store: &Store) -> Self {
        Mfc {
            designed: None,
            zoh: None,
            xm: [0.0; 4],
            um: [0.0; 3],
            xf: [0.0; 12],
            zoh30: None,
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
        let d = self.designed.clone().expect("designed above");
        let ds = &d.design;
        store.set_real(RICCATI_RESIDUAL, ds.residual);
        store.set_real(RICCATI_RESIDUAL + 1, ds.residual19);
        store.set_real(RICCATI_RESIDUAL + 2, ds.max_real_part());
        store.set_real(RICCATI_RESIDUAL + 3, ds.plant.rpm);
        store.set_real(RICCATI_RESIDUAL + 4, PREDICTOR_STEP);
        // The model without its integrators: w q θ (19); u v w p q r φ θ (30).
        let stable: &[usize] = if ds.states == design::N30 {
            &[0, 1, 2, 3, 4, 5, 9, 10]
        } else {
            &[0, 1, 3]
        };
        let ar = ds.model.a.select_rows(stable).select_columns(stable);
        let model_max = auv_design::eigenvalues(&ar)
            .ok_or("eigenvalues of the model did not converge")?
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max);
        if model_max >= 0.0 {
            return Err(format!(
                "the reference model's {} subsystem is not stable at model_speed = {} (max real part {model_max})",
                if ds.states == design::N30 { "u v w p q r phi theta" } else { "w q theta" },
                store.real(MODEL_SPEED)
            ));
        }
        store.set_real(RICCATI_RESIDUAL + 5, model_max);
        let (k3, k2, k1) = (ds.k3(), ds.k2(), ds.k1());
        for i in 0..3 {
            for j in 0..12 {
                store.set_real(K3_FIRST + (12 * i + j) as Vr, k3[(i, j)]);
            }
            for j in 0..4 {
                store.set_real(K2_FIRST + (4 * i + j) as Vr, k2[(i, j)]);
            }
            for j in 0..3 {
                store.set_real(K1_FIRST + (3 * i + j) as Vr, k1[(i, j)]);
            }
        }
        for (i, z) in ds.plant_poles.iter().enumerate() {
            store.set_real(POLE_FIRST + 2 * i as Vr, z.re);
            store.set_real(POLE_FIRST + 2 * i as Vr + 1, z.im);
        }
        store.set_real(STRUCTURAL_ZERO_POLES, design::FREE.len() as f64);
        store.set_real(
            APPLIED_MAX_POLE,
            ds.applied_max_real_part(&d.rows)
                .ok_or("eigenvalues of the applied closed loop did not converge")?,
        );
        // The reference model starts level, at rest, at the plant's depth.
        self.xm = [0.0, 0.0, store.real(U + 8), 0.0];
        self.um = [0.0; 3];
        self.xf = [0.0; 12];
        if ds.states == design::N30 {
            self.xf[npsauv::ix::Z] = self.xm[maneuver::Z];
        }
        self.zoh30 = None;
        self.y_origin = store.real(U + 7);
        self.run = None;
        self.zoh = None;
        self.last_trigger = store.integer(MANEUVER_START);
        self.x_origin = store.real(U + 6);
        self.t0 = None;
        self.publish(store, 0.0);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, log: &Logger) -> Result<Step, String> {
        self.ensure_designed(store, log)?;
        if h == 0.0 {
            return Ok(Step::Done);
        }
        // Before anything changes: a step whose ZOH overflows is refused.
        if let Err(e) = self.prepare_zoh(h) {
            return Ok(Step::Discard {
                reached: t,
                reason: format!(
                    "the ZOH of the reference model over a communication step of h = {h} s: {e}: use a shorter step"
                ),
            });
        }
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
            let run = Run::start(entry, &self.xm, change);
            log.event(&format!(
                "t = {t}: maneuver {id} ({}) started, ordered depth {:.3} m",
                entry.name, run.target
            ));
            self.run = Some(run);
            self.um = self.commands(store);
        }
        self.advance_model();
        let before = self.run.map(|r| r.phase);
        self.um = self.commands(store);
        if let Some(r) = &self.run {
            if Some(r.phase) != before {
                log.event(&format!(
                    "t = {}: {} phase {:?} (model z = {:.3} m, theta = {:.2} deg, predicted final depth {:.3} m)",
                    t + h,
                    r.entry.name,
                    r.phase,
                    self.xm[maneuver::Z],
                    self.xm[maneuver::TH].to_degrees(),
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
        out.f64s(&self.xf);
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

    fn restore(&mut self, input: &mut Reader) -> Result<(), String> {
        input.f64s(&mut self.xm)?;
        input.f64s(&mut self.um)?;
        input.f64s(&mut self.xf)?;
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
