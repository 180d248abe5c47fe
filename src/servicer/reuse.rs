//! What the step from a grid point can take over from the samples and outputs computed there.

use crate::plant::{Derivative, FactoredInertia, Kinematics, StepStart};

/// What was computed at grid point `index` for the plant step that starts there, handed to the
/// plant as a [`StepStart`] (derived data: never saved, dropped when the loop state is rolled
/// back or loaded). The control sample's forward kinematics and H* factor, and the derivative
/// that the outputs computed there (the mount wrench), would otherwise be computed again by the
/// step (`docs/model.md` §3, *The first stage*). Each is a value the plant made and checks: one
/// that does not hold any more (the workspace filled since, the base set to the inputs, the
/// grasp) is computed again, never used.
#[derive(Clone, Copy, Debug)]
pub(super) struct GridStart {
    pub(super) index: u64,
    pub(super) kinematics: Option<Kinematics>,
    pub(super) factored: Option<FactoredInertia>,
    pub(super) derivative: Option<Derivative>,
}

impl GridStart {
    /// The one of grid point `index` in `kept`, a new one if what is kept is of another point.
    pub(super) fn at(kept: &mut Option<GridStart>, index: u64) -> &mut GridStart {
        if !matches!(kept, Some(start) if start.index == index) {
            *kept = None;
        }
        kept.get_or_insert_with(|| GridStart::new(index))
    }

    pub(super) fn new(index: u64) -> Self {
        GridStart { index, kinematics: None, factored: None, derivative: None }
    }

    pub(super) fn step_start(&self) -> StepStart<'_> {
        StepStart {
            kinematics: self.kinematics,
            factored: self.factored.as_ref(),
            derivative: self.derivative.as_ref(),
        }
    }
}
