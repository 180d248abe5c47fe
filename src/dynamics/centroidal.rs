//! Momentum, kinetic energy and centre of mass of the whole system.

use nalgebra::{Vector3, Vector6};

use crate::robot::{Data, NJ};

/// Total momentum `[P; L]` (6): linear momentum and angular momentum about the inertial origin,
/// inertial coordinates (requires forward velocities).
pub fn momentum(data: &Data) -> Vector6<f64> {
    (0..=NJ).map(|k| data.inertia[k].apply(&data.velocity[k])).sum()
}

/// Kinetic energy `T = ½ Σ V_kᵀ I_k V_k` (J) (requires forward velocities).
pub fn kinetic_energy(data: &Data) -> f64 {
    0.5 * (0..=NJ).map(|k| data.velocity[k].dot(&data.inertia[k].apply(&data.velocity[k]))).sum::<f64>()
}

/// Centre of mass of the system (m) (requires forward kinematics).
pub fn center_of_mass(data: &Data) -> Vector3<f64> {
    let (m, h) = (0..=NJ)
        .fold((0.0, Vector3::zeros()), |(m, h), k| (m + data.inertia[k].mass, h + data.inertia[k].first_moment));
    h / m
}
