"""Pictures of the viewer, taken headless with software Vulkan (Debian's mesa-vulkan-drivers):
the main job's recording (`scenarios/dive_mfc.toml`), the README's picture, and the ensemble
recording of 200 samples of the sea's Monte Carlo campaign (`scenarios/montecarlo_sea.toml`,
`auv-cosim sweep --rrd`), the picture in docs/sweeps.md.

Each case checks that its picture exists and shows something (not exact pixels): for the dive a
3-D view with the yellow hull on the left and coloured plot lines on the right; for the ensemble
the envelope's min, mean and max lines over the grey samples. `AUV_BLESS=1` copies each to its
place under `harness/docs/` (regenerate them when the blueprint changes).

Why not `rerun --headless --screenshot-to FILE.png RECORDING.rrd`: the viewer's screenshotter
(re_viewer `Screenshotter`) counts down 10 frames from startup and then shoots, whatever the
recording's loader has delivered by then. On a loaded machine that was often an empty or
half-drawn viewer ("no plot lines", "no hull"), even with six tries.

So the test drives the headless viewer through the SDK's viewer-control API
(`rerun.experimental.ViewerClient`) and shoots only when the viewer itself reports readiness:

1. the viewer is started on a free port (`--port auto`); its log names the port;
2. `open` the recording, then poll `get_state()` until nothing is loading and the recording's
   `sim_time` spans the scenario's start_time..stop_time (the whole dive is in the store);
3. pause the time cursor at `CURSOR` s, so that the picture does not depend on when it is taken
   (the viewer otherwise plays the recording at 10x);
4. shoot, let the viewer paint `SETTLE_FRAMES` more frames (`get_state()` calls: the viewer
   answers each from its frame loop, so a call is at least one frame), shoot again, and repeat
   until two shots in a row are the same pixels. That waits out everything transient: plot
   legends laid out in a later pass, and the start-up toast "Listening for gRPC connections"
   (its 4 s of life count down per frame, at egui_kittest's fixed step of 0.25 s: 16 frames).

Every wait is on a condition with a deadline, never a sleep-and-hope; the only retries are the
polls: of the viewer's state, and of a screenshot, which the viewer answers with a TimeoutError
when the software renderer did not finish the frame in its own time (a loaded machine, a heavy
ensemble): it is asked again until the test's deadline. The viewer renders `WINDOW` logical points at 2 pixels per point (a window of twice the
size, zoomed in `ZOOM_STEPS` times), as `--screenshot-to` did."""
import io
import os
import pathlib
import re
import shutil
import subprocess
import time
import tomllib
from contextlib import contextmanager

import numpy as np
import pytest
from PIL import Image
from rerun.experimental import ViewerClient

from conftest import ROOT
from test_recording import auv_cosim

WINDOW = (1600, 1000)  # logical points
ZOOM_STEPS = 10  # ui.zoom_in_ui adds 0.1 to the zoom factor: 1.0 -> 2.0 pixels per point
CURSOR = 2.0  # s of sim_time at which the picture is paused
SETTLE_FRAMES = 20  # painted frames a shot must survive unchanged
DEADLINE = 180.0  # s for the whole viewer session, on a loaded machine


def viewer() -> str:
    """The viewer binary itself: the `rerun` script on PATH runs it as a child process, which
    killing the script would leave running."""
    try:
        import rerun_cli
        exe = pathlib.Path(rerun_cli.__file__).parent / "rerun"
        if exe.is_file():
            return str(exe)
    except ImportError:
        pass
    exe = shutil.which("rerun")
    assert exe, "the rerun CLI (pip rerun-sdk) must be on PATH"
    return exe


def near(pixels: np.ndarray, rgb: tuple[int, int, int], tol: int = 40) -> int:
    """Number of pixels within `tol` of `rgb` in every channel."""
    return int((np.abs(pixels[..., :3].astype(int) - rgb) <= tol).all(axis=-1).sum())


def dive_is_missing(pixels: np.ndarray) -> str | None:
    """Why the picture is not the viewer on the dive's recording, or None when it is."""
    height, width, _ = pixels.shape
    left, right = pixels[:, : width * 2 // 5], pixels[:, width * 2 // 5:]
    # The vehicle: the solid yellow hull the 3-D view follows (a few hundred pixels at least).
    if near(left, (240, 200, 40)) < 500:
        return "no hull in the 3-D view"
    # The plots: the first two line colours (vehicle and reference model).
    if near(right, (70, 150, 255)) < 500 or near(right, (255, 150, 40)) < 500:
        return "no plot lines"
    return None


def ensemble_is_missing(pixels: np.ndarray) -> str | None:
    """Why the picture is not the viewer on the ensemble recording, or None when it is."""
    # The envelope: mean (blue), min (orange) and max (red) lines, in every plot.
    for name, rgb in [("mean", (70, 150, 255)), ("min", (255, 150, 40)), ("max", (235, 80, 80))]:
        if near(pixels, rgb) < 1500:
            return f"no envelope {name} line"
    return None


def what_is_missing(pixels: np.ndarray, content) -> str | None:
    """Why the picture is not the viewer on its recording (`content` checks what is drawn),
    or None when it is."""
    height, width, _ = pixels.shape
    if (width, height) != (2 * WINDOW[0], 2 * WINDOW[1]):
        return f"size {width}x{height}"
    if pixels.std() < 10:
        return "blank"
    return content(pixels)


def until(what: str, deadline: float, log: pathlib.Path, check):
    """Poll `check()` until it returns something true, and return that; fail naming `what`
    and the end of the viewer's log when the deadline passes."""
    while not (found := check()):
        if time.monotonic() > deadline:
            raise AssertionError(f"the viewer never {what}; its log ends:\n"
                                 f"{log.read_text(errors='replace')[-2000:]}")
        time.sleep(0.05)
    return found


@contextmanager
def headless_viewer(log: pathlib.Path, deadline: float):
    """A headless viewer of twice `WINDOW` in pixels and a client connected to it; the viewer
    is killed on the way out."""
    with log.open("w") as out:
        # RUST_LOG=info: the line that names the port is an info message.
        proc = subprocess.Popen([viewer(), "--headless", "--port", "auto", "--hide-welcome-screen",
                                 "--window-size", f"{2 * WINDOW[0]}x{2 * WINDOW[1]}"],
                                stdout=out, stderr=subprocess.STDOUT,
                                env=dict(os.environ, RUST_LOG="info"))
    try:
        def port() -> int | None:
            assert proc.poll() is None, f"the viewer exited ({proc.returncode}):\n{log.read_text()}"
            m = re.search(r"Listening for gRPC connections on \S*:(\d+)", log.read_text())
            return m and int(m[1])
        url = f"rerun+http://127.0.0.1:{until('listened', deadline, log, port)}/proxy"
        yield ViewerClient.connect(url)
    finally:
        proc.kill()
        proc.wait()


def screenshot(client: ViewerClient, deadline: float, log: pathlib.Path) -> bytes:
    """A screenshot, asked for again while the viewer's renderer times out on it."""
    def shot():
        try:
            return client.take_screenshot()
        except TimeoutError:
            return None
    return until("rendered a screenshot in time", deadline, log, shot)


def pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


# Each case: the scenario, the command that writes its recording (after the CLI, before the
# file), what the picture must show, and where AUV_BLESS=1 puts it.
CASES = {
    "dive_mfc": (["run", str(ROOT / "scenarios" / "dive_mfc.toml"), "--rrd"], dive_is_missing,
                 ROOT / "harness" / "docs" / "dive_mfc.png"),
    # One point a second per sample (200 per signal, not the default 1000): the software
    # rasterizer draws 200 samples x 3 plots of 1000 points too slowly for the viewer's
    # screenshot deadline on a loaded 2-core machine; at 200 the picture looks the same.
    "montecarlo_sea": (["sweep", str(ROOT / "scenarios" / "montecarlo_sea.toml"), "--samples",
                        "200", "--out", "{out}", "--output-interval", "1.0", "--rrd"],
                       ensemble_is_missing, ROOT / "harness" / "docs" / "montecarlo_sea.png"),
}


@pytest.mark.parametrize("name", CASES)
def test_screenshot_shows_the_recording(name: str, tmp_path: pathlib.Path):
    args, content, picture = CASES[name]
    rrd, png, log = tmp_path / f"{name}.rrd", tmp_path / f"{name}.png", tmp_path / "viewer.log"
    args = [a.replace("{out}", str(tmp_path / "table.csv")) for a in args]
    run = subprocess.run([auv_cosim(), *args, str(rrd)], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    scenario = tomllib.loads(pathlib.Path(args[1]).read_text())
    span = (round(scenario["start_time"] * 1e9), round(scenario["stop_time"] * 1e9))
    deadline = time.monotonic() + DEADLINE
    with headless_viewer(log, deadline) as client:
        for _ in range(ZOOM_STEPS):
            client.run_command("ui.zoom_in_ui")
        client.open(str(rrd))

        def loaded():
            state = client.get_state()
            return not state.loading and any(
                (t.start, t.end) == span for r in state.recordings for t in r.timelines
                if t.name == "sim_time") and state.views
        views = until(f"loaded sim_time {span} ns of {rrd.name}", deadline, log, loaded)
        assert all(not v.reports for v in views), [(v.name, v.reports) for v in views]
        client.set_time("sim_time", duration=CURSOR, play_state="paused")
        shot = screenshot(client, deadline, log)
        while True:
            for _ in range(SETTLE_FRAMES):
                client.get_state()
            again = screenshot(client, deadline, log)
            if np.array_equal(pixels(again), pixels(shot)):
                break
            assert time.monotonic() < deadline, "the picture never stopped changing"
            shot = again
    png.write_bytes(shot)
    problem = what_is_missing(pixels(shot), content)
    assert problem is None, f"{problem} in the settled picture {png}"
    if os.environ.get("AUV_BLESS") == "1":
        picture.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(png, picture)
