"""Re-run every reference of a compatibility package (`auv-cosim compat DIR`) in other
importers and write the page docs/compatibility.md from what they did.

Each folder's `<Model>.fmu` runs its `<Model>_ref.opt` experiment with the steps of
`<Model>_in.csv` in each importer of its FMI version and interface (its ReadMe.txt names both):
fmpy (simulate_fmu; Model Exchange with CVode) for all, libcosim (libcosimpy) for FMI 2.0
co-simulation, Ecos (ecospy) for FMI 2.0 and 3.0 co-simulation. Each run is compared with
`<Model>_ref.csv` at every row it gives (libcosim's observer has values once it has stepped, so
its rows start at t0 + h): in co-simulation |x - ref| <= 1e-6 max(|ref|, 1e-3 peak), the peak
being the column's largest |ref| (so values near zero are compared on the signal's scale); in
Model Exchange, where the importer's solver integrates, |x - ref| <= 1e-5 peak. A drift names
the model, the importer, the column and the time.

    python tests/python/compat_importers.py DIR [--write docs/compatibility.md]

The run writes the page's last section (from its heading `SECTION` to the end); what comes
before that heading is the page's hand-written part, which `--write` keeps.
"""
import argparse
import csv
import importlib.metadata
import pathlib
import re
import sys

import numpy as np

REL_TOL = 1e-6
# A Model Exchange run's solver and the FMU's own integration (of the co-simulation run that
# is the reference) differ by their truncation errors: compared on the column's scale.
ME_TOL = 1e-5
# The rule each interface's runs are held to, as `auv-cosim compat` states it in ReadMe.txt.
AGREEMENT = {"CoSimulation": "relative difference at most 1e-6 at every row",
             "ModelExchange": "difference at most 1e-5 of the column's peak at every row"}

SECTION = "## Reference results in other importers"

# The head of a page that has no hand-written part yet.
PAGE_TITLE = "# Compatibility\n\n"

SECTION_HEAD = SECTION + """

Every FMU the project ships comes with compatibility information in the form the FMI project
asks of each exporter: `auv-cosim compat DIR` writes one folder per archive and interface with
`<Model>.fmu`, its reference result `<Model>_ref.csv` over the default experiment (at most 10
key variables, names as in modelDescription.xml), the input steps that drive it
`<Model>_in.csv`, the options `<Model>_ref.opt` and a `ReadMe.txt` (what the model is, which FMI
features it exercises, which importers reproduced the reference). A folder's name shows the
version and the interface: `AuvPlant` is the FMI 2.0 co-simulation archive, `AuvPlant_fmi3` the
FMI 3.0 one, `AuvPlant_me` and `AuvPlant_fmi3_me` the Model Exchange interface of the same two
archives (only the FMUs that declare `<ModelExchange>` have one). Every archive
`auv-cosim package` writes, FMI 2.0 and 3.0, carries its own result under
`extra/org.fmi-standard.fmi-ls-ref/` (`<Model>_out.csv`, `<Model>_in.csv` and the manifest
`fmi-ls-manifest.xml` of the layered standard FMI-LS-REF).

A reference is the master's run of the archive in co-simulation; a Model Exchange folder's is
the co-simulation run of the same archive, in which the FMU integrates the same equations
itself, and its `_ref.opt` asks the importer's solver for `RelTol` 1e-8 so that the solver's
error stays below the reference's own.

The table below is written by `tests/python/compat_importers.py` from a run of every reference
in each importer that imports its version and interface: fmpy's `simulate_fmu` with the
`_in.csv` and `_ref.opt` for every folder (Model Exchange with CVode at `RelTol`); libcosim
(FMI 2.0 co-simulation) and Ecos (FMI 2.0 and 3.0 co-simulation) stepped at `StepSize`, the
inputs set after the row at their time. Each run is compared row by row with `_ref.csv`: in
co-simulation |x - ref| <= 1e-6 max(|ref|, 1e-3 peak of the column); in Model Exchange
|x - ref| <= 1e-5 peak of the column. libcosim's observer has values once it has stepped, so
its rows are compared from t0 + StepSize on. `tests/python/test_compatibility.py` runs it in
CI and fails when this section differs from what the run writes (`AUV_BLESS=1` rewrites it).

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


KINDS = {"co-simulation": "CoSimulation", "Model Exchange": "ModelExchange"}


def kind_of(readme):
    """(FMI version, interface) a folder's ReadMe.txt names in its first line,
    `<Model> (FMI 3.0 Model Exchange)`: ("3.0", "ModelExchange")."""
    m = re.match(r"\S+ \(FMI (\d\.\d) (co-simulation|Model Exchange)\)", readme)
    assert m, f"the first line of ReadMe.txt names no FMI version and interface: {readme[:80]!r}"
    return m.group(1), KINDS[m.group(2)]


class Case:
    """One folder of the package."""

    def __init__(self, folder):
        self.folder = pathlib.Path(folder)
        self.name = self.folder.name
        self.model = next(self.folder.glob("*.fmu")).stem
        self.fmu = self.folder / f"{self.model}.fmu"
        self.fmi_version, self.interface = kind_of((self.folder / "ReadMe.txt").read_text())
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
            if self.interface == "ModelExchange":
                bad = np.abs(got - ref) > ME_TOL * peak
            else:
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
        kinds = {"Real": np.float64, "Float64": np.float64, "Float32": np.float32,
                 "Integer": np.int32, "Int32": np.int32, "Enumeration": np.int32,
                 "Boolean": np.bool_}
        dtype = [("time", np.float64)] + [
            (n, kinds[case.variables[n].type]) for n in case.input_names[1:]]
        inputs = np.array([tuple(r) for r in case.inputs], dtype=dtype)
    o = case.opt
    result = fmpy.simulate_fmu(str(case.fmu), fmi_type=case.interface, solver="CVode",
                               start_time=o["StartTime"], stop_time=o["StopTime"],
                               output_interval=o["StepSize"], relative_tolerance=o["RelTol"],
                               record_events=False, input=inputs, output=case.names[1:])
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
            get = sim.get_real if kind in REAL else (
                sim.get_bool if kind == "Boolean" else sim.get_integer)
            out.append(float(get(f"m::{name}")))
        return out

    result = stepped(case, lambda: sim.init(case.opt["StartTime"]), lambda: sim.step(),
                     lambda name, value: sim.set_real(f"m::{name}", value), read)
    sim.terminate()
    return result


# fmpy's type names of the floating-point variables (FMI 2.0, FMI 3.0).
REAL = {"Real", "Float64", "Float32"}


def co_simulation(case):
    return case.interface == "CoSimulation"


# (importer, its distribution, how it runs a case, which cases it runs): fmpy runs every
# interface and version; libcosim imports FMI 2.0 co-simulation only (it has no FMI 3.0),
# Ecos co-simulation of either version.
IMPORTERS = [
    ("fmpy", "fmpy", run_fmpy, lambda case: True),
    ("libcosim", "libcosimpy", run_libcosim,
     lambda case: co_simulation(case) and case.fmi_version == "2.0"),
    ("Ecos", "ecospy", run_ecos, co_simulation),
]


def run_all(package):
    """Every folder in every importer: (folder, importer, version, problems) rows."""
    results = []
    for folder in sorted(p for p in pathlib.Path(package).iterdir() if p.is_dir()):
        case = Case(folder)
        for importer, dist, run, runs in IMPORTERS:
            if not runs(case):
                continue
            version = importlib.metadata.version(dist)
            try:
                times, columns = run(case)
                problems = case.compare(importer, times, columns)
            except Exception as e:  # the importer refused or crashed: that is its result
                problems = [f"{case.name}: {importer}: {type(e).__name__}: {e}"]
            results.append((case.name, importer, version, problems))
    return results


def page(results, current=""):
    """docs/compatibility.md for these results: the hand-written part of `current` (the page as
    it is, up to the heading `SECTION`) followed by the section these results make."""
    before = current.split(SECTION, 1)[0] if SECTION in current else PAGE_TITLE
    lines = [before + SECTION_HEAD.rstrip("\n")]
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
    target = pathlib.Path(args.write) if args.write else None
    text = page(results, target.read_text() if target and target.is_file() else "")
    if target:
        target.write_text(text)
    else:
        sys.stdout.write(text)
    problems = [q for *_, ps in results for q in ps]
    for q in problems:
        print(q, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
