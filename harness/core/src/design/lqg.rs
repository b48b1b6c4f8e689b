//! `auv-cosim design lqg`: the LqgAutopilot and HeadingAutopilot designs for the nonlinear
//! AuvPlant, from the plant's own linearization.
//!
//! 1. Linearize the AuvPlant FMU (`fmi2GetDirectionalDerivative`, [`crate::linearize`]) about
//!    straight, level flight at `--speed` (1.885 m/s: 1500 rpm).
//! 2. Vertical plane: the `[w q θ z]` block with the stern plane `δs` as input (its column of
//!    `A`, since the FMU's commands only drive the actuator lags), reduced to the autopilot's
//!    `[q θ z]` model by residualizing the heave velocity (quasi-steady `ẇ = 0`, so the steady
//!    angle of attack is kept in `ż`), or by dropping it (`--reduction truncate`, as seed 001).
//!    Horizontal plane: the `[v r]` rows and columns with `δr`, `ψ̇ = r`.
//! 3. The gains by the functions the FMUs call at initialization,
//!    [`auv_design::autopilot::lqg::design`] and [`auv_design::autopilot::heading::design`] (ZOH
//!    at the sample time, `dlqr`, setpoint gain, disturbance-augmented observer by pole
//!    placement; the heading observer as the steady-state Kalman predictor gain), with the
//!    heading observer weights at the FMU's defaults. Their input checks are the FMUs' too, so a
//!    bad option fails with the FMU's message, prefixed by the option.
//!
//! The output is TOML for the `parameters` tables of a scenario's `lqg` and `heading` instances,
//! with the model (which the observers use) and the gains as `explicit_gains`.

use super::option_error;
use crate::linearize::{linearize, speed_settings, Linearization};
use anyhow::{bail, Result};
use auv_design::autopilot::{heading as heading_design, lqg as depth_design};
use auv_design::autopilot::{in_domain, DesignError, POSITIVE};
use std::fmt::Write as _;

/// Options of `auv-cosim design lqg`; [`Default`] holds the command's defaults.
#[derive(Debug, Clone)]
pub struct LqgArgs {
    /// Surge speed of the operating point [m/s].
    pub speed: f64,
    /// Sample time of both autopilots \[s\].
    pub sample_time: f64,
    /// LQR state weights on q, θ, z (SI).
    pub q: Vec<f64>,
    /// LQR control weight.
    pub r: f64,
    /// Observer poles (q, θ, z, disturbance), discrete.
    pub poles: Vec<f64>,
    /// `truncate` (drop w, as seed 001) or `residualize` (quasi-steady heave; with the default
    /// observer poles this limit-cycles on the nonlinear plant).
    pub reduction: String,
    /// Heading LQR weights on v, r, ψ.
    pub heading_q: Vec<f64>,
    /// Heading LQR rudder weight.
    pub heading_r: f64,
}

impl Default for LqgArgs {
    fn default() -> Self {
        LqgArgs {
            speed: 1.885,
            sample_time: 0.2,
            q: vec![1.0, 1.0, 0.01],
            r: 1.0,
            poles: vec![0.6, 0.62, 0.64, 0.66],
            reduction: "truncate".into(),
            heading_q: vec![0.0, 1.0, 1.0],
            heading_r: 1.0,
        }
    }
}

/// What the design printed: every number, by TOML key, per instance.
#[derive(Debug, Clone, PartialEq)]
pub struct LqgDesign {
    pub lqg: Vec<(String, f64)>,
    pub heading: Vec<(String, f64)>,
}

/// A design model `(Ac, Bc)` of `N` states and one input.
pub type PlaneModel<const N: usize> = ([[f64; N]; N], [f64; N]);

/// `(Ac [q θ z], Bc)` of the vertical plane and `(Ac [v r], Bc)` of the horizontal plane.
pub fn plant_models(l: &Linearization, reduction: &str) -> Result<(PlaneModel<3>, PlaneModel<2>)> {
    let [w, q, th, z, ds, v, r, dr] = ["w", "q", "theta", "z", "delta_s", "v", "r", "delta_r"]
        .map(|n| l.state(n))
        .into_iter()
        .collect::<Result<Vec<_>>>()?
        .try_into()
        .expect("eight names");
    let a = |i: usize, j: usize| l.a[i][j];
    if l.a.iter().flatten().any(|x| !x.is_finite()) {
        bail!("the plant's linearization is not finite");
    }
    let xs = [q, th, z];
    let (mut ac, mut bc) = block(a, xs, ds);
    match reduction {
        "residualize" => {
            // 0 = a_ww w + a_wx x + b_w δ  =>  w = -(a_wx x + b_w δ) / a_ww.
            let aww = a(w, w);
            if aww == 0.0 {
                bail!("heave is not damped (a_ww = 0): cannot residualize w");
            }
            for (i, &xi) in xs.iter().enumerate() {
                for (j, &xj) in xs.iter().enumerate() {
                    ac[i][j] -= a(xi, w) * a(w, xj) / aww;
                }
                bc[i] -= a(xi, w) * a(w, ds) / aww;
            }
        }
        "truncate" => {}
        other => bail!("--reduction {other:?}: expected residualize or truncate"),
    }
    Ok(((ac, bc), block(a, [v, r], dr)))
}

/// The block of `a` on the states `xs` (rows and columns) and its column `input`: a design
/// model `(Ac, Bc)` cut out of the linearization.
fn block<const N: usize>(
    a: impl Fn(usize, usize) -> f64,
    xs: [usize; N],
    input: usize,
) -> PlaneModel<N> {
    (
        xs.map(|xi| xs.map(|xj| a(xi, xj))),
        xs.map(|xi| a(xi, input)),
    )
}

/// The option of `design lqg` that sets FMU parameter `name` of the depth (`heading` false)
/// or heading autopilot.
fn option(name: &str, heading: bool) -> String {
    let prefix = name.split('_').next().unwrap_or(name);
    let option = match (prefix, heading) {
        ("sample", _) => "--sample-time",
        ("Q", false) => "--q",
        ("Q", true) => "--heading-q",
        ("R", false) => "--r",
        ("R", true) => "--heading-r",
        ("observer", _) => "--poles",
        _ => "--speed (the plant's linearization)",
    };
    option.to_string()
}

fn in_depth(e: DesignError) -> anyhow::Error {
    option_error(e, |n| option(n, false), "depth autopilot (LqgAutopilot)")
}

fn in_heading(e: DesignError) -> anyhow::Error {
    option_error(
        e,
        |n| option(n, true),
        "heading autopilot (HeadingAutopilot)",
    )
}

/// The two autopilots' specs from the options, checked as the FMUs check them.
fn specs(args: &LqgArgs) -> Result<(depth_design::Spec, heading_design::Spec)> {
    let (Ok(q), Ok(poles), Ok(heading_q)) = (
        <[f64; 3]>::try_from(args.q.as_slice()),
        <[f64; 4]>::try_from(args.poles.as_slice()),
        <[f64; 3]>::try_from(args.heading_q.as_slice()),
    ) else {
        bail!("--q and --heading-q take 3 values, --poles 4");
    };
    let depth = depth_design::Spec {
        sample_time: args.sample_time,
        b_scale: 1.0,
        depth_gain: 1.0,
        q,
        r: args.r,
        poles,
        disturbance_observer: true,
        pitch_rate: None,
    };
    let heading = heading_design::Spec {
        sample_time: args.sample_time,
        q: heading_q,
        r: args.heading_r,
        w: heading_design::DEFAULT_W,
        v: heading_design::DEFAULT_V,
    };
    depth_design::validate_spec(&depth).map_err(|e| in_depth(e.into()))?;
    heading_design::validate_spec(&heading).map_err(|e| in_heading(e.into()))?;
    Ok((depth, heading))
}

/// The whole design from a linearization.
pub fn design_from(l: &Linearization, args: &LqgArgs) -> Result<LqgDesign> {
    let (spec, hspec) = specs(args)?;
    let ((ac, bc), (ah, bh)) = plant_models(l, &args.reduction)?;
    let model = depth_design::Model { ac, bc };
    let g = depth_design::design(&model, &spec)
        .map_err(in_depth)?
        .gains
        .to_array();
    let mut lqg = vec![("sample_time".to_string(), args.sample_time)];
    for (i, row) in ac.iter().enumerate() {
        for (j, a) in row.iter().enumerate() {
            lqg.push((format!("Ac[{},{}]", i + 1, j + 1), *a));
        }
    }
    for (i, b) in bc.iter().enumerate() {
        lqg.push((format!("Bc[{}]", i + 1), *b));
    }
    for (i, qi) in spec.q.iter().enumerate() {
        lqg.push((format!("Q_{}", i + 1), *qi));
    }
    lqg.push(("R".into(), args.r));
    for (i, p) in spec.poles.iter().enumerate() {
        lqg.push((format!("observer_pole_{}", i + 1), *p));
    }
    let names = ["K_1", "K_2", "K_3", "N", "M", "L_1", "L_2", "L_3", "L_4"];
    for (n, x) in names.iter().zip(&g) {
        lqg.push((format!("given_{n}"), *x));
    }
    let hd = heading_design::design(&heading_design::Model { a: ah, b: bh }, &hspec)
        .map_err(in_heading)?;
    let mut heading = vec![
        ("sample_time".to_string(), args.sample_time),
        ("Ac[1,1]".into(), ah[0][0]),
        ("Ac[1,2]".into(), ah[0][1]),
        ("Ac[2,1]".into(), ah[1][0]),
        ("Ac[2,2]".into(), ah[1][1]),
        ("Bc[1]".into(), bh[0]),
        ("Bc[2]".into(), bh[1]),
    ];
    for (i, qi) in hspec.q.iter().enumerate() {
        heading.push((format!("Q_{}", i + 1), *qi));
    }
    heading.push(("R".into(), args.heading_r));
    // For information: the HeadingAutopilot computes these itself from the lines above.
    for (i, k) in hd.k.iter().enumerate() {
        heading.push((format!("# K_{}", i + 1), *k));
    }
    for (i, row) in hd.l.iter().enumerate() {
        for (j, l) in row.iter().enumerate() {
            heading.push((format!("# L_{}", 2 * i + j + 1), *l));
        }
    }
    Ok(LqgDesign { lqg, heading })
}

/// Linearize the packaged AuvPlant and design.
pub fn design(args: &LqgArgs) -> Result<LqgDesign> {
    in_domain("speed", args.speed, POSITIVE).map_err(|e| anyhow::anyhow!("--speed: {e}"))?;
    specs(args)?;
    let fmu = crate::package::ensure_project_fmu("AuvPlant")?;
    let l = linearize(&fmu, &speed_settings(args.speed))?;
    design_from(&l, args)
}

/// The TOML the command prints.
pub fn render(args: &LqgArgs, d: &LqgDesign) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# auv-cosim design lqg --speed {} --sample-time {} --q {} --r {} --poles {} --reduction {} --heading-q {} --heading-r {}",
        args.speed,
        args.sample_time,
        join(&args.q),
        args.r,
        join(&args.poles),
        args.reduction,
        join(&args.heading_q),
        args.heading_r
    );
    let _ = writeln!(
        s,
        "# AuvPlant linearized at u = {} m/s; depth model [q theta z] ({}), heading model [v r]; SI.",
        args.speed, args.reduction
    );
    let _ = writeln!(s, "[instances.lqg.parameters]");
    let _ = writeln!(
        s,
        "model_form = 2\nlength_unit = 1.0\ndepth_gain = 1.0\nb_scale = 1.0"
    );
    let _ = writeln!(s, "use_disturbance_observer = true\nexplicit_gains = true");
    for (k, v) in &d.lqg {
        let _ = writeln!(s, "{} = {v:?}", key(k));
    }
    let _ = writeln!(s, "\n[instances.heading.parameters]");
    for (k, v) in &d.heading {
        if let Some(c) = k.strip_prefix("# ") {
            let _ = writeln!(s, "# {c} = {v:?}");
        } else {
            let _ = writeln!(s, "{} = {v:?}", key(k));
        }
    }
    s
}

fn key(k: &str) -> String {
    if k.contains('[') {
        format!("\"{k}\"")
    } else {
        k.to_string()
    }
}

fn join(x: &[f64]) -> String {
    x.iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(",")
}
