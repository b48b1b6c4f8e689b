//! The `HeadingAutopilot` FMU: seed 001 ch. V's steering model (sway/yaw, `x = [v r ψ]`,
//! `ψ̇ = r`) with an observer that needs only the yaw-rate gyro and the compass, and a discrete
//! LQR on the rudder.
//!
//! Design at initialization (SI): ZOH of the continuous model at `sample_time`, `K` from
//! `dlqr(Ad, Bd, diag(Q_1..Q_3), R)`, and the observer gain `L` (3×2) as the steady-state
//! Kalman predictor gain, by duality `L = dlqr(Adᵀ, Cᵀ, diag(W), diag(V))ᵀ` with
//! `C = [[0 1 0], [0 0 1]]`; the sway velocity `v` is reconstructed. The timing is that of
//! `LqgAutopilot`: the predictor `x̂_{k+1} = Ad x̂_k + Bd u_k + L (y_k − C x̂_k)` runs at each
//! sample instant, `u_{k+1}` is published at `t_{k+1}`, outputs have no direct feedthrough, and
//! a communication step of any length runs the sample instants inside it.

pub mod variables;

use auv_design::{dlqr, eigenvalues, zoh, DMatrix};
use fmi2::sampling::{SampleClock, Sampled};
use fmi2::{Experiment, Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use std::f64::consts::PI;
use variables::*;

/// The heading design: discrete model and gains.
#[derive(Clone, Debug)]
pub struct Design {
    pub ad: DMatrix<f64>,
    pub bd: DMatrix<f64>,
    pub k: [f64; 3],
    /// Rows `v r ψ`, columns yaw-rate and heading innovations.
    pub l: [[f64; 2]; 3],
}

/// `x` wrapped into `(−π, π]`.
pub fn wrap(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(2.0 * PI) - PI;
    if y == -PI {
        PI
    } else {
        y
    }
}

/// Design from the continuous sway/yaw model `[[a11 a12] [a21 a22]]`, `[b1 b2]` (SI).
/// `weights` = `Q_1..Q_3, R, W_1..W_3, V_1, V_2`.
pub fn design(ac: [f64; 6], weights: [f64; 9], ts: f64) -> Result<Design, String> {
    let a = DMatrix::from_row_slice(3, 3, &[ac[0], ac[1], 0.0, ac[2], ac[3], 0.0, 0.0, 1.0, 0.0]);
    let b = DMatrix::from_row_slice(3, 1, &[ac[4], ac[5], 0.0]);
    let (ad, bd) = zoh(&a, &b, ts)
        .map_err(|e| format!("the ZOH of the model (Ac, Bc) at sample_time = {ts} s: {e}"))?;
    let q = DMatrix::from_diagonal(&auv_design::DVector::from_column_slice(&weights[..3]));
    let r = DMatrix::from_element(1, 1, weights[3]);
    let lqr = dlqr(&ad, &bd, &q, &r)
        .map_err(|e| format!("LQR on the model (Ac, Bc) with Q_1..Q_3, R failed: {e}"))?;
    if let Some(z) = lqr.poles.iter().find(|z| outside_unit_circle(z)) {
        return Err(format!(
            "the model (Ac, Bc) is not stabilizable with Q_1..Q_3, R: closed-loop pole {z:.4} is not inside the unit circle"
        ));
    }
    let c = DMatrix::from_row_slice(2, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    let w = DMatrix::from_diagonal(&auv_design::DVector::from_column_slice(&weights[4..7]));
    let v = DMatrix::from_diagonal(&auv_design::DVector::from_column_slice(&weights[7..9]));
    let kf = dlqr(&ad.transpose(), &c.transpose(), &w, &v)
        .map_err(|e| format!("observer (W_1..W_3, V_1, V_2): {e}"))?;
    let lmat = kf.k.transpose();
    let err = &ad - &lmat * &c;
    let poles = eigenvalues(&err).ok_or("observer eigenvalues failed")?;
    if let Some(z) = poles.iter().find(|z| outside_unit_circle(z)) {
        return Err(format!(
            "the observer (W_1..W_3, V_1, V_2) is not stable: pole {z:.4} is not inside the unit circle"
        ));
    }
    Ok(Design {
        k: [lqr.k[(0, 0)], lqr.k[(0, 1)], lqr.k[(0, 2)]],
        l: std::array::from_fn(|i| [lmat[(i, 0)], lmat[(i, 1)]]),
        ad,
        bd,
    })
}

/// The design the store asks for. The layer has checked each parameter
/// against the table (finite; weights not negative, `R`, `V_1`, `V_2` and
/// `sample_time` positive); the design reports what depends on several.
pub fn design_from_store(store: &Store) -> Result<Design, String> {
    let ac = std::array::from_fn(|i| store.real(AC + i as Vr));
    let weights = std::array::from_fn(|i| store.real(Q_1 + i as Vr));
    design(ac, weights, store.real(SAMPLE_TIME))
}

#[derive(Clone)]
pub struct HeadingAutopilot {
    design: Option<Design>,
    /// `[v̂ r̂ ψ̂]`.
    x: [f64; 3],
    u: f64,
    clock: SampleClock,
}

impl HeadingAutopilot {
    fn control(&self, store: &Store) -> f64 {
        let k = &self.design.as_ref().expect("initialized").k;
        let e = wrap(self.x[2] - store.real(PSI_REF));
        let u = -(k[0] * self.x[0] + k[1] * self.x[1] + k[2] * e);
        let max = store.real(DELTA_MAX);
        u.clamp(-max, max)
    }

    fn observe(&mut self, store: &Store) {
        let d = self.design.as_ref().expect("initialized");
        let x = self.x;
        let er = store.real(YAW_RATE_MEAS) - x[1];
        let ep = wrap(store.real(HEADING_MEAS) - x[2]);
        self.x = std::array::from_fn(|i| {
            (0..3).map(|j| d.ad[(i, j)] * x[j]).sum::<f64>()
                + d.bd[(i, 0)] * self.u
                + d.l[i][0] * er
                + d.l[i][1] * ep
        });
    }
}

impl Sampled for HeadingAutopilot {
    fn clock(&mut self) -> &mut SampleClock {
        &mut self.clock
    }

    fn sample(&mut self, store: &Store, _ts: f64) {
        self.observe(store);
        self.u = self.control(store);
    }

    fn publish(&self, store: &mut Store) {
        store.set_real(DELTA_R_CMD, self.u);
        for i in 0..3 {
            store.set_real(V_HAT + i as Vr, self.x[i]);
        }
    }
}

impl Model for HeadingAutopilot {
    const INFO: ModelInfo = ModelInfo {
        model_name: "HeadingAutopilot",
        model_identifier: "HeadingAutopilot",
        description: "Seed 001 ch. V steering autopilot: sway/yaw model, observer from yaw rate and heading, discrete LQR on the rudder",
        default_experiment: Experiment { start_time: 0.0, stop_time: 20.0, step_size: 0.2 },
        can_handle_variable_communication_step_size: true,
        provides_directional_derivative: false,
    };
    const VARIABLES: &'static [Variable] = VARIABLES;
    const STATE_VERSION: u32 = 1;

    fn new(_store: &Store) -> Self {
        HeadingAutopilot {
            design: None,
            x: [0.0; 3],
            u: 0.0,
            clock: SampleClock::default(),
        }
    }

    fn initialize(&mut self, store: &mut Store, _log: &Logger) -> Result<(), String> {
        let d = design_from_store(store)?;
        for i in 0..3 {
            store.set_real(K_1 + i as Vr, d.k[i]);
            for j in 0..2 {
                store.set_real(K_1 + 3 + (2 * i + j) as Vr, d.l[i][j]);
            }
        }
        self.design = Some(d);
        self.x = [0.0, 0.0, store.real(PSI_HAT_START)];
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
            self.design = Some(design_from_store(store)?);
        }
        let ts = store.real(SAMPLE_TIME);
        Ok(Sampled::step(self, store, t, h, ts))
    }

    fn save(&self, out: &mut Writer) {
        out.f64s(&self.x);
        out.f64(self.u);
        self.clock.save(out);
    }

    fn restore(&mut self, input: &mut Reader) -> Result<(), String> {
        input.f64s(&mut self.x)?;
        self.u = input.f64()?;
        self.clock = SampleClock::restore(input)?;
        Ok(())
    }
}

fmi2::export_fmu!(HeadingAutopilot);

/// Not strictly inside the unit circle (with a 1e-9 margin), or NaN.
fn outside_unit_circle(z: &auv_design::Complex<f64>) -> bool {
    let r = z.norm();
    r.is_nan() || r >= 1.0 - 1e-9
}
