"""A scenario's run driven a step at a time: `auv_cosim.Session`."""

import json
import os

from . import _native
from ._native import SimulationError
from ._result import Result


def _native_property(name, doc):
    """A read-only property: the native session's attribute `name`."""
    return property(lambda self: getattr(self._native, name), doc=doc)


class Session:
    """A scenario (TOML or SSP file) run step by step, on the same master loop as `run`.

        with auv_cosim.Session("scenarios/dive_pid.toml") as s:
            s.advance_to(50.0)
            s.get("plant.z"), s.time
            saved = s.save()
            s.set("pid.z_ref", 15.0)   # an input no connection drives, or a tunable parameter
            s.advance(10.0)
            s.restore(saved)           # back at t = 50 s, every FMU and the master as they were
            res = s.result()           # the rows so far, as run() returns them

    The session is initialized when made: `time` is the start time and `get` gives the first
    row. A session advanced to the stop time has the rows of `run` on the same scenario, bit
    for bit; a session restored to a saved state and advanced again makes the same rows again.

    start_values: {"instance.variable": value}, as for `run`.
    stop_time: the run's stop time [s] instead of the scenario's.
    isolate, call_timeout: as for `auv_cosim.run`: every FMU in a child process of its own.

    Stepping releases the GIL. Ctrl-C raises KeyboardInterrupt within 2000 base steps and leaves
    the session at the base step it had reached. A session writes no file.

    Raises ScenarioError for a scenario the master refuses and SimulationError (with `.result`,
    the rows up to the failure) for an FMU that fails; `restore` can take a failed session back
    to a state saved before the failure.
    """

    def __init__(self, scenario, *, start_values=None, stop_time=None, isolate=False,
                 call_timeout=None):
        from . import _positive_time

        _positive_time("stop_time", stop_time)
        _positive_time("call_timeout", call_timeout)
        self._native = _native.Session(os.fspath(scenario), start_values, stop_time,
                                       bool(isolate), call_timeout)

    time = _native_property("time", "The time of the last communication point [s].")
    stop_time = _native_property(
        "stop_time", "The stop time [s]; advancing beyond it is a ValueError.")
    ended = _native_property(
        "ended", "True once the run is at its stop time, or an FMU ended the simulation itself.")
    columns = _native_property(
        "columns", "The names `get` takes: every recorded `instance.variable`, then the probes.")

    def advance_to(self, t):
        """Step to the first communication point at or after `t` [s].

        ValueError for a `t` before `time` (time goes forward only: `restore` goes back) or
        after the stop time; SimulationError when an FMU fails on the way.
        """
        self._step(self._native.advance_to, t)

    def advance(self, dt):
        """Step by `dt` [s] (a finite number, at least 0): to `time + dt`, as `advance_to`."""
        self._step(self._native.advance, dt)

    def _step(self, how, value):
        try:
            how(value)
        except SimulationError as e:
            e.result = self.result()
            raise

    def get(self, name):
        """The value of a recorded variable (`instance.variable`) or a probe at the last
        communication point (Integer and Boolean as float); KeyError naming it otherwise.
        A list of names gives the list of their values (one call)."""
        return self._native.get(name)

    def set(self, name, value):
        """Set `name` (`instance.variable`) to `value` for the steps that follow.

        Only an input that no connection drives or a tunable parameter can be set; the value
        is checked as a scenario's (type, range, min/max). The scenario's events still apply
        at their times. A recorded input shows the new value from the next communication
        point on. ValueError naming the variable and why, TypeError for a value of no FMI type.
        """
        self._native.set(name, value)

    def save(self):
        """A state to `restore`: every instance's FMU state and the master's own (the values,
        the time, the events applied, the rows so far). It has a `time` attribute."""
        return self._native.save()

    def restore(self, state):
        """Go back to `state`, a `save()` of this session: later rows are forgotten."""
        self._native.restore(state)

    def result(self):
        """The rows so far, as a `Result` shaped like `run()`'s (metrics and statistics of
        the rows so far)."""
        columns, values, metrics, failure, terminated, stats = self._native.result()
        if terminated is not None:
            instance, time, message = terminated
            terminated = {"instance": instance, "time": time, "message": message}
        return Result(columns, values, metrics, terminated, json.loads(stats) if stats else None)

    def close(self):
        """Terminate and free every instance; later calls but `close` raise RuntimeError."""
        self._native.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        try:
            return f"<auv_cosim.Session at t = {self.time:g} s of {self.stop_time:g} s>"
        except RuntimeError:
            return "<auv_cosim.Session (closed)>"
