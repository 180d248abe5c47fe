//! The control law selected by the `controller` parameter, with its gains.

use super::inverse_dynamics::InverseDynamicsGains;
use super::jacobian_transpose::JacobianTransposeGains;

/// The torque law of the motors: one enum, matched exhaustively wherever modes differ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ControlLaw {
    /// `controller = 0`: τ_m = `tauCommand`.
    External,
    /// `controller = 1`: generalized Jacobian transpose (eq. 8–11).
    JacobianTranspose(JacobianTransposeGains),
    /// `controller = 2`: inverse-dynamics linearization (eq. 12–16).
    InverseDynamics(InverseDynamicsGains),
}
