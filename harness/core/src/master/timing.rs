//! Wall-clock statistics of a run, per instance: DoStep calls, the time spent in DoStep (total
//! and the longest call) and in the get/set calls of the exchange, and the run's real-time
//! factor.
//!
//! On a virtual machine reading the clock can cost a sizeable share of a fast FMU's step, so
//! timing every call of a fast run would slow it down noticeably. So the master times *some*
//! base steps: on a timed
//! base step every get/set batch and every DoStep is timed (one clock reading after each, the
//! readings chained); after it, the next timed base step is chosen so that the clock costs
//! at most [`BUDGET`] of the work it measures: every base step when steps take milliseconds,
//! every [`MAX_STRIDE`]-th when they take a microsecond. The call counts are exact; the totals
//! are the timed sums scaled by calls / timed calls (exact when every call was timed), and
//! scaled down together if they add up to more than the run's wall (a preempted sample); the
//! longest call is the longest timed one. [`InstanceTiming::timed_calls`] says how many were.

use std::time::{Duration, Instant};

/// The share of the measured work that reading the clock may cost: half a percent, so that
/// with the counts and a timed base step's bookkeeping the statistics stay well under 3 %
/// of a run (`cargo bench -p auv-cosim-core --bench stats`).
pub const BUDGET: f64 = 0.005;

/// At least every this many base steps one is timed.
pub const MAX_STRIDE: u64 = 128;

/// One instance's figures so far.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InstanceTiming {
    /// DoStep calls (all of them).
    pub do_step_calls: u64,
    /// DoStep calls that were timed.
    pub timed_calls: u64,
    /// Wall time of the timed DoStep calls \[s\].
    pub timed_do_step: f64,
    /// The longest timed DoStep call \[s\].
    pub max_do_step: f64,
    /// Communication points (base steps at which the instance exchanges values and is read).
    pub points: u64,
    /// Communication points whose get/set calls were timed.
    pub timed_points: u64,
    /// Wall time of the timed get/set calls \[s\].
    pub timed_get_set: f64,
}

impl InstanceTiming {
    /// Wall time in DoStep over the whole run \[s\] (estimated from the timed calls).
    pub fn do_step_total(&self) -> f64 {
        scaled(self.timed_do_step, self.do_step_calls, self.timed_calls)
    }

    /// Wall time in get/set over the whole run \[s\] (estimated from the timed points).
    pub fn get_set_total(&self) -> f64 {
        scaled(self.timed_get_set, self.points, self.timed_points)
    }

    /// Mean wall time of a DoStep call \[s\] (NaN before the first timed call).
    pub fn mean_do_step(&self) -> f64 {
        self.timed_do_step / self.timed_calls as f64
    }
}

/// `timed_sum` over `timed` of `all` events, scaled to all of them.
fn scaled(timed_sum: f64, all: u64, timed: u64) -> f64 {
    if timed == 0 {
        0.0
    } else {
        timed_sum * all as f64 / timed as f64
    }
}

/// The statistics of a run, as [`super::RunStats::timing`] and every [`super::Row`] carry them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Timing {
    /// Per instance, in layout order.
    pub instances: Vec<InstanceTiming>,
    /// Wall time from the first row to the last (or to now, in a row) \[s\].
    pub wall: f64,
}

impl Timing {
    /// Simulated seconds per wall-clock second from the first row to the last, for a run that
    /// got to `end_time` from `start_time`.
    pub fn real_time_factor(&self, start_time: f64, end_time: f64) -> f64 {
        (end_time - start_time) / self.wall
    }
}

/// One instance's line of a [`Report`] (times in seconds).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct InstanceReport {
    pub instance: String,
    pub model_identifier: String,
    pub do_step_calls: u64,
    /// DoStep calls that were timed (the totals are scaled up from them).
    pub timed_calls: u64,
    pub do_step_total_s: f64,
    pub do_step_max_s: f64,
    pub do_step_mean_s: f64,
    pub get_set_total_s: f64,
    /// DoStep and get/set time over the run's wall time.
    pub share: f64,
}

/// The statistics of a finished (or stopped) run: what `auv-cosim run` prints as a table and
/// writes with `--stats FILE.json`, and Python's `Result.stats`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Report {
    /// Wall time from the first row to the last \[s\].
    pub wall_s: f64,
    /// Simulated time from the start to the last row \[s\].
    pub simulated_s: f64,
    pub real_time_factor: f64,
    pub base_steps: u64,
    pub fmu_steps: u64,
    pub instances: Vec<InstanceReport>,
}

impl Report {
    /// The report of a run with `stats` over `layout` (`None` when the run was not timed).
    pub fn new(layout: &super::Layout, stats: &super::RunStats) -> Option<Report> {
        let timing = stats.timing.as_ref()?;
        let wall = timing.wall;
        let mut totals: Vec<(f64, f64)> = timing
            .instances
            .iter()
            .map(|t| (t.do_step_total(), t.get_set_total()))
            .collect();
        capped_at_wall(&mut totals, wall);
        let instances = layout
            .instances
            .iter()
            .zip(&timing.instances)
            .zip(totals)
            .map(|((info, t), (do_step, get_set))| InstanceReport {
                instance: info.name.clone(),
                model_identifier: info.model_identifier.clone(),
                do_step_calls: t.do_step_calls,
                timed_calls: t.timed_calls,
                do_step_total_s: do_step,
                do_step_max_s: t.max_do_step,
                do_step_mean_s: if t.timed_calls == 0 {
                    0.0
                } else {
                    t.mean_do_step()
                },
                get_set_total_s: get_set,
                share: if wall > 0.0 {
                    (do_step + get_set) / wall
                } else {
                    0.0
                },
            })
            .collect();
        Some(Report {
            wall_s: wall,
            simulated_s: stats.end_time - layout.start_time,
            real_time_factor: timing.real_time_factor(layout.start_time, stats.end_time),
            base_steps: stats.base_steps,
            fmu_steps: stats.fmu_steps,
            instances,
        })
    }

    /// The report as a text table, one line per instance, then the run's real-time factor.
    pub fn table(&self) -> String {
        let width = self
            .instances
            .iter()
            .map(|i| i.instance.len())
            .chain([8])
            .max()
            .unwrap_or(8);
        let mut s = format!(
            "{:<width$} {:>10} {:>12} {:>12} {:>12} {:>12} {:>7}\n",
            "instance", "DoStep", "DoStep [s]", "mean [µs]", "max [µs]", "get/set [s]", "share"
        );
        for i in &self.instances {
            s.push_str(&format!(
                "{:<width$} {:>10} {:>12.4} {:>12.2} {:>12.2} {:>12.4} {:>6.1}%\n",
                i.instance,
                i.do_step_calls,
                i.do_step_total_s,
                i.do_step_mean_s * 1e6,
                i.do_step_max_s * 1e6,
                i.get_set_total_s,
                i.share * 100.0
            ));
        }
        s.push_str(&format!(
            "real-time factor x{:.1} ({} s simulated in {:.3} s wall)\n",
            self.real_time_factor,
            crate::timefmt::format_time(self.simulated_s, 1e-6),
            self.wall_s
        ));
        s
    }
}

/// The clock readings of one timed base step, chained: each reading closes the interval of
/// the call before it.
pub(super) struct Watch {
    last: Instant,
    laps: u32,
    /// Per instance: get/set and DoStep seconds of this base step.
    get_set: Vec<f64>,
    do_step: Vec<f64>,
    stepped: Vec<bool>,
}

impl Watch {
    fn new(instances: usize) -> Self {
        Self {
            last: Instant::now(),
            laps: 0,
            get_set: vec![0.0; instances],
            do_step: vec![0.0; instances],
            stepped: vec![false; instances],
        }
    }

    /// Start the chain now, from nothing measured.
    fn start(&mut self) {
        self.get_set.fill(0.0);
        self.do_step.fill(0.0);
        self.stepped.fill(false);
        self.laps = 0;
        self.last = Instant::now();
    }

    /// Start the chain again now (what ran since the last reading is not the instances').
    pub fn restart(&mut self) {
        self.last = Instant::now();
    }

    /// A get/set batch of instance `i` has just ended.
    pub fn get_set(&mut self, i: usize) {
        self.get_set[i] += self.lap();
    }

    /// A DoStep of instance `i` has just ended.
    pub fn do_step(&mut self, i: usize) {
        self.do_step[i] = self.lap();
        self.stepped[i] = true;
    }

    fn lap(&mut self) -> f64 {
        let now = Instant::now();
        let d = now.duration_since(self.last).as_secs_f64();
        self.last = now;
        self.laps += 1;
        d
    }
}

/// What the run loop keeps to time base steps: the figures, when the next timed base step
/// is, and the watch of the one being timed. The watch's buffers are made once: a timed base
/// step allocates nothing, so that what sampling costs is the clock readings the budget
/// counts.
pub(super) struct Timer {
    pub timing: Timing,
    first_row: Option<Instant>,
    /// The next base step to time.
    next: u64,
    /// Seconds per clock reading and lap, measured when the timer is made.
    reading: f64,
    watch: Watch,
    /// Is the current base step being timed (is `watch` running)?
    watching: bool,
}

impl Timer {
    pub fn new(instances: usize) -> Self {
        Self {
            timing: Timing {
                instances: vec![InstanceTiming::default(); instances],
                wall: 0.0,
            },
            first_row: None,
            next: 0,
            reading: clock_reading_cost(),
            watch: Watch::new(instances),
            watching: false,
        }
    }

    /// The watch, while a base step is being timed.
    pub fn watch(&mut self) -> Option<&mut Watch> {
        self.watching.then_some(&mut self.watch)
    }

    /// Base step `n` begins; `fresh` says which instances have a communication point at it.
    /// Starts the watch when `n` is to be timed.
    pub fn begin_step(&mut self, n: u64, fresh: &[bool]) {
        let timed = n >= self.next;
        for t in fresh_ones(&mut self.timing.instances, fresh) {
            t.points += 1;
            t.timed_points += u64::from(timed);
        }
        if timed {
            self.watch.start();
            self.watching = true;
        }
    }

    /// A row has been made (on a timed base step, at the watch's last reading); the first
    /// one starts the wall clock of the run.
    pub fn row_made(&mut self) {
        if self.first_row.is_none() {
            self.first_row = Some(Instant::now());
        }
        if let (true, Some(first)) = (self.watching, self.first_row) {
            let at = self.watch.last.max(first);
            self.timing.wall = at.duration_since(first).as_secs_f64();
        }
    }

    /// Base step `n` is over (stepped or not): fold in what its watch measured and choose
    /// the next base step to time.
    pub fn end_step(&mut self, n: u64) {
        if !std::mem::take(&mut self.watching) {
            return;
        }
        let w = &self.watch;
        let mut work = 0.0;
        for (i, t) in self.timing.instances.iter_mut().enumerate() {
            t.timed_get_set += w.get_set[i];
            work += w.get_set[i];
            if w.stepped[i] {
                t.timed_calls += 1;
                t.timed_do_step += w.do_step[i];
                t.max_do_step = t.max_do_step.max(w.do_step[i]);
                work += w.do_step[i];
            }
        }
        // The laps, the reading that starts the chain and the one that restarts it.
        let cost = f64::from(w.laps + 2) * self.reading;
        let stride = if work > 0.0 {
            (cost / (BUDGET * work))
                .ceil()
                .clamp(1.0, MAX_STRIDE as f64) as u64
        } else {
            MAX_STRIDE
        };
        self.next = n + stride;
    }

    /// Instance `i` has just made a DoStep call (timed when a watch runs).
    pub fn stepped(&mut self, i: usize) {
        self.timing.instances[i].do_step_calls += 1;
        if self.watching {
            self.watch.do_step(i);
        }
    }

    /// What has been measured so far, to [`Timer::rewind`] to when the run goes back to this
    /// base step.
    pub fn mark(&self) -> TimerMark {
        TimerMark {
            timing: self.now(),
            next: self.next,
        }
    }

    /// Go back to `mark`: the counts, the timed sums and the wall time are those of the base
    /// steps up to the mark, so that they describe the rows the run holds after going back
    /// (the calls of the steps gone back over are forgotten with their rows). The wall clock
    /// goes on from the mark's wall time.
    pub fn rewind(&mut self, mark: &TimerMark) {
        self.timing = mark.timing.clone();
        self.next = mark.next;
        self.watching = false;
        if self.first_row.is_some() {
            let now = Instant::now();
            let wall = Duration::from_secs_f64(mark.timing.wall);
            self.first_row = Some(now.checked_sub(wall).unwrap_or(now));
        }
    }

    /// The figures with the wall time up to now.
    pub fn now(&self) -> Timing {
        let mut t = self.timing.clone();
        if let Some(first) = self.first_row {
            t.wall = first.elapsed().as_secs_f64();
        }
        t
    }
}

/// A [`Timer`]'s figures at one base step ([`Timer::mark`]).
#[derive(Clone)]
pub(super) struct TimerMark {
    timing: Timing,
    next: u64,
}

/// Seconds one lap of a [`Watch`] takes here (a clock reading and the interval since the one
/// before): the least of a few short measurements, so that a preemption in one does not
/// count.
fn clock_reading_cost() -> f64 {
    const READINGS: u32 = 32;
    (0..5)
        .map(|_| {
            let start = Instant::now();
            let mut last = start;
            let mut sum = 0.0;
            for _ in 0..READINGS {
                let now = Instant::now();
                sum += now.duration_since(last).as_secs_f64();
                last = now;
            }
            std::hint::black_box(sum);
            last.duration_since(start).as_secs_f64() / f64::from(READINGS)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Scale the instances' estimated (DoStep, get/set) totals down, keeping their proportions,
/// so that they add up to at most `wall`. A timed call that the machine preempted stands for
/// every call of its stride, which can make the estimates add up to more than the run took;
/// the master makes its calls one after another, so together they cannot have taken longer.
fn capped_at_wall(totals: &mut [(f64, f64)], wall: f64) {
    let sum: f64 = totals.iter().map(|(d, g)| d + g).sum();
    if sum > wall && sum > 0.0 {
        let k = wall / sum;
        for (d, g) in totals {
            *d *= k;
            *g *= k;
        }
    }
}

/// The figures of the instances that `fresh` marks.
fn fresh_ones<'a>(
    instances: &'a mut [InstanceTiming],
    fresh: &'a [bool],
) -> impl Iterator<Item = &'a mut InstanceTiming> {
    instances
        .iter_mut()
        .zip(fresh)
        .filter_map(|(t, &f)| f.then_some(t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn totals_scale_the_timed_sums_to_every_call() {
        let t = InstanceTiming {
            do_step_calls: 100,
            timed_calls: 10,
            timed_do_step: 0.5,
            points: 101,
            timed_points: 0,
            timed_get_set: 0.0,
            max_do_step: 0.1,
        };
        assert_eq!(t.do_step_total(), 5.0);
        assert_eq!(t.get_set_total(), 0.0);
        assert_eq!(t.mean_do_step(), 0.05);
    }

    #[test]
    fn estimates_that_add_up_to_more_than_the_run_are_capped_at_its_wall() {
        // One preempted sample of 10 ms standing for 128 calls: 1.28 s in a 0.5 s run.
        let mut totals = [(1.28, 0.02), (0.15, 0.05)];
        capped_at_wall(&mut totals, 0.5);
        let sum: f64 = totals.iter().map(|(d, g)| d + g).sum();
        assert!((sum - 0.5).abs() < 1e-15, "{totals:?}");
        assert!((totals[0].0 / totals[1].0 - 1.28 / 0.15).abs() < 1e-12);
        // Estimates within the wall are kept as they are.
        let mut fits = [(0.2, 0.01), (0.1, 0.02)];
        capped_at_wall(&mut fits, 0.5);
        assert_eq!(fits, [(0.2, 0.01), (0.1, 0.02)]);
    }

    /// Base step `n` of one instance, which must be timed: a step of `seconds` with 2 laps
    /// (4 readings of the clock).
    fn timed_step(timer: &mut Timer, n: u64, seconds: f64) {
        timer.begin_step(n, &[true]);
        let w = timer
            .watch()
            .unwrap_or_else(|| panic!("base step {n} is timed"));
        w.laps = 2;
        w.do_step[0] = seconds;
        w.stepped[0] = true;
        timer.end_step(n);
    }

    #[test]
    fn slow_steps_are_all_timed_fast_ones_sampled() {
        let mut timer = Timer::new(1);
        timer.reading = 1e-7;
        // A step of 1 ms with 4 readings costs 0.04 % of it: the next base step is timed too.
        timed_step(&mut timer, 0, 1e-3);
        assert_eq!(timer.next, 1);
        // A step of 1 µs: 4 readings (0.4 µs) are 40 % of it, so only every 80th base step is
        // timed, which keeps them at 0.5 % of the work.
        timed_step(&mut timer, 1, 1e-6);
        assert_eq!(timer.next, 1 + 80);
        timer.begin_step(2, &[true]);
        assert!(timer.watch().is_none(), "base step 2 is not timed");
        let t = &timer.timing.instances[0];
        assert_eq!((t.points, t.timed_points, t.timed_calls), (3, 2, 2));
        assert_eq!(t.max_do_step, 1e-3);
    }

    #[test]
    fn rewinding_to_a_mark_forgets_the_calls_made_since() {
        let mut timer = Timer::new(1);
        timer.begin_step(0, &[true]);
        timer.row_made();
        timer.stepped(0);
        timer.end_step(0);
        let mark = timer.mark();
        for n in 1..200 {
            timer.begin_step(n, &[true]);
            timer.stepped(0);
            timer.end_step(n);
        }
        assert_eq!(timer.timing.instances[0].do_step_calls, 200);
        timer.rewind(&mark);
        let t = &timer.timing.instances[0];
        assert_eq!((t.do_step_calls, t.points, t.timed_calls), (1, 1, 1));
        assert_eq!(timer.next, mark.next);
        assert!(timer.now().wall >= mark.timing.wall);
    }
}
