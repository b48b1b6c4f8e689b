"""The compatibility package (`auv-cosim compat DIR`) as the FMI project's rules want it, every
reference re-run in fmpy, libcosim and Ecos, and docs/compatibility.md equal to what that run
writes (`AUV_BLESS=1` rewrites the page)."""
import csv
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fmpy.validation import validate_fmu

import compat_importers
from conftest import ROOT, auv_cosim_cli

PAGE = ROOT / "docs" / "compatibility.md"
LS = "extra/org.fmi-standard.fmi-ls-ref/"


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    out = tmp_path_factory.mktemp("compat") / "package"
    run = subprocess.run([auv_cosim_cli(), "compat", str(out)], cwd=ROOT, capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stderr
    return out


def test_each_folder_follows_the_rules_and_the_archive_carries_the_same_reference(package):
    folders = sorted(p for p in package.iterdir() if p.is_dir())
    assert {"AuvPlant", "PidAutopilot", "StateSpace"} <= {f.name for f in folders}
    for folder in folders:
        model = folder.name
        fmu = folder / f"{model}.fmu"
        assert validate_fmu(str(fmu)) == [], model
        ref = (folder / f"{model}_ref.csv").read_bytes()
        assert len(ref) <= 1 << 20, model
        rows = list(csv.reader(ref.decode().splitlines()))
        assert ref.decode().splitlines()[0].startswith('"time",'), "quoted names, time first"
        assert 2 <= len(rows[0]) <= 11, model
        times = [float(r[0]) for r in rows[1:]]
        assert all(a < b for a, b in zip(times, times[1:])), f"{model}: time increases"
        with zipfile.ZipFile(fmu) as z:
            names = ET.fromstring(z.read("modelDescription.xml"))
            declared = {v.get("name") for v in names.iter("ScalarVariable")}
            assert set(rows[0][1:]) <= declared, model
            assert z.read(LS + f"{model}_out.csv") == ref, f"{model}: the archive's reference"
            inputs = folder / f"{model}_in.csv"
            if inputs.is_file():
                assert z.read(LS + f"{model}_in.csv") == inputs.read_bytes()
            manifest = ET.fromstring(z.read(LS + "fmi-ls-manifest.xml"))
        ns = "{http://fmi-standard.org/fmi-ls-manifest}"
        assert manifest.tag == "fmiReferences"
        assert manifest.get(ns + "fmi-ls-name") == "org.fmi-standard.fmi-ls-ref"
        assert manifest.get(ns + "fmi-ls-version") == "1.0.0-alpha.1"
        [related] = manifest
        assert related.attrib == {"type": "text/csv", "source": f"{model}_out.csv",
                                  "role": "result",
                                  "description": "Output of the default experiment"}
        opt = compat_importers.read_opt(folder / f"{model}_ref.opt")
        assert set(opt) == {"StartTime", "StopTime", "StepSize", "RelTol"}
        readme = (folder / "ReadMe.txt").read_text()
        assert readme.startswith(f"{model} (FMI 2.0 co-simulation)") and "features" in readme
        # The importers the committed page says reproduced this reference, with versions.
        listed = compat_importers.reproduced_in_page(PAGE.read_text(), model)
        assert listed and all(f"{i} {v}" in readme for i, v in listed), readme


def test_a_drift_names_the_model_the_column_and_the_time(package, tmp_path):
    folder = tmp_path / "PidAutopilot"
    shutil.copytree(package / "PidAutopilot", folder)
    ref = folder / "PidAutopilot_ref.csv"
    lines = ref.read_text().splitlines()
    cells = lines[21].split(",")
    cells[2] = repr(float(cells[2]) * 1.001 + 1e-3)
    lines[21] = ",".join(cells)
    ref.write_text("\n".join(lines) + "\n")
    case = compat_importers.Case(folder)
    times, columns = compat_importers.run_fmpy(case)
    [problem] = case.compare("fmpy", times, columns)
    column = case.names[2]
    assert problem.startswith(f"PidAutopilot: fmpy: column {column} drifts at t = "
                              f"{float(cells[0]):g} s"), problem


def test_every_importer_reproduces_every_reference_and_the_page_says_so(package):
    results = compat_importers.run_all(package)
    assert {importer for _, importer, _, _ in results} == {"fmpy", "libcosim", "Ecos"}
    problems = [p for *_, ps in results for p in ps]
    text = compat_importers.page(results)
    if os.environ.get("AUV_BLESS"):
        PAGE.write_text(text)
    assert not problems, "\n".join(problems)
    assert PAGE.is_file() and PAGE.read_text() == text, (
        "docs/compatibility.md is stale: AUV_BLESS=1 pytest tests/python/test_compatibility.py")
