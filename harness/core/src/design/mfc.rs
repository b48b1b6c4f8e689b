//! `auv-cosim design mfc`: the design the `ModelFollowingAutopilot` FMU computes at
//! initialization (seed 000's 19-state pitch-plane model-following composite, LQR with Table 1-2
//! weights; `--set design_states=30` for the full 30-state composite), by the same library
//! function the FMU calls ([`auv_design::mfc::design`]): the composite Riccati residuals, the
//! closed-loop plant poles — each marked fed back or structural zero (the `x y ψ` integrators:
//! unobservable in the cost, zero gain) — and the gains K3, K2, K1 (plane rows).
//!
//! `--set` takes the FMU's design parameters by name, so the figures are exactly those a
//! scenario with the same parameters runs with. The output is TOML comments (the gains are
//! calculated parameters, not settable). A design whose fed-back closed-loop poles are not all in
//! the open left half-plane is an error.

use anyhow::{anyhow, bail, Result};
use auv_design::mfc::{self, Params};
use std::fmt::Write;

/// Options of `auv-cosim design mfc`.
#[derive(Debug, Clone)]
pub struct MfcArgs {
    /// Speed of the model and the gains [m/s] (1.8288 = 6 ft/s).
    pub speed: f64,
    /// What R penalizes: 1 = u_p (seed 000 eq. 4.25), 2 = u_p − u_m.
    pub control_penalty: i32,
    /// Other FMU parameters set first, by name (`q_z`, `design_states`, ...).
    pub settings: Vec<(String, f64)>,
}

/// The FMU's design figures.
#[derive(Debug, Clone)]
pub struct MfcDesign {
    pub residual: f64,
    pub residual19: f64,
    pub max_real_part: f64,
    /// Poles of A_p − B_p K3 (re, im), 12, sorted by real part.
    pub poles: Vec<(f64, f64)>,
    /// (name, value) of every gain entry.
    pub gains: Vec<(String, f64)>,
    pub model_rpm: f64,
    /// Composite dimension (`design_states`): 19 or 30.
    pub states: i32,
    /// How many of `poles` are structural zeros (the smallest in magnitude).
    pub structural_zeros: usize,
    /// Largest real part of the loop the FMU closes (its output rows of K only), without the
    /// structural zeros.
    pub applied_max_real_part: f64,
}

impl MfcDesign {
    /// For each of `poles`: is it a structural zero (one of the `structural_zeros` smallest in
    /// magnitude)?
    pub fn structural(&self) -> Vec<bool> {
        let mut order: Vec<usize> = (0..self.poles.len()).collect();
        order.sort_by(|&a, &b| {
            let n = |k: usize| self.poles[k].0.hypot(self.poles[k].1);
            n(a).total_cmp(&n(b))
        });
        let mut out = vec![false; self.poles.len()];
        for &k in order.iter().take(self.structural_zeros) {
            out[k] = true;
        }
        out
    }
    /// Largest real part of the poles that are not structural zeros.
    pub fn fed_back_max_real_part(&self) -> f64 {
        self.poles
            .iter()
            .zip(self.structural())
            .filter(|(_, s)| !s)
            .map(|(p, _)| p.0)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// The design for `args`.
pub fn design(args: &MfcArgs) -> Result<MfcDesign> {
    let mut p = Params {
        speed: args.speed,
        ..Params::default()
    };
    p.set("control_penalty", args.control_penalty as f64)
        .map_err(|e| anyhow!(e))?;
    for (name, value) in &args.settings {
        p.set(name, *value)
            .map_err(|e| anyhow!("--set {name}={value}: {e}"))?;
    }
    let ds = mfc::design(&p).map_err(|e| anyhow!("ModelFollowingAutopilot design: {e}"))?;
    let d = MfcDesign {
        residual: ds.residual,
        residual19: ds.residual19,
        max_real_part: ds.max_real_part(),
        poles: ds.plant_poles.iter().map(|z| (z.re, z.im)).collect(),
        gains: ds.gains(),
        model_rpm: ds.plant.rpm,
        states: ds.composite.states() as i32,
        structural_zeros: mfc::FREE.len(),
        applied_max_real_part: ds.applied_max_real_part,
    };
    if d.max_real_part >= 0.0 || d.applied_max_real_part >= 0.0 {
        bail!(
            "closed-loop plant pole with real part {} ≥ 0: the design is not stable",
            d.max_real_part
        );
    }
    Ok(d)
}

/// The report.
pub fn render(args: &MfcArgs, d: &MfcDesign) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# ModelFollowingAutopilot design (seed 000, {}), model_speed = {} m/s ({:.1} rpm), control_penalty = {}",
        if d.states == 30 {
            "full 30-state composite: 12 plant + 12 model states + 6 commands"
        } else {
            "19-state pitch-plane composite"
        },
        args.speed,
        d.model_rpm,
        args.control_penalty
    );
    let (solved, unobservable) = if d.states == 30 {
        (24, "x y psi of plant and model")
    } else {
        (16, "x y psi")
    };
    let _ = writeln!(
        s,
        "# Riccati residual (relative): {:.3e} ({solved}-state CARE solved; {unobservable} unobservable), {:.3e} (gain rows of the {}-state CARE)",
        d.residual, d.residual19, d.states
    );
    let _ = writeln!(
        s,
        "# closed-loop plant poles, A_p - B_p K3 ({} structural zeros: the x y psi integrators, unobservable, zero gain; the rest fed back):",
        d.structural_zeros
    );
    for ((re, im), structural) in d.poles.iter().zip(d.structural()) {
        let tag = if structural {
            "structural zero (x y psi integrator, no gain)"
        } else if *re < 0.0 {
            "fed back, stable"
        } else {
            "fed back, NOT STABLE"
        };
        let _ = writeln!(s, "#   {re:+.6} {im:+.6}i   {tag}");
    }
    let _ = writeln!(
        s,
        "# max real part of the fed-back poles: {:.6} 1/s (all stable); with only the rows the FMU outputs ({}): {:.6} 1/s",
        d.max_real_part,
        if d.states == 30 { "rudder and planes" } else { "planes" },
        d.applied_max_real_part
    );
    let _ = writeln!(
        s,
        "# gains (u_p = [u_m if control_penalty = 2] - (K3 x_p + K2 x_m + K1 u_m)):"
    );
    for (name, v) in &d.gains {
        let _ = writeln!(s, "# {name} = {v:.6e}");
    }
    s
}
