//! What a caller that drives a run step by step needs beyond the run loop: setting an input
//! or a tunable parameter by name between two base steps, and a [`Snapshot`] of everything
//! the run carries (every instance's FMU state, the value store, where the cursor stands) to
//! go back to. A run restored to a snapshot and advanced again makes the same calls with the
//! same values as the first time, so its rows are the same to the last bit.

use super::plan::{fixed_during_run, scalar_for};
use super::run::Cursor;
use super::timing::TimerMark;
use super::transfer::{self, Target};
use super::{AlreadyFailed, Master, RunStats};
use crate::scenario::{Value, VarRef};
use anyhow::{anyhow, bail, Result};

/// A variable a caller may set while the run goes on (an input no connection drives, or a
/// tunable parameter), resolved once by [`Master::settable`].
#[derive(Clone)]
pub struct Settable {
    name: String,
    inst: usize,
    variable: usize,
    target: Target,
}

impl Settable {
    /// `instance.variable`.
    pub fn name(&self) -> &str {
        &self.name
    }
}

/// Everything a run carries from one base step to the next, at one base step.
pub struct Snapshot {
    /// Per instance, its FMU state serialized.
    states: Vec<Vec<u8>>,
    store: Vec<f64>,
    at: Option<u64>,
    time: f64,
    next_event: usize,
    fresh: Vec<bool>,
    fresh_since: Vec<bool>,
    row: Vec<f64>,
    stats: RunStats,
    /// What the timer had measured (when the run is timed).
    timing: Option<TimerMark>,
    ended: bool,
}

impl Snapshot {
    /// The time of the last row handed out before it was taken.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The base step of that row.
    pub fn base_step(&self) -> Option<u64> {
        self.at
    }
}

impl Master {
    /// `name` (`instance.variable`) as a variable to set between base steps; an error names
    /// what is wrong: no such instance or variable, a variable that cannot change during a
    /// run, an input a connection drives, an element of an FMI 3.0 array.
    pub fn settable(&self, name: &str) -> Result<Settable> {
        let r =
            VarRef::parse(name).ok_or_else(|| anyhow!("'{name}': expected instance.variable"))?;
        let inst = self
            .plan
            .instances
            .iter()
            .position(|p| p.name == r.instance)
            .ok_or_else(|| {
                let names = self.instance_names().join(", ");
                anyhow!(
                    "'{name}': no instance '{}' (instances: {names})",
                    r.instance
                )
            })?;
        let md = &self._fmus[inst].md;
        let variable = md.index_of(&r.variable).ok_or_else(|| {
            anyhow!(
                "'{name}': FMU {} of instance '{}' has no variable '{}'",
                md.co_simulation.model_identifier,
                r.instance,
                r.variable
            )
        })?;
        let v = &md.variables[variable];
        if let Some(why) = fixed_during_run(v) {
            bail!("cannot set {name}, {why}");
        }
        let driven = self
            .plan
            .connections
            .iter()
            .find(|c| c.to.instance == inst && c.to.variable == variable);
        if let Some(c) = driven {
            let from = &self.plan.instances[c.from.instance].name;
            let out = &self._fmus[c.from.instance].md.variables[c.from.variable].name;
            bail!("cannot set {name}, which is driven by connection {from}.{out} -> {name}");
        }
        if v.element.is_some() {
            bail!("cannot set {name}: an element of an array is set with its whole array only by the scenario");
        }
        let target = Target {
            wire: v.wire,
            vr: v.value_reference,
            // The FMU keeps the value; a recorded variable's slot is read back from it.
            slot: None,
            array: Vec::new(),
        };
        Ok(Settable {
            name: name.to_string(),
            inst,
            variable,
            target,
        })
    }

    /// Set `var` to `value` (checked like a scenario's value: type, range, min/max) before
    /// the next base step; the scenario's events still apply at their times, after it.
    pub fn set(&mut self, cursor: &Cursor, var: &Settable, value: &Value) -> Result<()> {
        if cursor.failed {
            return Err(AlreadyFailed.into());
        }
        let v = &self._fmus[var.inst].md.variables[var.variable];
        let value = scalar_for(v, value, &var.name).map_err(|m| anyhow!(m))?;
        let t = cursor.time;
        let inst = &mut *self.insts[var.inst].instance;
        transfer::set_value(inst, &var.target, &value, &mut self.store)
            .map_err(|e| super::FailedCall::new(e, t, self.grid.h))?;
        Ok(())
    }

    /// Everything the run carries at `cursor`'s base step: every instance's FMU state (an
    /// error names the instance and the FMI call when an FMU cannot give it), the values,
    /// where the cursor stands.
    pub fn save(&mut self, cursor: &Cursor) -> Result<Snapshot> {
        if cursor.failed {
            return Err(AlreadyFailed.into());
        }
        if cursor.at.is_none() {
            bail!("nothing to save before the run is initialized");
        }
        let states = self
            .insts
            .iter_mut()
            .map(|i| i.instance.save_state())
            .collect::<Result<_, _>>()?;
        Ok(Snapshot {
            states,
            store: self.store.clone(),
            at: cursor.at,
            time: cursor.time,
            next_event: cursor.next_event,
            fresh: cursor.fresh.clone(),
            fresh_since: cursor.fresh_since.clone(),
            row: cursor.row.clone(),
            stats: cursor.stats.clone(),
            timing: cursor.timer.as_ref().map(|t| t.mark()),
            ended: cursor.ended,
        })
    }

    /// Put the run back where `snap` (a [`Master::save`] of this master) was taken; a run
    /// that failed since can go on from there when every FMU takes its state back. The
    /// statistics go back too: they count the calls that made the rows the run holds.
    pub fn restore(&mut self, cursor: &mut Cursor, snap: &Snapshot) -> Result<()> {
        if snap.states.len() != self.insts.len() || snap.store.len() != self.store.len() {
            bail!("the snapshot is of another co-simulation");
        }
        self.forget_held_inputs();
        for (inst, state) in self.insts.iter_mut().zip(&snap.states) {
            inst.instance.restore_state(state)?;
        }
        self.store.copy_from_slice(&snap.store);
        cursor.at = snap.at;
        cursor.time = snap.time;
        cursor.next_event = snap.next_event;
        cursor.fresh.clone_from(&snap.fresh);
        cursor.fresh_since.clone_from(&snap.fresh_since);
        cursor.row.clone_from(&snap.row);
        cursor.stats = snap.stats.clone();
        if let (Some(timer), Some(mark)) = (cursor.timer.as_mut(), &snap.timing) {
            timer.rewind(mark);
        }
        cursor.ended = snap.ended;
        cursor.failed = false;
        Ok(())
    }

    /// The first base step at or after time `t` (`None`: after the stop time).
    pub fn base_step_at(&self, t: f64) -> Option<u64> {
        self.grid.point_at(t)
    }

    /// The stop time.
    pub fn stop_time(&self) -> f64 {
        self.grid.stop
    }
}
