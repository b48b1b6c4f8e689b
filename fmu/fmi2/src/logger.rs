//! Messages to the importer's logger callback, with the declared categories.

use crate::description::LOG_CATEGORIES;
use crate::types::{CallbackLogger, ComponentEnvironment, Status};
use std::ffi::{c_char, c_int, CString};

/// `fmi3LogMessageCallback`: FMI 3.0's logger, a plain C function (no instance name, no
/// printf formatting).
pub type LogMessage =
    unsafe extern "C" fn(ComponentEnvironment, c_int, *const c_char, *const c_char);

/// The importer's callback, of the FMI version it instantiated with.
#[derive(Clone, Copy)]
enum Sink {
    /// `fmi2CallbackLogger`: printf-style, so `%` is escaped.
    Fmi2(CallbackLogger),
    /// `fmi3LogMessageCallback`: the message as it is.
    Fmi3(LogMessage),
}

/// The importer's callback plus which categories it asked for.
pub struct Logger {
    callback: Option<Sink>,
    environment: ComponentEnvironment,
    instance_name: CString,
    /// Debug logging (fmi2SetDebugLogging / loggingOn), per category.
    enabled: [bool; LOG_CATEGORIES.len()],
}

/// Longest message passed on, in bytes; longer ones are cut at a character.
const MAX_MESSAGE: usize = 2000;

fn category_index(name: &str) -> Option<usize> {
    LOG_CATEGORIES.iter().position(|c| c.0 == name)
}

impl Logger {
    /// A logger for an FMI 2.0 instance (`fmi2CallbackFunctions.logger`).
    pub fn new(
        callback: Option<CallbackLogger>,
        environment: ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self::with_sink(
            callback.map(Sink::Fmi2),
            environment,
            instance_name,
            logging_on,
        )
    }

    /// A logger for an FMI 3.0 instance (the `logMessage` argument of `fmi3Instantiate*`).
    pub fn fmi3(
        callback: Option<LogMessage>,
        environment: ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self::with_sink(
            callback.map(Sink::Fmi3),
            environment,
            instance_name,
            logging_on,
        )
    }

    fn with_sink(
        callback: Option<Sink>,
        environment: ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            environment,
            instance_name: CString::new(instance_name.replace('\0', "")).unwrap_or_default(),
            enabled: [logging_on; LOG_CATEGORIES.len()],
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// fmi2SetDebugLogging: no categories means all of them.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; LOG_CATEGORIES.len()];
            return Ok(());
        }
        for c in categories {
            let i = category_index(c).ok_or_else(|| format!("unknown log category {c:?}"))?;
            if c == "logAll" {
                self.enabled = [on; LOG_CATEGORIES.len()];
            } else {
                self.enabled[i] = on;
            }
        }
        Ok(())
    }

    /// Statuses worse than OK are always reported (an importer needs the
    /// reason for an error even with debug logging off); `logEvents` only
    /// when asked for.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let wanted = match status {
            Status::Ok | Status::Pending => {
                category_index(category).is_some_and(|i| self.enabled[i])
            }
            _ => true,
        };
        if !wanted {
            return;
        }
        let Some(callback) = self.callback else {
            return;
        };
        // An FMI 2.0 callback formats printf-style: escape '%'; drop NULs; cap length.
        let mut text = message.replace('\0', "");
        if matches!(callback, Sink::Fmi2(_)) {
            text = text.replace('%', "%%");
        }
        if text.len() > MAX_MESSAGE {
            let mut cut = MAX_MESSAGE;
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            text.truncate(cut);
        }
        let (Ok(msg), Ok(cat)) = (CString::new(text), CString::new(category)) else {
            return;
        };
        // SAFETY: the importer gave us this callback for this environment;
        // every pointer passed is a valid NUL-terminated string for the call.
        unsafe {
            match callback {
                Sink::Fmi2(f) => f(
                    self.environment,
                    self.instance_name.as_ptr(),
                    status as i32,
                    cat.as_ptr(),
                    msg.as_ptr(),
                ),
                Sink::Fmi3(f) => f(self.environment, status as i32, cat.as_ptr(), msg.as_ptr()),
            }
        };
    }

    pub fn event(&self, message: &str) {
        self.log(Status::Ok, "logEvents", message);
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, "logStatusError", message);
    }
}
