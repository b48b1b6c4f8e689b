//! The `HeadingAutopilot` FMU: seed 001 ch. V's steering model (sway/yaw, `x = [v r ψ]`,
//! `ψ̇ = r`) with an observer that needs only the yaw-rate gyro and the compass, and a discrete
//! LQR on the rudder.
//!
//! The design at initialization is [`auv_design::autopilot::heading::design`] (ZOH, discrete
//! LQR, steady-state Kalman predictor from `yaw_rate_meas` and `heading_meas`; the sway velocity
//! `v` is reconstructed), the function `auv-cosim design lqg` calls too. The timing is that of
//! `LqgAutopilot`: the predictor `x̂_{k+1} = Ad x̂_k + Bd u_k + L (y_k − C x̂_k)` runs at each
//! sample instant, `u_{k+1}` is published at `t_{k+1}`, outputs have no direct feedthrough, and
//! a communication step of any length runs the sample instants inside it.

pub mod variables;

use auv_design::autopilot::heading::{self as design, Design, Model as DesignModel, Spec};
use auv_numerics::angle::wrap;
use fmi2::cache::ByParameters;
use fmi2::sampling::{ObserverState, SampleClock, Sampled};
use fmi2::{Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use variables::*;

/// The design the store asks for; errors name the parameter.
pub fn design_from_store(store: &Store) -> Result<Design, String> {
    let model = DesignModel {
        a: std::array::from_fn(|i| std::array::from_fn(|j| store.real(AC + (2 * i + j) as Vr))),
        b: std::array::from_fn(|i| store.real(AC + (4 + i) as Vr)),
    };
    let spec = Spec {
        sample_time: store.real(SAMPLE_TIME),
        q: std::array::from_fn(|i| store.real(Q_1 + i as Vr)),
        r: store.real(Q_1 + 3),
        w: std::array::from_fn(|i| store.real(Q_1 + (4 + i) as Vr)),
        v: std::array::from_fn(|i| store.real(Q_1 + (7 + i) as Vr)),
    };
    design::design(&model, &spec).map_err(|e| e.to_string())
}

#[derive(Clone)]
pub struct HeadingAutopilot {
    /// Recomputed only when a parameter changed (initialization runs on every read in
    /// Initialization Mode).
    design: ByParameters<Design>,
    /// `x̂ = [v̂ r̂ ψ̂]`, the rudder command, the clock.
    state: ObserverState<3>,
}

impl HeadingAutopilot {
    fn control(&self, store: &Store) -> f64 {
        let k = &self.design.get().expect("initialized").k;
        let x = &self.state.x;
        let e = wrap(x[2] - store.real(PSI_REF));
        let u = -(k[0] * x[0] + k[1] * x[1] + k[2] * e);
        let max = store.real(DELTA_MAX);
        u.clamp(-max, max)
    }

    fn observe(&mut self, store: &Store) {
        let d = self.design.get().expect("initialized");
        let x = self.state.x;
        let er = store.real(YAW_RATE_MEAS) - x[1];
        let ep = wrap(store.real(HEADING_MEAS) - x[2]);
        self.state.x = std::array::from_fn(|i| {
            (0..3).map(|j| d.ad[(i, j)] * x[j]).sum::<f64>()
                + d.bd[(i, 0)] * self.state.u
                + d.l[i][0] * er
                + d.l[i][1] * ep
        });
    }
}

impl Sampled for HeadingAutopilot {
    fn clock(&mut self) -> &mut SampleClock {
        &mut self.state.clock
    }

    fn sample(&mut self, store: &Store, _ts: f64) {
        self.observe(store);
        self.state.u = self.control(store);
    }

    fn publish(&self, store: &mut Store) {
        store.set_real(DELTA_R_CMD, self.state.u);
        for i in 0..3 {
            store.set_real(V_HAT + i as Vr, self.state.x[i]);
        }
    }
}

impl Model for HeadingAutopilot {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    const STATE_VERSION: u32 = 1;

    fn new(_store: &Store) -> Self {
        HeadingAutopilot {
            design: ByParameters::default(),
            state: ObserverState::start([0.0; 3]),
        }
    }

    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String> {
        let mut designed = false;
        let d = self.design.get_or_try(VARIABLES, store, |store| {
            designed = true;
            design_from_store(store)
        })?;
        if designed {
            log.event(&format!(
                "HeadingAutopilot designed: K = {:?}, L = {:?}",
                d.k, d.l
            ));
        }
        for i in 0..3 {
            store.set_real(K_1 + i as Vr, d.k[i]);
            for j in 0..2 {
                store.set_real(K_1 + 3 + (2 * i + j) as Vr, d.l[i][j]);
            }
        }
        self.state = ObserverState::start([0.0, 0.0, store.real(PSI_HAT_START)]);
        self.state.u = self.control(store);
        self.publish(store);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, _: &Logger) -> Result<Step, String> {
        // Parameters are fixed after initialization: only a restored instance has no design.
        if self.design.get().is_none() {
            self.design
                .get_or_try(VARIABLES, store, design_from_store)?;
        }
        let ts = store.real(SAMPLE_TIME);
        Ok(Sampled::step(self, store, t, h, ts))
    }

    fn save(&self, out: &mut Writer) {
        self.state.save(out);
    }

    fn restore(&mut self, input: &mut Reader) -> Result<(), String> {
        self.state = ObserverState::restore(input)?;
        Ok(())
    }
}

fmi2::export_fmu!(HeadingAutopilot);
fmi3::export_fmu!(HeadingAutopilot);
