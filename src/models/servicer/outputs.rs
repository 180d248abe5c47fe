//! The servicer's outputs at the FMI boundary: one [`OutputRow`] per [`Output`], in its order
//! (name, unit, description, direct dependencies), the one declaration of each output's
//! variable.

use super::inputs::{input_name, FIRST_CAPTURE_INPUT};
use crate::models::joint_units;
use crate::models::outputs::OutputRow;
use crate::servicer::{Input, Output};

/// Every input: the direct dependencies of the outputs that the control sample feeds (the
/// union over the modes: `tau` reads the targets with controllers 1 and 2, `tauCommand` with
/// controller 0, `Fe` with controller 2, the base motion with a prescribed base; `tauJoint` is
/// `tau` with rigid joints; `baseWrench` also depends on the held torque and base acceleration;
/// `grasp`: a pending grasp's sample is taken after it, docs/model.md §11). Not `actuation.*`: it
/// acts through the integration only.
const ALL_INPUTS: &[&str] = &{
    let mut names = [""; FIRST_CAPTURE_INPUT as usize + 1];
    let mut i = 0;
    while i < FIRST_CAPTURE_INPUT as usize {
        names[i] = input_name(Input::ALL[i]);
        i += 1;
    }
    names[i] = GRASP;
    names
};

/// The `grasp` input's variable.
const GRASP: &str = input_name(Input::Grasp);
/// The target's inputs that outputs depend on.
const TARGET_POSITION: &str = input_name(Input::TargetPosition);
const TARGET_ORIENTATION: &str = input_name(Input::TargetOrientation);
/// The target's pose and twist (the combined momentum before the grasp).
const TARGET_MOTION: &[&str] =
    &[TARGET_POSITION, TARGET_ORIENTATION, input_name(Input::TargetVelocity), input_name(Input::TargetAngularVelocity)];

/// Every output, in value-reference order: the one declaration of each output's variable.
pub(super) const OUTPUTS: &[OutputRow<Output>] = &[
    OutputRow {
        output: Output::MotorTorque,
        name: "tau",
        unit: &joint_units::TORQUE,
        description: "Commanded motor torque tau_m (held between control samples)",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::JointTorque,
        name: "tauJoint",
        unit: &joint_units::TORQUE,
        description: "Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::JointAngles,
        name: "q",
        unit: &joint_units::POSITION,
        description: "Joint angles (link side)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::JointRates,
        name: "qd",
        unit: &joint_units::RATE,
        description: "Joint rates (link side)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BasePosition,
        name: "base.position",
        unit: &["m"],
        description: "Base centre of mass, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BaseOrientation,
        name: "base.orientation",
        unit: &[],
        description: "Base attitude, quaternion (w, x, y, z), base to inertial",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BaseVelocity,
        name: "base.velocity",
        unit: &["m/s"],
        description: "Base centre-of-mass velocity, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BaseAngularVelocity,
        name: "base.angularVelocity",
        unit: &["rad/s"],
        description: "Base angular velocity, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::FlangePosition,
        name: "ee.position",
        unit: &["m"],
        description: "Flange position, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::FlangeOrientation,
        name: "ee.orientation",
        unit: &[],
        description: "Flange orientation, quaternion (w, x, y, z)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::PositionError,
        name: "error.position",
        unit: &["m"],
        description: "Position error p_c - p_t (eq. 6)",
        depends_on: &[TARGET_POSITION, GRASP],
    },
    OutputRow {
        output: Output::OrientationError,
        name: "error.orientation",
        unit: &["rad"],
        description: "Orientation error -2 eta e of R_t R_c^T (eq. 5, restoring sign)",
        depends_on: &[TARGET_ORIENTATION, GRASP],
    },
    OutputRow {
        output: Output::LinearMomentum,
        name: "momentum.linear",
        unit: &["kg.m/s"],
        description: "Total linear momentum (with a prescribed base: of the arm and a base of the URDF's mass moving as prescribed; zero for a faithful emulation)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::AngularMomentum,
        name: "momentum.angular",
        unit: &["kg.m2/s"],
        description: "Total angular momentum about the inertial origin",
        depends_on: &[],
    },
    OutputRow {
        output: Output::ReferencePosition,
        name: "reference.position",
        unit: &["m"],
        description: "Target position actually tracked",
        depends_on: &[TARGET_POSITION, GRASP],
    },
    OutputRow {
        output: Output::ReferenceOrientation,
        name: "reference.orientation",
        unit: &[],
        description: "Target orientation actually tracked, quaternion (w, x, y, z)",
        depends_on: &[TARGET_ORIENTATION, GRASP],
    },
    OutputRow {
        output: Output::SigmaMin,
        name: "singularity.sigmaMin",
        unit: &[],
        description: "Smallest singular value of the generalized Jacobian J*: distance to a dynamic singularity",
        depends_on: &[],
    },
    OutputRow {
        output: Output::MountForce,
        name: "baseWrench.force",
        unit: &["N"],
        description: "Force the arm exerts on its base at the arm mount, arm-mount frame (a force-torque sensor at the mount; docs/model.md section 8)",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::MountTorque,
        name: "baseWrench.torque",
        unit: &["N.m"],
        description: "Torque the arm exerts on its base about the arm-mount origin, arm-mount frame",
        depends_on: ALL_INPUTS,
    },
];

/// The capture's outputs (`docs/model.md` §11), declared after its parameters and inputs, which
/// follow the outputs above: the value references before them stay what they were.
pub(super) const CAPTURE_OUTPUTS: &[OutputRow<Output>] = &[
    OutputRow {
        output: Output::AppliedTorque,
        name: "tauApplied",
        unit: &joint_units::TORQUE,
        description: "Motor torque applied: tau clipped to the URDF's effort limits with torqueSaturation, else tau",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::GraspForce,
        name: "graspWrench.force",
        unit: &["N"],
        description: "Force the flange exerts on the grasped target, flange frame (a wrist force-torque sensor; zero before the grasp)",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::GraspTorque,
        name: "graspWrench.torque",
        unit: &["N.m"],
        description: "Torque the flange exerts on the grasped target about the flange origin, flange frame",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::CombinedLinearMomentum,
        name: "combinedMomentum.linear",
        unit: &["kg.m/s"],
        description: "Linear momentum of servicer and target: before the grasp the target's from target.* and payload.* (trajectory = 0; none with the built-in manoeuvre)",
        depends_on: TARGET_MOTION,
    },
    OutputRow {
        output: Output::CombinedAngularMomentum,
        name: "combinedMomentum.angular",
        unit: &["kg.m2/s"],
        description: "Angular momentum of servicer and target about the inertial origin",
        depends_on: TARGET_MOTION,
    },
    OutputRow {
        output: Output::ImpulseLinear,
        name: "impact.linear",
        unit: &["kg.m/s"],
        description: "Impulse the flange gave the target at the grasp, inertial frame: non-zero after the step that took the grasp only",
        depends_on: &[],
    },
    OutputRow {
        output: Output::ImpulseAngular,
        name: "impact.angular",
        unit: &["kg.m2/s"],
        description: "Angular impulse the flange gave the target at the grasp, about the flange origin, inertial frame",
        depends_on: &[],
    },
];

/// What a replay draws (`docs/replay.md`), declared after every variable above (the torque
/// controller's parameters included): the value references before them stay what they were.
pub(super) const REPLAY_OUTPUTS: &[OutputRow<Output>] = &[
    OutputRow {
        output: Output::CenterOfMass,
        name: "centerOfMass",
        unit: &["m"],
        description: "Centre of mass of the system (base, arm, and the target once grasped), inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::TargetBodyPosition,
        name: "targetBody.position",
        unit: &["m"],
        description: "Centre of mass of the target, inertial frame: once grasped carried by the flange (the grasp frame is the flange frame); before, at the target.* inputs' pose (trajectory = 0), or on the flange where a grasp would put it (built-in manoeuvre: no target)",
        depends_on: &[TARGET_POSITION, TARGET_ORIENTATION],
    },
    OutputRow {
        output: Output::TargetBodyOrientation,
        name: "targetBody.orientation",
        unit: &[],
        description: "Attitude of the target's grasp frame, quaternion (w, x, y, z), grasp frame to inertial: the flange's once grasped, before it as targetBody.position says",
        depends_on: &[TARGET_ORIENTATION],
    },
];
