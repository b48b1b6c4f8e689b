//! The `OceanCurrent` FMU: the water's velocity where the vehicle is, for AuvPlant's
//! `current_speed`, `current_direction` and `current_w` inputs.
//!
//! The horizontal current is a signed speed `s` along a direction `d`:
//!
//! * `s = S(z) + shear·(z − depth[1]) + g_s(t) + A sin(2π (t − t0)/T + φ)`,
//! * `d = D(z) + g_d(t)`,
//!
//! with `S`, `D` the depth profile ([`profile`]: up to 16 points, linear, held beyond its ends),
//! `g_s`, `g_d` two independent first-order Gauss–Markov processes ([`gauss_markov`]: seeded,
//! exactly discretized, stationary from the start), and the tidal term with amplitude `A`,
//! period `T` and phase `φ` at the first communication point `t0`. The outputs are
//! `current_speed = |s|` and `current_direction = d`, plus π where `s < 0` (a current that
//! reverses flows the other way), and `current_w = vertical_current`.
//!
//! **Timing.** The perturbations advance in `fmi2DoStep` and hold between communication points;
//! the tide is evaluated at each communication point. The depth is an input read at every
//! communication point: `current_speed` and `current_direction` depend on `z` directly (a
//! feedthrough the master evaluates after the plant, whose `z` is a state with no feedthrough
//! from its inputs, so there is no algebraic loop). The field is horizontally uniform: `x` and
//! `y` are taken so the wiring from the plant is whole, and no output depends on them.
//!
//! **Checks at initialization** (besides the table's bounds, which the layer checks): the
//! first `points` depths increase strictly.

pub mod gauss_markov;
pub mod profile;
pub mod variables;

use fmi2::{Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use gauss_markov::{Normals, Process};
use profile::Profile;
use std::f64::consts::{PI, TAU};
use variables::*;

/// What the parameters describe, read once at initialization.
#[derive(Clone, Debug)]
struct Field {
    profile: Profile,
    shear: f64,
    vertical: f64,
    /// Speed and direction perturbations.
    processes: [Process; 2],
    /// Amplitude, period, phase.
    tide: [f64; 3],
}

impl Field {
    fn from_store(store: &Store) -> Result<Self, String> {
        let n = store.integer(POINTS) as usize;
        let column =
            |first: Vr| -> Vec<f64> { (0..n).map(|i| store.real(first + i as Vr)).collect() };
        let profile = Profile::new(&column(DEPTH_1), &column(SPEED_1), &column(DIRECTION_1))?;
        let process = |k: Vr| Process {
            sigma: store.real(SPEED_SIGMA + 2 * k),
            tau: store.real(SPEED_SIGMA + 2 * k + 1),
        };
        Ok(Field {
            profile,
            shear: store.real(SHEAR),
            vertical: store.real(VERTICAL_CURRENT),
            processes: [process(0), process(1)],
            tide: std::array::from_fn(|i| store.real(TIDE_AMPLITUDE + i as Vr)),
        })
    }

    fn tide(&self, elapsed: f64) -> f64 {
        let [amplitude, period, phase] = self.tide;
        if amplitude == 0.0 {
            return 0.0;
        }
        amplitude * (TAU * elapsed / period + phase).sin()
    }
}

#[derive(Clone, Debug)]
pub struct OceanCurrent {
    /// What the store's parameters describe (built from the start values at instantiation, from
    /// the restored values in a restored instance, again at initialization), or why they
    /// describe none.
    field: Result<Field, String>,
    /// Whether initialization built `field` (saved with the FMU state: a state taken after
    /// initialization must hold valid parameters).
    initialized: bool,
    /// `g_s`, `g_d` at the last communication point.
    drift: [f64; 2],
    normals: Normals,
    /// The first communication point, once a step was taken.
    t0: Option<f64>,
    /// The last communication point minus `t0`.
    elapsed: f64,
}

impl OceanCurrent {
    /// Write the outputs for the depth in the store.
    fn publish(&self, store: &mut Store) -> Result<(), String> {
        let (drift, elapsed) = (self.drift, self.elapsed);
        let f = self.field.as_ref().map_err(String::clone)?;
        let z = store.real(Z);
        let (speed, direction) = f.profile.at(z);
        let tide = f.tide(elapsed);
        let s = speed + f.shear * (z - f.profile.top()) + drift[0] + tide;
        let d = direction + drift[1];
        let (speed, direction) = if s < 0.0 { (-s, d + PI) } else { (s, d) };
        let vertical = f.vertical;
        for (k, x) in [speed, direction, vertical, drift[0], drift[1], tide]
            .into_iter()
            .enumerate()
        {
            store.set_real(CURRENT_SPEED + k as Vr, x);
        }
        Ok(())
    }
}

impl Model for OceanCurrent {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    const STATE_VERSION: u32 = 1;

    fn new(store: &Store) -> Self {
        OceanCurrent {
            field: Field::from_store(store),
            initialized: false,
            drift: [0.0; 2],
            normals: Normals::new(store.integer(SEED)),
            t0: None,
            elapsed: 0.0,
        }
    }

    fn initialize(&mut self, store: &mut Store, _: &Logger) -> Result<(), String> {
        let field = Field::from_store(store)?;
        self.normals = Normals::new(store.integer(SEED));
        // Stationary from the start: the first values are draws of the stationary law.
        let n = self.normals.pair();
        self.drift = std::array::from_fn(|k| field.processes[k].sigma * n[k]);
        self.field = Ok(field);
        self.initialized = true;
        self.t0 = None;
        self.elapsed = 0.0;
        self.publish(store)
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, _: &Logger) -> Result<Step, String> {
        // A step of any length is one draw: the transition law holds for every h.
        if h > 0.0 {
            let processes = self.field.as_ref().map_err(String::clone)?.processes;
            let n = self.normals.pair();
            self.drift = std::array::from_fn(|k| processes[k].advance(self.drift[k], h, n[k]));
        }
        let t0 = *self.t0.get_or_insert(t);
        self.elapsed = t + h - t0;
        self.publish(store)?;
        Ok(Step::Done)
    }

    /// A new depth between steps: the profile at it, with the perturbations and tide held.
    /// (Between steps the instance is initialized, so its field is built.)
    fn refresh(&mut self, store: &mut Store) {
        let _ = self.publish(store);
    }

    fn save(&self, out: &mut Writer) {
        out.u8(self.initialized as u8);
        out.f64s(&self.drift);
        self.normals.save(out);
        out.f64(self.t0.unwrap_or(f64::NAN));
        out.f64(self.elapsed);
    }

    fn restore(&mut self, _: &Store, input: &mut Reader) -> Result<(), String> {
        self.initialized = input.u8()? != 0;
        if let (true, Err(e)) = (self.initialized, &self.field) {
            return Err(format!(
                "FMU state taken after initialization holds invalid parameters: {e}"
            ));
        }
        let mut drift = [0.0; 2];
        input.f64s(&mut drift)?;
        let normals = Normals::restore(input)?;
        let t0 = input.f64()?;
        let elapsed = input.f64()?;
        if !drift.iter().all(|x| x.is_finite()) || t0.is_infinite() || !elapsed.is_finite() {
            return Err(format!(
                "FMU state holds non-finite values: perturbations {drift:?}, t0 {t0}, elapsed {elapsed}"
            ));
        }
        self.drift = drift;
        self.normals = normals;
        self.t0 = (!t0.is_nan()).then_some(t0);
        self.elapsed = elapsed;
        Ok(())
    }
}

fmi2::export_fmu!(OceanCurrent);
fmi3::export_fmu!(OceanCurrent);
