"""A campaign on a Dask cluster survives losing a worker: one worker process of a LocalCluster
is killed (SIGKILL) while it holds batches of the campaign; Dask runs its batches again
elsewhere, and since sample i draws from (seed, i) alone the table is the local run's, every
sample exactly once. The kill is made from the progress callback once the first batch is in,
so it lands before the campaign ends, and the test checks that it did: the process is gone, the
scheduler lost that worker, and samples finished after it."""
import os
import signal
import time

import numpy as np

import auv_cosim
from conftest import ROOT

MONTE_CARLO = ROOT / "scenarios" / "montecarlo_dive_mfc.toml"
SAMPLES = 64
DEADLINE = 300.0  # s for the killed process to be gone, on a loaded machine


def gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return False


def test_a_worker_killed_mid_campaign_loses_and_duplicates_no_sample():
    from dask.distributed import Client, LocalCluster

    local = auv_cosim.sweep(MONTE_CARLO, samples=SAMPLES, threads=2)
    kill = {}
    seen = []

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        def progress(done, total):
            seen.append(done)
            if done == 0 or kill:
                return
            # A worker that holds batches of this campaign (running or queued on it).
            busy = [w for w, keys in client.processing().items() if keys]
            assert busy, "no worker holds a batch after the first one finished"
            pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
            os.kill(pid, signal.SIGKILL)
            kill.update(worker=busy[0], pid=pid, done=done, total=total)

        distributed = auv_cosim.sweep(MONTE_CARLO, samples=SAMPLES, client=client,
                                      progress=progress)
        deadline = time.monotonic() + DEADLINE
        while not gone(kill["pid"]):
            assert time.monotonic() < deadline, f"worker process {kill['pid']} still runs"
            time.sleep(0.05)
        workers_after = set(client.scheduler_info()["workers"])

    assert kill, "the campaign ended before any batch came in"
    assert kill["done"] < kill["total"] == SAMPLES, kill
    assert kill["worker"] not in workers_after, "the scheduler still lists the killed worker"
    assert seen[-1] == SAMPLES and max(seen) > kill["done"], (seen, kill)
    assert distributed["sample"].tolist() == list(range(SAMPLES))
    assert list(distributed.columns) == list(local.columns)
    assert distributed["status"].tolist() == local["status"].tolist()
    for name in local.columns:
        if name not in ("sample", "status"):
            a, b = distributed[name].to_numpy(), local[name].to_numpy()
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
