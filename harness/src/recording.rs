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
//! Each row is handed in blocks ([`crate::blocks`]) to the writer thread (`rrd-writer`,
//! [`columns`]), which builds the chunks ([`columns::BATCH`] rows per series) and writes them.
//! [`Sink::finish`] — called by the master on success and on failure — sends what is
//! buffered, waits for the writer, drops the stream and writes the file's footer ([`file`]);
//! `Drop` does the same if a panic unwinds past us.

use crate::master::{Layout, Row, Sink};
use crate::model_description::Causality;
use crate::plots::{self, Plot};
use anyhow::{Context, Result};
use rerun::RecordingStream;
use std::path::{Path, PathBuf};

mod blueprint;
mod columns;
pub mod ensemble;
mod file;

use crate::blocks::BlockWriter;
use columns::{Columns, Pose, Series};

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

/// A [`Sink`] writing an `.rrd` file.
pub struct RerunRecorder {
    rec: Option<RecordingStream>,
    file: file::RrdFile,
    /// The writer thread, which returns the value ranges (`None` once finished).
    writer: Option<BlockWriter<Vec<(f64, f64)>>>,
    path: PathBuf,
    /// The vehicle the 3-D view follows: its name and the columns of x y z ψ.
    eye: Option<(String, [Option<usize>; 4])>,
    blueprint: blueprint::Blueprint,
    plots: Vec<Plot>,
    /// Canonical entity path of every column, for the views' queries.
    entities: Vec<String>,
    /// Smallest and largest finite value of every column (from the writer, once it is done).
    extremes: Vec<(f64, f64)>,
    time_range: (f64, f64),
    layout_sent: bool,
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
        let series_of = |entity: String, column, instance| Series {
            entity: entity.as_str().into(),
            column,
            instance,
            times: Vec::new(),
            values: Vec::new(),
        };
        let mut series: Vec<Series> = (0..layout.channels.len())
            .map(|c| series_of(entity_for(layout, c), c, Some(layout.channels[c].instance)))
            .collect();
        for (p, name) in layout.probes.iter().enumerate() {
            let column = layout.channels.len() + p;
            series.push(series_of(format!("/probes/{name}"), column, None));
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

        let file = file::RrdFile::create(path)?;
        let rec = rerun::RecordingStreamBuilder::new(APP_ID)
            .buffered()
            .with_context(|| format!("cannot create recording {}", path.display()))?;
        rec.set_sink(Box::new(file.clone()));
        rec.set_log_time_enabled(false);
        rec.set_log_tick_enabled(false);
        let store = rec
            .store_info()
            .context("the recording stream has no store")?
            .store_id;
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
            rec.log_static(s.entity.clone(), &lines)?;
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
        // Encode the static data now, beside the run, not all at the end when `finish` flushes.
        rec.flush_async()
            .with_context(|| format!("writing {}", path.display()))?;
        let entities = series.iter().map(|s| s.entity.to_string()).collect();
        let eye = poses
            .iter()
            .find(|p| !p.model)
            .map(|p| (p.name.clone(), [0, 1, 2, 5].map(|k| p.columns[k])));
        let mut plotted: Vec<usize> = plots.iter().flat_map(|p| p.series.clone()).collect();
        plotted.sort_unstable();
        plotted.dedup();
        let t_end = layout.start_time + layout.steps as f64 * layout.step;
        let width = layout.channels.len() + layout.probes.len();
        let instances = layout.instances.len();
        let mut columns = Columns {
            extremes: vec![(f64::INFINITY, f64::NEG_INFINITY); width],
            series,
            poses,
            plotted,
            width,
            instances,
            rec: rec.clone(),
            file: file.clone(),
            store,
        };
        Ok(Self {
            writer: Some(BlockWriter::spawn(
                "rrd-writer",
                width,
                instances,
                move |blocks| {
                    for b in blocks {
                        columns.absorb(&b)?;
                    }
                    columns.write()?;
                    Ok(columns.extremes)
                },
            )?),
            rec: Some(rec),
            file,
            path: path.to_path_buf(),
            eye,
            extremes: Vec::new(),
            blueprint: blueprint::Blueprint::new(APP_ID)?,
            plots,
            entities,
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
        let eye = self.eye.as_ref().map(|(name, columns)| {
            let v = |k: usize| match (first, columns[k]) {
                (Some(row), Some(c)) => row.values[c],
                _ => 0.0,
            };
            blueprint::Eye {
                track: format!("/world/{name}/hull"),
                target: [v(0), v(1), v(2)],
                heading: v(3),
            }
        });
        self.blueprint
            .layout(&self.plots, &self.entities, eye.as_ref(), self.time_range)?;
        self.blueprint.send(rec);
        Ok(())
    }

    /// Wait for the writer thread; its error if it stopped on one.
    fn join_writer(&mut self) -> Result<()> {
        match self.writer.take() {
            Some(w) => {
                self.extremes = w
                    .finish()
                    .with_context(|| format!("writing {}", self.path.display()))?;
                Ok(())
            }
            None => Ok(()),
        }
    }
}

/// Application id of every recording (and of its blueprint).
const APP_ID: &str = "auv_cosim";

impl Sink for RerunRecorder {
    fn row(&mut self, row: &Row) -> Result<()> {
        if !self.layout_sent {
            self.send_layout(Some(row))?;
        }
        // A writer that stopped on an error: that error ends the run.
        if self.writer.as_mut().is_some_and(|w| !w.push(row)) {
            return self.join_writer();
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        if self.rec.is_none() {
            return Ok(());
        }
        let mut r = self.join_writer();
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
                    .filter_map(|&c| self.extremes.get(c))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), e| {
                        (a.min(e.0), b.max(e.1))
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
            self.file
                .finish()
                .map_err(anyhow::Error::msg)
                .with_context(|| format!("writing {}", self.path.display()))?;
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
