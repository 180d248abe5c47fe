//! What a step may reuse of what a caller computed at its start state (`docs/model.md` §3,
//! *The first stage*): the first stage's method, H factored, a derivative with its input.

use crate::dynamics::reduced::BaseElimination;
use crate::plant::spring_modes::SpringModes;
use crate::plant::{BaseMode, PlantInput, StateVector};
use crate::robot::NJ;

/// How the derivative at a step's start (the first stage, and [`Plant::derivative`]) gets ν̇.
/// With the joint-mode term it is always [`FirstStage::FromFactor`]: H is factored there anyway.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FirstStage {
    /// The ABA: nothing needs H factored.
    #[default]
    Aba,
    /// Eq. 1 solved with H factored at the state ([`FactoredInertia`]; `docs/model.md` §3, *The
    /// first stage*): RNEA and substitutions, cheaper than the ABA when a controller hands the
    /// factor over; otherwise the plant factors H itself (CRBA, reduced dynamics, Cholesky).
    FromFactor,
}

/// Eq. 1's H factored at one configuration, what a step with the joint-mode term starts from:
/// the link inertia M = L Lᵀ that the joint springs drive ([`SpringModes`]) and, with a
/// free-floating base, the base's elimination. Its first stage solves eq. 1 with it
/// (`docs/model.md` §3, *The first stage*).
#[derive(Clone, Copy, Debug)]
pub enum FactoredInertia {
    /// M = H* (eq. 2) and the factor of H_b with H_b⁻¹ H_bm.
    FreeFloating { h_star: SpringModes, base: BaseElimination },
    /// M = H_m: the base's acceleration is given (`docs/model.md` §8).
    Prescribed { h_m: SpringModes },
}

impl FactoredInertia {
    /// The free-floating factor from the reduced dynamics of eq. 2–4 and H*'s Cholesky factor
    /// ([`crate::dynamics::reduced::ReducedDynamics::h_star_factor`]).
    pub fn free_floating(
        reduced: &crate::dynamics::reduced::ReducedDynamics,
        h_star: nalgebra::Cholesky<f64, nalgebra::Const<NJ>>,
    ) -> Self {
        FactoredInertia::FreeFloating { h_star: SpringModes::new(h_star), base: reduced.base_elimination() }
    }

    /// The factored link inertia that the joint springs drive.
    pub fn spring_modes(&self) -> &SpringModes {
        match self {
            FactoredInertia::FreeFloating { h_star, .. } => h_star,
            FactoredInertia::Prescribed { h_m } => h_m,
        }
    }

    pub(super) fn base_mode(&self) -> BaseMode {
        match self {
            FactoredInertia::FreeFloating { .. } => BaseMode::FreeFloating,
            FactoredInertia::Prescribed { .. } => BaseMode::Prescribed,
        }
    }
}

/// What a caller already computed at the state that a step (or a derivative) starts from, handed
/// to [`Plant::step_from`] and [`Plant::derivative_from`]: the plant keeps nothing between calls
/// (`docs/model.md` §3, *The first stage*). The default is nothing: the plant computes it all.
/// Each part must be what the plant computes there itself, bit for bit, so that where it came
/// from does not change a bit of the step.
#[derive(Clone, Copy, Debug, Default)]
pub struct StepStart<'a> {
    /// The workspace ([`Plant::data`]) holds the forward kinematics of the state's configuration:
    /// the caller computed them through the plant just before (a controller sampling this state).
    pub kinematics: bool,
    /// H factored at the state (a controller's H* free floating, from the same kinematics and
    /// CRBA; [`Plant::factor_inertia`]): used by the first stage and the joint-mode term.
    pub factored: Option<&'a FactoredInertia>,
    /// The derivative at the state and the input it was computed for ([`Plant::derivative_from`]):
    /// the first stage, if it holds for the step's input ([`Plant::step_from`]).
    pub derivative: Option<&'a Derivative>,
}

/// A derivative of the state with the input it was computed for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derivative {
    pub input: PlantInput,
    pub value: StateVector,
}

/// Whether two slices hold the same bits (so +0 and −0 differ, and NaN equals itself).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

pub(super) fn same_input(a: &PlantInput, b: &PlantInput) -> bool {
    same_bits(a.motor_torque.as_slice(), b.motor_torque.as_slice())
        && same_bits(a.base_wrench.as_slice(), b.base_wrench.as_slice())
        && same_bits(a.flange_wrench.as_slice(), b.flange_wrench.as_slice())
        && same_bits(a.base_acceleration.as_slice(), b.base_acceleration.as_slice())
}
