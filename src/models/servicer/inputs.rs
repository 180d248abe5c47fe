//! The servicer's inputs at the FMI boundary: one row each over [`ServicerInputs`]. Start values
//! are read from the loop's own start ([`ServicerInputs::at_rest`] at the default model's initial
//! flange pose), never typed by hand.

use crate::fmu::variables::Var;
use crate::models::joint_units;
use crate::robot::Model;
use crate::robot::NJ;
use crate::servicer::{initial_flange_pose, Input, ServicerInputs, ServicerParameters};

type I = ServicerInputs;

/// The variable of each of the loop's inputs, in value-reference order.
pub(super) const INPUTS: [(Input, &str); 14] = [
    (Input::TargetPosition, "target.position"),
    (Input::TargetOrientation, "target.orientation"),
    (Input::TargetVelocity, "target.velocity"),
    (Input::TargetAngularVelocity, "target.angularVelocity"),
    (Input::TargetAcceleration, "target.acceleration"),
    (Input::TargetAngularAcceleration, "target.angularAcceleration"),
    (Input::MotorTorqueCommand, "tauCommand"),
    (Input::FlangeWrench, "Fe"),
    (Input::BasePosition, "baseMotion.position"),
    (Input::BaseOrientation, "baseMotion.orientation"),
    (Input::BaseVelocity, "baseMotion.velocity"),
    (Input::BaseAngularVelocity, "baseMotion.angularVelocity"),
    (Input::BaseAcceleration, "baseMotion.acceleration"),
    (Input::BaseAngularAcceleration, "baseMotion.angularAcceleration"),
];

/// The inputs of the capture (`docs/model.md` §11), declared after the outputs so that the value
/// references before them stay what they were.
pub(super) const CAPTURE_INPUTS: [(Input, &str); 3] =
    [(Input::ActuationForce, "actuation.force"), (Input::ActuationTorque, "actuation.torque"), (Input::Grasp, "grasp")];

/// The variable of `input`.
fn name(input: Input) -> &'static str {
    INPUTS
        .iter()
        .chain(&CAPTURE_INPUTS)
        .find(|(i, _)| *i == input)
        .map(|(_, n)| *n)
        .expect("every input has a variable")
}

/// Every input of the closed loop.
pub fn input_table() -> Vec<Var<ServicerInputs>> {
    let (p0, r0) = initial_flange_pose(&Model::servicer(), &ServicerParameters::default().q0);
    let start = ServicerInputs::at_rest(p0, r0);
    vec![
        Var::real(name(Input::TargetPosition), |m: &I, i| m.target.position[i])
            .set_real(|m, i, v| m.target.position[i] = v)
            .input()
            .array(3)
            .unit("m")
            .describe("Target flange position, inertial frame (trajectory = 0)"),
        Var::real(name(Input::TargetOrientation), |m: &I, i| m.target.orientation[i])
            .set_real(|m, i, v| m.target.orientation[i] = v)
            .input()
            .array(4)
            .describe("Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)"),
        Var::real(name(Input::TargetVelocity), |m: &I, i| m.target.velocity[i])
            .set_real(|m, i, v| m.target.velocity[i] = v)
            .input()
            .array(3)
            .unit("m/s")
            .describe("Target flange linear velocity, inertial frame (trajectory = 0)"),
        Var::real(name(Input::TargetAngularVelocity), |m: &I, i| m.target.angular_velocity[i])
            .set_real(|m, i, v| m.target.angular_velocity[i] = v)
            .input()
            .array(3)
            .unit("rad/s")
            .describe("Target flange angular velocity, inertial frame (trajectory = 0)"),
        Var::real(name(Input::TargetAcceleration), |m: &I, i| m.target.acceleration[i])
            .set_real(|m, i, v| m.target.acceleration[i] = v)
            .input()
            .array(3)
            .unit("m/s2")
            .describe("Target flange linear acceleration, inertial frame (trajectory = 0; used by controller 2)"),
        Var::real(name(Input::TargetAngularAcceleration), |m: &I, i| m.target.angular_acceleration[i])
            .set_real(|m, i, v| m.target.angular_acceleration[i] = v)
            .input()
            .array(3)
            .unit("rad/s2")
            .describe("Target flange angular acceleration, inertial frame (trajectory = 0; used by controller 2)"),
        Var::real(name(Input::MotorTorqueCommand), |m: &I, i| m.tau_command[i])
            .set_real(|m, i, v| m.tau_command[i] = v)
            .input()
            .array(NJ)
            .units(&joint_units::TORQUE)
            .describe("Motor torque command (controller = 0), sampled every controlPeriod"),
        Var::real(name(Input::FlangeWrench), |m: &I, i| m.fe[i])
            .set_real(|m, i, v| m.fe[i] = v)
            .input()
            .array(6)
            .describe("External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid"),
        Var::real(name(Input::BasePosition), |m: &I, i| m.base_motion.position[i])
            .set_real(|m, i, v| m.base_motion.position[i] = v)
            .input()
            .array(3)
            .unit("m")
            .describe("Prescribed base (baseMode = 1): base centre of mass, inertial frame, sampled every controlPeriod"),
        Var::real(name(Input::BaseOrientation), |m: &I, i| m.base_motion.orientation[i])
            .set_real(|m, i, v| m.base_motion.orientation[i] = v)
            .input()
            .array(4)
            .describe("Prescribed base (baseMode = 1): base attitude, quaternion (w, x, y, z), base to inertial, normalized on use"),
        Var::real(name(Input::BaseVelocity), |m: &I, i| m.base_motion.velocity[i])
            .set_real(|m, i, v| m.base_motion.velocity[i] = v)
            .input()
            .array(3)
            .unit("m/s")
            .describe("Prescribed base (baseMode = 1): base centre-of-mass velocity, inertial frame"),
        Var::real(name(Input::BaseAngularVelocity), |m: &I, i| m.base_motion.angular_velocity[i])
            .set_real(|m, i, v| m.base_motion.angular_velocity[i] = v)
            .input()
            .array(3)
            .unit("rad/s")
            .describe("Prescribed base (baseMode = 1): base angular velocity, inertial frame"),
        Var::real(name(Input::BaseAcceleration), |m: &I, i| m.base_motion.acceleration[i])
            .set_real(|m, i, v| m.base_motion.acceleration[i] = v)
            .input()
            .array(3)
            .unit("m/s2")
            .describe("Prescribed base (baseMode = 1): base centre-of-mass acceleration, inertial frame, held over the control period"),
        Var::real(name(Input::BaseAngularAcceleration), |m: &I, i| m.base_motion.angular_acceleration[i])
            .set_real(|m, i, v| m.base_motion.angular_acceleration[i] = v)
            .input()
            .array(3)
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
        Var::real(name(Input::ActuationForce), |m: &I, i| m.actuation[i])
            .set_real(|m, i, v| m.actuation[i] = v)
            .input()
            .array(3)
            .unit("N")
            .describe("Force on the base at its centre of mass, base frame (thrusters; free-floating base only), sampled on the integration grid and held in the inertial frame over each integration step"),
        Var::real(name(Input::ActuationTorque), |m: &I, i| m.actuation[3 + i])
            .set_real(|m, i, v| m.actuation[3 + i] = v)
            .input()
            .array(3)
            .unit("N.m")
            .describe("Torque on the base, base frame (reaction wheels, thrusters; free-floating base only), sampled like actuation.force"),
        Var::boolean(name(Input::Grasp), |m: &I, _| m.grasp)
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
        let all: Vec<(Input, &str)> = INPUTS.iter().chain(&CAPTURE_INPUTS).copied().collect();
        assert_eq!(all.iter().map(|(i, _)| *i).collect::<Vec<_>>(), Input::ALL);
        let rows: Vec<_> = input_table().into_iter().chain(capture_input_table()).collect();
        assert_eq!(
            rows.iter().map(|v| (v.name(), v.len())).collect::<Vec<_>>(),
            all.iter().map(|&(i, n)| (n, i.len())).collect::<Vec<_>>()
        );
    }
}
