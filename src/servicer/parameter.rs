//! The loop's parameters as quantities: one [`Parameter`] per FMI parameter of the servicer,
//! in the order the FMU declares them, each declared here once with its length, its unit, its
//! tunability and the check the physics makes ([`Check`]). Errors name a parameter by its
//! variant ([`crate::error`]); the FMU's table reads the rest from it and names its variable.
//!
//! The checks of the lower layers (the plant's joints and friction, the payload, the
//! manoeuvre) name their own fields ([`ElasticityField`], [`FrictionField`], [`PayloadField`],
//! [`ManeuverField`], the plant's [`Setting`]); [`Parameter::of`] says which parameter each
//! is, so that the loop's errors name its parameters ([`Parameter::lift`]).

use crate::control::trajectory::ManeuverField;
use crate::error::{Domain, Quantity};
use crate::plant::flexible_joint::ElasticityField;
use crate::plant::friction::FrictionField;
use crate::plant::Setting;
use crate::robot::payload::PayloadField;
use crate::robot::NJ;

/// A parameter of the closed loop (the fields of [`super::ServicerParameters`]), in the order the
/// FMU declares them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Parameter {
    /// The control law ([`super::ControllerKind`]).
    Controller,
    /// Flexible or rigid joints.
    FlexibleJoints,
    /// Where the target comes from ([`super::TrajectoryMode`]).
    Trajectory,
    /// Controller sampling period T.
    ControlPeriod,
    /// Jacobian-transpose stiffness, [N/m ×3; N·m/rad ×3] (mixed units: the variable declares
    /// none, its description gives them).
    JtStiffness,
    /// Jacobian-transpose damping, [N·s/m ×3; N·m·s/rad ×3] (mixed units, as above).
    JtDamping,
    /// Inverse-dynamics stiffness per unit mass.
    IdStiffness,
    /// Inverse-dynamics damping per unit mass.
    IdDamping,
    /// Inverse-dynamics target-acceleration weight M (dimensionless).
    IdAccelerationWeight,
    /// D_n of the null-space damping torque.
    NullSpaceDamping,
    /// Joint stiffness K per joint.
    JointStiffness,
    /// Joint damping D per joint.
    JointDamping,
    /// Motor inertia B per joint.
    MotorInertia,
    /// Initial joint angles q0.
    InitialJointAngles,
    /// Uniform gravity, inertial.
    Gravity,
    /// The integration method ([`super::IntegratorChoice`]).
    Integrator,
    /// The integration step (0 = automatic).
    IntegrationStep,
    /// Start time of the built-in manoeuvre.
    ManeuverStart,
    /// Duration of the built-in manoeuvre.
    ManeuverDuration,
    /// Flange displacement of the built-in manoeuvre, inertial.
    ManeuverDisplacement,
    /// Flange rotation of the built-in manoeuvre about the inertial y axis.
    ManeuverRotation,
    /// Coulomb friction level F_c per joint.
    FrictionCoulomb,
    /// Viscous friction coefficient F_v per joint.
    FrictionViscous,
    /// Rate v_s of the tanh regularization of Coulomb friction.
    FrictionSmoothingVelocity,
    /// Free-floating or prescribed base ([`crate::plant::BaseMode`]).
    BaseMode,
    /// Scale of the gravity torque the Cartesian laws add.
    GravityCompensation,
    /// Initial base centre of mass, inertial.
    InitialBasePosition,
    /// Initial base attitude, quaternion (w, x, y, z).
    InitialBaseOrientation,
    /// Initial base centre-of-mass velocity, inertial.
    InitialBaseVelocity,
    /// Initial base angular velocity, inertial.
    InitialBaseAngularVelocity,
    /// Initial joint rates q̇0.
    InitialJointRates,
    /// Mass of the target once grasped.
    PayloadMass,
    /// Centre of mass of the target in the grasp frame.
    PayloadCentreOfMass,
    /// Inertia of the target about its centre of mass, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz].
    PayloadInertia,
    /// Clip the motor torque to the URDF's effort limits.
    TorqueSaturation,
    /// The joint torque controller on the motors of flexible joints.
    TorqueControl,
    /// The torque controller's shaped motor inertia B_θ per joint.
    TorqueControlInertia,
    /// The torque controller's injected joint damping D_θ per joint.
    TorqueControlDamping,
    /// The error guard's tolerance (0 = no guard).
    IntegrationTolerance,
}

/// What a parameter's values are: a real, an integer mode, or a flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    /// An integer naming an item of a mode ([`crate::mode::Mode`]).
    Mode,
    Flag,
}

/// The unit of a parameter's values, as an FMI variable writes it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// None: dimensionless, a mode, a flag, a quaternion, or mixed units that the description
    /// gives.
    None,
    /// One SI unit for every element.
    Si(&'static str),
    /// A joint quantity: its unit follows each joint's kind (revolute or prismatic).
    Joint(JointUnit),
}

/// The joint quantities whose unit depends on the joint's kind: rad or m, N·m or N, ….
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointUnit {
    Position,
    Rate,
    Torque,
    Stiffness,
    Damping,
    Inertia,
}

/// What the physics admits for a parameter ([`super::ServicerParameters::validate`]), besides
/// the range its FMI variable declares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Check {
    /// Every element in the domain.
    Values(Domain),
    /// Every element in the domain, and a condition, in the model's words.
    ValuesAnd(Domain, &'static str),
    /// The integer value of an item of its mode.
    Mode,
    /// A flag: either value.
    Flag,
    /// A condition of its own, in the model's words.
    Condition(&'static str),
}

impl Check {
    /// The domain of every element, where there is one.
    pub fn domain(self) -> Option<Domain> {
        match self {
            Check::Values(d) | Check::ValuesAnd(d, _) => Some(d),
            Check::Mode | Check::Flag | Check::Condition(_) => None,
        }
    }
}

/// How many elements: one (a scalar variable), one per joint, or a fixed number.
enum Size {
    Scalar,
    Joints,
    Elements(usize),
}

impl Parameter {
    pub const ALL: [Parameter; 39] = [
        Parameter::Controller,
        Parameter::FlexibleJoints,
        Parameter::Trajectory,
        Parameter::ControlPeriod,
        Parameter::JtStiffness,
        Parameter::JtDamping,
        Parameter::IdStiffness,
        Parameter::IdDamping,
        Parameter::IdAccelerationWeight,
        Parameter::NullSpaceDamping,
        Parameter::JointStiffness,
        Parameter::JointDamping,
        Parameter::MotorInertia,
        Parameter::InitialJointAngles,
        Parameter::Gravity,
        Parameter::Integrator,
        Parameter::IntegrationStep,
        Parameter::ManeuverStart,
        Parameter::ManeuverDuration,
        Parameter::ManeuverDisplacement,
        Parameter::ManeuverRotation,
        Parameter::FrictionCoulomb,
        Parameter::FrictionViscous,
        Parameter::FrictionSmoothingVelocity,
        Parameter::BaseMode,
        Parameter::GravityCompensation,
        Parameter::InitialBasePosition,
        Parameter::InitialBaseOrientation,
        Parameter::InitialBaseVelocity,
        Parameter::InitialBaseAngularVelocity,
        Parameter::InitialJointRates,
        Parameter::PayloadMass,
        Parameter::PayloadCentreOfMass,
        Parameter::PayloadInertia,
        Parameter::TorqueSaturation,
        Parameter::TorqueControl,
        Parameter::TorqueControlInertia,
        Parameter::TorqueControlDamping,
        Parameter::IntegrationTolerance,
    ];

    fn size(self) -> Size {
        use Parameter::*;
        match self {
            Controller
            | FlexibleJoints
            | Trajectory
            | ControlPeriod
            | NullSpaceDamping
            | Integrator
            | IntegrationStep
            | ManeuverStart
            | ManeuverDuration
            | ManeuverRotation
            | FrictionSmoothingVelocity
            | BaseMode
            | GravityCompensation
            | PayloadMass
            | TorqueSaturation
            | TorqueControl
            | IntegrationTolerance => Size::Scalar,
            JointStiffness | JointDamping | MotorInertia | InitialJointAngles | FrictionCoulomb | FrictionViscous
            | InitialJointRates | TorqueControlInertia | TorqueControlDamping => Size::Joints,
            Gravity
            | ManeuverDisplacement
            | InitialBasePosition
            | InitialBaseVelocity
            | InitialBaseAngularVelocity
            | PayloadCentreOfMass => Size::Elements(3),
            InitialBaseOrientation => Size::Elements(4),
            JtStiffness | JtDamping | IdStiffness | IdDamping | IdAccelerationWeight | PayloadInertia => {
                Size::Elements(6)
            }
        }
    }

    /// Number of elements (1 for a scalar; a quaternion as w, x, y, z).
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        match self.size() {
            Size::Scalar => 1,
            Size::Joints => NJ,
            Size::Elements(n) => n,
        }
    }

    /// Whether it is an array (its FMI variable `name[1..len]`), even of one element: the joint
    /// arrays of a one-joint arm are.
    pub fn is_array(self) -> bool {
        !matches!(self.size(), Size::Scalar)
    }

    /// Whether it may change between steps (the gains of both laws and the null-space damping);
    /// every other parameter is fixed once the loop runs.
    pub fn is_tunable(self) -> bool {
        use Parameter::*;
        matches!(self, JtStiffness | JtDamping | IdStiffness | IdDamping | IdAccelerationWeight | NullSpaceDamping)
    }

    /// What its values are.
    pub fn kind(self) -> Kind {
        use Parameter::*;
        match self {
            Controller | Trajectory | Integrator | BaseMode => Kind::Mode,
            FlexibleJoints | TorqueSaturation | TorqueControl => Kind::Flag,
            _ => Kind::Real,
        }
    }

    /// The unit of its values.
    pub fn unit(self) -> Unit {
        use Parameter::*;
        match self {
            Controller
            | FlexibleJoints
            | Trajectory
            | JtStiffness
            | JtDamping
            | IdAccelerationWeight
            | Integrator
            | BaseMode
            | GravityCompensation
            | InitialBaseOrientation
            | TorqueSaturation
            | TorqueControl
            | IntegrationTolerance => Unit::None,
            ControlPeriod | IntegrationStep | ManeuverStart | ManeuverDuration => Unit::Si("s"),
            IdStiffness => Unit::Si("1/s2"),
            IdDamping => Unit::Si("1/s"),
            NullSpaceDamping => Unit::Si("N.m.s/rad"),
            Gravity => Unit::Si("m/s2"),
            ManeuverDisplacement | InitialBasePosition | PayloadCentreOfMass => Unit::Si("m"),
            ManeuverRotation => Unit::Si("rad"),
            FrictionSmoothingVelocity | InitialBaseAngularVelocity => Unit::Si("rad/s"),
            InitialBaseVelocity => Unit::Si("m/s"),
            PayloadMass => Unit::Si("kg"),
            PayloadInertia => Unit::Si("kg.m2"),
            JointStiffness => Unit::Joint(JointUnit::Stiffness),
            JointDamping | FrictionViscous | TorqueControlDamping => Unit::Joint(JointUnit::Damping),
            MotorInertia | TorqueControlInertia => Unit::Joint(JointUnit::Inertia),
            InitialJointAngles => Unit::Joint(JointUnit::Position),
            InitialJointRates => Unit::Joint(JointUnit::Rate),
            FrictionCoulomb => Unit::Joint(JointUnit::Torque),
        }
    }

    /// The check the physics makes of its values.
    pub fn check(self) -> Check {
        use Parameter::*;
        match self {
            Controller | Trajectory | Integrator | BaseMode => Check::Mode,
            FlexibleJoints | TorqueSaturation | TorqueControl => Check::Flag,
            ControlPeriod => Check::Values(Domain::Positive),
            JtStiffness | JtDamping | IdStiffness | IdDamping | IdAccelerationWeight | NullSpaceDamping
            | GravityCompensation | IntegrationTolerance => Check::Values(Domain::NonNegative),
            JointStiffness => Check::Values(ElasticityField::Stiffness.domain()),
            JointDamping => Check::Values(ElasticityField::Damping.domain()),
            MotorInertia => Check::Values(ElasticityField::MotorInertia.domain()),
            TorqueControlInertia => Check::Values(ElasticityField::ShapedInertia.domain()),
            TorqueControlDamping => Check::Values(ElasticityField::TorqueDamping.domain()),
            FrictionCoulomb => Check::Values(FrictionField::Coulomb.domain()),
            FrictionViscous => Check::Values(FrictionField::Viscous.domain()),
            FrictionSmoothingVelocity => Check::Values(FrictionField::SmoothingVelocity.domain()),
            InitialJointAngles | Gravity | InitialJointRates | ManeuverStart | ManeuverDisplacement
            | ManeuverRotation | PayloadCentreOfMass => Check::Values(Domain::Finite),
            IntegrationStep => Check::ValuesAnd(
                Domain::NonNegative,
                "0 (automatic) or a divisor of the control period into at most 1000 steps",
            ),
            ManeuverDuration => Check::ValuesAnd(
                Domain::Positive,
                "with start + duration finite and finite peak accelerations (∝ 1/T²)",
            ),
            InitialBasePosition | InitialBaseVelocity | InitialBaseAngularVelocity => {
                Check::ValuesAnd(Domain::Finite, "zero with a prescribed base")
            }
            InitialBaseOrientation => {
                Check::Condition("a quaternion that can be normalized; the identity with a prescribed base")
            }
            PayloadMass => Check::Values(Domain::Positive),
            PayloadInertia => Check::Condition("finite, symmetric positive definite"),
        }
    }

    /// The parameter that `q` is, if it is one: a [`Parameter`] itself, or a field of a lower
    /// layer's check that a parameter sets (the plant's [`ElasticityField::Stiffness`] is
    /// [`Parameter::JointStiffness`]).
    pub fn of(q: &dyn Quantity) -> Option<Parameter> {
        if let Some(p) = q.downcast::<Parameter>() {
            return Some(p);
        }
        if let Some(f) = q.downcast::<ElasticityField>() {
            return Some(match f {
                ElasticityField::Stiffness => Parameter::JointStiffness,
                ElasticityField::Damping => Parameter::JointDamping,
                ElasticityField::MotorInertia => Parameter::MotorInertia,
                ElasticityField::ShapedInertia => Parameter::TorqueControlInertia,
                ElasticityField::TorqueDamping => Parameter::TorqueControlDamping,
            });
        }
        if let Some(f) = q.downcast::<FrictionField>() {
            return Some(match f {
                FrictionField::Coulomb => Parameter::FrictionCoulomb,
                FrictionField::Viscous => Parameter::FrictionViscous,
                FrictionField::SmoothingVelocity => Parameter::FrictionSmoothingVelocity,
            });
        }
        if let Some(f) = q.downcast::<PayloadField>() {
            return Some(match f {
                PayloadField::Mass => Parameter::PayloadMass,
                PayloadField::CentreOfMass => Parameter::PayloadCentreOfMass,
                PayloadField::Inertia => Parameter::PayloadInertia,
            });
        }
        if let Some(f) = q.downcast::<ManeuverField>() {
            return Some(match f {
                ManeuverField::Start => Parameter::ManeuverStart,
                ManeuverField::Duration => Parameter::ManeuverDuration,
                ManeuverField::Displacement => Parameter::ManeuverDisplacement,
                ManeuverField::Rotation => Parameter::ManeuverRotation,
            });
        }
        q.downcast::<Setting>().map(|s| match s {
            Setting::Gravity => Parameter::Gravity,
            Setting::IntegrationStep => Parameter::IntegrationStep,
        })
    }

    /// `q` as the loop's parameter where it is one (else `q`): for
    /// [`crate::Error::map_quantities`] on the errors of a lower layer's check.
    pub fn lift(q: &'static dyn Quantity) -> &'static dyn Quantity {
        Parameter::of(q).map_or(q, |p| p.to_static())
    }
}

impl Quantity for Parameter {
    /// In the model's words; a field of a lower layer's check reads the same as its parameter.
    fn words(&self) -> &'static str {
        use Parameter::*;
        match self {
            Controller => "controller",
            FlexibleJoints => "flexible joints",
            Trajectory => "trajectory",
            ControlPeriod => "control period",
            JtStiffness => "Jacobian-transpose stiffness",
            JtDamping => "Jacobian-transpose damping",
            IdStiffness => "inverse-dynamics stiffness",
            IdDamping => "inverse-dynamics damping",
            IdAccelerationWeight => "inverse-dynamics acceleration weight",
            NullSpaceDamping => "null-space damping",
            JointStiffness => ElasticityField::Stiffness.words(),
            JointDamping => ElasticityField::Damping.words(),
            MotorInertia => ElasticityField::MotorInertia.words(),
            InitialJointAngles => "initial joint angles",
            Gravity => Setting::Gravity.words(),
            Integrator => "integrator",
            IntegrationStep => Setting::IntegrationStep.words(),
            ManeuverStart => ManeuverField::Start.words(),
            ManeuverDuration => ManeuverField::Duration.words(),
            ManeuverDisplacement => ManeuverField::Displacement.words(),
            ManeuverRotation => ManeuverField::Rotation.words(),
            FrictionCoulomb => FrictionField::Coulomb.words(),
            FrictionViscous => FrictionField::Viscous.words(),
            FrictionSmoothingVelocity => FrictionField::SmoothingVelocity.words(),
            BaseMode => "base mode",
            GravityCompensation => "gravity-compensation scale",
            InitialBasePosition => "initial base position",
            InitialBaseOrientation => "initial base attitude",
            InitialBaseVelocity => "initial base velocity",
            InitialBaseAngularVelocity => "initial base angular velocity",
            InitialJointRates => "initial joint rates",
            PayloadMass => PayloadField::Mass.words(),
            PayloadCentreOfMass => PayloadField::CentreOfMass.words(),
            PayloadInertia => PayloadField::Inertia.words(),
            TorqueSaturation => "torque saturation",
            TorqueControl => "joint torque control",
            TorqueControlInertia => ElasticityField::ShapedInertia.words(),
            TorqueControlDamping => ElasticityField::TorqueDamping.words(),
            IntegrationTolerance => "integration tolerance",
        }
    }

    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Parameter; 39] = Parameter::ALL;
        &ALL[*self as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_are_listed_in_order_with_distinct_words() {
        for (i, p) in Parameter::ALL.iter().enumerate() {
            assert_eq!(*p as usize, i, "{p:?}");
            assert_eq!(Parameter::ALL.iter().filter(|q| q.words() == p.words()).count(), 1, "{p:?}");
            assert_eq!(Parameter::of(p.to_static()), Some(*p));
            assert!(p.kind() == Kind::Real || p.len() == 1, "{p:?}");
            assert!(p.kind() == Kind::Real || p.check().domain().is_none(), "{p:?}");
        }
        assert!(Parameter::IntegrationStep.check() != Check::Values(Domain::NonNegative));
        assert_eq!(super::super::MAX_SUBSTEPS, 1000, "the check of integrationStep says 1000");
    }

    /// A lower layer's field is the parameter that sets it, and reads the same.
    #[test]
    fn lower_fields_are_parameters() {
        for (field, p) in [
            (ElasticityField::Damping.to_static(), Parameter::JointDamping),
            (FrictionField::SmoothingVelocity.to_static(), Parameter::FrictionSmoothingVelocity),
            (PayloadField::Inertia.to_static(), Parameter::PayloadInertia),
            (ManeuverField::Displacement.to_static(), Parameter::ManeuverDisplacement),
            (Setting::IntegrationStep.to_static(), Parameter::IntegrationStep),
        ] {
            assert_eq!(Parameter::of(field), Some(p));
            assert_eq!(field.words(), p.words());
            assert!(Parameter::lift(field).is(p));
        }
    }
}
