//! The `PidAutopilot` FMU: seed 002's pitch/depth PID cascade plus a heading PID on the rudder,
//! as a sampled (discrete-time) controller.
//!
//! # Control law
//!
//! * Outer depth loop (seed 002 Fig. 20): `θ_ref = kpd · (z_ref − z)`, clamped to
//!   `±theta_ref_max` (with `depth_loop = false`, `θ_ref = theta_ref_in`, same clamp).
//! * Inner pitch loop, seed 002's parallel form with filtered derivative on
//!   `e = θ_ref − θ`: `C(s) = Kp + Ki/s + Kd·N·s/(s + N)`; `delta_s_cmd = plane_sign · C e`,
//!   clamped to `±delta_s_max`; the bow planes get `bow_plane_ratio · delta_s_cmd` clamped to
//!   `±delta_b_max`.
//! * Heading loop: the same PID on `e = wrap(ψ_ref − ψ)` (wrapped to (−π, π]);
//!   `delta_r_cmd = rudder_sign · C e`, clamped to `±delta_r_max`.
//!
//! `plane_sign` / `rudder_sign` are the sign of the vehicle's pitch / heading response to a
//! positive surface: seed 002's linear model has positive δ raising θ (`plane_sign = +1`);
//! AuvPlant (NPS AUV II) pitches nose down for positive δs (`plane_sign = −1`) and turns to port
//! for positive δr (`rudder_sign = −1`). The PID itself always works in "positive output raises
//! the controlled angle".
//!
//! # Discretization (sample time `Ts` = `sample_time`)
//!
//! At sample k the error `e_k` is formed from the inputs, then
//!
//! * integral, forward Euler: the output uses `I_k`, then `I_{k+1} = I_k + Ki·Ts·e_k`;
//! * derivative filter, backward Euler (`s ≈ (1 − z⁻¹)/Ts`), stable for any `N·Ts`:
//!   `D_k = (D_{k−1} + Kd·N·(e_k − e_{k−1})) / (1 + N·Ts)`; with `rate_feedback = true` the
//!   derivative acts on the measured rate instead, `D_k = (D_{k−1} − Kd·N·Ts·q_k)/(1 + N·Ts)`
//!   (no derivative kick on reference steps);
//! * `v_k = Kp·e_k + I_k + D_k`, `u_k = clamp(v_k, ±limit)`;
//! * anti-windup by clamping (conditional integration): the integral is not updated when the
//!   output is saturated and `Ki·e_k` would drive it further into saturation.
//!
//! # Timing
//!
//! Outputs depend only on the controller's state (`dependencies=""`, discrete): the controller
//! samples at `t_k = t0 + k·Ts` (`t0` the first communication point) and the commands computed
//! from the sample at `t_k` appear at `t_{k+1}` — one sample of computational delay, and no
//! algebraic loop with the plant. A communication step may have any length (the shared clock of
//! `fmi2::sampling`): it runs every sample instant inside it with the inputs as held over the
//! step, and the outputs hold between instants. With `h = Ts` each step samples at its start and
//! publishes at its end; for a faithful sampled controller choose the master's decimation so
//! that `k·h_base = Ts`. A step spanning more than `fmi2::sampling::MAX_SAMPLES_PER_STEP`
//! (10^5) sample instants is refused with fmi2Discard before anything runs. Before the first
//! sample instant after `t0` the commands are 0.

pub mod variables;

use auv_numerics::angle::wrap;
use fmi2::sampling::{SampleClock, Sampled};
use fmi2::{Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use variables::*;

/// Gains of one parallel PID with derivative filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
    pub n: f64,
}

/// The state of one discrete PID between samples.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PidState {
    /// Integral term `I_k` (already multiplied by Ki).
    pub integral: f64,
    /// Filtered derivative term `D_{k−1}`.
    pub derivative: f64,
    /// The previous error `e_{k−1}`.
    pub e_prev: f64,
}

impl PidState {
    /// A controller at rest whose previous error is `e` (no derivative kick if it persists).
    pub fn at_rest(e: f64) -> Self {
        PidState {
            integral: 0.0,
            derivative: 0.0,
            e_prev: e,
        }
    }

    /// One sample: error `e`, error increment `de` (`e − e_prev`, possibly wrapped), measured
    /// rate (used with `rate_feedback`), output limit. Returns the clamped output.
    pub fn sample(
        &mut self,
        g: &Gains,
        e: f64,
        de: f64,
        rate: Option<f64>,
        ts: f64,
        limit: f64,
    ) -> f64 {
        let a = 1.0 + g.n * ts;
        self.derivative = match rate {
            None => (self.derivative + g.kd * g.n * de) / a,
            Some(rate) => (self.derivative - g.kd * g.n * ts * rate) / a,
        };
        let v = g.kp * e + self.integral + self.derivative;
        let u = v.clamp(-limit, limit);
        let winding_up = v != u && (g.ki * e) * (v - u) > 0.0;
        if !winding_up {
            self.integral += g.ki * ts * e;
        }
        self.e_prev = e;
        u
    }
}

/// The outputs, in the order of [`PidAutopilot::pending`].
const OUTPUTS: [Vr; 7] = [
    DELTA_S_CMD,
    DELTA_BP_CMD,
    DELTA_BS_CMD,
    DELTA_R_CMD,
    THETA_REF,
    PITCH_INTEGRAL,
    HEADING_INTEGRAL,
];

/// One autopilot instance's state beyond the store.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PidAutopilot {
    pitch: PidState,
    heading: PidState,
    /// The outputs computed at the last sample, published at the next sample instant.
    pending: [f64; 7],
    clock: SampleClock,
}

fn gains(store: &Store, first: Vr) -> Gains {
    Gains {
        kp: store.real(first),
        ki: store.real(first + 1),
        kd: store.real(first + 2),
        n: store.real(first + 3),
    }
}

/// The pitch reference the inner loop tracks, from the current inputs.
fn theta_ref(store: &Store) -> f64 {
    let raw = if store.boolean(DEPTH_LOOP) {
        store.real(KPD) * (store.real(Z_REF) - store.real(Z))
    } else {
        store.real(THETA_REF_IN)
    };
    let max = store.real(THETA_REF_MAX);
    raw.clamp(-max, max)
}

fn heading_error(store: &Store) -> f64 {
    wrap(store.real(PSI_REF) - store.real(PSI))
}

impl Sampled for PidAutopilot {
    fn clock(&mut self) -> &mut SampleClock {
        &mut self.clock
    }

    /// One sample with the inputs in the store; the outputs it computes are pending.
    fn sample(&mut self, store: &Store, ts: f64) {
        let rate_fb = store.boolean(RATE_FEEDBACK);
        // Pitch.
        let th_ref = theta_ref(store);
        let e = th_ref - store.real(THETA);
        let rate = rate_fb.then(|| store.real(Q));
        let g = gains(store, KP_PITCH);
        let s_max = store.real(DELTA_S_MAX);
        let u = self
            .pitch
            .sample(&g, e, e - self.pitch.e_prev, rate, ts, s_max);
        let plane = store.integer(PLANE_SIGN) as f64;
        let delta_s = plane * u;
        let b_max = store.real(DELTA_B_MAX);
        let delta_b = (store.real(BOW_PLANE_RATIO) * delta_s).clamp(-b_max, b_max);
        // Heading.
        let e = heading_error(store);
        let rate = rate_fb.then(|| store.real(R));
        let g = gains(store, KP_HEADING);
        let r_max = store.real(DELTA_R_MAX);
        let de = wrap(e - self.heading.e_prev);
        let u = self.heading.sample(&g, e, de, rate, ts, r_max);
        let delta_r = store.integer(RUDDER_SIGN) as f64 * u;
        self.pending = [
            delta_s,
            delta_b,
            delta_b,
            delta_r,
            th_ref,
            self.pitch.integral,
            self.heading.integral,
        ];
    }

    fn publish(&self, store: &mut Store) {
        for (&vr, &x) in OUTPUTS.iter().zip(&self.pending) {
            store.set_real(vr, x);
        }
    }
}

impl Model for PidAutopilot {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    const STATE_VERSION: u32 = 1;

    fn new(_store: &Store) -> Self {
        PidAutopilot::default()
    }

    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String> {
        let th_ref = theta_ref(store);
        self.pitch = PidState::at_rest(th_ref - store.real(THETA));
        self.heading = PidState::at_rest(heading_error(store));
        self.pending = [0.0, 0.0, 0.0, 0.0, th_ref, 0.0, 0.0];
        self.clock = SampleClock::default();
        self.publish(store);
        log.event(&format!(
            "PidAutopilot initialized: Ts = {} s, plane_sign = {}, rudder_sign = {}, depth_loop = {}",
            store.real(SAMPLE_TIME),
            store.integer(PLANE_SIGN),
            store.integer(RUDDER_SIGN),
            store.boolean(DEPTH_LOOP)
        ));
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, _: &Logger) -> Result<Step, String> {
        let ts = store.real(SAMPLE_TIME);
        Ok(Sampled::step(self, store, t, h, ts))
    }

    fn save(&self, out: &mut Writer) {
        for s in [&self.pitch, &self.heading] {
            out.f64(s.integral);
            out.f64(s.derivative);
            out.f64(s.e_prev);
        }
        out.f64s(&self.pending);
        self.clock.save(out);
    }

    fn restore(&mut self, _: &Store, input: &mut Reader) -> Result<(), String> {
        for s in [&mut self.pitch, &mut self.heading] {
            s.integral = input.f64()?;
            s.derivative = input.f64()?;
            s.e_prev = input.f64()?;
        }
        input.f64s(&mut self.pending)?;
        self.clock = SampleClock::restore(input)?;
        Ok(())
    }
}

fmi2::export_fmu!(PidAutopilot);
fmi3::export_fmu!(PidAutopilot);
