//! The viewer layout embedded in the recording: the 3-D view beside the scenario's plots.
//!
//! Written as blueprint archetypes into a blueprint store of its own (as the SDK's
//! `Blueprint::send` does), because the parts that make the recording readable at a glance are
//! view properties the SDK 0.36 builder does not expose: the 3-D eye that follows the vehicle,
//! and each plot's time axis (the whole run) and value axis (the range its series took). The
//! layout goes out before the first row, so a recording cut short still opens on it; the value
//! ranges follow at the end, when they are known. Views and containers get fixed ids (their
//! index), so the same scenario always gives the same blueprint.

use anyhow::{Context, Result};
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg, StoreId};
use rerun::external::re_sdk_types::blueprint::{archetypes as bp, components as bc};
use rerun::external::re_sdk_types::{components, datatypes};
use rerun::RecordingStream;

/// Where the eye sits relative to the vehicle at the start, in its heading frame (forward,
/// starboard, down) [m]: behind, to starboard and above, so the hull fills a good part of the
/// view and the path ahead runs left to right and downward.
const EYE_OFFSET: [f64; 3] = [-14.0, 28.0, -9.0];

/// Playback speed the recording opens with: 200 s of dive in 20 s.
const PLAYBACK_SPEED: f64 = 10.0;

/// The blueprint of one recording and the stream its messages are built in.
pub struct Blueprint {
    stream: RecordingStream,
    storage: rerun::sink::MemorySinkStorage,
    id: StoreId,
    /// Number of plot views: view `k` has id [`view_id`]`(k + 1)`; the 3-D view is 0.
    plots: usize,
    activated: bool,
}

/// One time-series view: its name and the entities it shows (paths, or patterns such as
/// `/a/**`).
pub struct PlotView {
    pub name: String,
    pub queries: Vec<String>,
}

/// One 2-D view: its name and the entity it is rooted at (it shows everything below it).
pub struct MapView {
    pub name: String,
    pub origin: String,
}

/// The 3-D view's eye: it follows the entity `track` (a hull), starting at `EYE_OFFSET` from
/// the vehicle's first position `target`, turned by its first heading \[rad\].
pub struct Eye {
    pub track: String,
    pub target: [f64; 3],
    pub heading: f64,
}

/// Deterministic UUID bytes for container or view number `n` (kind 1 = view, 2 = container).
pub fn id_bytes(kind: u8, n: usize) -> [u8; 16] {
    let mut b = [0u8; 16];
    b[..4].copy_from_slice(b"auv-");
    b[4] = kind;
    b[6] = 0x40; // version-4 layout (the variant bit is the top bit of n's word)
    b[8..16].copy_from_slice(&(n as u64 | 0x8000_0000_0000_0000).to_be_bytes());
    b
}

pub fn id_string(b: [u8; 16]) -> String {
    let h: String = b.iter().map(|x| format!("{x:02x}")).collect();
    format!(
        "{}-{}-{}-{}-{}",
        &h[..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..]
    )
}

pub fn view_id(n: usize) -> String {
    format!("view/{}", id_string(id_bytes(1, n)))
}

fn container_id(n: usize) -> String {
    format!("container/{}", id_string(id_bytes(2, n)))
}

impl Blueprint {
    /// A new, empty blueprint store for the application `app`.
    pub fn new(app: &'static str) -> Result<Self> {
        let (stream, storage) = rerun::RecordingStreamBuilder::new(app)
            .blueprint()
            .memory()
            .context("cannot create the blueprint stream")?;
        stream.set_time_sequence("blueprint", 0);
        let id = stream
            .store_info()
            .map(|i| i.store_id.clone())
            .context("blueprint stream without store info")?;
        Ok(Self {
            stream,
            storage,
            id,
            plots: 0,
            activated: false,
        })
    }

    /// Log the layout: `eye` (if there is a vehicle) and the `maps` stacked on the left, the
    /// plots stacked on the right, each over the whole run `t0..t1` \[s\].
    pub fn layout(
        &mut self,
        plots: &[PlotView],
        maps: &[MapView],
        eye: Option<&Eye>,
        (t0, t1): (f64, f64),
    ) -> Result<()> {
        let s = &self.stream;
        let nanos = |t: f64| datatypes::TimeInt((t * 1e9).round() as i64);
        let range = bc::TimeRange(datatypes::TimeRange {
            start: datatypes::TimeRangeBoundary::Absolute(nanos(t0)),
            end: datatypes::TimeRangeBoundary::Absolute(nanos(t1)),
        });
        let mut stacked = Vec::new();
        for (k, p) in plots.iter().enumerate() {
            let view = view_id(k + 1);
            let queries = p
                .queries
                .iter()
                .map(|q| bc::QueryExpression(format!("+ {q}").into()));
            s.log(
                format!("{view}/ViewContents"),
                &bp::ViewContents::new(queries),
            )?;
            s.log(
                view.as_str(),
                &bp::ViewBlueprint::new(bc::ViewClass("TimeSeries".into()))
                    .with_display_name(components::Name(p.name.clone().into()))
                    .with_space_origin("/"),
            )?;
            s.log(
                format!("{view}/TimeAxis"),
                &bp::TimeAxis::new().with_view_range(range),
            )?;
            // Bottom right: after the manoeuvre the lines have settled, mostly higher up.
            s.log(
                format!("{view}/PlotLegend"),
                &bp::PlotLegend::new().with_corner(bc::Corner2D::RightBottom),
            )?;
            stacked.push(view);
        }
        self.plots = plots.len();
        let plots_box = container_id(1);
        s.log(
            plots_box.as_str(),
            &bp::ContainerBlueprint::new(bc::ContainerKind::Vertical).with_contents(
                stacked
                    .iter()
                    .map(|v| bc::IncludedContent(v.as_str().into())),
            ),
        )?;
        let mut top = Vec::new();
        if let Some(e) = eye {
            let view = view_id(0);
            spatial_view(s, &view, "3D", "vehicle (NED, depth down)", "/world")?;
            let (sn, cs) = e.heading.sin_cos();
            let [f, r, d] = EYE_OFFSET;
            let at = e.target;
            let pos = [at[0] + cs * f - sn * r, at[1] + sn * f + cs * r, at[2] + d];
            let f32s = |v: [f64; 3]| [v[0] as f32, v[1] as f32, v[2] as f32];
            s.log(
                format!("{view}/EyeControls3D"),
                &bp::EyeControls3D::new()
                    .with_position(components::Position3D::from(f32s(pos)))
                    .with_look_target(components::Position3D::from(f32s(at)))
                    .with_eye_up(components::Vector3D::from([0.0, 0.0, -1.0]))
                    .with_tracking_entity(components::EntityPath(e.track.as_str().into())),
            )?;
            top.push(view);
        }
        for (k, m) in maps.iter().enumerate() {
            let view = view_id(plots.len() + 1 + k);
            spatial_view(s, &view, "2D", &m.name, &m.origin)?;
            top.push(view);
        }
        if top.len() > 1 {
            // The 3-D view above the maps, in one column.
            let left = container_id(2);
            s.log(
                left.as_str(),
                &bp::ContainerBlueprint::new(bc::ContainerKind::Vertical)
                    .with_contents(top.iter().map(|v| bc::IncludedContent(v.as_str().into()))),
            )?;
            top = vec![left];
        }
        let root = container_id(0);
        let shares: &[f32] = if top.is_empty() { &[1.0] } else { &[2.0, 3.0] };
        top.push(plots_box);
        s.log(
            root.as_str(),
            &bp::ContainerBlueprint::new(bc::ContainerKind::Horizontal)
                .with_contents(top.iter().map(|v| bc::IncludedContent(v.as_str().into())))
                .with_col_shares(shares.iter().map(|&x| bc::ColumnShare(x.into()))),
        )?;
        s.log(
            "viewport",
            &bp::ViewportBlueprint::new()
                .with_root_container(bc::RootContainer(datatypes::Uuid {
                    bytes: id_bytes(2, 0),
                }))
                .with_auto_layout(false)
                .with_auto_views(false),
        )?;
        let collapsed = bp::PanelBlueprint::new().with_state(bc::PanelState::Collapsed);
        s.log("blueprint_panel", &collapsed)?;
        s.log("selection_panel", &collapsed)?;
        s.log(
            "time_panel",
            &bp::TimePanelBlueprint::new()
                .with_state(bc::PanelState::Collapsed)
                .with_timeline(bc::TimelineName("sim_time".into()))
                .with_play_state(bc::PlayState::Playing)
                .with_playback_speed(bc::PlaybackSpeed(PLAYBACK_SPEED.into())),
        )?;
        Ok(())
    }

    /// Log each plot's value range `(lo, hi)` (in plot order); `None` leaves it automatic.
    pub fn value_ranges(&mut self, ranges: &[Option<(f64, f64)>]) -> Result<()> {
        for (k, r) in ranges.iter().enumerate().take(self.plots) {
            if let Some((lo, hi)) = *r {
                self.stream.log(
                    format!("{}/ScalarAxis", view_id(k + 1)),
                    &bp::ScalarAxis::new().with_range(components::Range1D::new(lo, hi)),
                )?;
            }
        }
        Ok(())
    }

    /// Hide every plot's legend (an ensemble's would list hundreds of samples).
    pub fn hide_legends(&mut self) -> Result<()> {
        for k in 0..self.plots {
            self.stream.log(
                format!("{}/PlotLegend", view_id(k + 1)),
                &bp::PlotLegend::new().with_visible(false),
            )?;
        }
        Ok(())
    }

    /// Move what was logged since the last call into `rec`; the first call also activates the
    /// blueprint (later calls add to the active one).
    pub fn send(&mut self, rec: &RecordingStream) {
        let msgs: Vec<LogMsg> = self.storage.take();
        if self.activated {
            msgs.into_iter().for_each(|m| rec.record_msg(m));
            return;
        }
        self.activated = true;
        rec.send_blueprint(
            msgs,
            BlueprintActivationCommand {
                blueprint_id: self.id.clone(),
                make_active: true,
                make_default: true,
            },
        );
    }
}

/// A spatial view `view` of class `class` ("3D", "2D") called `name`, showing everything below
/// `origin`.
fn spatial_view(
    s: &RecordingStream,
    view: &str,
    class: &str,
    name: &str,
    origin: &str,
) -> Result<()> {
    s.log(
        format!("{view}/ViewContents"),
        &bp::ViewContents::new([bc::QueryExpression("$origin/**".into())]),
    )?;
    s.log(
        view,
        &bp::ViewBlueprint::new(bc::ViewClass(class.into()))
            .with_display_name(components::Name(name.into()))
            .with_space_origin(origin),
    )?;
    Ok(())
}

/// A value range with a 5 % margin that never collapses to a point.
pub fn padded(lo: f64, hi: f64) -> (f64, f64) {
    let span = hi - lo;
    let pad = if span > 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        0.05 * span
    } else {
        (0.1 * hi.abs()).max(1e-3)
    };
    (lo - pad, hi + pad)
}
