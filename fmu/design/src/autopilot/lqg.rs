//! `LqgAutopilot`'s design, a pure function of its parameters (seed 001 ch. III, IV, VI): the
//! FMU calls [`design`] (or [`check`] for explicit gains) at initialization, `auv-cosim design
//! lqg` calls [`design`] on the AuvPlant's linearization.
//!
//! Model (design units, states `x = [q θ z]`, input the stern plane `δ`): `ẋ = Ac x + Bc δ`,
//! discretized by ZOH at the sample time, `Bd` scaled by `b_scale`; depth output
//! `y = C_z x`, `C_z = [0 0 depth_gain]`. A constant disturbance `w` enters like the input
//! (`E = Bd`, seed 001 eq. 4.1), so the augmented observer is
//! `ξ = [x̂; ŵ]`, `ξ⁺ = AO ξ + BO u + L (y − CO ξ)` and the control law
//! `u = −K x̂ − M ŵ + N r` (eq. 4.2) with `M = 1`.
//!
//! * `K`: discrete LQR on `(Ad, Bd)` with `Q = diag(Q_1..Q_3)`, `R`.
//! * `N = {C_z [I − (Ad − Bd K)]⁻¹ Bd}⁻¹` (eq. 3.10): `r = depth_gain · z_ref`.
//! * `L`: pole placement on `(AO, CO)` (poles 1..4), or on `(Ad, C_z)` (poles 1..3, `L_4 = 0`)
//!   without the disturbance observer. With the pitch-rate gyro the two innovations are combined
//!   as `(y_z − ŷ_z) + α (y_q − q̂)`: placing the poles for the combined output `C_z + α C_q`
//!   gives the 2-column gain `[l, α l]`, whose error dynamics have exactly the requested poles.

use super::{
    each, finite_model, in_domain, outside_unit_circle, DesignError, InvalidParameter,
    DISCRETE_POLE, FINITE, NONZERO, POSITIVE, SAMPLE_TIME, WEIGHT,
};
use crate::{dlqr, eigenvalues, place_observer, setpoint_gain, zoh, Complex, DMatrix, DVector};

/// The continuous design model `ẋ = Ac x + Bc δ`, `x = [q θ z]`, in design units.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub ac: [[f64; 3]; 3],
    pub bc: [f64; 3],
}

impl Model {
    /// Seed 001 eq. 3.4 (the POLE.MX / DISTPOLE.MX listings):
    /// `q̇ = MQ·U/(L·Iyy) q + MD·U²/(L²·Iyy) δ`, `θ̇ = q`, `ż = −U θ`; `U`, `L` in any one unit.
    pub fn seed001(mq: f64, md: f64, iyy: f64, length: f64, speed: f64) -> Self {
        Model {
            ac: [
                [mq * speed / length / iyy, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, -speed, 0.0],
            ],
            bc: [md * speed * speed / length / length / iyy, 0.0, 0.0],
        }
    }
}

/// What the design needs besides the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    pub sample_time: f64,
    pub b_scale: f64,
    pub depth_gain: f64,
    pub q: [f64; 3],
    pub r: f64,
    pub poles: [f64; 4],
    pub disturbance_observer: bool,
    /// `Some(α)`: also use the pitch-rate gyro, innovation weight α.
    pub pitch_rate: Option<f64>,
}

/// The gains in use, in the calculatedParameter order `K_1..3, N, M, L_1..8`.
#[derive(Clone, Debug, PartialEq)]
pub struct Gains {
    pub k: [f64; 3],
    pub n: f64,
    pub m: f64,
    /// Observer gain: column 0 multiplies the depth innovation, column 1 the pitch-rate one.
    pub l: [[f64; 2]; 4],
}

impl Gains {
    pub fn to_array(&self) -> [f64; 13] {
        let mut a = [0.0; 13];
        a[..3].copy_from_slice(&self.k);
        a[3] = self.n;
        a[4] = self.m;
        for i in 0..4 {
            a[5 + i] = self.l[i][0];
            a[9 + i] = self.l[i][1];
        }
        a
    }
    pub fn from_array(a: &[f64; 13]) -> Self {
        Gains {
            k: [a[0], a[1], a[2]],
            n: a[3],
            m: a[4],
            l: std::array::from_fn(|i| [a[5 + i], a[9 + i]]),
        }
    }
}

/// The discrete model and the gains.
#[derive(Clone, Debug)]
pub struct Design {
    /// `Ad`, 3×3.
    pub ad: DMatrix<f64>,
    /// `b_scale · Bd`, 3×1.
    pub bd: DMatrix<f64>,
    pub gains: Gains,
    /// Eigenvalues of `Ad − Bd K`.
    pub controller_poles: Vec<Complex<f64>>,
    /// Eigenvalues of the observer error dynamics.
    pub observer_poles: Vec<Complex<f64>>,
}

/// The inputs' domains, checked before every design: every entry of `Ac`, `Bc` finite, and
/// [`validate_spec`].
pub fn validate(model: &Model, spec: &Spec) -> Result<(), InvalidParameter> {
    finite_model(&model.ac, &model.bc)?;
    validate_spec(spec)
}

/// `sample_time ≥ 1 µs`, `b_scale` finite, `depth_gain ≠ 0`, `Q_i ≥ 0`, `R > 0`, the observer
/// poles inside the unit circle, the pitch-rate weight finite.
pub fn validate_spec(spec: &Spec) -> Result<(), InvalidParameter> {
    in_domain("sample_time", spec.sample_time, SAMPLE_TIME)?;
    in_domain("b_scale", spec.b_scale, FINITE)?;
    in_domain("depth_gain", spec.depth_gain, NONZERO)?;
    each("Q", &spec.q, WEIGHT)?;
    in_domain("R", spec.r, POSITIVE)?;
    each("observer_pole", &spec.poles, DISCRETE_POLE)?;
    if let Some(alpha) = spec.pitch_rate {
        in_domain("pitch_rate_weight", alpha, FINITE)?;
    }
    Ok(())
}

/// `(Ad, b_scale·Bd)` of the model at `sample_time`.
pub fn discretize(model: &Model, spec: &Spec) -> Result<(DMatrix<f64>, DMatrix<f64>), String> {
    let a = DMatrix::from_fn(3, 3, |i, j| model.ac[i][j]);
    let b = DMatrix::from_fn(3, 1, |i, _| model.bc[i]);
    let (ad, bd) = zoh(&a, &b, spec.sample_time).map_err(|e| {
        format!(
            "the ZOH of the design model at sample_time = {} s: {e}",
            spec.sample_time
        )
    })?;
    Ok((ad, bd * spec.b_scale))
}

fn cz(spec: &Spec) -> DMatrix<f64> {
    DMatrix::from_row_slice(1, 3, &[0.0, 0.0, spec.depth_gain])
}

/// The augmented observer matrices `AO` (4×4) and `CO` for output column `col`.
fn augmented(ad: &DMatrix<f64>, bd: &DMatrix<f64>) -> DMatrix<f64> {
    let mut ao = DMatrix::zeros(4, 4);
    ao.view_mut((0, 0), (3, 3)).copy_from(ad);
    ao.view_mut((0, 3), (3, 1)).copy_from(bd);
    ao[(3, 3)] = 1.0;
    ao
}

fn real_poles(p: &[f64]) -> Vec<Complex<f64>> {
    p.iter().map(|&x| Complex::new(x, 0.0)).collect()
}

/// Design the gains from the model and the spec. Errors name the parameters at fault.
pub fn design(model: &Model, spec: &Spec) -> Result<Design, DesignError> {
    validate(model, spec)?;
    let (ad, bd) = discretize(model, spec)?;
    if ad.iter().chain(bd.iter()).any(|x| !x.is_finite()) {
        return Err("the discretized model is not finite: check the model parameters".into());
    }
    let q = DMatrix::from_diagonal(&DVector::from_column_slice(&spec.q));
    let r = DMatrix::from_element(1, 1, spec.r);
    let lqr = dlqr(&ad, &bd, &q, &r)
        .map_err(|e| format!("LQR on the model (Ac, Bc, b_scale) with Q_1..Q_3, R failed: {e}"))?;
    let kmat = lqr.k.clone();
    let unstable = lqr.poles.iter().find(|z| outside_unit_circle(z));
    if let Some(z) = unstable {
        return Err(DesignError::Failed(format!(
            "the model (Ac, Bc, b_scale) is not stabilizable with Q_1..Q_3, R: closed-loop pole {z:.4} is not inside the unit circle"
        )));
    }
    let c = cz(spec);
    let n = setpoint_gain(&ad, &bd, &c, &kmat)
        .map_err(|e| format!("setpoint gain N (depth_gain = {}): {e}", spec.depth_gain))?[(0, 0)];
    let alpha = spec.pitch_rate.unwrap_or(0.0);
    let mut l = [[0.0; 2]; 4];
    let m;
    if spec.disturbance_observer {
        let ao = augmented(&ad, &bd);
        let co = DMatrix::from_row_slice(1, 4, &[alpha, 0.0, spec.depth_gain, 0.0]);
        let g = place_observer(&ao, &co, &real_poles(&spec.poles))
            .map_err(|e| format!("disturbance observer (observer_pole_1..4): {e}"))?;
        for i in 0..4 {
            l[i] = [g[(i, 0)], alpha * g[(i, 0)]];
        }
        m = 1.0;
    } else {
        let co = DMatrix::from_row_slice(1, 3, &[alpha, 0.0, spec.depth_gain]);
        let g = place_observer(&ad, &co, &real_poles(&spec.poles[..3]))
            .map_err(|e| format!("state observer (observer_pole_1..3): {e}"))?;
        for i in 0..3 {
            l[i] = [g[(i, 0)], alpha * g[(i, 0)]];
        }
        m = 0.0;
    }
    let gains = Gains {
        k: [kmat[(0, 0)], kmat[(0, 1)], kmat[(0, 2)]],
        n,
        m,
        l,
    };
    finish(ad, bd, gains, spec)
}

/// Check given gains against the model: controller and observer error dynamics must be stable.
pub fn check(model: &Model, spec: &Spec, gains: Gains) -> Result<Design, DesignError> {
    validate(model, spec)?;
    if gains.to_array().iter().any(|x| !x.is_finite()) {
        return Err("an explicit gain given_* is not finite".into());
    }
    let (ad, bd) = discretize(model, spec)?;
    finish(ad, bd, gains, spec)
}

fn finish(
    ad: DMatrix<f64>,
    bd: DMatrix<f64>,
    gains: Gains,
    spec: &Spec,
) -> Result<Design, DesignError> {
    let k = DMatrix::from_row_slice(1, 3, &gains.k);
    let controller_poles =
        eigenvalues(&(&ad - &bd * &k)).ok_or("eigenvalues of Ad - Bd K failed")?;
    if let Some(z) = controller_poles.iter().find(|z| outside_unit_circle(z)) {
        return Err(DesignError::Failed(format!(
            "the gains K_1..K_3 do not stabilize the model: pole {z:.4} of Ad - Bd K is outside the unit circle"
        )));
    }
    let ao = augmented(&ad, &bd);
    let mut co = DMatrix::zeros(2, 4);
    co[(0, 2)] = spec.depth_gain;
    if spec.pitch_rate.is_some() {
        co[(1, 0)] = 1.0;
    }
    let lmat = DMatrix::from_fn(4, 2, |i, j| gains.l[i][j]);
    let mut err = &ao - &lmat * &co;
    if !spec.disturbance_observer {
        err = err.view((0, 0), (3, 3)).into_owned();
    }
    let observer_poles = eigenvalues(&err).ok_or("eigenvalues of the observer failed")?;
    if let Some(z) = observer_poles.iter().find(|z| outside_unit_circle(z)) {
        return Err(DesignError::Failed(format!(
            "the observer gains L_1..L_8 give an unstable estimator: pole {z:.4} is outside the unit circle"
        )));
    }
    Ok(Design {
        ad,
        bd,
        gains,
        controller_poles,
        observer_poles,
    })
}
