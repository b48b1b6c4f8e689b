//! How an error is shown to a person: the `auv-cosim` CLI's `error: ...` line and the text of
//! the Python package's exceptions are this one function, so both say the same thing.

/// The error and its causes, `: `-separated, leaving out a cause that the message before it
/// already contains (Rerun's errors print their source themselves).
pub fn error_text(e: &anyhow::Error) -> String {
    let mut out = String::new();
    let mut previous = String::new();
    for cause in e.chain() {
        let m = cause.to_string();
        if !previous.is_empty() && previous.contains(&m) {
            continue;
        }
        if !out.is_empty() {
            out.push_str(": ");
        }
        out.push_str(&m);
        previous = m;
    }
    out
}
