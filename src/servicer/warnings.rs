//! The warnings a loop's parameters call for, given once when it is built.

use nalgebra::{UnitQuaternion, Vector3};

use super::*;
use crate::dynamics::crba::crba;
use crate::dynamics::jacobian::flange_jacobian;
use crate::dynamics::reduced::reduced_dynamics;

/// The step that resolves friction on rigid joints: [`parameters::FRICTION_STEP_FRACTION`] of
/// m / (F_c/v_s + F_v)_max with m the smallest eigenvalue of H* at q0 (`docs/model.md` §7).
fn rigid_friction_step(model: &Model, params: &ServicerParameters) -> f64 {
    let mut data: crate::robot::Data = crate::robot::Data::default();
    crate::dynamics::kinematics::forward_kinematics(
        model,
        &mut data,
        &Vector3::zeros(),
        &UnitQuaternion::identity(),
        &params.q0,
    );
    let h = crba(&mut data);
    let jac = flange_jacobian(&data);
    match reduced_dynamics(&h, &jac) {
        Ok(r) => {
            parameters::FRICTION_STEP_FRACTION * r.h_star.symmetric_eigenvalues().min()
                / params.friction.max_slope().max()
        }
        Err(_) => f64::NAN,
    }
}

/// The warnings that `params` call for on the arm `model` integrated at `step`: the automatic
/// step that does not resolve friction on rigid joints (`docs/model.md` §7), effort limits that
/// the URDF does not give.
pub(super) fn construction_warnings(model: &Model, params: &ServicerParameters, step: f64) -> Vec<String> {
    let mut messages = Vec::new();
    // docs/model.md §7: with rigid joints the automatic step does not resolve friction.
    if !params.flexible_joints && params.friction.is_active() && params.integration_step == 0.0 {
        messages.push(format!(
            "friction on rigid joints: the automatic integration step ({} s) does not resolve it; set integrationStep \
             <= {:.2e} s (0.25 x the smallest joint-space inertia at q0 x friction.smoothingVelocity / the largest \
             friction slope, docs/model.md section 7)",
            step,
            rigid_friction_step(model, params)
        ));
    }
    if params.torque_saturation {
        let unlimited: Vec<String> = model
            .joints
            .iter()
            .enumerate()
            .filter(|(_, j)| !(j.effort > 0.0))
            .map(|(i, _)| (i + 1).to_string())
            .collect();
        if !unlimited.is_empty() {
            messages.push(format!(
                "torque saturation: the URDF gives no <limit effort> for joint(s) {}: their torque is not clipped",
                unlimited.join(", ")
            ));
        }
    }
    messages
}
