//! Rerun `.rrd` recording of a run.
//!
//! Layout of the recording (timeline `sim_time`, no wall-clock `log_time`, so two runs of the
//! same scenario give the same data):
//! - `/plots/<title>`: the series of each plot (`[[plots]]`, or [`plots::defaults`]), in plot
//!   order, as one multi-component `Scalars` row per recorded base step; a slower instance's
//!   series of the plot under `/plots/<title>/<instance>`, one row per communication point
//!   of that instance. A series in two plots is in both.
//! - `/<instance>/<causality>` (`/plant/outputs`, `/plant/inputs`, `/mfc/outputs`): the
//!   instance's other recorded variables, one series each, the same way; `/probes`: the other
//!   probes. Every series is named once with a static `SeriesLines` (by its label in a plot,
//!   else `instance.variable`) and coloured by its place in its plot.
//! - `/stats/<instance>/step_time`: the mean wall time of its DoStep calls, now and then, when
//!   the run collects statistics (`stats`; the only wall-clock data in a recording).
//! - `/world`: `ViewCoordinates::FRD` (NED world, body x forward, z down); for an instance that
//!   outputs `x y z phi theta psi`, `/world/<instance>` carries its pose as a `Transform3D` and
//!   `/world/<instance>/hull` a 5.3 m × 0.53 m ellipsoid; `/world/<instance>_path/<k>` the NED
//!   trajectory in static segments (one per batch, never a growing strip). A reference vehicle
//!   (outputs `x_model z_model theta_model`, optionally `y_model phi_model psi_model`, else 0) is
//!   drawn the same way as `/world/<instance>_model`, so model and vehicle move side by side.
//!
//! Why this grouping: the series of one entity share its time and row-id columns (24 bytes a
//! row, the size of three values). One entity per series gave 47 MB for a 200 s `dive_mfc`, a
//! fifth of it values; these groups give 16.9 MB, 9.7 MB with the file's LZ4 compression. And
//! a view shows whole entities: one that showed only some series of an entity (Rerun's
//! `visible_series`) would still list the others in its legend. The embedded blueprint
//! ([`blueprint`]) opens on the 3-D view, following the vehicle, beside one view per plot.
//!
//! The recording goes to an `.rrd` file, to a live viewer, or to both ([`live`]): the same
//! messages to each.
//!
//! Each row is handed in blocks ([`crate::blocks`]) to the writer thread (`rrd-writer`,
//! [`columns`]), which builds the chunks ([`columns::BATCH`] rows per entity) and writes them.
//! [`Sink::finish`] — called by the master on success and on failure — sends what is
//! buffered, waits for the writer, drops the stream and writes the file's footer ([`file`]);
//! `Drop` does the same if a panic unwinds past us.

use crate::master::{Layout, Row, Sink};
use crate::model_description::Causality;
use crate::plots::{self, Plot};
use anyhow::{Context, Result};
use rerun::{EntityPath, EntityPathPart, RecordingStream};
use std::path::Path;

pub mod blueprint;
pub mod columns;
pub mod ensemble;
mod file;
pub mod live;
pub mod manoeuvre;
mod stats;

use crate::blocks::BlockWriter;
use columns::{Columns, Group, Pose};

/// Hull of the NPS AUV II: 5.3 m long, 0.53 m in diameter.
const HULL_HALF_SIZES: [f32; 3] = [2.65, 0.265, 0.265];

/// The reference vehicle and its path.
const MODEL_COLOR: rerun::Color = rerun::Color(rerun::datatypes::Rgba32::from_rgb(90, 230, 120));

/// Line colours by position in a plot.
const PALETTE: [[u8; 3]; 6] = [
    [70, 150, 255],
    [255, 150, 40],
    [90, 210, 110],
    [235, 80, 80],
    [190, 120, 255],
    [230, 210, 60],
];

/// A [`Sink`] writing an `.rrd` file, streaming to a viewer, or both.
pub struct RerunRecorder {
    rec: Option<RecordingStream>,
    out: live::Out,
    /// The writer thread, which returns the value ranges (`None` once finished).
    writer: Option<BlockWriter<Vec<(f64, f64)>>>,
    /// What the recording goes to, for messages: the file, else the viewer's URL.
    name: String,
    /// The vehicle the 3-D view follows: its name and the columns of x y z ψ.
    eye: Option<(String, [Option<usize>; 4])>,
    blueprint: blueprint::Blueprint,
    plots: Vec<Plot>,
    /// The plots as the views show them: the group entities and which of their series.
    views: Vec<blueprint::PlotView>,
    /// The `[[manoeuvre]]` tables drawn at the end ([`manoeuvre`]), their series, and their
    /// 2-D views.
    manoeuvres: Option<manoeuvre::Marks>,
    maps: Vec<blueprint::MapView>,
    /// Smallest and largest finite value of every column (from the writer, once it is done).
    extremes: Vec<(f64, f64)>,
    time_range: (f64, f64),
    layout_sent: bool,
    step_times: stats::StepTimes,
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

/// The entity path of `parts` (each part escaped as needed: `y[1]`, a plot title).
fn path_of(parts: &[&str]) -> EntityPath {
    EntityPath::new(parts.iter().map(|p| EntityPathPart::new(*p)).collect())
}

/// The vehicles the 3-D view draws: an instance with outputs `x y z phi theta psi`, and a
/// pitch-plane reference model (`x_model z_model theta_model`, the others optional).
fn poses(layout: &Layout) -> Vec<Pose> {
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
    poses
}

/// The series of a run in entities: each plot's under `/plots/<title>` in plot order (a
/// slower instance's under `/plots/<title>/<instance>`, since an entity's series share their
/// rows), so that a view shows whole entities: a view that showed only some series of an
/// entity would still list the others in its legend. The series in no plot are recorded by
/// instance and causality, `/<instance>/<causality>` (probes `/probes`), in column order.
/// Beside each group, the colour of each of its series: by its place in its plot, else in its
/// group.
fn groups(layout: &Layout, plots: &[Plot]) -> Vec<(Group, Vec<[u8; 3]>)> {
    let nc = layout.channels.len();
    // The instance whose communication points a column is recorded at (`None`: every row).
    let rows_of = |c: usize| {
        let i = layout.channels.get(c)?.instance;
        (layout.instances[i].decimation > 1).then_some(i)
    };
    let mut groups: Vec<(Group, Vec<[u8; 3]>)> = Vec::new();
    let mut add = |parts: Vec<&str>, c: usize, place: Option<usize>| {
        let entity = path_of(&parts);
        let at = match groups.iter().position(|(g, _)| g.entity == entity) {
            Some(at) => at,
            None => {
                let group = Group {
                    entity,
                    columns: Vec::new(),
                    instance: rows_of(c),
                    times: Vec::new(),
                    values: Vec::new(),
                };
                groups.push((group, Vec::new()));
                groups.len() - 1
            }
        };
        let (g, colors) = &mut groups[at];
        colors.push(PALETTE[place.unwrap_or(g.columns.len()) % PALETTE.len()]);
        g.columns.push(c);
    };
    for p in plots {
        for (k, &c) in p.series.iter().enumerate() {
            let mut parts = vec!["plots", p.title.as_str()];
            parts.extend(rows_of(c).map(|i| layout.instances[i].name.as_str()));
            add(parts, c, Some(k));
        }
    }
    let plotted: Vec<usize> = plots.iter().flat_map(|p| p.series.clone()).collect();
    for c in (0..nc + layout.probes.len()).filter(|c| !plotted.contains(c)) {
        let parts = match layout.channels.get(c) {
            Some(ch) => vec![
                layout.instances[ch.instance].name.as_str(),
                causality_group(ch.causality),
            ],
            None => vec!["probes"],
        };
        add(parts, c, None);
    }
    groups
}

/// Each plot as a view of its entities (see [`groups`]).
fn plot_views(plots: &[Plot], groups: &[&Group]) -> Vec<blueprint::PlotView> {
    plots
        .iter()
        .map(|p| {
            let mine = path_of(&["plots", p.title.as_str()]);
            blueprint::PlotView {
                name: p.name.clone(),
                queries: groups
                    .iter()
                    .filter(|g| g.entity == mine || g.entity.parent().as_ref() == Some(&mine))
                    .map(|g| g.entity.to_string())
                    .collect(),
            }
        })
        .collect()
}

impl RerunRecorder {
    /// Create the `.rrd` file with its static data; the recording opens on `plots` (empty:
    /// [`plots::defaults`]) beside the 3-D view.
    pub fn create(path: &Path, layout: &Layout, plots: &[Plot]) -> Result<Self> {
        Self::open(Some(path), None, layout, plots)
    }

    /// [`RerunRecorder::create`] for the file at `path` (if any) and the `viewer` (if any):
    /// the same messages to each.
    pub fn open(
        path: Option<&Path>,
        viewer: Option<live::Viewer>,
        layout: &Layout,
        plots: &[Plot],
    ) -> Result<Self> {
        let name = match (path, &viewer) {
            (Some(p), _) => p.display().to_string(),
            (None, Some(v)) => format!("the stream to {}", v.url()),
            (None, None) => anyhow::bail!("a recording needs a file or a viewer"),
        };
        let plots = if plots.is_empty() {
            plots::defaults(layout)
        } else {
            plots.to_vec()
        };
        let groups = groups(layout, &plots);
        let poses = poses(layout);

        let file = path.map(file::RrdFile::create).transpose()?;
        let out = live::Out::new(file, viewer);
        let rec = rerun::RecordingStreamBuilder::new(APP_ID)
            .buffered()
            .with_context(|| format!("cannot create recording {name}"))?;
        rec.set_sink(Box::new(out.clone()));
        rec.set_log_time_enabled(false);
        rec.set_log_tick_enabled(false);
        let store = rec
            .store_info()
            .context("the recording stream has no store")?
            .store_id;
        rec.log_static("/world", &rerun::ViewCoordinates::FRD())?;
        let names = plots::legend_names(layout, &plots);
        for (g, colors) in &groups {
            let lines = rerun::SeriesLines::new()
                .with_names(g.columns.iter().map(|&c| names[c].as_str()))
                .with_colors(
                    colors
                        .iter()
                        .map(|&[r, g, b]| rerun::Color::from_rgb(r, g, b)),
                );
            rec.log_static(g.entity.clone(), &lines)?;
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
            .with_context(|| format!("writing {name}"))?;
        let views = plot_views(&plots, &groups.iter().map(|(g, _)| g).collect::<Vec<_>>());
        let groups = groups.into_iter().map(|(g, _)| g).collect();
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
            groups,
            poses,
            plotted,
            width,
            instances,
            rec: rec.clone(),
            out: out.clone(),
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
            out,
            name,
            eye,
            extremes: Vec::new(),
            blueprint: blueprint::Blueprint::new(APP_ID)?,
            plots,
            views,
            manoeuvres: None,
            maps: Vec::new(),
            time_range: (layout.start_time, t_end),
            layout_sent: false,
            step_times: stats::StepTimes::new(layout),
        })
    }

    /// The recording also draws the figures of `specs` ([`manoeuvre`]) when the run ends, each
    /// in a view of its own.
    pub fn with_manoeuvres(
        mut self,
        specs: &[crate::manoeuvre::ManoeuvreSpec],
        layout: &Layout,
    ) -> Self {
        if specs.is_empty() {
            return self;
        }
        let marks = manoeuvre::Marks::new(specs, layout);
        self.views.extend(marks.plots(specs));
        self.maps = marks.maps(specs);
        self.manoeuvres = Some(marks);
        self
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
            .layout(&self.views, &self.maps, eye.as_ref(), self.time_range)?;
        self.blueprint.send(rec);
        Ok(())
    }

    /// Wait for the writer thread; its error if it stopped on one.
    fn join_writer(&mut self) -> Result<()> {
        match self.writer.take() {
            Some(w) => {
                self.extremes = w
                    .finish()
                    .with_context(|| format!("writing {}", self.name))?;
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
        if let Some(m) = self.manoeuvres.as_mut() {
            m.row(row)?;
        }
        // A writer that stopped on an error: that error ends the run.
        if self.writer.as_mut().is_some_and(|w| !w.push(row)) {
            return self.join_writer();
        }
        match self.rec.as_ref() {
            Some(rec) => self.step_times.row(rec, row),
            None => Ok(()),
        }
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
        if let (Some(m), Some(rec)) = (self.manoeuvres.as_ref(), self.rec.as_ref()) {
            r = r.and(m.draw(rec));
        }
        if let Some(rec) = self.rec.take() {
            self.blueprint.send(&rec);
            rec.flush_blocking()
                .with_context(|| format!("writing {}", self.name))?;
            drop(rec);
            self.out
                .finish()
                .map_err(anyhow::Error::msg)
                .with_context(|| format!("writing {}", self.name))?;
        }
        r
    }
}

impl Drop for RerunRecorder {
    fn drop(&mut self) {
        let _ = self.finish();
    }
}
