//! Pose and twist errors of the paper's §3 (eq. 5–7), with the design's corrected sign.
//!
//! All vectors are in the inertial frame I, 6-vectors ordered [linear; angular].
//! Every error is "current minus target", so the restoring wrench is F = −K_p Δx − K_D Δẋ.

use nalgebra::{UnitQuaternion, Vector3, Vector6};

/// Position error Δp = p_c − p_t (eq. 6), m.
pub fn position_error(current: &Vector3<f64>, target: &Vector3<f64>) -> Vector3<f64> {
    current - target
}

/// Error rotation R_φ = R_t R_cᵀ of eq. 5 as a unit quaternion (η, ê) = q_t ⊗ q_c⁻¹.
pub fn error_quaternion(current: &UnitQuaternion<f64>, target: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    target * current.inverse()
}

/// Orientation error Δφ = −2ηê (eq. 5 with the design's sign; rad for small errors).
///
/// The paper's 2Eᵀê with E = ηI − \[ê\]× equals 2ηê exactly; it points from the current towards
/// the target orientation, so it is negated here to match Δp = p_c − p_t. For an error rotation
/// of angle α about n, Δφ = −sin α · n, the rotation vector of R_c R_tᵀ to O(α³).
/// Hemisphere-safe: η ê is unchanged when q_c or q_t changes sign.
pub fn orientation_error(current: &UnitQuaternion<f64>, target: &UnitQuaternion<f64>) -> Vector3<f64> {
    let q = error_quaternion(current, target);
    -2.0 * q.w * q.imag()
}

/// Pose error Δx = [Δp; Δφ] (eq. 7).
pub fn pose_error(
    current_position: &Vector3<f64>,
    current_orientation: &UnitQuaternion<f64>,
    target_position: &Vector3<f64>,
    target_orientation: &UnitQuaternion<f64>,
) -> Vector6<f64> {
    let dp = position_error(current_position, target_position);
    let dphi = orientation_error(current_orientation, target_orientation);
    Vector6::new(dp.x, dp.y, dp.z, dphi.x, dphi.y, dphi.z)
}

/// Twist error Δẋ = ẋ_e − ẋ_t, both [v; ω] in I (the time derivative of Δx at zero error).
pub fn twist_error(current: &Vector6<f64>, target: &Vector6<f64>) -> Vector6<f64> {
    current - target
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::quaternion::rotation_angle;
    use nalgebra::{Matrix3, Rotation3, Unit};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::f64::consts::PI;

    fn random_unit_quaternion(rng: &mut ChaCha8Rng) -> UnitQuaternion<f64> {
        loop {
            let v = nalgebra::Vector4::new(
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            );
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return UnitQuaternion::from_quaternion(nalgebra::Quaternion::from(v / n));
            }
        }
    }

    fn random_axis(rng: &mut ChaCha8Rng) -> Unit<Vector3<f64>> {
        loop {
            let v = Vector3::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0));
            if v.norm() > 0.1 && v.norm() <= 1.0 {
                return Unit::new_normalize(v);
            }
        }
    }

    fn negated(q: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
        UnitQuaternion::new_unchecked(-q.into_inner())
    }

    #[test]
    fn position_and_twist_errors_are_current_minus_target() {
        let pc = Vector3::new(1.0, 2.0, 3.0);
        let pt = Vector3::new(0.5, 2.5, -1.0);
        assert_eq!(position_error(&pc, &pt), Vector3::new(0.5, -0.5, 4.0));
        let xc = Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 2.0);
        let xt = Vector6::new(0.0, 1.0, 0.0, 0.0, 3.0, 0.0);
        assert_eq!(twist_error(&xc, &xt), Vector6::new(1.0, -1.0, 0.0, 0.0, -3.0, 2.0));
    }

    #[test]
    fn pose_error_is_linear_then_angular() {
        let qc = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.1);
        let qt = UnitQuaternion::identity();
        let pc = Vector3::new(0.1, 0.2, 0.3);
        let dx = pose_error(&pc, &qc, &Vector3::zeros(), &qt);
        assert_eq!(dx.fixed_rows::<3>(0).into_owned(), pc);
        assert_eq!(dx.fixed_rows::<3>(3).into_owned(), orientation_error(&qc, &qt));
        // Current rotated +0.1 about z from the target: Δφ ≈ +0.1 ẑ (current minus target).
        assert!((dx[5] - 0.1_f64.sin()).abs() < 1e-15 && dx[3] == 0.0 && dx[4] == 0.0, "{dx}");
    }

    #[test]
    fn error_quaternion_is_r_t_times_r_c_transposed() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        for _ in 0..200 {
            let qc = random_unit_quaternion(&mut rng);
            let qt = random_unit_quaternion(&mut rng);
            let r_phi = qt.to_rotation_matrix() * qc.to_rotation_matrix().transpose();
            let r = error_quaternion(&qc, &qt).to_rotation_matrix();
            assert!((r.matrix() - r_phi.matrix()).norm() < 1e-14);
        }
    }

    /// The paper's 2Eᵀê, E = ηI − [ê]×, is 2ηê: the skew term [ê]×ᵀê = −ê × ê is exactly zero
    /// in floating point (each component is a·b − b·a), so term by term the equality is bitwise.
    /// The full 3×3 product sums η e_i with the cancelling pair and may differ by rounding.
    #[test]
    fn paper_two_e_transpose_e_equals_two_eta_e() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for _ in 0..1000 {
            let q = error_quaternion(&random_unit_quaternion(&mut rng), &random_unit_quaternion(&mut rng));
            let (eta, e) = (q.w, q.imag());
            let skew = e.cross_matrix();
            // Bitwise: the skew contribution vanishes.
            let skew_term = skew.transpose() * e;
            assert_eq!(skew_term, Vector3::zeros(), "[ê]×ᵀ ê = {skew_term}");
            assert_eq!(e.cross(&e), Vector3::zeros());
            let by_terms = 2.0 * ((Matrix3::identity() * eta).transpose() * e - skew_term);
            assert_eq!(by_terms, 2.0 * eta * e);
            // Full product: equal up to rounding of the cancelling pair.
            let big_e = Matrix3::identity() * eta - skew;
            let literal = 2.0 * big_e.transpose() * e;
            assert!((literal - 2.0 * eta * e).norm() <= 4.0 * f64::EPSILON, "{literal}");
            // And the design's Δφ is its negation.
            let dphi = -2.0 * eta * e;
            assert!((literal + dphi).norm() <= 4.0 * f64::EPSILON);
        }
    }

    #[test]
    fn closed_form_minus_sin_alpha_n() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for _ in 0..500 {
            let qt = random_unit_quaternion(&mut rng);
            let n = random_axis(&mut rng);
            let alpha = rng.gen_range(0.0..PI);
            // Current = Rot(n, α) · target, i.e. R_c R_tᵀ = Rot(n, α).
            let qc = UnitQuaternion::from_axis_angle(&n, alpha) * qt;
            let dphi = orientation_error(&qc, &qt);
            assert!((dphi - alpha.sin() * n.into_inner()).norm() < 1e-14, "α = {alpha}: {dphi}");
        }
    }

    /// Rotation vector of a rotation matrix, independent of quaternions and accurate for small
    /// angles (nalgebra's uses acos of the trace, which loses everything below ~1e-8 rad).
    fn log_matrix(r: &Rotation3<f64>) -> Vector3<f64> {
        let m = r.matrix();
        let v = 0.5 * Vector3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)]);
        let (s, c) = (v.norm(), 0.5 * (m.trace() - 1.0));
        if s == 0.0 {
            return Vector3::zeros();
        }
        s.atan2(c) * v / s
    }

    /// For small errors Δφ ≈ log(R_c R_tᵀ); the gap is α − sin α ≤ α³/6.
    #[test]
    fn small_errors_match_the_rotation_vector_of_rc_rt_transposed() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        for &alpha in &[1e-8, 1e-6, 1e-4, 1e-3, 1e-2, 0.1] {
            for _ in 0..50 {
                let qt = random_unit_quaternion(&mut rng);
                let n = random_axis(&mut rng);
                let qc = UnitQuaternion::from_axis_angle(&n, alpha) * qt;
                let rotvec = log_matrix(&(qc.to_rotation_matrix() * qt.to_rotation_matrix().transpose()));
                let dphi = orientation_error(&qc, &qt);
                let gap = (dphi - rotvec).norm();
                assert!(gap <= alpha.powi(3) / 6.0 * 1.01 + 4e-15, "α = {alpha}: gap {gap}");
                // Direction: same as the rotation vector, never opposite.
                assert!(dphi.dot(&rotvec) > 0.0);
            }
        }
    }

    #[test]
    fn hemisphere_safe_under_sign_flips_of_either_quaternion() {
        let mut rng = ChaCha8Rng::seed_from_u64(17);
        for _ in 0..1000 {
            let qc = random_unit_quaternion(&mut rng);
            let qt = random_unit_quaternion(&mut rng);
            let d = orientation_error(&qc, &qt);
            // η ê is invariant: (−η)(−ê) = η ê, bit for bit.
            assert_eq!(orientation_error(&qc, &negated(&qt)), d);
            assert_eq!(orientation_error(&negated(&qc), &qt), d);
            assert_eq!(orientation_error(&negated(&qc), &negated(&qt)), d);
            let q = error_quaternion(&qc, &negated(&qt));
            let p = error_quaternion(&qc, &qt);
            assert_eq!(q.coords, -p.coords);
        }
    }

    /// Twist error is the time derivative of Δx at zero error: both frames start at R0 and turn
    /// with ω_c and ω_t; central differences of Δφ (step h, error O(h²·|ω|³)) give ω_c − ω_t.
    #[test]
    fn twist_error_is_the_derivative_of_pose_error_at_zero_error() {
        let mut rng = ChaCha8Rng::seed_from_u64(19);
        let h = 1e-5;
        for _ in 0..100 {
            let r0 = random_unit_quaternion(&mut rng);
            let p0 = Vector3::new(rng.gen_range(-1.0..1.0), 0.3, 0.2);
            let mut xd_c = Vector6::zeros();
            let mut xd_t = Vector6::zeros();
            for i in 0..6 {
                xd_c[i] = rng.gen_range(-1.0..1.0);
                xd_t[i] = rng.gen_range(-1.0..1.0);
            }
            let pose = |xd: &Vector6<f64>, t: f64| {
                let v = xd.fixed_rows::<3>(0).into_owned();
                let w = xd.fixed_rows::<3>(3).into_owned();
                (p0 + v * t, UnitQuaternion::from_scaled_axis(w * t) * r0)
            };
            let dx_at = |t: f64| {
                let (pc, qc) = pose(&xd_c, t);
                let (pt, qt) = pose(&xd_t, t);
                pose_error(&pc, &qc, &pt, &qt)
            };
            let fd = (dx_at(h) - dx_at(-h)) / (2.0 * h);
            let de = twist_error(&xd_c, &xd_t);
            assert!((fd - de).norm() < 1e-8, "fd {fd} vs {de}");
        }
    }

    /// Pure rotation of the flange under the restoring law: Ṙ_c = [ω]× R_c, ω = −k Δφ,
    /// integrated with the exact exponential of each step. Returns the final error angle and
    /// whether the angle never increased.
    fn integrate_rotation(qc0: UnitQuaternion<f64>, qt: UnitQuaternion<f64>, sign: f64) -> (f64, bool) {
        let (k, h, steps) = (1.0, 0.01, 4000);
        let mut qc = qc0;
        let mut last = rotation_angle(&error_quaternion(&qc, &qt));
        let mut monotone = true;
        for _ in 0..steps {
            let omega = -k * sign * orientation_error(&qc, &qt);
            qc = UnitQuaternion::from_scaled_axis(omega * h) * qc;
            let a = rotation_angle(&error_quaternion(&qc, &qt));
            monotone &= a <= last + 1e-15;
            last = a;
        }
        (last, monotone)
    }

    #[test]
    fn restoring_law_converges_from_170_degrees() {
        let qt = UnitQuaternion::from_euler_angles(0.2, -0.4, 1.0);
        for axis in [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()] {
            let qc0 = UnitQuaternion::from_axis_angle(&axis, 170f64.to_radians()) * qt;
            let (final_angle, monotone) = integrate_rotation(qc0, qt, 1.0);
            // α̇ = −k sin α: tan(α/2) = tan(85°)·e^{−kt}, ≈ 5e-17 at t = 40 s.
            assert!(final_angle < 1e-9, "final error {final_angle} rad");
            assert!(monotone);
        }
    }

    /// The sign trap of docs/model.md §3: the literal +2Eᵀê with F = −K_p Δx drives the flange away
    /// from the target, to the spurious 180° equilibrium — even from a 10° error.
    #[test]
    fn literal_paper_sign_runs_to_the_spurious_180_degree_equilibrium() {
        let qt = UnitQuaternion::from_euler_angles(0.2, -0.4, 1.0);
        let qc0 = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 10f64.to_radians()) * qt;
        let (final_angle, _) = integrate_rotation(qc0, qt, -1.0);
        assert!(final_angle > PI - 1e-6, "final error {} deg", final_angle.to_degrees());
        let (corrected, _) = integrate_rotation(qc0, qt, 1.0);
        assert!(corrected < 1e-9);
    }

    #[test]
    fn restoring_law_converges_from_random_errors() {
        let mut rng = ChaCha8Rng::seed_from_u64(23);
        for i in 0..100 {
            let qt = random_unit_quaternion(&mut rng);
            // Half uniformly random currents, half large errors 150°–179°.
            let qc0 = if i % 2 == 0 {
                random_unit_quaternion(&mut rng)
            } else {
                let n = random_axis(&mut rng);
                UnitQuaternion::from_axis_angle(&n, rng.gen_range(150.0..179.0f64).to_radians()) * qt
            };
            let start = rotation_angle(&error_quaternion(&qc0, &qt));
            let (final_angle, monotone) = integrate_rotation(qc0, qt, 1.0);
            assert!(final_angle < 1e-9, "from {start} rad: final {final_angle} rad");
            assert!(monotone, "from {start} rad: error angle increased");
            // A target given as −q_t gives the same run.
            let (flipped, _) = integrate_rotation(qc0, negated(&qt), 1.0);
            assert_eq!(flipped, final_angle);
        }
    }

    #[test]
    fn rotation_matrix_inputs_agree_with_quaternion_inputs() {
        let rc = Rotation3::from_euler_angles(0.1, 0.2, 0.3);
        let rt = Rotation3::from_euler_angles(-0.3, 0.1, 0.0);
        let a =
            orientation_error(&UnitQuaternion::from_rotation_matrix(&rc), &UnitQuaternion::from_rotation_matrix(&rt));
        let alpha_n = (rc * rt.transpose()).scaled_axis();
        let alpha = alpha_n.norm();
        assert!((a - alpha.sin() * alpha_n / alpha).norm() < 1e-14);
    }
}
