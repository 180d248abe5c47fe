//! [`VariableTable`]: the declarations flattened into scalars, numbered, checked and described
//! (modelDescription.xml and the GUID), with their accessors.

use std::fmt;
use std::sync::Arc;

use super::rules::{article, check_declaration, check_names, check_value};
use super::types::{Causality, EnumerationRef, Initial, Value, VarType, Variability};
use super::var::{Access, Var};
use crate::fmu::model::ModelInfo;
use crate::fmu::model_description;
use crate::fmu::units;

/// One scalar variable after flattening: everything modelDescription.xml says about it.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// Value reference (= 0-based index in `ModelVariables`).
    pub vr: u32,
    /// Flattened name, e.g. `grasp.position[2]`.
    pub name: String,
    /// Element index within its array (0 for a scalar).
    pub element: usize,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<Value>,
    pub unit: Option<&'static str>,
    pub description: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Outputs: 0-based indices of the inputs it depends on directly (direct feedthrough);
    /// `None` for other causalities.
    pub depends_on: Option<Vec<usize>>,
    /// Whether a setter exists.
    pub settable: bool,
    /// The item names of an Integer that names a mode (FMI 3.0 `<EnumerationType>`).
    pub enumeration: Option<EnumerationRef>,
}

/// One declared variable (a [`Var`]) as its scalars: the unit FMI 3.0 publishes as one variable
/// (an array with a `<Dimension>` when it is an array of one unit).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Group {
    /// The declared name (without `[i]`).
    pub name: &'static str,
    /// Index of its first scalar in [`TableMeta::variables`] (= its FMI 2.0 value reference).
    pub first: usize,
    /// Number of scalars.
    pub len: usize,
    /// Declared with [`Var::array`] (even of length 1).
    pub array: bool,
}

impl Group {
    /// The scalar indices of the group.
    pub fn scalars(&self) -> std::ops::Range<usize> {
        self.first..self.first + self.len
    }
}

impl ScalarVariable {
    /// Checks `value` against this variable's type, finiteness and range.
    pub fn check(&self, value: &Value) -> Result<(), String> {
        check_value(&self.name, self.var_type, self.min, self.max, value)
    }
}

/// The non-generic part of a [`VariableTable`]: the flattened variables, the model's metadata,
/// and the generated `modelDescription.xml` with its GUID.
#[derive(Debug)]
pub struct TableMeta {
    pub info: ModelInfo,
    pub variables: Vec<ScalarVariable>,
    /// The declared variables, in table order, as ranges of `variables`.
    pub groups: Vec<Group>,
    pub guid: String,
    pub model_description: String,
}

impl TableMeta {
    /// The scalar with value reference `vr`, if any.
    pub fn by_vr(&self, vr: u32) -> Option<&ScalarVariable> {
        self.variables.get(vr as usize)
    }
    /// The scalar named `name`, if any.
    pub fn by_name(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// The table of a model `M`: metadata plus one accessor per scalar.
pub struct VariableTable<M> {
    pub meta: Arc<TableMeta>,
    pub(crate) access: Vec<Access<M>>,
}

impl<M> fmt::Debug for VariableTable<M> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("VariableTable").field("meta", &self.meta).finish()
    }
}

/// A rule of the FMI 2.0 standard (or of this crate) that a table breaks.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("variable table of {model}: {message}")]
pub struct TableError {
    pub model: String,
    pub message: String,
}

impl<M: 'static> VariableTable<M> {
    /// Flatten, number, check and describe `vars`. Fails on the first broken rule, with a
    /// message naming the variable.
    pub fn new(info: ModelInfo, vars: Vec<Var<M>>) -> Result<Self, TableError> {
        let err = |message: String| TableError { model: info.name.to_string(), message };
        let mut variables: Vec<ScalarVariable> = Vec::new();
        let mut access = Vec::new();
        // (declared name, first scalar index, len) for resolving dependencies
        let mut groups: Vec<(&'static str, usize, usize)> = Vec::new();
        for var in &vars {
            check_declaration(var).map_err(|m| err(format!("`{}`: {m}", var.name)))?;
            let n = var.len.unwrap_or(1);
            groups.push((var.name, variables.len(), n));
            for i in 0..n {
                let name = match var.len {
                    Some(_) => format!("{}[{}]", var.name, i + 1),
                    None => var.name.to_string(),
                };
                let start = match var.start.len() {
                    0 => None,
                    1 => Some(var.start[0].clone()),
                    _ => Some(var.start[i].clone()),
                };
                let vr = u32::try_from(variables.len()).map_err(|_| err("too many variables".into()))?;
                variables.push(ScalarVariable {
                    vr,
                    name,
                    element: i,
                    var_type: var.access.var_type(),
                    causality: var.causality,
                    variability: var.variability,
                    initial: var.initial,
                    start,
                    unit: match var.unit.len() {
                        0 => None,
                        1 => Some(var.unit[0]),
                        _ => Some(var.unit[i]),
                    },
                    description: var.description,
                    min: var.min,
                    max: var.max,
                    depends_on: None,
                    settable: var.access.settable(),
                    enumeration: var.enumeration.clone(),
                });
                access.push(var.access.clone());
            }
        }
        check_names(&variables).map_err(err)?;
        // resolve dependencies
        let mut scalar = 0;
        for var in &vars {
            let n = var.len.unwrap_or(1);
            if let Some(names) = &var.depends_on {
                let mut deps = Vec::new();
                for dep in names {
                    if let Some((_, first, len)) = groups.iter().find(|g| g.0 == *dep) {
                        deps.extend(*first..*first + *len);
                    } else if let Some(sv) = variables.iter().find(|v| v.name == *dep) {
                        deps.push(sv.vr as usize);
                    } else {
                        return Err(err(format!(
                            "`{}` depends on `{dep}`, which is not a variable of the table",
                            var.name
                        )));
                    }
                }
                deps.sort_unstable();
                deps.dedup();
                for d in &deps {
                    let c = variables[*d].causality;
                    if c != Causality::Input {
                        return Err(err(format!(
                            "`{}` depends on `{}`, {} {}; direct dependencies are inputs (every output \
                             depends on the parameters at initialization anyway)",
                            var.name,
                            variables[*d].name,
                            article(c.as_str()),
                            c.as_str()
                        )));
                    }
                }
                for sv in &mut variables[scalar..scalar + n] {
                    sv.depends_on = Some(deps.clone());
                }
            }
            scalar += n;
        }
        for sv in &variables {
            if let Some(u) = sv.unit {
                if units::lookup(u).is_none() {
                    return Err(err(format!(
                        "`{}` has unit `{u}`, which is not one of the known units {:?}",
                        sv.name,
                        units::KNOWN_UNITS.iter().map(|u| u.name).collect::<Vec<_>>()
                    )));
                }
            }
        }
        let groups = vars
            .iter()
            .zip(&groups)
            .map(|(var, (name, first, len))| Group { name, first: *first, len: *len, array: var.len.is_some() })
            .collect();
        let (model_description, guid) = model_description::generate(&info, &variables);
        Ok(VariableTable { meta: Arc::new(TableMeta { info, variables, groups, guid, model_description }), access })
    }
}
