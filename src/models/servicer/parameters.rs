//! The servicer's parameters at the FMI boundary: one row each (name, range, unit, tunability,
//! description), over [`ServicerParameters`]. Start values are read from
//! [`ServicerParameters::default`]; ranges are physical bounds, enforced when a value is set and
//! when a state is restored.

use crate::fmu::variables::Var;
use crate::models::joint_units;
use crate::plant::BaseMode;
use crate::robot::NJ;
use crate::servicer::{ControllerKind, IntegratorChoice, ServicerParameters, TrajectoryMode};

type P = ServicerParameters;

/// The parameters as the physics names them ([`ServicerParameters::validate`], the joints', the
/// friction's and the manoeuvre's checks), each with its variable.
pub(super) const PARAMETER_NAMES: [(&str, &str); 29] = [
    ("control period", "controlPeriod"),
    ("controller", "controller"),
    ("Jacobian-transpose stiffness", "jt.Kp"),
    ("Jacobian-transpose damping", "jt.Kd"),
    ("inverse-dynamics stiffness", "id.Kp"),
    ("inverse-dynamics damping", "id.Kd"),
    ("inverse-dynamics acceleration weight", "id.M"),
    ("null-space damping", "nullSpaceDamping"),
    ("joint stiffness", "joint.stiffness"),
    ("joint damping", "joint.damping"),
    ("motor inertia", "motor.inertia"),
    ("initial joint angles", "q0"),
    ("integration step", "integrationStep"),
    ("manoeuvre start", "maneuver.start"),
    ("manoeuvre duration", "maneuver.duration"),
    ("manoeuvre displacement", "maneuver.displacement"),
    ("manoeuvre rotation", "maneuver.rotation"),
    ("Coulomb friction", "friction.coulomb"),
    ("viscous friction", "friction.viscous"),
    ("friction smoothing velocity", "friction.smoothingVelocity"),
    ("gravity-compensation scale", "gravityCompensation"),
    ("initial base position", "base0.position"),
    ("initial base attitude", "base0.orientation"),
    ("initial base velocity", "base0.velocity"),
    ("initial base angular velocity", "base0.angularVelocity"),
    ("initial joint rates", "qd0"),
    ("payload mass", "payload.mass"),
    ("payload centre of mass", "payload.com"),
    ("payload inertia", "payload.inertia"),
];

fn invalid(name: &str, value: i32, reason: &str) -> String {
    crate::Error::invalid(name, value, reason).to_string()
}

/// `controller`: 0 external torques, 1 Jacobian transpose, 2 inverse dynamics.
fn controller_kind(i: i32) -> Result<ControllerKind, String> {
    match i {
        0 => Ok(ControllerKind::External),
        1 => Ok(ControllerKind::JacobianTranspose),
        2 => Ok(ControllerKind::InverseDynamics),
        other => {
            Err(invalid("controller", other, "expected 0 (external), 1 (Jacobian transpose) or 2 (inverse dynamics)"))
        }
    }
}

/// `trajectory`: 0 the `target.*` inputs, 1 the built-in manoeuvre.
fn trajectory_mode(i: i32) -> Result<TrajectoryMode, String> {
    match i {
        0 => Ok(TrajectoryMode::Inputs),
        1 => Ok(TrajectoryMode::BuiltIn),
        other => Err(invalid("trajectory", other, "expected 0 (inputs) or 1 (built-in manoeuvre)")),
    }
}

/// `integrator`: the plant's integration method.
fn integrator_choice(i: i32) -> Result<IntegratorChoice, String> {
    match i {
        0 => Ok(IntegratorChoice::Automatic),
        1 => Ok(IntegratorChoice::Rk4),
        2 => Ok(IntegratorChoice::Rk5),
        3 => Ok(IntegratorChoice::Rk4FiveStage),
        4 => Ok(IntegratorChoice::Rk4JointModes),
        other => Err(invalid(
            "integrator",
            other,
            "expected 0 (automatic), 1 (RK4), 2 (RK5), 3 (five-stage RK4) or 4 (RK4 with the joint-mode term)",
        )),
    }
}

/// `baseMode`: 0 free-floating, 1 prescribed (`docs/model.md` §8).
fn base_mode(i: i32) -> Result<BaseMode, String> {
    match i {
        0 => Ok(BaseMode::FreeFloating),
        1 => Ok(BaseMode::Prescribed),
        other => Err(invalid("baseMode", other, "expected 0 (free-floating) or 1 (prescribed: baseMotion.* inputs)")),
    }
}

/// Every parameter of the closed loop, start values from [`ServicerParameters::default`].
pub fn parameter_table() -> Vec<Var<ServicerParameters>> {
    let default = ServicerParameters::default();
    vec![
        Var::integer("controller", |p: &P, _| p.controller as i32)
            .try_set_integer(|p, _, v| {
                p.controller = controller_kind(v)?;
                Ok(())
            })
            .fixed()
            .range(0.0, 2.0)
            .describe("0: external torques tauCommand; 1: generalized Jacobian transpose (eq. 8-11); 2: inverse-dynamics linearization (eq. 12-16)"),
        Var::boolean("flexibleJoints", |p: &P, _| p.flexible_joints)
            .set_boolean(|p, _, v| p.flexible_joints = v)
            .fixed()
            .describe("Flexible joints (motor inertia, joint stiffness and damping) or rigid joints"),
        Var::integer("trajectory", |p: &P, _| p.trajectory as i32)
            .try_set_integer(|p, _, v| {
                p.trajectory = trajectory_mode(v)?;
                Ok(())
            })
            .fixed()
            .range(0.0, 1.0)
            .describe("0: the target comes from the target.* inputs; 1: built-in quintic manoeuvre from the initial flange pose"),
        Var::real("controlPeriod", |p: &P, _| p.control_period)
            .set_real(|p, _, v| p.control_period = v)
            .fixed()
            .range(1e-5, 1.0)
            .unit("s")
            .describe("Sampling period of the controller (zero-order hold between samples)"),
        Var::real("jt.Kp", |p: &P, i| p.jt.kp[i])
            .set_real(|p, i, v| p.jt.kp[i] = v)
            .tunable()
            .array(6)
            .min(0.0)
            .describe("Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)"),
        Var::real("jt.Kd", |p: &P, i| p.jt.kd[i])
            .set_real(|p, i, v| p.jt.kd[i] = v)
            .tunable()
            .array(6)
            .min(0.0)
            .describe("Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)"),
        Var::real("id.Kp", |p: &P, i| p.id.kp[i])
            .set_real(|p, i, v| p.id.kp[i] = v)
            .tunable()
            .array(6)
            .min(0.0)
            .unit("1/s2")
            .describe("Inverse-dynamics stiffness per unit mass (eq. 15; the paper's table value)"),
        Var::real("id.Kd", |p: &P, i| p.id.kd[i])
            .set_real(|p, i, v| p.id.kd[i] = v)
            .tunable()
            .array(6)
            .min(0.0)
            .unit("1/s")
            .describe("Inverse-dynamics damping per unit mass (eq. 15; the paper's table value)"),
        Var::real("id.M", |p: &P, i| p.id.m[i])
            .set_real(|p, i, v| p.id.m[i] = v)
            .tunable()
            .array(6)
            .min(0.0)
            .describe("Inverse-dynamics target-acceleration weight M (eq. 15)"),
        Var::real("nullSpaceDamping", |p: &P, _| p.null_space_damping)
            .set_real(|p, _, v| p.null_space_damping = v)
            .tunable()
            .min(0.0)
            .unit("N.m.s/rad")
            .describe("D_n of the null-space damping torque Gamma = -D_n qd (eq. 8)"),
        Var::real("joint.stiffness", |p: &P, i| p.elasticity.stiffness[i])
            .set_real(|p, i, v| p.elasticity.stiffness[i] = v)
            .fixed()
            .array(NJ)
            .range(1.0, 1e10)
            .units(&joint_units::STIFFNESS)
            .describe("Joint stiffness K of the flexible joints (assumed values: the paper gives none)"),
        Var::real("joint.damping", |p: &P, i| p.elasticity.damping[i])
            .set_real(|p, i, v| p.elasticity.damping[i] = v)
            .fixed()
            .array(NJ)
            .range(0.0, 1e6)
            .units(&joint_units::DAMPING)
            .describe("Joint damping D of the flexible joints (assumed values)"),
        Var::real("motor.inertia", |p: &P, i| p.elasticity.motor_inertia[i])
            .set_real(|p, i, v| p.elasticity.motor_inertia[i] = v)
            .fixed()
            .array(NJ)
            .range(1e-6, 1e3)
            .units(&joint_units::INERTIA)
            .describe("Motor inertia B of the flexible joints, link side (assumed values)"),
        Var::real("q0", |p: &P, i| p.q0[i])
            .set_real(|p, i, v| p.q0[i] = v)
            .fixed()
            .array(NJ)
            .range(-100.0, 100.0)
            .units(&joint_units::POSITION)
            .describe("Initial joint angles (motors start at the same angles, everything at rest)"),
        Var::real("gravity", |p: &P, i| p.gravity[i])
            .set_real(|p, i, v| p.gravity[i] = v)
            .fixed()
            .array(3)
            .range(-100.0, 100.0)
            .unit("m/s2")
            .describe("Uniform gravity in the inertial frame (0 in orbit)"),
        Var::integer("integrator", |p: &P, _| p.integrator as i32)
            .try_set_integer(|p, _, v| {
                p.integrator = integrator_choice(v)?;
                Ok(())
            })
            .fixed()
            .range(0.0, 4.0)
            .describe("Plant integration method: 0 automatic (RK4 at 1 ms with rigid joints, RK4 with the joint-mode term at 1 ms with flexible joints), 1 RK4 (the reference), 2 RK5, 3 five-stage RK4, 4 RK4 with the fifth-order term of the linearized joint modes (docs/model.md section 3)"),
        Var::real("integrationStep", |p: &P, _| p.integration_step)
            .set_real(|p, _, v| p.integration_step = v)
            .fixed()
            .range(0.0, 1.0)
            .unit("s")
            .describe("Integration step, a divisor of controlPeriod into at most 1000 steps; 0 = automatic (1 ms; 0.5 ms for RK4 with flexible joints; shorter with friction on flexible joints: docs/model.md section 7)"),
        Var::real("maneuver.start", |p: &P, _| p.maneuver.start)
            .set_real(|p, _, v| p.maneuver.start = v)
            .fixed()
            .range(0.0, 1e9)
            .unit("s")
            .describe("Start time of the built-in manoeuvre"),
        Var::real("maneuver.duration", |p: &P, _| p.maneuver.duration)
            .set_real(|p, _, v| p.maneuver.duration = v)
            .fixed()
            .range(1e-3, 1e9)
            .unit("s")
            .describe("Duration of the built-in rest-to-rest quintic manoeuvre"),
        Var::real("maneuver.displacement", |p: &P, i| p.maneuver.displacement[i])
            .set_real(|p, i, v| p.maneuver.displacement[i] = v)
            .fixed()
            .array(3)
            .range(-10.0, 10.0)
            .unit("m")
            .describe("Flange displacement of the built-in manoeuvre, inertial frame"),
        Var::real("maneuver.rotation", |p: &P, _| p.maneuver.rotation)
            .set_real(|p, _, v| p.maneuver.rotation = v)
            .fixed()
            .range(-2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI)
            .unit("rad")
            .describe("Flange rotation of the built-in manoeuvre about the inertial y axis"),
        Var::real("friction.coulomb", |p: &P, i| p.friction.coulomb[i])
            .set_real(|p, i, v| p.friction.coulomb[i] = v)
            .fixed()
            .array(NJ)
            .range(0.0, 1e3)
            .units(&joint_units::TORQUE)
            .describe("Coulomb friction level F_c per joint, on the motor (flexible joints) or the joint (rigid), regularized by tanh(v/friction.smoothingVelocity) (docs/model.md section 7)"),
        Var::real("friction.viscous", |p: &P, i| p.friction.viscous[i])
            .set_real(|p, i, v| p.friction.viscous[i] = v)
            .fixed()
            .array(NJ)
            .range(0.0, 1e4)
            .units(&joint_units::DAMPING)
            .describe("Viscous friction coefficient F_v per joint, on the motor (flexible joints) or the joint (rigid)"),
        Var::real("friction.smoothingVelocity", |p: &P, _| p.friction.smoothing_velocity)
            .set_real(|p, _, v| p.friction.smoothing_velocity = v)
            .fixed()
            .range(1e-6, 10.0)
            .unit("rad/s")
            .describe("Rate v_s of the tanh regularization of Coulomb friction: F_c tanh(v/v_s); no effect while friction.coulomb = 0"),
        Var::integer("baseMode", |p: &P, _| p.base as i32)
            .try_set_integer(|p, _, v| {
                p.base = base_mode(v)?;
                Ok(())
            })
            .fixed()
            .range(0.0, 1.0)
            .describe("0: free-floating base (eq. 1); 1: prescribed base, moved by the baseMotion.* inputs (the ground facility's emulating robot, second row of eq. 1; docs/model.md section 8)"),
        Var::real("gravityCompensation", |p: &P, _| p.gravity_compensation)
            .set_real(|p, _, v| p.gravity_compensation = v)
            .fixed()
            .range(0.0, 2.0)
            .describe("Scale of the gravity torque the Cartesian controllers add, computed by RNEA on the current base attitude: 1 = exact (g* free-floating, g(q) on a prescribed base)"),
    ]
    .into_iter()
    .map(|v| v.starts_from(&default))
    .collect()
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

/// The parameters of the capture (`docs/model.md` §11): the initial motion, the payload and the
/// torque saturation. Declared after the outputs, so that the value references of the variables
/// before them stay what they were.
pub fn capture_parameter_table() -> Vec<Var<ServicerParameters>> {
    let default = ServicerParameters::default();
    vec![
        Var::real("base0.position", |p: &P, i| p.initial.base_position[i])
            .set_real(|p, i, v| p.initial.base_position[i] = v)
            .fixed()
            .array(3)
            .range(-1e6, 1e6)
            .unit("m")
            .describe("Initial base centre of mass, inertial frame (free-floating base only)"),
        Var::real("base0.orientation", |p: &P, i| p.initial.base_orientation[i])
            .set_real(|p, i, v| p.initial.base_orientation[i] = v)
            .fixed()
            .array(4)
            .range(-1.0, 1.0)
            .describe("Initial base attitude, quaternion (w, x, y, z), base to inertial, normalized on use (free-floating base only)"),
        Var::real("base0.velocity", |p: &P, i| p.initial.base_velocity[i])
            .set_real(|p, i, v| p.initial.base_velocity[i] = v)
            .fixed()
            .array(3)
            .range(-1e3, 1e3)
            .unit("m/s")
            .describe("Initial base centre-of-mass velocity, inertial frame (free-floating base only)"),
        Var::real("base0.angularVelocity", |p: &P, i| p.initial.base_angular_velocity[i])
            .set_real(|p, i, v| p.initial.base_angular_velocity[i] = v)
            .fixed()
            .array(3)
            .range(-100.0, 100.0)
            .unit("rad/s")
            .describe("Initial base angular velocity, inertial frame (free-floating base only)"),
        Var::real("qd0", |p: &P, i| p.initial.qd0[i])
            .set_real(|p, i, v| p.initial.qd0[i] = v)
            .fixed()
            .array(NJ)
            .range(-100.0, 100.0)
            .units(&joint_units::RATE)
            .describe("Initial joint rates (the motors move with the links; the momentum outputs start from the momentum they give)"),
        Var::real("payload.mass", |p: &P, _| p.payload.mass)
            .set_real(|p, _, v| p.payload.mass = v)
            .fixed()
            .range(1e-6, 1e6)
            .unit("kg")
            .describe("Mass of the target, fixed to the flange once grasped"),
        Var::real("payload.com", |p: &P, i| p.payload.com[i])
            .set_real(|p, i, v| p.payload.com[i] = v)
            .fixed()
            .array(3)
            .range(-100.0, 100.0)
            .unit("m")
            .describe("Centre of mass of the target in the grasp frame, which is the flange frame once grasped (TumblingTarget: -graspOffset turned into the grasp frame)"),
        Var::real("payload.inertia", |p: &P, i| moment(&p.payload.inertia, i))
            .set_real(|p, i, v| set_moment(&mut p.payload.inertia, i, v))
            .fixed()
            .array(6)
            .range(-1e6, 1e6)
            .unit("kg.m2")
            .describe("Inertia of the target about its centre of mass, grasp-frame axes: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], symmetric positive definite"),
        Var::boolean("torqueSaturation", |p: &P, _| p.torque_saturation)
            .set_boolean(|p, _, v| p.torque_saturation = v)
            .fixed()
            .describe("Clip the motor torque to the URDF's <limit effort> of each joint that gives one (tauApplied)"),
    ]
    .into_iter()
    .map(|v| v.starts_from(&default))
    .collect()
}
