//! The declarative variable table a model hands to the layer.
//!
//! One `const` slice of [`Variable`] per model is the single source of truth:
//! value references are positions in it, the `modelDescription.xml` is
//! generated from it, and the layer checks every get/set against it. The
//! bounds of a variable (`.min`, `.max`, `.range`, `.positive`, `.inside`,
//! `.nonzero`, `.one_of`) are checked by the layer on every set and before
//! initialization, so a model's own code checks only what relates several
//! parameters.

/// `valueReference`: the position of the variable in the model's table.
pub type Vr = u32;

/// The variable attributes, from the shared FMI 2.0 vocabulary; `Kind` is the layer's name
/// for the value type (which get/set family moves the variable).
pub use fmi2_schema::{Causality, Initial, ValueType as Kind, Variability};

/// A variable's domain and the wording of a refused value, from the shared vocabulary (the
/// design library checks the same quantities with them).
pub use fmi2_schema::{refusal, Domain, Rule};

/// A start value, typed like its variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// The named values of an Integer variable that is a choice among a few (a formulation
/// switch, a maneuver): FMI 3.0 declares the variable an `Enumeration` of the type `name`
/// with these items (FMI 2.0 keeps it an Integer). The values are those its `one_of` allows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Choices {
    pub name: &'static str,
    pub items: &'static [Choice],
}

/// One item of [`Choices`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Choice {
    pub value: i32,
    pub name: &'static str,
    pub description: &'static str,
}

impl Choice {
    pub const fn new(value: i32, name: &'static str, description: &'static str) -> Self {
        Choice {
            value,
            name,
            description,
        }
    }
}

/// One scalar variable. Build with the `const fn` constructors and modifiers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Start,
    pub unit: Option<&'static str>,
    /// Inclusive bounds: `min`/`max` in the XML, checked by the layer on
    /// every set (inputs are clamped to them, anything else is refused).
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// What else a value must satisfy, checked by the layer on every set and
    /// before initialization (see [`Rule`]).
    pub rule: Rule,
    pub description: &'static str,
    /// For a state derivative: the name of its state.
    pub derivative_of: Option<&'static str>,
    /// For an output: the knowns it depends on directly (`Some(&[])` = none).
    pub dependencies: Option<&'static [&'static str]>,
    /// For an Integer that chooses among named values (an FMI 3.0 `Enumeration`).
    pub choices: Option<&'static Choices>,
}

const fn base(
    name: &'static str,
    kind: Kind,
    causality: Causality,
    variability: Variability,
) -> Variable {
    Variable {
        name,
        kind,
        causality,
        variability,
        initial: None,
        start: Start::None,
        unit: None,
        min: None,
        max: None,
        rule: Rule::Any,
        description: "",
        derivative_of: None,
        dependencies: None,
        choices: None,
    }
}

/// A fixed parameter of `kind` whose initial value is exactly `start` (`initial="exact"`).
const fn fixed(name: &'static str, kind: Kind, start: Start) -> Variable {
    let mut v = base(name, kind, Causality::Parameter, Variability::Fixed);
    v.initial = Some(Initial::Exact);
    v.start = start;
    v
}

impl Variable {
    /// A continuous real input.
    pub const fn input(name: &'static str, start: f64) -> Self {
        let mut v = base(name, Kind::Real, Causality::Input, Variability::Continuous);
        v.start = Start::Real(start);
        v
    }
    /// A discrete integer input (e.g. a selector or a trigger counter).
    pub const fn input_integer(name: &'static str, start: i32) -> Self {
        let mut v = base(name, Kind::Integer, Causality::Input, Variability::Discrete);
        v.start = Start::Integer(start);
        v
    }
    /// A discrete boolean input.
    pub const fn input_boolean(name: &'static str, start: bool) -> Self {
        let mut v = base(name, Kind::Boolean, Causality::Input, Variability::Discrete);
        v.start = Start::Boolean(start);
        v
    }
    /// A fixed real parameter.
    pub const fn parameter(name: &'static str, start: f64) -> Self {
        fixed(name, Kind::Real, Start::Real(start))
    }
    /// A fixed integer parameter.
    pub const fn parameter_integer(name: &'static str, start: i32) -> Self {
        fixed(name, Kind::Integer, Start::Integer(start))
    }
    /// A fixed boolean parameter.
    pub const fn parameter_boolean(name: &'static str, start: bool) -> Self {
        fixed(name, Kind::Boolean, Start::Boolean(start))
    }
    /// A real parameter computed at initialization (e.g. a designed gain).
    pub const fn calculated_parameter(name: &'static str) -> Self {
        let mut v = base(
            name,
            Kind::Real,
            Causality::CalculatedParameter,
            Variability::Fixed,
        );
        v.initial = Some(Initial::Calculated);
        v
    }
    /// A continuous state exposed as an output; no direct feedthrough.
    pub const fn state(name: &'static str) -> Self {
        let mut v = base(name, Kind::Real, Causality::Output, Variability::Continuous);
        v.initial = Some(Initial::Calculated);
        v.dependencies = Some(&[]);
        v
    }
    /// A real output computed by the model; declare its `dependencies`.
    pub const fn output(name: &'static str, dependencies: &'static [&'static str]) -> Self {
        let mut v = base(name, Kind::Real, Causality::Output, Variability::Continuous);
        v.initial = Some(Initial::Calculated);
        v.dependencies = Some(dependencies);
        v
    }
    /// The time derivative of the state `of`, exposed for linearization.
    pub const fn derivative(name: &'static str, of: &'static str) -> Self {
        let mut v = base(name, Kind::Real, Causality::Local, Variability::Continuous);
        v.initial = Some(Initial::Calculated);
        v.derivative_of = Some(of);
        v
    }
    /// Parameters: may also change between steps.
    pub const fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }
    /// Outputs computed only at communication points (sampled controllers).
    pub const fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    /// The bounds and rule of `domain` (one definition shared with other checks of the same
    /// quantity).
    pub const fn domain(mut self, domain: Domain) -> Self {
        self.min = domain.min;
        self.max = domain.max;
        self.rule = domain.rule;
        self
    }
    /// What the table says this variable's values may be.
    pub const fn domain_of(&self) -> Domain {
        Domain {
            min: self.min,
            max: self.max,
            rule: self.rule,
        }
    }
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// Inclusive bounds `[min, max]`.
    pub const fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }
    /// Strictly positive (XML `min="0"`).
    pub const fn positive(mut self) -> Self {
        self.min = Some(0.0);
        self.rule = Rule::AboveMin;
        self
    }
    /// Strictly inside `(min, max)` (XML `min`, `max`): e.g. a discrete pole `(-1, 1)`.
    pub const fn inside(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self.rule = Rule::Inside;
        self
    }
    /// Any finite value but zero (e.g. a gain the model divides by).
    pub const fn nonzero(mut self) -> Self {
        self.rule = Rule::NonZero;
        self
    }
    /// An Integer from `allowed` (XML `min`/`max`: its smallest and largest).
    pub const fn one_of(mut self, allowed: &'static [i32]) -> Self {
        let (mut lo, mut hi, mut i) = (i32::MAX, i32::MIN, 0);
        while i < allowed.len() {
            if allowed[i] < lo {
                lo = allowed[i];
            }
            if allowed[i] > hi {
                hi = allowed[i];
            }
            i += 1;
        }
        self.min = Some(lo as f64);
        self.max = Some(hi as f64);
        self.rule = Rule::OneOf(allowed);
        self
    }
    /// Name the values of an Integer (see [`Choices`]); its `one_of` must allow exactly them.
    pub const fn choices(mut self, choices: &'static Choices) -> Self {
        self.choices = Some(choices);
        self
    }
    pub const fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }

    /// Why `x` is not a value of this variable (`None`: it is one). Reals
    /// must be finite; the message names the variable and the rule.
    #[inline]
    pub fn violation(&self, x: f64) -> Option<String> {
        if self.domain_of().admits(x) {
            None
        } else {
            self.refusal_of(x)
        }
    }

    /// [`Variable::violation`] of a value outside the domain.
    #[cold]
    fn refusal_of(&self, x: f64) -> Option<String> {
        let what = match self.causality {
            Causality::Input => "input ",
            Causality::Parameter => "parameter ",
            _ => "",
        };
        self.domain_of()
            .violation(x)
            .map(|why| refusal(what, self.name, x, &why))
    }

    /// [`Variable::violation`] for a value of any kind (Booleans and
    /// Strings have no rules).
    pub fn value_violation(&self, value: &Value) -> Option<String> {
        match *value {
            Value::Real(x) => self.violation(x),
            Value::Integer(k) => self.violation(k as f64),
            Value::Boolean(_) | Value::String(_) => None,
        }
    }

    /// `x` moved into `[min, max]` (for inputs, whose bounds FMI treats as
    /// information: a value a round-off outside is clamped, not refused).
    #[inline]
    pub fn clamp(&self, x: f64) -> f64 {
        x.clamp(
            self.min.unwrap_or(f64::NEG_INFINITY),
            self.max.unwrap_or(f64::INFINITY),
        )
    }

    /// Whether `fmi2Set*` may write it before and during initialization.
    pub fn settable_at_init(&self) -> bool {
        matches!(self.causality, Causality::Input | Causality::Parameter)
    }

    /// Whether `fmi2Set*` may write it between steps.
    pub fn settable_between_steps(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
    /// Whether a refresh after inputs were set may change what a read of this variable gives:
    /// not for an input or a parameter (a read gives what was set) nor for an output declared to
    /// depend on no input (`dependencies=""`); for any other output, a local or a calculated
    /// parameter it may.
    pub fn may_feed_through(&self) -> bool {
        match self.causality {
            Causality::Input | Causality::Parameter | Causality::Independent => false,
            Causality::Output => !matches!(self.dependencies, Some(&[])),
            Causality::CalculatedParameter | Causality::Local => true,
        }
    }
}

const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The value reference of `name` in `table`, at compile time: a misspelt
/// name is a build error, not a wrong value at run time.
pub const fn vr(table: &[Variable], name: &str) -> Vr {
    let mut i = 0;
    while i < table.len() {
        if str_eq(table[i].name, name) {
            return i as Vr;
        }
        i += 1;
    }
    panic!("no variable of that name in the table");
}

/// The value reference of `name` at run time (`None` if there is none).
pub fn vr_by_name(table: &[Variable], name: &str) -> Option<Vr> {
    table.iter().position(|v| v.name == name).map(|i| i as Vr)
}

/// The tables `parts` one after the other, for a table written in parts (say hand-written rows
/// around a family that a macro writes). They must be `N` variables in all: for a constant's
/// value anything else is a build error.
pub const fn concat<const N: usize>(parts: &[&[Variable]]) -> [Variable; N] {
    let mut out = [base("", Kind::Real, Causality::Local, Variability::Continuous); N];
    let (mut n, mut p) = (0, 0);
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            out[n] = parts[p][i];
            n += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(n == N, "the parts are not N variables in all");
    out
}

/// A variable's current value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// The values of all variables of one instance, indexed by value reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Store {
    values: Vec<Value>,
}

impl Store {
    /// Every variable at its start value (zero / false / empty without one).
    pub fn from_table(table: &[Variable]) -> Self {
        let values = table
            .iter()
            .map(|v| match (v.kind, v.start) {
                (Kind::Real, Start::Real(x)) => Value::Real(x),
                (Kind::Real, _) => Value::Real(0.0),
                (Kind::Integer, Start::Integer(x)) => Value::Integer(x),
                (Kind::Integer, _) => Value::Integer(0),
                (Kind::Boolean, Start::Boolean(x)) => Value::Boolean(x),
                (Kind::Boolean, _) => Value::Boolean(false),
                (Kind::String, Start::String(s)) => Value::String(s.to_string()),
                (Kind::String, _) => Value::String(String::new()),
            })
            .collect();
        Store { values }
    }

    /// The first input or parameter of `table` whose value breaks its
    /// bounds or rule: what the layer checks before initializing the model.
    pub fn check_settable(&self, table: &[Variable]) -> Result<(), String> {
        table
            .iter()
            .zip(&self.values)
            .filter(|(v, _)| v.settable_at_init())
            .find_map(|(v, x)| v.value_violation(x))
            .map_or(Ok(()), Err)
    }

    pub fn values(&self) -> &[Value] {
        &self.values
    }

    pub(crate) fn values_mut(&mut self) -> &mut [Value] {
        &mut self.values
    }

    /// The real at `vr`. The table fixes the kinds, so a mismatch is a bug in
    /// the model (and is caught at the ABI as fmi2Fatal).
    ///
    /// The accessors are `#[inline]` (models call them across the crate
    /// boundary tens of times per step) with the mismatch out of line.
    #[inline]
    pub fn real(&self, vr: Vr) -> f64 {
        match self.values[vr as usize] {
            Value::Real(x) => x,
            ref other => wrong_kind(vr, "a Real", other),
        }
    }
    #[inline]
    pub fn set_real(&mut self, vr: Vr, x: f64) {
        match &mut self.values[vr as usize] {
            Value::Real(slot) => *slot = x,
            other => wrong_kind(vr, "a Real", other),
        }
    }
    /// The Reals at `vrs` into `out`, one for one (the lengths agree).
    pub(crate) fn reals_into(&self, vrs: &[Vr], out: &mut [f64]) {
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = self.real(vr);
        }
    }
    /// Whether every one of `vrs` is a Real, and finite (the fast test of a read; an unknown
    /// reference is simply not one).
    pub(crate) fn finite_reals(&self, vrs: &[Vr]) -> bool {
        vrs.iter().all(
            |&vr| matches!(self.values.get(vr as usize), Some(&Value::Real(x)) if x.is_finite()),
        )
    }
    /// The Reals at `vrs` into `out`, one for one, as long as they are finite: the first that
    /// is not (what is in `out` from there on is stale), or `None` when all were copied.
    pub(crate) fn finite_into(&self, vrs: &[Vr], out: &mut [f64]) -> Option<Vr> {
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            let x = self.real(vr);
            if !x.is_finite() {
                return Some(vr);
            }
            *slot = x;
        }
        None
    }
    /// The first of the Reals at `vrs` that is not finite.
    pub(crate) fn first_non_finite(&self, vrs: &[Vr]) -> Option<Vr> {
        vrs.iter().copied().find(|&vr| !self.real(vr).is_finite())
    }
    #[inline]
    pub fn integer(&self, vr: Vr) -> i32 {
        match self.values[vr as usize] {
            Value::Integer(x) => x,
            ref other => wrong_kind(vr, "an Integer", other),
        }
    }
    #[inline]
    pub fn boolean(&self, vr: Vr) -> bool {
        match self.values[vr as usize] {
            Value::Boolean(x) => x,
            ref other => wrong_kind(vr, "a Boolean", other),
        }
    }
}

/// A model read a value reference as the wrong kind: a bug in the model.
#[cold]
#[inline(never)]
fn wrong_kind(vr: Vr, kind: &str, found: &Value) -> ! {
    panic!("value reference {vr} is not {kind}: {found:?}")
}
