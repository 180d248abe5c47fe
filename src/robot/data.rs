use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use super::model::NJ;
use crate::spatial::SpatialInertia;

/// Preallocated workspace of the algorithms, all in inertial coordinates. Index 0 is the base,
/// index i (1..=7) the link moved by joint i. Filled by [`crate::dynamics::kinematics::forward_kinematics`]
/// (poses, inertias, motion subspaces) and [`crate::dynamics::kinematics::forward_velocities`] (twists).
#[derive(Clone, Debug)]
pub struct Data {
    /// Link frame orientations R_i (body → inertial).
    pub rotation: [Matrix3<f64>; NJ + 1],
    /// Link frame origins (m).
    pub position: [Vector3<f64>; NJ + 1],
    /// Base centre of mass (m).
    pub base_com: Vector3<f64>,
    /// Spatial inertia of each body about the inertial origin.
    pub inertia: [SpatialInertia; NJ + 1],
    /// Base motion subspace: maps [v_com; ω] to the base twist at the origin, `[[1, [c]×], [0, 1]]`.
    pub base_subspace: Matrix6<f64>,
    /// Joint motion subspaces `S_i = [p_i × a_i; a_i]` (twist at the origin per unit joint rate).
    pub joint_subspace: [Vector6<f64>; NJ],
    /// Flange origin and orientation.
    pub flange_position: Vector3<f64>,
    pub flange_rotation: Matrix3<f64>,
    /// Body twists at the origin.
    pub velocity: [Vector6<f64>; NJ + 1],
    /// Scratch of the recursions.
    pub(crate) composite: [SpatialInertia; NJ + 1],
    pub(crate) acceleration: [Vector6<f64>; NJ + 1],
    pub(crate) force: [Vector6<f64>; NJ + 1],
    /// Articulated-body inertias of the ABA (filled in place: no array built and moved per call).
    pub(crate) articulated: [Matrix6<f64>; NJ + 1],
}

impl Default for Data {
    fn default() -> Self {
        Self {
            rotation: [Matrix3::identity(); NJ + 1],
            position: [Vector3::zeros(); NJ + 1],
            base_com: Vector3::zeros(),
            inertia: [SpatialInertia::zero(); NJ + 1],
            base_subspace: Matrix6::identity(),
            joint_subspace: [Vector6::zeros(); NJ],
            flange_position: Vector3::zeros(),
            flange_rotation: Matrix3::identity(),
            velocity: [Vector6::zeros(); NJ + 1],
            composite: [SpatialInertia::zero(); NJ + 1],
            acceleration: [Vector6::zeros(); NJ + 1],
            force: [Vector6::zeros(); NJ + 1],
            articulated: [Matrix6::zeros(); NJ + 1],
        }
    }
}
