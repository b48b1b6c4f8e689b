//! The OceanCurrent interface: the single source of its value references,
//! `modelDescription/OceanCurrent.xml` and its documentation.
//!
//! SI units; directions in rad, NED (the direction the water flows towards, 0 = north), as
//! AuvPlant's `current_speed`, `current_direction` and `current_w` inputs take them.

use crate::profile::MAX_POINTS;
use fmi2::{vr, Experiment, ModelInfo, Variable as V, Vr};

/// The perturbations and the tide are functions of time alone.
const NONE: &[&str] = &[];
/// The current follows the vehicle's depth: a direct feedthrough from `z`.
const DEPTH: &[&str] = &["z"];

/// M2, the principal lunar semi-diurnal tide: 12.4206 h.
const M2_PERIOD: f64 = 44_714.16;

/// What `modelDescription.xml` says besides the variables (this table).
pub const INFO: ModelInfo = ModelInfo::new(
    "OceanCurrent",
    "Ocean current at the vehicle: depth profile (up to 16 points, linear, held beyond its ends) plus a linear shear, first-order Gauss-Markov drift of speed and direction (seeded, exact discretization), tidal term; outputs in AuvPlant's convention",
    Experiment::new(0.0, 600.0, 1.0),
);

/// One column of the profile: the Real parameters `name[1]` to `name[16]` ([`MAX_POINTS`]), 0
/// by default, in `unit`, each described as `before`, the number of its point, `after`.
macro_rules! column {
    ($name:literal, $unit:literal, $before:literal, $after:literal) => {
        column!(@ $name, $unit, $before, $after; 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
    };
    (@ $name:literal, $unit:literal, $before:literal, $after:literal; $($i:literal)+) => {
        [$(V::parameter(concat!($name, "[", $i, "]"), 0.0).unit($unit).describe(concat!($before, $i, $after))),+]
    };
}

#[rustfmt::skip]
const HEAD: &[V] = &[
    // The vehicle's position (connect from AuvPlant's x y z).
    V::input("x", 0.0).unit("m").describe("Vehicle north position; the field is horizontally uniform, so no output depends on it"),
    V::input("y", 0.0).unit("m").describe("Vehicle east position; the field is horizontally uniform, so no output depends on it"),
    V::input("z", 0.0).unit("m").describe("Vehicle depth (positive down): where the profile is read"),
    // The current at the vehicle, for AuvPlant's inputs of the same names.
    V::output("current_speed", DEPTH).unit("m/s").describe("Horizontal current speed, |s| of s = profile(z) + shear (z - depth[1]) + speed_perturbation + tide"),
    V::output("current_direction", DEPTH).unit("rad").describe("Direction the current flows towards: profile(z) + direction_perturbation, plus pi where s < 0"),
    V::output("current_w", NONE).unit("m/s").describe("Vertical current, positive down (vertical_current)"),
    V::output("speed_perturbation", NONE).discrete().unit("m/s").describe("Gauss-Markov part of the speed, at the last communication point"),
    V::output("direction_perturbation", NONE).discrete().unit("rad").describe("Gauss-Markov part of the direction, at the last communication point"),
    V::output("tide", NONE).unit("m/s").describe("Tidal part of the speed: tide_amplitude sin(2 pi (t - t0) / tide_period + tide_phase), t0 the first communication point"),
    // The mean profile.
    V::parameter_integer("points", 1).range(1.0, 16.0).describe("Number of profile points used (1 to 16): depth[1..points], speed[1..points], direction[1..points]"),
];

#[rustfmt::skip]
const DEPTHS: [V; MAX_POINTS] = column!("depth", "m", "Depth of profile point ", " (positive down); the first `points` are sorted, shallowest first");
#[rustfmt::skip]
const SPEEDS: [V; MAX_POINTS] = column!("speed", "m/s", "Current speed at profile point ", ", along its direction (negative: the opposite way)");
#[rustfmt::skip]
const DIRECTIONS: [V; MAX_POINTS] = column!("direction", "rad", "Direction the current flows towards at profile point ", ", NED (0 = north, pi/2 = east); interpolated as written, not wrapped");

#[rustfmt::skip]
const TAIL: &[V] = &[
    // The rest of the mean profile and the vertical current.
    V::parameter("shear", 0.0).unit("1/s").describe("Linear vertical shear added to the profile's speed: + shear (z - depth[1]); negative slows with depth"),
    V::parameter("vertical_current", 0.0).unit("m/s").describe("Vertical current, positive down"),
    // The drift: first-order Gauss-Markov processes, stationary from the start.
    V::parameter("speed_sigma", 0.0).unit("m/s").min(0.0).describe("Stationary standard deviation of the speed perturbation"),
    V::parameter("speed_time_constant", 600.0).unit("s").positive().describe("Correlation time of the speed perturbation"),
    V::parameter("direction_sigma", 0.0).unit("rad").min(0.0).describe("Stationary standard deviation of the direction perturbation"),
    V::parameter("direction_time_constant", 600.0).unit("s").positive().describe("Correlation time of the direction perturbation"),
    V::parameter_integer("seed", 1).describe("Seed of the perturbations' generator (ChaCha20): equal seeds give equal runs"),
    // The tide.
    V::parameter("tide_amplitude", 0.0).unit("m/s").describe("Amplitude of the tidal speed term (0: no tide)"),
    V::parameter("tide_period", M2_PERIOD).unit("s").positive().describe("Tidal period; default M2, 12.4206 h"),
    V::parameter("tide_phase", 0.0).unit("rad").describe("Tidal phase at the first communication point"),
];

const LEN: usize = HEAD.len() + 3 * MAX_POINTS + TAIL.len();
pub const VARIABLES: &[V] =
    &fmi2::variables::concat::<LEN>(&[HEAD, &DEPTHS, &SPEEDS, &DIRECTIONS, TAIL]);

pub const Z: Vr = vr(VARIABLES, "z");
/// `current_speed current_direction current_w speed_perturbation direction_perturbation tide`,
/// contiguous.
pub const CURRENT_SPEED: Vr = vr(VARIABLES, "current_speed");
pub const POINTS: Vr = vr(VARIABLES, "points");
/// The profile's three columns, each `MAX_POINTS` contiguous entries.
pub const DEPTH_1: Vr = vr(VARIABLES, "depth[1]");
pub const SPEED_1: Vr = vr(VARIABLES, "speed[1]");
pub const DIRECTION_1: Vr = vr(VARIABLES, "direction[1]");
pub const SHEAR: Vr = vr(VARIABLES, "shear");
pub const VERTICAL_CURRENT: Vr = vr(VARIABLES, "vertical_current");
/// `speed_sigma speed_time_constant direction_sigma direction_time_constant`, contiguous.
pub const SPEED_SIGMA: Vr = vr(VARIABLES, "speed_sigma");
pub const SEED: Vr = vr(VARIABLES, "seed");
/// `tide_amplitude tide_period tide_phase`, contiguous.
pub const TIDE_AMPLITUDE: Vr = vr(VARIABLES, "tide_amplitude");

const _: () = {
    assert!(vr(VARIABLES, "tide") == CURRENT_SPEED + 5);
    assert!(vr(VARIABLES, "depth[16]") == DEPTH_1 + 15);
    assert!(SPEED_1 == DEPTH_1 + 16);
    assert!(DIRECTION_1 == SPEED_1 + 16);
    assert!(vr(VARIABLES, "direction[16]") == DIRECTION_1 + 15);
    assert!(vr(VARIABLES, "direction_time_constant") == SPEED_SIGMA + 3);
    assert!(vr(VARIABLES, "tide_phase") == TIDE_AMPLITUDE + 2);
};
