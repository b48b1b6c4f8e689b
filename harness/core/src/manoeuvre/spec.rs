//! `[[manoeuvre]]`: a standard manoeuvre of the run, whose figures [`super::figures`] reads
//! from the recorded signals the table names.
//!
//! ```toml
//! [[manoeuvre]]
//! kind = "turning_circle"        # or "zigzag"
//! name = "turn"                  # optional (default: the kind): printed, and in Python's metrics
//! x = "plant.x"                  # turning circle: north and east position [m],
//! y = "plant.y"
//! heading = "plant.psi"          # heading [rad],
//! command = "plant.delta_r_cmd"  # and the rudder: its command (or its position)
//!
//! [[manoeuvre]]
//! kind = "zigzag"
//! angle = "plant.psi"            # heading, or pitch for a vertical zigzag [rad]
//! command = "plant.delta_r_cmd"  # rudder, or stern plane
//! check_angle = 0.349            # rad, > 0; or a recorded signal ("zz.check_angle"), read at
//!                                # the execute
//! ```
//!
//! The signals are probes or `instance.variable`s; variables are recorded whether or not the
//! instance's `record` list names them. Errors are at `file:line:col` and name the table.

use super::figures::Kind;
use crate::scenario::{Scenario, ScenarioError, Value, VarRef};
use serde::Deserialize;
use serde_spanned::Spanned;
use std::ops::Range;

/// One `[[manoeuvre]]` table as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawManoeuvre {
    pub kind: Spanned<String>,
    pub name: Option<Spanned<String>>,
    pub x: Option<Spanned<String>>,
    pub y: Option<Spanned<String>>,
    pub heading: Option<Spanned<String>>,
    pub angle: Option<Spanned<String>>,
    pub command: Option<Spanned<String>>,
    pub check_angle: Option<Spanned<Value>>,
}

/// The zigzag's check angle: a number, or a recorded signal's value at the execute.
#[derive(Debug, Clone, PartialEq)]
pub enum CheckAngle {
    Value(f64),
    Signal(String),
}

/// A checked `[[manoeuvre]]` table.
#[derive(Debug, Clone, PartialEq)]
pub struct ManoeuvreSpec {
    pub name: String,
    pub kind: Kind,
    /// Where `kind = ...` is written.
    pub span: Range<usize>,
    /// The signals the figures read, in the kind's order ([`ManoeuvreSpec::roles`]), each with
    /// where it is written.
    pub signals: Vec<(String, Range<usize>)>,
    pub check_angle: Option<CheckAngle>,
}

impl ManoeuvreSpec {
    /// The keys naming the signals of each kind, in the order of [`ManoeuvreSpec::signals`].
    pub fn roles(kind: Kind) -> &'static [&'static str] {
        match kind {
            Kind::TurningCircle => &["x", "y", "heading", "command"],
            Kind::Zigzag => &["angle", "command"],
        }
    }

    /// Every signal the figures need: the kind's, then a check angle that is a signal.
    pub fn needed(&self) -> Vec<&str> {
        let mut out: Vec<&str> = self.signals.iter().map(|(s, _)| s.as_str()).collect();
        if let Some(CheckAngle::Signal(s)) = &self.check_angle {
            out.push(s);
        }
        out
    }
}

/// The written keys of a table, by name.
fn keys(raw: &RawManoeuvre) -> [(&'static str, Option<&Spanned<String>>); 5] {
    [
        ("x", raw.x.as_ref()),
        ("y", raw.y.as_ref()),
        ("heading", raw.heading.as_ref()),
        ("angle", raw.angle.as_ref()),
        ("command", raw.command.as_ref()),
    ]
}

/// Check the tables: a known kind, exactly its keys, signals that name a probe or an instance,
/// a zigzag's check angle, unique names.
pub fn checked(sc: &Scenario, raw: &[RawManoeuvre]) -> Result<Vec<ManoeuvreSpec>, ScenarioError> {
    let mut out: Vec<ManoeuvreSpec> = Vec::new();
    for m in raw {
        let span = m.kind.span();
        let kind = Kind::ALL
            .iter()
            .find(|(n, _)| n == m.kind.get_ref())
            .map(|&(_, k)| k)
            .ok_or_else(|| {
                sc.error(
                    span.clone(),
                    format!(
                        "[[manoeuvre]] kind '{}' is not \"turning_circle\" or \"zigzag\"",
                        m.kind.get_ref()
                    ),
                )
            })?;
        let what = kind.name();
        let roles = ManoeuvreSpec::roles(kind);
        let mut signals = Vec::new();
        for (key, value) in keys(m) {
            match (roles.contains(&key), value) {
                (true, Some(v)) => {
                    signal(sc, v, what, key)?;
                    signals.push((key, (v.get_ref().trim().to_string(), v.span())));
                }
                (true, None) => {
                    return Err(sc.error(
                        span,
                        format!(
                        "[[manoeuvre]] {what} needs {key} = \"instance.variable\" (the keys: {})",
                        roles.join(", ")
                    ),
                    ))
                }
                (false, Some(v)) => {
                    return Err(sc.error(
                        v.span(),
                        format!(
                            "[[manoeuvre]] {what} has no key {key} (its keys: {})",
                            roles.join(", ")
                        ),
                    ))
                }
                (false, None) => {}
            }
        }
        signals.sort_by_key(|(key, _)| roles.iter().position(|r| r == key));
        let signals = signals.into_iter().map(|(_, s)| s).collect();
        let check_angle = check_angle(sc, m, kind)?;
        let name = match &m.name {
            Some(n) => n.get_ref().trim().to_string(),
            None => what.to_string(),
        };
        if name.is_empty() || out.iter().any(|o| o.name == name) {
            let at = m.name.as_ref().map_or(span.clone(), |n| n.span());
            return Err(sc.error(
                at,
                format!("[[manoeuvre]] name '{name}' is empty or used twice (give each table its own name)"),
            ));
        }
        out.push(ManoeuvreSpec {
            name,
            kind,
            span,
            signals,
            check_angle,
        });
    }
    Ok(out)
}

/// A signal: a probe, or `instance.variable` of a declared instance.
fn signal(sc: &Scenario, s: &Spanned<String>, what: &str, key: &str) -> Result<(), ScenarioError> {
    let name = s.get_ref().trim();
    if sc.probes.iter().any(|p| p.name.get_ref() == name) {
        return Ok(());
    }
    match VarRef::parse(name) {
        Some(r) if sc.instance(&r.instance).is_some() => Ok(()),
        _ => Err(sc.error(
            s.span(),
            format!("[[manoeuvre]] {what} {key} '{name}' is neither a probe nor instance.variable of an instance"),
        )),
    }
}

fn check_angle(
    sc: &Scenario,
    m: &RawManoeuvre,
    kind: Kind,
) -> Result<Option<CheckAngle>, ScenarioError> {
    match (kind, &m.check_angle) {
        (Kind::TurningCircle, None) => Ok(None),
        (Kind::TurningCircle, Some(v)) => Err(sc.error(
            v.span(),
            "[[manoeuvre]] turning_circle has no key check_angle (a zigzag's)",
        )),
        (Kind::Zigzag, None) => Err(sc.error(
            m.kind.span(),
            "[[manoeuvre]] zigzag needs check_angle: the angle change [rad] at which the command reverses, or a recorded signal holding it",
        )),
        (Kind::Zigzag, Some(v)) => match v.get_ref() {
            Value::Str(s) => {
                signal(sc, &Spanned::new(v.span(), s.clone()), "zigzag", "check_angle")?;
                Ok(Some(CheckAngle::Signal(s.trim().to_string())))
            }
            other => match other.as_f64() {
                Some(x) if x > 0.0 && x.is_finite() && !matches!(other, Value::Bool(_)) => {
                    Ok(Some(CheckAngle::Value(x)))
                }
                _ => Err(sc.error(
                    v.span(),
                    format!("[[manoeuvre]] zigzag check_angle {other:?} is not a positive angle [rad] or a signal name"),
                )),
            },
        },
    }
}
