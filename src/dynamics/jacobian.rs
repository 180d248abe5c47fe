//! Flange Jacobians of eq. 1: `[v_e; ω_e] = J_b ẋ_b + J_m q̇` in the inertial frame.

use nalgebra::SMatrix;

use crate::robot::Data;
use crate::spatial::motion_at_point;

/// The flange Jacobian `[J_b J_m]` (6×V, V = N + 6) w.r.t. ν = [v_com; ω_b; q̇]: linear velocity of the
/// flange origin and angular velocity, inertial coordinates (requires forward kinematics).
pub fn flange_jacobian<const N: usize, const V: usize>(data: &Data<N, V>) -> SMatrix<f64, 6, V> {
    let p = data.flange_position;
    let mut j = SMatrix::<f64, 6, V>::zeros();
    for k in 0..6 {
        let col = data.base_subspace.column(k).into_owned();
        j.fixed_view_mut::<6, 1>(0, k).copy_from(&motion_at_point(&col, &p));
    }
    for i in 0..N {
        j.fixed_view_mut::<6, 1>(0, 6 + i).copy_from(&motion_at_point(&data.joint_subspace[i], &p));
    }
    j
}
