//! Reduced (fixed-momentum) quantities of eq. 2–4, after Umetani–Yoshida: the base is
//! eliminated from eq. 1 using the conservation of momentum.

use nalgebra::{Cholesky, Matrix6, SMatrix, Vector6, U6};

use crate::centroidal::momentum;
use crate::error::{Error, Result};
use crate::multibody::{Data, Matrix13, Matrix6x13, Matrix6x7, Matrix7, Vector13, Vector7};

/// Generalized inertia, bias and Jacobian of the free-floating arm.
#[derive(Clone, Copy, Debug)]
pub struct ReducedDynamics {
    /// `H* = H_m − H_bmᵀ H_b⁻¹ H_bm` (7×7, eq. 2).
    pub h_star: Matrix7,
    /// `C* = c_m − H_bmᵀ H_b⁻¹ c_b` (7, eq. 2; the paper prints 6).
    pub c_star: Vector7,
    /// Generalized Jacobian `J* = J_m − J_b H_b⁻¹ H_bm` (6×7, eq. 3).
    pub j_star: Matrix6x7,
    /// Drift `J_b H_b⁻¹ [P; L]` of eq. 4 (6), with [P; L] the momentum conjugate to the base
    /// coordinates: linear momentum and angular momentum about the base COM.
    pub drift: Vector6<f64>,
    /// `H_b⁻¹ H_bm` (6×7): base velocity produced per joint rate at zero momentum (negated).
    pub base_coupling: SMatrix<f64, 6, 7>,
    /// `H_bm` (6×7) and the Cholesky factor of `H_b`, kept for the quantities below.
    h_bm: SMatrix<f64, 6, 7>,
    h_b_factor: Cholesky<f64, U6>,
    /// Base columns of the flange Jacobian, `J_b` (6×6).
    j_b: Matrix6<f64>,
}

impl ReducedDynamics {
    /// Reduced generalized force of a generalized force `g` (13) acting on the whole system:
    /// `g_m − H_bmᵀ H_b⁻¹ g_b`. With `g = rnea(q, 0, 0; gravity)` this is the reduced gravity
    /// torque g* that the controllers compensate on ground (paper §5); for a free-floating robot
    /// in a uniform field it vanishes (the whole system falls together), which this computes
    /// rather than assumes.
    pub fn reduced_force(&self, g: &Vector13) -> Vector7 {
        let gb: Vector6<f64> = g.fixed_rows::<6>(0).into_owned();
        let gm: Vector7 = g.fixed_rows::<7>(6).into_owned();
        gm - self.h_bm.transpose() * self.h_b_factor.solve(&gb)
    }

    /// `Λ_b⁻¹ = J_b H_b⁻¹ J_bᵀ` (eq. 12): with Λ⁻¹ it maps a flange wrench to the flange
    /// acceleration it causes, `(Λ⁻¹ + Λ_b⁻¹) F_e = J H⁻¹ Jᵀ F_e`.
    pub fn base_inverse_inertia(&self) -> Matrix6<f64> {
        self.j_b * self.h_b_factor.solve(&self.j_b.transpose())
    }
}

/// Momentum conjugate to the base coordinates, `S_bᵀ [P; L_O] = [P; L about the base COM]`
/// (requires forward velocities).
pub fn base_momentum(data: &Data) -> Vector6<f64> {
    data.base_subspace.transpose() * momentum(data)
}

/// Eliminates the base from eq. 1 given the mass matrix `h`, the bias `bias` (velocity and
/// gravity terms), the flange Jacobian `jacobian` and the base momentum `base_momentum`.
pub fn reduced_dynamics(
    h: &Matrix13,
    bias: &Vector13,
    jacobian: &Matrix6x13,
    base_momentum: &Vector6<f64>,
) -> Result<ReducedDynamics> {
    let hb = h.fixed_view::<6, 6>(0, 0).into_owned();
    let hbm = h.fixed_view::<6, 7>(0, 6).into_owned();
    let hm = h.fixed_view::<7, 7>(6, 6).into_owned();
    let chol = hb.cholesky().ok_or_else(|| Error::Numerical {
        context: "reduced dynamics".into(),
        reason: "base inertia H_b is not positive definite".into(),
    })?;
    let coupling = chol.solve(&hbm);
    let cb: Vector6<f64> = bias.fixed_rows::<6>(0).into_owned();
    let cm: Vector7 = bias.fixed_rows::<7>(6).into_owned();
    let jb = jacobian.fixed_view::<6, 6>(0, 0).into_owned();
    let jm = jacobian.fixed_view::<6, 7>(0, 6).into_owned();
    let mut h_star = hm - hbm.transpose() * coupling;
    // Symmetrize away round-off so that Cholesky and eigen-solvers see an exactly symmetric matrix.
    h_star = (h_star + h_star.transpose()) * 0.5;
    Ok(ReducedDynamics {
        h_star,
        c_star: cm - hbm.transpose() * chol.solve(&cb),
        j_star: jm - jb * coupling,
        drift: jb * chol.solve(base_momentum),
        base_coupling: coupling,
        h_bm: hbm,
        h_b_factor: chol,
        j_b: jb,
    })
}
