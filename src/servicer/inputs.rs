//! The inputs of the closed loop, as the loop holds them between steps. Their start values are
//! [`ServicerInputs::at_rest`] at the initial flange pose ([`initial_flange_pose`]); the FMU's
//! rows read theirs from there, never typed by hand.

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use crate::control::trajectory::{MotionInputs, TargetInputs, TargetSample};
use crate::control::unit_quaternion_from_wxyz;
use crate::dynamics::kinematics::{flange_pose, forward_kinematics};
use crate::error::{Error, Result};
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
