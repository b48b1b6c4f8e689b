//! An FMU in a child process of its own: [`Isolated`] is a [`Simulator`] that forwards every
//! call to `auv-fmu-host` (the [`host`] program), which loads the FMU with the in-process
//! importer and answers over a pair of pipes.
//!
//! Why a child: a third-party FMU that segfaults, aborts or never returns takes its process
//! with it. In a child, a crash is an [`FmiError`] naming the instance, the call and the signal
//! ([`Failure::Died`]), and a call that outlives its wall-clock limit (`call_timeout`) gets the
//! child killed and is [`Failure::TimedOut`]; the master goes on to finish its files, and a
//! sweep starts a fresh child for its next sample. Why pipes: they need no shared-memory setup
//! or cleanup, a dead peer is seen at once (end of file, `EPIPE`), and `poll` gives the
//! per-call deadline; docs/performance.md says what a round trip costs. Values cross as bits
//! (`codec`), so an isolated run is bit-identical to an in-process one. The child is started
//! with `posix_spawn`/`exec` (std's `Command`), never a bare `fork`, so a multi-threaded master
//! (Python, sweep threads) is safe, and in a process group of its own, so a Ctrl-C at the
//! terminal reaches only the master, which ends the run in order.

mod codec;
pub mod host;

use super::{Failure, FmiError, Simulator, StepOutcome};
use crate::model_description::Wire;
use anyhow::{bail, Context, Result};
use codec::{Body, Frame, ERR, OK};
use std::io;
use std::os::fd::{AsRawFd, RawFd};
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// The version of the frames: a host that answers another is refused at start.
const PROTOCOL: u32 = 1;

/// The host program's file name.
pub const HOST_NAME: &str = "auv-fmu-host";
/// An environment variable naming the host program, before any place is searched.
pub const HOST_ENV: &str = "AUV_FMU_HOST";
/// The per-call wall-clock limit when neither the scenario nor an option sets one \[s\].
pub const DEFAULT_CALL_TIMEOUT: f64 = 60.0;

/// A call limit is a positive, finite number of seconds; the error completes "call_timeout …".
pub fn check_call_timeout(t: f64) -> Result<(), String> {
    if t.is_finite() && t > 0.0 && t <= 1e9 {
        Ok(())
    } else {
        Err(format!("= {t}: must be a positive number of seconds"))
    }
}

/// The requests (the first byte of a request's body).
mod op {
    pub const SET_DEBUG: u8 = 1;
    pub const SETUP: u8 = 2;
    pub const ENTER: u8 = 3;
    pub const EXIT: u8 = 4;
    pub const STEP: u8 = 5;
    pub const TERMINATE: u8 = 6;
    pub const RESET: u8 = 7;
    pub const GET_NUMBERS: u8 = 8;
    pub const SET_NUMBERS: u8 = 9;
    pub const SET_STRING: u8 = 10;
    pub const GET_STRING: u8 = 11;
    pub const SAVE: u8 = 12;
    pub const RESTORE: u8 = 13;
    pub const DERIVATIVE: u8 = 14;
}

/// The host program: `$AUV_FMU_HOST`, else the first `auv-fmu-host` found beside the running
/// executable, in `packaged` (the Python package's FMU directory) or in the clone's
/// `target/fmu` (where `auv-cosim package` puts it). None is an error naming every place.
pub fn find_host(packaged: Option<&Path>) -> Result<PathBuf> {
    if let Some(p) = std::env::var_os(HOST_ENV) {
        let p = PathBuf::from(p);
        if !p.is_file() {
            bail!("{HOST_ENV}={} is not a file", p.display());
        }
        return Ok(p);
    }
    let beside = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(Path::to_path_buf));
    let places: Vec<PathBuf> = [beside, packaged.map(Path::to_path_buf)]
        .into_iter()
        .flatten()
        .chain([crate::package::fmu_dir()])
        .collect();
    if let Some(dir) = places.iter().find(|d| d.join(HOST_NAME).is_file()) {
        return Ok(dir.join(HOST_NAME));
    }
    let looked: Vec<String> = places.iter().map(|d| d.display().to_string()).collect();
    bail!(
        "cannot run an FMU in a child process: no {HOST_NAME} in {} and {HOST_ENV} is not set \
         (`auv-cosim package` builds it into target/fmu)",
        looked.join(", ")
    )
}

/// How a request was lost.
enum Lost {
    /// The deadline passed.
    Timeout,
    /// The child closed its end (it died) or the pipe failed.
    Closed,
    /// The child answered something that is not a frame.
    Garbled,
}

/// One instance in a child process.
pub struct Isolated {
    name: String,
    child: Child,
    requests: Option<ChildStdin>,
    answers: ChildStdout,
    limit: Duration,
    fmi3: bool,
    /// Once the child is gone, how it went: every later call fails the same way.
    gone: Option<Failure>,
    buf: Vec<u8>,
}

impl Isolated {
    /// Start `host` on the FMU at `fmu` (FMI 3.0 when `fmi3`, for the names of calls) and
    /// instantiate it as `name`; `limit` bounds every call, loading included.
    pub fn spawn(
        host: &Path,
        fmu: &Path,
        name: &str,
        debug_logging: bool,
        fmi3: bool,
        limit: Duration,
    ) -> Result<Self> {
        let mut child = Command::new(host)
            .arg(fmu)
            .arg(name)
            .arg(if debug_logging { "1" } else { "0" })
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .process_group(0)
            .spawn()
            .with_context(|| format!("cannot start {}", host.display()))?;
        let requests = child.stdin.take().expect("piped");
        let answers = child.stdout.take().expect("piped");
        for fd in [requests.as_raw_fd(), answers.as_raw_fd()] {
            set_nonblocking(fd).context("making the host's pipes non-blocking")?;
        }
        let mut me = Self {
            name: name.to_string(),
            child,
            requests: Some(requests),
            answers,
            limit,
            fmi3,
            gone: None,
            buf: Vec::new(),
        };
        me.hello(host, fmu)?;
        Ok(me)
    }

    /// The host's first answer: its protocol, or why it could not load the FMU.
    fn hello(&mut self, host: &Path, fmu: &Path) -> Result<()> {
        let deadline = Instant::now() + self.limit;
        let mut buf = std::mem::take(&mut self.buf);
        if let Err(lost) = recv(self.answers.as_raw_fd(), &mut buf, deadline) {
            let failure = self.lose(lost);
            bail!(
                "instance '{}': {} did not start on {}: {}",
                self.name,
                host.display(),
                fmu.display(),
                describe(&failure)
            );
        }
        let mut b = Body::new(&buf[4..]);
        match (b.u8(), b.u32()) {
            (Ok(OK), Ok(PROTOCOL)) => {}
            (Ok(OK), Ok(p)) => bail!(
                "{} speaks protocol {p}, this master {PROTOCOL}: rebuild it (`auv-cosim package`)",
                host.display()
            ),
            (Ok(ERR), _) => {
                let mut b = Body::new(&buf[5..]);
                bail!("{}", b.str().unwrap_or_default())
            }
            _ => bail!("{} answered something else than a hello", host.display()),
        }
        self.buf = buf;
        Ok(())
    }

    /// The FMI function a request stands for (`wire` for get and set), as errors name it.
    fn call_name(&self, op: u8, wire: Option<Wire>) -> &'static str {
        let v = if self.fmi3 { "fmi3" } else { "fmi2" };
        let what = match op {
            op::SET_DEBUG => "SetDebugLogging",
            op::SETUP if self.fmi3 => "EnterInitializationMode",
            op::SETUP => "SetupExperiment",
            op::ENTER => "EnterInitializationMode",
            op::EXIT => "ExitInitializationMode",
            op::STEP => "DoStep",
            op::TERMINATE => "Terminate",
            op::RESET => "Reset",
            op::GET_NUMBERS | op::SET_NUMBERS => {
                let dir = if op == op::GET_NUMBERS { "Get" } else { "Set" };
                let ty = match (wire, self.fmi3) {
                    (Some(Wire::Float64), false) => "Real".to_string(),
                    (Some(Wire::Int32), false) => "Integer".to_string(),
                    (Some(w), _) => format!("{w:?}"),
                    (None, _) => "*".to_string(),
                };
                return codec::intern(format!("{v}{dir}{ty}"));
            }
            op::SET_STRING => "SetString",
            op::GET_STRING => "GetString",
            op::SAVE => "GetFMUState",
            op::RESTORE => "SetFMUState",
            _ => "GetDirectionalDerivative",
        };
        codec::intern(format!("{v}{what}"))
    }

    /// Send request `op` (its arguments written by `args`), wait for the answer and read it
    /// with `read`. A child that dies or overruns the limit fails this call and every later one.
    fn call<R>(
        &mut self,
        op: u8,
        wire: Option<Wire>,
        args: impl FnOnce(&mut Frame),
        read: impl FnOnce(&mut Body) -> io::Result<R>,
    ) -> Result<R, FmiError> {
        if let Some(f) = self.gone.clone() {
            return Err(self.error(op, wire, f));
        }
        let mut frame = Frame::new(std::mem::take(&mut self.buf), op);
        args(&mut frame);
        let deadline = Instant::now() + self.limit;
        let fd = self.requests.as_ref().map_or(-1, |r| r.as_raw_fd());
        let mut buf = match send(fd, frame.finish(), deadline) {
            Ok(()) => frame.0,
            Err(lost) => return Err(self.lost(op, wire, lost)),
        };
        if let Err(lost) = recv(self.answers.as_raw_fd(), &mut buf, deadline) {
            return Err(self.lost(op, wire, lost));
        }
        let mut b = Body::new(&buf[4..]);
        let answer = match b.u8() {
            Ok(OK) => read(&mut b).map(Ok),
            Ok(ERR) => codec::error(&mut b).map(Err),
            _ => Err(io::Error::from(io::ErrorKind::InvalidData)),
        };
        self.buf = buf;
        match answer {
            Ok(r) => r,
            Err(_) => Err(self.lost(op, wire, Lost::Garbled)),
        }
    }

    fn error(&self, op: u8, wire: Option<Wire>, failure: Failure) -> FmiError {
        FmiError {
            instance: self.name.clone(),
            call: self.call_name(op, wire),
            failure,
            message: None,
        }
    }

    /// The child is lost: kill it if it still runs, and say how it went.
    fn lost(&mut self, op: u8, wire: Option<Wire>, lost: Lost) -> FmiError {
        let failure = self.lose(lost);
        self.error(op, wire, failure)
    }

    fn lose(&mut self, lost: Lost) -> Failure {
        let failure = match lost {
            Lost::Timeout => {
                let _ = self.child.kill();
                let _ = self.child.wait();
                Failure::TimedOut(self.limit)
            }
            Lost::Closed => match self.child.wait() {
                Ok(status) => Failure::Died(ended(status)),
                Err(e) => Failure::Died(format!("was lost ({e})")),
            },
            Lost::Garbled => {
                let _ = self.child.kill();
                let _ = self.child.wait();
                Failure::Died("was killed after it answered with a garbled frame".into())
            }
        };
        self.requests = None;
        self.gone = Some(failure.clone());
        failure
    }
}

/// How a child ended, as the end of "the FMU's process …".
fn ended(status: ExitStatus) -> String {
    match (status.signal(), status.code()) {
        (Some(sig), _) => format!("was killed by signal {sig} ({})", signal_name(sig)),
        (None, Some(code)) => format!("exited with status {code}"),
        _ => format!("ended ({status})"),
    }
}

/// The usual name of signal `sig`.
fn signal_name(sig: i32) -> &'static str {
    match sig {
        libc::SIGSEGV => "SIGSEGV",
        libc::SIGABRT => "SIGABRT",
        libc::SIGBUS => "SIGBUS",
        libc::SIGFPE => "SIGFPE",
        libc::SIGILL => "SIGILL",
        libc::SIGKILL => "SIGKILL",
        libc::SIGTERM => "SIGTERM",
        libc::SIGINT => "SIGINT",
        libc::SIGPIPE => "SIGPIPE",
        _ => "another signal",
    }
}

/// What [`Failure::Died`] or [`Failure::TimedOut`] says, after "the call did not return:".
pub(super) fn describe(f: &Failure) -> String {
    match f {
        Failure::Died(how) => format!("the FMU's process {how}"),
        Failure::TimedOut(limit) => format!(
            "still running after the call_timeout of {} s; its process was killed",
            limit.as_secs_f64()
        ),
        other => format!("{other:?}"),
    }
}

fn set_nonblocking(fd: RawFd) -> io::Result<()> {
    // SAFETY: fcntl on a descriptor this process owns.
    unsafe {
        let flags = libc::fcntl(fd, libc::F_GETFL);
        if flags < 0 || libc::fcntl(fd, libc::F_SETFL, flags | libc::O_NONBLOCK) < 0 {
            return Err(io::Error::last_os_error());
        }
    }
    Ok(())
}

/// Wait until `fd` is ready for `events` or `deadline` passes.
fn ready(fd: RawFd, events: libc::c_short, deadline: Instant) -> Result<(), Lost> {
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        if left.is_zero() {
            return Err(Lost::Timeout);
        }
        let mut p = libc::pollfd {
            fd,
            events,
            revents: 0,
        };
        let ms = left.as_millis().clamp(1, i32::MAX as u128) as i32;
        // SAFETY: one valid pollfd.
        match unsafe { libc::poll(&mut p, 1, ms) } {
            n if n > 0 => return Ok(()),
            0 => continue,
            _ if io::Error::last_os_error().kind() == io::ErrorKind::Interrupted => continue,
            _ => return Err(Lost::Closed),
        }
    }
}

/// Write all of `bytes` to the non-blocking `fd` by `deadline`.
fn send(fd: RawFd, mut bytes: &[u8], deadline: Instant) -> Result<(), Lost> {
    if fd < 0 {
        return Err(Lost::Closed);
    }
    while !bytes.is_empty() {
        // SAFETY: writes from a live slice.
        let n = unsafe { libc::write(fd, bytes.as_ptr().cast(), bytes.len()) };
        if n > 0 {
            bytes = &bytes[n as usize..];
            continue;
        }
        match io::Error::last_os_error().kind() {
            io::ErrorKind::WouldBlock => ready(fd, libc::POLLOUT, deadline)?,
            io::ErrorKind::Interrupted => {}
            _ => return Err(Lost::Closed),
        }
    }
    Ok(())
}

/// Fill `out` from the non-blocking `fd` by `deadline`.
fn fill(fd: RawFd, out: &mut [u8], deadline: Instant) -> Result<(), Lost> {
    let mut at = 0;
    while at < out.len() {
        // SAFETY: reads into the unfilled part of a live slice.
        let n = unsafe { libc::read(fd, out[at..].as_mut_ptr().cast(), out.len() - at) };
        if n > 0 {
            at += n as usize;
            continue;
        }
        if n == 0 {
            return Err(Lost::Closed);
        }
        match io::Error::last_os_error().kind() {
            io::ErrorKind::WouldBlock => ready(fd, libc::POLLIN, deadline)?,
            io::ErrorKind::Interrupted => {}
            _ => return Err(Lost::Closed),
        }
    }
    Ok(())
}

/// One frame from `fd` into `buf`, its length prefix included (the body is `buf[4..]`). An
/// answer is never there the moment its request is sent, so each read waits in `poll` first,
/// then takes all that came: one `poll` and one `read` for a frame the host wrote at once.
fn recv(fd: RawFd, buf: &mut Vec<u8>, deadline: Instant) -> Result<(), Lost> {
    buf.clear();
    loop {
        let need = if buf.len() >= 4 { 4 + body_len(buf) } else { 4 };
        if buf.len() >= need && buf.len() >= 4 {
            return Ok(());
        }
        ready(fd, libc::POLLIN, deadline)?;
        buf.reserve((need - buf.len()).max(4096));
        let spare = buf.spare_capacity_mut();
        // SAFETY: reads into the vector's spare capacity, then counts what was written.
        let n = unsafe { libc::read(fd, spare.as_mut_ptr().cast(), spare.len()) };
        if n > 0 {
            unsafe { buf.set_len(buf.len() + n as usize) };
            continue;
        }
        if n == 0 {
            return Err(Lost::Closed);
        }
        match io::Error::last_os_error().kind() {
            io::ErrorKind::WouldBlock | io::ErrorKind::Interrupted => {}
            _ => return Err(Lost::Closed),
        }
    }
}

/// The body length a frame in `buf` (at least its 4-byte prefix) announces.
fn body_len(buf: &[u8]) -> usize {
    u32::from_le_bytes(buf[..4].try_into().unwrap()) as usize
}

impl Drop for Isolated {
    /// Close the requests (the host frees its instance and exits) and reap the child; one
    /// that does not end within the call limit is killed.
    fn drop(&mut self) {
        if self.gone.is_some() {
            return;
        }
        self.requests = None;
        let deadline = Instant::now() + self.limit;
        let mut byte = [0u8; 1];
        if let Err(Lost::Timeout) | Ok(()) = fill(self.answers.as_raw_fd(), &mut byte, deadline) {
            let _ = self.child.kill();
        }
        let _ = self.child.wait();
    }
}

impl Simulator for Isolated {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_debug_logging(&mut self, on: bool) -> Result<(), FmiError> {
        self.call(
            op::SET_DEBUG,
            None,
            |f| {
                f.u8(on as u8);
            },
            |_| Ok(()),
        )
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmiError> {
        let args = |f: &mut Frame| {
            f.opt_f64(tolerance).f64(start).opt_f64(stop);
        };
        self.call(op::SETUP, None, args, |_| Ok(()))
    }

    fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.call(op::ENTER, None, |_| {}, |_| Ok(()))
    }

    fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.call(op::EXIT, None, |_| {}, |_| Ok(()))
    }

    fn step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmiError> {
        self.call(
            op::STEP,
            None,
            |f| {
                f.f64(t).f64(h);
            },
            codec::outcome,
        )
    }

    fn terminate(&mut self) -> Result<(), FmiError> {
        self.call(op::TERMINATE, None, |_| {}, |_| Ok(()))
    }

    fn reset(&mut self) -> Result<(), FmiError> {
        self.call(op::RESET, None, |_| {}, |_| Ok(()))
    }

    fn get_numbers(&mut self, wire: Wire, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        let n = values.len() as u32;
        let args = |f: &mut Frame| {
            f.wire(wire).u32s(vrs).u32(n);
        };
        self.call(op::GET_NUMBERS, Some(wire), args, |b| b.f64s_into(values))
    }

    fn set_numbers(&mut self, wire: Wire, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        let args = |f: &mut Frame| {
            f.wire(wire).u32s(vrs).f64s(values);
        };
        self.call(op::SET_NUMBERS, Some(wire), args, |_| Ok(()))
    }

    fn set_string(&mut self, wire: Wire, vr: u32, value: &str) -> Result<(), FmiError> {
        let args = |f: &mut Frame| {
            f.wire(wire).u32(vr).str(value);
        };
        self.call(op::SET_STRING, None, args, |_| Ok(()))
    }

    fn get_string(&mut self, vr: u32) -> Result<String, FmiError> {
        self.call(
            op::GET_STRING,
            None,
            |f| {
                f.u32(vr);
            },
            |b| b.str(),
        )
    }

    fn save_state(&mut self) -> Result<Vec<u8>, FmiError> {
        self.call(op::SAVE, None, |_| {}, |b| b.bytes().map(<[u8]>::to_vec))
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), FmiError> {
        self.call(
            op::RESTORE,
            None,
            |f| {
                f.bytes(bytes);
            },
            |_| Ok(()),
        )
    }

    fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        let n = out.len() as u32;
        let args = |f: &mut Frame| {
            f.u32s(unknowns).u32s(knowns).f64s(seed).u32(n);
        };
        self.call(op::DERIVATIVE, None, args, |b| b.f64s_into(out))
    }
}
