//! `PidAutopilot`'s gains for a vehicle, by pole placement on its linearization (seed 002's
//! structure; the FMU takes the gains as parameters, `auv-cosim design pid` computes them here
//! from the AuvPlant FMU's own directional derivatives).
//!
//! * Signs: `plane_sign = sign(∂q̇/∂δs)`, `rudder_sign = sign(∂ṙ/∂δr)`.
//! * Pitch: the second-order reduction `θ̈ = −a₁ θ̇ − a₀ θ + b δ` read from the `q` row
//!   (`a₁ = −∂q̇/∂q`, `a₀ = −∂q̇/∂θ`, `b = |∂q̇/∂δs|`). With the ideal-derivative PID the closed
//!   loop's characteristic polynomial is `s³ + (a₁ + b Kd) s² + (a₀ + b Kp) s + b Ki`; it is
//!   placed at `(s² + 2ζω s + ω²)(s + p ω)`:
//!   `Kd = ((2ζ + p) ω − a₁)/b`, `Kp = ((1 + 2ζp) ω² − a₀)/b`, `Ki = p ω³/b`, and the
//!   derivative filter `N = filter_ratio · ω`.
//! * Depth: `ż ≈ −U θ`, and with the inner loop fast, `θ ≈ θ_ref = Kpd (z_ref − z)`, so the outer
//!   pole is at `U·Kpd`; `Kpd = −ω/(depth_ratio · U)` puts it `depth_ratio` times slower.
//! * Heading: the same placement on `ψ̈ = −a₁ ψ̇ + b δr` from the `r` row (`a₀ = 0`).
//! * Checks: the continuous loops closed on the full linear models (pitch plane `w q z θ δs`
//!   with the stern-plane lag, lateral `v p r φ ψ δr` with the rudder lag): pitch, depth
//!   cascade and heading unit-step metrics. A design whose loops are not stable on the full
//!   models is an error.

use super::{in_domain, DesignError, InvalidParameter, POSITIVE, SAMPLE_TIME};
use crate::{
    depth_cascade, eigenvalues, pid, step_metrics, step_response, Pid, StateSpace, StepMetrics,
    SETTLING_BAND,
};

/// States of [`Plant::pitch_plane`], in order.
pub const PITCH_PLANE_STATES: [&str; 5] = ["w", "q", "z", "theta", "delta_s"];
/// States of [`Plant::lateral`], in order.
pub const LATERAL_STATES: [&str; 6] = ["v", "p", "r", "phi", "psi", "delta_r"];

// Places in PITCH_PLANE_STATES (Q, Z, THETA, DELTA_S) and LATERAL_STATES (R, PSI, DELTA_R).
const Q: usize = 1;
const Z: usize = 2;
const THETA: usize = 3;
const DELTA_S: usize = 4;
const R: usize = 2;
const PSI: usize = 4;
const DELTA_R: usize = 5;

/// The design options.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// Surge speed of the operating point [m/s].
    pub speed: f64,
    /// Pitch loop natural frequency ω [rad/s].
    pub pitch_bandwidth: f64,
    /// Heading loop natural frequency ω [rad/s].
    pub heading_bandwidth: f64,
    /// Damping ratio ζ of the dominant pair (both loops).
    pub damping: f64,
    /// Integral pole at −p·ω (both loops).
    pub integral_ratio: f64,
    /// Derivative filter N = filter_ratio·ω.
    pub filter_ratio: f64,
    /// Outer depth pole this many times slower than the pitch loop's ω.
    pub depth_ratio: f64,
    /// Controller sample time \[s\], passed through to the FMU.
    pub sample_time: f64,
}

/// The vehicle's linear models at the operating point, `C = I`.
#[derive(Debug, Clone)]
pub struct Plant {
    /// States [`PITCH_PLANE_STATES`], input the stern-plane command.
    pub pitch_plane: StateSpace,
    /// States [`LATERAL_STATES`], input the rudder command.
    pub lateral: StateSpace,
}

/// One closed loop checked on the full linear model.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopCheck {
    pub what: &'static str,
    pub metrics: StepMetrics,
}

/// The PidAutopilot parameters and the loop checks.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    pub sample_time: f64,
    pub plane_sign: f64,
    pub rudder_sign: f64,
    pub pitch: Pid,
    pub kpd: f64,
    pub heading: Pid,
    pub checks: Vec<LoopCheck>,
}

impl Design {
    /// `(PidAutopilot parameter, value)`, in the order the command prints them.
    pub fn parameters(&self) -> Vec<(&'static str, f64)> {
        vec![
            ("sample_time", self.sample_time),
            ("plane_sign", self.plane_sign),
            ("rudder_sign", self.rudder_sign),
            ("kp_pitch", self.pitch.kp),
            ("ki_pitch", self.pitch.ki),
            ("kd_pitch", self.pitch.kd),
            ("n_pitch", self.pitch.n),
            ("kpd", self.kpd),
            ("kp_heading", self.heading.kp),
            ("ki_heading", self.heading.ki),
            ("kd_heading", self.heading.kd),
            ("n_heading", self.heading.n),
        ]
    }
}

/// Every option must be positive (and finite), the sample time a sample time (the
/// `PidAutopilot`'s `sample_time`).
pub fn validate(spec: &Spec) -> Result<(), InvalidParameter> {
    for (name, x) in [
        ("speed", spec.speed),
        ("pitch_bandwidth", spec.pitch_bandwidth),
        ("heading_bandwidth", spec.heading_bandwidth),
        ("damping", spec.damping),
        ("integral_ratio", spec.integral_ratio),
        ("filter_ratio", spec.filter_ratio),
        ("depth_ratio", spec.depth_ratio),
    ] {
        in_domain(name, x, POSITIVE)?;
    }
    in_domain("sample_time", spec.sample_time, SAMPLE_TIME)?;
    Ok(())
}

/// Pole placement of the PID on `b/(s² + a₁ s + a₀)` at bandwidth `w`.
fn place(a1: f64, a0: f64, b: f64, spec: &Spec, w: f64) -> Pid {
    let (z, p) = (spec.damping, spec.integral_ratio);
    pid(
        ((1.0 + 2.0 * z * p) * w * w - a0) / b,
        p * w * w * w / b,
        ((2.0 * z + p) * w - a1) / b,
        spec.filter_ratio * w,
    )
}

fn stable(sys: &StateSpace) -> bool {
    eigenvalues(&sys.a).is_some_and(|e| e.iter().all(|z| z.re < 0.0))
}

/// Unit-step metrics of output `output` of the closed loop `sys` over `t_end` seconds.
fn check(
    what: &'static str,
    sys: &StateSpace,
    output: usize,
    t_end: f64,
) -> Result<LoopCheck, DesignError> {
    if !stable(sys) {
        return Err(format!("{what}: the loop closed on the full linear model is unstable").into());
    }
    let (t, y) = step_response(sys, 0, output, t_end, 0.01);
    let metrics = step_metrics(&t, &y, 0.0, Some(1.0), SETTLING_BAND)
        .filter(|m| m.rise_time.is_some())
        .ok_or_else(|| format!("{what}: the step response never reaches 90 %"))?;
    Ok(LoopCheck { what, metrics })
}

/// `sys` with its input scaled by `sign`.
fn signed(sys: &StateSpace, sign: f64) -> StateSpace {
    StateSpace::new(sys.a.clone(), &sys.b * sign, sys.c.clone(), sys.d.clone())
}

/// The design.
pub fn design(plant: &Plant, spec: &Spec) -> Result<Design, DesignError> {
    validate(spec)?;
    let (pa, la) = (&plant.pitch_plane.a, &plant.lateral.a);
    let m_delta = pa[(Q, DELTA_S)];
    let n_delta = la[(R, DELTA_R)];
    if m_delta == 0.0 || n_delta == 0.0 {
        return Err("the plant's pitch or yaw moment does not depend on its planes".into());
    }
    let plane_sign = m_delta.signum();
    let rudder_sign = n_delta.signum();
    let pitch = place(
        -pa[(Q, Q)],
        -pa[(Q, THETA)],
        m_delta.abs(),
        spec,
        spec.pitch_bandwidth,
    );
    let heading = place(
        -la[(R, R)],
        0.0,
        n_delta.abs(),
        spec,
        spec.heading_bandwidth,
    );
    let kpd = -spec.pitch_bandwidth / (spec.depth_ratio * spec.speed);

    let pitch_plane = signed(&plant.pitch_plane, plane_sign);
    let lateral = signed(&plant.lateral, rudder_sign);
    let pitch_loop = pitch
        .close_loop(&pitch_plane, THETA)
        .ok_or("pitch loop is ill-posed")?;
    let depth_loop =
        depth_cascade(&pitch, kpd, &pitch_plane, THETA, Z).ok_or("depth loop is ill-posed")?;
    let heading_loop = heading
        .close_loop(&lateral, PSI)
        .ok_or("heading loop is ill-posed")?;
    let checks = vec![
        check("pitch step (theta_ref -> theta)", &pitch_loop, THETA, 60.0)?,
        check("depth step (z_ref -> z)", &depth_loop, Z, 120.0)?,
        check("heading step (psi_ref -> psi)", &heading_loop, PSI, 120.0)?,
    ];
    let d = Design {
        sample_time: spec.sample_time,
        plane_sign,
        rudder_sign,
        pitch,
        kpd,
        heading,
        checks,
    };
    for (name, x) in d.parameters() {
        if !x.is_finite() {
            return Err(format!("designed {name} = {x} is not finite").into());
        }
    }
    Ok(d)
}
