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

use nalgebra::{Quaternion, SVector, UnitQuaternion, Vector3, Vector6};

use crate::codec::{StateReader, StateWriter};
use crate::dynamics::crba::crba;
use crate::dynamics::kinematics::forward_kinematics;
use crate::dynamics::motion::{read_motion, write_motion, Field, Motion};
use crate::error::{Error, Reason, Result};
use crate::robot::{Data, Model, VectorJ, NJ};
use crate::sampling::{self, Clock, ClockState, SampledSystem};
use crate::spatial::{angular, linear};

mod quantities;
pub use quantities::{Input, Parameter};

/// At most this many periods of delay (1 s at the default 1 ms).
pub const MAX_DELAY_SAMPLES: usize = 1000;
/// At most this many filter substeps per period.
pub const MAX_FILTER_SUBSTEPS: usize = 1000;
/// RK4 substeps of the filter per period: ω_n·T/n ≤ this (RK4's error per substep in the
/// filter mode ~ (ω_n T/n)⁵/120 ≤ 3e-6 relative).
const FILTER_STEP: f64 = 0.1;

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

fn filter_substeps(omega: f64, period: f64) -> usize {
    ((omega * period / FILTER_STEP).ceil() as usize).max(1)
}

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

/// Pose vector [c (3), quaternion w, x, y, z (4)].
type Pose = SVector<f64, 7>;
/// Filter state [p (3), quaternion (4), v (3), ω (3)].
type FilterState = SVector<f64, 13>;

fn pose_of(position: &Vector3<f64>, r: &UnitQuaternion<f64>) -> Pose {
    Pose::from_column_slice(&[position.x, position.y, position.z, r.w, r.i, r.j, r.k])
}

fn quaternion_of(v: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(v[0], v[1], v[2], v[3]))
}

/// ½ [0; ω] ⊗ q with ω inertial, as [w, x, y, z].
fn quaternion_rate(q: &[f64], w: &Vector3<f64>) -> [f64; 4] {
    let dq = Quaternion::new(0.0, w.x, w.y, w.z) * Quaternion::new(q[0], q[1], q[2], q[3]) * 0.5;
    [dq.w, dq.i, dq.j, dq.k]
}

/// The motion at `tau` after `m`, with its acceleration held: what the servicer's prescribed
/// base does over a period (position and attitude to second order).
pub fn extrapolate(m: &Motion, tau: f64) -> Motion {
    if tau == 0.0 {
        return *m;
    }
    let rotation = m.angular_velocity * tau + m.angular_acceleration * (0.5 * tau * tau);
    Motion {
        position: m.position + m.velocity * tau + m.acceleration * (0.5 * tau * tau),
        orientation: UnitQuaternion::from_scaled_axis(rotation) * m.orientation,
        velocity: m.velocity + m.acceleration * tau,
        angular_velocity: m.angular_velocity + m.angular_acceleration * tau,
        ..*m
    }
}

/// Rotation vector of `a · bᵀ` (inertial), robust for small angles.
fn rotation_vector(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> Vector3<f64> {
    (a * b.inverse()).scaled_axis()
}

/// The joints over a period from sample k: q(τ) = q_k + τ q̇_k + ½ τ² q̈_k, q̇(τ) = q̇_k + τ q̈_k,
/// with q̈_k = (q̇_k − q̇_{k−1})/T (second-order hold from the last two samples).
struct JointHold {
    q: VectorJ,
    q_dot: VectorJ,
    q_ddot: VectorJ,
}

impl JointHold {
    fn at(&self, tau: f64) -> (VectorJ, VectorJ) {
        (self.q + self.q_dot * tau + self.q_ddot * (0.5 * tau * tau), self.q_dot + self.q_ddot * tau)
    }
}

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

    /// ν_b = M(x_b, q, q̇) = −H_b⁻¹ H_bm q̇ (zero momentum).
    pub fn base_twist(
        &mut self,
        position: &Vector3<f64>,
        orientation: &UnitQuaternion<f64>,
        q: &VectorJ,
        q_dot: &VectorJ,
    ) -> Result<Vector6<f64>> {
        forward_kinematics(&self.model, &mut self.data, position, orientation, q);
        let h = crba(&mut self.data);
        let hb = h.fixed_view::<6, 6>(0, 0).into_owned();
        let hbm = h.fixed_view::<6, NJ>(0, 6).into_owned();
        let chol = hb.cholesky().ok_or_else(|| Error::Numerical {
            context: "base emulator".into(),
            reason: "base inertia H_b is not positive definite".into(),
        })?;
        Ok(-chol.solve(&(hbm * q_dot)))
    }

    /// Time derivative of the pose at `tau` into the period of sample (q, q̇).
    fn pose_rate(&mut self, x: &Pose, joints: &JointHold, tau: f64) -> Result<Pose> {
        let c = Vector3::new(x[0], x[1], x[2]);
        let r = quaternion_of(&x.as_slice()[3..7]);
        let (q, q_dot) = joints.at(tau);
        let nu = self.base_twist(&c, &r, &q, &q_dot)?;
        let (v, w) = (linear(&nu), angular(&nu));
        let dq = quaternion_rate(&x.as_slice()[3..7], &w);
        Ok(Pose::from_column_slice(&[v.x, v.y, v.z, dq[0], dq[1], dq[2], dq[3]]))
    }

    /// Advances by `step ≥ 0` s (the sampling rule of docs/model.md §5). On error nothing has
    /// changed.
    pub fn advance(&mut self, step: f64) -> Result<()> {
        sampling::advance(self, step)
    }

    /// Writes `command` into the slot at `head` (kept for the rollback) and moves `head` on.
    fn push(&mut self, command: Motion) {
        let n = self.delay_line.len();
        let slot = self.state.head;
        if self.undo_count < n {
            self.undo[slot] = self.delay_line[slot];
            self.undo_count += 1;
        }
        self.delay_line[slot] = command;
        self.state.head = (slot + 1) % n;
    }

    /// The period [t_k, t_{k+1}] from sample k.
    fn period(&mut self) -> Result<()> {
        let t = self.params.sample_period;
        let joints = JointHold {
            q: self.state.sampled_q,
            q_dot: self.state.sampled_q_dot,
            q_ddot: (self.state.sampled_q_dot - self.state.previous_q_dot) / t,
        };
        // Free-floating base over the period: RK4 on the pose with the joints extrapolated.
        let c = self.state.command;
        let x = pose_of(&c.position, &c.orientation);
        let k1 = self.pose_rate(&x, &joints, 0.0)?;
        let k2 = self.pose_rate(&(x + k1 * (0.5 * t)), &joints, 0.5 * t)?;
        let k3 = self.pose_rate(&(x + k2 * (0.5 * t)), &joints, 0.5 * t)?;
        let k4 = self.pose_rate(&(x + k3 * t), &joints, t)?;
        let next = x + (k1 + (k2 + k3) * 2.0 + k4) * (t / 6.0);
        let position = Vector3::new(next[0], next[1], next[2]);
        let orientation = quaternion_of(&next.as_slice()[3..7]);
        // The twist at t_{k+1}: the configuration extrapolated, the rate measured at t_k. An
        // extrapolated rate would feed the arm's reaction back with a gain above one: the loop
        // with the servicer diverges (docs/model.md §9).
        let twist = self.base_twist(&position, &orientation, &joints.at(t).0, &joints.q_dot)?;
        let rate = (twist - c.twist()) / t;
        let command = Motion {
            position,
            orientation,
            velocity: linear(&twist),
            angular_velocity: angular(&twist),
            acceleration: linear(&rate),
            angular_acceleration: angular(&rate),
        };
        let finite = next.iter().chain(twist.iter()).chain(rate.iter()).all(|v| v.is_finite());
        if !finite {
            return Err(Error::Numerical {
                context: "base emulator".into(),
                reason: "the base motion is not finite".into(),
            });
        }
        // The robot over the period follows the delayed command for t_k (the oldest slot); after
        // the push of the command for t_{k+1}, the oldest slot is the delayed one for t_{k+1}.
        self.state.robot = match self.tracking {
            Tracking::Ideal => {
                self.push(command);
                self.delay_line[self.state.head]
            }
            Tracking::SecondOrder { omega, zeta } => {
                let reference = self.delay_line[self.state.head];
                let x = self.filter(&reference, omega, zeta)?;
                self.push(command);
                filter_motion(&x, &self.delay_line[self.state.head], omega, zeta)
            }
        };
        self.state.command = command;
        Ok(())
    }

    /// The robot's filter over one period with the reference `r` extrapolated.
    fn filter(&self, r: &Motion, omega: f64, zeta: f64) -> Result<FilterState> {
        let t = self.params.sample_period;
        let n = filter_substeps(omega, t);
        let h = t / n as f64;
        let s = &self.state.robot;
        let mut x = FilterState::zeros();
        x.fixed_rows_mut::<7>(0).copy_from(&pose_of(&s.position, &s.orientation));
        x.fixed_rows_mut::<3>(7).copy_from(&s.velocity);
        x.fixed_rows_mut::<3>(10).copy_from(&s.angular_velocity);
        let f = |x: &FilterState, tau: f64| -> FilterState {
            let m = filter_motion(x, &extrapolate(r, tau), omega, zeta);
            let dq = quaternion_rate(&x.as_slice()[3..7], &m.angular_velocity);
            let mut d = FilterState::zeros();
            d.fixed_rows_mut::<3>(0).copy_from(&m.velocity);
            d.fixed_rows_mut::<4>(3).copy_from_slice(&dq);
            d.fixed_rows_mut::<3>(7).copy_from(&m.acceleration);
            d.fixed_rows_mut::<3>(10).copy_from(&m.angular_acceleration);
            d
        };
        for i in 0..n {
            let tau = i as f64 * h;
            let k1 = f(&x, tau);
            let k2 = f(&(x + k1 * (0.5 * h)), tau + 0.5 * h);
            let k3 = f(&(x + k2 * (0.5 * h)), tau + 0.5 * h);
            let k4 = f(&(x + k3 * h), tau + h);
            x += (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
            let q = quaternion_of(&x.as_slice()[3..7]);
            x.fixed_rows_mut::<4>(3).copy_from_slice(&[q.w, q.i, q.j, q.k]);
        }
        if !x.iter().all(|v| v.is_finite()) {
            return Err(Error::Numerical {
                context: "base emulator".into(),
                reason: "the tracking filter diverged".into(),
            });
        }
        Ok(x)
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

    /// Appends the dynamic state.
    pub fn save(&self, w: &mut StateWriter) {
        let s = &self.state;
        let ClockState { grid_index, time, sampled_index } = s.clock.saved();
        w.u64(grid_index);
        w.f64(time);
        w.u64(sampled_index);
        w.f64s(s.sampled_q.as_slice());
        w.f64s(s.sampled_q_dot.as_slice());
        w.f64s(s.previous_q_dot.as_slice());
        write_motion(w, &s.command);
        write_motion(w, &s.robot);
        w.u64(s.head as u64);
        w.u64(self.delay_line.len() as u64);
        self.delay_line.iter().for_each(|m| write_motion(w, m));
    }

    /// Restores what [`BaseEmulator::save`] wrote into an emulator built with the same
    /// parameters. Everything is checked (the bytes may be forged); on error nothing changes.
    pub fn load(&mut self, r: &mut StateReader<'_>) -> Result<()> {
        let bad = |m: String| Error::Snapshot(m);
        let grid_index = r.u64().map_err(bad)?;
        let time = r.f64().map_err(bad)?;
        let sampled_index = r.u64().map_err(bad)?;
        let (mut sampled_q, mut sampled_q_dot, mut previous_q_dot) =
            (VectorJ::zeros(), VectorJ::zeros(), VectorJ::zeros());
        r.f64s_into(sampled_q.as_mut_slice()).map_err(bad)?;
        r.f64s_into(sampled_q_dot.as_mut_slice()).map_err(bad)?;
        r.f64s_into(previous_q_dot.as_mut_slice()).map_err(bad)?;
        if !sampled_q.iter().chain(sampled_q_dot.iter()).chain(previous_q_dot.iter()).all(|v| v.is_finite()) {
            return Err(bad("the sampled joint values are not finite".into()));
        }
        let command = read_motion(r)?;
        let robot = read_motion(r)?;
        let head = r.u64().map_err(bad)? as usize;
        let n = r.u64().map_err(bad)? as usize;
        if n != self.delay_line.len() || head >= n {
            return Err(bad(format!(
                "delay line of {n} samples (head {head}) does not match the emulating robot's delay ({} samples)",
                self.delay_line.len()
            )));
        }
        let mut line = self.delay_line.clone();
        for m in line.iter_mut() {
            *m = read_motion(r)?;
        }
        let clock = self.state.clock.restored(ClockState { grid_index, time, sampled_index })?;
        self.state = EmulatorState { clock, sampled_q, sampled_q_dot, previous_q_dot, command, robot, head };
        self.delay_line.copy_from_slice(&line);
        Ok(())
    }
}

/// The robot's motion from the filter state `x` and the reference `r` at the same time:
/// pose and twist from the state, acceleration from the filter equation.
fn filter_motion(x: &FilterState, r: &Motion, omega: f64, zeta: f64) -> Motion {
    let position = Vector3::new(x[0], x[1], x[2]);
    let orientation = quaternion_of(&x.as_slice()[3..7]);
    let velocity: Vector3<f64> = x.fixed_rows::<3>(7).into_owned();
    let angular_velocity: Vector3<f64> = x.fixed_rows::<3>(10).into_owned();
    let w2 = omega * omega;
    let acceleration = (r.position - position) * w2 - velocity * (2.0 * zeta * omega);
    let angular_acceleration =
        rotation_vector(&r.orientation, &orientation) * w2 - angular_velocity * (2.0 * zeta * omega);
    Motion { position, orientation, velocity, angular_velocity, acceleration, angular_acceleration }
}

/// The emulator on its clock: a sample takes the measured joints, a step is one period.
impl SampledSystem for BaseEmulator {
    type Checkpoint = EmulatorState;

    fn clock(&mut self) -> &mut Clock {
        &mut self.state.clock
    }

    fn check_inputs(&self) -> Result<()> {
        for (input, v) in [(Input::JointAngles, &self.q), (Input::JointRates, &self.q_dot)] {
            for (i, &value) in v.iter().enumerate() {
                if !value.is_finite() {
                    return Err(Error::non_finite_input(input, i + 1, value));
                }
            }
        }
        Ok(())
    }

    /// The state, and the start of the record of the delay line's overwritten slots.
    fn checkpoint(&mut self) -> EmulatorState {
        self.undo_head = self.state.head;
        self.undo_count = 0;
        self.state
    }

    /// The state, and the slots of the delay line that the call overwrote.
    fn roll_back(&mut self, checkpoint: EmulatorState) {
        self.state = checkpoint;
        let n = self.delay_line.len();
        for i in 0..self.undo_count {
            let slot = (self.undo_head + i) % n;
            self.delay_line[slot] = self.undo[slot];
        }
    }

    fn sample(&mut self, index: u64, _is_control_instant: bool) -> Result<()> {
        // docs/model.md §11: the emulated system starts at rest with zero momentum; joints
        // that already move at t = 0 (a servicer's qd0) would need a base moving with them.
        if index == 0 {
            if let Some((i, &value)) = self.q_dot.iter().enumerate().find(|(_, v)| **v != 0.0) {
                return Err(Error::invalid_element(
                    Input::JointRates,
                    i + 1,
                    value,
                    "must be 0 at t = 0: the emulated free-floating system starts at rest with zero momentum \
                     (the servicer's qd0 must stay 0 on the facility)",
                ));
            }
        }
        self.state.previous_q_dot = self.state.sampled_q_dot;
        self.state.sampled_q = self.q;
        self.state.sampled_q_dot = self.q_dot;
        Ok(())
    }

    /// One period; its length is the clock's step, the sample period.
    fn step(&mut self, _h: f64) -> Result<()> {
        self.period()
    }

    fn end(&mut self) -> Result<()> {
        self.check_outputs()
    }
}
