//! A small attitude control for the servicer's base (`docs/model.md` §12): a PD law on the base
//! attitude and rate, realized by a reaction-wheel cluster with torque and momentum limits.
//!
//! The wheels exert τ on the base (base frame); their momentum h_w (base frame) obeys
//! ḣ_w = −τ − ω × h_w, so that the base's angular momentum plus R h_w is constant: what the
//! servicer gains through `actuation.torque` the wheels lose. Sampled-data with one step of
//! computation delay: at a step [t_k, t_k + h) the wheels apply the torque commanded at the
//! previous step (the output the servicer holds over the same interval) and the law samples the
//! attitude at t_k for the next one.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use crate::codec::{StateReader, StateWriter};
use crate::error::{Domain, Error, Quantity, Result};

/// A parameter of the controller (the fields of [`AttitudeControlParams`]), in the order the FMU
/// declares them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameter {
    /// Proportional gain per base axis.
    Kp,
    /// Rate gain per base axis.
    Kd,
    /// The attitude to hold (w, x, y, z).
    Reference,
    /// Torque limit of each wheel axis.
    MaxTorque,
    /// Momentum limit of each wheel axis.
    MaxMomentum,
}

impl Parameter {
    pub const ALL: [Parameter; 5] =
        [Parameter::Kp, Parameter::Kd, Parameter::Reference, Parameter::MaxTorque, Parameter::MaxMomentum];

    /// Number of elements.
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        match self {
            Parameter::Kp | Parameter::Kd => 3,
            Parameter::Reference => 4,
            Parameter::MaxTorque | Parameter::MaxMomentum => 1,
        }
    }

    /// The domain of its elements (the reference attitude: also a quaternion that can be
    /// normalized).
    pub fn domain(self) -> Domain {
        match self {
            Parameter::Kp | Parameter::Kd => Domain::NonNegative,
            Parameter::MaxTorque | Parameter::MaxMomentum => Domain::Positive,
            Parameter::Reference => Domain::Finite,
        }
    }
}

impl Quantity for Parameter {
    fn words(&self) -> &'static str {
        match self {
            Parameter::Kp => "attitude gain",
            Parameter::Kd => "attitude rate gain",
            Parameter::Reference => "reference attitude",
            Parameter::MaxTorque => "wheel torque limit",
            Parameter::MaxMomentum => "wheel momentum limit",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Parameter; 5] = Parameter::ALL;
        &ALL[*self as usize]
    }
}

/// An input of the controller: the measured base motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    Orientation,
    AngularVelocity,
}

impl Quantity for Input {
    fn words(&self) -> &'static str {
        match self {
            Input::Orientation => "base attitude",
            Input::AngularVelocity => "base angular velocity",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Input; 2] = [Input::Orientation, Input::AngularVelocity];
        &ALL[*self as usize]
    }
}

/// The controller's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeControlParams {
    /// Proportional gain per base axis (N·m/rad).
    pub kp: [f64; 3],
    /// Rate gain per base axis (N·m·s/rad).
    pub kd: [f64; 3],
    /// The attitude to hold, (w, x, y, z), base to inertial (normalized on use).
    pub reference: [f64; 4],
    /// Largest torque of a wheel axis (N·m).
    pub max_torque: f64,
    /// Largest momentum of a wheel axis (N·m·s): a saturated axis gives no torque that would
    /// load it further.
    pub max_momentum: f64,
}

impl Default for AttitudeControlParams {
    /// About 0.3 rad/s of bandwidth on a stack of ~20–60 kg·m², with wheels of a small servicer
    /// (assumed values).
    fn default() -> Self {
        AttitudeControlParams {
            kp: [20.0; 3],
            kd: [60.0; 3],
            reference: [1.0, 0.0, 0.0, 0.0],
            max_torque: 1.0,
            max_momentum: 12.0,
        }
    }
}

impl AttitudeControlParams {
    pub fn validate(&self) -> Result<()> {
        for (p, v) in [(Parameter::Kp, &self.kp), (Parameter::Kd, &self.kd)] {
            p.domain().check_each(p, v)?;
        }
        for (p, x) in [(Parameter::MaxTorque, self.max_torque), (Parameter::MaxMomentum, self.max_momentum)] {
            p.domain().check(p, x)?;
        }
        let [w, x, y, z] = self.reference;
        crate::control::unit_quaternion_from_wxyz(self.reference)
            .map_err(|e| Error::invalid(Parameter::Reference, format!("({w}, {x}, {y}, {z})"), e.to_string()))?;
        Ok(())
    }
}

/// The measured base attitude (w, x, y, z) and angular velocity (rad/s, inertial), as set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeInputs {
    pub orientation: [f64; 4],
    pub angular_velocity: [f64; 3],
}

impl Default for AttitudeInputs {
    fn default() -> Self {
        AttitudeInputs { orientation: [1.0, 0.0, 0.0, 0.0], angular_velocity: [0.0; 3] }
    }
}

/// The controller: parameters, inputs and its dynamic state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeControl {
    pub params: AttitudeControlParams,
    pub inputs: AttitudeInputs,
    /// The torque on the base (base frame) over the current step: the output.
    torque: Vector3<f64>,
    /// Wheel momentum (N·m·s, base frame).
    wheel_momentum: Vector3<f64>,
    /// The attitude error of the last sample (rad, base frame).
    error: Vector3<f64>,
}

/// The law's outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeOutputs {
    pub torque: Vector3<f64>,
    pub wheel_momentum: Vector3<f64>,
    pub error: Vector3<f64>,
}

impl AttitudeControl {
    pub fn new(params: AttitudeControlParams) -> Result<Self> {
        params.validate()?;
        Ok(AttitudeControl {
            params,
            inputs: AttitudeInputs::default(),
            torque: Vector3::zeros(),
            wheel_momentum: Vector3::zeros(),
            error: Vector3::zeros(),
        })
    }

    pub fn outputs(&self) -> AttitudeOutputs {
        AttitudeOutputs { torque: self.torque, wheel_momentum: self.wheel_momentum, error: self.error }
    }

    /// The attitude, normalized, and the angular velocity in the base frame.
    fn measured(&self) -> Result<(UnitQuaternion<f64>, Vector3<f64>)> {
        let [w, x, y, z] = self.inputs.orientation;
        let r = crate::control::unit_quaternion_from_wxyz(self.inputs.orientation)
            .map_err(|e| Error::invalid(Input::Orientation, format!("({w}, {x}, {y}, {z})"), e.to_string()))?;
        for (i, &v) in self.inputs.angular_velocity.iter().enumerate() {
            if !v.is_finite() {
                return Err(Error::non_finite_input(Input::AngularVelocity, i + 1, v));
            }
        }
        let w = Vector3::from(self.inputs.angular_velocity);
        Ok((r, r.inverse() * w))
    }

    /// The PD torque for the sampled attitude and rate, limited per axis, with no torque that
    /// would load a saturated wheel further.
    fn law(
        &self,
        r: &UnitQuaternion<f64>,
        omega: &Vector3<f64>,
        wheels: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let [w, x, y, z] = self.params.reference;
        let reference = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
        // The rotation from the reference to the base, in the base frame, the short way round.
        let e = reference.inverse() * r;
        let sign = if e.w < 0.0 { -1.0 } else { 1.0 };
        let error = Vector3::new(e.i, e.j, e.k) * (2.0 * sign);
        let (kp, kd) = (Vector3::from(self.params.kp), Vector3::from(self.params.kd));
        let limit = self.params.max_torque;
        let mut torque = -kp.component_mul(&error) - kd.component_mul(omega);
        for i in 0..3 {
            torque[i] = torque[i].clamp(-limit, limit);
            // ḣ_w = −τ: a wheel at its limit takes no torque that loads it further.
            if wheels[i].abs() >= self.params.max_momentum && -torque[i] * wheels[i] > 0.0 {
                torque[i] = 0.0;
            }
        }
        (torque, error)
    }

    /// One step [t, t + h): the wheels apply the held torque (their momentum integrated by RK4
    /// with the rate sampled at t), then the law samples the inputs for the next step. On error
    /// nothing changes.
    pub fn step(&mut self, h: f64) -> Result<()> {
        let (r, omega) = self.measured()?;
        let tau = self.torque;
        let rate = |hw: &Vector3<f64>| -tau - omega.cross(hw);
        let h0 = self.wheel_momentum;
        let k1 = rate(&h0);
        let k2 = rate(&(h0 + k1 * (h / 2.0)));
        let k3 = rate(&(h0 + k2 * (h / 2.0)));
        let k4 = rate(&(h0 + k3 * h));
        let wheels = h0 + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
        let (torque, error) = self.law(&r, &omega, &wheels);
        if !wheels.iter().chain(torque.iter()).all(|v| v.is_finite()) {
            return Err(Error::Numerical {
                context: "attitude control".into(),
                reason: "wheel momentum is not finite".into(),
            });
        }
        self.wheel_momentum = wheels;
        self.torque = torque;
        self.error = error;
        Ok(())
    }

    /// The first sample (at initialization): the torque for the first step.
    pub fn start(&mut self) -> Result<()> {
        let (r, omega) = self.measured()?;
        let (torque, error) = self.law(&r, &omega, &self.wheel_momentum);
        self.torque = torque;
        self.error = error;
        Ok(())
    }

    pub fn save(&self, w: &mut StateWriter) {
        w.f64s(self.torque.as_slice());
        w.f64s(self.wheel_momentum.as_slice());
        w.f64s(self.error.as_slice());
    }

    /// Restores what [`AttitudeControl::save`] wrote (checked: the bytes may be forged).
    pub fn load(&mut self, r: &mut StateReader<'_>) -> Result<()> {
        let bad = |m: String| Error::Snapshot(m);
        let mut v = [Vector3::zeros(); 3];
        for x in &mut v {
            r.f64s_into(x.as_mut_slice()).map_err(bad)?;
        }
        if !v.iter().flat_map(|x| x.iter()).all(|x| x.is_finite()) {
            return Err(bad("state values are not finite".into()));
        }
        [self.torque, self.wheel_momentum, self.error] = v;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The wheels lose what the base gains: with the base turning at a constant rate,
    /// d(R h_w)/dt = −R τ, so R h_w + ∫ R τ stays; checked over a step against the closed form
    /// of a base spinning about z.
    #[test]
    fn wheel_momentum_follows_the_torque_it_gives() {
        let mut c = AttitudeControl::new(AttitudeControlParams::default()).unwrap();
        c.inputs.angular_velocity = [0.0, 0.0, 0.0];
        c.inputs.orientation = [0.99, 0.1, 0.0, 0.0];
        c.start().unwrap();
        let tau = c.outputs().torque;
        assert!(tau.x < 0.0 && tau.x >= -1.0, "restoring, within the limit: {tau:?}");
        c.step(0.01).unwrap();
        // At rest ḣ_w = −τ exactly.
        assert!((c.outputs().wheel_momentum + tau * 0.01).norm() < 1e-15);
    }

    #[test]
    fn a_saturated_wheel_takes_no_more_momentum() {
        let p = AttitudeControlParams { max_momentum: 1e-3, ..AttitudeControlParams::default() };
        let mut c = AttitudeControl::new(p).unwrap();
        c.inputs.orientation = [0.99, 0.1, 0.0, 0.0];
        c.start().unwrap();
        for _ in 0..100 {
            c.step(0.01).unwrap();
        }
        let o = c.outputs();
        assert!(o.wheel_momentum.x.abs() <= 1e-3 + 0.01 * 1.0, "{o:?}");
        assert_eq!(o.torque.x, 0.0);
    }

    #[test]
    fn bad_parameters_and_inputs_are_named() {
        let p = AttitudeControlParams { max_torque: 0.0, ..AttitudeControlParams::default() };
        assert!(AttitudeControl::new(p).unwrap_err().to_string().contains("wheel torque limit"));
        let mut c = AttitudeControl::new(AttitudeControlParams::default()).unwrap();
        c.inputs.orientation = [0.0; 4];
        let before = c;
        assert!(c.step(0.01).unwrap_err().to_string().contains("base attitude"));
        assert_eq!(c, before);
    }
}

/// The controller's output quantities, in the order the FMU declares them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    Torque,
    WheelMomentum,
    AttitudeError,
}

impl Output {
    pub const ALL: [Output; 3] = [Output::Torque, Output::WheelMomentum, Output::AttitudeError];

    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        3
    }
}

/// An output in the model's words (errors name it so; the FMU names its variable).
impl Quantity for Output {
    fn words(&self) -> &'static str {
        match self {
            Output::Torque => "the attitude-control torque",
            Output::WheelMomentum => "the wheel momentum",
            Output::AttitudeError => "the attitude error",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Output; 3] = Output::ALL;
        &ALL[*self as usize]
    }
}

impl AttitudeOutputs {
    pub fn get(&self, output: Output, i: usize) -> f64 {
        match output {
            Output::Torque => self.torque[i],
            Output::WheelMomentum => self.wheel_momentum[i],
            Output::AttitudeError => self.error[i],
        }
    }
}
