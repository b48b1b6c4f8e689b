//! The ZigzagPilot interface: the single source of its value references,
//! `modelDescription/ZigzagPilot.xml` and its documentation. SI units; angles in rad.

use fmi2::{vr, Experiment, ModelInfo, Variable as V, Vr};

const DEG20: f64 = 0.3490658503988659;

/// Every output is decided at a communication point and held: no direct feedthrough.
const NONE: &[&str] = &[];

/// What `modelDescription.xml` says besides the variables (this table).
pub const INFO: ModelInfo = ModelInfo::new(
    "ZigzagPilot",
    "ITTC zigzag manoeuvre: a deflection of +-deflection from the execute, reversed each time the controlled angle passes +-check_angle from its value at the execute (rudder against heading, or stern plane against pitch)",
    Experiment::new(0.0, 60.0, 0.01),
);

#[rustfmt::skip]
pub const VARIABLES: &[V] = &[
    V::input("angle", 0.0).unit("rad").describe("The controlled angle: heading psi for a horizontal zigzag, pitch theta for a vertical one"),
    V::output("command", NONE).discrete().unit("rad").describe("Deflection command: 0 before the execute, then command_sign * first_direction * (+-deflection); for delta_r_cmd or delta_s_cmd"),
    V::output("angle_change", NONE).discrete().unit("rad").describe("The angle read at the last communication point minus its value at the execute, wrapped to (-pi, pi]; 0 before the execute"),
    V::output("executes", NONE).discrete().describe("Deflection commands given so far (a count, as a Real): 1 = the execute, 2 = the first reversal, 3 = the second, ..."),
    V::parameter("deflection", DEG20).unit("rad").positive().describe("Deflection magnitude delta (ITTC zigzag 20/20: 20 deg)"),
    V::parameter("check_angle", DEG20).unit("rad").positive().describe("Angle change psi at which the deflection reverses (ITTC zigzag 20/20: 20 deg)"),
    V::parameter("execute_time", 10.0).unit("s").describe("The execute: the first communication point at or after it gives the first deflection"),
    V::parameter_integer("command_sign", -1).one_of(&[-1, 1]).describe("Sign of the angle's response to a positive command: -1 for AuvPlant's rudder (positive turns to port) and stern plane (positive pitches nose down)"),
    V::parameter_integer("first_direction", 1).one_of(&[-1, 1]).describe("Way of the first turn: +1 towards increasing angle (to starboard, nose up), -1 the other way"),
];

pub const ANGLE: Vr = vr(VARIABLES, "angle");
pub const COMMAND: Vr = vr(VARIABLES, "command");
pub const ANGLE_CHANGE: Vr = vr(VARIABLES, "angle_change");
pub const EXECUTES: Vr = vr(VARIABLES, "executes");
pub const DEFLECTION: Vr = vr(VARIABLES, "deflection");
pub const CHECK_ANGLE: Vr = vr(VARIABLES, "check_angle");
pub const EXECUTE_TIME: Vr = vr(VARIABLES, "execute_time");
pub const COMMAND_SIGN: Vr = vr(VARIABLES, "command_sign");
pub const FIRST_DIRECTION: Vr = vr(VARIABLES, "first_direction");
