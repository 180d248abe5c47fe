//! Momentum, kinetic energy and centre of mass of the whole system.

use nalgebra::{Vector3, Vector6};

use crate::robot::Data;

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
