//! The clock of a sampled-data controller that runs inside co-simulation
//! steps: it samples at t0 + k·Ts (t0 the first communication point) and
//! publishes the command computed at a sample at the next sample instant,
//! so its outputs have no direct feedthrough. The communication step must
//! divide the sample time.

use crate::snapshot::{Reader, Writer};

/// Sample count and first communication point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SampleClock {
    t0: Option<f64>,
    samples: u64,
}

/// What a step `[t, t + h]` asks of the controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tick {
    /// `t` is a sample instant: read the inputs and compute the next command.
    pub sample: bool,
    /// `t + h` is the next sample instant: publish the command computed last.
    pub publish: bool,
}

impl SampleClock {
    /// Advance over the step `[t, t + h]` at sample time `ts`; an error when
    /// an instant was skipped or the step would pass one.
    pub fn tick(&mut self, t: f64, h: f64, ts: f64) -> Result<Tick, String> {
        let t0 = *self.t0.get_or_insert(t);
        let tol = 1e-9 * ts.max(t.abs());
        let instant = |k: u64| t0 + k as f64 * ts;
        let sample = (t - instant(self.samples)).abs() <= tol;
        if sample {
            self.samples += 1;
        } else if t > instant(self.samples) + tol {
            return Err(format!(
                "sample instant t = {} was skipped (now t = {t}): the communication step must be sample_time/k",
                instant(self.samples)
            ));
        }
        let next = instant(self.samples);
        if t + h > next + tol {
            return Err(format!(
                "communication step h = {h} from t = {t} passes the sample instant {next} (sample_time = {ts}): use h = sample_time/k"
            ));
        }
        Ok(Tick {
            sample,
            publish: (t + h - next).abs() <= tol,
        })
    }

    pub fn save(&self, out: &mut Writer) {
        out.u64(self.samples);
        out.f64(self.t0.unwrap_or(f64::NAN));
    }

    pub fn restore(input: &mut Reader) -> Result<Self, String> {
        let samples = input.u64()?;
        let t0 = input.f64()?;
        Ok(SampleClock {
            t0: (!t0.is_nan()).then_some(t0),
            samples,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_every_k_steps_and_publishes_at_the_next_instant() {
        let mut c = SampleClock::default();
        let ticks: Vec<Tick> = (0..6)
            .map(|k| c.tick(1.0 + k as f64 * 0.05, 0.05, 0.1).unwrap())
            .collect();
        let s: Vec<(bool, bool)> = ticks.iter().map(|t| (t.sample, t.publish)).collect();
        assert_eq!(
            s,
            [
                (true, false),
                (false, true),
                (true, false),
                (false, true),
                (true, false),
                (false, true)
            ]
        );
    }

    #[test]
    fn a_step_across_an_instant_is_an_error() {
        let mut c = SampleClock::default();
        c.tick(0.0, 0.1, 0.2).unwrap();
        assert!(c
            .tick(0.1, 0.15, 0.2)
            .unwrap_err()
            .contains("passes the sample instant"));
        let mut c = SampleClock::default();
        c.tick(0.0, 0.2, 0.2).unwrap();
        assert!(c.tick(0.4, 0.2, 0.2).unwrap_err().contains("was skipped"));
    }
}
