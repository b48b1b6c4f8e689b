"""auv_cosim: the auv-cosim co-simulation master (Rust) from Python.

    import auv_cosim
    res = auv_cosim.run("scenarios/dive_pid.toml", start_values={"plant.z_start": 12.0})
    res.time, res["plant.z"], res.columns, res.metrics, res.to_pandas()

`run` goes through the same code as `auv-cosim run` (the values equal its CSV to the last bit)
with the GIL released. Project FMUs (`fmu = "AuvPlant"` in a scenario) are built and packaged
on demand in the clone this package was installed from, as the CLI does; outside a clone, name
the `.fmu` files by path in the scenario.
"""

from ._native import HAS_RERUN, ScenarioError, SimulationError
from ._native import run as _run
from ._result import Result

__all__ = ["run", "Result", "ScenarioError", "SimulationError", "HAS_RERUN"]


def run(scenario, *, start_values=None, stop_time=None, rrd=None, csv=None):
    """Run a scenario (TOML or SSP file) and return its `Result`.

    start_values: {"instance.variable": value} replacing the scenario's parameters and input
        start values (checked like them: type, range).
    stop_time: the run's stop time [s] instead of the scenario's.
    csv: also write the CLI's CSV (same writer, same header) to this path.
    rrd: also write a Rerun recording; needs the extension built with the `rerun` feature
        (HAS_RERUN), else RuntimeError says how to get one.

    Raises ScenarioError (the CLI's `file:line:col: message`) for a scenario the master refuses,
    SimulationError (instance, FMI call, time, the FMU's message) for a run that failed, with
    `.result` holding the rows up to the failure (None if it failed before the first row).
    """
    columns, values, metrics, failure = _run(
        scenario, start_values=start_values, stop_time=stop_time, rrd=rrd, csv=csv
    )
    result = None if columns is None else Result(columns, values, metrics)
    if failure is not None:
        error = SimulationError(failure)
        error.result = result
        raise error
    return result
