//! One FMU instance: the FMI 2.0 Co-Simulation call-sequence state machine, value-reference,
//! type, causality/variability, range and finiteness checks, time bookkeeping and FMU states,
//! all in safe Rust. The C layer (`crate::fmi2`) only turns pointers into slices and statuses.
//!
//! The allowed calls per state follow the state table of the FMI 2.0.4 standard for
//! Co-Simulation (§4.2.4, as the Modelica Reference-FMUs encode it). A function returning
//! `fmi2Error` leaves the instance in state `Error` (standard §2.1.3): from there only getters,
//! `fmi2SetFMUstate`, `fmi2Reset` and `fmi2FreeInstance` help.

use std::collections::BTreeMap;
use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;

use super::log::{LogCategory, LogLevel, LogSink, Logger, ModelLog, NullLog};
use super::model::{InstantiateContext, ModelError, RestoreContext};
use super::registry::{unknown_guid, DynModel, ModelEntry};
use super::resource::resource_dir_from_uri;
use super::state::{self, StateReader, StateWriter};
use super::variables::{Causality, Initial, ScalarVariable, TableMeta, Value, VarType, Variability};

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
    fn to_byte(self) -> u8 {
        self as u8
    }
    fn from_byte(b: u8) -> Option<Self> {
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
const ANY_BUT_FATAL: &[S] = &[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
];
const FREE_LIKE: &[S] =
    &[S::Instantiated, S::InitializationMode, S::StepComplete, S::StepFailed, S::StepCanceled, S::Terminated, S::Error];
const GET: &[S] = &[S::InitializationMode, S::StepComplete, S::StepFailed, S::StepCanceled, S::Terminated, S::Error];
const SET: &[S] = &[S::Instantiated, S::InitializationMode, S::StepComplete];
const TERMINATE: &[S] = &[S::StepComplete, S::StepFailed];
const STATUS: &[S] = &[S::StepComplete, S::StepInProgress, S::StepFailed, S::Terminated];
const SET_INPUT_DER: &[S] = &[S::Instantiated, S::InitializationMode, S::StepComplete];
const GET_OUTPUT_DER: &[S] = &[S::StepComplete, S::StepFailed, S::StepCanceled, S::Terminated, S::Error];

/// The result of an FMI call: [`ModelError`] is the one error type of the layer and its models.
pub type FmiResult<T = ()> = Result<T, ModelError>;

fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u', 'A', 'E', 'I', 'O', 'U']) {
        "an"
    } else {
        "a"
    }
}

fn err<T>(message: String) -> FmiResult<T> {
    Err(ModelError::Error(message))
}

/// A saved FMU state (`fmi2FMUstate` points at one of these; only the instance dereferences it).
#[derive(Debug)]
pub struct Snapshot {
    bytes: Vec<u8>,
}

/// An opaque handle of a [`Snapshot`] owned by an instance (its address).
pub type StateHandle = usize;

/// A communication point may be off the expected time by this many units in the last place
/// (masters compute times as t₀ + n·h or by accumulation; both round within a few ulps).
const TIME_ULPS: f64 = 16.0;
/// ... and by this fraction of the model's time step (or this many seconds for a closed-form
/// model), whichever is larger. A master whose times cannot resolve half a model step is refused.
const TIME_STEP_FRACTION: f64 = 1e-6;
const TIME_ABS: f64 = 1e-12;

/// One instance of one model.
pub struct Instance {
    entry: &'static ModelEntry,
    meta: Arc<TableMeta>,
    name: String,
    resource_dir: Option<PathBuf>,
    logger: Logger,
    model: Box<dyn DynModel>,
    state: FmiState,
    /// The state before the call that moved the instance into `Error` (what a state saved in
    /// `Error` records: the failing call changed nothing else).
    before_error: FmiState,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    dirty: bool,
    snapshots: BTreeMap<StateHandle, Box<Snapshot>>,
}

impl fmt::Debug for Instance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Instance")
            .field("model", &self.meta.info.name)
            .field("name", &self.name)
            .field("state", &self.state)
            .field("time", &self.time)
            .finish()
    }
}

impl Instance {
    /// `fmi2Instantiate` for a Co-Simulation instance of `entry`. `resource_location` is the raw
    /// `fmuResourceLocation`. Errors are messages for the logger (the C layer returns NULL).
    pub fn new(
        entry: &'static ModelEntry,
        name: &str,
        resource_location: Option<&str>,
        sink: Box<dyn LogSink>,
        logging_on: bool,
    ) -> Result<Self, String> {
        Self::matching(std::slice::from_ref(entry), None, name, resource_location, sink, logging_on)
    }

    /// `fmi2Instantiate` of the model among `models` whose GUID is `guid` (the first of them
    /// when `guid` is `None`); each candidate's table is built once.
    pub fn matching(
        models: &'static [ModelEntry],
        guid: Option<&str>,
        name: &str,
        resource_location: Option<&str>,
        sink: Box<dyn LogSink>,
        logging_on: bool,
    ) -> Result<Self, String> {
        let logger = Logger::new(sink, logging_on);
        let log: &dyn ModelLog = &logger;
        let resource_dir = match resource_location {
            None | Some("") => None,
            Some(uri) => match resource_dir_from_uri(uri) {
                Ok(p) => Some(p),
                Err(e) => {
                    log.warning(&format!("fmuResourceLocation ignored: {e}"));
                    None
                }
            },
        };
        let mut found = None;
        for entry in models {
            let created = Self::create_model(entry, None, guid, name, resource_dir.as_deref(), log)
                .map_err(|e| format!("{} could not be instantiated: {}", entry.name, e.message()))?;
            if let Some(model) = created {
                found = Some((entry, model));
                break;
            }
        }
        let (entry, model) = found.ok_or_else(|| unknown_guid(models, guid.unwrap_or("")))?;
        let meta = Arc::clone(model.meta());
        if meta.info.name != entry.name {
            return Err(format!("model entry {} has a table named {}", entry.name, meta.info.name));
        }
        let inst = Instance {
            entry,
            meta,
            name: name.to_string(),
            resource_dir,
            logger,
            model,
            state: S::Instantiated,
            before_error: S::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            dirty: true,
            snapshots: BTreeMap::new(),
        };
        let resources = match &inst.resource_dir {
            Some(dir) => format!("resources in {}", dir.display()),
            None => "no resources folder (fmuResourceLocation not given or not a local file: URI)".to_string(),
        };
        inst.event(&format!(
            "instantiated {} \"{}\" (GUID {}), {resources}",
            inst.meta.info.name, inst.name, inst.meta.guid
        ));
        Ok(inst)
    }

    /// Instantiate the model (anew, or as a fresh copy of `template` sharing its table and what
    /// it loaded, for a state restore) and apply the table's start values through its setters.
    fn create_model(
        entry: &'static ModelEntry,
        template: Option<&dyn DynModel>,
        guid: Option<&str>,
        name: &str,
        resource_dir: Option<&std::path::Path>,
        log: &dyn ModelLog,
    ) -> FmiResult<Option<Box<dyn DynModel>>> {
        let ctx = InstantiateContext { instance_name: name, resource_dir, log };
        let mut model = match template {
            Some(t) => t.fresh(&ctx)?,
            None => match (entry.instantiate)(&ctx, guid)? {
                Some(m) => m,
                None => return Ok(None),
            },
        };
        let meta = Arc::clone(model.meta());
        for (i, v) in meta.variables.iter().enumerate() {
            let Some(start) = &v.start else { continue };
            if !v.settable {
                continue;
            }
            match model.set(i, start) {
                Some(Ok(())) => {}
                Some(Err(e)) => {
                    return Err(ModelError::Fatal(format!("start value of `{}` refused: {e} (table bug)", v.name)))
                }
                None => return Err(ModelError::Fatal(format!("`{}` has no setter (table bug)", v.name))),
            }
        }
        Ok(Some(model))
    }

    /// [`Instance::create_model`] of this instance's own model, anew or from its template.
    fn recreate(&self, template: Option<&dyn DynModel>, log: &dyn ModelLog) -> FmiResult<Box<dyn DynModel>> {
        Self::create_model(self.entry, template, None, &self.name, self.resource_dir.as_deref(), log)?
            .ok_or_else(|| ModelError::Fatal("the model entry gave no model (registry bug)".into()))
    }

    pub fn state(&self) -> FmiState {
        self.state
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn model_name(&self) -> &'static str {
        self.meta.info.name
    }
    pub fn instance_name(&self) -> &str {
        &self.name
    }
    pub fn log(&self) -> &dyn ModelLog {
        &self.logger
    }

    fn event(&self, message: &str) {
        self.logger.log(LogLevel::Ok, LogCategory::Events, message);
    }

    /// Log `e` (prefixed with the function's name) and move to the state FMI 2.0 prescribes
    /// after it. Every error path goes here; the returned error carries the logged text.
    pub fn fail(&mut self, function: &str, e: ModelError) -> ModelError {
        let text = format!("{function}: {}", e.message());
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
    fn call<T>(
        &mut self,
        function: &str,
        states: &[FmiState],
        f: impl FnOnce(&mut Self) -> FmiResult<T>,
    ) -> FmiResult<T> {
        let r = self.allowed(states).and_then(|()| f(self));
        r.map_err(|e| self.fail(function, e))
    }

    // ----- common functions -------------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> FmiResult {
        self.call("fmi2SetDebugLogging", ANY_BUT_FATAL, |s| {
            if categories.is_empty() {
                s.logger.set_all(on);
            } else {
                for unknown in s.logger.set_categories(on, categories) {
                    s.logger.log(
                        LogLevel::Warning,
                        LogCategory::Warnings,
                        &format!(
                            "fmi2SetDebugLogging: unknown log category \"{unknown}\" ignored; the categories are {}",
                            LogCategory::ALL.map(|c| c.name()).join(", ")
                        ),
                    );
                }
            }
            Ok(())
        })
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> FmiResult {
        self.call("fmi2SetupExperiment", &[S::Instantiated], |s| {
            if !start.is_finite() {
                return err(format!("startTime must be finite, received {start}"));
            }
            if let Some(t) = tolerance {
                if !(t.is_finite() && t > 0.0) {
                    return err(format!("tolerance must be finite and > 0, received {t}"));
                }
            }
            if let Some(e) = stop {
                if !(e.is_finite() && e >= start) {
                    return err(format!("stopTime must be finite and >= startTime = {start}, received {e}"));
                }
            }
            s.start_time = start;
            s.time = start;
            s.last_successful_time = start;
            s.stop_time = stop;
            let stop = stop.map_or("none".to_string(), |e| e.to_string());
            let tolerance = tolerance.map_or("none".to_string(), |t| format!("{t} (unused: fixed-step model)"));
            s.event(&format!("setup experiment: start {start} s, stop {stop}, tolerance {tolerance}"));
            Ok(())
        })
    }

    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.call("fmi2EnterInitializationMode", &[S::Instantiated], |s| {
            let t = s.time;
            s.model.enter_initialization(t, &s.logger)?;
            s.state = S::InitializationMode;
            s.dirty = true;
            s.event("entered initialization mode");
            Ok(())
        })
    }

    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        self.call("fmi2ExitInitializationMode", &[S::InitializationMode], |s| {
            let t = s.time;
            s.model.exit_initialization(t, &s.logger)?;
            s.state = S::StepComplete;
            s.dirty = false;
            s.event(&format!("exited initialization mode at t = {t}"));
            Ok(())
        })
    }

    pub fn terminate(&mut self) -> FmiResult {
        self.call("fmi2Terminate", TERMINATE, |s| {
            s.state = S::Terminated;
            s.event(&format!("terminated at t = {}", s.time));
            Ok(())
        })
    }

    pub fn reset(&mut self) -> FmiResult {
        self.call("fmi2Reset", FREE_LIKE, |s| {
            // Anew (files are read again: fmi2Reset starts a new run).
            let model = s.recreate(None, &s.logger)?;
            s.model = model;
            s.state = S::Instantiated;
            s.before_error = S::Instantiated;
            s.time = 0.0;
            s.start_time = 0.0;
            s.stop_time = None;
            s.last_successful_time = 0.0;
            s.dirty = true;
            s.event("reset to the state after instantiation");
            Ok(())
        })
    }

    // ----- getters and setters ----------------------------------------------------------------

    /// The scalar behind `vr`, checked against the expected type.
    fn scalar(&self, vr: u32, ty: VarType) -> FmiResult<(usize, &ScalarVariable)> {
        let meta = &*self.meta;
        match meta.by_vr(vr) {
            None => err(format!(
                "unknown value reference {vr}: {} has value references 0..{}",
                meta.info.name,
                meta.variables.len().saturating_sub(1)
            )),
            Some(v) if v.var_type != ty => err(format!(
                "value reference {vr} is `{}`, {} {}, not {} {}",
                v.name,
                article(v.var_type.as_str()),
                v.var_type.as_str(),
                article(ty.as_str()),
                ty.as_str()
            )),
            Some(v) => Ok((vr as usize, v)),
        }
    }

    fn ensure_outputs(&mut self) -> FmiResult {
        if self.dirty && self.state != S::Error {
            let t = self.time;
            self.model.update_outputs(t, &self.logger)?;
            self.dirty = false;
        }
        Ok(())
    }

    fn check_lengths(nvr: usize, nvalues: usize) -> FmiResult {
        if nvr != nvalues {
            return err(format!("{nvr} value references but {nvalues} values"));
        }
        Ok(())
    }

    /// The typed getters: length, state and value-reference checks, then `get` per scalar.
    fn get_scalars<T: super::variables::VarValue>(
        &mut self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        out: &mut [T],
    ) -> FmiResult {
        self.call(function, GET, |s| {
            Self::check_lengths(vrs.len(), out.len())?;
            s.ensure_outputs()?;
            for (vr, o) in vrs.iter().zip(out.iter_mut()) {
                let (i, _) = s.scalar(*vr, ty)?;
                *o = s
                    .model
                    .get(i)
                    .as_ref()
                    .and_then(T::from_value)
                    .ok_or_else(|| ModelError::Fatal(format!("no {} getter for {vr} (table bug)", ty.as_str())))?;
            }
            Ok(())
        })
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        self.get_scalars("fmi2GetReal", VarType::Real, vrs, out)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        self.get_scalars("fmi2GetInteger", VarType::Integer, vrs, out)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> FmiResult {
        self.get_scalars("fmi2GetBoolean", VarType::Boolean, vrs, out)
    }

    /// Strings are appended to `out` (one per value reference).
    pub fn get_string(&mut self, vrs: &[u32], out: &mut Vec<String>) -> FmiResult {
        out.clear();
        let mut values = vec![String::new(); vrs.len()];
        self.get_scalars("fmi2GetString", VarType::String, vrs, &mut values)?;
        *out = values;
        Ok(())
    }

    /// May `v` be set in the current state? (FMI 2.0 §4.2.4, fmi2SetXXX rows.)
    fn check_settable(&self, v: &ScalarVariable) -> FmiResult {
        let kind = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            c => {
                return err(format!(
                    "`{}` is {} {}; only parameters and inputs can be set",
                    v.name,
                    article(c.as_str()),
                    c.as_str()
                ));
            }
        };
        let ok = match (self.state, v.causality) {
            (S::Instantiated, _) => true,
            (S::InitializationMode, Causality::Input) => true,
            (S::InitializationMode, _) => v.initial == Some(Initial::Exact),
            (S::StepComplete, Causality::Input) => true,
            (S::StepComplete, _) => v.variability == Variability::Tunable,
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            err(format!(
                "{kind} `{}` is {}: it can be set before fmi2ExitInitializationMode only, the instance is in state {}",
                v.name,
                v.variability.as_str(),
                self.state
            ))
        }
    }

    /// The setters: every check (state, causality, type, finiteness, range) before any value
    /// is written; then the values through the model's setters. A setter that still refuses a
    /// value gets every value of the call written before it back, so a rejected call changes
    /// nothing.
    fn set_values(&mut self, function: &str, ty: VarType, vrs: &[u32], values: Vec<Value>) -> FmiResult {
        self.call(function, SET, |s| {
            for vr in vrs {
                let (_, v) = s.scalar(*vr, ty)?;
                s.check_settable(v)?;
            }
            for (vr, x) in vrs.iter().zip(&values) {
                let v = &s.meta.variables[*vr as usize];
                v.check(x).map_err(|e| ModelError::Error(format!("{e} (value reference {vr})")))?;
            }
            let meta = Arc::clone(&s.meta);
            let mut written: Vec<(usize, Value)> = Vec::with_capacity(vrs.len());
            for (vr, x) in vrs.iter().zip(&values) {
                let i = *vr as usize;
                let old = s.model.get(i);
                match s.model.set(i, x) {
                    Some(Ok(())) => written.extend(old.map(|o| (i, o))),
                    refused => {
                        for (j, o) in written.iter().rev() {
                            let _ = s.model.set(*j, o);
                        }
                        return Err(match refused {
                            Some(Err(e)) => ModelError::Error(format!("`{}`: {e}", meta.variables[i].name)),
                            _ => ModelError::Fatal(format!("`{}` has no setter (table bug)", meta.variables[i].name)),
                        });
                    }
                }
            }
            s.dirty = true;
            Ok(())
        })
    }

    fn set_typed<T: super::variables::VarValue + Clone>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &[T],
    ) -> FmiResult {
        if vrs.len() != values.len() {
            let e = ModelError::Error(format!("{} value references but {} values", vrs.len(), values.len()));
            return Err(self.fail(function, e));
        }
        self.set_values(function, T::TYPE, vrs, values.iter().cloned().map(T::into_value).collect())
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        self.set_typed("fmi2SetReal", vrs, values)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        self.set_typed("fmi2SetInteger", vrs, values)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> FmiResult {
        self.set_typed("fmi2SetBoolean", vrs, values)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> FmiResult {
        let owned: Vec<String> = values.iter().map(|v| v.to_string()).collect();
        self.set_typed("fmi2SetString", vrs, &owned)
    }

    // ----- stepping ---------------------------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64, _no_set_state_prior: bool) -> FmiResult {
        self.call("fmi2DoStep", &[S::StepComplete], |s| {
            if !t.is_finite() || !h.is_finite() {
                return err(format!(
                    "currentCommunicationPoint and communicationStepSize must be finite, received {t} and {h}"
                ));
            }
            if h < 0.0 {
                return err(format!("communicationStepSize must be >= 0, received {h}"));
            }
            let tol = s.time_tolerance(t.abs().max((t + h).abs()))?;
            if (t - s.time).abs() > tol {
                return err(format!(
                    "currentCommunicationPoint must be the time reached by the last step, expected {}, received {t} \
                     ({:e} s off; at most {tol:e} s accepted)",
                    s.time,
                    (t - s.time).abs()
                ));
            }
            if let Some(stop) = s.stop_time {
                if t + h > stop + tol {
                    return err(format!("step to {} goes past stopTime = {stop} given in fmi2SetupExperiment", t + h));
                }
            }
            if s.logger.is_enabled(LogCategory::All) {
                s.logger.log(LogLevel::Ok, LogCategory::All, &format!("fmi2DoStep t = {t}, h = {h}"));
            }
            match s.model.do_step(t, h, &s.logger) {
                Ok(()) => {
                    s.time = t + h;
                    s.last_successful_time = s.time;
                    s.dirty = false;
                    Ok(())
                }
                Err(ModelError::Discard(m)) => {
                    s.state = S::StepFailed;
                    Err(ModelError::Discard(m))
                }
                Err(e) => Err(e),
            }
        })
    }

    /// How far a communication point may be off the expected time at magnitude `t`: a few ulps
    /// of `t`, at least a millionth of the model's time step. Refused when doubles at `t` are too
    /// coarse to resolve half a model step (e.g. a start time of 1e15 s, where they are 0.125 s
    /// apart).
    fn time_tolerance(&self, t: f64) -> FmiResult<f64> {
        let ulps = TIME_ULPS * f64::EPSILON * t.max(1.0);
        match self.model.time_step() {
            Some(step) if ulps > 0.5 * step => err(format!(
                "at t = {t:e} s doubles are {:e} s apart, too coarse for this model's time step of {step:e} s; \
                 use a start time closer to 0 (the model's clock starts at startTime anyway)",
                ulps / TIME_ULPS
            )),
            Some(step) => Ok(ulps.max(TIME_STEP_FRACTION * step)),
            None => Ok(ulps.max(TIME_ABS)),
        }
    }

    pub fn cancel_step(&mut self) -> FmiResult {
        self.call("fmi2CancelStep", &[S::StepInProgress], |_| {
            err("no asynchronous step to cancel (canRunAsynchronuously=\"false\")".into())
        })
    }

    /// `fmi2GetStatus` / `fmi2GetIntegerStatus` / `fmi2GetStringStatus`: nothing to report,
    /// since fmi2DoStep never returns fmi2Pending. Answers fmi2Discard, as the standard says.
    pub fn status_unavailable(&mut self, function: &str, kind: &str) -> FmiResult {
        self.call(function, STATUS, |_| {
            Err(ModelError::Discard(format!(
                "status {kind} is not available: fmi2DoStep is synchronous and never returns fmi2Pending"
            )))
        })
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&mut self) -> FmiResult<f64> {
        self.call("fmi2GetRealStatus", STATUS, |s| Ok(s.last_successful_time))
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: whether the slave wants the simulation to end
    /// (after a step it had to discard).
    pub fn terminated_status(&mut self) -> FmiResult<bool> {
        self.call("fmi2GetBooleanStatus", STATUS, |s| Ok(s.state == S::StepFailed))
    }

    /// The three functions of unimplemented capabilities; each says which flag tells so.
    pub fn unsupported(&mut self, function: &str, flag: &str) -> FmiResult {
        let states = match function {
            "fmi2SetRealInputDerivatives" => SET_INPUT_DER,
            "fmi2GetRealOutputDerivatives" => GET_OUTPUT_DER,
            _ => GET,
        };
        self.call(function, states, |_| err(format!("not supported: modelDescription.xml declares {flag}")))
    }

    // ----- FMU state --------------------------------------------------------------------------

    /// The FMI states a saved state may hold (a state saved in `Error` records the state before
    /// the failing call, see [`Instance::fail`]).
    const RESTORABLE: &'static [FmiState] =
        &[S::Instantiated, S::InitializationMode, S::StepComplete, S::StepFailed, S::Terminated];

    /// Layout of the payload: the FMI state and times, then the value of every parameter and
    /// input in value-reference order (each in its type's layout), then the model's part.
    fn serialize_now(&self) -> Vec<u8> {
        let mut w = StateWriter::new();
        let st = if matches!(self.state, S::Error | S::Fatal) { self.before_error } else { self.state };
        w.u8(st.to_byte());
        w.f64(self.time);
        w.f64(self.start_time);
        w.bool(self.stop_time.is_some());
        w.f64(self.stop_time.unwrap_or(0.0));
        w.f64(self.last_successful_time);
        for (i, v) in self.meta.variables.iter().enumerate() {
            if v.settable {
                // A settable scalar always has a getter: `None` cannot happen for a valid table.
                if let Some(value) = self.model.get(i) {
                    state::write_value(&mut w, &value);
                }
            }
        }
        self.model.save_state(&mut w);
        state::seal(&self.meta.guid, &w.into_bytes())
    }

    /// Restores a state into a fresh model: the saved values go through the checks of
    /// `fmi2Set*` (type, finiteness, range, the model's own setter), the model checks its part,
    /// and only a state that passes everything replaces the current one. On error nothing changed.
    fn restore(&mut self, bytes: &[u8]) -> FmiResult {
        let payload = state::open(&self.meta.guid, bytes).map_err(ModelError::Error)?;
        let mut r = StateReader::new(payload);
        let e = |m: String| ModelError::Error(format!("saved FMU state: {m}"));
        let byte = r.u8().map_err(e)?;
        let st = FmiState::from_byte(byte).filter(|st| Self::RESTORABLE.contains(st)).ok_or_else(|| {
            e(format!("FMI state {byte} cannot be restored (expected one of {:?})", Self::RESTORABLE))
        })?;
        let time = r.f64().map_err(e)?;
        let start_time = r.f64().map_err(e)?;
        let has_stop = r.bool().map_err(e)?;
        let stop = r.f64().map_err(e)?;
        let last = r.f64().map_err(e)?;
        if !(time.is_finite() && start_time.is_finite() && last.is_finite() && stop.is_finite()) {
            return Err(e(format!(
                "times must be finite, found time {time}, start {start_time}, last successful {last}, stop {stop}"
            )));
        }
        if !(start_time <= time && start_time <= last && last <= time) || (has_stop && stop < time) {
            return Err(e(format!(
                "times out of order: start {start_time} <= last successful {last} <= time {time} <= stop {} expected",
                if has_stop { stop.to_string() } else { "none".to_string() }
            )));
        }
        if st == S::Instantiated && time != start_time {
            return Err(e(format!("an instantiated state is at its start time {start_time}, found {time}")));
        }
        let log = NullLog;
        let mut model = self.recreate(Some(&*self.model), &log)?;
        let meta = Arc::clone(&self.meta);
        for (i, v) in meta.variables.iter().enumerate().filter(|(_, v)| v.settable) {
            let value = state::read_value(&mut r, v.var_type).map_err(e)?;
            v.check(&value).map_err(e)?;
            match model.set(i, &value) {
                Some(Ok(())) => {}
                Some(Err(m)) => return Err(e(format!("`{}`: {m}", v.name))),
                None => return Err(ModelError::Fatal(format!("`{}` has no setter (table bug)", v.name))),
            }
        }
        let initialized = matches!(st, S::StepComplete | S::StepFailed | S::Terminated);
        let ctx = RestoreContext { initialized, time, start_time, log: &log };
        model.load_state(&mut r, &ctx).map_err(|x| e(x.message().to_string()))?;
        r.finish().map_err(e)?;
        if initialized {
            self.time_tolerance(time.abs())?;
        }
        self.model = model;
        self.state = st;
        self.before_error = st;
        self.time = time;
        self.start_time = start_time;
        self.stop_time = has_stop.then_some(stop);
        self.last_successful_time = last;
        self.dirty = true;
        Ok(())
    }

    fn snapshot(&self, handle: StateHandle) -> FmiResult<&Snapshot> {
        self.snapshots.get(&handle).map(|b| &**b).ok_or_else(|| {
            ModelError::Error(format!("FMU state {handle:#x} was not created by this instance or was freed"))
        })
    }

    /// `fmi2GetFMUstate`: overwrite `existing` (one of ours) or create a new state.
    pub fn get_fmu_state(&mut self, existing: Option<StateHandle>) -> FmiResult<StateHandle> {
        self.call("fmi2GetFMUstate", FREE_LIKE, |s| {
            let bytes = s.serialize_now();
            match existing {
                Some(h) => {
                    let snap = s.snapshots.get_mut(&h).ok_or_else(|| {
                        ModelError::Error(format!("FMU state {h:#x} was not created by this instance or was freed"))
                    })?;
                    snap.bytes = bytes;
                    Ok(h)
                }
                None => Ok(s.insert_snapshot(bytes)),
            }
        })
    }

    fn insert_snapshot(&mut self, bytes: Vec<u8>) -> StateHandle {
        let b = Box::new(Snapshot { bytes });
        let h = &*b as *const Snapshot as usize;
        self.snapshots.insert(h, b);
        h
    }

    pub fn set_fmu_state(&mut self, handle: StateHandle) -> FmiResult {
        self.call("fmi2SetFMUstate", FREE_LIKE, |s| {
            let bytes = s.snapshot(handle)?.bytes.clone();
            s.restore(&bytes)?;
            s.event(&format!("FMU state restored at t = {}", s.time));
            Ok(())
        })
    }

    pub fn free_fmu_state(&mut self, handle: StateHandle) -> FmiResult {
        self.call("fmi2FreeFMUstate", FREE_LIKE, |s| {
            s.snapshots.remove(&handle).map(|_| ()).ok_or_else(|| {
                ModelError::Error(format!(
                    "FMU state {handle:#x} was not created by this instance or was already freed"
                ))
            })
        })
    }

    pub fn serialized_size(&mut self, handle: StateHandle) -> FmiResult<usize> {
        self.call("fmi2SerializedFMUstateSize", FREE_LIKE, |s| Ok(s.snapshot(handle)?.bytes.len()))
    }

    pub fn serialize_fmu_state(&mut self, handle: StateHandle, out: &mut [u8]) -> FmiResult {
        self.call("fmi2SerializeFMUstate", FREE_LIKE, |s| {
            let b = &s.snapshot(handle)?.bytes;
            if out.len() != b.len() {
                return err(format!(
                    "buffer size must be fmi2SerializedFMUstateSize = {} bytes, received {}",
                    b.len(),
                    out.len()
                ));
            }
            out.copy_from_slice(b);
            Ok(())
        })
    }

    /// `fmi2DeSerializeFMUstate`: check the envelope and keep the bytes as a new state.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], existing: Option<StateHandle>) -> FmiResult<StateHandle> {
        self.call("fmi2DeSerializeFMUstate", FREE_LIKE, |s| {
            state::open(&s.meta.guid, bytes).map_err(ModelError::Error)?;
            match existing {
                Some(h) => {
                    let snap = s.snapshots.get_mut(&h).ok_or_else(|| {
                        ModelError::Error(format!("FMU state {h:#x} was not created by this instance or was freed"))
                    })?;
                    snap.bytes = bytes.to_vec();
                    Ok(h)
                }
                None => Ok(s.insert_snapshot(bytes.to_vec())),
            }
        })
    }

    /// Number of live FMU states (freed with the instance).
    pub fn live_states(&self) -> usize {
        self.snapshots.len()
    }
}
