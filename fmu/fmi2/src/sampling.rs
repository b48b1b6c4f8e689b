//! The clock of a sampled-data controller that runs inside co-simulation
//! steps of any length: it samples at `t_k = t0 + k·Ts` (`t0` the first
//! communication point; each instant is computed from `k`, never as a
//! running sum, so long runs do not drift) and publishes the command
//! computed at `t_k` at `t_{k+1}`, so its outputs have no direct feedthrough.
//!
//! A step `[t, t + h)` runs every sample instant inside it, in order, with
//! the inputs as held over the step, and publishes at its end when `t + h` is
//! a sample instant; between instants the outputs hold. An instant within
//! round-off (`1e-9·max(Ts, |t|)`) of `t + h` belongs to the next step: with
//! `h = Ts` every step samples once at its start and publishes at its end;
//! with `h = Ts/k` one step in `k` samples; with `h = m·Ts` a step samples
//! `m` times. At most [`MAX_SAMPLES_PER_STEP`] samples run in one step: a
//! longer step is refused before anything runs.

use crate::model::Step;
use crate::snapshot::{Reader, Writer};
use crate::variables::{Store, Variable};

/// The most sample instants one communication step may span: 10^5 (5000 s
/// at a 0.05 s sample time), so one call never takes more than a fraction of
/// a second; a longer step is refused with a message naming this limit.
pub const MAX_SAMPLES_PER_STEP: u64 = 100_000;

/// The smallest sample time and the domain of every sample time, shared with the design
/// library.
pub use fmi2_schema::{MIN_SAMPLE_TIME, SAMPLE_TIME};

/// `ts` if it is a usable sample time ([`SAMPLE_TIME`]), else the layer's
/// error for the parameter `name`.
pub fn sample_time(name: &str, ts: f64) -> Result<f64, String> {
    SAMPLE_TIME.check_parameter(name, ts)
}

/// The `sample_time` parameter of a sampled controller, `start` by default: seconds, in
/// [`SAMPLE_TIME`].
pub const fn sample_time_parameter(start: f64) -> Variable {
    Variable::parameter("sample_time", start)
        .unit("s")
        .domain(SAMPLE_TIME)
        .describe("Controller sample time Ts (≥ 1 µs); samples at t0 + k·Ts inside any communication step")
}

/// Sample count and first communication point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SampleClock {
    t0: Option<f64>,
    samples: u64,
}

/// What the controller does in one step, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// A sample instant (or the end of the step) has come: publish the command
    /// computed at the sample before.
    Publish,
    /// Read the inputs and compute the next command.
    Sample,
}

/// The sample instants a step runs: `first .. first + count`, then whether
/// the step ends on the next instant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Plan {
    pub first: u64,
    pub count: u64,
    pub publish_at_end: bool,
}

impl Plan {
    /// Do the step's actions in order: at each instant `k` inside it, `Publish` (from the
    /// second instant of the run on: instant `k` publishes sample `k − 1`) and `Sample`; then
    /// `Publish` if the step ends on an instant. (Plain loops: an iterator chain of the same
    /// actions cost more than a PidAutopilot's sample.)
    pub fn run(self, mut act: impl FnMut(Action)) {
        for k in self.first..self.first + self.count {
            if k > 0 {
                act(Action::Publish);
            }
            act(Action::Sample);
        }
        if self.publish_at_end {
            act(Action::Publish);
        }
    }
}

impl SampleClock {
    /// The plan of the step `[t, t + h]` at sample time `ts`, and the clock
    /// advanced past it. An error (nothing changed) when the step spans more
    /// than [`MAX_SAMPLES_PER_STEP`] instants.
    pub fn advance(&mut self, t: f64, h: f64, ts: f64) -> Result<Plan, String> {
        let t0 = self.t0.unwrap_or(t);
        let tol = 1e-9 * ts.max(t.abs());
        let instant = |k: u64| t0 + k as f64 * ts;
        let end = t + h - tol;
        let refuse = || {
            format!(
                "a communication step of h = {h} s from t = {t} spans more than {MAX_SAMPLES_PER_STEP} \
                 sample instants of sample_time = {ts} s (MAX_SAMPLES_PER_STEP): use a shorter communication step"
            )
        };
        // Bound the work from the closed form, before counting exactly.
        let estimate = ((end - t0) / ts).ceil() - self.samples as f64;
        if estimate.is_nan() || estimate > MAX_SAMPLES_PER_STEP as f64 {
            return Err(refuse());
        }
        // The first instant at or after the end: from the estimate, then exactly, down while
        // the instant before is not before the end, else up while this one is (instants do
        // not decrease with k, so it never turns back). One loop, bounded both ways, usually
        // one pass: as two loops the compiler vectorized the upward one, and its set-up alone
        // was most of a PidAutopilot step.
        let cap = self.samples.saturating_add(MAX_SAMPLES_PER_STEP + 1);
        let mut next = self.samples.saturating_add(estimate.max(0.0) as u64);
        loop {
            if next > self.samples && instant(next - 1) >= end {
                next -= 1;
            } else if next < cap && instant(next) < end {
                next += 1;
            } else {
                break;
            }
        }
        if next - self.samples > MAX_SAMPLES_PER_STEP {
            return Err(refuse());
        }
        let plan = Plan {
            first: self.samples,
            count: next - self.samples,
            publish_at_end: (t + h - instant(next)).abs() <= tol,
        };
        self.t0 = Some(t0);
        self.samples = next;
        Ok(plan)
    }

    pub fn save(&self, out: &mut Writer) {
        out.u64(self.samples);
        out.f64(self.t0.unwrap_or(f64::NAN));
    }

    pub fn restore(input: &mut Reader) -> Result<Self, String> {
        let samples = input.u64()?;
        let t0 = input.f64()?;
        if t0.is_infinite() {
            return Err(format!("FMU state has a sample clock origin t0 = {t0}"));
        }
        Ok(SampleClock {
            t0: (!t0.is_nan()).then_some(t0),
            samples,
        })
    }
}

/// A sampled-data controller: what it does at a sample instant and at a
/// publication, and its clock; [`Sampled::step`] is its whole `do_step`.
pub trait Sampled {
    fn clock(&mut self) -> &mut SampleClock;
    /// Read the inputs in the store and compute the next command (not yet an output).
    fn sample(&mut self, store: &Store, ts: f64);
    /// Write the command computed at the last sample (and the state shown with it) to the outputs.
    fn publish(&self, store: &mut Store);

    /// The step `[t, t + h]` at sample time `ts`: every action of its [`Plan`],
    /// or fmi2Discard (nothing run) for a step of more than
    /// [`MAX_SAMPLES_PER_STEP`] samples.
    fn step(&mut self, store: &mut Store, t: f64, h: f64, ts: f64) -> Step {
        let plan = match self.clock().advance(t, h, ts) {
            Ok(plan) => plan,
            Err(reason) => return Step::Discard { reached: t, reason },
        };
        plan.run(|action| match action {
            Action::Publish => self.publish(store),
            Action::Sample => self.sample(store, ts),
        });
        Step::Done
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Action::*;

    /// The actions of steps `h` from `t = 1` at sample time `ts`.
    fn run(steps: &[f64], ts: f64) -> Vec<Vec<Action>> {
        let mut c = SampleClock::default();
        let mut t = 1.0;
        steps
            .iter()
            .map(|&h| {
                let plan = c.advance(t, h, ts).unwrap();
                t += h;
                let mut actions = Vec::new();
                plan.run(|a| actions.push(a));
                actions
            })
            .collect()
    }

    #[test]
    fn samples_every_k_steps_and_publishes_at_the_next_instant() {
        assert_eq!(
            run(&[0.05; 4], 0.1),
            [
                vec![Sample],
                vec![Publish],
                vec![Publish, Sample],
                vec![Publish]
            ]
        );
        assert_eq!(
            run(&[0.1; 3], 0.1),
            [
                vec![Sample, Publish],
                vec![Publish, Sample, Publish],
                vec![Publish, Sample, Publish]
            ]
        );
    }

    #[test]
    fn a_step_across_instants_samples_each_of_them() {
        // 0.25 from t0: instants 0, 0.1, 0.2 inside; ends between instants. Then
        // [0.25, 0.3) ends on instant 3, [0.3, 0.4) samples it and ends on instant 4.
        assert_eq!(
            run(&[0.25, 0.05, 0.1], 0.1),
            [
                vec![Sample, Publish, Sample, Publish, Sample],
                vec![Publish],
                vec![Publish, Sample, Publish]
            ]
        );
    }

    #[test]
    fn instants_are_t0_plus_k_ts_after_any_sequence_of_steps() {
        // 0.003 s steps at Ts = 0.01: the sample instants are the first
        // communication points at or after each t0 + k·Ts.
        let ts = 0.01;
        let mut c = SampleClock::default();
        let (t0, h) = (0.5, 0.003);
        let mut sampled_at = Vec::new();
        for n in 0..1000u32 {
            let t = t0 + n as f64 * h;
            let plan = c.advance(t, h, ts).unwrap();
            sampled_at.extend((0..plan.count).map(|_| t));
        }
        for (k, &t) in sampled_at.iter().enumerate() {
            let instant = t0 + k as f64 * ts;
            assert!(t <= instant + 1e-12 && instant < t + h, "sample {k} at {t}");
        }
        assert_eq!(sampled_at.len(), 300);
    }

    #[test]
    fn a_step_that_does_not_advance_time_samples_nothing() {
        let mut c = SampleClock::default();
        c.advance(0.0, 0.1, 0.1).unwrap();
        let plan = c.advance(0.1, 0.0, 0.1).unwrap();
        assert_eq!(plan.count, 0);
        assert!(plan.publish_at_end);
        assert_eq!(c.advance(0.1, 0.1, 0.1).unwrap().count, 1);
    }

    #[test]
    fn a_step_of_unbounded_work_is_refused_and_changes_nothing() {
        let mut c = SampleClock::default();
        c.advance(0.0, 0.05, 0.05).unwrap();
        let before = c;
        for h in [1e300, f64::MAX, 1e4] {
            let e = c.advance(0.05, h, 0.05).unwrap_err();
            assert!(e.contains("MAX_SAMPLES_PER_STEP"), "{e}");
            assert_eq!(c, before);
        }
        // A sample time of 1e-300 s: every step is unbounded work.
        assert!(c.advance(0.05, 0.05, 1e-300).is_err());
        let plan = c.advance(0.05, 0.05 * 1000.0, 0.05).unwrap();
        assert_eq!(plan.count, 1000);
    }
}
