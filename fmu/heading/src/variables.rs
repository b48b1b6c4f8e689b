//! The HeadingAutopilot interface: the single source of its value references and of
//! `modelDescription/HeadingAutopilot.xml`. SI units throughout (m/s, rad, rad/s).
//!
//! The default model is seed 001 ch. V eq. 5.10–5.11 (the Swimmer Delivery Vehicle coefficients
//! at u = 1.8 ft/s), converted from feet to metres at this edge (1 ft = 0.3048 m):
//! `v̇ = −1.18119 v + 0.902416·0.3048 r + 0.62346·0.3048 δr`,
//! `ṙ = −0.24634/0.3048 v − 1.36119 r − 0.7709 δr`.

use auv_design::autopilot;
use auv_design::autopilot::heading::{DEFAULT_V, DEFAULT_W};
use fmi2::{vr, Experiment, ModelInfo, Variable as V, Vr};

const NONE: &[&str] = &[];

/// What `modelDescription.xml` says besides the variables (this table).
pub const INFO: ModelInfo = ModelInfo::new(
    "HeadingAutopilot",
    "Seed 001 ch. V steering autopilot: sway/yaw model, observer from yaw rate and heading, discrete LQR on the rudder",
    Experiment::new(0.0, 20.0, 0.2),
);

#[rustfmt::skip]
pub const VARIABLES: &[V] = &[
    V::input("yaw_rate_meas", 0.0).unit("rad/s").describe("Measured yaw rate"),
    V::input("heading_meas", 0.0).unit("rad").describe("Measured heading"),
    V::input("psi_ref", 0.0).unit("rad").describe("Commanded heading"),
    V::output("delta_r_cmd", NONE).discrete().unit("rad").describe("Rudder command sat(-K_1 v_hat - K_2 r_hat - K_3 wrap(psi_hat - psi_ref)); positive turns to port"),
    V::output("v_hat", NONE).discrete().unit("m/s").describe("Estimated sway velocity"),
    V::output("r_hat", NONE).discrete().unit("rad/s").describe("Estimated yaw rate"),
    V::output("psi_hat", NONE).discrete().unit("rad").describe("Estimated heading (a one-sample prediction)"),
    fmi2::sampling::sample_time_parameter(0.2),
    V::parameter("delta_max", 0.4).unit("rad").positive().describe("Rudder saturation"),
    V::parameter("psi_hat_start", 0.0).unit("rad").describe("Initial heading estimate"),
    V::parameter("Ac[1,1]", -1.18119).unit("1/s").describe("Sway/yaw model: dv/dt per v (seed 001 eq. 5.10)"),
    V::parameter("Ac[1,2]", 0.275_056_396_8).unit("m/s").describe("dv/dt per r [m/s2 per rad/s]"),
    V::parameter("Ac[2,1]", -0.808_202_099_737_532_8).describe("dr/dt per v [rad/s2 per m/s] (seed 001 eq. 5.11)"),
    V::parameter("Ac[2,2]", -1.36119).unit("1/s").describe("dr/dt per r"),
    V::parameter("Bc[1]", 0.190_030_608).unit("m/s2").describe("dv/dt per rudder angle [m/s2 per rad]"),
    V::parameter("Bc[2]", -0.7709).describe("dr/dt per rudder angle [rad/s2 per rad]"),
    V::parameter("Q_1", 0.0).domain(autopilot::WEIGHT).describe("LQR weight on v"),
    V::parameter("Q_2", 1.0).domain(autopilot::WEIGHT).describe("LQR weight on r"),
    V::parameter("Q_3", 1.0).domain(autopilot::WEIGHT).describe("LQR weight on the heading error"),
    V::parameter("R", 1.0).domain(autopilot::POSITIVE).describe("LQR rudder weight"),
    V::parameter("W_1", DEFAULT_W[0]).domain(autopilot::WEIGHT).describe("Observer process-noise weight on v (steady-state Kalman gain)"),
    V::parameter("W_2", DEFAULT_W[1]).domain(autopilot::WEIGHT).describe("Observer process-noise weight on r"),
    V::parameter("W_3", DEFAULT_W[2]).domain(autopilot::WEIGHT).describe("Observer process-noise weight on psi"),
    V::parameter("V_1", DEFAULT_V[0]).domain(autopilot::POSITIVE).describe("Yaw-rate measurement-noise weight"),
    V::parameter("V_2", DEFAULT_V[1]).domain(autopilot::POSITIVE).describe("Heading measurement-noise weight"),
    V::calculated_parameter("K_1").describe("Feedback gain on v_hat"),
    V::calculated_parameter("K_2").describe("Feedback gain on r_hat"),
    V::calculated_parameter("K_3").describe("Feedback gain on the heading error"),
    V::calculated_parameter("L_1").describe("Observer gain, v row, yaw-rate innovation"),
    V::calculated_parameter("L_2").describe("Observer gain, v row, heading innovation"),
    V::calculated_parameter("L_3").describe("Observer gain, r row, yaw-rate innovation"),
    V::calculated_parameter("L_4").describe("Observer gain, r row, heading innovation"),
    V::calculated_parameter("L_5").describe("Observer gain, psi row, yaw-rate innovation"),
    V::calculated_parameter("L_6").describe("Observer gain, psi row, heading innovation"),
];

pub const YAW_RATE_MEAS: Vr = vr(VARIABLES, "yaw_rate_meas");
pub const HEADING_MEAS: Vr = vr(VARIABLES, "heading_meas");
pub const PSI_REF: Vr = vr(VARIABLES, "psi_ref");
pub const DELTA_R_CMD: Vr = vr(VARIABLES, "delta_r_cmd");
pub const V_HAT: Vr = vr(VARIABLES, "v_hat");
pub const SAMPLE_TIME: Vr = vr(VARIABLES, "sample_time");
pub const DELTA_MAX: Vr = vr(VARIABLES, "delta_max");
pub const PSI_HAT_START: Vr = vr(VARIABLES, "psi_hat_start");
/// `Ac[1,1] Ac[1,2] Ac[2,1] Ac[2,2] Bc[1] Bc[2]`, contiguous.
pub const AC: Vr = vr(VARIABLES, "Ac[1,1]");
/// `Q_1..Q_3, R, W_1..W_3, V_1, V_2`, contiguous.
pub const Q_1: Vr = vr(VARIABLES, "Q_1");
/// `K_1..K_3, L_1..L_6`, contiguous.
pub const K_1: Vr = vr(VARIABLES, "K_1");

const _: () = {
    assert!(vr(VARIABLES, "Bc[2]") == AC + 5);
    assert!(vr(VARIABLES, "V_2") == Q_1 + 8);
    assert!(vr(VARIABLES, "L_6") == K_1 + 8);
    assert!(vr(VARIABLES, "psi_hat") == V_HAT + 2);
};
