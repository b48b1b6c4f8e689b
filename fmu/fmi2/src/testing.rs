//! Checks every model crate runs in its tests, through the safe instance
//! API: one implementation instead of a copy per FMU.

use crate::description::guid;
use crate::instance::Instance;
use crate::logger::Logger;
use crate::model::Model;
use crate::variables::{vr_by_name, Kind, Value};

/// A fresh instance without a logger, `settings` (parameters or input start
/// values; Integers and Booleans given as numbers) applied, initialized at t = 0.
pub fn initialized<M: Model>(settings: &[(&str, f64)]) -> Result<Instance<M>, String> {
    let logger = Logger::new(None, std::ptr::null_mut(), "test", false);
    let mut inst = Instance::<M>::new(
        logger,
        crate::types::CO_SIMULATION,
        &guid(&M::INFO, M::VARIABLES),
    )
    .map_err(|f| f.message)?;
    for &(name, x) in settings {
        let vr = vr_by_name(M::VARIABLES, name).ok_or_else(|| format!("no variable {name:?}"))?;
        let kind = M::VARIABLES[vr as usize].kind;
        let value = match kind {
            Kind::Integer => Value::Integer(x as i32),
            Kind::Boolean => Value::Boolean(x != 0.0),
            _ => Value::Real(x),
        };
        inst.set("set", kind, &[vr], &[value])
            .map_err(|f| f.message)?;
    }
    inst.setup_experiment(0.0, None).map_err(|f| f.message)?;
    inst.enter_initialization_mode().map_err(|f| f.message)?;
    inst.exit_initialization_mode().map_err(|f| f.message)?;
    Ok(inst)
}

/// Every Real of the instance, as bits.
fn reals<M: Model>(inst: &mut Instance<M>) -> Result<Vec<u64>, String> {
    let vrs: Vec<u32> = (0..M::VARIABLES.len() as u32)
        .filter(|&i| M::VARIABLES[i as usize].kind == Kind::Real)
        .collect();
    let mut out = Vec::with_capacity(vrs.len());
    inst.get("get", Kind::Real, &vrs, &mut |_, v| {
        if let Value::Real(x) = v {
            out.push(x.to_bits())
        }
    })
    .map_err(|f| f.message)?;
    Ok(out)
}

fn run<M: Model>(
    inst: &mut Instance<M>,
    t0: f64,
    h: f64,
    steps: usize,
) -> Result<Vec<Vec<u64>>, String> {
    (0..steps)
        .map(|k| {
            inst.do_step(t0 + k as f64 * h, h).map_err(|f| f.message)?;
            reals(inst)
        })
        .collect()
}

/// Run `before` steps of `h`, serialize the FMU state, then continue
/// `after` steps both in the instance and in a fresh instance that
/// deserialized the bytes: every Real must agree bit for bit. This catches a
/// model whose `save`/`restore` forgets state, or whose derived data (e.g.
/// gains designed at initialization) is lost in a deserialized instance.
pub fn serialized_state_continues_identically<M: Model>(
    settings: &[(&str, f64)],
    h: f64,
    before: usize,
    after: usize,
) -> Result<(), String> {
    let mut a = initialized::<M>(settings)?;
    run(&mut a, 0.0, h, before)?;
    let bytes = a.serialize(&a.get_state().map_err(|f| f.message)?);
    let t = before as f64 * h;
    let expected = run(&mut a, t, h, after)?;
    let mut b = initialized::<M>(&[])?;
    let state = b.deserialize(&bytes)?;
    b.set_state(&state).map_err(|f| f.message)?;
    let got = run(&mut b, t, h, after)?;
    match expected.iter().zip(&got).position(|(x, y)| x != y) {
        None => Ok(()),
        Some(k) => Err(format!(
            "step {} after restoring differs from the original run",
            k + 1
        )),
    }
}
