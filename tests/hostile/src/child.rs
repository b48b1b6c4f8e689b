//! Run a closure in a forked child under a timeout: a crash (signal, abort,
//! nonzero exit) or a hang of the code under test is an outcome, not the end
//! of the suite.
//!
//! `fork` copies the caller's memory, so a parent that has driven an FMU
//! instance into some state can test one call on it per child without
//! setting the state up again. Call this from a single-threaded process only
//! (the `auv-hostile` binary): a child of a multi-threaded one may inherit a
//! lock another thread held.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

/// How a child ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// It returned this text.
    Done(String),
    /// It died: the signal or exit status.
    Crashed(String),
    /// It was still running at the timeout and was killed.
    Hung,
}

/// How much longer than its CPU limit a child may take in wall-clock time
/// (blocked or starved by a loaded machine) before it counts as hung.
const WALL_FACTOR: u32 = 6;

/// `f` in a child process; its result comes back through a pipe. A hang is
/// `timeout` of CPU time (`RLIMIT_CPU`, so a busy machine does not make a
/// slow case look hung) or `WALL_FACTOR` times that in wall-clock time.
pub fn run(timeout: Duration, f: impl FnOnce() -> String) -> Outcome {
    let mut fds = [0; 2];
    // SAFETY: a two-element array for pipe(2).
    if unsafe { libc::pipe(fds.as_mut_ptr()) } != 0 {
        return Outcome::Crashed("pipe(2) failed".into());
    }
    let [read_end, write_end] = fds;
    // SAFETY: the runner is single-threaded (see the module doc).
    let pid = unsafe { libc::fork() };
    if pid < 0 {
        return Outcome::Crashed("fork(2) failed".into());
    }
    if pid == 0 {
        // SAFETY: in the child: close the parent's end, report, leave
        // without running the parent's exit handlers.
        unsafe { libc::close(read_end) };
        let secs = timeout.as_secs().max(1) as libc::rlim_t;
        let cpu = libc::rlimit {
            rlim_cur: secs,
            rlim_max: secs + 1,
        };
        // SAFETY: a valid rlimit; past it the kernel sends SIGXCPU.
        unsafe { libc::setrlimit(libc::RLIMIT_CPU, &cpu) };
        let text = catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
            "suite-panic the suite's own code panicked in this case (see stderr)".into()
        });
        let mut rest = text.as_bytes();
        while !rest.is_empty() {
            // SAFETY: a valid buffer of rest.len() bytes.
            let n = unsafe { libc::write(write_end, rest.as_ptr().cast(), rest.len()) };
            if n <= 0 {
                break;
            }
            rest = &rest[n as usize..];
        }
        unsafe { libc::_exit(0) };
    }
    // SAFETY: the parent keeps only the read end.
    unsafe { libc::close(write_end) };
    let deadline = Instant::now() + timeout * WALL_FACTOR;
    let mut out = Vec::new();
    let mut buf = [0u8; 4096];
    let finished = loop {
        let left = deadline.saturating_duration_since(Instant::now());
        if left.is_zero() {
            break false;
        }
        let mut p = libc::pollfd {
            fd: read_end,
            events: libc::POLLIN,
            revents: 0,
        };
        let ms = left.as_millis().clamp(1, i32::MAX as u128) as i32;
        // SAFETY: one pollfd.
        if unsafe { libc::poll(&mut p, 1, ms) } <= 0 {
            continue;
        }
        // SAFETY: a valid buffer.
        let n = unsafe { libc::read(read_end, buf.as_mut_ptr().cast(), buf.len()) };
        if n <= 0 {
            break true;
        }
        out.extend_from_slice(&buf[..n as usize]);
    };
    let mut status = 0;
    // SAFETY: our own child and fd.
    unsafe {
        libc::close(read_end);
        if !finished {
            libc::kill(pid, libc::SIGKILL);
        }
        libc::waitpid(pid, &mut status, 0);
    }
    if !finished {
        return Outcome::Hung;
    }
    let cpu_limit = [libc::SIGXCPU, libc::SIGKILL];
    if libc::WIFSIGNALED(status) && cpu_limit.contains(&libc::WTERMSIG(status)) {
        return Outcome::Hung;
    }
    if libc::WIFSIGNALED(status) {
        return Outcome::Crashed(format!("killed by signal {}", libc::WTERMSIG(status)));
    }
    if libc::WEXITSTATUS(status) != 0 {
        return Outcome::Crashed(format!("exit status {}", libc::WEXITSTATUS(status)));
    }
    Outcome::Done(String::from_utf8_lossy(&out).into_owned())
}
