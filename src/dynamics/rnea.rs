//! Recursive Newton–Euler algorithm (Featherstone §5.3) for the floating chain.

use nalgebra::{SVector, Vector3, Vector6};

use crate::dynamics::crba::base_transpose_apply;
use crate::dynamics::kinematics::{base_motion, forward_velocities};
use crate::robot::Data;
use crate::spatial::{cross_force, cross_motion, force_from_point, spatial};

/// Spatial acceleration bias of the base, `Ṡ_b ν_b = [v_com × ω; 0]`, minus the gravity field.
pub(crate) fn base_bias<const V: usize>(nu: &SVector<f64, V>, gravity: &Vector3<f64>) -> Vector6<f64> {
    let v = Vector3::new(nu[0], nu[1], nu[2]);
    let w = Vector3::new(nu[3], nu[4], nu[5]);
    spatial(v.cross(&w) - gravity, Vector3::zeros())
}

/// Inverse dynamics: the generalized force `Q = H ν̇ + b(ν, g) − Jᵀ F_e` (V = N + 6) that produces
/// acceleration `nu_dot` at velocity `nu` under uniform gravity `gravity` and flange wrench
/// `flange_wrench` = [f; n about the flange origin] (inertial frame). Requires forward
/// kinematics; fills the body twists. The base part is [force; torque about the base COM].
pub fn rnea<const N: usize, const V: usize>(
    data: &mut Data<N, V>,
    nu: &SVector<f64, V>,
    nu_dot: &SVector<f64, V>,
    gravity: &Vector3<f64>,
    flange_wrench: &Vector6<f64>,
) -> SVector<f64, V> {
    forward_velocities(data, nu);
    let nu_dot_b: Vector6<f64> = nu_dot.fixed_rows::<6>(0).into_owned();
    data.acceleration[0] = base_motion(data, &nu_dot_b) + base_bias(nu, gravity);
    for i in 0..N {
        let s = data.joint_subspace[i];
        data.acceleration[i + 1] =
            data.acceleration[i] + s * nu_dot[6 + i] + cross_motion(&data.velocity[i + 1], &s) * nu[6 + i];
    }
    for k in 0..=N {
        let inertia = &data.inertia[k];
        data.force[k] =
            inertia.apply(&data.acceleration[k]) + cross_force(&data.velocity[k], &inertia.apply(&data.velocity[k]));
    }
    data.force[N] -= force_from_point(flange_wrench, &data.flange_position);
    let mut tau = SVector::<f64, V>::zeros();
    for k in (1..=N).rev() {
        tau[6 + k - 1] = data.joint_subspace[k - 1].dot(&data.force[k]);
        let child = data.force[k];
        data.force[k - 1] += child;
    }
    let fb = base_transpose_apply(&data.base_com, &data.force[0]);
    tau.fixed_rows_mut::<6>(0).copy_from(&fb);
    tau
}

/// Bias forces `b(ν, g) = rnea(ν, 0)`: Coriolis, centrifugal and gravity terms of eq. 1.
pub fn nonlinear_effects<const N: usize, const V: usize>(
    data: &mut Data<N, V>,
    nu: &SVector<f64, V>,
    gravity: &Vector3<f64>,
) -> SVector<f64, V> {
    rnea(data, nu, &SVector::zeros(), gravity, &Vector6::zeros())
}
