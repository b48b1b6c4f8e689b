//! Rows handed to a writer thread in blocks, so a sink's formatting and writing happen beside
//! the simulation (on a second core) instead of in it: the run's thread only copies each row's
//! numbers into a [`Block`] and, every [`BLOCK`] rows, queues it. The CSV writer and the Rerun
//! recording both write this way.

use crate::master::Row;
use anyhow::{anyhow, Context, Result};
use std::sync::mpsc::{sync_channel, IntoIter, SyncSender};
use std::thread::JoinHandle;

/// Rows the run's thread collects before handing them over.
pub const BLOCK: usize = 256;

/// Blocks waiting for the writer thread before [`BlockWriter::push`] waits for it (bounds
/// memory: a writer that cannot keep up slows the run down instead).
const QUEUED: usize = 64;

/// Rows as the master produced them: `times[r]`, `values[r * width ..][.. width]`,
/// `fresh[r * instances ..][.. instances]`.
pub struct Block {
    pub times: Vec<f64>,
    pub values: Vec<f64>,
    pub fresh: Vec<bool>,
}

impl Block {
    fn with_capacity(width: usize, instances: usize) -> Self {
        Self {
            times: Vec::with_capacity(BLOCK),
            values: Vec::with_capacity(BLOCK * width),
            fresh: Vec::with_capacity(BLOCK * instances),
        }
    }
}

/// A writer thread and the block being filled for it.
pub struct BlockWriter<T> {
    name: String,
    queue: SyncSender<Block>,
    thread: JoinHandle<Result<T>>,
    block: Block,
    width: usize,
    instances: usize,
}

impl<T: Send + 'static> BlockWriter<T> {
    /// Start thread `name` running `work` over the blocks of rows `width` values and
    /// `instances` fresh flags wide; its result is what [`BlockWriter::finish`] returns.
    pub fn spawn(
        name: &str,
        width: usize,
        instances: usize,
        work: impl FnOnce(IntoIter<Block>) -> Result<T> + Send + 'static,
    ) -> Result<Self> {
        let (queue, blocks) = sync_channel::<Block>(QUEUED);
        let thread = std::thread::Builder::new()
            .name(name.into())
            .spawn(move || work(blocks.into_iter()))
            .with_context(|| format!("cannot start the {name} thread"))?;
        Ok(Self {
            name: name.into(),
            queue,
            thread,
            block: Block::with_capacity(width, instances),
            width,
            instances,
        })
    }

    /// Copy `row` into the block, handing it over when full; `false` when the thread has
    /// stopped (on an error: [`BlockWriter::finish`] returns it).
    pub fn push(&mut self, row: &Row) -> bool {
        let b = &mut self.block;
        b.times.push(row.time);
        b.values.extend_from_slice(row.values);
        b.fresh.extend_from_slice(row.fresh);
        if b.times.len() < BLOCK {
            return true;
        }
        let full = std::mem::replace(b, Block::with_capacity(self.width, self.instances));
        self.queue.send(full).is_ok()
    }

    /// Hand over the rows left, wait until the thread has done everything, and return its
    /// result.
    pub fn finish(self) -> Result<T> {
        if !self.block.times.is_empty() {
            // A thread that has stopped reports why below.
            let _ = self.queue.send(self.block);
        }
        drop(self.queue);
        let name = self.name;
        self.thread
            .join()
            .unwrap_or_else(|_| Err(anyhow!("the {name} thread panicked")))
    }
}
