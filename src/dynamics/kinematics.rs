//! Forward kinematics of the floating chain: poses, inertias and motion subspaces in the
//! inertial frame, then body twists.

use nalgebra::{Isometry3, Matrix3, SVector, Translation3, UnitQuaternion, Vector3, Vector6};

use crate::robot::{Body, Data, JointKind, Model, Turn};
use crate::spatial::{skew, spatial, SpatialInertia};

/// Poses of all link frames and of the flange, body inertias about the origin and the motion
/// subspaces, for base COM `base_position`, base attitude `base_orientation` and joints `q`.
pub fn forward_kinematics<const N: usize, const V: usize>(
    model: &Model<N>,
    data: &mut Data<N, V>,
    base_position: &Vector3<f64>,
    base_orientation: &UnitQuaternion<f64>,
    q: &SVector<f64, N>,
) {
    let r0 = base_orientation.to_rotation_matrix().into_inner();
    data.base_com = *base_position;
    data.rotation[0] = r0;
    data.position[0] = base_position - r0 * model.base.com;
    data.inertia[0] =
        SpatialInertia::from_com(model.base.mass, base_position, &(turn_inertia(&r0, &model.base) * r0.transpose()));
    let mut s = nalgebra::Matrix6::identity();
    s.fixed_view_mut::<3, 3>(0, 3).copy_from(&skew(base_position));
    data.base_subspace = s;

    for i in 0..N {
        let joint = &model.joints[i];
        let link = &model.links[i];
        // The parent frame is read and the child's written in place (no 3×3 copies).
        let (parents, children) = data.rotation.split_at_mut(i + 1);
        let rp = &parents[i];
        let pp = data.position[i];
        let origin = pp + rp * joint.origin_translation;
        let turned;
        let r_joint = if joint.origin_is_identity() {
            rp
        } else {
            turned = rp * joint.origin_rotation();
            &turned
        };
        let axis = joint.axis().into_inner();
        let axis_parent = match joint.turn() {
            Turn::Coordinate { k, sign, .. } => r_joint.column(k) * sign,
            Turn::General => r_joint * axis,
        };
        let rotation = &mut children[0];
        let position = match joint.kind {
            JointKind::Revolute => {
                rotate_about(r_joint, joint.turn(), &axis, q[i], rotation);
                data.joint_subspace[i] = spatial(origin.cross(&axis_parent), axis_parent);
                origin
            }
            JointKind::Prismatic => {
                // The child frame slides along the axis, turned as the joint frame.
                *rotation = *r_joint;
                data.joint_subspace[i] = spatial(axis_parent, Vector3::zeros());
                origin + axis_parent * q[i]
            }
        };
        data.position[i + 1] = position;
        let com = position + *rotation * link.com;
        data.inertia[i + 1] =
            SpatialInertia::from_com(link.mass, &com, &(turn_inertia(rotation, link) * rotation.transpose()));
    }
    let (rl, pl) = (data.rotation[N], data.position[N]);
    data.flange_position = pl + rl * model.flange_translation;
    data.flange_rotation = rl * model.flange_rotation;
}

/// `r · R(axis, angle)`: Rodrigues, R = cos·1 + sin·[a]× + (1 − cos)·a aᵀ; about ±e_k of the
/// joint frame (`turn`, decided once per joint) on two columns only.
#[inline]
fn rotate_about(r: &Matrix3<f64>, turn: Turn, axis: &Vector3<f64>, angle: f64, out: &mut Matrix3<f64>) {
    let (sin, cos) = crate::dynamics::trig::sin_cos(angle);
    match turn {
        Turn::Coordinate { k, others: (i, j), sign } => {
            // Rotation about e_k mixes the two other columns (i, j) cyclically after k.
            let sin = sign * sin;
            let (ci, cj) = (r.column(i), r.column(j));
            out.set_column(k, &r.column(k));
            out.set_column(i, &(ci * cos + cj * sin));
            out.set_column(j, &(cj * cos - ci * sin));
        }
        Turn::General => {
            *out = r * (Matrix3::identity() * cos + skew(axis) * sin + axis * axis.transpose() * (1.0 - cos))
        }
    }
}

/// `R I_c` of `body`: a column scaling when its inertia is diagonal.
#[inline(always)]
fn turn_inertia(r: &Matrix3<f64>, body: &Body) -> Matrix3<f64> {
    let i = body.inertia();
    if body.inertia_is_diagonal() {
        let mut out = *r;
        for k in 0..3 {
            let d = i[(k, k)];
            out[(0, k)] *= d;
            out[(1, k)] *= d;
            out[(2, k)] *= d;
        }
        out
    } else {
        r * i
    }
}

/// `S_b x` for a base motion `x = [v; ω]` of the base COM (velocity or acceleration): the motion
/// at the inertial origin, `[v + c × ω; ω]`, since `forward_kinematics` builds
/// `S_b = [1, [c]×; 0, 1]` (kept in `data.base_subspace` for its columns; its transpose is
/// `crba::base_transpose_apply`).
#[inline]
pub fn base_motion<const N: usize, const V: usize>(data: &Data<N, V>, x: &Vector6<f64>) -> Vector6<f64> {
    let (v, w) = (Vector3::new(x[0], x[1], x[2]), Vector3::new(x[3], x[4], x[5]));
    spatial(v + data.base_com.cross(&w), w)
}

/// Body twists at the origin for generalized velocity ν (requires [`forward_kinematics`]):
/// `V_0 = S_b ν_b`, `V_i = V_{i−1} + S_i q̇_i`.
pub fn forward_velocities<const N: usize, const V: usize>(data: &mut Data<N, V>, nu: &SVector<f64, V>) {
    // The twist is carried in a local and each body's stored once.
    let mut twist = base_motion(data, &nu.fixed_rows::<6>(0).into_owned());
    data.velocity[0] = twist;
    for i in 0..N {
        twist += data.joint_subspace[i] * nu[6 + i];
        data.velocity[i + 1] = twist;
    }
}

/// Flange pose in the inertial frame (requires [`forward_kinematics`]).
pub fn flange_pose<const N: usize, const V: usize>(data: &Data<N, V>) -> Isometry3<f64> {
    let rot = nalgebra::Rotation3::from_matrix_unchecked(data.flange_rotation);
    Isometry3::from_parts(Translation3::from(data.flange_position), UnitQuaternion::from_rotation_matrix(&rot))
}

/// Flange twist `[v_e; ω_e]` in the inertial frame (requires [`forward_velocities`]).
pub fn flange_twist<const N: usize, const V: usize>(data: &Data<N, V>) -> Vector6<f64> {
    crate::spatial::motion_at_point(&data.velocity[N], &data.flange_position)
}

/// Spatial acceleration of the last link (Featherstone's, at the inertial origin) for generalized
/// velocity `nu` and acceleration `nu_dot` (requires [`forward_kinematics`]; fills the twists).
pub fn last_link_acceleration<const N: usize, const V: usize>(
    data: &mut Data<N, V>,
    nu: &SVector<f64, V>,
    nu_dot: &SVector<f64, V>,
) -> Vector6<f64> {
    use crate::spatial::cross_motion;
    forward_velocities(data, nu);
    let nu_dot_b: Vector6<f64> = nu_dot.fixed_rows::<6>(0).into_owned();
    let v = Vector3::new(nu[0], nu[1], nu[2]);
    let w = Vector3::new(nu[3], nu[4], nu[5]);
    let mut a = base_motion(data, &nu_dot_b) + spatial(v.cross(&w), Vector3::zeros());
    for i in 0..N {
        let s = data.joint_subspace[i];
        a += s * nu_dot[6 + i] + cross_motion(&data.velocity[i + 1], &s) * nu[6 + i];
    }
    a
}

/// Classical acceleration of the flange `[a_e; α_e]` (linear acceleration of the flange origin,
/// angular acceleration; inertial) for generalized acceleration `nu_dot`, i.e. `J ν̇ + J̇ ν`
/// (requires [`forward_kinematics`]; fills the twists). Gravity plays no part: this is kinematics.
pub fn flange_acceleration<const N: usize, const V: usize>(
    data: &mut Data<N, V>,
    nu: &SVector<f64, V>,
    nu_dot: &SVector<f64, V>,
) -> Vector6<f64> {
    use crate::spatial::{angular, linear};
    let a = last_link_acceleration(data, nu, nu_dot);
    // Spatial → classical: a_p = v̇_O + ω̇ × p + ω × v_p.
    let p = data.flange_position;
    let twist = flange_twist(data);
    let (omega, v_p) = (angular(&twist), linear(&twist));
    let alpha = angular(&a);
    spatial(linear(&a) + alpha.cross(&p) + omega.cross(&v_p), alpha)
}

#[cfg(test)]
mod tests {
    use super::rotate_about;
    use crate::robot::{Joint, Turn};
    use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

    #[test]
    fn fast_axis_rotation_equals_the_general_formula() {
        let r = Rotation3::from_euler_angles(0.3, -0.7, 1.1).into_inner();
        let axes =
            [Vector3::x(), Vector3::y(), Vector3::z(), Vector3::new(0.6, 0.0, 0.8), -Vector3::z(), -Vector3::x()];
        for axis in axes {
            let joint = Joint::new(
                "j".into(),
                Matrix3::identity(),
                Vector3::zeros(),
                Unit::new_normalize(axis),
                (-1.0, 1.0),
                (0.0, 0.0),
            );
            let coordinate = axis.iter().filter(|v| **v != 0.0).count() == 1;
            assert_eq!(matches!(joint.turn(), Turn::Coordinate { .. }), coordinate, "axis {axis:?}");
            for angle in [-2.0, 0.0, 0.4, 3.0] {
                let expected = r * Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle).into_inner();
                let (mut fast, mut general) = (Matrix3::zeros(), Matrix3::zeros());
                rotate_about(&r, joint.turn(), &axis, angle, &mut fast);
                rotate_about(&r, Turn::General, &axis, angle, &mut general);
                assert!((fast - expected).amax() < 1e-15, "axis {axis:?}, angle {angle}");
                assert!((general - expected).amax() < 1e-15, "axis {axis:?}, angle {angle}");
            }
        }
    }
}
