//! Rigid-body dynamics of the floating-base chain (Featherstone's algorithms in Pinocchio's
//! model/data style): kinematics, Jacobians, RNEA, CRBA, ABA, and the reduced
//! (eq. 2–4) and centroidal quantities; and [`motion::Motion`], the pose, twist and acceleration
//! of a frame that the layers above exchange.
//!
//! Owns: the algorithms, as free functions of `(&Model, &mut Data, …)`. Uses: [`crate::spatial`],
//! [`crate::robot`] (the model and its workspace), [`crate::error`] and [`crate::codec`] (a
//! motion's saved layout); nothing of the plant, the controllers or the FMI layer.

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
