//! Moving values between the FMUs and the master's value store.
//!
//! Every variable the master reads or writes has a slot in one `Vec<f64>` (Integer and
//! Boolean values as f64), keyed by instance, value reference and wire type, so aliases share
//! a slot. An evaluation order ([`Node`]s) is compiled once into [`Op`]s: consecutive reads
//! (or writes) of one instance become one batch per type, i.e. one `fmi2GetReal` /
//! `fmi2SetReal` call instead of one per variable.

use super::plan::{Connection, Scalar};
use super::wiring::Node;
use crate::importer::{parse_start, FmiError, Instance, Status};
use crate::model_description::{ModelDescription, ValueType, VarType, Variable};
use std::collections::HashMap;

/// The value store's slot allocation.
#[derive(Default)]
pub(super) struct Slots {
    of: HashMap<(usize, u32, ValueType), usize>,
    /// The store's initial contents: each variable's start value (0 without one).
    pub values: Vec<f64>,
}

impl Slots {
    /// The slot of variable `v` of instance `inst`, allocated on first use.
    pub fn slot(&mut self, inst: usize, v: &Variable) -> usize {
        let values = &mut self.values;
        *self
            .of
            .entry((inst, v.value_reference, v.var_type.value_type()))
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

/// One batch per FMI get/set family.
#[derive(Default, Clone)]
pub(super) struct Transfer {
    real: Batch,
    integer: Batch,
    boolean: Batch,
}

impl Transfer {
    pub fn push(&mut self, t: VarType, vr: u32, slot: usize) {
        let b = match t.value_type() {
            ValueType::Real => &mut self.real,
            ValueType::Integer => &mut self.integer,
            _ => &mut self.boolean,
        };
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
            real: part(&self.real),
            integer: part(&self.integer),
            boolean: part(&self.boolean),
        }
    }

    /// Every slot, in call order (Real, Integer, Boolean).
    pub fn slots(&self) -> impl Iterator<Item = usize> + '_ {
        [&self.real, &self.integer, &self.boolean]
            .into_iter()
            .flat_map(|b| b.slots.iter().copied())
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
            .push(variable.var_type, variable.value_reference, sl);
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

/// Buffers for one FMI call's values.
pub(super) struct Scratch {
    f: Vec<f64>,
    i: Vec<i32>,
    b: Vec<bool>,
}

impl Scratch {
    /// Room for `n` values, enough for any batch over `n` slots.
    pub fn new(n: usize) -> Self {
        Self {
            f: vec![0.0; n],
            i: vec![0; n],
            b: vec![false; n],
        }
    }
}

/// Execute `op` on `inst`: a read fills the store, a write copies each source slot to its
/// destination and sets the batch.
pub(super) fn execute(
    op: &Op,
    inst: &mut Instance,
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
    inst: &mut Instance,
    t: &Transfer,
    store: &mut [f64],
    scratch: &mut Scratch,
) -> Result<(), FmiError> {
    let (sf, si, sb) = (&mut scratch.f, &mut scratch.i, &mut scratch.b);
    let n = t.real.vrs.len();
    if n > 0 {
        inst.get(&t.real.vrs, &mut sf[..n])?;
        for (k, &s) in t.real.slots.iter().enumerate() {
            store[s] = sf[k];
        }
    }
    let n = t.integer.vrs.len();
    if n > 0 {
        inst.get(&t.integer.vrs, &mut si[..n])?;
        for (k, &s) in t.integer.slots.iter().enumerate() {
            store[s] = si[k] as f64;
        }
    }
    let n = t.boolean.vrs.len();
    if n > 0 {
        inst.get(&t.boolean.vrs, &mut sb[..n])?;
        for (k, &s) in t.boolean.slots.iter().enumerate() {
            store[s] = sb[k] as i32 as f64;
        }
    }
    Ok(())
}

/// Set the batch from the store.
fn write(
    inst: &mut Instance,
    t: &Transfer,
    store: &[f64],
    scratch: &mut Scratch,
) -> Result<(), FmiError> {
    let (sf, si, sb) = (&mut scratch.f, &mut scratch.i, &mut scratch.b);
    let n = t.real.vrs.len();
    if n > 0 {
        for (k, &s) in t.real.slots.iter().enumerate() {
            sf[k] = store[s];
        }
        inst.set(&t.real.vrs, &sf[..n])?;
    }
    let n = t.integer.vrs.len();
    if n > 0 {
        for (k, &s) in t.integer.slots.iter().enumerate() {
            si[k] = store[s] as i32;
        }
        inst.set(&t.integer.vrs, &si[..n])?;
    }
    let n = t.boolean.vrs.len();
    if n > 0 {
        for (k, &s) in t.boolean.slots.iter().enumerate() {
            sb[k] = store[s] != 0.0;
        }
        inst.set(&t.boolean.vrs, &sb[..n])?;
    }
    Ok(())
}

/// Set one value (a parameter before initialization, or an event).
pub(super) fn set_value(
    inst: &mut Instance,
    t: VarType,
    vr: u32,
    value: &Scalar,
) -> Result<Status, FmiError> {
    let x = match value {
        Scalar::Number(x) => *x,
        Scalar::Text(s) => return inst.set(&[vr], std::slice::from_ref(s)),
    };
    match t.value_type() {
        ValueType::Real => inst.set(&[vr], &[x]),
        ValueType::Integer => inst.set(&[vr], &[x as i32]),
        _ => inst.set(&[vr], &[x != 0.0]),
    }
}
