//! The plant: free-floating base, rigid-body arm and (optionally) flexible joints, integrated
//! over the whole 13-dof system (eq. 1) — never the reduced one — so that the conservation of
//! momentum is a test, not an assumption.

mod derivative;
pub mod flexible_joint;
pub mod friction;
mod integrator;
pub mod prescribed_base;
mod reuse;
mod rosenbrock;
mod settings;
pub mod spring_modes;
mod state;
mod workspace;

pub use integrator::{Integrator, StepReport, GUARD_PIECES};
pub use reuse::{Derivative, FactoredInertia, FirstStage, Kinematics, StepStart};
pub use settings::Setting;
pub use state::{PlantState, StateVector, NX};
pub use workspace::Velocities;

use nalgebra::{Vector3, Vector6};

use crate::error::{Domain, Result};
use crate::plant::flexible_joint::{JointElasticity, TorqueControl};
use crate::plant::friction::JointFriction;
use crate::plant::reuse::Generations;
use crate::robot::{Data, Model, VectorJ};

/// Fixed plant parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantConfig {
    /// Flexible joints (true) or rigid joints τ_J = τ_m (false).
    pub flexible: bool,
    pub elasticity: JointElasticity,
    /// Uniform gravity field (m/s², inertial); zero in orbit.
    pub gravity: Vector3<f64>,
    /// The joint torque controller of each motor (flexible joints only; `docs/model.md` §3).
    pub torque_control: Option<TorqueControl>,
}

/// Everything a plant is built from ([`Plant::with_settings`]): what a loop derives from its
/// parameters once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantSettings {
    pub config: PlantConfig,
    /// The method of [`Plant::step`].
    pub integrator: Integrator,
    /// How the first stage gets ν̇.
    pub first_stage: FirstStage,
    /// Joint friction (`docs/model.md` §7).
    pub friction: JointFriction,
    /// Free-floating or prescribed base (`docs/model.md` §8).
    pub base: BaseMode,
    /// The error guard's tolerance ([`Plant::tolerance`]; 0: no guard).
    pub tolerance: f64,
}

/// Inputs held constant over an integration step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantInput {
    /// Motor torque τ_m (N·m); applied to the links directly when joints are rigid.
    pub motor_torque: VectorJ,
    /// Base wrench F_b = [force; torque about the base COM] (inertial).
    pub base_wrench: Vector6<f64>,
    /// Flange wrench F_e = [force; torque about the flange origin] (inertial).
    pub flange_wrench: Vector6<f64>,
    /// Base acceleration ν̇_b = [a_com; α_b] (inertial), used with [`BaseMode::Prescribed`]
    /// only (`docs/model.md` §8).
    pub base_acceleration: Vector6<f64>,
}

/// How the base moves (`docs/model.md` §8).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BaseMode {
    /// Free floating: both rows of eq. 1, the base driven by F_b (zero for the servicer).
    #[default]
    FreeFloating,
    /// Prescribed: the base follows [`PlantInput::base_acceleration`] and the arm obeys the
    /// second row of eq. 1 (the arm on the facility's emulating robot).
    Prescribed,
}

/// The plant with its model and workspace.
#[derive(Clone, Debug)]
pub struct Plant {
    /// The robot (changed only by [`Plant::swap_model`], which counts the change).
    model: Model,
    /// Workspace, computed only through the plant (`workspace.rs`): what it holds is told by
    /// the [`Kinematics`] the plant returns.
    data: Data,
    /// Which filling of the workspace and which model are current: derived data, never saved.
    generations: Generations,
    pub config: PlantConfig,
    /// Joint friction (`docs/model.md` §7; none unless set with [`Plant::with_friction`]).
    friction: JointFriction,
    /// `friction.is_active()`, decided when the friction is set: without friction the motor
    /// torque is used as it is (the same bits as subtracting the friction torque, +0.0).
    friction_active: bool,
    /// Free-floating or prescribed base (`docs/model.md` §8; set with [`Plant::with_base`]).
    base: BaseMode,
    /// The method of [`Plant::step`] ([`Plant::step_rk4`] is always RK4).
    integrator: Integrator,
    /// How the first stage gets ν̇ (set with [`Plant::with_first_stage`]).
    first_stage: FirstStage,
    /// The error guard's tolerance (set with [`Plant::with_tolerance`]).
    tolerance: f64,
}

impl Plant {
    pub fn new(model: Model, config: PlantConfig) -> Result<Self> {
        config.elasticity.validate()?;
        if let Some(tc) = &config.torque_control {
            tc.validate()?;
        }
        Domain::Finite.check_each(Setting::Gravity, config.gravity.as_slice())?;
        Ok(Self {
            model,
            data: Data::default(),
            generations: Generations::new(),
            config,
            friction: JointFriction::none(),
            friction_active: false,
            base: BaseMode::FreeFloating,
            integrator: Integrator::Rk4,
            first_stage: FirstStage::Aba,
            tolerance: 0.0,
        })
    }

    /// The plant of `model` with `settings`, validated, in one call.
    pub fn with_settings(model: Model, settings: PlantSettings) -> Result<Self> {
        Ok(Plant::new(model, settings.config)?
            .with_integrator(settings.integrator)
            .with_first_stage(settings.first_stage)
            .with_friction(settings.friction)?
            .with_base(settings.base)
            .with_tolerance(settings.tolerance))
    }

    /// The same plant integrated by `integrator` in [`Plant::step`].
    pub fn with_integrator(mut self, integrator: Integrator) -> Self {
        self.integrator = integrator;
        self
    }

    /// The method of [`Plant::step`].
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }

    /// The same plant with the error guard's tolerance: with [`Integrator::Rk4ExponentialModes`]
    /// every step holds its local error estimate within it by substeps, if it can
    /// ([`Plant::step_guarded`]); 0 (or not a positive number) turns the guard off.
    pub fn with_tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// The error guard's tolerance (rad and rad/s on the joints' rows, per step).
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// The same plant with its first stage computed as `first_stage` says (the joint-mode term
    /// always starts from the factor).
    pub fn with_first_stage(mut self, first_stage: FirstStage) -> Self {
        self.first_stage = first_stage;
        self
    }

    /// Whether the derivative at a step's start solves eq. 1 with H factored there
    /// ([`FirstStage::FromFactor`], or the joint-mode term), so that a caller that factors H*
    /// anyway may hand the factor over ([`StepStart::factored`]).
    pub fn starts_from_factor(&self) -> bool {
        self.uses_spring_modes() || self.first_stage == FirstStage::FromFactor
    }

    /// The plant with joint friction (validated).
    pub fn with_friction(mut self, friction: JointFriction) -> Result<Self> {
        friction.validate()?;
        self.friction = friction;
        self.friction_active = friction.is_active();
        Ok(self)
    }

    /// The plant with a free-floating or prescribed base.
    pub fn with_base(mut self, base: BaseMode) -> Self {
        self.base = base;
        self
    }

    pub fn friction(&self) -> &JointFriction {
        &self.friction
    }

    pub fn base_mode(&self) -> BaseMode {
        self.base
    }

    /// Friction torque τ_f at `state`: of the motor rate θ̇ (flexible joints) or of the joint
    /// rate q̇ (rigid), `docs/model.md` §7; exactly zero without friction.
    pub fn friction_torque(&self, state: &PlantState) -> VectorJ {
        let rate = if self.config.flexible { state.theta_dot() } else { state.q_dot() };
        self.friction.torque(&rate)
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Link-side joint torque τ_J (flexible: spring and damper; rigid: `motor_torque`, which
    /// [`Plant::derivative`] passes net of friction).
    #[inline(always)]
    pub fn joint_torque(&self, state: &PlantState, motor_torque: &VectorJ) -> VectorJ {
        if self.config.flexible {
            self.config.elasticity.joint_torque(&state.theta(), &state.q(), &state.theta_dot(), &state.q_dot())
        } else {
            *motor_torque
        }
    }

    /// Whether [`Plant::step`] uses the joint springs' linear subsystem ([`Integrator::Rk4JointModes`],
    /// [`Integrator::Rk4ExponentialModes`] or [`Integrator::RosenbrockW`] with flexible joints), which needs H factored at the step's start; then the first stage
    /// starts from that factor too ([`Plant::starts_from_factor`]).
    pub fn uses_spring_modes(&self) -> bool {
        self.config.flexible
            && matches!(
                self.integrator,
                Integrator::Rk4JointModes | Integrator::Rk4ExponentialModes | Integrator::RosenbrockW
            )
    }

    /// Whether a free-floating factor handed over as [`StepStart::factored`] is used:
    /// the plant starts from the factor and its base floats (on a prescribed base its arm sees
    /// H_m, not a controller's H*).
    pub fn takes_free_floating_factor(&self) -> bool {
        self.starts_from_factor() && self.base == BaseMode::FreeFloating
    }

    /// Total energy: kinetic energy of the rigid bodies, plus motor kinetic and spring energy when
    /// joints are flexible, plus the potential of uniform gravity (−m g·c_sys) (J).
    pub fn energy(&mut self, state: &PlantState) -> f64 {
        self.fill_twists(state);
        let mut e = crate::dynamics::centroidal::kinetic_energy(&self.data);
        if self.config.flexible {
            e += self.config.elasticity.energy(&state.theta(), &state.q(), &state.theta_dot());
        }
        e - self.model.total_mass() * self.config.gravity.dot(&crate::dynamics::centroidal::center_of_mass(&self.data))
    }
}
