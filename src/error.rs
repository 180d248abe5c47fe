//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong in the physics and control code. Variants carry the values that
/// explain the failure.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A URDF file cannot be used as a model: `file`, the offending `element` and the `reason`.
    #[error("URDF '{file}': {element}: {reason}")]
    Urdf { file: String, element: String, reason: String },
    /// A parameter or input value is out of its domain.
    #[error("invalid value for {name}: {reason} (got {value})")]
    InvalidValue { name: String, value: String, reason: String },
    /// A numerical failure (e.g. a mass matrix that is not positive definite).
    #[error("numerical failure in {context}: {reason}")]
    Numerical { context: String, reason: String },
}

impl Error {
    pub(crate) fn urdf(file: &str, element: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::Urdf { file: file.to_string(), element: element.into(), reason: reason.into() }
    }

    pub(crate) fn invalid(name: impl Into<String>, value: impl core::fmt::Display, reason: impl Into<String>) -> Self {
        Error::InvalidValue { name: name.into(), value: value.to_string(), reason: reason.into() }
    }
}

/// Result with the crate's [`Error`].
pub type Result<T> = core::result::Result<T, Error>;
