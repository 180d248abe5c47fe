//! Cartesian impedance control (paper §3): pose and twist errors (eq. 5–7), the quaternion and
//! Euler-angle helpers they rest on, the operational-space quantities and the two control laws.
//!
//! Conventions: inertial frame I, 6-vectors [linear; angular], quaternions scalar-first
//! (w, x, y, z), errors "current minus target" so that restoring wrenches carry a minus sign.

mod context;
mod errors;
mod inverse_dynamics;
mod jacobian_transpose;
mod law;
pub mod linearized;
mod operational_space;
mod quaternion;
pub mod trajectory;

pub use context::{ControlContext, SampledRobot};
pub use inverse_dynamics::{inverse_dynamics_torque, wrench_acceleration, InverseDynamicsGains};
pub use jacobian_transpose::{jacobian_transpose_torque, JacobianTransposeGains};
pub use law::ControlLaw;
pub use operational_space::{
    restoring_wrench, sigma_min, singularity_measure, OperationalSpace, MAX_REGULARIZATION, SINGULARITY_THRESHOLD,
};

pub use errors::{error_quaternion, orientation_error, pose_error, position_error, twist_error};
pub use quaternion::{
    positive_hemisphere, quaternion_from_rotation, rotation_angle, rotation_from_quaternion, unit_quaternion_from_wxyz,
    wxyz, Euler321, MIN_QUATERNION_NORM,
};
