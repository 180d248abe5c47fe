//! Robot model (fixed description, read from URDF) and its workspace.
//!
//! As in Pinocchio, [`Model`] is the fixed description and [`Data`] the preallocated workspace
//! that the algorithms fill.

mod data;
mod model;
pub mod urdf;

pub use data::Data;
#[cfg(test)]
pub(crate) use model::DEFAULT_URDF;
pub use model::{Body, Joint, JointKind, Model, Turn, NJ, NV};

use nalgebra::{SMatrix, SVector};

/// Joint-space vector of the shipped arm (7).
pub type Vector7 = SVector<f64, NJ>;
/// Generalized velocity / force vector (13 = 6 base + 7 joints).
pub type Vector13 = SVector<f64, NV>;
/// Joint-space matrix (7×7).
pub type Matrix7 = SMatrix<f64, NJ, NJ>;
/// Full mass matrix (13×13).
pub type Matrix13 = SMatrix<f64, NV, NV>;
/// Flange Jacobian w.r.t. the joints (6×7).
pub type Matrix6x7 = SMatrix<f64, 6, NJ>;
/// Flange Jacobian w.r.t. all generalized velocities (6×13).
pub type Matrix6x13 = SMatrix<f64, 6, NV>;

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
