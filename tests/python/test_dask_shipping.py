"""A campaign on Dask workers that cannot see the client's files: `dask worker` processes run
under `unshare --mount` with a tmpfs over the directory holding the scenario and its
third-party FMU (a fixture, by path). The campaign travels with the tasks, the FMU bytes a
worker's package lacks go to it once, and the table equals the local run's.
"""
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

import auv_cosim
from test_python_api import assert_same_table

CAMPAIGN = """
name = "shipped"
stop_time = 20.0
step = 0.01
connections = ["plant.z -> lag.u"]

[instances.plant]
fmu = "AuvPlant"
record = ["@outputs"]

[instances.plant.parameters]
n_cmd = 1500.0
u_start = 1.885
delta_s_cmd = 0.0872665

[instances.lag]
fmu = "third_party/lag.fmu"
record = ["@outputs"]

[instances.lag.parameters]
tau = 2.0

[sweep]
samples = 6
seed = 5
outputs = ["final(plant.z)", "final(lag.y)"]
record = ["plant.z", "lag.y"]

[[sweep.vary]]
set = "plant.buoyancy_change"
normal = { mean = 0.0, std = 100.0, clip = [-300.0, 300.0] }
"""

DEADLINE = 120.0


def wait_for(what, ready):
    """Poll `ready()` until it is true, failing after DEADLINE seconds."""
    end = time.monotonic() + DEADLINE
    while not ready():
        if time.monotonic() > end:
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.1)


def digest(path):
    import hashlib
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


@pytest.fixture
def cluster(tmp_path, fixture_fmu):
    """(client, hidden): a scheduler and two workers, each in a mount namespace of its own
    where a tmpfs covers `hidden`, the directory of the campaign and its FMU."""
    from distributed import Client

    # Without root, a user namespace of its own lets the worker mount the tmpfs.
    unshare = ["unshare", "--mount"] + (["--map-root-user"] if os.geteuid() != 0 else [])
    if subprocess.run([*unshare, "true"], capture_output=True).returncode != 0:
        pytest.fail(f"{' '.join(unshare)} does not work here (the test needs mount namespaces)")
    hidden = tmp_path / "client"
    (hidden / "third_party").mkdir(parents=True)
    (hidden / "third_party" / "lag.fmu").write_bytes(fixture_fmu("lag").read_bytes())
    (hidden / "shipped.toml").write_text(CAMPAIGN)
    elsewhere = tmp_path / "worker"
    elsewhere.mkdir()
    dask = pathlib.Path(sys.executable).parent / "dask"
    address = tmp_path / "scheduler.json"
    procs = []
    try:
        procs.append(subprocess.Popen(
            [str(dask), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
             "--scheduler-file", str(address)], cwd=elsewhere, start_new_session=True))
        wait_for("the scheduler file", lambda: address.is_file() and address.stat().st_size > 0)
        for k in range(2):
            local = elsewhere / f"local{k}"
            local.mkdir()
            inner = (f"mount -t tmpfs tmpfs '{hidden}' && exec '{dask}' worker --nthreads 1 "
                     f"--no-dashboard --scheduler-file '{address}' --local-directory '{local}'")
            procs.append(subprocess.Popen([*unshare, "sh", "-c", inner],
                                          cwd=elsewhere, start_new_session=True))
        with Client(scheduler_file=str(address), timeout=DEADLINE) as client:
            client.wait_for_workers(2, timeout=DEADLINE)
            yield client, hidden
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()


def test_workers_that_cannot_see_the_clients_files_give_the_local_table(cluster):
    client, hidden = cluster
    scenario = hidden / "shipped.toml"
    # The workers see an empty directory where the client has the campaign.
    seen = client.run(lambda: sorted(os.listdir(hidden)))
    assert list(seen.values()) == [[], []], seen
    assert sorted(os.listdir(hidden)) == ["shipped.toml", "third_party"]

    local = auv_cosim.sweep(scenario)
    shipped = auv_cosim.sweep(scenario, client=client)
    assert (local["status"] == "ok").all(), local
    assert_same_table(shipped, local)

    # A worker that ran batches got the bytes of the archives its package does not hold, and
    # only those: the fixture, and a project FMU only where its archive differs from the
    # package's.
    _, archives = auv_cosim._native.campaign_archives(scenario)
    package = pathlib.Path(auv_cosim.__file__).parent / "fmu"
    held = {digest(p) for p in package.glob("*.fmu")} | {digest(p) for p in package.glob("fmi3/*.fmu")}
    expected = sorted(f"{digest(p)}.fmu" for _, p in archives if digest(p) not in held)
    assert f"{digest(hidden / 'third_party' / 'lag.fmu')}.fmu" in expected

    def received(dask_worker):
        folder = os.path.join(dask_worker.local_directory, "auv-cosim-fmus")
        return sorted((f, os.stat(os.path.join(folder, f)).st_mtime_ns) for f in os.listdir(folder))
    first = client.run(received)
    kept = [[f for f, _ in files] for files in first.values()]
    assert expected in kept and all(k in ([], expected) for k in kept), (kept, expected)

    # A second campaign sends nothing more: the workers hold every archive by now.
    again = auv_cosim.sweep(scenario, samples=2, client=client)
    assert_same_table(again, local.iloc[:2].reset_index(drop=True))
    assert client.run(received) == first
