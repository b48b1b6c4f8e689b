//! Rerun `.rrd` recording of a run.
//!
//! Layout of the recording (timeline `sim_time`, no wall-clock `log_time`, so two runs of the
//! same scenario give the same data):
//! - `/<instance>/<causality>/<quantity>/<variable>`: one scalar series per recorded variable,
//!   grouped by causality and unit (e.g. `/plant/outputs/angle_rad/theta`), so a time-series view
//!   of a group shows comparable quantities together; each is named once with `SeriesLines`.
//! - `/probes/<name>`: derived signals.
//! - `/world`: `ViewCoordinates::FRD` (NED world, body x forward, z down); for an instance that
//!   outputs `x y z phi theta psi`, `/world/<instance>` carries its pose as a `Transform3D` and
//!   `/world/<instance>/hull` a 5.3 m × 0.53 m ellipsoid; `/world/<instance>_path/<k>` the NED
//!   trajectory in static segments (one per batch, never a growing strip). A reference vehicle
//!   (outputs `x_model z_model theta_model`, optionally `y_model phi_model psi_model`, else 0) is
//!   drawn the same way as `/world/<instance>_model`, so model and vehicle move side by side.
//!
//! Rows are buffered and sent with `send_columns` every [`BATCH`] rows per entity (slow
//! instances only at their own communication points). [`Sink::finish`] — called by the master
//! on success and on failure — sends what is buffered and drops the stream, which writes the
//! end-of-stream footer; `Drop` does the same if a panic unwinds past us.

use crate::master::{Layout, Row, Sink};
use crate::model_description::Causality;
use anyhow::{Context, Result};
use rerun::{RecordingStream, TimeColumn};
use std::path::{Path, PathBuf};

/// Rows per `send_columns` call.
pub const BATCH: usize = 4096;

/// Hull of the NPS AUV II: 5.3 m long, 0.53 m in diameter.
const HULL_HALF_SIZES: [f32; 3] = [2.65, 0.265, 0.265];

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
    path: PathBuf,
    series: Vec<Series>,
    poses: Vec<Pose>,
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
    /// Create the `.rrd` file with its blueprint and static data.
    pub fn create(path: &Path, layout: &Layout) -> Result<Self> {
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

        let blueprint = blueprint(layout, &series, &poses);
        let rec = rerun::RecordingStreamBuilder::new("auv_cosim")
            .with_blueprint(blueprint)
            .save(path)
            .with_context(|| format!("cannot create recording {}", path.display()))?;
        rec.set_log_time_enabled(false);
        rec.set_log_tick_enabled(false);
        rec.log_static("/world", &rerun::ViewCoordinates::FRD())?;
        for s in &series {
            let name = s.entity.rsplit('/').next().unwrap_or_default().to_string();
            rec.log_static(
                s.entity.as_str(),
                &rerun::SeriesLines::new().with_names([name]),
            )?;
        }
        for p in &poses {
            rec.log_static(
                format!("/world/{}/hull", p.name),
                &rerun::Ellipsoids3D::from_half_sizes([HULL_HALF_SIZES])
                    .with_colors([rerun::Color::from_rgb(240, 200, 40)]),
            )?;
        }
        Ok(Self {
            rec: Some(rec),
            path: path.to_path_buf(),
            series,
            poses,
        })
    }

    fn flush(&mut self) -> Result<()> {
        let Some(rec) = self.rec.as_ref() else {
            return Ok(());
        };
        for s in &mut self.series {
            if s.times.is_empty() {
                continue;
            }
            let n = s.times.len();
            let times = TimeColumn::new_duration_secs("sim_time", s.times.drain(..));
            let cols =
                rerun::Scalars::new(s.values.drain(..)).columns(std::iter::repeat_n(1, n))?;
            rec.send_columns(s.entity.as_str(), [times], cols)?;
        }
        for p in &mut self.poses {
            if p.times.is_empty() {
                continue;
            }
            let n = p.times.len();
            let times = TimeColumn::new_duration_secs("sim_time", p.times.drain(..));
            let cols = rerun::Transform3D::update_fields()
                .with_many_translation(p.translations.drain(..))
                .with_many_quaternion(p.quaternions.drain(..).map(rerun::Quaternion::from_xyzw))
                .columns(std::iter::repeat_n(1, n))?;
            rec.send_columns(format!("/world/{}", p.name), [times], cols)?;
            let mut strip: Vec<[f32; 3]> = p.last_point.into_iter().collect();
            strip.append(&mut p.path);
            p.last_point = strip.last().copied();
            if strip.len() >= 2 {
                rec.log_static(
                    format!("/world/{}_path/{:05}", p.name, p.segments),
                    &rerun::LineStrips3D::new([strip])
                        .with_colors([rerun::Color::from_rgb(80, 160, 255)]),
                )?;
                p.segments += 1;
            }
        }
        Ok(())
    }
}

fn blueprint(layout: &Layout, series: &[Series], poses: &[Pose]) -> rerun::blueprint::Blueprint {
    use rerun::blueprint::{
        Blueprint, ContainerLike, Horizontal, Spatial3DView, TimeSeriesView, Vertical,
    };
    // One plot per (instance, causality, quantity) group, preferring outputs; at most 6.
    let mut groups: Vec<String> = Vec::new();
    for s in series {
        let g = match s.entity.rsplit_once('/') {
            Some((g, _)) => g.to_string(),
            None => continue,
        };
        if !groups.contains(&g) {
            groups.push(g);
        }
    }
    groups.sort_by_key(|g| (!g.contains("/outputs/"), g.starts_with("/probes")));
    let mut plots: Vec<ContainerLike> = groups
        .iter()
        .filter(|g| !g.starts_with("/probes"))
        .take(6)
        .map(|g| {
            TimeSeriesView::new(g.trim_start_matches('/'))
                .with_origin(g.as_str())
                .into()
        })
        .collect();
    if !layout.probes.is_empty() {
        plots.push(TimeSeriesView::new("probes").with_origin("/probes").into());
    }
    let plots: ContainerLike = Vertical::new(plots).into();
    let root: ContainerLike = if poses.is_empty() {
        plots
    } else {
        Horizontal::new([
            Spatial3DView::new("vehicle (NED)")
                .with_origin("/world")
                .into(),
            plots,
        ])
        .into()
    };
    Blueprint::new(root)
}

impl Sink for RerunRecorder {
    fn row(&mut self, row: &Row) -> Result<()> {
        let mut full = false;
        for s in &mut self.series {
            if s.instance.is_none_or(|i| row.fresh[i]) {
                s.times.push(row.time);
                s.values.push(row.values[s.column]);
                full |= s.times.len() >= BATCH;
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
        let r = self.flush();
        if let Some(rec) = self.rec.take() {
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
