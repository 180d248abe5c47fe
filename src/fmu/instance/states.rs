//! The FMI 2.0 Co-Simulation call-sequence state machine: the states, the allowed states per
//! function (the standard's state table), and the check and error routing of every call.

use std::fmt;

use super::{err, FmiResult, Instance};
use crate::fmu::log::{LogCategory, LogLevel, ModelLog};
use crate::fmu::model::ModelError;

/// States of the FMI 2.0 Co-Simulation state machine. `StepInProgress` and `StepCanceled` are
/// never entered (steps are synchronous) but named so that messages can list them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl FmiState {
    pub(super) fn to_byte(self) -> u8 {
        self as u8
    }
    pub(super) fn from_byte(b: u8) -> Option<Self> {
        use FmiState::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepInProgress,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            Fatal,
        ]
        .get(b as usize)
        .copied()
    }
}

impl fmt::Display for FmiState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            FmiState::Instantiated => "instantiated",
            FmiState::InitializationMode => "initializationMode",
            FmiState::StepComplete => "stepComplete",
            FmiState::StepInProgress => "stepInProgress",
            FmiState::StepFailed => "stepFailed",
            FmiState::StepCanceled => "stepCanceled",
            FmiState::Terminated => "terminated",
            FmiState::Error => "error",
            FmiState::Fatal => "fatal",
        };
        f.write_str(s)
    }
}

use FmiState as S;

// Allowed states per function (FMI 2.0 CS state table).
pub(super) const ANY_BUT_FATAL: &[S] = &[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
];
pub(super) const FREE_LIKE: &[S] =
    &[S::Instantiated, S::InitializationMode, S::StepComplete, S::StepFailed, S::StepCanceled, S::Terminated, S::Error];
pub(super) const GET: &[S] =
    &[S::InitializationMode, S::StepComplete, S::StepFailed, S::StepCanceled, S::Terminated, S::Error];
pub(super) const SET: &[S] = &[S::Instantiated, S::InitializationMode, S::StepComplete];
pub(super) const TERMINATE: &[S] = &[S::StepComplete, S::StepFailed];
pub(super) const STATUS: &[S] = &[S::StepComplete, S::StepInProgress, S::StepFailed, S::Terminated];
pub(super) const SET_INPUT_DER: &[S] = &[S::Instantiated, S::InitializationMode, S::StepComplete];
pub(super) const GET_OUTPUT_DER: &[S] = &[S::StepComplete, S::StepFailed, S::StepCanceled, S::Terminated, S::Error];

impl Instance {
    /// Log `e` (prefixed with the function's name) and move to the state FMI 2.0 prescribes
    /// after it. Every error path goes here; the returned error carries the logged text.
    pub fn fail(&mut self, function: &str, e: ModelError) -> ModelError {
        let text = format!("{function}: {}", e.message());
        let text = self.spell(&text).into_owned();
        let (level, next, e) = match e {
            ModelError::Discard(_) => (LogLevel::Discard, None, ModelError::Discard(text)),
            ModelError::Error(_) => (LogLevel::Error, Some(S::Error), ModelError::Error(text)),
            ModelError::Fatal(_) => (LogLevel::Fatal, Some(S::Fatal), ModelError::Fatal(text)),
        };
        let category = LogCategory::Errors;
        self.logger.log(level, category, e.message());
        if let Some(s) = next {
            if !matches!(self.state, S::Error | S::Fatal) {
                self.before_error = self.state;
            }
            if self.state != S::Fatal {
                self.state = s;
            }
        }
        e
    }

    fn allowed(&self, states: &[FmiState]) -> FmiResult {
        if states.contains(&self.state) {
            return Ok(());
        }
        let list: Vec<String> = states.iter().map(|s| s.to_string()).collect();
        err(format!("not allowed in state {}; allowed in: {}", self.state, list.join(", ")))
    }

    /// Run `f` after the state check, routing every error through [`Instance::fail`].
    pub(super) fn call<T>(
        &mut self,
        function: &str,
        states: &[FmiState],
        f: impl FnOnce(&mut Self) -> FmiResult<T>,
    ) -> FmiResult<T> {
        let r = self.allowed(states).and_then(|()| f(self));
        r.map_err(|e| self.fail(function, e))
    }
}
