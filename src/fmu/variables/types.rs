//! The base types, causality, variability and `initial` attribute, the [`Value`] of any base
//! type, the Rust types that are base types ([`VarValue`]), and the FMI version a text is
//! written for ([`FmiVersion`]).

use std::sync::Arc;

/// The FMI version an instance serves or a document is written for. The table, its checks and
/// the instance are the same for both; what differs is spelled here (type names, function
/// names) and in the writers (`crate::fmu::model_description`, docs/interface.md "FMI 3.0").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    Fmi2,
    Fmi3,
}

impl FmiVersion {
    /// The prefix of the C functions: `fmi2` or `fmi3`.
    pub fn prefix(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "fmi2",
            FmiVersion::Fmi3 => "fmi3",
        }
    }
}

/// The item names of an Integer variable that names a mode: an `<EnumerationType>` of FMI 3.0
/// (FMI 2.0 writes the variable as a plain Integer with its range). Items are `(name, value)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Enumeration {
    /// The type name written to `<TypeDefinitions>` (`declaredType` of the variable).
    pub name: &'static str,
    pub items: Vec<(&'static str, i32)>,
}

/// Shared by every scalar of the variable (cheap to clone).
pub type EnumerationRef = Arc<Enumeration>;

/// The base types (FMI 2.0 names; [`VarType::name_in`] gives the FMI 3.0 ones).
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

    /// The element name in the modelDescription.xml of `version`: FMI 3.0 names the width of
    /// Real (`Float64`) and Integer (`Int64`, the type of `fmi3GetInt64`, which this FMU uses for
    /// its 32-bit integers so that FMI 3.0 and FMI 2.0 importers read the same values).
    pub fn name_in(self, version: FmiVersion) -> &'static str {
        match (version, self) {
            (FmiVersion::Fmi3, VarType::Real) => "Float64",
            (FmiVersion::Fmi3, VarType::Integer) => "Int64",
            _ => self.as_str(),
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
