//! The PidAutopilot interface: the single source of its value references,
//! `modelDescription/PidAutopilot.xml` and its documentation.
//!
//! SI units; angles in rad. Gains are dimensioned for errors in rad (pitch,
//! heading) or m (depth) and commands in rad.

use fmi2::{vr, Experiment, ModelInfo, Variable as V, Vr};

const DEG20: f64 = 0.3490658503988659;

/// Every output is a sampled controller state: no direct feedthrough.
const NONE: &[&str] = &[];

/// What `modelDescription.xml` says besides the variables (this table).
pub const INFO: ModelInfo = ModelInfo::new(
    "PidAutopilot",
    "Seed 002 PID pitch autopilot (parallel form, filtered derivative) with an outer proportional depth loop and a heading PID; discrete at sample_time, clamping anti-windup, output limits",
    Experiment::new(0.0, 20.0, 0.05),
);

#[rustfmt::skip]
pub const VARIABLES: &[V] = &[
    // Measurements (connect from the plant: true states or sensors).
    V::input("z", 0.0).unit("m").describe("Depth, positive down"),
    V::input("theta", 0.0).unit("rad").describe("Pitch angle, positive nose up"),
    V::input("q", 0.0).unit("rad/s").describe("Pitch rate (used when rate_feedback = true)"),
    V::input("psi", 0.0).unit("rad").describe("Heading"),
    V::input("r", 0.0).unit("rad/s").describe("Yaw rate (used when rate_feedback = true)"),
    // References.
    V::input("z_ref", 0.0).unit("m").describe("Depth reference (depth_loop = true)"),
    V::input("psi_ref", 0.0).unit("rad").describe("Heading reference; the error is wrapped to (-pi, pi]"),
    V::input("theta_ref_in", 0.0).unit("rad").describe("Pitch reference used instead of the depth loop when depth_loop = false"),
    // Outputs: the commands computed at the last sample.
    V::output("delta_s_cmd", NONE).discrete().unit("rad").describe("Stern plane command: plane_sign * pitch PID, clamped to delta_s_max"),
    V::output("delta_bp_cmd", NONE).discrete().unit("rad").describe("Port bow plane command: bow_plane_ratio * delta_s_cmd, clamped to delta_b_max"),
    V::output("delta_bs_cmd", NONE).discrete().unit("rad").describe("Starboard bow plane command (equal to delta_bp_cmd)"),
    V::output("delta_r_cmd", NONE).discrete().unit("rad").describe("Rudder command: rudder_sign * heading PID, clamped to delta_r_max"),
    V::output("theta_ref", NONE).discrete().unit("rad").describe("Pitch reference of the inner loop: kpd*(z_ref - z) clamped to theta_ref_max, or theta_ref_in"),
    V::output("pitch_integral", NONE).discrete().unit("rad").describe("Integral term of the pitch PID (before plane_sign)"),
    V::output("heading_integral", NONE).discrete().unit("rad").describe("Integral term of the heading PID (before rudder_sign)"),
    // Timing.
    fmi2::sampling::sample_time_parameter(0.05),
    // Inner pitch loop: C(s) = kp + ki/s + kd*n*s/(s + n) on e = theta_ref - theta.
    V::parameter("kp_pitch", 1.0).tunable().describe("Pitch PID proportional gain [rad/rad]"),
    V::parameter("ki_pitch", 0.1).tunable().unit("1/s").describe("Pitch PID integral gain"),
    V::parameter("kd_pitch", 0.5).tunable().unit("s").describe("Pitch PID derivative gain"),
    V::parameter("n_pitch", 20.0).tunable().positive().unit("1/s").describe("Pitch PID derivative filter coefficient N (filter pole at -N)"),
    // Outer depth loop.
    V::parameter("kpd", -0.1).tunable().describe("Depth loop gain [rad/m]: theta_ref = kpd*(z_ref - z); negative, since nose up reduces depth"),
    V::parameter("theta_ref_max", 0.35).positive().describe("Limit on |theta_ref| [rad]"),
    V::parameter_boolean("depth_loop", true).describe("true: theta_ref from the depth loop; false: theta_ref = theta_ref_in (pitch autopilot alone)"),
    // Heading loop: C(s) on e = wrap(psi_ref - psi).
    V::parameter("kp_heading", 1.0).tunable().describe("Heading PID proportional gain [rad/rad]"),
    V::parameter("ki_heading", 0.0).tunable().unit("1/s").describe("Heading PID integral gain"),
    V::parameter("kd_heading", 1.0).tunable().unit("s").describe("Heading PID derivative gain"),
    V::parameter("n_heading", 20.0).tunable().positive().unit("1/s").describe("Heading PID derivative filter coefficient N"),
    V::parameter_boolean("rate_feedback", false).describe("false: derivative of the filtered error (seed 002 form); true: -kd*n/(s+n) applied to the measured rate q (r), no derivative kick"),
    // Sign conventions and limits.
    V::parameter_integer("plane_sign", -1).one_of(&[-1, 1]).describe("Sign of the pitch response to a positive plane command: +1 = seed 002 linear model (positive delta raises theta), -1 = NPS AUV II / AuvPlant (positive delta_s pitches nose down)"),
    V::parameter_integer("rudder_sign", -1).one_of(&[-1, 1]).describe("Sign of the heading response to a positive rudder: -1 = AuvPlant (positive delta_r turns to port, psi decreases), +1 = the opposite convention"),
    V::parameter("bow_plane_ratio", 0.0).describe("Bow plane command as a multiple of the stern plane command (0: bow planes held at zero)"),
    V::parameter("delta_s_max", DEG20).positive().unit("rad").describe("Stern plane command limit"),
    V::parameter("delta_b_max", DEG20).positive().unit("rad").describe("Bow plane command limit"),
    V::parameter("delta_r_max", DEG20).positive().unit("rad").describe("Rudder command limit"),
];

pub const Z: Vr = vr(VARIABLES, "z");
pub const THETA: Vr = vr(VARIABLES, "theta");
pub const Q: Vr = vr(VARIABLES, "q");
pub const PSI: Vr = vr(VARIABLES, "psi");
pub const R: Vr = vr(VARIABLES, "r");
pub const Z_REF: Vr = vr(VARIABLES, "z_ref");
pub const PSI_REF: Vr = vr(VARIABLES, "psi_ref");
pub const THETA_REF_IN: Vr = vr(VARIABLES, "theta_ref_in");

pub const DELTA_S_CMD: Vr = vr(VARIABLES, "delta_s_cmd");
pub const DELTA_BP_CMD: Vr = vr(VARIABLES, "delta_bp_cmd");
pub const DELTA_BS_CMD: Vr = vr(VARIABLES, "delta_bs_cmd");
pub const DELTA_R_CMD: Vr = vr(VARIABLES, "delta_r_cmd");
pub const THETA_REF: Vr = vr(VARIABLES, "theta_ref");
pub const PITCH_INTEGRAL: Vr = vr(VARIABLES, "pitch_integral");
pub const HEADING_INTEGRAL: Vr = vr(VARIABLES, "heading_integral");

pub const SAMPLE_TIME: Vr = vr(VARIABLES, "sample_time");
/// `kp ki kd n` of the pitch PID, contiguous.
pub const KP_PITCH: Vr = vr(VARIABLES, "kp_pitch");
pub const KPD: Vr = vr(VARIABLES, "kpd");
pub const THETA_REF_MAX: Vr = vr(VARIABLES, "theta_ref_max");
pub const DEPTH_LOOP: Vr = vr(VARIABLES, "depth_loop");
/// `kp ki kd n` of the heading PID, contiguous.
pub const KP_HEADING: Vr = vr(VARIABLES, "kp_heading");
pub const RATE_FEEDBACK: Vr = vr(VARIABLES, "rate_feedback");
pub const PLANE_SIGN: Vr = vr(VARIABLES, "plane_sign");
pub const RUDDER_SIGN: Vr = vr(VARIABLES, "rudder_sign");
pub const BOW_PLANE_RATIO: Vr = vr(VARIABLES, "bow_plane_ratio");
pub const DELTA_S_MAX: Vr = vr(VARIABLES, "delta_s_max");
pub const DELTA_B_MAX: Vr = vr(VARIABLES, "delta_b_max");
pub const DELTA_R_MAX: Vr = vr(VARIABLES, "delta_r_max");
