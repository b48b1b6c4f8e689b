"""Pictures of the viewer on the main job's recording (`scenarios/dive_mfc.toml`) and on the
sea campaign's ensemble recording (`scenarios/montecarlo_sea.toml`), taken headless with
software Vulkan (Debian's mesa-vulkan-drivers).

The test checks that the picture exists and shows something (not exact pixels): a 3-D view
with the yellow hull on the left, coloured plot lines on the right. `AUV_BLESS=1` copies it to
`harness/docs/dive_mfc.png`, the picture in the README (regenerate it when the blueprint
changes).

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

Every wait is on a condition with a deadline, never a sleep-and-hope. Each call of the client
waits at most 15 s for the viewer's answer (the SDK's limit) and raises TimeoutError after it;
on a loaded machine a software-rendered viewer can be slower than that, so the queries
(`get_state`, `take_screenshot`, which change nothing) are asked again until the test's own
deadline. The viewer renders `WINDOW` logical points at 2 pixels per point (a window of twice the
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
from PIL import Image
from rerun.experimental import ViewerClient

from conftest import ROOT
from test_recording import auv_cosim

PICTURE = ROOT / "harness" / "docs" / "dive_mfc.png"
SCENARIO = ROOT / "scenarios" / "dive_mfc.toml"
SEA = ROOT / "scenarios" / "montecarlo_sea.toml"
SEA_PICTURE = ROOT / "harness" / "docs" / "montecarlo_sea.png"
WINDOW = (1600, 1000)  # logical points
ZOOM_STEPS = 10  # ui.zoom_in_ui adds 0.1 to the zoom factor: 1.0 -> 2.0 pixels per point
CURSOR = 2.0  # s of sim_time at which the picture is paused
SETTLE_FRAMES = 20  # painted frames a shot must survive unchanged
DEADLINE = 600.0  # s for the whole viewer session, on a machine loaded with other builds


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


def what_is_missing(pixels: np.ndarray) -> str | None:
    """Why the picture is not the viewer on the recording, or None when it is."""
    height, width, _ = pixels.shape
    if (width, height) != (2 * WINDOW[0], 2 * WINDOW[1]):
        return f"size {width}x{height}"
    if pixels.std() < 10:
        return "blank"
    left, right = pixels[:, : width * 2 // 5], pixels[:, width * 2 // 5:]
    # The vehicle: the solid yellow hull the 3-D view follows (a few hundred pixels at least).
    if near(left, (240, 200, 40)) < 500:
        return "no hull in the 3-D view"
    # The plots: the first two line colours (vehicle and reference model).
    if near(right, (70, 150, 255)) < 500 or near(right, (255, 150, 40)) < 500:
        return "no plot lines"
    return None


def until(what: str, deadline: float, log: pathlib.Path, check):
    """Poll `check()` until it returns something true, and return that; fail naming `what`
    and the end of the viewer's log when the deadline passes."""
    while not (found := check()):
        if time.monotonic() > deadline:
            raise AssertionError(f"the viewer never {what}; its log ends:\n"
                                 f"{log.read_text(errors='replace')[-2000:]}")
        time.sleep(0.05)
    return found


def patient(what: str, deadline: float, log: pathlib.Path, query):
    """`query()` (one that changes nothing in the viewer), asked again while it times out, until
    `deadline`; fail naming `what` and the end of the viewer's log."""
    while True:
        try:
            return query()
        except TimeoutError:
            if time.monotonic() > deadline:
                raise AssertionError(f"the viewer never answered {what}; its log ends:\n"
                                     f"{log.read_text(errors='replace')[-2000:]}") from None


def start_viewer(log: pathlib.Path, deadline: float) -> tuple[subprocess.Popen, str]:
    """A headless viewer of twice `WINDOW` in pixels on a free port, listening on loopback
    only (the viewer binds every interface by default), its output in `log`; returns the
    process and the URL of its gRPC proxy once it listens. The caller kills it."""
    with log.open("w") as out:
        # RUST_LOG=info: the line that names the port is an info message.
        proc = subprocess.Popen([viewer(), "--headless", "--port", "auto", "--bind", "127.0.0.1",
                                 "--hide-welcome-screen",
                                 "--window-size", f"{2 * WINDOW[0]}x{2 * WINDOW[1]}"],
                                stdout=out, stderr=subprocess.STDOUT,
                                env=dict(os.environ, RUST_LOG="info"))
    try:
        def port() -> int | None:
            assert proc.poll() is None, f"the viewer exited ({proc.returncode}):\n{log.read_text()}"
            m = re.search(r"Listening for gRPC connections on \S*:(\d+)", log.read_text())
            return m and int(m[1])
        return proc, f"rerun+http://127.0.0.1:{until('listened', deadline, log, port)}/proxy"
    except BaseException:
        proc.kill()
        proc.wait()
        raise


@contextmanager
def headless_viewer(log: pathlib.Path, deadline: float):
    """A client connected to a headless viewer ([`start_viewer`]); the viewer is killed on
    the way out."""
    proc, url = start_viewer(log, deadline)
    try:
        yield ViewerClient.connect(url)
    finally:
        proc.kill()
        proc.wait()


def pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def settled_picture(rrd: pathlib.Path, span: tuple[int, int], cursor: float,
                    log: pathlib.Path) -> bytes:
    """The headless viewer's picture of `rrd` once it has loaded `sim_time` over `span` (ns),
    with the time cursor paused at `cursor` s and two shots in a row the same pixels."""
    deadline = time.monotonic() + DEADLINE
    with headless_viewer(log, deadline) as client:
        for _ in range(ZOOM_STEPS):
            client.run_command("ui.zoom_in_ui")
        client.open(str(rrd))

        def state():
            return patient("get_state", deadline, log, client.get_state)

        def shoot():
            return patient("take_screenshot", deadline, log, client.take_screenshot)

        def loaded():
            state_now = state()
            return not state_now.loading and any(
                (t.start, t.end) == span for r in state_now.recordings for t in r.timelines
                if t.name == "sim_time") and state_now.views
        views = until(f"loaded sim_time {span} ns of {rrd.name}", deadline, log, loaded)
        assert all(not v.reports for v in views), [(v.name, v.reports) for v in views]
        client.set_time("sim_time", duration=cursor, play_state="paused")
        shot = shoot()
        while True:
            for _ in range(SETTLE_FRAMES):
                state()
            again = shoot()
            if np.array_equal(pixels(again), pixels(shot)):
                return shot
            assert time.monotonic() < deadline, "the picture never stopped changing"
            shot = again


def time_span(scenario: pathlib.Path) -> tuple[int, int]:
    """The scenario's start_time..stop_time in ns, as the viewer reports a timeline."""
    table = tomllib.loads(scenario.read_text())
    return round(table["start_time"] * 1e9), round(table["stop_time"] * 1e9)


def bless(png: pathlib.Path, picture: pathlib.Path):
    if os.environ.get("AUV_BLESS") == "1":
        picture.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(png, picture)


def test_screenshot_of_the_main_job_shows_the_plots_and_the_vehicle(tmp_path: pathlib.Path):
    rrd, png, log = tmp_path / "dive_mfc.rrd", tmp_path / "dive_mfc.png", tmp_path / "viewer.log"
    run = subprocess.run([auv_cosim(), "run", str(SCENARIO), "--rrd", str(rrd)],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    shot = settled_picture(rrd, time_span(SCENARIO), CURSOR, log)
    png.write_bytes(shot)
    problem = what_is_missing(pixels(shot))
    assert problem is None, f"{problem} in the settled picture {png}"
    bless(png, PICTURE)


def test_screenshot_of_the_sea_ensemble_shows_its_envelopes(tmp_path: pathlib.Path):
    """The ensemble recording of `montecarlo_sea` (docs/sweeps.md): one plot per recorded
    signal, each with its samples in grey and the min (orange), mean (blue) and max (red)
    envelope. The test sweeps 40 samples; `AUV_BLESS=1` sweeps the documented 200 and copies
    the picture to `harness/docs/montecarlo_sea.png`."""
    samples = 200 if os.environ.get("AUV_BLESS") == "1" else 40
    rrd, png, log = tmp_path / "sea.rrd", tmp_path / "sea.png", tmp_path / "viewer.log"
    run = subprocess.run([auv_cosim(), "sweep", str(SEA), "--samples", str(samples),
                          "--out", str(tmp_path / "sea.csv"), "--rrd", str(rrd)],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    start, stop = time_span(SEA)
    shot = settled_picture(rrd, (start, stop), stop / 1e9, log)
    png.write_bytes(shot)
    image = pixels(shot)
    height, width, _ = image.shape
    assert (width, height) == (2 * WINDOW[0], 2 * WINDOW[1]), f"size {width}x{height}"
    for name, rgb in [("min", (255, 150, 40)), ("mean", (70, 150, 255)), ("max", (235, 80, 80))]:
        assert near(image, rgb) >= 1000, f"no {name} envelope in the settled picture {png}"
    bless(png, SEA_PICTURE)
