//! Inverse-dynamics (feedback-linearizing) impedance controller (paper §3.2, eq. 12–16;
//! Abiko et al.).

use nalgebra::Vector6;

use super::operational_space::OperationalSpace;
use crate::multibody::Vector7;

/// K_p, K_d and M of eq. 15 (diagonal). Defaults: the paper's table values K_p = 40, K_d = 13,
/// M = 1 (its "ξ = 0.7, f = 10 Hz" remark does not produce them; the table is kept).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InverseDynamicsGains {
    pub kp: Vector6<f64>,
    pub kd: Vector6<f64>,
    pub m: Vector6<f64>,
}

impl Default for InverseDynamicsGains {
    fn default() -> Self {
        Self { kp: Vector6::repeat(40.0), kd: Vector6::repeat(13.0), m: Vector6::repeat(1.0) }
    }
}

/// `τ = J*ᵀ Λ (u − μ − (Λ⁻¹ + Λ_b⁻¹) F_e) + (I − J*ᵀ J̄*ᵀ) Γ` (eq. 13, using H* J̄* = J*ᵀ Λ),
/// `u = M ẍ_t − K_p Δx − K_d Δẋ` (eq. 15). `drift_acceleration` is μ, the flange acceleration
/// of the current state at τ = 0 (gravity included); `wrench_acceleration` is
/// (Λ⁻¹ + Λ_b⁻¹) F_e, the flange acceleration the external wrench causes.
#[allow(clippy::too_many_arguments)]
pub fn inverse_dynamics_torque(
    gains: &InverseDynamicsGains,
    null_space_damping: f64,
    os: &OperationalSpace,
    pose_error: &Vector6<f64>,
    twist_error: &Vector6<f64>,
    target_acceleration: &Vector6<f64>,
    drift_acceleration: &Vector6<f64>,
    wrench_acceleration: &Vector6<f64>,
    q_dot: &Vector7,
) -> Vector7 {
    let u = gains.m.component_mul(target_acceleration)
        - gains.kp.component_mul(pose_error)
        - gains.kd.component_mul(twist_error);
    os.j_star.transpose() * os.lambda_apply(&(u - drift_acceleration - wrench_acceleration))
        + os.null_space_torque(&(-q_dot * null_space_damping))
}
