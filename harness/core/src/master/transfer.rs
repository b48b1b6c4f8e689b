//! Moving values between the FMUs and the master's value store.
//!
//! Every variable the master reads or writes has a slot in one `Vec<f64>` (integers and
//! Booleans as f64), keyed by instance, value reference and wire type, so aliases share a
//! slot. An evaluation order ([`Node`]s) is compiled once into [`Op`]s: consecutive reads (or
//! writes) of one instance become one batch per wire type, i.e. one `fmi2GetReal` /
//! `fmi3GetFloat64` call instead of one per variable. An element of an FMI 3.0 array moves
//! with its whole array (the array's value reference carries all its values), so a batch
//! holds one value reference per array and a slot per element.

use super::plan::{Connection, Scalar};
use super::wiring::Node;
use crate::importer::{parse_start, FmiError, Simulator};
use crate::model_description::{ModelDescription, Variable, Wire};
use std::collections::HashMap;

/// The value store's slot allocation.
#[derive(Default)]
pub(super) struct Slots {
    of: HashMap<(usize, u32, Wire, usize), usize>,
    /// The store's initial contents: each variable's start value (0 without one).
    pub values: Vec<f64>,
}

impl Slots {
    /// The slot of variable `v` of instance `inst`, allocated on first use.
    pub fn slot(&mut self, inst: usize, v: &Variable) -> usize {
        let values = &mut self.values;
        *self
            .of
            .entry((
                inst,
                v.value_reference,
                v.wire,
                v.element.map_or(0, |e| e.index),
            ))
            .or_insert_with(|| {
                let start = v.start.as_deref().and_then(|s| parse_start(s).ok());
                values.push(start.unwrap_or(0.0));
                values.len() - 1
            })
    }
}

/// Value references of one type and the slots their values come from or go to: `widths[k]`
/// values (one, or an array's elements) for `vrs[k]`.
#[derive(Default, Clone)]
pub(super) struct Batch {
    vrs: Vec<u32>,
    widths: Vec<usize>,
    slots: Vec<usize>,
}

/// One batch per wire type, in [`Wire`] order (for FMI 2.0: Real, Integer, Boolean).
#[derive(Default, Clone)]
pub(super) struct Transfer {
    batches: Vec<(Wire, Batch)>,
}

impl Transfer {
    fn batch(&mut self, wire: Wire) -> &mut Batch {
        let at = match self.batches.binary_search_by_key(&wire, |(w, _)| *w) {
            Ok(at) => at,
            Err(at) => {
                self.batches.insert(at, (wire, Batch::default()));
                at
            }
        };
        &mut self.batches[at].1
    }

    pub fn push(&mut self, wire: Wire, vr: u32, slot: usize) {
        let b = self.batch(wire);
        b.vrs.push(vr);
        b.widths.push(1);
        b.slots.push(slot);
    }

    /// Variable `ix` of instance `inst` (model `md`): a scalar as [`Transfer::push`], an array
    /// element as its whole array, once per transfer.
    pub fn push_variable(
        &mut self,
        slots: &mut Slots,
        inst: usize,
        md: &ModelDescription,
        ix: usize,
    ) {
        let v = &md.variables[ix];
        if v.element.is_none() {
            let sl = slots.slot(inst, v);
            return self.push(v.wire, v.value_reference, sl);
        }
        let elements: Vec<usize> = v
            .moved_with(ix)
            .map(|e| slots.slot(inst, &md.variables[e]))
            .collect();
        let b = self.batch(v.wire);
        if b.slots.contains(&elements[0]) {
            return;
        }
        b.vrs.push(v.value_reference);
        b.widths.push(elements.len());
        b.slots.extend(elements);
    }

    /// The part of this transfer whose slots `keep` accepts, in the same order (an array
    /// whole when `keep` accepts any of its elements).
    pub fn retain(&self, keep: impl Fn(usize) -> bool) -> Transfer {
        let part = |b: &Batch| {
            let mut out = Batch::default();
            let mut at = 0;
            for (&vr, &w) in b.vrs.iter().zip(&b.widths) {
                let slots = &b.slots[at..at + w];
                at += w;
                if slots.iter().any(|&s| keep(s)) {
                    out.vrs.push(vr);
                    out.widths.push(w);
                    out.slots.extend_from_slice(slots);
                }
            }
            out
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
    /// For writes: the instance holds the store's value of every destination slot, set by
    /// this op's last write. An FMU keeps an input's value until it is set again, so a write
    /// that would change none of them is not made (a 20 Hz autopilot's commands into a
    /// 100 Hz plant: one set in five). [`Op::forget`] clears it when an instance may hold
    /// other values (a new initialization, an FMU state restored).
    held: bool,
}

impl Op {
    /// The instance may no longer hold what this op last wrote.
    pub fn forget(&mut self) {
        self.held = false;
    }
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
        let same = |o: &Op| {
            o.inst == v.instance && std::mem::discriminant(&o.kind) == std::mem::discriminant(&kind)
        };
        if !ops.last().is_some_and(same) {
            ops.push(Op {
                kind,
                inst: v.instance,
                transfer: Transfer::default(),
                sources: Vec::new(),
                held: false,
            });
        }
        let op = ops.last_mut().expect("an op was just pushed");
        op.transfer
            .push_variable(slots, v.instance, models[v.instance], v.variable);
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
            // An array element no connection drives keeps its own value.
            op.sources = op
                .transfer
                .slots()
                .map(|d| source_of.get(&d).copied().unwrap_or(d))
                .collect();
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
/// destination and sets the batch, unless the instance holds every value already (bit for
/// bit).
pub(super) fn execute(
    op: &mut Op,
    inst: &mut dyn Simulator,
    store: &mut [f64],
    scratch: &mut Scratch,
) -> Result<(), FmiError> {
    match op.kind {
        OpKind::Read => read(inst, &op.transfer, store, scratch),
        OpKind::Write => {
            let mut same = op.held;
            for (d, &s) in op.transfer.slots().zip(&op.sources) {
                same &= store[d].to_bits() == store[s].to_bits();
                store[d] = store[s];
            }
            if same {
                return Ok(());
            }
            op.held = false;
            write(inst, &op.transfer, store, scratch)?;
            op.held = true;
            Ok(())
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
        let buf = &mut scratch.0[..b.slots.len()];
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
        let buf = &mut scratch.0[..b.slots.len()];
        for (x, &s) in buf.iter_mut().zip(&b.slots) {
            *x = store[s];
        }
        inst.set_numbers(*wire, &b.vrs, buf)?;
    }
    Ok(())
}

/// What setting one variable (a parameter before initialization, or an event) writes: its
/// value reference and, for an array element, the store slots of the whole array (the element's
/// own at `slot`), since the array's values are set together.
#[derive(Clone)]
pub(super) struct Target {
    pub wire: Wire,
    pub vr: u32,
    /// The variable's slot, written with a number value (None: not kept in the store).
    pub slot: Option<usize>,
    /// For an array element: the slots of every element, in order; empty for a scalar.
    pub array: Vec<usize>,
}

impl Target {
    /// The target of variable `ix` of instance `inst`; `keep` allocates its slot for a scalar
    /// (an element always has one).
    pub fn of(
        slots: &mut Slots,
        inst: usize,
        md: &ModelDescription,
        ix: usize,
        keep: bool,
    ) -> Self {
        let v = &md.variables[ix];
        let array: Vec<usize> = match v.element {
            Some(_) => v
                .moved_with(ix)
                .map(|e| slots.slot(inst, &md.variables[e]))
                .collect(),
            None => Vec::new(),
        };
        let slot = (keep || !array.is_empty()).then(|| slots.slot(inst, v));
        Self {
            wire: v.wire,
            vr: v.value_reference,
            slot,
            array,
        }
    }
}

/// Set `target` to `value`: a number goes into its store slot too; an array element sets the
/// whole array from the store.
pub(super) fn set_value(
    inst: &mut dyn Simulator,
    target: &Target,
    value: &Scalar,
    store: &mut [f64],
) -> Result<(), FmiError> {
    let (wire, vr) = (target.wire, target.vr);
    match value {
        Scalar::Number(x) => {
            if let Some(s) = target.slot {
                store[s] = *x;
            }
            if target.array.is_empty() {
                inst.set_numbers(wire, &[vr], &[*x])
            } else {
                let values: Vec<f64> = target.array.iter().map(|&s| store[s]).collect();
                inst.set_numbers(wire, &[vr], &values)
            }
        }
        Scalar::Text(s) => inst.set_string(wire, vr, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::importer::{Failure, Status, StepOutcome};

    /// An instance that records each set and refuses one when told to.
    #[derive(Default)]
    struct Inputs {
        sets: Vec<Vec<f64>>,
        refuse: bool,
    }

    /// What the calls the test makes return.
    type Done = Result<(), FmiError>;

    impl Simulator for Inputs {
        fn name(&self) -> &str {
            "inputs"
        }
        fn set_numbers(&mut self, _: Wire, _: &[u32], values: &[f64]) -> Done {
            if self.refuse {
                return Err(FmiError {
                    instance: "inputs".into(),
                    call: "fmi2SetReal",
                    failure: Failure::Returned(Status::Error),
                    message: None,
                });
            }
            self.sets.push(values.to_vec());
            Ok(())
        }
        fn set_debug_logging(&mut self, _: bool) -> Done {
            unreachable!()
        }
        fn setup_experiment(&mut self, _: Option<f64>, _: f64, _: Option<f64>) -> Done {
            unreachable!()
        }
        fn enter_initialization_mode(&mut self) -> Done {
            unreachable!()
        }
        fn exit_initialization_mode(&mut self) -> Done {
            unreachable!()
        }
        fn step(&mut self, _: f64, _: f64) -> Result<StepOutcome, FmiError> {
            unreachable!()
        }
        fn terminate(&mut self) -> Done {
            unreachable!()
        }
        fn reset(&mut self) -> Done {
            unreachable!()
        }
        fn get_numbers(&mut self, _: Wire, _: &[u32], _: &mut [f64]) -> Done {
            unreachable!()
        }
        fn set_string(&mut self, _: Wire, _: u32, _: &str) -> Done {
            unreachable!()
        }
        fn get_string(&mut self, _: u32) -> Result<String, FmiError> {
            unreachable!()
        }
        fn save_state(&mut self) -> Result<Vec<u8>, FmiError> {
            unreachable!()
        }
        fn restore_state(&mut self, _: &[u8]) -> Done {
            unreachable!()
        }
        fn get_directional_derivative(
            &mut self,
            _: &[u32],
            _: &[u32],
            _: &[f64],
            _: &mut [f64],
        ) -> Done {
            unreachable!()
        }
    }

    /// A write of slots 2 and 3 (value references 0 and 1) from slots 0 and 1.
    fn write_op() -> Op {
        let mut transfer = Transfer::default();
        transfer.push(Wire::Float64, 0, 2);
        transfer.push(Wire::Float64, 1, 3);
        Op {
            kind: OpKind::Write,
            inst: 0,
            transfer,
            sources: vec![0, 1],
            held: false,
        }
    }

    #[test]
    fn a_write_is_made_again_only_when_a_value_changed_or_the_instance_may_hold_others() {
        let (mut op, mut inst, mut scratch) = (write_op(), Inputs::default(), Scratch::new(2));
        let mut store = vec![1.0, 2.0, 0.0, 0.0];
        let mut write = |op: &mut Op, inst: &mut Inputs, store: &mut [f64]| {
            execute(op, inst, store, &mut scratch)
        };
        write(&mut op, &mut inst, &mut store).unwrap();
        write(&mut op, &mut inst, &mut store).unwrap();
        assert_eq!(
            inst.sets,
            [vec![1.0, 2.0]],
            "the same values are not set twice"
        );
        store[1] = 5.0;
        write(&mut op, &mut inst, &mut store).unwrap();
        // -0.0 and 0.0 compare equal but are different inputs: bits decide.
        store[0] = -0.0;
        write(&mut op, &mut inst, &mut store).unwrap();
        store[0] = 0.0;
        write(&mut op, &mut inst, &mut store).unwrap();
        op.forget();
        write(&mut op, &mut inst, &mut store).unwrap();
        assert_eq!(
            inst.sets,
            [
                vec![1.0, 2.0],
                vec![1.0, 5.0],
                vec![-0.0, 5.0],
                vec![0.0, 5.0],
                vec![0.0, 5.0]
            ]
        );
        assert_eq!(store[2..], [0.0, 5.0], "the destinations hold what was set");
        // A refused set holds nothing: the same values are set again afterwards.
        store[1] = 6.0;
        inst.refuse = true;
        assert!(write(&mut op, &mut inst, &mut store).is_err());
        inst.refuse = false;
        write(&mut op, &mut inst, &mut store).unwrap();
        assert_eq!(inst.sets.last(), Some(&vec![0.0, 6.0]));
        assert_eq!(inst.sets.len(), 6);
    }
}
