//! The grasp as an impulsive constraint, and the load on a grasped payload (`docs/model.md` §11).
//!
//! At the grasp the target's grasp frame becomes fixed to the flange. Over the impact the
//! impulse Λ between flange and target is all that acts (the joint springs, the motors and any
//! actuation are finite forces: no impulse), so the servicer's generalized momentum gains
//! J_Nᵀ Λ and the target's spatial momentum loses Λ. With the target moving with the last link
//! afterwards (twist J_N ν⁺) and H_c = H_s + J_Nᵀ I_t J_N the combined model's mass matrix:
//!
//! H_c ν⁺ = H_s ν⁻ + J_Nᵀ h_t,   h_t = I_t V_t⁻,
//!
//! with J_N the last link's spatial Jacobian, I_t the payload's spatial inertia and V_t⁻ its
//! twist before, all at the inertial origin.

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use super::crba::{base_transpose_apply, crba};
use super::kinematics::forward_kinematics;
use crate::error::{Error, Result};
use crate::robot::{Data, Model, Payload, VectorJ, VectorV, NJ};
use crate::spatial::{angular, cross_force, force_from_point, linear, spatial, SpatialInertia};

/// The payload's spatial inertia at the inertial origin, fixed to the flange of the configuration
/// whose forward kinematics `data` holds.
pub fn payload_inertia(data: &Data, payload: &Payload) -> SpatialInertia {
    let r = data.flange_rotation;
    let com = data.flange_position + r * payload.com;
    SpatialInertia::from_com(payload.mass, &com, &(r * payload.inertia * r.transpose()))
}

/// `J_Nᵀ f`: the generalized force of a force `f` (at the origin) acting on the last link.
pub fn last_link_transpose_apply(data: &Data, f: &Vector6<f64>) -> VectorV {
    let mut g = VectorV::zeros();
    g.fixed_rows_mut::<6>(0).copy_from(&base_transpose_apply(&data.base_com, f));
    for i in 0..NJ {
        g[6 + i] = data.joint_subspace[i].dot(f);
    }
    g
}

/// `J_N ν`: the last link's twist at the origin (what `forward_velocities` carries outwards).
pub fn last_link_twist(data: &Data, nu: &VectorV) -> Vector6<f64> {
    let mut twist = super::kinematics::base_motion(data, &nu.fixed_rows::<6>(0).into_owned());
    for i in 0..NJ {
        twist += data.joint_subspace[i] * nu[6 + i];
    }
    twist
}

/// What the grasp does: the generalized velocity after it and the impulse the flange gave the
/// target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspImpact {
    /// ν⁺ = [v_com; ω_b; q̇] after the grasp.
    pub nu: VectorV,
    /// Λ = I_t V_t⁺ − h_t: [linear (N·s); angular about the origin (N·m·s)], inertial.
    pub impulse: Vector6<f64>,
}

/// The impact of grasping `payload` moving with the grasp-frame twist `grasp_twist` =
/// [velocity of the grasp point; angular velocity] (inertial) by the arm of `free` at base pose
/// (`base_position`, `base_orientation`), joints `q` and generalized velocity `nu`;
/// `combined` is `free.with_payload(payload)`. The grasp frame is taken to coincide with the
/// flange at this instant. Uses `data` as workspace (it ends with the combined model's
/// kinematics).
#[allow(clippy::too_many_arguments)]
pub fn grasp_impact(
    free: &Model,
    combined: &Model,
    data: &mut Data,
    base_position: &Vector3<f64>,
    base_orientation: &UnitQuaternion<f64>,
    q: &VectorJ,
    nu: &VectorV,
    payload: &Payload,
    grasp_twist: &Vector6<f64>,
) -> Result<GraspImpact> {
    forward_kinematics(free, data, base_position, base_orientation, q);
    let h_s = crba(data);
    let inertia = payload_inertia(data, payload);
    // The target's twist at the origin: v_O = v_g − ω × p_g.
    let (v_g, w) = (linear(grasp_twist), angular(grasp_twist));
    let target_twist = spatial(v_g - w.cross(&data.flange_position), w);
    let h_t = inertia.apply(&target_twist);
    let rhs = h_s * nu + last_link_transpose_apply(data, &h_t);
    forward_kinematics(combined, data, base_position, base_orientation, q);
    let h_c = crba(data);
    let nu_plus = h_c
        .cholesky()
        .ok_or_else(|| Error::Numerical {
            context: "grasp".into(),
            reason: "the combined mass matrix is not positive definite".into(),
        })?
        .solve(&rhs);
    let impulse = inertia.apply(&last_link_twist(data, &nu_plus)) - h_t;
    Ok(GraspImpact { nu: nu_plus, impulse })
}

/// The wrench the flange exerts on the payload (what holds it on its motion: its rate of
/// momentum less gravity), [force; torque about the flange origin] in the flange frame, as a
/// wrist force–torque sensor between them reads it. `last_link_acceleration` is the spatial
/// acceleration of the last link (at the origin), `twist` its twist; `data` holds the
/// kinematics; `gravity` the uniform field (inertial).
pub fn payload_wrench(
    data: &Data,
    payload: &Payload,
    twist: &Vector6<f64>,
    last_link_acceleration: &Vector6<f64>,
    gravity: &Vector3<f64>,
) -> Vector6<f64> {
    let inertia = payload_inertia(data, payload);
    let a = last_link_acceleration - spatial(*gravity, Vector3::zeros());
    // Newton–Euler at the origin: f = I a + V ×* I V.
    let f = inertia.apply(&a) + cross_force(twist, &inertia.apply(twist));
    let p = data.flange_position;
    let about_flange = force_from_point(&f, &(-p));
    let r_t = data.flange_rotation.transpose();
    spatial(r_t * linear(&about_flange), r_t * angular(&about_flange))
}

/// [`payload_wrench`] with the last link's twist and acceleration at generalized velocity `nu`
/// and acceleration `nu_dot` (requires the forward kinematics; fills the twists).
pub fn held_payload_wrench(
    data: &mut Data,
    nu: &VectorV,
    nu_dot: &VectorV,
    payload: &Payload,
    gravity: &Vector3<f64>,
) -> Vector6<f64> {
    let a = crate::dynamics::kinematics::last_link_acceleration(data, nu, nu_dot);
    let twist = data.velocity[crate::robot::NJ];
    payload_wrench(data, payload, &twist, &a, gravity)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::centroidal::{kinetic_energy, momentum};
    use crate::dynamics::kinematics::forward_velocities;
    use crate::robot::payload::test_payload as payload;
    use nalgebra::Matrix3;

    fn case() -> (Model, Model, Vector3<f64>, UnitQuaternion<f64>, VectorJ, VectorV, Vector6<f64>) {
        let free = Model::built_arm();
        let combined = free.with_payload(&payload());
        let q = VectorJ::from_fn(|i, _| 0.3 * (i as f64 + 1.0).sin());
        let nu = VectorV::from_fn(|i, _| 0.05 * (i as f64 * 0.7 + 0.2).cos());
        let grasp = Vector6::new(0.03, -0.02, 0.01, 0.1, -0.15, 0.2);
        (free, combined, Vector3::new(0.1, -0.2, 0.3), UnitQuaternion::from_euler_angles(0.2, -0.1, 0.4), q, nu, grasp)
    }

    /// Momentum of servicer + target is conserved through the grasp, and the impulse is what the
    /// target lost; the energy does not grow (a perfectly inelastic impact).
    #[test]
    fn the_grasp_conserves_momentum_and_does_not_create_energy() {
        let (free, combined, c, r, q, nu, grasp) = case();
        let mut data = Data::default();
        forward_kinematics(&free, &mut data, &c, &r, &q);
        forward_velocities(&mut data, &nu);
        let inertia = payload_inertia(&data, &payload());
        let target_twist = spatial(linear(&grasp) - angular(&grasp).cross(&data.flange_position), angular(&grasp));
        let before = momentum(&data) + inertia.apply(&target_twist);
        let energy_before = kinetic_energy(&data) + 0.5 * target_twist.dot(&inertia.apply(&target_twist));
        let impact = grasp_impact(&free, &combined, &mut data, &c, &r, &q, &nu, &payload(), &grasp).unwrap();
        forward_velocities(&mut data, &impact.nu);
        let after = momentum(&data);
        // Round-off of sums of terms of size ~|h| (≈ 10 kg·m/s here): 1e-13 relative.
        assert!((after - before).norm() < 1e-13 * before.norm(), "{:e}", (after - before).norm());
        let energy_after = kinetic_energy(&data);
        assert!(energy_after < energy_before, "{energy_after} vs {energy_before}");
        // H_c = H_s + J_Nᵀ I_t J_N (the combined CRBA), column by column.
        let h_c = crba(&mut data);
        forward_kinematics(&free, &mut data, &c, &r, &q);
        let h_s = crba(&mut data);
        for k in 0..crate::robot::NV {
            let e = VectorV::from_fn(|i, _| if i == k { 1.0 } else { 0.0 });
            let col = h_s * e + last_link_transpose_apply(&data, &inertia.apply(&last_link_twist(&data, &e)));
            assert!((col - h_c.column(k)).amax() < 1e-12, "column {k}");
        }
    }

    /// A payload held still in gravity: the flange carries its weight, m g at its centre of mass.
    #[test]
    fn a_payload_at_rest_in_gravity_weighs_m_g() {
        let (free, _, c, r, q, _, _) = case();
        let mut data = Data::default();
        forward_kinematics(&free, &mut data, &c, &r, &q);
        let g = Vector3::new(0.0, 0.0, -9.81);
        let w = payload_wrench(&data, &payload(), &Vector6::zeros(), &Vector6::zeros(), &g);
        let rt: Matrix3<f64> = data.flange_rotation.transpose();
        let force = -rt * g * payload().mass;
        assert!((linear(&w) - force).norm() < 1e-12);
        assert!((angular(&w) - payload().com.cross(&force)).norm() < 1e-12);
    }
}
