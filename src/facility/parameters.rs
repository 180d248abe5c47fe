//! The emulator's parameters, their checks and the tracking model they give.

use nalgebra::Vector3;

use super::filter::filter_substeps;
use super::Parameter;
use crate::error::{Error, Reason, Result};

/// At most this many periods of delay (1 s at the default 1 ms).
pub const MAX_DELAY_SAMPLES: usize = 1000;
/// At most this many filter substeps per period.
pub const MAX_FILTER_SUBSTEPS: usize = 1000;

/// How the emulating robot follows the command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tracking {
    /// Exactly (infinite bandwidth).
    Ideal,
    /// Second-order low-pass ω_n²/(s² + 2ζω_n s + ω_n²) on position and attitude.
    SecondOrder { omega: f64, zeta: f64 },
}

/// Parameters of the emulator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EmulatorParameters {
    /// T (s): the sampling period of the joint measurements and of the command.
    pub sample_period: f64,
    /// Base COM and attitude at t = 0 (inertial).
    pub initial_position: Vector3<f64>,
    /// (w, x, y, z), normalized on use.
    pub initial_orientation: [f64; 4],
    /// Pure delay of the emulating robot (s): a whole number of periods.
    pub delay: f64,
    /// Bandwidth f (Hz) of the emulating robot's second-order tracking; 0 = ideal.
    pub bandwidth: f64,
    /// Damping ratio ζ of that tracking.
    pub damping: f64,
}

impl Default for EmulatorParameters {
    /// T = 1 ms, base at the origin with identity attitude (FreeFloatingServicer's initial base),
    /// ideal tracking (the start values of the FMU's variable table).
    fn default() -> Self {
        EmulatorParameters {
            sample_period: 1e-3,
            initial_position: Vector3::zeros(),
            initial_orientation: [1.0, 0.0, 0.0, 0.0],
            delay: 0.0,
            bandwidth: 0.0,
            damping: 1.0,
        }
    }
}

impl EmulatorParameters {
    /// Checks the values and the relations between them; names the parameter in the model's
    /// words (the FMU names its variable).
    pub fn validate(&self) -> Result<()> {
        Parameter::SamplePeriod.domain().check(Parameter::SamplePeriod, self.sample_period)?;
        self.delay_samples()?;
        self.tracking()?;
        let [w, x, y, z] = self.initial_orientation;
        crate::control::unit_quaternion_from_wxyz(self.initial_orientation).map_err(|e| {
            Error::invalid(Parameter::InitialOrientation, format!("({w}, {x}, {y}, {z})"), e.to_string())
        })?;
        let position = Parameter::InitialPosition;
        position.domain().check_each(position, self.initial_position.as_slice())
    }

    /// n_d = delay / T, a whole number ≤ [`MAX_DELAY_SAMPLES`].
    pub fn delay_samples(&self) -> Result<usize> {
        let n = (self.delay / self.sample_period).round();
        if !(self.delay.is_finite() && self.delay >= 0.0)
            || (n * self.sample_period - self.delay).abs() > 1e-9 * self.sample_period.max(self.delay)
        {
            return Err(Error::invalid(
                Parameter::Delay,
                self.delay,
                Reason::new("must be >= 0 and a whole multiple of ")
                    .mention(Parameter::SamplePeriod)
                    .then(format!(" = {} s", self.sample_period)),
            ));
        }
        if n > MAX_DELAY_SAMPLES as f64 {
            return Err(Error::invalid(
                Parameter::Delay,
                self.delay,
                format!("is {n} sample periods, more than the {MAX_DELAY_SAMPLES} allowed"),
            ));
        }
        Ok(n as usize)
    }

    /// The tracking model of the bandwidth and the damping ratio.
    pub fn tracking(&self) -> Result<Tracking> {
        let (f, zeta) = (self.bandwidth, self.damping);
        Parameter::Bandwidth.domain().check(Parameter::Bandwidth, f)?;
        Parameter::Damping.domain().check(Parameter::Damping, zeta)?;
        if f == 0.0 {
            return Ok(Tracking::Ideal);
        }
        let omega = 2.0 * std::f64::consts::PI * f;
        if filter_substeps(omega, self.sample_period) > MAX_FILTER_SUBSTEPS {
            return Err(Error::invalid(
                Parameter::Bandwidth,
                f,
                Reason::new(format!("needs more than {MAX_FILTER_SUBSTEPS} filter steps in "))
                    .mention(Parameter::SamplePeriod)
                    .then(format!(" = {} s", self.sample_period)),
            ));
        }
        Ok(Tracking::SecondOrder { omega, zeta })
    }
}
