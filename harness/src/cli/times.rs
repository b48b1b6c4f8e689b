//! Simulated times on the command line: parsing (finite only); printing is
//! [`crate::timefmt::format_time`]. The bound on the number of base steps is the master plan's
//! ([`crate::master::DEFAULT_MAX_STEPS`], raised with `--max-steps`).

/// clap value parser for a time \[s\]: a finite number (`inf` and `nan` are refused).
pub fn parse_time(s: &str) -> Result<f64, String> {
    let x: f64 = s.trim().parse().map_err(|e| format!("{s:?}: {e}"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{s:?} is not a finite time"))
    }
}

/// clap value parser for `--call-timeout` \[s\]: finite and positive, as the scenario key.
pub fn parse_call_timeout(s: &str) -> Result<f64, String> {
    let x: f64 = s.trim().parse().map_err(|e| format!("{s:?}: {e}"))?;
    crate::importer::isolated::check_call_timeout(x)
        .map(|()| x)
        .map_err(|m| format!("call_timeout {m}"))
}

/// clap value parser for a step \[s\]: finite and positive.
pub fn parse_step(s: &str) -> Result<f64, String> {
    let x = parse_time(s)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{s:?}: the step must be positive"))
    }
}
