//! What a Cartesian law sees at a control instant, built from the plant's kinematics.

use nalgebra::{Vector3, Vector6};

use super::grasp::held_flange;
use super::*;
use crate::control::{wrench_acceleration, ControlContext, OperationalSpace, SampledRobot};
use crate::dynamics::motion::Motion;
use crate::error::Result;
use crate::plant::{BaseMode, PlantState};
use crate::robot::{Matrix6xJ, VectorJ};

impl Servicer {
    /// Builds what a Cartesian law sees at the sampled state `s` (reduced dynamics of eq. 2–4,
    /// Λ of eq. 10, errors of eq. 5–7) and applies `law` to it; returns the torque, J*, the
    /// target tracked: `target`, or with `None` the held grasp pose ([`held_flange`]) from
    /// the kinematics computed here, which it keeps for the grid point ([`GridStart`]).
    /// `feedforward`: also compute μ and the wrench acceleration (eq. 12), which only the
    /// inverse-dynamics law uses. Neither law uses C* (the bias of eq. 2), so it is not computed.
    ///
    /// The controller's model is the free-floating robot in both base modes (the facility
    /// verifies the free-floating controller). Its gravity: free floating, the plant's field
    /// (μ holds it, and the JT law adds g*, which is zero for a uniform field); on a
    /// prescribed base, the emulated orbit: no gravity in the model, and the loop adds the arm's
    /// gravity torque g(q) to either law (`docs/model.md` §8).
    pub(super) fn with_control_context(
        &mut self,
        s: &PlantState,
        target: Option<Motion>,
        feedforward: bool,
        law: impl FnOnce(&ControlContext<'_>) -> VectorJ,
    ) -> Result<(VectorJ, Matrix6xJ, Motion)> {
        let nu = s.nu();
        let g = match self.params.base {
            BaseMode::FreeFloating => self.params.gravity,
            BaseMode::Prescribed => Vector3::zeros(),
        };
        // The kinematics the step to this grid point left, if they are of `s` and still held.
        let index = self.state.clock.grid_index();
        let known = self.start.as_ref().filter(|start| start.index == index).and_then(|start| start.kinematics);
        let kinematics = self.plant.kinematics_of(s, known.as_ref());
        // The step from this grid point may start from these kinematics (the plant checks that
        // they are of its state), and so may the outputs' derivative here.
        GridStart::at(&mut self.start, index).kinematics = Some(kinematics);
        let (flange_twist, target) = {
            let velocities = self.plant.velocities(&kinematics, &nu)?;
            let target = match target {
                Some(t) => t,
                None => held_flange(&self.state, &velocities),
            };
            (velocities.flange_twist(), target)
        };
        let reduced = self.plant.reduced_dynamics(&kinematics)?;
        // The next plant step starts from this configuration (free floating, the sampled state is
        // the grid state): its first stage (and joint-mode term) take H factored here (H* and the
        // base elimination) rather than factor it again.
        let h_star = reduced.h_star_factor()?;
        let os = OperationalSpace::from_factor(&reduced, h_star)?;
        if self.plant.takes_free_floating_factor() {
            let slot = &mut GridStart::at(&mut self.start, index).factored;
            self.plant.free_floating_factor(&kinematics, &reduced, h_star, slot)?;
        }
        if os.is_regularized() && !self.state.warned_singular {
            self.state.warned_singular = true;
            self.messages.push(format!(
                "near a dynamic singularity at t = {:.6} s: the operational-space inertia is regularized (Tikhonov {:.3e}); tracking degrades, torques stay finite",
                self.state.clock.grid_time(),
                os.regularization
            ));
        }
        let flange_pose = self.plant.flange_pose(&kinematics)?;
        let gravity_torque = match self.params.base {
            // g* (eq. 8, §5), which the JT law adds (zero for a uniform field).
            BaseMode::FreeFloating if g == Vector3::zeros() => VectorJ::zeros(),
            BaseMode::FreeFloating => {
                reduced.reduced_force(&self.plant.gravity_force(&kinematics, &g)?) * self.params.gravity_compensation
            }
            // The model is the orbit: g(q) is added by the loop (`control_sample`).
            BaseMode::Prescribed => VectorJ::zeros(),
        };
        let (drift_acceleration, wrench_acceleration) = if feedforward {
            let mu = self.plant.drift_acceleration(&kinematics, &nu, &g)?;
            (mu, wrench_acceleration(&os.lambda_inv, &reduced, &self.inputs.fe))
        } else {
            (Vector6::zeros(), Vector6::zeros())
        };
        let robot = SampledRobot {
            os: &os,
            flange_pose,
            flange_twist,
            q_dot: s.q_dot(),
            gravity_torque,
            drift_acceleration,
            wrench_acceleration,
        };
        let k = ControlContext::new(robot, &target, self.params.null_space_damping);
        Ok((law(&k), reduced.j_star, target))
    }
}
