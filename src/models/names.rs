//! How a message at the FMI boundary names the physics' quantities. An error carries the
//! quantity it is about ([`crate::error::Quantity`]: a value of its model's `Parameter`,
//! `Input` or `Output` enum); each adapter has one function from those values to its variables,
//! read from the one declaration of each name in its table ([`Variables`]), and the message
//! names the variable through it ([`message`]). Nothing searches the text.

use crate::error::{Error, Quantity};
use crate::sampling::Argument;

/// A model's map from its quantities to its variables (`None` for a quantity it has no
/// variable for: the message keeps the model's words).
pub(crate) type Variables = fn(&dyn Quantity) -> Option<&'static str>;

/// The message of `e` at the boundary of the model whose variables are `variables`.
pub(crate) fn message(e: &Error, variables: Variables) -> String {
    e.named(&|q| variables(q).or_else(|| common(q))).to_string()
}

/// The variables of every model: the arguments of `fmi2DoStep`.
fn common(q: &dyn Quantity) -> Option<&'static str> {
    q.downcast::<Argument>().map(|a| match a {
        Argument::CommunicationStep => "communicationStepSize",
    })
}

/// Every quantity of `quantities` has a variable by `variables` that the table `meta` declares
/// (a scalar or an array).
#[cfg(test)]
pub(crate) fn assert_declared(
    meta: &crate::fmu::variables::TableMeta,
    variables: Variables,
    quantities: impl IntoIterator<Item = &'static dyn Quantity>,
) {
    for q in quantities {
        let Some(variable) = variables(q) else { panic!("{q:?} has no variable in {}", meta.info.name) };
        let declared = meta.variables.iter().any(|v| v.name == variable || v.name.starts_with(&format!("{variable}[")));
        assert!(declared, "{q:?}: no variable {variable} in {}", meta.info.name);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_model_names_the_communication_step() {
        let e = crate::sampling::Clock::new(1e-3, 1, "grid step").check_step(-1.0).unwrap_err();
        assert_eq!(message(&e, |_| None), "invalid value for communicationStepSize: must be finite and >= 0 (got -1)");
    }
}
