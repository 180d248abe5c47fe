//! Composite-rigid-body algorithm (Featherstone §6.2) for the floating chain.

use nalgebra::{SMatrix, Vector3, Vector6};

use crate::robot::Data;
use crate::spatial::{angular, linear, spatial};

/// `S_bᵀ f = [f; n − c × f]` for a force `[f; n]` about the origin: the generalized base force,
/// with the moment about the base COM `c`.
#[inline]
pub(crate) fn base_transpose_apply(c: &Vector3<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let (fl, n) = (linear(f), angular(f));
    spatial(fl, n - c.cross(&fl))
}

/// Joint-space mass matrix H (V×V, V = N + 6) of eq. 1, `[[H_b, H_bm], [H_bmᵀ, H_m]]`, for
/// ν = [v_com; ω_b; q̇] (requires forward kinematics). Uses `H_ij = S_iᵀ I^c_{max(i,j)} S_j`
/// with the composite inertias I^c of the subtrees, all about the inertial origin.
pub fn crba<const N: usize, const V: usize>(data: &mut Data<N, V>) -> SMatrix<f64, V, V> {
    data.composite[N] = data.inertia[N];
    for k in (0..N).rev() {
        data.composite[k] = data.inertia[k] + data.composite[k + 1];
    }
    let mut h = SMatrix::<f64, V, V>::zeros();
    // H_b = S_bᵀ I^c_0 S_b, one column at a time: S_bᵀ I^c_0 (S_b e_k).
    let c = data.base_com;
    for k in 0..6 {
        let col = data.base_subspace.column(k).into_owned();
        let f = data.composite[0].apply(&col);
        h.fixed_view_mut::<6, 1>(0, k).copy_from(&base_transpose_apply(&c, &f));
    }
    for j in 0..N {
        // Force needed to move the subtree of joint j at unit rate.
        let f = data.composite[j + 1].apply(&data.joint_subspace[j]);
        h[(6 + j, 6 + j)] = data.joint_subspace[j].dot(&f);
        for i in 0..j {
            let hij = data.joint_subspace[i].dot(&f);
            h[(6 + i, 6 + j)] = hij;
            h[(6 + j, 6 + i)] = hij;
        }
        let hbj = base_transpose_apply(&c, &f);
        h.fixed_view_mut::<6, 1>(0, 6 + j).copy_from(&hbj);
        h.fixed_view_mut::<1, 6>(6 + j, 0).copy_from(&hbj.transpose());
    }
    h
}
