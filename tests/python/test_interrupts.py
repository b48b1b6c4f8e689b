"""Ctrl-C in a local `auv_cosim.sweep` at each phase of a campaign: while it loads, while its
first samples run, in the middle. Each test waits on what the child reports (and on the
`gate` fixture FMU, which holds a sample at its first step until the test lets it go), never on
a sleep, and checks that the sweep raised KeyboardInterrupt with exactly the samples that had
finished as `.table`, and left no thread running.

The child installs its SIGINT handler itself: Python installs KeyboardInterrupt only when
SIGINT is not ignored at start-up, and a command started in the background of a
non-interactive shell (`bash tests/run.sh &`) inherits SIGINT ignored. A child that relied on
the default went on sweeping after the signal, and the test waited in vain."""
import os
import queue
import select
import signal
import subprocess
import sys
import threading
import time

from conftest import ROOT

MONTE_CARLO = ROOT / "scenarios/montecarlo_dive_mfc.toml"
THREADS = 2
DEADLINE = 300.0  # s for a whole child, on a loaded machine

# The child: a sweep of far more samples than the test waits for, on THREADS threads,
# reporting each phase on stdout: `loading`, `progress <done>` (the progress callback),
# `signalled <last done reported>` (its SIGINT handler, which raises KeyboardInterrupt) and
# `interrupted <samples in .table> threads <threads left over>`.
CHILD = """
import os, signal, sys, time
import numpy, pandas
import auv_cosim

seen = []


def threads_left(before):
    # A thread that pthread_join has returned for may still be listed for a moment: the
    # kernel wakes the joiner on the way out, before it takes the thread off the list. So a
    # count above `before` is looked at again until it falls, for at most 10 s; a thread that
    # still runs then is left over.
    end = time.monotonic() + 10
    while (left := len(os.listdir("/proc/self/task")) - before) > 0 and time.monotonic() < end:
        time.sleep(0.005)
    return left


def on_sigint(signum, frame):
    print(f"signalled {seen[-1] if seen else None}", flush=True)
    raise KeyboardInterrupt


def progress(done, total):
    seen.append(done)
    print(f"progress {done}", flush=True)


signal.signal(signal.SIGINT, on_sigint)
tasks = len(os.listdir("/proc/self/task"))
print("loading", flush=True)
try:
    auv_cosim.sweep(sys.argv[1], samples=800000, threads=int(sys.argv[2]), progress=progress)
except KeyboardInterrupt as e:
    samples = " ".join(str(s) for s in e.table["sample"])
    left = threads_left(tasks)
    print(f"interrupted {len(e.table)} threads {left} samples {samples}", flush=True)
    sys.exit(0)
print("finished", flush=True)
"""

# An instance of the gate fixture beside the campaign's own, with its two descriptors.
GATE = """
[instances.gate]
fmu = "{fmu}"

[instances.gate.parameters]
gate_fd = {gate}
arrive_fd = {arrive}
"""


class Child:
    """The child sweeping `scenario`: its stdout lines come through a queue, read against a
    deadline; its stderr goes to a file (a pipe nobody reads could fill up and block it)."""

    def __init__(self, scenario, tmp_path, pass_fds=()):
        self.log = tmp_path / "child.log"
        with self.log.open("w") as log:
            self.proc = subprocess.Popen([sys.executable, "-c", CHILD, str(scenario), str(THREADS)],
                                         cwd=ROOT, stdout=subprocess.PIPE, stderr=log, text=True,
                                         pass_fds=pass_fds)
        self.deadline = time.monotonic() + DEADLINE
        self.lines = []
        self.queue = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            self.queue.put(line.strip())
        self.queue.put(None)

    def next_line(self):
        """The next line; None once the child's output has ended. Fails at the deadline."""
        try:
            line = self.queue.get(timeout=max(self.deadline - time.monotonic(), 0))
        except queue.Empty:
            self.proc.kill()
            raise AssertionError(f"the child said {self.lines} and then nothing in time:\n"
                                 f"{self.log.read_text()}") from None
        if line is not None:
            self.lines.append(line)
        return line

    def until(self, prefix):
        """Lines up to the first that starts with `prefix`; that one, split into words."""
        while (line := self.next_line()) is not None:
            if line.startswith(prefix):
                return line.split()
        raise AssertionError(f"the child said {self.lines} and ended:\n{self.log.read_text()}")

    def interrupt(self):
        self.proc.send_signal(signal.SIGINT)

    def finish(self):
        """The `interrupted` line's (samples finished, threads left, their sample numbers)."""
        words = self.until("interrupted")
        assert self.next_line() is None, self.lines
        assert self.proc.wait(timeout=max(self.deadline - time.monotonic(), 1)) == 0, self.log.read_text()
        return int(words[1]), int(words[3]), [int(s) for s in words[5:]]


def wait_for_reader(fifo, child):
    """Our write end of `fifo`, once the child has opened it for reading (the open succeeds
    only then)."""
    while True:
        try:
            return os.open(fifo, os.O_WRONLY | os.O_NONBLOCK)
        except OSError:
            assert child.proc.poll() is None, f"the child ended: {child.log.read_text()}"
            assert time.monotonic() < child.deadline, "the child never opened the scenario"
            time.sleep(0.01)


def test_ctrl_c_while_the_campaign_loads_stops_it_before_any_sample(tmp_path):
    # The scenario is a named pipe: loading blocks on reading it until the test writes it,
    # after the signal has been handled.
    fifo = tmp_path / "campaign.toml"
    os.mkfifo(fifo)
    child = Child(fifo, tmp_path)
    try:
        child.until("loading")
        writer = wait_for_reader(fifo, child)
        child.interrupt()
        assert child.until("signalled") == ["signalled", "None"], child.lines
        os.write(writer, MONTE_CARLO.read_bytes())
        os.close(writer)
        done, threads_left, samples = child.finish()
    finally:
        child.proc.kill()
    assert (done, threads_left, samples) == (0, 0, []), child.lines
    assert not any(line.startswith("progress") for line in child.lines), child.lines


def gated_campaign(tmp_path, fixture_fmu, gate_values):
    """The Monte Carlo campaign with a gate instance, whose gate_fd takes `gate_values` in turn
    (a grid: sample i gets value i mod len); the pipes the gate reads and writes."""
    gate_r, gate_w = os.pipe()
    arrive_r, arrive_w = os.pipe()
    fd = {"gate": gate_r, None: -1}
    grid = ", ".join(str(fd[v]) for v in gate_values)
    text = (MONTE_CARLO.read_text()
            + GATE.format(fmu=fixture_fmu("gate"), gate=-1, arrive=arrive_w)
            + f'\n[[sweep.vary]]\nset = "gate.gate_fd"\ngrid = [{grid}]\n')
    scenario = tmp_path / "gated.toml"
    scenario.write_text(text)
    return scenario, (gate_r, gate_w), (arrive_r, arrive_w)


def wait_for_arrivals(arrive_r, n, child):
    """Block until `n` samples stand at the gate."""
    got = 0
    while got < n:
        ready, _, _ = select.select([arrive_r], [], [], max(child.deadline - time.monotonic(), 0))
        byte = os.read(arrive_r, 1) if ready else b""
        assert byte, (f"{got} of {n} samples reached the gate; the child said {child.lines}:\n"
                      f"{child.log.read_text()}")
        got += 1


def run_gated(tmp_path, fixture_fmu, gate_values, before):
    """Start the gated campaign, wait until THREADS samples stand at the gate, with the
    progress report `before` seen, send SIGINT, open the gate once the handler has run, and
    return what the child reports."""
    scenario, (gate_r, gate_w), (arrive_r, arrive_w) = gated_campaign(tmp_path, fixture_fmu, gate_values)
    child = Child(scenario, tmp_path, pass_fds=(gate_r, arrive_w))
    os.close(gate_r)
    os.close(arrive_w)
    try:
        wait_for_arrivals(arrive_r, THREADS, child)
        child.until(f"progress {before}")
        child.interrupt()
        assert child.until("signalled") == ["signalled", str(before)], child.lines
        os.close(gate_w)
        return child.finish()
    finally:
        child.proc.kill()
        os.close(arrive_r)


def test_ctrl_c_during_the_first_samples_lets_them_finish_and_starts_no_other(tmp_path, fixture_fmu):
    # Every sample waits at its first step: both threads' first samples are running.
    done, threads_left, samples = run_gated(tmp_path, fixture_fmu, ["gate"], before=0)
    assert (done, threads_left, samples) == (THREADS, 0, list(range(THREADS)))


def test_ctrl_c_mid_campaign_keeps_every_finished_sample(tmp_path, fixture_fmu):
    # Samples 0..5 run through; 6 and 7 (one per thread) wait at the gate.
    free = 6
    done, threads_left, samples = run_gated(tmp_path, fixture_fmu, [None] * free + ["gate"] * THREADS,
                                            before=free)
    assert (done, threads_left, samples) == (free + THREADS, 0, list(range(free + THREADS)))
