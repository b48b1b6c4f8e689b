//! The run loop: initialize (with the exchange in Initialization Mode), then at every base
//! step apply events, exchange connected values in the evaluation order, read what is
//! recorded, hand the row to the sinks, and step. The sinks of every base step get each row;
//! the others (files, result tables) every `output_every`-th one and the last.

use super::build::Inst;
use super::transfer::{self, Transfer};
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

impl Master {
    /// Initialize, step to the stop time and feed every communication point to `sinks`.
    /// `progress` is called with the base step index now and then.
    pub fn run(
        &mut self,
        sinks: &mut [&mut dyn Sink],
        progress: &mut dyn FnMut(u64),
    ) -> Result<RunStats, RunError> {
        let mut stats = RunStats {
            base_steps: 0,
            fmu_steps: 0,
            end_time: self.grid.t0,
            terminated: None,
        };
        let result = self.run_inner(sinks, progress, &mut stats);
        let mut finish_err = None;
        for s in sinks.iter_mut() {
            if let Err(e) = s.finish() {
                finish_err.get_or_insert(e);
            }
        }
        match (result, finish_err) {
            (Ok(()), None) => Ok(stats),
            (Err(e), _) | (Ok(()), Some(e)) => Err(RunError { stats, error: e }),
        }
    }

    fn run_inner(
        &mut self,
        sinks: &mut [&mut dyn Sink],
        progress: &mut dyn FnMut(u64),
        stats: &mut RunStats,
    ) -> Result<()> {
        let h = self.grid.h;
        self.initialize()?;
        let mut next_event = 0;
        let mut fresh = vec![false; self.insts.len()];
        // Per instance: a communication point since the last output row.
        let mut fresh_since = vec![false; self.insts.len()];
        let every: Vec<bool> = sinks.iter().map(|s| s.every_base_step()).collect();
        let output_every = self.plan.output_every.unwrap_or(1);
        let wanted = self.wanted_columns(sinks);
        let reads = self.reads_of(&wanted);
        let mut row = vec![f64::NAN; self.channel_slots.len() + self.probes.len()];
        let last = self.grid.last();
        for n in 0..=last {
            let t = self.grid.time(n);
            for (i, inst) in self.insts.iter().enumerate() {
                fresh[i] = self.grid.fresh(n, inst.k);
            }
            while next_event < self.events.len() && self.events[next_event].n == n {
                let e = &self.events[next_event];
                let inst = &mut self.insts[e.inst].instance;
                transfer::set_value(&mut **inst, &e.target, &e.value, &mut self.store)
                    .map_err(|x| at_time(x, t, h))?;
                next_event += 1;
            }
            self.exchange(&fresh, &reads, &wanted, &mut row)
                .map_err(|e| at_time(e, t, h))?;
            let output = n.is_multiple_of(output_every) || n == last;
            let r = Row {
                n,
                time: t,
                values: &row,
                fresh: &fresh,
            };
            hand_out(sinks, &every, &r, &mut fresh_since, output)?;
            stats.base_steps = n;
            stats.end_time = t;
            if n % 256 == 0 {
                progress(n);
            }
            if n == last {
                break;
            }
            let (steps, ended) = self.step_fresh(n, &fresh).map_err(|e| at_time(e, t, h))?;
            stats.fmu_steps += steps;
            if let Some(end) = ended {
                // As fmpy: one last row at the FMU's last successful time, with what every
                // instance that stepped reports after its step.
                // No exchange: an FMU that ended the simulation takes no more inputs.
                self.read_fresh(&fresh, &reads)
                    .map_err(|e| at_time(e, end.time, h))?;
                self.fill_row(&wanted, &mut row);
                let r = Row {
                    n: n + 1,
                    time: end.time,
                    values: &row,
                    fresh: &fresh,
                };
                hand_out(sinks, &every, &r, &mut fresh_since, true)?;
                stats.base_steps = n + 1;
                stats.end_time = end.time;
                stats.terminated = Some(end);
                break;
            }
        }
        progress(stats.base_steps);
        for inst in &mut self.insts {
            let t = stats.end_time;
            inst.instance.terminate().map_err(|e| at_time(e, t, h))?;
        }
        Ok(())
    }

    /// Enter Initialization Mode on every instance, exchange connected values until they
    /// settle, and leave it.
    fn initialize(&mut self) -> Result<()> {
        let h = self.grid.h;
        let t0 = self.grid.t0;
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
            for op in &self.init_ops {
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
    /// operations).
    fn exchange(
        &mut self,
        fresh: &[bool],
        reads: &[Transfer],
        wanted: &[usize],
        row: &mut [f64],
    ) -> Result<(), FmiError> {
        self.exchange_part(0..self.record_at, fresh)?;
        self.read_fresh(fresh, reads)?;
        self.fill_row(wanted, row);
        self.exchange_part(self.record_at..self.ops.len(), fresh)
    }

    /// The operations `part` of the exchange, on the fresh instances.
    fn exchange_part(
        &mut self,
        part: std::ops::Range<usize>,
        fresh: &[bool],
    ) -> Result<(), FmiError> {
        for op in &self.ops[part] {
            if fresh[op.inst] {
                let inst = &mut *self.insts[op.inst].instance;
                transfer::execute(op, inst, &mut self.store, &mut self.scratch)?;
            }
        }
        Ok(())
    }

    /// The `reads` of every fresh instance into the store.
    fn read_fresh(&mut self, fresh: &[bool], reads: &[Transfer]) -> Result<(), FmiError> {
        for ((inst, reads), _) in self
            .insts
            .iter_mut()
            .zip(reads)
            .zip(fresh)
            .filter(|(_, f)| **f)
        {
            transfer::read(
                &mut *inst.instance,
                reads,
                &mut self.store,
                &mut self.scratch,
            )?;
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
    /// step: within one communication step the instances are independent.
    fn step_fresh(
        &mut self,
        n: u64,
        fresh: &[bool],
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
