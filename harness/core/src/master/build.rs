//! From a plan to a ready [`Master`]: instantiate each FMU, set its parameters, allocate the
//! value store, and compile the channels, probes, exchanges and events against it.

use super::plan::{Plan, Scalar};
use super::transfer::{self, Scratch, Slots, Transfer};
use super::wiring::Wiring;
use super::{Channel, InstanceInfo, Layout, Master};
use crate::importer::{Fmu, Simulator};
use crate::model_description::{Causality, ModelDescription, Wire};
use anyhow::{Context, Result};
use std::sync::Arc;

/// A running instance.
pub(super) struct Inst {
    pub name: String,
    pub instance: Box<dyn Simulator>,
    pub k: u64,
    /// Variables read at each of its communication points (recorded or probed).
    pub reads: Transfer,
}

/// An event compiled against its instance.
pub(super) struct RtEvent {
    pub n: u64,
    pub inst: usize,
    pub wire: Wire,
    pub vr: u32,
    pub value: Scalar,
}

/// A probe over store slots.
pub(super) struct RtProbe {
    pub constant: f64,
    pub terms: Vec<(f64, usize)>,
}

/// Instantiate and compile `plan` (its FMUs in `fmus`, one per instance).
pub(super) fn build(plan: &Plan, wiring: &Wiring, fmus: Vec<Arc<Fmu>>) -> Result<Master> {
    let models: Vec<&ModelDescription> = fmus.iter().map(|f| &f.md).collect();
    let grid = plan.grid;
    let mut slots = Slots::default();
    let mut layout = Layout {
        instances: Vec::new(),
        channels: Vec::new(),
        probes: Vec::new(),
        start_time: grid.t0,
        step: grid.h,
        steps: grid.last(),
        output_every: plan.output_every,
    };
    let mut insts = Vec::new();
    let mut channel_slots = Vec::new();
    let mut param_slots = Vec::new();
    for (i, p) in plan.instances.iter().enumerate() {
        let (fmu, md) = (&fmus[i], models[i]);
        let mut instance = fmu
            .simulator(&p.name, p.debug_logging)
            .with_context(|| format!("instantiating '{}'", p.name))?;
        let stop = grid.instance_stop(p.decimation);
        instance.setup_experiment(plan.tolerance, grid.t0, Some(stop))?;
        let mut these = Vec::new();
        for s in &p.parameters {
            let v = &md.variables[s.variable];
            transfer::set_value(&mut *instance, v.wire, v.value_reference, &s.value)?;
            these.push(match s.value {
                Scalar::Number(x) => {
                    let sl = slots.slot(i, v);
                    slots.values[sl] = x;
                    Some(sl)
                }
                Scalar::Text(_) => None,
            });
        }
        param_slots.push(these);
        let mut reads = Transfer::default();
        for &ix in &p.record {
            let v = &md.variables[ix];
            let sl = slots.slot(i, v);
            reads.push(v.wire, v.value_reference, sl);
            layout.channels.push(Channel {
                instance: i,
                variable: v.name.clone(),
                causality: v.causality,
                var_type: v.var_type,
                unit: v.unit.clone(),
                description: v.description.clone(),
            });
            channel_slots.push(sl);
        }
        layout.instances.push(InstanceInfo {
            name: p.name.clone(),
            decimation: p.decimation,
            model_identifier: md.co_simulation.model_identifier.clone(),
            outputs: md
                .with_causality(Causality::Output)
                .map(|ix| md.variables[ix].name.clone())
                .collect(),
        });
        insts.push(Inst {
            name: p.name.clone(),
            instance,
            k: p.decimation,
            reads,
        });
    }
    let probes = compile_probes(plan, &models, &mut slots, &mut insts, &mut layout);
    let ops = transfer::compile(&wiring.run, &plan.connections, &models, &mut slots);
    let init_ops = transfer::compile(&wiring.init, &plan.connections, &models, &mut slots);
    let source_slots = plan
        .connections
        .iter()
        .map(|c| {
            slots.slot(
                c.from.instance,
                &models[c.from.instance].variables[c.from.variable],
            )
        })
        .collect();
    let events = plan
        .events
        .iter()
        .map(|e| {
            let v = &models[e.var.instance].variables[e.var.variable];
            RtEvent {
                n: e.n,
                inst: e.var.instance,
                wire: v.wire,
                vr: v.value_reference,
                value: e.value.clone(),
            }
        })
        .collect();
    let store = slots.values;
    Ok(Master {
        plan: plan.clone(),
        initial_store: store.clone(),
        param_slots,
        layout,
        insts,
        ops,
        init_ops,
        init_loop: wiring.init_loop.clone(),
        source_slots,
        events,
        probes,
        scratch: Scratch::new(store.len()),
        store,
        channel_slots,
        grid,
        _fmus: fmus,
    })
}

/// Probes over store slots; a probed variable that is not recorded is read too.
fn compile_probes(
    plan: &Plan,
    models: &[&ModelDescription],
    slots: &mut Slots,
    insts: &mut [Inst],
    layout: &mut Layout,
) -> Vec<RtProbe> {
    let mut out = Vec::new();
    for p in &plan.probes {
        let mut terms = Vec::new();
        for &(c, id) in &p.terms {
            let v = &models[id.instance].variables[id.variable];
            let sl = slots.slot(id.instance, v);
            let reads = &mut insts[id.instance].reads;
            if !reads.slots().any(|s| s == sl) {
                reads.push(v.wire, v.value_reference, sl);
            }
            terms.push((c, sl));
        }
        layout.probes.push(p.name.clone());
        out.push(RtProbe {
            constant: p.constant,
            terms,
        });
    }
    out
}
