//! What the plant is set up with, as its errors and modes name it: [`Setting`] (its
//! configuration and step, which the servicer names by its parameters) and the items of
//! [`BaseMode`] (`crate::mode`).

use super::BaseMode;
use crate::error::Quantity;

/// What the plant's errors are about besides the joints' and the friction's fields
/// ([`super::flexible_joint::ElasticityField`], [`super::friction::FrictionField`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// The uniform gravity of [`super::PlantConfig`].
    Gravity,
    /// The step of an integration (a divergence's remedy names it).
    IntegrationStep,
}

impl Quantity for Setting {
    fn words(&self) -> &'static str {
        match self {
            Setting::Gravity => "gravity",
            Setting::IntegrationStep => "integration step",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Setting; 2] = [Setting::Gravity, Setting::IntegrationStep];
        &ALL[*self as usize]
    }
}

crate::mode::mode_items!(BaseMode { FreeFloating => "freeFloating", Prescribed => "prescribed" });

#[cfg(test)]
mod tests {
    #[test]
    fn base_modes_are_listed_by_value() {
        crate::mode::assert_listed_by_value::<super::BaseMode>();
    }
}
