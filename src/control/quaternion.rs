//! Unit quaternions, scalar-first (w, x, y, z), and Euler 321 angles for plots.
//!
//! nalgebra stores a quaternion as `[i, j, k, w]` but its constructor is
//! `Quaternion::new(w, i, j, k)`; every conversion between our scalar-first arrays and nalgebra
//! goes through this module so that ordering is handled in one place.

use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};

use crate::error::{Error, Result};

/// Smallest norm of a quaternion accepted for normalization. A quaternion input is meant to be
/// (close to) unit; one with a norm below this is treated as garbage rather than a direction.
pub const MIN_QUATERNION_NORM: f64 = 1e-9;

/// Normalizes a scalar-first quaternion `[w, x, y, z]` into a [`UnitQuaternion`].
///
/// Errors with [`Error::InvalidQuaternion`] if a component is not finite or the norm is below
/// [`MIN_QUATERNION_NORM`]. The norm is computed after scaling by the largest component, so
/// large finite inputs do not overflow. The sign (hemisphere) is kept as given.
pub fn unit_quaternion_from_wxyz(wxyz: [f64; 4]) -> Result<UnitQuaternion<f64>> {
    let [w, x, y, z] = wxyz;
    let invalid = |norm: f64| Error::InvalidQuaternion { w, x, y, z, norm, min_norm: MIN_QUATERNION_NORM };
    if !wxyz.iter().all(|c| c.is_finite()) {
        // (w² + x² + y² + z²)^½ propagates NaN / inf, which is what the message should show.
        return Err(invalid((w * w + x * x + y * y + z * z).sqrt()));
    }
    let scale = wxyz.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    if scale == 0.0 {
        return Err(invalid(0.0));
    }
    let q = Quaternion::new(w / scale, x / scale, y / scale, z / scale);
    let scaled_norm = q.norm(); // in [1, 2]
    let norm = scale * scaled_norm;
    if norm < MIN_QUATERNION_NORM {
        return Err(invalid(norm));
    }
    Ok(UnitQuaternion::new_unchecked(q / scaled_norm))
}

/// Scalar-first components `[w, x, y, z]` of a unit quaternion (sign kept as stored).
pub fn wxyz(q: &UnitQuaternion<f64>) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

/// The representative of `q`'s rotation with w ≥ 0 (q and −q are the same rotation).
pub fn positive_hemisphere(q: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    if q.w < 0.0 {
        UnitQuaternion::new_unchecked(-q.into_inner())
    } else {
        *q
    }
}

/// Rotation matrix of a unit quaternion.
pub fn rotation_from_quaternion(q: &UnitQuaternion<f64>) -> Rotation3<f64> {
    q.to_rotation_matrix()
}

/// Unit quaternion of a rotation matrix, in the positive hemisphere (w ≥ 0).
pub fn quaternion_from_rotation(r: &Rotation3<f64>) -> UnitQuaternion<f64> {
    positive_hemisphere(&UnitQuaternion::from_rotation_matrix(r))
}

/// Rotation angle of `q` in [0, π], hemisphere-safe (q and −q give the same angle) and accurate
/// for small angles (2·atan2(|v|, |w|) instead of 2·acos(w)).
pub fn rotation_angle(q: &UnitQuaternion<f64>) -> f64 {
    2.0 * q.imag().norm().atan2(q.w.abs())
}

/// Euler 321 angles (paper §4, used for plots of the error rotation):
/// R = Rot_z(ψ) · Rot_y(θ) · Rot_x(φ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Euler321 {
    /// ψ, yaw about z, in (−π, π].
    pub yaw: f64,
    /// θ, pitch about y, in [−π/2, π/2].
    pub pitch: f64,
    /// φ, roll about x, in (−π, π].
    pub roll: f64,
}

impl Euler321 {
    /// Angles of a rotation. Roll is taken from Rot_z(ψ)ᵀ·R (Day's method), so the angles
    /// reproduce R to rounding even arbitrarily close to gimbal lock (|θ| = π/2), where only
    /// ψ ∓ φ is defined; exactly at the lock (cos θ = 0) yaw is 0 and roll carries it all.
    pub fn from_rotation(r: &Rotation3<f64>) -> Self {
        let m: &Matrix3<f64> = r.matrix();
        // cos θ from the first column: better conditioned near ±π/2 than sqrt(1 − sin²θ).
        let cos_pitch = m[(0, 0)].hypot(m[(1, 0)]);
        let pitch = (-m[(2, 0)]).atan2(cos_pitch);
        let yaw = if cos_pitch > 0.0 { m[(1, 0)].atan2(m[(0, 0)]) } else { 0.0 };
        let (s, c) = yaw.sin_cos();
        // Row 1 of Rot_z(ψ)ᵀ R = Rot_y(θ) Rot_x(φ) is (0, cos φ, −sin φ).
        let roll = (s * m[(0, 2)] - c * m[(1, 2)]).atan2(c * m[(1, 1)] - s * m[(0, 1)]);
        Euler321 { yaw, pitch, roll }
    }

    /// Angles of a unit quaternion's rotation.
    pub fn from_quaternion(q: &UnitQuaternion<f64>) -> Self {
        Self::from_rotation(&q.to_rotation_matrix())
    }

    /// The rotation Rot_z(ψ) · Rot_y(θ) · Rot_x(φ).
    pub fn to_rotation(&self) -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Vector3::z_axis(), self.yaw)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), self.pitch)
            * Rotation3::from_axis_angle(&Vector3::x_axis(), self.roll)
    }

    /// `[ψ, θ, φ]`, the paper's plotting order.
    pub fn to_vector(&self) -> Vector3<f64> {
        Vector3::new(self.yaw, self.pitch, self.roll)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn scalar_first_ordering_reaches_nalgebra_correctly() {
        // (cos 45°, 0, 0, sin 45°) is +90° about z: it maps x onto y.
        let h = FRAC_PI_2 / 2.0;
        let q = unit_quaternion_from_wxyz([h.cos(), 0.0, 0.0, h.sin()]).unwrap();
        let v = q * Vector3::x();
        assert!((v - Vector3::y()).norm() < 1e-15, "{v}");
        assert_eq!(q.w, h.cos());
        assert_eq!(wxyz(&q), [h.cos(), 0.0, 0.0, h.sin()]);
        // Same through the rotation matrix.
        let r = rotation_from_quaternion(&q);
        assert!((r * Vector3::x() - Vector3::y()).norm() < 1e-15);
    }

    #[test]
    fn normalizes_non_unit_input_and_keeps_sign() {
        let q = unit_quaternion_from_wxyz([-2.0, 0.0, 4.0, 4.0]).unwrap();
        let c = wxyz(&q);
        let expect = [-1.0 / 3.0, 0.0, 2.0 / 3.0, 2.0 / 3.0];
        for i in 0..4 {
            assert!((c[i] - expect[i]).abs() < 1e-15, "{c:?}");
        }
        // Huge and tiny but admissible norms.
        let q = unit_quaternion_from_wxyz([1e300, 1e300, 0.0, 0.0]).unwrap();
        assert!((q.w - 0.5_f64.sqrt()).abs() < 1e-15 && (q.i - 0.5_f64.sqrt()).abs() < 1e-15);
        let q = unit_quaternion_from_wxyz([0.0, 0.0, 3e-9, 4e-9]).unwrap();
        assert!((q.j - 0.6).abs() < 1e-15 && (q.k - 0.8).abs() < 1e-15);
    }

    #[test]
    fn rejects_zero_tiny_and_non_finite_quaternions_with_the_numbers() {
        match unit_quaternion_from_wxyz([0.0; 4]) {
            Err(Error::InvalidQuaternion { norm, min_norm, .. }) => {
                assert_eq!(norm, 0.0);
                assert_eq!(min_norm, MIN_QUATERNION_NORM);
            }
            other => panic!("expected InvalidQuaternion, got {other:?}"),
        }
        match unit_quaternion_from_wxyz([3e-10, 0.0, 0.0, 4e-10]) {
            Err(Error::InvalidQuaternion { w, z, norm, .. }) => {
                assert_eq!((w, z), (3e-10, 4e-10));
                assert!((norm - 5e-10).abs() < 1e-24);
            }
            other => panic!("expected InvalidQuaternion, got {other:?}"),
        }
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..4 {
                let mut c = [1.0, 0.0, 0.0, 0.0];
                c[i] = bad;
                let e = unit_quaternion_from_wxyz(c).unwrap_err();
                assert!(matches!(e, Error::InvalidQuaternion { norm, .. } if !norm.is_finite()));
            }
        }
        let msg = unit_quaternion_from_wxyz([0.0; 4]).unwrap_err().to_string();
        assert!(msg.contains("(0, 0, 0, 0)") && msg.contains("norm 0"), "{msg}");
    }

    #[test]
    fn rotation_round_trip_and_hemisphere() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for _ in 0..500 {
            let c: [f64; 4] = [
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            ];
            let Ok(q) = unit_quaternion_from_wxyz(c) else {
                continue;
            };
            let r = rotation_from_quaternion(&q);
            let back = quaternion_from_rotation(&r);
            assert!(back.w >= 0.0);
            // Same rotation, and equal to ±q component-wise.
            let p = positive_hemisphere(&q);
            assert!(p.w >= 0.0);
            assert!((back.coords - p.coords).norm() < 1e-14, "{back} vs {p}");
            let neg = UnitQuaternion::new_unchecked(-q.into_inner());
            assert_eq!(positive_hemisphere(&neg).coords, p.coords);
            assert!((rotation_from_quaternion(&neg).matrix() - r.matrix()).norm() < 1e-15);
            assert_eq!(rotation_angle(&neg), rotation_angle(&q));
        }
    }

    #[test]
    fn rotation_angle_is_accurate_for_small_and_large_angles() {
        for &a in &[0.0, 1e-12, 1e-8, 1e-3, 1.0, 3.0, PI - 1e-9] {
            let q = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), a);
            let got = rotation_angle(&q);
            assert!((got - a).abs() <= 4.0 * f64::EPSILON * a.max(1e-300), "{a}: {got}");
        }
        // Beyond π the same rotation is the one of angle 2π − a about the opposite axis.
        let q = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 4.0);
        assert!((rotation_angle(&q) - (2.0 * PI - 4.0)).abs() < 1e-14);
    }

    fn close_angles(a: f64, b: f64) -> bool {
        // Equal modulo 2π.
        let d = (a - b).rem_euclid(2.0 * PI);
        d.min(2.0 * PI - d) < 1e-12
    }

    #[test]
    fn euler321_round_trip_random() {
        let mut rng = ChaCha8Rng::seed_from_u64(321);
        for _ in 0..2000 {
            let e = Euler321 {
                yaw: rng.gen_range(-PI..PI),
                // Away from gimbal lock the angles themselves are well conditioned.
                pitch: rng.gen_range(-FRAC_PI_2 + 1e-3..FRAC_PI_2 - 1e-3),
                roll: rng.gen_range(-PI..PI),
            };
            // Built independently of to_rotation: nalgebra applies roll, then pitch, then yaw.
            let r = Rotation3::from_euler_angles(e.roll, e.pitch, e.yaw);
            assert!((e.to_rotation().matrix() - r.matrix()).norm() < 1e-14);
            let back = Euler321::from_rotation(&r);
            assert!(close_angles(back.yaw, e.yaw), "{e:?} -> {back:?}");
            assert!((back.pitch - e.pitch).abs() < 1e-9, "{e:?} -> {back:?}");
            assert!(close_angles(back.roll, e.roll), "{e:?} -> {back:?}");
            let via_q = Euler321::from_quaternion(&UnitQuaternion::from_rotation_matrix(&r));
            assert!((via_q.to_vector() - back.to_vector()).norm() < 1e-12);
        }
    }

    #[test]
    fn euler321_reproduces_the_rotation_arbitrarily_close_to_gimbal_lock() {
        let mut rng = ChaCha8Rng::seed_from_u64(322);
        for _ in 0..2000 {
            let off: f64 = 10f64.powf(rng.gen_range(-15.0..-1.0));
            let pitch = if rng.gen_bool(0.5) { FRAC_PI_2 - off } else { off - FRAC_PI_2 };
            let r = Rotation3::from_euler_angles(rng.gen_range(-PI..PI), pitch, rng.gen_range(-PI..PI));
            let e = Euler321::from_rotation(&r);
            assert!((e.to_rotation().matrix() - r.matrix()).norm() < 1e-14, "{e:?}");
        }
    }

    #[test]
    fn euler321_single_axis_rotations_land_on_their_own_angle() {
        let a = 0.3;
        let z = Euler321::from_rotation(&Rotation3::from_axis_angle(&Vector3::z_axis(), a));
        let y = Euler321::from_rotation(&Rotation3::from_axis_angle(&Vector3::y_axis(), a));
        let x = Euler321::from_rotation(&Rotation3::from_axis_angle(&Vector3::x_axis(), a));
        assert!((z.to_vector() - Vector3::new(a, 0.0, 0.0)).norm() < 1e-15);
        assert!((y.to_vector() - Vector3::new(0.0, a, 0.0)).norm() < 1e-15);
        assert!((x.to_vector() - Vector3::new(0.0, 0.0, a)).norm() < 1e-15);
    }

    #[test]
    fn euler321_gimbal_lock_reproduces_the_rotation() {
        for &pitch in &[FRAC_PI_2, -FRAC_PI_2] {
            for &(yaw, roll) in &[(0.4, -0.3), (-2.0, 1.0), (0.0, 0.0)] {
                let r = Rotation3::from_euler_angles(roll, pitch, yaw);
                let e = Euler321::from_rotation(&r);
                assert!((e.pitch - pitch).abs() < 1e-7, "{e:?}");
                assert!((e.to_rotation().matrix() - r.matrix()).norm() < 1e-14, "{e:?}");
            }
        }
        // Exactly at the lock (cos θ = 0 in the matrix): yaw 0, roll carries ψ − φ.
        let (psi, phi) = (0.4_f64, -0.3_f64);
        let (sd, cd) = (psi - phi).sin_cos();
        let m = Matrix3::new(0.0, -sd, cd, 0.0, cd, sd, -1.0, 0.0, 0.0);
        let r = Rotation3::from_matrix_unchecked(m);
        let e = Euler321::from_rotation(&r);
        assert_eq!((e.yaw, e.pitch), (0.0, FRAC_PI_2));
        assert!((e.roll - (phi - psi)).abs() < 1e-15, "{e:?}");
        assert!((e.to_rotation().matrix() - m).norm() < 1e-15);
    }
}
