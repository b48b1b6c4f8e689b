//! Simulated times on the command line: parsing (finite only), the bound on the number of base
//! steps, and printing a time as the step's resolution shows it.

use anyhow::{bail, Result};

/// Runs above this many base steps need an explicit `--max-steps` (10^8 steps of a small
/// scenario are already gigabytes of CSV and recording).
pub const STEP_BOUND: u64 = 100_000_000;

/// clap value parser for a time [s]: a finite number (`inf` and `nan` are refused).
pub fn parse_time(s: &str) -> Result<f64, String> {
    let x: f64 = s.trim().parse().map_err(|e| format!("{s:?}: {e}"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{s:?} is not a finite time"))
    }
}

/// clap value parser for a step [s]: finite and positive.
pub fn parse_step(s: &str) -> Result<f64, String> {
    let x = parse_time(s)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{s:?}: the step must be positive"))
    }
}

/// Base steps from `start` to `stop` at `step`, as the master counts them; refused when not
/// finite, and above [`STEP_BOUND`] (or `max_steps`, when given) with the numbers named.
pub fn check_step_count(start: f64, stop: f64, step: f64, max_steps: Option<u64>) -> Result<u64> {
    if !(start.is_finite() && stop.is_finite() && step.is_finite() && step > 0.0) {
        bail!("start time {start} s, stop time {stop} s, step {step} s: times must be finite and the step positive");
    }
    let steps = ((stop - start) / step + 1e-6).floor().max(0.0);
    let (limit, what) = match max_steps {
        Some(m) => (m, format!("--max-steps {m}")),
        None => (
            STEP_BOUND,
            format!("{STEP_BOUND} (give --max-steps N to run it anyway)"),
        ),
    };
    if steps > limit as f64 {
        bail!(
            "from {start} s to {stop} s at step {step} s is {steps:.0} base steps, more than {what}"
        );
    }
    Ok(steps as u64)
}

/// Decimal places of `step` in its shortest representation (0.01 → 2, 0.2 → 1, 1 → 0).
fn decimals(step: f64) -> usize {
    let s = format!("{step}");
    s.split_once('.').map_or(0, |(_, d)| d.len())
}

/// `t` rounded to the step's decimals, shortest representation: 0.19499999999999998 at step
/// 0.005 prints as `0.195`, 5.0 as `5`.
pub fn format_time(t: f64, step: f64) -> String {
    let d = decimals(step).min(15);
    let scale = 10f64.powi(d as i32);
    let r = (t * scale).round() / scale;
    if r.is_finite() {
        format!("{r}")
    } else {
        format!("{t}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_print_at_the_step_resolution() {
        assert_eq!(format_time(0.19499999999999998, 0.005), "0.195");
        assert_eq!(format_time(39.0 * 0.005, 0.005), "0.195");
        assert_eq!(format_time(5.0, 0.01), "5");
        let summed = (0..123).fold(0.0, |t, _| t + 0.1);
        assert_ne!(summed, 12.3);
        assert_eq!(format_time(summed, 0.1), "12.3");
        assert_eq!(format_time(3.0000000004, 1e-9), "3");
    }

    #[test]
    fn infinite_times_and_huge_runs_are_refused() {
        assert!(parse_time("inf").is_err());
        assert!(parse_time("NaN").is_err());
        assert!(parse_step("0").is_err());
        assert_eq!(parse_time("12.5"), Ok(12.5));
        assert_eq!(check_step_count(0.0, 200.0, 0.01, None).unwrap(), 20_000);
        let e = check_step_count(0.0, 20.0, 1e-9, None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("20000000000 base steps") && e.contains("--max-steps"),
            "{e}"
        );
        assert!(check_step_count(0.0, 20.0, 1e-9, Some(30_000_000_000)).is_ok());
        let e = check_step_count(0.0, 10.0, 0.01, Some(10))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("1000 base steps, more than --max-steps 10"),
            "{e}"
        );
    }
}
