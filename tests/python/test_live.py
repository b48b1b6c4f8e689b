"""Live streaming: `auv-cosim run --connect URL` and `--spawn` stream a run to a Rerun viewer
as it happens.

Each test streams a paced run (`--realtime`, so that it lasts seconds) to a headless viewer
(software Vulkan, as in test_screenshot.py), reads back through the viewer's own API
(`ViewerClient.get_state()`) that the recording's `sim_time` covers the whole run, and checks
with `ss -ltnp`, while the run streams, that every socket the run or its viewer listens on is
on loopback. Every wait is on a condition with a deadline."""
import os
import pathlib
import re
import shutil
import signal
import subprocess
import time

from rerun.experimental import ViewerClient

from conftest import ROOT
from test_recording import auv_cosim
from test_screenshot import patient, start_viewer, until, viewer

SCENARIO = "scenarios/dive_pid.toml"
STOP = 20.0  # s simulated
FACTOR = "8"  # the run takes 2.5 s of wall time at least
SPAN = (0, round(STOP * 1e9))  # sim_time of the first and the last row [ns]
DEADLINE = 300.0  # s for one test on a machine loaded with other builds
LOOPBACK = {"127.0.0.1", "[::1]", "::1"}


def listening(pids: set[int]) -> list[str]:
    """The local addresses of the TCP sockets that the processes `pids` listen on."""
    ss = shutil.which("ss")
    assert ss, "ss (Debian's iproute2) must be installed"
    out = subprocess.run([ss, "-ltnpH"], capture_output=True, text=True, check=True).stdout
    found = []
    for line in out.splitlines():
        owners = {int(p) for p in re.findall(r"pid=(\d+)", line)}
        if owners & pids:
            found.append(line.split()[3])
    return found


def host(address: str) -> str:
    return address.rsplit(":", 1)[0]


def covered(client: ViewerClient, deadline: float, log: pathlib.Path) -> bool:
    """Does a recording in the viewer have `sim_time` over the whole run?"""
    state = patient("get_state", deadline, log, client.get_state)
    return any((t.start, t.end) == SPAN for r in state.recordings for t in r.timelines
               if t.name == "sim_time")


def watch_listeners(run: subprocess.Popen, pids: set[int], deadline: float) -> set[str]:
    """The addresses `pids` and the run listen on, sampled until the run ends; fails at once
    on one that is not loopback."""
    seen = set()
    while run.poll() is None:
        for address in listening(pids | {run.pid}):
            assert host(address) in LOOPBACK, f"listening on {address}, not loopback"
            seen.add(address)
        assert time.monotonic() < deadline, "the run never ended"
        time.sleep(0.1)
    return seen


def paced_run(*args: str, **popen) -> subprocess.Popen:
    """`auv-cosim run` of the paced `dive_pid` with `args`, its stderr piped."""
    return subprocess.Popen([auv_cosim(), "run", str(ROOT / SCENARIO), "--stop", str(STOP),
                             "--realtime", FACTOR, *args],
                            stderr=subprocess.PIPE, text=True, **popen)


def test_connect_streams_the_run_and_writes_the_same_recording(tmp_path: pathlib.Path):
    log, rrd = tmp_path / "viewer.log", tmp_path / "live.rrd"
    deadline = time.monotonic() + DEADLINE
    proc, url = start_viewer(log, deadline)
    try:
        run = paced_run("--connect", url, "--rrd", str(rrd))
        seen = watch_listeners(run, {proc.pid}, deadline)
        stderr = run.stderr.read()
        assert run.wait() == 0, stderr
        assert f"streamed to {url}" in stderr, stderr
        assert "stopped streaming" not in stderr, stderr
        assert seen, "the viewer was never seen listening"
        client = ViewerClient.connect(url)
        until(f"showed sim_time {SPAN} ns", deadline, log, lambda: covered(client, deadline, log))
    finally:
        proc.kill()
        proc.wait()
    verify = subprocess.run([viewer(), "rrd", "verify", str(rrd)], capture_output=True, text=True)
    assert verify.returncode == 0, verify.stderr


def test_a_viewer_that_goes_away_costs_one_warning(tmp_path: pathlib.Path):
    log, rrd = tmp_path / "viewer.log", tmp_path / "live.rrd"
    deadline = time.monotonic() + DEADLINE
    proc, url = start_viewer(log, deadline)
    try:
        run = paced_run("--connect", url, "--rrd", str(rrd), "--csv", str(tmp_path / "live.csv"))
        client = ViewerClient.connect(url)

        def streaming():
            state = patient("get_state", deadline, log, client.get_state)
            return any(t.name == "sim_time" and t.end for r in state.recordings
                       for t in r.timelines)
        until("received rows", deadline, log, streaming)
        assert run.poll() is None, "the run ended before the viewer went away"
    finally:
        proc.kill()
        proc.wait()
    stderr = run.communicate(timeout=DEADLINE)[1]
    assert run.returncode == 0, stderr
    assert stderr.count("warning: stopped streaming to the Rerun viewer at") == 1, stderr
    assert "done: simulated to t = " in stderr, stderr
    rows = (tmp_path / "live.csv").read_text().splitlines()
    assert len(rows) == 1 + round(STOP / 0.01) + 1
    verify = subprocess.run([viewer(), "rrd", "verify", str(rrd)], capture_output=True, text=True)
    assert verify.returncode == 0, verify.stderr


def test_spawn_starts_a_loopback_viewer_and_streams_to_it(tmp_path: pathlib.Path):
    """`--spawn` runs `rerun` from PATH: here a stand-in that notes its pid and arguments and
    runs the real viewer headless."""
    bin_dir, calls, log = tmp_path / "bin", tmp_path / "calls.txt", tmp_path / "viewer.log"
    bin_dir.mkdir()
    stand_in = bin_dir / "rerun"
    stand_in.write_text(f'#!/bin/sh\necho "$$ $*" >> {calls}\n'
                        f'exec {viewer()} --headless "$@" >> {log} 2>&1\n')
    stand_in.chmod(0o755)
    assert not listening_on_port(9876), "port 9876 is taken: --spawn would reuse that viewer"
    deadline = time.monotonic() + DEADLINE
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}")
    run = paced_run("--spawn", cwd=tmp_path, env=env)
    pid = None
    try:
        def spawned():
            for line in calls.read_text().splitlines() if calls.exists() else []:
                if "--bind 127.0.0.1" in line:
                    return int(line.split()[0])
            assert run.poll() is None, run.stderr.read()
            return None
        pid = until("was spawned with --bind 127.0.0.1", deadline, log, spawned)
        seen = watch_listeners(run, {pid}, deadline)
        stderr = run.stderr.read()
        assert run.wait() == 0, stderr
        assert "streamed to rerun+http://127.0.0.1:9876/proxy" in stderr, stderr
        assert seen, "the spawned viewer was never seen listening"
        assert not list(tmp_path.glob("*.rrd")), "--spawn without --rrd wrote a file"
        client = ViewerClient.connect("rerun+http://127.0.0.1:9876/proxy")
        until(f"showed sim_time {SPAN} ns", deadline, log, lambda: covered(client, deadline, log))
    finally:
        if run.poll() is None:
            run.kill()
        if pid is not None:
            os.kill(pid, signal.SIGKILL)


def listening_on_port(port: int) -> bool:
    out = subprocess.run(["ss", "-ltnH"], capture_output=True, text=True, check=True).stdout
    return any(line.split()[3].endswith(f":{port}") for line in out.splitlines())


def test_an_unreachable_viewer_is_an_error_before_the_run(tmp_path: pathlib.Path):
    url = "rerun+http://127.0.0.1:9/proxy"
    rrd = tmp_path / "never.rrd"
    run = subprocess.run([auv_cosim(), "run", SCENARIO, "--connect", url, "--rrd", str(rrd)],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 1, run.stderr
    assert f"no Rerun viewer at {url}" in run.stderr, run.stderr
    assert not rrd.exists()
