//! The ModelFollowingAutopilot interface: the single source of its value references,
//! `modelDescription/ModelFollowingAutopilot.xml` and its documentation.
//!
//! SI units; angles in rad. Every output is computed at communication points (discrete) from
//! the reference model and from the plant states *held over the step that produced it*, so no
//! output depends directly on an input (`dependencies=""`): the plane commands published at
//! `t + h` use the plant states set at `t` (a one-step delay of the feedback, 0.01 s at the
//! shipped step, below the plant's 0.1 s actuator lag). See the crate documentation.

use fmi2::{vr, Choice, Choices, Experiment, ModelInfo, Variable as V, Vr};

const NONE: &[&str] = &[];

const fn output(name: &'static str) -> V {
    V::output(name, NONE).discrete()
}

/// The maneuvers of the bag (`maneuver`; an Enumeration in FMI 3.0), as `maneuver::BAG`
/// numbers and names them.
pub const MANEUVER_CHOICES: Choices = Choices {
    name: "Maneuver",
    items: &[
        Choice::new(1, "dive", "The stored dive"),
        Choice::new(2, "rise", "The stored rise"),
    ],
};

/// The plant's rigid-body sign conventions the design linearizes with (as AuvPlant's).
pub const RIGID_BODY_SIGN_CHOICES: Choices = Choices {
    name: "RigidBodySigns",
    items: &[
        Choice::new(1, "mss", "As MSS npsauv.m (2024)"),
        Choice::new(2, "dtnsrdc", "DTNSRDC / seed 000 signs"),
    ],
};

/// What R penalizes (`control_penalty`; an Enumeration in FMI 3.0).
pub const CONTROL_PENALTY_CHOICES: Choices = Choices {
    name: "ControlPenalty",
    items: &[
        Choice::new(1, "plant_input", "R penalizes the plant input u_p"),
        Choice::new(2, "correction", "R penalizes the correction u_p - u_m"),
    ],
};

/// 6 ft/s.
pub const SIX_FPS: f64 = 1.8288;
const DEG: f64 = std::f64::consts::PI / 180.0;

/// Names of the gain entries: `K<k>_<row>_<column>`, rows the plane commands.
macro_rules! gains {
    ($($name:literal)*) => { [$(V::calculated_parameter($name).describe("Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization")),*] };
}

const GAINS: [V; 57] = gains!(
    "K3_delta_s_u" "K3_delta_s_v" "K3_delta_s_w" "K3_delta_s_p" "K3_delta_s_q" "K3_delta_s_r"
    "K3_delta_s_x" "K3_delta_s_y" "K3_delta_s_z" "K3_delta_s_phi" "K3_delta_s_theta" "K3_delta_s_psi"
    "K3_delta_bp_u" "K3_delta_bp_v" "K3_delta_bp_w" "K3_delta_bp_p" "K3_delta_bp_q" "K3_delta_bp_r"
    "K3_delta_bp_x" "K3_delta_bp_y" "K3_delta_bp_z" "K3_delta_bp_phi" "K3_delta_bp_theta" "K3_delta_bp_psi"
    "K3_delta_bs_u" "K3_delta_bs_v" "K3_delta_bs_w" "K3_delta_bs_p" "K3_delta_bs_q" "K3_delta_bs_r"
    "K3_delta_bs_x" "K3_delta_bs_y" "K3_delta_bs_z" "K3_delta_bs_phi" "K3_delta_bs_theta" "K3_delta_bs_psi"
    "K2_delta_s_w_model" "K2_delta_s_q_model" "K2_delta_s_z_model" "K2_delta_s_theta_model"
    "K2_delta_bp_w_model" "K2_delta_bp_q_model" "K2_delta_bp_z_model" "K2_delta_bp_theta_model"
    "K2_delta_bs_w_model" "K2_delta_bs_q_model" "K2_delta_bs_z_model" "K2_delta_bs_theta_model"
    "K1_delta_s_delta_s_model" "K1_delta_s_delta_bp_model" "K1_delta_s_delta_bs_model"
    "K1_delta_bp_delta_s_model" "K1_delta_bp_delta_bp_model" "K1_delta_bp_delta_bs_model"
    "K1_delta_bs_delta_s_model" "K1_delta_bs_delta_bp_model" "K1_delta_bs_delta_bs_model"
);

macro_rules! poles {
    ($($re:literal $im:literal)*) => { [$(V::calculated_parameter($re).unit("1/s").describe("Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part"),
        V::calculated_parameter($im).unit("1/s").describe("Closed-loop plant pole, imaginary part")),*] };
}

const POLES: [V; 24] = poles!(
    "pole_1_re" "pole_1_im" "pole_2_re" "pole_2_im" "pole_3_re" "pole_3_im" "pole_4_re" "pole_4_im"
    "pole_5_re" "pole_5_im" "pole_6_re" "pole_6_im" "pole_7_re" "pole_7_im" "pole_8_re" "pole_8_im"
    "pole_9_re" "pole_9_im" "pole_10_re" "pole_10_im" "pole_11_re" "pole_11_im" "pole_12_re" "pole_12_im"
);

#[rustfmt::skip]
const BASE: [V; 53] = [
    // Inputs: the plant's 12 states (connect plant.<name> -> <autopilot>.<name>).
    V::input("u", SIX_FPS).unit("m/s").describe("Plant surge velocity"),
    V::input("v", 0.0).unit("m/s").describe("Plant sway velocity"),
    V::input("w", 0.0).unit("m/s").describe("Plant heave velocity"),
    V::input("p", 0.0).unit("rad/s").describe("Plant roll rate"),
    V::input("q", 0.0).unit("rad/s").describe("Plant pitch rate"),
    V::input("r", 0.0).unit("rad/s").describe("Plant yaw rate"),
    V::input("x", 0.0).unit("m").describe("Plant north position (not fed back: zero gain)"),
    V::input("y", 0.0).unit("m").describe("Plant east position (not fed back: zero gain)"),
    V::input("z", 0.0).unit("m").describe("Plant depth; also the reference model's initial depth"),
    V::input("phi", 0.0).unit("rad").describe("Plant roll"),
    V::input("theta", 0.0).unit("rad").describe("Plant pitch"),
    V::input("psi", 0.0).unit("rad").describe("Plant heading (not fed back: zero gain)"),
    // Maneuver selection.
    V::input_integer("maneuver", 1).one_of(&[1, 2]).choices(&MANEUVER_CHOICES).describe("Maneuver of the bag started by the next trigger: 1 = dive, 2 = rise"),
    V::input_integer("maneuver_start", 0).describe("Trigger: a maneuver starts at each communication point where this value differs from the last one"),
    V::input("depth_change", 30.48).unit("m").min(0.0).describe("Ordered depth change (magnitude; the maneuver gives the direction)"),
    // Outputs: plane commands (to the plant), the reference model, the model commands.
    output("delta_s_cmd").unit("rad").describe("Stern plane command, within +-plane_limit"),
    output("delta_bp_cmd").unit("rad").describe("Port bow plane command, within +-plane_limit"),
    output("delta_bs_cmd").unit("rad").describe("Starboard bow plane command, within +-plane_limit"),
    output("w_model").unit("m/s").describe("Reference model heave velocity"),
    output("q_model").unit("rad/s").describe("Reference model pitch rate"),
    output("z_model").unit("m").describe("Reference model depth"),
    output("theta_model").unit("rad").describe("Reference model pitch"),
    output("x_model").unit("m").describe("Reference model north position on its nominal path x0 + model_speed t"),
    output("delta_s_model").unit("rad").describe("Model command u_m: stern plane"),
    output("delta_bp_model").unit("rad").describe("Model command u_m: port bow plane"),
    output("delta_bs_model").unit("rad").describe("Model command u_m: starboard bow plane"),
    output("predicted_depth").unit("m").describe("Depth the model ends at if it pulls out now (the pull-out criterion)"),
    output("target_depth").unit("m").describe("Ordered depth of the running maneuver"),
    output("maneuver_phase").describe("0 idle, 1 planes deflected, 2 pitch held, 3 pulling out, 4 planes zeroed"),
    // Design.
    V::parameter("model_speed", SIX_FPS).unit("m/s").positive().describe("Speed of the straight flight the model and gains are designed at (6 ft/s)"),
    V::parameter_integer("rigid_body_signs", 1).one_of(&[1, 2]).choices(&RIGID_BODY_SIGN_CHOICES).describe("Linearize the plant with 1 = MSS or 2 = DTNSRDC rigid-body signs (as AuvPlant)"),
    V::parameter_boolean("feedback_enabled", true).tunable().describe("false = predictor only: the planes get the model commands u_m (seed 000 ch. VI.C)"),
    V::parameter_integer("control_penalty", 1).one_of(&[1, 2]).choices(&CONTROL_PENALTY_CHOICES).describe("What R penalizes: 1 = the plant input u_p (seed 000 eq. 4.25, u_p = -K x); 2 = the correction u_p - u_m (u_p = u_m - K x)"),
    V::parameter("q_w", 1.0 / (0.3048 * 0.3048)).min(0.0).describe("Table 1 heave-rate error weight, 1 per (ft/s)^2 = 10.76 per (m/s)^2"),
    V::parameter("q_q", 0.6).min(0.0).describe("Table 1 pitch-rate error weight [per (rad/s)^2]"),
    V::parameter("q_z", 60.0 / (0.3048 * 0.3048)).min(0.0).describe("Table 1 depth error weight, 60 per ft^2 = 645.8 per m^2"),
    V::parameter("q_theta", 2.5).min(0.0).describe("Table 1 pitch error weight [per rad^2]"),
    V::parameter("r_rudder", 1e4).positive().describe("Table 2 rudder weight [per rad^2]"),
    V::parameter("r_stern", 1e3).positive().describe("Table 2 stern plane weight [per rad^2]"),
    V::parameter("r_bow", 1e3).positive().describe("Table 2 bow plane weight, each [per rad^2]"),
    V::parameter("r_rpm", 1e6).positive().describe("Table 2 propeller weight [per rpm^2]"),
    V::parameter("r_buoyancy", 1e6 / (4.4482216152605 * 4.4482216152605)).positive().describe("Table 2 buoyancy weight, 1e6 per lbf^2 = 5.05e4 per N^2"),
    // Maneuver logic (Appendix B DYNAMIC) and stops.
    V::parameter("plane_limit", 0.6).unit("rad").positive().describe("Plane stops on every command (seed 000: 0.6 rad)"),
    V::parameter("dive_plane_angle", 15.0 * DEG).unit("rad").positive().describe("Plane deflection that starts a depth change (15 deg)"),
    V::parameter("pitch_limit", 37.0 * DEG).unit("rad").positive().describe("Model pitch at which the planes go to the trim that holds it (37 deg)"),
    V::parameter("pullout_angle", 11.0 * DEG).unit("rad").positive().describe("Reversed plane deflection of the pull-out (11 deg)"),
    V::parameter("pitch_tolerance", 4.1 * DEG).unit("rad").positive().describe("Pitch within which the pull-out ends and the planes are zeroed (4.1 deg)"),
    // Design results.
    V::calculated_parameter("riccati_residual").describe("Relative residual of the composite CARE solved (16 states: x y psi are unobservable)"),
    V::calculated_parameter("riccati_residual_19").describe("Relative residual of the gain-determining rows of the 19-state composite CARE"),
    V::calculated_parameter("max_pole_real_part").unit("1/s").describe("Largest real part of the closed-loop plant poles, x y psi integrators excluded"),
    V::calculated_parameter("model_rpm").unit("rpm").describe("Propeller speed of straight flight at model_speed"),
    V::calculated_parameter("predictor_step").unit("s").describe("Step of the pull-out predictor"),
    V::calculated_parameter("model_pole_max_real_part").unit("1/s").describe("Largest real part of the reference model's w q theta subsystem"),
];

/// The `design_states` option (appended so that the 19-state interface keeps its value references).
#[rustfmt::skip]
const EXTRA: [V; 17] = [
    V::parameter_integer("design_states", 19).one_of(&[19, 30]).describe("Composite of the design: 19 = seed 000 ch. VI pitch plane (12 plant states, w q z theta model states, 3 plane commands); 30 = the full design (12 plant, 12 model states, all 6 inputs; the rudder command is then fed back too)"),
    V::parameter("q_u", 1.0 / (0.3048 * 0.3048)).min(0.0).describe("30-state only: surge error weight, as heave (not in seed 000): 10.76 per (m/s)^2"),
    V::parameter("q_v", 1.0 / (0.3048 * 0.3048)).min(0.0).describe("30-state only: sway error weight, as heave (not in seed 000): 10.76 per (m/s)^2"),
    V::parameter("q_p", 0.6).min(0.0).describe("30-state only: roll-rate error weight, as pitch rate (not in seed 000) [per (rad/s)^2]"),
    V::parameter("q_r", 0.6).min(0.0).describe("30-state only: yaw-rate error weight, as pitch rate (not in seed 000) [per (rad/s)^2]"),
    V::parameter("q_phi", 2.5).min(0.0).describe("30-state only: roll error weight, as pitch (not in seed 000) [per rad^2]"),
    output("delta_r_cmd").unit("rad").describe("Rudder command, within +-plane_limit (30-state design; 0 with design_states = 19)"),
    output("u_model").unit("m/s").describe("Reference model surge velocity, model_speed + its deviation (model_speed with design_states = 19)"),
    output("v_model").unit("m/s").describe("Reference model sway velocity (0 with design_states = 19)"),
    output("p_model").unit("rad/s").describe("Reference model roll rate (0 with design_states = 19)"),
    output("r_model").unit("rad/s").describe("Reference model yaw rate (0 with design_states = 19)"),
    output("y_model").unit("m").describe("Reference model east position: the plant's y at initialization + the model's deviation"),
    output("phi_model").unit("rad").describe("Reference model roll (0 with design_states = 19)"),
    output("psi_model").unit("rad").describe("Reference model heading deviation from the straight path (0 with design_states = 19)"),
    output("delta_r_model").unit("rad").describe("Model command u_m: rudder (the stored maneuvers give 0)"),
    V::calculated_parameter("structural_zero_poles").describe("How many of the closed-loop plant poles pole_k are structural zeros: the x y psi integrators, unobservable, with zero gain (the smallest in magnitude)"),
    V::calculated_parameter("applied_max_pole_real_part").unit("1/s").describe("Largest real part of A_p - B_p K3 with only the rows the FMU outputs (planes, and rudder when 30-state), x y psi integrators excluded"),
];

const LEN: usize = BASE.len() + GAINS.len() + POLES.len() + EXTRA.len();
static TABLE: [V; LEN] = fmi2::variables::concat(&[&BASE, &GAINS, &POLES, &EXTRA]);
/// What `modelDescription.xml` says besides the variables (this table).
pub const INFO: ModelInfo = ModelInfo::new(
    "ModelFollowingAutopilot",
    "Seed 000 (Boncal 1987) LQR model-following maneuvering autopilot for NPS AUV II: 19-state pitch-plane design (full 30-state design with design_states = 30), stored dive/rise maneuvers; SI units",
    Experiment::new(0.0, 60.0, 0.01),
);

pub const VARIABLES: &[V] = &TABLE;

pub const U: Vr = vr(VARIABLES, "u");
pub const MANEUVER: Vr = vr(VARIABLES, "maneuver");
pub const MANEUVER_START: Vr = vr(VARIABLES, "maneuver_start");
pub const DEPTH_CHANGE: Vr = vr(VARIABLES, "depth_change");
pub const DELTA_S_CMD: Vr = vr(VARIABLES, "delta_s_cmd");
pub const W_MODEL: Vr = vr(VARIABLES, "w_model");
pub const X_MODEL: Vr = vr(VARIABLES, "x_model");
pub const DELTA_S_MODEL: Vr = vr(VARIABLES, "delta_s_model");
pub const PREDICTED_DEPTH: Vr = vr(VARIABLES, "predicted_depth");
pub const TARGET_DEPTH: Vr = vr(VARIABLES, "target_depth");
pub const MANEUVER_PHASE: Vr = vr(VARIABLES, "maneuver_phase");
pub const FEEDBACK_ENABLED: Vr = vr(VARIABLES, "feedback_enabled");
pub const PLANE_LIMIT: Vr = vr(VARIABLES, "plane_limit");
pub const RICCATI_RESIDUAL: Vr = vr(VARIABLES, "riccati_residual");
pub const RICCATI_RESIDUAL_19: Vr = vr(VARIABLES, "riccati_residual_19");
pub const MAX_POLE_REAL_PART: Vr = vr(VARIABLES, "max_pole_real_part");
pub const MODEL_RPM: Vr = vr(VARIABLES, "model_rpm");
pub const PREDICTOR_STEP_VR: Vr = vr(VARIABLES, "predictor_step");
pub const MODEL_POLE_MAX_REAL_PART: Vr = vr(VARIABLES, "model_pole_max_real_part");
pub const K3_FIRST: Vr = vr(VARIABLES, "K3_delta_s_u");
pub const POLE_FIRST: Vr = vr(VARIABLES, "pole_1_re");
pub const DELTA_R_CMD: Vr = vr(VARIABLES, "delta_r_cmd");
pub const U_MODEL: Vr = vr(VARIABLES, "u_model");
pub const V_MODEL: Vr = vr(VARIABLES, "v_model");
pub const P_MODEL: Vr = vr(VARIABLES, "p_model");
pub const R_MODEL: Vr = vr(VARIABLES, "r_model");
pub const Y_MODEL: Vr = vr(VARIABLES, "y_model");
pub const PHI_MODEL: Vr = vr(VARIABLES, "phi_model");
pub const PSI_MODEL: Vr = vr(VARIABLES, "psi_model");
pub const DELTA_R_MODEL: Vr = vr(VARIABLES, "delta_r_model");
pub const STRUCTURAL_ZERO_POLES: Vr = vr(VARIABLES, "structural_zero_poles");
pub const APPLIED_MAX_POLE: Vr = vr(VARIABLES, "applied_max_pole_real_part");
