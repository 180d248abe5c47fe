//! Articulated-body algorithm (Featherstone §7.3) in inertial coordinates, with the root of the
//! chain given as an argument: a floating base ([`FloatingBase`], both rows of eq. 1) or a base
//! whose acceleration is given ([`PrescribedBase`], the second row of eq. 1, `docs/model.md` §8).
//!
//! One sweep for both roots: the root type is a generic parameter, so each root gets its own
//! monomorphized copy and no branch or struct is added to the floating base's inner loop.

use nalgebra::{Matrix6, Vector3, Vector6};

use crate::dynamics::kinematics::{base_motion, forward_velocities};
use crate::dynamics::rnea::base_bias;
use crate::error::{Error, Result};
use crate::robot::{Data, VectorJ, VectorV, NJ};
use crate::spatial::{angular, cross_force, cross_motion, force_from_point, linear, spatial};

/// The root of the chain in [`aba`]: what moves the base.
pub trait Root {
    /// Whether the base is articulated with the arm (its acceleration follows from the whole
    /// chain), rather than given.
    const FLOATS: bool;
    /// The name of the algorithm in errors.
    const CONTEXT: &'static str;

    /// Writes into `parent` the parent's rigid inertia `rigid` plus link k's articulated inertia
    /// I^a_k, from its `articulated` I^A_k (u = I^A_k s, d = sᵀu): I^A_{k−1} = I_{k−1} + I^a_k.
    /// Returns the bias link k passes on, p^a_k = p^A_k + I^a_k c_k + u (τ_k − sᵀp^A_k)/d, with
    /// `bias` = p^A_k and `uf` = τ_k − sᵀp^A_k.
    #[allow(clippy::too_many_arguments)]
    fn articulate(
        parent: &mut Matrix6<f64>,
        rigid: &Matrix6<f64>,
        articulated: &Matrix6<f64>,
        bias: &Vector6<f64>,
        c: &Vector6<f64>,
        u: &Vector6<f64>,
        d: f64,
        uf: f64,
    ) -> Vector6<f64>;

    /// ν̇_b and the base's spatial acceleration at the origin, from the base's articulated
    /// inertia and bias (floating) or from the given acceleration; `c0` is the base's bias
    /// acceleration [v × ω − g; 0] (gravity as a fictitious upward acceleration).
    fn base_acceleration(
        &self,
        data: &Data,
        c0: &Vector6<f64>,
        articulated: &Matrix6<f64>,
        bias: &Vector6<f64>,
    ) -> Result<(Vector6<f64>, Vector6<f64>)>;
}

/// A free-floating base driven by the wrench F_b = [force; torque about the base COM]
/// (inertial): both rows of eq. 1.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FloatingBase {
    pub wrench: Vector6<f64>,
}

impl FloatingBase {
    /// The root and the joint torques of a generalized force Q = [F_b; τ].
    pub fn split(generalized_force: &VectorV) -> (Self, VectorJ) {
        (
            FloatingBase { wrench: generalized_force.fixed_rows::<6>(0).into_owned() },
            generalized_force.fixed_rows::<NJ>(6).into_owned(),
        )
    }
}

/// A base moving with the given ν̇_b = [a_com; α_b] (inertial): the arm obeys the second row of
/// eq. 1, H_bmᵀ ν̇_b + H_m q̈ + c_m(ν, g) = τ_J + J_mᵀ F_e (`docs/model.md` §8).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PrescribedBase {
    pub acceleration: Vector6<f64>,
}

impl Root for FloatingBase {
    const FLOATS: bool = true;
    const CONTEXT: &'static str = "aba";

    #[inline(always)]
    fn articulate(
        parent: &mut Matrix6<f64>,
        rigid: &Matrix6<f64>,
        articulated: &Matrix6<f64>,
        bias: &Vector6<f64>,
        c: &Vector6<f64>,
        u: &Vector6<f64>,
        d: f64,
        uf: f64,
    ) -> Vector6<f64> {
        let inv_d = 1.0 / d;
        // I^a_k c_k = I^A_k c_k − u (uᵀc_k)/d.
        let passed = bias + articulated * c + u * ((uf - u.dot(c)) * inv_d);
        // I^a_k = I^A_k − w wᵀ, w = u/√d: one pass over all 36 entries, which vectorizes, and
        // w_i w_j = w_j w_i, so every I^A stays exactly symmetric.
        let w = u * inv_d.sqrt();
        let (pm, km, rm) = (parent.as_mut_slice(), articulated.as_slice(), rigid.as_slice());
        for col in 0..6 {
            for row in 0..6 {
                let e = 6 * col + row;
                pm[e] = rm[e] + (km[e] - w[row] * w[col]);
            }
        }
        passed
    }

    #[inline(always)]
    fn base_acceleration(
        &self,
        data: &Data,
        c0: &Vector6<f64>,
        articulated: &Matrix6<f64>,
        bias: &Vector6<f64>,
    ) -> Result<(Vector6<f64>, Vector6<f64>)> {
        // The base rows S_bᵀ(I^A_0 A_0 + p^A_0) = F_b with S_b invertible give
        // I^A_0 A_0 = S_b⁻ᵀ F_b − p^A_0, where S_b⁻ᵀ F_b is the base wrench moved to the
        // origin; then ν̇_b = S_b⁻¹ (A_0 − c_0).
        let chol = articulated.cholesky().ok_or_else(|| Error::Numerical {
            context: Self::CONTEXT.into(),
            reason: "articulated inertia of the base is not positive definite".into(),
        })?;
        let a0 = chol.solve(&(force_from_point(&self.wrench, &data.base_com) - bias));
        let d0 = a0 - c0;
        let (dv, dw) = (linear(&d0), angular(&d0));
        Ok((spatial(dv - data.base_com.cross(&dw), dw), a0))
    }
}

impl Root for PrescribedBase {
    const FLOATS: bool = false;
    const CONTEXT: &'static str = "arm dynamics on a prescribed base";

    /// The update the facility's solver was released with (u uᵀ/d, and uf/d): the same
    /// quantity as the floating base's to round-off, kept so that the facility's outputs keep
    /// their bits.
    #[inline(always)]
    fn articulate(
        parent: &mut Matrix6<f64>,
        rigid: &Matrix6<f64>,
        articulated: &Matrix6<f64>,
        bias: &Vector6<f64>,
        c: &Vector6<f64>,
        u: &Vector6<f64>,
        d: f64,
        uf: f64,
    ) -> Vector6<f64> {
        let child = articulated - u * u.transpose() / d;
        *parent = rigid + child;
        bias + child * c + u * (uf / d)
    }

    #[inline(always)]
    fn base_acceleration(
        &self,
        data: &Data,
        c0: &Vector6<f64>,
        _articulated: &Matrix6<f64>,
        _bias: &Vector6<f64>,
    ) -> Result<(Vector6<f64>, Vector6<f64>)> {
        // a_0 = S_b ν̇_b + [v × ω − g; 0].
        Ok((self.acceleration, base_motion(data, &self.acceleration) + c0))
    }
}

/// Forward dynamics ν̇ = [ν̇_b; q̈] (13) of the chain on `root` under the link-side joint torques
/// τ, `gravity` and `flange_wrench` = [f; n about the flange origin]: free floating, ν̇ of
/// `H ν̇ + b(ν, g) = [F_b; τ] + Jᵀ F_e`; on a prescribed base, the given ν̇_b and q̈ of eq. 1's
/// second row. O(n); requires forward kinematics.
pub fn aba<R: Root>(
    data: &mut Data,
    nu: &VectorV,
    root: &R,
    joint_torque: &VectorJ,
    gravity: &Vector3<f64>,
    flange_wrench: &Vector6<f64>,
) -> Result<VectorV> {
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
    let mut pa: [Vector6<f64>; NJ + 1] = core::array::from_fn(|k| {
        if k == 0 && !R::FLOATS {
            // A given base's bias is not needed.
            Vector6::zeros()
        } else {
            cross_force(&data.velocity[k], &data.inertia[k].apply(&data.velocity[k]))
        }
    });
    pa[NJ] -= force_from_point(flange_wrench, &data.flange_position);
    // Pass 2: articulated inertias from the tip (to the base if it floats, to link 1 if its
    // acceleration is given), added to the parent directly: I^A_k is not needed afterwards.
    let mut u_vec = [Vector6::zeros(); NJ];
    let mut d_inv = [0.0; NJ];
    let mut u_force = [0.0; NJ];
    for k in (1..=NJ).rev() {
        let s = data.joint_subspace[k - 1];
        let (parent, child) = ia.split_at_mut(k);
        let u = child[0] * s;
        let d = s.dot(&u);
        if !(d > 0.0) {
            return Err(Error::Numerical {
                context: R::CONTEXT.into(),
                reason: format!("articulated inertia of joint {k} is {d}, not positive").into(),
            });
        }
        let uf = joint_torque[k - 1] - s.dot(&pa[k]);
        if R::FLOATS || k > 1 {
            let rigid = data.inertia[k - 1].matrix();
            let passed = R::articulate(&mut parent[k - 1], &rigid, &child[0], &pa[k], &c[k], &u, d, uf);
            pa[k - 1] += passed;
        }
        u_vec[k - 1] = u;
        d_inv[k - 1] = 1.0 / d;
        u_force[k - 1] = uf;
    }
    // Pass 3: the base, then the joints outwards.
    let (nu_dot_b, a0) = root.base_acceleration(data, &c[0], &data.articulated[0], &pa[0])?;
    let mut out = VectorV::zeros();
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

/// μ of eq. 12: the flange acceleration of the current state with zero joint torque and zero
/// external wrench (gravity included), from the floating-base ABA. `data` holds the forward
/// kinematics of the state; `nu` is its generalized velocity.
pub fn drift_acceleration(data: &mut Data, nu: &VectorV, gravity: &Vector3<f64>) -> Result<Vector6<f64>> {
    let free = aba(data, nu, &FloatingBase::default(), &VectorJ::zeros(), gravity, &Vector6::zeros())?;
    Ok(crate::dynamics::kinematics::flange_acceleration(data, nu, &free))
}
