//! The control law selected by the `controller` parameter, with its gains, and what every
//! Cartesian law sees at a control instant.

use nalgebra::Vector6;

use super::inverse_dynamics::InverseDynamicsGains;
use super::jacobian_transpose::JacobianTransposeGains;
use super::operational_space::OperationalSpace;
use crate::robot::VectorJ;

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

/// What a Cartesian law sees at one control instant (inertial frame, 6-vectors [v; ω]).
#[derive(Clone, Copy, Debug)]
pub struct ControlContext<'a> {
    /// Λ, J*, the null-space projection (eq. 8–10).
    pub os: &'a OperationalSpace,
    /// Δx = [p_c − p_t; −2ηê] (eq. 5–7, restoring sign).
    pub pose_error: Vector6<f64>,
    /// Δẋ = ẋ_e − ẋ_t.
    pub twist_error: Vector6<f64>,
    /// ẍ_t (eq. 15).
    pub target_acceleration: Vector6<f64>,
    /// Link-side joint rates q̇ (for Γ = −D_n q̇).
    pub q_dot: VectorJ,
    /// D_n of the null-space damping Γ = −D_n q̇ (eq. 8).
    pub null_space_damping: f64,
    /// The reduced gravity torque g* (zero in orbit), which the Jacobian transpose adds (§5).
    pub gravity_torque: VectorJ,
    /// μ: flange acceleration of the current state at τ = 0, gravity included (eq. 12).
    pub drift_acceleration: Vector6<f64>,
    /// (Λ⁻¹ + Λ_b⁻¹) F_e: flange acceleration caused by the external wrench (eq. 12).
    pub wrench_acceleration: Vector6<f64>,
}

impl ControlContext<'_> {
    /// `(I − J*ᵀ J̄*ᵀ) Γ` with `Γ = −D_n q̇` (eq. 8–9): damping that produces no flange acceleration.
    pub fn null_space_damping_torque(&self) -> VectorJ {
        self.os.null_space_torque(&(-self.q_dot * self.null_space_damping))
    }
}
