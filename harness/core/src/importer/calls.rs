//! What the in-process instances of FMI 2.0 and FMI 3.0 do alike around each FMI call.
//!
//! Both versions number their statuses alike (FMI 3.0 only lacks Pending), log through a
//! [`LoggerEnv`] that knows the instance's name and the FMU's last message, and move through the
//! same states of the FMI state machine when a call fails. So the status check, the error that
//! names the call, the absence of an optional function and the state a failed call leaves
//! behind are written once here, in [`Calls`], which each version's `Instance` owns; what is left
//! in `fmi3.rs` and `mod.rs` is only the C call each function makes.

use super::{Failure, FmiError};
use crate::logger::LoggerEnv;
use fmi2_schema::{InvalidStatus, Status};
use std::ffi::{c_int, c_void};

/// Where an in-process instance is in the FMI state machine: what its drop may still call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum InstanceState {
    Instantiated,
    Initialization,
    Stepping,
    /// fmi2DoStep returned Pending: only fmi2CancelStep may follow (then fmi2FreeInstance).
    /// FMI 3.0 has no Pending, so its instances never get here.
    StepInProgress,
    Terminated,
    Failed,
    /// A call returned Fatal: FMI allows no further call on any instance of the FMU.
    Fatal,
}

/// The FMI version of an instance, as far as its statuses differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Statuses {
    /// `fmi2Status`, with Pending (an asynchronous step).
    Fmi2,
    /// `fmi3Status`: the same numbers without Pending, which is then no status at all.
    Fmi3,
}

/// The logger and state of one in-process instance, which every call's result goes through.
pub(super) struct Calls {
    /// Boxed: its address is the environment pointer the FMU keeps.
    pub env: Box<LoggerEnv>,
    pub state: InstanceState,
    statuses: Statuses,
}

impl Calls {
    /// A freshly instantiated `name`'s, logging every message when `debug_logging`.
    pub fn new(name: &str, debug_logging: bool, statuses: Statuses) -> Self {
        Self {
            env: LoggerEnv::new(name, debug_logging),
            state: InstanceState::Instantiated,
            statuses,
        }
    }

    /// The environment pointer the FMU passes back to the logger callback.
    pub fn env_ptr(&self) -> *mut c_void {
        &*self.env as *const LoggerEnv as *mut c_void
    }

    /// The instance's name, as it logs under it.
    pub fn name(&self) -> &str {
        &self.env.instance
    }

    /// `call` failed with `failure`; the error quotes (and so clears) the FMU's last message.
    pub fn error(&self, call: &'static str, failure: Failure) -> FmiError {
        FmiError {
            instance: self.env.instance.clone(),
            call,
            failure,
            message: self.env.take_last_message(),
        }
    }

    /// The status `raw` of `call` as a result: OK passes, Warning is printed with the FMU's
    /// message and passes too; anything else is the error, and leaves the instance Failed,
    /// Fatal or with a step in progress (a Discard leaves it as it was).
    pub fn check(&mut self, call: &'static str, raw: c_int) -> Result<Status, FmiError> {
        let failure = match Status::from_raw(raw) {
            Ok(Status::Ok) => return Ok(Status::Ok),
            Ok(Status::Warning) => {
                let m = self.env.take_last_message();
                crate::stderr::say(format_args!(
                    "warning: instance '{}': {call} returned Warning{}",
                    self.env.instance,
                    m.map(|m| format!(": {m}")).unwrap_or_default()
                ));
                return Ok(Status::Warning);
            }
            Ok(Status::Pending) if self.statuses == Statuses::Fmi3 => {
                Failure::Invalid(InvalidStatus(raw))
            }
            Ok(s) => Failure::Returned(s),
            Err(e) => Failure::Invalid(e),
        };
        match failure {
            Failure::Returned(Status::Discard) => {}
            Failure::Returned(Status::Pending) => self.state = InstanceState::StepInProgress,
            Failure::Returned(Status::Fatal) => self.state = InstanceState::Fatal,
            _ => self.state = InstanceState::Failed,
        }
        Err(self.error(call, failure))
    }

    /// [`Calls::check`], and on success the instance is in state `next`.
    pub fn check_into(
        &mut self,
        call: &'static str,
        raw: c_int,
        next: InstanceState,
    ) -> Result<Status, FmiError> {
        let s = self.check(call, raw)?;
        self.state = next;
        Ok(s)
    }

    /// An optional function, or the error that names it.
    pub fn optional<F>(&self, f: Option<F>, call: &'static str) -> Result<F, FmiError> {
        f.ok_or_else(|| self.error(call, Failure::Missing))
    }

    /// Call the optional function `f` named `call` with `invoke`, and check its status.
    pub fn call_optional<F>(
        &mut self,
        f: Option<F>,
        call: &'static str,
        invoke: impl FnOnce(F) -> c_int,
    ) -> Result<Status, FmiError> {
        let f = self.optional(f, call)?;
        let raw = invoke(f);
        self.check(call, raw)
    }
}
