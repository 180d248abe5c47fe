//! The importer's `fmi3LogMessageCallback` as a [`LogSink`].

use fmi_sys::fmi3 as sys;

use crate::fmi2::callback::{category_cstr, status_of, to_cstring};
use crate::fmu::log::{LogCategory, LogLevel, LogSink};

/// The callback and its environment pointer, copied at instantiation.
pub(crate) struct MessageSink {
    log: sys::fmi3LogMessageCallback,
    env: sys::fmi3InstanceEnvironment,
}

// SAFETY: FMI 3.0 lets the importer call an instance from any thread (one at a time); the
// callback and its environment pointer are the importer's and are used under the same rule.
unsafe impl Send for MessageSink {}

impl MessageSink {
    pub(crate) fn new(log: sys::fmi3LogMessageCallback, env: sys::fmi3InstanceEnvironment) -> Self {
        MessageSink { log, env }
    }
}

impl LogSink for MessageSink {
    fn emit(&self, level: LogLevel, category: LogCategory, message: &str) {
        let Some(log) = self.log else { return };
        let msg = to_cstring(message);
        // SAFETY: the importer gave this callback for this instance; both strings are valid
        // NUL-terminated C strings living until the call returns (FMI 3.0 passes the message as
        // text, not as a format).
        unsafe {
            log(self.env, status_of(level), category_cstr(category).as_ptr(), msg.as_ptr());
        }
    }
}
