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
use fmi2::observer::{Controller, Law, ObserverState};
use fmi2::{Logger, ModelInfo, Store, Variable, Vr};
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

/// The steering law on its design: observer, control law and outputs.
pub struct Steering;

impl Law<3> for Steering {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    const SAMPLE_TIME: Vr = SAMPLE_TIME;
    type Design = Design;

    fn design(store: &Store) -> Result<Design, String> {
        design_from_store(store)
    }

    /// The gains `K` and `L` as calculated parameters; `ψ̂₀ = psi_hat_start`.
    fn initialize(d: &Design, computed: bool, store: &mut Store, log: &Logger) -> [f64; 3] {
        if computed {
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
        [0.0, 0.0, store.real(PSI_HAT_START)]
    }

    /// The predictor from the yaw-rate gyro and the compass (the heading error wrapped).
    fn observe(d: &Design, state: &mut ObserverState<3>, store: &Store) {
        let x = state.x;
        let er = store.real(YAW_RATE_MEAS) - x[1];
        let ep = wrap(store.real(HEADING_MEAS) - x[2]);
        state.x = std::array::from_fn(|i| {
            (0..3).map(|j| d.ad[(i, j)] * x[j]).sum::<f64>()
                + d.bd[(i, 0)] * state.u
                + d.l[i][0] * er
                + d.l[i][1] * ep
        });
    }

    /// `δr = sat(−K₁ v̂ − K₂ r̂ − K₃ wrap(ψ̂ − ψ_ref))`.
    fn control(d: &Design, state: &ObserverState<3>, store: &Store) -> f64 {
        let (k, x) = (&d.k, &state.x);
        let e = wrap(x[2] - store.real(PSI_REF));
        let u = -(k[0] * x[0] + k[1] * x[1] + k[2] * e);
        let max = store.real(DELTA_MAX);
        u.clamp(-max, max)
    }

    fn publish(_: &Design, state: &ObserverState<3>, store: &mut Store) {
        store.set_real(DELTA_R_CMD, state.u);
        for i in 0..3 {
            store.set_real(V_HAT + i as Vr, state.x[i]);
        }
    }
}

/// One instance: the design and `x̂ = [v̂ r̂ ψ̂]`, the rudder command and the clock.
pub type HeadingAutopilot = Controller<Steering, 3>;

fmi2::export_fmu!(HeadingAutopilot);
fmi3::export_fmu!(HeadingAutopilot);
