//! `/stats/<instance>/step_time` in a recording: the mean wall time of the instance's DoStep
//! calls [s] since the sample before, on `sim_time`, from the run's statistics
//! ([`crate::master::timing`]) as the rows carry them. One sample every [`EVERY`] rows, so
//! that it costs little beside the run; wall-clock figures, so they differ from run to run,
//! unlike every other entity.

use crate::master::{Layout, Row};
use anyhow::Result;
use rerun::RecordingStream;

/// Rows between two samples.
pub const EVERY: u64 = 500;

/// What the last sample of each instance was taken from.
pub struct StepTimes {
    entities: Vec<String>,
    /// Per instance: timed DoStep calls and their seconds at the last sample.
    last: Vec<(u64, f64)>,
    next: u64,
}

impl StepTimes {
    pub fn new(layout: &Layout) -> Self {
        Self {
            entities: layout
                .instances
                .iter()
                .map(|i| format!("/stats/{}/step_time", i.name))
                .collect(),
            last: vec![(0, 0.0); layout.instances.len()],
            next: 0,
        }
    }

    /// Log a sample for each instance with timed calls since the last one, when `row` is due.
    pub fn row(&mut self, rec: &RecordingStream, row: &Row) -> Result<()> {
        let Some(timing) = row.timing else {
            return Ok(());
        };
        if row.n < self.next {
            return Ok(());
        }
        self.next = row.n + EVERY;
        rec.set_duration_secs("sim_time", row.time);
        for ((entity, last), t) in self
            .entities
            .iter()
            .zip(&mut self.last)
            .zip(&timing.instances)
        {
            let calls = t.timed_calls - last.0;
            if calls > 0 {
                let mean = (t.timed_do_step - last.1) / calls as f64;
                rec.log(entity.as_str(), &rerun::Scalars::single(mean))?;
                *last = (t.timed_calls, t.timed_do_step);
            }
        }
        Ok(())
    }
}
