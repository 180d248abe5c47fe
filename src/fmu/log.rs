//! Logging of models and of the FMI layer, with the FMI log categories.

/// The log categories declared in modelDescription.xml (`<LogCategories>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogCategory {
    Events,
    Warnings,
    Errors,
    All,
}

impl LogCategory {
    pub const ALL: [LogCategory; 4] =
        [LogCategory::Events, LogCategory::Warnings, LogCategory::Errors, LogCategory::All];

    pub fn name(self) -> &'static str {
        match self {
            LogCategory::Events => "logEvents",
            LogCategory::Warnings => "logWarnings",
            LogCategory::Errors => "logErrors",
            LogCategory::All => "logAll",
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            LogCategory::Events => "Initialization, steps, resets, state save and restore",
            LogCategory::Warnings => "Conditions that do not stop the simulation",
            LogCategory::Errors => "Errors: illegal calls, bad arguments, failed steps",
            LogCategory::All => "Every message",
        }
    }
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// Severity of a message, mapped to the `fmi2Status` passed to the logger.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogLevel {
    Ok,
    Warning,
    /// A step that could not be completed (the call returns fmi2Discard).
    Discard,
    Error,
    Fatal,
}

/// What a model logs through.
pub trait ModelLog {
    fn log(&self, level: LogLevel, category: LogCategory, message: &str);
}

impl dyn ModelLog + '_ {
    pub fn event(&self, message: &str) {
        self.log(LogLevel::Ok, LogCategory::Events, message);
    }
    pub fn warning(&self, message: &str) {
        self.log(LogLevel::Warning, LogCategory::Warnings, message);
    }
    pub fn error(&self, message: &str) {
        self.log(LogLevel::Error, LogCategory::Errors, message);
    }
}

/// Where messages finally go (the importer's callback, or a test's vector).
pub trait LogSink: Send {
    fn emit(&self, level: LogLevel, category: LogCategory, message: &str);
}

/// A sink that drops everything (no callback given).
pub struct NullSink;
impl LogSink for NullSink {
    fn emit(&self, _: LogLevel, _: LogCategory, _: &str) {}
}

/// The per-instance filter of `fmi2SetDebugLogging` in front of a sink.
///
/// With debug logging off (the default unless `loggingOn` is true at instantiation) errors and
/// warnings still reach the importer: a user must learn why a call failed. With it on, every
/// category is on. `fmi2SetDebugLogging` with a list of categories switches just those.
pub struct Logger {
    sink: Box<dyn LogSink>,
    enabled: u8,
}

impl Logger {
    pub fn new(sink: Box<dyn LogSink>, logging_on: bool) -> Self {
        let mut l = Logger { sink, enabled: 0 };
        l.set_all(logging_on);
        l
    }

    /// `fmi2SetDebugLogging` with `nCategories = 0`.
    pub fn set_all(&mut self, on: bool) {
        self.enabled = if on {
            LogCategory::ALL.iter().map(|c| c.bit()).sum()
        } else {
            LogCategory::Errors.bit() | LogCategory::Warnings.bit()
        };
    }

    /// `fmi2SetDebugLogging` with categories: switches the known ones and returns the names it
    /// does not know (the caller warns about them; FMI lets an FMU ignore them).
    pub fn set_categories<'a>(&mut self, on: bool, names: &[&'a str]) -> Vec<&'a str> {
        let mut bits = 0;
        let mut unknown = Vec::new();
        for n in names {
            match LogCategory::from_name(n) {
                Some(c) => bits |= c.bit(),
                None => unknown.push(*n),
            }
        }
        if on {
            self.enabled |= bits;
        } else {
            self.enabled &= !bits;
        }
        unknown
    }

    pub fn is_enabled(&self, category: LogCategory) -> bool {
        self.enabled & (category.bit() | LogCategory::All.bit()) != 0
    }
}

impl ModelLog for Logger {
    fn log(&self, level: LogLevel, category: LogCategory, message: &str) {
        if self.is_enabled(category) {
            self.sink.emit(level, category, message);
        }
    }
}

/// A [`ModelLog`] that drops everything (for internal calls that must not log).
pub struct NullLog;
impl ModelLog for NullLog {
    fn log(&self, _: LogLevel, _: LogCategory, _: &str) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    #[derive(Clone, Default)]
    struct Collect(Arc<Mutex<Vec<(LogLevel, &'static str, String)>>>);
    impl LogSink for Collect {
        fn emit(&self, level: LogLevel, category: LogCategory, message: &str) {
            self.0.lock().unwrap().push((level, category.name(), message.to_string()));
        }
    }

    #[test]
    fn filtering_follows_set_debug_logging() {
        let c = Collect::default();
        let mut l = Logger::new(Box::new(c.clone()), false);
        let log: &dyn ModelLog = &l;
        log.event("e1");
        log.warning("w1");
        log.error("x1");
        assert_eq!(c.0.lock().unwrap().iter().map(|m| m.2.as_str()).collect::<Vec<_>>(), ["w1", "x1"]);
        assert!(l.set_categories(true, &["logEvents"]).is_empty());
        let log: &dyn ModelLog = &l;
        log.event("e2");
        assert_eq!(c.0.lock().unwrap().last().unwrap().1, "logEvents");
        assert!(l.set_categories(false, &["logEvents", "logWarnings", "logErrors"]).is_empty());
        let n = c.0.lock().unwrap().len();
        let log: &dyn ModelLog = &l;
        log.error("dropped");
        assert_eq!(c.0.lock().unwrap().len(), n);
        assert!(l.set_categories(true, &["logAll"]).is_empty());
        let log: &dyn ModelLog = &l;
        log.event("e3");
        assert_eq!(c.0.lock().unwrap().len(), n + 1);
        let before = l.enabled;
        assert_eq!(l.set_categories(true, &["logNothing", "logEvents"]), ["logNothing"]);
        assert_eq!(l.enabled, before | LogCategory::Events.bit(), "the known category is still switched");
    }
}
