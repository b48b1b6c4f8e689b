"""AuvPlant.fmu under fmpy: its default experiment, and fmpy's simulation
with an input table against the Rust-side reference run."""
import io

import numpy as np
import fmpy

from conftest import cargo_run, fmu


def test_default_experiment_runs():
    result = fmpy.simulate_fmu(fmu("AuvPlant"))
    assert result["time"][-1] == 20.0
    # Steady straight flight at 1500 rpm: u = 0.012 * n [rad/s].
    assert abs(result["u"][-1] - 0.012 * 1500 * 2 * np.pi / 60) < 1e-4
    # u_start = 1.885 is 1e-5 m/s off the exact steady speed; the small surge
    # transient couples into heave through z_G, a few micrometres in 20 s.
    assert np.all(np.abs(result["z"]) < 1e-4)


# Plane and rudder changes between communication points, so every tool
# samples the same values: (time, delta_s_cmd, delta_r_cmd, delta_bp_cmd).
CHANGES = [(2.005, 0.1, 0.0, 0.0), (6.005, 0.1, -0.2, 0.05), (11.005, -0.05, 0.1, 0.0)]


def input_table():
    rows = [(0.0, 0.0, 0.0, 0.0)]
    for t, ds, dr, db in CHANGES:
        rows.append((t - 0.001, *rows[-1][1:]))
        rows.append((t + 0.001, ds, dr, db))
    rows.append((20.0, *rows[-1][1:]))
    return np.array(rows, dtype=[("time", float), ("delta_s_cmd", float),
                                 ("delta_r_cmd", float), ("delta_bp_cmd", float)])


def test_simulate_fmu_with_an_input_table_matches_the_rust_reference():
    ours = fmpy.simulate_fmu(fmu("AuvPlant"), stop_time=15.0, output_interval=0.01,
                             input=input_table(), start_values={"depth_noise": 0.02})
    args = ["15", "0.01", "init:depth_noise=0.02"]
    for t, ds, dr, db in CHANGES:
        args += [f"{t}:delta_s_cmd={ds}", f"{t}:delta_r_cmd={dr}", f"{t}:delta_bp_cmd={db}"]
    # The dev profile: `cargo test --workspace` has built the example already (IEEE arithmetic
    # is the same in both profiles; the comparison below is to 1e-12 anyway).
    csv = cargo_run("run", "-q", "-p", "auv-plant", "--example", "reference_run", "--", *args)
    ref = np.genfromtxt(io.StringIO(csv), delimiter=",", names=True)
    assert len(ref) == len(ours) == 1501
    assert np.array_equal(ref["time"], ours["time"])
    for name in ref.dtype.names[1:]:
        a, b = ours[name], ref[name]
        err = np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))
        assert err <= 1e-12, f"{name}: max relative difference {err:.2e}"
    # The run really maneuvers: it dives, turns and the noise is on.
    assert ref["z"][-1] > 1.0 and abs(ref["psi"][-1]) > 0.1
    assert np.std(ref["depth_meas"] - ref["z"]) > 0.01
