//! Reduced (fixed-momentum) quantities of eq. 2–4, after Umetani–Yoshida: the base is
//! eliminated from eq. 1 using the conservation of momentum.

use nalgebra::{Cholesky, Const, Matrix3, Matrix6, SMatrix, Vector6, U3, U6};

use crate::dynamics::centroidal::momentum;
use crate::dynamics::crba::base_transpose_apply;
use crate::dynamics::JointInertiaSolve;
use crate::error::{Error, Result};
use crate::robot::{block, Data, Matrix6xJ, Matrix6xV, MatrixJ, MatrixV, VectorJ, VectorV, NJ};

/// Generalized inertia and Jacobian of the free-floating arm; the bias C* and the drift of eq. 4
/// on request ([`ReducedDynamics::reduced_force`], [`ReducedDynamics::drift`]): the controllers
/// need neither (they measure the flange twist from the kinematics), so neither is computed per
/// control period.
#[derive(Clone, Copy, Debug)]
pub struct ReducedDynamics {
    /// `H* = H_m − H_bmᵀ H_b⁻¹ H_bm` (7×7, eq. 2).
    pub h_star: MatrixJ,
    /// Generalized Jacobian `J* = J_m − J_b H_b⁻¹ H_bm` (6×7, eq. 3).
    pub j_star: Matrix6xJ,
    /// `H_b⁻¹ H_bm` (6×7): base velocity produced per joint rate at zero momentum (negated).
    pub base_coupling: SMatrix<f64, 6, NJ>,
    /// `H_bm` (6×7) and the factorization of `H_b`, kept for the quantities below.
    h_bm: SMatrix<f64, 6, NJ>,
    h_b_factor: BaseFactor,
    /// Base columns of the flange Jacobian, `J_b` (6×6).
    j_b: Matrix6<f64>,
}

/// Factorization of the base inertia H_b (6×6). In the coordinates [v_com; ω] of the base its
/// linear block is exactly M·1 (M the total mass: the CRBA computes it so), H_b = [[M·1, B],
/// [Bᵀ, J]], so H_b x = y is solved through the 3×3 Schur complement S = J − BᵀB/M:
/// x₂ = S⁻¹(y₂ − Bᵀy₁/M), x₁ = (y₁ − Bx₂)/M. Any other H_b (a matrix from elsewhere) gets a 6×6
/// Cholesky factor.
#[derive(Clone, Copy, Debug)]
enum BaseFactor {
    Structured { mass: f64, b: Matrix3<f64>, schur: Cholesky<f64, U3> },
    General(Cholesky<f64, U6>),
}

impl BaseFactor {
    fn new(hb: &Matrix6<f64>) -> Option<Self> {
        let m = hb[(0, 0)];
        let linear = hb.fixed_view::<3, 3>(0, 0);
        if m > 0.0 && linear == Matrix3::identity() * m {
            let b = hb.fixed_view::<3, 3>(0, 3).into_owned();
            let j = hb.fixed_view::<3, 3>(3, 3).into_owned();
            if hb.fixed_view::<3, 3>(3, 0) == b.transpose() {
                let schur = (j - b.transpose() * b / m).cholesky()?;
                return Some(BaseFactor::Structured { mass: m, b, schur });
            }
        }
        hb.cholesky().map(BaseFactor::General)
    }

    /// `H_b⁻¹ y` for a 6×N right-hand side.
    fn solve<const N: usize>(&self, y: &SMatrix<f64, 6, N>) -> SMatrix<f64, 6, N> {
        match self {
            BaseFactor::Structured { mass, b, schur } => {
                let y1 = y.fixed_rows::<3>(0);
                let y2 = y.fixed_rows::<3>(3);
                let x2: SMatrix<f64, 3, N> = schur.solve(&(y2 - b.transpose() * y1 / *mass));
                let x1: SMatrix<f64, 3, N> = (y1 - b * x2) / *mass;
                let mut x = SMatrix::<f64, 6, N>::zeros();
                x.fixed_rows_mut::<3>(0).copy_from(&x1);
                x.fixed_rows_mut::<3>(3).copy_from(&x2);
                x
            }
            BaseFactor::General(c) => c.solve(y),
        }
    }
}

/// The base's part of eliminating it from eq. 1: the factor of H_b and X = H_b⁻¹ H_bm. With the
/// factor of H* it solves eq. 1 for ν̇ ([`BaseElimination::solve`]); both come out of
/// [`reduced_dynamics`], which needs no Jacobian for them, so they are the same bits whether a
/// controller or the plant computed them.
#[derive(Clone, Copy, Debug)]
pub struct BaseElimination {
    factor: BaseFactor,
    coupling: SMatrix<f64, 6, NJ>,
}

impl BaseElimination {
    /// `ν̇ = H⁻¹ r` for eq. 1's H = [[H_b, H_bm], [H_bmᵀ, H_m]] with H* = L Lᵀ in `h_star`:
    /// H* q̈ = r_m − Xᵀ r_b, then ν̇_b = H_b⁻¹ r_b − X q̈ (the two rows of eq. 1 with the base
    /// eliminated; O(n²) once H is factored).
    pub fn solve(&self, h_star: &impl JointInertiaSolve, r: &VectorV) -> VectorV {
        let rb: Vector6<f64> = r.fixed_rows::<6>(0).into_owned();
        let rm: VectorJ = r.fixed_rows::<NJ>(6).into_owned();
        let q_ddot = h_star.solve(&(rm - self.coupling.tr_mul(&rb)));
        let base = self.factor.solve::<1>(&rb) - self.coupling * q_ddot;
        let mut nu_dot = VectorV::zeros();
        nu_dot.fixed_rows_mut::<6>(0).copy_from(&base);
        nu_dot.fixed_rows_mut::<NJ>(6).copy_from(&q_ddot);
        nu_dot
    }

    /// The base's acceleration −X q̈ = −H_b⁻¹ H_bm q̈ that meets the joint acceleration `q_ddot`
    /// at fixed momentum (eq. 1's first row with no base wrench).
    #[inline]
    pub fn reaction(&self, q_ddot: &VectorJ) -> Vector6<f64> {
        -(self.coupling * q_ddot)
    }
}

impl ReducedDynamics {
    /// The factor of H_b and X = H_b⁻¹ H_bm, which with H*'s factor solve eq. 1
    /// ([`BaseElimination::solve`]).
    pub fn base_elimination(&self) -> BaseElimination {
        BaseElimination { factor: self.h_b_factor, coupling: self.base_coupling }
    }

    /// The Cholesky factor of H*, which the operational space and the plant's joint-mode term
    /// (`crate::plant::spring_modes`) share (an error if H* is not positive definite).
    pub fn h_star_factor(&self) -> Result<Cholesky<f64, Const<NJ>>> {
        self.h_star.cholesky().ok_or_else(|| Error::Numerical {
            context: "reduced dynamics".into(),
            reason: "H* is not positive definite".into(),
        })
    }

    /// Reduced generalized force of a generalized force `g` (13) acting on the whole system:
    /// `g_m − H_bmᵀ H_b⁻¹ g_b`. With `g` the bias c(q, ν) of eq. 1 this is
    /// `C* = c_m − H_bmᵀ H_b⁻¹ c_b` (eq. 2; the paper prints 6 rows, it has 7); with
    /// `g = rnea(q, 0, 0; gravity)` it is the reduced gravity
    /// torque g* that the controllers compensate on ground (paper §5); for a free-floating robot
    /// in a uniform field it vanishes (the whole system falls together), which this computes
    /// rather than assumes.
    pub fn reduced_force(&self, g: &VectorV) -> VectorJ {
        let gb: Vector6<f64> = g.fixed_rows::<6>(0).into_owned();
        let gm: VectorJ = g.fixed_rows::<NJ>(6).into_owned();
        gm - self.h_bm.transpose() * self.h_b_factor.solve::<1>(&gb)
    }

    /// Drift `J_b H_b⁻¹ [P; L]` of eq. 4 (6) for the momentum conjugate to the base coordinates
    /// (`base_momentum`: linear momentum and angular momentum about the base COM):
    /// `ẋ_e = J* q̇ + drift`.
    pub fn drift(&self, base_momentum: &Vector6<f64>) -> Vector6<f64> {
        self.j_b * self.h_b_factor.solve::<1>(base_momentum)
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
    base_transpose_apply(&data.base_com, &momentum(data))
}

/// Eliminates the base from eq. 1 given the mass matrix `h` and the flange Jacobian `jacobian`.
pub fn reduced_dynamics(h: &MatrixV, jacobian: &Matrix6xV) -> Result<ReducedDynamics> {
    let hb: Matrix6<f64> = block(h, 0, 0);
    let hbm: SMatrix<f64, 6, NJ> = block(h, 0, 6);
    let hm: MatrixJ = block(h, 6, 6);
    let chol = BaseFactor::new(&hb).ok_or_else(|| Error::Numerical {
        context: "reduced dynamics".into(),
        reason: "base inertia H_b is not positive definite".into(),
    })?;
    let coupling = chol.solve::<NJ>(&hbm);
    let jb: Matrix6<f64> = block(jacobian, 0, 0);
    let jm: Matrix6xJ = block(jacobian, 0, 6);
    // H* = H_m − H_bmᵀ (H_b⁻¹ H_bm), its lower triangle by dot products of columns, mirrored:
    // exactly symmetric for Cholesky and eigen-solvers.
    let mut h_star = hm;
    for j in 0..NJ {
        for i in j..NJ {
            let (a, b) = (hbm.column(i), coupling.column(j));
            let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5];
            let v = 0.5 * ((hm[(i, j)] - dot) + (hm[(j, i)] - dot));
            h_star[(i, j)] = v;
            h_star[(j, i)] = v;
        }
    }
    Ok(ReducedDynamics {
        h_star,
        j_star: jm - jb * coupling,
        base_coupling: coupling,
        h_bm: hbm,
        h_b_factor: chol,
        j_b: jb,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::crba::crba;
    use crate::dynamics::kinematics::forward_kinematics;
    use crate::robot::Model;
    use nalgebra::{UnitQuaternion, Vector3};

    /// The structured solve equals a 6×6 Cholesky solve of the CRBA's H_b (a base offset from the
    /// origin and a tilted attitude, so B and J are full); a matrix without the structure falls
    /// back to the general factor.
    #[test]
    fn the_structured_base_solve_is_the_cholesky_solve() {
        let mut data: Data = Data::default();
        let q = VectorJ::from([0.3, -0.7, 1.1, -1.4, 0.5, 0.9, -0.2]);
        let attitude = UnitQuaternion::from_euler_angles(0.4, -0.3, 1.2);
        forward_kinematics(&Model::built_arm(), &mut data, &Vector3::new(0.7, -1.2, 2.0), &attitude, &q);
        let hb = crba(&mut data).fixed_view::<6, 6>(0, 0).into_owned();
        let f = BaseFactor::new(&hb).unwrap();
        assert!(matches!(f, BaseFactor::Structured { .. }), "the CRBA's H_b has the structure");
        let y = SMatrix::<f64, 6, NJ>::from_fn(|i, j| (i as f64 + 1.0) * 0.3 - j as f64 * 0.7);
        let exact = hb.cholesky().unwrap().solve(&y);
        let rel = (f.solve::<NJ>(&y) - exact).amax() / exact.amax();
        assert!(rel < 1e-13, "structured vs Cholesky: {rel:e}");
        let mut other = hb;
        other[(0, 1)] += 1e-3;
        other[(1, 0)] += 1e-3;
        assert!(matches!(BaseFactor::new(&other), Some(BaseFactor::General(_))));
    }
}
