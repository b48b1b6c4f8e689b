//! The run loop, steppable: a [`Cursor`] says where a run stands, [`Master::advance_to`]
//! moves it on to a base step, [`Master::end`] terminates the instances and finishes the
//! sinks. [`Master::run`] is a cursor advanced to the last base step and ended; a caller that
//! advances a cursor a base step at a time makes the same calls in the same order. So there
//! is one loop, whoever drives it.
//!
//! At every base step: apply events, exchange connected values in the evaluation order, read
//! what is recorded, hand the row to the sinks; then, on the way to the next base step, step
//! every instance whose communication point it is. The sinks of every base step get each row;
//! the others (files, result tables) every `output_every`-th one and the last. With timing on
//! ([`Master::cursor`]), some base steps are timed call by call ([`super::timing`]).

use super::build::Inst;
use super::timing::{Timer, Watch};
use super::transfer::{self, Op, Transfer};
use super::{Columns, Master, Row, RunError, RunStats, Sink, Termination};
use crate::importer::{FmiError, StepOutcome};
use anyhow::{bail, Result};

/// The most passes of the initialization exchange before it counts as not settling.
const INIT_PASSES: usize = 100;

/// `e` with the simulated time, printed at the resolution of the base step `h`.
fn at_time(e: FmiError, t: f64, h: f64) -> anyhow::Error {
    super::FailedCall::new(e, t, h).into()
}

/// Hand `row` to the sinks: to each that takes every base step, and, when it is an `output`
/// row, to the others with the instances fresh since the last output row (`since`, which
/// gathers the fresh flags of the rows in between).
fn hand_out(
    sinks: &mut [&mut dyn Sink],
    every: &[bool],
    row: &Row,
    since: &mut [bool],
    output: bool,
) -> Result<()> {
    for (s, &f) in since.iter_mut().zip(row.fresh) {
        *s |= f;
    }
    let out = Row {
        fresh: since,
        ..*row
    };
    for (sink, &every) in sinks.iter_mut().zip(every) {
        match (every, output) {
            (true, _) => sink.row(row)?,
            (false, true) => sink.row(&out)?,
            (false, false) => {}
        }
    }
    if output {
        since.fill(false);
    }
    Ok(())
}

/// Where a run stands: the last row handed out, and what the loop carries from one base step
/// to the next. Made by [`Master::cursor`] for one set of sinks: every call that moves it on
/// must get the same sinks, in the same order.
pub struct Cursor {
    /// The base step of the last row handed out (`None`: not initialized yet).
    pub(super) at: Option<u64>,
    /// The time of that row.
    pub(super) time: f64,
    pub(super) next_event: usize,
    /// Per instance: is the current base step one of its communication points?
    pub(super) fresh: Vec<bool>,
    /// Per instance: a communication point since the last output row.
    pub(super) fresh_since: Vec<bool>,
    /// Per sink: does it take every base step?
    every: Vec<bool>,
    wanted: Vec<usize>,
    reads: Vec<Transfer>,
    pub(super) row: Vec<f64>,
    output_every: u64,
    pub(super) stats: RunStats,
    /// No step is left: the last base step is done, or an FMU ended the simulation.
    pub(super) ended: bool,
    /// An error ended the run.
    pub(super) failed: bool,
    pub(super) timer: Option<Timer>,
}

impl Cursor {
    /// The time of the last row handed out (the start time before initialization).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The base step of the last row handed out.
    pub fn base_step(&self) -> Option<u64> {
        self.at
    }

    /// The last row handed out: channel values then probe values (NaN before initialization
    /// and in the columns no sink reads).
    pub fn values(&self) -> &[f64] {
        &self.row
    }

    /// Has the run reached its end (the last base step, or an FMU ended it)?
    pub fn ended(&self) -> bool {
        self.ended
    }

    /// What the run did so far (with the timing up to now, when it is timed).
    pub fn stats(&self) -> RunStats {
        let mut s = self.stats.clone();
        s.timing = self.timer.as_ref().map(Timer::now);
        s
    }

    /// The row just made, of base step `n` at `time`, to the sinks ([`hand_out`]; `output`:
    /// an output row), and the cursor at it: the same for a communication point as for the
    /// last row of a run an FMU ended.
    fn hand_out(
        &mut self,
        sinks: &mut [&mut dyn Sink],
        n: u64,
        time: f64,
        output: bool,
    ) -> Result<()> {
        let r = Row {
            n,
            time,
            values: &self.row,
            fresh: &self.fresh,
            timing: self.timer.as_ref().map(|t| &t.timing),
        };
        hand_out(sinks, &self.every, &r, &mut self.fresh_since, output)?;
        self.at = Some(n);
        self.time = time;
        self.stats.base_steps = n;
        self.stats.end_time = time;
        Ok(())
    }
}

/// The error of a call on a cursor whose run has failed already.
#[derive(Debug)]
pub struct AlreadyFailed;

impl std::fmt::Display for AlreadyFailed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the run failed before, it cannot go on")
    }
}

impl std::error::Error for AlreadyFailed {}

impl Master {
    /// Initialize, step to the stop time and feed every communication point to `sinks`.
    /// `progress` is called with the base step index now and then.
    pub fn run(
        &mut self,
        sinks: &mut [&mut dyn Sink],
        progress: &mut dyn FnMut(u64),
    ) -> Result<RunStats, RunError> {
        self.run_with(sinks, progress, false)
    }

    /// [`Master::run`], timing the instances' calls when `timed` ([`RunStats::timing`]).
    pub fn run_with(
        &mut self,
        sinks: &mut [&mut dyn Sink],
        progress: &mut dyn FnMut(u64),
        timed: bool,
    ) -> Result<RunStats, RunError> {
        let mut cursor = self.cursor(sinks, timed);
        let last = self.grid.last();
        let outcome = self.advance_to(&mut cursor, sinks, last, progress);
        progress(cursor.stats.base_steps);
        self.end(cursor, sinks, outcome)
    }

    /// A cursor before initialization, for these `sinks` (which columns they read, which take
    /// every base step); `timed`: time the instances' calls. No FMU is called.
    pub fn cursor(&self, sinks: &[&mut dyn Sink], timed: bool) -> Cursor {
        let wanted = self.wanted_columns(sinks);
        let reads = self.reads_of(&wanted);
        let k = self.insts.len();
        Cursor {
            at: None,
            time: self.grid.t0,
            next_event: 0,
            fresh: vec![false; k],
            fresh_since: vec![false; k],
            every: sinks.iter().map(|s| s.every_base_step()).collect(),
            wanted,
            reads,
            row: vec![f64::NAN; self.channel_slots.len() + self.probes.len()],
            output_every: self.plan.output_every.unwrap_or(1),
            stats: RunStats {
                base_steps: 0,
                fmu_steps: 0,
                end_time: self.grid.t0,
                terminated: None,
                timing: None,
            },
            ended: false,
            failed: false,
            timer: timed.then(|| Timer::new(k)),
        }
    }

    /// The index of the last base step.
    pub fn last_base_step(&self) -> u64 {
        self.grid.last()
    }

    /// Move `cursor` on until the row of base step `n` (at most the last) has been handed to
    /// `sinks`, or the run ends; the first call initializes the instances and hands out the
    /// row at the start time. An error ends the run: later calls fail with [`AlreadyFailed`].
    pub fn advance_to(
        &mut self,
        cursor: &mut Cursor,
        sinks: &mut [&mut dyn Sink],
        n: u64,
        progress: &mut dyn FnMut(u64),
    ) -> Result<()> {
        if cursor.failed {
            return Err(AlreadyFailed.into());
        }
        let result = self.advance_inner(cursor, sinks, n, progress);
        if result.is_err() {
            cursor.failed = true;
        }
        result
    }

    fn advance_inner(
        &mut self,
        c: &mut Cursor,
        sinks: &mut [&mut dyn Sink],
        target: u64,
        progress: &mut dyn FnMut(u64),
    ) -> Result<()> {
        let h = self.grid.h;
        let last = self.grid.last();
        if c.at.is_none() {
            self.initialize()?;
            self.point(c, sinks, 0, progress)?;
        }
        while let Some(n) = c.at.filter(|&n| n < target.min(last) && !c.ended) {
            let t = self.grid.time(n);
            let mut watch = c.timer.as_mut().and_then(Timer::watch);
            if let Some(w) = watch.as_mut() {
                w.restart();
            }
            let (steps, ended) = self
                .step_fresh(n, &c.fresh, c.timer.as_mut())
                .map_err(|e| at_time(e, t, h))?;
            c.stats.fmu_steps += steps;
            if let Some(timer) = c.timer.as_mut() {
                timer.end_step(n);
            }
            if let Some(end) = ended {
                // As fmpy: one last row at the FMU's last successful time, with what every
                // instance that stepped reports after its step.
                // No exchange: an FMU that ended the simulation takes no more inputs.
                self.read_fresh(&c.fresh, &c.reads, None)
                    .map_err(|e| at_time(e, end.time, h))?;
                self.fill_row(&c.wanted, &mut c.row);
                c.hand_out(sinks, n + 1, end.time, true)?;
                c.stats.terminated = Some(end);
                c.ended = true;
                break;
            }
            self.point(c, sinks, n + 1, progress)?;
        }
        if c.at == Some(last) {
            c.ended = true;
        }
        Ok(())
    }

    /// Base step `n`'s communication point: events, the exchange, the reads, and the row to
    /// the sinks.
    fn point(
        &mut self,
        c: &mut Cursor,
        sinks: &mut [&mut dyn Sink],
        n: u64,
        progress: &mut dyn FnMut(u64),
    ) -> Result<()> {
        let h = self.grid.h;
        let t = self.grid.time(n);
        for (i, inst) in self.insts.iter().enumerate() {
            c.fresh[i] = self.grid.fresh(n, inst.k);
        }
        if let Some(timer) = c.timer.as_mut() {
            timer.begin_step(n, &c.fresh);
        }
        let mut watch = c.timer.as_mut().and_then(Timer::watch);
        while c.next_event < self.events.len() && self.events[c.next_event].n == n {
            let e = &self.events[c.next_event];
            let inst = &mut self.insts[e.inst].instance;
            transfer::set_value(&mut **inst, &e.target, &e.value, &mut self.store)
                .map_err(|x| at_time(x, t, h))?;
            if let Some(w) = watch.as_mut() {
                w.get_set(e.inst);
            }
            c.next_event += 1;
        }
        self.exchange(&c.fresh, &c.reads, &c.wanted, &mut c.row, watch)
            .map_err(|e| at_time(e, t, h))?;
        if let Some(timer) = c.timer.as_mut() {
            timer.row_made();
        }
        let output = n.is_multiple_of(c.output_every) || n == self.grid.last();
        c.hand_out(sinks, n, t, output)?;
        if n.is_multiple_of(256) {
            progress(n);
        }
        Ok(())
    }

    /// End the run `cursor` is at: terminate every instance (unless `outcome`, the result of
    /// the last call on the cursor, or an earlier one failed), then call [`Sink::finish`] on
    /// every sink, on every path, so that recordings stay valid up to a failure.
    pub fn end(
        &mut self,
        cursor: Cursor,
        sinks: &mut [&mut dyn Sink],
        outcome: Result<()>,
    ) -> Result<RunStats, RunError> {
        let h = self.grid.h;
        let mut stats = cursor.stats();
        let mut result = outcome;
        if result.is_ok() && !cursor.failed && cursor.at.is_some() {
            let t = stats.end_time;
            for inst in &mut self.insts {
                if let Err(e) = inst.instance.terminate() {
                    result = Err(at_time(e, t, h));
                    break;
                }
            }
        }
        for s in sinks.iter_mut() {
            if let Err(e) = s.finish() {
                if result.is_ok() {
                    result = Err(e);
                }
            }
        }
        if let Some(t) = stats.timing.as_mut() {
            // The wall time of the run ends with its last row, not with the files' flushing.
            t.wall = t
                .wall
                .max(cursor.timer.as_ref().map_or(0.0, |t| t.timing.wall));
        }
        match result {
            Ok(()) => Ok(stats),
            Err(error) => Err(RunError { stats, error }),
        }
    }

    /// No instance is taken to hold what the exchange last set it to: every connected input
    /// is set at the next exchange.
    pub(super) fn forget_held_inputs(&mut self) {
        self.ops
            .iter_mut()
            .chain(&mut self.init_ops)
            .for_each(Op::forget);
    }

    /// Enter Initialization Mode on every instance, exchange connected values until they
    /// settle, and leave it.
    fn initialize(&mut self) -> Result<()> {
        let h = self.grid.h;
        let t0 = self.grid.t0;
        self.forget_held_inputs();
        for inst in &mut self.insts {
            inst.instance
                .enter_initialization_mode()
                .map_err(|e| at_time(e, t0, h))?;
        }
        self.settle_initial_values()?;
        for inst in &mut self.insts {
            inst.instance
                .exit_initialization_mode()
                .map_err(|e| at_time(e, t0, h))?;
        }
        Ok(())
    }

    /// FMI 2.0 §3.2.3: in Initialization Mode the master moves outputs to inputs in the order
    /// of the InitialUnknowns dependencies, so each FMU initializes from its neighbours' initial
    /// outputs (an autopilot from the plant's start state). The exchange is repeated until a
    /// pass leaves every connected output unchanged (bit for bit), at most [`INIT_PASSES`]
    /// times; an acyclic order settles in the second pass.
    fn settle_initial_values(&mut self) -> Result<()> {
        let h = self.grid.h;
        if self.init_ops.is_empty() {
            return Ok(());
        }
        let t0 = self.grid.t0;
        let mut previous: Option<Vec<u64>> = None;
        for _ in 0..INIT_PASSES {
            for op in &mut self.init_ops {
                let inst = &mut *self.insts[op.inst].instance;
                transfer::execute(op, inst, &mut self.store, &mut self.scratch)
                    .map_err(|e| at_time(e, t0, h))?;
            }
            let now: Vec<u64> = self
                .source_slots
                .iter()
                .map(|&s| self.store[s].to_bits())
                .collect();
            if previous.as_ref() == Some(&now) {
                return Ok(());
            }
            previous = Some(now);
        }
        let why = match &self.init_loop {
            Some(l) => format!(": loop among the initial dependencies {l}"),
            None => String::new(),
        };
        bail!("the initialization exchange did not settle in {INIT_PASSES} passes{why}")
    }

    /// The columns (channels then probes) some sink reads, ascending.
    fn wanted_columns(&self, sinks: &[&mut dyn Sink]) -> Vec<usize> {
        let all = self.channel_slots.len() + self.probes.len();
        let mut wanted = Vec::new();
        for s in sinks {
            match s.columns() {
                Columns::All => return (0..all).collect(),
                Columns::Only(cs) => wanted.extend(cs),
            }
        }
        wanted.sort_unstable();
        wanted.dedup();
        wanted
    }

    /// Per instance, the recorded or probed variables the `wanted` columns are made of.
    fn reads_of(&self, wanted: &[usize]) -> Vec<Transfer> {
        let nc = self.channel_slots.len();
        let mut slots = vec![false; self.store.len()];
        for &c in wanted {
            match c.checked_sub(nc) {
                None => slots[self.channel_slots[c]] = true,
                Some(p) => self.probes[p]
                    .terms
                    .iter()
                    .for_each(|&(_, s)| slots[s] = true),
            }
        }
        self.insts
            .iter()
            .map(|i| i.reads.retain(|s| slots[s]))
            .collect()
    }

    /// The exchange along the connections, with the `reads` of every fresh instance and the
    /// `wanted` columns of the row taken at their place in it (after the first `record_at`
    /// operations); each batch of calls is timed on `watch`, when there is one.
    fn exchange(
        &mut self,
        fresh: &[bool],
        reads: &[Transfer],
        wanted: &[usize],
        row: &mut [f64],
        mut watch: Option<&mut Watch>,
    ) -> Result<(), FmiError> {
        self.exchange_part(0..self.record_at, fresh, watch.as_deref_mut())?;
        self.read_fresh(fresh, reads, watch.as_deref_mut())?;
        self.fill_row(wanted, row);
        self.exchange_part(self.record_at..self.ops.len(), fresh, watch)
    }

    /// The operations `part` of the exchange, on the fresh instances.
    fn exchange_part(
        &mut self,
        part: std::ops::Range<usize>,
        fresh: &[bool],
        mut watch: Option<&mut Watch>,
    ) -> Result<(), FmiError> {
        for op in &mut self.ops[part] {
            if fresh[op.inst] {
                let inst = &mut *self.insts[op.inst].instance;
                transfer::execute(op, inst, &mut self.store, &mut self.scratch)?;
                if let Some(w) = watch.as_mut() {
                    w.get_set(op.inst);
                }
            }
        }
        Ok(())
    }

    /// The `reads` of every fresh instance into the store.
    fn read_fresh(
        &mut self,
        fresh: &[bool],
        reads: &[Transfer],
        mut watch: Option<&mut Watch>,
    ) -> Result<(), FmiError> {
        for (i, ((inst, reads), _)) in self
            .insts
            .iter_mut()
            .zip(reads)
            .zip(fresh)
            .enumerate()
            .filter(|(_, (_, f))| **f)
        {
            transfer::read(
                &mut *inst.instance,
                reads,
                &mut self.store,
                &mut self.scratch,
            )?;
            if let Some(w) = watch.as_mut() {
                w.get_set(i);
            }
        }
        Ok(())
    }

    /// The `wanted` columns (channels then probes, ascending) of the row; the rest stay NaN.
    fn fill_row(&self, wanted: &[usize], row: &mut [f64]) {
        let nc = self.channel_slots.len();
        for &c in wanted {
            row[c] = match c.checked_sub(nc) {
                None => self.store[self.channel_slots[c]],
                Some(p) => {
                    let probe = &self.probes[p];
                    let sum: f64 = probe.terms.iter().map(|(c, s)| c * self.store[*s]).sum();
                    probe.constant + sum
                }
            };
        }
    }

    /// Step every instance whose communication point `n` is; returns how many stepped and,
    /// when one or more ended the simulation, the earliest of them. The others still make the
    /// step: within one communication step the instances are independent. `timer` counts the
    /// calls and times them on a timed base step.
    fn step_fresh(
        &mut self,
        n: u64,
        fresh: &[bool],
        mut timer: Option<&mut Timer>,
    ) -> Result<(u64, Option<Termination>), FmiError> {
        let t = self.grid.time(n);
        let mut steps = 0;
        let mut ended: Option<Termination> = None;
        for (i, (inst, _)) in self
            .insts
            .iter_mut()
            .zip(fresh)
            .enumerate()
            .filter(|(_, (_, f))| **f)
        {
            let Inst { instance, k, .. } = inst;
            let outcome = instance.step(t, self.grid.step_from(n, *k))?;
            if let Some(timer) = timer.as_mut() {
                timer.stepped(i);
            }
            steps += 1;
            if let StepOutcome::Terminated { time, message } = outcome {
                if ended.as_ref().is_none_or(|e| time < e.time) {
                    ended = Some(Termination {
                        instance: i,
                        time,
                        message,
                    });
                }
            }
        }
        Ok((steps, ended))
    }
}
