"""The compatibility package (`auv-cosim compat DIR`) as the FMI project's rules want it, every
reference re-run in fmpy, libcosim and Ecos, and the last section of docs/compatibility.md equal
to what that run writes (`AUV_BLESS=1` rewrites that section)."""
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
    assert {"AuvPlant", "PidAutopilot", "StateSpace", "AuvPlant_fmi3", "PidAutopilot_fmi3",
            "AuvPlant_me", "AuvPlant_fmi3_me"} <= {f.name for f in folders}
    # Model Exchange folders only for the archives that declare <ModelExchange>.
    assert "PidAutopilot_me" not in {f.name for f in folders}
    for folder in folders:
        model = folder.name.removesuffix("_me").removesuffix("_fmi3")
        version, interface = compat_importers.kind_of((folder / "ReadMe.txt").read_text())
        assert folder.name == model + ("_fmi3" if version == "3.0" else "") + (
            "_me" if interface == "ModelExchange" else ""), "the name shows version and interface"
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
            md = ET.fromstring(z.read("modelDescription.xml"))
            assert md.get("fmiVersion") == version, folder.name
            assert md.find(interface) is not None, folder.name
            declared = {v.get("name") for v in md.find("ModelVariables")}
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
        assert "FMI features it exercises:" in readme, readme
        # The importers the committed page says reproduced this reference, with versions.
        listed = compat_importers.reproduced_in_page(PAGE.read_text(), folder.name)
        assert listed and all(f"{i} {v}" in readme for i, v in listed), readme
        assert f"Reproduced by ({compat_importers.AGREEMENT[interface]}): " in readme, readme


@pytest.mark.parametrize("name,model", [("PidAutopilot", "PidAutopilot"),
                                        ("AuvPlant_me", "AuvPlant")])
def test_a_drift_names_the_model_the_column_and_the_time(package, tmp_path, name, model):
    folder = tmp_path / name
    shutil.copytree(package / name, folder)
    ref = folder / f"{model}_ref.csv"
    lines = ref.read_text().splitlines()
    cells = lines[21].split(",")
    cells[2] = repr(float(cells[2]) * 1.001 + 1e-3)
    lines[21] = ",".join(cells)
    ref.write_text("\n".join(lines) + "\n")
    case = compat_importers.Case(folder)
    times, columns = compat_importers.run_fmpy(case)
    [problem] = case.compare("fmpy", times, columns)
    column = case.names[2]
    assert problem.startswith(f"{name}: fmpy: column {column} drifts at t = "
                              f"{float(cells[0]):g} s"), problem


def test_every_importer_reproduces_every_reference_and_the_page_says_so(package):
    results = compat_importers.run_all(package)
    ran = {(name, importer) for name, importer, _, _ in results}
    assert {("AuvPlant", "fmpy"), ("AuvPlant", "libcosim"), ("AuvPlant", "Ecos"),
            ("AuvPlant_fmi3", "fmpy"), ("AuvPlant_fmi3", "Ecos"), ("AuvPlant_me", "fmpy"),
            ("AuvPlant_fmi3_me", "fmpy")} <= ran
    # libcosim has no FMI 3.0 and neither it nor Ecos imports Model Exchange.
    assert not {(n, i) for n, i in ran if i != "fmpy" and n.endswith("_me")}
    assert not {(n, i) for n, i in ran if i == "libcosim" and "_fmi3" in n}
    problems = [p for *_, ps in results for p in ps]
    text = compat_importers.page(results, PAGE.read_text() if PAGE.is_file() else "")
    if os.environ.get("AUV_BLESS"):
        PAGE.write_text(text)
    assert not problems, "\n".join(problems)
    assert PAGE.is_file() and PAGE.read_text() == text, (
        "docs/compatibility.md is stale: AUV_BLESS=1 pytest tests/python/test_compatibility.py")
