//! The arm on a base whose motion is given (the ground facility, `docs/model.md` §8): the
//! second row of eq. 1 with the base acceleration known,
//!
//! H_bmᵀ ν̇_b + H_m q̈ + c_m(ν, g) = τ_J + J_mᵀ F_e,
//!
//! solved for q̈ in O(n) by the articulated-body algorithm with the base as a body of known
//! acceleration (Featherstone §7.3, fixed-base form with a moving root), and the wrench the arm
//! exerts on its base at the arm mount (what a force–torque sensor between the two measures).
//! Same conventions as [`crate::dynamics::aba`]: inertial coordinates, spatial quantities about the
//! inertial origin, ν = [v_com; ω_b; q̇], ν̇_b = [a_com; α_b].

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use crate::dynamics::kinematics::{base_motion, forward_velocities};
use crate::dynamics::rnea::base_bias;
use crate::error::{Error, Result};
use crate::plant::{Plant, PlantInput, PlantState};
use crate::robot::{Data, Model, Vector13, Vector7, NJ};
use crate::spatial::{angular, cross_force, cross_motion, force_from_point, linear, spatial};

/// Forward dynamics of the arm on a base moving with `base_acceleration` ν̇_b = [a_com; α_b]
/// (inertial): returns ν̇ = [ν̇_b; q̈] with q̈ from the second row of eq. 1. `joint_torque` is the
/// link-side τ_J, `flange_wrench` = [f; n about the flange origin]. Requires forward kinematics.
pub fn arm_forward_dynamics(
    data: &mut Data,
    nu: &Vector13,
    base_acceleration: &Vector6<f64>,
    joint_torque: &Vector7,
    gravity: &Vector3<f64>,
    flange_wrench: &Vector6<f64>,
) -> Result<Vector13> {
    forward_velocities(data, nu);
    // Pass 1: velocity-product accelerations c_k and bias forces p_k of the links.
    let mut c = [Vector6::zeros(); NJ + 1];
    let mut ia = [Matrix6::zeros(); NJ + 1];
    let mut pa = [Vector6::zeros(); NJ + 1];
    for k in 1..=NJ {
        let inertia = &data.inertia[k];
        c[k] = cross_motion(&data.velocity[k], &data.joint_subspace[k - 1]) * nu[6 + k - 1];
        ia[k] = inertia.matrix();
        pa[k] = cross_force(&data.velocity[k], &inertia.apply(&data.velocity[k]));
    }
    pa[NJ] -= force_from_point(flange_wrench, &data.flange_position);
    // Pass 2: articulated inertias from the tip to link 1 (the base is not articulated: its
    // acceleration is given).
    let mut u_vec = [Vector6::zeros(); NJ];
    let mut d_inv = [0.0; NJ];
    let mut u_force = [0.0; NJ];
    for k in (1..=NJ).rev() {
        let s = data.joint_subspace[k - 1];
        let u = ia[k] * s;
        let d = s.dot(&u);
        if !(d > 0.0) {
            return Err(Error::Numerical {
                context: "arm dynamics on a prescribed base".into(),
                reason: format!("articulated inertia of joint {k} is {d}, not positive"),
            });
        }
        let uf = joint_torque[k - 1] - s.dot(&pa[k]);
        if k > 1 {
            let ia_child = ia[k] - u * u.transpose() / d;
            let pa_child = pa[k] + ia_child * c[k] + u * (uf / d);
            ia[k - 1] += ia_child;
            pa[k - 1] += pa_child;
        }
        u_vec[k - 1] = u;
        d_inv[k - 1] = 1.0 / d;
        u_force[k - 1] = uf;
    }
    // Pass 3: the base's spatial acceleration at the origin, a_0 = S_b ν̇_b + [v × ω − g; 0]
    // (gravity as a fictitious upward acceleration, as in `aba`), then the joints outwards.
    let mut out = Vector13::zeros();
    out.fixed_rows_mut::<6>(0).copy_from(base_acceleration);
    let mut a = base_motion(data, base_acceleration) + base_bias(nu, gravity);
    for k in 1..=NJ {
        let ap = a + c[k];
        let qdd = (u_force[k - 1] - u_vec[k - 1].dot(&ap)) * d_inv[k - 1];
        out[6 + k - 1] = qdd;
        a = ap + data.joint_subspace[k - 1] * qdd;
    }
    Ok(out)
}

/// Spatial force (about the inertial origin, inertial coordinates) that the base exerts on the
/// arm across joint 1 for the motion ν, ν̇ of the whole system under `gravity` and
/// `flange_wrench`: Σ_{k ≥ 1} (I_k a_k + v_k ×* I_k v_k) − F_e (Newton–Euler of the arm's links,
/// gravity as a fictitious upward acceleration). Requires forward kinematics; fills the twists.
pub fn force_on_arm(
    data: &mut Data,
    nu: &Vector13,
    nu_dot: &Vector13,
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
/// [`mount_wrench`] of [`force_on_arm`] with ν̇ from the plant's own dynamics (either base mode).
pub fn plant_mount_wrench(plant: &mut Plant, state: &PlantState, input: &PlantInput) -> Result<Vector6<f64>> {
    // The derivative's generalized-velocity rows are ν̇; kept, because at a communication point
    // it is also the next step's first stage.
    let nu_dot = PlantState(plant.derivative_kept(state, input)?).nu();
    let gravity = plant.config.gravity;
    let f = force_on_arm(&mut plant.data, &state.nu(), &nu_dot, &gravity, &input.flange_wrench);
    Ok(mount_wrench(&plant.model, &plant.data, &f))
}
