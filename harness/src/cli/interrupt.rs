//! SIGINT / SIGTERM during a run: stop at the next base step and finish the files.
//!
//! The handler only stores the signal number in one atomic (the only global state); the run
//! notices it through [`Interrupt`], a [`Sink`] placed first in the sink chain whose `row`
//! fails once a signal has arrived. The master then stops as after any sink error and calls
//! `finish` on every sink, so the `.rrd` gets its footer and the CSV its last whole row, and
//! the CLI exits with `128 + signal` (130 for SIGINT, 143 for SIGTERM). The handler is
//! installed with `SA_RESETHAND`: a second Ctrl-C kills the process the usual way.

use crate::master::{Columns, Row, Sink};
use anyhow::Result;
use std::sync::atomic::{AtomicI32, Ordering};

/// The signal received (0: none yet).
static RECEIVED: AtomicI32 = AtomicI32::new(0);

extern "C" fn on_signal(signal: libc::c_int) {
    RECEIVED.store(signal, Ordering::SeqCst);
}

/// Catch SIGINT and SIGTERM from now on (once; later signals get the default action).
pub fn install() -> Result<()> {
    for signal in [libc::SIGINT, libc::SIGTERM] {
        // SAFETY: a zeroed sigaction is a valid "no flags, empty mask" value; the handler only
        // stores to an atomic, which is async-signal-safe.
        let rc = unsafe {
            let mut action: libc::sigaction = std::mem::zeroed();
            action.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
            action.sa_flags = libc::SA_RESETHAND;
            libc::sigemptyset(&mut action.sa_mask);
            libc::sigaction(signal, &action, std::ptr::null_mut())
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

/// The signal that arrived, if any.
pub fn received() -> Option<i32> {
    match RECEIVED.load(Ordering::SeqCst) {
        0 => None,
        s => Some(s),
    }
}

/// `SIGINT`, `SIGTERM` or the number.
pub fn signal_name(signal: i32) -> String {
    match signal {
        libc::SIGINT => "SIGINT".into(),
        libc::SIGTERM => "SIGTERM".into(),
        s => format!("signal {s}"),
    }
}

/// The error a run stopped by a signal ends with.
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
