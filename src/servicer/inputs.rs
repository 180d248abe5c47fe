//! The inputs of the closed loop, as the loop holds them between steps. Their start values are
//! [`ServicerInputs::at_rest`] at the initial flange pose ([`initial_flange_pose`]); the FMU's
//! rows read theirs from there, never typed by hand.

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use crate::control::unit_quaternion_from_wxyz;
use crate::dynamics::kinematics::{flange_pose, forward_kinematics};
use crate::dynamics::motion::Motion;
use crate::error::{Error, Quantity, Result};
use crate::robot::{Data, Model, VectorJ};

/// Inputs of the closed loop, held between calls to [`super::Servicer::advance`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServicerInputs {
    /// `target.*`: the target with `trajectory = 0`.
    pub target: MotionInputs,
    /// `tauCommand` (N·m), used by controller 0.
    pub tau_command: VectorJ,
    /// `Fe` = [force; torque about the flange origin] applied to the flange (inertial).
    pub fe: Vector6<f64>,
    /// `baseMotion.*`: the base motion with a prescribed base (`baseMode = 1`, `docs/model.md` §8).
    pub base_motion: MotionInputs,
    /// `actuation.*` = [force; torque about the base centre of mass] on the base, base frame: the
    /// spacecraft's thrusters and reaction wheels (free floating only, `docs/model.md` §11).
    pub actuation: Vector6<f64>,
    /// `grasp`: the target becomes fixed to the flange when it turns true (`docs/model.md` §11).
    pub grasp: bool,
}

/// A pose, twist and acceleration as the importer set it, component by component (`target.*`,
/// `baseMotion.*` of docs/model.md §5): kept as set, because an importer may set a quaternion
/// one component at a time and a saved FMU state holds exactly what was set. The orientation is
/// (w, x, y, z) and need not be normalized; [`MotionInputs::to_motion`] checks and converts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionInputs {
    /// Position, m.
    pub position: [f64; 3],
    /// Orientation (w, x, y, z).
    pub orientation: [f64; 4],
    /// Velocity, m/s.
    pub velocity: [f64; 3],
    /// Angular velocity, rad/s.
    pub angular_velocity: [f64; 3],
    /// Acceleration, m/s².
    pub acceleration: [f64; 3],
    /// Angular acceleration, rad/s².
    pub angular_acceleration: [f64; 3],
}

/// The loop's input quantities, in the order the FMU declares them. Each is declared here once
/// with its length and its words; errors carry the input ([`crate::error::Quantity`]), and the
/// FMU's row names its variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    TargetPosition,
    TargetOrientation,
    TargetVelocity,
    TargetAngularVelocity,
    TargetAcceleration,
    TargetAngularAcceleration,
    MotorTorqueCommand,
    FlangeWrench,
    BasePosition,
    BaseOrientation,
    BaseVelocity,
    BaseAngularVelocity,
    BaseAcceleration,
    BaseAngularAcceleration,
    ActuationForce,
    ActuationTorque,
    Grasp,
}

impl Input {
    pub const ALL: [Input; 17] = [
        Input::TargetPosition,
        Input::TargetOrientation,
        Input::TargetVelocity,
        Input::TargetAngularVelocity,
        Input::TargetAcceleration,
        Input::TargetAngularAcceleration,
        Input::MotorTorqueCommand,
        Input::FlangeWrench,
        Input::BasePosition,
        Input::BaseOrientation,
        Input::BaseVelocity,
        Input::BaseAngularVelocity,
        Input::BaseAcceleration,
        Input::BaseAngularAcceleration,
        Input::ActuationForce,
        Input::ActuationTorque,
        Input::Grasp,
    ];

    /// Number of elements (quaternions as w, x, y, z).
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        match self {
            Input::TargetOrientation | Input::BaseOrientation => 4,
            Input::MotorTorqueCommand => crate::robot::NJ,
            Input::FlangeWrench => 6,
            Input::Grasp => 1,
            Input::TargetPosition
            | Input::TargetVelocity
            | Input::TargetAngularVelocity
            | Input::TargetAcceleration
            | Input::TargetAngularAcceleration
            | Input::BasePosition
            | Input::BaseVelocity
            | Input::BaseAngularVelocity
            | Input::BaseAcceleration
            | Input::BaseAngularAcceleration
            | Input::ActuationForce
            | Input::ActuationTorque => 3,
        }
    }

    /// Whether it is an array (its FMI variable `name[1..len]`; `tauCommand` even for a
    /// one-joint arm).
    pub fn is_array(self) -> bool {
        self != Input::Grasp
    }
}

/// An input in the model's words (errors name it so; the FMU names its variable).
impl Quantity for Input {
    fn words(&self) -> &'static str {
        match self {
            Input::TargetPosition => "target position",
            Input::TargetOrientation => "target orientation",
            Input::TargetVelocity => "target velocity",
            Input::TargetAngularVelocity => "target angular velocity",
            Input::TargetAcceleration => "target acceleration",
            Input::TargetAngularAcceleration => "target angular acceleration",
            Input::MotorTorqueCommand => "motor torque command",
            Input::FlangeWrench => "flange wrench",
            Input::BasePosition => "prescribed base position",
            Input::BaseOrientation => "prescribed base attitude",
            Input::BaseVelocity => "prescribed base velocity",
            Input::BaseAngularVelocity => "prescribed base angular velocity",
            Input::BaseAcceleration => "prescribed base acceleration",
            Input::BaseAngularAcceleration => "prescribed base angular acceleration",
            Input::ActuationForce => "base actuation force",
            Input::ActuationTorque => "base actuation torque",
            Input::Grasp => "grasp",
        }
    }

    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Input; 17] = Input::ALL;
        &ALL[*self as usize]
    }
}

/// One group of motion inputs, in the order of the fields of [`MotionInputs`]: the errors of
/// [`MotionInputs::to_motion`] name the offending input.
pub type InputGroup = [Input; 6];

/// The target (`trajectory = 0`).
pub const TARGET_INPUTS: InputGroup = [
    Input::TargetPosition,
    Input::TargetOrientation,
    Input::TargetVelocity,
    Input::TargetAngularVelocity,
    Input::TargetAcceleration,
    Input::TargetAngularAcceleration,
];

/// The prescribed base motion (`baseMode = 1`).
pub const BASE_MOTION_INPUTS: InputGroup = [
    Input::BasePosition,
    Input::BaseOrientation,
    Input::BaseVelocity,
    Input::BaseAngularVelocity,
    Input::BaseAcceleration,
    Input::BaseAngularAcceleration,
];

impl Default for MotionInputs {
    /// At rest at the origin with identity orientation (1, 0, 0, 0): for `baseMotion.*`, the
    /// initial base of the free-floating model.
    fn default() -> Self {
        MotionInputs::from_motion(&Motion::default())
    }
}

impl MotionInputs {
    /// The inputs that reproduce `m` (e.g. start values from the initial flange pose).
    pub fn from_motion(m: &Motion) -> Self {
        let a = |v: &Vector3<f64>| [v.x, v.y, v.z];
        MotionInputs {
            position: a(&m.position),
            orientation: m.wxyz(),
            velocity: a(&m.velocity),
            angular_velocity: a(&m.angular_velocity),
            acceleration: a(&m.acceleration),
            angular_acceleration: a(&m.angular_acceleration),
        }
    }

    /// Validates (all finite; orientation normalizable) and converts, with a normalized
    /// orientation; an error names the offending input of `names`.
    pub fn to_motion(&self, names: &InputGroup) -> Result<Motion> {
        let v = |input: Input, c: &[f64; 3]| -> Result<Vector3<f64>> {
            for (i, &value) in c.iter().enumerate() {
                if !value.is_finite() {
                    return Err(Error::non_finite_input(input, i + 1, value));
                }
            }
            Ok(Vector3::new(c[0], c[1], c[2]))
        };
        let [w, x, y, z] = self.orientation;
        let orientation = unit_quaternion_from_wxyz(self.orientation)
            .map_err(|e| Error::invalid(names[1], format!("({w}, {x}, {y}, {z})"), e.to_string()))?;
        Ok(Motion {
            position: v(names[0], &self.position)?,
            orientation,
            velocity: v(names[2], &self.velocity)?,
            angular_velocity: v(names[3], &self.angular_velocity)?,
            acceleration: v(names[4], &self.acceleration)?,
            angular_acceleration: v(names[5], &self.angular_acceleration)?,
        })
    }
}

impl ServicerInputs {
    /// The start values: a target at rest at `pose`, zero torque and wrench.
    pub fn at_rest(position: Vector3<f64>, orientation: UnitQuaternion<f64>) -> Self {
        ServicerInputs {
            target: MotionInputs::from_motion(&Motion::at_rest(position, orientation)),
            tau_command: VectorJ::zeros(),
            fe: Vector6::zeros(),
            base_motion: MotionInputs::default(),
            actuation: Vector6::zeros(),
            grasp: false,
        }
    }
}

/// Initial flange pose of `model` at joint angles `q0` with the base at the origin (identity).
pub fn initial_flange_pose(model: &Model, q0: &VectorJ) -> (Vector3<f64>, UnitQuaternion<f64>) {
    initial_flange_pose_at(model, &Vector3::zeros(), &UnitQuaternion::identity(), q0)
}

/// Flange pose of `model` at joint angles `q0` with the base centre of mass at `base_position`
/// and the base attitude `base_orientation`.
pub fn initial_flange_pose_at(
    model: &Model,
    base_position: &Vector3<f64>,
    base_orientation: &UnitQuaternion<f64>,
    q0: &VectorJ,
) -> (Vector3<f64>, UnitQuaternion<f64>) {
    let mut data: Data = Data::default();
    forward_kinematics(model, &mut data, base_position, base_orientation, q0);
    let pose = flange_pose(&data);
    (pose.translation.vector, pose.rotation)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector4;

    fn inputs() -> MotionInputs {
        MotionInputs {
            position: [0.1, 0.2, 0.3],
            orientation: [0.0, 0.0, 2.0, 0.0],
            velocity: [1.0, 2.0, 3.0],
            angular_velocity: [4.0, 5.0, 6.0],
            acceleration: [7.0, 8.0, 9.0],
            angular_acceleration: [10.0, 11.0, 12.0],
        }
    }

    #[test]
    fn to_motion_normalizes_and_keeps_the_rest() {
        let m = inputs().to_motion(&TARGET_INPUTS).unwrap();
        assert_eq!(m.orientation.coords, Vector4::new(0.0, 1.0, 0.0, 0.0)); // [i j k w]
        assert_eq!(m.position, Vector3::new(0.1, 0.2, 0.3));
        assert_eq!(m.twist(), Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0));
        assert_eq!(m.twist_rate(), Vector6::new(7.0, 8.0, 9.0, 10.0, 11.0, 12.0));
        // q and −q are the same rotation.
        let m = MotionInputs { orientation: [-3.0, 0.0, 0.0, -4.0], ..inputs() }.to_motion(&TARGET_INPUTS).unwrap();
        assert!((m.orientation.w + 0.6).abs() < 1e-15 && (m.orientation.k + 0.8).abs() < 1e-15);
    }

    #[test]
    fn to_motion_names_the_offending_input() {
        let mut i = inputs();
        i.angular_acceleration[1] = f64::NAN;
        for names in [&TARGET_INPUTS, &BASE_MOTION_INPUTS] {
            match i.to_motion(names) {
                Err(Error::NonFiniteInput { input, index, value }) => {
                    assert!(input.is(names[5]) && index == 2);
                    assert!(value.is_nan());
                }
                other => panic!("{other:?}"),
            }
        }
        assert_eq!(BASE_MOTION_INPUTS[5].words(), "prescribed base angular acceleration");
        let zero = MotionInputs { orientation: [0.0; 4], ..inputs() };
        for names in [&TARGET_INPUTS, &BASE_MOTION_INPUTS] {
            let e = zero.to_motion(names).unwrap_err();
            assert!(e.quantity().is_some_and(|q| q.is(names[1])), "{e}");
            assert!(e.to_string().contains("quaternion"), "{e}");
        }
    }

    #[test]
    fn inputs_round_trip_through_motions() {
        let m = Motion {
            position: Vector3::new(0.3, -0.1, 1.6),
            orientation: UnitQuaternion::from_euler_angles(0.7, -0.4, 1.2),
            velocity: Vector3::new(0.01, 0.02, -0.03),
            angular_velocity: Vector3::new(0.0, -0.2, 0.0),
            acceleration: Vector3::new(0.1, 0.0, 0.2),
            angular_acceleration: Vector3::new(0.0, 0.05, 0.0),
        };
        let back = MotionInputs::from_motion(&m).to_motion(&BASE_MOTION_INPUTS).unwrap();
        assert_eq!(back.position, m.position);
        assert!((back.orientation.coords - m.orientation.coords).norm() < 1e-15);
        assert_eq!((back.twist(), back.twist_rate()), (m.twist(), m.twist_rate()));
        assert_eq!(MotionInputs::default().to_motion(&TARGET_INPUTS).unwrap(), Motion::default());
    }
}
