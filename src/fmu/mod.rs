//! The generic, safe part of the FMU export: what a model implements ([`FmuModel`]), its one
//! table of variables ([`variables`]), the modelDescription.xml writer, the serialized-state
//! format, resource-URI parsing, logging, and the Co-Simulation instance with its call-sequence
//! state machine ([`instance::Instance`]), for FMI 2.0 and FMI 3.0 alike: the version is a
//! parameter ([`variables::FmiVersion`]) where the two differ (type and function names, the
//! modelDescription.xml writer, the FMI 3.0 arrays of [`fmi3_layout`], the resource path). No
//! `unsafe` here: the C ABIs live in `crate::fmi2` and `crate::fmi3` and only convert pointers.
//!
//! Adding a model: implement [`FmuModel`] (its table via [`variables::Var`]) in a file of its
//! own and add one [`registry::ModelEntry::of`] line to `crate::models::MODELS`.

pub mod cache;
pub mod fmi3_layout;
pub mod instance;
pub mod log;
pub mod model;
pub mod model_description;
pub mod registry;
pub mod resource;
pub mod state;
pub mod units;
pub mod variables;

pub use log::{LogCategory, LogLevel, ModelLog, NullLog};
pub use model::{DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, RestoreContext};
pub use registry::ModelEntry;
pub use state::{StateReader, StateWriter};
pub use variables::{Var, VariableTable};
