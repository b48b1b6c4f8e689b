//! `auv-cosim design pid`: gains of the `PidAutopilot` FMU for the nonlinear AuvPlant, computed
//! on the plant's own linearization (the AuvPlant FMU's exact directional derivatives about
//! straight, level flight at `--speed`, [`crate::linearize`]), not on seed 002's
//! Mq = −2000, Mδ = 800 model.
//!
//! The placement, the signs and the loop checks are [`auv_design::autopilot::pid::design`];
//! here: the options, the pitch-plane and lateral subsystems of the linearization as its input,
//! and the printout (the checks as comments).

use super::option_error;
use crate::linearize::{linearize, speed_settings, Linearization};
use crate::package;
use anyhow::Result;
use auv_design::autopilot::pid::{self, Plant, Spec, LATERAL_STATES, PITCH_PLANE_STATES};
use auv_design::{DMatrix, StateSpace};
use std::fmt::Write;

/// The designed parameters, in the order printed.
#[derive(Debug, Clone, PartialEq)]
pub struct PidDesign {
    pub parameters: Vec<(&'static str, f64)>,
    pub report: Vec<String>,
}

/// The subsystem of `l` on `states` driven by input `input`, `C = I`.
fn subsystem(l: &Linearization, states: &[&str], input: &str) -> Result<StateSpace> {
    let ix: Vec<usize> = states.iter().map(|s| l.state(s)).collect::<Result<_>>()?;
    let j = l.input(input)?;
    let n = ix.len();
    let a = DMatrix::from_fn(n, n, |r, c| l.a[ix[r]][ix[c]]);
    let b = DMatrix::from_fn(n, 1, |r, _| l.b[ix[r]][j]);
    Ok(StateSpace::new(
        a,
        b,
        DMatrix::identity(n, n),
        DMatrix::zeros(n, 1),
    ))
}

/// The option that sets design input `name`: `pitch_bandwidth` is `--pitch-bandwidth`.
fn option(name: &str) -> String {
    format!("--{}", name.replace('_', "-"))
}

/// The design, from a linearization of AuvPlant.
pub fn design_from(l: &Linearization, spec: &Spec) -> Result<PidDesign> {
    let plant = Plant {
        pitch_plane: subsystem(l, &PITCH_PLANE_STATES, "delta_s_cmd")?,
        lateral: subsystem(l, &LATERAL_STATES, "delta_r_cmd")?,
    };
    let d = pid::design(&plant, spec).map_err(|e| option_error(e, option, "PID design"))?;
    let report = d
        .checks
        .iter()
        .map(|c| {
            let f = |x: Option<f64>| x.map_or("n/a".into(), |v| format!("{v:.3} s"));
            format!(
                "{}: rise={} settling={} overshoot={:.2}%",
                c.what,
                f(c.metrics.rise_time),
                f(c.metrics.settling_time),
                c.metrics.overshoot_percent
            )
        })
        .collect();
    Ok(PidDesign {
        parameters: d.parameters(),
        report,
    })
}

/// Linearize the packaged AuvPlant at `spec.speed` and design.
pub fn design(spec: &Spec) -> Result<(Linearization, PidDesign)> {
    pid::validate(spec).map_err(|e| option_error(e.into(), option, "PID design"))?;
    let fmu = package::ensure_project_fmu("AuvPlant")?;
    let l = linearize(&fmu, &speed_settings(spec.speed))?;
    let d = design_from(&l, spec)?;
    Ok((l, d))
}

/// The TOML `auv-cosim design pid` prints.
pub fn render(args: &Spec, d: &PidDesign) -> String {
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
