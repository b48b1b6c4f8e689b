"""A picture of the viewer on the main job's recording (`scenarios/dive_mfc.toml`), taken
headless with software Vulkan (Debian's mesa-vulkan-drivers):

    rerun --headless --window-size 1600x1000 --screenshot-to FILE.png RECORDING.rrd

The test checks that the picture exists and shows something (not exact pixels): a 3-D view
with the yellow hull on the left, coloured plot lines on the right. `AUV_BLESS=1` copies it to
`harness/docs/dive_mfc.png`, the picture in the README (regenerate it when the blueprint
changes)."""
import os
import pathlib
import shutil
import subprocess

import numpy as np
from PIL import Image

from conftest import ROOT
from test_recording import auv_cosim

PICTURE = ROOT / "harness" / "docs" / "dive_mfc.png"
WINDOW = (1600, 1000)
ATTEMPTS = 6


def viewer() -> str:
    """The viewer binary itself: the `rerun` script on PATH runs it as a child process, which a
    timeout would leave running."""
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
    if width < WINDOW[0] or height < WINDOW[1]:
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


def test_screenshot_of_the_main_job_shows_the_plots_and_the_vehicle(tmp_path: pathlib.Path):
    rrd, png = tmp_path / "dive_mfc.rrd", tmp_path / "dive_mfc.png"
    run = subprocess.run([auv_cosim(), "run", "scenarios/dive_mfc.toml", "--rrd", str(rrd)],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    # RUST_LOG=error keeps the viewer's notices (software rasterizer, headless mode) out of the
    # picture; --port auto lets two viewers run at once. On a busy machine the software renderer
    # can miss its deadline ("Failed to render screenshot ... PollError", then it hangs) or the
    # shot comes before the recording has loaded (about one shot in two here), so several tries.
    env = dict(os.environ, RUST_LOG="error")
    problems = []
    for _ in range(ATTEMPTS):
        png.unlink(missing_ok=True)
        try:
            shot = subprocess.run([viewer(), "--headless", "--port", "auto", "--window-size",
                                   f"{WINDOW[0]}x{WINDOW[1]}", "--screenshot-to", str(png),
                                   str(rrd)], capture_output=True, text=True, env=env,
                                  timeout=120)
        except subprocess.TimeoutExpired:
            problems.append("the viewer did not finish in 120 s")
            continue
        if shot.returncode != 0 or not png.is_file():
            problems.append(f"exit {shot.returncode}, no picture: {shot.stderr[-300:]}")
            continue
        problem = what_is_missing(np.asarray(Image.open(png).convert("RGB")))
        if problem is None:
            break
        problems.append(problem)
    else:
        raise AssertionError(f"{ATTEMPTS} screenshots, none complete: {problems}")
    if os.environ.get("AUV_BLESS") == "1":
        PICTURE.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(png, PICTURE)
