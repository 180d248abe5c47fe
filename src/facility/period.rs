//! One sample period of the emulator (the free-floating base's twist from momentum
//! conservation, its pose by RK4, the delay line and the robot's tracking), and the emulator on
//! its sampled-data clock.

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use super::extrapolation::{pose_of, quaternion_of, quaternion_rate, JointHold, Pose};
use super::filter::filter_motion;
use super::{BaseEmulator, EmulatorState, Input, Tracking};
use crate::dynamics::crba::crba;
use crate::dynamics::kinematics::forward_kinematics;
use crate::dynamics::motion::Motion;
use crate::error::{Error, Result};
use crate::robot::{VectorJ, NJ};
use crate::sampling::{Clock, SampledSystem};
use crate::spatial::{angular, linear};

impl BaseEmulator {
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
