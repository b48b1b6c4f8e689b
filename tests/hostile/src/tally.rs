//! Counting what the cases found, and the text a child sends back.
//!
//! A child reports one finding per line: `fatal <what>`, `non-finite <what>`
//! or `wrong <what>`; no line means the case passed. The parent adds the
//! child's own outcome (crash, hang).

use crate::child::Outcome;
use std::fmt;

/// Findings of one case, as the child writes them.
#[derive(Default)]
pub struct Findings {
    lines: Vec<String>,
}

impl Findings {
    /// A call returned fmi2Fatal.
    pub fn fatal(&mut self, what: impl fmt::Display) {
        self.lines.push(format!("fatal {what}"));
    }
    /// A non-finite output came with fmi2OK.
    pub fn non_finite(&mut self, what: impl fmt::Display) {
        self.lines.push(format!("non-finite {what}"));
    }
    /// A status or state other than the standard requires.
    pub fn wrong(&mut self, what: impl fmt::Display) {
        self.lines.push(format!("wrong {what}"));
    }
    /// What led to the findings (not counted).
    pub fn context(&mut self, what: impl fmt::Display) {
        self.lines.push(format!("context {what}"));
    }
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }
    pub fn into_text(self) -> String {
        self.lines.join("\n")
    }
}

/// Totals over many cases.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Tally {
    pub cases: usize,
    pub crashes: usize,
    pub hangs: usize,
    pub fatal: usize,
    pub non_finite_ok: usize,
    pub wrong_status: usize,
    /// One line per finding, with the case that found it.
    pub details: Vec<String>,
}

impl Tally {
    /// Count the outcome of the case called `case`.
    pub fn add(&mut self, case: &str, outcome: Outcome) {
        self.cases += 1;
        match outcome {
            Outcome::Hung => {
                self.hangs += 1;
                self.details
                    .push(format!("{case}: hang (killed at the timeout)"));
            }
            Outcome::Crashed(how) => {
                self.crashes += 1;
                self.details.push(format!("{case}: crash ({how})"));
            }
            Outcome::Done(text) => {
                for line in text.lines().filter(|l| !l.is_empty()) {
                    let (kind, what) = line.split_once(' ').unwrap_or((line, ""));
                    match kind {
                        "fatal" => self.fatal += 1,
                        "non-finite" => self.non_finite_ok += 1,
                        "wrong" => self.wrong_status += 1,
                        "context" => {}
                        _ => self.crashes += 1,
                    }
                    self.details.push(format!("{case}: {kind}: {what}"));
                }
            }
        }
    }

    pub fn merge(&mut self, other: Tally) {
        self.cases += other.cases;
        self.crashes += other.crashes;
        self.hangs += other.hangs;
        self.fatal += other.fatal;
        self.non_finite_ok += other.non_finite_ok;
        self.wrong_status += other.wrong_status;
        self.details.extend(other.details);
    }

    pub fn clean(&self) -> bool {
        self.crashes + self.hangs + self.fatal + self.non_finite_ok + self.wrong_status == 0
    }
}

impl fmt::Display for Tally {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(
            f,
            "{} cases, {} crashes, {} hangs, {} fmi2Fatal, {} non-finite outputs with fmi2OK, {} wrong statuses",
            self.cases, self.crashes, self.hangs, self.fatal, self.non_finite_ok, self.wrong_status
        )
    }
}
