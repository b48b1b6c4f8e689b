//! The recording's writer thread: turns blocks of rows into Rerun chunks and writes them.
//!
//! The run's thread only copies each row into a [`Block`]; everything else (gathering the
//! rows of each entity's series, the vehicle poses and paths, the plots' value ranges, building
//! the chunks and encoding them) happens here, on a second core while the simulation runs.
//! Chunks are built directly from the columns (`Float64` values, one list of the entity's
//! series per row, as Rerun's `Scalars`; sequential row ids; a sorted `sim_time` column) and
//! handed to the recording's [`Out`] (file and viewer): not through
//! the recording stream's batcher and forwarding threads, whose only job for a ready chunk
//! would be to pass it on.

use super::live::Out;
use super::{euler_to_quat, MODEL_COLOR};
use crate::blocks::Block;
use anyhow::{Context, Result};
use rerun::external::arrow::array::{ArrayRef, FixedSizeBinaryArray, Float64Array};
use rerun::external::nohash_hasher::IntMap;
use rerun::log::{Chunk, ChunkComponents, ChunkId, LogMsg, RowId, TimeColumn};
use rerun::{EntityPath, RecordingStream, StoreId};
use std::sync::Arc;

/// Rows per chunk of an entity (fewer at the end of a run and for slow instances).
pub const BATCH: usize = 4096;

/// Least distance between two points of a drawn path \[m\]: at 100 Hz and 1.8 m/s the poses
/// are 1.8 cm apart, and a line through every sixth one differs from the line through all of
/// them by less than 0.1 mm on a 20 m turn (a chord of length s deviates s²/8R), while the
/// path through all of them took 4 % of a 200 s `dive_mfc` recording.
pub const PATH_SPACING: f32 = 0.1;

/// Series recorded together under one entity: every row of the group is one multi-component
/// `Scalars` row (one value per column), so the rows share one time column and one row id.
pub struct Group {
    pub entity: EntityPath,
    /// Row columns of the components, in component order.
    pub columns: Vec<usize>,
    /// The instance at whose communication points the group is recorded (`None`: at every
    /// row, for probes and instances at the base rate).
    pub instance: Option<usize>,
    pub times: Vec<i64>,
    /// Row-major: `columns.len()` values per row.
    pub values: Vec<f64>,
}

/// A vehicle (or its reference model) drawn in the 3-D view.
pub struct Pose {
    pub instance: usize,
    pub name: String,
    /// A reference model (`*_model` outputs) rather than the vehicle itself.
    pub model: bool,
    /// Columns of x y z φ θ ψ; `None` reads as 0.
    pub columns: [Option<usize>; 6],
    pub times: Vec<i64>,
    pub translations: Vec<[f32; 3]>,
    pub quaternions: Vec<[f32; 4]>,
    /// Points of the drawn path since the last segment, [`PATH_SPACING`] apart at least.
    pub path: Vec<[f32; 3]>,
    /// The last point drawn.
    pub last_point: Option<[f32; 3]>,
    pub segments: usize,
}

/// Everything the writer thread owns.
pub struct Columns {
    pub groups: Vec<Group>,
    pub poses: Vec<Pose>,
    /// Columns that appear in a plot, and the smallest and largest finite value of every
    /// column so far (only those are kept up to date).
    pub plotted: Vec<usize>,
    pub extremes: Vec<(f64, f64)>,
    /// Values per row, instances per row.
    pub width: usize,
    pub instances: usize,
    pub rec: RecordingStream,
    pub out: Out,
    pub store: StoreId,
}

/// `sim_time` of a row, as Rerun's `TimeColumn::new_duration_secs` stores it.
fn nanos(t: f64) -> i64 {
    (1e9 * t).round() as i64
}

impl Columns {
    /// Split `block` into the series and poses, writing chunks whenever a series is full.
    pub fn absorb(&mut self, block: &Block) -> Result<()> {
        let mut start = 0;
        while start < block.times.len() {
            // Rows up to the first one that fills a group.
            let room = self
                .groups
                .iter()
                .map(|g| BATCH - g.times.len())
                .min()
                .unwrap_or(BATCH);
            let end = block.times.len().min(start + room.max(1));
            self.absorb_rows(block, start..end);
            if self.groups.iter().any(|g| g.times.len() >= BATCH) {
                self.write()?;
            }
            start = end;
        }
        Ok(())
    }

    /// Rows `rows` of `block` into the groups and poses: one pass per group over the rows.
    fn absorb_rows(&mut self, block: &Block, rows: std::ops::Range<usize>) {
        let (w, k) = (self.width, self.instances);
        let times: Vec<i64> = block.times[rows.clone()]
            .iter()
            .map(|&t| nanos(t))
            .collect();
        let values = &block.values[rows.start * w..rows.end * w];
        let fresh = &block.fresh[rows.start * k..rows.end * k];
        for g in &mut self.groups {
            let rows = values
                .chunks_exact(w)
                .zip(fresh.chunks_exact(k))
                .zip(&times);
            for ((row, f), &t) in rows {
                if g.instance.is_none_or(|i| f[i]) {
                    g.times.push(t);
                    g.values.extend(g.columns.iter().map(|&c| row[c]));
                }
            }
        }
        for &c in &self.plotted {
            let (lo, hi) = &mut self.extremes[c];
            for v in values.chunks_exact(w).map(|row| row[c]) {
                if v.is_finite() {
                    *lo = lo.min(v);
                    *hi = hi.max(v);
                }
            }
        }
        for p in &mut self.poses {
            for (r, (row, f)) in values
                .chunks_exact(w)
                .zip(fresh.chunks_exact(k))
                .enumerate()
            {
                if f[p.instance] {
                    let v = |k: usize| p.columns[k].map_or(0.0, |c| row[c]);
                    let pos = [v(0) as f32, v(1) as f32, v(2) as f32];
                    p.times.push(times[r]);
                    p.translations.push(pos);
                    p.quaternions.push(euler_to_quat(v(3), v(4), v(5)));
                    let last = p.path.last().or(p.last_point.as_ref());
                    if last.is_none_or(|&q| distance(q, pos) >= PATH_SPACING) {
                        p.path.push(pos);
                    }
                }
            }
        }
    }

    /// Write everything collected as chunks (and the path segments since the last call).
    pub fn write(&mut self) -> Result<()> {
        for g in &mut self.groups {
            if g.times.is_empty() {
                continue;
            }
            let rows = g.times.len();
            let values: ArrayRef = Arc::new(Float64Array::from(take(&mut g.values)));
            let column =
                rerun::SerializedComponentBatch::new(values, rerun::Scalars::descriptor_scalars())
                    .partitioned(std::iter::repeat_n(g.columns.len(), rows))?;
            let chunk = chunk(g.entity.clone(), take(&mut g.times), [column])?;
            self.out
                .append(&LogMsg::ArrowMsg(self.store.clone(), chunk.to_arrow_msg()?));
        }
        for p in &mut self.poses {
            if p.times.is_empty() {
                continue;
            }
            let n = p.times.len();
            let latest = p.translations.last().copied();
            let columns = rerun::Transform3D::update_fields()
                .with_many_translation(take(&mut p.translations))
                .with_many_quaternion(
                    take(&mut p.quaternions)
                        .into_iter()
                        .map(rerun::Quaternion::from_xyzw),
                )
                .columns(std::iter::repeat_n(1, n))?;
            let entity = EntityPath::from(format!("/world/{}", p.name));
            let chunk = chunk(entity, take(&mut p.times), columns)?;
            self.out
                .append(&LogMsg::ArrowMsg(self.store.clone(), chunk.to_arrow_msg()?));
            // The segment ends at the latest pose, so the path reaches the vehicle.
            let mut strip: Vec<[f32; 3]> = p.last_point.into_iter().collect();
            strip.append(&mut p.path);
            if strip.last() != latest.as_ref() {
                strip.extend(latest);
            }
            p.last_point = strip.last().copied();
            if strip.len() >= 2 {
                let color = if p.model {
                    MODEL_COLOR
                } else {
                    rerun::Color::from_rgb(80, 160, 255)
                };
                self.rec.log_static(
                    format!("/world/{}_path/{:05}", p.name, p.segments),
                    &rerun::LineStrips3D::new([strip]).with_colors([color]),
                )?;
                p.segments += 1;
            }
        }
        // Have the stream encode the segments now rather than when the run ends.
        self.rec
            .flush_async()
            .context("cannot write the recording")?;
        self.out.error().map_or(Ok(()), |e| {
            Err(anyhow::Error::msg(e)).context("cannot write the recording")
        })
    }
}

fn distance(a: [f32; 3], b: [f32; 3]) -> f32 {
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

/// A chunk of `entity` at `times` (sorted, in ns) with one value per row in each column.
fn chunk(
    entity: EntityPath,
    times: Vec<i64>,
    columns: impl IntoIterator<Item = rerun::SerializedComponentColumn>,
) -> Result<Chunk> {
    let id = ChunkId::new();
    let row_ids = row_ids(RowId::from_tuid((*id).next()), times.len());
    let time = TimeColumn::new(
        Some(true),
        rerun::Timeline::new_duration("sim_time"),
        times.into(),
    );
    let components: ChunkComponents = columns
        .into_iter()
        .map(|c| (c.descriptor, c.list_array))
        .collect();
    let timelines: IntMap<_, _> = [(*time.timeline().name(), time)].into_iter().collect();
    Ok(Chunk::new(
        id,
        entity,
        Some(true),
        row_ids,
        timelines,
        components,
    )?)
}

/// `n` sequential row ids from `first` (as `RowId::next` counts), written straight as the
/// column's bytes: a `RowId` is its big-endian `u128`. (Rerun's own conversion pushes them one
/// by one through a generic builder, which cost more than the chunk's encoding.)
pub fn row_ids(first: RowId, n: usize) -> FixedSizeBinaryArray {
    let first = first.as_u128();
    let (nanos, inc) = (first >> 64, first as u64);
    let mut bytes = Vec::with_capacity(16 * n);
    for k in 0..n as u64 {
        let id = nanos << 64 | u128::from(inc.wrapping_add(k));
        bytes.extend_from_slice(&id.to_be_bytes());
    }
    FixedSizeBinaryArray::new(16, bytes.into(), None)
}

/// The buffered values, leaving as much room for the next chunk.
fn take<T>(v: &mut Vec<T>) -> Vec<T> {
    let room = v.capacity();
    std::mem::replace(v, Vec::with_capacity(room))
}
