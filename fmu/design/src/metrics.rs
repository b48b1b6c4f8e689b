//! Step responses and step-response metrics (rise time 10–90 %, 2 % settling time, percent
//! overshoot), the figures seed 002 Tables 7, 9 and 12 report (MATLAB `stepinfo` definitions).
//!
//! A continuous step response is computed *exactly* at the sample instants by stepping the ZOH
//! discretization: with a step input the input really is constant between samples, so the only
//! error is the matrix exponential's (unit round-off). Crossing times are then found by linear
//! interpolation between samples, so `dt` only needs to resolve the response shape.

use nalgebra::{DMatrix, DVector};

use crate::ss::StateSpace;
use crate::zoh::zoh;

/// Step-response figures, relative to the step from `initial` to `final_value`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepMetrics {
    /// From the first crossing of 10 % of the step to the first crossing of 90 % (`None`: the
    /// response never reaches 90 %).
    pub rise_time: Option<f64>,
    /// From the step to the moment the response enters the band around the final value for
    /// good (`None`: it is outside the band at the last sample).
    pub settling_time: Option<f64>,
    /// `100 (peak − final)/(final − initial)`, 0 if the response never passes the final value.
    pub overshoot_percent: f64,
    /// The extreme value in the direction of the step, and its time.
    pub peak: f64,
    pub peak_time: f64,
    /// The value at the step (the last sample at or before it).
    pub initial: f64,
    /// The value the figures are relative to.
    pub final_value: f64,
}

/// Response of output `output` of the continuous system to a unit step on input `input`,
/// sampled every `dt` from 0 to `t_end` (inclusive). Zero initial state.
///
/// # Panics
/// If the ZOH at `dt` cannot be formed (`dt` negative or not finite, or the system overflows
/// over `dt`): this is a design-time helper for known systems, not reachable from an FMU.
pub fn step_response(
    sys: &StateSpace,
    input: usize,
    output: usize,
    t_end: f64,
    dt: f64,
) -> (Vec<f64>, Vec<f64>) {
    let (ad, bd) = zoh(&sys.a, &sys.b.columns(input, 1).into_owned(), dt)
        .unwrap_or_else(|e| panic!("step_response: ZOH at dt = {dt}: {e}"));
    discrete_step_loop(
        &ad,
        &bd,
        sys,
        input,
        output,
        (t_end / dt).round() as usize,
        dt,
    )
}

/// Response of a *discrete* system (sample time `ts`) to a unit step, `steps + 1` samples.
pub fn dstep(
    sys: &StateSpace,
    input: usize,
    output: usize,
    steps: usize,
    ts: f64,
) -> (Vec<f64>, Vec<f64>) {
    let b = sys.b.columns(input, 1).into_owned();
    discrete_step_loop(&sys.a, &b, sys, input, output, steps, ts)
}

fn discrete_step_loop(
    ad: &DMatrix<f64>,
    bd: &DMatrix<f64>,
    sys: &StateSpace,
    input: usize,
    output: usize,
    steps: usize,
    dt: f64,
) -> (Vec<f64>, Vec<f64>) {
    let n = sys.states();
    let c = sys.c.row(output).into_owned();
    let d = sys.d[(output, input)];
    let bcol = DVector::from_column_slice(bd.as_slice());
    let mut x = DVector::<f64>::zeros(n);
    let mut t = Vec::with_capacity(steps + 1);
    let mut y = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        t.push(k as f64 * dt);
        y.push((&c * &x)[0] + d);
        x = ad * &x + &bcol;
    }
    (t, y)
}

/// DC gain `D − C A⁻¹ B` of a continuous system from `input` to `output` (the final value of a
/// stable step response); `None` if `A` is singular.
pub fn dc_gain(sys: &StateSpace, input: usize, output: usize) -> Option<f64> {
    let x = sys
        .a
        .clone()
        .lu()
        .solve(&sys.b.columns(input, 1).into_owned())?;
    Some(sys.d[(output, input)] - (sys.c.row(output) * x)[(0, 0)])
}

/// The settling band of MATLAB's `stepinfo` and of the seeds' tables: ±2 % of the step.
pub const SETTLING_BAND: f64 = 0.02;

/// The first time from sample `from` on that `y` reaches `level` in the direction `sign`,
/// interpolated linearly between the samples around it.
fn first_crossing(t: &[f64], y: &[f64], from: usize, level: f64, sign: f64) -> Option<f64> {
    let k = (from..y.len()).find(|&k| sign * y[k] >= sign * level)?;
    if k == from {
        return Some(t[k]);
    }
    let (y0, y1) = (y[k - 1], y[k]);
    let frac = if y1 != y0 {
        (level - y0) / (y1 - y0)
    } else {
        1.0
    };
    Some(t[k - 1] + frac * (t[k] - t[k - 1]))
}

/// Rise, settling and overshoot of a sampled step response: the one definition of these
/// figures in the project (`auv-cosim run`'s `[[metrics]]`, the sweeps' `rise`/`settling`/
/// `overshoot` outputs, Python's `Result.metrics` and `auv-cosim design` all call it).
///
/// The step is applied at `step_time`; its initial value is `y` at the last sample at or
/// before it, its final value `final_value` (the DC gain for the exact `stepinfo(sys)` figures,
/// a scenario's `target`) or else the last sample. Rise time: 10 % to 90 % of the step, both
/// first crossings interpolated linearly between samples. Settling time: from `step_time` to
/// the last exit from the band `±band·|final − initial|` around the final value, interpolated
/// on the band's edge (0 if the response never leaves it; `None` if it is outside at the last
/// sample). Overshoot: the peak beyond the final value in percent of the step. `None` when
/// there is no sample at or before `step_time` or the step is zero.
pub fn step_metrics(
    t: &[f64],
    y: &[f64],
    step_time: f64,
    final_value: Option<f64>,
    band: f64,
) -> Option<StepMetrics> {
    assert_eq!(t.len(), y.len(), "step_metrics: t and y lengths differ");
    let i0 = t.iter().rposition(|&x| x <= step_time + 1e-12)?;
    let y0 = y[i0];
    let yf = final_value.unwrap_or(*y.last()?);
    let dy = yf - y0;
    if dy == 0.0 || !dy.is_finite() {
        return None;
    }
    let sign = dy.signum();
    let rise = first_crossing(t, y, i0, y0 + 0.1 * dy, sign)
        .zip(first_crossing(t, y, i0, y0 + 0.9 * dy, sign))
        .map(|(t10, t90)| t90 - t10);
    let (mut peak, mut peak_time) = (y[i0], t[i0]);
    for k in i0..y.len() {
        if sign * y[k] > sign * peak {
            peak = y[k];
            peak_time = t[k];
        }
    }
    let width = band * dy.abs();
    let settling = match (i0..y.len()).rev().find(|&k| (y[k] - yf).abs() > width) {
        None => Some(0.0),
        Some(k) if k + 1 == y.len() => None,
        Some(k) => {
            // The last exit from the band, between samples k and k + 1.
            let (ya, yb) = (y[k], y[k + 1]);
            let edge = yf + width * (ya - yf).signum();
            let frac = if yb != ya {
                (edge - ya) / (yb - ya)
            } else {
                0.0
            };
            Some(t[k] + frac.clamp(0.0, 1.0) * (t[k + 1] - t[k]) - step_time)
        }
    };
    let peak_beyond = 100.0 * (peak - yf) / dy;
    Some(StepMetrics {
        rise_time: rise,
        settling_time: settling,
        // Not `.max(0.0)`: a peak at the final value of a falling step is −0/dy = −0.
        overshoot_percent: if peak_beyond > 0.0 { peak_beyond } else { 0.0 },
        peak,
        peak_time,
        initial: y0,
        final_value: yf,
    })
}
