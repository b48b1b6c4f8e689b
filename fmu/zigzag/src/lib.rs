//! The `ZigzagPilot` FMU: the switching logic of the ITTC zigzag manoeuvre (recommended
//! procedure 7.5-04-02-01), as an autopilot of its own.
//!
//! From steady straight flight, at the execute the command goes to `+δ` (the side that turns the
//! angle towards `first_direction`); when the angle has changed by `+ψ` from its value at the
//! execute, the command reverses to `−δ` (first reversal); when it has changed by `−ψ`, back to
//! `+δ` (second reversal); and so on. The angle is the heading for a rudder zigzag and the pitch
//! for a stern-plane (vertical) zigzag: which one is a matter of the connections alone.
//!
//! `command_sign` is the sign of the angle's response to a positive command, so that "+δ" turns
//! the angle the way `first_direction` says: AuvPlant's positive rudder turns to port (ψ
//! decreases) and its positive stern plane pitches nose down (θ decreases), both −1.
//!
//! **Timing.** The pilot decides at each communication point `t` from the angle held over the
//! step `[t, t + h)`, and its outputs show the decision from `t + h` on: one communication step
//! of delay, and no direct feedthrough (outputs `dependencies=""`), so no algebraic loop with the
//! plant. The execute is the first communication point at or after `execute_time`, and the
//! angle's reference is its value at the point before it.

pub mod variables;

use auv_numerics::angle::wrap;
use fmi2::{Logger, Model, ModelInfo, Reader, Step, Store, Variable, Writer};
use variables::*;

/// Where the manoeuvre is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Zigzag {
    /// Commands given so far (0: before the execute).
    pub executes: u32,
    /// The angle at the execute.
    pub reference: f64,
    /// The last angle read minus `reference`, wrapped to (−π, π].
    pub change: f64,
}

impl Zigzag {
    const BEFORE: Zigzag = Zigzag {
        executes: 0,
        reference: 0.0,
        change: 0.0,
    };

    /// +1 while the deflection turns the angle towards `first_direction`, −1 after an odd
    /// number of reversals.
    fn side(&self) -> f64 {
        if self.executes % 2 == 1 {
            1.0
        } else {
            -1.0
        }
    }

    /// The decision at a communication point: the execute once `execute_due`, then a reversal
    /// whenever the angle change (towards `first_direction`) reaches the check angle on the
    /// side the deflection is turning it.
    pub fn decide(&mut self, angle: f64, execute_due: bool, first_direction: f64, check: f64) {
        if self.executes == 0 {
            if execute_due {
                self.executes = 1;
                self.reference = angle;
            }
            return;
        }
        self.change = wrap(angle - self.reference);
        if self.side() * first_direction * self.change >= check {
            self.executes += 1;
        }
    }
}

#[derive(Clone, Debug)]
pub struct ZigzagPilot {
    zigzag: Zigzag,
}

impl ZigzagPilot {
    fn publish(&self, store: &mut Store) {
        let z = &self.zigzag;
        let command = if z.executes == 0 {
            0.0
        } else {
            let sign = f64::from(store.integer(COMMAND_SIGN) * store.integer(FIRST_DIRECTION));
            sign * z.side() * store.real(DEFLECTION)
        };
        store.set_real(COMMAND, command);
        store.set_real(ANGLE_CHANGE, z.change);
        store.set_real(EXECUTES, f64::from(z.executes));
    }
}

impl Model for ZigzagPilot {
    const INFO: ModelInfo = INFO;
    const VARIABLES: &'static [Variable] = VARIABLES;
    const STATE_VERSION: u32 = 1;

    fn new(_store: &Store) -> Self {
        ZigzagPilot {
            zigzag: Zigzag::BEFORE,
        }
    }

    fn initialize(&mut self, store: &mut Store, _: &Logger) -> Result<(), String> {
        self.zigzag = Zigzag::BEFORE;
        self.publish(store);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, log: &Logger) -> Result<Step, String> {
        let end = t + h;
        let execute = store.real(EXECUTE_TIME);
        let due = end >= execute - 1e-9 * end.abs().max(1.0);
        let before = self.zigzag.executes;
        self.zigzag.decide(
            store.real(ANGLE),
            due,
            f64::from(store.integer(FIRST_DIRECTION)),
            store.real(CHECK_ANGLE),
        );
        if self.zigzag.executes != before {
            log.event(&format!(
                "ZigzagPilot: command {} at t = {end} (angle change {:.6} rad)",
                self.zigzag.executes, self.zigzag.change
            ));
        }
        self.publish(store);
        Ok(Step::Done)
    }

    fn save(&self, out: &mut Writer) {
        let z = &self.zigzag;
        out.u32(z.executes);
        out.f64(z.reference);
        out.f64(z.change);
    }

    fn restore(&mut self, _: &Store, input: &mut Reader) -> Result<(), String> {
        let executes = input.u32()?;
        let reference = input.f64()?;
        let change = input.f64()?;
        if !reference.is_finite() || !change.is_finite() {
            return Err(format!(
                "FMU state holds a non-finite reference angle {reference} or change {change}"
            ));
        }
        self.zigzag = Zigzag {
            executes,
            reference,
            change,
        };
        Ok(())
    }
}

fmi2::export_fmu!(ZigzagPilot);
fmi3::export_fmu!(ZigzagPilot);
