//! The `StateSpace` FMU: a linear time-invariant system whose sizes and matrices are parameters,
//! so the seeds' linear plants (seed 000's linearization, seed 001's `Asys`/`Bsys`, seed 002's
//! eq. 59) can be run under our autopilots exactly as the papers did.
//!
//! * `mode = 1`, continuous: `x' = A x + B u`, `y = C x + D u`. Each communication step of
//!   length `h` is the exact zero-order-hold solution `x ← Ad x + Bd u` with
//!   `(Ad, Bd) = auv_design::zoh(A, B, h)` (inputs are held over a step, as the master does);
//!   `(Ad, Bd)` is cached for the last `h`, so a fixed step costs one exponential per run.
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
//! Parameters are checked at initialization (sizes, mode, `Ts`); an error names the parameter.
//! The layer already refuses non-finite Real values when they are set.

pub mod variables;

use auv_design::{zoh, DMatrix, DVector};
use fmi2::{Experiment, Logger, Model, ModelInfo, Step, Store, Variable, Vr};
use variables::*;

/// Continuous or discrete, with what each needs.
#[derive(Clone, Debug)]
enum Mode {
    /// The ZOH matrices for the last step size (its bits), if any.
    Continuous(Option<(u64, DMatrix<f64>, DMatrix<f64>)>),
    /// Sample time [s].
    Discrete(f64),
}

/// One instance: the matrices read at initialization.
#[derive(Clone, Debug)]
pub struct StateSpace {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
    d: DMatrix<f64>,
    mode: Mode,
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

impl StateSpace {
    fn from_store(store: &Store) -> Result<Self, String> {
        let nx = size(store, NX, MAX_X)?;
        let nu = size(store, NU, MAX_U)?;
        let ny = size(store, NY, MAX_Y)?;
        let mode = match store.integer(MODE) {
            1 => Mode::Continuous(None),
            2 => match store.real(TS) {
                ts if ts > 0.0 => Mode::Discrete(ts),
                ts => {
                    return Err(format!(
                        "parameter Ts = {ts} must be positive in the discrete mode"
                    ))
                }
            },
            k => {
                return Err(format!(
                    "parameter mode = {k} must be 1 (continuous) or 2 (discrete)"
                ))
            }
        };
        Ok(StateSpace {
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

/// Number of multiples of `ts` in `(0, t]`, forgiving round-off in `t / ts`.
fn samples_up_to(t: f64, ts: f64) -> i64 {
    (t / ts + 1e-9).floor() as i64
}

impl Model for StateSpace {
    const INFO: ModelInfo = ModelInfo {
        model_name: "StateSpace",
        model_identifier: "StateSpace",
        description: "Linear state space x' = Ax + Bu, y = Cx + Du (continuous with exact ZOH per step, or discrete x[k+1] = Ax[k] + Bu[k]); up to 12 states, 6 inputs, 12 outputs",
        default_experiment: Experiment { start_time: 0.0, stop_time: 10.0, step_size: 0.1 },
        can_handle_variable_communication_step_size: true,
        provides_directional_derivative: false,
    };
    const VARIABLES: &'static [Variable] = VARIABLES;
    const STATE_VERSION: u32 = 1;

    fn new(store: &Store) -> Self {
        StateSpace::from_store(store).expect("the start values are a valid system")
    }

    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String> {
        *self = StateSpace::from_store(store)?;
        let x0 = vector(store, X0, self.a.nrows());
        self.publish(store, &x0);
        log.event(&format!(
            "StateSpace initialized: {} states, {} inputs, {} outputs, {}",
            self.a.nrows(),
            self.b.ncols(),
            self.c.nrows(),
            match self.mode {
                Mode::Continuous(_) => "continuous".to_string(),
                Mode::Discrete(ts) => format!("discrete, Ts = {ts} s"),
            }
        ));
        Ok(())
    }

    fn refresh(&mut self, store: &mut Store) {
        let x = self.state(store);
        self.publish(store, &x);
    }

    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        _log: &Logger,
    ) -> Result<Step, String> {
        let u = self.inputs(store);
        let mut x = self.state(store);
        match &mut self.mode {
            Mode::Continuous(cache) => {
                let fresh = !matches!(cache, Some((bits, _, _)) if *bits == h.to_bits());
                if fresh {
                    let (ad, bd) = zoh(&self.a, &self.b, h);
                    *cache = Some((h.to_bits(), ad, bd));
                }
                let (_, ad, bd) = cache.as_ref().expect("filled above");
                x = ad * x + bd * &u;
            }
            Mode::Discrete(ts) => {
                for _ in samples_up_to(t, *ts)..samples_up_to(t + h, *ts) {
                    x = &self.a * x + &self.b * &u;
                }
            }
        }
        self.publish(store, &x);
        Ok(Step::Done)
    }
}

fmi2::export_fmu!(StateSpace);
