//! Type erasure of [`FmuModel`]s, so that one shared library serves several models, chosen at
//! `fmi2Instantiate` by the GUID of their modelDescription.xml.

use std::sync::Arc;

use super::log::ModelLog;
use super::model::{FmuModel, InstantiateContext, ModelError};
use super::state::{StateReader, StateWriter};
use super::variables::{Access, TableMeta, VariableTable};

/// A model behind a pointer: table-driven accessors by scalar index plus the model's calls.
/// The accessors return `None` when the scalar at `index` is not of the asked type or has no
/// setter (the instance checks before, so that would be a bug).
pub trait DynModel: Send {
    fn meta(&self) -> &Arc<TableMeta>;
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

/// A model with its table.
struct Bound<M> {
    model: M,
    table: VariableTable<M>,
}

impl<M> Bound<M> {
    fn element(&self, index: usize) -> Option<(usize, Access<M>)> {
        Some((self.table.meta.variables.get(index)?.element, *self.table.access.get(index)?))
    }
}

impl<M: FmuModel> DynModel for Bound<M> {
    fn meta(&self) -> &Arc<TableMeta> {
        &self.table.meta
    }
    fn get_real(&self, index: usize) -> Option<f64> {
        match self.element(index)? {
            (e, Access::Real { get, .. }) => Some(get(&self.model, e)),
            _ => None,
        }
    }
    fn get_integer(&self, index: usize) -> Option<i32> {
        match self.element(index)? {
            (e, Access::Integer { get, .. }) => Some(get(&self.model, e)),
            _ => None,
        }
    }
    fn get_boolean(&self, index: usize) -> Option<bool> {
        match self.element(index)? {
            (e, Access::Boolean { get, .. }) => Some(get(&self.model, e)),
            _ => None,
        }
    }
    fn get_string(&self, index: usize) -> Option<String> {
        match self.element(index)? {
            (e, Access::String { get, .. }) => Some(get(&self.model, e)),
            _ => None,
        }
    }
    fn set_real(&mut self, index: usize, value: f64) -> Option<()> {
        match self.element(index)? {
            (e, Access::Real { set: Some(set), .. }) => {
                set(&mut self.model, e, value);
                Some(())
            }
            _ => None,
        }
    }
    fn set_integer(&mut self, index: usize, value: i32) -> Option<()> {
        match self.element(index)? {
            (e, Access::Integer { set: Some(set), .. }) => {
                set(&mut self.model, e, value);
                Some(())
            }
            _ => None,
        }
    }
    fn set_boolean(&mut self, index: usize, value: bool) -> Option<()> {
        match self.element(index)? {
            (e, Access::Boolean { set: Some(set), .. }) => {
                set(&mut self.model, e, value);
                Some(())
            }
            _ => None,
        }
    }
    fn set_string(&mut self, index: usize, value: &str) -> Option<()> {
        match self.element(index)? {
            (e, Access::String { set: Some(set), .. }) => {
                set(&mut self.model, e, value);
                Some(())
            }
            _ => None,
        }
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
    fn save_state(&self, out: &mut StateWriter) {
        self.model.save_state(out)
    }
    fn load_state(&mut self, input: &mut StateReader<'_>) -> Result<(), ModelError> {
        self.model.load_state(input)
    }
}

/// One exported model: how to describe it, create it, and package it.
pub struct ModelEntry {
    /// The model's name (`modelIdentifier`).
    pub name: &'static str,
    /// Build the table and return its metadata (variables, modelDescription.xml, GUID).
    pub meta: fn() -> Arc<TableMeta>,
    /// `FmuModel::instantiate` with its table, boxed.
    pub instantiate: fn(&InstantiateContext<'_>) -> Result<Box<dyn DynModel>, ModelError>,
    /// Files of the repository's `resources/` folder to ship in the .fmu's `resources/`.
    pub resources: &'static [&'static str],
    /// Where the checked-in, generated modelDescription.xml lives, relative to the repository.
    pub model_description_path: &'static str,
}

fn meta_of<M: FmuModel>() -> Arc<TableMeta> {
    M::variables().meta
}

fn instantiate_boxed<M: FmuModel>(ctx: &InstantiateContext<'_>) -> Result<Box<dyn DynModel>, ModelError> {
    let table = M::variables();
    Ok(Box::new(Bound { model: M::instantiate(ctx)?, table }))
}

impl ModelEntry {
    /// The entry of model `M`, named `name` (checked against the table by the tests and at
    /// instantiation).
    pub const fn of<M: FmuModel>(
        name: &'static str,
        resources: &'static [&'static str],
        model_description_path: &'static str,
    ) -> Self {
        ModelEntry { name, meta: meta_of::<M>, instantiate: instantiate_boxed::<M>, resources, model_description_path }
    }

    pub fn name(&self) -> &'static str {
        self.name
    }
}

/// The entry whose GUID is `guid`, or a message listing the known models and GUIDs.
pub fn find_by_guid<'a>(models: &'a [ModelEntry], guid: &str) -> Result<&'a ModelEntry, String> {
    let mut known = Vec::new();
    for m in models {
        let g = (m.meta)().guid.clone();
        if g == guid {
            return Ok(m);
        }
        known.push(format!("{} {g}", m.name));
    }
    Err(format!(
        "unknown fmuGUID \"{guid}\": this binary serves {}; the modelDescription.xml does not belong to this binary",
        known.join(", ")
    ))
}
