//! The importer's `fmi2CallbackLogger` as a [`LogSink`].

use std::ffi::CString;

use fmi_sys::fmi2 as sys;

use crate::fmu::log::{LogCategory, LogLevel, LogSink};

/// Logger callback, its environment pointer and the instance name, copied at instantiation
/// (the importer's `fmi2CallbackFunctions` struct need not outlive `fmi2Instantiate`).
pub(crate) struct CallbackSink {
    logger: sys::fmi2CallbackLogger,
    env: sys::fmi2ComponentEnvironment,
    instance_name: CString,
}

// SAFETY: FMI 2.0 lets the importer call an instance from any thread (one at a time); the
// callback and its environment pointer are the importer's and are used under the same rule.
unsafe impl Send for CallbackSink {}

impl CallbackSink {
    pub(crate) fn new(functions: &sys::fmi2CallbackFunctions, instance_name: &str) -> Self {
        CallbackSink {
            logger: functions.logger,
            env: functions.componentEnvironment,
            instance_name: to_cstring(instance_name),
        }
    }
}

/// A C string of `s`, with interior NUL bytes shown as `\0` instead of truncating.
pub(crate) fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

pub(crate) fn category_cstr(c: LogCategory) -> &'static std::ffi::CStr {
    match c {
        LogCategory::Events => c"logEvents",
        LogCategory::Warnings => c"logWarnings",
        LogCategory::Errors => c"logErrors",
        LogCategory::All => c"logAll",
    }
}

pub(crate) fn status_of(level: LogLevel) -> sys::fmi2Status {
    match level {
        LogLevel::Ok => sys::fmi2Status_fmi2OK,
        LogLevel::Warning => sys::fmi2Status_fmi2Warning,
        LogLevel::Discard => sys::fmi2Status_fmi2Discard,
        LogLevel::Error => sys::fmi2Status_fmi2Error,
        LogLevel::Fatal => sys::fmi2Status_fmi2Fatal,
    }
}

impl LogSink for CallbackSink {
    fn emit(&self, level: LogLevel, category: LogCategory, message: &str) {
        let Some(logger) = self.logger else { return };
        let msg = to_cstring(message);
        // SAFETY: the importer gave this callback for this instance; every string is a valid
        // NUL-terminated C string living until the call returns; the message is an argument
        // of the constant format "%s", so '%' in user text is never interpreted.
        unsafe {
            logger(
                self.env,
                self.instance_name.as_ptr(),
                status_of(level),
                category_cstr(category).as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }
}
