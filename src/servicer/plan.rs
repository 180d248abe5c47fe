//! What the loop derives from its parameters before anything is built: the parameters go down
//! once (`docs/model.md` §3, *The parameters go down once*). [`LoopPlan::of`] reads them all:
//! the plant's settings (joints, elasticity, gravity, integrator, first stage, friction, base),
//! the integration grid, and the initial state; [`super::Servicer::new`] then builds the plant
//! from the plan in one call and never reads the parameters again.

use nalgebra::UnitQuaternion;

use super::*;
use crate::control::{unit_quaternion_from_wxyz, ControlLaw};
use crate::plant::PlantSettings;

/// The loop's construction, derived from its parameters.
#[derive(Clone, Copy, Debug)]
pub(super) struct LoopPlan {
    /// Everything the plant is built from.
    pub(super) plant: PlantSettings,
    /// The integration step h and the steps per control period.
    pub(super) step: f64,
    pub(super) substeps: u64,
    /// The state at t = 0 before any preload of the springs: the base's pose and twist, q0 and
    /// q̇0, the motors with the links (`docs/model.md` §11).
    pub(super) initial: PlantState,
    /// The initial base attitude, normalized.
    pub(super) base_orientation: UnitQuaternion<f64>,
}

impl LoopPlan {
    /// The plan of `params` (validated by the caller).
    pub(super) fn of(params: &ServicerParameters) -> Result<Self> {
        // The Cartesian laws factor H* at every control instant, free floating the plant's own
        // (docs/model.md §3, *The first stage*): the first stage then starts from it. External
        // torques factor nothing, and on a prescribed base the plant's H_m is not the
        // controller's H*, so there the ABA is cheaper (flexible joints with the joint-mode term
        // start from the factor anyway).
        let first_stage = match (params.base, params.control_law()) {
            (BaseMode::FreeFloating, ControlLaw::JacobianTranspose(_) | ControlLaw::InverseDynamics(_)) => {
                FirstStage::FromFactor
            }
            (BaseMode::FreeFloating, ControlLaw::External) | (BaseMode::Prescribed, _) => FirstStage::Aba,
        };
        let plant = PlantSettings {
            config: params.plant_config(),
            integrator: params.effective_integrator(),
            first_stage,
            friction: params.friction,
            base: params.base,
            tolerance: params.integration_tolerance,
        };
        let initial = params.initial;
        let base_orientation = unit_quaternion_from_wxyz(initial.base_orientation)?;
        let mut state = PlantState::at_rest(initial.base_position, base_orientation, params.q0);
        // docs/model.md §11: the base's twist and the joint rates; the motors move with the links.
        let mut nu = VectorV::zeros();
        nu.fixed_rows_mut::<3>(0).copy_from(&initial.base_velocity);
        nu.fixed_rows_mut::<3>(3).copy_from(&initial.base_angular_velocity);
        nu.fixed_rows_mut::<NJ>(6).copy_from(&initial.qd0);
        state.set_nu(&nu);
        state.set_theta(&params.q0, &initial.qd0);
        Ok(LoopPlan {
            plant,
            step: params.effective_integration_step(),
            substeps: params.substeps()?,
            initial: state,
            base_orientation,
        })
    }
}
