//! The master's own cost per base step (not run in CI):
//! `cargo bench -p auv-harness --bench master [-- SCENARIO.toml ...]`.
//!
//! For each scenario (default: the plant alone, `dive_pid`, `dive_mfc`) two loops make the
//! same FMI calls on the same FMUs, with the same parameters, events and initialization:
//! 1. **direct**: the calls written out by hand through the importer, values moved along the
//!    connections by a precomputed index map: what any master must pay;
//! 2. **master**: [`Master::run`] with no sinks (it still reads every recorded variable and
//!    computes the probes, as it must for a recording);
//! 3. **timed**: the same with the per-instance statistics collected
//!    ([`Master::run_with`], as `auv-cosim run` does): its ratio to 2. is what they cost.
//!
//! Both are timed from the first communication point's exchange to the last one (the master's
//! progress callback marks them), so the FMUs' initialization (the MFC's LQR design) is not in
//! it. The difference divided by base steps and instances is the master's own cost per base
//! step per connected FMU (the goal: below 0.1 µs). Each figure is the median of [`RUNS`]
//! runs, alternating the two loops; both end with the same final state, which is checked.

use auv_harness::importer::{Fmu, Instance};
use auv_harness::master::plan::{Plan, Scalar, VarId};
use auv_harness::master::wiring::{Node, Wiring};
use auv_harness::master::{Master, RunOptions};
use auv_harness::model_description::{ModelDescription, ValueType, VarType};
use auv_harness::package::{ensure_project_fmu, workspace_root};
use auv_harness::scenario::{FmuRef, Scenario};
use std::collections::HashMap;
use std::sync::Arc;
use std::time::Instant;

const RUNS: usize = 7;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// A scenario file, or the plant alone as `run-single` runs it.
enum Case {
    Scenario(Box<Scenario>),
    Single(std::path::PathBuf),
}

impl Case {
    fn name(&self) -> String {
        match self {
            Case::Scenario(sc) => format!("{}.toml", sc.name),
            Case::Single(_) => "AuvPlant alone (run-single)".into(),
        }
    }

    fn fmus(&self) -> Vec<Arc<Fmu>> {
        let paths = match self {
            Case::Scenario(sc) => sc
                .instances
                .iter()
                .map(|(_, spec)| match sc.fmu_ref(spec) {
                    FmuRef::Path(p) => p,
                    FmuRef::Project(id, _) => ensure_project_fmu(&id).expect("package the FMU"),
                })
                .collect(),
            Case::Single(p) => vec![p.clone()],
        };
        paths
            .iter()
            .map(|p| Arc::new(Fmu::load(p).expect("load the FMU")))
            .collect()
    }

    fn plan(&self, models: &[&ModelDescription]) -> Plan {
        let options = RunOptions::default();
        match self {
            Case::Scenario(sc) => Plan::from_scenario(sc, models, &options).expect("plan"),
            Case::Single(_) => Plan::single(models[0], None, &options).expect("plan"),
        }
    }

    fn master(&self) -> Master {
        match self {
            Case::Scenario(sc) => Master::from_scenario(sc, &ensure_project_fmu, None),
            Case::Single(p) => Master::single(p, None, None),
        }
        .expect("master")
    }
}

/// One batched `fmi2GetReal` (`read`) or `fmi2SetReal` of an instance, over store slots.
struct Call {
    inst: usize,
    read: bool,
    vrs: Vec<u32>,
    slots: Vec<usize>,
    /// For a set: the slot each value is copied from (its connection's source).
    sources: Vec<usize>,
    buf: Vec<f64>,
}

impl Call {
    fn run(&mut self, insts: &mut [Instance], store: &mut [f64]) {
        let inst = &mut insts[self.inst];
        if self.read {
            inst.get(&self.vrs, &mut self.buf).expect("fmi2GetReal");
            for (&s, &x) in self.slots.iter().zip(&self.buf) {
                store[s] = x;
            }
        } else {
            for ((b, &s), &d) in self.buf.iter_mut().zip(&self.sources).zip(&self.slots) {
                store[d] = store[s];
                *b = store[s];
            }
            inst.set(&self.vrs, &self.buf).expect("fmi2SetReal");
        }
    }
}

/// The direct loop for one scenario: the master's calls, written out.
struct Direct {
    insts: Vec<Instance>,
    k: Vec<u64>,
    exchange: Vec<Call>,
    init: Vec<Call>,
    reads: Vec<Call>,
    events: Vec<(u64, usize, VarType, u32, Scalar)>,
    store: Vec<f64>,
    plan: Plan,
    _fmus: Vec<Arc<Fmu>>,
}

fn set(inst: &mut Instance, t: VarType, vr: u32, value: &Scalar) {
    match (value, t.value_type()) {
        (Scalar::Text(s), _) => inst.set(&[vr], std::slice::from_ref(s)),
        (Scalar::Number(x), ValueType::Real) => inst.set(&[vr], &[*x]),
        (Scalar::Number(x), ValueType::Integer) => inst.set(&[vr], &[*x as i32]),
        (Scalar::Number(x), _) => inst.set(&[vr], &[*x != 0.0]),
    }
    .expect("set a value");
}

/// The plan's instances, set up for the run with their parameters, as the master builds them.
fn instantiate(plan: &Plan, fmus: &[Arc<Fmu>], models: &[&ModelDescription]) -> Vec<Instance> {
    let grid = plan.grid;
    let mut insts = Vec::new();
    for (i, p) in plan.instances.iter().enumerate() {
        let mut inst = fmus[i].instantiate(&p.name, false).expect("instantiate");
        inst.setup_experiment(
            plan.tolerance,
            grid.t0,
            Some(grid.instance_stop(p.decimation)),
        )
        .expect("fmi2SetupExperiment");
        for s in &p.parameters {
            let v = &models[i].variables[s.variable];
            set(&mut inst, v.var_type, v.value_reference, &s.value);
        }
        insts.push(inst);
    }
    insts
}

/// The plan's events as (base step, instance, type, value reference, value).
fn events(plan: &Plan, models: &[&ModelDescription]) -> Vec<(u64, usize, VarType, u32, Scalar)> {
    plan.events
        .iter()
        .map(|e| {
            let v = &models[e.var.instance].variables[e.var.variable];
            (
                e.n,
                e.var.instance,
                v.var_type,
                v.value_reference,
                e.value.clone(),
            )
        })
        .collect()
}

impl Direct {
    fn new(case: &Case) -> Self {
        let fmus = case.fmus();
        let models: Vec<&ModelDescription> = fmus.iter().map(|f| &f.md).collect();
        let plan = case.plan(&models);
        let wiring = Wiring::new(&plan, &models);
        let mut slot_of: HashMap<VarId, usize> = HashMap::new();
        let mut slot = |v: VarId| {
            let n = slot_of.len();
            *slot_of.entry(v).or_insert(n)
        };
        let vr = |v: VarId| {
            let var = &models[v.instance].variables[v.variable];
            assert_eq!(
                var.var_type,
                VarType::Real,
                "{}: the bench moves Reals only",
                var.name
            );
            var.value_reference
        };
        let source: HashMap<VarId, VarId> =
            plan.connections.iter().map(|c| (c.to, c.from)).collect();
        let mut compile = |order: &[Node]| {
            let mut calls: Vec<Call> = Vec::new();
            for &node in order {
                let (read, v) = match node {
                    Node::Out(v) => (true, v),
                    Node::In(v) => (false, v),
                };
                if !calls
                    .last()
                    .is_some_and(|c| c.inst == v.instance && c.read == read)
                {
                    calls.push(Call {
                        inst: v.instance,
                        read,
                        vrs: vec![],
                        slots: vec![],
                        sources: vec![],
                        buf: vec![],
                    });
                }
                let c = calls.last_mut().expect("pushed");
                c.vrs.push(vr(v));
                c.slots.push(slot(v));
                if !read {
                    c.sources.push(slot(source[&v]));
                }
                c.buf.push(0.0);
            }
            calls
        };
        let exchange = compile(&wiring.run);
        let init = compile(&wiring.init);
        let mut reads = Vec::new();
        for (i, p) in plan.instances.iter().enumerate() {
            let mut vars: Vec<usize> = p.record.clone();
            for probe in &plan.probes {
                for (_, v) in &probe.terms {
                    if v.instance == i && !vars.contains(&v.variable) {
                        vars.push(v.variable);
                    }
                }
            }
            let ids: Vec<VarId> = vars
                .iter()
                .map(|&variable| VarId {
                    instance: i,
                    variable,
                })
                .collect();
            reads.push(Call {
                inst: i,
                read: true,
                vrs: ids.iter().map(|&v| vr(v)).collect(),
                slots: ids.iter().map(|&v| slot(v)).collect(),
                sources: vec![],
                buf: vec![0.0; ids.len()],
            });
        }
        let store = vec![0.0; slot_of.len()];
        Self {
            k: plan.instances.iter().map(|p| p.decimation).collect(),
            insts: instantiate(&plan, &fmus, &models),
            exchange,
            init,
            reads,
            events: events(&plan, &models),
            store,
            plan,
            _fmus: fmus,
        }
    }

    /// Initialize and run; returns the wall time from the first exchange to the last.
    fn run(&mut self) -> f64 {
        let grid = self.plan.grid;
        for inst in &mut self.insts {
            inst.enter_initialization_mode()
                .expect("enter initialization");
        }
        let mut previous = None;
        for _ in 0..100 {
            for c in &mut self.init {
                c.run(&mut self.insts, &mut self.store);
            }
            let now: Vec<u64> = self.store.iter().map(|x| x.to_bits()).collect();
            if previous.as_ref() == Some(&now) {
                break;
            }
            previous = Some(now);
        }
        for inst in &mut self.insts {
            inst.exit_initialization_mode()
                .expect("exit initialization");
        }
        let last = grid.last();
        let mut next_event = 0;
        let mut start = Instant::now();
        for n in 0..=last {
            let t = grid.time(n);
            while next_event < self.events.len() && self.events[next_event].0 == n {
                let (_, i, ty, vr, value) = &self.events[next_event];
                set(&mut self.insts[*i], *ty, *vr, value);
                next_event += 1;
            }
            for c in &mut self.exchange {
                if grid.fresh(n, self.k[c.inst]) {
                    c.run(&mut self.insts, &mut self.store);
                }
            }
            for c in &mut self.reads {
                if grid.fresh(n, self.k[c.inst]) {
                    c.run(&mut self.insts, &mut self.store);
                }
            }
            if n == 0 {
                start = Instant::now();
            }
            if n == last {
                break;
            }
            for (i, inst) in self.insts.iter_mut().enumerate() {
                if grid.fresh(n, self.k[i]) {
                    inst.do_step(t, grid.step_from(n, self.k[i]))
                        .expect("fmi2DoStep");
                }
            }
        }
        let wall = start.elapsed().as_secs_f64();
        for inst in &mut self.insts {
            inst.terminate().expect("fmi2Terminate");
        }
        wall
    }

    /// The recorded values after the run, in the master's column order.
    fn columns(&self) -> Vec<f64> {
        self.reads
            .iter()
            .zip(&self.plan.instances)
            .flat_map(|(c, p)| c.slots[..p.record.len()].iter().map(|&s| self.store[s]))
            .collect()
    }
}

/// Run the master with no sinks, collecting the statistics when `timed`; the wall time from
/// the first row to the last and the last row.
fn run_master(case: &Case, timed: bool) -> (f64, Vec<f64>) {
    let mut m = case.master();
    let last = m.layout().steps;
    let (mut start, mut end) = (None, Instant::now());
    let mut row = Vec::new();
    let mut keep_last = LastRow(&mut row, last);
    m.run_with(
        &mut [&mut keep_last],
        &mut |n| {
            let now = Instant::now();
            if n == 0 {
                start = Some(now);
            }
            end = now;
        },
        timed,
    )
    .expect("run");
    let channels = m.layout().channels.len();
    row.truncate(channels);
    (
        end.duration_since(start.expect("progress at n = 0"))
            .as_secs_f64(),
        row,
    )
}

/// A sink that keeps only the last row (it costs one comparison per row).
struct LastRow<'a>(&'a mut Vec<f64>, u64);

impl auv_harness::master::Sink for LastRow<'_> {
    fn row(&mut self, row: &auv_harness::master::Row) -> anyhow::Result<()> {
        if row.n == self.1 {
            self.0.extend_from_slice(row.values);
        }
        Ok(())
    }

    fn finish(&mut self) -> anyhow::Result<()> {
        Ok(())
    }
}

fn main() {
    let files: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a.ends_with(".toml"))
        .collect();
    let mut cases = Vec::new();
    if files.is_empty() {
        cases.push(Case::Single(
            ensure_project_fmu("AuvPlant").expect("package AuvPlant"),
        ));
    }
    let files = if files.is_empty() {
        vec![
            "scenarios/dive_pid.toml".into(),
            "scenarios/dive_mfc.toml".into(),
        ]
    } else {
        files
    };
    for f in files {
        cases.push(Case::Scenario(Box::new(
            Scenario::load(&workspace_root().join(&f)).expect("scenario"),
        )));
    }
    println!("median of {RUNS} runs, from the first exchange to the last:");
    for case in &cases {
        let (mut direct, mut master, mut timed) = (Vec::new(), Vec::new(), Vec::new());
        let n_inst = case.fmus().len();
        let mut steps = 0;
        for _ in 0..RUNS {
            let mut d = Direct::new(case);
            steps = d.plan.grid.last();
            direct.push(d.run());
            let want = d.columns();
            let (wall, row) = run_master(case, false);
            let (timed_wall, timed_row) = run_master(case, true);
            let bits = |r: &[f64]| r.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits(&row),
                bits(&timed_row),
                "{}: timing changed a value",
                case.name()
            );
            timed.push(timed_wall);
            assert_eq!(
                row.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                want.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                "{}: the direct loop and the master end in different states",
                case.name()
            );
            master.push(wall);
        }
        let ratios: Vec<f64> = timed.iter().zip(&master).map(|(t, m)| t / m).collect();
        let (d, m) = (median(direct), median(master));
        let per = |w: f64| w / steps as f64 * 1e6;
        println!(
            "{}: {n_inst} FMU(s), {steps} base steps: direct calls {:.3} us/step, master {:.3} us/step \
             -> master's own cost {:.3} us per base step = {:.3} us per base step per FMU; \
             with statistics x{:.4} (median of the runs' ratios)",
            case.name(),
            per(d),
            per(m),
            per(m - d),
            per(m - d) / n_inst as f64,
            median(ratios)
        );
    }
}
