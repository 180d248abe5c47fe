//! Articulated-body algorithm (Featherstone §7.3) with a floating base, in inertial coordinates.

use nalgebra::{Vector3, Vector6};

use crate::dynamics::kinematics::forward_velocities;
use crate::dynamics::rnea::base_bias;
use crate::error::{Error, Result};
use crate::robot::{Data, Vector13, NJ};
use crate::spatial::{angular, cross_force, cross_motion, force_from_point, linear, spatial};

/// Forward dynamics: ν̇ (13) from `H ν̇ + b(ν, g) = Q + Jᵀ F_e`, where `generalized_force`
/// Q = [F_b; τ] (base wrench [force; torque about the base COM], joint torques) and
/// `flange_wrench` = [f; n about the flange origin]. O(n); requires forward kinematics.
pub fn aba(
    data: &mut Data,
    nu: &Vector13,
    generalized_force: &Vector13,
    gravity: &Vector3<f64>,
    flange_wrench: &Vector6<f64>,
) -> Result<Vector13> {
    forward_velocities(data, nu);
    // Pass 1: velocity-product accelerations c_k and bias forces p_k (arrays built in place: no
    // zero-filled scratch), and the rigid inertias that start the articulated ones, written into
    // the workspace (a local array of eight 6×6 matrices is built and moved at every call).
    let c: [Vector6<f64>; NJ + 1] = core::array::from_fn(|k| {
        if k == 0 {
            base_bias(nu, gravity)
        } else {
            cross_motion(&data.velocity[k], &data.joint_subspace[k - 1]) * nu[6 + k - 1]
        }
    });
    // The tip's articulated inertia is its rigid one; every other starts in the pass below, when
    // its child adds to it.
    data.articulated[NJ] = data.inertia[NJ].matrix();
    let ia = &mut data.articulated;
    let mut pa: [Vector6<f64>; NJ + 1] =
        core::array::from_fn(|k| cross_force(&data.velocity[k], &data.inertia[k].apply(&data.velocity[k])));
    pa[NJ] -= force_from_point(flange_wrench, &data.flange_position);
    // Pass 2: articulated inertias from the tip. I^a_k = I^A_k − u uᵀ/d (added to the parent
    // directly: I^A_k is not needed afterwards), p^a_k = p^A_k + I^a_k c_k + u (τ_k − sᵀp^A_k)/d, with
    // I^a_k c_k = I^A_k c_k − u (uᵀc_k)/d.
    let mut u_vec = [Vector6::zeros(); NJ];
    let mut d_inv = [0.0; NJ];
    let mut u_force = [0.0; NJ];
    for k in (1..=NJ).rev() {
        let s = data.joint_subspace[k - 1];
        let (parent, child) = ia.split_at_mut(k);
        let (ia_parent, ia_k) = (&mut parent[k - 1], &child[0]);
        let inertia_parent = &data.inertia[k - 1];
        let u = ia_k * s;
        let d = s.dot(&u);
        if !(d > 0.0) {
            return Err(Error::Numerical {
                context: "aba".into(),
                reason: format!("articulated inertia of joint {k} is {d}, not positive"),
            });
        }
        let inv_d = 1.0 / d;
        let uf = generalized_force[6 + k - 1] - s.dot(&pa[k]);
        let pa_child = pa[k] + ia_k * c[k] + u * ((uf - u.dot(&c[k])) * inv_d);
        // I^A_{k−1} = I_{k−1} + I^a_k with I^a_k = I^A_k − w wᵀ, w = u/√d (I^A_k is not needed
        // again): one pass over all 36 entries, which vectorizes, and w_i w_j = w_j w_i, so
        // every I^A stays exactly symmetric.
        let w = u * inv_d.sqrt();
        let rigid = inertia_parent.matrix();
        let (pm, km, rm) = (ia_parent.as_mut_slice(), ia_k.as_slice(), rigid.as_slice());
        for col in 0..6 {
            for row in 0..6 {
                let e = 6 * col + row;
                pm[e] = rm[e] + (km[e] - w[row] * w[col]);
            }
        }
        pa[k - 1] += pa_child;
        u_vec[k - 1] = u;
        d_inv[k - 1] = inv_d;
        u_force[k - 1] = uf;
    }
    // Pass 3: the base, then the joints outwards. The base rows S_bᵀ(I^A_0 A_0 + p^A_0) = F_b
    // with S_b invertible give I^A_0 A_0 = S_b⁻ᵀ F_b − p^A_0, where S_b⁻ᵀ F_b is the base wrench
    // moved to the origin; then ν̇_b = S_b⁻¹ (A_0 − c_0).
    let fb: Vector6<f64> = generalized_force.fixed_rows::<6>(0).into_owned();
    let chol = ia[0].cholesky().ok_or_else(|| Error::Numerical {
        context: "aba".into(),
        reason: "articulated inertia of the base is not positive definite".into(),
    })?;
    let a0 = chol.solve(&(force_from_point(&fb, &data.base_com) - pa[0]));
    let d0 = a0 - c[0];
    let (dv, dw) = (linear(&d0), angular(&d0));
    let nu_dot_b = spatial(dv - data.base_com.cross(&dw), dw);
    let mut out = Vector13::zeros();
    out.fixed_rows_mut::<6>(0).copy_from(&nu_dot_b);
    let mut a = a0;
    for k in 1..=NJ {
        let ap = a + c[k];
        let qdd = (u_force[k - 1] - u_vec[k - 1].dot(&ap)) * d_inv[k - 1];
        out[6 + k - 1] = qdd;
        a = ap + data.joint_subspace[k - 1] * qdd;
    }
    Ok(out)
}
