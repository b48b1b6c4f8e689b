"""Every FMU the project ships, as any FMI tool sees it: fmpy's validator with
zero problems, the stricter checks fmpy misses, and a run of its default
experiment under fmpy.simulate_fmu."""
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT, fmu

# One archive per checked-in model description.
IDENTIFIERS = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))


def model_description(path):
    with zipfile.ZipFile(path) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def test_every_project_fmu_is_covered():
    assert {"AuvPlant", "StateSpace", "PidAutopilot", "LqgAutopilot", "HeadingAutopilot",
            "ModelFollowingAutopilot", "OceanCurrent", "ZigzagPilot"} <= set(IDENTIFIERS)


@pytest.mark.parametrize("identifier", IDENTIFIERS)
def test_fmpy_validate_finds_no_problems(identifier):
    assert validate_fmu(fmu(identifier)) == []


@pytest.mark.parametrize("identifier", IDENTIFIERS)
def test_stricter_checks_fmpy_misses(identifier):
    root = model_description(fmu(identifier))
    variables = root.find("ModelVariables").findall("ScalarVariable")
    by_index = {i + 1: v for i, v in enumerate(variables)}
    states = {int(v[0].get("derivative")) for v in variables if v[0].get("derivative")}
    units = {u.get("name") for u in root.iter("Unit") if u.find("BaseUnit") is not None}
    for v in variables:
        if v.get("causality") == "input":
            assert v.get("initial") is None, f"{v.get('name')}: input with initial"
        unit = v[0].get("unit")
        assert unit is None or unit in units, f"{v.get('name')}: unit {unit} lacks a BaseUnit"
    outputs = root.find("ModelStructure/Outputs").findall("Unknown")
    assert len(outputs) == sum(v.get("causality") == "output" for v in variables)
    for u in outputs:
        deps = u.get("dependencies")
        name = by_index[int(u.get("index"))].get("name")
        assert deps is not None, f"output {name} must list its dependencies"
        for d in map(int, deps.split()):
            known = by_index[d]
            assert known.get("causality") == "input" or d in states, (
                f"output {name} depends on {known.get('name')}, which is neither an input nor a state")
    # States (variables with a derivative) have no direct feedthrough.
    state_names = {by_index[s].get("name") for s in states}
    for u in outputs:
        if by_index[int(u.get("index"))].get("name") in state_names:
            assert u.get("dependencies") == ""


@pytest.mark.parametrize("identifier", IDENTIFIERS)
def test_default_experiment_runs_under_simulate_fmu(identifier):
    result = fmpy.simulate_fmu(fmu(identifier))
    assert len(result) > 1 and result["time"][0] == 0.0
