//! The emulator's parameters ([`Parameter`], the fields of [`super::EmulatorParameters`]) and
//! inputs ([`Input`]) as its errors name them, in the model's words (its outputs are
//! [`super::Output`]); the FMU's table names their variables.

use crate::error::{Domain, Quantity};

/// A parameter of the emulator, in the order the FMU declares them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameter {
    /// T: the sampling period of the joint measurements and of the command.
    SamplePeriod,
    /// The base centre of mass at t = 0.
    InitialPosition,
    /// The base attitude at t = 0 (w, x, y, z).
    InitialOrientation,
    /// The emulating robot's pure delay, a whole number of periods.
    Delay,
    /// The bandwidth of the emulating robot's tracking (0 = ideal).
    Bandwidth,
    /// The damping ratio of that tracking.
    Damping,
}

impl Parameter {
    pub const ALL: [Parameter; 6] = [
        Parameter::SamplePeriod,
        Parameter::InitialPosition,
        Parameter::InitialOrientation,
        Parameter::Delay,
        Parameter::Bandwidth,
        Parameter::Damping,
    ];

    /// Number of elements.
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        match self {
            Parameter::InitialPosition => 3,
            Parameter::InitialOrientation => 4,
            Parameter::SamplePeriod | Parameter::Delay | Parameter::Bandwidth | Parameter::Damping => 1,
        }
    }

    /// The domain of its elements ([`super::EmulatorParameters::validate`] adds: the delay a
    /// whole number of periods, the bandwidth within the filter's steps, the attitude a
    /// quaternion that can be normalized).
    pub fn domain(self) -> Domain {
        match self {
            Parameter::SamplePeriod | Parameter::Damping => Domain::Positive,
            Parameter::Delay | Parameter::Bandwidth => Domain::NonNegative,
            Parameter::InitialPosition | Parameter::InitialOrientation => Domain::Finite,
        }
    }
}

impl Quantity for Parameter {
    fn words(&self) -> &'static str {
        match self {
            Parameter::SamplePeriod => "sample period",
            Parameter::InitialPosition => "initial base position",
            Parameter::InitialOrientation => "initial base attitude",
            Parameter::Delay => "the emulating robot's delay",
            Parameter::Bandwidth => "the emulating robot's bandwidth",
            Parameter::Damping => "the emulating robot's damping ratio",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Parameter; 6] = Parameter::ALL;
        &ALL[*self as usize]
    }
}

/// An input of the emulator: the arm's measured joints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    JointAngles,
    JointRates,
}

impl Input {
    pub const ALL: [Input; 2] = [Input::JointAngles, Input::JointRates];
}

impl Quantity for Input {
    fn words(&self) -> &'static str {
        match self {
            Input::JointAngles => "measured joint angles",
            Input::JointRates => "measured joint rates",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Input; 2] = Input::ALL;
        &ALL[*self as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::super::Output;
    use super::*;

    #[test]
    fn quantities_are_listed_in_order() {
        assert!(Parameter::ALL.iter().enumerate().all(|(i, p)| *p as usize == i));
        assert!(Input::ALL.iter().enumerate().all(|(i, p)| *p as usize == i));
        assert!(Output::ALL.iter().enumerate().all(|(i, p)| *p as usize == i));
    }
}
