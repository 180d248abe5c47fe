//! The trait a model implements to become an FMU, and what the FMI layer hands it.

use std::path::Path;

use super::log::ModelLog;
use super::state::{StateReader, StateWriter};
use super::variables::VariableTable;

/// Why a model call failed; mapped to `fmi2Discard` / `fmi2Error` / `fmi2Fatal` once, at the
/// C boundary. The message says what was expected and what was received.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The step could not be completed as asked; the instance can go on (`fmi2Discard`).
    #[error("{0}")]
    Discard(String),
    /// This instance cannot go on (`fmi2Error`); reset, restore a state, or free it.
    #[error("{0}")]
    Error(String),
    /// This instance is corrupted beyond repair (`fmi2Fatal`).
    #[error("{0}")]
    Fatal(String),
}

impl ModelError {
    /// Shorthand for [`ModelError::Error`].
    pub fn error(message: impl Into<String>) -> Self {
        ModelError::Error(message.into())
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

/// A model that the generic FMI 2.0 Co-Simulation layer can export.
///
/// The layer owns the call sequence, value-reference checks, range and finiteness checks of
/// inputs, time bookkeeping, logging and state envelopes; the model only computes. Its life:
/// `instantiate` → start values of the table applied through the setters → (sets) →
/// `enter_initialization` → (sets/gets) → `exit_initialization` → (`do_step`, sets, gets)*.
/// `fmi2Reset` instantiates it anew. Before any get that follows a set, the layer calls
/// `update_outputs`; `exit_initialization` and `do_step` must leave the outputs current.
pub trait FmuModel: Sized + Send + 'static {
    /// The one table of variables: the only place the model declares its interface, with
    /// start values computed by code where needed. Built at each instantiation and reset (and
    /// by tools), so keep it cheap (milliseconds) and deterministic.
    fn variables() -> VariableTable<Self>;

    /// Create the model. Values it sets are overwritten by the table's start values.
    fn instantiate(ctx: &InstantiateContext<'_>) -> Result<Self, ModelError>;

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

    /// Append everything that determines the future of this instance (parameters, inputs,
    /// states, held controller values …) to `out`.
    fn save_state(&self, out: &mut StateWriter);

    /// Restore what `save_state` wrote. The layer has checked the envelope (magic, version,
    /// model, length, checksum); the model checks its own content.
    fn load_state(&mut self, input: &mut StateReader<'_>) -> Result<(), ModelError>;
}
