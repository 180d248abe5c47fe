//! The inputs of the closed loop, declared once as the rows of [`input_table`] (lifted into the
//! FMU's variable table as they are). Start values: the initial flange pose of the default
//! model, computed by [`input_table`] itself, never typed by hand.

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use crate::control::trajectory::{MotionInputs, TargetInputs, TargetSample};
use crate::control::unit_quaternion_from_wxyz;
use crate::dynamics::kinematics::{flange_pose, forward_kinematics};
use crate::error::{Error, Result};
use crate::fmu::variables::Var;
use crate::plant::prescribed_base::BaseMotion;
use crate::robot::{Data, Model, Vector7};

/// Inputs of the closed loop, held between calls to [`super::Servicer::advance`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServicerInputs {
    pub target: TargetInputs,
    /// `tauCommand` (N·m), used by controller 0.
    pub tau_command: Vector7,
    /// `Fe` = [force; torque about the flange origin] applied to the flange (inertial).
    pub fe: Vector6<f64>,
    /// `baseMotion.*`: the base motion with a prescribed base (`baseMode = 1`, `docs/model.md` §8).
    pub base_motion: BaseMotionInputs,
}

/// The `baseMotion.*` inputs as set (components as the importer gave them; default: at rest at
/// the origin with identity attitude, the initial base of the free-floating model).
pub type BaseMotionInputs = MotionInputs;

impl MotionInputs {
    /// As the `baseMotion.*` inputs: validates (finite; orientation normalizable) and converts,
    /// naming the offending input.
    pub fn to_motion(&self) -> Result<BaseMotion> {
        let v = |name: &'static str, c: &[f64; 3]| -> Result<Vector3<f64>> {
            for (i, &value) in c.iter().enumerate() {
                if !value.is_finite() {
                    return Err(Error::NonFiniteInput { name, index: i + 1, value });
                }
            }
            Ok(Vector3::new(c[0], c[1], c[2]))
        };
        let [w, x, y, z] = self.orientation;
        let orientation = unit_quaternion_from_wxyz(self.orientation)
            .map_err(|e| Error::invalid("baseMotion.orientation", format!("({w}, {x}, {y}, {z})"), e.to_string()))?;
        Ok(BaseMotion {
            position: v("baseMotion.position", &self.position)?,
            orientation,
            velocity: v("baseMotion.velocity", &self.velocity)?,
            angular_velocity: v("baseMotion.angularVelocity", &self.angular_velocity)?,
            acceleration: v("baseMotion.acceleration", &self.acceleration)?,
            angular_acceleration: v("baseMotion.angularAcceleration", &self.angular_acceleration)?,
        })
    }
}

impl ServicerInputs {
    /// The start values: a target at rest at `pose`, zero torque and wrench.
    pub fn at_rest(position: Vector3<f64>, orientation: UnitQuaternion<f64>) -> Self {
        ServicerInputs {
            target: TargetInputs::from_sample(&TargetSample::at_rest(position, orientation)),
            tau_command: Vector7::zeros(),
            fe: Vector6::zeros(),
            base_motion: BaseMotionInputs::default(),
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
        Var::real("baseMotion.position", |m: &I, i| m.base_motion.position[i])
            .set_real(|m, i, v| m.base_motion.position[i] = v)
            .input()
            .array(3)
            .start(0.0)
            .unit("m")
            .describe("Prescribed base (baseMode = 1): base centre of mass, inertial frame, sampled every controlPeriod"),
        Var::real("baseMotion.orientation", |m: &I, i| m.base_motion.orientation[i])
            .set_real(|m, i, v| m.base_motion.orientation[i] = v)
            .input()
            .array(4)
            .starts(&[1.0, 0.0, 0.0, 0.0])
            .describe("Prescribed base (baseMode = 1): base attitude, quaternion (w, x, y, z), base to inertial, normalized on use"),
        Var::real("baseMotion.velocity", |m: &I, i| m.base_motion.velocity[i])
            .set_real(|m, i, v| m.base_motion.velocity[i] = v)
            .input()
            .array(3)
            .start(0.0)
            .unit("m/s")
            .describe("Prescribed base (baseMode = 1): base centre-of-mass velocity, inertial frame"),
        Var::real("baseMotion.angularVelocity", |m: &I, i| m.base_motion.angular_velocity[i])
            .set_real(|m, i, v| m.base_motion.angular_velocity[i] = v)
            .input()
            .array(3)
            .start(0.0)
            .unit("rad/s")
            .describe("Prescribed base (baseMode = 1): base angular velocity, inertial frame"),
        Var::real("baseMotion.acceleration", |m: &I, i| m.base_motion.acceleration[i])
            .set_real(|m, i, v| m.base_motion.acceleration[i] = v)
            .input()
            .array(3)
            .start(0.0)
            .unit("m/s2")
            .describe("Prescribed base (baseMode = 1): base centre-of-mass acceleration, inertial frame, held over the control period"),
        Var::real("baseMotion.angularAcceleration", |m: &I, i| m.base_motion.angular_acceleration[i])
            .set_real(|m, i, v| m.base_motion.angular_acceleration[i] = v)
            .input()
            .array(3)
            .start(0.0)
            .unit("rad/s2")
            .describe("Prescribed base (baseMode = 1): base angular acceleration, inertial frame, held over the control period"),
    ]
}
