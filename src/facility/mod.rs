//! The base emulator of the ground facility (paper §5, Fig. 8; `docs/model.md` §9): from the
//! measured joint positions and rates of the arm, integrate the motion that the servicer's base
//! would have if it floated free, and the motion of the industrial robot that emulates it.
//!
//! **Free-floating base.** With zero total momentum (the servicer starts at rest), momentum
//! conservation gives the base twist algebraically (eq. 1's first row integrated once, better
//! conditioned than integrating the accelerations):
//!
//! H_b(x_b, q) ν_b + H_bm(x_b, q) q̇ = 0   ⇒   ν_b = M(x_b, q, q̇) = −H_b⁻¹ H_bm q̇,
//!
//! with H_b, H_bm the blocks of the mass matrix of the same URDF (CRBA). The base pose x_b = (c,
//! R) follows from ċ = v_com, Ṙ = `[ω_b]×` R.
//!
//! **Sampling.** On the grid t_k = k·T (T = `samplePeriod`) the emulator samples q_k, q̇_k (the
//! inputs that hold at t_k, as FreeFloatingServicer samples its inputs). Over [t_k, t_{k+1}] the
//! joints are extrapolated from the last two samples (second-order hold),
//! q(τ) = q_k + τ q̇_k + ½ τ² q̈_k, q̇(τ) = q̇_k + τ q̈_k with q̈_k = (q̇_k − q̇_{k−1})/T, and the pose
//! is integrated by one RK4 step with ν_b = M(x_b, q(τ), q̇(τ)). The command at t_{k+1} is the
//! pose x_{k+1}, the twist ν̂_{k+1} = M(x_{k+1}, q(T), q̇_k) and the acceleration
//! â_{k+1} = (ν̂_{k+1} − ν̂_k)/T: every output at t_{k+1} depends on samples up to t_k only (no
//! direct feedthrough: the facility's one-sample loop delay, and a loop with the servicer that
//! is well posed for any master). Fed with a free-floating run, the pose follows that run's base
//! to O(T²); the twist lags by T and the acceleration by 1.5 T (the rate is not extrapolated:
//! doing so makes the loop with the servicer diverge).
//!
//! **The emulating robot** follows the command with a pure delay of n_d periods
//! (`tracking.delay`) and a second-order low-pass of bandwidth f (`tracking.bandwidth`, 0 =
//! ideal) and damping ζ, on the position and, with the rotation vector of R_ref Rᵀ, on the
//! attitude: ẍ = ω_n²(x_ref − x) − 2ζω_n ẋ with ω_n = 2πf; the reference over a period is the
//! delayed command extrapolated with its twist and acceleration. Defaults: ideal (no delay,
//! infinite bandwidth): the robot's motion is the command.
//!
//! Between grid points the outputs are the robot's motion extrapolated with its acceleration
//! held (as the servicer's prescribed base moves between samples). No heap allocation after
//! construction.
//!
//! One job per file:
//! - `mod.rs`: the [`BaseEmulator`] and its state, construction, inputs and outputs at the
//!   current time;
//! - `parameters.rs`: [`EmulatorParameters`], their checks, and the [`Tracking`] they give;
//! - `outputs.rs`: the output quantities ([`Output`]) and their values at one time ([`Outputs`]);
//! - `quantities.rs`: the parameters ([`Parameter`]) and inputs ([`Input`]) as errors name them;
//! - `period.rs`: one sample period (the free-floating base by momentum conservation and RK4,
//!   the delay line, the robot's tracking) and the emulator on its sampled-data clock;
//! - `filter.rs`: the emulating robot's second-order tracking filter;
//! - `extrapolation.rs`: the joints' second-order hold, a motion extrapolated with its
//!   acceleration held ([`extrapolate`]), and the pose and quaternion helpers;
//! - `snapshot.rs`: saving and restoring the dynamic state.

mod extrapolation;
mod filter;
mod outputs;
mod parameters;
mod period;
mod quantities;
mod snapshot;

pub use extrapolation::extrapolate;
pub use outputs::{Output, Outputs};
pub use parameters::{EmulatorParameters, Tracking, MAX_DELAY_SAMPLES, MAX_FILTER_SUBSTEPS};
pub use quantities::{Input, Parameter};

use crate::dynamics::motion::Motion;
use crate::error::{Error, Result};
use crate::robot::{Data, Model, VectorJ};
use crate::sampling::{self, Clock};

/// The emulator's dynamic state (a plain value: cheap to save and restore).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct EmulatorState {
    /// The grid of sample periods, the current time and the sample taken.
    clock: Clock,
    /// The joint positions and rates of the last sample.
    sampled_q: VectorJ,
    sampled_q_dot: VectorJ,
    /// The joint rates of the sample before (zero before the first: at rest).
    previous_q_dot: VectorJ,
    /// The free-floating command at the grid point (pose, twist ν̂, acceleration â).
    command: Motion,
    /// The emulating robot's motion at the grid point.
    robot: Motion,
    /// Next slot of the delay line.
    head: usize,
}

/// The base emulator.
#[derive(Clone, Debug)]
pub struct BaseEmulator {
    params: EmulatorParameters,
    model: Model,
    data: Data,
    tracking: Tracking,
    /// Inputs: measured joint positions and rates.
    q: VectorJ,
    q_dot: VectorJ,
    state: EmulatorState,
    /// The last n_d + 1 commands (ring buffer, allocated once): `delay_line[head]` is the
    /// oldest, the one the robot follows.
    delay_line: Vec<Motion>,
    /// Slots of the delay line as they were before the current call (for the rollback of a
    /// failed call without allocating): `undo_count` slots from `undo_head`.
    undo: Vec<Motion>,
    undo_head: usize,
    undo_count: usize,
}

impl BaseEmulator {
    /// The emulator at t = 0: the base at its initial pose at rest (the emulated system starts at
    /// rest with zero momentum), joints at `q0` at rest.
    pub fn new(model: Model, params: EmulatorParameters, q0: VectorJ) -> Result<Self> {
        params.validate()?;
        let r0 = crate::control::unit_quaternion_from_wxyz(params.initial_orientation)?;
        let rest = Motion::at_rest(params.initial_position, r0);
        let n_d = params.delay_samples()?;
        Ok(BaseEmulator {
            tracking: params.tracking()?,
            params,
            model,
            data: Data::default(),
            q: q0,
            q_dot: VectorJ::zeros(),
            state: EmulatorState {
                clock: Clock::new(params.sample_period, 1, "sample period"),
                sampled_q: q0,
                sampled_q_dot: VectorJ::zeros(),
                previous_q_dot: VectorJ::zeros(),
                command: rest,
                robot: rest,
                head: 0,
            },
            delay_line: vec![rest; n_d + 1],
            undo: vec![rest; n_d + 1],
            undo_head: 0,
            undo_count: 0,
        })
    }

    pub fn parameters(&self) -> &EmulatorParameters {
        &self.params
    }
    pub fn model(&self) -> &Model {
        &self.model
    }
    pub fn time(&self) -> f64 {
        self.state.clock.time()
    }

    /// Sets the measured joint positions and rates (checked when sampled).
    pub fn set_joints(&mut self, q: &VectorJ, q_dot: &VectorJ) {
        self.q = *q;
        self.q_dot = *q_dot;
    }
    pub fn joints(&self) -> (VectorJ, VectorJ) {
        (self.q, self.q_dot)
    }
    /// The measured joint positions, for setting some of them.
    pub fn q_mut(&mut self) -> &mut VectorJ {
        &mut self.q
    }
    /// The measured joint rates, for setting some of them.
    pub fn q_dot_mut(&mut self) -> &mut VectorJ {
        &mut self.q_dot
    }
    /// The sample period T (s).
    pub fn sample_period(&self) -> f64 {
        self.params.sample_period
    }
    /// Advances by `step ≥ 0` s (the sampling rule of docs/model.md §5). On error nothing has
    /// changed.
    pub fn advance(&mut self, step: f64) -> Result<()> {
        sampling::advance(self, step)
    }

    /// The emulating robot's motion at the current time: its motion at the last grid point
    /// extrapolated with its acceleration.
    pub fn motion(&self) -> Motion {
        extrapolate(&self.state.robot, self.state.clock.since_grid())
    }

    /// The outputs at the current time: the robot's motion and the command.
    pub fn outputs(&self) -> Outputs {
        Outputs { motion: self.motion(), command: self.command() }
    }

    /// Checks that the outputs at the current time are finite: a finite but enormous state (a
    /// forged one, say) can still overflow them, and NaN must not leave unnoticed.
    pub fn check_outputs(&self) -> Result<()> {
        match self.outputs().first_non_finite() {
            None => Ok(()),
            Some(output) => Err(Error::non_finite_output(output, self.time())),
        }
    }

    /// The free-floating command at the current time (before the robot's delay and tracking).
    pub fn command(&self) -> Motion {
        extrapolate(&self.state.command, self.state.clock.since_grid())
    }
}
