//! Flexible joints (paper eq. 17–18, corrected after Albu-Schäffer, Ott, Hirzinger 2007):
//! `B θ̈ + τ_J = τ_m`, the link side receives `τ_J = K(θ − q) + D(θ̇ − q̇)`.

use crate::error::{Error, Result};
use crate::robot::VectorJ;

/// Motor inertia B, joint stiffness K and joint damping D (diagonal, per joint). The defaults
/// (assumed: the paper gives none) are the start values of the variable table, `docs/model.md` §1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointElasticity {
    /// K (N·m/rad).
    pub stiffness: VectorJ,
    /// D (N·m·s/rad).
    pub damping: VectorJ,
    /// B (kg·m²).
    pub motor_inertia: VectorJ,
}

impl JointElasticity {
    /// Checks K > 0, D ≥ 0, B > 0, all finite.
    pub fn validate(&self) -> Result<()> {
        for i in 0..crate::robot::NJ {
            let (k, d, b) = (self.stiffness[i], self.damping[i], self.motor_inertia[i]);
            if !(k.is_finite() && k > 0.0) {
                return Err(Error::invalid(format!("joint stiffness[{}]", i + 1), k, "must be finite and > 0"));
            }
            if !(d.is_finite() && d >= 0.0) {
                return Err(Error::invalid(format!("joint damping[{}]", i + 1), d, "must be finite and >= 0"));
            }
            if !(b.is_finite() && b > 0.0) {
                return Err(Error::invalid(format!("motor inertia[{}]", i + 1), b, "must be finite and > 0"));
            }
        }
        Ok(())
    }

    /// Transmitted joint torque `τ_J = K(θ − q) + D(θ̇ − q̇)`.
    #[inline]
    pub fn joint_torque(&self, theta: &VectorJ, q: &VectorJ, theta_dot: &VectorJ, q_dot: &VectorJ) -> VectorJ {
        // One pass over the joints (the same operations, so the same bits, as the vector form).
        VectorJ::from_fn(|i, _| self.stiffness[i] * (theta[i] - q[i]) + self.damping[i] * (theta_dot[i] - q_dot[i]))
    }

    /// Measured joint torque: the spring torque `K(θ − q)`.
    #[inline]
    pub fn spring_torque(&self, theta: &VectorJ, q: &VectorJ) -> VectorJ {
        self.stiffness.component_mul(&(theta - q))
    }

    /// Motor acceleration `θ̈ = B⁻¹ (τ_m − τ_J)`.
    #[inline]
    pub fn motor_acceleration(&self, tau_motor: &VectorJ, tau_joint: &VectorJ) -> VectorJ {
        (tau_motor - tau_joint).component_div(&self.motor_inertia)
    }

    /// Motor kinetic plus spring potential energy `½ θ̇ᵀBθ̇ + ½ (θ−q)ᵀK(θ−q)` (J).
    pub fn energy(&self, theta: &VectorJ, q: &VectorJ, theta_dot: &VectorJ) -> f64 {
        let e = theta - q;
        0.5 * (theta_dot.component_mul(theta_dot).dot(&self.motor_inertia) + e.component_mul(&e).dot(&self.stiffness))
    }
}
