//! The LqgAutopilot interface: the single source of its value references,
//! `modelDescription/LqgAutopilot.xml` and its documentation.
//!
//! Inputs and outputs are SI (m, rad, rad/s). The design model, its weights and the gains are in
//! *design units*: lengths in `length_unit` metres (1 = SI; 0.3048 = the feet of seed 001) and
//! the depth measured as `y = depth_gain · depth / length_unit` (seed 001: 3.08 per ft). The
//! conversion happens at the FMU's edge, so the calculatedParameters read exactly like the
//! seed's printed gains when its units are given.

use auv_design::autopilot;
use fmi2::{vr, Choice, Choices, Experiment, ModelInfo, Variable as V, Vr};

/// How the design model is given (`model_form`; an Enumeration in FMI 3.0).
pub const MODEL_FORM_CHOICES: Choices = Choices {
    name: "ModelForm",
    items: &[
        Choice::new(
            1,
            "coefficients",
            "Seed 001 eq. 3.4 from MQ, MD, Iyy, hull_length, speed",
        ),
        Choice::new(2, "matrices", "The matrices Ac, Bc"),
    ],
};

/// Discrete outputs computed only from the estimator state: no direct feedthrough.
const NONE: &[&str] = &[];

/// What `modelDescription.xml` says besides the variables (this table).
pub const INFO: ModelInfo = ModelInfo::new(
    "LqgAutopilot",
    "Seed 001 discrete depth autopilot: LQR u = -K x_hat - M w_hat + N r, state observer from depth (optionally pitch rate), disturbance observer, dive-plane saturation; gains designed at initialization",
    Experiment::new(0.0, 20.0, 0.2),
);

#[rustfmt::skip]
pub const VARIABLES: &[V] = &[
    // Inputs (sampled at the controller's sample instants).
    V::input("depth_meas", 0.0).unit("m").describe("Measured depth (depth cell)"),
    V::input("pitch_rate_meas", 0.0).unit("rad/s").describe("Measured pitch rate; used only when use_pitch_rate"),
    V::input("z_ref", 0.0).unit("m").describe("Commanded depth"),
    // Outputs: held between sample instants, computed from the estimate only.
    V::output("delta_s_cmd", NONE).discrete().unit("rad").describe("Stern plane command u = sat(-K x_hat - M w_hat + N r); positive dives"),
    V::output("delta_bp_cmd", NONE).discrete().unit("rad").describe("Port bow plane command: bow_plane_ratio * delta_s_cmd"),
    V::output("delta_bs_cmd", NONE).discrete().unit("rad").describe("Starboard bow plane command: bow_plane_ratio * delta_s_cmd"),
    V::output("q_hat", NONE).discrete().unit("rad/s").describe("Estimated pitch rate"),
    V::output("theta_hat", NONE).discrete().unit("rad").describe("Estimated pitch angle"),
    V::output("z_hat", NONE).discrete().unit("m").describe("Estimated depth (a one-sample prediction)"),
    V::output("disturbance_hat", NONE).discrete().unit("rad").describe("Estimated constant disturbance w_hat, as an equivalent stern-plane angle at the model's input"),
    // Timing and actuators.
    fmi2::sampling::sample_time_parameter(0.2),
    V::parameter("delta_max", 0.4).unit("rad").positive().describe("Dive-plane saturation |delta_s_cmd| <= delta_max (prototype: 0.4 rad)"),
    V::parameter("bow_plane_ratio", 0.0).describe("Bow plane commands = ratio * stern command (0: bow planes not used)"),
    V::parameter_boolean("use_disturbance_observer", true).describe("Estimate and cancel a constant input disturbance (seed 001 ch. IV); false: plain state observer"),
    V::parameter_boolean("use_pitch_rate", false).describe("Also feed pitch_rate_meas to the observer (combined output y_z + pitch_rate_weight * q)"),
    V::parameter("pitch_rate_weight", 1.0).domain(autopilot::FINITE).describe("Weight alpha of the pitch-rate innovation when use_pitch_rate"),
    V::parameter("z_hat_start", 0.0).unit("m").describe("Initial depth estimate"),
    // Design model [q theta z] in design units.
    V::parameter_integer("model_form", 1).one_of(&[1, 2]).choices(&MODEL_FORM_CHOICES).describe("1: seed 001 eq. 3.4 from MQ, MD, Iyy, hull_length, speed; 2: the matrices Ac, Bc"),
    V::parameter("speed", 0.64008).unit("m/s").positive().describe("Forward speed Ux (model_form 1; seed 001 ch. VI: 2.1 ft/s)"),
    V::parameter("hull_length", 0.7112).unit("m").positive().describe("Hull length L (model_form 1; prototype 28 in)"),
    V::parameter("MQ", -0.15).describe("Pitch damping coefficient (model_form 1)"),
    V::parameter("MD", 0.1289).describe("Dive-plane moment coefficient (model_form 1; ch. VI.D.1: 0.1289)"),
    V::parameter("Iyy", 0.072).positive().describe("Nondimensional pitch inertia (model_form 1)"),
    V::parameter("Ac[1,1]", 0.0).describe("Continuous model A, row q, column q (model_form 2; design units)"),
    V::parameter("Ac[1,2]", 0.0).describe("A, row q, column theta"),
    V::parameter("Ac[1,3]", 0.0).describe("A, row q, column z"),
    V::parameter("Ac[2,1]", 1.0).describe("A, row theta, column q"),
    V::parameter("Ac[2,2]", 0.0).describe("A, row theta, column theta"),
    V::parameter("Ac[2,3]", 0.0).describe("A, row theta, column z"),
    V::parameter("Ac[3,1]", 0.0).describe("A, row z, column q"),
    V::parameter("Ac[3,2]", 0.0).describe("A, row z, column theta (-U for straight flight)"),
    V::parameter("Ac[3,3]", 0.0).describe("A, row z, column z"),
    V::parameter("Bc[1]", 0.0).describe("Continuous model B, row q (model_form 2)"),
    V::parameter("Bc[2]", 0.0).describe("B, row theta"),
    V::parameter("Bc[3]", 0.0).describe("B, row z"),
    V::parameter("b_scale", 1.5).domain(autopilot::FINITE).describe("Factor on the discretized B (seed 001 DISTPOLE: 1.5)"),
    V::parameter("length_unit", 0.3048).unit("m").positive().describe("Design length unit in metres (1 = SI; 0.3048 = seed 001's feet)"),
    V::parameter("depth_gain", 3.08).domain(autopilot::NONZERO).describe("Depth output gain: y = depth_gain * depth / length_unit (seed 001: 3.08)"),
    // Weights and poles.
    V::parameter("Q_1", 1.0).domain(autopilot::WEIGHT).describe("LQR state weight on q"),
    V::parameter("Q_2", 1.0).domain(autopilot::WEIGHT).describe("LQR state weight on theta"),
    V::parameter("Q_3", 1.0).domain(autopilot::WEIGHT).describe("LQR state weight on z (design units)"),
    V::parameter("R", 1.0).domain(autopilot::POSITIVE).describe("LQR control weight"),
    V::parameter("observer_pole_1", 0.3).domain(autopilot::DISCRETE_POLE).describe("Discrete observer pole (real, |p| < 1)"),
    V::parameter("observer_pole_2", 0.31).domain(autopilot::DISCRETE_POLE).describe("Discrete observer pole"),
    V::parameter("observer_pole_3", 0.32).domain(autopilot::DISCRETE_POLE).describe("Discrete observer pole"),
    V::parameter("observer_pole_4", 0.33).domain(autopilot::DISCRETE_POLE).describe("Discrete observer pole of the disturbance state (with use_disturbance_observer)"),
    // Explicit gains instead of the design.
    V::parameter_boolean("explicit_gains", false).describe("Use the given_* gains instead of designing them (the model is still used by the observer)"),
    V::parameter("given_K_1", 0.0).describe("Explicit K_1"),
    V::parameter("given_K_2", 0.0).describe("Explicit K_2"),
    V::parameter("given_K_3", 0.0).describe("Explicit K_3"),
    V::parameter("given_N", 0.0).describe("Explicit N"),
    V::parameter("given_M", 0.0).describe("Explicit M"),
    V::parameter("given_L_1", 0.0).describe("Explicit observer gain, depth column, q row"),
    V::parameter("given_L_2", 0.0).describe("Explicit observer gain, depth column, theta row"),
    V::parameter("given_L_3", 0.0).describe("Explicit observer gain, depth column, z row"),
    V::parameter("given_L_4", 0.0).describe("Explicit observer gain, depth column, disturbance row"),
    V::parameter("given_L_5", 0.0).describe("Explicit observer gain, pitch-rate column, q row"),
    V::parameter("given_L_6", 0.0).describe("Explicit observer gain, pitch-rate column, theta row"),
    V::parameter("given_L_7", 0.0).describe("Explicit observer gain, pitch-rate column, z row"),
    V::parameter("given_L_8", 0.0).describe("Explicit observer gain, pitch-rate column, disturbance row"),
    // The gains in use (design units).
    V::calculated_parameter("K_1").describe("State feedback gain on q_hat"),
    V::calculated_parameter("K_2").describe("State feedback gain on theta_hat"),
    V::calculated_parameter("K_3").describe("State feedback gain on z_hat (design units)"),
    V::calculated_parameter("N").describe("Setpoint gain on r = depth_gain * z_ref / length_unit"),
    V::calculated_parameter("M").describe("Disturbance compensation gain (1: disturbance lumped at the input)"),
    V::calculated_parameter("L_1").describe("Observer gain, depth innovation, q row"),
    V::calculated_parameter("L_2").describe("Observer gain, depth innovation, theta row"),
    V::calculated_parameter("L_3").describe("Observer gain, depth innovation, z row"),
    V::calculated_parameter("L_4").describe("Observer gain, depth innovation, disturbance row"),
    V::calculated_parameter("L_5").describe("Observer gain, pitch-rate innovation, q row"),
    V::calculated_parameter("L_6").describe("Observer gain, pitch-rate innovation, theta row"),
    V::calculated_parameter("L_7").describe("Observer gain, pitch-rate innovation, z row"),
    V::calculated_parameter("L_8").describe("Observer gain, pitch-rate innovation, disturbance row"),
    V::calculated_parameter("Ad[1,1]").describe("Discretized model (ZOH at sample_time), row-major"),
    V::calculated_parameter("Ad[1,2]"),
    V::calculated_parameter("Ad[1,3]"),
    V::calculated_parameter("Ad[2,1]"),
    V::calculated_parameter("Ad[2,2]"),
    V::calculated_parameter("Ad[2,3]"),
    V::calculated_parameter("Ad[3,1]"),
    V::calculated_parameter("Ad[3,2]"),
    V::calculated_parameter("Ad[3,3]"),
    V::calculated_parameter("Bd[1]").describe("Discretized B times b_scale"),
    V::calculated_parameter("Bd[2]"),
    V::calculated_parameter("Bd[3]"),
];

pub const DEPTH_MEAS: Vr = vr(VARIABLES, "depth_meas");
pub const PITCH_RATE_MEAS: Vr = vr(VARIABLES, "pitch_rate_meas");
pub const Z_REF: Vr = vr(VARIABLES, "z_ref");
pub const DELTA_S_CMD: Vr = vr(VARIABLES, "delta_s_cmd");
pub const DELTA_BP_CMD: Vr = vr(VARIABLES, "delta_bp_cmd");
pub const DELTA_BS_CMD: Vr = vr(VARIABLES, "delta_bs_cmd");
pub const Q_HAT: Vr = vr(VARIABLES, "q_hat");
pub const THETA_HAT: Vr = vr(VARIABLES, "theta_hat");
pub const Z_HAT: Vr = vr(VARIABLES, "z_hat");
pub const DISTURBANCE_HAT: Vr = vr(VARIABLES, "disturbance_hat");
pub const SAMPLE_TIME: Vr = vr(VARIABLES, "sample_time");
pub const DELTA_MAX: Vr = vr(VARIABLES, "delta_max");
pub const BOW_PLANE_RATIO: Vr = vr(VARIABLES, "bow_plane_ratio");
pub const USE_DISTURBANCE_OBSERVER: Vr = vr(VARIABLES, "use_disturbance_observer");
pub const USE_PITCH_RATE: Vr = vr(VARIABLES, "use_pitch_rate");
pub const PITCH_RATE_WEIGHT: Vr = vr(VARIABLES, "pitch_rate_weight");
pub const Z_HAT_START: Vr = vr(VARIABLES, "z_hat_start");
pub const MODEL_FORM: Vr = vr(VARIABLES, "model_form");
pub const SPEED: Vr = vr(VARIABLES, "speed");
pub const HULL_LENGTH: Vr = vr(VARIABLES, "hull_length");
pub const MQ: Vr = vr(VARIABLES, "MQ");
pub const MD: Vr = vr(VARIABLES, "MD");
pub const IYY: Vr = vr(VARIABLES, "Iyy");
/// First of the 9 `Ac[i,j]`, row-major, followed by the 3 `Bc[i]`.
pub const AC: Vr = vr(VARIABLES, "Ac[1,1]");
pub const BC: Vr = vr(VARIABLES, "Bc[1]");
pub const B_SCALE: Vr = vr(VARIABLES, "b_scale");
pub const LENGTH_UNIT: Vr = vr(VARIABLES, "length_unit");
pub const DEPTH_GAIN: Vr = vr(VARIABLES, "depth_gain");
/// `Q_1..Q_3`, then `R`, contiguous.
pub const Q_1: Vr = vr(VARIABLES, "Q_1");
pub const R: Vr = vr(VARIABLES, "R");
/// `observer_pole_1..4`, contiguous.
pub const OBSERVER_POLE_1: Vr = vr(VARIABLES, "observer_pole_1");
pub const EXPLICIT_GAINS: Vr = vr(VARIABLES, "explicit_gains");
/// `given_K_1..3, given_N, given_M, given_L_1..8`, contiguous, in the order of `K_1..`.
pub const GIVEN_K_1: Vr = vr(VARIABLES, "given_K_1");
/// `K_1..3, N, M, L_1..8`, contiguous; then `Ad[i,j]` (9) and `Bd[i]` (3).
pub const K_1: Vr = vr(VARIABLES, "K_1");
pub const AD: Vr = vr(VARIABLES, "Ad[1,1]");
pub const BD: Vr = vr(VARIABLES, "Bd[1]");

// The contiguity the accessors above assume, checked at compile time.
const _: () = {
    assert!(vr(VARIABLES, "Bc[3]") == BC + 2 && BC == AC + 9);
    assert!(R == Q_1 + 3);
    assert!(vr(VARIABLES, "observer_pole_4") == OBSERVER_POLE_1 + 3);
    assert!(vr(VARIABLES, "given_L_8") == GIVEN_K_1 + 12);
    assert!(vr(VARIABLES, "given_M") == GIVEN_K_1 + 4);
    assert!(vr(VARIABLES, "L_8") == K_1 + 12 && vr(VARIABLES, "M") == K_1 + 4);
    assert!(AD == K_1 + 13 && BD == AD + 9);
};
