//! The `LqgAutopilot` FMU: seed 001's model-based depth autopilot as a discrete-time FMU.
//!
//! Control law `u = −K x̂ − M ŵ + N r` (seed 001 eq. 4.2) with a state observer that rebuilds
//! pitch rate and pitch from the depth cell alone (optionally the pitch-rate gyro too) and a
//! disturbance observer `ŵ` (eq. 4.3–4.4); the gains come from
//! [`auv_design::autopilot::lqg`] at initialization (the function `auv-cosim design lqg` calls
//! too) and are exposed as calculatedParameters (or are given explicitly).
//!
//! # Timing
//!
//! The controller samples at `k·Ts` from the first communication point (`Ts = sample_time`).
//! At a sample instant `t_k` the step reads `depth_meas(t_k)` and `z_ref(t_k)`, updates the
//! one-step predictor `ξ_{k+1} = AO ξ_k + BO u_k + L (y_k − CO ξ_k)` and computes
//! `u_{k+1} = sat(−K x̂_{k+1} − M ŵ_{k+1} + N r_k)`, which is published at `t_{k+1}` (the end
//! of the step that reaches it). So the outputs depend on past inputs only (`dependencies=""`,
//! no algebraic loop with the plant) and the timing is exactly that of the discrete design.
//! The communication step may have any length (the clock of `fmi2::sampling`): a step runs every
//! sample instant inside it with the inputs as held over the step, and the outputs hold between
//! instants; a step spanning more than `fmi2::sampling::MAX_SAMPLES_PER_STEP` (10^5) instants is
//! refused with fmi2Discard before anything runs.
//!
//! # Units
//!
//! Interface SI; design quantities in design units (see [`variables`]): `y = depth_gain ·
//! depth_meas / length_unit`, `r = depth_gain · z_ref / length_unit`, `ẑ [m] = length_unit · ẑ`.

pub mod variables;

use auv_design::autopilot::lqg::{self as design, Design, Gains, Model as DesignModel, Spec};
use fmi2::observer::{Controller, Law, ObserverState};
use fmi2::{Logger, ModelInfo, Store, Variable, Vr};
use variables::*;

/// A design, the spec it met and the length unit of its design units.
pub struct Designed {
    pub design: Design,
    pub spec: Spec,
    pub length_unit: f64,
}

/// One instance: the design in use (recomputed only when a parameter changed: initialization
/// runs on every read in Initialization Mode) and `x̂ = [q̂ θ̂ ẑ ŵ]` in design units, the
/// (saturated) command applied since the last sample instant, and the clock of the sample
/// instants since the first communication point.
pub type LqgAutopilot = Controller<Depth, 4>;

/// The design model and spec from the store. The layer has checked each
/// parameter against the table (finite, positive, poles inside the unit
/// circle, `model_form` 1 or 2); what is left here relates several.
pub fn read_design_inputs(store: &Store) -> (DesignModel, Spec) {
    let lu = store.real(LENGTH_UNIT);
    let model = if store.integer(MODEL_FORM) == 1 {
        let speed = store.real(SPEED) / lu;
        let length = store.real(HULL_LENGTH) / lu;
        DesignModel::seed001(
            store.real(MQ),
            store.real(MD),
            store.real(IYY),
            length,
            speed,
        )
    } else {
        DesignModel {
            ac: std::array::from_fn(|i| {
                std::array::from_fn(|j| store.real(AC + (3 * i + j) as Vr))
            }),
            bc: std::array::from_fn(|i| store.real(BC + i as Vr)),
        }
    };
    let spec = Spec {
        sample_time: store.real(SAMPLE_TIME),
        b_scale: store.real(B_SCALE),
        depth_gain: store.real(DEPTH_GAIN),
        q: std::array::from_fn(|i| store.real(Q_1 + i as Vr)),
        r: store.real(R),
        poles: std::array::from_fn(|i| store.real(OBSERVER_POLE_1 + i as Vr)),
        disturbance_observer: store.boolean(USE_DISTURBANCE_OBSERVER),
        pitch_rate: store
            .boolean(USE_PITCH_RATE)
            .then(|| store.real(PITCH_RATE_WEIGHT)),
    };
    (model, spec)
}

/// The design the store asks for: computed, or the explicit gains checked against the model.
pub fn design_from_store(store: &Store) -> Result<Designed, String> {
    let (model, spec) = read_design_inputs(store);
    let design = if store.boolean(EXPLICIT_GAINS) {
        let given: [f64; 13] = std::array::from_fn(|i| store.real(GIVEN_K_1 + i as Vr));
        design::check(&model, &spec, Gains::from_array(&given))
    } else {
        design::design(&model, &spec)
    }
    .map_err(|e| e.to_string())?;
    Ok(Designed {
        design,
        spec,
        length_unit: store.real(LENGTH_UNIT),
    })
}

/// The depth law on its design: the state and disturbance observers, the control law and the
/// outputs.
pub struct Depth;

impl Law<4> for Depth {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    const SAMPLE_TIME: Vr = SAMPLE_TIME;
    type Design = Designed;

    fn design(store: &Store) -> Result<Designed, String> {
        design_from_store(store)
    }

    /// The gains and the discrete model `Ad`, `Bd` as calculated parameters;
    /// `ẑ₀ = z_hat_start` (in design units), the other estimates 0.
    fn initialize(designed: &Designed, _: bool, store: &mut Store, _: &Logger) -> [f64; 4] {
        let (d, length_unit) = (&designed.design, designed.length_unit);
        for (i, x) in d.gains.to_array().iter().enumerate() {
            store.set_real(K_1 + i as Vr, *x);
        }
        for i in 0..3 {
            for j in 0..3 {
                store.set_real(AD + (3 * i + j) as Vr, d.ad[(i, j)]);
            }
            store.set_real(BD + i as Vr, d.bd[(i, 0)]);
        }
        let z_hat = store.real(Z_HAT_START) / length_unit;
        [0.0, 0.0, z_hat, 0.0]
    }

    /// One observer update with the measurements at a sample instant.
    fn observe(designed: &Designed, state: &mut ObserverState<4>, store: &Store) {
        let Designed {
            design: d,
            spec,
            length_unit,
        } = designed;
        let g = &d.gains;
        let x = state.x;
        let ez = spec.depth_gain * store.real(DEPTH_MEAS) / length_unit - spec.depth_gain * x[2];
        let eq = if spec.pitch_rate.is_some() {
            store.real(PITCH_RATE_MEAS) - x[0]
        } else {
            0.0
        };
        let w = if spec.disturbance_observer { x[3] } else { 0.0 };
        let mut next = [0.0; 4];
        for (i, n) in next.iter_mut().enumerate().take(3) {
            *n = (0..3).map(|j| d.ad[(i, j)] * x[j]).sum::<f64>() + d.bd[(i, 0)] * (state.u + w);
        }
        next[3] = w;
        for (i, n) in next.iter_mut().enumerate() {
            if i == 3 && !spec.disturbance_observer {
                break;
            }
            *n += g.l[i][0] * ez + g.l[i][1] * eq;
        }
        state.x = next;
    }

    /// `u = sat(−K x̂ − M ŵ + N r)`.
    fn control(designed: &Designed, state: &ObserverState<4>, store: &Store) -> f64 {
        let Designed {
            design,
            spec,
            length_unit,
        } = designed;
        let g = &design.gains;
        let r = spec.depth_gain * store.real(Z_REF) / length_unit;
        let x = &state.x;
        let u = -(g.k[0] * x[0] + g.k[1] * x[1] + g.k[2] * x[2]) - g.m * x[3] + g.n * r;
        let max = store.real(DELTA_MAX);
        u.clamp(-max, max)
    }

    fn publish(designed: &Designed, state: &ObserverState<4>, store: &mut Store) {
        let ratio = store.real(BOW_PLANE_RATIO);
        let ObserverState { x, u, .. } = *state;
        store.set_real(DELTA_S_CMD, u);
        store.set_real(DELTA_BP_CMD, ratio * u);
        store.set_real(DELTA_BS_CMD, ratio * u);
        store.set_real(Q_HAT, x[0]);
        store.set_real(THETA_HAT, x[1]);
        store.set_real(Z_HAT, x[2] * designed.length_unit);
        store.set_real(DISTURBANCE_HAT, x[3]);
    }
}

fmi2::export_fmu!(LqgAutopilot);
fmi3::export_fmu!(LqgAutopilot);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2::Model;

    /// Initialization runs on every read in Initialization Mode: the Riccati
    /// design is solved again only when a parameter changed.
    #[test]
    fn reads_in_initialization_mode_reuse_the_design() {
        let log = Logger::new(None, std::ptr::null_mut(), "lqg", false);
        let mut store = Store::from_table(VARIABLES);
        let mut m = LqgAutopilot::new(&store);
        m.initialize(&mut store, &log).unwrap();
        // A copy holds the first design alive, so its address cannot be reused.
        let first = m.clone();
        let same = |m: &LqgAutopilot| std::ptr::eq(first.design(), m.design());
        m.initialize(&mut store, &log).unwrap();
        assert!(same(&m));
        store.set_real(R, 2.0 * store.real(R));
        m.initialize(&mut store, &log).unwrap();
        assert!(!same(&m), "R changed: designed again");
        assert_ne!(first.design().design.gains.k, m.design().design.gains.k);
    }
}

/// The tests in `tests/it` run in this crate's unit-test build (`autotests = false`), so the
/// crate has one test binary although the test above reads private state; in them,
/// `auv_lqg::` names this crate.
#[cfg(test)]
extern crate self as auv_lqg;
#[cfg(test)]
#[path = "../tests/it/main.rs"]
mod it;
