//! `HeadingAutopilot`'s design (seed 001 ch. V): the FMU calls [`design`] at initialization,
//! `auv-cosim design lqg` on the AuvPlant's lateral linearization.
//!
//! Model `x = [v r ψ]`, `ψ̇ = r`, rudder input, SI: ZOH at the sample time, `K` from
//! `dlqr(Ad, Bd, diag(Q_1..Q_3), R)`, and the observer gain `L` (3×2) as the steady-state
//! Kalman predictor gain, by duality `L = dlqr(Adᵀ, Cᵀ, diag(W), diag(V))ᵀ` with
//! `C = [[0 1 0], [0 0 1]]` (yaw-rate gyro and compass; the sway velocity is reconstructed).

use super::{each, finite_model, in_domain, outside_unit_circle};
use super::{DesignError, InvalidParameter, POSITIVE, SAMPLE_TIME, WEIGHT};
use crate::{dlqr, eigenvalues, zoh, DMatrix, DVector};

/// Observer process-noise weights on `v r ψ` (the FMU's defaults of `W_1..W_3`).
pub const DEFAULT_W: [f64; 3] = [1e-4, 1e-4, 1e-6];
/// Measurement-noise weights of the yaw-rate gyro and the compass (defaults of `V_1`, `V_2`).
pub const DEFAULT_V: [f64; 2] = [1e-4, 1e-4];

/// The continuous sway/yaw model `[v̇ ṙ] = a [v r] + b δr` (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub a: [[f64; 2]; 2],
    pub b: [f64; 2],
}

/// Sample time and weights.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    pub sample_time: f64,
    /// LQR weights on `v r ψ` and the rudder.
    pub q: [f64; 3],
    pub r: f64,
    /// Observer weights: process noise on `v r ψ`, measurement noise on yaw rate and heading.
    pub w: [f64; 3],
    pub v: [f64; 2],
}

/// The heading design: discrete model and gains.
#[derive(Clone, Debug)]
pub struct Design {
    pub ad: DMatrix<f64>,
    pub bd: DMatrix<f64>,
    pub k: [f64; 3],
    /// Rows `v r ψ`, columns yaw-rate and heading innovations.
    pub l: [[f64; 2]; 3],
}

/// The inputs' domains, checked before every design: every entry of `Ac`, `Bc` finite, and
/// [`validate_spec`].
pub fn validate(model: &Model, spec: &Spec) -> Result<(), InvalidParameter> {
    finite_model(&model.a, &model.b)?;
    validate_spec(spec)
}

/// `sample_time ≥ 1 µs`, `Q_i, W_i ≥ 0`, `R, V_i > 0`.
pub fn validate_spec(spec: &Spec) -> Result<(), InvalidParameter> {
    in_domain("sample_time", spec.sample_time, SAMPLE_TIME)?;
    each("Q", &spec.q, WEIGHT)?;
    in_domain("R", spec.r, POSITIVE)?;
    each("W", &spec.w, WEIGHT)?;
    each("V", &spec.v, POSITIVE)?;
    Ok(())
}

fn diag(x: &[f64]) -> DMatrix<f64> {
    DMatrix::from_diagonal(&DVector::from_column_slice(x))
}

/// The gains; errors name the parameters at fault.
pub fn design(model: &Model, spec: &Spec) -> Result<Design, DesignError> {
    validate(model, spec)?;
    let [[a11, a12], [a21, a22]] = model.a;
    let a = DMatrix::from_row_slice(3, 3, &[a11, a12, 0.0, a21, a22, 0.0, 0.0, 1.0, 0.0]);
    let b = DMatrix::from_row_slice(3, 1, &[model.b[0], model.b[1], 0.0]);
    let (ad, bd) = zoh(&a, &b, spec.sample_time).map_err(|e| {
        format!(
            "the ZOH of the model (Ac, Bc) at sample_time = {} s: {e}",
            spec.sample_time
        )
    })?;
    let lqr = dlqr(
        &ad,
        &bd,
        &diag(&spec.q),
        &DMatrix::from_element(1, 1, spec.r),
    )
    .map_err(|e| format!("LQR on the model (Ac, Bc) with Q_1..Q_3, R failed: {e}"))?;
    if let Some(z) = lqr.poles.iter().find(|z| outside_unit_circle(z)) {
        return Err(DesignError::Failed(format!(
            "the model (Ac, Bc) is not stabilizable with Q_1..Q_3, R: closed-loop pole {z:.4} is not inside the unit circle"
        )));
    }
    let c = DMatrix::from_row_slice(2, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    let kf = dlqr(
        &ad.transpose(),
        &c.transpose(),
        &diag(&spec.w),
        &diag(&spec.v),
    )
    .map_err(|e| format!("observer (W_1..W_3, V_1, V_2): {e}"))?;
    let lmat = kf.k.transpose();
    let err = &ad - &lmat * &c;
    let poles = eigenvalues(&err).ok_or("observer eigenvalues failed")?;
    if let Some(z) = poles.iter().find(|z| outside_unit_circle(z)) {
        return Err(DesignError::Failed(format!(
            "the observer (W_1..W_3, V_1, V_2) is not stable: pole {z:.4} is not inside the unit circle"
        )));
    }
    Ok(Design {
        k: [lqr.k[(0, 0)], lqr.k[(0, 1)], lqr.k[(0, 2)]],
        l: std::array::from_fn(|i| [lmat[(i, 0)], lmat[(i, 1)]]),
        ad,
        bd,
    })
}
