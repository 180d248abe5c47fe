//! Holds and extrapolations over a period: a motion with its acceleration held, the joints'
//! second-order hold, and the pose and quaternion helpers of the integrations.

use nalgebra::{Quaternion, SVector, UnitQuaternion, Vector3};

use crate::dynamics::motion::Motion;
use crate::robot::VectorJ;

/// Pose vector [c (3), quaternion w, x, y, z (4)].
pub(super) type Pose = SVector<f64, 7>;

pub(super) fn pose_of(position: &Vector3<f64>, r: &UnitQuaternion<f64>) -> Pose {
    Pose::from_column_slice(&[position.x, position.y, position.z, r.w, r.i, r.j, r.k])
}

pub(super) fn quaternion_of(v: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(v[0], v[1], v[2], v[3]))
}

/// ½ [0; ω] ⊗ q with ω inertial, as [w, x, y, z].
pub(super) fn quaternion_rate(q: &[f64], w: &Vector3<f64>) -> [f64; 4] {
    let dq = Quaternion::new(0.0, w.x, w.y, w.z) * Quaternion::new(q[0], q[1], q[2], q[3]) * 0.5;
    [dq.w, dq.i, dq.j, dq.k]
}

/// The motion at `tau` after `m`, with its acceleration held: what the servicer's prescribed
/// base does over a period (position and attitude to second order).
pub fn extrapolate(m: &Motion, tau: f64) -> Motion {
    if tau == 0.0 {
        return *m;
    }
    let rotation = m.angular_velocity * tau + m.angular_acceleration * (0.5 * tau * tau);
    Motion {
        position: m.position + m.velocity * tau + m.acceleration * (0.5 * tau * tau),
        orientation: UnitQuaternion::from_scaled_axis(rotation) * m.orientation,
        velocity: m.velocity + m.acceleration * tau,
        angular_velocity: m.angular_velocity + m.angular_acceleration * tau,
        ..*m
    }
}

/// The joints over a period from sample k: q(τ) = q_k + τ q̇_k + ½ τ² q̈_k, q̇(τ) = q̇_k + τ q̈_k,
/// with q̈_k = (q̇_k − q̇_{k−1})/T (second-order hold from the last two samples).
pub(super) struct JointHold {
    pub(super) q: VectorJ,
    pub(super) q_dot: VectorJ,
    pub(super) q_ddot: VectorJ,
}

impl JointHold {
    pub(super) fn at(&self, tau: f64) -> (VectorJ, VectorJ) {
        (self.q + self.q_dot * tau + self.q_ddot * (0.5 * tau * tau), self.q_dot + self.q_ddot * tau)
    }
}
