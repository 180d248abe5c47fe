//! The crate-wide error type.
//!
//! Every variant carries the numbers that explain the failure, so a message printed through an
//! FMI logger says what was expected and what was received.
//!
//! **One identity per quantity.** An error about a parameter, an input or an output carries the
//! quantity itself, as a [`Quantity`]: a value of the model's own enum (`servicer::Parameter`,
//! `servicer::Input`, `facility::Output`, …, or a lower layer's field, such as the plant's
//! `ElasticityField`), never a phrase. The error knows nothing of the models: it holds the
//! quantity as `&'static dyn Quantity` and asks it only for its words. Where the message is
//! shown decides how each quantity is named:
//! - [`Display`](core::fmt::Display) names it in the model's words ("invalid value for joint
//!   stiffness[5]"), for the Rust API;
//! - [`Error::named`] names it by a function of the quantity: an FMU adapter passes its table's
//!   map from its model's enums to the FMI variables ("invalid value for joint.stiffness[5]"),
//!   found by [`<dyn Quantity>::downcast`], not by searching the text.
//!
//! A reason may mention another quantity ([`Reason::mention`]: an integration step must divide
//! *the control period*); it is named the same way. A layer that calls a lower layer's check
//! names the lower layer's fields by its own quantities with [`Error::map_quantities`].

use core::any::Any;
use core::fmt;
use std::borrow::Cow;

/// A quantity of a model that an error can be about: a variant of a field-less enum (a
/// parameter, an input, an output, a lower layer's field). Two quantities are equal when they
/// are the same value of the same type.
pub trait Quantity: Any + fmt::Debug + Send + Sync + SameQuantity {
    /// What it is, in the model's words (e.g. "integration step"): how [`Display`](fmt::Display)
    /// names it.
    fn words(&self) -> &'static str;
    /// The same value with a `'static` lifetime, as an error holds it (each enum keeps its
    /// values in a static table).
    fn to_static(&self) -> &'static dyn Quantity;
}

/// Equality across [`Quantity`] trait objects; implemented for every `PartialEq` type (implement
/// [`Quantity`] only).
pub trait SameQuantity {
    /// Whether `other` is a value of this type equal to this one.
    fn same(&self, other: &dyn Any) -> bool;
}

impl<T: PartialEq + Any> SameQuantity for T {
    fn same(&self, other: &dyn Any) -> bool {
        other.downcast_ref::<T>() == Some(self)
    }
}

impl PartialEq for dyn Quantity {
    fn eq(&self, other: &Self) -> bool {
        self.same(other as &dyn Any)
    }
}

impl dyn Quantity {
    /// This quantity as a `Q`, if it is one: how an adapter finds the value of its model's enum
    /// that an error is about.
    pub fn downcast<Q: Quantity + Copy>(&self) -> Option<Q> {
        (self as &dyn Any).downcast_ref::<Q>().copied()
    }

    /// Whether this quantity is `q`.
    pub fn is<Q: Quantity + Copy + PartialEq>(&self, q: Q) -> bool {
        self.downcast::<Q>() == Some(q)
    }
}

/// How a message names the quantities: the variable of each that the caller knows (an FMU
/// adapter: its table's), `None` for the model's words.
pub type Names<'a> = &'a dyn Fn(&dyn Quantity) -> Option<&'static str>;

/// Why a value is refused, or what went wrong: text that may mention other quantities (an
/// integration step "must divide the control period"). A mention reads "the {words}" in the
/// model's words and is the variable's name where the caller names the quantities.
/// Its first text is held apart, so that a reason in words alone (the errors of the numerical
/// kernels) needs no list: building one costs what a `String` costs.
#[derive(Clone, Debug, PartialEq)]
pub struct Reason {
    first: Cow<'static, str>,
    rest: Vec<Part>,
}

#[derive(Clone, Debug, PartialEq)]
enum Part {
    Text(Cow<'static, str>),
    Mention(&'static dyn Quantity),
}

impl Reason {
    /// A reason in words.
    pub fn new(text: impl Into<Cow<'static, str>>) -> Self {
        Reason { first: text.into(), rest: Vec::new() }
    }

    /// This reason, then a mention of `q`.
    pub fn mention(mut self, q: impl Quantity) -> Self {
        self.rest.push(Part::Mention(q.to_static()));
        self
    }

    /// This reason, then `text`.
    pub fn then(mut self, text: impl Into<Cow<'static, str>>) -> Self {
        self.rest.push(Part::Text(text.into()));
        self
    }

    /// This reason, then every part of `other` (its mentions kept).
    pub fn append(mut self, other: Reason) -> Self {
        self.rest.push(Part::Text(other.first));
        self.rest.extend(other.rest);
        self
    }

    fn map_quantities(&mut self, f: &dyn Fn(&'static dyn Quantity) -> &'static dyn Quantity) {
        for part in &mut self.rest {
            if let Part::Mention(q) = part {
                *q = f(*q);
            }
        }
    }

    fn render(&self, f: &mut fmt::Formatter<'_>, names: Names<'_>) -> fmt::Result {
        f.write_str(&self.first)?;
        for part in &self.rest {
            match part {
                Part::Text(t) => f.write_str(t)?,
                Part::Mention(q) => match names(*q) {
                    Some(name) => f.write_str(name)?,
                    None => write!(f, "the {}", q.words())?,
                },
            }
        }
        Ok(())
    }
}

impl From<&'static str> for Reason {
    fn from(text: &'static str) -> Self {
        Reason::new(text)
    }
}

impl From<String> for Reason {
    fn from(text: String) -> Self {
        Reason::new(text)
    }
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.render(f, &|_| None)
    }
}

/// The admissible values of a real quantity, as the physics checks them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Domain {
    /// Any finite number.
    Finite,
    /// Finite and ≥ 0.
    NonNegative,
    /// Finite and > 0.
    Positive,
}

impl Domain {
    /// The domain in words, as a message says it ("finite and > 0").
    pub fn words(self) -> &'static str {
        match self {
            Domain::Finite => "finite",
            Domain::NonNegative => "finite and >= 0",
            Domain::Positive => "finite and > 0",
        }
    }

    /// Whether `v` lies in the domain.
    pub fn admits(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Domain::Finite => true,
                Domain::NonNegative => v >= 0.0,
                Domain::Positive => v > 0.0,
            }
    }

    /// Checks `value`, the value of the scalar `quantity`: outside the domain it is an
    /// [`Error::InvalidValue`] naming the quantity.
    pub fn check(self, quantity: impl Quantity, value: f64) -> Result<()> {
        self.refuse(quantity.to_static(), None, value)
    }

    /// Checks every element of `values`, the values of the array `quantity`: the first one
    /// outside the domain is an [`Error::InvalidValue`] naming its element (1-based).
    pub fn check_each(self, quantity: impl Quantity, values: &[f64]) -> Result<()> {
        let quantity = quantity.to_static();
        values.iter().enumerate().try_for_each(|(i, &v)| self.refuse(quantity, Some(i + 1), v))
    }

    fn refuse(self, quantity: &'static dyn Quantity, element: Option<usize>, value: f64) -> Result<()> {
        if self.admits(value) {
            return Ok(());
        }
        Err(Error::InvalidValue {
            quantity,
            element,
            value: value.to_string(),
            reason: Reason::new(format!("must be {}", self.words())),
        })
    }
}

/// Errors of the crate. New variants may be added without a breaking change.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A URDF file cannot be used as a model: `file`, the offending `element` and the `reason`.
    Urdf { file: String, element: String, reason: String },

    /// A value outside its domain, or inconsistent with another quantity: the quantity (its
    /// `element`, 1-based, for one element of an array), the value as received, and why.
    InvalidValue { quantity: &'static dyn Quantity, element: Option<usize>, value: String, reason: Reason },

    /// A saved state (snapshot bytes) of a model that cannot be restored: truncated, corrupted,
    /// forged, or of another robot model. Every model's state (the servicer's loop, the base
    /// emulator, the attitude control) is rejected this way.
    Snapshot(String),

    /// A step that asks for more work than one call may do (bounded work per call).
    TooMuchWork(String),

    /// A numerical failure (e.g. a mass matrix that is not positive definite, a state that
    /// became non-finite).
    Numerical { context: String, reason: Reason },

    /// A quaternion that cannot be normalized: a non-finite component, or a norm below
    /// [`MIN_QUATERNION_NORM`](crate::control::MIN_QUATERNION_NORM).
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

    /// A non-finite (NaN or infinite) value of an input; `index` is 1-based, as in the FMI
    /// variable's element `name[index]` (1 for a scalar).
    NonFiniteInput {
        /// The input (the FMU names its variable).
        input: &'static dyn Quantity,
        /// 1-based component index.
        index: usize,
        /// The value received.
        value: f64,
    },

    /// An output that is not finite although the state was (an overflow, e.g. the mount wrench
    /// of an enormous velocity): the state has diverged.
    NonFiniteOutput {
        /// The output (the FMU names its variable).
        output: &'static dyn Quantity,
        /// Time of the outputs (s).
        time: f64,
    },
}

impl Error {
    pub(crate) fn urdf(file: &str, element: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::Urdf { file: file.to_string(), element: element.into(), reason: reason.into() }
    }

    /// `value` of `quantity` is refused, for `reason`.
    pub fn invalid(quantity: impl Quantity, value: impl fmt::Display, reason: impl Into<Reason>) -> Self {
        Error::InvalidValue {
            quantity: quantity.to_static(),
            element: None,
            value: value.to_string(),
            reason: reason.into(),
        }
    }

    /// `value` of element `element` (1-based) of `quantity` is refused, for `reason`.
    pub fn invalid_element(
        quantity: impl Quantity,
        element: usize,
        value: impl fmt::Display,
        reason: impl Into<Reason>,
    ) -> Self {
        Error::InvalidValue {
            quantity: quantity.to_static(),
            element: Some(element),
            value: value.to_string(),
            reason: reason.into(),
        }
    }

    /// Element `index` (1-based) of `input` is not finite.
    pub fn non_finite_input(input: impl Quantity, index: usize, value: f64) -> Self {
        Error::NonFiniteInput { input: input.to_static(), index, value }
    }

    /// `output` is not finite at `time`.
    pub fn non_finite_output(output: impl Quantity, time: f64) -> Self {
        Error::NonFiniteOutput { output: output.to_static(), time }
    }

    /// The quantity the error is about (the value's, the input's, the output's), if any.
    pub fn quantity(&self) -> Option<&'static dyn Quantity> {
        match self {
            Error::InvalidValue { quantity, .. } => Some(*quantity),
            Error::NonFiniteInput { input, .. } => Some(*input),
            Error::NonFiniteOutput { output, .. } => Some(*output),
            _ => None,
        }
    }

    /// The same error with every quantity `q` in it (the one it is about, those its reason
    /// mentions) replaced by `f(q)`: how a layer names the fields of a lower layer's check by
    /// its own quantities.
    pub fn map_quantities(mut self, f: impl Fn(&'static dyn Quantity) -> &'static dyn Quantity) -> Self {
        match &mut self {
            Error::InvalidValue { quantity, reason, .. } => {
                *quantity = f(*quantity);
                reason.map_quantities(&f);
            }
            Error::Numerical { reason, .. } => reason.map_quantities(&f),
            Error::NonFiniteInput { input, .. } => *input = f(*input),
            Error::NonFiniteOutput { output, .. } => *output = f(*output),
            _ => {}
        }
        self
    }

    /// The message with each quantity named by `names` (where it gives no name, in the model's
    /// words): an FMU adapter passes its map to the FMI variables.
    pub fn named<'a>(&'a self, names: Names<'a>) -> impl fmt::Display + 'a {
        Named { error: self, names }
    }

    fn render(&self, f: &mut fmt::Formatter<'_>, names: Names<'_>) -> fmt::Result {
        let name = |f: &mut fmt::Formatter<'_>, q: &dyn Quantity| match names(q) {
            Some(n) => f.write_str(n),
            None => f.write_str(q.words()),
        };
        match self {
            Error::Urdf { file, element, reason } => write!(f, "URDF '{file}': {element}: {reason}"),
            Error::InvalidValue { quantity, element, value, reason } => {
                f.write_str("invalid value for ")?;
                name(f, *quantity)?;
                if let Some(i) = element {
                    write!(f, "[{i}]")?;
                }
                f.write_str(": ")?;
                reason.render(f, names)?;
                write!(f, " (got {value})")
            }
            Error::Snapshot(m) => write!(f, "saved state rejected: {m}"),
            Error::TooMuchWork(m) => f.write_str(m),
            Error::Numerical { context, reason } => {
                write!(f, "numerical failure in {context}: ")?;
                reason.render(f, names)
            }
            Error::InvalidQuaternion { w, x, y, z, norm, min_norm } => write!(
                f,
                "quaternion (w, x, y, z) = ({w}, {x}, {y}, {z}) cannot be normalized: expected finite components \
                 with norm >= {min_norm}, got norm {norm}"
            ),
            Error::NonFiniteInput { input, index, value } => {
                f.write_str("input ")?;
                name(f, *input)?;
                write!(f, "[{index}] = {value} is not finite: expected a finite number")
            }
            Error::NonFiniteOutput { output, time } => {
                f.write_str("outputs: ")?;
                name(f, *output)?;
                write!(f, " is not finite at t = {time} s")
            }
        }
    }
}

struct Named<'a> {
    error: &'a Error,
    names: Names<'a>,
}

impl fmt::Display for Named<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.error.render(f, self.names)
    }
}

impl fmt::Display for Error {
    /// The message in the model's words.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.render(f, &|_| None)
    }
}

impl std::error::Error for Error {}

/// Result with the crate's [`Error`].
pub type Result<T> = core::result::Result<T, Error>;

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Q {
        Step,
        Period,
    }

    impl Quantity for Q {
        fn words(&self) -> &'static str {
            match self {
                Q::Step => "integration step",
                Q::Period => "control period",
            }
        }
        fn to_static(&self) -> &'static dyn Quantity {
            static ALL: [Q; 2] = [Q::Step, Q::Period];
            &ALL[*self as usize]
        }
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    struct Other;

    impl Quantity for Other {
        fn words(&self) -> &'static str {
            "other"
        }
        fn to_static(&self) -> &'static dyn Quantity {
            &Other
        }
    }

    fn names(q: &dyn Quantity) -> Option<&'static str> {
        q.downcast::<Q>().map(|q| match q {
            Q::Step => "integrationStep",
            Q::Period => "controlPeriod",
        })
    }

    #[test]
    fn messages_name_expected_and_received_values() {
        let e = Domain::Positive.check(Q::Period, -2.0).unwrap_err();
        assert_eq!(e.to_string(), "invalid value for control period: must be finite and > 0 (got -2)");
        let e = Error::non_finite_input(Q::Step, 2, f64::NAN);
        assert_eq!(e.to_string(), "input integration step[2] = NaN is not finite: expected a finite number");
        let e = Domain::NonNegative.check_each(Q::Step, &[0.0, 1.0, -1.0]).unwrap_err();
        assert_eq!(e.to_string(), "invalid value for integration step[3]: must be finite and >= 0 (got -1)");
    }

    /// The same error names its quantities in words, or by the caller's names: the one it is
    /// about and those its reason mentions.
    #[test]
    fn quantities_are_named_where_the_message_is_shown() {
        let reason = Reason::new("must divide ").mention(Q::Period).then(" = 0.001 s");
        let e = Error::invalid(Q::Step, 3e-4, reason);
        assert_eq!(
            e.to_string(),
            "invalid value for integration step: must divide the control period = 0.001 s (got 0.0003)"
        );
        assert_eq!(
            e.named(&names).to_string(),
            "invalid value for integrationStep: must divide controlPeriod = 0.001 s (got 0.0003)"
        );
        // A quantity the caller does not name stays in words.
        let e = Error::non_finite_output(Other, 1.5);
        assert_eq!(e.named(&names).to_string(), "outputs: other is not finite at t = 1.5 s");
        assert_eq!(Error::Snapshot("bad".into()).to_string(), "saved state rejected: bad");
    }

    #[test]
    fn quantities_compare_by_type_and_value() {
        let (a, b): (&dyn Quantity, &dyn Quantity) = (&Q::Step, Q::Step.to_static());
        assert!(a == b && a != Q::Period.to_static() && a != Other.to_static());
        assert!(b.is(Q::Step) && !b.is(Q::Period) && b.downcast::<Other>().is_none());
        assert_eq!(Error::invalid(Q::Step, 1, "x"), Error::invalid(Q::Step, 1, "x"));
        assert_ne!(Error::invalid(Q::Step, 1, "x"), Error::invalid(Q::Period, 1, "x"));
    }

    /// A layer names a lower layer's quantities by its own.
    #[test]
    fn quantities_can_be_mapped() {
        let e = Error::invalid(Q::Step, 1, Reason::new("divides ").mention(Q::Step));
        let e = e.map_quantities(|q| if q.is(Q::Step) { Q::Period.to_static() } else { q });
        assert_eq!(e, Error::invalid(Q::Period, 1, Reason::new("divides ").mention(Q::Period)));
    }
}
