//! The crate-wide error type.
//!
//! Every variant carries the numbers that explain the failure, so a message printed through an
//! FMI logger says what was expected and what was received.

/// Errors of the crate. New variants may be added without a breaking change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A URDF file cannot be used as a model: `file`, the offending `element` and the `reason`.
    #[error("URDF '{file}': {element}: {reason}")]
    Urdf { file: String, element: String, reason: String },

    /// A value outside its domain, for names built at run time (e.g. `joint stiffness[3]`): the
    /// quantity in the model's words (the FMU names its variable).
    #[error("invalid value for {name}: {reason} (got {value})")]
    InvalidValue { name: String, value: String, reason: String },

    /// A value that breaks its declaration (a range, finiteness): the message names the
    /// variable, its bounds and the value received.
    #[error("invalid parameter: {0}")]
    Declaration(String),

    /// A saved state (snapshot bytes) that cannot be restored: truncated, corrupted, forged, or
    /// of another robot model.
    #[error("saved servicer state rejected: {0}")]
    Snapshot(String),

    /// A step that asks for more work than one call may do (bounded work per call).
    #[error("{0}")]
    TooMuchWork(String),

    /// A numerical failure (e.g. a mass matrix that is not positive definite, a state that
    /// became non-finite).
    #[error("numerical failure in {context}: {reason}")]
    Numerical { context: String, reason: String },

    /// A quaternion that cannot be normalized: a non-finite component, or a norm below
    /// [`MIN_QUATERNION_NORM`](crate::control::MIN_QUATERNION_NORM).
    #[error(
        "quaternion (w, x, y, z) = ({w}, {x}, {y}, {z}) cannot be normalized: expected finite \
         components with norm >= {min_norm}, got norm {norm}"
    )]
    InvalidQuaternion {
        /// Scalar part as received.
        w: f64,
        /// First vector component as received.
        x: f64,
        /// Second vector component as received.
        y: f64,
        /// Third vector component as received.
        z: f64,
        /// Euclidean norm of (w, x, y, z) (NaN or infinite for non-finite input).
        norm: f64,
        /// The smallest accepted norm.
        min_norm: f64,
    },

    /// A non-finite (NaN or infinite) value of a named input; `index` is 1-based, as in the FMI
    /// variable's element `name[index]` (1 for a scalar).
    #[error("input {name}[{index}] = {value} is not finite: expected a finite number")]
    NonFiniteInput {
        /// What it is, in the model's words, e.g. `target velocity` (the FMU names its variable).
        name: &'static str,
        /// 1-based component index.
        index: usize,
        /// The value received.
        value: f64,
    },

    /// An output that is not finite although the state was (an overflow, e.g. the mount wrench
    /// of an enormous velocity): the state has diverged. `output` is what it is, in the model's
    /// words; the FMU names its variable.
    #[error("outputs: {output} is not finite at t = {time} s")]
    NonFiniteOutput {
        /// E.g. "the commanded motor torque".
        output: &'static str,
        /// Time of the outputs (s).
        time: f64,
    },

    /// A parameter outside its admissible range.
    #[error("parameter {name} = {value} is invalid: expected {expected}")]
    InvalidParameter {
        /// Parameter, in the model's words, e.g. `manoeuvre duration`.
        name: &'static str,
        /// The value received.
        value: f64,
        /// The admissible range, in words, e.g. `a finite number > 0`.
        expected: &'static str,
    },
}

impl Error {
    pub(crate) fn urdf(file: &str, element: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::Urdf { file: file.to_string(), element: element.into(), reason: reason.into() }
    }

    pub fn invalid(name: impl Into<String>, value: impl core::fmt::Display, reason: impl Into<String>) -> Self {
        Error::InvalidValue { name: name.into(), value: value.to_string(), reason: reason.into() }
    }
}

/// Result with the crate's [`Error`].
pub type Result<T> = core::result::Result<T, Error>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_expected_and_received_values() {
        let e = Error::InvalidParameter { name: "manoeuvre duration", value: -2.0, expected: "a finite number > 0" };
        let m = e.to_string();
        assert!(m.contains("manoeuvre duration") && m.contains("-2") && m.contains("> 0"), "{m}");

        let e = Error::NonFiniteInput { name: "target velocity", index: 2, value: f64::NAN };
        assert_eq!(e.to_string(), "input target velocity[2] = NaN is not finite: expected a finite number");
    }
}
