"""LqgAutopilot and HeadingAutopilot in fmpy: validation, seed 001 ch. VI gains read as
calculatedParameters, and each FMU run alone under fmpy.simulate_fmu."""
import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import fmu

FT = 0.3048


def test_both_fmus_validate():
    for ident in ("LqgAutopilot", "HeadingAutopilot"):
        assert validate_fmu(fmu(ident)) == [], ident


def _calculated(path, start_values):
    """Instantiate, initialize and read every calculatedParameter."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(path)
    vrs = {v.name: v for v in md.modelVariables}
    unzip = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="lqg")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    for name, value in start_values.items():
        v = vrs[name]
        if v.type == "Boolean":
            s.setBoolean([v.valueReference], [value])
        elif v.type == "Integer":
            s.setInteger([v.valueReference], [value])
        else:
            s.setReal([v.valueReference], [value])
    s.enterInitializationMode()
    s.exitInitializationMode()
    names = [v.name for v in md.modelVariables if v.causality == "calculatedParameter"]
    values = s.getReal([vrs[n].valueReference for n in names])
    s.terminate()
    s.freeInstance()
    return dict(zip(names, values))


def test_seed001_ch6_gains_are_calculated_parameters():
    g = _calculated(fmu("LqgAutopilot"), {
        "model_form": 1, "speed": 2.1 * FT, "hull_length": 28 / 12 * FT, "MD": 0.1289,
        "MQ": -0.15, "Iyy": 0.072, "b_scale": 1.5, "length_unit": FT, "depth_gain": 3.08,
        "Q_1": 1.0, "Q_2": 1.0, "Q_3": 1.0, "R": 1.0, "observer_pole_1": 0.3,
        "observer_pole_2": 0.31, "observer_pole_3": 0.32, "use_disturbance_observer": False,
    })
    assert round(g["K_1"], 4) == 1.0429
    assert abs(g["K_2"] - 2.5732) <= 1e-4  # auv-design: 2.573256 (see fmu/design/tests/it/seed001.rs)
    assert round(g["K_3"], 4) == -0.7562
    assert round(g["N"], 4) == -0.2455
    assert [round(g[k], 3) for k in ("L_1", "L_2", "L_3")] == [-0.298, -0.653, 0.571]


def test_lqg_runs_alone_and_holds_depth_command():
    # Alone, depth_meas stays 0 while z_ref = 1 m: the observer believes the commanded dive is
    # failing and the disturbance estimate absorbs it; everything stays finite and saturated.
    res = simulate_fmu(fmu("LqgAutopilot"), stop_time=20.0, output_interval=0.2,
                       start_values={"z_ref": 1.0})
    u = res["delta_s_cmd"]
    assert np.all(np.isfinite(u)) and np.all(np.abs(u) <= 0.4 + 1e-12)
    assert u[0] != 0.0


def test_heading_runs_alone():
    res = simulate_fmu(fmu("HeadingAutopilot"), stop_time=20.0, output_interval=0.2,
                       start_values={"psi_ref": 0.3})
    d = res["delta_r_cmd"]
    assert np.all(np.isfinite(d)) and np.all(np.abs(d) <= 0.4 + 1e-12)
    # Heading error positive-ref: psi must grow, i.e. starboard turn, r > 0: negative rudder.
    assert d[1] < 0.0
