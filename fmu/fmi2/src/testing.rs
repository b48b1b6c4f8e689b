//! Checks every model crate runs in its tests: through the safe instance API,
//! and through its own C entry points ([`CAbi`]); one implementation instead
//! of a copy per FMU.

use crate::description::guid;
use crate::instance::Instance;
use crate::logger::Logger;
use crate::model::Model;
use crate::types::{Boolean, CallbackFunctions, Component, Integer, Real, Status, ValueReference};
use crate::variables::{vr_by_name, Kind, Value, Variable};
use crate::ModelInfo;
use std::ffi::{c_char, c_int, CString};

/// A fresh instance without a logger, `settings` (parameters or input start
/// values; Integers and Booleans given as numbers) applied, initialized at t = 0.
pub fn initialized<M: Model>(settings: &[(&str, f64)]) -> Result<Instance<M>, String> {
    let logger = Logger::new(None, std::ptr::null_mut(), "test", false);
    let mut inst = Instance::<M>::new(
        logger,
        crate::types::CO_SIMULATION,
        &guid(&M::INFO, M::VARIABLES),
    )
    .map_err(|f| f.message)?;
    set_by_name(&mut inst, settings)?;
    inst.setup_experiment(0.0, None).map_err(|f| f.message)?;
    inst.enter_initialization_mode().map_err(|f| f.message)?;
    inst.exit_initialization_mode().map_err(|f| f.message)?;
    Ok(inst)
}

/// A variable by name, and a number as a value of its kind (Integers and Booleans as numbers).
fn resolve<M: Model>(name: &str) -> Result<(ValueReference, Kind), String> {
    let vr = vr_by_name(M::VARIABLES, name).ok_or_else(|| format!("no variable {name:?}"))?;
    Ok((vr, M::VARIABLES[vr as usize].kind))
}

fn value_of(kind: Kind, x: f64) -> Value {
    match kind {
        Kind::Integer => Value::Integer(x as i32),
        Kind::Boolean => Value::Boolean(x != 0.0),
        _ => Value::Real(x),
    }
}

/// Set variables by name.
fn set_by_name<M: Model>(inst: &mut Instance<M>, values: &[(&str, f64)]) -> Result<(), String> {
    for &(name, x) in values {
        let (vr, kind) = resolve::<M>(name)?;
        inst.set("set", kind, &[vr], &[value_of(kind, x)])
            .map_err(|f| f.message)?;
    }
    Ok(())
}

/// What a step benchmark runs: an instance [`initialized`] with `settings`, `inputs` set once
/// after initialization (a maneuver trigger, a setpoint), and, when `ramp` = (input, slope),
/// that input set to `slope · k` before step k, as a master sets a controller's changing
/// command (so nothing can be reused from the step before).
pub struct StepBench<'a> {
    pub settings: &'a [(&'a str, f64)],
    pub inputs: &'a [(&'a str, f64)],
    pub ramp: Option<(&'a str, f64)>,
    pub h: f64,
    pub steps: usize,
}

impl StepBench<'_> {
    /// The best of `runs` runs, in seconds per `fmi2DoStep` (with the ramp's `fmi2SetReal`).
    /// The layer's own work (state checks, clock) is included; the C ABI's pointer check and
    /// `catch_unwind` (free unless a panic unwinds) are not.
    pub fn seconds_per_step<M: Model>(&self, runs: usize) -> Result<f64, String> {
        let ramp = match self.ramp {
            Some((name, slope)) => Some((resolve::<M>(name)?, slope)),
            None => None,
        };
        let mut best = f64::INFINITY;
        for _ in 0..runs {
            let mut inst = initialized::<M>(self.settings)?;
            set_by_name(&mut inst, self.inputs)?;
            let start = std::time::Instant::now();
            for k in 0..self.steps {
                if let Some(((vr, kind), slope)) = ramp {
                    inst.set("set", kind, &[vr], &[value_of(kind, slope * k as f64)])
                        .map_err(|f| f.message)?;
                }
                inst.do_step(std::hint::black_box(k as f64 * self.h), self.h)
                    .map_err(|f| f.message)?;
            }
            best = best.min(start.elapsed().as_secs_f64() / self.steps as f64);
        }
        Ok(best)
    }

    /// [`StepBench::seconds_per_step`] over 5 runs, printed as the bench's result line.
    pub fn print<M: Model>(&self, what: &str) {
        let runs = 5;
        match self.seconds_per_step::<M>(runs) {
            Ok(s) => println!(
                "{} fmi2DoStep(h = {} s), {what}: {:.3} µs per step (best of {runs} x {})",
                M::INFO.model_identifier,
                self.h,
                s * 1e6,
                self.steps
            ),
            Err(e) => panic!("{}: {e}", M::INFO.model_identifier),
        }
    }
}

/// Every Real of the instance, as bits.
fn reals<M: Model>(inst: &mut Instance<M>) -> Result<Vec<u64>, String> {
    let vrs: Vec<u32> = (0..M::VARIABLES.len() as u32)
        .filter(|&i| M::VARIABLES[i as usize].kind == Kind::Real)
        .collect();
    let mut out = Vec::with_capacity(vrs.len());
    inst.get("get", Kind::Real, &vrs, &mut |_, v| {
        if let Value::Real(x) = v {
            out.push(x.to_bits())
        }
    })
    .map_err(|f| f.message)?;
    Ok(out)
}

fn run<M: Model>(
    inst: &mut Instance<M>,
    t0: f64,
    h: f64,
    steps: usize,
) -> Result<Vec<Vec<u64>>, String> {
    (0..steps)
        .map(|k| {
            inst.do_step(t0 + k as f64 * h, h).map_err(|f| f.message)?;
            reals(inst)
        })
        .collect()
}

/// Run `before` steps of `h`, serialize the FMU state, then continue
/// `after` steps both in the instance and in a fresh instance that
/// deserialized the bytes: every Real must agree bit for bit. This catches a
/// model whose `save`/`restore` forgets state, or whose derived data (e.g.
/// gains designed at initialization) is lost in a deserialized instance.
pub fn serialized_state_continues_identically<M: Model>(
    settings: &[(&str, f64)],
    h: f64,
    before: usize,
    after: usize,
) -> Result<(), String> {
    let mut a = initialized::<M>(settings)?;
    run(&mut a, 0.0, h, before)?;
    let bytes = a.serialize(&a.get_state().map_err(|f| f.message)?);
    let t = before as f64 * h;
    let expected = run(&mut a, t, h, after)?;
    let mut b = initialized::<M>(&[])?;
    let state = b.deserialize(&bytes)?;
    b.set_state(&state).map_err(|f| f.message)?;
    let got = run(&mut b, t, h, after)?;
    match expected.iter().zip(&got).position(|(x, y)| x != y) {
        None => Ok(()),
        Some(k) => Err(format!(
            "step {} after restoring differs from the original run",
            k + 1
        )),
    }
}

/// A model crate's own exported C functions, for tests and benches that
/// call them as an importer would. `export_fmu!` defines one as
/// `fmi2_exports::C_ABI`; variables are addressed by name.
pub struct CAbi {
    pub info: ModelInfo,
    pub variables: &'static [Variable],
    pub instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const CallbackFunctions,
        Boolean,
        Boolean,
    ) -> Component,
    pub setup_experiment:
        unsafe extern "C" fn(Component, Boolean, Real, Real, Boolean, Real) -> Status,
    pub enter_initialization_mode: unsafe extern "C" fn(Component) -> Status,
    pub exit_initialization_mode: unsafe extern "C" fn(Component) -> Status,
    pub set_real:
        unsafe extern "C" fn(Component, *const ValueReference, usize, *const Real) -> Status,
    pub set_integer:
        unsafe extern "C" fn(Component, *const ValueReference, usize, *const Integer) -> Status,
    pub set_boolean:
        unsafe extern "C" fn(Component, *const ValueReference, usize, *const Boolean) -> Status,
    pub get_real:
        unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Real) -> Status,
}

// Every `c` passed below must be a component this table's `instantiate`
// returned (or null, which the layer refuses): test helpers, not an API.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
impl CAbi {
    fn vr(&self, name: &str) -> ValueReference {
        vr_by_name(self.variables, name)
            .unwrap_or_else(|| panic!("{} has no variable {name:?}", self.info.model_name))
    }

    /// The GUID the model's description carries.
    pub fn guid(&self) -> CString {
        CString::new(guid(&self.info, self.variables)).expect("a GUID has no NUL")
    }

    /// A fresh co-simulation instance called `name`, without a logger.
    pub fn instantiate(&self, name: &str) -> Component {
        let name = CString::new(name).expect("instance name without NUL");
        let f = CallbackFunctions::none();
        // SAFETY: valid strings and callbacks for the duration of the call.
        let c = unsafe {
            (self.instantiate)(
                name.as_ptr(),
                1,
                self.guid().as_ptr(),
                std::ptr::null(),
                &f,
                0,
                0,
            )
        };
        assert!(
            !c.is_null(),
            "fmi2Instantiate refused {}",
            self.info.model_name
        );
        c
    }

    /// fmi2SetupExperiment at t = 0 (no stop time), then enter and exit
    /// initialization mode: the first status that is not fmi2OK, else fmi2OK.
    pub fn initialize(&self, c: Component) -> Status {
        // SAFETY: `c` is an instance of this library.
        unsafe {
            [
                (self.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
                (self.enter_initialization_mode)(c),
                (self.exit_initialization_mode)(c),
            ]
        }
        .into_iter()
        .find(|&s| s != Status::Ok)
        .unwrap_or(Status::Ok)
    }

    pub fn set_real(&self, c: Component, name: &str, x: f64) -> Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.set_real)(c, &self.vr(name), 1, &x) }
    }

    pub fn set_integer(&self, c: Component, name: &str, k: i32) -> Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.set_integer)(c, &self.vr(name), 1, &k) }
    }

    pub fn set_boolean(&self, c: Component, name: &str, b: bool) -> Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.set_boolean)(c, &self.vr(name), 1, &(b as Boolean)) }
    }

    /// The Real called `name`; panics unless fmi2GetReal returns fmi2OK.
    pub fn get_real(&self, c: Component, name: &str) -> f64 {
        let mut x = f64::NAN;
        // SAFETY: one value reference, one slot.
        let status = unsafe { (self.get_real)(c, &self.vr(name), 1, &mut x) };
        assert_eq!(status, Status::Ok, "get {name}");
        x
    }
}
