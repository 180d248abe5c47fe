//! Type erasure of [`FmuModel`]s, so that one shared library serves several models, chosen at
//! `fmi2Instantiate` by the GUID of their modelDescription.xml.

use super::log::ModelLog;
use super::model::{FmuModel, InstantiateContext, ModelError};
use super::state::{StateReader, StateWriter};
use super::variables::{Access, TableMeta};

/// A model behind a pointer: table-driven accessors by scalar index plus the model's calls.
/// Implemented for every [`FmuModel`]; the accessors return `None` when the scalar at `index`
/// is not of the asked type or has no setter (the instance checks before, so that is a bug).
pub trait DynModel: Send {
    fn meta(&self) -> &'static TableMeta;
    fn get_real(&self, index: usize) -> Option<f64>;
    fn get_integer(&self, index: usize) -> Option<i32>;
    fn get_boolean(&self, index: usize) -> Option<bool>;
    fn get_string(&self, index: usize) -> Option<String>;
    fn set_real(&mut self, index: usize, value: f64) -> Option<()>;
    fn set_integer(&mut self, index: usize, value: i32) -> Option<()>;
    fn set_boolean(&mut self, index: usize, value: bool) -> Option<()>;
    fn set_string(&mut self, index: usize, value: &str) -> Option<()>;
    fn enter_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError>;
    fn exit_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError>;
    fn update_outputs(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError>;
    fn do_step(&mut self, time: f64, step: f64, log: &dyn ModelLog) -> Result<(), ModelError>;
    fn save_state(&self, out: &mut StateWriter);
    fn load_state(&mut self, input: &mut StateReader<'_>) -> Result<(), ModelError>;
}

fn element<M: FmuModel>(index: usize) -> Option<(usize, Access<M>)> {
    let t = M::variables();
    Some((t.meta.variables.get(index)?.element, *t.access.get(index)?))
}

impl<M: FmuModel> DynModel for M {
    fn meta(&self) -> &'static TableMeta {
        &M::variables().meta
    }
    fn get_real(&self, index: usize) -> Option<f64> {
        match element::<M>(index)? {
            (e, Access::Real { get, .. }) => Some(get(self, e)),
            _ => None,
        }
    }
    fn get_integer(&self, index: usize) -> Option<i32> {
        match element::<M>(index)? {
            (e, Access::Integer { get, .. }) => Some(get(self, e)),
            _ => None,
        }
    }
    fn get_boolean(&self, index: usize) -> Option<bool> {
        match element::<M>(index)? {
            (e, Access::Boolean { get, .. }) => Some(get(self, e)),
            _ => None,
        }
    }
    fn get_string(&self, index: usize) -> Option<String> {
        match element::<M>(index)? {
            (e, Access::String { get, .. }) => Some(get(self, e)),
            _ => None,
        }
    }
    fn set_real(&mut self, index: usize, value: f64) -> Option<()> {
        match element::<M>(index)? {
            (e, Access::Real { set: Some(set), .. }) => Some(set(self, e, value)),
            _ => None,
        }
    }
    fn set_integer(&mut self, index: usize, value: i32) -> Option<()> {
        match element::<M>(index)? {
            (e, Access::Integer { set: Some(set), .. }) => Some(set(self, e, value)),
            _ => None,
        }
    }
    fn set_boolean(&mut self, index: usize, value: bool) -> Option<()> {
        match element::<M>(index)? {
            (e, Access::Boolean { set: Some(set), .. }) => Some(set(self, e, value)),
            _ => None,
        }
    }
    fn set_string(&mut self, index: usize, value: &str) -> Option<()> {
        match element::<M>(index)? {
            (e, Access::String { set: Some(set), .. }) => Some(set(self, e, value)),
            _ => None,
        }
    }
    fn enter_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        FmuModel::enter_initialization(self, time, log)
    }
    fn exit_initialization(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        FmuModel::exit_initialization(self, time, log)
    }
    fn update_outputs(&mut self, time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        FmuModel::update_outputs(self, time, log)
    }
    fn do_step(&mut self, time: f64, step: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        FmuModel::do_step(self, time, step, log)
    }
    fn save_state(&self, out: &mut StateWriter) {
        FmuModel::save_state(self, out)
    }
    fn load_state(&mut self, input: &mut StateReader<'_>) -> Result<(), ModelError> {
        FmuModel::load_state(self, input)
    }
}

/// One exported model: how to describe it, create it, and package it.
pub struct ModelEntry {
    /// The table's metadata (name, variables, modelDescription.xml, GUID).
    pub meta: fn() -> &'static TableMeta,
    /// `FmuModel::instantiate`, boxed.
    pub instantiate: fn(&InstantiateContext<'_>) -> Result<Box<dyn DynModel>, ModelError>,
    /// Files of the repository's `resources/` folder to ship in the .fmu's `resources/`.
    pub resources: &'static [&'static str],
    /// Where the checked-in, generated modelDescription.xml lives, relative to the repository.
    pub model_description_path: &'static str,
}

fn meta_of<M: FmuModel>() -> &'static TableMeta {
    &M::variables().meta
}

fn instantiate_boxed<M: FmuModel>(ctx: &InstantiateContext<'_>) -> Result<Box<dyn DynModel>, ModelError> {
    Ok(Box::new(M::instantiate(ctx)?))
}

impl ModelEntry {
    /// The entry of model `M`.
    pub const fn of<M: FmuModel>(resources: &'static [&'static str], model_description_path: &'static str) -> Self {
        ModelEntry { meta: meta_of::<M>, instantiate: instantiate_boxed::<M>, resources, model_description_path }
    }

    pub fn name(&self) -> &'static str {
        (self.meta)().info.name
    }
}

/// The entry whose GUID is `guid`, or a message listing the known models and GUIDs.
pub fn find_by_guid(models: &'static [ModelEntry], guid: &str) -> Result<&'static ModelEntry, String> {
    models.iter().find(|m| (m.meta)().guid == guid).ok_or_else(|| {
        let known: Vec<String> = models.iter().map(|m| format!("{} {}", m.name(), (m.meta)().guid)).collect();
        format!(
            "unknown fmuGUID \"{guid}\": this binary serves {}; the modelDescription.xml does not belong to this binary",
            known.join(", ")
        )
    })
}
