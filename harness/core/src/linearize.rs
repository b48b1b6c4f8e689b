//! `auv-cosim linearize`: the continuous-time A and B of any FMU that
//! provides directional derivatives, at its initial state.
//!
//! States are the variables its `ModelStructure/Derivatives` differentiate,
//! inputs its `causality="input"` Reals; A = ∂der/∂states and B = ∂der/∂inputs
//! come from one `fmi2GetDirectionalDerivative` call per known. Nothing here
//! knows a vehicle except the `--speed` convenience in [`speed_settings`].

use crate::importer::Fmu;
use crate::model_description::{Causality, VarType, Wire};
use anyhow::{bail, Context, Result};
use std::path::Path;

/// A named signal with its unit.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Signal {
    pub name: String,
    pub unit: String,
}

/// ẋ ≈ A δx + B δu about the operating point `x0`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Linearization {
    pub states: Vec<Signal>,
    pub inputs: Vec<Signal>,
    #[serde(rename = "A")]
    pub a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    pub x0: Vec<f64>,
}

impl Linearization {
    /// Position of the state called `name`.
    pub fn state(&self, name: &str) -> Result<usize> {
        position(&self.states, name)
            .with_context(|| format!("the linearization has no state {name:?}"))
    }

    /// Position of the input called `name`.
    pub fn input(&self, name: &str) -> Result<usize> {
        position(&self.inputs, name)
            .with_context(|| format!("the linearization has no input {name:?}"))
    }
}

fn position(signals: &[Signal], name: &str) -> Option<usize> {
    signals.iter().position(|s| s.name == name)
}

/// The AuvPlant convention for straight, level flight at surge speed `u`:
/// start at `u_start = u` with the propeller at the rpm where thrust equals
/// drag (the design library's operating point).
pub fn speed_settings(u: f64) -> Vec<(String, f64)> {
    vec![
        ("u_start".into(), u),
        ("n_cmd".into(), auv_design::linearize::propeller_rpm(u)),
    ]
}

/// Linearize the FMU at `path` after setting `settings` (parameters or input
/// start values) before initialization.
pub fn linearize(path: &Path, settings: &[(String, f64)]) -> Result<Linearization> {
    let fmu = Fmu::load(path)?;
    let md = &fmu.md;
    if !md.co_simulation.provides_directional_derivative {
        bail!(
            "{}: the FMU does not provide directional derivatives",
            path.display()
        );
    }
    if md.derivatives.is_empty() {
        bail!(
            "{}: ModelStructure lists no state derivatives",
            path.display()
        );
    }
    let mut inst = fmu.simulator("linearize", false)?;
    for (name, value) in settings {
        let v = md
            .variable(name)
            .with_context(|| format!("{}: no variable {name:?}", path.display()))?;
        if v.var_type != VarType::Real {
            bail!("{name} is not a Real variable");
        }
        inst.set_numbers(v.wire, &[v.value_reference], &[*value])?;
    }
    inst.setup_experiment(None, 0.0, None)?;
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;

    let signal = |i: usize| Signal {
        name: md.variables[i].name.clone(),
        unit: md.variables[i].unit.clone().unwrap_or_default(),
    };
    let derivative_vrs: Vec<u32> = md
        .derivatives
        .iter()
        .map(|d| md.variables[d.variable].value_reference)
        .collect();
    let state_index: Vec<usize> = md
        .derivatives
        .iter()
        .map(|d| md.variables[d.variable].derivative.map(|s| s - 1))
        .collect::<Option<_>>()
        .context("a state derivative lacks its derivative attribute")?;
    let inputs: Vec<usize> = md
        .with_causality(Causality::Input)
        .filter(|&i| md.variables[i].var_type == VarType::Real)
        .collect();

    let mut column = |known: usize| -> Result<Vec<f64>> {
        let mut out = vec![0.0; derivative_vrs.len()];
        inst.get_directional_derivative(
            &derivative_vrs,
            &[md.variables[known].value_reference],
            &[1.0],
            &mut out,
        )?;
        Ok(out)
    };
    let a_cols: Vec<Vec<f64>> = state_index
        .iter()
        .map(|&s| column(s))
        .collect::<Result<_>>()?;
    let b_cols: Vec<Vec<f64>> = inputs.iter().map(|&u| column(u)).collect::<Result<_>>()?;
    let n = state_index.len();
    let a = (0..n)
        .map(|i| a_cols.iter().map(|c| c[i]).collect())
        .collect();
    let b = (0..n)
        .map(|i| b_cols.iter().map(|c| c[i]).collect())
        .collect();
    let state_vrs: Vec<u32> = state_index
        .iter()
        .map(|&s| md.variables[s].value_reference)
        .collect();
    let mut x0 = vec![0.0; n];
    let wires: Vec<_> = state_index.iter().map(|&s| md.variables[s].wire).collect();
    if let Some(w) = wires.iter().find(|&&w| w != Wire::Float64) {
        bail!("{}: a state is of type {w:?}, not Float64", path.display());
    }
    inst.get_numbers(Wire::Float64, &state_vrs, &mut x0)?;
    Ok(Linearization {
        states: state_index.iter().map(|&i| signal(i)).collect(),
        inputs: inputs.iter().map(|&i| signal(i)).collect(),
        a,
        b,
        x0,
    })
}

/// Human-readable matrices, one row per line.
pub fn render(l: &Linearization) -> String {
    let names = |s: &[Signal]| {
        s.iter()
            .map(|s| format!("{} [{}]", s.name, s.unit))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let matrix = |m: &[Vec<f64>]| {
        m.iter()
            .map(|row| {
                row.iter()
                    .map(|x| format!("{x:>13.5e}"))
                    .collect::<String>()
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    format!(
        "states: {}\ninputs: {}\nx0: {:?}\nA =\n{}\nB =\n{}\n",
        names(&l.states),
        names(&l.inputs),
        l.x0,
        matrix(&l.a),
        matrix(&l.b)
    )
}
