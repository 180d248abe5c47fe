//! Operational-space quantities of the free-floating arm shared by the controllers:
//! Λ (eq. 10, regularized near singularities), the dynamically consistent null-space
//! projection of eq. 8–9, and σ_min(J*).

use nalgebra::{Cholesky, Const, Matrix6, SMatrix, Vector6, U6};

use crate::dynamics::reduced::ReducedDynamics;
use crate::error::{Error, Result};
use crate::robot::{Matrix6xJ, MatrixJ, VectorJ, NJ};

/// Singularity measure below which Λ⁻¹ is regularized: the square root of the smallest
/// Cholesky pivot of J*J*ᵀ (≈ σ_min(J*), a continuous function of the state that costs one 6×6
/// Cholesky). The default manoeuvre stays near 0.16; a stretched arm gives 0.
pub const SINGULARITY_THRESHOLD: f64 = 0.02;
/// Tikhonov term added to Λ⁻¹ at an exact singularity, relative to tr(Λ⁻¹): it caps the
/// operational-space inertia in a singular direction at ~1/(1e-3·tr Λ⁻¹) (≈ 30 kg for the
/// default arm, the order of its translational inertia), so torques stay bounded.
pub const MAX_REGULARIZATION: f64 = 1e-3;

/// Smooth singularity measure of J* (see [`SINGULARITY_THRESHOLD`]).
pub fn singularity_measure(j_star: &Matrix6xJ) -> f64 {
    let jjt = gram(&j_star.transpose());
    match jjt.cholesky() {
        Some(c) => c.l_dirty().diagonal().min().max(0.0),
        None => 0.0,
    }
}

/// `AᵀA` (6×6) of a 7×6 matrix: the lower triangle by dot products of columns, mirrored, so the
/// result is exactly symmetric and costs 21 dot products instead of 36.
fn gram(a: &SMatrix<f64, NJ, 6>) -> Matrix6<f64> {
    let mut g = Matrix6::zeros();
    for j in 0..6 {
        for i in j..6 {
            let v = a.column(i).dot(&a.column(j));
            g[(i, j)] = v;
            g[(j, i)] = v;
        }
    }
    g
}

/// Λ, Λ⁻¹, J*, H*⁻¹ J*ᵀ for one state.
#[derive(Clone, Copy, Debug)]
pub struct OperationalSpace {
    pub j_star: Matrix6xJ,
    /// `H*⁻¹ J*ᵀ` (7×6).
    pub h_inv_jt: SMatrix<f64, NJ, 6>,
    /// `Λ⁻¹ = J* H*⁻¹ J*ᵀ`.
    pub lambda_inv: Matrix6<f64>,
    /// Cholesky factor of `Λ⁻¹` (+ the regularization): `Λ x` is a solve, never an inverse.
    lambda_inv_factor: Cholesky<f64, U6>,
    /// The Tikhonov term used (0 away from singularities).
    pub regularization: f64,
}

impl OperationalSpace {
    pub fn new(reduced: &ReducedDynamics) -> Result<Self> {
        Self::from_factor(reduced, reduced.h_star_factor()?)
    }

    /// [`OperationalSpace::new`] with the Cholesky factor of H* given
    /// ([`ReducedDynamics::h_star_factor`]), so
    /// that a caller that needs the factor too (the plant's joint-mode term) factors H* once.
    /// Inlined into [`OperationalSpace::new`], which then keeps the factor in a local.
    #[inline(always)]
    pub fn from_factor(reduced: &ReducedDynamics, chol_h: Cholesky<f64, Const<NJ>>) -> Result<Self> {
        // With H* = L Lᵀ and Y = L⁻¹ J*ᵀ: Λ⁻¹ = YᵀY (exactly symmetric) and H*⁻¹ J*ᵀ = L⁻ᵀ Y.
        let l = chol_h.l_dirty();
        let mut y = reduced.j_star.transpose();
        l.solve_lower_triangular_unchecked_mut(&mut y);
        let lambda_inv = gram(&y);
        l.tr_solve_lower_triangular_unchecked_mut(&mut y);
        let h_inv_jt = y;
        // Smooth ramp: none above the threshold, MAX_REGULARIZATION·tr(Λ⁻¹) at a singularity.
        let measure = singularity_measure(&reduced.j_star);
        let regularization = if measure >= SINGULARITY_THRESHOLD {
            0.0
        } else {
            let x = 1.0 - (measure / SINGULARITY_THRESHOLD).powi(2);
            MAX_REGULARIZATION * lambda_inv.trace() * x * x
        };
        let lambda_inv_factor = (lambda_inv + Matrix6::identity() * regularization).cholesky().ok_or_else(|| {
            Error::Numerical {
                context: "operational space".into(), reason: "Λ⁻¹ is not positive semi-definite".into()
            }
        })?;
        Ok(Self { j_star: reduced.j_star, h_inv_jt, lambda_inv, lambda_inv_factor, regularization })
    }

    /// `Λ x` (regularized near singularities).
    #[inline]
    pub fn lambda_apply(&self, x: &Vector6<f64>) -> Vector6<f64> {
        self.lambda_inv_factor.solve(x)
    }

    /// `Λ` itself (6×6), for tests and analysis.
    pub fn lambda(&self) -> Matrix6<f64> {
        self.lambda_inv_factor.inverse()
    }

    /// `(I − J*ᵀ J̄*ᵀ) Γ` with `J̄* = H*⁻¹ J*ᵀ Λ` (eq. 8–9): torque that produces no flange
    /// acceleration.
    pub fn null_space_torque(&self, gamma: &VectorJ) -> VectorJ {
        gamma - self.j_star.transpose() * self.lambda_apply(&(self.h_inv_jt.transpose() * gamma))
    }

    /// The null-space projector `I − J*ᵀ J̄*ᵀ` (7×7), for tests and analysis.
    pub fn null_space_projector(&self) -> MatrixJ {
        MatrixJ::identity() - self.j_star.transpose() * self.lambda() * self.h_inv_jt.transpose()
    }

    /// Whether Λ was regularized.
    pub fn is_regularized(&self) -> bool {
        self.regularization > 0.0
    }
}

/// Smallest singular value of J* (6×7): the distance to a dynamic singularity.
pub fn sigma_min(j_star: &Matrix6xJ) -> f64 {
    let jjt: Matrix6<f64> = j_star * j_star.transpose();
    jjt.symmetric_eigenvalues().min().max(0.0).sqrt()
}

/// Force applied by a PD wrench law `−K_p Δx − K_d Δẋ` (diagonal gains).
pub fn restoring_wrench(kp: &Vector6<f64>, kd: &Vector6<f64>, dx: &Vector6<f64>, dxd: &Vector6<f64>) -> Vector6<f64> {
    -(kp.component_mul(dx) + kd.component_mul(dxd))
}
