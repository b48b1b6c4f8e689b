//! The exchange of connected values in Initialization Mode: each FMU initializes
//! from its neighbours' initial outputs, a loop that does not settle is an error naming it, and
//! an instance that fails to initialize leaves the others in a state the master respects.

use crate::common;
use crate::variant;
use auv_harness::master::Master;
use auv_harness::package;
use auv_harness::scenario::Scenario;
use common::*;
use variant::variant_fixture;

fn shipped(file: &str, edit: &dyn Fn(String) -> String) -> Scenario {
    let path = package::workspace_root().join("scenarios").join(file);
    let text = edit(std::fs::read_to_string(&path).unwrap());
    Scenario::parse(&path, text).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn pid_initializes_on_the_plant_depth_and_does_not_kick_to_the_stop() {
    // dive_pid starts the plant at z = 10 m on a 10 m reference. Initialized with z = 0, the
    // PID's derivative kicks and the stern plane command sits on its -0.349 rad stop.
    let sc = shipped("dive_pid.toml", &|s| s);
    let (h, rows) = run_to_csv(&sc, &package::ensure_project_fmu, "init_dive_pid");
    let t = column(&h, &rows, "time");
    let cmd = column(&h, &rows, "pid.delta_s_cmd");
    let stop = 0.3490658503988659;
    let worst = t
        .iter()
        .zip(&cmd)
        .filter(|(t, _)| **t <= 2.0)
        .map(|(_, c)| c.abs())
        .fold(0.0, f64::max);
    println!("dive_pid: largest |pid.delta_s_cmd| over the first 2 s = {worst:.6} rad");
    assert!(
        worst < 0.5 * stop,
        "the stern plane command reaches {worst} rad in the first 2 s (stop {stop})"
    );
}

#[test]
fn mfc_takes_its_reference_origin_from_the_plant_at_initialization() {
    let sc = shipped("dive_mfc.toml", &|s| {
        s.replace(
            "[instances.plant.parameters]\n",
            "[instances.plant.parameters]\nz_start = 10.0\n",
        )
    });
    let (h, rows) = run_to_csv(&sc, &package::ensure_project_fmu, "init_dive_mfc_z10");
    let z_model = column(&h, &rows, "mfc.z_model");
    let z = column(&h, &rows, "plant.z");
    let last = *z.last().unwrap();
    println!(
        "dive_mfc from z = 10 m: z_model(0) = {}, final depth {last:.3} m",
        z_model[0]
    );
    assert_eq!(
        z_model[0], 10.0,
        "the reference model starts where the vehicle is"
    );
    let target = 10.0 + 30.48;
    assert!(
        (last - target).abs() < 0.1,
        "final depth {last} m, not the ordered 30.48 m below the 10 m start"
    );
}

/// A copy of the gain fixture whose output declares no feedthrough at run time but depends
/// on its input in Initialization Mode: a ring of two is no algebraic loop while stepping,
/// but one during initialization.
fn init_only_feedthrough_gain() -> std::path::PathBuf {
    variant_fixture(
        "gain",
        "gain_init_loop",
        &[(
            "<Outputs><Unknown index=\"2\" dependencies=\"1\"/></Outputs>",
            "<Outputs><Unknown index=\"2\" dependencies=\"\"/></Outputs>",
        )],
    )
}

#[test]
fn an_initialization_loop_that_does_not_settle_is_an_error_naming_it() {
    let gain = init_only_feedthrough_gain();
    let text = format!(
        "stop_time = 1.0\nstep = 0.1\nconnections = [\"a.y -> b.u\", \"b.y -> a.u\"]\n\
         [instances.a]\nfmu = \"{g}\"\n[instances.a.parameters]\nu = 1.0\n\
         [instances.b]\nfmu = \"{g}\"\n",
        g = gain.display()
    );
    let p = scratch().join("init_loop.toml");
    std::fs::write(&p, text).unwrap();
    let sc = Scenario::load(&p).unwrap();
    let mut m = Master::from_scenario(&sc, &|_| anyhow::bail!("no project FMUs"), None)
        .unwrap_or_else(|e| panic!("not a run-time loop: {e:#}"));
    let e = format!("{:#}", m.run(&mut [], &mut |_| {}).unwrap_err());
    assert!(e.contains("did not settle"), "{e}");
    assert!(e.contains("a.y -> b.u -> b.y -> a.u -> a.y"), "{e}");
}

#[test]
fn a_failed_initialization_calls_only_what_the_other_instances_allow() {
    // The plant refuses theta_start beyond 85 deg when it initializes; the PID beside it is
    // then still in Initialization Mode, where fmi2Terminate is illegal (the FMU says so).
    let sc = package::workspace_root().join("scenarios/dive_pid.toml");
    let text = std::fs::read_to_string(&sc)
        .unwrap()
        .replace("z_start = 10.0", "z_start = 10.0\ntheta_start = 1.55");
    let p = scratch().join("init_fails.toml");
    std::fs::write(&p, text).unwrap();
    let out = auv_cosim(&scratch(), &["run", p.to_str().unwrap(), "--no-rrd"]);
    let err = stderr(&out);
    assert!(!out.status.success(), "{err}");
    assert!(
        err.contains("theta_start"),
        "the plant's reason is reported: {err}"
    );
    assert!(
        !err.contains("Illegal call sequence"),
        "an instance got a call its state does not allow: {err}"
    );
}
