//! `auv-cosim design pid|lqg|mfc`: the options of each design as the command line spells them
//! (flags, help, defaults). What each design does with them, and what it prints, is
//! [`crate::design`] in the core; the LQG defaults are its [`LqgArgs::default`].

use super::parse_setting;
use crate::design::{lqg, lqg::LqgArgs, mfc, mfc::MfcArgs, pid};
use anyhow::Result;
use auv_design::autopilot::pid::Spec;
use clap::{Args, Subcommand};

#[derive(Subcommand)]
pub enum DesignCommand {
    /// PidAutopilot gains for AuvPlant from its linearization (seed 002 structure).
    Pid(PidOptions),
    /// LqgAutopilot (depth) and HeadingAutopilot gains from the AuvPlant's linearization.
    Lqg(LqgOptions),
    /// ModelFollowingAutopilot (seed 000): composite Riccati residual, closed-loop poles, gains.
    Mfc(MfcOptions),
}

/// Run one design subcommand and print its TOML.
pub fn run(cmd: DesignCommand) -> Result<()> {
    let text = match cmd {
        DesignCommand::Pid(o) => {
            let spec = o.spec();
            let (_, d) = pid::design(&spec)?;
            pid::render(&spec, &d)
        }
        DesignCommand::Lqg(o) => {
            let args = o.args();
            lqg::render(&args, &lqg::design(&args)?)
        }
        DesignCommand::Mfc(o) => {
            let args = o.args();
            mfc::render(&args, &mfc::design(&args)?)
        }
    };
    print!("{text}");
    Ok(())
}

/// Options of `auv-cosim design pid`.
#[derive(Args, Debug, Clone)]
pub struct PidOptions {
    /// Surge speed of the operating point [m/s] (1.885 = 1500 rpm).
    #[arg(long, allow_negative_numbers = true, default_value_t = 1.885)]
    pub speed: f64,
    /// Pitch loop natural frequency ω [rad/s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.8)]
    pub pitch_bandwidth: f64,
    /// Heading loop natural frequency ω [rad/s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.4)]
    pub heading_bandwidth: f64,
    /// Damping ratio ζ of the dominant pair (both loops).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.9)]
    pub damping: f64,
    /// Integral pole at −p·ω (both loops).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.2)]
    pub integral_ratio: f64,
    /// Derivative filter N = filter_ratio·ω.
    #[arg(long, allow_negative_numbers = true, default_value_t = 10.0)]
    pub filter_ratio: f64,
    /// Outer depth pole this many times slower than the pitch loop's ω.
    #[arg(long, allow_negative_numbers = true, default_value_t = 4.0)]
    pub depth_ratio: f64,
    /// Controller sample time [s] printed for the FMU.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.05)]
    pub sample_time: f64,
}

impl PidOptions {
    fn spec(&self) -> Spec {
        Spec {
            speed: self.speed,
            pitch_bandwidth: self.pitch_bandwidth,
            heading_bandwidth: self.heading_bandwidth,
            damping: self.damping,
            integral_ratio: self.integral_ratio,
            filter_ratio: self.filter_ratio,
            depth_ratio: self.depth_ratio,
            sample_time: self.sample_time,
        }
    }
}

/// Options of `auv-cosim design lqg`.
#[derive(Args, Debug, Clone)]
pub struct LqgOptions {
    /// Surge speed of the operating point [m/s].
    #[arg(long, allow_negative_numbers = true, default_value_t = LqgArgs::default().speed)]
    pub speed: f64,
    /// Sample time of both autopilots [s].
    #[arg(long, allow_negative_numbers = true, default_value_t = LqgArgs::default().sample_time)]
    pub sample_time: f64,
    /// LQR state weights on q, θ, z (SI).
    #[arg(long, allow_hyphen_values = true, value_delimiter = ',', default_values_t = LqgArgs::default().q)]
    pub q: Vec<f64>,
    /// LQR control weight.
    #[arg(long, allow_negative_numbers = true, default_value_t = LqgArgs::default().r)]
    pub r: f64,
    /// Observer poles (q, θ, z, disturbance), discrete.
    #[arg(long, allow_hyphen_values = true, value_delimiter = ',', default_values_t = LqgArgs::default().poles)]
    pub poles: Vec<f64>,
    /// `truncate` (drop w, as seed 001) or `residualize` (quasi-steady heave; with the default
    /// observer poles this limit-cycles on the nonlinear plant).
    #[arg(long, default_value_t = LqgArgs::default().reduction)]
    pub reduction: String,
    /// Heading LQR weights on v, r, ψ.
    #[arg(long, allow_hyphen_values = true, value_delimiter = ',', default_values_t = LqgArgs::default().heading_q)]
    pub heading_q: Vec<f64>,
    /// Heading LQR rudder weight.
    #[arg(long, allow_negative_numbers = true, default_value_t = LqgArgs::default().heading_r)]
    pub heading_r: f64,
}

impl LqgOptions {
    fn args(self) -> LqgArgs {
        LqgArgs {
            speed: self.speed,
            sample_time: self.sample_time,
            q: self.q,
            r: self.r,
            poles: self.poles,
            reduction: self.reduction,
            heading_q: self.heading_q,
            heading_r: self.heading_r,
        }
    }
}

/// Options of `auv-cosim design mfc`.
#[derive(Args, Debug, Clone)]
pub struct MfcOptions {
    /// Speed of the model and the gains [m/s] (1.8288 = 6 ft/s).
    #[arg(long, default_value_t = 1.8288)]
    pub speed: f64,
    /// What R penalizes: 1 = u_p (seed 000 eq. 4.25), 2 = u_p − u_m.
    #[arg(long, default_value_t = 1)]
    pub control_penalty: i32,
    /// Set another FMU parameter first (repeatable), e.g. --set q_z=100.
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_setting)]
    pub settings: Vec<(String, f64)>,
}

impl MfcOptions {
    fn args(self) -> MfcArgs {
        MfcArgs {
            speed: self.speed,
            control_penalty: self.control_penalty,
            settings: self.settings,
        }
    }
}
