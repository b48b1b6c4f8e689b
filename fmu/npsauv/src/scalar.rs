//! The scalar the equations are written over.
//!
//! The right-hand side is generic so that the same source gives both the
//! `f64` values the integrator needs and exact first derivatives through
//! forward-mode dual numbers ([`Dual`]): an FMI directional derivative
//! `J·v` is one evaluation with the seed `v` in the dual parts.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// What the equations need of a number. Constants (`f64`) go on the right of
/// an operator, so the equations read `v * v * c.xvv`.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant (zero derivative).
    fn cst(x: f64) -> Self;
    /// The value part.
    fn value(self) -> f64;
    fn sqrt(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn abs(self) -> Self;
    /// Exactly zero, derivative included: whatever it multiplies vanishes, so the
    /// equations may skip computing that factor.
    fn is_zero(self) -> bool;
    /// Clamp to `[-limit, limit]`; outside the band the derivative is zero.
    fn saturate(self, limit: f64) -> Self {
        let v = self.value();
        if v > limit {
            Self::cst(limit)
        } else if v < -limit {
            Self::cst(-limit)
        } else {
            self
        }
    }
}

impl Real for f64 {
    fn cst(x: f64) -> Self {
        x
    }
    fn value(self) -> f64 {
        self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn abs(self) -> Self {
        f64::abs(self)
    }
    fn is_zero(self) -> bool {
        self == 0.0
    }
}

/// MATLAB's `sign`: zero maps to zero (Rust's `signum` gives ±1 for ±0).
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// A forward-mode dual number `v + d·ε`, ε² = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dual {
    pub v: f64,
    pub d: f64,
}

impl Dual {
    pub fn new(v: f64, d: f64) -> Self {
        Dual { v, d }
    }
}

impl Add for Dual {
    type Output = Dual;
    fn add(self, o: Dual) -> Dual {
        Dual::new(self.v + o.v, self.d + o.d)
    }
}
impl Sub for Dual {
    type Output = Dual;
    fn sub(self, o: Dual) -> Dual {
        Dual::new(self.v - o.v, self.d - o.d)
    }
}
impl Mul for Dual {
    type Output = Dual;
    fn mul(self, o: Dual) -> Dual {
        Dual::new(self.v * o.v, self.d * o.v + self.v * o.d)
    }
}
impl Div for Dual {
    type Output = Dual;
    fn div(self, o: Dual) -> Dual {
        let q = self.v / o.v;
        Dual::new(q, (self.d - q * o.d) / o.v)
    }
}
impl Neg for Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        Dual::new(-self.v, -self.d)
    }
}
impl Add<f64> for Dual {
    type Output = Dual;
    fn add(self, o: f64) -> Dual {
        Dual::new(self.v + o, self.d)
    }
}
impl Sub<f64> for Dual {
    type Output = Dual;
    fn sub(self, o: f64) -> Dual {
        Dual::new(self.v - o, self.d)
    }
}
impl Mul<f64> for Dual {
    type Output = Dual;
    fn mul(self, o: f64) -> Dual {
        Dual::new(self.v * o, self.d * o)
    }
}
impl Div<f64> for Dual {
    type Output = Dual;
    fn div(self, o: f64) -> Dual {
        Dual::new(self.v / o, self.d / o)
    }
}

impl Real for Dual {
    fn cst(x: f64) -> Self {
        Dual::new(x, 0.0)
    }
    fn value(self) -> f64 {
        self.v
    }
    fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        // At zero with a zero tangent (e.g. the crossflow speed √(v² + w²) in
        // straight flight) the chain rule's 0·∞ is 0: the tangent stays 0.
        let d = if self.d == 0.0 {
            0.0
        } else {
            self.d / (2.0 * s)
        };
        Dual::new(s, d)
    }
    fn sin(self) -> Self {
        Dual::new(self.v.sin(), self.d * self.v.cos())
    }
    fn cos(self) -> Self {
        Dual::new(self.v.cos(), -self.d * self.v.sin())
    }
    fn abs(self) -> Self {
        Dual::new(self.v.abs(), self.d * sign(self.v))
    }
    fn is_zero(self) -> bool {
        self.v == 0.0 && self.d == 0.0
    }
}
