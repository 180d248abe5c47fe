//! One FMU instance: the FMI 2.0 Co-Simulation call-sequence state machine, value-reference,
//! type, causality/variability, range and finiteness checks, time bookkeeping and FMU states,
//! all in safe Rust. The C layers (`crate::fmi2`, `crate::fmi3`) only turn pointers into slices
//! and statuses. An FMI 3.0 instance is the same instance with its version set
//! ([`Instance::matching_version`]): the same checks, states and stepping; what FMI 3.0 adds is in
//! `fmi3.rs` (array value references, the independent variable, fmi3DoStep's answers).
//!
//! The allowed calls per state follow the state table of the FMI 2.0.4 standard for
//! Co-Simulation (§4.2.4, as the Modelica Reference-FMUs encode it). A function returning
//! `fmi2Error` leaves the instance in state `Error` (standard §2.1.3): from there only getters,
//! `fmi2SetFMUstate`, `fmi2Reset` and `fmi2FreeInstance` help.
//!
//! One job per file:
//! - `mod.rs`: the [`Instance`] itself, its instantiation (`fmi2Instantiate`) and accessors;
//! - `states.rs`: the call-sequence state machine: [`FmiState`], the allowed states per
//!   function, and the state check and error routing every call goes through;
//! - `common.rs`: the common functions (debug logging, experiment set-up, initialization,
//!   terminate, reset);
//! - `values.rs`: `fmi2Get*`/`fmi2Set*` with their value-reference, type, causality,
//!   variability, range and finiteness checks;
//! - `step.rs`: time bookkeeping and stepping (`fmi2DoStep`, the status functions, the
//!   unsupported capabilities);
//! - `fmu_state.rs`: FMU states (get, set, free, serialize, deserialize), [`Snapshot`];
//! - `fmi3.rs`: the FMI 3.0 getters and setters by array value reference, and the version's
//!   names in messages.

mod common;
mod fmi3;
mod fmu_state;
mod states;
mod step;
mod values;

pub use fmu_state::{Snapshot, StateHandle};
pub use states::FmiState;

use std::collections::BTreeMap;
use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;

use super::fmi3_layout::Fmi3Description;
use super::log::{LogCategory, LogLevel, LogSink, Logger, ModelLog};
use super::model::{InstantiateContext, ModelError};
use super::registry::{unknown_token, DynModel, ModelEntry};
use super::resource::{resource_dir_from_path, resource_dir_from_uri};
use super::variables::{FmiVersion, TableMeta};

use FmiState as S;

/// The result of an FMI call: [`ModelError`] is the one error type of the layer and its models.
pub type FmiResult<T = ()> = Result<T, ModelError>;

fn err<T>(message: String) -> FmiResult<T> {
    Err(ModelError::Error(message))
}

/// One instance of one model.
pub struct Instance {
    entry: &'static ModelEntry,
    version: FmiVersion,
    meta: Arc<TableMeta>,
    /// The FMI 3.0 layout (array value references) of an FMI 3.0 instance.
    fmi3: Option<Arc<Fmi3Description>>,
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
    /// when `guid` is `None`); each candidate's table is built once per library load.
    pub fn matching(
        models: &'static [ModelEntry],
        guid: Option<&str>,
        name: &str,
        resource_location: Option<&str>,
        sink: Box<dyn LogSink>,
        logging_on: bool,
    ) -> Result<Self, String> {
        Self::matching_version(FmiVersion::Fmi2, models, guid, name, resource_location, sink, logging_on)
    }

    /// [`Instance::matching`] for FMI `version`: `token` is the GUID (FMI 2.0) or the
    /// instantiation token (FMI 3.0), `resource_location` the `fmuResourceLocation` URI (FMI 2.0)
    /// or the native `resourcePath` (FMI 3.0).
    pub fn matching_version(
        version: FmiVersion,
        models: &'static [ModelEntry],
        token: Option<&str>,
        name: &str,
        resource_location: Option<&str>,
        sink: Box<dyn LogSink>,
        logging_on: bool,
    ) -> Result<Self, String> {
        let logger = Logger::new(sink, logging_on);
        let log: &dyn ModelLog = &logger;
        type Parse = fn(&str) -> Result<PathBuf, String>;
        let (argument, parse): (&str, Parse) = match version {
            FmiVersion::Fmi2 => ("fmuResourceLocation", resource_dir_from_uri),
            FmiVersion::Fmi3 => ("resourcePath", resource_dir_from_path),
        };
        let resource_dir = match resource_location {
            None | Some("") => None,
            Some(location) => match parse(location) {
                Ok(p) => Some(p),
                Err(e) => {
                    log.warning(&format!("{argument} ignored: {e}"));
                    None
                }
            },
        };
        let mut found = None;
        for entry in models {
            let created = Self::create_model(entry, None, version, token, name, resource_dir.as_deref(), log)
                .map_err(|e| format!("{} could not be instantiated: {}", entry.name, e.message()))?;
            if let Some(model) = created {
                found = Some((entry, model));
                break;
            }
        }
        let (entry, model) = found.ok_or_else(|| unknown_token(models, version, token.unwrap_or("")))?;
        let meta = Arc::clone(model.meta());
        if meta.info.name != entry.name {
            return Err(format!("model entry {} has a table named {}", entry.name, meta.info.name));
        }
        let fmi3 = (version == FmiVersion::Fmi3).then(|| (entry.fmi3)());
        let inst = Instance {
            entry,
            version,
            meta,
            fmi3,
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
            None => match version {
                FmiVersion::Fmi2 => "no resources folder (fmuResourceLocation not given or not a local file: URI)",
                FmiVersion::Fmi3 => "no resources folder (resourcePath not given or not an absolute path)",
            }
            .to_string(),
        };
        let token = match &inst.fmi3 {
            Some(d) => format!("FMI 3.0, instantiation token {}", d.token),
            None => format!("GUID {}", inst.meta.guid),
        };
        inst.event(&format!("instantiated {} \"{}\" ({token}), {resources}", inst.meta.info.name, inst.name));
        Ok(inst)
    }

    /// Instantiate the model (anew, or as a fresh copy of `template` sharing its table and what
    /// it loaded, for a state restore) and apply the table's start values through its setters.
    fn create_model(
        entry: &'static ModelEntry,
        template: Option<&dyn DynModel>,
        version: FmiVersion,
        guid: Option<&str>,
        name: &str,
        resource_dir: Option<&std::path::Path>,
        log: &dyn ModelLog,
    ) -> FmiResult<Option<Box<dyn DynModel>>> {
        let ctx = InstantiateContext { instance_name: name, resource_dir, log };
        let mut model = match template {
            Some(t) => t.fresh(&ctx)?,
            None => match (entry.instantiate)(&ctx, version, guid)? {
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
        Self::create_model(self.entry, template, self.version, None, &self.name, self.resource_dir.as_deref(), log)?
            .ok_or_else(|| ModelError::Fatal("the model entry gave no model (registry bug)".into()))
    }

    /// The FMI version this instance serves.
    pub fn version(&self) -> FmiVersion {
        self.version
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
}
