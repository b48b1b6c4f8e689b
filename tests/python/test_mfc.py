"""ModelFollowingAutopilot.fmu in fmpy: the validator, and the FMU running alone under
fmpy.simulate_fmu (plant inputs at their start values, the dive triggered through an input
table): the reference model reaches the ordered depth and the maneuver logic goes through its
phases; with feedback off the plane commands are the model commands."""
import numpy as np
import fmpy
from fmpy.validation import validate_fmu

from conftest import fmu

OUTPUTS = ["delta_s_cmd", "delta_bp_cmd", "delta_bs_cmd", "z_model", "theta_model",
           "delta_s_model", "delta_bp_model", "delta_bs_model", "maneuver_phase"]
EXTRA = ["delta_r_cmd", "u_model", "v_model", "p_model", "r_model", "y_model", "phi_model",
         "psi_model"]


def simulate(feedback, design_states=19):
    trigger = np.array([(0.0, 0), (1.0, 1)], dtype=[("time", np.float64), ("maneuver_start", np.int32)])
    return fmpy.simulate_fmu(
        fmu("ModelFollowingAutopilot"),
        stop_time=200.0,
        output_interval=0.01,
        start_values={"feedback_enabled": feedback, "maneuver": 1, "depth_change": 30.48,
                      "design_states": design_states},
        input=trigger,
        output=OUTPUTS + (EXTRA if design_states == 30 else []),
    )


def test_fmpy_validate_finds_no_problems():
    assert validate_fmu(fmu("ModelFollowingAutopilot")) == []


def test_runs_alone_and_the_model_dives_to_the_ordered_depth():
    r = simulate(True)
    assert abs(r["z_model"][-1] - 30.48) < 0.3, r["z_model"][-1]
    phases = set(np.unique(r["maneuver_phase"]).astype(int))
    assert {0, 1, 3, 4} <= phases, phases
    assert r["theta_model"].min() < -0.3  # nose down while diving
    for name in OUTPUTS[:3]:
        assert np.all(np.abs(r[name]) <= 0.6 + 1e-12), name
    assert np.all(r["delta_s_model"][r["maneuver_phase"] == 4] == 0.0)


def test_predictor_only_passes_the_model_commands_through():
    r = simulate(False)
    for p in ("s", "bp", "bs"):
        np.testing.assert_array_equal(r[f"delta_{p}_cmd"], r[f"delta_{p}_model"])
    assert abs(r["z_model"][-1] - 30.48) < 0.3


def test_thirty_state_design_runs_alone_and_its_model_dives_to_the_ordered_depth():
    r = simulate(True, design_states=30)
    assert abs(r["z_model"][-1] - 30.48) < 0.3, r["z_model"][-1]
    for name in OUTPUTS[:3] + ["delta_r_cmd"]:
        assert np.all(np.abs(r[name]) <= 0.6 + 1e-12), name
    # The full model: surge stays near the model speed, the lateral states near zero.
    assert np.all(np.abs(r["u_model"] - 1.8288) < 0.2)
    for name in ("v_model", "p_model", "r_model", "phi_model", "psi_model"):
        assert np.all(np.abs(r[name]) < 0.05), name
