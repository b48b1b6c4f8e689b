//! Lines on stderr, each written whole.
//!
//! `eprintln!` and `writeln!` on the unbuffered stderr write each piece of the format with its
//! own `write(2)`. Lines from other threads (an FMU's log callback in a sweep worker) or from a
//! signal handler can then land between the pieces, so that neither reads as a line of its own,
//! and a reader that waits for a line (a supervisor, a test) never sees it. [`say`] formats the
//! line first and writes it with one call.

use std::io::Write;

/// One line on stderr, written with one `write(2)`. A stderr that cannot be written (the
/// terminal hung up) is no panic: the run's files matter more than the message.
pub fn say(line: std::fmt::Arguments) {
    let text = format!("{line}\n");
    let _ = std::io::stderr().write_all(text.as_bytes());
}
