//! From a plan to a ready [`Master`]: instantiate each FMU, set its parameters, allocate the
//! value store, and compile the channels, probes, exchanges and events against it.

use super::plan::{Connection, InstancePlan, Plan, Scalar, VarId};
use super::transfer::{self, Scratch, Slots, Target, Transfer};
use super::wiring::Wiring;
use super::{Channel, InstanceInfo, Layout, Master};
use crate::importer::isolated::Isolated;
use crate::importer::{Fmu, Simulator};
use crate::model_description::{Causality, ModelDescription};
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
    pub target: Target,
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
    let mut param_targets = Vec::new();
    for (i, p) in plan.instances.iter().enumerate() {
        let (fmu, md) = (&fmus[i], models[i]);
        let mut instance =
            instantiate(plan, p, fmu).with_context(|| format!("instantiating '{}'", p.name))?;
        let stop = grid.instance_stop(p.decimation);
        instance.setup_experiment(plan.tolerance, grid.t0, Some(stop))?;
        let mut these = Vec::new();
        for s in &p.parameters {
            let number = matches!(s.value, Scalar::Number(_));
            let target = Target::of(&mut slots, i, md, s.variable, number);
            transfer::set_value(&mut *instance, &target, &s.value, &mut slots.values)?;
            these.push(target);
        }
        param_targets.push(these);
        let mut reads = Transfer::default();
        for &ix in &p.record {
            let v = &md.variables[ix];
            let sl = slots.slot(i, v);
            reads.push_variable(&mut slots, i, md, ix);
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
        layout
            .instances
            .push(instance_info(&p.name, p.decimation, md));
        insts.push(Inst {
            name: p.name.clone(),
            instance,
            k: p.decimation,
            reads,
        });
    }
    let probes = compile_probes(plan, &models, &mut slots, &mut insts, &mut layout);
    // The reads before the recorded variables and the exchange after them, compiled apart so
    // that no batch spans the point where the row is read.
    let (before, after) = wiring.run.split_at(wiring.record_after);
    let mut ops = transfer::compile(before, &plan.connections, &models, &mut slots);
    let record_at = ops.len();
    ops.extend(transfer::compile(
        after,
        &plan.connections,
        &models,
        &mut slots,
    ));
    let delayed = wiring
        .delayed
        .iter()
        .map(|&c| connection_name(plan, &models, &plan.connections[c]))
        .collect();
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
            let (inst, md) = (e.var.instance, models[e.var.instance]);
            RtEvent {
                n: e.n,
                inst,
                target: Target::of(&mut slots, inst, md, e.var.variable, false),
                value: e.value.clone(),
            }
        })
        .collect();
    let store = slots.values;
    Ok(Master {
        plan: plan.clone(),
        initial_store: store.clone(),
        param_targets,
        layout,
        insts,
        ops,
        record_at,
        delayed,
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

/// Instance `p` of `fmu`: in this process, or in a child when the plan isolates it.
fn instantiate(plan: &Plan, p: &InstancePlan, fmu: &Fmu) -> Result<Box<dyn Simulator>> {
    let (Some(limit), Some(host)) = (p.isolated, &plan.host) else {
        return fmu.simulator(&p.name, p.debug_logging);
    };
    let fmi3 = fmu.md.fmi_version.starts_with("3.");
    let isolated = Isolated::spawn(host, &fmu.source, &p.name, p.debug_logging, fmi3, limit)?;
    Ok(Box::new(isolated))
}

/// What the sinks learn of an instance: its name, rate, model and outputs.
fn instance_info(name: &str, decimation: u64, md: &ModelDescription) -> InstanceInfo {
    InstanceInfo {
        name: name.to_string(),
        decimation,
        model_identifier: md.co_simulation.model_identifier.clone(),
        outputs: md
            .with_causality(Causality::Output)
            .map(|ix| md.variables[ix].name.clone())
            .collect(),
    }
}

/// `a.y -> b.u`.
fn connection_name(plan: &Plan, models: &[&ModelDescription], c: &Connection) -> String {
    let name = |v: VarId| {
        let var = &models[v.instance].variables[v.variable].name;
        format!("{}.{var}", plan.instances[v.instance].name)
    };
    format!("{} -> {}", name(c.from), name(c.to))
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
                reads.push_variable(slots, id.instance, models[id.instance], id.variable);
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
