//! The one table of FMI variables of a model.
//!
//! Each variable (scalar or array) is declared once, as a [`Var`], with its name, causality,
//! variability, start value(s), unit, description, dependencies and its accessors into the
//! model struct. [`VariableTable::new`] flattens arrays into scalars `name[i]` (1-based),
//! assigns value references (the 0-based position in `ModelVariables`, unique over all types),
//! checks every rule of the FMI 2.0 standard that the table can break, and generates
//! `modelDescription.xml` and the GUID from the result. The FMI layer dispatches
//! `fmi2Get*`/`fmi2Set*` through the same table, so the XML and the code cannot disagree.
//!
//! Start values may be computed by code when the table is built (for example from a URDF),
//! because the table is built by a function, not typed into a file. Tables are built per
//! instance (no statics: nothing is left behind when an importer unloads the library).

use std::fmt;
use std::sync::Arc;

use super::model::ModelInfo;
use super::model_description;
use super::units;

/// FMI 2.0 base types.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    /// The element name in modelDescription.xml and in messages.
    pub fn as_str(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// FMI 2.0 causality (the subset this crate's models use; `independent` is implicit).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// A value of any FMI 2.0 type (start values, serialized parameters).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }
}

/// Getter of one variable: `(model, 0-based element) → value` (always of the variable's type).
type Getter<M> = Arc<dyn Fn(&M, usize) -> Value + Send + Sync>;
/// Setter of one variable: `(model, element, value)`; the value has the variable's type and has
/// passed [`check_value`]. A setter may still refuse a value with a message (e.g. an Integer
/// that names no mode).
type Setter<M> = Arc<dyn Fn(&mut M, usize, &Value) -> Result<(), String> + Send + Sync>;

/// Accessors of one variable (scalar or array) into the model `M`.
pub struct Access<M> {
    ty: VarType,
    get: Getter<M>,
    set: Option<Setter<M>>,
}

// Manual impl: `derive` would require `M: Clone`.
impl<M> Clone for Access<M> {
    fn clone(&self) -> Self {
        Access { ty: self.ty, get: Arc::clone(&self.get), set: self.set.clone() }
    }
}

impl<M: 'static> Access<M> {
    pub fn var_type(&self) -> VarType {
        self.ty
    }
    pub fn settable(&self) -> bool {
        self.set.is_some()
    }
    /// The value of element `i`.
    pub fn get(&self, m: &M, i: usize) -> Value {
        (self.get)(m, i)
    }
    /// Writes `value` into element `i` through the setter (`None`: no setter).
    pub fn set(&self, m: &mut M, i: usize, value: &Value) -> Option<Result<(), String>> {
        self.set.as_ref().map(|set| set(m, i, value))
    }
    /// The same accessors on an outer model `N` that contains an `M`.
    fn lift<N: 'static>(self, outer: fn(&N) -> &M, outer_mut: fn(&mut N) -> &mut M) -> Access<N> {
        let get = self.get;
        let set = self.set.map(|set| -> Setter<N> { Arc::new(move |n: &mut N, i, v: &Value| set(outer_mut(n), i, v)) });
        Access { ty: self.ty, get: Arc::new(move |n: &N, i| get(outer(n), i)), set }
    }
}

/// Checks a value against a variable's declaration: its type, finiteness (Real) and its range
/// (Real and Integer). `name` is the flattened name used in the message.
pub fn check_value(name: &str, ty: VarType, min: Option<f64>, max: Option<f64>, value: &Value) -> Result<(), String> {
    let x = match value {
        v if v.var_type() != ty => {
            return Err(format!("`{name}` is a {}, received a {} value", ty.as_str(), v.var_type().as_str()));
        }
        Value::Real(x) if !x.is_finite() => return Err(format!("`{name}` must be finite, received {x}")),
        Value::Real(x) => *x,
        Value::Integer(i) => f64::from(*i),
        Value::Boolean(_) | Value::String(_) => return Ok(()),
    };
    let below = min.is_some_and(|lo| x < lo);
    let above = max.is_some_and(|hi| x > hi);
    if below || above {
        let lo = min.map_or("-inf".to_string(), |v| v.to_string());
        let hi = max.map_or("inf".to_string(), |v| v.to_string());
        return Err(format!("`{name}` must be in [{lo}, {hi}], received {x}"));
    }
    Ok(())
}

/// A Rust type that is one of the FMI 2.0 base types.
pub trait VarValue: Sized + 'static {
    const TYPE: VarType;
    fn into_value(self) -> Value;
    /// The Rust value of a [`Value`] of this type.
    fn from_value(v: &Value) -> Option<Self>;
}

impl VarValue for f64 {
    const TYPE: VarType = VarType::Real;
    fn into_value(self) -> Value {
        Value::Real(self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Real(x) => Some(*x),
            _ => None,
        }
    }
}
impl VarValue for i32 {
    const TYPE: VarType = VarType::Integer;
    fn into_value(self) -> Value {
        Value::Integer(self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Integer(x) => Some(*x),
            _ => None,
        }
    }
}
impl VarValue for bool {
    const TYPE: VarType = VarType::Boolean;
    fn into_value(self) -> Value {
        Value::Boolean(self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Boolean(x) => Some(*x),
            _ => None,
        }
    }
}
impl VarValue for String {
    const TYPE: VarType = VarType::String;
    fn into_value(self) -> Value {
        Value::String(self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::String(x) => Some(x.clone()),
            _ => None,
        }
    }
}

/// Declaration of one variable (a scalar, or an array flattened to `name[1..n]`).
///
/// Built with [`Var::real`], [`Var::integer`], [`Var::boolean`] or [`Var::string`] and the
/// chained setters below; the causality defaults to `local` until one of
/// [`Var::parameter`], [`Var::input`] or [`Var::output`] is called. A declaration may be made
/// on a part of a model (say its parameter struct) and [lifted](Var::lift) into the model.
pub struct Var<M> {
    name: &'static str,
    len: Option<usize>,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    start: Vec<Value>,
    /// None, one unit for every element, or one per element (a joint array of an arm with
    /// revolute and prismatic joints).
    unit: Vec<&'static str>,
    description: &'static str,
    min: Option<f64>,
    max: Option<f64>,
    depends_on: Option<Vec<&'static str>>,
    access: Access<M>,
    /// A setter of another type than the getter was given (reported by `VariableTable::new`).
    setter_mismatch: bool,
}

impl<M: 'static> Var<M> {
    fn new<T: VarValue>(name: &'static str, get: impl Fn(&M, usize) -> T + Send + Sync + 'static) -> Self {
        let variability = match T::TYPE {
            VarType::Real => Variability::Continuous,
            _ => Variability::Discrete,
        };
        Var {
            name,
            len: None,
            causality: Causality::Local,
            variability,
            initial: None,
            start: Vec::new(),
            unit: Vec::new(),
            description: "",
            min: None,
            max: None,
            depends_on: None,
            access: Access { ty: T::TYPE, get: Arc::new(move |m: &M, i| get(m, i).into_value()), set: None },
            setter_mismatch: false,
        }
    }

    /// A Real variable read with `get(model, element)`.
    pub fn real(name: &'static str, get: impl Fn(&M, usize) -> f64 + Send + Sync + 'static) -> Self {
        Self::new(name, get)
    }
    /// An Integer variable read with `get(model, element)`.
    pub fn integer(name: &'static str, get: impl Fn(&M, usize) -> i32 + Send + Sync + 'static) -> Self {
        Self::new(name, get)
    }
    /// A Boolean variable read with `get(model, element)`.
    pub fn boolean(name: &'static str, get: impl Fn(&M, usize) -> bool + Send + Sync + 'static) -> Self {
        Self::new(name, get)
    }
    /// A String variable read with `get(model, element)`.
    pub fn string(name: &'static str, get: impl Fn(&M, usize) -> String + Send + Sync + 'static) -> Self {
        Self::new(name, get)
    }

    /// The declared name (of the whole array for an array).
    pub fn name(&self) -> &'static str {
        self.name
    }
    /// Number of scalars (1 for a scalar).
    pub fn len(&self) -> usize {
        self.len.unwrap_or(1)
    }
    /// Whether it has no scalars (never: an empty array is refused by the table).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The flattened name of element `i` (`name[i+1]` for an array).
    pub fn element_name(&self, i: usize) -> String {
        match self.len {
            Some(_) => format!("{}[{}]", self.name, i + 1),
            None => self.name.to_string(),
        }
    }
    pub fn causality(&self) -> Causality {
        self.causality
    }
    pub fn variability_of(&self) -> Variability {
        self.variability
    }
    /// The start value of element `i`, if declared.
    pub fn start_value(&self, i: usize) -> Option<&Value> {
        match self.start.len() {
            0 => None,
            1 => self.start.first(),
            _ => self.start.get(i),
        }
    }
    /// The value of element `i` in `m`.
    pub fn value(&self, m: &M, i: usize) -> Value {
        self.access.get(m, i)
    }
    /// Checks `value` against the declaration (type, finite, range) and writes it into element
    /// `i` of `m`; on error nothing is written.
    pub fn set_value(&self, m: &mut M, i: usize, value: &Value) -> Result<(), String> {
        let name = self.element_name(i);
        check_value(&name, self.access.ty, self.min, self.max, value)?;
        self.access.set(m, i, value).unwrap_or_else(|| Err(format!("`{name}` cannot be set")))
    }
    /// Checks the current values of `m` against the declaration (finite, in range).
    pub fn check(&self, m: &M) -> Result<(), String> {
        (0..self.len())
            .try_for_each(|i| check_value(&self.element_name(i), self.access.ty, self.min, self.max, &self.value(m, i)))
    }

    /// The same declaration on an outer model `N` that holds this one's `M`: reads go through
    /// `outer`, writes through `outer_mut` (which may also note that something changed).
    pub fn lift<N: 'static>(self, outer: fn(&N) -> &M, outer_mut: fn(&mut N) -> &mut M) -> Var<N> {
        Var {
            name: self.name,
            len: self.len,
            causality: self.causality,
            variability: self.variability,
            initial: self.initial,
            start: self.start,
            unit: self.unit,
            description: self.description,
            min: self.min,
            max: self.max,
            depends_on: self.depends_on,
            access: self.access.lift(outer, outer_mut),
            setter_mismatch: self.setter_mismatch,
        }
    }
    /// Make it an array of `len` elements, flattened to `name[1]..name[len]`.
    pub fn array(mut self, len: usize) -> Self {
        self.len = Some(len);
        self
    }

    /// A parameter (`initial="exact"`) with variability `fixed` or `tunable`.
    pub fn parameter(mut self, variability: Variability) -> Self {
        self.causality = Causality::Parameter;
        self.variability = variability;
        self.initial = Some(Initial::Exact);
        self
    }
    /// A fixed parameter: settable before the end of initialization only.
    pub fn fixed(self) -> Self {
        self.parameter(Variability::Fixed)
    }
    /// A tunable parameter: settable between communication steps too.
    pub fn tunable(self) -> Self {
        self.parameter(Variability::Tunable)
    }
    /// An input (continuous for Real, discrete otherwise).
    pub fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.initial = None;
        self
    }
    /// An output with `initial="calculated"` (continuous for Real, discrete otherwise).
    pub fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.initial = Some(Initial::Calculated);
        self
    }
    /// Override the variability (e.g. a discrete Real output).
    pub fn variability(mut self, variability: Variability) -> Self {
        self.variability = variability;
        self
    }

    /// The start value of a scalar, or the same start value for every element of an array.
    pub fn start<T: VarValue>(mut self, value: T) -> Self {
        self.start = vec![value.into_value()];
        self
    }
    /// Start values of an array, one per element.
    pub fn starts<T: VarValue + Clone>(mut self, values: &[T]) -> Self {
        self.start = values.iter().cloned().map(VarValue::into_value).collect();
        self
    }
    /// Start values read from `m`, one per element: the model's own default is the one place a
    /// start value is written.
    pub fn starts_from(mut self, m: &M) -> Self {
        self.start = (0..self.len()).map(|i| self.value(m, i)).collect();
        self
    }
    /// The SI unit (must be one of [`units::KNOWN_UNITS`]).
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = vec![unit];
        self
    }
    /// Units of an array, one per element (or one for all, or none when empty).
    pub fn units(mut self, units: &[&'static str]) -> Self {
        self.unit = units.to_vec();
        self
    }
    /// The description written to modelDescription.xml.
    pub fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }
    /// Allowed range, written as min/max and enforced by `fmi2Set*` (Real and Integer).
    pub fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }
    /// Lower bound only (written as `min`, enforced like [`Var::range`]).
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    /// Upper bound only (written as `max`, enforced like [`Var::range`]).
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// The inputs (whole arrays or single elements) this output depends on directly, within
    /// the same communication point (direct feedthrough). Every output declares this, with `&[]`
    /// for outputs that depend on the state only. At initialization every output also depends
    /// on every parameter (written into `<InitialUnknowns>` by the generator).
    pub fn depends_on(mut self, inputs: &[&'static str]) -> Self {
        self.depends_on = Some(inputs.to_vec());
        self
    }

    fn setter<T: VarValue>(
        mut self,
        f: impl Fn(&mut M, usize, T) -> Result<(), String> + Send + Sync + 'static,
    ) -> Self {
        if self.access.ty != T::TYPE {
            self.setter_mismatch = true;
            return self;
        }
        let name = self.name;
        self.access.set = Some(Arc::new(move |m: &mut M, i, v: &Value| match T::from_value(v) {
            Some(x) => f(m, i, x),
            None => Err(format!("`{name}` is a {}, received a {} value", T::TYPE.as_str(), v.var_type().as_str())),
        }));
        self
    }

    /// The setter of a Real variable.
    pub fn set_real(self, f: impl Fn(&mut M, usize, f64) + Send + Sync + 'static) -> Self {
        self.setter(move |m, i, x: f64| {
            f(m, i, x);
            Ok(())
        })
    }
    /// The setter of an Integer variable that accepts every value in its range.
    pub fn set_integer(self, f: impl Fn(&mut M, usize, i32) + Send + Sync + 'static) -> Self {
        self.setter(move |m, i, x: i32| {
            f(m, i, x);
            Ok(())
        })
    }
    /// The setter of an Integer variable that may refuse a value (e.g. one naming no mode).
    pub fn try_set_integer(self, f: impl Fn(&mut M, usize, i32) -> Result<(), String> + Send + Sync + 'static) -> Self {
        self.setter(f)
    }
    /// The setter of a Boolean variable.
    pub fn set_boolean(self, f: impl Fn(&mut M, usize, bool) + Send + Sync + 'static) -> Self {
        self.setter(move |m, i, x: bool| {
            f(m, i, x);
            Ok(())
        })
    }
    /// The setter of a String variable.
    pub fn set_string(self, f: impl Fn(&mut M, usize, &str) + Send + Sync + 'static) -> Self {
        self.setter(move |m, i, x: String| {
            f(m, i, &x);
            Ok(())
        })
    }
}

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
        let (model_description, guid) = model_description::generate(&info, &variables);
        Ok(VariableTable { meta: Arc::new(TableMeta { info, variables, guid, model_description }), access })
    }
}

/// FMI 2.0 rules for one declaration (before flattening).
fn check_declaration<M: 'static>(var: &Var<M>) -> Result<(), String> {
    if var.setter_mismatch {
        return Err(format!("a setter of another type than {} was given", var.access.var_type().as_str()));
    }
    if var.len == Some(0) {
        return Err("an array needs at least one element".into());
    }
    let ty = var.access.var_type();
    if let Some(v) = var.start.iter().find(|v| v.var_type() != ty) {
        return Err(format!("start value {v:?} is not a {}", ty.as_str()));
    }
    let n = var.len.unwrap_or(1);
    if var.start.len() > 1 && var.start.len() != n {
        return Err(format!("expected 1 or {n} start values, received {}", var.start.len()));
    }
    if var.unit.len() > 1 && var.unit.len() != n {
        return Err(format!("expected 1 or {n} units, received {}", var.unit.len()));
    }
    if ty != VarType::Real && var.variability == Variability::Continuous {
        return Err(format!("a {} cannot be continuous (FMI 2.0: only Real)", ty.as_str()));
    }
    if let Some(Value::Real(x)) = var.start.iter().find(|v| matches!(v, Value::Real(x) if !x.is_finite())) {
        return Err(format!("start value {x} is not finite"));
    }
    if let (Some(lo), Some(hi)) = (var.min, var.max) {
        if !(lo <= hi) {
            return Err(format!("range min {lo} > max {hi}"));
        }
    }
    if var.min.is_some() || var.max.is_some() {
        if !matches!(ty, VarType::Real | VarType::Integer) {
            return Err(format!("a range is only allowed for Real and Integer, not {}", ty.as_str()));
        }
        for (i, v) in var.start.iter().enumerate() {
            if let Err(e) = check_value(&var.element_name(i), ty, var.min, var.max, v) {
                return Err(format!("start value outside its range: {e}"));
            }
        }
    }
    let needs_start = matches!(var.causality, Causality::Parameter | Causality::Input)
        || matches!(var.initial, Some(Initial::Exact | Initial::Approx));
    if needs_start && var.start.is_empty() {
        return Err(format!("a {} needs a start value", var.causality.as_str()));
    }
    if var.initial == Some(Initial::Calculated) && !var.start.is_empty() {
        return Err("initial=\"calculated\" forbids a start value".into());
    }
    let settable = var.access.settable();
    match var.causality {
        Causality::Parameter => {
            if !matches!(var.variability, Variability::Fixed | Variability::Tunable) {
                return Err(format!("a parameter must be fixed or tunable, not {}", var.variability.as_str()));
            }
            if !settable {
                return Err("a parameter needs a setter".into());
            }
        }
        Causality::Input => {
            if !matches!(var.variability, Variability::Discrete | Variability::Continuous) {
                return Err(format!("an input must be discrete or continuous, not {}", var.variability.as_str()));
            }
            if !settable {
                return Err("an input needs a setter".into());
            }
        }
        Causality::Output | Causality::Local | Causality::CalculatedParameter => {
            if settable {
                return Err(format!("a {} must not have a setter", var.causality.as_str()));
            }
        }
    }
    if var.depends_on.is_some() && var.causality != Causality::Output {
        return Err("only outputs declare dependencies".into());
    }
    if var.depends_on.is_none() && var.causality == Causality::Output {
        return Err("an output must declare the inputs it depends on directly (`depends_on(&[])` for none)".into());
    }
    Ok(())
}

/// Names: legal for the "structured" naming convention, unique, and never both a variable
/// and the prefix (`name.` or `name[`) of others.
fn check_names(vars: &[ScalarVariable]) -> Result<(), String> {
    let mut names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    for n in &names {
        if !structured_name_ok(n) {
            return Err(format!("`{n}` is not a legal structured name (identifier(.identifier)* with optional [i])"));
        }
    }
    names.sort_unstable();
    for w in names.windows(2) {
        if w[0] == w[1] {
            return Err(format!("the name `{}` is used twice", w[0]));
        }
    }
    // After sorting, a name that prefixes others is followed by them (possibly after other
    // names with the same prefix), so compare each name with all that start with it.
    for (i, a) in names.iter().enumerate() {
        for b in &names[i + 1..] {
            if !b.starts_with(a) {
                break;
            }
            let rest = &b[a.len()..];
            if rest.starts_with('.') || rest.starts_with('[') {
                return Err(format!("`{a}` is a variable and also the prefix of `{b}`"));
            }
        }
    }
    Ok(())
}

fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

fn structured_name_ok(name: &str) -> bool {
    name.split('.').all(|part| {
        let (base, idx) = match part.find('[') {
            Some(p) => (&part[..p], Some(&part[p..])),
            None => (part, None),
        };
        let mut chars = base.chars();
        let first_ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
        let rest_ok = chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
        let idx_ok = idx.is_none_or(|s| {
            s.len() > 2
                && s.ends_with(']')
                && s[1..s.len() - 1].split(',').all(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
        });
        first_ok && rest_ok && idx_ok
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::model::{DefaultExperiment, ModelInfo};

    #[derive(Default)]
    struct M {
        a: f64,
        v: [f64; 3],
        k: i32,
    }

    fn info() -> ModelInfo {
        ModelInfo {
            name: "Test",
            description: "test model",
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
            embedded: "",
        }
    }

    fn good() -> Vec<Var<M>> {
        vec![
            Var::real("a", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).tunable().start(1.0).unit("m"),
            Var::real("v", |m: &M, i| m.v[i]).set_real(|m, i, x| m.v[i] = x).input().array(3).starts(&[1.0, 2.0, 3.0]),
            Var::integer("k", |m: &M, _| m.k).set_integer(|m, _, x| m.k = x).fixed().start(2).range(0.0, 3.0),
            Var::real("out.y", |m: &M, i| m.v[i] * m.a).output().array(3).depends_on(&["v"]),
            Var::real("out.z", |m: &M, _| m.a).output().depends_on(&[]),
        ]
    }

    #[test]
    fn flattening_numbering_and_dependencies() {
        let t = VariableTable::new(info(), good()).expect("valid table");
        let names: Vec<&str> = t.meta.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["a", "v[1]", "v[2]", "v[3]", "k", "out.y[1]", "out.y[2]", "out.y[3]", "out.z"]);
        for (i, v) in t.meta.variables.iter().enumerate() {
            assert_eq!(v.vr as usize, i);
        }
        assert_eq!(t.meta.by_name("v[3]").unwrap().start, Some(Value::Real(3.0)));
        assert_eq!(t.meta.by_name("out.y[2]").unwrap().depends_on, Some(vec![1, 2, 3]));
        assert_eq!(t.meta.by_name("out.z").unwrap().depends_on, Some(vec![]));
        assert_eq!(t.access.len(), 9);
    }

    fn expect_err(vars: Vec<Var<M>>, needle: &str) {
        match VariableTable::new(info(), vars) {
            Ok(_) => panic!("expected an error containing {needle:?}, the table was accepted"),
            Err(e) => assert!(e.to_string().contains(needle), "expected {needle:?} in {e}"),
        }
    }

    #[test]
    fn an_array_may_carry_one_unit_per_element() {
        let mut v = good();
        v.push(Var::real("w", |m: &M, i| m.v[i]).output().array(3).units(&["m", "rad", "m"]).depends_on(&[]));
        let t = VariableTable::new(info(), v).expect("valid table");
        let units: Vec<_> = (1..=3).map(|i| t.meta.by_name(&format!("w[{i}]")).and_then(|s| s.unit)).collect();
        assert_eq!(units, [Some("m"), Some("rad"), Some("m")]);
        let md = &t.meta.model_description;
        let w2 = &md[md.find(r#"name="w[2]""#).expect("w[2] written")..];
        assert!(w2[..w2.find("</ScalarVariable>").expect("closed")].contains(r#"unit="rad""#));
        assert!(md.contains(r#"<Unit name="rad">"#) && md.contains(r#"<Unit name="m">"#));
        let mut v = good();
        v.push(Var::real("w", |m: &M, i| m.v[i]).output().array(3).units(&["m", "rad"]).depends_on(&[]));
        expect_err(v, "expected 1 or 3 units, received 2");
        let mut v = good();
        v.push(Var::real("w", |m: &M, i| m.v[i]).output().array(3).units(&["m", "furlong", "m"]).depends_on(&[]));
        expect_err(v, "`w[2]` has unit `furlong`");
    }

    #[test]
    fn values_are_checked_and_lifted_declarations_reach_the_inner_part() {
        struct Outer {
            inner: M,
            touched: bool,
        }
        let k = Var::integer("k", |m: &M, _| m.k).set_integer(|m, _, x| m.k = x).fixed().start(2).range(0.0, 3.0);
        let mut m = M::default();
        assert!(k.set_value(&mut m, 0, &Value::Integer(3)).is_ok());
        let e = k.set_value(&mut m, 0, &Value::Integer(4)).unwrap_err();
        assert!(e.contains("`k` must be in [0, 3], received 4"), "{e}");
        assert!(k.set_value(&mut m, 0, &Value::Real(1.0)).unwrap_err().contains("is a Integer"));
        assert_eq!(m.k, 3, "a refused value is not written");
        let lifted = k.lift(
            |o: &Outer| &o.inner,
            |o: &mut Outer| {
                o.touched = true;
                &mut o.inner
            },
        );
        let mut o = Outer { inner: M::default(), touched: false };
        lifted.set_value(&mut o, 0, &Value::Integer(1)).unwrap();
        assert_eq!((o.inner.k, o.touched), (1, true));
        assert_eq!(lifted.value(&o, 0), Value::Integer(1));
        let v = Var::real("v", |m: &M, i| m.v[i]).set_real(|m, i, x| m.v[i] = x).input().array(3).min(0.0).start(0.0);
        let mut m = M::default();
        m.v[2] = -1.0;
        assert!(v.check(&m).unwrap_err().contains("`v[3]` must be in [0, inf], received -1"));
        assert!(v.set_value(&mut m, 0, &Value::Real(f64::INFINITY)).unwrap_err().contains("finite"));
    }

    #[test]
    fn broken_rules_are_reported() {
        let mut v = good();
        v.push(Var::real("a", |m: &M, _| m.a).output().depends_on(&[]));
        expect_err(v, "used twice");
        let mut v = good();
        v.push(Var::real("out", |m: &M, _| m.a).output().depends_on(&[]));
        expect_err(v, "prefix of");
        let mut v = good();
        v.push(Var::real("p", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).fixed());
        expect_err(v, "needs a start value");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).output().depends_on(&["nothere"]));
        expect_err(v, "not a variable");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).output().depends_on(&["out.y"]));
        expect_err(v, "direct dependencies are inputs");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).output().depends_on(&["a"]));
        expect_err(v, "direct dependencies are inputs");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).output());
        expect_err(v, "must declare the inputs");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).fixed().start(1.0).unit("furlong"));
        expect_err(v, "not one of the known units");
        let mut v = good();
        v.push(Var::integer("i", |m: &M, _| m.k).set_real(|m, _, x| m.a = x).fixed().start(1));
        expect_err(v, "setter of another type");
        let mut v = good();
        v.push(Var::real("w", |m: &M, i| m.v[i]).set_real(|m, i, x| m.v[i] = x).input().array(3).starts(&[1.0, 2.0]));
        expect_err(v, "expected 1 or 3 start values, received 2");
        let mut v = good();
        v.push(Var::integer("j", |m: &M, _| m.k).set_integer(|m, _, x| m.k = x).fixed().start(7).range(0.0, 3.0));
        expect_err(v, "outside its range");
        let mut v = good();
        v.push(Var::real("2bad", |m: &M, _| m.a).output().depends_on(&[]));
        expect_err(v, "not a legal structured name");
        let mut v = good();
        v.push(Var::real("z", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).input().start(f64::NAN));
        expect_err(v, "not finite");
    }
}
