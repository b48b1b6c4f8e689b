//! What an FMU in a child process costs per FMI call (not run in CI):
//! `cargo bench -p auv-cosim-core --bench isolate` (after `auv-cosim package`, which puts the
//! host program in target/fmu; `AUV_FMU_HOST` names another).
//!
//! One AuvPlant instance in this process and one in a child (`importer::isolated`), both
//! initialized alike, take turns: [`ROUNDS`] rounds of [`CALLS`] calls each of
//! `fmi2GetReal` of one variable (the cheapest call: what it costs is the round trip) and of
//! `fmi2DoStep` by 0.01 s. The figures are the medians over the rounds of the time per call,
//! and their difference, the cost of a round trip. Both instances must end in the same state,
//! which is checked, bit for bit.

use auv_cosim_core::importer::isolated::{find_host, Isolated};
use auv_cosim_core::importer::{Fmu, Simulator};
use auv_cosim_core::model_description::Wire;
use auv_cosim_core::package::ensure_project_fmu;
use std::time::{Duration, Instant};

#[path = "../../benches/common/mod.rs"]
mod common;
use common::{cpu_model, cpu_time, load_average, median};

const ROUNDS: usize = 21;
const CALLS: usize = 5000;
const H: f64 = 0.01;

/// A ready instance: experiment set up, initialized.
fn ready(mut s: Box<dyn Simulator>) -> Box<dyn Simulator> {
    s.setup_experiment(None, 0.0, None).unwrap();
    s.enter_initialization_mode().unwrap();
    s.exit_initialization_mode().unwrap();
    s
}

/// Seconds per call of `call` over [`CALLS`] calls.
fn per_call(mut call: impl FnMut(usize)) -> f64 {
    let t = Instant::now();
    for i in 0..CALLS {
        call(i);
    }
    t.elapsed().as_secs_f64() / CALLS as f64
}

fn main() {
    let path = ensure_project_fmu("AuvPlant").unwrap();
    let fmu = Fmu::load(&path).unwrap();
    let vr = fmu
        .md
        .variables
        .iter()
        .find(|v| v.name == "z")
        .unwrap()
        .value_reference;
    let host = find_host(None).unwrap();
    let limit = Duration::from_secs(60);
    let child = Isolated::spawn(&host, &path, "child", false, false, limit).unwrap();
    let mut sims = [
        ready(fmu.simulator("inside", false).unwrap()),
        ready(Box::new(child)),
    ];
    let mut get = [Vec::new(), Vec::new()];
    let mut step = [Vec::new(), Vec::new()];
    let mut t = [0.0f64; 2];
    let mut z = [0.0];
    for _ in 0..ROUNDS {
        for (k, s) in sims.iter_mut().enumerate() {
            get[k].push(per_call(|_| {
                s.get_numbers(Wire::Float64, &[vr], &mut z).unwrap()
            }));
            step[k].push(per_call(|_| {
                s.step(t[k], H).unwrap();
                t[k] += H;
            }));
        }
    }
    let mut last = [[0.0]; 2];
    for (k, s) in sims.iter_mut().enumerate() {
        s.get_numbers(Wire::Float64, &[vr], &mut last[k]).unwrap();
    }
    assert_eq!(
        last[0][0].to_bits(),
        last[1][0].to_bits(),
        "the two instances differ"
    );
    println!("CPU: {}; load average {}", cpu_model(), load_average());
    println!("this process's CPU time: {:.2} s", cpu_time());
    println!("host: {}", host.display());
    println!("{ROUNDS} rounds of {CALLS} calls, medians of the time per call:");
    for (what, series) in [
        ("fmi2GetReal (1 value)", get),
        ("fmi2DoStep (0.01 s)", step),
    ] {
        let [inside, child] = series.map(median);
        println!(
            "  {what:<22} in process {:>8.3} us, in a child {:>8.3} us: round trip {:>7.3} us",
            inside * 1e6,
            child * 1e6,
            (child - inside) * 1e6
        );
    }
}
