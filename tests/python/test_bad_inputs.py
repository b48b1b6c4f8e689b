"""The CLI's guards on the Python package: every numeric argument of `run` and `sweep` through
the table of bad numbers the command line's test walks too (tests/bad_inputs.toml), and the
output checks of `auv-cosim run` (an output that is the scenario, an FMU it runs or the other
output; an output that cannot be written), all refused before anything is written."""
import shutil
import tomllib

import pytest

import auv_cosim
from conftest import ROOT

TABLE = tomllib.loads((ROOT / "tests" / "bad_inputs.toml").read_text())
SCENARIOS = {"run": ROOT / "scenarios" / "plant_stern_step.toml",
             "sweep": ROOT / "scenarios" / "montecarlo_dive_mfc.toml"}


def cases():
    for entry in TABLE["python"]:
        for text in TABLE["values"][entry["kind"]]:
            value = float(text) if entry["kind"] == "time" else int(text)
            yield pytest.param(entry["function"], entry["argument"], value,
                               id=f"{entry['function']}-{entry['argument']}={text}")


@pytest.mark.parametrize("function, argument, value", cases())
def test_every_numeric_argument_refuses_every_bad_number_naming_it(function, argument, value,
                                                                    tmp_path):
    kwargs = {argument: value}
    if function == "run":
        kwargs["csv"] = tmp_path / "bad.csv"
    with pytest.raises(ValueError, match=argument):
        getattr(auv_cosim, function)(SCENARIOS[function], **kwargs)
    assert not any(tmp_path.iterdir()), "a file was written"


def test_the_table_covers_every_numeric_argument():
    """A new numeric argument of run or sweep must join the table."""
    import inspect
    numeric = {"run": {"stop_time", "output_interval", "call_timeout"},
               "sweep": {"samples", "seed", "threads", "call_timeout"}}
    for function, names in numeric.items():
        assert names <= set(inspect.signature(getattr(auv_cosim, function)).parameters)
        assert names == {e["argument"] for e in TABLE["python"] if e["function"] == function}


@pytest.fixture
def scenario_copy(tmp_path):
    """plant_stern_step.toml copied into tmp_path, with its original bytes."""
    path = tmp_path / "plant.toml"
    shutil.copyfile(SCENARIOS["run"], path)
    return path, path.read_bytes()


def test_an_output_that_is_the_scenario_is_refused_and_the_scenario_kept(scenario_copy):
    path, before = scenario_copy
    for argument in ("csv", "rrd"):
        with pytest.raises(ValueError, match=f"{argument} .* is the scenario"):
            auv_cosim.run(path, **{argument: path})
        assert path.read_bytes() == before


def test_an_output_that_is_an_fmu_of_the_scenario_is_refused(tmp_path, fixture_fmu):
    fmu = tmp_path / "lag.fmu"
    shutil.copyfile(fixture_fmu("lag"), fmu)
    before = fmu.read_bytes()
    scenario = tmp_path / "lag.toml"
    scenario.write_text('stop_time = 1.0\nstep = 0.1\n\n[instances.lag]\nfmu = "lag.fmu"\n')
    with pytest.raises(ValueError, match="csv .* is the FMU of instance 'lag'"):
        auv_cosim.run(scenario, csv=tmp_path / "." / "lag.fmu")
    assert fmu.read_bytes() == before


def test_two_outputs_in_one_file_are_refused(scenario_copy, tmp_path):
    out = tmp_path / "out"
    with pytest.raises(ValueError, match="are the same file"):
        auv_cosim.run(scenario_copy[0], csv=out, rrd=tmp_path / "." / "out")
    assert not out.exists()


def test_an_output_that_cannot_be_written_is_found_before_the_other_is_written(scenario_copy,
                                                                                tmp_path):
    csv = tmp_path / "fine.csv"
    for bad in (tmp_path / "no" / "such" / "dir.rrd", tmp_path):
        with pytest.raises(OSError, match="cannot write"):
            auv_cosim.run(scenario_copy[0], csv=csv, rrd=bad)
        assert not csv.exists()
