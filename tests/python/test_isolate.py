"""FMUs in a child process of their own through the Python API: `isolate=` on `run`, `sweep`
and `Session` gives the in-process numbers to the last bit, and an FMU that segfaults
(tests/fixtures/segfault) raises SimulationError or makes a `crash` row instead of ending
Python."""

import auv_cosim
import numpy as np
import pytest

from conftest import ROOT

DIVE_PID = ROOT / "scenarios" / "dive_pid.toml"

CRASH = """stop_time = 1.0
step = 0.01

[instances.crash]
fmu = "{segfault}"
isolate = true
[instances.gain]
fmu = "{gain}"
[instances.gain.parameters]
u = 1.0
"""

SWEEP = """
[sweep]
outputs = ["final(gain.y)"]
[[sweep.vary]]
set = "crash.crash_time"
grid = [0.505, 100.0]
[[sweep.vary]]
set = "gain.k"
grid = [1.5, 2.5]
"""


def test_run_and_session_isolated_give_the_in_process_rows_bit_for_bit():
    inside = auv_cosim.run(DIVE_PID, stop_time=10.0)
    outside = auv_cosim.run(DIVE_PID, stop_time=10.0, isolate=True, call_timeout=30.0)
    assert inside.columns == outside.columns
    assert len(inside) == 1001
    with auv_cosim.Session(DIVE_PID, stop_time=10.0, isolate=True) as s:
        s.advance_to(10.0)
        stepped = s.result()
    for other in (outside, stepped):
        assert other.columns == inside.columns
        for c in inside.columns:
            assert np.asarray(other[c]).tobytes() == np.asarray(inside[c]).tobytes(), c


def test_a_segfaulting_fmu_raises_simulation_error_and_python_lives_on(tmp_path, fixture_fmu):
    sc = tmp_path / "crash.toml"
    sc.write_text(CRASH.format(segfault=fixture_fmu("segfault"), gain=fixture_fmu("gain"))
                  + "[instances.crash.parameters]\ncrash_time = 0.505\n")
    with pytest.raises(auv_cosim.SimulationError) as e:
        auv_cosim.run(sc)
    text = str(e.value)
    for needle in ("instance 'crash'", "fmi2DoStep", "SIGSEGV", "t = 0.5 s"):
        assert needle in text, text
    assert len(e.value.result) == 51


def test_an_isolated_sweep_has_crash_rows_and_in_process_ok_rows(tmp_path, fixture_fmu):
    sc = tmp_path / "sweep.toml"
    sc.write_text(CRASH.format(segfault=fixture_fmu("segfault"), gain=fixture_fmu("gain"))
                  + SWEEP)
    table = auv_cosim.sweep(sc, threads=1, isolate=True, call_timeout=30.0)
    assert sorted(table["status"]) == ["crash", "crash", "ok", "ok"]
    ok = table[table["status"] == "ok"]
    assert list(ok["crash.crash_time"]) == [100.0, 100.0]
    assert sorted(ok["final(gain.y)"]) == [1.5, 2.5]
    with pytest.raises(ValueError, match="call_timeout"):
        auv_cosim.sweep(sc, isolate=True, call_timeout=-1.0)
