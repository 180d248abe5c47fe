//! What a Cartesian law sees at a control instant, built from the plant's kinematics.

use nalgebra::{Vector3, Vector6};

use super::*;
use crate::control::{
    drift_acceleration, pose_error, twist_error, wrench_acceleration, ControlContext, OperationalSpace,
};
use crate::dynamics::crba::crba;
use crate::dynamics::jacobian::flange_jacobian;
use crate::dynamics::kinematics::{flange_pose, flange_twist};
use crate::dynamics::motion::Motion;
use crate::dynamics::reduced::reduced_dynamics;
use crate::dynamics::rnea::rnea;
use crate::error::Result;
use crate::plant::{BaseMode, FactoredInertia, PlantState};
use crate::robot::{Matrix6xJ, VectorJ, VectorV};

impl Servicer {
    /// Builds what a Cartesian law sees at the sampled state `s` (reduced dynamics of eq. 2–4,
    /// Λ of eq. 10, errors of eq. 5–7) and applies `law` to it; returns the torque, J* and the
    /// target tracked: `target`, or with `None` the held grasp pose ([`Servicer::held_flange`])
    /// from the kinematics computed here.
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
        let s = *s;
        let nu = s.nu();
        let g = match self.params.base {
            BaseMode::FreeFloating => self.params.gravity,
            BaseMode::Prescribed => Vector3::zeros(),
        };
        self.plant.update_kinematics(&s);
        let target = match target {
            Some(t) => t,
            None => self.held_flange(&self.plant.data),
        };
        let plant = &mut self.plant;
        let h = crba(&mut plant.data);
        let jac = flange_jacobian(&plant.data);
        let reduced = reduced_dynamics(&h, &jac)?;
        // The next plant step starts from this configuration (free floating, the sampled state is
        // the grid state): its first stage (and joint-mode term) take H factored here (H* and the
        // base elimination) rather than factor it again.
        let h_star = reduced.h_star_factor()?;
        let os = OperationalSpace::from_factor(&reduced, h_star)?;
        if plant.takes_free_floating_factor() {
            let index = self.state.clock.grid_index();
            GridStart::at(&mut self.start, index).factored = Some(FactoredInertia::free_floating(&reduced, h_star));
        }
        if os.is_regularized() && !self.state.warned_singular {
            self.state.warned_singular = true;
            self.messages.push(format!(
                "near a dynamic singularity at t = {:.6} s: the operational-space inertia is regularized (Tikhonov {:.3e}); tracking degrades, torques stay finite",
                self.state.clock.grid_time(),
                os.regularization
            ));
        }
        let pose = flange_pose(&plant.data);
        let pose_error = pose_error(&pose.translation.vector, &pose.rotation, &target.position, &target.orientation);
        let twist_error = twist_error(&flange_twist(&plant.data), &target.twist());
        let gravity_torque = match self.params.base {
            // g* (eq. 8, §5), which the JT law adds (zero for a uniform field).
            BaseMode::FreeFloating if g == Vector3::zeros() => VectorJ::zeros(),
            BaseMode::FreeFloating => {
                reduced.reduced_force(&rnea(
                    &mut plant.data,
                    &VectorV::zeros(),
                    &VectorV::zeros(),
                    &g,
                    &Vector6::zeros(),
                )) * self.params.gravity_compensation
            }
            // The model is the orbit: g(q) is added by the loop (`control_sample`).
            BaseMode::Prescribed => VectorJ::zeros(),
        };
        let (drift, wrench) = if feedforward {
            let mu = drift_acceleration(&mut plant.data, &nu, &g)?;
            (mu, wrench_acceleration(&os.lambda_inv, &reduced, &self.inputs.fe))
        } else {
            (Vector6::zeros(), Vector6::zeros())
        };
        let k = ControlContext {
            os: &os,
            pose_error,
            twist_error,
            target_acceleration: target.twist_rate(),
            q_dot: s.q_dot(),
            null_space_damping: self.params.null_space_damping,
            gravity_torque,
            drift_acceleration: drift,
            wrench_acceleration: wrench,
        };
        Ok((law(&k), reduced.j_star, target))
    }
}
