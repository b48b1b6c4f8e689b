#!/usr/bin/env python3
"""Side-by-side timing of the 200 s dives: our CLI, a lean fmpy loop over the same FMUs, and
(given a checkout) PythonVehicleSimulator's REMUS 100 depth-and-heading loop.

Run by hand, not in CI (it takes a few minutes and its numbers depend on the machine's load),
with a Python that has fmpy and numpy (the one on PATH, or name it):

    python3 tests/bench/compare.py [--runs 7] [--pvs CHECKOUT]
    "$AUV_VENV"/bin/python tests/bench/compare.py      # the venv tests/run.sh sets up

Nothing here names a place on a machine: the checkout comes from `--pvs`, else the
environment variable `AUV_PVS` (without either the PythonVehicleSimulator row is left out),
the Python is the one that runs the script, the binary is built here (cargo from PATH) or
given with `--bin`, and the FMUs are those `auv-cosim package` writes into the workspace's
`target/fmu`.

`--pvs-only` (with `--pvs CHECKOUT`) times case (d) alone, `--runs` times, without building
anything.

It builds the release CLI (`cargo build --release -p auv-harness`) and packages the FMUs
(`auv-cosim package`, always release) unless `--no-build`, then for `dive_pid` and `dive_mfc`:

(a) `auv-cosim run SCENARIO --no-rrd` (no output files),
(b) the same with `--rrd` and `--csv`, into new files: the previous run's two files are
    removed before each run, outside the timing. Truncating a file written a moment before
    waits for its write-back to the disk, a cost of running back to back and not of recording
    (`perf stat -r 9` of case (b) on the AMD EPYC VM: 90 ms over the last run's files, 78 ms
    into new ones),
(c) a lean fmpy loop (FMU2Slave; getReal/setReal/doStep at every 0.01 s base step; the
    scenario's parameters, decimation, connections and events; the initialization exchange
    repeated until the connected outputs settle, as our master does). Its final depth must equal
    ours (from (b)'s CSV) to 1e-9, else the script fails: the two loops do the same work.
(d) with `--pvs CHECKOUT` (a PythonVehicleSimulator checkout, made with `git clone
    https://github.com/cybergalactic/PythonVehicleSimulator CHECKOUT`, in its
    `CHECKOUT/src/python_vehicle_simulator/{lib,vehicles}` layout): its REMUS 100 loop as its
    `main.py` runs vehicle 9, `simulate(N, sampleTime, remus100('depthHeadingAutopilot', 30, 50,
    1525, 0.5, 170))` with main.py's `sampleTime = 0.02` and `N = 10000` (200 s simulated):
    depth 30 m, heading 50 deg, 1525 rpm, current 0.5 m/s at 170 deg. The wall is `simulate()`
    alone, including its own per-step `np.vstack` of the logged row (quadratic in N; about a
    third of its CPU time on this machine). `remus100.py` and `lib/mainLoop.py` are imported
    without running the package `__init__.py` files, which pull in all ten vehicles and
    matplotlib (plotting) that the loop does not use: no PVS file is changed, and numpy is all
    it needs. Each run must end within 1 m of the 30 m depth and 1 deg of the 50 deg heading (it
    reaches 29.73 m and 49.999 deg), else the script fails: a wrong checkout or constructor
    fails loudly instead of timing nothing. Written against remus100.py 7e1db8e,
    lib/mainLoop.py a3ad77b, lib/control.py 0ae4935, lib/guidance.py daae534 and lib/gnc.py
    445c588 of cybergalactic/PythonVehicleSimulator (a checkout rebuilt file by file, so no
    single commit; its PROVENANCE.md lists them).

Every case runs `--runs` times (at least 7), round-robin, all from this one process (the CLI
runs as its child processes), so a burst of load hits all cases alike; the table shows the
median of each figure and its spread (min–max), and the ratios are those of the medians. The
CPU model, the core count and the load average before and after are printed with the table:
on a shared machine the ratios mean more than the walls. Two walls for our CLI: "run" is the
wall the CLI prints for the run itself (initialization, stepping, recording, terminate; what
the fmpy loop's "run" also times), and "process" is the whole command (start-up, loading and
unpacking the FMUs, writing files), against fmpy's load + instantiate + run + free inside this
process. "process CPU" is that
process's user + system time (all its threads; for fmpy this process's over the same span),
which a shared machine's load inflates far less than the walls. The scenarios are assumed
to have no direct feedthrough between connected FMUs (both dives have none: every connected
output depends on states only), so "get every fresh output, then set every fresh input" is the
master's exchange; the depth check would catch a difference.
"""

from __future__ import annotations

import argparse
import importlib
import json
import math
import os
import pathlib
import platform
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import tomllib
import types

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
SCENARIOS = ["dive_pid", "dive_mfc"]
# The CLI's summary line: "done: simulated to t = 200 s in 0.051 s wall (...)".
SUMMARY = re.compile(r"simulated to t = \S+ s in ([0-9.]+) s wall")


# The fewest runs per case: a median of fewer says little on a shared machine.
MIN_RUNS = 7


def cpu_model() -> str:
    """The CPU's model name (`/proc/cpuinfo`, else what the platform module says)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def load_average() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def machine() -> str:
    return (f"{cpu_model()}, {os.cpu_count()} cores (`nproc`), load average {load_average()} "
            f"at start, {platform.platform()}, Python {platform.python_version()}")


def spread(values: list[float], digits: int) -> str:
    """`median (min–max)` of `values`."""
    return (f"{statistics.median(values):.{digits}f} s "
            f"({min(values):.{digits}f}–{max(values):.{digits}f})")


def build() -> pathlib.Path:
    """Build the release CLI and package the FMUs; return the binary's path."""
    out = subprocess.run(
        ["cargo", "build", "--release", "-p", "auv-harness", "--bin", "auv-cosim",
         "--message-format=json"],
        cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"cargo build --release -p auv-harness failed:\n{out.stderr[-4000:]}")
    exe = None
    for line in out.stdout.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable"):
            exe = pathlib.Path(msg["executable"])
    if exe is None:
        sys.exit("cargo build printed no auv-cosim executable")
    pkg = subprocess.run([exe, "package"], cwd=ROOT, capture_output=True, text=True)
    if pkg.returncode != 0:
        sys.exit(f"auv-cosim package failed:\n{pkg.stderr[-4000:]}")
    return exe


def children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def cli_run(exe: pathlib.Path, scenario: pathlib.Path, outputs: list[str],
            files: tuple[pathlib.Path, ...] = ()) -> tuple[float, float, float]:
    """One `auv-cosim run` writing `files` anew; (run wall printed by the CLI, process wall,
    process CPU time)."""
    for f in files:
        f.unlink(missing_ok=True)
    cpu = children_cpu()
    t = time.perf_counter()
    out = subprocess.run([exe, "run", scenario, *outputs], cwd=ROOT, capture_output=True, text=True)
    process = time.perf_counter() - t
    cpu = children_cpu() - cpu
    if out.returncode != 0:
        sys.exit(f"auv-cosim run {scenario} failed:\n{out.stderr[-4000:]}")
    m = SUMMARY.search(out.stderr)
    if not m:
        sys.exit(f"no summary line in the output of auv-cosim run {scenario}:\n{out.stderr}")
    return float(m.group(1)), process, cpu


def csv_final(path: pathlib.Path, column: str) -> float:
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        last = None
        for line in f:
            last = line
    return float(last.rstrip("\n").split(",")[header.index(column)])


class FmpyLoop:
    """A plain fmpy co-simulation of one scenario file: what a user writes by hand."""

    def __init__(self, scenario: pathlib.Path):
        from fmpy import extract, read_model_description

        sc = tomllib.loads(scenario.read_text())
        self.t0 = float(sc.get("start_time", 0.0))
        self.h = float(sc["step"])
        stop = float(sc["stop_time"])
        ratio = (stop - self.t0) / self.h
        self.last = math.floor(ratio + 1e-6)
        if ratio - self.last > 1e-6:
            raise ValueError(f"{scenario}: stop_time is not on the base grid (not supported here)")
        self.tolerance = sc.get("tolerance")
        self.names = list(sc["instances"])
        self.specs = sc["instances"]
        self.md = {}
        self.unzip = {}
        for name, spec in self.specs.items():
            fmu = spec["fmu"]
            path = (scenario.parent / fmu) if fmu.endswith(".fmu") else FMU_DIR / f"{fmu}.fmu"
            self.md[name] = read_model_description(str(path))
            self.unzip[name] = extract(str(path))
        self.vars = {n: {v.name: v for v in md.modelVariables} for n, md in self.md.items()}
        # Connected outputs per source instance; connected inputs per destination instance with
        # (source instance, index into its outputs).
        self.out_vrs = {n: [] for n in self.names}
        self.in_vrs = {n: [] for n in self.names}
        self.in_src = {n: [] for n in self.names}
        for c in sc.get("connections", []):
            src, dst = (s.strip() for s in c.split("->"))
            si, sv = src.split(".", 1)
            di, dv = dst.split(".", 1)
            vr = self.vars[si][sv].valueReference
            if vr not in self.out_vrs[si]:
                self.out_vrs[si].append(vr)
            self.in_vrs[di].append(self.vars[di][dv].valueReference)
            self.in_src[di].append((si, self.out_vrs[si].index(vr)))
        self.events = []
        for e in sc.get("events", []):
            inst, var = e["set"].split(".", 1)
            n = max(0, math.ceil((e["time"] - self.t0) / self.h - 1e-9))
            self.events.append((n, inst, self.vars[inst][var], e["value"]))
        self.events.sort(key=lambda e: e[0])
        self.k = {n: int(s.get("decimation", 1)) for n, s in self.specs.items()}

    @staticmethod
    def set(slave, v, value):
        if v.type == "Real":
            slave.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            slave.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            slave.setBoolean([v.valueReference], [bool(value)])
        else:
            slave.setString([v.valueReference], [str(value)])

    def run(self, probe: str) -> tuple[float, float, float, float]:
        """One run; (run wall, load-to-free wall, its CPU time, final value of `probe`)."""
        from fmpy.fmi2 import FMU2Slave

        cpu = time.process_time()
        t_load = time.perf_counter()
        slaves = {}
        for name in self.names:
            md = self.md[name]
            s = FMU2Slave(guid=md.guid, unzipDirectory=self.unzip[name],
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
            s.instantiate()
            k = self.k[name]
            n_end = -(-self.last // k) * k
            s.setupExperiment(tolerance=self.tolerance, startTime=self.t0,
                              stopTime=max(self.t0 + n_end * self.h, self.t0 + self.last * self.h))
            for p, value in self.specs[name].get("parameters", {}).items():
                self.set(s, self.vars[name][p], value)
            slaves[name] = s
        order = [(slaves[n], self.out_vrs[n], self.in_vrs[n], self.in_src[n], self.k[n], n)
                 for n in self.names]
        outs = {n: [] for n in self.names}

        t_run = time.perf_counter()
        for s, *_ in order:
            s.enterInitializationMode()
        previous = None
        for _ in range(100):
            for s, ovrs, _, _, _, n in order:
                if ovrs:
                    outs[n] = s.getReal(ovrs)
            for s, _, ivrs, src, _, n in order:
                if ivrs:
                    s.setReal(ivrs, [outs[i][j] for i, j in src])
            now = [list(outs[n]) for n in self.names]
            if now == previous:
                break
            previous = now
        else:
            raise RuntimeError("the initialization exchange did not settle")
        for s, *_ in order:
            s.exitInitializationMode()
        t0, h, last, events = self.t0, self.h, self.last, self.events
        e = 0
        for n in range(last + 1):
            t = t0 + n * h
            while e < len(events) and events[e][0] == n:
                _, inst, v, value = events[e]
                self.set(slaves[inst], v, value)
                e += 1
            for s, ovrs, _, _, k, name in order:
                if ovrs and n % k == 0:
                    outs[name] = s.getReal(ovrs)
            for s, _, ivrs, src, k, _ in order:
                if ivrs and n % k == 0:
                    s.setReal(ivrs, [outs[i][j] for i, j in src])
            if n == last:
                break
            for s, _, _, _, k, _ in order:
                if n % k == 0:
                    s.doStep(currentCommunicationPoint=t, communicationStepSize=k * h)
        inst, var = probe.split(".", 1)
        final = slaves[inst].getReal([self.vars[inst][var].valueReference])[0]
        for s, *_ in order:
            s.terminate()
        run = time.perf_counter() - t_run
        for s, *_ in order:
            s.freeInstance()
        return run, time.perf_counter() - t_load, time.process_time() - cpu, final

    def cleanup(self):
        for d in self.unzip.values():
            shutil.rmtree(d, ignore_errors=True)


# PythonVehicleSimulator's main.py, vehicle 9: `sampleTime`, `N` and the remus100 constructor's
# (z_d m, psi_d deg, n_d rpm, V_c m/s, beta_c deg).
PVS_SAMPLE_TIME, PVS_N = 0.02, 10000
PVS_DEPTH, PVS_HEADING = 30.0, 50.0
PVS_REMUS = ("depthHeadingAutopilot", PVS_DEPTH, PVS_HEADING, 1525, 0.5, 170)


def pvs_modules(checkout: pathlib.Path):
    """`remus100` and `simulate` from a PVS checkout, without its package `__init__.py` files.

    Those import every vehicle and `lib/plotTimeSeries` (matplotlib); the REMUS loop needs
    none of them, so the three packages are registered bare and only the two modules (and what
    they import: lib/control, lib/guidance, lib/gnc) are loaded, unchanged.
    """
    src = checkout / "src" / "python_vehicle_simulator"
    needed = [src / "vehicles" / "remus100.py", src / "lib" / "mainLoop.py"]
    missing = [str(p) for p in needed if not p.is_file()]
    if missing:
        sys.exit(f"--pvs {checkout}: not a PythonVehicleSimulator checkout with the "
                 "src/python_vehicle_simulator/{lib,vehicles} layout "
                 f"(missing {', '.join(missing)})")
    for name, path in (("python_vehicle_simulator", src),
                       ("python_vehicle_simulator.lib", src / "lib"),
                       ("python_vehicle_simulator.vehicles", src / "vehicles")):
        package = types.ModuleType(name)
        package.__path__ = [str(path)]
        sys.modules[name] = package
    remus100 = importlib.import_module("python_vehicle_simulator.vehicles.remus100").remus100
    simulate = importlib.import_module("python_vehicle_simulator.lib.mainLoop").simulate
    return remus100, simulate


def pvs_check(checkout: pathlib.Path, data) -> None:
    """Fail unless the run logged every step and ended at the commanded depth and heading."""
    rows = len(data)
    z, psi = float(data[-1][2]), float(data[-1][5])
    error = psi - math.radians(PVS_HEADING)
    heading_error = math.degrees((error + math.pi) % (2 * math.pi) - math.pi)
    if rows != PVS_N + 1 or not abs(z - PVS_DEPTH) <= 1.0 or not abs(heading_error) <= 1.0:
        sys.exit(f"--pvs {checkout}: remus100{PVS_REMUS} ran {rows} of {PVS_N + 1} steps and ended "
                 f"at depth {z:.3f} m, heading {math.degrees(psi):.3f} deg (want within 1 m of "
                 f"{PVS_DEPTH:g} m and 1 deg of {PVS_HEADING:g} deg): not the REMUS loop this "
                 "script times")


def pvs_case(checkout: pathlib.Path):
    """PythonVehicleSimulator's REMUS 100 under its depth-and-heading autopilot: 200 s at 0.02 s."""
    remus100, simulate = pvs_modules(checkout)

    def run():
        vehicle = remus100(*PVS_REMUS)
        cpu = time.process_time()
        t = time.perf_counter()
        _, data = simulate(PVS_N, PVS_SAMPLE_TIME, vehicle)
        wall, cpu = time.perf_counter() - t, time.process_time() - cpu
        pvs_check(checkout, data)
        return wall, float("nan"), cpu

    return run, PVS_N * PVS_SAMPLE_TIME


def pvs_only(checkout: pathlib.Path, runs: int) -> None:
    """`--pvs-only`: time case (d) alone and print each run and the medians."""
    header = machine()
    run, sim = pvs_case(checkout)
    results = [run() for _ in range(runs)]
    for i, (wall, _, cpu) in enumerate(results, 1):
        print(f"run {i}: {wall:.3f} s wall, {cpu:.3f} s CPU")
    print(f"CPU: {header}; load average {load_average()} at the end.")
    print(f"PythonVehicleSimulator `remus100` depth-and-heading loop, {sim:.0f} s at "
          f"{PVS_SAMPLE_TIME} s, {runs} runs: {spread([r[0] for r in results], 3)} wall, "
          f"{spread([r[2] for r in results], 3)} CPU")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=MIN_RUNS,
                    help=f"runs per case, at least {MIN_RUNS} (median and min-max shown)")
    ap.add_argument("--pvs", type=pathlib.Path, metavar="CHECKOUT",
                    default=os.environ.get("AUV_PVS") or None,
                    help="a PythonVehicleSimulator checkout (default: $AUV_PVS; without either, "
                         "its row is left out)")
    ap.add_argument("--no-build", action="store_true",
                    help="use the existing release binary (--bin) and target/fmu")
    ap.add_argument("--bin", type=pathlib.Path, help="the auv-cosim binary (with --no-build)")
    ap.add_argument("--pvs-only", action="store_true",
                    help="time only the PythonVehicleSimulator loop (needs --pvs; builds nothing)")
    args = ap.parse_args()
    if args.runs < MIN_RUNS:
        ap.error(f"--runs {args.runs}: at least {MIN_RUNS}")
    if args.pvs_only:
        if not args.pvs:
            ap.error("--pvs-only needs --pvs CHECKOUT (or AUV_PVS)")
        pvs_only(args.pvs, args.runs)
        return
    header = machine()
    if args.no_build:
        exe = args.bin or pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release" / "auv-cosim"
    else:
        exe = build()
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="auv-compare-"))
    cases = {}  # name -> callable returning (run wall, process wall)
    finals = {}
    loops = {}
    for name in SCENARIOS:
        scenario = ROOT / "scenarios" / f"{name}.toml"
        rrd, csv = tmp / f"{name}.rrd", tmp / f"{name}.csv"
        cases[(name, "a")] = lambda s=scenario: cli_run(exe, s, ["--no-rrd"])
        cases[(name, "b")] = lambda s=scenario, r=rrd, c=csv: cli_run(
            exe, s, ["--rrd", str(r), "--csv", str(c)], (r, c))
        loops[name] = FmpyLoop(scenario)

        def fmpy(loop=loops[name], name=name):
            run, process, cpu, final = loop.run("plant.z")
            finals[name] = final
            return run, process, cpu

        cases[(name, "c")] = fmpy
    pvs_sim = None
    if args.pvs:
        pvs_run, pvs_sim = pvs_case(args.pvs)
        cases[("pvs", "d")] = pvs_run
    walls = {key: [] for key in cases}
    for _ in range(args.runs):
        for key, run in cases.items():
            walls[key].append(run())
    end_load = load_average()
    # Per case and figure (run wall, process wall, process CPU): every run's value.
    runs = {key: [[x[i] for x in w] for i in range(3)] for key, w in walls.items()}
    med = {key: [statistics.median(v) for v in figures] for key, figures in runs.items()}

    for name in SCENARIOS:
        ours = csv_final(tmp / f"{name}.csv", "plant.z")
        if abs(ours - finals[name]) > 1e-9:
            sys.exit(f"{name}: final depth {ours!r} (auv-cosim) vs {finals[name]!r} (fmpy loop): "
                     "the loops do not do the same work")
        print(f"{name}: final plant.z {ours!r} (auv-cosim) vs {finals[name]!r} (fmpy), "
              f"difference {abs(ours - finals[name]):.1e} m")
    sizes = {n: [(tmp / f"{n}.{e}").stat().st_size for e in ("rrd", "csv")] for n in SCENARIOS}
    for loop in loops.values():
        loop.cleanup()
    shutil.rmtree(tmp, ignore_errors=True)

    sim = 200.0
    print()
    print(f"CPU: {header}; load average {end_load} at the end. {args.runs} runs of every case, "
          "round-robin: medians (min–max); ratios of the medians.")
    print()
    print("| run (200 s simulated) | run wall | process wall | process CPU | ratio |")
    print("|---|---|---|---|---|")

    def cells(key, digits=4):
        return " | ".join(spread(v, digits) if not math.isnan(v[0]) else "" for v in runs[key])

    for name in SCENARIOS:
        (ra, pa, ca), (rb, pb, cb), (rc, pc, cc) = (med[(name, c)] for c in "abc")
        pvs = ""
        if pvs_sim:
            per_s = med[("pvs", "d")][0] / pvs_sim
            pvs = f"; {per_s / (ra / sim):.0f}× PythonVehicleSimulator per simulated second"
        rrd, csv = (x / 1e6 for x in sizes[name])
        print(f"| `auv-cosim run scenarios/{name}.toml --no-rrd` | {cells((name, 'a'))} | "
              f"{rc / ra:.1f}× faster than the fmpy loop (process wall: {pc / pa:.1f}×, "
              f"CPU: {cc / ca:.1f}×){pvs} |")
        print(f"| the same with `--rrd` ({rrd:.1f} MB) and `--csv` ({csv:.1f} MB) | "
              f"{cells((name, 'b'))} | {rb / ra:.2f}× the run without files (process wall: "
              f"{pb / pa:.2f}×, CPU: {cb / ca:.2f}×) |")
        print(f"| lean fmpy loop over the same FMUs | {cells((name, 'c'))} | |")
    if pvs_sim:
        print(f"| PythonVehicleSimulator `remus100` depth-and-heading loop, "
              f"{pvs_sim:.0f} s at {PVS_SAMPLE_TIME} s | {cells(('pvs', 'd'), 3)} | |")


if __name__ == "__main__":
    main()
