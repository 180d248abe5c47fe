//! The grasp (`docs/model.md` §11): the impact, the model that carries the payload, and the
//! pose the Cartesian laws hold afterwards.

use nalgebra::Vector6;

use super::*;
use crate::dynamics::motion::Motion;
use crate::error::Result;
use crate::plant::{PlantState, Velocities};
use crate::robot::{Model, NJ};

impl Servicer {
    /// The arm's model (without a grasped payload).
    pub(super) fn arm_model(&self) -> &Model {
        if self.plant_has_payload {
            &self.other_model
        } else {
            self.plant.model()
        }
    }

    /// Puts the model that `state.grasped` says into the plant (after the loop state was set
    /// back or loaded).
    pub(super) fn sync_model(&mut self) {
        if self.plant_has_payload != self.state.grasped {
            self.plant.swap_model(&mut self.other_model);
            self.plant_has_payload = self.state.grasped;
        }
    }

    /// Whether the target is fixed to the flange.
    pub fn grasped(&self) -> bool {
        self.state.grasped
    }

    /// Whether the current inputs ask for a grasp not yet taken.
    pub(super) fn grasp_pending(&self) -> bool {
        self.inputs.grasp && !self.state.grasped
    }

    /// Takes the grasp at the current grid point (`docs/model.md` §11): the velocities jump by
    /// the momentum balance of [`grasp_impact`], the plant carries the combined body from now
    /// on, and the Cartesian laws hold the flange where it is.
    pub(super) fn take_grasp(&mut self) -> Result<()> {
        let s = self.state.grid;
        let target = &self.inputs.target;
        let twist = Vector6::new(
            target.velocity[0],
            target.velocity[1],
            target.velocity[2],
            target.angular_velocity[0],
            target.angular_velocity[1],
            target.angular_velocity[2],
        );
        let impact = self.plant.grasp_impact(&self.other_model, &s, &self.params.payload, &twist)?;
        let mut next = s;
        next.set_nu(&impact.nu);
        if !self.params.flexible_joints {
            // Rigid: the motor is the link.
            next.set_theta(&s.q(), &impact.nu.fixed_rows::<NJ>(6).into_owned());
        }
        self.state.grid = next;
        self.state.grasped = true;
        self.sync_model();
        // The flange and the centre of mass of the combined body at the grasp.
        let kinematics = self.plant.forward_kinematics(&next);
        let pose = self.plant.flange_pose(&kinematics)?;
        let (p, r) = (pose.translation.vector, pose.rotation);
        let com = self.plant.center_of_mass(&kinematics)?;
        let f = impact.impulse.fixed_rows::<3>(0).into_owned();
        let n = impact.impulse.fixed_rows::<3>(3).into_owned() - p.cross(&f);
        self.state.hold = Motion::at_rest(p, r);
        self.state.hold_com = com;
        self.state.impulse = Vector6::new(f.x, f.y, f.z, n.x, n.y, n.z);
        self.start = None;
        self.provisional = None;
        Ok(())
    }

    /// The target of a control sample at the sampled state `s`: the held grasp pose once grasped
    /// (from kinematics computed here: the Cartesian laws compute them in their context and call
    /// [`held_flange`] there instead), the built-in manoeuvre or the inputs before.
    pub(super) fn sample_target(&mut self, s: &PlantState, t: f64) -> Result<Motion> {
        if self.state.grasped {
            let total_mass = self.plant.model().total_mass();
            let kinematics = self.plant.forward_kinematics(s);
            let velocities = self.plant.velocities(&kinematics, &s.nu())?;
            Ok(held_flange(&self.state, total_mass, &velocities))
        } else {
            self.target_at(t)
        }
    }
}

/// After the grasp, the reference (`docs/model.md` §11): the flange pose at the grasp, held
/// in the frame of the system's centre of mass, which moves uniformly unless actuation acts
/// (the momentum the target brought cannot be removed by the arm): the grasp position moved
/// as the centre of mass moved since, at its velocity P/m, and the grasp attitude, at rest.
/// The Cartesian laws then damp the target's motion; the angular momentum is the AOCS's to
/// remove (`actuation.torque`). `velocities` are those of the sampled state, of the system of
/// mass `total_mass`.
pub(super) fn held_flange(state: &LoopState, total_mass: f64, velocities: &Velocities<'_>) -> Motion {
    let com = velocities.center_of_mass();
    let velocity = velocities.momentum().fixed_rows::<3>(0) / total_mass;
    let hold = &state.hold;
    Motion { position: hold.position + (com - state.hold_com), velocity: velocity.into_owned(), ..*hold }
}
