//! Generalized Jacobian-transpose impedance controller (paper §3.1, eq. 8–11; Masutani et al.).

use nalgebra::Vector6;

use super::operational_space::{restoring_wrench, OperationalSpace};
use crate::multibody::Vector7;

/// Stiffness K_p and damping K_D of eq. 11 (diagonal). Defaults: paper §4.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JacobianTransposeGains {
    pub kp: Vector6<f64>,
    pub kd: Vector6<f64>,
}

impl Default for JacobianTransposeGains {
    fn default() -> Self {
        Self {
            kp: Vector6::new(1000.0, 1000.0, 1000.0, 200.0, 200.0, 200.0),
            kd: Vector6::new(25.0, 25.0, 25.0, 4.0, 4.0, 4.0),
        }
    }
}

/// `τ = J*ᵀ F + (I − J*ᵀ J̄*ᵀ) Γ + g*`, with the restoring wrench `F = −K_p Δx − K_D Δẋ`
/// (eq. 11 with the design's signs), null-space damping `Γ = −D_n q̇` and the reduced gravity
/// torque `g*` (zero in orbit).
pub fn jacobian_transpose_torque(
    gains: &JacobianTransposeGains,
    null_space_damping: f64,
    os: &OperationalSpace,
    pose_error: &Vector6<f64>,
    twist_error: &Vector6<f64>,
    q_dot: &Vector7,
    gravity_torque: &Vector7,
) -> Vector7 {
    let wrench = restoring_wrench(&gains.kp, &gains.kd, pose_error, twist_error);
    os.j_star.transpose() * wrench + os.null_space_torque(&(-q_dot * null_space_damping)) + gravity_torque
}
