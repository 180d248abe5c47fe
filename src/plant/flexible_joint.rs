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
    /// The torque controller's shaped motor inertia B_θ.
    ShapedInertia,
    /// The torque controller's injected damping D_θ.
    TorqueDamping,
}

impl ElasticityField {
    pub const ALL: [ElasticityField; 5] = [
        ElasticityField::Stiffness,
        ElasticityField::Damping,
        ElasticityField::MotorInertia,
        ElasticityField::ShapedInertia,
        ElasticityField::TorqueDamping,
    ];

    /// What the dynamics admit: K > 0, D ≥ 0, B > 0, B_θ > 0, D_θ ≥ 0.
    pub fn domain(self) -> Domain {
        match self {
            ElasticityField::Stiffness | ElasticityField::MotorInertia | ElasticityField::ShapedInertia => {
                Domain::Positive
            }
            ElasticityField::Damping | ElasticityField::TorqueDamping => Domain::NonNegative,
        }
    }
}

impl Quantity for ElasticityField {
    fn words(&self) -> &'static str {
        match self {
            ElasticityField::Stiffness => "joint stiffness",
            ElasticityField::Damping => "joint damping",
            ElasticityField::MotorInertia => "motor inertia",
            ElasticityField::ShapedInertia => "shaped motor inertia",
            ElasticityField::TorqueDamping => "torque-control damping",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [ElasticityField; 5] = ElasticityField::ALL;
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
    /// The values of the passive joint's `field`, per joint (`None` for the torque controller's).
    pub fn field(&self, field: ElasticityField) -> Option<&VectorJ> {
        match field {
            ElasticityField::Stiffness => Some(&self.stiffness),
            ElasticityField::Damping => Some(&self.damping),
            ElasticityField::MotorInertia => Some(&self.motor_inertia),
            ElasticityField::ShapedInertia | ElasticityField::TorqueDamping => None,
        }
    }

    /// Checks each field against its [`ElasticityField::domain`]: K > 0, D ≥ 0, B > 0, all
    /// finite.
    pub fn validate(&self) -> Result<()> {
        ElasticityField::ALL
            .into_iter()
            .filter_map(|f| self.field(f).map(|v| (f, v)))
            .try_for_each(|(f, v)| f.domain().check_each(f, v.as_slice()))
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

/// The joint torque controller of a torque-controlled flexible joint (Albu-Schäffer, Ott and
/// Hirzinger 2007; `docs/model.md` §3): from the command u and the measured joint torque τ_J it
/// drives the motor with
///
/// ```text
/// τ_m = (B/B_θ) (u − D_θ (θ̇ − q̇)) + (1 − B/B_θ) τ_J,
/// ```
///
/// so that the motor obeys `B_θ θ̈ = u − τ_J − D_θ (θ̇ − q̇)` (friction aside): the law drives a
/// motor of the shaped inertia B_θ, and the joint mode gets the damping D_θ. The torque-feedback
/// gain is B/B_θ − 1. The loop is modelled as continuous: the LWR's runs at 3 kHz, above the
/// control period's 1 kHz.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorqueControl {
    /// B_θ (kg·m² or kg).
    pub shaped_inertia: VectorJ,
    /// D_θ (N·m·s/rad or N·s/m).
    pub damping: VectorJ,
}

impl TorqueControl {
    /// B_θ > 0 and D_θ ≥ 0, finite.
    pub fn validate(&self) -> Result<()> {
        ElasticityField::ShapedInertia
            .domain()
            .check_each(ElasticityField::ShapedInertia, self.shaped_inertia.as_slice())?;
        ElasticityField::TorqueDamping.domain().check_each(ElasticityField::TorqueDamping, self.damping.as_slice())
    }

    /// The motor torque τ_m for the command `u`, the joint torque `tau_joint` and the joint's
    /// relative rate θ̇ − q̇, with the motor inertia B of `elasticity`.
    #[inline]
    pub fn motor_torque(
        &self,
        elasticity: &JointElasticity,
        u: &VectorJ,
        tau_joint: &VectorJ,
        theta_dot: &VectorJ,
        q_dot: &VectorJ,
    ) -> VectorJ {
        VectorJ::from_fn(|i, _| {
            let gain = elasticity.motor_inertia[i] / self.shaped_inertia[i];
            gain * (u[i] - self.damping[i] * (theta_dot[i] - q_dot[i])) + (1.0 - gain) * tau_joint[i]
        })
    }
}
