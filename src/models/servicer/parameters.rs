//! The servicer's parameters at the FMI boundary: one row each over [`ServicerParameters`], one
//! per [`Parameter`] and in its order. Each parameter's name is written once
//! ([`parameter_name`]); its length, unit and tunability, and for a mode its range and items,
//! are read from the enum; the row adds the range of its variable and the description. Start
//! values are read from [`ServicerParameters::for_arm`]; ranges are physical bounds, enforced
//! when a value is set and when a state is restored.

use crate::fmu::variables::Var;
use crate::mode::{self, Mode};
use crate::models::joint_units;
use crate::robot::arm::ARM;
use crate::servicer::{Parameter, ServicerParameters, Unit};

type S = ServicerParameters;
use Parameter as P;

/// The variable of each parameter: the one place its FMI name is written.
pub(crate) const fn parameter_name(p: Parameter) -> &'static str {
    match p {
        P::Controller => "controller",
        P::FlexibleJoints => "flexibleJoints",
        P::Trajectory => "trajectory",
        P::ControlPeriod => "controlPeriod",
        P::JtStiffness => "jt.Kp",
        P::JtDamping => "jt.Kd",
        P::IdStiffness => "id.Kp",
        P::IdDamping => "id.Kd",
        P::IdAccelerationWeight => "id.M",
        P::NullSpaceDamping => "nullSpaceDamping",
        P::JointStiffness => "joint.stiffness",
        P::JointDamping => "joint.damping",
        P::MotorInertia => "motor.inertia",
        P::InitialJointAngles => "q0",
        P::Gravity => "gravity",
        P::Integrator => "integrator",
        P::IntegrationStep => "integrationStep",
        P::ManeuverStart => "maneuver.start",
        P::ManeuverDuration => "maneuver.duration",
        P::ManeuverDisplacement => "maneuver.displacement",
        P::ManeuverRotation => "maneuver.rotation",
        P::FrictionCoulomb => "friction.coulomb",
        P::FrictionViscous => "friction.viscous",
        P::FrictionSmoothingVelocity => "friction.smoothingVelocity",
        P::BaseMode => "baseMode",
        P::GravityCompensation => "gravityCompensation",
        P::InitialBasePosition => "base0.position",
        P::InitialBaseOrientation => "base0.orientation",
        P::InitialBaseVelocity => "base0.velocity",
        P::InitialBaseAngularVelocity => "base0.angularVelocity",
        P::InitialJointRates => "qd0",
        P::PayloadMass => "payload.mass",
        P::PayloadCentreOfMass => "payload.com",
        P::PayloadInertia => "payload.inertia",
        P::TorqueSaturation => "torqueSaturation",
        P::TorqueControl => "jointTorqueControl",
        P::TorqueControlInertia => "torqueControl.motorInertia",
        P::TorqueControlDamping => "torqueControl.damping",
        P::IntegrationTolerance => "integrationTolerance",
    }
}

/// The first of the capture's parameters (`docs/model.md` §11), declared after the outputs so
/// that the value references of the variables before them stay what they were.
const FIRST_CAPTURE_PARAMETER: Parameter = Parameter::InitialBasePosition;

/// The rows of `parameters` (in [`Parameter::ALL`]'s order) with their start values.
fn rows(parameters: &[Parameter]) -> Vec<Var<S>> {
    let default = ServicerParameters::for_arm(&ARM);
    parameters.iter().map(|&p| row(p).starts_from(&default)).collect()
}

/// Every parameter of the closed loop before the outputs.
pub fn parameter_table() -> Vec<Var<ServicerParameters>> {
    rows(&Parameter::ALL[..FIRST_CAPTURE_PARAMETER as usize])
}

/// The first of the joint torque controller's parameters (`docs/model.md` §3), declared last so
/// that the value references of every variable before them stay what they were.
const FIRST_TORQUE_CONTROL_PARAMETER: Parameter = Parameter::TorqueControl;

/// The parameters of the capture (`docs/model.md` §11): the initial motion, the payload and the
/// torque saturation.
pub fn capture_parameter_table() -> Vec<Var<ServicerParameters>> {
    rows(&Parameter::ALL[FIRST_CAPTURE_PARAMETER as usize..FIRST_TORQUE_CONTROL_PARAMETER as usize])
}

/// The error guard's tolerance (`docs/model.md` §3, *The error guard*), declared after the
/// replay's outputs so that no value reference before it moves.
const FIRST_GUARD_PARAMETER: Parameter = Parameter::IntegrationTolerance;

/// The parameters of the joint torque controller (`docs/model.md` §3).
pub fn torque_control_parameter_table() -> Vec<Var<ServicerParameters>> {
    rows(&Parameter::ALL[FIRST_TORQUE_CONTROL_PARAMETER as usize..FIRST_GUARD_PARAMETER as usize])
}

/// The error guard's parameter: the last variable of the table.
pub fn guard_parameter_table() -> Vec<Var<ServicerParameters>> {
    rows(&Parameter::ALL[FIRST_GUARD_PARAMETER as usize..])
}

/// The variable of `p` as the enum declares it: its name, variability, length and unit.
fn declared(p: Parameter, var: Var<S>) -> Var<S> {
    let var = if p.is_tunable() { var.tunable() } else { var.fixed() };
    let var = if p.is_array() { var.array(p.len()) } else { var };
    match p.unit() {
        Unit::None => var,
        Unit::Si(unit) => var.unit(unit),
        Unit::Joint(unit) => var.units(joint_units::of(unit)),
    }
}

/// A Real parameter, element `i` read by `get` and written by `set`.
fn real(
    p: Parameter,
    get: impl Fn(&S, usize) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut S, usize, f64) + Send + Sync + 'static,
) -> Var<S> {
    declared(p, Var::real(parameter_name(p), get).set_real(set))
}

/// An Integer parameter naming an item of the mode `K`: its range is `K`'s values, a value that
/// names no item is refused naming them.
fn mode<K: Mode + Send + Sync>(p: Parameter, get: fn(&S) -> K, set: fn(&mut S, K)) -> Var<S> {
    let var = Var::integer(parameter_name(p), move |m: &S, _| get(m).value()).try_set_integer(move |m, _, v| {
        let item = K::try_from(v).map_err(|_| unknown_mode::<K>(p, v))?;
        set(m, item);
        Ok(())
    });
    let items: Vec<(&'static str, i32)> = K::ALL.iter().map(|k| (k.name(), k.value())).collect();
    declared(p, var).range(0.0, f64::from(mode::max_value::<K>())).enumeration(mode::type_name::<K>(), &items)
}

/// The message refusing `v`, which names no item of the mode `K`, for parameter `p`.
fn unknown_mode<K: Mode>(p: Parameter, v: i32) -> String {
    super::message(&crate::Error::invalid(p, v, format!("expected {}", mode::choices::<K>())))
}

/// A Boolean parameter.
fn flag(p: Parameter, get: fn(&S) -> bool, set: fn(&mut S, bool)) -> Var<S> {
    declared(p, Var::boolean(parameter_name(p), move |m: &S, _| get(m)).set_boolean(move |m, _, v| set(m, v)))
}

/// The row of `p`: how its variable reads and writes the parameters, its range and its
/// description.
fn row(p: Parameter) -> Var<S> {
    match p {
        P::Controller => mode(p, |m: &S| m.controller, |m, k| m.controller = k)
            .describe("0: external torques tauCommand; 1: generalized Jacobian transpose (eq. 8-11); 2: inverse-dynamics linearization (eq. 12-16)"),
        P::FlexibleJoints => flag(p, |m: &S| m.flexible_joints, |m, v| m.flexible_joints = v)
            .describe("Flexible joints (motor inertia, joint stiffness and damping) or rigid joints"),
        P::Trajectory => mode(p, |m: &S| m.trajectory, |m, k| m.trajectory = k)
            .describe("0: the target comes from the target.* inputs; 1: built-in quintic manoeuvre from the initial flange pose"),
        P::ControlPeriod => real(p, |m: &S, _| m.control_period, |m, _, v| m.control_period = v).range(1e-5, 1.0)
            .describe("Sampling period of the controller (zero-order hold between samples)"),
        P::JtStiffness => real(p, |m: &S, i| m.jt.kp[i], |m, i, v| m.jt.kp[i] = v).min(0.0)
            .describe("Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)"),
        P::JtDamping => real(p, |m: &S, i| m.jt.kd[i], |m, i, v| m.jt.kd[i] = v).min(0.0)
            .describe("Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)"),
        P::IdStiffness => real(p, |m: &S, i| m.id.kp[i], |m, i, v| m.id.kp[i] = v).min(0.0)
            .describe("Inverse-dynamics stiffness per unit mass (eq. 15; the paper's table value)"),
        P::IdDamping => real(p, |m: &S, i| m.id.kd[i], |m, i, v| m.id.kd[i] = v).min(0.0)
            .describe("Inverse-dynamics damping per unit mass (eq. 15; the paper's table value)"),
        P::IdAccelerationWeight => real(p, |m: &S, i| m.id.m[i], |m, i, v| m.id.m[i] = v).min(0.0)
            .describe("Inverse-dynamics target-acceleration weight M (eq. 15)"),
        P::NullSpaceDamping => real(p, |m: &S, _| m.null_space_damping, |m, _, v| m.null_space_damping = v).min(0.0)
            .describe("D_n of the null-space damping torque Gamma = -D_n qd (eq. 8)"),
        P::JointStiffness => real(p, |m: &S, i| m.elasticity.stiffness[i], |m, i, v| m.elasticity.stiffness[i] = v).range(1.0, 1e10)
            .describe("Joint stiffness K of the flexible joints (assumed values: the paper gives none)"),
        P::JointDamping => real(p, |m: &S, i| m.elasticity.damping[i], |m, i, v| m.elasticity.damping[i] = v).range(0.0, 1e6)
            .describe("Joint damping D of the flexible joints (assumed values)"),
        P::MotorInertia => real(p, |m: &S, i| m.elasticity.motor_inertia[i], |m, i, v| m.elasticity.motor_inertia[i] = v).range(1e-6, 1e3)
            .describe("Motor inertia B of the flexible joints, link side (assumed values)"),
        P::InitialJointAngles => real(p, |m: &S, i| m.q0[i], |m, i, v| m.q0[i] = v).range(-100.0, 100.0)
            .describe("Initial joint angles (motors start at the same angles, everything at rest)"),
        P::Gravity => real(p, |m: &S, i| m.gravity[i], |m, i, v| m.gravity[i] = v).range(-100.0, 100.0)
            .describe("Uniform gravity in the inertial frame (0 in orbit)"),
        P::Integrator => mode(p, |m: &S| m.integrator, |m, k| m.integrator = k)
            .describe("Plant integration method: 0 automatic (RK4 at 1 ms with rigid joints; with flexible joints RK4 with the joint-mode term at 1 ms, or 6 at 1 ms where that needs a shorter step), 1 RK4 (the reference), 2 RK5, 3 five-stage RK4, 4 RK4 with the fifth-order term of the linearized joint modes, 5 RK4 with their whole exponential and the error guard of integrationTolerance, 6 the linearly implicit Rosenbrock-W method ROS34PW2 on them (docs/model.md section 3)"),
        P::IntegrationStep => real(p, |m: &S, _| m.integration_step, |m, _, v| m.integration_step = v).range(0.0, 1.0)
            .describe("Integration step, a divisor of controlPeriod into at most 1000 steps; 0 = automatic (1 ms; 0.5 ms for RK4 with flexible joints; shorter with friction on flexible joints: docs/model.md section 7)"),
        P::ManeuverStart => real(p, |m: &S, _| m.maneuver.start, |m, _, v| m.maneuver.start = v).range(0.0, 1e9)
            .describe("Start time of the built-in manoeuvre"),
        P::ManeuverDuration => real(p, |m: &S, _| m.maneuver.duration, |m, _, v| m.maneuver.duration = v).range(1e-3, 1e9)
            .describe("Duration of the built-in rest-to-rest quintic manoeuvre"),
        P::ManeuverDisplacement => real(p, |m: &S, i| m.maneuver.displacement[i], |m, i, v| m.maneuver.displacement[i] = v).range(-10.0, 10.0)
            .describe("Flange displacement of the built-in manoeuvre, inertial frame"),
        P::ManeuverRotation => real(p, |m: &S, _| m.maneuver.rotation, |m, _, v| m.maneuver.rotation = v).range(-2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI)
            .describe("Flange rotation of the built-in manoeuvre about the inertial y axis"),
        P::FrictionCoulomb => real(p, |m: &S, i| m.friction.coulomb[i], |m, i, v| m.friction.coulomb[i] = v).range(0.0, 1e3)
            .describe("Coulomb friction level F_c per joint, on the motor (flexible joints) or the joint (rigid), regularized by tanh(v/friction.smoothingVelocity) (docs/model.md section 7)"),
        P::FrictionViscous => real(p, |m: &S, i| m.friction.viscous[i], |m, i, v| m.friction.viscous[i] = v).range(0.0, 1e4)
            .describe("Viscous friction coefficient F_v per joint, on the motor (flexible joints) or the joint (rigid)"),
        P::FrictionSmoothingVelocity => real(p, |m: &S, _| m.friction.smoothing_velocity, |m, _, v| m.friction.smoothing_velocity = v).range(1e-6, 10.0)
            .describe("Rate v_s of the tanh regularization of Coulomb friction: F_c tanh(v/v_s); no effect while friction.coulomb = 0"),
        P::BaseMode => mode(p, |m: &S| m.base, |m, k| m.base = k)
            .describe("0: free-floating base (eq. 1); 1: prescribed base, moved by the baseMotion.* inputs (the ground facility's emulating robot, second row of eq. 1; docs/model.md section 8)"),
        P::GravityCompensation => real(p, |m: &S, _| m.gravity_compensation, |m, _, v| m.gravity_compensation = v).range(0.0, 2.0)
            .describe("Scale of the gravity torque the Cartesian controllers add, computed by RNEA on the current base attitude: 1 = exact (g* free-floating, g(q) on a prescribed base)"),
        P::InitialBasePosition => real(p, |m: &S, i| m.initial.base_position[i], |m, i, v| m.initial.base_position[i] = v).range(-1e6, 1e6)
            .describe("Initial base centre of mass, inertial frame (free-floating base only)"),
        P::InitialBaseOrientation => real(p, |m: &S, i| m.initial.base_orientation[i], |m, i, v| m.initial.base_orientation[i] = v).range(-1.0, 1.0)
            .describe("Initial base attitude, quaternion (w, x, y, z), base to inertial, normalized on use (free-floating base only)"),
        P::InitialBaseVelocity => real(p, |m: &S, i| m.initial.base_velocity[i], |m, i, v| m.initial.base_velocity[i] = v).range(-1e3, 1e3)
            .describe("Initial base centre-of-mass velocity, inertial frame (free-floating base only)"),
        P::InitialBaseAngularVelocity => real(p, |m: &S, i| m.initial.base_angular_velocity[i], |m, i, v| m.initial.base_angular_velocity[i] = v).range(-100.0, 100.0)
            .describe("Initial base angular velocity, inertial frame (free-floating base only)"),
        P::InitialJointRates => real(p, |m: &S, i| m.initial.qd0[i], |m, i, v| m.initial.qd0[i] = v).range(-100.0, 100.0)
            .describe("Initial joint rates (the motors move with the links; the momentum outputs start from the momentum they give)"),
        P::PayloadMass => real(p, |m: &S, _| m.payload.mass, |m, _, v| m.payload.mass = v).range(1e-6, 1e6)
            .describe("Mass of the target, fixed to the flange once grasped"),
        P::PayloadCentreOfMass => real(p, |m: &S, i| m.payload.com[i], |m, i, v| m.payload.com[i] = v).range(-100.0, 100.0)
            .describe("Centre of mass of the target in the grasp frame, which is the flange frame once grasped (TumblingTarget: -graspOffset turned into the grasp frame)"),
        P::PayloadInertia => real(p, |m: &S, i| moment(&m.payload.inertia, i), |m, i, v| set_moment(&mut m.payload.inertia, i, v)).range(-1e6, 1e6)
            .describe("Inertia of the target about its centre of mass, grasp-frame axes: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], symmetric positive definite"),
        P::TorqueSaturation => flag(p, |m: &S| m.torque_saturation, |m, v| m.torque_saturation = v)
            .describe("Clip the motor torque to the URDF's <limit effort> of each joint that gives one (tauApplied)"),
        P::TorqueControl => flag(p, |m: &S| m.torque_control, |m, v| m.torque_control = v)
            .describe("Joint torque control on the motors of flexible joints (the LWR's inner loop): tau is its command, the motor is shaped to torqueControl.motorInertia and the joint damped by torqueControl.damping (docs/model.md section 3); no effect on rigid joints"),
        P::TorqueControlInertia => real(p, |m: &S, i| m.torque_controller.shaped_inertia[i], |m, i, v| m.torque_controller.shaped_inertia[i] = v).range(1e-6, 1e3)
            .describe("Shaped motor inertia B_theta of the joint torque controller: the torque feedback gain is motor.inertia / B_theta - 1"),
        P::TorqueControlDamping => real(p, |m: &S, i| m.torque_controller.damping[i], |m, i, v| m.torque_controller.damping[i] = v).range(0.0, 1e6)
            .describe("Joint damping D_theta that the joint torque controller injects on the motor, against the joint's relative rate"),
        P::IntegrationTolerance => real(p, |m: &S, _| m.integration_tolerance, |m, _, v| m.integration_tolerance = v).range(0.0, 1.0)
            .describe("Error guard of integrator 5: each integration step is cut into up to 8 substeps so that its local error estimate (rad and rad/s on the joints) stays within this; a warning is logged once per episode when 8 cannot hold it; 0 = no guard (docs/model.md section 3)"),
    }
}

/// The six moments `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` of a symmetric inertia, element `i`.
fn moment(m: &nalgebra::Matrix3<f64>, i: usize) -> f64 {
    const AT: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
    m[AT[i]]
}

/// Sets moment `i` of a symmetric inertia (both off-diagonal elements).
fn set_moment(m: &mut nalgebra::Matrix3<f64>, i: usize, v: f64) {
    const AT: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
    let (r, c) = AT[i];
    m[(r, c)] = v;
    m[(c, r)] = v;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::servicer::Kind;

    /// The rows are the parameters in order, each of the enum's length and kind, tunable as the
    /// enum says.
    #[test]
    fn rows_follow_the_parameters() {
        let rows: Vec<_> = parameter_table()
            .into_iter()
            .chain(capture_parameter_table())
            .chain(torque_control_parameter_table())
            .chain(guard_parameter_table())
            .collect();
        assert_eq!(rows.len(), Parameter::ALL.len());
        for (row, p) in rows.iter().zip(Parameter::ALL) {
            assert_eq!((row.name(), row.len()), (parameter_name(p), p.len()), "{p:?}");
            let tunable = row.variability_of() == crate::fmu::variables::Variability::Tunable;
            assert_eq!(tunable, p.is_tunable(), "{p:?}");
            let integer = row.value(&ServicerParameters::for_arm(&ARM), 0).var_type();
            let expected = match p.kind() {
                Kind::Real => crate::fmu::variables::VarType::Real,
                Kind::Mode => crate::fmu::variables::VarType::Integer,
                Kind::Flag => crate::fmu::variables::VarType::Boolean,
            };
            assert_eq!(integer, expected, "{p:?}");
        }
    }

    /// A value that names no mode is refused naming the variable and the items.
    #[test]
    fn modes_are_refused_by_their_items() {
        let controller = row(Parameter::Controller);
        let mut s = ServicerParameters::for_arm(&ARM);
        let e = controller.set_value(&mut s, 0, &crate::fmu::variables::Value::Integer(7)).unwrap_err();
        assert!(e.contains("`controller` must be in [0, 2], received 7"), "{e}");
        controller.set_value(&mut s, 0, &crate::fmu::variables::Value::Integer(2)).unwrap();
        assert_eq!(s.controller, crate::servicer::ControllerKind::InverseDynamics);
        // Past the range check, the mode's own words.
        assert_eq!(
            unknown_mode::<crate::servicer::ControllerKind>(Parameter::Controller, 7),
            "invalid value for controller: expected 0 (externalTorques), 1 (jacobianTranspose) or 2 \
             (inverseDynamics) (got 7)"
        );
    }
}
