//! Momentum, kinetic energy and centre of mass of the whole system.

use nalgebra::{Matrix3, Vector3, Vector6};

use crate::robot::Data;
use crate::spatial::{angular, linear, spatial};

/// Total momentum `[P; L]` (6): linear momentum and angular momentum about the inertial origin,
/// inertial coordinates (requires forward velocities).
pub fn momentum<const N: usize, const V: usize>(data: &Data<N, V>) -> Vector6<f64> {
    (0..=N).map(|k| data.inertia[k].apply(&data.velocity[k])).sum()
}

/// Kinetic energy `T = ½ Σ V_kᵀ I_k V_k` (J) (requires forward velocities).
pub fn kinetic_energy<const N: usize, const V: usize>(data: &Data<N, V>) -> f64 {
    0.5 * (0..=N).map(|k| data.velocity[k].dot(&data.inertia[k].apply(&data.velocity[k]))).sum::<f64>()
}

/// Centre of mass of the system (m) (requires forward kinematics).
pub fn center_of_mass<const N: usize, const V: usize>(data: &Data<N, V>) -> Vector3<f64> {
    let (m, h) =
        (0..=N).fold((0.0, Vector3::zeros()), |(m, h), k| (m + data.inertia[k].mass, h + data.inertia[k].first_moment));
    h / m
}

/// The change Δ = [Δv_com; Δω] of the base's rates (ν_b = [v_com; ω_b], inertial) that brings
/// the momentum of the twists in `data` to `target` (requires forward velocities): a rigid
/// motion added to the whole system changes its momentum by the composite inertia times that
/// motion, so with m, c the system's mass and centre of mass and I_c its rotational inertia
/// about c, r = target − momentum,
///
/// ```text
/// Δω = I_c⁻¹ (r_L − c × r_P),   Δv_com = r_P / m + Δω × (c_b − c),
/// ```
///
/// c_b the base's centre of mass (`docs/model.md` §3, *The momentum projection*). `None` if I_c
/// is not positive definite (a degenerate model).
pub fn base_rates_to_momentum<const N: usize, const V: usize>(
    data: &Data<N, V>,
    target: &Vector6<f64>,
) -> Option<Vector6<f64>> {
    let r = target - momentum(data);
    let (m, h, rotational) = (0..=N).fold((0.0, Vector3::zeros(), Matrix3::zeros()), |(m, h, i), k| {
        let b = &data.inertia[k];
        (m + b.mass, h + b.first_moment, i + b.rotational)
    });
    let c: Vector3<f64> = h / m;
    // I_c = I_O + m [c]×² (the parallel-axis theorem, back to the centre of mass).
    let about_com = rotational - (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m;
    let (r_p, r_l) = (linear(&r), angular(&r));
    let omega = about_com.cholesky()?.solve(&(r_l - c.cross(&r_p)));
    Some(spatial(r_p / m + omega.cross(&(data.base_com - c)), omega))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::kinematics::{forward_kinematics, forward_velocities};
    use crate::robot::{Model, VectorJ, VectorV};
    use nalgebra::UnitQuaternion;

    /// The base rates of [`base_rates_to_momentum`] give the system the target momentum: the
    /// twists are recomputed from the changed rates, not assumed to move rigidly.
    #[test]
    fn the_base_rates_to_a_momentum_reach_it() {
        let model = Model::built_arm();
        let mut data = Data::default();
        let q = VectorJ::from_fn(|i, _| 0.4 * (i as f64 + 0.5).sin());
        let (c, r) = (Vector3::new(0.2, -0.4, 0.1), UnitQuaternion::from_euler_angles(0.3, -0.2, 0.5));
        forward_kinematics(&model, &mut data, &c, &r, &q);
        let mut nu = VectorV::from_fn(|i, _| 0.1 * (i as f64 * 0.9 + 0.3).cos());
        forward_velocities(&mut data, &nu);
        let target = momentum(&data) + Vector6::new(0.3, -0.1, 0.2, 0.05, 0.4, -0.25);
        let delta = base_rates_to_momentum(&data, &target).unwrap();
        let mut base = nu.fixed_rows_mut::<6>(0);
        base += delta;
        forward_velocities(&mut data, &nu);
        // Round-off of sums of terms of the momentum's size (≈ 1 in SI units here).
        assert!((momentum(&data) - target).amax() < 1e-13, "{:e}", (momentum(&data) - target).amax());
    }
}
