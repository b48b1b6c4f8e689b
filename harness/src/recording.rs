//! Rerun `.rrd` recording of a run.
//!
//! Layout of the recording (timeline `sim_time`, no wall-clock `log_time`, so two runs of the
//! same scenario give the same data):
//! - `/<instance>/<causality>/<quantity>/<variable>`: one scalar series per recorded variable,
//!   grouped by causality and unit (e.g. `/plant/outputs/angle_rad/theta`), so the streams tree
//!   shows comparable quantities together; each is named and coloured once with `SeriesLines`
//!   (its label in a plot, else `instance.variable`).
//! - `/probes/<name>`: derived signals.
//! - `/world`: `ViewCoordinates::FRD` (NED world, body x forward, z down); for an instance that
//!   outputs `x y z phi theta psi`, `/world/<instance>` carries its pose as a `Transform3D` and
//!   `/world/<instance>/hull` a 5.3 m × 0.53 m ellipsoid; `/world/<instance>_path/<k>` the NED
//!   trajectory in static segments (one per batch, never a growing strip). A reference vehicle
//!   (outputs `x_model z_model theta_model`, optionally `y_model phi_model psi_model`, else 0) is
//!   drawn the same way as `/world/<instance>_model`, so model and vehicle move side by side.
//!
//! The embedded blueprint ([`blueprint`]) opens on the 3-D view, following the vehicle, beside
//! the scenario's [`Plot`]s (or [`plots::defaults`]).
//!
//! Rows are buffered and sent with `send_columns` every [`BATCH`] rows per entity (slow
//! instances only at their own communication points). Building and sending those columns
//! (row ids, Arrow arrays, chunks) costs more than the simulation itself, so it runs on a
//! writer thread of its own ([`Batch`]), at most [`QUEUED`] batches behind the run.
//! [`Sink::finish`] — called by the master on success and on failure — sends what is
//! buffered, waits for the writer and drops the stream, which writes the end-of-stream
//! footer; `Drop` does the same if a panic unwinds past us.

use crate::master::{Layout, Row, Sink};
use crate::model_description::Causality;
use crate::plots::{self, Plot};
use anyhow::{Context, Result};
use rerun::{RecordingStream, TimeColumn};
use std::path::{Path, PathBuf};

mod blueprint;
pub mod ensemble;

/// Rows per `send_columns` call.
pub const BATCH: usize = 4096;

/// Batches waiting for the writer thread before [`Sink::row`] waits for it (bounds memory).
const QUEUED: usize = 2;

/// Hull of the NPS AUV II: 5.3 m long, 0.53 m in diameter.
const HULL_HALF_SIZES: [f32; 3] = [2.65, 0.265, 0.265];

/// The reference vehicle and its path.
const MODEL_COLOR: rerun::Color = rerun::Color(rerun::datatypes::Rgba32::from_rgb(90, 230, 120));

/// Line colours by position in a plot (a series takes the colour of its first appearance).
const PALETTE: [[u8; 3]; 6] = [
    [70, 150, 255],
    [255, 150, 40],
    [90, 210, 110],
    [235, 80, 80],
    [190, 120, 255],
    [230, 210, 60],
];

struct Series {
    entity: String,
    column: usize,
    /// `None` for probes (recorded every base step).
    instance: Option<usize>,
    times: Vec<f64>,
    values: Vec<f64>,
}

struct Pose {
    instance: usize,
    name: String,
    /// A reference model (`*_model` outputs) rather than the vehicle itself.
    model: bool,
    /// Columns of x y z φ θ ψ; `None` reads as 0.
    columns: [Option<usize>; 6],
    times: Vec<f64>,
    translations: Vec<[f32; 3]>,
    quaternions: Vec<[f32; 4]>,
    path: Vec<[f32; 3]>,
    last_point: Option<[f32; 3]>,
    segments: usize,
}

/// A [`Sink`] writing an `.rrd` file.
pub struct RerunRecorder {
    rec: Option<RecordingStream>,
    /// The writer thread and the queue to it (`None` once finished).
    writer: Option<Writer>,
    path: PathBuf,
    series: Vec<Series>,
    poses: Vec<Pose>,
    blueprint: blueprint::Blueprint,
    plots: Vec<Plot>,
    /// Canonical entity path of every column, for the views' queries.
    entities: Vec<String>,
    /// Smallest and largest finite value of every column so far (for the plots' value axes).
    extremes: Vec<(f64, f64)>,
    /// Columns that appear in a plot.
    plotted: Vec<usize>,
    time_range: (f64, f64),
    layout_sent: bool,
}

/// A vehicle's poses over one batch.
struct PoseColumns {
    entity: String,
    times: Vec<f64>,
    translations: Vec<[f32; 3]>,
    quaternions: Vec<[f32; 4]>,
}

/// One flush's worth of columns, sent by the writer thread.
#[derive(Default)]
struct Batch {
    /// Entity, times, values.
    scalars: Vec<(String, Vec<f64>, Vec<f64>)>,
    poses: Vec<PoseColumns>,
    /// Static path segments: entity, points, colour.
    paths: Vec<(String, Vec<[f32; 3]>, rerun::Color)>,
}

impl Batch {
    fn send(self, rec: &RecordingStream) -> Result<()> {
        for (entity, times, values) in self.scalars {
            let n = times.len();
            let times = TimeColumn::new_duration_secs("sim_time", times);
            let cols = rerun::Scalars::new(values).columns(std::iter::repeat_n(1, n))?;
            rec.send_columns(entity, [times], cols)?;
        }
        for p in self.poses {
            let n = p.times.len();
            let times = TimeColumn::new_duration_secs("sim_time", p.times);
            let cols = rerun::Transform3D::update_fields()
                .with_many_translation(p.translations)
                .with_many_quaternion(p.quaternions.into_iter().map(rerun::Quaternion::from_xyzw))
                .columns(std::iter::repeat_n(1, n))?;
            rec.send_columns(p.entity, [times], cols)?;
        }
        for (entity, strip, color) in self.paths {
            rec.log_static(
                entity,
                &rerun::LineStrips3D::new([strip]).with_colors([color]),
            )?;
        }
        Ok(())
    }
}

/// The writer thread: sends every [`Batch`] it receives, stops at the first error.
struct Writer {
    queue: std::sync::mpsc::SyncSender<Batch>,
    thread: std::thread::JoinHandle<Result<()>>,
}

impl Writer {
    fn spawn(rec: RecordingStream) -> Result<Self> {
        let (queue, batches) = std::sync::mpsc::sync_channel::<Batch>(QUEUED);
        let thread = std::thread::Builder::new()
            .name("rrd-writer".into())
            .spawn(move || batches.into_iter().try_for_each(|b| b.send(&rec)))
            .context("cannot start the recording's writer thread")?;
        Ok(Self { queue, thread })
    }

    /// Queue `batch`; `false` when the writer has stopped (its error comes from [`Writer::join`]).
    fn send(&self, batch: Batch) -> bool {
        self.queue.send(batch).is_ok()
    }

    /// Wait until everything queued is sent.
    fn join(self) -> Result<()> {
        drop(self.queue);
        self.thread
            .join()
            .unwrap_or_else(|_| Err(anyhow::anyhow!("the recording's writer thread panicked")))
    }
}

/// Path-friendly name of a unit group.
fn quantity(unit: Option<&str>) -> String {
    match unit {
        None | Some("") | Some("1") => "value".into(),
        Some("m") => "length_m".into(),
        Some("m/s") => "velocity_m_s".into(),
        Some("rad") => "angle_rad".into(),
        Some("rad/s") => "rate_rad_s".into(),
        Some("rpm") => "speed_rpm".into(),
        Some("N") => "force_N".into(),
        Some(u) => u
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect(),
    }
}

fn causality_group(c: Causality) -> &'static str {
    match c {
        Causality::Output => "outputs",
        Causality::Input => "inputs",
        Causality::Parameter | Causality::CalculatedParameter => "parameters",
        _ => "locals",
    }
}

/// ZYX Euler angles (roll φ, pitch θ, yaw ψ) to a quaternion [x, y, z, w].
pub fn euler_to_quat(phi: f64, theta: f64, psi: f64) -> [f32; 4] {
    let (sr, cr) = (phi / 2.0).sin_cos();
    let (sp, cp) = (theta / 2.0).sin_cos();
    let (sy, cy) = (psi / 2.0).sin_cos();
    [
        (sr * cp * cy - cr * sp * sy) as f32,
        (cr * sp * cy + sr * cp * sy) as f32,
        (cr * cp * sy - sr * sp * cy) as f32,
        (cr * cp * cy + sr * sp * sy) as f32,
    ]
}

/// The entity path a channel is recorded under.
pub fn entity_for(layout: &Layout, c: usize) -> String {
    let ch = &layout.channels[c];
    format!(
        "/{}/{}/{}/{}",
        layout.instances[ch.instance].name,
        causality_group(ch.causality),
        quantity(ch.unit.as_deref()),
        ch.variable
    )
}

impl RerunRecorder {
    /// Create the `.rrd` file with its static data; the recording opens on `plots` (empty:
    /// [`plots::defaults`]) beside the 3-D view.
    pub fn create(path: &Path, layout: &Layout, plots: &[Plot]) -> Result<Self> {
        let plots = if plots.is_empty() {
            plots::defaults(layout)
        } else {
            plots.to_vec()
        };
        let mut series = Vec::new();
        for c in 0..layout.channels.len() {
            series.push(Series {
                entity: entity_for(layout, c),
                column: c,
                instance: Some(layout.channels[c].instance),
                times: Vec::new(),
                values: Vec::new(),
            });
        }
        for (p, name) in layout.probes.iter().enumerate() {
            series.push(Series {
                entity: format!("/probes/{name}"),
                column: layout.channels.len() + p,
                instance: None,
                times: Vec::new(),
                values: Vec::new(),
            });
        }
        let mut poses = Vec::new();
        for (i, inst) in layout.instances.iter().enumerate() {
            let col = |v: &str| {
                (0..layout.channels.len())
                    .find(|&c| layout.channels[c].instance == i && layout.channels[c].variable == v)
            };
            // (suffix, which of x y z φ θ ψ must exist): a vehicle has all six;
            // a pitch-plane reference model at least x, z and θ.
            for (suffix, required) in [
                ("", [true; 6]),
                ("_model", [true, false, true, false, true, false]),
            ] {
                let columns =
                    ["x", "y", "z", "phi", "theta", "psi"].map(|v| col(&format!("{v}{suffix}")));
                if columns.iter().zip(required).any(|(c, r)| r && c.is_none()) {
                    continue;
                }
                poses.push(Pose {
                    instance: i,
                    name: format!("{}{suffix}", inst.name),
                    model: !suffix.is_empty(),
                    columns,
                    times: Vec::new(),
                    translations: Vec::new(),
                    quaternions: Vec::new(),
                    path: Vec::new(),
                    last_point: None,
                    segments: 0,
                });
            }
        }

        let rec = rerun::RecordingStreamBuilder::new(APP_ID)
            .save(path)
            .with_context(|| format!("cannot create recording {}", path.display()))?;
        rec.set_log_time_enabled(false);
        rec.set_log_tick_enabled(false);
        rec.log_static("/world", &rerun::ViewCoordinates::FRD())?;
        let names = plots::legend_names(layout, &plots);
        let mut colors: Vec<Option<[u8; 3]>> = vec![None; names.len()];
        for p in &plots {
            for (k, &c) in p.series.iter().enumerate() {
                colors[c].get_or_insert(PALETTE[k % PALETTE.len()]);
            }
        }
        for s in &series {
            let mut lines = rerun::SeriesLines::new().with_names([names[s.column].as_str()]);
            if let Some([r, g, b]) = colors[s.column] {
                lines = lines.with_colors([rerun::Color::from_rgb(r, g, b)]);
            }
            rec.log_static(s.entity.as_str(), &lines)?;
        }
        for p in &poses {
            // The reference vehicle is an outline a little larger than the hull, so it stays
            // visible where it coincides with the vehicle.
            let hull = if p.model {
                rerun::Ellipsoids3D::from_half_sizes([HULL_HALF_SIZES.map(|h| 1.2 * h)])
                    .with_colors([MODEL_COLOR])
            } else {
                rerun::Ellipsoids3D::from_half_sizes([HULL_HALF_SIZES])
                    .with_colors([rerun::Color::from_rgb(240, 200, 40)])
                    .with_fill_mode(rerun::components::FillMode::Solid)
            };
            rec.log_static(format!("/world/{}/hull", p.name), &hull)?;
        }
        let entities = series
            .iter()
            .map(|s| rerun::EntityPath::from(s.entity.as_str()).to_string())
            .collect();
        let mut plotted: Vec<usize> = plots.iter().flat_map(|p| p.series.clone()).collect();
        plotted.sort_unstable();
        plotted.dedup();
        let t_end = layout.start_time + layout.steps as f64 * layout.step;
        Ok(Self {
            writer: Some(Writer::spawn(rec.clone())?),
            rec: Some(rec),
            path: path.to_path_buf(),
            extremes: vec![(f64::INFINITY, f64::NEG_INFINITY); series.len()],
            series,
            poses,
            blueprint: blueprint::Blueprint::new(APP_ID)?,
            plots,
            entities,
            plotted,
            time_range: (layout.start_time, t_end),
            layout_sent: false,
        })
    }

    /// Send the layout; the 3-D eye starts at the vehicle's pose in `first` (the first row).
    fn send_layout(&mut self, first: Option<&Row>) -> Result<()> {
        self.layout_sent = true;
        let Some(rec) = self.rec.as_ref() else {
            return Ok(());
        };
        let eye = self.poses.iter().find(|p| !p.model).map(|p| {
            let v = |k: usize| match (first, p.columns[k]) {
                (Some(row), Some(c)) => row.values[c],
                _ => 0.0,
            };
            blueprint::Eye {
                track: format!("/world/{}/hull", p.name),
                target: [v(0), v(1), v(2)],
                heading: v(5),
            }
        });
        self.blueprint
            .layout(&self.plots, &self.entities, eye.as_ref(), self.time_range)?;
        self.blueprint.send(rec);
        Ok(())
    }

    /// Hand everything buffered to the writer thread.
    fn flush(&mut self) -> Result<()> {
        let Some(writer) = self.writer.as_ref() else {
            return Ok(());
        };
        let mut batch = Batch::default();
        for s in &mut self.series {
            if !s.times.is_empty() {
                let times = take(&mut s.times);
                let values = take(&mut s.values);
                batch.scalars.push((s.entity.clone(), times, values));
            }
        }
        for p in &mut self.poses {
            if p.times.is_empty() {
                continue;
            }
            batch.poses.push(PoseColumns {
                entity: format!("/world/{}", p.name),
                times: take(&mut p.times),
                translations: take(&mut p.translations),
                quaternions: take(&mut p.quaternions),
            });
            let mut strip: Vec<[f32; 3]> = p.last_point.into_iter().collect();
            strip.append(&mut p.path);
            p.last_point = strip.last().copied();
            if strip.len() >= 2 {
                let color = if p.model {
                    MODEL_COLOR
                } else {
                    rerun::Color::from_rgb(80, 160, 255)
                };
                let entity = format!("/world/{}_path/{:05}", p.name, p.segments);
                batch.paths.push((entity, strip, color));
                p.segments += 1;
            }
        }
        if writer.send(batch) {
            Ok(())
        } else {
            self.join_writer()
        }
    }

    /// Wait for the writer thread; its error if it stopped on one.
    fn join_writer(&mut self) -> Result<()> {
        match self.writer.take() {
            Some(w) => w
                .join()
                .with_context(|| format!("writing {}", self.path.display())),
            None => Ok(()),
        }
    }
}

/// The buffered values, leaving room for the next batch.
fn take<T>(v: &mut Vec<T>) -> Vec<T> {
    std::mem::replace(v, Vec::with_capacity(BATCH))
}

/// Application id of every recording (and of its blueprint).
const APP_ID: &str = "auv_cosim";

impl Sink for RerunRecorder {
    fn row(&mut self, row: &Row) -> Result<()> {
        if !self.layout_sent {
            self.send_layout(Some(row))?;
        }
        let mut full = false;
        for s in &mut self.series {
            if s.instance.is_none_or(|i| row.fresh[i]) {
                s.times.push(row.time);
                s.values.push(row.values[s.column]);
                full |= s.times.len() >= BATCH;
            }
        }
        for &c in &self.plotted {
            let v = row.values[c];
            if v.is_finite() {
                let (lo, hi) = &mut self.extremes[c];
                *lo = lo.min(v);
                *hi = hi.max(v);
            }
        }
        for p in &mut self.poses {
            if row.fresh[p.instance] {
                let v = |k: usize| p.columns[k].map_or(0.0, |c| row.values[c]);
                let pos = [v(0) as f32, v(1) as f32, v(2) as f32];
                p.times.push(row.time);
                p.translations.push(pos);
                p.quaternions.push(euler_to_quat(v(3), v(4), v(5)));
                p.path.push(pos);
            }
        }
        if full {
            self.flush()?;
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        if self.rec.is_none() {
            return Ok(());
        }
        let mut r = self.flush();
        r = r.and(self.join_writer());
        if !self.layout_sent {
            r = r.and(self.send_layout(None));
        }
        let ranges: Vec<Option<(f64, f64)>> = self
            .plots
            .iter()
            .map(|p| {
                let (lo, hi) = p
                    .series
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &c| {
                        (a.min(self.extremes[c].0), b.max(self.extremes[c].1))
                    });
                (lo <= hi).then(|| blueprint::padded(lo, hi))
            })
            .collect();
        r = r.and(self.blueprint.value_ranges(&ranges));
        if let Some(rec) = self.rec.take() {
            self.blueprint.send(&rec);
            rec.flush_blocking()
                .with_context(|| format!("writing {}", self.path.display()))?;
            drop(rec);
        }
        r
    }
}

impl Drop for RerunRecorder {
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternion_of_pure_yaw() {
        let q = euler_to_quat(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let s = std::f32::consts::FRAC_1_SQRT_2;
        assert!((q[2] - s).abs() < 1e-6 && (q[3] - s).abs() < 1e-6, "{q:?}");
    }
}
