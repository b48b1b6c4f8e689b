"""Monte Carlo of the seed-000 dive on a Dask cluster, and the dispersion of its outputs.

    python dask_montecarlo.py [SCENARIO] [--samples N] [--workers K]
    python dask_montecarlo.py --scheduler tcp://HOST:8786

SCENARIO is a scenario file or the name of a shipped one (default: montecarlo_dive_mfc).
Without --scheduler it starts a LocalCluster of K worker processes (default 2, one thread
each) on this machine; with it, it connects to a running cluster (`dask scheduler` on HOST and
`dask worker tcp://HOST:8786` on each machine, or dask-jobqueue). A worker needs
`pip install auv_cosim-....whl[dask]` of the client's version and nothing else: the campaign
(the scenario's text and the FMUs the worker's package does not hold) travels with the tasks.

The table is the one `auv-cosim sweep` writes, bit for bit, whatever the cluster: sample i is
drawn from (seed, i) alone.
"""
import argparse
import os
import time

from dask.distributed import Client, LocalCluster

import auv_cosim



def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario", nargs="?", default="montecarlo_dive_mfc",
                   help="a scenario file with a [sweep] table, or a shipped scenario's name")
    p.add_argument("--samples", type=int, help="override [sweep] samples")
    p.add_argument("--seed", type=int, help="override [sweep] seed")
    p.add_argument("--scheduler", help="address of a running scheduler, e.g. tcp://HOST:8786")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    a = p.parse_args()
    scenario = a.scenario if os.path.isfile(a.scenario) else auv_cosim.scenario(a.scenario)

    if a.scheduler:
        client, cluster = Client(a.scheduler), None
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        threads = sum(client.nthreads().values())
        wall = time.perf_counter()
        table = auv_cosim.sweep(scenario, samples=a.samples, seed=a.seed, client=client)
        wall = time.perf_counter() - wall
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    status = ", ".join(f"{n} {s}" for s, n in table["status"].value_counts().items())
    print(f"{len(table)} samples of {scenario} on {threads} Dask worker threads in {wall:.1f} s "
          f"wall (status: {status})")
    # Outputs are named `stat(signal)` (docs/sweeps.md); varied columns are `instance.variable`.
    outputs = [c for c in table.columns if "(" in c]
    ok = table[table["status"] == "ok"]
    print(f"dispersion of the outputs over the {len(ok)} samples that ended ok:")
    print(ok[outputs].describe(percentiles=[0.05, 0.5, 0.95]).T.to_string(float_format="{:.4g}".format))


if __name__ == "__main__":
    main()
