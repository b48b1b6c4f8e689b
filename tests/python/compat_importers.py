"""Re-run every reference of a compatibility package (`auv-cosim compat DIR`) in other
importers and write the page docs/compatibility.md from what they did.

Each folder's `<Model>.fmu` runs its `<Model>_ref.opt` experiment with the steps of
`<Model>_in.csv` in fmpy (simulate_fmu), libcosim (libcosimpy) and Ecos (ecospy, co-simulation),
each compared with `<Model>_ref.csv` at every row it gives (libcosim's observer has values once
it has stepped, so its rows start at t0 + h): |x - ref| <= 1e-6 max(|ref|, 1e-3 peak), the
peak being the column's largest |ref| (so values near zero are compared on the signal's scale).
A drift names the model, the importer, the column and the time.

    python tests/python/compat_importers.py DIR [--write docs/compatibility.md]
"""
import argparse
import csv
import importlib.metadata
import pathlib
import sys

import numpy as np

REL_TOL = 1e-6

PAGE_HEAD = """# Compatibility

Every FMU the project ships comes with compatibility information in the form the FMI project
asks of each exporter: `auv-cosim compat DIR` writes one folder per FMU with `<Model>.fmu`, its
reference result `<Model>_ref.csv` over the default experiment (at most 10 key variables, names
as in modelDescription.xml), the input steps that drive it `<Model>_in.csv`, the options
`<Model>_ref.opt` and a `ReadMe.txt` (what the model is, which FMI features it exercises, which
importers reproduced the reference). Every archive `auv-cosim package` writes carries the same
result under `extra/org.fmi-standard.fmi-ls-ref/` (`<Model>_out.csv`, `<Model>_in.csv` and the
manifest `fmi-ls-manifest.xml` of the layered standard FMI-LS-REF).

The table below is written by `tests/python/compat_importers.py` from a run of every reference
in each importer (fmpy's `simulate_fmu` with the `_in.csv` and `_ref.opt`; libcosim and Ecos
stepped at `StepSize`, the inputs set after the row at their time), compared row by row with
`_ref.csv`: |x - ref| <= 1e-6 max(|ref|, 1e-3 peak of the column). libcosim's observer has
values once it has stepped, so its rows are compared from t0 + StepSize on.
`tests/python/test_compatibility.py` runs it in CI and fails when this page differs from what
the run writes (`AUV_BLESS=1` rewrites it). The FMI 3.0 archives (`target/fmu/fmi3`) carry the
same reference as their 2.0 builds; their folders are not in the package yet.

| FMU | importer | version | result |
|---|---|---|---|
"""


def read_table(path):
    """A compatibility CSV: the (unquoted) names and the rows as floats."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def read_opt(path):
    opt = {}
    for line in pathlib.Path(path).read_text().splitlines():
        key, value = line.split(",")
        opt[key.strip()] = float(value)
    return opt


class Case:
    """One folder of the package."""

    def __init__(self, folder):
        self.folder = pathlib.Path(folder)
        self.name = self.folder.name
        self.model = next(self.folder.glob("*.fmu")).stem
        self.fmu = self.folder / f"{self.model}.fmu"
        self.opt = read_opt(self.folder / f"{self.model}_ref.opt")
        self.names, self.ref = read_table(self.folder / f"{self.model}_ref.csv")
        inputs = self.folder / f"{self.model}_in.csv"
        self.input_names, self.inputs = read_table(inputs) if inputs.is_file() else ([], None)
        import fmpy
        self.md = fmpy.read_model_description(str(self.fmu))
        self.variables = {v.name: v for v in self.md.modelVariables}

    def steps(self):
        """The input changes: (time, name, value) where a value differs from the row before."""
        out = []
        if self.inputs is None:
            return out
        for prev, row in zip(self.inputs[:-1], self.inputs[1:]):
            for j, name in enumerate(self.input_names[1:], 1):
                if row[j] != prev[j]:
                    out.append((row[0], name, row[j]))
        return out

    def compare(self, importer, times, columns):
        """Failures of `columns` (name -> values at `times`) against the reference."""
        problems = []
        skip = len(self.ref) - len(times)  # rows an importer cannot observe, from the start
        if skip < 0 or not np.allclose(times, self.ref[skip:, 0], rtol=0, atol=1e-9):
            return [f"{self.name}: {importer}: {len(times)} rows at other times than the "
                    f"reference's {len(self.ref)}"]
        for j, name in enumerate(self.names[1:], 1):
            ref = self.ref[skip:, j]
            got = np.asarray(columns[name], dtype=np.float64)
            peak = np.max(np.abs(ref))
            bad = np.abs(got - ref) > REL_TOL * np.maximum(np.abs(ref), 1e-3 * peak)
            if bad.any():
                i = int(np.argmax(bad))
                problems.append(f"{self.name}: {importer}: column {name} drifts at t = "
                                f"{times[i]:g} s: {float(got[i])!r} against the reference "
                                f"{float(ref[i])!r}")
        return problems


def run_fmpy(case):
    import fmpy
    inputs = None
    if case.inputs is not None:
        kinds = {"Real": np.float64, "Integer": np.int32, "Enumeration": np.int32,
                 "Boolean": np.bool_}
        dtype = [("time", np.float64)] + [
            (n, kinds[case.variables[n].type]) for n in case.input_names[1:]]
        inputs = np.array([tuple(r) for r in case.inputs], dtype=dtype)
    o = case.opt
    result = fmpy.simulate_fmu(str(case.fmu), start_time=o["StartTime"], stop_time=o["StopTime"],
                               output_interval=o["StepSize"], relative_tolerance=o["RelTol"],
                               input=inputs, output=case.names[1:])
    return result["time"], {n: result[n] for n in case.names[1:]}


def stepped(case, start, advance, set_input, read, first=0):
    """Drive an importer step by step: the inputs change after the row at their time, as in
    the reference; `advance()` makes one step, `read()` gives the key variables now (the rows
    from step `first` on)."""
    o = case.opt
    h = o["StepSize"]
    n = int(round((o["StopTime"] - o["StartTime"]) / h))
    steps = case.steps()
    times, rows = [], []
    start()
    for k in range(n + 1):
        t = o["StartTime"] + k * h
        if k >= first:
            times.append(t)
            rows.append(read())
        for (ts, name, value) in steps:
            if abs(ts - t) <= 1e-9 * h:
                set_input(name, value)
        if k < n:
            advance()
    rows = np.array(rows)
    return np.array(times), {name: rows[:, j] for j, name in enumerate(case.names[1:])}


def run_libcosim(case):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    h_ns = int(round(case.opt["StepSize"] * 1e9))
    ex = CosimExecution.from_step_size(h_ns)
    slave = ex.add_local_slave(CosimLocalSlave(str(case.fmu), "m"))
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    override = CosimManipulator.create_override()
    ex.add_manipulator(override)
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(slave)}

    def read():
        out = []
        for name in case.names[1:]:
            kind = case.variables[name].type
            get = observer.last_real_values if kind == "Real" else (
                observer.last_boolean_values if kind == "Boolean" else observer.last_integer_values)
            out.append(float(get(slave, [refs[name]])[0]))
        return out

    def set_input(name, value):
        assert override.slave_real_values(slave, [refs[name]], [value]), name

    # libcosim initializes the FMUs in its first step, and its last-value observer holds the
    # values after that step: its rows start at t0 + h.
    return stepped(case, lambda: None, lambda: ex.step(1), set_input, read, first=1)


def run_ecos(case):
    from ecospy import EcosSimulation, EcosSimulationStructure

    structure = EcosSimulationStructure()
    structure.add_model("m", str(case.fmu))
    sim = EcosSimulation(step_size=case.opt["StepSize"], structure=structure)

    def read():
        out = []
        for name in case.names[1:]:
            kind = case.variables[name].type
            get = sim.get_real if kind == "Real" else (
                sim.get_bool if kind == "Boolean" else sim.get_integer)
            out.append(float(get(f"m::{name}")))
        return out

    result = stepped(case, lambda: sim.init(case.opt["StartTime"]), lambda: sim.step(),
                     lambda name, value: sim.set_real(f"m::{name}", value), read)
    sim.terminate()
    return result


IMPORTERS = [("fmpy", "fmpy", run_fmpy), ("libcosim", "libcosimpy", run_libcosim),
             ("Ecos", "ecospy", run_ecos)]


def run_all(package):
    """Every folder in every importer: (folder, importer, version, problems) rows."""
    results = []
    for folder in sorted(p for p in pathlib.Path(package).iterdir() if p.is_dir()):
        case = Case(folder)
        for importer, dist, run in IMPORTERS:
            version = importlib.metadata.version(dist)
            try:
                times, columns = run(case)
                problems = case.compare(importer, times, columns)
            except Exception as e:  # the importer refused or crashed: that is its result
                problems = [f"{case.name}: {importer}: {type(e).__name__}: {e}"]
            results.append((case.name, importer, version, problems))
    return results


def page(results):
    """docs/compatibility.md for these results."""
    lines = [PAGE_HEAD.rstrip("\n")]
    for name, importer, version, problems in results:
        outcome = "reproduced" if not problems else "differs: " + problems[0].replace("|", "/")
        lines.append(f"| `{name}` | {importer} | {version} | {outcome} |")
    return "\n".join(lines) + "\n"


def reproduced_in_page(text, name):
    """The (importer, version) pairs the page lists as reproducing folder `name`."""
    out = []
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[0] == f"`{name}`" and cells[3] == "reproduced":
            out.append((cells[1], cells[2]))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("package")
    p.add_argument("--write", help="write the page here")
    args = p.parse_args()
    results = run_all(args.package)
    text = page(results)
    if args.write:
        pathlib.Path(args.write).write_text(text)
    else:
        sys.stdout.write(text)
    problems = [q for *_, ps in results for q in ps]
    for q in problems:
        print(q, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
