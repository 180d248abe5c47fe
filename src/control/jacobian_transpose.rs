//! Generalized Jacobian-transpose impedance controller (paper §3.1, eq. 8–11; Masutani et al.).

use nalgebra::Vector6;

use super::context::ControlContext;
use super::operational_space::restoring_wrench;
use crate::robot::VectorJ;

/// Stiffness K_p and damping K_D of eq. 11 (diagonal); the start values are those of the
/// variable table (paper §4, see `docs/model.md` §3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JacobianTransposeGains {
    pub kp: Vector6<f64>,
    pub kd: Vector6<f64>,
}

/// `τ = J*ᵀ F + (I − J*ᵀ J̄*ᵀ) Γ + g*`, with the restoring wrench `F = −K_p Δx − K_D Δẋ`
/// (eq. 11 with the restoring signs of `docs/model.md` §3), null-space damping `Γ = −D_n q̇` and
/// the reduced gravity torque `g*` (zero in orbit).
pub fn jacobian_transpose_torque(gains: &JacobianTransposeGains, k: &ControlContext<'_>) -> VectorJ {
    let wrench = restoring_wrench(&gains.kp, &gains.kd, &k.pose_error, &k.twist_error);
    k.os.j_star.transpose() * wrench + k.null_space_damping_torque() + k.gravity_torque
}
