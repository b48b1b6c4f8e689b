//! Angles in radians.

use std::f64::consts::{PI, TAU};

/// `x` wrapped into (−π, π]. An angle already in that interval comes back unchanged, to the
/// bit; any other lands on the same direction (`x − 2πk` rounded once).
pub fn wrap(x: f64) -> f64 {
    if x > -PI && x <= PI {
        return x;
    }
    let y = x.rem_euclid(TAU);
    if y > PI {
        y - TAU
    } else {
        y
    }
}
