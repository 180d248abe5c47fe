//! The FMI 2.0 base types, causality, variability and `initial` attribute, the [`Value`] of any
//! base type, and the Rust types that are base types ([`VarValue`]).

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
