//! Rigid-body dynamics of the floating-base chain (Featherstone's algorithms in Pinocchio's
//! model/data style): kinematics, Jacobians, RNEA, CRBA, ABA, and the reduced
//! (eq. 2–4) and centroidal quantities; and [`motion::Motion`], the pose, twist and acceleration
//! of a frame that the layers above exchange.
//!
//! Owns: the algorithms, as free functions over the model's workspace [`crate::robot::Data`].
//! Only [`kinematics::forward_kinematics`] reads the [`crate::robot::Model`] (and
//! [`impact::grasp_impact`], which takes the models with and without the payload):
//! `forward_kinematics(&Model, &mut Data, base position, base attitude, q)` writes the poses,
//! motion subspaces and inertias of a configuration into `Data`. Every other algorithm is a
//! function of that `Data` (so it requires forward kinematics first) and of the rates and loads:
//! `crba(&mut Data) -> H`, `rnea(&mut Data, ν, ν̇, g, F_e) -> Q`,
//! `aba(&mut Data, ν, &root, τ, g, F_e) -> Result<ν̇>` (the root, a [`aba::Root`], says whether the
//! base floats or is given), `flange_jacobian(&Data)`, the centroidal quantities of `&Data`, and
//! `forward_velocities(&mut Data, ν)` (the link twists, written into `Data`). The `&mut` ones
//! write their workspace (velocities, forces, articulated inertias) into `Data`. Uses:
//! [`crate::spatial`], [`crate::robot`] (the model and its workspace), [`crate::error`] and
//! [`crate::codec`] (a motion's saved layout); nothing of the plant, the controllers or the FMI
//! layer.

pub mod aba;
pub mod centroidal;
pub mod crba;
pub mod impact;
pub mod jacobian;
pub mod kinematics;
pub mod motion;
pub mod reduced;
pub mod rnea;
pub mod trig;

/// M⁻¹ τ with a factored joint-space inertia M: what the base elimination needs of H*'s factor
/// ([`reduced::BaseElimination::solve`]), whoever holds it (the plant's spring modes do).
pub trait JointInertiaSolve {
    fn solve(&self, tau: &crate::robot::VectorJ) -> crate::robot::VectorJ;
}
