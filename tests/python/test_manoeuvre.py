"""The `[[manoeuvre]]` figures in Python's `Result.metrics`: one dict per table after the step
metrics, with the ITTC figures by name, equal to the same figures computed here with numpy from
the result's columns (time, position, heading, command).

Sign convention: AuvPlant's positive rudder turns it to port (the heading decreases); the
figures are magnitudes, so the comparisons here take magnitudes too."""
import numpy as np

import auv_cosim
from conftest import ROOT


def scenario(name):
    return ROOT / "scenarios" / f"{name}.toml"


def manoeuvre(res):
    found = [m for m in res.metrics if m["kind"] != "step"]
    assert len(found) == 1, res.metrics
    return found[0]


def crossing(t, change, level):
    """Time and the fraction of the step at which `change` first reaches `level`."""
    j = int(np.argmax(change >= level))
    assert change[j] >= level > change[j - 1]
    return j - 1, (level - change[j - 1]) / (change[j] - change[j - 1])


def test_turning_circle_figures_in_metrics():
    res = auv_cosim.run(scenario("turning_circle"))
    m = manoeuvre(res)
    assert m["kind"] == "turning_circle" and m["name"] == "turning_circle"
    assert m["execute_time"] == 10.0
    t, x, y, psi = res.time, res["plant.x"], res["plant.y"], res["plant.psi"]
    e = int(np.argmax(res["plant.delta_r_cmd"] != res["plant.delta_r_cmd"][0]))
    turned = np.abs(psi - psi[e])
    assert psi[-1] < psi[e], "positive rudder: to port"
    along_dir = np.array([np.cos(psi[e]), np.sin(psi[e])])
    for level, figures in [(np.pi / 2, ("advance", "transfer", "time_to_90")),
                           (np.pi, (None, "tactical_diameter", "time_to_180"))]:
        j, f = crossing(t, turned, level)
        p = np.array([x[j] + f * (x[j + 1] - x[j]), y[j] + f * (y[j + 1] - y[j])]) - [x[e], y[e]]
        along = p @ along_dir
        across = abs(p[1] * along_dir[0] - p[0] * along_dir[1])
        when = t[j] + f * (t[j + 1] - t[j]) - t[e]
        for name, value in zip(figures, (along, across, when)):
            if name:
                assert abs(m[name] - value) < 1e-9, (name, m[name], value)
    assert 0.0 < m["speed_loss"] < 1.0 and m["drift_angle"] > 0.0
    assert abs(m["steady_turning_diameter"] - 2 * m["steady_speed"] / m["steady_yaw_rate"]) \
        < 2e-3 * m["steady_turning_diameter"]


def test_zigzag_figures_in_metrics():
    res = auv_cosim.run(scenario("zigzag_20_20"))
    m = manoeuvre(res)
    assert m["kind"] == "zigzag"
    check = np.radians(20.0)
    t, psi, cmd = res.time, res["plant.psi"], res["plant.delta_r_cmd"]
    changes = np.flatnonzero(np.diff(cmd) != 0) + 1
    e = changes[0]
    change = psi - psi[e]
    j, f = crossing(t, change, check)
    assert abs(m["initial_turning_time"] - (t[j] + f * (t[j + 1] - t[j]) - t[e])) < 1e-9
    first = change[changes[1]:changes[2] + 1].max() - check
    second = (-change[changes[2]:changes[3] + 1]).max() - check
    assert abs(m["first_overshoot"] - first) < 1e-12
    assert abs(m["second_overshoot"] - second) < 1e-12
    assert m["period"] == t[changes[2]] - t[e]
    # A run that stops before the third reversal has no second overshoot.
    short = manoeuvre(auv_cosim.run(scenario("zigzag_20_20"), stop_time=30.0))
    assert short["first_overshoot"] == m["first_overshoot"] and short["second_overshoot"] is None
