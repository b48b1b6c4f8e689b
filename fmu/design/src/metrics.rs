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

/// Step-response figures, all relative to `final_value`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepMetrics {
    /// Time from the first 10 % crossing to the first 90 % crossing of the final value.
    pub rise_time: f64,
    /// Time after which the response stays within ±2 % of the final value.
    pub settling_time: f64,
    /// `100 (peak − final)/final`, 0 if the response never exceeds the final value.
    pub overshoot_percent: f64,
    /// Largest value of `y/final · final` in the direction of the final value.
    pub peak: f64,
    /// Time of the peak.
    pub peak_time: f64,
    /// The value the metrics are relative to.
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

/// First time `y` crosses `level` (going towards the final value), linearly interpolated.
fn first_crossing(t: &[f64], y: &[f64], level: f64, sign: f64) -> Option<f64> {
    for k in 0..y.len() {
        if sign * y[k] >= sign * level {
            if k == 0 {
                return Some(t[0]);
            }
            let (y0, y1) = (y[k - 1], y[k]);
            let frac = if y1 != y0 {
                (level - y0) / (y1 - y0)
            } else {
                1.0
            };
            return Some(t[k - 1] + frac * (t[k] - t[k - 1]));
        }
    }
    None
}

/// Rise (10–90 %), 2 % settling and overshoot of a sampled step response, relative to
/// `final_value` (pass the DC gain for the exact `stepinfo(sys)` figures, or `*y.last()` for
/// data). Returns `None` if the response never reaches 90 % of the final value.
pub fn step_metrics(t: &[f64], y: &[f64], final_value: f64) -> Option<StepMetrics> {
    assert_eq!(t.len(), y.len(), "step_metrics: t and y lengths differ");
    if y.is_empty() || final_value == 0.0 || !final_value.is_finite() {
        return None;
    }
    let sign = final_value.signum();
    let t10 = first_crossing(t, y, 0.1 * final_value, sign)?;
    let t90 = first_crossing(t, y, 0.9 * final_value, sign)?;
    let (mut peak, mut peak_time) = (y[0], t[0]);
    for k in 0..y.len() {
        if sign * y[k] > sign * peak {
            peak = y[k];
            peak_time = t[k];
        }
    }
    let overshoot = (100.0 * (peak - final_value) / final_value).max(0.0);
    let band = 0.02 * final_value.abs();
    let mut settling = t[0];
    for k in (0..y.len()).rev() {
        if (y[k] - final_value).abs() > band {
            // Interpolate the last exit from the band between samples k and k+1.
            settling = if k + 1 < y.len() {
                let (y0, y1) = (y[k], y[k + 1]);
                let edge = final_value + band * (y0 - final_value).signum();
                let frac = if y1 != y0 {
                    (edge - y0) / (y1 - y0)
                } else {
                    0.0
                };
                t[k] + frac.clamp(0.0, 1.0) * (t[k + 1] - t[k])
            } else {
                t[k]
            };
            break;
        }
    }
    Some(StepMetrics {
        rise_time: t90 - t10,
        settling_time: settling,
        overshoot_percent: overshoot,
        peak,
        peak_time,
        final_value,
    })
}
