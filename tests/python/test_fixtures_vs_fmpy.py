"""The C fixtures of tests/fixtures under the master (auv_cosim.run) and under fmpy's
simulate_fmu: the same values at every communication point, bit for bit (both run the same
binary with the same inputs at the same times, so any difference is the importer's), and not
one line of the FMI 2.0 state table's (every fixture logs one for a call the table forbids).

One difference is the convention, not the numbers: at an instant where an input changes,
fmpy records a direct feed-through output before the change (it samples after fmi2DoStep and
sets the inputs for the next step after that), the master after it (its row follows the events
and the exchange at that instant). There fmpy's value must be the master's previous one.

The steps are binary fractions (1/8 s, 1/64 s): fmpy passes fmi2DoStep the difference of two
of its communication points, the master the step itself, and only for such steps are the two
the same number (with 0.1 s they differ by round-off, and so do the results, by 1e-14)."""
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

import auv_cosim
from conftest import simulate_with_logger

MARK = "FMI 2.0 state table:"

# Per fixture: stop time, step, parameters (both masters set them before initialization), and
# input changes (time, variable, value), applied from that communication point on.
CASES = {
    "counter": (5.0, 0.125, {"period": 0.3}, []),
    "bouncing": (3.0, 0.015625, {"e": 0.8}, []),
    "types": (0.5, 0.125,
              {"real_param": -0.25, "int_param": 7, "bool_param": False, "level_param": 2,
               "text_param": "αβγ", "text_in": "xy"},
              [(0.125, "real_in", 2.0), (0.125, "int_in", -3), (0.25, "bool_in", True),
               (0.375, "level_in", 3), (0.375, "real_in", -0.5)]),
    "resource": (2.0, 0.0625, {}, []),
    "chain": (1.0, 0.125, {"k": 1.5, "b": -0.25}, [(0.25, "u", 1.0), (0.5, "u", -2.0)]),
    "lag": (2.0, 0.125, {"tau": 0.5}, [(0.375, "u", 1.0)]),
    "gain": (1.0, 0.125, {"k": 3.0}, [(0.25, "u", 0.5), (0.625, "u", -1.5)]),
    "fault": (1.0, 0.125, {"status": 0, "seed": 5}, []),
}


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v + '"'
    return repr(v)


def ours(archive, stop, step, parameters, changes, tmp_path):
    """The run under our master: a scenario with one instance `f`, changes as events."""
    lines = [f"stop_time = {stop}", f"step = {step}", "[instances.f]", f'fmu = "{archive}"',
             'record = ["@outputs"]', "[instances.f.parameters]"]
    lines += [f"{k} = {toml_value(v)}" for k, v in parameters.items()]
    for t, name, value in changes:
        lines += ["[[events]]", f"time = {t}", f'set = "f.{name}"', f"value = {toml_value(value)}"]
    scenario = tmp_path / "fixture.toml"
    scenario.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return auv_cosim.run(str(scenario))


def fmpy_input(archive, stop, changes):
    """The changes as fmpy's input table: a step at each change (two rows at its time)."""
    if not changes:
        return None
    md = fmpy.read_model_description(str(archive))
    inputs = {v.name: v for v in md.modelVariables if v.causality == "input"}
    names = sorted({name for _, name, _ in changes})
    kinds = {"Real": np.float64, "Integer": np.int32, "Enumeration": np.int32, "Boolean": np.bool_}
    dtype = [("time", np.float64)] + [(n, kinds[inputs[n].type]) for n in names]
    now = {n: start_of(inputs[n]) for n in names}
    rows = [(0.0, *[now[n] for n in names])]
    for t, name, value in changes:
        rows.append((t, *[now[n] for n in names]))
        now[name] = value
        rows.append((t, *[now[n] for n in names]))
    rows.append((stop, *[now[n] for n in names]))
    return np.array(rows, dtype=dtype)


def start_of(v):
    if v.type == "Boolean":
        return v.start == "true"
    return float(v.start) if v.type == "Real" else int(v.start)


def theirs(archive, stop, step, parameters, changes, tmp_path):
    """The run under fmpy, on the fully extracted archive (the fixtures read their
    modelDescription.xml beside resources/, which fmpy leaves out when it extracts itself),
    and the log lines the FMU wrote."""
    unzipped = tmp_path / "fmpy"
    with zipfile.ZipFile(archive) as z:
        z.extractall(unzipped)
    log = []

    def logger(env, instance, status, category, message):
        log.append(message.decode())

    result = simulate_with_logger(str(unzipped), logger, stop_time=stop, output_interval=step,
                                  start_values=parameters,
                                  input=fmpy_input(archive, stop, changes))
    return result, log


def feedthrough_outputs(archive):
    """The outputs that depend on an input at once (ModelStructure/Outputs)."""
    md = fmpy.read_model_description(str(archive))
    return {u.variable.name for u in md.outputs
            if any(d.causality == "input" for d in u.dependencies)}


@pytest.mark.parametrize("name", sorted(CASES))
def test_fixture_gives_fmpys_values_at_every_communication_point(name, fixture_fmu, tmp_path, capfd):
    archive = fixture_fmu(name)
    assert validate_fmu(str(archive)) == [], "fmpy's validator"
    stop, step, parameters, changes = CASES[name]
    mine = ours(archive, stop, step, parameters, changes, tmp_path)
    ours_log = capfd.readouterr().err
    ref, fmpy_log = theirs(archive, stop, step, parameters, changes, tmp_path)
    assert len(mine) == len(ref), f"{len(mine)} rows here, {len(ref)} under fmpy"
    assert np.array_equal(mine.time, ref["time"]), "communication points"
    changed = np.isin(mine.time, [t for t, _, _ in changes])
    assert changed.sum() == len({t for t, _, _ in changes}), "every change on a communication point"
    feedthrough = feedthrough_outputs(archive)
    for column in ref.dtype.names[1:]:
        here = mine[f"f.{column}"]
        there = ref[column].astype(np.float64)
        if column in feedthrough:
            assert np.array_equal(here[~changed], there[~changed]), column
            # At a change, fmpy's value is the one before it: the master's previous row.
            assert np.array_equal(there[changed], here[np.flatnonzero(changed) - 1]), column
        else:
            assert np.array_equal(here, there), column
    assert [l for l in ours_log.splitlines() if MARK in l] == []
    assert [l for l in fmpy_log if MARK in l] == [], "fmpy's calls, by the same table"


# The FMI 3.0 fixture: every number type, whole arrays set from Python lists, and the end of
# the run by terminateSimulation at stop_at (a communication point, where fmpy stops too).
TYPES3_PARAMETERS = {
    "in_Float32": 1.5, "p_Float32": 0.25, "in_Float64": 2.0, "p_Float64": 1.0,
    "in_Int8": -100, "p_Int8": -20, "in_UInt8": 200, "p_UInt8": 50,
    "in_Int16": -30000, "p_Int16": -2000, "in_UInt16": 60000, "p_UInt16": 5000,
    "in_Int32": -2000000000, "p_Int32": -100000000, "in_UInt32": 4000000000,
    "p_UInt32": 200000000, "in_Int64": -3000000000000, "p_Int64": -1,
    "in_UInt64": 3000000000000, "p_UInt64": 7, "in_Boolean": True, "mode": 2,
    "label": "hello", "stop_at": 0.75,
}
TYPES3_ARRAYS = {"p_arr": [0.5, 1.5, -2.0], "p_iarr": [5, 7], "in_arr": [0.25, -1.0]}


def test_fmi3_fixture_gives_fmpys_values_at_every_communication_point(fixture_fmu, tmp_path):
    archive = fixture_fmu("types3")
    assert validate_fmu(str(archive)) == [], "fmpy's validator"
    scenario = tmp_path / "types3.toml"
    lines = ["stop_time = 1.0", "step = 0.125", "[instances.f]", f'fmu = "{archive}"',
             'record = ["@outputs"]', "[instances.f.parameters]"]
    lines += [f"{k} = {toml_value(v)}" for k, v in TYPES3_PARAMETERS.items()]
    scenario.write_text("\n".join(lines) + "\n", encoding="utf-8")
    mine = auv_cosim.run(str(scenario),
                         start_values={f"f.{k}": v for k, v in TYPES3_ARRAYS.items()})
    assert mine.terminated["time"] == 0.75
    ref = fmpy.simulate_fmu(str(archive), stop_time=1.0, output_interval=0.125,
                            start_values={**TYPES3_PARAMETERS, **TYPES3_ARRAYS})
    assert np.array_equal(mine.time, ref["time"]), "communication points, to the end at 0.75"
    for column in ref.dtype.names[1:]:
        there = ref[column]
        if there.ndim == 1:
            assert np.array_equal(mine[f"f.{column}"], there.astype(np.float64)), column
            continue
        for k in range(there.shape[1]):
            name = f"f.{column}[{k + 1}]"
            assert np.array_equal(mine[name], there[:, k].astype(np.float64)), name
    assert set(ref.dtype.names) >= {"out_arr", "out_iarr", "in_arr_sum"}


def test_a_run_the_fmu_ends_returns_a_result_saying_so(fixture_fmu, tmp_path):
    result = ours(fixture_fmu("counter"), 5.0, 0.1, {}, [], tmp_path)
    assert result.terminated["instance"] == "f"
    assert result.terminated["time"] == 3.0
    assert "count_max = 6" in result.terminated["message"]
    assert result.time[-1] == 3.0
    lag = ours(fixture_fmu("lag"), 1.0, 0.1, {}, [], tmp_path)
    assert lag.terminated is None
