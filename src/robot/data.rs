use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use super::model::{NJ, NV};
use crate::spatial::SpatialInertia;

/// Preallocated workspace of the algorithms for an arm of N joints and V = N + 6 generalized
/// velocities, all in inertial coordinates. The per-body arrays are indexed by body: 0 is the
/// base, k (1..=N) the link moved by joint k. Filled by
/// [`crate::dynamics::kinematics::forward_kinematics`] (poses, inertias, motion subspaces) and
/// [`crate::dynamics::kinematics::forward_velocities`] (twists).
///
/// Stable Rust cannot size an array N + 1 from a const parameter N, so the per-body arrays have
/// V = N + 6 slots, of which the algorithms use the first N + 1 (the last five are never read):
/// one array per quantity keeps a parent and its child at fixed offsets of it, the layout the
/// recursions are fastest with (a base kept in a field of its own slows the ABA). V is a
/// parameter of its own for the same reason; a workspace with V ≠ N + 6 does not compile.
#[derive(Clone, Debug)]
pub struct Data<const N: usize = NJ, const V: usize = NV> {
    /// Link frame orientations R_i (body → inertial).
    pub rotation: [Matrix3<f64>; V],
    /// Link frame origins (m).
    pub position: [Vector3<f64>; V],
    /// Base centre of mass (m).
    pub base_com: Vector3<f64>,
    /// Spatial inertia of each body about the inertial origin.
    pub inertia: [SpatialInertia; V],
    /// Base motion subspace: maps [v_com; ω] to the base twist at the origin, `[[1, [c]×], [0, 1]]`.
    pub base_subspace: Matrix6<f64>,
    /// Joint motion subspaces: `S_i = [p_i × a_i; a_i]` (twist at the origin per unit joint
    /// rate) of a revolute joint, `[a_i; 0]` of a prismatic one.
    pub joint_subspace: [Vector6<f64>; N],
    /// Flange origin and orientation.
    pub flange_position: Vector3<f64>,
    pub flange_rotation: Matrix3<f64>,
    /// Body twists at the origin.
    pub velocity: [Vector6<f64>; V],
    /// Scratch of the recursions.
    pub(crate) composite: [SpatialInertia; V],
    pub(crate) acceleration: [Vector6<f64>; V],
    pub(crate) force: [Vector6<f64>; V],
    /// Articulated-body inertias of the ABA (filled in place: no array built and moved per call).
    pub(crate) articulated: [Matrix6<f64>; V],
}

impl<const N: usize, const V: usize> Data<N, V> {
    /// Evaluated where a workspace of these sizes is made: V ≠ N + 6 fails to compile.
    const SIZES_AGREE: () = assert!(V == N + 6, "Data<N, V> needs V = N + 6");
}

impl<const N: usize, const V: usize> Default for Data<N, V> {
    fn default() -> Self {
        let () = Self::SIZES_AGREE;
        Self {
            rotation: [Matrix3::identity(); V],
            position: [Vector3::zeros(); V],
            base_com: Vector3::zeros(),
            inertia: [SpatialInertia::zero(); V],
            base_subspace: Matrix6::identity(),
            joint_subspace: [Vector6::zeros(); N],
            flange_position: Vector3::zeros(),
            flange_rotation: Matrix3::identity(),
            velocity: [Vector6::zeros(); V],
            composite: [SpatialInertia::zero(); V],
            acceleration: [Vector6::zeros(); V],
            force: [Vector6::zeros(); V],
            articulated: [Matrix6::zeros(); V],
        }
    }
}
