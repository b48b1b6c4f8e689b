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
//! The communication step may be `Ts` or `Ts/k` (outputs hold between sample instants); a step
//! that would jump over a sample instant is refused with fmi2Error.
//!
//! # Units
//!
//! Interface SI; design quantities in design units (see [`variables`]): `y = depth_gain ·
//! depth_meas / length_unit`, `r = depth_gain · z_ref / length_unit`, `ẑ [m] = length_unit · ẑ`.

pub mod variables;

use auv_design::autopilot::lqg::{self as design, Design, Gains, Model as DesignModel, Spec};
use fmi2::sampling::SampleClock;
use fmi2::{Experiment, Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use variables::*;

/// One instance: the design in use and the estimator state.
#[derive(Clone)]
pub struct LqgAutopilot {
    design: Option<Design>,
    spec: Option<Spec>,
    /// `[q̂ θ̂ ẑ ŵ]` in design units.
    xi: [f64; 4],
    /// Command applied since the last sample instant (saturated), and the pending one.
    u: f64,
    /// Sample instants processed since the first communication point.
    clock: SampleClock,
    length_unit: f64,
    depth_gain: f64,
}

fn name(vr: Vr) -> &'static str {
    VARIABLES[vr as usize].name
}

fn finite(store: &Store, vr: Vr) -> Result<f64, String> {
    let x = store.real(vr);
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("parameter {} = {x} must be finite", name(vr)))
    }
}

fn positive(store: &Store, vr: Vr) -> Result<f64, String> {
    let x = store.real(vr);
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!("parameter {} = {x} must be positive", name(vr)))
    }
}

/// The design model and spec from the store. The design functions check them
/// ([`design::validate`], the messages `auv-cosim design lqg` prints too).
pub fn read_design_inputs(store: &Store) -> Result<(DesignModel, Spec), String> {
    let lu = positive(store, LENGTH_UNIT)?;
    let model = match store.integer(MODEL_FORM) {
        1 => {
            let speed = positive(store, SPEED)? / lu;
            let length = positive(store, HULL_LENGTH)? / lu;
            let iyy = positive(store, IYY)?;
            DesignModel::seed001(finite(store, MQ)?, finite(store, MD)?, iyy, length, speed)
        }
        2 => DesignModel {
            ac: std::array::from_fn(|i| {
                std::array::from_fn(|j| store.real(AC + (3 * i + j) as Vr))
            }),
            bc: std::array::from_fn(|i| store.real(BC + i as Vr)),
        },
        k => return Err(format!("parameter model_form = {k} must be 1 or 2")),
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
    Ok((model, spec))
}

/// The design the store asks for: computed, or the explicit gains checked against the model.
pub fn design_from_store(store: &Store) -> Result<(Design, Spec), String> {
    let (model, spec) = read_design_inputs(store)?;
    let d = if store.boolean(EXPLICIT_GAINS) {
        let given: [f64; 13] = std::array::from_fn(|i| store.real(GIVEN_K_1 + i as Vr));
        design::check(&model, &spec, Gains::from_array(&given))
    } else {
        design::design(&model, &spec)
    }
    .map_err(|e| e.to_string())?;
    Ok((d, spec))
}

impl LqgAutopilot {
    fn design(&self) -> &Design {
        self.design.as_ref().expect("initialized")
    }

    /// `u = sat(−K x̂ − M ŵ + N r)`.
    fn control(&self, store: &Store) -> f64 {
        let g = &self.design().gains;
        let r = self.depth_gain * store.real(Z_REF) / self.length_unit;
        let x = &self.xi;
        let u = -(g.k[0] * x[0] + g.k[1] * x[1] + g.k[2] * x[2]) - g.m * x[3] + g.n * r;
        let max = store.real(DELTA_MAX);
        u.clamp(-max, max)
    }

    /// One observer update with the measurements at a sample instant.
    fn observe(&mut self, store: &Store) {
        let d = self.design.as_ref().expect("initialized");
        let spec = self.spec.as_ref().expect("initialized");
        let g = &d.gains;
        let x = self.xi;
        let ez =
            self.depth_gain * store.real(DEPTH_MEAS) / self.length_unit - spec.depth_gain * x[2];
        let eq = if spec.pitch_rate.is_some() {
            store.real(PITCH_RATE_MEAS) - x[0]
        } else {
            0.0
        };
        let w = if spec.disturbance_observer { x[3] } else { 0.0 };
        let mut next = [0.0; 4];
        for (i, n) in next.iter_mut().enumerate().take(3) {
            *n = (0..3).map(|j| d.ad[(i, j)] * x[j]).sum::<f64>() + d.bd[(i, 0)] * (self.u + w);
        }
        next[3] = w;
        for (i, n) in next.iter_mut().enumerate() {
            if i == 3 && !spec.disturbance_observer {
                break;
            }
            *n += g.l[i][0] * ez + g.l[i][1] * eq;
        }
        self.xi = next;
    }

    fn publish(&self, store: &mut Store) {
        let ratio = store.real(BOW_PLANE_RATIO);
        store.set_real(DELTA_S_CMD, self.u);
        store.set_real(DELTA_BP_CMD, ratio * self.u);
        store.set_real(DELTA_BS_CMD, ratio * self.u);
        store.set_real(Q_HAT, self.xi[0]);
        store.set_real(THETA_HAT, self.xi[1]);
        store.set_real(Z_HAT, self.xi[2] * self.length_unit);
        store.set_real(DISTURBANCE_HAT, self.xi[3]);
    }
}

impl Model for LqgAutopilot {
    const INFO: ModelInfo = ModelInfo {
        model_name: "LqgAutopilot",
        model_identifier: "LqgAutopilot",
        description: "Seed 001 discrete depth autopilot: LQR u = -K x_hat - M w_hat + N r, state observer from depth (optionally pitch rate), disturbance observer, dive-plane saturation; gains designed at initialization",
        default_experiment: Experiment { start_time: 0.0, stop_time: 20.0, step_size: 0.2 },
        can_handle_variable_communication_step_size: true,
        provides_directional_derivative: false,
    };
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn new(_store: &Store) -> Self {
        LqgAutopilot {
            design: None,
            spec: None,
            xi: [0.0; 4],
            u: 0.0,
            clock: SampleClock::default(),
            length_unit: 1.0,
            depth_gain: 1.0,
        }
    }

    fn initialize(&mut self, store: &mut Store, _log: &Logger) -> Result<(), String> {
        positive(store, DELTA_MAX)?;
        finite(store, BOW_PLANE_RATIO)?;
        let (d, spec) = design_from_store(store)?;
        for (i, x) in d.gains.to_array().iter().enumerate() {
            store.set_real(K_1 + i as Vr, *x);
        }
        for i in 0..3 {
            for j in 0..3 {
                store.set_real(AD + (3 * i + j) as Vr, d.ad[(i, j)]);
            }
            store.set_real(BD + i as Vr, d.bd[(i, 0)]);
        }
        self.length_unit = store.real(LENGTH_UNIT);
        self.depth_gain = store.real(DEPTH_GAIN);
        self.design = Some(d);
        self.spec = Some(spec);
        self.xi = [
            0.0,
            0.0,
            finite(store, Z_HAT_START)? / self.length_unit,
            0.0,
        ];
        self.clock = SampleClock::default();
        self.u = 0.0;
        self.u = self.control(store);
        self.publish(store);
        Ok(())
    }

    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        _log: &Logger,
    ) -> Result<Step, String> {
        if self.design.is_none() {
            // Restored from serialized FMU state: the design is a function of the store.
            let (d, spec) = design_from_store(store)?;
            self.length_unit = store.real(LENGTH_UNIT);
            self.depth_gain = store.real(DEPTH_GAIN);
            self.design = Some(d);
            self.spec = Some(spec);
        }
        let tick = self.clock.tick(t, h, store.real(SAMPLE_TIME))?;
        if tick.sample {
            self.observe(store);
            self.u = self.control(store);
        }
        // The new command appears at the next sample instant; outputs hold until then.
        if tick.publish {
            self.publish(store);
        }
        Ok(Step::Done)
    }

    fn save(&self, out: &mut Writer) {
        out.f64s(&self.xi);
        out.f64(self.u);
        self.clock.save(out);
    }

    fn restore(&mut self, input: &mut Reader) -> Result<(), String> {
        input.f64s(&mut self.xi)?;
        self.u = input.f64()?;
        self.clock = SampleClock::restore(input)?;
        Ok(())
    }
}

fmi2::export_fmu!(LqgAutopilot);
