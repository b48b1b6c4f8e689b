//! Simulated times as people read them: rounded to the resolution of the step, so a time
//! reached as t0 + n·h prints as `0.195`, not `0.19499999999999998` (summary lines, progress,
//! and the master's error messages).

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

/// `t` as [`format_time`] prints it when it lies on the grid of `step` from 0 (to a millionth
/// of a step), else in full: a time an FMU reports may fall between communication points.
pub fn format_instant(t: f64, step: f64) -> String {
    let k = (t / step).round();
    if (t - k * step).abs() <= 1e-6 * step {
        format_time(t, step)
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
    fn instants_off_the_grid_print_in_full() {
        assert_eq!(format_instant(0.1 + 0.2, 0.1), "0.3");
        assert_eq!(format_instant(0.123, 0.01), "0.123");
        assert_eq!(format_instant(10.0, 0.2), "10");
    }
}
