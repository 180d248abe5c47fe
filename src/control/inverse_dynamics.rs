//! Inverse-dynamics (feedback-linearizing) impedance controller (paper §3.2, eq. 12–16;
//! Abiko et al.), with the two feed-forward terms it needs: μ and the wrench acceleration.

use nalgebra::Vector6;

use super::context::ControlContext;
use crate::dynamics::reduced::ReducedDynamics;
use crate::robot::VectorJ;

/// K_p, K_d and M of eq. 15 (diagonal). Start values (variable table): the paper's table
/// values K_p = 40, K_d = 13, M = 1 (its "ξ = 0.7, f = 10 Hz" remark does not produce them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InverseDynamicsGains {
    pub kp: Vector6<f64>,
    pub kd: Vector6<f64>,
    pub m: Vector6<f64>,
}

/// `τ = J*ᵀ Λ (u − μ − (Λ⁻¹ + Λ_b⁻¹) F_e) + (I − J*ᵀ J̄*ᵀ) Γ` (eq. 13, using H* J̄* = J*ᵀ Λ),
/// `u = M ẍ_t − K_p Δx − K_d Δẋ` (eq. 15).
pub fn inverse_dynamics_torque(gains: &InverseDynamicsGains, k: &ControlContext<'_>) -> VectorJ {
    let u = gains.m.component_mul(&k.target_acceleration)
        - gains.kp.component_mul(&k.pose_error)
        - gains.kd.component_mul(&k.twist_error);
    k.os.j_star.transpose() * k.os.lambda_apply(&(u - k.drift_acceleration - k.wrench_acceleration))
        + k.null_space_damping_torque()
}

/// `(Λ⁻¹ + Λ_b⁻¹) F_e` of eq. 12–13: the flange acceleration the external wrench causes, with
/// `Λ_b⁻¹ = J_b H_b⁻¹ J_bᵀ` from the base factorization held in `reduced`.
pub fn wrench_acceleration(
    lambda_inv: &nalgebra::Matrix6<f64>,
    reduced: &ReducedDynamics,
    fe: &Vector6<f64>,
) -> Vector6<f64> {
    if *fe == Vector6::zeros() {
        return Vector6::zeros();
    }
    (lambda_inv + reduced.base_inverse_inertia()) * fe
}
