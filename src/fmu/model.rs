//! The trait a model implements to become an FMU, and what the FMI layer hands it.

use std::path::Path;

use super::log::ModelLog;
use super::state::{StateReader, StateWriter};
use super::variables::VariableTable;

/// Why a call failed: the one error type of the FMI layer and of its models. It becomes
/// `fmi2Discard` / `fmi2Error` / `fmi2Fatal` once, at the C boundary. The message says what was
/// expected and what was received.
///
/// Which to use (the README's "Errors at the boundary" lists every cause):
/// - [`ModelError::Discard`]: a step could not be completed although every argument was valid
///   (the integration diverged, the step asks for more work than one call may do). The
///   instance is rolled back to the start of the step and intact; `fmi2GetRealStatus
///   (fmi2LastSuccessfulTime)` tells where it stands.
/// - [`ModelError::Error`]: a bad argument, value, file or call sequence. Nothing was changed;
///   the instance needs `fmi2SetFMUstate` or `fmi2Reset` to go on (FMI 2.0 §2.1.3).
/// - [`ModelError::Fatal`]: a bug of this library (a table that does not match its model).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    #[error("{0}")]
    Discard(String),
    #[error("{0}")]
    Error(String),
    #[error("{0}")]
    Fatal(String),
}

impl ModelError {
    /// Shorthand for [`ModelError::Error`].
    pub fn error(message: impl Into<String>) -> Self {
        ModelError::Error(message.into())
    }
    /// The message.
    pub fn message(&self) -> &str {
        match self {
            ModelError::Discard(m) | ModelError::Error(m) | ModelError::Fatal(m) => m,
        }
    }
}

/// `<DefaultExperiment>` of modelDescription.xml.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// What modelDescription.xml says about the model as a whole.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInfo {
    /// `modelName` and `modelIdentifier` (the name of the shared library in the .fmu).
    pub name: &'static str,
    pub description: &'static str,
    pub default_experiment: DefaultExperiment,
    /// Data the model carries that the document does not show (the servicer's embedded URDF),
    /// hashed into the GUID with the document: a binary built for another arm has another GUID.
    pub embedded: &'static str,
}

/// What a model gets at instantiation.
pub struct InstantiateContext<'a> {
    /// The `instanceName` given by the importer.
    pub instance_name: &'a str,
    /// The FMU's `resources/` folder, from `fmuResourceLocation` (None if not given or not a
    /// local `file:` URI).
    pub resource_dir: Option<&'a Path>,
    pub log: &'a dyn ModelLog,
}

/// What a model gets when a saved FMU state is restored into it.
pub struct RestoreContext<'a> {
    /// The state was saved after `fmi2ExitInitializationMode` (the model had been initialized).
    pub initialized: bool,
    /// Time of the saved state, and the experiment's start time (s).
    pub time: f64,
    pub start_time: f64,
    pub log: &'a dyn ModelLog,
}

/// A model that the generic FMI 2.0 Co-Simulation layer can export.
///
/// The layer owns the call sequence, value-reference checks, type, range and finiteness checks
/// of every value set, time bookkeeping, logging and FMU states; the model only computes. Its
/// life: `instantiate` → start values of the table applied through the setters → (sets) →
/// `enter_initialization` → (sets/gets) → `exit_initialization` → (`do_step`, sets, gets)*.
/// `fmi2Reset` instantiates it anew. Before any get that follows a set, the layer calls
/// `update_outputs`; `exit_initialization` and `do_step` must leave the outputs current.
///
/// FMU states: the layer saves the value of every parameter and input itself, from the table,
/// and restores a state into a fresh instance by setting those values through the same checks
/// as `fmi2Set*`, as if they had been set one by one. The model saves and loads only what the
/// values do not hold (integrated states, held controller values, …).
pub trait FmuModel: Sized + Send + 'static {
    /// The one table of variables: the only place the model declares its interface, with
    /// start values computed by code where needed. Built once per library load and shared by
    /// every instance ([`super::registry::table_of`]), so it must be deterministic: the same
    /// table whenever it is built.
    fn variables() -> VariableTable<Self>;

    /// Create the model. Values it sets are overwritten by the table's start values.
    fn instantiate(ctx: &InstantiateContext<'_>) -> Result<Self, ModelError>;

    /// A new instance into which a saved FMU state is restored: like `instantiate`, but it may
    /// reuse what this instance has already read and parsed (files it loaded). Default:
    /// `instantiate`.
    fn fresh(&self, ctx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        Self::instantiate(ctx)
    }

    /// `fmi2EnterInitializationMode`: parameters with `initial="exact"` have their values.
    fn enter_initialization(&mut self, _time: f64, _log: &dyn ModelLog) -> Result<(), ModelError> {
        Ok(())
    }

    /// `fmi2ExitInitializationMode` at `time`: all parameters and inputs are set.
    fn exit_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError>;

    /// Recompute the outputs at `time` after values were set (default: nothing to do, for
    /// models whose getters compute on the fly).
    fn update_outputs(&mut self, _time: f64, _log: &dyn ModelLog) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advance from `time` to `time + step` (`step ≥ 0`, finite; checked by the layer).
    fn do_step(&mut self, time: f64, step: f64, log: &dyn ModelLog) -> Result<(), ModelError>;

    /// The model's finest time step (s), e.g. the integration step of a fixed-step model, once
    /// initialized; `None` for a closed-form model. The layer accepts a communication point a
    /// small fraction of it off the expected time, and refuses times too large to resolve it.
    fn time_step(&self) -> Option<f64> {
        None
    }

    /// Append what determines the future of this instance beyond the values of its parameters
    /// and inputs (which the layer saves): integrated states, held controller values, …
    fn save_state(&self, out: &mut StateWriter);

    /// Restore what `save_state` wrote, into a fresh instance whose parameters and inputs
    /// already hold the saved values. Check everything: the bytes may be forged.
    fn load_state(&mut self, input: &mut StateReader<'_>, ctx: &RestoreContext<'_>) -> Result<(), ModelError>;
}
