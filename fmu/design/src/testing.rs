//! The check this crate's tests and the autopilot FMUs' tests share when they reproduce a
//! seed's published figures: agreement with a number as it is printed, to its last digit.

/// Asserts `|x − printed| ≤` half a unit of the last digit of `printed`, a figure printed with
/// `decimals` decimals (plus `1e-12` for round-off in the comparison itself).
///
/// # Panics
/// When `x` does not agree, with a message naming `what`, `x` and the figure: a test helper,
/// never called by an FMU.
pub fn assert_printed(what: &str, x: f64, printed: f64, decimals: i32) {
    let half = 0.5 * 10f64.powi(-decimals) + 1e-12;
    assert!(
        (x - printed).abs() <= half,
        "{what}: computed {x:.6}, printed {printed} (±{half:.1e})"
    );
}
