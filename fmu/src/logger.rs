//! Log messages to the importer through its `fmi2CallbackLogger`.

use std::ffi::CString;

use crate::types::{CallbackFunctions, Status};

/// The importer's logger with the instance's name.
#[derive(Debug, Clone)]
pub struct Logger {
    callbacks: CallbackFunctions,
    instance: CString,
    /// Debug logging (`loggingOn`, `fmi2SetDebugLogging`): events are logged only when on;
    /// errors always.
    pub debug: bool,
}

/// A C string of `text` (an interior NUL becomes a space).
fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

impl Logger {
    /// A logger through `callbacks` for instance `instance`.
    pub fn new(callbacks: CallbackFunctions, instance: &str, debug: bool) -> Self {
        Self {
            callbacks,
            instance: c_string(instance),
            debug,
        }
    }

    /// Sends `message` with `status` under `category` (a `%` is doubled: the importer reads
    /// the message as a printf format).
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let (category, message) = (c_string(category), c_string(&message.replace('%', "%%")));
        // SAFETY: the importer's logger with the arguments of `fmi2CallbackLogger`; the
        // strings outlive the call.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.instance.as_ptr(),
                status as i32,
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }

    /// Logs an error (`logStatusError`) and returns `fmi2Error`.
    pub fn error(&self, message: &str) -> Status {
        self.log(Status::Error, "logStatusError", message);
        Status::Error
    }
}
