//! The arm on a base whose motion is given (the ground facility, `docs/model.md` §8): its
//! forward dynamics is [`crate::dynamics::aba::aba`] on a
//! [`PrescribedBase`](crate::dynamics::aba::PrescribedBase) root (the second row of eq. 1 with the
//! base acceleration known, H_bmᵀ ν̇_b + H_m q̈ + c_m(ν, g) = τ_J + J_mᵀ F_e); this module gives the
//! wrench the arm exerts on its base at the arm mount (what a force–torque sensor between the two
//! measures). Same conventions as the ABA: inertial coordinates, spatial quantities about the
//! inertial origin, ν = [v_com; ω_b; q̇], ν̇_b = [a_com; α_b].

use nalgebra::{Matrix3, Vector3, Vector6};

use crate::dynamics::kinematics::{base_motion, forward_velocities};
use crate::dynamics::rnea::base_bias;
use crate::error::Result;
use crate::plant::{Kinematics, Plant, PlantInput, PlantState, StateVector};
use crate::robot::{Data, Model, VectorV, NJ};
use crate::spatial::{angular, cross_force, cross_motion, force_from_point, linear, spatial};

/// Spatial force (about the inertial origin, inertial coordinates) that the base exerts on the
/// arm across joint 1 for the motion ν, ν̇ of the whole system under `gravity` and
/// `flange_wrench`: Σ_{k ≥ 1} (I_k a_k + v_k ×* I_k v_k) − F_e (Newton–Euler of the arm's links,
/// gravity as a fictitious upward acceleration). Requires forward kinematics; fills the twists.
pub fn force_on_arm(
    data: &mut Data,
    nu: &VectorV,
    nu_dot: &VectorV,
    gravity: &Vector3<f64>,
    flange_wrench: &Vector6<f64>,
) -> Vector6<f64> {
    forward_velocities(data, nu);
    let nu_dot_b: Vector6<f64> = nu_dot.fixed_rows::<6>(0).into_owned();
    let mut a = base_motion(data, &nu_dot_b) + base_bias(nu, gravity);
    let mut f = -force_from_point(flange_wrench, &data.flange_position);
    for k in 1..=NJ {
        let s = data.joint_subspace[k - 1];
        a += s * nu_dot[6 + k - 1] + cross_motion(&data.velocity[k], &s) * nu[6 + k - 1];
        let inertia = &data.inertia[k];
        f += inertia.apply(&a) + cross_force(&data.velocity[k], &inertia.apply(&data.velocity[k]));
    }
    f
}

/// The arm-mount frame: origin at joint 1 and the orientation of joint 1's frame at q₁ = 0
/// (fixed in the base), as (origin, rotation mount → inertial). Requires forward kinematics.
pub fn mount_frame(model: &Model, data: &Data) -> (Vector3<f64>, Matrix3<f64>) {
    (data.position[1], data.rotation[0] * model.joints[0].origin_rotation())
}

/// The wrench [force; torque about the mount origin] that the arm exerts on its base, in the
/// arm-mount frame (the measurement of a force–torque sensor at the mount), from the force on
/// the arm of [`force_on_arm`].
pub fn mount_wrench(model: &Model, data: &Data, force_on_arm: &Vector6<f64>) -> Vector6<f64> {
    let (origin, rotation) = mount_frame(model, data);
    // Reaction: −f; moment about the mount origin: n_p = n_O − p × f.
    let (f, n) = (-linear(force_on_arm), -angular(force_on_arm));
    let n_p = n - origin.cross(&f);
    spatial(rotation.transpose() * f, rotation.transpose() * n_p)
}

/// The wrench [force; torque about the mount origin] that the arm exerts on its base, in the
/// arm-mount frame (a force–torque sensor at the mount), at `state` of `plant` under `input`:
/// [`mount_wrench`] of [`force_on_arm`] with ν̇ from `derivative`, the plant's own derivative
/// there (either base mode), on the forward kinematics of `state` (`kinematics`); and the
/// system's momentum [P; L about the origin] at `state`, from the twists the wrench is computed
/// with.
pub fn plant_mount_wrench(
    plant: &mut Plant,
    kinematics: &Kinematics,
    state: &PlantState,
    input: &PlantInput,
    derivative: &StateVector,
) -> Result<(Vector6<f64>, Vector6<f64>)> {
    let nu_dot = PlantState(*derivative).nu();
    let gravity = plant.config.gravity;
    let f = force_on_arm(plant.workspace_mut(kinematics)?, &state.nu(), &nu_dot, &gravity, &input.flange_wrench);
    let data = plant.workspace(kinematics)?;
    Ok((mount_wrench(plant.model(), data, &f), crate::dynamics::centroidal::momentum(data)))
}
