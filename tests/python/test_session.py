"""auv_cosim.Session: a scenario run step by step on the master's loop. Advanced to the stop
time it has run()'s rows to the last bit; restored to a saved state and advanced again it
makes the same rows again; set() changes inputs and tunable parameters between steps; bad
names, connected inputs and time going backwards are errors naming them; Ctrl-C leaves it
usable; the GIL is released while it steps."""
import _thread
import threading

import numpy as np
import pytest

import auv_cosim
from conftest import DISCARD, ROOT

DIVE_PID = ROOT / "scenarios" / "dive_pid.toml"

def assert_same_rows(mine, theirs):
    assert mine.columns == theirs.columns
    assert len(mine) == len(theirs)
    for name in theirs.columns:
        a, b = mine[name], theirs[name]
        same = a.view(np.uint64) == b.view(np.uint64)
        assert same.all(), f"{name}: first difference at row {np.argmin(same)}"


@pytest.mark.parametrize("fmi", [2, 3])
def test_a_session_advanced_to_the_stop_time_has_the_rows_of_run(fmi, tmp_path):
    scenario = DIVE_PID
    if fmi == 3:
        text = DIVE_PID.read_text()
        for fmu in ("AuvPlant", "PidAutopilot"):
            text = text.replace(f'fmu = "{fmu}"\n', f'fmu = "{fmu}"\nfmi = 3\n')
        assert text.count("\nfmi = 3\n") == 2
        scenario = tmp_path / "dive_pid_fmi3.toml"
        scenario.write_text(text)
    expected = auv_cosim.run(scenario)
    with auv_cosim.Session(scenario) as s:
        assert s.time == 0.0 and s.stop_time == 200.0 and not s.ended
        assert s.get("plant.z") == expected["plant.z"][0]
        # Uneven strides, some within a base step, one of them empty.
        for dt in [0.0, 0.004, 0.37, 1.0, 13.333, 0.05] * 3:
            s.advance(dt)
        s.advance_to(s.stop_time)
        assert s.ended and s.time == 200.0
        got = s.result()
    assert_same_rows(got, expected)
    assert got.metrics == expected.metrics
    for key in ("base_steps", "fmu_steps", "simulated_s"):
        assert got.stats[key] == expected.stats[key], key


def test_restoring_a_saved_state_gives_the_same_rows_again():
    with auv_cosim.Session(DIVE_PID) as s:
        s.advance_to(50.0)
        saved = s.save()
        assert saved.time == 50.0
        s.advance_to(100.0)
        first = s.result()
        z_at_100 = s.get("plant.z")
        s.restore(saved)
        assert s.time == 50.0
        assert len(s.result()) == 5001
        s.advance_to(100.0)
        assert s.get("plant.z") == z_at_100
        second = s.result()
        # The same state restored twice: a state stays valid after it is used.
        s.restore(saved)
        s.advance_to(100.0)
        third = s.result()
    assert len(first) == 10001
    assert_same_rows(second, first)
    assert_same_rows(third, first)


def calls(stats):
    return {i["instance"]: i["do_step_calls"] for i in stats["instances"]}


def test_the_statistics_after_a_restore_count_the_calls_of_the_rows_held():
    with auv_cosim.Session(DIVE_PID, stop_time=100.0) as straight:
        straight.advance_to(100.0)
        expected = straight.result().stats
    with auv_cosim.Session(DIVE_PID, stop_time=100.0) as s:
        s.advance_to(50.0)
        saved = s.save()
        at_save = s.result().stats
        s.advance_to(100.0)
        s.restore(saved)
        after_restore = s.result().stats
        s.advance_to(100.0)
        replayed = s.result()
    assert calls(after_restore) == calls(at_save)
    assert after_restore["fmu_steps"] == at_save["fmu_steps"] == sum(calls(at_save).values())
    got = replayed.stats
    assert calls(got) == calls(expected)
    assert got["fmu_steps"] == sum(calls(got).values()) == expected["fmu_steps"]
    # One base step between two rows; the plant steps at every base step.
    assert got["base_steps"] == len(replayed) - 1 == calls(got)["plant"] == 10000
    for i in got["instances"]:
        assert 0 < i["timed_calls"] <= i["do_step_calls"], i
    # The wall time goes on from the saved one: it covers the rows held, not the steps undone.
    assert 0.0 < after_restore["wall_s"] < got["wall_s"]


def test_set_changes_an_unconnected_input_and_the_scenario_events_still_apply():
    # dive_pid's first event: pid.z_ref to 20 m at t = 10 s.
    events = DIVE_PID.read_text().split("[[events]]")[1]
    assert 'set = "pid.z_ref"' in events and "time = 10.0" in events
    with auv_cosim.Session(DIVE_PID) as steered, auv_cosim.Session(DIVE_PID) as plain:
        z_ref = plain.get("pid.z_ref")
        steered.advance_to(1.0)
        plain.advance_to(1.0)
        steered.set("pid.z_ref", 3.0)
        steered.advance_to(2.0)
        plain.advance_to(2.0)
        assert steered.get("pid.z_ref") == 3.0 and plain.get("pid.z_ref") == z_ref
        assert steered.get("plant.z") != plain.get("plant.z")
        steered.advance_to(11.0)
        plain.advance_to(11.0)
        # The scenario's event at 10 s set z_ref in both.
        assert steered.get("pid.z_ref") == plain.get("pid.z_ref") == 20.0
        # A probe is read like a recorded variable.
        assert steered.get("depth_error") == 20.0 - steered.get("plant.z")


@pytest.mark.parametrize("name, value, error, words", [
    ("plant.delta_s_cmd", 0.1, ValueError, ["plant.delta_s_cmd", "driven by connection",
                                            "pid.delta_s_cmd -> plant.delta_s_cmd"]),
    ("plant.z", 1.0, ValueError, ["plant.z", "output", "only inputs and tunable parameters"]),
    ("nosuch.x", 1.0, ValueError, ["nosuch", "no instance", "plant", "pid"]),
    ("plant.nosuch", 1.0, ValueError, ["plant.nosuch", "no variable 'nosuch'", "AuvPlant"]),
    ("pid.z_ref", "deep", ValueError, ["pid.z_ref", "type mismatch", "Real"]),
    ("pid.z_ref", float("nan"), ValueError, ["pid.z_ref", "not a finite number"]),
    ("pid.z_ref", object(), TypeError, ["pid.z_ref", "expected a bool, int, float"]),
])
def test_bad_sets_name_the_variable_and_why(name, value, error, words):
    with auv_cosim.Session(DIVE_PID, stop_time=1.0) as s:
        with pytest.raises(error) as e:
            s.set(name, value)
        for w in words:
            assert w in str(e.value), str(e.value)
        s.advance_to(1.0)  # the session goes on


def test_bad_names_times_and_states_are_clear_errors():
    with auv_cosim.Session(DIVE_PID, stop_time=10.0) as s, \
            auv_cosim.Session(DIVE_PID, stop_time=10.0) as other:
        with pytest.raises(KeyError, match="'plant.nosuch' is neither a recorded variable nor a probe"):
            s.get("plant.nosuch")
        s.advance_to(5.0)
        with pytest.raises(ValueError, match=r"advance_to\(4\): time goes forward only.*t = 5 s"):
            s.advance_to(4.0)
        with pytest.raises(ValueError, match=r"after the stop time 10"):
            s.advance_to(10.5)
        with pytest.raises(ValueError, match="at least 0"):
            s.advance(-1.0)
        with pytest.raises(ValueError, match="saved by another session"):
            s.restore(other.save())
        assert s.time == 5.0
    with pytest.raises(RuntimeError, match="closed"):
        s.time
    s.close()  # twice is fine
    with pytest.raises(ValueError, match="stop_time"):
        auv_cosim.Session(DIVE_PID, stop_time=-1.0)
    with pytest.raises(auv_cosim.ScenarioError, match="no instance 'nosuch'"):
        auv_cosim.Session(DIVE_PID, start_values={"nosuch.x": 1.0})


def test_a_failed_step_raises_with_the_rows_and_restore_takes_the_session_back(tmp_path):
    scenario = tmp_path / "discard.toml"
    scenario.write_text(DISCARD)
    with auv_cosim.Session(scenario) as s:
        s.advance_to(0.5)
        saved = s.save()
        with pytest.raises(auv_cosim.SimulationError) as e:
            s.advance_to(s.stop_time)
        for part in ["instance 'plant'", "fmi2DoStep", "Discard", "at t = "]:
            assert part in str(e.value), str(e.value)
        partial = e.value.result
        assert 51 < len(partial) < 2001
        with pytest.raises(auv_cosim.SimulationError, match="failed before"):
            s.advance(0.1)
        s.restore(saved)
        assert s.time == 0.5 and len(s.result()) == 51
        s.set("plant.delta_s_cmd", 0.0)
        s.advance_to(s.stop_time)
        assert s.time == 20.0 and len(s.result()) == 2001


def test_ctrl_c_stops_the_stepping_and_leaves_the_session_usable(gate):
    # The gate fixture holds its first step until this test's helper thread opens it; the
    # helper first sends the main thread a KeyboardInterrupt (as Ctrl-C does). The helper
    # running at all while the session steps shows the GIL is released.
    g = gate(3.0, 0.001)

    def helper():
        if g.wait():
            _thread.interrupt_main()
        g.open()

    with auv_cosim.Session(g.scenario) as s:
        thread = threading.Thread(target=helper)
        thread.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                s.advance_to(3.0)
        finally:
            thread.join()
        # Stopped at a signal check, within 2000 base steps of the gate.
        assert 0.0 < s.time < 3.0 and s.get("gate.steps") == round(s.time / 0.001)
        s.advance_to(3.0)
        assert s.get("gate.steps") == 3000


def test_control_sets_advances_and_reads_as_set_advance_to_and_get_do():
    names = ["plant.z", "plant.theta", "depth_error"]
    with auv_cosim.Session(DIVE_PID, stop_time=20.0) as one, \
            auv_cosim.Session(DIVE_PID, stop_time=20.0) as other:
        native = one._native
        with pytest.raises(RuntimeError, match="nothing bound"):
            native.control([1.0], 0.1)
        with pytest.raises(ValueError, match="driven by connection"):
            native.bind(["plant.delta_s_cmd"], names)
        with pytest.raises(KeyError, match="plant.nosuch"):
            native.bind(["pid.z_ref"], ["plant.nosuch"])
        native.bind(["pid.z_ref"], names)
        with pytest.raises(ValueError, match="2 values for 1 bound actions"):
            native.control([1.0, 2.0], 0.1)
        for k in range(1, 40):
            z_ref = 5.0 + k * 0.25
            observed, ended, time = native.control([z_ref], k * 0.5)
            other.set("pid.z_ref", z_ref)
            other.advance_to(k * 0.5)
            assert observed == other.get(names) and time == other.time == k * 0.5
            assert ended is other.ended is False
        assert_same_rows(one.result(), other.result())
