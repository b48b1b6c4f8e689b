//! Running a master again with other parameter values, on the same instances: what a sweep
//! does for every sample, so each worker unpacks and instantiates its FMUs once.
//!
//! [`Master::reset_with`] makes the plan of the new scenario, checks that it has the shape the
//! master was built for (same grid, instances, records, connections, events, probes and the
//! same parameters set; only their values differ), then restores the value store to what
//! [`super::build`] leaves, calls `fmi2Reset` on every instance, `fmi2SetupExperiment` again
//! and sets the parameters (into the store too). An instance is then where a freshly built one is, so a run after a
//! reset gives the same values, bit for bit, as a run on a new master (`harness/tests/it/sweep.rs`).

use super::plan::{Plan, Scalar};
use super::{transfer, Master, RunOptions};
use crate::scenario::Scenario;
use anyhow::{bail, Result};

/// `plan` with every parameter value blanked: what must not change between resets.
fn shape(plan: &Plan) -> Plan {
    let mut p = plan.clone();
    for i in &mut p.instances {
        for s in &mut i.parameters {
            s.value = Scalar::Number(0.0);
        }
    }
    p
}

impl Master {
    /// Reset every instance and apply `sc`'s parameter and start values, which must set the
    /// same variables as the scenario this master was built from (values may differ). A
    /// [`crate::scenario::ScenarioError`] is about `sc` and leaves the instances untouched; an
    /// FMI error leaves them in an unknown state (build a new master with
    /// [`Master::from_fmus`]).
    pub fn reset_with(&mut self, sc: &Scenario, options: &RunOptions) -> Result<()> {
        let plan = Plan::from_scenario(sc, &self.models(), options)?;
        if shape(&plan) != shape(&self.plan) {
            bail!(
                "{}: a reset may change parameter values only, not what is set, recorded, \
                 connected or when",
                sc.path.display()
            );
        }
        let grid = plan.grid;
        self.store.copy_from_slice(&self.initial_store);
        for (i, p) in plan.instances.iter().enumerate() {
            let inst = &mut self.insts[i].instance;
            inst.reset()?;
            inst.setup_experiment(
                plan.tolerance,
                grid.t0,
                Some(grid.instance_stop(p.decimation)),
            )?;
            for (s, target) in p.parameters.iter().zip(&self.param_targets[i]) {
                transfer::set_value(&mut **inst, target, &s.value, &mut self.store)?;
            }
        }
        self.plan = plan;
        Ok(())
    }
}
