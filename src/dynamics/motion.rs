//! Pose, twist and acceleration of a frame, all inertial: the one record of a moving frame that
//! the controllers' target, the prescribed base, the tumbling target's grasp point and the base
//! emulator's command share, and its layout in the state format.

use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

use crate::codec::{StateReader, StateWriter};
use crate::error::{Error, Result};
use crate::spatial::spatial;

/// One field of a [`Motion`], for the outputs that are motions (the grasp point's, the emulated
/// base's): its length and its values follow from it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    Position,
    Orientation,
    Velocity,
    AngularVelocity,
    Acceleration,
    AngularAcceleration,
}

impl Field {
    /// Number of elements (the orientation as w, x, y, z).
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        match self {
            Field::Orientation => 4,
            Field::Position
            | Field::Velocity
            | Field::AngularVelocity
            | Field::Acceleration
            | Field::AngularAcceleration => 3,
        }
    }
}

/// Pose, twist [v; ω] and its derivative [a; α] of a frame, inertial.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// p, m.
    pub position: Vector3<f64>,
    /// R (frame to inertial).
    pub orientation: UnitQuaternion<f64>,
    /// ṗ, m/s.
    pub velocity: Vector3<f64>,
    /// ω, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// p̈, m/s².
    pub acceleration: Vector3<f64>,
    /// ω̇, rad/s².
    pub angular_acceleration: Vector3<f64>,
}

impl Default for Motion {
    /// At rest at the origin with identity orientation.
    fn default() -> Self {
        Motion::at_rest(Vector3::zeros(), UnitQuaternion::identity())
    }
}

impl Motion {
    /// At rest at `position` with `orientation`.
    pub fn at_rest(position: Vector3<f64>, orientation: UnitQuaternion<f64>) -> Self {
        let z = Vector3::zeros();
        Motion { position, orientation, velocity: z, angular_velocity: z, acceleration: z, angular_acceleration: z }
    }

    /// The twist [v; ω] (ẋ_t of the controllers, ν_b of a base).
    pub fn twist(&self) -> Vector6<f64> {
        spatial(self.velocity, self.angular_velocity)
    }

    /// Its derivative [a; α] (ẍ_t of eq. 15, ν̇_b of a base).
    pub fn twist_rate(&self) -> Vector6<f64> {
        spatial(self.acceleration, self.angular_acceleration)
    }

    /// The orientation as (w, x, y, z), the order of the FMI variables.
    pub fn wxyz(&self) -> [f64; 4] {
        let q = &self.orientation;
        [q.w, q.i, q.j, q.k]
    }

    /// Element `i` of `field` (the orientation as w, x, y, z).
    pub fn get(&self, field: Field, i: usize) -> f64 {
        match field {
            Field::Position => self.position[i],
            Field::Orientation => self.wxyz()[i],
            Field::Velocity => self.velocity[i],
            Field::AngularVelocity => self.angular_velocity[i],
            Field::Acceleration => self.acceleration[i],
            Field::AngularAcceleration => self.angular_acceleration[i],
        }
    }

    /// Whether every element of `field` is finite: a finite input can still overflow a motion
    /// derived from it (no short-circuit: outputs are checked every step).
    pub fn is_finite(&self, field: Field) -> bool {
        let finite = |x: &[f64]| x.iter().fold(true, |ok, v| ok & v.is_finite());
        match field {
            Field::Position => finite(self.position.as_slice()),
            Field::Orientation => finite(&self.wxyz()),
            Field::Velocity => finite(self.velocity.as_slice()),
            Field::AngularVelocity => finite(self.angular_velocity.as_slice()),
            Field::Acceleration => finite(self.acceleration.as_slice()),
            Field::AngularAcceleration => finite(self.angular_acceleration.as_slice()),
        }
    }
}

/// Appends `m`: position, orientation (w, x, y, z), velocity, angular velocity, acceleration,
/// angular acceleration, each as a length-prefixed array.
pub fn write_motion(w: &mut StateWriter, m: &Motion) {
    w.f64s(m.position.as_slice());
    w.f64s(&m.wxyz());
    for v in [&m.velocity, &m.angular_velocity, &m.acceleration, &m.angular_acceleration] {
        w.f64s(v.as_slice());
    }
}

/// Reads what [`write_motion`] wrote; checks that it is finite with a unit orientation (the
/// bytes may be forged).
pub fn read_motion(r: &mut StateReader<'_>) -> Result<Motion> {
    let bad = |m: String| Error::Snapshot(m);
    let mut v = [Vector3::zeros(); 5];
    let mut q = [0.0; 4];
    r.f64s_into(v[0].as_mut_slice()).map_err(bad)?;
    r.f64s_into(&mut q).map_err(bad)?;
    for x in v.iter_mut().skip(1) {
        r.f64s_into(x.as_mut_slice()).map_err(bad)?;
    }
    let quaternion = Quaternion::new(q[0], q[1], q[2], q[3]);
    if !v.iter().flat_map(|x| x.iter()).chain(q.iter()).all(|x| x.is_finite()) || (quaternion.norm() - 1.0).abs() > 1e-9
    {
        return Err(bad("a saved motion is not finite or its orientation is not a unit quaternion".into()));
    }
    Ok(Motion {
        position: v[0],
        orientation: UnitQuaternion::new_unchecked(quaternion),
        velocity: v[1],
        angular_velocity: v[2],
        acceleration: v[3],
        angular_acceleration: v[4],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Motion {
        Motion {
            position: Vector3::new(0.1, 0.2, 0.3),
            orientation: UnitQuaternion::from_euler_angles(0.7, -0.4, 1.2),
            velocity: Vector3::new(1.0, 2.0, 3.0),
            angular_velocity: Vector3::new(4.0, 5.0, 6.0),
            acceleration: Vector3::new(7.0, 8.0, 9.0),
            angular_acceleration: Vector3::new(10.0, 11.0, 12.0),
        }
    }

    #[test]
    fn twists_stack_linear_over_angular() {
        let m = sample();
        assert_eq!(m.twist(), Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0));
        assert_eq!(m.twist_rate(), Vector6::new(7.0, 8.0, 9.0, 10.0, 11.0, 12.0));
        let rest = Motion::at_rest(m.position, m.orientation);
        assert_eq!((rest.twist(), rest.twist_rate()), (Vector6::zeros(), Vector6::zeros()));
        assert_eq!(Motion::default(), Motion::at_rest(Vector3::zeros(), UnitQuaternion::identity()));
    }

    #[test]
    fn fields_read_and_check_their_elements() {
        let mut m = sample();
        assert_eq!(m.get(Field::Orientation, 0), m.orientation.w);
        assert_eq!(m.get(Field::AngularAcceleration, 2), 12.0);
        let fields = [
            Field::Position,
            Field::Orientation,
            Field::Velocity,
            Field::AngularVelocity,
            Field::Acceleration,
            Field::AngularAcceleration,
        ];
        assert_eq!(fields.map(Field::len).iter().sum::<usize>(), 19);
        assert!(fields.iter().all(|&f| m.is_finite(f)));
        m.acceleration.y = f64::INFINITY;
        m.angular_velocity.x = f64::NAN;
        let bad: Vec<Field> = fields.into_iter().filter(|&f| !m.is_finite(f)).collect();
        assert_eq!(bad, [Field::AngularVelocity, Field::Acceleration]);
    }

    #[test]
    fn round_trips_through_the_state_format_and_refuses_forged_bytes() {
        let m = sample();
        let mut w = StateWriter::new();
        write_motion(&mut w, &m);
        let bytes = w.into_bytes();
        // Six length-prefixed arrays of 3, 4, 3, 3, 3, 3 values.
        assert_eq!(bytes.len(), 8 * (6 + 19));
        assert_eq!(read_motion(&mut StateReader::new(&bytes)).unwrap(), m);
        let mut forged = Motion::at_rest(m.position, m.orientation);
        forged.orientation = UnitQuaternion::new_unchecked(Quaternion::new(2.0, 0.0, 0.0, 0.0));
        let mut w = StateWriter::new();
        write_motion(&mut w, &forged);
        assert!(matches!(read_motion(&mut StateReader::new(&w.into_bytes())), Err(Error::Snapshot(_))));
    }
}
