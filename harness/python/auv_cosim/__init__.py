"""auv_cosim: the auv-cosim co-simulation master (Rust) from Python.

    import auv_cosim
    res = auv_cosim.run("scenarios/dive_pid.toml", start_values={"plant.z_start": 12.0})
    res.time, res["plant.z"], res.columns, res.metrics, res.to_pandas()
    table = auv_cosim.sweep("scenarios/montecarlo_dive_mfc.toml", samples=100)
    with auv_cosim.Session("scenarios/dive_pid.toml") as s:
        s.advance_to(50.0); s.get("plant.z"); s.set("pid.z_ref", 15.0); s.save()

`run` goes through the same code as `auv-cosim run` (the values equal its CSV to the last bit)
with the GIL released; `sweep` runs a scenario's `[sweep]` campaign on the Rust engine of
`auv-cosim sweep`, on local threads or on the workers of a Dask cluster.

The wheel carries the project's FMUs and shipped scenarios: `scenario("dive_mfc")` is the path
of a shipped scenario, `scenarios()` lists them, `fmu("AuvPlant")` is the path of a project
FMU. A scenario's `fmu = "AuvPlant"` is built and packaged on demand in the clone this package
was built in while that clone and cargo are there (as the CLI does), else it is the packaged
archive.
"""

import json
import math
import numbers
import os
import threading

from . import _native
from ._native import HAS_RERUN, ScenarioError, SimulationError
from ._result import Result
from ._session import Session

__all__ = ["run", "sweep", "scenario", "scenarios", "fmu", "Session", "Result",
           "ScenarioError", "SimulationError", "HAS_RERUN"]

__version__ = _native.VERSION

_HERE = os.path.dirname(os.path.abspath(__file__))
# What the wheel carries, laid out as in a clone: `fmu/<Id>.fmu`, `fmu/fmi3/<Id>.fmu` (the
# archives `auv-cosim package` writes to target/fmu) and `shipped/<name>.toml` (the clone's
# scenarios/).
_native.use_packaged(os.path.join(_HERE, "fmu"))

# Batches per Dask worker thread: enough to even out samples of unequal cost, few enough that
# loading the FMUs once per batch stays a small part of it.
BATCHES_PER_THREAD = 4


def run(scenario, *, start_values=None, stop_time=None, output_interval=None, rrd=None, csv=None,
        realtime=None, isolate=False, call_timeout=None):
    """Run a scenario (TOML or SSP file) and return its `Result`.

    start_values: {"instance.variable": value} replacing the scenario's parameters and input
        start values (checked like them: type, range).
    stop_time: the run's stop time [s] instead of the scenario's.
    output_interval: one row every this many seconds in the Result, the CSV and the recording
        (a multiple of the scenario's step; instead of its output_interval; default: every
        base step). The metrics are over every base step whatever it is.
    csv: also write the CLI's CSV (same writer, same header) to this path.
    rrd: also write a Rerun recording; needs the extension built with the `rerun` feature
        (HAS_RERUN), else RuntimeError says how to get one.
    realtime: hold the run to this many simulated seconds per wall-clock second (1.0: real
        time); a positive number, else ValueError. `Result.stats` has the achieved factor.
    isolate: run every FMU in a child process of its own (as `isolate = true` on each
        instance): an FMU that crashes or hangs ends the run with a SimulationError naming the
        instance, the FMI call, the time and the signal, instead of ending Python. The numbers
        are the same to the last bit as in process.
    call_timeout: the wall-clock limit of each FMI call of an isolated FMU [s] (default 60,
        or the scenario's); a call that overruns it has its process killed.

    Raises ScenarioError (the CLI's `file:line:col: message`) for a scenario the master refuses,
    SimulationError (instance, FMI call, time, the FMU's message) for a run that failed, with
    `.result` holding the rows up to the failure (None if it failed before the first row).
    A run that an FMU ends itself (fmi2Terminated) returns normally, its rows up to the FMU's
    last successful time, and `Result.terminated` says which instance and when.

    Raises ValueError, naming the argument, for a stop_time or output_interval that is not a
    positive finite number, and for csv/rrd that is the scenario, an FMU it runs or the other
    output; OSError for an output that cannot be written. Both before anything is written.
    """
    _positive_time("stop_time", stop_time)
    _positive_time("output_interval", output_interval)
    _positive_time("call_timeout", call_timeout)
    columns, values, metrics, failure, terminated, stats = _native.run(
        scenario, start_values=start_values, stop_time=stop_time,
        output_interval=output_interval, rrd=rrd, csv=csv, realtime=realtime,
        isolate=bool(isolate), call_timeout=call_timeout
    )
    if terminated is not None:
        instance, time, message = terminated
        terminated = {"instance": instance, "time": time, "message": message}
    result = Result(columns, values, metrics, terminated, json.loads(stats) if stats else None)
    if failure is not None:
        error = SimulationError(failure)
        error.result = result
        raise error
    return result


def sweep(scenario, *, samples=None, seed=None, threads=None, client=None, progress=None,
          isolate=False, call_timeout=None):
    """Run the `[sweep]` campaign of a scenario: a pandas DataFrame with one row per sample.

    The columns are those of `auv-cosim sweep`'s CSV: `sample`, each varied `instance.variable`,
    each output, `status` (`ok`, `discard`, `error`, `fatal`; `crash`, `hang` with isolate) and
    `end_time`; the values are
    the same to the last bit whatever runs them, since sample i draws from (seed, i) alone.

    samples, seed: override the table's `samples` and `seed`.
    threads: without a client, the local threads (default: every core; the GIL is released).
        With a client, the threads of each task (default 1: Dask runs tasks side by side).
    client: a dask.distributed Client. The samples are split into batches of consecutive
        samples, one task each; every task loads the campaign and its FMUs once on its worker,
        and the frames come back concatenated in sample order. The campaign travels with the
        tasks: the scenario's text and the bytes of every FMU it runs that a worker's package
        does not hold (sent once per worker, kept there by content hash), so a worker needs
        auv_cosim installed, in the client's version (one with another version refuses its
        batches with a RuntimeError naming both), and nothing else.
    progress: called as progress(done, total) on the calling thread once the campaign is loaded
        (done = 0) and whenever more samples have finished (locally checked every 50 ms, with a
        client at each finished batch).
    isolate, call_timeout: as for `run`. A sample whose FMU crashes or overruns call_timeout
        is a row with status `crash` or `hang`, and the next sample runs in a fresh process.

    Ctrl-C, or an exception raised by progress, stops the campaign: no further sample starts,
    each local thread finishes the dive it is on (a client's running batches are cancelled),
    and the exception is raised with `.table`, the DataFrame of every finished sample.

    Raises ValueError, naming the argument, for samples or threads below 1 and a negative seed.
    """
    import pandas

    _whole("samples", samples, 1)
    _whole("seed", seed, 0)
    _whole("threads", threads, 1)
    _positive_time("call_timeout", call_timeout)
    isolate = bool(isolate)

    scenario = os.path.abspath(os.fspath(scenario))
    if client is None:
        try:
            parts = _native.sweep(scenario, samples=samples, seed=seed, threads=threads,
                                  progress=progress, isolate=isolate, call_timeout=call_timeout)
        except BaseException as e:
            partial = e.__dict__.pop("_partial", None)
            if partial is not None:
                e.table = _frame(pandas, *partial)
            raise
        return _frame(pandas, *parts)
    from distributed import as_completed

    columns, total = _native.campaign_size(scenario, samples=samples, seed=seed)
    campaign, blobs = _ship(client, scenario)
    slots = sum(client.nthreads().values()) or 1
    size = max(1, -(-total // (BATCHES_PER_THREAD * slots)))
    bounds = [(start, min(start + size, total)) for start in range(0, total, size)]
    futures = client.map(_sweep_batch, bounds, campaign=campaign, blobs=blobs, samples=samples,
                         seed=seed, threads=threads or 1, isolate=isolate,
                         call_timeout=call_timeout, pure=False)
    batch = {future.key: k for k, future in enumerate(futures)}
    frames = [None] * len(futures)
    try:
        done = 0
        if progress is not None:
            progress(done, total)
        for future in as_completed(futures):
            k = batch[future.key]
            frames[k] = future.result()
            done += bounds[k][1] - bounds[k][0]
            if progress is not None:
                progress(done, total)
    except BaseException as e:
        client.cancel(futures)
        e.table = _concat(pandas, columns, [f for f in frames if f is not None])
        raise
    return _concat(pandas, columns, frames)


def scenarios():
    """The names of the shipped scenarios, sorted: `scenario(name)` gives each one's path."""
    folder = _scenario_dir()
    if not os.path.isdir(folder):
        return []
    return sorted(f[:-len(".toml")] for f in os.listdir(folder) if f.endswith(".toml"))


def scenario(name):
    """The path of shipped scenario `name` (as in `scenarios()`, e.g. "dive_mfc"), to pass to
    `run` or `sweep`: the clone's `scenarios/` while project FMUs are built there, else the
    package's own copy. ValueError, listing the shipped ones, for a name that is not shipped.
    """
    path = os.path.join(_scenario_dir(), f"{name}.toml")
    if not os.path.isfile(path):
        raise ValueError(f"no shipped scenario '{name}'; the shipped ones are: "
                         f"{', '.join(scenarios()) or 'none'} (in {_scenario_dir()})")
    return path


def fmu(model_identifier, *, fmi=2):
    """The path of project FMU `model_identifier` (e.g. "AuvPlant"), for fmpy and other
    importers: its FMI 2.0 archive, or its FMI 3.0 build with fmi=3, resolved as a scenario's
    `fmu = "AuvPlant"` is. ScenarioError, naming the FMU and what the package holds, for one
    it does not have.
    """
    return os.fspath(_native.fmu_path(model_identifier, fmi))


def _scenario_dir():
    """Where shipped scenarios are read from (see `scenario`)."""
    return os.fspath(_native.clone_scenarios() or os.path.join(_HERE, "shipped"))


def _positive_time(name, value):
    """Refuse a time [s] that is not a positive finite number (None: not given)."""
    if value is None:
        return
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number of seconds, got {type(value).__name__}")
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a positive finite number of seconds, got {value}")


def _whole(name, value, least):
    """Refuse a count or seed that is not an int of at least `least` (None: not given)."""
    if value is None:
        return
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an int, got {type(value).__name__}")
    if value < least:
        raise ValueError(f"{name} must be at least {least}, got {value}")


def _concat(pandas, columns, frames):
    """Batch frames (in sample order) as one table with a fresh index."""
    if not frames:
        return pandas.DataFrame({name: [] for name in columns})
    return pandas.concat(frames, ignore_index=True)


def _ship(client, scenario):
    """The campaign as its tasks carry it (the scenario's text, the content hash of each
    instance's archive, this package's version) and {hash: future of the bytes} of the archives
    some worker lacks (neither in its package nor received before). Those bytes are scattered
    to every worker and are a dependency of every task, so Dask hands them to each worker that
    runs one once, a worker that joins later too; the task keeps them by hash."""
    source, archives = _native.campaign_archives(scenario)
    digests = {name: _digest(path) for name, path in archives}
    paths = {_digest(path): path for _, path in archives}
    lacking = sorted({d for missing in client.run(_lacking, sorted(paths)).values()
                      for d in missing})
    blobs = {}
    for d in lacking:
        with open(paths[d], "rb") as f:
            blobs[d] = client.scatter(f.read(), broadcast=True, hash=False)
    campaign = {"scenario": scenario, "source": source, "archives": digests,
                "version": __version__}
    return campaign, blobs


def _digest(path):
    """The SHA-256 of a file, hex."""
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


# This process's archives by content hash (its package's, then those received as a worker).
_HELD = None


def _held(worker):
    """{hash: path} of the archives this worker process holds: the package's own (hashed once)
    and those a client sent, in the worker's local directory."""
    global _HELD
    if _HELD is None:
        held = {}
        for folder in (os.path.join(_HERE, "fmu"), os.path.join(_HERE, "fmu", "fmi3")):
            if os.path.isdir(folder):
                for f in sorted(os.listdir(folder)):
                    if f.endswith(".fmu"):
                        held[_digest(os.path.join(folder, f))] = os.path.join(folder, f)
        _HELD = held
    received = _received_dir(worker)
    for f in os.listdir(received):
        if f.endswith(".fmu"):
            _HELD.setdefault(f[:-len(".fmu")], os.path.join(received, f))
    return _HELD


def _received_dir(worker):
    """Where a worker keeps the archives clients sent: `auv-cosim-fmus` in its local directory."""
    folder = os.path.join(worker.local_directory, "auv-cosim-fmus")
    os.makedirs(folder, exist_ok=True)
    return folder


def _lacking(digests, dask_worker):
    """Which of these archive hashes this worker does not hold (run by `client.run`)."""
    held = _held(dask_worker)
    return [d for d in digests if d not in held]


def _receive(blobs, worker):
    """Keep the archives a client sent ({hash: bytes}) that this worker does not hold yet under
    their hash, each checked against it and renamed into place whole."""
    import hashlib

    held = _held(worker)
    folder = _received_dir(worker)
    for digest, data in blobs.items():
        if digest in held:
            continue
        if hashlib.sha256(data).hexdigest() != digest:
            raise ValueError(f"an archive sent as {digest} has another SHA-256")
        part = os.path.join(folder, f"{digest}.part-{os.getpid()}-{threading.get_ident()}")
        with open(part, "wb") as f:
            f.write(data)
        os.replace(part, os.path.join(folder, f"{digest}.fmu"))


def _sweep_batch(bounds, *, campaign, blobs, samples, seed, threads, isolate, call_timeout):
    """One Dask task: samples bounds[0]..bounds[1] of a shipped campaign on this worker, on the
    archives it holds by hash (the client's paths are never opened). Refused (RuntimeError with
    both versions) when this worker's auv_cosim is not the client's version: another version
    may give other numbers, and the table would mix them silently."""
    import pandas
    from distributed import get_worker

    if campaign["version"] != __version__:
        raise RuntimeError(f"this worker has auv_cosim {__version__}, the client "
                           f"{campaign['version']}: install the client's version on the worker "
                           f"(batch {bounds} refused)")
    worker = get_worker()
    _receive(blobs, worker)
    held = _held(worker)
    archives = {}
    for name, digest in campaign["archives"].items():
        if digest not in held:
            raise RuntimeError(f"this worker has no archive for instance '{name}' (SHA-256 "
                               f"{digest}) and was sent none")
        archives[name] = held[digest]
    start, stop = bounds
    return _frame(pandas, *_native.sweep(campaign["scenario"], start, stop, samples=samples,
                                         seed=seed, threads=threads,
                                         source=campaign["source"], archives=archives,
                                         isolate=isolate, call_timeout=call_timeout))


def _frame(pandas, columns, sample, values, status, end_time):
    """The engine's rows as the DataFrame of `sweep` (columns in the CLI's CSV order)."""
    data = {columns[0]: sample}
    data.update(zip(columns[1:-2], values))
    data[columns[-2]] = pandas.Series(status, dtype=object)
    data[columns[-1]] = end_time
    return pandas.DataFrame(data, columns=columns)
