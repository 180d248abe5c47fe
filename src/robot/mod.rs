//! Robot model (fixed description, read from URDF) and its workspace.
//!
//! As in Pinocchio, [`Model`] is the fixed description and [`Data`] the preallocated workspace
//! that the algorithms fill.

pub mod arm;
mod data;
mod model;
pub mod payload;
pub mod urdf;

pub use data::Data;
pub use model::{Body, Joint, JointKind, Model, Turn, NJ, NV};
pub use payload::Payload;

use nalgebra::{SMatrix, SVector};

// Sizes of the arm this build is for ([`arm`]): NJ joints (7 for the shipped arm), NV = 6 + NJ
// generalized velocities.
/// Joint-space vector.
pub type VectorJ = SVector<f64, NJ>;
/// Generalized velocity / force vector (6 base, then the joints).
pub type VectorV = SVector<f64, NV>;
/// Joint-space matrix.
pub type MatrixJ = SMatrix<f64, NJ, NJ>;
/// Full mass matrix.
pub type MatrixV = SMatrix<f64, NV, NV>;
/// Flange Jacobian w.r.t. the joints (6×NJ).
pub type Matrix6xJ = SMatrix<f64, 6, NJ>;
/// Flange Jacobian w.r.t. all generalized velocities (6×NV).
pub type Matrix6xV = SMatrix<f64, 6, NV>;

/// The `R`×`C` block of `m` at row `r0`, column `c0`, copied element by element (nalgebra's
/// `fixed_view(..).into_owned()` copies through iterators, several times slower in the loop).
#[inline]
pub(crate) fn block<const R: usize, const C: usize, const M: usize, const N: usize>(
    m: &SMatrix<f64, M, N>,
    r0: usize,
    c0: usize,
) -> SMatrix<f64, R, C> {
    SMatrix::from_fn(|i, j| m[(r0 + i, c0 + j)])
}
