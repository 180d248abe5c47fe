//! Type erasure of [`FmuModel`]s, so that one shared library serves several models, chosen at
//! `fmi2Instantiate` by the GUID of their modelDescription.xml, or at `fmi3InstantiateCoSimulation`
//! by the instantiation token of their FMI 3.0 one.

use std::marker::PhantomData;
use std::sync::Arc;

use super::fmi3_layout::Fmi3Description;
use super::log::ModelLog;
use super::model::{FmuModel, InstantiateContext, ModelError, RestoreContext};
use super::state::{StateReader, StateWriter};
use super::variables::{FmiVersion, TableMeta, Value, VariableTable};

/// A model behind a pointer: table-driven accessors by scalar index plus the model's calls.
/// `get` and `set` return `None` when there is no scalar at `index` or it has no setter (the
/// instance checks before, so that would be a bug of the table).
pub trait DynModel: Send {
    fn meta(&self) -> &Arc<TableMeta>;
    /// The value of scalar `index` (of the scalar's type).
    fn get(&self, index: usize) -> Option<Value>;
    /// Writes `value` (already checked against the scalar's declaration) through its setter,
    /// which may still refuse it with a message.
    fn set(&mut self, index: usize, value: &Value) -> Option<Result<(), String>>;
    /// A new instance of the same model for a state restore, sharing this one's table and
    /// what it has loaded ([`FmuModel::fresh`]).
    fn fresh(&self, ctx: &InstantiateContext<'_>) -> Result<Box<dyn DynModel>, ModelError>;
    fn enter_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError>;
    fn exit_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError>;
    fn update_outputs(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError>;
    fn do_step(&mut self, time: f64, step: f64, log: &dyn ModelLog) -> Result<(), ModelError>;
    fn time_step(&self) -> Option<f64>;
    fn save_state(&self, out: &mut StateWriter);
    fn load_state(&mut self, input: &mut StateReader<'_>, ctx: &RestoreContext<'_>) -> Result<(), ModelError>;
}

/// A model with its table (shared by every instance of the library load).
struct Bound<M> {
    model: M,
    table: Arc<VariableTable<M>>,
}

impl<M: FmuModel> DynModel for Bound<M> {
    fn meta(&self) -> &Arc<TableMeta> {
        &self.table.meta
    }
    fn get(&self, index: usize) -> Option<Value> {
        let element = self.table.meta.variables.get(index)?.element;
        Some(self.table.access.get(index)?.get(&self.model, element))
    }
    fn set(&mut self, index: usize, value: &Value) -> Option<Result<(), String>> {
        let element = self.table.meta.variables.get(index)?.element;
        self.table.access.get(index)?.set(&mut self.model, element, value)
    }
    fn fresh(&self, ctx: &InstantiateContext<'_>) -> Result<Box<dyn DynModel>, ModelError> {
        Ok(Box::new(Bound { model: self.model.fresh(ctx)?, table: Arc::clone(&self.table) }))
    }
    fn enter_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.model.enter_initialization(time, log)
    }
    fn exit_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.model.exit_initialization(time, log)
    }
    fn update_outputs(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.model.update_outputs(time, log)
    }
    fn do_step(&mut self, time: f64, step: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.model.do_step(time, step, log)
    }
    fn time_step(&self) -> Option<f64> {
        self.model.time_step()
    }
    fn save_state(&self, out: &mut StateWriter) {
        self.model.save_state(out)
    }
    fn load_state(&mut self, input: &mut StateReader<'_>, ctx: &RestoreContext<'_>) -> Result<(), ModelError> {
        self.model.load_state(input, ctx)
    }
}

/// [`ModelEntry::instantiate`]: the model of a matching GUID or token, `Ok(None)` for another one.
pub type InstantiateFn =
    fn(&InstantiateContext<'_>, FmiVersion, Option<&str>) -> Result<Option<Box<dyn DynModel>>, ModelError>;

/// One exported model: how to describe it, create it, and package it.
pub struct ModelEntry {
    /// The model's name (`modelIdentifier`).
    pub name: &'static str,
    /// The table's metadata (variables, modelDescription.xml, GUID), built once per library load.
    pub meta: fn() -> Arc<TableMeta>,
    /// The FMI 3.0 description of the same table, built once per library load ([`fmi3_of`]).
    pub fmi3: fn() -> Arc<Fmi3Description>,
    /// Unless `token` is given and is not the table's GUID (FMI 2.0) or FMI 3.0 instantiation
    /// token (then `Ok(None)`), instantiates the model (`FmuModel::instantiate`) with its table,
    /// boxed. The table and descriptions are built once per library load ([`table_of`],
    /// [`fmi3_of`]), so the check costs a string comparison.
    pub instantiate: InstantiateFn,
    /// Files of the repository's `resources/` folder to ship in the .fmu's `resources/`.
    pub resources: &'static [&'static str],
    /// Where the checked-in, generated modelDescription.xml lives, relative to the repository.
    pub model_description_path: &'static str,
}

/// The table of model `M` ([`FmuModel::variables`]), built on first use and kept in
/// [`super::cache`] until the library is unloaded: its scalars, modelDescription.xml and GUID are
/// facts of the build.
pub fn table_of<M: FmuModel>() -> Arc<VariableTable<M>> {
    super::cache::get_or_init("variable table", M::variables)
}

fn meta_of<M: FmuModel>() -> Arc<TableMeta> {
    Arc::clone(&table_of::<M>().meta)
}

/// The cache key of model `M`'s FMI 3.0 description (the cache is keyed by type and name).
struct Fmi3Of<M>(Arc<Fmi3Description>, PhantomData<fn() -> M>);

/// The FMI 3.0 description of model `M` ([`Fmi3Description`]), computed from its table on first
/// use and kept in [`super::cache`] beside it, so that `fmi3InstantiateCoSimulation` costs what
/// `fmi2Instantiate` does.
pub fn fmi3_of<M: FmuModel>() -> Arc<Fmi3Description> {
    let of = super::cache::get_or_init("fmi3 description", || {
        Fmi3Of::<M>(Arc::new(Fmi3Description::new(&table_of::<M>().meta)), PhantomData)
    });
    Arc::clone(&of.0)
}

fn instantiate_boxed<M: FmuModel>(
    ctx: &InstantiateContext<'_>,
    version: FmiVersion,
    token: Option<&str>,
) -> Result<Option<Box<dyn DynModel>>, ModelError> {
    let table = table_of::<M>();
    let matches = match (version, token) {
        (_, None) => true,
        (FmiVersion::Fmi2, Some(g)) => g == table.meta.guid,
        (FmiVersion::Fmi3, Some(t)) => t == fmi3_of::<M>().token,
    };
    if !matches {
        return Ok(None);
    }
    Ok(Some(Box::new(Bound { model: M::instantiate(ctx)?, table })))
}

impl ModelEntry {
    /// The entry of model `M`, named `name` (checked against the table by the tests and at
    /// instantiation).
    pub const fn of<M: FmuModel>(
        name: &'static str,
        resources: &'static [&'static str],
        model_description_path: &'static str,
    ) -> Self {
        ModelEntry {
            name,
            meta: meta_of::<M>,
            fmi3: fmi3_of::<M>,
            instantiate: instantiate_boxed::<M>,
            resources,
            model_description_path,
        }
    }

    pub fn name(&self) -> &'static str {
        self.name
    }

    /// Where the checked-in, generated FMI 3.0 modelDescription.xml lives: the FMI 2.0 path with
    /// `fmi3/` after its first folder (`modelDescription/fmi3/TumblingTarget/modelDescription.xml`).
    pub fn fmi3_model_description_path(&self) -> String {
        match self.model_description_path.split_once('/') {
            Some((dir, rest)) => format!("{dir}/fmi3/{rest}"),
            None => format!("fmi3/{}", self.model_description_path),
        }
    }
}

/// The entry whose GUID is `guid`, or [`unknown_guid`]'s message.
pub fn find_by_guid<'a>(models: &'a [ModelEntry], guid: &str) -> Result<&'a ModelEntry, String> {
    models.iter().find(|m| (m.meta)().guid == guid).ok_or_else(|| unknown_guid(models, guid))
}

/// The message for a GUID that none of `models` has, listing the known models and GUIDs.
pub fn unknown_guid(models: &[ModelEntry], guid: &str) -> String {
    unknown_token(models, FmiVersion::Fmi2, guid)
}

/// The message for a GUID (FMI 2.0) or instantiation token (FMI 3.0) that none of `models` has,
/// listing the known models and their tokens of that version.
pub fn unknown_token(models: &[ModelEntry], version: FmiVersion, token: &str) -> String {
    let (what, known): (&str, Vec<String>) = match version {
        FmiVersion::Fmi2 => ("fmuGUID", models.iter().map(|m| format!("{} {}", m.name, (m.meta)().guid)).collect()),
        FmiVersion::Fmi3 => {
            ("instantiationToken", models.iter().map(|m| format!("{} {}", m.name, (m.fmi3)().token)).collect())
        }
    };
    format!(
        "unknown {what} \"{token}\": this binary serves {}; the modelDescription.xml does not belong to this binary",
        known.join(", ")
    )
}
