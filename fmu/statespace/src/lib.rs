//! The `StateSpace` FMU: a linear time-invariant system whose sizes and matrices are parameters,
//! so the seeds' linear plants (seed 000's linearization, seed 001's `Asys`/`Bsys`, seed 002's
//! eq. 59) can be run under our autopilots exactly as the papers did.
//!
//! * `mode = 1`, continuous: `x' = A x + B u`, `y = C x + D u`. Each communication step of
//!   length `h` is the exact zero-order-hold solution `x ← Ad x + Bd u` with
//!   `(Ad, Bd) = auv_design::zoh(A, B, h)` (inputs are held over a step, as the master does);
//!   `(Ad, Bd)` is kept for each exact `h` of the last few ([`auv_design::ZohCache`]: a fixed
//!   step arrives as a handful of values ulps apart), so a fixed step costs a few exponentials
//!   per run.
//! * `mode = 2`, discrete: `x[k+1] = A x[k] + B u[k]`, `y[k] = C x[k] + D u[k]`, with sample time
//!   `Ts`. The samples are the multiples of `Ts`; a communication step from `t` to `t + h`
//!   performs one update for each sample instant in `(t, t + h]` (with `h = Ts`: one update per
//!   step, `x` after the step being `A x + B u`). Between samples `x` holds.
//!
//! Sizes: `nx ≤ 12`, `nu ≤ 6`, `ny ≤ 12` (Integer parameters); the matrices are the Real
//! parameters `A[i,j]`, `B[i,j]`, `C[i,j]`, `D[i,j]` and the initial state `x0[i]` (1-based), of
//! which only the leading `nx`/`nu`/`ny` block is read. Inputs `u[1..6]`, outputs `y[1..12]` and
//! the states `x[1..12]` (outputs without direct feedthrough); unused ones read 0.
//!
//! `y` declares a dependency on every input, since `D` may be non-zero: after an input is set
//! between steps, reading `y` gives `C x + D u` with the new input (the FMI layer calls
//! `refresh`), so a master can evaluate a direct feedthrough in the same communication point.
//!
//! Parameters are checked at initialization (sizes, mode, `Ts` ≥ `fmi2::sampling::MIN_SAMPLE_TIME` = 1 µs); an error
//! names the parameter. The layer already refuses non-finite Real values when they are set. An
//! FMU state restored after initialization with invalid parameters (patched bytes) is refused.
//!
//! Bounded work: a discrete step runs at most `fmi2::sampling::MAX_SAMPLES_PER_STEP` (10^5)
//! updates, a continuous step one ZOH; a longer step, or one whose ZOH overflows, is refused
//! with fmi2Discard before the state changes. A step that does not advance time is a no-op.

pub mod variables;

use auv_design::{zoh, DMatrix, DVector, ZohCache};
use fmi2::sampling::{self, MAX_SAMPLES_PER_STEP};
use fmi2::{Logger, Model, ModelInfo, Reader, Step, Store, Variable, Vr, Writer};
use variables::*;

/// Continuous or discrete, with what each needs.
#[derive(Clone, Debug)]
enum Mode {
    /// The ZOH matrices `(Ad, Bd)` of the last few step sizes.
    Continuous(ZohCache<(DMatrix<f64>, DMatrix<f64>)>),
    /// Sample time [s].
    Discrete(f64),
}

/// The system the parameters describe.
#[derive(Clone, Debug)]
struct System {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
    d: DMatrix<f64>,
    mode: Mode,
}

/// One instance: the system read at initialization, or why the parameters describe none.
#[derive(Clone, Debug)]
pub struct StateSpace {
    system: Result<System, String>,
    /// Whether initialization built `system` (saved with the FMU state: a state taken
    /// after initialization must hold valid parameters).
    initialized: bool,
}

fn size(store: &Store, vr: Vr, max: usize) -> Result<usize, String> {
    let n = store.integer(vr);
    usize::try_from(n)
        .ok()
        .filter(|&n| n <= max)
        .ok_or_else(|| {
            format!(
                "parameter {} = {n} must be in 0..={max}",
                VARIABLES[vr as usize].name
            )
        })
}

fn matrix(store: &Store, m: MatrixParameter, rows: usize, cols: usize) -> DMatrix<f64> {
    DMatrix::from_fn(rows, cols, |i, j| store.real(m.at(i, j)))
}

fn vector(store: &Store, first: Vr, n: usize) -> DVector<f64> {
    DVector::from_fn(n, |i, _| store.real(first + i as Vr))
}

impl System {
    fn from_store(store: &Store) -> Result<Self, String> {
        let nx = size(store, NX, MAX_X)?;
        let nu = size(store, NU, MAX_U)?;
        let ny = size(store, NY, MAX_Y)?;
        let mode = match store.integer(MODE) {
            1 => Mode::Continuous(ZohCache::default()),
            2 => Mode::Discrete(
                sampling::sample_time("Ts", store.real(TS))
                    .map_err(|e| format!("{e} in the discrete mode"))?,
            ),
            k => {
                return Err(format!(
                    "parameter mode = {k} must be 1 (continuous) or 2 (discrete)"
                ))
            }
        };
        Ok(System {
            a: matrix(store, A_MATRIX, nx, nx),
            b: matrix(store, B_MATRIX, nx, nu),
            c: matrix(store, C_MATRIX, ny, nx),
            d: matrix(store, D_MATRIX, ny, nu),
            mode,
        })
    }

    fn inputs(&self, store: &Store) -> DVector<f64> {
        vector(store, U, self.b.ncols())
    }

    fn state(&self, store: &Store) -> DVector<f64> {
        vector(store, X, self.a.nrows())
    }

    /// Write the state and the outputs computed from it and the inputs.
    fn publish(&self, store: &mut Store, x: &DVector<f64>) {
        let y = &self.c * x + &self.d * self.inputs(store);
        for (i, &xi) in x.iter().enumerate() {
            store.set_real(X + i as Vr, xi);
        }
        for (i, &yi) in y.iter().enumerate() {
            store.set_real(Y + i as Vr, yi);
        }
    }
}

/// Number of multiples of `ts` in `(0, t]`, forgiving round-off in `t / ts`; in `f64`, so
/// any `t` and `ts` give a number (possibly huge or infinite) rather than an overflow.
fn samples_up_to(t: f64, ts: f64) -> f64 {
    (t / ts + 1e-9).floor()
}

impl StateSpace {
    fn system(&self) -> Result<&System, String> {
        self.system.as_ref().map_err(Clone::clone)
    }
}

impl Model for StateSpace {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    const STATE_VERSION: u32 = 1;

    /// Any store, valid or not (an FMU state restores through here): invalid parameters are
    /// reported by initialization, or by `restore` for a state taken after it.
    fn new(store: &Store) -> Self {
        StateSpace {
            system: System::from_store(store),
            initialized: false,
        }
    }

    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String> {
        let system = System::from_store(store)?;
        let x0 = vector(store, X0, system.a.nrows());
        system.publish(store, &x0);
        log.event(&format!(
            "StateSpace initialized: {} states, {} inputs, {} outputs, {}",
            system.a.nrows(),
            system.b.ncols(),
            system.c.nrows(),
            match system.mode {
                Mode::Continuous(_) => "continuous".to_string(),
                Mode::Discrete(ts) => format!("discrete, Ts = {ts} s"),
            }
        ));
        self.system = Ok(system);
        self.initialized = true;
        Ok(())
    }

    fn refresh(&mut self, store: &mut Store) {
        if let Ok(system) = &self.system {
            let x = system.state(store);
            system.publish(store, &x);
        }
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, _: &Logger) -> Result<Step, String> {
        let system = self.system.as_mut().map_err(|e| e.clone())?;
        if h == 0.0 {
            return Ok(Step::Done);
        }
        let u = system.inputs(store);
        let mut x = system.state(store);
        match &mut system.mode {
            Mode::Continuous(cache) => {
                let slot = match cache.prepare(h, |h| zoh(&system.a, &system.b, h)) {
                    Ok(slot) => slot,
                    Err(e) => {
                        return Ok(Step::Discard {
                            reached: t,
                            reason: format!(
                                "the ZOH of (A, B) over a communication step of h = {h} s: {e}: use a shorter step"
                            ),
                        })
                    }
                };
                let (ad, bd) = cache.entry(slot);
                x = ad * x + bd * &u;
            }
            Mode::Discrete(ts) => {
                let updates = samples_up_to(t + h, *ts) - samples_up_to(t, *ts);
                if updates.is_nan() || updates > MAX_SAMPLES_PER_STEP as f64 {
                    return Ok(Step::Discard {
                        reached: t,
                        reason: format!(
                            "a communication step of h = {h} s spans {updates:.3e} samples of Ts = {ts} s; one step \
                             runs at most {MAX_SAMPLES_PER_STEP} (MAX_SAMPLES_PER_STEP): use a shorter step"
                        ),
                    });
                }
                for _ in 0..updates.max(0.0) as u64 {
                    x = &system.a * x + &system.b * &u;
                }
            }
        }
        system.publish(store, &x);
        Ok(Step::Done)
    }

    fn save(&self, out: &mut Writer) {
        out.u8(self.initialized as u8);
    }

    fn restore(&mut self, _: &Store, input: &mut Reader) -> Result<(), String> {
        self.initialized = input.u8()? != 0;
        if self.initialized {
            self.system().map_err(|e| {
                format!("FMU state taken after initialization holds invalid parameters: {e}")
            })?;
        }
        Ok(())
    }
}

fmi2::export_fmu!(StateSpace);
fmi3::export_fmu!(StateSpace);
