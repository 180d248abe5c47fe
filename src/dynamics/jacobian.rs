//! Flange Jacobians of eq. 1: `[v_e; ω_e] = J_b ẋ_b + J_m q̇` in the inertial frame.

use crate::robot::{Data, Matrix6x13, NJ};
use crate::spatial::motion_at_point;

/// The flange Jacobian `[J_b J_m]` (6×13) w.r.t. ν = [v_com; ω_b; q̇]: linear velocity of the
/// flange origin and angular velocity, inertial coordinates (requires forward kinematics).
pub fn flange_jacobian(data: &Data) -> Matrix6x13 {
    let p = data.flange_position;
    let mut j = Matrix6x13::zeros();
    for k in 0..6 {
        let col = data.base_subspace.column(k).into_owned();
        j.fixed_view_mut::<6, 1>(0, k).copy_from(&motion_at_point(&col, &p));
    }
    for i in 0..NJ {
        j.fixed_view_mut::<6, 1>(0, 6 + i).copy_from(&motion_at_point(&data.joint_subspace[i], &p));
    }
    j
}
