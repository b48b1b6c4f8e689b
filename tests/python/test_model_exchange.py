"""AuvPlant as a Model Exchange FMU, integrated by fmpy's CVode, against our co-simulation
run of scenarios/plant_stern_step.toml: the open-loop +5 deg stern plane step from steady
flight at 1500 rpm, z within 1e-6 m at every output point over the 60 s. The co-simulation
FMU integrates with RK4 at 0.01 s; CVode at a relative tolerance of 1e-10 is the exact
solution to far below that, so the bound checks both the Model Exchange interface
(states, derivatives, events) and the co-simulation integration."""
import csv
import subprocess

import numpy as np
import fmpy
import pytest

from conftest import ROOT, auv_cosim_cli, fmu, fmu3

STEP_TIME = 5.0
STERN_PLANE = 0.0872665  # rad, as the scenario's event sets it


def co_simulation(tmp_path):
    """time and plant.z of our run of the scenario."""
    out = tmp_path / "stern_step.csv"
    subprocess.run([auv_cosim_cli(), "run", str(ROOT / "scenarios" / "plant_stern_step.toml"),
                    "--no-rrd", "--csv", str(out)], check=True, capture_output=True)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return (np.array([float(r["time"]) for r in rows]),
            np.array([float(r["plant.z"]) for r in rows]))


def model_exchange(path):
    # The step as a discontinuity of the input table (two rows at the same time): fmpy makes
    # it a time event, as the scenario's event is a change at one communication point.
    steps = np.array([(0.0, 0.0), (STEP_TIME, 0.0), (STEP_TIME, STERN_PLANE), (60.0, STERN_PLANE)],
                     dtype=[("time", float), ("delta_s_cmd", float)])
    return fmpy.simulate_fmu(path, fmi_type="ModelExchange", solver="CVode",
                             relative_tolerance=1e-10, stop_time=60.0, output_interval=0.01,
                             start_values={"n_cmd": 1500.0, "u_start": 1.885},
                             input=steps, output=["z"])


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_cvode_on_model_exchange_agrees_with_the_co_simulation_run(version, tmp_path):
    path = fmu("AuvPlant") if version == "2.0" else fmu3("AuvPlant")
    me = model_exchange(path)
    t, z = co_simulation(tmp_path)
    assert t[-1] == 60.0 and len(t) == 6001
    # Every output point of the Model Exchange run is a communication point of ours.
    k = np.rint(me["time"] / 0.01).astype(int)
    assert np.all(np.abs(me["time"] - t[k]) < 1e-9)
    error = np.abs(me["z"] - z[k])
    assert me["time"][-1] == 60.0
    assert z[-1] > 1.0, "the vehicle dives"
    assert error.max() < 1e-6, f"max |dz| = {error.max():.3e} m at t = {me['time'][error.argmax()]}"
