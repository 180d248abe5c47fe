//! A target satellite tumbling slowly: the pose, twist and acceleration of its grasp point in
//! closed form (no integration, so every communication step gives the same outputs).
//!
//! Motion: the composition of two constant-rate rotations, a tumble of rate `w_t` about the
//! inertial unit axis `a_t` and an optional spin of rate `w_s` about the body unit axis `a_s`
//! (the torque-free motion of an axisymmetric body is of this form):
//!
//! R(t) = Rot(a_t, w_t t) · Rot(a_s, w_s t)
//! ω(t) = w_t a_t + w_s R_t(t) a_s                      (inertial frame)
//! α(t) = w_t w_s a_t × (R_t(t) a_s)
//! p(t) = c + R(t) r,  v = ω × (R r),  a = α × (R r) + ω × (ω × (R r))
//!
//! with c the centre of mass (fixed: the target is not translating) and r the grasp offset in
//! the body frame. The grasp frame is turned from the body frame by the unit quaternion q_g
//! (identity by default): its attitude is R(t) R_g, its twist and acceleration those of the
//! body at the grasp point. Quaternions are scalar first
//! (w, x, y, z) and continuous in time (they are not folded onto one hemisphere). Units SI.

use nalgebra::{Quaternion, Unit, UnitQuaternion, Vector3};

use crate::dynamics::motion::{Field, Motion};
use crate::error::{Error, Quantity, Reason, Result};

/// Parameters of the tumbling target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TumbleParams {
    /// Tumble axis in the inertial frame (normalized before use; must be non-zero).
    pub tumble_axis: [f64; 3],
    /// Tumble rate (rad/s).
    pub tumble_rate: f64,
    /// Spin axis in the body frame (normalized before use; may be zero if `spin_rate` is 0).
    pub spin_axis: [f64; 3],
    /// Spin rate (rad/s).
    pub spin_rate: f64,
    /// Centre of the target in the inertial frame (m).
    pub center: [f64; 3],
    /// Grasp point in the target body frame, from the centre (m).
    pub grasp_offset: [f64; 3],
    /// Attitude of the grasp frame in the target body frame, w x y z (normalized before use;
    /// must be non-zero).
    pub grasp_orientation: [f64; 4],
}

/// A parameter of the target (a field of [`TumbleParams`]), in the order the FMU declares them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameter {
    /// Tumble axis, inertial (non-zero).
    TumbleAxis,
    /// Tumble rate.
    TumbleRate,
    /// Spin axis, body frame (non-zero when the spin rate is not 0).
    SpinAxis,
    /// Spin rate.
    SpinRate,
    /// Centre of the target, inertial.
    Center,
    /// Grasp point from the centre, body frame.
    GraspOffset,
    /// Attitude of the grasp frame in the body frame (a non-zero quaternion).
    GraspOrientation,
}

impl Parameter {
    pub const ALL: [Parameter; 7] = [
        Parameter::TumbleAxis,
        Parameter::TumbleRate,
        Parameter::SpinAxis,
        Parameter::SpinRate,
        Parameter::Center,
        Parameter::GraspOffset,
        Parameter::GraspOrientation,
    ];

    /// Number of elements.
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        match self {
            Parameter::TumbleRate | Parameter::SpinRate => 1,
            Parameter::GraspOrientation => 4,
            Parameter::TumbleAxis | Parameter::SpinAxis | Parameter::Center | Parameter::GraspOffset => 3,
        }
    }
}

impl Quantity for Parameter {
    fn words(&self) -> &'static str {
        match self {
            Parameter::TumbleAxis => "tumble axis",
            Parameter::TumbleRate => "tumble rate",
            Parameter::SpinAxis => "spin axis",
            Parameter::SpinRate => "spin rate",
            Parameter::Center => "centre",
            Parameter::GraspOffset => "grasp offset",
            Parameter::GraspOrientation => "grasp orientation",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Parameter; 7] = Parameter::ALL;
        &ALL[*self as usize]
    }
}

/// The target's output quantities, in the order the FMU declares them: its grasp point's
/// motion. Each is declared here once: its length, its values ([`Outputs::get`]) and its
/// finiteness check ([`Outputs::is_finite`]) follow from the variant, and the FMU's row names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    GraspPosition,
    GraspOrientation,
    GraspVelocity,
    GraspAngularVelocity,
    GraspAcceleration,
    GraspAngularAcceleration,
}

impl Output {
    pub const ALL: [Output; 6] = [
        Output::GraspPosition,
        Output::GraspOrientation,
        Output::GraspVelocity,
        Output::GraspAngularVelocity,
        Output::GraspAcceleration,
        Output::GraspAngularAcceleration,
    ];

    /// The field of the grasp point's motion.
    fn field(self) -> Field {
        match self {
            Output::GraspPosition => Field::Position,
            Output::GraspOrientation => Field::Orientation,
            Output::GraspVelocity => Field::Velocity,
            Output::GraspAngularVelocity => Field::AngularVelocity,
            Output::GraspAcceleration => Field::Acceleration,
            Output::GraspAngularAcceleration => Field::AngularAcceleration,
        }
    }

    /// Number of elements (the attitude as w, x, y, z).
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        self.field().len()
    }
}

/// An output in the model's words (errors name it so; the FMU names its variable).
impl Quantity for Output {
    fn words(&self) -> &'static str {
        match self {
            Output::GraspPosition => "the grasp point's position",
            Output::GraspOrientation => "the grasp frame's attitude",
            Output::GraspVelocity => "the grasp point's velocity",
            Output::GraspAngularVelocity => "the grasp frame's angular velocity",
            Output::GraspAcceleration => "the grasp point's acceleration",
            Output::GraspAngularAcceleration => "the grasp frame's angular acceleration",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Output; 6] = Output::ALL;
        &ALL[*self as usize]
    }
}

/// The target's outputs at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// The grasp point's pose, twist and acceleration, inertial.
    pub grasp: Motion,
}

impl Outputs {
    /// Element `i` of `output`.
    pub fn get(&self, output: Output, i: usize) -> f64 {
        self.grasp.get(output.field(), i)
    }

    /// Whether every element of `output` is finite.
    pub fn is_finite(&self, output: Output) -> bool {
        self.grasp.is_finite(output.field())
    }

    /// The first output that is not finite, if any.
    pub fn first_non_finite(&self) -> Option<Output> {
        let finite = Output::ALL.map(|o| self.is_finite(o));
        Output::ALL.into_iter().zip(finite).find(|(_, ok)| !ok).map(|(o, _)| o)
    }

    /// Every output as one vector, in the order of [`Output::ALL`]: for comparisons in tests
    /// and tools.
    pub fn values(&self) -> Vec<f64> {
        Output::ALL.iter().flat_map(|&o| (0..o.len()).map(move |i| self.get(o, i))).collect()
    }
}

fn zero_tumble_axis(axis: [f64; 3]) -> Error {
    Error::invalid(Parameter::TumbleAxis, format!("{axis:?}"), "must be a non-zero vector")
}

fn zero_grasp_orientation(q: [f64; 4]) -> Error {
    Error::invalid(Parameter::GraspOrientation, format!("{q:?}"), "must be a non-zero quaternion")
}

fn unit_axis(a: [f64; 3]) -> Option<Unit<Vector3<f64>>> {
    Unit::try_new(Vector3::from(a), 1e-12)
}

impl TumbleParams {
    /// Check that the axes define a motion.
    pub fn validate(&self) -> Result<()> {
        if unit_axis(self.tumble_axis).is_none() {
            return Err(zero_tumble_axis(self.tumble_axis));
        }
        if self.spin_rate != 0.0 && unit_axis(self.spin_axis).is_none() {
            let reason = Reason::new("must be a non-zero vector when ")
                .mention(Parameter::SpinRate)
                .then(format!(" = {} != 0", self.spin_rate));
            return Err(Error::invalid(Parameter::SpinAxis, format!("{:?}", self.spin_axis), reason));
        }
        if self.grasp_frame().is_none() {
            return Err(zero_grasp_orientation(self.grasp_orientation));
        }
        Ok(())
    }

    /// The grasp frame's attitude in the body frame, normalized (None for a zero quaternion).
    fn grasp_frame(&self) -> Option<UnitQuaternion<f64>> {
        let [w, x, y, z] = self.grasp_orientation;
        let q = Quaternion::new(w, x, y, z);
        (q.norm() > 1e-12 && q.norm().is_finite()).then(|| UnitQuaternion::from_quaternion(q))
    }

    /// The grasp point's pose, twist and acceleration at time `t` (s), all inertial.
    pub fn grasp_state(&self, t: f64) -> Result<Motion> {
        self.outputs(t).map(|out| out.grasp)
    }

    /// The outputs at time `t` (s), checked to be finite.
    pub fn outputs(&self, t: f64) -> Result<Outputs> {
        let out = Outputs { grasp: self.motion(t)? };
        // Values in range can still overflow (ω² r): NaN and ±inf never leave unnoticed.
        match out.first_non_finite() {
            Some(output) => Err(Error::non_finite_output(output, t)),
            None => Ok(out),
        }
    }

    /// The grasp point's motion at `t`, not yet checked to be finite.
    fn motion(&self, t: f64) -> Result<Motion> {
        self.validate()?;
        let a_t = unit_axis(self.tumble_axis).ok_or_else(|| zero_tumble_axis(self.tumble_axis))?;
        let q_t = UnitQuaternion::from_axis_angle(&a_t, self.tumble_rate * t);
        let (q_s, a_s) = match unit_axis(self.spin_axis) {
            Some(a_s) if self.spin_rate != 0.0 => (UnitQuaternion::from_axis_angle(&a_s, self.spin_rate * t), *a_s),
            _ => (UnitQuaternion::identity(), Vector3::zeros()),
        };
        let q = q_t * q_s;
        let spin_inertial = q_t * a_s; // R_t a_s
        let w = a_t.into_inner() * self.tumble_rate + spin_inertial * self.spin_rate;
        let alpha = a_t.cross(&spin_inertial) * (self.tumble_rate * self.spin_rate);
        let r = q * Vector3::from(self.grasp_offset);
        let p = Vector3::from(self.center) + r;
        let v = w.cross(&r);
        let acc = alpha.cross(&r) + w.cross(&v);
        // The identity leaves the body's attitude as it is, bit for bit (a product would turn
        // -0 into +0).
        let orientation = match self.grasp_orientation {
            [1.0, 0.0, 0.0, 0.0] => q,
            _ => q * self.grasp_frame().ok_or_else(|| zero_grasp_orientation(self.grasp_orientation))?,
        };
        Ok(Motion {
            position: p,
            orientation,
            velocity: v,
            angular_velocity: w,
            acceleration: acc,
            angular_acceleration: alpha,
        })
    }
}

impl Default for TumbleParams {
    /// 2 °/s about (0, 0.6, 0.8), no spin, centre (0.6, 0, 1.4) m, grasp offset
    /// (−0.5, 0, 0.2) m: the grasp point starts at (0.1, 0, 1.6) m, about 10 cm from the
    /// servicer's initial flange position.
    fn default() -> Self {
        TumbleParams {
            tumble_axis: [0.0, 0.6, 0.8],
            tumble_rate: 2.0_f64.to_radians(),
            spin_axis: [0.0, 0.0, 1.0],
            spin_rate: 0.0,
            center: [0.6, 0.0, 1.4],
            grasp_offset: [-0.5, 0.0, 0.2],
            grasp_orientation: [1.0, 0.0, 0.0, 0.0],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spinning() -> TumbleParams {
        TumbleParams {
            tumble_axis: [0.3, -0.4, 0.8],
            tumble_rate: 0.2,
            spin_axis: [0.0, 1.0, 1.0],
            spin_rate: -0.7,
            center: [0.6, 0.1, 1.4],
            grasp_offset: [-0.5, 0.2, 0.3],
            grasp_orientation: [1.0, 0.0, 0.0, 0.0],
        }
    }

    /// Angular velocity from quaternion derivative: ω = 2 q̇ q* (vector part).
    fn omega_from_quaternions(q0: [f64; 4], q1: [f64; 4], h: f64) -> [f64; 3] {
        let qd: Vec<f64> = (0..4).map(|i| (q1[i] - q0[i]) / (2.0 * h)).collect();
        let m = [(q0[0] + q1[0]) / 2.0, (q0[1] + q1[1]) / 2.0, (q0[2] + q1[2]) / 2.0, (q0[3] + q1[3]) / 2.0];
        // q̇ ⊗ conj(q), vector part
        let (a0, a) = (qd[0], [qd[1], qd[2], qd[3]]);
        let (b0, b) = (m[0], [-m[1], -m[2], -m[3]]);
        let cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        [0, 1, 2].map(|i| 2.0 * (a0 * b[i] + b0 * a[i] + cross[i]))
    }

    #[test]
    fn closed_form_matches_central_differences() {
        let p = spinning();
        let h = 1e-5;
        for t in [0.0, 0.37, 5.0, 123.4] {
            let s = p.grasp_state(t).unwrap();
            let m = p.grasp_state(t - h).unwrap();
            let pl = p.grasp_state(t + h).unwrap();
            for i in 0..3 {
                let fd_v = (pl.position[i] - m.position[i]) / (2.0 * h);
                let fd_a = (pl.velocity[i] - m.velocity[i]) / (2.0 * h);
                let fd_al = (pl.angular_velocity[i] - m.angular_velocity[i]) / (2.0 * h);
                assert!((fd_v - s.velocity[i]).abs() < 1e-8, "v[{i}] at {t}: fd {fd_v} vs {}", s.velocity[i]);
                assert!((fd_a - s.acceleration[i]).abs() < 1e-8, "a[{i}] at {t}: fd {fd_a} vs {}", s.acceleration[i]);
                assert!(
                    (fd_al - s.angular_acceleration[i]).abs() < 1e-8,
                    "alpha[{i}] at {t}: fd {fd_al} vs {}",
                    s.angular_acceleration[i]
                );
            }
            let w = omega_from_quaternions(m.wxyz(), pl.wxyz(), h);
            for i in 0..3 {
                assert!(
                    (w[i] - s.angular_velocity[i]).abs() < 1e-8,
                    "w[{i}] at {t}: fd {} vs {}",
                    w[i],
                    s.angular_velocity[i]
                );
            }
            let n: f64 = s.wxyz().iter().map(|x| x * x).sum();
            assert!((n - 1.0).abs() < 1e-14);
        }
        // the spin makes the angular acceleration non-zero, so the test above is not vacuous
        let s = p.grasp_state(1.0).unwrap();
        assert!(s.angular_acceleration.iter().map(|x| x.abs()).sum::<f64>() > 1e-3);
    }

    #[test]
    fn default_tumbles_at_two_degrees_per_second_about_its_axis() {
        let p = TumbleParams::default();
        let s0 = p.grasp_state(0.0).unwrap();
        assert_eq!(s0.wxyz(), [1.0, 0.0, 0.0, 0.0]);
        for i in 0..3 {
            assert!((s0.position[i] - [0.1, 0.0, 1.6][i]).abs() < 1e-15);
        }
        let s = p.grasp_state(90.0).unwrap(); // 180°
        let [qw, _, qy, qz] = s.wxyz();
        assert!(qw.abs() < 1e-15, "w after 180°: {qw}");
        assert!((qy - 0.6).abs() < 1e-15 && (qz - 0.8).abs() < 1e-15);
        let w = (s.angular_velocity.iter().map(|x| x * x).sum::<f64>()).sqrt();
        assert!((w - 2.0_f64.to_radians()).abs() < 1e-16);
        assert_eq!(s.angular_acceleration, Vector3::zeros());
        // distance from the centre is preserved
        let d = |g: &Motion| ((0..3).map(|i| (g.position[i] - p.center[i]).powi(2)).sum::<f64>()).sqrt();
        assert!((d(&s) - d(&s0)).abs() < 1e-15);
    }

    #[test]
    fn a_turned_grasp_frame_turns_only_the_attitude() {
        let body = spinning();
        // 90° about z, given unnormalized.
        let turned = TumbleParams { grasp_orientation: [2.0, 0.0, 0.0, 2.0], ..body };
        for t in [0.0, 1.3, 40.0] {
            let (a, b) = (body.grasp_state(t).unwrap(), turned.grasp_state(t).unwrap());
            let q_g = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
            assert!((b.orientation.angle_to(&(a.orientation * q_g))) < 1e-15, "t = {t}");
            assert_eq!((a.position, a.velocity, a.acceleration), (b.position, b.velocity, b.acceleration));
            assert_eq!((a.angular_velocity, a.angular_acceleration), (b.angular_velocity, b.angular_acceleration));
        }
        let zero = TumbleParams { grasp_orientation: [0.0; 4], ..body };
        assert_eq!(zero.grasp_state(0.0), Err(zero_grasp_orientation([0.0; 4])));
        let nan = TumbleParams { grasp_orientation: [f64::NAN, 0.0, 0.0, 0.0], ..body };
        assert!(nan.grasp_state(0.0).is_err());
    }

    #[test]
    fn zero_axes_are_rejected() {
        let mut p = TumbleParams { tumble_axis: [0.0; 3], ..TumbleParams::default() };
        assert_eq!(p.grasp_state(0.0), Err(zero_tumble_axis([0.0; 3])));
        p.tumble_axis = [1.0, 0.0, 0.0];
        p.spin_axis = [0.0; 3];
        assert!(p.grasp_state(0.0).is_ok(), "a zero spin axis is fine without spin");
        p.spin_rate = 0.1;
        let e = p.grasp_state(0.0).unwrap_err();
        assert_eq!(e.quantity().map(|q| q.is(Parameter::SpinAxis)), Some(true));
        // In the model's words (the FMU names tumble.axis and spin.axis).
        assert!(
            e.to_string()
                .starts_with("invalid value for spin axis: must be a non-zero vector when the spin rate = 0.1"),
            "{e}"
        );
    }

    #[test]
    fn outputs_are_the_grasp_motion_and_overflow_is_named() {
        let p = spinning();
        let out = p.outputs(2.0).unwrap();
        assert_eq!(out.grasp, p.grasp_state(2.0).unwrap());
        assert_eq!(out.values().len(), Output::ALL.map(Output::len).iter().sum::<usize>());
        assert_eq!(out.get(Output::GraspOrientation, 0), out.grasp.orientation.w);
        // ω² r overflows the acceleration first.
        let fast = TumbleParams { tumble_rate: 1e200, ..p };
        assert_eq!(fast.outputs(0.0), Err(Error::non_finite_output(Output::GraspAcceleration, 0.0)));
        let e = fast.outputs(0.0).unwrap_err().to_string();
        assert_eq!(e, "outputs: the grasp point's acceleration is not finite at t = 0 s");
    }
}
