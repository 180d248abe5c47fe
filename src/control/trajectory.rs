//! The built-in target of the Cartesian controllers (docs/model.md §4, `trajectory = 1`): the
//! rest-to-rest quintic manoeuvre. With `trajectory = 0` the target is the `target.*` inputs
//! (`crate::servicer`).
//!
//! Everything is in the inertial frame I.

use nalgebra::{UnitQuaternion, Vector3};

use crate::control::unit_quaternion_from_wxyz;
use crate::dynamics::motion::Motion;
use crate::error::{Domain, Error, Quantity, Reason, Result};

/// The fields of [`ManeuverParameters`], as its check names them (the servicer names each by
/// its parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ManeuverField {
    Start,
    Duration,
    Displacement,
    Rotation,
}

impl Quantity for ManeuverField {
    fn words(&self) -> &'static str {
        match self {
            ManeuverField::Start => "manoeuvre start",
            ManeuverField::Duration => "manoeuvre duration",
            ManeuverField::Displacement => "manoeuvre displacement",
            ManeuverField::Rotation => "manoeuvre rotation",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [ManeuverField; 4] =
            [ManeuverField::Start, ManeuverField::Duration, ManeuverField::Displacement, ManeuverField::Rotation];
        &ALL[*self as usize]
    }
}

/// What the trajectory is evaluated from besides its parameters: the initial flange pose it
/// starts from (derived from `q0`) and the time it is sampled at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrajectoryInput {
    InitialFlangePosition,
    Time,
}

impl Quantity for TrajectoryInput {
    fn words(&self) -> &'static str {
        match self {
            TrajectoryInput::InitialFlangePosition => "initial flange position",
            TrajectoryInput::Time => "time",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [TrajectoryInput; 2] = [TrajectoryInput::InitialFlangePosition, TrajectoryInput::Time];
        &ALL[*self as usize]
    }
}

/// Parameters of the built-in manoeuvre (`maneuver.*` of docs/model.md §5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManeuverParameters {
    /// `maneuver.start`: time the motion starts, s.
    pub start: f64,
    /// `maneuver.duration`: duration T of the motion, s (> 0).
    pub duration: f64,
    /// `maneuver.displacement`: flange displacement d in I, m.
    pub displacement: Vector3<f64>,
    /// `maneuver.rotation`: total rotation θ about the inertial y axis, rad.
    pub rotation: f64,
}

impl ManeuverParameters {
    /// Checks that every value is finite, duration > 0, start + duration is finite and the
    /// peak accelerations (∝ 1/T²) are finite.
    pub fn validate(&self) -> Result<()> {
        Domain::Finite.check(ManeuverField::Start, self.start)?;
        Domain::Finite.check_each(ManeuverField::Displacement, self.displacement.as_slice())?;
        Domain::Finite.check(ManeuverField::Rotation, self.rotation)?;
        let t = self.duration;
        Domain::Positive.check(ManeuverField::Duration, t)?;
        if !(self.start + t).is_finite() {
            return Err(Error::invalid(
                ManeuverField::Duration,
                t,
                Reason::new("must keep ").mention(ManeuverField::Start).then(" + duration finite"),
            ));
        }
        let peak = QUINTIC_PEAK_ACCELERATION / (t * t);
        if !(peak * self.displacement.norm()).is_finite() || !(peak * self.rotation).is_finite() {
            return Err(Error::invalid(
                ManeuverField::Duration,
                t,
                "must be long enough for finite accelerations (∝ 1/T²)",
            ));
        }
        Ok(())
    }
}

/// Peak of |d²s/dτ²| of the quintic, 10√3/3 ≈ 5.7735, reached at τ = (3 ∓ √3)/6.
pub const QUINTIC_PEAK_ACCELERATION: f64 = 5.773_502_691_896_257;

/// Rest-to-rest quintic s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ and its τ-derivatives `[s, s′, s″]`;
/// τ is clamped to [0, 1], so the result is exactly `[0, 0, 0]` before and `[1, 0, 0]` after.
pub fn quintic(tau: f64) -> [f64; 3] {
    if tau.is_nan() || tau <= 0.0 {
        // NaN too (callers check finiteness first): never propagate it.
        return [0.0, 0.0, 0.0];
    }
    if tau >= 1.0 {
        return [1.0, 0.0, 0.0];
    }
    if tau > 0.5 {
        // s(τ) = 1 − s(1 − τ): accurate near τ = 1 and never above 1 (1 − τ is exact here).
        let [s, ds, dds] = quintic_half(1.0 - tau);
        return [1.0 - s, ds, -dds];
    }
    quintic_half(tau)
}

/// The quintic on τ ∈ [0, ½], where Horner's scheme has no cancellation.
fn quintic_half(tau: f64) -> [f64; 3] {
    let u = 1.0 - tau;
    [tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau)), 30.0 * tau * tau * u * u, 60.0 * tau * u * (1.0 - 2.0 * tau)]
}

/// The built-in manoeuvre of docs/model.md §4 from the initial flange pose (p0, R0):
/// p(t) = p0 + s·d, R(t) = Rot_y(s·θ) R0 (about the inertial y axis), s = quintic((t − start)/T);
/// ṗ = ṡ d, ω = ṡ θ ŷ, p̈ = s̈ d, ω̇ = s̈ θ ŷ; at rest before start and after start + T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceTrajectory {
    parameters: ManeuverParameters,
    initial_position: Vector3<f64>,
    initial_orientation: UnitQuaternion<f64>,
}

impl ReferenceTrajectory {
    /// Validates the parameters and the initial pose (finite) and builds the trajectory.
    pub fn new(
        parameters: ManeuverParameters,
        initial_position: Vector3<f64>,
        initial_orientation: UnitQuaternion<f64>,
    ) -> Result<Self> {
        parameters.validate()?;
        for (i, &value) in initial_position.iter().enumerate() {
            if !value.is_finite() {
                return Err(Error::non_finite_input(TrajectoryInput::InitialFlangePosition, i + 1, value));
            }
        }
        // Re-normalize through the checked path: rejects NaN and guards against drift.
        let q = initial_orientation;
        let initial_orientation = unit_quaternion_from_wxyz([q.w, q.i, q.j, q.k])?;
        Ok(ReferenceTrajectory { parameters, initial_position, initial_orientation })
    }

    /// The parameters it was built with.
    pub fn parameters(&self) -> &ManeuverParameters {
        &self.parameters
    }

    /// Time at which the motion ends (start + duration), s.
    pub fn end_time(&self) -> f64 {
        self.parameters.start + self.parameters.duration
    }

    /// The target at time t (s). Errors with [`Error::NonFiniteInput`] for a non-finite t.
    pub fn sample(&self, t: f64) -> Result<Motion> {
        if !t.is_finite() {
            return Err(Error::non_finite_input(TrajectoryInput::Time, 1, t));
        }
        let p = &self.parameters;
        let inv_t = 1.0 / p.duration;
        // Compare t with the ends directly: (end − start)/T may round below 1.
        let tau = if t <= p.start {
            0.0
        } else if t >= p.start + p.duration {
            1.0
        } else {
            (t - p.start) * inv_t
        };
        let [s, ds, dds] = quintic(tau);
        let (s_dot, s_ddot) = (ds * inv_t, dds * inv_t * inv_t);
        let y = Vector3::y();
        Ok(Motion {
            position: self.initial_position + s * p.displacement,
            orientation: rotation_about_y(s * p.rotation) * self.initial_orientation,
            velocity: s_dot * p.displacement,
            angular_velocity: (s_dot * p.rotation) * y,
            acceleration: s_ddot * p.displacement,
            angular_acceleration: (s_ddot * p.rotation) * y,
        })
    }
}

/// `Rot_y(angle)` as a unit quaternion (w, 0, sin ½angle, 0), by the kernels of `crate::dynamics::trig`
/// (the target is sampled every control period).
fn rotation_about_y(angle: f64) -> UnitQuaternion<f64> {
    let (sin, cos) = crate::dynamics::trig::sin_cos(0.5 * angle);
    UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(cos, 0.0, sin, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's manoeuvre (`docs/model.md` §4): after 1 s at rest, 8 s to move the flange
    /// by (0.15, 0.10, −0.10) m and turn it by 0.349 rad (20°) about the inertial y axis.
    fn paper() -> ManeuverParameters {
        ManeuverParameters { start: 1.0, duration: 8.0, displacement: Vector3::new(0.15, 0.10, -0.10), rotation: 0.349 }
    }
    use crate::control::rotation_angle;
    use nalgebra::{Rotation3, Vector6};

    const EPS: f64 = f64::EPSILON;

    fn r0() -> UnitQuaternion<f64> {
        // Deliberately not identity: distinguishes rotation about the inertial y axis
        // (left multiplication) from one about the body y axis.
        UnitQuaternion::from_euler_angles(0.7, -0.4, 1.2)
    }
    fn p0() -> Vector3<f64> {
        Vector3::new(0.0056, 0.0, 1.64)
    }
    fn short() -> ManeuverParameters {
        ManeuverParameters { start: 0.3, duration: 2.0, displacement: Vector3::new(-0.2, 0.05, 0.3), rotation: -1.1 }
    }

    /// Rotation vector of q, accurate for small angles (nalgebra's uses acos).
    fn log(q: &UnitQuaternion<f64>) -> Vector3<f64> {
        let s = if q.w < 0.0 { -1.0 } else { 1.0 };
        let v = s * q.imag();
        let n = v.norm();
        if n == 0.0 {
            return Vector3::zeros();
        }
        2.0 * n.atan2(s * q.w) * v / n
    }

    #[test]
    fn defaults_are_the_design_values() {
        let p = paper();
        assert_eq!((p.start, p.duration, p.rotation), (1.0, 8.0, 0.349));
        assert_eq!(p.displacement, Vector3::new(0.15, 0.10, -0.10));
        assert!((p.rotation.to_degrees() - 20.0).abs() < 0.01);
        assert!(p.validate().is_ok());
    }

    #[test]
    fn quintic_values_and_symmetry() {
        assert_eq!(quintic(0.0), [0.0, 0.0, 0.0]);
        assert_eq!(quintic(1.0), [1.0, 0.0, 0.0]);
        assert_eq!(quintic(-3.0), [0.0, 0.0, 0.0]);
        assert_eq!(quintic(7.0), [1.0, 0.0, 0.0]);
        let [s, ds, dds] = quintic(0.5);
        assert_eq!((s, ds, dds), (0.5, 1.875, 0.0));
        for i in 1..100 {
            let tau = i as f64 / 100.0;
            let [s, ds, dds] = quintic(tau);
            let [s2, ds2, dds2] = quintic(1.0 - tau);
            // Against the textbook polynomial and its derivatives (whose own rounding, with
            // terms up to 15, 60 and 180, sets the tolerances).
            let poly = 10.0 * tau.powi(3) - 15.0 * tau.powi(4) + 6.0 * tau.powi(5);
            let dpoly = 30.0 * tau.powi(2) - 60.0 * tau.powi(3) + 30.0 * tau.powi(4);
            let ddpoly = 60.0 * tau - 180.0 * tau.powi(2) + 120.0 * tau.powi(3);
            assert!(
                (s - poly).abs() < 1e-14 && (ds - dpoly).abs() < 1e-13 && (dds - ddpoly).abs() < 4e-13,
                "τ = {tau}"
            );
            assert!((s + s2 - 1.0).abs() < 4.0 * EPS, "s({tau}) + s(1−τ) − 1 = {}", s + s2 - 1.0);
            assert!((ds - ds2).abs() < 1e-14 && (dds + dds2).abs() < 1e-13);
            assert!(ds > 0.0, "monotone inside (0, 1)");
        }
    }

    #[test]
    fn validation_rejects_bad_parameters_by_name() {
        let bad = |f: fn(&mut ManeuverParameters), name: ManeuverField, element: Option<usize>| {
            let mut p = paper();
            f(&mut p);
            match p.validate() {
                Err(Error::InvalidValue { quantity, element: e, .. }) => assert!(quantity.is(name) && e == element),
                other => panic!("{p:?}: expected an invalid {name:?}, got {other:?}"),
            }
            assert!(ReferenceTrajectory::new(p, p0(), r0()).is_err());
        };
        let duration = ManeuverField::Duration;
        bad(|p| p.duration = 0.0, duration, None);
        bad(|p| p.duration = -1.0, duration, None);
        bad(|p| p.duration = f64::NAN, duration, None);
        bad(|p| p.duration = f64::INFINITY, duration, None);
        bad(|p| p.duration = 1e-200, duration, None);
        bad(
            |p| {
                p.start = 1e308;
                p.duration = 1e308
            },
            duration,
            None,
        );
        bad(|p| p.start = f64::NAN, ManeuverField::Start, None);
        bad(|p| p.start = f64::NEG_INFINITY, ManeuverField::Start, None);
        bad(|p| p.displacement.y = f64::NAN, ManeuverField::Displacement, Some(2));
        bad(|p| p.rotation = f64::INFINITY, ManeuverField::Rotation, None);
        let e = ManeuverParameters { duration: -2.0, ..paper() }.validate().unwrap_err();
        assert_eq!(e.to_string(), "invalid value for manoeuvre duration: must be finite and > 0 (got -2)");
        let e = ManeuverParameters { start: 1e308, duration: 1e308, ..paper() }.validate().unwrap_err();
        assert!(e.to_string().contains("must keep the manoeuvre start + duration finite"), "{e}");
        // Non-finite initial pose.
        let mut p = p0();
        p.z = f64::NAN;
        assert!(matches!(ReferenceTrajectory::new(paper(), p, r0()), Err(Error::NonFiniteInput { index: 3, .. })));
    }

    #[test]
    fn sample_rejects_non_finite_time() {
        let tr = ReferenceTrajectory::new(paper(), p0(), r0()).unwrap();
        for t in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(
                matches!(tr.sample(t), Err(Error::NonFiniteInput { input, .. }) if input.is(TrajectoryInput::Time))
            );
        }
    }

    #[test]
    fn holds_the_initial_pose_before_start_exactly() {
        let tr = ReferenceTrajectory::new(paper(), p0(), r0()).unwrap();
        for t in [-5.0, 0.0, 0.5, 1.0] {
            let s = tr.sample(t).unwrap();
            assert_eq!(s, Motion::at_rest(p0(), tr.initial_orientation), "t = {t}");
            assert!((s.orientation.coords - r0().coords).norm() < 1e-15);
        }
    }

    #[test]
    fn reaches_the_exact_final_pose_and_rests_after_the_end() {
        for params in [paper(), short()] {
            let tr = ReferenceTrajectory::new(params, p0(), r0()).unwrap();
            let end = tr.end_time();
            // Built independently: rotation about the inertial y axis, applied after R0.
            let r_final = Rotation3::from_axis_angle(&Vector3::y_axis(), params.rotation) * r0().to_rotation_matrix();
            let first = tr.sample(end).unwrap();
            for t in [end, end + 1e-9, end + 3.0, 1e9] {
                let s = tr.sample(t).unwrap();
                assert_eq!(s.position, p0() + params.displacement, "t = {t}");
                assert!((s.orientation.to_rotation_matrix().matrix() - r_final.matrix()).norm() < 1e-15);
                assert_eq!(s.twist(), Vector6::zeros());
                assert_eq!(s.twist_rate(), Vector6::zeros());
                assert_eq!(s, first);
            }
        }
    }

    #[test]
    fn rotation_is_about_the_inertial_y_axis() {
        let tr = ReferenceTrajectory::new(short(), p0(), r0()).unwrap();
        for i in 0..=50 {
            let t = short().start + short().duration * i as f64 / 50.0;
            let s = tr.sample(t).unwrap();
            // R(t) R0ᵀ is Rot_y(s θ): its rotation vector is along ŷ.
            let rel = log(&(s.orientation * r0().inverse()));
            let [sv, _, _] = quintic(i as f64 / 50.0);
            assert!((rel - sv * short().rotation * Vector3::y()).norm() < 1e-14, "{rel}");
            assert_eq!((s.angular_velocity.x, s.angular_velocity.z), (0.0, 0.0));
        }
        // The body-axis version differs: R0 Rot_y(θ) ≠ Rot_y(θ) R0 for this R0.
        let body = r0() * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), short().rotation);
        let s = tr.sample(tr.end_time()).unwrap();
        assert!(rotation_angle(&(s.orientation * body.inverse())) > 0.1);
    }

    /// Central differences x′ ≈ (x(t+h) − x(t−h))/2h have truncation error ≤ h²/6·max|x‴| and
    /// rounding error ≤ ~2ε·max|x|/h. The tolerance is 10× their sum from the quintic's bounds
    /// (|s‴| ≤ 60/T³, |s⁗| ≤ 360/T⁴ in t), and is asserted to be far below the derivative's
    /// peak, so a wrong coefficient, a missing 1/T or a body-frame ω fails.
    #[test]
    fn derivatives_match_central_differences() {
        for (params, h) in [(paper(), 1e-4), (short(), 1e-5)] {
            let tr = ReferenceTrajectory::new(params, p0(), r0()).unwrap();
            let big_t = params.duration;
            let (d, th) = (params.displacement.norm(), params.rotation.abs());
            let tol = |third: f64, mag: f64| 10.0 * (h * h / 6.0 * third + 4.0 * EPS * mag / h);
            let tol_v = tol(60.0 / big_t.powi(3) * d, p0().norm() + d);
            let tol_w = tol(60.0 / big_t.powi(3) * th, 2.0 * std::f64::consts::PI);
            let tol_a = tol(360.0 / big_t.powi(4) * d, 2.0 * d / big_t);
            let tol_al = tol(360.0 / big_t.powi(4) * th, 2.0 * th / big_t);
            let (peak_v, peak_a) = (1.875 / big_t, QUINTIC_PEAK_ACCELERATION / big_t.powi(2));
            assert!(tol_v < 1e-5 * peak_v * d && tol_w < 1e-5 * peak_v * th);
            assert!(tol_a < 1e-5 * peak_a * d && tol_al < 1e-5 * peak_a * th);

            let n = 400;
            let mut worst = [0.0_f64; 4];
            for i in 0..=n {
                // Includes points straddling start and end.
                let t = params.start - 0.05 + (big_t + 0.1) * i as f64 / n as f64;
                let (a, m, b) = (tr.sample(t - h).unwrap(), tr.sample(t).unwrap(), tr.sample(t + h).unwrap());
                let fd_v = (b.position - a.position) / (2.0 * h);
                let fd_w = log(&(b.orientation * a.orientation.inverse())) / (2.0 * h);
                let fd_a = (b.velocity - a.velocity) / (2.0 * h);
                let fd_al = (b.angular_velocity - a.angular_velocity) / (2.0 * h);
                let e = [
                    (fd_v - m.velocity).norm() / tol_v,
                    (fd_w - m.angular_velocity).norm() / tol_w,
                    (fd_a - m.acceleration).norm() / tol_a,
                    (fd_al - m.angular_acceleration).norm() / tol_al,
                ];
                for k in 0..4 {
                    worst[k] = worst[k].max(e[k]);
                }
            }
            assert!(worst.iter().all(|&w| w <= 1.0), "{params:?}: error / tolerance = {worst:?}");
        }
    }

    #[test]
    fn peak_acceleration_is_10_sqrt3_over_3_times_d_over_t_squared() {
        let c = 10.0 * 3f64.sqrt() / 3.0;
        assert!((c - 5.7735).abs() < 1e-4 && (c - 5.77).abs() < 0.005);
        assert!((QUINTIC_PEAK_ACCELERATION - c).abs() <= 2.0 * EPS * c);
        // At τ = (3 ∓ √3)/6, s″ = ±10√3/3 exactly in exact arithmetic.
        let tau = (3.0 - 3f64.sqrt()) / 6.0;
        assert!((quintic(tau)[2] - c).abs() < 1e-13);
        assert!((quintic(1.0 - tau)[2] + c).abs() < 1e-13);

        for params in [paper(), short()] {
            let tr = ReferenceTrajectory::new(params, p0(), r0()).unwrap();
            let big_t = params.duration;
            let (mut a_max, mut al_max) = (0.0_f64, 0.0_f64);
            let n = 20_000;
            for i in 0..=n {
                let s = tr.sample(params.start + big_t * i as f64 / n as f64).unwrap();
                a_max = a_max.max(s.acceleration.norm());
                al_max = al_max.max(s.angular_acceleration.norm());
            }
            let expect_a = c * params.displacement.norm() / (big_t * big_t);
            let expect_al = c * params.rotation.abs() / (big_t * big_t);
            // Grid spacing 5e-5 in τ; s″ is flat at its peak, so the sampled peak is within
            // ½·|s⁗|·Δτ² ≈ 5e-7 relative of the true one, and never above it.
            assert!(a_max <= expect_a * (1.0 + 1e-14) && a_max > expect_a * (1.0 - 1e-6));
            assert!(al_max <= expect_al * (1.0 + 1e-14) && al_max > expect_al * (1.0 - 1e-6));
        }
    }

    /// Position, velocity and acceleration are continuous everywhere, including at the start
    /// and end of the motion: |x(t + δ) − x(t)| ≤ max|ẋ|·δ for each of the three.
    #[test]
    fn continuity_across_start_and_end() {
        let params = short();
        let tr = ReferenceTrajectory::new(params, p0(), r0()).unwrap();
        let big_t = params.duration;
        let d = params.displacement.norm();
        let (v_max, a_max, j_max) =
            (1.875 * d / big_t, QUINTIC_PEAK_ACCELERATION * d / big_t.powi(2), 60.0 * d / big_t.powi(3));
        for &t0 in &[params.start, tr.end_time()] {
            for &delta in &[1e-3, 1e-6, 1e-9] {
                let (a, b) = (tr.sample(t0 - delta).unwrap(), tr.sample(t0 + delta).unwrap());
                let span = 2.0 * delta;
                assert!((b.position - a.position).norm() <= v_max * span + 1e-15);
                assert!((b.velocity - a.velocity).norm() <= a_max * span + 1e-15);
                assert!((b.acceleration - a.acceleration).norm() <= j_max * span + 1e-15);
                assert!(
                    rotation_angle(&(b.orientation * a.orientation.inverse()))
                        <= 2.0 * params.rotation.abs() / big_t * span + 1e-15
                );
                // Rest-to-rest: velocity and acceleration vanish at the boundary itself
                // (quadratically and linearly in δ); 1e-6 covers the rounding of t − start.
                assert!(
                    b.velocity.norm().max(a.velocity.norm())
                        <= 30.0 * d * (delta / big_t).powi(2) / big_t * (1.0 + 1e-6)
                );
                assert!(
                    b.acceleration.norm().max(a.acceleration.norm())
                        <= 60.0 * d * (delta / big_t) / big_t.powi(2) * (1.0 + 1e-6)
                );
            }
        }
    }
}
