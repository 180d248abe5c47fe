//! [`Var`]: the declaration of one variable (scalar or array) and its builder, with its
//! accessors into the model ([`Access`]).

use std::sync::Arc;

use super::rules::check_value;
use super::types::{Causality, Enumeration, EnumerationRef, Initial, Value, VarType, VarValue, Variability};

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

/// Declaration of one variable (a scalar, or an array flattened to `name[1..n]`).
///
/// Built with [`Var::real`], [`Var::integer`], [`Var::boolean`] or [`Var::string`] and the
/// chained setters below; the causality defaults to `local` until one of
/// [`Var::parameter`], [`Var::input`] or [`Var::output`] is called. A declaration may be made
/// on a part of a model (say its parameter struct) and [lifted](Var::lift) into the model.
pub struct Var<M> {
    pub(super) name: &'static str,
    pub(super) len: Option<usize>,
    pub(super) causality: Causality,
    pub(super) variability: Variability,
    pub(super) initial: Option<Initial>,
    pub(super) start: Vec<Value>,
    /// None, one unit for every element, or one per element (a joint array of an arm with
    /// revolute and prismatic joints).
    pub(super) unit: Vec<&'static str>,
    pub(super) description: &'static str,
    pub(super) min: Option<f64>,
    pub(super) max: Option<f64>,
    pub(super) depends_on: Option<Vec<&'static str>>,
    /// The item names of an Integer that names a mode (an FMI 3.0 `<EnumerationType>`).
    pub(super) enumeration: Option<EnumerationRef>,
    pub(super) access: Access<M>,
    /// A setter of another type than the getter was given (reported by `VariableTable::new`).
    pub(super) setter_mismatch: bool,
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
            enumeration: None,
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
            enumeration: self.enumeration,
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
    /// The SI unit (must be one of [`units::KNOWN_UNITS`](crate::fmu::units::KNOWN_UNITS)).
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

    /// An Integer that names the items of a mode: FMI 3.0 writes it as an `<Enumeration>` of the
    /// type `type_name` with these `(name, value)` items, set and read through fmi3SetInt64 /
    /// fmi3GetInt64 with the same values as FMI 2.0's Integer (`crate::mode`).
    pub fn enumeration(mut self, type_name: &'static str, items: &[(&'static str, i32)]) -> Self {
        self.enumeration = Some(Arc::new(Enumeration { name: type_name, items: items.to_vec() }));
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
