//! The emulator's output quantities and their values at one time.

use crate::dynamics::motion::{Field, Motion};
use crate::error::Quantity;

/// The emulator's output quantities, in the order the FMU declares them: the base motion that the
/// emulating robot imposes, and the free-floating command it follows. Each is declared here once:
/// its length, its values ([`Outputs::get`]) and its finiteness check ([`Outputs::is_finite`])
/// follow from the variant, and the FMU's row names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    BasePosition,
    BaseOrientation,
    BaseVelocity,
    BaseAngularVelocity,
    BaseAcceleration,
    BaseAngularAcceleration,
    CommandPosition,
    CommandOrientation,
}

impl Output {
    pub const ALL: [Output; 8] = [
        Output::BasePosition,
        Output::BaseOrientation,
        Output::BaseVelocity,
        Output::BaseAngularVelocity,
        Output::BaseAcceleration,
        Output::BaseAngularAcceleration,
        Output::CommandPosition,
        Output::CommandOrientation,
    ];

    /// Which motion ([`Outputs::command`] or not) and which field of it.
    fn field(self) -> (bool, Field) {
        match self {
            Output::BasePosition => (false, Field::Position),
            Output::BaseOrientation => (false, Field::Orientation),
            Output::BaseVelocity => (false, Field::Velocity),
            Output::BaseAngularVelocity => (false, Field::AngularVelocity),
            Output::BaseAcceleration => (false, Field::Acceleration),
            Output::BaseAngularAcceleration => (false, Field::AngularAcceleration),
            Output::CommandPosition => (true, Field::Position),
            Output::CommandOrientation => (true, Field::Orientation),
        }
    }

    /// Number of elements (attitudes as w, x, y, z).
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        self.field().1.len()
    }
}

/// An output in the model's words (errors name it so; the FMU names its variable).
impl Quantity for Output {
    fn words(&self) -> &'static str {
        match self {
            Output::BasePosition => "the base position",
            Output::BaseOrientation => "the base attitude",
            Output::BaseVelocity => "the base velocity",
            Output::BaseAngularVelocity => "the base angular velocity",
            Output::BaseAcceleration => "the base acceleration",
            Output::BaseAngularAcceleration => "the base angular acceleration",
            Output::CommandPosition => "the commanded base position",
            Output::CommandOrientation => "the commanded base attitude",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [Output; 8] = Output::ALL;
        &ALL[*self as usize]
    }
}

/// The emulator's outputs at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// The emulating robot's motion: the base motion it imposes.
    pub motion: Motion,
    /// The free-floating command (before the robot's delay and tracking).
    pub command: Motion,
}

impl Outputs {
    fn motion_of(&self, output: Output) -> (&Motion, Field) {
        match output.field() {
            (true, field) => (&self.command, field),
            (false, field) => (&self.motion, field),
        }
    }

    /// Element `i` of `output`.
    pub fn get(&self, output: Output, i: usize) -> f64 {
        let (m, field) = self.motion_of(output);
        m.get(field, i)
    }

    /// Whether every element of `output` is finite.
    pub fn is_finite(&self, output: Output) -> bool {
        let (m, field) = self.motion_of(output);
        m.is_finite(field)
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
