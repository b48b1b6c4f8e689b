//! Moving values between the FMUs and the master's value store.
//!
//! Every variable the master reads or writes has a slot in one `Vec<f64>` (integers and
//! Booleans as f64), keyed by instance, value reference and wire type, so aliases share a
//! slot. An evaluation order ([`Node`]s) is compiled once into [`Op`]s: consecutive reads (or
//! writes) of one instance become one batch per wire type, i.e. one `fmi2GetReal` /
//! `fmi3GetFloat64` call instead of one per variable.

use super::plan::{Connection, Scalar};
use super::wiring::Node;
use crate::importer::{parse_start, FmiError, Simulator};
use crate::model_description::{ModelDescription, Variable, Wire};
use std::collections::HashMap;

/// The value store's slot allocation.
#[derive(Default)]
pub(super) struct Slots {
    of: HashMap<(usize, u32, Wire), usize>,
    /// The store's initial contents: each variable's start value (0 without one).
    pub values: Vec<f64>,
}

impl Slots {
    /// The slot of variable `v` of instance `inst`, allocated on first use.
    pub fn slot(&mut self, inst: usize, v: &Variable) -> usize {
        let values = &mut self.values;
        *self
            .of
            .entry((inst, v.value_reference, v.wire))
            .or_insert_with(|| {
                let start = v.start.as_deref().and_then(|s| parse_start(s).ok());
                values.push(start.unwrap_or(0.0));
                values.len() - 1
            })
    }
}

/// Value references of one type and the slots their values come from or go to.
#[derive(Default, Clone)]
pub(super) struct Batch {
    vrs: Vec<u32>,
    slots: Vec<usize>,
}

/// One batch per wire type, in [`Wire`] order (for FMI 2.0: Real, Integer, Boolean).
#[derive(Default, Clone)]
pub(super) struct Transfer {
    batches: Vec<(Wire, Batch)>,
}

impl Transfer {
    pub fn push(&mut self, wire: Wire, vr: u32, slot: usize) {
        let at = match self.batches.binary_search_by_key(&wire, |(w, _)| *w) {
            Ok(at) => at,
            Err(at) => {
                self.batches.insert(at, (wire, Batch::default()));
                at
            }
        };
        let b = &mut self.batches[at].1;
        b.vrs.push(vr);
        b.slots.push(slot);
    }

    /// The part of this transfer whose slots `keep` accepts, in the same order.
    pub fn retain(&self, keep: impl Fn(usize) -> bool) -> Transfer {
        let part = |b: &Batch| {
            let (vrs, slots) = b
                .vrs
                .iter()
                .zip(&b.slots)
                .filter(|&(_, &s)| keep(s))
                .unzip();
            Batch { vrs, slots }
        };
        Transfer {
            batches: self
                .batches
                .iter()
                .map(|(w, b)| (*w, part(b)))
                .filter(|(_, b)| !b.vrs.is_empty())
                .collect(),
        }
    }

    /// Every slot, in call order.
    pub fn slots(&self) -> impl Iterator<Item = usize> + '_ {
        self.batches
            .iter()
            .flat_map(|(_, b)| b.slots.iter().copied())
    }
}

pub(super) enum OpKind {
    Read,
    Write,
}

/// A batched read of outputs into the store, or a write of inputs from their sources.
pub(super) struct Op {
    pub kind: OpKind,
    pub inst: usize,
    transfer: Transfer,
    /// For writes: the source slot of each destination slot, in [`Transfer::slots`] order.
    sources: Vec<usize>,
}

/// Compile an evaluation order into batched operations.
pub(super) fn compile(
    order: &[Node],
    connections: &[Connection],
    models: &[&ModelDescription],
    slots: &mut Slots,
) -> Vec<Op> {
    let mut ops: Vec<Op> = Vec::new();
    for &node in order {
        let (kind, v) = match node {
            Node::Out(v) => (OpKind::Read, v),
            Node::In(v) => (OpKind::Write, v),
        };
        let variable = &models[v.instance].variables[v.variable];
        let sl = slots.slot(v.instance, variable);
        let same = |o: &Op| {
            o.inst == v.instance && std::mem::discriminant(&o.kind) == std::mem::discriminant(&kind)
        };
        if !ops.last().is_some_and(same) {
            ops.push(Op {
                kind,
                inst: v.instance,
                transfer: Transfer::default(),
                sources: Vec::new(),
            });
        }
        let op = ops.last_mut().expect("an op was just pushed");
        op.transfer
            .push(variable.wire, variable.value_reference, sl);
    }
    let mut source_of: HashMap<usize, usize> = HashMap::new();
    for c in connections {
        let to = &models[c.to.instance].variables[c.to.variable];
        let from = &models[c.from.instance].variables[c.from.variable];
        let d = slots.slot(c.to.instance, to);
        let s = slots.slot(c.from.instance, from);
        source_of.insert(d, s);
    }
    for op in &mut ops {
        if let OpKind::Write = op.kind {
            op.sources = op.transfer.slots().map(|d| source_of[&d]).collect();
        }
    }
    ops
}

/// The buffer for one FMI call's values.
pub(super) struct Scratch(Vec<f64>);

impl Scratch {
    /// Room for `n` values, enough for any batch over `n` slots.
    pub fn new(n: usize) -> Self {
        Self(vec![0.0; n])
    }
}

/// Execute `op` on `inst`: a read fills the store, a write copies each source slot to its
/// destination and sets the batch.
pub(super) fn execute(
    op: &Op,
    inst: &mut dyn Simulator,
    store: &mut [f64],
    scratch: &mut Scratch,
) -> Result<(), FmiError> {
    match op.kind {
        OpKind::Read => read(inst, &op.transfer, store, scratch),
        OpKind::Write => {
            for (d, &s) in op.transfer.slots().zip(&op.sources) {
                store[d] = store[s];
            }
            write(inst, &op.transfer, store, scratch)
        }
    }
}

/// Get the batch's values into the store.
pub(super) fn read(
    inst: &mut dyn Simulator,
    t: &Transfer,
    store: &mut [f64],
    scratch: &mut Scratch,
) -> Result<(), FmiError> {
    for (wire, b) in &t.batches {
        let buf = &mut scratch.0[..b.vrs.len()];
        inst.get_numbers(*wire, &b.vrs, buf)?;
        for (&s, &x) in b.slots.iter().zip(buf.iter()) {
            store[s] = x;
        }
    }
    Ok(())
}

/// Set the batch from the store.
fn write(
    inst: &mut dyn Simulator,
    t: &Transfer,
    store: &[f64],
    scratch: &mut Scratch,
) -> Result<(), FmiError> {
    for (wire, b) in &t.batches {
        let buf = &mut scratch.0[..b.vrs.len()];
        for (x, &s) in buf.iter_mut().zip(&b.slots) {
            *x = store[s];
        }
        inst.set_numbers(*wire, &b.vrs, buf)?;
    }
    Ok(())
}

/// Set one value (a parameter before initialization, or an event).
pub(super) fn set_value(
    inst: &mut dyn Simulator,
    wire: Wire,
    vr: u32,
    value: &Scalar,
) -> Result<(), FmiError> {
    match value {
        Scalar::Number(x) => inst.set_numbers(wire, &[vr], &[*x]),
        Scalar::Text(s) => inst.set_string(wire, vr, s),
    }
}
