"""Shared paths for the Python tests: the packaged FMUs, the cargo binaries and the C fixture
FMUs (tests/fixtures).

`tests/run.sh` packages the FMUs (`auv-cosim package`) before pytest runs.
"""
import os
import pathlib
import select
import subprocess
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"

# A run that fails: pitch driven past 85 deg, AuvPlant discards the step (as
# harness/tests/it/plant.rs).
DISCARD = """stop_time = 20.0
step = 0.01

[instances.plant]
fmu = "AuvPlant"

[instances.plant.parameters]
theta_start = 1.47
delta_s_cmd = -0.3
"""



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


FIXTURES = ROOT / "tests" / "fixtures"


def build_fixture(name: str, build_dir: pathlib.Path) -> pathlib.Path:
    """The C fixture `tests/fixtures/<name>` compiled with the flags harness/tests/common uses
    and zipped with its modelDescription.xml and resources/ into `build_dir/<name>.fmu`."""
    src = FIXTURES / name
    so = build_dir / f"{name}.so"
    cc = subprocess.run(
        ["cc", "-shared", "-fPIC", "-O1", "-Wall", "-fvisibility=hidden", "-o", str(so),
         str(src / f"{name}.c"), "-lm", "-ldl"],
        capture_output=True, text=True)
    if cc.returncode != 0 or cc.stderr:
        pytest.fail(f"cc failed or warned for {name}: {cc.stderr}")
    archive = build_dir / f"{name}.fmu"
    # The platform directory is named differently in FMI 3.0.
    fmi3 = 'fmiVersion="3.0"' in (src / "modelDescription.xml").read_text(encoding="utf-8")
    platform = "x86_64-linux" if fmi3 else "linux64"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(src / "modelDescription.xml", "modelDescription.xml")
        z.write(so, f"binaries/{platform}/{name}.so")
        for f in sorted((src / "resources").glob("*")):
            z.write(f, f"resources/{f.name}")
    return archive


@pytest.fixture(scope="session")
def fixture_fmu(tmp_path_factory):
    """`fixture_fmu(name)`: the path of fixture `name`'s archive, built once per session."""
    build_dir = tmp_path_factory.mktemp("fixtures")
    built = {}

    def get(name: str) -> pathlib.Path:
        if name not in built:
            built[name] = build_fixture(name, build_dir)
        return built[name]

    return get


class Gate:
    """A scenario of the gate fixture (`scenario`) whose first step waits until `open()`;
    `wait()` returns once that step has started (False after `timeout` seconds)."""

    def __init__(self, tmp_path, fixture_fmu, stop_time, step):
        self._gate_r, self._gate_w = os.pipe()
        self._arrive_r, self._arrive_w = os.pipe()
        self.scenario = tmp_path / "gated.toml"
        self.scenario.write_text(f"""stop_time = {stop_time}
step = {step}

[instances.gate]
fmu = "{fixture_fmu('gate')}"

[instances.gate.parameters]
gate_fd = {self._gate_r}
arrive_fd = {self._arrive_w}
timeout = 60.0
""")

    def wait(self, timeout=120):
        ready, _, _ = select.select([self._arrive_r], [], [], timeout)
        return bool(ready and os.read(self._arrive_r, 1))

    def open(self):
        os.write(self._gate_w, b"x")

    def close(self):
        for fd in (self._gate_r, self._gate_w, self._arrive_r, self._arrive_w):
            os.close(fd)


@pytest.fixture
def gate(tmp_path, fixture_fmu):
    """`gate(stop_time, step)`: a `Gate`, its pipes closed after the test."""
    made = []

    def make(stop_time, step):
        made.append(Gate(tmp_path, fixture_fmu, stop_time, step))
        return made[-1]

    yield make
    for g in made:
        g.close()


# fmpy routes every FMI 2.0 log message through a native proxy (fmpy/logging) that keeps the
# Python logger it forwards to in one process-wide pointer. `simulate_fmu(logger=...)` points it
# at a callback that dies with that call, so the next FMU that logs through fmpy's default
# callbacks jumps into freed memory: a segfault of the test process, in fmpy's `logMessage`
# (reproduced: a fixture run with `logger=`, then test_pid's refused parameter). After such a
# call the proxy is pointed back at a logger that lives as long as the process.
_LIVING_LOGGER = None


def simulate_with_logger(path: str, logger, **kwargs):
    """`fmpy.simulate_fmu(path, logger=logger, **kwargs)`, leaving fmpy's log proxy on a
    callback that outlives the call (see above)."""
    import ctypes
    import fmpy
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
    from fmpy.logging import addLoggerProxy

    global _LIVING_LOGGER
    try:
        return fmpy.simulate_fmu(path, logger=logger, **kwargs)
    finally:
        _LIVING_LOGGER = fmi2CallbackFunctions()
        _LIVING_LOGGER.logger = fmi2CallbackLoggerTYPE(printLogMessage)
        addLoggerProxy(ctypes.byref(_LIVING_LOGGER))
