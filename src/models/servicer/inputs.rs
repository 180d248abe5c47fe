//! The servicer's inputs at the FMI boundary: one row each over [`ServicerInputs`]. Start values
//! are read from the loop's own start ([`ServicerInputs::at_rest`] at the default model's initial
//! flange pose), never typed by hand.

use crate::fmu::variables::Var;
use crate::models::joint_units;
use crate::robot::arm::ARM;
use crate::robot::Model;
use crate::servicer::{initial_flange_pose, Input, ServicerInputs, ServicerParameters};

type I = ServicerInputs;

/// The variable of each of the loop's inputs: the one place its FMI name is written.
pub(crate) const fn input_name(input: Input) -> &'static str {
    match input {
        Input::TargetPosition => "target.position",
        Input::TargetOrientation => "target.orientation",
        Input::TargetVelocity => "target.velocity",
        Input::TargetAngularVelocity => "target.angularVelocity",
        Input::TargetAcceleration => "target.acceleration",
        Input::TargetAngularAcceleration => "target.angularAcceleration",
        Input::MotorTorqueCommand => "tauCommand",
        Input::FlangeWrench => "Fe",
        Input::BasePosition => "baseMotion.position",
        Input::BaseOrientation => "baseMotion.orientation",
        Input::BaseVelocity => "baseMotion.velocity",
        Input::BaseAngularVelocity => "baseMotion.angularVelocity",
        Input::BaseAcceleration => "baseMotion.acceleration",
        Input::BaseAngularAcceleration => "baseMotion.angularAcceleration",
        Input::ActuationForce => "actuation.force",
        Input::ActuationTorque => "actuation.torque",
        Input::Grasp => "grasp",
    }
}

/// The first of the capture's inputs (`docs/model.md` §11), declared after the outputs so that
/// the value references before them stay what they were.
pub(super) const FIRST_CAPTURE_INPUT: Input = Input::ActuationForce;

/// A Real input: its name and length from the enum.
fn real(
    input: Input,
    get: impl Fn(&I, usize) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut I, usize, f64) + Send + Sync + 'static,
) -> Var<I> {
    let var = Var::real(input_name(input), get).set_real(set).input();
    if input.is_array() {
        var.array(input.len())
    } else {
        var
    }
}

/// Every input of the closed loop.
pub fn input_table() -> Vec<Var<ServicerInputs>> {
    let (p0, r0) = initial_flange_pose(&Model::built_arm(), &ServicerParameters::for_arm(&ARM).q0);
    let start = ServicerInputs::at_rest(p0, r0);
    vec![
        real(Input::TargetPosition, |m: &I, i| m.target.position[i], |m, i, v| m.target.position[i] = v)
            .unit("m")
            .describe("Target flange position, inertial frame (trajectory = 0)"),
        real(Input::TargetOrientation, |m: &I, i| m.target.orientation[i], |m, i, v| m.target.orientation[i] = v)
            .describe("Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)"),
        real(Input::TargetVelocity, |m: &I, i| m.target.velocity[i], |m, i, v| m.target.velocity[i] = v)
            .unit("m/s")
            .describe("Target flange linear velocity, inertial frame (trajectory = 0)"),
        real(Input::TargetAngularVelocity, |m: &I, i| m.target.angular_velocity[i], |m, i, v| m.target.angular_velocity[i] = v)
            .unit("rad/s")
            .describe("Target flange angular velocity, inertial frame (trajectory = 0)"),
        real(Input::TargetAcceleration, |m: &I, i| m.target.acceleration[i], |m, i, v| m.target.acceleration[i] = v)
            .unit("m/s2")
            .describe("Target flange linear acceleration, inertial frame (trajectory = 0; used by controller 2)"),
        real(Input::TargetAngularAcceleration, |m: &I, i| m.target.angular_acceleration[i], |m, i, v| m.target.angular_acceleration[i] = v)
            .unit("rad/s2")
            .describe("Target flange angular acceleration, inertial frame (trajectory = 0; used by controller 2)"),
        real(Input::MotorTorqueCommand, |m: &I, i| m.tau_command[i], |m, i, v| m.tau_command[i] = v)
            .units(&joint_units::TORQUE)
            .describe("Motor torque command (controller = 0), sampled every controlPeriod"),
        real(Input::FlangeWrench, |m: &I, i| m.fe[i], |m, i, v| m.fe[i] = v)
            .describe("External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid"),
        real(Input::BasePosition, |m: &I, i| m.base_motion.position[i], |m, i, v| m.base_motion.position[i] = v)
            .unit("m")
            .describe("Prescribed base (baseMode = 1): base centre of mass, inertial frame, sampled every controlPeriod"),
        real(Input::BaseOrientation, |m: &I, i| m.base_motion.orientation[i], |m, i, v| m.base_motion.orientation[i] = v)
            .describe("Prescribed base (baseMode = 1): base attitude, quaternion (w, x, y, z), base to inertial, normalized on use"),
        real(Input::BaseVelocity, |m: &I, i| m.base_motion.velocity[i], |m, i, v| m.base_motion.velocity[i] = v)
            .unit("m/s")
            .describe("Prescribed base (baseMode = 1): base centre-of-mass velocity, inertial frame"),
        real(Input::BaseAngularVelocity, |m: &I, i| m.base_motion.angular_velocity[i], |m, i, v| m.base_motion.angular_velocity[i] = v)
            .unit("rad/s")
            .describe("Prescribed base (baseMode = 1): base angular velocity, inertial frame"),
        real(Input::BaseAcceleration, |m: &I, i| m.base_motion.acceleration[i], |m, i, v| m.base_motion.acceleration[i] = v)
            .unit("m/s2")
            .describe("Prescribed base (baseMode = 1): base centre-of-mass acceleration, inertial frame, held over the control period"),
        real(Input::BaseAngularAcceleration, |m: &I, i| m.base_motion.angular_acceleration[i], |m, i, v| m.base_motion.angular_acceleration[i] = v)
            .unit("rad/s2")
            .describe("Prescribed base (baseMode = 1): base angular acceleration, inertial frame, held over the control period"),
    ]
    .into_iter()
    .map(|v| v.starts_from(&start))
    .collect()
}

/// The capture's inputs: the base actuation and the grasp.
pub fn capture_input_table() -> Vec<Var<ServicerInputs>> {
    let start = ServicerInputs::at_rest(nalgebra::Vector3::zeros(), nalgebra::UnitQuaternion::identity());
    vec![
        real(Input::ActuationForce, |m: &I, i| m.actuation[i], |m, i, v| m.actuation[i] = v)
            .unit("N")
            .describe("Force on the base at its centre of mass, base frame (thrusters; free-floating base only), sampled on the integration grid and held in the inertial frame over each integration step"),
        real(Input::ActuationTorque, |m: &I, i| m.actuation[3 + i], |m, i, v| m.actuation[3 + i] = v)
            .unit("N.m")
            .describe("Torque on the base, base frame (reaction wheels, thrusters; free-floating base only), sampled like actuation.force"),
        Var::boolean(input_name(Input::Grasp), |m: &I, _| m.grasp)
            .set_boolean(|m, _, v| m.grasp = v)
            .input()
            .describe("When it turns true the target (payload.*) becomes fixed to the flange, moving as target.velocity and target.angularVelocity say; turning it back to false (a release) is refused"),
    ]
    .into_iter()
    .map(|v| v.starts_from(&start))
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rows are the loop's inputs in order, each as long as the quantity.
    #[test]
    fn rows_follow_the_inputs() {
        let rows: Vec<_> = input_table().into_iter().chain(capture_input_table()).collect();
        assert_eq!(
            rows.iter().map(|v| (v.name(), v.len())).collect::<Vec<_>>(),
            Input::ALL.iter().map(|&i| (input_name(i), i.len())).collect::<Vec<_>>()
        );
        assert_eq!(input_table().len(), FIRST_CAPTURE_INPUT as usize);
    }
}
