"""A campaign on 1 and 2 local threads and on a Dask LocalCluster of 2 workers (one thread each),
from Python: 1 000 dives of scenarios/montecarlo_dive_mfc.toml by default.

    python tests/bench/sweep_dask.py [--samples N] [--repeats R] [--small K] [--scenario FILE]

Two rounds, each round-robin R times in this process. First 1 thread against 2 threads with
no cluster running: an idle cluster's scheduler and workers wake up now and then, which takes
CPU from a run that uses both cores, not from one that uses one (on the 2-core AMD EPYC VM the
speed-up was 1.86x beside an idle cluster, 1.96x without). Then, with the cluster started (its
start is not timed, as a user's cluster is up before a campaign), 2 local threads against Dask,
both beside the same idle cluster. Prints the CPU and the load, each run's median wall time,
the local speed-up 1 -> 2 threads and Dask's wall over the local 2-thread run of the second
round, and over that of the first (ratios of the medians), and checks that every table is
the same, bit for bit. Dask's figure includes what a campaign costs there beyond the dives: shipping the campaign, one task per batch, the tables' return.
Then K campaigns of 2 samples each way (two one-sample tasks on Dask, one per worker): the
difference of the medians, Dask minus local on 2 threads, is what a campaign costs on Dask
beyond the dives (asking the workers for archives, two tasks and their tables) with the FMU
loading of a batch, which the local run has too.
"""

import argparse
import statistics
import time
from pathlib import Path

import numpy as np
from dask.distributed import Client, LocalCluster

import auv_cosim
from compare import machine  # this directory's dive benchmark: CPU, cores, load

ROOT = Path(__file__).resolve().parents[2]


def timed(run):
    """The wall time [s] of `run()` and its table."""
    start = time.perf_counter()
    table = run()
    return time.perf_counter() - start, table


def same(a, b):
    """Tables equal to the last bit (NaN where the other has NaN)."""
    if list(a.columns) != list(b.columns) or len(a) != len(b):
        return False
    for c in a.columns:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        if x.dtype.kind == "f":
            if not np.array_equal(x.view(np.uint64), y.view(np.uint64)):
                return False
        elif not (x == y).all():
            return False
    return True


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(ROOT / "scenarios" / "montecarlo_dive_mfc.toml"))
    p.add_argument("--samples", type=int, default=1000)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--small", type=int, default=10)
    a = p.parse_args()
    print(f"machine: {machine()}")

    def local(threads):
        return lambda: auv_cosim.sweep(a.scenario, samples=a.samples, threads=threads)

    walls = {}
    tables = []

    def round_robin(kinds):
        for kind in kinds:
            walls[kind] = []
        for _ in range(a.repeats):
            for kind, run in kinds.items():
                wall, table = timed(run)
                walls[kind].append(wall)
                tables.append(table)

    round_robin({"local, 1 thread": local(1), "local, 2 threads": local(2)})
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    client = Client(cluster)
    try:
        # Once untimed: the workers import auv_cosim and receive the archives they lack.
        auv_cosim.sweep(a.scenario, samples=2, client=client)
        round_robin({
            "local, 2 threads, beside the idle cluster": local(2),
            "Dask LocalCluster, 2 workers x 1 thread":
                lambda: auv_cosim.sweep(a.scenario, samples=a.samples, client=client),
        })
        small = {"local": [], "dask": []}
        for _ in range(a.small):
            small["local"].append(timed(
                lambda: auv_cosim.sweep(a.scenario, samples=2, threads=2))[0])
            small["dask"].append(timed(
                lambda: auv_cosim.sweep(a.scenario, samples=2, client=client))[0])
    finally:
        client.close()
        cluster.close()
    assert all(same(tables[0], t) for t in tables[1:]), "the tables differ"
    if small["local"]:
        local, dask = (statistics.median(v) for v in small.values())
        print(f"2 samples, median of {a.small}: local 2 threads {local * 1e3:.1f} ms, "
              f"Dask {dask * 1e3:.1f} ms: {(dask - local) * 1e3:.1f} ms more per campaign "
              f"of two one-sample tasks")
    if not tables:
        return
    print(f"{a.samples} samples of {Path(a.scenario).name}, median wall of {a.repeats} runs "
          f"each (round-robin):")
    med = {k: statistics.median(v) for k, v in walls.items()}
    for kind, runs in walls.items():
        spread = ", ".join(f"{w:.2f}" for w in runs)
        print(f"  {kind}: {med[kind]:.2f} s ({spread})")
    one, two, two_beside, dask = med.values()
    print(f"speed-up 1 -> 2 local threads: {one / two:.2f}x; "
          f"Dask / local 2 threads beside the idle cluster: {dask / two_beside:.3f} "
          f"(/ local 2 threads alone: {dask / two:.3f})")
    print(f"load average at the end: {Path('/proc/loadavg').read_text().split()[:3]}")


if __name__ == "__main__":
    main()
