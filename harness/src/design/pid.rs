//! `auv-cosim design pid`: gains of the `PidAutopilot` FMU for the nonlinear AuvPlant, computed
//! on the plant's own linearization (the AuvPlant FMU's exact directional derivatives about
//! straight, level flight at `--speed`, [`crate::linearize`]), not on seed 002's
//! Mq = −2000, Mδ = 800 model.
//!
//! # Method
//!
//! * Signs: `plane_sign = sign(∂q̇/∂δs)`, `rudder_sign = sign(∂ṙ/∂δr)` of the linearization.
//! * Pitch: the second-order reduction `θ̈ = −a₁ θ̇ − a₀ θ + b δ` read from the `q` row
//!   (`a₁ = −∂q̇/∂q`, `a₀ = −∂q̇/∂θ`, `b = |∂q̇/∂δs|`). With the ideal-derivative PID the closed
//!   loop's characteristic polynomial is `s³ + (a₁ + b Kd) s² + (a₀ + b Kp) s + b Ki`; it is
//!   placed at `(s² + 2ζω s + ω²)(s + p ω)`:
//!   `Kd = ((2ζ + p) ω − a₁)/b`, `Kp = ((1 + 2ζp) ω² − a₀)/b`, `Ki = p ω³/b`, and the
//!   derivative filter `N = filter_ratio · ω`.
//! * Depth: `ż ≈ −U θ`, and with the inner loop fast, `θ ≈ θ_ref = Kpd (z_ref − z)`, so the outer
//!   pole is at `U·Kpd`; `Kpd = −ω/(depth_ratio · U)` puts it `depth_ratio` times slower.
//! * Heading: the same placement on `ψ̈ = −a₁ ψ̇ + b δr` from the `r` row (`a₀ = 0`).
//! * Checks, printed as comments: the continuous loops closed on the full linear models (pitch
//!   plane `w q z θ δs` with the stern-plane lag, lateral `v p r φ ψ δr` with the rudder lag):
//!   pitch and heading unit-step metrics, and the depth cascade's. A design whose loops are not
//!   stable on the full models is an error.

use crate::linearize::{linearize, speed_settings, Linearization};
use crate::package;
use anyhow::{bail, Context, Result};
use auv_design::{
    depth_cascade, eigenvalues, pid, step_metrics, step_response, DMatrix, Pid, StateSpace,
};
use clap::Args;
use std::fmt::Write;

/// Options of `auv-cosim design pid`.
#[derive(Args, Debug, Clone)]
pub struct PidArgs {
    /// Surge speed of the operating point [m/s] (1.885 = 1500 rpm).
    #[arg(long, default_value_t = 1.885)]
    pub speed: f64,
    /// Pitch loop natural frequency ω [rad/s].
    #[arg(long, default_value_t = 0.8)]
    pub pitch_bandwidth: f64,
    /// Heading loop natural frequency ω [rad/s].
    #[arg(long, default_value_t = 0.4)]
    pub heading_bandwidth: f64,
    /// Damping ratio ζ of the dominant pair (both loops).
    #[arg(long, default_value_t = 0.9)]
    pub damping: f64,
    /// Integral pole at −p·ω (both loops).
    #[arg(long, default_value_t = 0.2)]
    pub integral_ratio: f64,
    /// Derivative filter N = filter_ratio·ω.
    #[arg(long, default_value_t = 10.0)]
    pub filter_ratio: f64,
    /// Outer depth pole this many times slower than the pitch loop's ω.
    #[arg(long, default_value_t = 4.0)]
    pub depth_ratio: f64,
    /// Controller sample time [s] printed for the FMU.
    #[arg(long, default_value_t = 0.05)]
    pub sample_time: f64,
}

/// The designed parameters, in the order printed.
#[derive(Debug, Clone, PartialEq)]
pub struct PidDesign {
    pub parameters: Vec<(&'static str, f64)>,
    pub report: Vec<String>,
}

/// The subsystem of `l` on `states` driven by input `input`, `C = I`, input scaled by `sign`.
fn subsystem(l: &Linearization, states: &[&str], input: &str, sign: f64) -> Result<StateSpace> {
    let ix: Vec<usize> = states.iter().map(|s| l.state(s)).collect::<Result<_>>()?;
    let j = l.input(input)?;
    let n = ix.len();
    let a = DMatrix::from_fn(n, n, |r, c| l.a[ix[r]][ix[c]]);
    let b = DMatrix::from_fn(n, 1, |r, _| sign * l.b[ix[r]][j]);
    Ok(StateSpace::new(
        a,
        b,
        DMatrix::identity(n, n),
        DMatrix::zeros(n, 1),
    ))
}

/// Pole placement of the PID on `b/(s² + a₁ s + a₀)`.
fn place(a1: f64, a0: f64, b: f64, args: &PidArgs, w: f64) -> Pid {
    let (z, p) = (args.damping, args.integral_ratio);
    pid(
        ((1.0 + 2.0 * z * p) * w * w - a0) / b,
        p * w * w * w / b,
        ((2.0 * z + p) * w - a1) / b,
        args.filter_ratio * w,
    )
}

fn stable(sys: &StateSpace) -> bool {
    eigenvalues(&sys.a).is_some_and(|e| e.iter().all(|z| z.re < 0.0))
}

fn metrics_line(what: &str, sys: &StateSpace, output: usize, t_end: f64) -> Result<String> {
    if !stable(sys) {
        bail!("{what}: the loop closed on the full linear model is unstable");
    }
    let (t, y) = step_response(sys, 0, output, t_end, 0.01);
    let m = step_metrics(&t, &y, 1.0)
        .with_context(|| format!("{what}: the step response never reaches 90 %"))?;
    Ok(format!(
        "{what}: rise={:.3} s settling={:.3} s overshoot={:.2}%",
        m.rise_time, m.settling_time, m.overshoot_percent
    ))
}

/// The design, from a linearization of AuvPlant.
pub fn design_from(l: &Linearization, args: &PidArgs) -> Result<PidDesign> {
    let at = |r: &str, c: &str| -> Result<f64> { Ok(l.a[l.state(r)?][l.state(c)?]) };
    let m_delta = at("q", "delta_s")?;
    let n_delta = at("r", "delta_r")?;
    if m_delta == 0.0 || n_delta == 0.0 {
        bail!("the plant's pitch or yaw moment does not depend on its planes");
    }
    let plane_sign = m_delta.signum();
    let rudder_sign = n_delta.signum();
    let pitch = place(
        -at("q", "q")?,
        -at("q", "theta")?,
        m_delta.abs(),
        args,
        args.pitch_bandwidth,
    );
    let heading = place(
        -at("r", "r")?,
        0.0,
        n_delta.abs(),
        args,
        args.heading_bandwidth,
    );
    let kpd = -args.pitch_bandwidth / (args.depth_ratio * args.speed);

    let pitch_plane = subsystem(
        l,
        &["w", "q", "z", "theta", "delta_s"],
        "delta_s_cmd",
        plane_sign,
    )?;
    let lateral = subsystem(
        l,
        &["v", "p", "r", "phi", "psi", "delta_r"],
        "delta_r_cmd",
        rudder_sign,
    )?;
    let pitch_loop = pitch
        .close_loop(&pitch_plane, 3)
        .context("pitch loop is ill-posed")?;
    let depth_loop =
        depth_cascade(&pitch, kpd, &pitch_plane, 3, 2).context("depth loop is ill-posed")?;
    let heading_loop = heading
        .close_loop(&lateral, 4)
        .context("heading loop is ill-posed")?;
    let report = vec![
        metrics_line("pitch step (theta_ref -> theta)", &pitch_loop, 3, 60.0)?,
        metrics_line("depth step (z_ref -> z)", &depth_loop, 2, 120.0)?,
        metrics_line("heading step (psi_ref -> psi)", &heading_loop, 4, 120.0)?,
    ];
    let parameters = vec![
        ("sample_time", args.sample_time),
        ("plane_sign", plane_sign),
        ("rudder_sign", rudder_sign),
        ("kp_pitch", pitch.kp),
        ("ki_pitch", pitch.ki),
        ("kd_pitch", pitch.kd),
        ("n_pitch", pitch.n),
        ("kpd", kpd),
        ("kp_heading", heading.kp),
        ("ki_heading", heading.ki),
        ("kd_heading", heading.kd),
        ("n_heading", heading.n),
    ];
    for (name, x) in &parameters {
        if !x.is_finite() {
            bail!("designed {name} = {x} is not finite");
        }
    }
    Ok(PidDesign { parameters, report })
}

/// Linearize the packaged AuvPlant at `args.speed` and design.
pub fn design(args: &PidArgs) -> Result<(Linearization, PidDesign)> {
    for (what, x) in [
        ("--speed", args.speed),
        ("--pitch-bandwidth", args.pitch_bandwidth),
        ("--heading-bandwidth", args.heading_bandwidth),
        ("--damping", args.damping),
        ("--integral-ratio", args.integral_ratio),
        ("--filter-ratio", args.filter_ratio),
        ("--depth-ratio", args.depth_ratio),
        ("--sample-time", args.sample_time),
    ] {
        if !(x > 0.0 && x.is_finite()) {
            bail!("{what} = {x} must be positive");
        }
    }
    let fmu = package::ensure_project_fmu("AuvPlant")?;
    let l = linearize(&fmu, &speed_settings(args.speed))?;
    let d = design_from(&l, args)?;
    Ok((l, d))
}

/// The TOML `auv-cosim design pid` prints.
pub fn render(args: &PidArgs, d: &PidDesign) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# auv-cosim design pid --speed {} --pitch-bandwidth {} --heading-bandwidth {} --damping {} \
         --integral-ratio {} --filter-ratio {} --depth-ratio {} --sample-time {}",
        args.speed,
        args.pitch_bandwidth,
        args.heading_bandwidth,
        args.damping,
        args.integral_ratio,
        args.filter_ratio,
        args.depth_ratio,
        args.sample_time
    );
    let _ = writeln!(
        s,
        "# PidAutopilot gains for AuvPlant, placed on its linearization at u = {} m/s \
         (paste into [instances.<pid>.parameters])",
        args.speed
    );
    for line in &d.report {
        let _ = writeln!(s, "# continuous loop on the full linear model: {line}");
    }
    for (name, x) in &d.parameters {
        if matches!(*name, "plane_sign" | "rudder_sign") {
            let _ = writeln!(s, "{name} = {}", *x as i32);
        } else {
            let _ = writeln!(s, "{name} = {x:?}");
        }
    }
    s
}

/// `auv-cosim design pid ...`.
pub fn run(args: PidArgs) -> Result<()> {
    let (_, d) = design(&args)?;
    print!("{}", render(&args, &d));
    Ok(())
}
