//! The `ModelFollowingAutopilot` FMU: seed 000's (Boncal 1987) LQR model-following maneuvering
//! autopilot for NPS AUV II, `u_p = −(K3 x_p + K2 x_m + K1 u_m)` (eq. 4.21, 4.28).
//!
//! * [`design`]: the 19-state pitch-plane composite and its LQR gains, computed at
//!   initialization from the plant linearized at `model_speed`.
//! * [`maneuver`]: the bag of stored maneuvers (dive, rise) that generates the model commands.
//! * The reference model `(A_m, B_m)` (`w q z θ`; `δs δbp δbs`) integrates at the FMU's
//!   communication step with its exact ZOH (computed once per distinct step size).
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

use auv_design::zoh;
use auv_design::DMatrix;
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
}

/// What initialization computes.
struct Designed {
    key: Key,
    design: design::Design,
    model: ModelData,
    /// Plane rows of K: 3 × 19.
    k: [[f64; design::N]; 3],
}

/// A cached ZOH of the model: (step, Ad, Bd).
type Zoh = (f64, [[f64; 4]; 4], [[f64; 3]; 4]);

#[derive(Clone)]
pub struct Mfc {
    designed: Option<Arc<Designed>>,
    /// ZOH of the model at the last communication step: (h, Ad, Bd).
    zoh: Option<Zoh>,
    xm: [f64; 4],
    um: [f64; 3],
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
    }
}

fn to4x4(m: &DMatrix<f64>) -> [[f64; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}
fn to4x3(m: &DMatrix<f64>) -> [[f64; 3]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

fn build(k: &Key) -> Result<Designed, String> {
    if !(k.speed > 0.0 && k.speed.is_finite()) {
        return Err(format!(
            "parameter model_speed = {} must be positive",
            k.speed
        ));
    }
    let mut vehicle = Vehicle::nps_auv_ii();
    vehicle.rigid_body = match k.signs {
        1 => RigidBodySigns::Mss,
        2 => RigidBodySigns::Dtnsrdc,
        s => {
            return Err(format!(
                "parameter rigid_body_signs = {s} must be 1 (MSS) or 2 (DTNSRDC)"
            ))
        }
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
    let penalty = match k.penalty {
        1 => design::Penalty::Input,
        2 => design::Penalty::Deviation,
        p => {
            return Err(format!(
                "parameter control_penalty = {p} must be 1 (u_p, eq. 4.25) or 2 (u_p - u_m)"
            ))
        }
    };
    let d = design::design(&plant, k.speed, &weights, penalty)?;
    let am = &d.model.a;
    let bm = &d.model.b;
    let (ad, bd) = zoh(am, bm, PREDICTOR_STEP);
    let model = ModelData {
        a: to4x4(am),
        b: to4x3(bm),
        ad: to4x4(&ad),
        bd: to4x3(&bd),
        dt: PREDICTOR_STEP,
    };
    let rows = auv_design::linearize::PITCH_INPUTS;
    let kk = std::array::from_fn(|i| std::array::from_fn(|j| d.k[(rows[i], j)]));
    Ok(Designed {
        key: *k,
        design: d,
        model,
        k: kk,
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
                "ModelFollowingAutopilot designed at {} m/s: Riccati residual {:.2e} (19-state gain rows {:.2e}), max closed-loop real part {:.4} 1/s",
                k.speed,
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

    /// Plane commands from the plant states in the store and the model.
    fn plane_commands(&self, store: &Store) -> [f64; 3] {
        let limit = store.real(PLANE_LIMIT);
        if !store.boolean(FEEDBACK_ENABLED) {
            return self.um.map(|v| v.clamp(-limit, limit));
        }
        let d = self.designed();
        let mut x = [0.0; design::N];
        for (i, xi) in x.iter_mut().enumerate().take(design::NP) {
            *xi = store.real(U + i as Vr);
        }
        x[0] -= d.key.speed;
        x[design::NP..design::NP + design::NM].copy_from_slice(&self.xm);
        x[design::NP + design::NM..].copy_from_slice(&self.um);
        let feedforward = d.design.penalty == design::Penalty::Deviation;
        std::array::from_fn(|i| {
            let ff = if feedforward { self.um[i] } else { 0.0 };
            let v: f64 = ff - (0..design::N).map(|j| d.k[i][j] * x[j]).sum::<f64>();
            v.clamp(-limit, limit)
        })
    }

    fn publish(&self, store: &mut Store, t: f64) {
        let up = self.plane_commands(store);
        for (i, &v) in up.iter().enumerate() {
            store.set_real(DELTA_S_CMD + i as Vr, v);
        }
        for (i, &v) in self.xm.iter().enumerate() {
            store.set_real(W_MODEL + i as Vr, v);
        }
        store.set_real(
            X_MODEL,
            self.x_origin + self.designed().key.speed * (t - self.t0.unwrap_or(t)),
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
        description: "Seed 000 (Boncal 1987) LQR model-following maneuvering autopilot for NPS AUV II: 19-state pitch-plane design, stored dive/rise maneuvers; SI units",
        default_experiment: Experiment { start_time: 0.0, stop_time: 60.0, step_size: 0.01 },
        can_handle_variable_communication_step_size: true,
        provides_directional_derivative: false,
    };
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn new(_store: &Store) -> Self {
        Mfc {
            designed: None,
            zoh: None,
            xm: [0.0; 4],
            um: [0.0; 3],
            run: None,
            last_trigger: 0,
            x_origin: 0.0,
            t0: None,
        }
    }

    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String> {
        self.ensure_designed(store, log)?;
        let s = settings(store);
        for (name, v) in [
            ("plane_limit", s.plane_limit),
            ("dive_plane_angle", s.dive_plane_angle),
            ("pitch_limit", s.pitch_limit),
            ("pullout_angle", s.pullout_angle),
            ("pitch_tolerance", s.pitch_tolerance),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("parameter {name} = {v} must be positive"));
            }
        }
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
        let ar = ds
            .model
            .a
            .select_rows(&[0, 1, 3])
            .select_columns(&[0, 1, 3]);
        let model_max = auv_design::eigenvalues(&ar)
            .ok_or("eigenvalues of the model did not converge")?
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max);
        if model_max >= 0.0 {
            return Err(format!(
                "the reference model's w q theta subsystem is not stable at model_speed = {} (max real part {model_max})",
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
        // The reference model starts level, at rest, at the plant's depth.
        self.xm = [0.0, 0.0, store.real(U + 8), 0.0];
        self.um = [0.0; 3];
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
        let (ad, bd) = match self.zoh {
            Some((hh, ad, bd)) if hh == h => (ad, bd),
            _ => {
                let d = self.designed();
                let (ad, bd) = zoh(&d.design.model.a, &d.design.model.b, h);
                let (ad, bd) = (to4x4(&ad), to4x3(&bd));
                self.zoh = Some((h, ad, bd));
                (ad, bd)
            }
        };
        self.xm = maneuver::step(&ad, &bd, &self.xm, &self.um);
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
        for v in self.xm.iter().chain(&self.um) {
            out.f64(*v);
        }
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
        for i in 0..4 {
            self.xm[i] = input.f64()?;
        }
        for i in 0..3 {
            self.um[i] = input.f64()?;
        }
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
