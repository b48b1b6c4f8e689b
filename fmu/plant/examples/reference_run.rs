//! Rust-side reference trajectory of AuvPlant, without the C ABI or any
//! importer: the model driven through the layer's safe API. The Python
//! tests compare `fmpy.simulate_fmu` of the archive against it.
//!
//! Usage: reference_run STOP STEP [TIME:VARIABLE=VALUE ...]
//! Each change is applied at the first communication point t >= TIME;
//! `init:VARIABLE=VALUE` sets a parameter or start value before initialization.
//! Prints CSV: time and every output, full precision.

use auv_plant::{variables::VARIABLES, AuvPlant};
use fmi2::instance::Instance;
use fmi2::variables::{Causality, Kind, Value};
use fmi2::{vr, Logger, Model};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |s: &str| s.parse::<f64>().map_err(|e| format!("{s:?}: {e}"));
    let [stop, step, ..] = args.as_slice() else {
        return Err("usage: reference_run STOP STEP [TIME:VARIABLE=VALUE ...]".into());
    };
    let (stop, step) = (number(stop)?, number(step)?);
    let mut changes = Vec::new();
    let mut before_init = Vec::new();
    for a in &args[2..] {
        let (t, rest) = a
            .split_once(':')
            .ok_or_else(|| format!("{a:?}: expected TIME:VARIABLE=VALUE"))?;
        let (name, value) = rest
            .split_once('=')
            .ok_or_else(|| format!("{a:?}: expected TIME:VARIABLE=VALUE"))?;
        if !VARIABLES.iter().any(|v| v.name == name) {
            return Err(format!("{a:?}: AuvPlant has no variable {name:?}"));
        }
        let change = (vr(VARIABLES, name), number(value)?);
        if t == "init" {
            before_init.push(change);
        } else {
            changes.push((number(t)?, change.0, change.1));
        }
    }
    let guid = fmi2::description::guid(&AuvPlant::INFO, AuvPlant::VARIABLES);
    let mut p = Instance::<AuvPlant>::new(
        Logger::new(None, std::ptr::null_mut(), "plant", false),
        1,
        &guid,
    )
    .map_err(|f| f.message)?;
    let fault = |f: fmi2::instance::Fault| f.message;
    for (vr, value) in before_init {
        p.set("set", Kind::Real, &[vr], &[Value::Real(value)])
            .map_err(fault)?;
    }
    p.setup_experiment(0.0, Some(stop)).map_err(fault)?;
    p.enter_initialization_mode().map_err(fault)?;
    p.exit_initialization_mode().map_err(fault)?;
    let outputs: Vec<u32> = (0..VARIABLES.len() as u32)
        .filter(|&i| VARIABLES[i as usize].causality == Causality::Output)
        .collect();
    let names: Vec<&str> = outputs
        .iter()
        .map(|&i| VARIABLES[i as usize].name)
        .collect();
    println!("time,{}", names.join(","));
    let n = (stop / step).round() as usize;
    for k in 0..=n {
        let t = k as f64 * step;
        let mut row = vec![format!("{t:?}")];
        p.get("get", Kind::Real, &outputs, &mut |_, v| {
            if let Value::Real(x) = v {
                row.push(format!("{x:?}"));
            }
        })
        .map_err(fault)?;
        println!("{}", row.join(","));
        if k == n {
            break;
        }
        for &(tc, vr, value) in &changes {
            if tc <= t + 1e-9 && tc > t - step + 1e-9 {
                p.set("set", Kind::Real, &[vr], &[Value::Real(value)])
                    .map_err(fault)?;
            }
        }
        p.do_step(t, step).map_err(fault)?;
    }
    Ok(())
}
