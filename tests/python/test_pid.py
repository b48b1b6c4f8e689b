"""PidAutopilot.fmu in fmpy: the validator, a simulation of the FMU alone against the
documented difference equations, and the refusal of bad parameters at initialization."""
import fmpy
import pytest
from fmpy.validation import validate_fmu

from conftest import fmu


def test_fmpy_validate_finds_no_problems():
    assert validate_fmu(fmu("PidAutopilot")) == []


def test_simulate_fmu_alone_follows_the_discrete_law():
    # Pitch autopilot alone (depth loop off), constant error e = theta_ref_in - theta = 0.1 from
    # initialization on: no derivative kick, the integral grows by Ki*Ts*e per sample and the
    # command computed at sample k appears one sample later (outputs depend on state only).
    kp, ki, ts, e = 2.0, 0.5, 0.05, 0.1
    res = fmpy.simulate_fmu(
        fmu("PidAutopilot"),
        stop_time=1.0,
        output_interval=ts,
        start_values={
            "depth_loop": False,
            "plane_sign": 1,
            "kp_pitch": kp,
            "ki_pitch": ki,
            "kd_pitch": 0.3,
            "sample_time": ts,
            "theta_ref_in": e,
        },
        output=["delta_s_cmd", "theta_ref", "pitch_integral"],
    )
    assert len(res) == 21
    assert res["delta_s_cmd"][0] == 0.0
    for k in range(1, len(res)):
        expected = kp * e + ki * ts * e * (k - 1)
        assert abs(res["delta_s_cmd"][k] - expected) < 1e-12, (k, res["delta_s_cmd"][k], expected)
        assert abs(res["pitch_integral"][k] - ki * ts * e * k) < 1e-12
    assert all(res["theta_ref"] == e)


@pytest.mark.parametrize("name,value", [("sample_time", -0.05), ("n_pitch", 0.0), ("delta_s_max", 0.0)])
def test_bad_parameters_are_refused_at_initialization(name, value, capfd):
    with pytest.raises(Exception):
        fmpy.simulate_fmu(fmu("PidAutopilot"), stop_time=0.1, start_values={name: value})
    out = capfd.readouterr()
    assert name in out.out + out.err


def test_nan_gain_is_refused():
    with pytest.raises(Exception):
        fmpy.simulate_fmu(fmu("PidAutopilot"), stop_time=0.1, start_values={"kp_pitch": float("nan")})
