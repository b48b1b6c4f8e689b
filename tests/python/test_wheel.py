"""The wheel stands alone: built with maturin, installed into a fresh venv whose PATH has no
cargo, it runs the shipped scenarios, a sweep, a Session and a user's scenario naming a project
FMU from a directory outside the clone, on the archives it carries, to the same numbers as the
clone.

The extension's release build and the FMUs are the ones tests/run.sh made (CARGO_TARGET_DIR,
target/fmu), so building the wheel only packs them.
"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import textwrap
import zipfile

import pytest

import auv_cosim
from conftest import FMU_DIR, ROOT

# What the installed wheel is asked, from a temporary directory, without cargo; it prints one
# JSON object for the test to check.
PROBE = textwrap.dedent('''
    import json, os, sys
    import auv_cosim

    out = {"file": auv_cosim.__file__, "scenarios": auv_cosim.scenarios()}
    res = auv_cosim.run(auv_cosim.scenario("dive_mfc"))
    out["dive_mfc_last"] = [float(res[c][-1]) for c in res.columns]
    out["dive_mfc_rows"] = len(res.time)
    table = auv_cosim.sweep(auv_cosim.scenario("montecarlo_dive_mfc"), samples=40, threads=2)
    out["sweep"] = {c: table[c].tolist() for c in table.columns}
    own = auv_cosim.run(sys.argv[1])
    out["own_last_z"] = float(own["plant.z"][-1])
    inside = auv_cosim.run(auv_cosim.scenario("dive_mfc"), stop_time=5.0)
    outside = auv_cosim.run(auv_cosim.scenario("dive_mfc"), stop_time=5.0, isolate=True)
    out["isolated_same"] = all(
        inside[c].tobytes() == outside[c].tobytes() for c in inside.columns)
    with auv_cosim.Session(auv_cosim.scenario("dive_mfc"), stop_time=5.0) as s:
        s.advance_to(5.0)
        rows = s.result()
    out["session_same"] = all(rows[c].tobytes() == inside[c].tobytes() for c in inside.columns)
    out["fmu"] = auv_cosim.fmu("AuvPlant")
    out["fmu3"] = auv_cosim.fmu("AuvPlant", fmi=3)
    try:
        auv_cosim.scenario("no_such_dive")
    except ValueError as e:
        out["unknown_scenario"] = str(e)
    try:
        auv_cosim.fmu("NoSuchPilot")
    except auv_cosim.ScenarioError as e:
        out["unknown_fmu"] = str(e)
    try:
        auv_cosim.run(sys.argv[2])
    except auv_cosim.ScenarioError as e:
        out["unknown_fmu_in_scenario"] = str(e)
    print(json.dumps(out))
''')

OWN_SCENARIO = textwrap.dedent('''
    name = "own"
    stop_time = 10.0
    step = 0.01

    [instances.plant]
    fmu = "{fmu}"

    [instances.plant.parameters]
    n_cmd = 1500.0
    u_start = 1.885
    delta_s_cmd = 0.0872665
''')


def without_cargo(env):
    """`env` with no directory holding cargo on PATH and no cargo or rustup variables."""
    env = {k: v for k, v in env.items() if not k.startswith(("CARGO", "RUSTUP"))}
    dirs = env.get("PATH", "").split(os.pathsep)
    env["PATH"] = os.pathsep.join(d for d in dirs if d and not os.path.exists(os.path.join(d, "cargo")))
    assert shutil.which("cargo", path=env["PATH"]) is None
    return env


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A fresh venv with the wheel (and pandas) installed: (its python, the wheel's path)."""
    tmp = tmp_path_factory.mktemp("wheel")
    built = subprocess.run(
        [sys.executable, "-m", "maturin", "build", "--release", "-m",
         str(ROOT / "harness" / "python" / "Cargo.toml"), "--out", str(tmp / "dist")],
        cwd=ROOT, capture_output=True, text=True)
    assert built.returncode == 0, built.stderr[-4000:]
    (wheel,) = (tmp / "dist").glob("auv_cosim-*.whl")
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    python = venv / "bin" / "python"
    pip = subprocess.run([str(python), "-m", "pip", "install", "--quiet", f"{wheel}[pandas]"],
                         capture_output=True, text=True)
    assert pip.returncode == 0, pip.stderr[-4000:]
    return python, wheel


def test_the_wheel_carries_every_project_fmu_in_both_versions_and_the_scenarios(installed):
    _, wheel = installed
    names = set(zipfile.ZipFile(wheel).namelist())
    ids = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
    assert ids, "no model descriptions checked in"
    for i in ids:
        assert f"auv_cosim/fmu/{i}.fmu" in names
        assert f"auv_cosim/fmu/fmi3/{i}.fmu" in names
        for version in ("", "fmi3/"):
            packed = zipfile.ZipFile(wheel).read(f"auv_cosim/fmu/{version}{i}.fmu")
            assert packed == (FMU_DIR / f"{version}{i}.fmu").read_bytes(), f"{version}{i}"
    for s in (ROOT / "scenarios").glob("*.toml"):
        assert f"auv_cosim/shipped/{s.name}" in names
    assert "auv_cosim/fmu/auv-fmu-host" in names, "the host of isolated FMUs"
    assert wheel.name.endswith("_x86_64.whl"), wheel.name


def test_the_installed_wheel_runs_without_cargo_from_any_directory(installed, tmp_path):
    python, _ = installed
    work = tmp_path / "elsewhere"
    work.mkdir()
    (work / "own.toml").write_text(OWN_SCENARIO.format(fmu="AuvPlant"))
    (work / "bad.toml").write_text(OWN_SCENARIO.format(fmu="NoSuchPilot"))
    probe = subprocess.run([str(python), "-c", PROBE, "own.toml", "bad.toml"], cwd=work,
                           env=without_cargo(os.environ), capture_output=True, text=True)
    assert probe.returncode == 0, probe.stderr[-4000:]
    out = json.loads(probe.stdout)
    site = pathlib.Path(out["file"]).parent
    assert site.is_relative_to(python.parent.parent), out["file"]

    shipped = sorted(p.stem for p in (ROOT / "scenarios").glob("*.toml"))
    assert out["scenarios"] == shipped
    assert pathlib.Path(out["fmu"]) == site / "fmu" / "AuvPlant.fmu"
    assert pathlib.Path(out["fmu3"]) == site / "fmu" / "fmi3" / "AuvPlant.fmu"

    # The same numbers as the clone's build, run here in the clone.
    here = auv_cosim.run(ROOT / "scenarios" / "dive_mfc.toml")
    assert out["dive_mfc_rows"] == len(here.time)
    assert out["dive_mfc_last"] == [float(here[c][-1]) for c in here.columns]
    table = out["sweep"]
    local = auv_cosim.sweep(ROOT / "scenarios" / "montecarlo_dive_mfc.toml", samples=40)
    assert list(table) == list(local.columns)
    assert table["status"] == ["ok"] * 40
    for c in local.columns:
        assert table[c] == local[c].tolist(), c
    own = auv_cosim.run(work / "own.toml")
    assert out["own_last_z"] == float(own["plant.z"][-1])
    assert out["isolated_same"], "an isolated run from the wheel differs from one in process"
    assert out["session_same"], "a Session from the wheel differs from its run"

    assert "no_such_dive" in out["unknown_scenario"]
    assert ", ".join(shipped) in out["unknown_scenario"]
    for text in (out["unknown_fmu"], out["unknown_fmu_in_scenario"]):
        assert "NoSuchPilot" in text
        assert "AuvPlant, HeadingAutopilot" in text, text
    assert "bad.toml" in out["unknown_fmu_in_scenario"]


def test_inside_the_clone_with_cargo_the_clones_build_comes_first(installed, tmp_path):
    python, _ = installed
    ask = "import auv_cosim; print(auv_cosim.fmu('AuvPlant')); print(auv_cosim.scenario('dive_pid'))"
    out = subprocess.run([str(python), "-c", ask], cwd=tmp_path, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-4000:]
    fmu, scenario = out.stdout.split()
    assert pathlib.Path(fmu) == FMU_DIR / "AuvPlant.fmu"
    assert pathlib.Path(scenario) == ROOT / "scenarios" / "dive_pid.toml"
