//! The `AuvPlant` FMU: the NPS AUV II equations of [`npsauv`] with actuator
//! lags, ocean current, buoyancy change and sensors, integrated by a
//! fixed-step RK4 inside each communication step.
//!
//! This file is glue between the variable table ([`variables`]) and the
//! equations; it holds no physics of its own beyond the sensor model.

pub mod variables;

use auv_numerics::random::{normal_pair, open_unit, splitmix64};
use fmi2::{Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use npsauv::{ix, Actuators, Crossflow, Dual, Inputs, Real, RigidBodySigns, Vehicle, N_STATES};
use variables::*;

/// One plant instance's private state beyond the store.
#[derive(Clone)]
pub struct AuvPlant {
    plant: npsauv::Plant,
    /// Sensor-noise generator state (SplitMix64).
    rng: u64,
    /// The noise each sensor output carries until the next draw.
    noise: [f64; SENSOR_STATES.len()],
    /// When the noise is drawn ([`SensorClock`]).
    sensors: SensorClock,
    /// The inputs (as bits) the derivative outputs in the store were computed with, at the
    /// states in the store; `None` after a step, which leaves them to be computed when they
    /// are read ([`Model::refresh`]) or by the next step's first RK4 stage, with whatever
    /// inputs the master sets in between. So every step costs four evaluations of the
    /// equations, and reading the derivatives adds none unless the inputs change again.
    derivatives_at: Option<[u64; 9]>,
}

/// The most RK4 sub-steps one communication step may take.
pub const MAX_SUBSTEPS: u64 = 100_000;

/// The smallest `internal_step` accepted \[s\]: far below any time constant of the vehicle.
pub const MIN_INTERNAL_STEP: f64 = 1e-6;

/// The most sensor instants one communication step may draw at (`sensor_period` against the
/// step), as for a sampled controller's instants (`fmi2::sampling::MAX_SAMPLES_PER_STEP`).
pub const MAX_SENSOR_DRAWS: u64 = fmi2::sampling::MAX_SAMPLES_PER_STEP;

/// The equations as parameterized by the store. The layer has checked each
/// parameter against the table (density, stops and time constant positive,
/// `crossflow` and `rigid_body_signs` 1 or 2).
fn build(store: &Store) -> Result<npsauv::Plant, String> {
    let mut vehicle = Vehicle::nps_auv_ii();
    vehicle.rho = store.real(RHO);
    vehicle.crossflow = if store.integer(CROSSFLOW) == 1 {
        Crossflow::Mss
    } else {
        Crossflow::Gauss
    };
    vehicle.rigid_body = if store.integer(RIGID_BODY_SIGNS) == 1 {
        RigidBodySigns::Mss
    } else {
        RigidBodySigns::Dtnsrdc
    };
    let plane = store.real(DELTA_B_MAX);
    let actuators = Actuators {
        limits: [
            store.real(DELTA_R_MAX),
            store.real(DELTA_S_MAX),
            plane,
            plane,
            store.real(N_MAX),
        ],
        time_constant: store.real(ACTUATOR_TIME_CONSTANT),
    };
    npsauv::Plant::new(vehicle, actuators)
}

fn states(store: &Store) -> [f64; N_STATES] {
    std::array::from_fn(|i| store.real(U + i as Vr))
}

/// The inputs as bits, to recognize the exact same inputs.
fn input_bits(u: &Inputs<f64>) -> [u64; 9] {
    let c = &u.command;
    [
        c[0],
        c[1],
        c[2],
        c[3],
        c[4],
        u.buoyancy_change,
        u.current_speed,
        u.current_direction,
        u.current_w,
    ]
    .map(f64::to_bits)
}

fn inputs(store: &Store) -> Inputs<f64> {
    let at = |k: Vr| store.real(DELTA_R_CMD + k);
    Inputs {
        command: [at(0), at(1), at(2), at(3), at(4)],
        buoyancy_change: at(5),
        current_speed: at(6),
        current_direction: at(7),
        current_w: at(8),
    }
}

/// When the sensor noise is drawn anew: at every communication point when `sensor_period` is
/// 0; else at the instants `t0 + k·sensor_period` (`t0` the start time), held in between, in
/// co-simulation and Model Exchange alike (where each instant is a time event). Instant 0 is
/// drawn at initialization.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct SensorClock {
    t0: Option<f64>,
    /// Instants drawn so far (1 after initialization).
    drawn: u64,
}

impl SensorClock {
    /// The round-off within which an instant of period `p` counts as reached at `t`.
    fn tolerance(t: f64, p: f64) -> f64 {
        1e-9 * p.max(t.abs())
    }

    /// How many instants [`SensorClock::due`] would count at `t`, in closed form (`t0` taken
    /// as `origin` if it is not fixed yet), so a caller can bound the work before counting:
    /// with the same round-off, which at a large `|t|` spans many instants.
    fn due_estimate(&self, origin: f64, t: f64, p: f64) -> f64 {
        let t0 = self.t0.unwrap_or(origin);
        ((t + Self::tolerance(t, p) - t0) / p).floor() + 1.0 - self.drawn as f64
    }

    /// The instants of period `p` due by `t` (within round-off) that are not drawn yet, with
    /// `t0` fixed at the first time asked about; the clock counts them as drawn. The callers
    /// refuse more than [`MAX_SENSOR_DRAWS`] first ([`SensorClock::due_estimate`]); the count
    /// stops there all the same, and saturates, for a restored state whose count is near
    /// `u64::MAX`.
    fn due(&mut self, t: f64, p: f64) -> u64 {
        let t0 = *self.t0.get_or_insert(t);
        let tol = Self::tolerance(t, p);
        let mut n = 0;
        while n <= MAX_SENSOR_DRAWS && t0 + self.drawn as f64 * p <= t + tol {
            self.drawn = self.drawn.saturating_add(1);
            n += 1;
        }
        n
    }

    /// The next instant to draw at.
    fn next(&self, p: f64) -> Option<f64> {
        self.t0.map(|t0| t0 + self.drawn as f64 * p)
    }
}

/// Standard normal deviate: two SplitMix64 uniforms on (0, 1], the cosine branch of Box–Muller.
fn gaussian(state: &mut u64) -> f64 {
    let a = open_unit(splitmix64(state));
    let b = open_unit(splitmix64(state));
    normal_pair(a, b)[0]
}

impl AuvPlant {
    /// One RK4 step of length `dt` with inputs held, from `x` and its derivative `k1`.
    fn rk4(
        &self,
        x: &[f64; N_STATES],
        k1: &[f64; N_STATES],
        u: &Inputs<f64>,
        dt: f64,
    ) -> [f64; N_STATES] {
        let f = |x: &[f64; N_STATES]| self.plant.derivatives_f64(x, u);
        let add = |x: &[f64; N_STATES], k: &[f64; N_STATES], s: f64| {
            std::array::from_fn(|i| x[i] + s * k[i])
        };
        let k2 = f(&add(x, k1, dt / 2.0));
        let k3 = f(&add(x, &k2, dt / 2.0));
        let k4 = f(&add(x, &k3, dt));
        std::array::from_fn(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

    /// Write the state derivatives `xdot`, computed with the inputs `u`.
    fn write_derivatives(&mut self, store: &mut Store, xdot: &[f64; N_STATES], u: &Inputs<f64>) {
        for (i, &d) in xdot.iter().enumerate() {
            store.set_real(DER_U + i as Vr, d);
        }
        self.derivatives_at = Some(input_bits(u));
    }

    /// Draw every sensor's noise anew (a sensor without noise draws nothing).
    fn draw_noise(&mut self, store: &Store) {
        for (k, noise) in self.noise.iter_mut().enumerate() {
            let sigma = store.real(DEPTH_BIAS + 2 * k as Vr + 1);
            *noise = if sigma > 0.0 {
                sigma * gaussian(&mut self.rng)
            } else {
                0.0
            };
        }
    }

    /// The sensor instants not drawn yet that are due by `end` (the clock's origin `t` if it
    /// has none), with the period, when they are more than [`MAX_SENSOR_DRAWS`] (estimated in
    /// closed form, before any is counted).
    fn too_many_due(&self, store: &Store, t: f64, end: f64) -> Option<(f64, f64)> {
        let p = store.real(SENSOR_PERIOD);
        if p == 0.0 {
            return None;
        }
        let due = self.sensors.due_estimate(t, end, p);
        (due > MAX_SENSOR_DRAWS as f64).then_some((due, p))
    }

    /// Why a co-simulation step from `t` of `h` may not run: it would reach more than
    /// [`MAX_SENSOR_DRAWS`] sensor instants.
    fn too_many_draws(&self, store: &Store, t: f64, h: f64) -> Option<String> {
        self.too_many_due(store, t, t + h).map(|(due, p)| {
            format!(
                "a communication step of h = {h} s from t = {t} reaches {due:.3e} sensor instants of sensor_period = {p} s; \
                 one step draws at most {MAX_SENSOR_DRAWS} (AuvPlant MAX_SENSOR_DRAWS): use a shorter communication step"
            )
        })
    }

    /// The draws a co-simulation step to `t` makes: one when `sensor_period` is 0, else one
    /// per instant it reached.
    fn draw_for_step(&mut self, store: &Store, t_start: f64, t: f64) {
        let p = store.real(SENSOR_PERIOD);
        if p == 0.0 {
            self.draw_noise(store);
            return;
        }
        self.sensors.t0.get_or_insert(t_start);
        for _ in 0..self.sensors.due(t, p) {
            self.draw_noise(store);
        }
    }

    /// Write the states and everything computed from them with the noise held, but the
    /// derivatives, which become stale.
    fn write_outputs(&mut self, store: &mut Store, x: &[f64; N_STATES]) {
        for (i, &xi) in x.iter().enumerate() {
            store.set_real(U + i as Vr, xi);
        }
        self.derivatives_at = None;
        store.set_real(
            SPEED,
            (x[ix::U] * x[ix::U] + x[ix::V] * x[ix::V] + x[ix::W] * x[ix::W]).sqrt(),
        );
        for (k, &state) in SENSOR_STATES.iter().enumerate() {
            let bias = store.real(DEPTH_BIAS + 2 * k as Vr);
            store.set_real(DEPTH_MEAS + k as Vr, x[state] + bias + self.noise[k]);
        }
    }

    /// The end of a co-simulation step from `t_start` at `t` with states `x`: the sensor draws
    /// due, then the outputs.
    fn publish(&mut self, store: &mut Store, t_start: f64, t: f64, x: &[f64; N_STATES]) {
        self.draw_for_step(store, t_start, t);
        self.write_outputs(store, x);
    }
}

impl Model for AuvPlant {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    /// 2: the held sensor noise and the sensor clock.
    const STATE_VERSION: u32 = 2;

    fn new(store: &Store) -> Self {
        let plant = build(store)
            .or_else(|_| npsauv::Plant::new(Vehicle::nps_auv_ii(), Actuators::default()))
            .expect("NPS AUV II mass matrix is invertible");
        AuvPlant {
            plant,
            rng: 0,
            noise: [0.0; SENSOR_STATES.len()],
            sensors: SensorClock::default(),
            derivatives_at: None,
        }
    }

    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String> {
        self.plant = build(store)?;
        self.rng = store.integer(NOISE_SEED) as u32 as u64;
        let mut x = [0.0; N_STATES];
        for (vr, i) in STARTS {
            x[i] = store.real(vr);
        }
        // Actuators start where they are commanded: no start-up transient.
        let u = inputs(store);
        for k in 0..5 {
            x[ix::DELTA_R + k] = u.command[k].clamp(
                -self.plant.actuators.limits[k],
                self.plant.actuators.limits[k],
            );
        }
        // Sensor instant 0.
        self.draw_noise(store);
        self.sensors = SensorClock { t0: None, drawn: 1 };
        self.write_outputs(store, &x);
        self.refresh(store);
        log.event(&format!(
            "AuvPlant initialized: u = {} m/s, z = {} m, n = {} rpm",
            x[ix::U],
            x[ix::Z],
            x[ix::N]
        ));
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, _: &Logger) -> Result<Step, String> {
        if h == 0.0 {
            return Ok(Step::Done);
        }
        let max_dt = store.real(INTERNAL_STEP);
        let n = ((h / max_dt) * (1.0 - 1e-12)).ceil().max(1.0);
        if n.is_nan() || n > MAX_SUBSTEPS as f64 {
            return Ok(Step::Discard {
                reached: t,
                reason: format!(
                    "a communication step of h = {h} s needs {n:.3e} RK4 sub-steps of at most internal_step = {max_dt} s; \
                     one step takes at most {MAX_SUBSTEPS} (AuvPlant MAX_SUBSTEPS): use a shorter communication step"
                ),
            });
        }
        if let Some(reason) = self.too_many_draws(store, t, h) {
            return Ok(Step::Discard { reached: t, reason });
        }
        let n = n as usize;
        let dt = h / n as f64;
        let u = inputs(store);
        let mut x = states(store);
        for k in 0..n {
            // The first stage: the derivative outputs when they are current for these inputs.
            let xdot = if k == 0 && self.derivatives_at == Some(input_bits(&u)) {
                std::array::from_fn(|i| store.real(DER_U + i as Vr))
            } else {
                self.plant.derivatives_f64(&x, &u)
            };
            let next = self.rk4(&x, &xdot, &u, dt);
            let reached = t + k as f64 * dt;
            let failure = if let Some(i) = next.iter().position(|v| !v.is_finite()) {
                Some(format!(
                    "state {} became non-finite at t = {}",
                    VARIABLES[U as usize + i].name,
                    reached + dt
                ))
            } else if next[ix::THETA].abs() >= PITCH_LIMIT {
                Some(format!(
                    "pitch reached {:.1}° (Euler singularity at ±90°) at t = {}",
                    next[ix::THETA].to_degrees(),
                    reached + dt
                ))
            } else {
                None
            };
            if let Some(reason) = failure {
                // Stop at the last good sub-step, with its derivatives.
                self.publish(store, t, reached, &x);
                self.write_derivatives(store, &xdot, &u);
                return Ok(Step::Discard { reached, reason });
            }
            x = next;
        }
        self.publish(store, t, t + h, &x);
        Ok(Step::Done)
    }

    /// The derivative outputs at the states and inputs in the store. They are kept when they
    /// are current: a master may set every connected input at every communication point
    /// (fmpy's loops do), most often to the value it already has (a 20 Hz autopilot's commands
    /// held over five 100 Hz plant steps); the plant has no tunable parameters.
    fn refresh(&mut self, store: &mut Store) {
        let u = inputs(store);
        if self.derivatives_at == Some(input_bits(&u)) {
            return;
        }
        let xdot = self.plant.derivatives_f64(&states(store), &u);
        self.write_derivatives(store, &xdot, &u);
    }

    /// `refresh` computes only the derivative outputs: a read of the states and sensors (all
    /// a master connects), which depend on no input, evaluates nothing, after a step or a set
    /// alike; the next step's first RK4 stage computes the derivatives with the inputs set by
    /// then.
    fn needs_refresh(&self, vrs: &[Vr], inputs_changed: bool) -> bool {
        let derivatives = DER_U..DER_U + N_STATES as Vr;
        (inputs_changed || self.derivatives_at.is_none())
            && vrs.iter().any(|vr| derivatives.contains(vr))
    }

    /// Model Exchange: the outputs at the states the integrator set, with the noise held.
    fn states_set(&mut self, store: &mut Store) {
        self.write_outputs(store, &states(store));
    }

    /// Model Exchange: the sensor instants due at `t` draw their noise; the next instant is
    /// the next time event (none when `sensor_period` is 0: the noise drawn at initialization
    /// is then held).
    fn time_event(&mut self, store: &mut Store, t: f64) -> Option<f64> {
        let p = store.real(SENSOR_PERIOD);
        if p == 0.0 {
            return None;
        }
        for _ in 0..self.sensors.due(t, p) {
            self.draw_noise(store);
        }
        self.write_outputs(store, &states(store));
        self.sensors.next(p)
    }

    /// Model Exchange: an event at `t` may draw at most [`MAX_SENSOR_DRAWS`] sensor instants,
    /// as a co-simulation step may (a time set far ahead would count them for ever).
    fn check_time_events(&self, store: &Store, t: f64) -> Result<(), String> {
        match self.too_many_due(store, t, t) {
            None => Ok(()),
            Some((due, p)) => Err(format!(
                "at t = {t}, {due:.3e} sensor instants of sensor_period = {p} s are due (within the round-off of t); \
                 one event draws at most {MAX_SENSOR_DRAWS} (AuvPlant MAX_SENSOR_DRAWS): \
                 handle each time event at its time"
            )),
        }
    }

    fn directional_derivative(
        &self,
        store: &Store,
        unknowns: &[Vr],
        knowns: &[Vr],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let mut x: [Dual; N_STATES] = states(store).map(|v| Dual::new(v, 0.0));
        let u = inputs(store);
        let mut ud = [
            u.command[0],
            u.command[1],
            u.command[2],
            u.command[3],
            u.command[4],
            u.buoyancy_change,
            u.current_speed,
            u.current_direction,
            u.current_w,
        ]
        .map(|v| Dual::new(v, 0.0));
        for (&k, &s) in knowns.iter().zip(seed) {
            let k = k as usize;
            if (U as usize..U as usize + N_STATES).contains(&k) {
                x[k - U as usize].d += s;
            } else {
                ud[k - DELTA_R_CMD as usize].d += s;
            }
        }
        let inp = Inputs {
            command: [ud[0], ud[1], ud[2], ud[3], ud[4]],
            buoyancy_change: ud[5],
            current_speed: ud[6],
            current_direction: ud[7],
            current_w: ud[8],
        };
        let xdot = self.plant.derivatives(&x, &inp);
        for (o, &k) in out.iter_mut().zip(unknowns) {
            *o = match k {
                k if (DER_U..DER_U + N_STATES as Vr).contains(&k) => xdot[(k - DER_U) as usize].d,
                k if (U..U + N_STATES as Vr).contains(&k) => x[(k - U) as usize].d,
                SPEED => {
                    (x[ix::U] * x[ix::U] + x[ix::V] * x[ix::V] + x[ix::W] * x[ix::W])
                        .sqrt()
                        .d
                }
                k => x[SENSOR_STATES[(k - DEPTH_MEAS) as usize]].d,
            };
        }
        Ok(())
    }

    fn save(&self, out: &mut Writer) {
        out.u64(self.rng);
        out.f64s(&self.noise);
        out.f64(self.sensors.t0.unwrap_or(f64::NAN));
        out.u64(self.sensors.drawn);
    }

    fn restore(&mut self, _: &Store, input: &mut Reader) -> Result<(), String> {
        self.rng = input.u64()?;
        input.f64s(&mut self.noise)?;
        let t0 = input.f64()?;
        if t0.is_infinite() {
            return Err(format!("FMU state has a sensor clock origin t0 = {t0}"));
        }
        self.sensors = SensorClock {
            t0: (!t0.is_nan()).then_some(t0),
            drawn: input.u64()?,
        };
        // Not serialized: the first step after a restore evaluates its first stage.
        self.derivatives_at = None;
        Ok(())
    }
}

fmi2::export_fmu!(AuvPlant);
fmi3::export_fmu!(AuvPlant);
