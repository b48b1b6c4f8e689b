//! The `[[manoeuvre]]` figures drawn into a run's recording, once the run is over and they are
//! known (static data, so they show whatever the time cursor):
//!
//! - a **turning circle** gets a 2-D view of the horizontal track, north up and east to the
//!   right (`/manoeuvre/<name>`): the track, the execute, the points at 90° and 180° of heading
//!   change, arrows for the advance, the transfer and the tactical diameter, and the fitted
//!   steady circle, each labelled with its figure;
//! - a **zigzag** gets a time-series view (`/manoeuvre/<name>/zigzag`): the angle change from
//!   the execute and the command, the ±check-angle levels, and the two overshoot peaks as
//!   points (`/manoeuvre/<name>/overshoots`).
//!
//! The figures are computed by [`crate::manoeuvre::evaluate`] on the rows the recording gets
//! (every base step, or every output-interval-th with `output_interval`), the same function
//! `run` prints from every base step.

use super::blueprint::{MapView, PlotView};
use crate::manoeuvre::{Found, ManoeuvreCollector, ManoeuvreSpec, TurningCircle, Zigzag};
use crate::master::{Layout, Row, Sink};
use anyhow::Result;
use rerun::{RecordingStream, TimeColumn};

/// At most this many points of a track go into its line strip.
const TRACK_POINTS: usize = 4000;

const TRACK: rerun::Color = rerun::Color(rerun::datatypes::Rgba32::from_rgb(70, 150, 255));
const MARK: rerun::Color = rerun::Color(rerun::datatypes::Rgba32::from_rgb(255, 150, 40));
const CIRCLE: rerun::Color = rerun::Color(rerun::datatypes::Rgba32::from_rgb(90, 210, 110));

/// The series the figures need, collected from the recorded rows.
pub struct Marks {
    collector: ManoeuvreCollector,
}

/// A point of the map: north and east [m] to the view's right and down axes (north up).
fn map(north: f64, east: f64) -> [f32; 2] {
    [east as f32, -north as f32]
}

fn entity(spec: &ManoeuvreSpec, part: &str) -> String {
    format!("/manoeuvre/{}/{part}", spec.name)
}

impl Marks {
    pub fn new(specs: &[ManoeuvreSpec], layout: &Layout) -> Self {
        Marks {
            collector: ManoeuvreCollector::new(specs, layout),
        }
    }

    pub fn row(&mut self, row: &Row) -> Result<()> {
        self.collector.row(row)
    }

    /// One 2-D view per turning circle.
    pub fn maps(&self, specs: &[ManoeuvreSpec]) -> Vec<MapView> {
        specs
            .iter()
            .filter(|s| s.kind == crate::manoeuvre::Kind::TurningCircle)
            .map(|s| MapView {
                name: format!("{}: track (north up) [m]", s.name),
                origin: format!("/manoeuvre/{}", s.name),
            })
            .collect()
    }

    /// One time-series view per zigzag.
    pub fn plots(&self, specs: &[ManoeuvreSpec]) -> Vec<PlotView> {
        specs
            .iter()
            .filter(|s| s.kind == crate::manoeuvre::Kind::Zigzag)
            .map(|s| PlotView {
                name: format!("{}: angle change and command [rad]", s.name),
                queries: vec![format!("/manoeuvre/{}/**", s.name)],
            })
            .collect()
    }

    /// Log every manoeuvre the run holds.
    pub fn draw(&self, rec: &RecordingStream) -> Result<()> {
        for (spec, found) in self.collector.results() {
            match found {
                Some(Found::TurningCircle(tc)) => self.turning_circle(rec, spec, &tc)?,
                Some(Found::Zigzag(z)) => self.zigzag(rec, spec, &z)?,
                None => {}
            }
        }
        Ok(())
    }

    fn turning_circle(
        &self,
        rec: &RecordingStream,
        spec: &ManoeuvreSpec,
        tc: &TurningCircle,
    ) -> Result<()> {
        let (x, y) = (
            self.collector.series(&spec.signals[0].0),
            self.collector.series(&spec.signals[1].0),
        );
        let stride = x.len().div_ceil(TRACK_POINTS).max(1);
        let mut track: Vec<[f32; 2]> = (0..x.len())
            .step_by(stride)
            .map(|k| map(x[k], y[k]))
            .collect();
        if let (Some(&xl), Some(&yl)) = (x.last(), y.last()) {
            track.push(map(xl, yl));
        }
        rec.log_static(
            entity(spec, "track"),
            &rerun::LineStrips2D::new([track]).with_colors([TRACK]),
        )?;
        let e = tc.execute;
        rec.log_static(
            entity(spec, "execute"),
            &rerun::Points2D::new([map(e.x, e.y)])
                .with_radii([0.6])
                .with_colors([MARK])
                .with_labels([format!("execute, t = {} s", e.t)]),
        )?;
        // The approach line's direction and its normal towards the turn, in north/east.
        let (s, c) = tc.heading.sin_cos();
        let foot = |along: f64| (e.x + along * c, e.y + along * s);
        let figure = |name: &str| tc.figures().get(name).flatten();
        let mut arrows: Vec<([f32; 2], [f32; 2], String)> = Vec::new();
        let mut points = Vec::new();
        if let (Some(f), Some(advance), Some(transfer)) =
            (tc.at_90, figure("advance"), figure("transfer"))
        {
            let (fx, fy) = foot(advance);
            let at = map(e.x, e.y);
            let to = map(fx, fy);
            arrows.push((
                at,
                [to[0] - at[0], to[1] - at[1]],
                format!("advance {advance:.2} m"),
            ));
            let p = map(f.x, f.y);
            arrows.push((
                to,
                [p[0] - to[0], p[1] - to[1]],
                format!("transfer {transfer:.2} m"),
            ));
            points.push((p, "90°".to_string()));
        }
        if let (Some(f), Some(tactical)) = (tc.at_180, figure("tactical_diameter")) {
            let (along, _) = tc.along_across(f.x, f.y);
            let (fx, fy) = foot(along);
            let (from, p) = (map(fx, fy), map(f.x, f.y));
            arrows.push((
                from,
                [p[0] - from[0], p[1] - from[1]],
                format!("tactical diameter {tactical:.2} m"),
            ));
            points.push((p, "180°".to_string()));
        }
        if !arrows.is_empty() {
            rec.log_static(
                entity(spec, "figures"),
                &rerun::Arrows2D::from_vectors(arrows.iter().map(|a| a.1))
                    .with_origins(arrows.iter().map(|a| a.0))
                    .with_colors([MARK])
                    .with_labels(arrows.iter().map(|a| a.2.clone())),
            )?;
            rec.log_static(
                entity(spec, "headings"),
                &rerun::Points2D::new(points.iter().map(|p| p.0))
                    .with_radii([0.5])
                    .with_colors([MARK])
                    .with_labels(points.iter().map(|p| p.1.clone())),
            )?;
        }
        if let (Some((cx, cy)), Some(d)) = (tc.steady_centre, tc.steady_turning_diameter) {
            let circle: Vec<[f32; 2]> = (0..=180)
                .map(|k| {
                    let a = k as f64 * std::f64::consts::TAU / 180.0;
                    map(cx + 0.5 * d * a.cos(), cy + 0.5 * d * a.sin())
                })
                .collect();
            rec.log_static(
                entity(spec, "steady_circle"),
                &rerun::LineStrips2D::new([circle])
                    .with_colors([CIRCLE])
                    .with_labels([format!("steady turning diameter {d:.2} m")]),
            )?;
        }
        Ok(())
    }

    fn zigzag(&self, rec: &RecordingStream, spec: &ManoeuvreSpec, z: &Zigzag) -> Result<()> {
        let t = self.collector.times();
        let angle = crate::manoeuvre::figures::unwrapped(self.collector.series(&spec.signals[0].0));
        let command = self.collector.series(&spec.signals[1].0);
        let names = ["angle change", "command", "+ check angle", "- check angle"];
        let colors = [
            [70, 150, 255],
            [255, 150, 40],
            [150, 150, 150],
            [150, 150, 150],
        ];
        let lines = rerun::SeriesLines::new()
            .with_names(names)
            .with_colors(colors.map(|[r, g, b]| rerun::Color::from_rgb(r, g, b)));
        let series = entity(spec, "zigzag");
        rec.log_static(series.as_str(), &lines)?;
        let values: Vec<f64> = t
            .iter()
            .enumerate()
            .flat_map(|(k, _)| {
                [
                    angle[k] - z.reference,
                    command[k],
                    z.check_angle,
                    -z.check_angle,
                ]
            })
            .collect();
        send(rec, &series, t, &values, names.len())?;
        let peaks: Vec<(f64, f64)> = z.peaks.iter().flatten().copied().collect();
        if !peaks.is_empty() {
            let points = entity(spec, "overshoots");
            rec.log_static(
                points.as_str(),
                &rerun::SeriesPoints::new()
                    .with_names(["overshoot peaks"])
                    .with_colors([rerun::Color::from_rgb(235, 80, 80)])
                    .with_marker_sizes([6.0]),
            )?;
            let (times, values): (Vec<f64>, Vec<f64>) = peaks.into_iter().unzip();
            send(rec, &points, &times, &values, 1)?;
        }
        Ok(())
    }
}

/// `values` (`width` per time) as one multi-component scalar series on `sim_time`.
fn send(
    rec: &RecordingStream,
    entity: &str,
    times: &[f64],
    values: &[f64],
    width: usize,
) -> Result<()> {
    let time = TimeColumn::new_duration_secs("sim_time", times.iter().copied());
    let scalars = rerun::Scalars::new(values.iter().copied())
        .columns(std::iter::repeat_n(width, times.len()))?;
    rec.send_columns(entity, [time], scalars)?;
    Ok(())
}
