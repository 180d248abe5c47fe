//! The parameters of the closed loop: their values ([`ServicerParameters::for_arm`] holds the
//! defaults, the one place they are written), the integration step they imply, and the checks
//! the model itself needs (finite, positive where the physics requires it, the step dividing the
//! control period). Each parameter is a [`Parameter`], which declares its length, unit,
//! tunability and check; names and ranges at the FMI boundary are the rows of the FMU adapter
//! (`src/models/`), whose start values are read from [`ServicerParameters::for_arm`]. Model and
//! conventions: `docs/model.md`.

use nalgebra::{Vector3, Vector6};

use super::{ControllerKind, IntegratorChoice, Parameter, TrajectoryMode};
use crate::control::trajectory::ManeuverParameters;
use crate::control::{ControlLaw, InverseDynamicsGains, JacobianTransposeGains};
use crate::error::{Domain, Error, Reason, Result};
use crate::mode::Mode;
use crate::plant::flexible_joint::{JointElasticity, TorqueControl};
use crate::plant::friction::JointFriction;
use crate::plant::{BaseMode, Integrator, PlantConfig};
use crate::robot::arm::Arm;
use crate::robot::{Payload, VectorJ, NJ};

/// The initial motion beyond q0 (`docs/model.md` §11): the base's pose and twist and the joint
/// rates. The motors start with the links (θ = q0, θ̇ = q̇0: the springs unloaded).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitialMotion {
    /// Base centre of mass (m, inertial).
    pub base_position: Vector3<f64>,
    /// Base attitude (w, x, y, z), base to inertial, as set (normalized on use).
    pub base_orientation: [f64; 4],
    /// Base centre-of-mass velocity (m/s, inertial).
    pub base_velocity: Vector3<f64>,
    /// Base angular velocity (rad/s, inertial).
    pub base_angular_velocity: Vector3<f64>,
    /// Joint rates q̇0 (rad/s or m/s).
    pub qd0: VectorJ,
}

impl Default for InitialMotion {
    /// The paper's start: the base at the origin, everything at rest.
    fn default() -> Self {
        InitialMotion {
            base_position: Vector3::zeros(),
            base_orientation: [1.0, 0.0, 0.0, 0.0],
            base_velocity: Vector3::zeros(),
            base_angular_velocity: Vector3::zeros(),
            qd0: VectorJ::zeros(),
        }
    }
}

impl InitialMotion {
    /// Whether the base starts where the paper's does: at the origin, level, at rest.
    pub fn base_is_default(&self) -> bool {
        let d = InitialMotion::default();
        InitialMotion { qd0: d.qd0, ..*self } == d
    }
}

/// The target that TumblingTarget's defaults describe, as a payload: its centre of mass is
/// −graspOffset from the grasp frame (docs/model.md §11).
pub const DEFAULT_PAYLOAD: Payload = Payload {
    mass: 30.0,
    com: Vector3::new(0.5, 0.0, -0.2),
    inertia: nalgebra::Matrix3::new(1.2, 0.0, 0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 0.9),
};

/// Every parameter of the closed loop (one field or two per [`Parameter`]), and the arm's
/// joint-mode step. The values of [`ServicerParameters::for_arm`] are the FMU's start values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServicerParameters {
    pub controller: ControllerKind,
    pub flexible_joints: bool,
    pub trajectory: TrajectoryMode,
    /// Controller sampling period T (s).
    pub control_period: f64,
    pub jt: JacobianTransposeGains,
    pub id: InverseDynamicsGains,
    /// D_n of Γ = −D_n q̇ (N·m·s/rad).
    pub null_space_damping: f64,
    pub elasticity: JointElasticity,
    /// Initial joint angles (rad).
    pub q0: VectorJ,
    /// Uniform gravity (m/s², inertial).
    pub gravity: Vector3<f64>,
    /// The plant's integration method.
    pub integrator: IntegratorChoice,
    /// Integration step (s), a divisor of the control period; 0 = automatic
    /// ([`ServicerParameters::effective_integration_step`]).
    pub integration_step: f64,
    /// The error guard's tolerance of [`IntegratorChoice::Rk4ExponentialModes`]: the local error
    /// estimate of each integration step, rad and rad/s on the joints' rows (`docs/model.md`
    /// §3, *The error guard*); 0 turns the guard off.
    pub integration_tolerance: f64,
    pub maneuver: ManeuverParameters,
    /// Joint friction (`docs/model.md` §7); zero by default.
    pub friction: JointFriction,
    /// Free-floating (default) or prescribed base (`docs/model.md` §8).
    pub base: BaseMode,
    /// Scale of the gravity torque the Cartesian laws add (1 = exact; `docs/model.md` §8).
    pub gravity_compensation: f64,
    /// The base's initial pose and twist and the joints' initial rates (`docs/model.md` §11).
    pub initial: InitialMotion,
    /// The target as a payload once grasped (`docs/model.md` §11).
    pub payload: Payload,
    /// Clip the motor torque to the URDF's `<limit effort>` (joints that give one).
    pub torque_saturation: bool,
    /// The joint torque controller on the motors of flexible joints (`docs/model.md` §3).
    pub torque_control: bool,
    /// Its shaped inertia and damping (used when `torque_control`).
    pub torque_controller: TorqueControl,
    /// The longest integration step that resolves the joint modes of the arm's default joints
    /// ([`Arm::joint_mode_step`]): the automatic step with flexible joints is at most this. Not
    /// a parameter of the FMU: it comes with the arm, like the defaults.
    pub joint_mode_step: f64,
    /// The same with the joint torque controller on ([`Arm::torque_control_step`]).
    pub torque_control_step: f64,
}

/// Automatic integration steps (`integrationStep = 0`, see
/// [`ServicerParameters::effective_integration_step`]). Halving them changes every output of the
/// default 12 s run by less than the 1e-8 of `docs/model.md` §3 (tests
/// `automatic_integration_step_is_converged`, `tests/integrators.rs`).
pub const AUTO_STEP: f64 = 1e-3;
pub const AUTO_STEP_RK4_FLEXIBLE: f64 = 5e-4;
/// With friction on flexible joints the automatic step is at most this fraction of the
/// fastest friction time constant min_i B_i / (F_c,i/v_s + F_v,i) (`docs/model.md` §7): the
/// measured bound for halving the step to change every output of the default 12 s run by
/// < 1e-8 (F_c = 1 N·m at v_s = 0.01 rad/s needs 0.25 ms, at 3 N·m 0.125 ms).
pub const FRICTION_STEP_FRACTION: f64 = 0.25;
/// At most this many integration steps per control period (bounds the work of one period).
pub const MAX_SUBSTEPS: u64 = 1000;
/// The error guard's default tolerance (`docs/model.md` §3, *The error guard*): the largest
/// estimate of the default 12 s runs and of the paper's scenarios with
/// [`IntegratorChoice::Rk4ExponentialModes`] is far below it, so they take no extra substep.
pub const DEFAULT_INTEGRATION_TOLERANCE: f64 = 1e-9;

impl ServicerParameters {
    /// The paper's controller on `arm` with the arm's defaults (for the shipped arm the paper's
    /// gains, §4 and its tables, and assumed joint stiffness, damping and motor inertia,
    /// `docs/model.md` §1). This build's arm is [`crate::robot::arm::ARM`]; the parameters are
    /// for an arm of [`NJ`] joints.
    pub fn for_arm(arm: &Arm) -> Self {
        let joints = |a: &[f64; crate::robot::NJ]| VectorJ::from_column_slice(a);
        let six = |a: &[f64; 6]| Vector6::from_column_slice(a);
        ServicerParameters {
            // An arm of fewer than 6 joints cannot hold the 6-dof task of the Cartesian laws.
            controller: if NJ < 6 { ControllerKind::External } else { ControllerKind::JacobianTranspose },
            flexible_joints: true,
            trajectory: TrajectoryMode::BuiltIn,
            control_period: 1e-3,
            jt: JacobianTransposeGains { kp: six(&arm.jt_kp), kd: six(&arm.jt_kd) },
            id: InverseDynamicsGains { kp: six(&arm.id_kp), kd: six(&arm.id_kd), m: six(&arm.id_m) },
            null_space_damping: arm.null_space_damping,
            elasticity: JointElasticity {
                stiffness: joints(&arm.stiffness),
                damping: joints(&arm.damping),
                motor_inertia: joints(&arm.motor_inertia),
            },
            q0: joints(&arm.q0),
            gravity: Vector3::zeros(),
            integrator: IntegratorChoice::Automatic,
            integration_step: 0.0,
            integration_tolerance: DEFAULT_INTEGRATION_TOLERANCE,
            maneuver: ManeuverParameters {
                start: arm.maneuver_start,
                duration: arm.maneuver_duration,
                displacement: Vector3::from_column_slice(&arm.maneuver_displacement),
                rotation: arm.maneuver_rotation,
            },
            friction: JointFriction {
                coulomb: joints(&arm.coulomb),
                viscous: joints(&arm.viscous),
                ..JointFriction::none()
            },
            base: BaseMode::FreeFloating,
            gravity_compensation: 1.0,
            initial: InitialMotion::default(),
            payload: DEFAULT_PAYLOAD,
            torque_saturation: false,
            torque_control: arm.torque_control,
            torque_controller: TorqueControl {
                shaped_inertia: joints(&arm.shaped_inertia),
                damping: joints(&arm.torque_damping),
            },
            joint_mode_step: arm.joint_mode_step,
            torque_control_step: arm.torque_control_step,
        }
    }

    /// The plant these parameters describe (joints, elasticity, gravity).
    pub fn plant_config(&self) -> PlantConfig {
        PlantConfig {
            flexible: self.flexible_joints,
            elasticity: self.elasticity,
            gravity: self.gravity,
            torque_control: (self.flexible_joints && self.torque_control).then_some(self.torque_controller),
        }
    }

    /// Whether the motors run the joint torque controller: flexible joints with `torque_control`.
    pub fn torque_controlled(&self) -> bool {
        self.flexible_joints && self.torque_control
    }

    /// The control law selected by `controller`, with its gains.
    pub fn control_law(&self) -> ControlLaw {
        match self.controller {
            ControllerKind::External => ControlLaw::External,
            ControllerKind::JacobianTranspose => ControlLaw::JacobianTranspose(self.jt),
            ControllerKind::InverseDynamics => ControlLaw::InverseDynamics(self.id),
        }
    }

    /// The integration method actually used: the one asked for, or with `integrator = 0` the
    /// cheapest that meets the accuracy criterion at its automatic step
    /// ([`Self::effective_integration_step`]).
    pub fn effective_integrator(&self) -> Integrator {
        match self.integrator {
            IntegratorChoice::Rk4 => Integrator::Rk4,
            IntegratorChoice::Rk5 => Integrator::Rk5,
            IntegratorChoice::Rk4FiveStage => Integrator::Rk4FiveStage,
            IntegratorChoice::Rk4JointModes => Integrator::Rk4JointModes,
            IntegratorChoice::Rk4ExponentialModes => Integrator::Rk4ExponentialModes,
            IntegratorChoice::RosenbrockW => Integrator::RosenbrockW,
            IntegratorChoice::Automatic => {
                // docs/model.md §3, *The automatic choice*: the linearly implicit method where
                // the explicit choice's step is shorter than its own (the arm's joint modes or
                // its torque controller bound that step; 1.16–1.26× the rigid period against
                // 1.9–8.8× on the test arms), the explicit choice elsewhere.
                let explicit = self.explicit_automatic();
                if self.flexible_joints && self.step_of(Integrator::RosenbrockW) > self.step_of(explicit) {
                    Integrator::RosenbrockW
                } else {
                    explicit
                }
            }
        }
    }

    /// The explicit automatic choice: RK4 at 1 ms (4 evaluations) where it meets the accuracy
    /// criterion; else RK4 with the joint-mode term at 1 ms (4 and the term), cheaper than the
    /// five-stage RK4 at 1 ms (5), RK5 at 1 ms (6) or RK4 at 0.5 ms (8). The joint-mode term
    /// models the passive joint: with the torque controller, RK4. (The automatic choice before
    /// the linearly implicit method: the accuracy gate's reference is RK4 at 1/20 of its step.)
    pub fn explicit_automatic(&self) -> Integrator {
        if self.torque_controlled() {
            return Integrator::Rk4;
        }
        match self.rk4_step() {
            AUTO_STEP => Integrator::Rk4,
            _ => Integrator::Rk4JointModes,
        }
    }

    /// The largest step (a divisor of 1 ms) at which RK4 meets the accuracy criterion of
    /// `docs/model.md` §3 in the default runs (`tests/integrators.rs`): 1 ms with rigid joints
    /// (≤ 5e-12), 0.5 ms with flexible joints (at 1 ms `baseWrench` changes by 1.5e-8 N under the
    /// Jacobian transpose and `tauJoint` by 2.4e-8 N·m under inverse dynamics).
    fn rk4_step(&self) -> f64 {
        if self.flexible_joints {
            AUTO_STEP_RK4_FLEXIBLE
        } else {
            AUTO_STEP
        }
    }

    /// The integration step actually used: `integrationStep`, or with 0 the automatic step of
    /// the method (RK5: 1 ms; RK4: `Self::rk4_step`), never longer than the control period.
    pub fn effective_integration_step(&self) -> f64 {
        if self.integration_step > 0.0 {
            return self.integration_step;
        }
        self.step_of(self.effective_integrator())
    }

    /// The automatic step of `integrator`: its own (RK4: `Self::rk4_step`, the others 1 ms),
    /// never longer than the control period, and with flexible joints within the bounds of the
    /// arm's joint modes and of friction that the method must resolve.
    pub fn step_of(&self, integrator: Integrator) -> f64 {
        let auto = match integrator {
            Integrator::Rk4 => self.rk4_step(),
            Integrator::Rk5
            | Integrator::Rk4FiveStage
            | Integrator::Rk4JointModes
            | Integrator::Rk4ExponentialModes
            | Integrator::RosenbrockW => AUTO_STEP,
        };
        // Never longer than the control period.
        let auto = auto.min(self.control_period);
        if !self.flexible_joints {
            return auto;
        }
        // The arm's default joint modes (docs/arms.md): 1 ms for the shipped arm, passive. The
        // exponential joint-mode term integrates them exactly whatever their frequency.
        let mut bound = match integrator {
            // The linearly implicit method damps every decaying mode whatever its rate.
            Integrator::Rk4ExponentialModes | Integrator::RosenbrockW => f64::INFINITY,
            _ if self.torque_controlled() => self.torque_control_step,
            _ => self.joint_mode_step,
        };
        // docs/model.md §7: friction on the motors adds the rate constant (F_c/v_s + F_v)/B,
        // which the step resolves, as a divisor of the period. With rigid joints that rate
        // depends on the configuration's joint-space inertia: the loop warns instead.
        if self.friction.is_active() {
            let slope = self.friction.max_slope().component_div(&self.elasticity.motor_inertia).max();
            bound = bound.min(FRICTION_STEP_FRACTION / slope);
        }
        if bound >= auto {
            auto
        } else {
            let n = (self.control_period / bound).ceil().min(MAX_SUBSTEPS as f64);
            self.control_period / n
        }
    }

    /// Number of integration steps per control period (1 ..= [`MAX_SUBSTEPS`]).
    pub fn substeps(&self) -> Result<u64> {
        let h = self.effective_integration_step();
        let n = (self.control_period / h).round();
        let period = self.control_period;
        if !(n >= 1.0) || ((n * h - period).abs() > 1e-9 * period) {
            let reason = Reason::new("must divide ")
                .mention(Parameter::ControlPeriod)
                .then(format!(" = {period} s into a whole number of steps"));
            return Err(Error::invalid(Parameter::IntegrationStep, h, reason));
        }
        if n > MAX_SUBSTEPS as f64 {
            let reason = Reason::new("divides ").mention(Parameter::ControlPeriod).then(format!(
                " = {period} s into {n} steps, more than the {MAX_SUBSTEPS} allowed (bounded work per period)"
            ));
            return Err(Error::invalid(Parameter::IntegrationStep, h, reason));
        }
        Ok(n as u64)
    }

    /// Checks what the model needs: every real value in the domain of its [`Parameter::check`]
    /// (finite, the period and the step positive, the gains non-negative), the joints', friction's,
    /// payload's and manoeuvre's own checks (their errors name the parameters), and a step that
    /// divides the period. The FMU's rows add their ranges at the boundary.
    pub fn validate(&self) -> Result<()> {
        self.check().map_err(|e| e.map_quantities(Parameter::lift))
    }

    fn check(&self) -> Result<()> {
        use Parameter as P;
        if NJ < 6 && self.controller != ControllerKind::External {
            return Err(Error::invalid(
                P::Controller,
                self.controller as i32,
                format!(
                    "the Cartesian laws (1, 2) need the 6-dof task of the flange and this arm has {NJ} joints: \
                     use 0 ({})",
                    ControllerKind::External.name()
                ),
            ));
        }
        let initial = &self.initial;
        let values: [(Parameter, &[f64]); 15] = [
            (P::ControlPeriod, core::slice::from_ref(&self.control_period)),
            (P::JtStiffness, self.jt.kp.as_slice()),
            (P::JtDamping, self.jt.kd.as_slice()),
            (P::IdStiffness, self.id.kp.as_slice()),
            (P::IdDamping, self.id.kd.as_slice()),
            (P::IdAccelerationWeight, self.id.m.as_slice()),
            (P::NullSpaceDamping, core::slice::from_ref(&self.null_space_damping)),
            (P::IntegrationStep, core::slice::from_ref(&self.integration_step)),
            (P::IntegrationTolerance, core::slice::from_ref(&self.integration_tolerance)),
            (P::GravityCompensation, core::slice::from_ref(&self.gravity_compensation)),
            (P::InitialJointAngles, self.q0.as_slice()),
            (P::InitialBasePosition, initial.base_position.as_slice()),
            (P::InitialBaseVelocity, initial.base_velocity.as_slice()),
            (P::InitialBaseAngularVelocity, initial.base_angular_velocity.as_slice()),
            (P::InitialJointRates, initial.qd0.as_slice()),
        ];
        for (p, v) in values {
            let domain = p.check().domain().unwrap_or(Domain::Finite);
            if p.is_array() {
                domain.check_each(p, v)?;
            } else {
                domain.check(p, v[0])?;
            }
        }
        let [w, x, y, z] = initial.base_orientation;
        crate::control::unit_quaternion_from_wxyz(initial.base_orientation)
            .map_err(|e| Error::invalid(P::InitialBaseOrientation, format!("({w}, {x}, {y}, {z})"), e.to_string()))?;
        match self.base {
            BaseMode::Prescribed if !initial.base_is_default() => {
                let d = InitialMotion::default();
                let p = if initial.base_position != d.base_position {
                    P::InitialBasePosition
                } else if initial.base_orientation != d.base_orientation {
                    P::InitialBaseOrientation
                } else if initial.base_velocity != d.base_velocity {
                    P::InitialBaseVelocity
                } else {
                    P::InitialBaseAngularVelocity
                };
                return Err(Error::invalid(
                    p,
                    "a value other than its default",
                    "with a prescribed base the base follows the baseMotion.* inputs: its initial pose and twist \
                     keep their defaults (origin, identity, at rest)",
                ));
            }
            BaseMode::Prescribed | BaseMode::FreeFloating => {}
        }
        self.payload.validate()?;
        Domain::Finite.check_each(P::Gravity, self.gravity.as_slice())?;
        self.elasticity.validate()?;
        self.torque_controller.validate()?;
        if self.torque_controlled() && self.integrator == IntegratorChoice::Rk4JointModes {
            return Err(Error::invalid(
                P::Integrator,
                self.integrator as i32,
                Reason::new("its joint-mode term is that of the passive joint; with ")
                    .mention(P::TorqueControl)
                    .then(" use 0 (automatic), 1, 2, 3 or 5"),
            ));
        }
        self.maneuver.validate()?;
        self.friction.validate()?;
        self.substeps()?;
        Ok(())
    }

    /// Whether parameter `p` has the same value in `self` and `other`, bit for bit (so that −0.0
    /// and 0.0 differ, as they may in results).
    pub fn same(&self, other: &Self, p: Parameter) -> bool {
        fn bits(a: &[f64], b: &[f64]) -> bool {
            a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        }
        fn one(a: f64, b: f64) -> bool {
            a.to_bits() == b.to_bits()
        }
        let (a, b) = (self, other);
        let (i, j) = (&a.initial, &b.initial);
        use Parameter::*;
        match p {
            Controller => a.controller == b.controller,
            FlexibleJoints => a.flexible_joints == b.flexible_joints,
            Trajectory => a.trajectory == b.trajectory,
            ControlPeriod => one(a.control_period, b.control_period),
            JtStiffness => bits(a.jt.kp.as_slice(), b.jt.kp.as_slice()),
            JtDamping => bits(a.jt.kd.as_slice(), b.jt.kd.as_slice()),
            IdStiffness => bits(a.id.kp.as_slice(), b.id.kp.as_slice()),
            IdDamping => bits(a.id.kd.as_slice(), b.id.kd.as_slice()),
            IdAccelerationWeight => bits(a.id.m.as_slice(), b.id.m.as_slice()),
            NullSpaceDamping => one(a.null_space_damping, b.null_space_damping),
            JointStiffness => bits(a.elasticity.stiffness.as_slice(), b.elasticity.stiffness.as_slice()),
            JointDamping => bits(a.elasticity.damping.as_slice(), b.elasticity.damping.as_slice()),
            MotorInertia => bits(a.elasticity.motor_inertia.as_slice(), b.elasticity.motor_inertia.as_slice()),
            InitialJointAngles => bits(a.q0.as_slice(), b.q0.as_slice()),
            Gravity => bits(a.gravity.as_slice(), b.gravity.as_slice()),
            Integrator => a.integrator == b.integrator,
            IntegrationStep => one(a.integration_step, b.integration_step),
            ManeuverStart => one(a.maneuver.start, b.maneuver.start),
            ManeuverDuration => one(a.maneuver.duration, b.maneuver.duration),
            ManeuverDisplacement => bits(a.maneuver.displacement.as_slice(), b.maneuver.displacement.as_slice()),
            ManeuverRotation => one(a.maneuver.rotation, b.maneuver.rotation),
            FrictionCoulomb => bits(a.friction.coulomb.as_slice(), b.friction.coulomb.as_slice()),
            FrictionViscous => bits(a.friction.viscous.as_slice(), b.friction.viscous.as_slice()),
            FrictionSmoothingVelocity => one(a.friction.smoothing_velocity, b.friction.smoothing_velocity),
            BaseMode => a.base == b.base,
            GravityCompensation => one(a.gravity_compensation, b.gravity_compensation),
            InitialBasePosition => bits(i.base_position.as_slice(), j.base_position.as_slice()),
            InitialBaseOrientation => bits(&i.base_orientation, &j.base_orientation),
            InitialBaseVelocity => bits(i.base_velocity.as_slice(), j.base_velocity.as_slice()),
            InitialBaseAngularVelocity => bits(i.base_angular_velocity.as_slice(), j.base_angular_velocity.as_slice()),
            InitialJointRates => bits(i.qd0.as_slice(), j.qd0.as_slice()),
            PayloadMass => one(a.payload.mass, b.payload.mass),
            PayloadCentreOfMass => bits(a.payload.com.as_slice(), b.payload.com.as_slice()),
            PayloadInertia => bits(a.payload.inertia.as_slice(), b.payload.inertia.as_slice()),
            TorqueSaturation => a.torque_saturation == b.torque_saturation,
            TorqueControl => a.torque_control == b.torque_control,
            TorqueControlInertia => {
                bits(a.torque_controller.shaped_inertia.as_slice(), b.torque_controller.shaped_inertia.as_slice())
            }
            TorqueControlDamping => {
                bits(a.torque_controller.damping.as_slice(), b.torque_controller.damping.as_slice())
            }
            IntegrationTolerance => one(a.integration_tolerance, b.integration_tolerance),
        }
    }

    /// The first parameter that is not tunable ([`Parameter::is_tunable`]) and differs between
    /// `self` and `other` ([`Self::same`]), if any.
    pub fn changes_fixed(&self, other: &Self) -> Option<Parameter> {
        Parameter::ALL.into_iter().find(|&p| !p.is_tunable() && !self.same(other, p))
    }
}
