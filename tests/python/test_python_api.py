"""auv_cosim, the Python package (harness/python; tests/run.sh installs it into the venv): the
same values as `auv-cosim run` to the last bit, its CSV byte for byte, the CLI's error texts in
the two exception types, start values and the stop time, the GIL released while it runs."""
import pathlib
import subprocess
import threading
import time

import numpy as np
import pytest

import auv_cosim
from conftest import DISCARD, ROOT, auv_cosim_cli


def cli_run(scenario, csv, *args):
    """`auv-cosim run SCENARIO --no-rrd --csv CSV ARGS`: (exit code, stdout, the `error:` text)."""
    out = subprocess.run([auv_cosim_cli(), "run", str(scenario), "--no-rrd", "--csv", str(csv), *args],
                         cwd=ROOT, capture_output=True, text=True)
    errors = [line[len("error: "):] for line in out.stderr.splitlines() if line.startswith("error: ")]
    return out.returncode, out.stdout, errors[-1] if errors else None


def read_csv(path):
    """Header and values of a CSV the CLI wrote (its numbers parse back to the exact f64)."""
    lines = pathlib.Path(path).read_text().splitlines()
    return lines[0].split(","), np.array([[float(x) for x in line.split(",")] for line in lines[1:]])


def assert_bitwise_equal(result, csv):
    header, rows = read_csv(csv)
    assert result.columns == header
    assert len(result) == rows.shape[0]
    for k, name in enumerate(header):
        mine, theirs = result[name], rows[:, k]
        same = mine.view(np.uint64) == theirs.view(np.uint64)
        assert same.all(), f"{name}: first difference at row {np.argmin(same)}: {mine[~same][0]!r} vs {theirs[~same][0]!r}"


def metrics_lines(result):
    """The CLI's `metrics ...` lines, rebuilt from Result.metrics."""
    def f(x):
        return "n/a" if x is None else f"{x:.3f}"

    return [f"metrics {m['signal']}: rise={f(m['rise'])} settling={f(m['settling'])} "
            f"overshoot={m['overshoot']:.2f}% (from {m['initial']:.6f} to {m['final']:.6f})"
            for m in result.metrics]


@pytest.mark.parametrize("scenario", ["dive_pid", "dive_mfc"])
def test_run_equals_the_cli_to_the_last_bit(scenario, tmp_path):
    path = ROOT / "scenarios" / f"{scenario}.toml"
    code, stdout, error = cli_run(path, tmp_path / "cli.csv")
    assert code == 0, error
    res = auv_cosim.run(str(path), csv=tmp_path / "py.csv")
    assert_bitwise_equal(res, tmp_path / "cli.csv")
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    assert res.time[0] == 0.0 and res.time[-1] == 200.0 and len(res) == 20001
    assert metrics_lines(res) == [line for line in stdout.splitlines() if line.startswith("metrics ")]


def test_start_values_and_stop_time_are_the_scenario_file_edited(tmp_path):
    source = (ROOT / "scenarios/dive_pid.toml").read_text()
    assert "z_start = 10.0" in source and "z_ref = 10.0" in source and "theta_ref_max = 0.35" in source
    edited = tmp_path / "dive_pid.toml"
    edited.write_text(source.replace("z_start = 10.0", "z_start = 12.5")
                      .replace("z_ref = 10.0", "z_ref = 12.5")
                      .replace("theta_ref_max = 0.35", "theta_ref_max = 0.3"))
    code, _, error = cli_run(edited, tmp_path / "cli.csv", "--stop", "30")
    assert code == 0, error
    res = auv_cosim.run(ROOT / "scenarios/dive_pid.toml", stop_time=30.0,
                        start_values={"plant.z_start": 12.5, "pid.z_ref": 12.5, "pid.theta_ref_max": 0.3})
    assert_bitwise_equal(res, tmp_path / "cli.csv")
    assert res.time[-1] == 30.0 and res["plant.z"][0] == 12.5


def test_output_interval_thins_the_rows_not_the_metrics(tmp_path):
    """`output_interval=` as `--output-interval`: every 10th row of the full run (the CSV byte
    for byte the CLI's), the metrics over every base step; one that is not a multiple of the
    step is a ScenarioError naming both."""
    path = ROOT / "scenarios/dive_pid.toml"
    code, stdout, error = cli_run(path, tmp_path / "cli.csv", "--output-interval", "0.1")
    assert code == 0, error
    res = auv_cosim.run(path, output_interval=0.1, csv=tmp_path / "py.csv")
    assert_bitwise_equal(res, tmp_path / "cli.csv")
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    full = auv_cosim.run(path)
    assert len(res) == 2001 and np.array_equal(res.time, full.time[::10])
    assert np.array_equal(res["plant.z"], full["plant.z"][::10])
    assert res.metrics == full.metrics
    assert metrics_lines(res) == [line for line in stdout.splitlines() if line.startswith("metrics ")]
    with pytest.raises(auv_cosim.ScenarioError) as e:
        auv_cosim.run(path, output_interval=0.015)
    assert "0.015 s is not a multiple of the step 0.01 s" in str(e.value)


def test_bad_scenario_raises_scenario_error_with_the_cli_text(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((ROOT / "scenarios/plant_stern_step.toml").read_text()
                   .replace('set = "plant.delta_s_cmd"', 'set = "plant.delta_q_cmd"'))
    code, _, error = cli_run(bad, tmp_path / "cli.csv")
    assert code == 1 and error and f"{bad}:" in error and "delta_q_cmd" in error
    with pytest.raises(auv_cosim.ScenarioError) as e:
        auv_cosim.run(bad, csv=tmp_path / "py.csv")
    assert str(e.value) == error
    assert not (tmp_path / "py.csv").exists(), "no output is created for a scenario that cannot start"


@pytest.mark.parametrize("name,value,words", [
    ("plant.no_such_variable", 1.0, ["no_such_variable"]),
    ("nobody.z_start", 1.0, ["no instance 'nobody'"]),
    ("plant.z_start", "deep", ["z_start", "string"]),
    ("plant.z_start", float("nan"), ["z_start"]),
    ("plant.delta_s_max", -1.0, ["delta_s_max", "min"]),
])
def test_bad_start_values_raise_scenario_error_naming_them(name, value, words):
    scenario = ROOT / "scenarios/plant_stern_step.toml"
    with pytest.raises(auv_cosim.ScenarioError) as e:
        auv_cosim.run(scenario, start_values={name: value})
    text = str(e.value)
    assert text.startswith(f"{scenario}: start value")
    for w in words:
        assert w in text, text


def test_failed_run_raises_simulation_error_with_the_cli_text_and_the_partial_result(tmp_path):
    scenario = tmp_path / "discard.toml"
    scenario.write_text(DISCARD)
    code, _, error = cli_run(scenario, tmp_path / "cli.csv")
    assert code == 1 and error
    for part in ["instance 'plant'", "fmi2DoStep", "Discard", "pitch reached", "at t = "]:
        assert part in error, error
    with pytest.raises(auv_cosim.SimulationError) as e:
        auv_cosim.run(scenario, csv=tmp_path / "py.csv")
    assert str(e.value) == error
    partial = e.value.result
    assert isinstance(partial, auv_cosim.Result) and 1 < len(partial) < 2001
    assert_bitwise_equal(partial, tmp_path / "cli.csv")
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()


def test_fmi3_builds_and_fmi3_archives_run_to_the_fmi2_numbers(tmp_path):
    """`fmi = 3` on every instance, and an FMI 3.0 `.fmu` path, through the Python package."""
    source = (ROOT / "scenarios/dive_pid.toml").read_text()
    fmi3 = source.replace('fmu = "AuvPlant"\n', 'fmu = "AuvPlant"\nfmi = 3\n')
    fmi3 = fmi3.replace('fmu = "PidAutopilot"\n', 'fmu = "PidAutopilot"\nfmi = 3\n')
    assert fmi3.count("\nfmi = 3\n") == 2
    by_key = tmp_path / "dive_pid_fmi3.toml"
    by_key.write_text(fmi3)
    path = ROOT / "target" / "fmu" / "fmi3" / "AuvPlant.fmu"
    by_path = tmp_path / "dive_pid_fmi3_path.toml"
    by_path.write_text(source.replace('fmu = "AuvPlant"\n', f'fmu = "{path}"\n'))
    two = auv_cosim.run(ROOT / "scenarios/dive_pid.toml", stop_time=20.0)
    for scenario in (by_key, by_path):
        three = auv_cosim.run(scenario, stop_time=20.0)
        assert three.columns == two.columns
        for c in two.columns:
            assert np.array_equal(three[c], two[c], equal_nan=True), (scenario.name, c)


def test_result_columns_getitem_and_to_pandas():
    res = auv_cosim.run(ROOT / "scenarios/plant_stern_step.toml", stop_time=10.0)
    assert res.columns[0] == "time" and "plant.z" in res and "stern_plane_lag" in res
    np.testing.assert_array_equal(res["stern_plane_lag"], res["plant.delta_s_cmd"] - res["plant.delta_s"])
    with pytest.raises(KeyError, match="plant.nope"):
        res["plant.nope"]
    df = res.to_pandas()
    assert list(df.columns) == res.columns and len(df) == len(res) == 1001
    np.testing.assert_array_equal(df["plant.theta"].to_numpy(), res["plant.theta"])


def test_realtime_paces_the_run_and_stats_count_every_step():
    scenario = ROOT / "scenarios/plant_stern_step.toml"
    start = time.perf_counter()
    paced = auv_cosim.run(scenario, stop_time=2.0, realtime=10.0)
    wall = time.perf_counter() - start
    # 2 s simulated at 10x: at least 0.2 s of wall time; the rows are those of an unpaced run.
    assert wall >= 0.2, wall
    plain = auv_cosim.run(scenario, stop_time=2.0)
    for name in plain.columns:
        assert np.array_equal(paced[name].view(np.uint64), plain[name].view(np.uint64)), name
    stats = paced.stats
    assert 1.0 <= stats["real_time_factor"] <= 10.5, stats
    (plant,) = stats["instances"]
    assert plant["instance"] == "plant" and plant["model_identifier"] == "AuvPlant"
    assert plant["do_step_calls"] == stats["fmu_steps"] == 200
    assert 0 < plant["do_step_max_s"] <= plant["do_step_total_s"] <= stats["wall_s"], stats
    for bad in [0.0, -1.0, float("nan"), float("inf")]:
        with pytest.raises(ValueError, match="realtime"):
            auv_cosim.run(scenario, stop_time=1.0, realtime=bad)


def test_rrd_needs_the_rerun_feature(tmp_path):
    rrd = tmp_path / "x.rrd"
    if auv_cosim.HAS_RERUN:
        auv_cosim.run(ROOT / "scenarios/plant_stern_step.toml", stop_time=1.0, rrd=rrd)
        assert subprocess.run(["rerun", "rrd", "verify", str(rrd)], capture_output=True).returncode == 0
        return
    with pytest.raises(RuntimeError, match=r"--features rerun.*auv-cosim run SCENARIO --rrd"):
        auv_cosim.run(ROOT / "scenarios/plant_stern_step.toml", rrd=rrd)
    assert not rrd.exists()


def test_the_gil_is_released_while_the_master_runs(gate):
    # The run waits at its first step (the gate fixture) until this thread, running Python,
    # opens the gate. With the GIL held by the run this thread could not take a step: the gate
    # would time out and the run fail.
    g = gate(1.0, 0.1)
    outcome = {}

    def simulate():
        try:
            outcome["result"] = auv_cosim.run(g.scenario)
        except Exception as e:
            outcome["error"] = e

    worker = threading.Thread(target=simulate)
    worker.start()
    try:
        assert g.wait(), "the run never reached the gate"
        g.open()
    finally:
        worker.join()
    assert "error" not in outcome, outcome["error"]
    assert outcome["result"]["gate.steps"][-1] == 10


MONTE_CARLO = ROOT / "scenarios/montecarlo_dive_mfc.toml"


def read_sweep_csv(path):
    """`auv-cosim sweep --out` as the DataFrame auv_cosim.sweep returns (exact values)."""
    import pandas

    lines = pathlib.Path(path).read_text().splitlines()
    header, rows = lines[0].split(","), [line.split(",") for line in lines[1:]]
    data = {header[0]: np.array([int(r[0]) for r in rows], dtype=np.int64)}
    for k, name in enumerate(header[1:-2], start=1):
        data[name] = np.array([float(r[k]) for r in rows])
    data[header[-2]] = pandas.Series([r[-2] for r in rows], dtype=object)
    data[header[-1]] = np.array([float(r[-1]) for r in rows])
    return pandas.DataFrame(data, columns=header)


def assert_same_table(mine, theirs):
    assert list(mine.columns) == list(theirs.columns)
    assert list(mine.dtypes) == list(theirs.dtypes)
    assert mine["sample"].tolist() == theirs["sample"].tolist() == list(range(len(theirs)))
    assert mine["status"].tolist() == theirs["status"].tolist()
    for name in mine.columns[1:]:
        if name != "status":
            a, b = mine[name].to_numpy(), theirs[name].to_numpy()
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name


def shortened(scenario, stop_time, tmp_path):
    """A copy of a shipped campaign that stops at `stop_time` [s] (its dive starts at 5 s)."""
    text = scenario.read_text()
    line = next(l for l in text.splitlines() if l.startswith("stop_time = "))
    copy = tmp_path / scenario.name
    copy.write_text(text.replace(line, f"stop_time = {stop_time}", 1))
    return copy


# The shipped campaigns (the sea's shortened from 200 to 60 s), and how many samples of each.
CAMPAIGNS = {"montecarlo_dive_mfc": (None, 40), "montecarlo_sea": (60.0, 16)}


@pytest.mark.parametrize("name", CAMPAIGNS)
def test_sweep_gives_the_same_table_on_1_and_2_threads_the_cli_and_dask(name, tmp_path):
    from dask.distributed import Client, LocalCluster

    stop_time, samples = CAMPAIGNS[name]
    scenario = ROOT / "scenarios" / f"{name}.toml"
    if stop_time is not None:
        scenario = shortened(scenario, stop_time, tmp_path)
    out = tmp_path / "cli.csv"
    cli = subprocess.run([auv_cosim_cli(), "sweep", str(scenario), "--samples", str(samples),
                          "--threads", "2", "--out", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    theirs = read_sweep_csv(out)
    assert len(theirs) == samples and (theirs["status"] == "ok").sum() >= 3 * samples // 4
    one = auv_cosim.sweep(scenario, samples=samples, threads=1)
    assert_same_table(one, theirs)
    assert_same_table(auv_cosim.sweep(scenario, samples=samples, threads=2), theirs)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        distributed = auv_cosim.sweep(scenario, samples=samples, client=client)
        workers = {w["name"] for w in client.scheduler_info()["workers"].values()}
    assert len(workers) == 2
    assert_same_table(distributed, theirs)


def test_a_worker_of_another_version_refuses_the_batch_naming_both_versions():
    from dask.distributed import Client, LocalCluster

    def other_version():
        import auv_cosim
        auv_cosim.__version__ = "0.0.0-other"

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.run(other_version)
        with pytest.raises(RuntimeError) as e:
            auv_cosim.sweep(MONTE_CARLO, samples=2, client=client)
    assert "0.0.0-other" in str(e.value) and auv_cosim.__version__ in str(e.value)
    assert len(e.value.table) == 0


def test_sweep_seed_and_errors(tmp_path):
    a = auv_cosim.sweep(MONTE_CARLO, samples=3, seed=7)
    b = auv_cosim.sweep(MONTE_CARLO, samples=3, seed=8)
    assert not np.array_equal(a["plant.current_speed"], b["plant.current_speed"])
    assert_same_table(a, auv_cosim.sweep(MONTE_CARLO, samples=3, seed=7, threads=1))
    plain = ROOT / "scenarios/plant_stern_step.toml"
    cli = subprocess.run([auv_cosim_cli(), "sweep", str(plain), "--out", str(tmp_path / "x.csv")],
                         cwd=ROOT, capture_output=True, text=True)
    error = [line[len("error: "):] for line in cli.stderr.splitlines() if line.startswith("error: ")]
    assert cli.returncode == 1 and error and "[sweep]" in error[-1]
    with pytest.raises(auv_cosim.ScenarioError) as e:
        auv_cosim.sweep(plain)
    assert str(e.value) == error[-1]
    with pytest.raises(ValueError, match="threads"):
        auv_cosim.sweep(MONTE_CARLO, samples=1, threads=0)


# A child that runs dive_mfc and depth_lqg_disturbance (ModelFollowingAutopilot, LqgAutopilot,
# HeadingAutopilot: the FMUs with a design library) once to warm up, then three more times, and
# prints its thread count after each round.
REPEATED_RUNS = """
import os, sys
import auv_cosim

for k in range(4):
    for name in ("dive_mfc", "depth_lqg_disturbance"):
        auv_cosim.run(os.path.join(sys.argv[1], "scenarios", name + ".toml"), stop_time=1.0)
    print(len(os.listdir("/proc/self/task")), flush=True)
"""


def test_repeated_runs_leave_no_threads_behind():
    """Each run loads its FMUs afresh (a new temporary copy, so a new copy of every library in
    them). A library that starts a thread pool of its own (faer's rayon pool, once) left its
    threads parked in the process after the FMU was freed: two per FMU per run, thousands over
    a campaign of run() calls."""
    import sys

    out = subprocess.run([sys.executable, "-c", REPEATED_RUNS, str(ROOT)], cwd=ROOT,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    counts = [int(x) for x in out.stdout.split()]
    assert len(counts) == 4, out.stdout
    assert counts[1:] == [counts[0]] * 3, f"threads after each round of runs: {counts}"
