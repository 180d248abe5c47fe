//! The inputs of the closed loop, declared once as the rows of [`input_table`] (lifted into the
//! FMU's variable table as they are). Start values: the initial flange pose of the default
//! model, computed by [`input_table`] itself, never typed by hand.

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use crate::fmu::variables::Var;
use crate::kinematics::{flange_pose, forward_kinematics};
use crate::multibody::{Data, Model, Vector7};
use crate::trajectory::{TargetInputs, TargetSample};

/// Inputs of the closed loop, held between calls to [`super::Servicer::advance`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServicerInputs {
    pub target: TargetInputs,
    /// `tauCommand` (N·m), used by controller 0.
    pub tau_command: Vector7,
    /// `Fe` = [force; torque about the flange origin] applied to the flange (inertial).
    pub fe: Vector6<f64>,
}

impl ServicerInputs {
    /// The start values: a target at rest at `pose`, zero torque and wrench.
    pub fn at_rest(position: Vector3<f64>, orientation: UnitQuaternion<f64>) -> Self {
        ServicerInputs {
            target: TargetInputs::from_sample(&TargetSample::at_rest(position, orientation)),
            tau_command: Vector7::zeros(),
            fe: Vector6::zeros(),
        }
    }
}

/// Initial flange pose of `model` at joint angles `q0` with the base at the origin (identity).
pub fn initial_flange_pose(model: &Model, q0: &Vector7) -> (Vector3<f64>, UnitQuaternion<f64>) {
    let mut data = Data::default();
    forward_kinematics(model, &mut data, &Vector3::zeros(), &UnitQuaternion::identity(), q0);
    let pose = flange_pose(&data);
    (pose.translation.vector, pose.rotation)
}

type I = ServicerInputs;

/// The one declaration of every input; start values from the default model at the default q0.
pub fn input_table() -> Vec<Var<ServicerInputs>> {
    let q0 = super::ServicerParameters::default().q0;
    let (p0, r0) = initial_flange_pose(&Model::servicer(), &q0);
    let t0 = ServicerInputs::at_rest(p0, r0).target;
    vec![
        Var::real("target.position", |m: &I, i| m.target.position[i])
            .set_real(|m, i, v| m.target.position[i] = v)
            .input()
            .array(3)
            .starts(&t0.position)
            .unit("m")
            .describe("Target flange position, inertial frame (trajectory = 0)"),
        Var::real("target.orientation", |m: &I, i| m.target.orientation[i])
            .set_real(|m, i, v| m.target.orientation[i] = v)
            .input()
            .array(4)
            .starts(&t0.orientation)
            .describe("Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)"),
        Var::real("target.velocity", |m: &I, i| m.target.velocity[i])
            .set_real(|m, i, v| m.target.velocity[i] = v)
            .input()
            .array(3)
            .starts(&t0.velocity)
            .unit("m/s")
            .describe("Target flange linear velocity, inertial frame (trajectory = 0)"),
        Var::real("target.angularVelocity", |m: &I, i| m.target.angular_velocity[i])
            .set_real(|m, i, v| m.target.angular_velocity[i] = v)
            .input()
            .array(3)
            .starts(&t0.angular_velocity)
            .unit("rad/s")
            .describe("Target flange angular velocity, inertial frame (trajectory = 0)"),
        Var::real("target.acceleration", |m: &I, i| m.target.acceleration[i])
            .set_real(|m, i, v| m.target.acceleration[i] = v)
            .input()
            .array(3)
            .starts(&t0.acceleration)
            .unit("m/s2")
            .describe("Target flange linear acceleration, inertial frame (trajectory = 0; used by controller 2)"),
        Var::real("target.angularAcceleration", |m: &I, i| m.target.angular_acceleration[i])
            .set_real(|m, i, v| m.target.angular_acceleration[i] = v)
            .input()
            .array(3)
            .starts(&t0.angular_acceleration)
            .unit("rad/s2")
            .describe("Target flange angular acceleration, inertial frame (trajectory = 0; used by controller 2)"),
        Var::real("tauCommand", |m: &I, i| m.tau_command[i])
            .set_real(|m, i, v| m.tau_command[i] = v)
            .input()
            .array(7)
            .start(0.0)
            .unit("N.m")
            .describe("Motor torque command (controller = 0), sampled every controlPeriod"),
        Var::real("Fe", |m: &I, i| m.fe[i])
            .set_real(|m, i, v| m.fe[i] = v)
            .input()
            .array(6)
            .start(0.0)
            .describe("External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid"),
    ]
}
