//! The AuvPlant interface: the single source of its value references,
//! `modelDescription/AuvPlant.xml` and its documentation.
//!
//! SI units throughout; angles in rad, propeller speed in rpm (as every
//! source and autopilot quotes it).

use fmi2::{vr, Choice, Choices, Experiment, ModelInfo, Variable as V, Vr};

const DEG20: f64 = 0.3490658503988659;

/// Pitch beyond which zyx Euler angles are too close to their singularity:
/// `theta_start` must be inside it, and a step that reaches it is discarded.
pub const PITCH_LIMIT: f64 = 85.0 * std::f64::consts::PI / 180.0;

/// What `modelDescription.xml` says besides the variables (this table).
pub const INFO: ModelInfo = ModelInfo::new(
    "AuvPlant",
    "NPS AUV II nonlinear 6-DOF plant (Healey & Lienard 1993; MSS npsauv.m) with actuators, current, buoyancy change and sensors; SI units",
    Experiment::new(0.0, 20.0, 0.01),
).with_directional_derivatives()
.with_model_exchange();

/// The crossflow formulations (`crossflow`; an Enumeration in FMI 3.0).
pub const CROSSFLOW_CHOICES: Choices = Choices {
    name: "Crossflow",
    items: &[
        Choice::new(
            1,
            "mss",
            "MSS rectangle rule, 11 strips, (w + x q) in the pitch term",
        ),
        Choice::new(2, "gauss", "Boncal 4-point Gauss quadrature, (w - x q)"),
    ],
};

/// The rigid-body sign conventions (`rigid_body_signs`; an Enumeration in FMI 3.0).
pub const RIGID_BODY_SIGN_CHOICES: Choices = Choices {
    name: "RigidBodySigns",
    items: &[
        Choice::new(1, "mss", "As MSS npsauv.m (2024)"),
        Choice::new(
            2,
            "dtnsrdc",
            "DTNSRDC / seed 000 signs of the heave Coriolis and (Iz-Ix)pr terms",
        ),
    ],
};

#[rustfmt::skip]
pub const VARIABLES: &[V] = &[
    // Inputs (held constant over a communication step).
    V::input("delta_r_cmd", 0.0).unit("rad").describe("Rudder command; positive turns to port (r < 0)"),
    V::input("delta_s_cmd", 0.0).unit("rad").describe("Stern plane command; positive pitches nose down and dives"),
    V::input("delta_bp_cmd", 0.0).unit("rad").describe("Port bow plane command"),
    V::input("delta_bs_cmd", 0.0).unit("rad").describe("Starboard bow plane command"),
    V::input("n_cmd", 1500.0).unit("rpm").describe("Propeller speed command"),
    V::input("buoyancy_change", 0.0).unit("N").describe("Added buoyancy dB (seed 000's sixth control); positive = lighter"),
    V::input("current_speed", 0.0).unit("m/s").min(0.0).describe("Horizontal ocean current speed"),
    V::input("current_direction", 0.0).unit("rad").describe("Direction the current flows towards, NED (0 = north)"),
    V::input("current_w", 0.0).unit("m/s").describe("Vertical current, positive down"),
    // States.
    V::state("u").unit("m/s").describe("Surge velocity (BODY)"),
    V::state("v").unit("m/s").describe("Sway velocity (BODY)"),
    V::state("w").unit("m/s").describe("Heave velocity (BODY)"),
    V::state("p").unit("rad/s").describe("Roll rate"),
    V::state("q").unit("rad/s").describe("Pitch rate"),
    V::state("r").unit("rad/s").describe("Yaw rate"),
    V::state("x").unit("m").describe("North position (NED)"),
    V::state("y").unit("m").describe("East position (NED)"),
    V::state("z").unit("m").describe("Down position (NED): depth"),
    V::state("phi").unit("rad").describe("Roll angle"),
    V::state("theta").unit("rad").describe("Pitch angle, positive nose up"),
    V::state("psi").unit("rad").describe("Heading (yaw angle)"),
    V::state("delta_r").unit("rad").describe("Rudder position"),
    V::state("delta_s").unit("rad").describe("Stern plane position"),
    V::state("delta_bp").unit("rad").describe("Port bow plane position"),
    V::state("delta_bs").unit("rad").describe("Starboard bow plane position"),
    V::state("n").unit("rpm").describe("Propeller speed"),
    // Derived outputs, functions of the states only (no direct feedthrough from the inputs).
    V::output("U", &["u", "v", "w"]).unit("m/s").describe("Speed through the ground, sqrt(u^2 + v^2 + w^2)"),
    V::output("depth_meas", &["z"]).unit("m").describe("Depth cell: z + bias + noise"),
    V::output("pitch_meas", &["theta"]).unit("rad").describe("Pitch sensor: theta + bias + noise"),
    V::output("pitch_rate_meas", &["q"]).unit("rad/s").describe("Pitch-rate gyro: q + bias + noise"),
    V::output("heading_meas", &["psi"]).unit("rad").describe("Compass: psi + bias + noise"),
    V::output("yaw_rate_meas", &["r"]).unit("rad/s").describe("Yaw-rate gyro: r + bias + noise"),
    // State derivatives, for linearization through directional derivatives.
    V::derivative("der(u)", "u").unit("m/s2"),
    V::derivative("der(v)", "v").unit("m/s2"),
    V::derivative("der(w)", "w").unit("m/s2"),
    V::derivative("der(p)", "p").unit("rad/s2"),
    V::derivative("der(q)", "q").unit("rad/s2"),
    V::derivative("der(r)", "r").unit("rad/s2"),
    V::derivative("der(x)", "x").unit("m/s"),
    V::derivative("der(y)", "y").unit("m/s"),
    V::derivative("der(z)", "z").unit("m/s"),
    V::derivative("der(phi)", "phi").unit("rad/s"),
    V::derivative("der(theta)", "theta").unit("rad/s"),
    V::derivative("der(psi)", "psi").unit("rad/s"),
    V::derivative("der(delta_r)", "delta_r").unit("rad/s"),
    V::derivative("der(delta_s)", "delta_s").unit("rad/s"),
    V::derivative("der(delta_bp)", "delta_bp").unit("rad/s"),
    V::derivative("der(delta_bs)", "delta_bs").unit("rad/s"),
    V::derivative("der(n)", "n").unit("rpm/s"),
    // Initial state.
    V::parameter("u_start", 1.885).unit("m/s").describe("Initial surge; 1.885 m/s is steady flight at 1500 rpm"),
    V::parameter("x_start", 0.0).unit("m").describe("Initial north position"),
    V::parameter("y_start", 0.0).unit("m").describe("Initial east position"),
    V::parameter("z_start", 0.0).unit("m").describe("Initial depth"),
    V::parameter("phi_start", 0.0).unit("rad").describe("Initial roll"),
    V::parameter("theta_start", 0.0).unit("rad").inside(-PITCH_LIMIT, PITCH_LIMIT).describe("Initial pitch"),
    V::parameter("psi_start", 0.0).unit("rad").describe("Initial heading"),
    // Vehicle and actuators.
    V::parameter("rho", 1025.0).unit("kg/m3").positive().describe("Water density (MSS 1025; seed 002 uses 1000)"),
    V::parameter("delta_r_max", DEG20).unit("rad").positive().describe("Rudder stop (MSS 20 deg; Boncal 0.6 rad)"),
    V::parameter("delta_s_max", DEG20).unit("rad").positive().describe("Stern plane stop"),
    V::parameter("delta_b_max", DEG20).unit("rad").positive().describe("Bow plane stop (port and starboard)"),
    V::parameter("n_max", 1500.0).unit("rpm").positive().describe("Propeller speed limit"),
    V::parameter("actuator_time_constant", 0.1).unit("s").positive().describe("First-order lag of every actuator"),
    V::parameter("internal_step", 0.01).unit("s").min(crate::MIN_INTERNAL_STEP).describe("Largest RK4 step inside a communication step; ≥ 1e-6 s; at most 100000 sub-steps per step"),
    V::parameter_integer("crossflow", 1).one_of(&[1, 2]).choices(&CROSSFLOW_CHOICES).describe("Crossflow integral: 1 = MSS rectangle rule (w + xq), 2 = Boncal 4-point Gauss (w - xq)"),
    V::parameter_integer("rigid_body_signs", 1).one_of(&[1, 2]).choices(&RIGID_BODY_SIGN_CHOICES).describe("1 = as MSS npsauv.m (2024); 2 = DTNSRDC/seed 000 signs of the heave Coriolis and (Iz-Ix)pr terms"),
    // Sensors.
    V::parameter("depth_bias", 0.0).unit("m").describe("Depth cell bias"),
    V::parameter("depth_noise", 0.0).unit("m").min(0.0).describe("Depth cell white-noise standard deviation"),
    V::parameter("pitch_bias", 0.0).unit("rad").describe("Pitch sensor bias"),
    V::parameter("pitch_noise", 0.0).unit("rad").min(0.0).describe("Pitch sensor noise standard deviation"),
    V::parameter("pitch_rate_bias", 0.0).unit("rad/s").describe("Pitch-rate gyro bias"),
    V::parameter("pitch_rate_noise", 0.0).unit("rad/s").min(0.0).describe("Pitch-rate gyro noise standard deviation"),
    V::parameter("heading_bias", 0.0).unit("rad").describe("Compass bias"),
    V::parameter("heading_noise", 0.0).unit("rad").min(0.0).describe("Compass noise standard deviation"),
    V::parameter("yaw_rate_bias", 0.0).unit("rad/s").describe("Yaw-rate gyro bias"),
    V::parameter("yaw_rate_noise", 0.0).unit("rad/s").min(0.0).describe("Yaw-rate gyro noise standard deviation"),
    V::parameter_integer("noise_seed", 1).describe("Seed of the sensor noise generator: equal seeds give equal runs"),
    V::parameter("sensor_period", 0.0).unit("s").domain(fmi2::Domain::zero_or_at_least(fmi2::sampling::MIN_SAMPLE_TIME)).describe("Sensor noise is drawn anew every sensor_period from the start time and held in between (time events in Model Exchange); 0: at every communication point (Model Exchange: drawn once, at initialization)"),
];

/// First input; the nine inputs are contiguous in table order.
pub const DELTA_R_CMD: Vr = vr(VARIABLES, "delta_r_cmd");
pub const N_INPUTS: usize = 9;
/// First state; the 17 states are contiguous, in `npsauv::ix` order.
pub const U: Vr = vr(VARIABLES, "u");
pub const SPEED: Vr = vr(VARIABLES, "U");
pub const DEPTH_MEAS: Vr = vr(VARIABLES, "depth_meas");
/// First state derivative, contiguous like the states.
pub const DER_U: Vr = vr(VARIABLES, "der(u)");
pub const RHO: Vr = vr(VARIABLES, "rho");
pub const DELTA_R_MAX: Vr = vr(VARIABLES, "delta_r_max");
pub const DELTA_S_MAX: Vr = vr(VARIABLES, "delta_s_max");
pub const DELTA_B_MAX: Vr = vr(VARIABLES, "delta_b_max");
pub const N_MAX: Vr = vr(VARIABLES, "n_max");
pub const ACTUATOR_TIME_CONSTANT: Vr = vr(VARIABLES, "actuator_time_constant");
pub const INTERNAL_STEP: Vr = vr(VARIABLES, "internal_step");
pub const CROSSFLOW: Vr = vr(VARIABLES, "crossflow");
pub const RIGID_BODY_SIGNS: Vr = vr(VARIABLES, "rigid_body_signs");
pub const DEPTH_BIAS: Vr = vr(VARIABLES, "depth_bias");
pub const NOISE_SEED: Vr = vr(VARIABLES, "noise_seed");
pub const SENSOR_PERIOD: Vr = vr(VARIABLES, "sensor_period");

/// Initial-state parameters, each with the state it sets.
pub const STARTS: [(Vr, usize); 7] = [
    (vr(VARIABLES, "u_start"), npsauv::ix::U),
    (vr(VARIABLES, "x_start"), npsauv::ix::X),
    (vr(VARIABLES, "y_start"), npsauv::ix::Y),
    (vr(VARIABLES, "z_start"), npsauv::ix::Z),
    (vr(VARIABLES, "phi_start"), npsauv::ix::PHI),
    (vr(VARIABLES, "theta_start"), npsauv::ix::THETA),
    (vr(VARIABLES, "psi_start"), npsauv::ix::PSI),
];

/// The state each sensor output measures, in output order from `DEPTH_MEAS`;
/// its bias and noise parameters are the pair at `DEPTH_BIAS + 2k`.
pub const SENSOR_STATES: [usize; 5] = [
    npsauv::ix::Z,
    npsauv::ix::THETA,
    npsauv::ix::Q,
    npsauv::ix::PSI,
    npsauv::ix::R,
];
