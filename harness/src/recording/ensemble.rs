//! The ensemble recording of a sweep (`auv-cosim sweep --rrd`): the `[sweep] record` signals of
//! every sample on one `sim_time` timeline, and their envelope, so the spread of a campaign is
//! seen at a glance.
//!
//! Layout: signal `plant.z` of sample 17 is `/ensemble/plant/z/sample/17` (a thin grey line
//! named `sample 17`); `/ensemble/plant/z/envelope/{min,mean,max}` are, at every recorded
//! point, the smallest, mean and largest value over the samples that reached it (in sample
//! order, so the file does not depend on the thread count). The traces are thinned by the
//! engine to at most [`crate::sweep::TRACE_POINTS`] points per sample, and the envelope is taken
//! on those points. The blueprint opens on one time-series view per signal, over the whole
//! run, its value axis fitted to the envelope and its legend hidden (it would list every
//! sample).

use super::blueprint::{padded, Blueprint, PlotView};
use crate::sweep::{SampleRow, Trace};
use anyhow::{Context, Result};
use rerun::{RecordingStream, TimeColumn};
use std::path::Path;

/// Application id of ensemble recordings (their blueprint differs from a run's).
const APP_ID: &str = "auv_cosim_sweep";

/// Envelope lines: name, colour, width.
const ENVELOPE: [(&str, [u8; 3], f32); 3] = [
    ("min", [255, 150, 40], 2.0),
    ("mean", [70, 150, 255], 2.5),
    ("max", [235, 80, 80], 2.0),
];

/// Min, mean and max at every point index over the traces that reach it (series `k`), with
/// the times of the longest trace.
pub fn envelope(traces: &[&Trace], k: usize) -> (Vec<f64>, [Vec<f64>; 3]) {
    let longest = traces.iter().max_by_key(|t| t.times.len());
    let times = longest.map(|t| t.times.clone()).unwrap_or_default();
    let mut out = [Vec::new(), Vec::new(), Vec::new()];
    for j in 0..times.len() {
        let (mut lo, mut hi, mut sum, mut n) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0u32);
        for t in traces {
            match t.values[k].get(j) {
                Some(&x) if x.is_finite() => {
                    lo = lo.min(x);
                    hi = hi.max(x);
                    sum += x;
                    n += 1;
                }
                _ => {}
            }
        }
        let mean = if n == 0 { f64::NAN } else { sum / n as f64 };
        for (o, x) in out.iter_mut().zip([lo, mean, hi]) {
            o.push(if n == 0 { f64::NAN } else { x });
        }
    }
    (times, out)
}

/// The entity path of a signal's group: `/ensemble/<instance>/<variable>` or
/// `/ensemble/<probe>`.
pub fn group(signal: &str) -> String {
    format!("/ensemble/{}", signal.replacen('.', "/", 1))
}

fn send(rec: &RecordingStream, entity: &str, times: &[f64], values: &[f64]) -> Result<()> {
    let n = times.len();
    let t = TimeColumn::new_duration_secs("sim_time", times.iter().copied());
    let cols = rerun::Scalars::new(values.iter().copied()).columns(std::iter::repeat_n(1, n))?;
    rec.send_columns(entity, [t], cols)?;
    Ok(())
}

/// Write `path`: `signals` (name, unit) of every sample in `samples` (rows with their traces,
/// in sample order), the run spanning `t0..t1` \[s\].
pub fn write(
    path: &Path,
    signals: &[(String, Option<String>)],
    samples: &[(SampleRow, Trace)],
    (t0, t1): (f64, f64),
) -> Result<()> {
    let rec = rerun::RecordingStreamBuilder::new(APP_ID)
        .save(path)
        .with_context(|| format!("cannot create recording {}", path.display()))?;
    rec.set_log_time_enabled(false);
    rec.set_log_tick_enabled(false);
    let traces: Vec<&Trace> = samples.iter().map(|(_, t)| t).collect();
    let mut plots = Vec::new();
    let mut ranges = Vec::new();
    let mut envelopes = Vec::new();
    for (k, (name, unit)) in signals.iter().enumerate() {
        let (times, env) = envelope(&traces, k);
        let finite = env.iter().flatten().filter(|x| x.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
        ranges.push((lo <= hi).then(|| padded(lo, hi)));
        let title = match unit {
            Some(u) if !u.is_empty() => format!("{name} [{u}], {} samples", samples.len()),
            _ => format!("{name}, {} samples", samples.len()),
        };
        let g = rerun::EntityPath::from(group(name).as_str()).to_string();
        plots.push(PlotView {
            name: title,
            queries: vec![format!("{g}/**")],
        });
        envelopes.push((g, times, env));
    }
    // Every series (samples first, so the envelope is drawn over them) with its style, then
    // the layout, then the data: the file starts with the recording, as a run's does.
    let mut series: Vec<(String, rerun::SeriesLines, &[f64], &[f64])> = Vec::new();
    for (k, (g, times, env)) in envelopes.iter().enumerate() {
        for (row, trace) in samples {
            let style = rerun::SeriesLines::new()
                .with_names([format!("sample {}", row.sample)])
                .with_colors([rerun::Color::from_unmultiplied_rgba(160, 160, 160, 90)])
                .with_widths([1.0]);
            let entity = format!("{g}/sample/{}", row.sample);
            series.push((entity, style, &trace.times, &trace.values[k]));
        }
        for ((line, [r, gr, b], width), values) in ENVELOPE.iter().zip(env) {
            let style = rerun::SeriesLines::new()
                .with_names([*line])
                .with_colors([rerun::Color::from_rgb(*r, *gr, *b)])
                .with_widths([*width]);
            series.push((format!("{g}/envelope/{line}"), style, times, values));
        }
    }
    for (entity, style, _, _) in &series {
        rec.log_static(entity.as_str(), style)?;
    }
    let mut blueprint = Blueprint::new(APP_ID)?;
    blueprint.layout(&plots, &[], None, (t0, t1))?;
    blueprint.value_ranges(&ranges)?;
    blueprint.hide_legends()?;
    blueprint.send(&rec);
    for (entity, _, times, values) in &series {
        send(&rec, entity, times, values)?;
    }
    rec.flush_blocking()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}
