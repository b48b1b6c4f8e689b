"""Every project FMU's FMI 3.0 archive (target/fmu/fmi3), as an FMI 3.0 tool sees it: fmpy's
validator with zero problems, the independent variable and the binaries folder FMI 3.0
names, and a run of its default experiment under fmpy.simulate_fmu."""
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT, fmu3

IDENTIFIERS = sorted(p.stem for p in (ROOT / "modelDescription" / "fmi3").glob("*.xml"))


def test_every_project_fmu_has_an_fmi3_description():
    two = {p.stem for p in (ROOT / "modelDescription").glob("*.xml")}
    assert set(IDENTIFIERS) == two and len(two) == 8


@pytest.mark.parametrize("identifier", IDENTIFIERS)
def test_fmpy_validate_finds_no_problems(identifier):
    assert validate_fmu(fmu3(identifier)) == []


@pytest.mark.parametrize("identifier", IDENTIFIERS)
def test_the_archive_is_fmi3(identifier):
    with zipfile.ZipFile(fmu3(identifier)) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
        names = z.namelist()
    assert root.get("fmiVersion") == "3.0"
    assert f"binaries/x86_64-linux/{identifier}.so" in names
    independent = [v for v in root.find("ModelVariables")
                   if v.get("causality") == "independent"]
    assert [(v.tag, v.get("name")) for v in independent] == [("Float64", "time")]


@pytest.mark.parametrize("identifier", IDENTIFIERS)
def test_simulate_fmu_runs_the_default_experiment(identifier):
    md = fmpy.read_model_description(fmu3(identifier))
    result = fmpy.simulate_fmu(fmu3(identifier))
    assert result["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    assert len(result) > 2


def test_enumerations_are_declared_and_set_by_name_of_their_type():
    md = fmpy.read_model_description(fmu3("AuvPlant"))
    by_name = {v.name: v for v in md.modelVariables}
    crossflow = by_name["crossflow"]
    assert crossflow.type == "Enumeration"
    assert [(i.name, int(i.value)) for i in crossflow.declaredType.items] == [("mss", 1), ("gauss", 2)]
    # The Boncal formulation through fmi3SetInt64 changes the run.
    mss = fmpy.simulate_fmu(fmu3("AuvPlant"), stop_time=2.0, start_values={"delta_s_cmd": 0.1})
    gauss = fmpy.simulate_fmu(fmu3("AuvPlant"), stop_time=2.0,
                              start_values={"delta_s_cmd": 0.1, "crossflow": 2})
    assert mss["theta"][-1] != gauss["theta"][-1]
