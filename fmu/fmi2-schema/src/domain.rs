//! The values a quantity may take ([`Domain`], with its [`Rule`]) and the one wording of a
//! refused value ([`refusal`]).
//!
//! The export layer checks every variable of an FMU against its domain, and the design library
//! (`auv-design`) checks a design's inputs against the same constants, so a value is refused by
//! the same limit in the same words wherever it is checked. Both depend on this crate, so the
//! design library needs no FMU layer.

/// A condition on a variable's value beyond its inclusive `min`/`max`, for
/// what FMI cannot say in the XML (strict bounds, excluded values, sets).
/// The layer checks it, so a model reads parameters it may trust.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rule {
    Any,
    /// Strictly above `min` (the XML carries `min`).
    AboveMin,
    /// Strictly inside `(min, max)` (the XML carries both).
    Inside,
    /// Not zero.
    NonZero,
    /// An Integer from this set (the XML carries its smallest and largest).
    OneOf(&'static [i32]),
    /// 0, or at least this (the XML carries `min = 0`): a period where 0 means "none" and a
    /// tiny one would take unbounded work.
    ZeroOrAtLeast(f64),
}

/// The values a quantity may take besides being a finite number: inclusive `min`/`max` (what
/// the XML carries) and a [`Rule`] for what it cannot say. A variable table entry has one
/// (`fmi2::Variable::domain`); code that checks the same quantity elsewhere (the design
/// library's `validate`, which `auv-cosim design` runs) uses the same constant, so a value is
/// refused by the same limit in the same words wherever it is checked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Domain {
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub rule: Rule,
}

impl Domain {
    /// Any finite number.
    pub const FINITE: Domain = Domain {
        min: None,
        max: None,
        rule: Rule::Any,
    };

    /// At least `min`.
    pub const fn at_least(min: f64) -> Domain {
        Domain {
            min: Some(min),
            ..Domain::FINITE
        }
    }

    /// Strictly positive (XML `min="0"`).
    pub const fn positive() -> Domain {
        Domain {
            min: Some(0.0),
            max: None,
            rule: Rule::AboveMin,
        }
    }

    /// Strictly inside `(min, max)` (XML `min`, `max`): e.g. a discrete pole `(-1, 1)`.
    pub const fn inside(min: f64, max: f64) -> Domain {
        Domain {
            min: Some(min),
            max: Some(max),
            rule: Rule::Inside,
        }
    }

    /// 0, or at least `k` (XML `min="0"`).
    pub const fn zero_or_at_least(k: f64) -> Domain {
        Domain {
            min: Some(0.0),
            max: None,
            rule: Rule::ZeroOrAtLeast(k),
        }
    }

    /// Any finite value but zero (e.g. a gain the model divides by).
    pub const fn nonzero() -> Domain {
        Domain {
            rule: Rule::NonZero,
            ..Domain::FINITE
        }
    }

    /// The closed interval `[lo, hi]` holding exactly the numbers [`Domain::admits`] accepts,
    /// when the rule makes one (none for `NonZero`, `OneOf` and `ZeroOrAtLeast`): a layer that checks every
    /// value an importer sets between steps keeps it per variable and makes two comparisons
    /// (a NaN or an infinity fails them). A strict bound becomes the next number inside it.
    pub fn window(&self) -> Option<[f64; 2]> {
        let lo = |strict: bool| {
            self.min.map_or(f64::MIN, |m| {
                if strict { m.next_up() } else { m }.max(f64::MIN)
            })
        };
        let hi = |strict: bool| {
            self.max.map_or(f64::MAX, |m| {
                if strict { m.next_down() } else { m }.min(f64::MAX)
            })
        };
        match self.rule {
            Rule::Any => Some([lo(false), hi(false)]),
            Rule::AboveMin => Some([lo(true), hi(false)]),
            Rule::Inside => Some([lo(true), hi(true)]),
            Rule::NonZero | Rule::OneOf(_) | Rule::ZeroOrAtLeast(_) => None,
        }
    }

    /// Whether `x` is in the domain: [`Domain::violation`] is `None` exactly then (the test
    /// every set of a Real makes, without building the message).
    #[inline]
    pub fn admits(&self, x: f64) -> bool {
        let (lo, hi) = (
            self.min.unwrap_or(f64::NEG_INFINITY),
            self.max.unwrap_or(f64::INFINITY),
        );
        x.is_finite()
            && lo <= x
            && x <= hi
            && match self.rule {
                Rule::Any => true,
                Rule::AboveMin => x > lo,
                Rule::Inside => x > lo && x < hi,
                Rule::NonZero => x != 0.0,
                Rule::OneOf(set) => set.iter().any(|&k| k as f64 == x),
                Rule::ZeroOrAtLeast(k) => x == 0.0 || x >= k,
            }
    }

    /// Why `x` is not in the domain ("is not a finite number", "must be > 0", "is outside
    /// [0, inf]", ...), or `None`.
    pub fn violation(&self, x: f64) -> Option<String> {
        if self.admits(x) {
            return None;
        }
        if !x.is_finite() {
            return Some("is not a finite number".to_string());
        }
        let (lo, hi) = (
            self.min.unwrap_or(f64::NEG_INFINITY),
            self.max.unwrap_or(f64::INFINITY),
        );
        let broken = match self.rule {
            Rule::AboveMin => (x <= lo).then(|| format!("must be > {lo}")),
            Rule::Inside => (x <= lo || x >= hi).then(|| format!("must be inside ({lo}, {hi})")),
            Rule::NonZero => (x == 0.0).then(|| "must not be 0".to_string()),
            Rule::OneOf(set) => (!set.iter().any(|&k| k as f64 == x)).then(|| {
                let list: Vec<String> = set.iter().map(i32::to_string).collect();
                format!("must be one of {}", list.join(", "))
            }),
            Rule::ZeroOrAtLeast(k) => {
                (x != 0.0 && x < k).then(|| format!("must be 0 or at least {k}"))
            }
            Rule::Any => None,
        };
        broken.or_else(|| (x < lo || x > hi).then(|| format!("is outside [{lo}, {hi}]")))
    }

    /// `x`, or the layer's message for a parameter `name` set to it
    /// (`parameter R = 0 must be > 0`).
    pub fn check_parameter(&self, name: &str, x: f64) -> Result<f64, String> {
        match self.violation(x) {
            None => Ok(x),
            Some(why) => Err(refusal("parameter ", name, x, &why)),
        }
    }
}

/// The one wording of a refused value: `parameter R = 0 must be > 0` (`what` = "parameter ",
/// `why` = "must be > 0").
pub fn refusal(what: &str, name: &str, x: f64, why: &str) -> String {
    format!("{what}{name} = {x} {why}")
}

/// The smallest sample time accepted at initialization \[s\]: 1 µs, far below
/// anything an AUV controller or model samples at.
pub const MIN_SAMPLE_TIME: f64 = 1e-6;

/// The domain of every sample time: at least [`MIN_SAMPLE_TIME`] (the
/// sampled FMUs' `sample_time` parameters and their designs' inputs).
pub const SAMPLE_TIME: Domain = Domain::at_least(MIN_SAMPLE_TIME);
