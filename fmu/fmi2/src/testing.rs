//! Checks every model crate runs in its tests: through the safe instance API,
//! and through its own C entry points ([`CAbi`]); one implementation instead
//! of a copy per FMU.

use crate::description::guid;
use crate::instance::Instance;
use crate::logger::Logger;
use crate::model::Model;
use crate::types::{
    Boolean, Byte, CallbackFunctions, Component, FmuStatePtr, Integer, Real, Status,
    ValueReference, LAST_SUCCESSFUL_TIME,
};
use crate::variables::{vr_by_name, Causality, Kind, Start, Value, Variable, Vr};
use crate::ModelInfo;
use std::ffi::{c_char, c_int, CString};

/// A fresh instance without a logger, `settings` (parameters or input start
/// values; Integers and Booleans given as numbers) applied, initialized at t = 0.
pub fn initialized<M: Model>(settings: &[(&str, f64)]) -> Result<Instance<M>, String> {
    let mut inst = in_initialization::<M>(settings)?;
    inst.exit_initialization_mode().map_err(|f| f.message)?;
    Ok(inst)
}

/// The same instance as [`initialized`], still in Initialization Mode (where calculated
/// parameters can be read and initialization errors are still to come).
pub fn in_initialization<M: Model>(settings: &[(&str, f64)]) -> Result<Instance<M>, String> {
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
    Ok(inst)
}

/// The Real called `name`; panics unless the instance returns it (a test helper).
pub fn get_real<M: Model>(inst: &mut Instance<M>, name: &str) -> f64 {
    let (vr, _) = resolve::<M>(name).unwrap_or_else(|e| panic!("{e}"));
    let mut x = f64::NAN;
    inst.get("get", Kind::Real, &[vr], &mut |_, v| {
        if let Value::Real(v) = v {
            x = *v
        }
    })
    .unwrap_or_else(|f| panic!("get {name}: {}", f.message));
    x
}

/// Assert that `result` is a fault of `status` whose message contains `what` (a test helper).
pub fn assert_fault<T: std::fmt::Debug>(
    result: crate::instance::Result<T>,
    status: Status,
    what: &str,
) {
    let fault = result.expect_err(what);
    assert_eq!(fault.status, status, "{}", fault.message);
    assert!(fault.message.contains(what), "{}", fault.message);
}

/// Set the variable called `name` to `x` (Integers and Booleans as numbers); panics unless the
/// instance takes it (a test helper).
pub fn set_value<M: Model>(inst: &mut Instance<M>, name: &str, x: f64) {
    set_by_name(inst, &[(name, x)]).unwrap_or_else(|e| panic!("set {name}: {e}"));
}

/// A model crate's description checks, for its `tests/it/description.rs`: the table passes
/// [`lint`](crate::description::lint), and the checked-in
/// `modelDescription/<modelIdentifier>.xml` (beside the crate's `fmu/<crate>` folder,
/// `manifest_dir` its `CARGO_MANIFEST_DIR`) is the text the table generates (`AUV_BLESS=1`
/// regenerates it). The error lists every problem found.
pub fn description_is_checked_in_and_clean<M: Model>(manifest_dir: &str) -> Result<(), String> {
    let path = std::path::Path::new(manifest_dir)
        .join("../../modelDescription")
        .join(format!("{}.xml", M::INFO.model_identifier));
    let mut problems = crate::description::lint(M::VARIABLES);
    problems.extend(crate::description::check_checked_in(&path, &M::INFO, M::VARIABLES).err());
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("\n"))
    }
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

/// Set variables by name (Integers and Booleans given as numbers); the first refusal's message.
pub fn set_by_name<M: Model>(inst: &mut Instance<M>, values: &[(&str, f64)]) -> Result<(), String> {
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
    real_bits(inst, |_| true)
}

/// The bits of every Real variable `pick` selects, in table order.
fn real_bits<M: Model>(
    inst: &mut Instance<M>,
    pick: fn(&Variable) -> bool,
) -> Result<Vec<u64>, String> {
    let vrs: Vec<Vr> = (0..M::VARIABLES.len() as Vr)
        .filter(|&i| {
            let v = &M::VARIABLES[i as usize];
            v.kind == Kind::Real && pick(v)
        })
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
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut FmuStatePtr) -> Status,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut FmuStatePtr) -> Status,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(Component, FmuStatePtr, *mut usize) -> Status,
    pub serialize_fmu_state:
        unsafe extern "C" fn(Component, FmuStatePtr, *mut Byte, usize) -> Status,
    pub do_step: unsafe extern "C" fn(Component, Real, Real, Boolean) -> Status,
    pub get_real_status: unsafe extern "C" fn(Component, c_int, *mut Real) -> Status,
    pub free_instance: unsafe extern "C" fn(Component),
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

    /// A fresh instance called `name`, `settings` set ([`CAbi::set_ok`]), [`CAbi::initialize`]d;
    /// panics unless every call returns fmi2OK.
    pub fn initialized(&self, name: &str, settings: &[(&str, f64)]) -> Component {
        let c = self.instantiate(name);
        for &(name, x) in settings {
            self.set_ok(c, name, x);
        }
        assert_eq!(self.initialize(c), Status::Ok, "initialize {name}");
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

    /// Set `name` to `x` with the function of its type (fmi2SetReal, fmi2SetInteger,
    /// fmi2SetBoolean; Integers and Booleans given as numbers); panics unless it returns fmi2OK.
    pub fn set_ok(&self, c: Component, name: &str, x: f64) {
        let status = match value_of(self.variables[self.vr(name) as usize].kind, x) {
            Value::Integer(k) => self.set_integer(c, name, k),
            Value::Boolean(b) => self.set_boolean(c, name, b),
            _ => self.set_real(c, name, x),
        };
        assert_eq!(status, Status::Ok, "set {name}");
    }

    /// The serialized FMU state of `c` (fmi2GetFMUstate, fmi2SerializedFMUstateSize,
    /// fmi2SerializeFMUstate, fmi2FreeFMUstate); panics unless each returns fmi2OK.
    pub fn serialize(&self, c: Component) -> Vec<Byte> {
        let mut s: FmuStatePtr = std::ptr::null_mut();
        let mut size = 0;
        // SAFETY: `s` is the state this instance just returned; `bytes` has `size` slots.
        unsafe {
            assert_eq!((self.get_fmu_state)(c, &mut s), Status::Ok);
            assert_eq!(
                (self.serialized_fmu_state_size)(c, s, &mut size),
                Status::Ok
            );
            let mut bytes = vec![0; size];
            assert_eq!(
                (self.serialize_fmu_state)(c, s, bytes.as_mut_ptr(), size),
                Status::Ok
            );
            assert_eq!((self.free_fmu_state)(c, &mut s), Status::Ok);
            bytes
        }
    }

    /// The Real called `name`; panics unless fmi2GetReal returns fmi2OK.
    pub fn get_real(&self, c: Component, name: &str) -> f64 {
        let mut x = f64::NAN;
        // SAFETY: one value reference, one slot.
        let status = unsafe { (self.get_real)(c, &self.vr(name), 1, &mut x) };
        assert_eq!(status, Status::Ok, "get {name}");
        x
    }

    /// fmi2DoStep from `t` over `h`, as a master that never rolls back calls it
    /// (noSetFMUStatePriorToCurrentPoint = fmi2True).
    pub fn do_step(&self, c: Component, t: f64, h: f64) -> Status {
        // SAFETY: plain values.
        unsafe { (self.do_step)(c, t, h, 1) }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime); panics unless it returns fmi2OK.
    pub fn last_successful_time(&self, c: Component) -> f64 {
        let mut t = f64::NAN;
        // SAFETY: one slot.
        let status = unsafe { (self.get_real_status)(c, LAST_SUCCESSFUL_TIME, &mut t) };
        assert_eq!(
            status,
            Status::Ok,
            "fmi2GetRealStatus(fmi2LastSuccessfulTime)"
        );
        t
    }

    /// fmi2FreeInstance: `c` is gone afterwards.
    pub fn free_instance(&self, c: Component) {
        // SAFETY: the caller does not use `c` again.
        unsafe { (self.free_instance)(c) }
    }

    /// A step from `t` over `h` that must be refused before it runs (unbounded
    /// work): fmi2Discard, the last successful time still `t`, and every Real in `watched`
    /// as it was. Panics otherwise.
    pub fn assert_refused_up_front(&self, c: Component, t: f64, h: f64, watched: &[&str]) {
        let read = || -> Vec<f64> { watched.iter().map(|name| self.get_real(c, name)).collect() };
        let before = read();
        assert_eq!(self.do_step(c, t, h), Status::Discard, "h = {h}");
        assert_eq!(self.last_successful_time(c), t, "h = {h}");
        assert_eq!(read(), before, "h = {h}: {watched:?}");
    }

    /// A fresh instance called `name` answers fmi2Error to fmi2SetReal of `variable = x` and,
    /// the refused set having changed nothing, still initializes; then it is freed. Panics
    /// otherwise.
    pub fn assert_set_refused(&self, name: &str, variable: &str, x: f64) {
        let c = self.instantiate(name);
        assert_eq!(
            self.set_real(c, variable, x),
            Status::Error,
            "{variable} = {x}"
        );
        assert_eq!(
            self.initialize(c),
            Status::Ok,
            "{variable} = {x}: a refused set changes nothing"
        );
        self.free_instance(c);
    }
}

/// `pattern` repeated to `n` step sizes: a variable step sequence for [`takes_any_step_size`].
pub fn cycled(pattern: &[f64], n: usize) -> Vec<f64> {
    pattern.iter().cycle().take(n).copied().collect()
}

/// The step sequences [`takes_any_step_size`] checks a controller sampled every 0.2 s with
/// (LqgAutopilot's and HeadingAutopilot's default sample_time): 300 steps of 0.03 s, then 140
/// of a mixed cycle below, at and across Ts.
pub fn steps_around_0_2_s() -> [Vec<f64>; 2] {
    [
        vec![0.03; 300],
        cycled(&[0.03, 0.17, 0.2, 0.45, 0.01, 0.07, 1.0], 140),
    ]
}

/// SplitMix64 in [0, 1): reproducible random points for the checks below.
fn uniform(state: &mut u64) -> f64 {
    auv_numerics::random::unit(auv_numerics::random::splitmix64(state))
}

/// For an FMU that provides directional derivatives: the sparsity its
/// `ModelStructure/Outputs` declares is true. At `points` random points
/// (every Real input drawn within its range, or within `spread·(1 + |start|)`
/// of its start value, then a step of `h` to move the states), the
/// derivative of each output with respect to every known (input or state)
/// its `dependencies` leave out must be exactly zero. A state output is its
/// own state: that known is implied. Returns the number of zeros checked.
pub fn declared_zeros_are_computed_zeros<M: Model>(
    settings: &[(&str, f64)],
    spread: f64,
    h: f64,
    points: usize,
) -> Result<usize, String> {
    let table = M::VARIABLES;
    let by_index = |vr: usize| table[vr].name;
    let inputs: Vec<Vr> = (0..table.len() as Vr)
        .filter(|&i| {
            let v = &table[i as usize];
            v.causality == Causality::Input && v.kind == Kind::Real
        })
        .collect();
    let states: Vec<Vr> = table
        .iter()
        .filter_map(|v| v.derivative_of)
        .filter_map(|s| vr_by_name(table, s))
        .collect();
    let knowns: Vec<Vr> = inputs.iter().chain(&states).copied().collect();
    let mut inst = initialized::<M>(settings)?;
    let mut rng = 0x5eed_u64;
    let mut checked = 0;
    for point in 0..points {
        for &vr in &inputs {
            let v = &table[vr as usize];
            let start = match v.start {
                Start::Real(x) => x,
                _ => 0.0,
            };
            let half = spread * (1.0 + start.abs());
            let lo = v.min.unwrap_or(f64::NEG_INFINITY).max(start - half);
            let hi = v.max.unwrap_or(f64::INFINITY).min(start + half);
            let x = lo + (hi - lo) * uniform(&mut rng);
            inst.set("set", Kind::Real, &[vr], &[Value::Real(x)])
                .map_err(|f| f.message)?;
        }
        inst.do_step(point as f64 * h, h).map_err(|f| f.message)?;
        for (o, v) in table.iter().enumerate() {
            let Some(deps) = v.dependencies else { continue };
            for &k in &knowns {
                let name = by_index(k as usize);
                if deps.contains(&name) || name == v.name {
                    continue;
                }
                let mut d = [f64::NAN];
                inst.directional_derivative(&[o as Vr], &[k], &[1.0], &mut d)
                    .map_err(|f| f.message)?;
                if d[0] != 0.0 {
                    return Err(format!(
                        "d {} / d {name} = {} at t = {}, but {} declares dependencies {deps:?}",
                        v.name,
                        d[0],
                        (point + 1) as f64 * h,
                        v.name
                    ));
                }
                checked += 1;
            }
        }
    }
    Ok(checked)
}

/// Every Real output's bits (what a master can read after a step).
fn outputs<M: Model>(inst: &mut Instance<M>) -> Result<Vec<u64>, String> {
    real_bits(inst, |v| v.causality == Causality::Output)
}

/// A sampled controller (`fmi2::sampling`) takes any sequence of step sizes.
/// Run A steps `steps` from t = 0 with the Real input `input` set to `f(t)` at
/// every communication point t. Run B steps `ts`, its input at step k set to
/// what A held at the sample instant `t_k = k·ts` (the value set at the last
/// communication point at or before `t_k`, within round-off). At every
/// communication point τ of A, A's outputs must equal, bit for bit, B's after
/// its step K − 2 (K the number of sample instants at or before τ: the
/// command of the sample before the last instant), or the initial outputs
/// while K < 2. Returns the number of communication points compared.
pub fn takes_any_step_size<M: Model>(
    settings: &[(&str, f64)],
    ts: f64,
    input: &str,
    f: fn(f64) -> f64,
    steps: &[f64],
) -> Result<usize, String> {
    let vr = vr_by_name(M::VARIABLES, input).ok_or_else(|| format!("no variable {input:?}"))?;
    let set = |inst: &mut Instance<M>, x: f64| {
        inst.set("set", Kind::Real, &[vr], &[Value::Real(x)])
            .map_err(|f| f.message)
    };
    let tol = |t: f64| 1e-9 * ts.max(t.abs());
    // Run A, with the communication points as the instance counts them.
    let mut a = initialized::<M>(settings)?;
    let mut points = vec![0.0];
    let mut seen = Vec::new();
    for &h in steps {
        let t = *points.last().expect("starts at 0");
        set(&mut a, f(t))?;
        a.do_step(t, h)
            .map_err(|e| format!("A at t = {t}, h = {h}: {}", e.message))?;
        points.push(a.last_successful_time());
        seen.push(outputs(&mut a)?);
    }
    let end = *points.last().expect("starts at 0");
    let instants = |t: f64| ((t + tol(t)) / ts).floor() as usize + 1;
    // Run B over every instant A reached.
    let mut b = initialized::<M>(settings)?;
    let mut expected = vec![outputs(&mut b)?];
    for k in 0..instants(end) {
        let tk = k as f64 * ts;
        let held = points
            .iter()
            .rev()
            .find(|&&t| t <= tk + tol(tk))
            .expect("t = 0 is a point");
        set(&mut b, f(*held))?;
        b.do_step(tk, ts)
            .map_err(|e| format!("B at t = {tk}: {}", e.message))?;
        expected.push(outputs(&mut b)?);
    }
    for (n, got) in seen.iter().enumerate() {
        let tau = points[n + 1];
        let want = &expected[instants(tau).saturating_sub(1)];
        if got != want {
            return Err(format!(
                "outputs at t = {tau} (after a step of {}) differ from the reference sampled at k·{ts}",
                steps[n]
            ));
        }
    }
    Ok(seen.len())
}
