//! SIGINT, SIGTERM and SIGHUP during `run`, `run-single` and `sweep`: stop, finish the files,
//! say so.
//!
//! The rule (docs/cli.md states it for users):
//! - The first of these signals asks the command to stop: a run stops at its next base step, a
//!   sweep starts no new sample; every file is finished (the `.rrd` gets its footer, the CSV
//!   ends on a whole row), the summary line is printed and the exit code is `128 + signal`
//!   (130, 143, 129). A signal before the output files are created leaves none created.
//! - Any of them within [`BURST`] of the first belongs to the same request and is ignored:
//!   coreutils `timeout` signals the child and then its process group, a terminal's Ctrl-C
//!   reaches the whole foreground group, supervisors follow SIGINT with SIGTERM.
//! - One that comes [`BURST`] or more after the first is the user asking again: the handler
//!   restores the default action and raises the signal, so the process ends at once.
//! - A signal ignored when the command started stays ignored, as shells and Python do: a
//!   background job of a non-interactive shell ignores SIGINT so that the terminal's Ctrl-C
//!   does not reach it.
//!
//! The handler does only async-signal-safe work: atomics, `clock_gettime`, a `write` of a
//! fixed message to stderr, `signal` and `raise`. The run notices the request through
//! [`Interrupt`], a [`Sink`] placed first in the sink chain whose `row` fails once a signal has
//! arrived, and the sweep through [`received`]; the master then stops as after any sink error
//! and calls `finish` on every sink.

use crate::master::{Columns, Row, Sink};
use anyhow::Result;
use std::sync::atomic::{AtomicI32, AtomicU64, Ordering};
use std::time::Duration;

/// Signals within this time of the first are the same request.
pub const BURST: Duration = Duration::from_secs(1);

/// The line the handler writes for the first signal, `name` its name.
macro_rules! first_signal_line {
    ($name:literal) => {
        concat!(
            "auv-cosim: ",
            $name,
            ": stopping and finishing the files (another signal 1 s or more later ends the \
             process at once)\n"
        )
        .as_bytes()
    };
}

/// The signals handled, each with the line the handler writes when it is the first.
pub const HANDLED: [(libc::c_int, &[u8]); 3] = [
    (libc::SIGINT, first_signal_line!("SIGINT")),
    (libc::SIGTERM, first_signal_line!("SIGTERM")),
    (libc::SIGHUP, first_signal_line!("SIGHUP")),
];

/// The first signal received (0: none yet).
static RECEIVED: AtomicI32 = AtomicI32::new(0);
/// When it arrived, in ns of CLOCK_MONOTONIC (0 until the handler has stored it).
static FIRST_AT: AtomicU64 = AtomicU64::new(0);

/// CLOCK_MONOTONIC in ns (async-signal-safe).
fn now_ns() -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes the timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_MONOTONIC, &mut ts) };
    (ts.tv_sec as u64) * 1_000_000_000 + ts.tv_nsec as u64
}

extern "C" fn on_signal(signal: libc::c_int) {
    let now = now_ns().max(1);
    if RECEIVED
        .compare_exchange(0, signal, Ordering::SeqCst, Ordering::SeqCst)
        .is_ok()
    {
        FIRST_AT.store(now, Ordering::SeqCst);
        if let Some((_, line)) = HANDLED.iter().find(|(s, _)| *s == signal) {
            // SAFETY: write(2) of a static buffer; a failed write is of no consequence.
            unsafe { libc::write(libc::STDERR_FILENO, line.as_ptr().cast(), line.len()) };
        }
        return;
    }
    // A second signal: 0 means the first handler has not stored its time yet, so it came
    // within the same moment.
    let first = FIRST_AT.load(Ordering::SeqCst);
    if first != 0 && now.saturating_sub(first) >= BURST.as_nanos() as u64 {
        // SAFETY: signal(2) and raise(3) are async-signal-safe. The signal is blocked while
        // its handler runs, so the raised one is delivered, with the default action, as soon
        // as this handler returns.
        unsafe {
            libc::signal(signal, libc::SIG_DFL);
            libc::raise(signal);
        }
    }
}

/// Catch SIGINT, SIGTERM and SIGHUP from now on, except those the process started with
/// ignored.
pub fn install() -> Result<()> {
    for (signal, _) in HANDLED {
        // SAFETY: zeroed sigactions are valid "no flags, empty mask" values; the handler is
        // async-signal-safe (see on_signal).
        let rc = unsafe {
            let mut old: libc::sigaction = std::mem::zeroed();
            if libc::sigaction(signal, std::ptr::null(), &mut old) != 0 {
                -1
            } else if old.sa_sigaction == libc::SIG_IGN {
                0
            } else {
                let mut action: libc::sigaction = std::mem::zeroed();
                action.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
                // SA_RESTART: reads and writes of the files go on rather than fail with EINTR.
                action.sa_flags = libc::SA_RESTART;
                // The others wait while one is handled: of signals that arrive together the
                // one delivered first (the lowest number) is the request, not the one whose
                // handler would run nested inside its handler.
                libc::sigemptyset(&mut action.sa_mask);
                for (other, _) in HANDLED {
                    libc::sigaddset(&mut action.sa_mask, other);
                }
                libc::sigaction(signal, &action, std::ptr::null_mut())
            }
        };
        if rc != 0 {
            anyhow::bail!(
                "cannot install the handler for signal {signal}: {}",
                std::io::Error::last_os_error()
            );
        }
    }
    Ok(())
}

/// The first signal that arrived, if any.
pub fn received() -> Option<i32> {
    match RECEIVED.load(Ordering::SeqCst) {
        0 => None,
        s => Some(s),
    }
}

/// `SIGINT`, `SIGTERM`, `SIGHUP` or the number.
pub fn signal_name(signal: i32) -> String {
    match signal {
        libc::SIGINT => "SIGINT".into(),
        libc::SIGTERM => "SIGTERM".into(),
        libc::SIGHUP => "SIGHUP".into(),
        s => format!("signal {s}"),
    }
}

/// The error a command stopped by a signal ends with.
#[derive(Debug, Clone, Copy)]
pub struct Interrupted {
    pub signal: i32,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "interrupted by {}", signal_name(self.signal))
    }
}

impl std::error::Error for Interrupted {}

/// A signal that came before any output file was created: the summary line, and the error
/// the command ends with.
pub fn before_start() -> Result<()> {
    match received() {
        None => Ok(()),
        Some(signal) => {
            let why = Interrupted { signal };
            super::say(format_args!(
                "{why} before the run started: no files written"
            ));
            Err(why.into())
        }
    }
}

/// The sink that stops the run: first in the chain, so the row at which the signal is seen
/// reaches no file and every file ends on the same whole row.
pub struct Interrupt;

impl Sink for Interrupt {
    fn columns(&self) -> Columns {
        Columns::Only(Vec::new())
    }

    /// A run stops at the next base step, whatever the output interval.
    fn every_base_step(&self) -> bool {
        true
    }

    fn row(&mut self, _row: &Row) -> Result<()> {
        match received() {
            Some(signal) => Err(Interrupted { signal }.into()),
            None => Ok(()),
        }
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}
