//! Flexible joints (paper eq. 17–18, corrected after Albu-Schäffer, Ott, Hirzinger 2007):
//! `B θ̈ + τ_J = τ_m`, the link side receives `τ_J = K(θ − q) + D(θ̇ − q̇)`.

use crate::error::{Domain, Quantity, Result};
use crate::robot::VectorJ;

/// The fields of [`JointElasticity`], as its check names them (the servicer names each by its
/// parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElasticityField {
    Stiffness,
    Damping,
    MotorInertia,
}

impl ElasticityField {
    pub const ALL: [ElasticityField; 3] =
        [ElasticityField::Stiffness, ElasticityField::Damping, ElasticityField::MotorInertia];

    /// What the dynamics admit: K > 0, D ≥ 0, B > 0.
    pub fn domain(self) -> Domain {
        match self {
            ElasticityField::Stiffness | ElasticityField::MotorInertia => Domain::Positive,
            ElasticityField::Damping => Domain::NonNegative,
        }
    }
}

impl Quantity for ElasticityField {
    fn words(&self) -> &'static str {
        match self {
            ElasticityField::Stiffness => "joint stiffness",
            ElasticityField::Damping => "joint damping",
            ElasticityField::MotorInertia => "motor inertia",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [ElasticityField; 3] = ElasticityField::ALL;
        &ALL[*self as usize]
    }
}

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
    /// The values of `field`, per joint.
    pub fn field(&self, field: ElasticityField) -> &VectorJ {
        match field {
            ElasticityField::Stiffness => &self.stiffness,
            ElasticityField::Damping => &self.damping,
            ElasticityField::MotorInertia => &self.motor_inertia,
        }
    }

    /// Checks each field against its [`ElasticityField::domain`]: K > 0, D ≥ 0, B > 0, all
    /// finite.
    pub fn validate(&self) -> Result<()> {
        ElasticityField::ALL.into_iter().try_for_each(|f| f.domain().check_each(f, self.field(f).as_slice()))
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
