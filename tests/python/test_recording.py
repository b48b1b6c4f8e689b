"""The main job's output as a Rerun user opens it: a recording that the
`rerun` CLI verifies, with the plant's series and the 3-D pose in it."""
import pathlib
import shutil
import subprocess

import pytest

from conftest import ROOT, cargo_target_dir


def auv_cosim() -> str:
    exe = cargo_target_dir() / "debug" / "auv-cosim"
    if not exe.is_file():
        pytest.fail(f"{exe} is missing: `cargo build -p auv-harness` first")
    return str(exe)


def test_stern_step_recording_verifies_and_has_the_plant(tmp_path: pathlib.Path):
    rrd, csv = tmp_path / "out.rrd", tmp_path / "out.csv"
    run = subprocess.run([auv_cosim(), "run", "scenarios/plant_stern_step.toml", "--rrd", str(rrd),
                          "--csv", str(csv)], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "metrics plant.theta:" in run.stdout + run.stderr
    rerun = shutil.which("rerun")
    assert rerun, "the rerun CLI (pip rerun-sdk) must be on PATH"
    verify = subprocess.run([rerun, "rrd", "verify", str(rrd)], capture_output=True, text=True)
    assert verify.returncode == 0, verify.stderr
    stats = subprocess.run([rerun, "rrd", "stats", str(rrd)], capture_output=True, text=True)
    assert stats.returncode == 0, stats.stderr
    header = csv.read_text().splitlines()[0].split(",")
    assert header[0] == "time" and "plant.z" in header and "plant.delta_s_cmd" in header
    assert len(csv.read_text().splitlines()) == 6002  # header + t0 + 6000 steps


def test_failed_run_names_the_problem(tmp_path: pathlib.Path):
    bad = tmp_path / "bad.toml"
    bad.write_text((ROOT / "scenarios/plant_stern_step.toml").read_text()
                   .replace('set = "plant.delta_s_cmd"', 'set = "plant.delta_q_cmd"')
                   .replace('fmu = "AuvPlant"', f'fmu = "{ROOT / "target/fmu/AuvPlant.fmu"}"'))
    run = subprocess.run([auv_cosim(), "run", str(bad), "--rrd", str(tmp_path / "x.rrd")],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode != 0
    assert "delta_q_cmd" in run.stderr and "bad.toml" in run.stderr, run.stderr


def test_main_job_recording_shows_vehicle_and_reference_model(tmp_path: pathlib.Path):
    """The README's main command: the 100 ft model-following dive."""
    rrd = tmp_path / "dive.rrd"
    run = subprocess.run([auv_cosim(), "run", "scenarios/dive_mfc.toml", "--rrd", str(rrd)],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    rerun = shutil.which("rerun")
    assert rerun, "the rerun CLI (pip rerun-sdk) must be on PATH"
    assert subprocess.run([rerun, "rrd", "verify", str(rrd)], capture_output=True).returncode == 0
    printed = subprocess.run([rerun, "rrd", "print", str(rrd)], capture_output=True, text=True)
    assert printed.returncode == 0, printed.stderr
    for entity in ["/world/plant", "/world/plant_path", "/world/mfc_model", "/world/mfc_model_path",
                   "/mfc/outputs", "/plant/outputs"]:
        assert entity in printed.stdout, f"{entity} missing from the recording"
