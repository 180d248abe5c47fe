//! Cartesian impedance control (paper §3): pose and twist errors (eq. 5–7) and the quaternion
//! and Euler-angle helpers they rest on.
//!
//! Conventions: inertial frame I, 6-vectors [linear; angular], quaternions scalar-first
//! (w, x, y, z), errors "current minus target" so that restoring wrenches carry a minus sign.

mod errors;
mod quaternion;

pub use errors::{error_quaternion, orientation_error, pose_error, position_error, twist_error};
pub use quaternion::{
    positive_hemisphere, quaternion_from_rotation, rotation_angle, rotation_from_quaternion,
    unit_quaternion_from_wxyz, wxyz, Euler321, MIN_QUATERNION_NORM,
};
