//! The signal rule of `auv-cosim run` and `sweep` (src/cli/interrupt.rs, docs/cli.md) under
//! coreutils `timeout -s INT`, which signals the child and then its whole process group: a
//! burst of two SIGINTs within microseconds. At start-up (the scenario is a named pipe the
//! run blocks on), mid-run (the gate fixture holds a step) and at the end (the gate holds
//! fmi2Terminate, just before the files are finished), 20 times each; every `.rrd` left is
//! checked with `rerun rrd verify` (the test fails without the rerun CLI).
//!
//! The test sends SIGINT to `timeout` itself, which passes it on exactly as on expiry (child,
//! then group), so the burst lands in a phase the test chose rather than at a time it
//! guessed. Every wait is on a condition with a deadline: the reader of the pipe, the gate's
//! arrival byte, the line the handler writes.

use super::*;
use std::io::{BufRead, BufReader, Write};
use std::os::fd::RawFd;
use std::os::unix::fs::OpenOptionsExt;
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::Path;
use std::process::Child;
use std::sync::mpsc;

/// Runs per phase.
const RUNS: usize = 20;
/// For one child, on a loaded machine.
const DEADLINE: Duration = Duration::from_secs(120);
/// How often a wait for a line of stderr looks at the processes meanwhile.
const POLL: Duration = Duration::from_millis(50);
/// The start of the line the handler writes for the first SIGINT.
const HANDLED: &str = "auv-cosim: SIGINT: stopping";
/// The same for a first SIGTERM.
const HANDLED_TERM: &str = "auv-cosim: SIGTERM: stopping";

/// A pipe whose two ends are closed on exec (`keep` opens one for our child).
fn pipe() -> (RawFd, RawFd) {
    let mut fds = [0; 2];
    // SAFETY: pipe2 fills the two descriptors we pass.
    assert_eq!(unsafe { libc::pipe2(fds.as_mut_ptr(), libc::O_CLOEXEC) }, 0);
    (fds[0], fds[1])
}

fn close(fd: RawFd) {
    // SAFETY: closing a descriptor this test opened.
    unsafe { libc::close(fd) };
}

/// Can `fd` be read within `deadline`?
fn readable(fd: RawFd, deadline: Instant) -> bool {
    let left = deadline.saturating_duration_since(Instant::now());
    let mut p = libc::pollfd {
        fd,
        events: libc::POLLIN,
        revents: 0,
    };
    // SAFETY: poll on one pollfd we own.
    unsafe { libc::poll(&mut p, 1, left.as_millis() as libc::c_int) > 0 }
}

/// Let one run through the gate (a run that has ended reads nothing: its write fails, unheeded).
fn open_gate(fd: RawFd) {
    // SAFETY: write of one byte we own.
    unsafe { libc::write(fd, b"x".as_ptr().cast(), 1) };
}

/// `cmd` with the default action for the signals under test (a test runner started in the
/// background of a shell inherits SIGINT ignored, and `auv-cosim` keeps an inherited SIG_IGN)
/// and with `inherit` left open across exec.
fn prepared(mut cmd: Command, inherit: Vec<RawFd>) -> Command {
    // SAFETY: only async-signal-safe calls (signal, fcntl) between fork and exec.
    unsafe {
        cmd.pre_exec(move || {
            for s in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
                libc::signal(s, libc::SIG_DFL);
            }
            for &fd in &inherit {
                if libc::fcntl(fd, libc::F_SETFD, 0) != 0 {
                    return Err(std::io::Error::last_os_error());
                }
            }
            Ok(())
        });
    }
    cmd
}

/// `auv-cosim ARGS`, under `timeout -s INT` (long enough never to expire) or alone, its stderr
/// read line by line on a thread of its own.
struct Timed {
    child: Child,
    lines: mpsc::Receiver<String>,
    said: Vec<String>,
    deadline: Instant,
}

impl Timed {
    fn start(args: &[&str], inherit: Vec<RawFd>) -> Self {
        let mut cmd = Command::new("timeout");
        cmd.args(["-s", "INT", "3600", env!("CARGO_BIN_EXE_auv-cosim")]);
        Self::spawn(cmd, args, inherit)
    }

    fn alone(args: &[&str], inherit: Vec<RawFd>) -> Self {
        Self::spawn(Command::new(env!("CARGO_BIN_EXE_auv-cosim")), args, inherit)
    }

    fn spawn(mut cmd: Command, args: &[&str], inherit: Vec<RawFd>) -> Self {
        cmd.args(args)
            .current_dir(scratch())
            .stdout(Stdio::null())
            .stderr(Stdio::piped());
        let mut child = prepared(cmd, inherit)
            .spawn()
            .expect("coreutils `timeout` is needed for this test");
        let err = child.stderr.take().unwrap();
        let (tx, lines) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(err).lines().map_while(Result::ok) {
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        Timed {
            child,
            lines,
            said: Vec::new(),
            deadline: Instant::now() + DEADLINE,
        }
    }

    /// SIGINT to `timeout`, which sends it to `auv-cosim` and then to their process group.
    fn interrupt(&self) {
        self.signal(libc::SIGINT);
    }

    /// `signal` to our child (`timeout`, or `auv-cosim` alone).
    fn signal(&self, signal: i32) {
        // SAFETY: kill(2) on our own child's pid.
        assert_eq!(unsafe { libc::kill(self.child.id() as i32, signal) }, 0);
    }

    /// Our child and its children as `ps` sees them (state, signal masks), for a failure's
    /// message.
    fn processes(&self) -> String {
        let pid = self.child.id().to_string();
        let out = Command::new("ps")
            .args([
                "-o",
                "pid,ppid,pgid,stat,wchan:24,pending,blocked,ignored,caught,args",
            ])
            .args(["--pid", &pid, "--ppid", &pid])
            .output();
        out.map_or_else(
            |e| format!("ps: {e}"),
            |o| String::from_utf8_lossy(&o.stdout).into_owned(),
        )
    }

    /// Wait for the gate's byte on `fd`: a run (or sample) has arrived.
    fn arrival(&mut self, fd: RawFd) {
        let mut b = 0u8;
        // SAFETY: read of one byte into a byte we own.
        if !readable(fd, self.deadline)
            || unsafe { libc::read(fd, (&mut b as *mut u8).cast(), 1) } != 1
        {
            let _ = self.child.kill();
            self.said.extend(self.lines.try_iter());
            panic!("nothing reached the gate in time; stderr: {:#?}", self.said);
        }
    }

    /// Wait for a line of stderr that starts with `prefix`.
    fn until(&mut self, prefix: &str) -> String {
        self.until_any(&[prefix])
    }

    /// Wait for a line of stderr that starts with `prefix`; `None` when, instead, `timeout`
    /// ended with status 130 before anything was written to stderr (see
    /// [`a_burst_of_sigint_at_start_up_writes_no_file_and_says_so`]), whether its command
    /// ended too (stderr closed) or still runs (stderr open: it is killed here).
    fn until_or_silent_130(&mut self, prefix: &str) -> Option<String> {
        let left_behind = std::cell::Cell::new(false);
        let silent = |t: &mut Self| {
            left_behind.set(t.said.is_empty() && t.timeout_left_its_command());
            left_behind.get()
        };
        match self.next_line_starting(&[prefix], silent) {
            Ok(line) => return Some(line),
            Err(mpsc::RecvTimeoutError::Disconnected) if self.said.is_empty() => {}
            Err(mpsc::RecvTimeoutError::Timeout) if left_behind.get() => {}
            Err(_) => self.no_line(&[prefix]),
        }
        let status = self.child.wait().unwrap();
        if left_behind.get() {
            // SAFETY: kill(2) of the process group `timeout` made for itself and its command;
            // the command left in it keeps the group's id from being reused.
            unsafe { libc::kill(-(self.child.id() as i32), libc::SIGKILL) };
        }
        if status.code() == Some(130) {
            return None;
        }
        panic!("stderr closed with nothing on it; child: {status:?}");
    }

    /// Whether `timeout` has ended while a process of its group (its command) still runs.
    fn timeout_left_its_command(&mut self) -> bool {
        if self.child.try_wait().unwrap().is_none() {
            return false;
        }
        // SAFETY: signal 0 only asks whether the group (`timeout`'s own, now reaped) still
        // has a process.
        unsafe { libc::kill(-(self.child.id() as i32), 0) == 0 }
    }

    /// Wait for a line of stderr that starts with one of `prefixes`.
    fn until_any(&mut self, prefixes: &[&str]) -> String {
        self.next_line_starting(prefixes, |_| false)
            .unwrap_or_else(|_| self.no_line(prefixes))
    }

    /// The first line of stderr, before the deadline, that starts with one of `prefixes` (every
    /// line read goes to `said`); the channel's error when stderr closed, or when time ran out
    /// or `give_up` (asked whenever no line has come for [`POLL`]) said so first.
    fn next_line_starting(
        &mut self,
        prefixes: &[&str],
        give_up: impl Fn(&mut Self) -> bool,
    ) -> Result<String, mpsc::RecvTimeoutError> {
        loop {
            let left = self.deadline.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left.min(POLL)) {
                Ok(line) => {
                    self.said.push(line.clone());
                    if prefixes.iter().any(|p| line.starts_with(p)) {
                        return Ok(line);
                    }
                }
                Err(mpsc::RecvTimeoutError::Timeout) if left > POLL && !give_up(self) => {}
                Err(e) => return Err(e),
            }
        }
    }

    /// Fail: no line with one of `prefixes` came; says what stderr had and what the processes are.
    fn no_line(&mut self, prefixes: &[&str]) -> ! {
        let ps = self.processes();
        let ended = self.child.try_wait();
        let _ = self.child.kill();
        panic!(
            "no line {prefixes:?} in time; stderr: {:#?}\nchild: {ended:?}\n{ps}",
            self.said
        );
    }

    /// The exit code and every line of stderr.
    fn finish(self) -> (Option<i32>, Vec<String>) {
        let (status, said) = self.wait();
        (status.code(), said)
    }

    /// The exit status and every line of stderr.
    fn wait(mut self) -> (std::process::ExitStatus, Vec<String>) {
        while self.child.try_wait().unwrap().is_none() {
            if Instant::now() > self.deadline {
                let _ = self.child.kill();
                panic!("the run did not end in time; stderr: {:#?}", self.said);
            }
            if let Ok(line) = self.lines.recv_timeout(Duration::from_millis(100)) {
                self.said.push(line);
            }
        }
        let status = self.child.wait().unwrap();
        self.said.extend(self.lines.iter());
        (status, self.said)
    }
}

/// `plant_stern_step` with a gate instance (`gate` parameters given as TOML lines).
fn gated_scenario(dir: &Path, gate: &str) -> PathBuf {
    let text =
        std::fs::read_to_string(package::workspace_root().join("scenarios/plant_stern_step.toml"))
            .unwrap();
    let p = dir.join("gated.toml");
    std::fs::write(
        &p,
        format!(
            "{text}\n[instances.gate]\nfmu = \"{}\"\n\n[instances.gate.parameters]\ntimeout = 300.0\n{gate}\n",
            fixture_fmu("gate").display()
        ),
    )
    .unwrap();
    p
}

/// A gated run of plant_stern_step to `--stop 2` under `timeout`: wait until the gate holds it,
/// send the burst, open the gate once the handler has spoken; the exit code, stderr and the
/// CSV's rows.
fn gated_run(dir: &Path, gate: &str) -> (Option<i32>, Vec<String>, usize) {
    let (rrd, csv) = (dir.join("run.rrd"), dir.join("run.csv"));
    let (status, said) = gated(dir, gate, Timed::start, |run| {
        run.interrupt();
        run.until(HANDLED);
    });
    (status.code(), said, finished_files(&csv, &rrd).1.len())
}

/// Start the gated run (`start`: under `timeout` or alone), wait until the gate holds it, call
/// `signal`, open the gate; the exit status and stderr.
fn gated(
    dir: &Path,
    gate: &str,
    start: fn(&[&str], Vec<RawFd>) -> Timed,
    signal: impl FnOnce(&mut Timed),
) -> (std::process::ExitStatus, Vec<String>) {
    std::fs::create_dir_all(dir).unwrap();
    let (gate_r, gate_w) = pipe();
    let (arrive_r, arrive_w) = pipe();
    let sc = gated_scenario(
        dir,
        &format!("gate_fd = {gate_r}\narrive_fd = {arrive_w}\n{gate}"),
    );
    let (rrd, csv) = (dir.join("run.rrd"), dir.join("run.csv"));
    let mut run = start(
        &args!["run", sc, "--stop", "2", "--rrd", rrd, "--csv", csv],
        vec![gate_r, arrive_w],
    );
    close(gate_r);
    close(arrive_w);
    run.arrival(arrive_r);
    signal(&mut run);
    open_gate(gate_w);
    let out = run.wait();
    close(gate_w);
    close(arrive_r);
    out
}

/// `timeout` itself ends with status 130, silently, when SIGINT reaches it or its forked child
/// before that child has exec'd the command (its handler's `_exit(128 + sig)`). About one
/// iteration in a hundred ended that way in CI and stress runs: `timeout` a zombie with status
/// 130 whose blocked mask was SIGINT alone (as inside its SIGINT handler), stderr empty,
/// although the test signals only once the run has opened its scenario. Once its `auv-cosim`
/// was gone too; once it still ran, orphaned, holding stderr open. No path of `auv-cosim`
/// exits with 130 without a line on stderr, and one killed by the signal would make `timeout`
/// die by it, so such an iteration says nothing about `auv-cosim`: its process group is
/// killed, and it is run again, at most twice, and says so on stdout.
#[test]
fn a_burst_of_sigint_at_start_up_writes_no_file_and_says_so() {
    let mut silent = 0;
    for k in 0..RUNS + 2 {
        if k - silent == RUNS {
            break;
        }
        let dir = scratch().join(format!("signals-start/{k}"));
        std::fs::create_dir_all(&dir).unwrap();
        // The scenario is a named pipe: the run blocks reading it until the test writes it.
        let fifo = dir.join("plant.toml");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        // SAFETY: mkfifo on a path we own.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0);
        let (rrd, csv) = (dir.join("run.rrd"), dir.join("run.csv"));
        // Files of an earlier run keep their content.
        std::fs::write(&rrd, "earlier").unwrap();
        std::fs::write(&csv, "earlier").unwrap();
        let mut run = Timed::start(&args!["run", fifo, "--rrd", rrd, "--csv", csv], Vec::new());
        // Our end opens (without blocking) only once the run has the pipe open for reading.
        let mut writer = loop {
            match std::fs::OpenOptions::new()
                .write(true)
                .custom_flags(libc::O_NONBLOCK)
                .open(&fifo)
            {
                Ok(f) => break f,
                Err(_) => {
                    assert!(run.child.try_wait().unwrap().is_none(), "the run ended");
                    assert!(
                        Instant::now() < run.deadline,
                        "the run never read its scenario"
                    );
                    std::thread::sleep(Duration::from_millis(10));
                }
            }
        };
        run.interrupt();
        if run.until_or_silent_130(HANDLED).is_none() {
            silent += 1;
            println!("iteration {k}: timeout ended with 130 and no output; run again");
            assert!(
                silent <= 2,
                "timeout ended silently with 130 {silent} times"
            );
            continue;
        }
        let text = std::fs::read(package::workspace_root().join("scenarios/plant_stern_step.toml"))
            .unwrap();
        writer.write_all(&text).unwrap();
        drop(writer);
        let (code, said) = run.finish();
        assert_eq!(code, Some(130), "{said:#?}");
        assert!(
            said.iter()
                .any(|l| l == "interrupted by SIGINT before the run started: no files written"),
            "{said:#?}"
        );
        assert_eq!(std::fs::read_to_string(&rrd).unwrap(), "earlier");
        assert_eq!(std::fs::read_to_string(&csv).unwrap(), "earlier");
    }
}

/// `RUNS` gated runs (`gate`) in `signals-<phase>/<k>` under a burst: each exits with `code`,
/// with `rows` rows in both files finished and a stderr that `said_so` accepts.
fn bursts(phase: &str, gate: &str, code: i32, rows: usize, said_so: impl Fn(&[String]) -> bool) {
    for k in 0..RUNS {
        let dir = scratch().join(format!("signals-{phase}/{k}"));
        let (status, said, written) = gated_run(&dir, gate);
        assert_eq!(status, Some(code), "{said:#?}");
        assert_eq!(written, rows, "{said:#?}");
        assert!(said_so(&said), "{said:#?}");
    }
}

#[test]
fn a_burst_of_sigint_mid_run_stops_it_with_both_files_finished() {
    // The gate holds the step from t = 1 s: rows 0 .. 1 s are written, the next is not.
    bursts("mid", "at = 1.0", 130, 101, |said| {
        said.iter()
            .find(|l| l.starts_with("interrupted by SIGINT: "))
            .is_some_and(|s| s.contains("simulated to t = 1 s"))
    });
}

#[test]
fn a_burst_of_sigint_at_the_end_lets_the_run_finish_its_files() {
    // The gate holds fmi2Terminate: every row is written, the files are not yet finished.
    bursts("end", "at_terminate = 1", 0, 201, |said| {
        said.iter()
            .any(|l| l.starts_with("done: simulated to t = 2 s"))
    });
}

#[test]
fn sigint_then_sigterm_at_once_is_one_request() {
    let dir = scratch().join("signals-int-term");
    // The kernel may deliver the two to two threads at once: the first handled is the request.
    let mut first = None;
    let (status, said) = gated(&dir, "at = 1.0", Timed::alone, |run| {
        run.signal(libc::SIGINT);
        run.signal(libc::SIGTERM);
        first = Some(run.until_any(&[HANDLED, HANDLED_TERM]));
    });
    let (line, code) = match first.as_deref() {
        Some(l) if l.starts_with(HANDLED) => ("interrupted by SIGINT", 130),
        _ => ("interrupted by SIGTERM", 143),
    };
    assert_eq!(status.code(), Some(code), "{said:#?}");
    assert!(said.iter().any(|l| l.starts_with(line)), "{said:#?}");
    assert_eq!(
        said.iter()
            .filter(|l| l.starts_with("auv-cosim: SIG"))
            .count(),
        1,
        "one request, one line: {said:#?}"
    );
    let (_, rows) = finished_files(&dir.join("run.csv"), &dir.join("run.rrd"));
    assert_eq!(rows.len(), 101);
}

#[test]
fn a_second_signal_a_second_after_the_first_ends_the_process_at_once() {
    let dir = scratch().join("signals-again");
    let (status, said) = gated(&dir, "at = 1.0", Timed::alone, |run| {
        run.signal(libc::SIGINT);
        run.until(HANDLED);
        // The user asking again: later than the burst interval after the first was handled.
        // The gate still holds the run, so only the signal can end it.
        std::thread::sleep(Duration::from_millis(1500));
        run.signal(libc::SIGINT);
        assert!(
            run.child.wait().unwrap().signal() == Some(libc::SIGINT),
            "the second SIGINT did not end the process by SIGINT"
        );
    });
    assert_eq!(status.signal(), Some(libc::SIGINT), "{said:#?}");
    assert!(
        !said.iter().any(|l| l.starts_with("interrupted by")),
        "no summary after the forced exit: {said:#?}"
    );
}

#[test]
fn a_burst_of_sigint_mid_sweep_writes_every_finished_sample() {
    let dir = scratch().join("signals-sweep");
    std::fs::create_dir_all(&dir).unwrap();
    let (gate_r, gate_w) = pipe();
    let (arrive_r, arrive_w) = pipe();
    // Samples 0..5 run through; 6 and 7 (one per thread) wait at the gate.
    let text = std::fs::read_to_string(
        package::workspace_root().join("scenarios/montecarlo_dive_mfc.toml"),
    )
    .unwrap();
    let sc = dir.join("gated.toml");
    std::fs::write(
        &sc,
        format!(
            "{text}\n[instances.gate]\nfmu = \"{}\"\n\n[instances.gate.parameters]\ntimeout = 300.0\n\
             arrive_fd = {arrive_w}\n\n[[sweep.vary]]\nset = \"gate.gate_fd\"\n\
             grid = [-1, -1, -1, -1, -1, -1, {gate_r}, {gate_r}]\n",
            fixture_fmu("gate").display()
        ),
    )
    .unwrap();
    let (out, rrd) = (dir.join("table.csv"), dir.join("ensemble.rrd"));
    let mut run = Timed::start(
        &args![
            "sweep",
            sc,
            "--samples",
            "800",
            "--threads",
            "2",
            "--out",
            out,
            "--rrd",
            rrd
        ],
        vec![gate_r, arrive_w],
    );
    close(gate_r);
    close(arrive_w);
    for _ in 0..2 {
        run.arrival(arrive_r);
    }
    run.interrupt();
    run.until(HANDLED);
    open_gate(gate_w);
    open_gate(gate_w);
    let (code, said) = run.finish();
    close(gate_w);
    close(arrive_r);
    assert_eq!(code, Some(130), "{said:#?}");
    let (header, rows) = read_fields(&out);
    let samples: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(header[0], "sample");
    assert_eq!(samples, ["0", "1", "2", "3", "4", "5", "6", "7"]);
    assert!(
        said.iter()
            .any(|l| l.starts_with("interrupted by SIGINT: 8 of 800 samples")),
        "{said:#?}"
    );
    assert!(rerun_verify(&rrd), "rerun rrd verify {}", rrd.display());
}
