"""Shared paths for the Python tests: the packaged FMUs and the cargo binaries.

`tests/run.sh` packages the FMUs (`auv-cosim package`) before pytest runs.
"""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"


def cargo_target_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


def fmu(identifier: str) -> str:
    path = FMU_DIR / f"{identifier}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run -p auv-harness -- package` first")
    return str(path)


def fmu3(identifier: str) -> str:
    """The FMI 3.0 archive of a project FMU (`auv-cosim package` writes it beside the 2.0 one)."""
    path = FMU_DIR / "fmi3" / f"{identifier}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run -p auv-harness -- package` first")
    return str(path)


def auv_cosim_cli() -> str:
    """The debug `auv-cosim` binary (`tests/run.sh` builds it before pytest runs)."""
    exe = cargo_target_dir() / "debug" / "auv-cosim"
    if not exe.is_file():
        pytest.fail(f"{exe} is missing: `cargo build -p auv-harness` first")
    return str(exe)


def cargo_run(*args: str) -> str:
    """Run a cargo command in the workspace and return its standard output."""
    out = subprocess.run(["cargo", *args], cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        pytest.fail(f"cargo {' '.join(args)} failed:\n{out.stderr[-4000:]}")
    return out.stdout
