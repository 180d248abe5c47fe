//! What every Cartesian law sees at a control instant ([`ControlContext`]), built from what the
//! plant computed at the sampled state ([`SampledRobot`]) and the target: the errors of eq. 5–7.

use nalgebra::{Isometry3, Vector6};

use super::errors::{pose_error, twist_error};
use super::operational_space::OperationalSpace;
use crate::dynamics::motion::Motion;
use crate::robot::VectorJ;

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

/// The robot at a control instant as the plant computed it for a Cartesian law (inertial,
/// [v; ω]).
#[derive(Clone, Copy, Debug)]
pub struct SampledRobot<'a> {
    /// Λ, J*, the null-space projection (eq. 8–10).
    pub os: &'a OperationalSpace,
    pub flange_pose: Isometry3<f64>,
    pub flange_twist: Vector6<f64>,
    /// Link-side joint rates q̇.
    pub q_dot: VectorJ,
    /// g* (zero in orbit).
    pub gravity_torque: VectorJ,
    /// μ (eq. 12; zero where the law does not use it).
    pub drift_acceleration: Vector6<f64>,
    /// (Λ⁻¹ + Λ_b⁻¹) F_e (eq. 12; zero where the law does not use it).
    pub wrench_acceleration: Vector6<f64>,
}

impl<'a> ControlContext<'a> {
    /// What a law sees of `robot` tracking `target`: the pose and twist errors of eq. 5–7, the
    /// target's acceleration, and the null-space damping D_n.
    pub fn new(robot: SampledRobot<'a>, target: &Motion, null_space_damping: f64) -> Self {
        let pose = &robot.flange_pose;
        ControlContext {
            os: robot.os,
            pose_error: pose_error(&pose.translation.vector, &pose.rotation, &target.position, &target.orientation),
            twist_error: twist_error(&robot.flange_twist, &target.twist()),
            target_acceleration: target.twist_rate(),
            q_dot: robot.q_dot,
            null_space_damping,
            gravity_torque: robot.gravity_torque,
            drift_acceleration: robot.drift_acceleration,
            wrench_acceleration: robot.wrench_acceleration,
        }
    }
}
