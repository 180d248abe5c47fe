//! Sampling: the controller's sample at a control instant (held until the next), the flange
//! wrench and actuation at every grid point, and the sample pending with the current inputs.

use nalgebra::{Vector3, Vector6};

use super::*;
use crate::control::{inverse_dynamics_torque, jacobian_transpose_torque, ControlLaw};
use crate::dynamics::motion::Motion;
use crate::error::{Error, Result};
use crate::plant::{BaseMode, Kinematics, Plant, PlantInput, PlantState};
use crate::robot::{Matrix6xJ, VectorJ, NJ};

/// What the controller computed at one control instant, held until the next.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct ControlSample {
    /// Motor torque τ_m applied: the controller's, clipped to the effort limits with
    /// `torqueSaturation`.
    pub(super) torque: VectorJ,
    /// The controller's τ_m before any saturation.
    pub(super) commanded: VectorJ,
    /// The target it tracked.
    pub(super) target: Motion,
    /// The base acceleration ν̇_b sampled with a prescribed base (zero when free floating),
    /// held like the torque (`docs/model.md` §8).
    pub(super) base_acceleration: Vector6<f64>,
}

/// A control sample with the generalized Jacobian of the state when the law computed it (the
/// outputs reuse it for σ_min).
#[derive(Clone, Copy, Debug)]
pub(super) struct Sampled {
    pub(super) sample: ControlSample,
    pub(super) j_star: Option<Matrix6xJ>,
}

/// The sample pending at grid point `index` with the current inputs.
#[derive(Clone, Copy, Debug)]
pub(super) struct Provisional {
    pub(super) index: u64,
    pub(super) sampled: Sampled,
}

/// g(q): the joint torques that hold the arm still against `gravity` with its base held, at the
/// base attitude of `s` (joint rows of RNEA at zero velocity and acceleration, `docs/model.md` §8).
pub(super) fn arm_gravity_torque(plant: &mut Plant, s: &PlantState, gravity: &Vector3<f64>) -> Result<VectorJ> {
    let kinematics = plant.forward_kinematics(s);
    arm_gravity_at(plant, &kinematics, gravity)
}

/// [`arm_gravity_torque`] at the configuration of `kinematics`.
pub(super) fn arm_gravity_at(plant: &mut Plant, kinematics: &Kinematics, gravity: &Vector3<f64>) -> Result<VectorJ> {
    Ok(plant.gravity_force(kinematics, gravity)?.fixed_rows::<NJ>(6).into_owned())
}

impl Servicer {
    /// What the plant integrates over the next step: the held torque, flange wrench and base
    /// acceleration (the latter used with a prescribed base only).
    pub(super) fn held_input(&self) -> PlantInput {
        PlantInput {
            motor_torque: self.state.held.torque,
            base_wrench: self.state.held_actuation,
            flange_wrench: self.state.held_fe,
            base_acceleration: self.state.held.base_acceleration,
        }
    }

    /// Takes the sample of grid point `j` (the current one) with the current inputs: the flange
    /// wrench, and at a control instant the controller's torque and target and, with a
    /// prescribed base, the base motion (the base state is set to the sampled pose and twist).
    pub(super) fn take_sample(&mut self, j: u64, is_control_instant: bool) -> Result<()> {
        if self.grasp_pending() {
            self.take_grasp()?;
        }
        if is_control_instant {
            // The provisional sample of this grid point is the sample; it is dropped either way.
            // Either is written into the held sample at once (no copy of it): on error the loop
            // state is rolled back (`sampling::advance`), and nothing below reads it.
            match &self.provisional {
                Some(p) if p.index == j => {
                    self.state.held = p.sampled.sample;
                    self.provisional = None;
                }
                _ => {
                    self.provisional = None;
                    self.control_sample_with(|s, sample, _| s.state.held = sample)?;
                }
            }
            match self.params.base {
                // The sampled state is the grid state (no copy of it): what the sample computed
                // there is kept for the step (`GridStart`).
                BaseMode::FreeFloating => {}
                BaseMode::Prescribed => {
                    let grid = self.state.grid;
                    self.state.grid = self.sampled_state(&grid)?;
                    // The base was set to the inputs: what was computed at the grid state before
                    // does not hold; the sample's kinematics of the sampled state may.
                    let kinematics = GridStart::at(&mut self.start, j).kinematics;
                    self.start = Some(GridStart { kinematics, ..GridStart::new(j) });
                }
            }
        }
        self.state.held_fe = self.inputs.fe;
        self.state.held_actuation = self.inertial_actuation();
        Ok(())
    }

    /// The `actuation.*` inputs turned from the base frame into the inertial one at the grid
    /// state's attitude (held over the integration step, so that the momentum gains exactly
    /// h·F in each step). Zero stays exactly zero.
    pub(super) fn inertial_actuation(&self) -> Vector6<f64> {
        let a = self.inputs.actuation;
        if a == Vector6::zeros() {
            return Vector6::zeros();
        }
        let r = self.state.grid.base_orientation();
        let force = r * Vector3::new(a[0], a[1], a[2]);
        let torque = r * Vector3::new(a[3], a[4], a[5]);
        Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
    }

    /// The sample pending at the current grid point with the current inputs, computed once and
    /// kept until the inputs or gains change (used by the outputs), with J* of the state if the
    /// law computed it: read where it is kept (no copy of it is returned).
    pub(super) fn provisional_sample(&mut self) -> Result<&Sampled> {
        let index = self.state.clock.grid_index();
        if !matches!(&self.provisional, Some(p) if p.index == index) {
            if self.grasp_pending() {
                // The sample comes after the grasp these inputs ask for: taken on a copy (an
                // allocation, once, outside the step loop), its J* and kinematics not those of
                // the current state.
                let mut probe = self.clone();
                probe.take_grasp()?;
                let sampled = Sampled { j_star: None, ..probe.control_sample()? };
                self.provisional = Some(Provisional { index, sampled });
            } else {
                self.control_sample_with(|s, sample, j_star| {
                    s.provisional = Some(Provisional { index, sampled: Sampled { sample, j_star } });
                })?;
            }
        }
        match &self.provisional {
            Some(p) => Ok(&p.sampled),
            None => Err(not_kept()),
        }
    }

    /// The plant state that a control sample at the current grid point sees, `docs/model.md` §8:
    /// with a prescribed base, `s` with the base pose and twist of the `baseMotion.*` inputs
    /// (and, at t = 0 with flexible joints, the motors where the springs carry the arm's weight,
    /// K(θ − q) = g(q)); free floating, `s` itself.
    pub(super) fn sampled_state(&mut self, s: &PlantState) -> Result<PlantState> {
        match self.params.base {
            BaseMode::FreeFloating => Ok(*s),
            BaseMode::Prescribed => {
                let m = self.inputs.base_motion.to_motion(&BASE_MOTION_INPUTS)?;
                let mut out = *s;
                out.set_base(&m.position, &m.orientation, &m.twist());
                if self.state.clock.grid_index() == 0 && self.params.flexible_joints {
                    let load = self.arm_gravity(&out)?;
                    let theta = out.q() + load.component_div(&self.params.elasticity.stiffness);
                    out.set_theta(&theta, &out.q_dot());
                }
                Ok(out)
            }
        }
    }

    /// g(q) at the base attitude of `s` (see [`arm_gravity_torque`]).
    pub(super) fn arm_gravity(&mut self, s: &PlantState) -> Result<VectorJ> {
        arm_gravity_torque(&mut self.plant, s, &self.params.gravity)
    }

    /// The target at time t: the built-in manoeuvre, or the inputs.
    pub(super) fn target_at(&self, t: f64) -> Result<Motion> {
        match self.params.trajectory {
            TrajectoryMode::BuiltIn => self.trajectory.sample(t),
            TrajectoryMode::Inputs => self.inputs.target.to_motion(&TARGET_INPUTS),
        }
    }

    /// The controller at the current grid point (a control instant) with the current inputs, and
    /// J* of the state when the law computed it.
    pub(super) fn control_sample(&mut self) -> Result<Sampled> {
        self.control_sample_with(|_, sample, j_star| Sampled { sample, j_star })
    }

    /// [`Servicer::control_sample`], handed to `keep` (with the servicer) where it is kept: the
    /// sample is written there, not returned and copied (it is about 650 bytes).
    #[inline(always)]
    pub(super) fn control_sample_with<R>(
        &mut self,
        keep: impl FnOnce(&mut Self, ControlSample, Option<Matrix6xJ>) -> R,
    ) -> Result<R> {
        let t_k = self.grid_time();
        // Free floating the sampled state is the grid state.
        let s = match self.params.base {
            BaseMode::FreeFloating => self.state.grid,
            BaseMode::Prescribed => {
                let grid = self.state.grid;
                self.sampled_state(&grid)?
            }
        };
        let base_acceleration = match self.params.base {
            BaseMode::FreeFloating => Vector6::zeros(),
            BaseMode::Prescribed => self.inputs.base_motion.to_motion(&BASE_MOTION_INPUTS)?.twist_rate(),
        };
        // Once grasped the Cartesian laws take the held pose from their own kinematics of `s`.
        let given = if self.state.grasped { None } else { Some(self.target_at(t_k)?) };
        let (torque, j_star, target) = match self.params.control_law() {
            ControlLaw::External => (self.inputs.tau_command, None, self.sample_target(&s, t_k)?),
            ControlLaw::JacobianTranspose(gains) => {
                let (tau, j, target) =
                    self.with_control_context(&s, given, false, |k| jacobian_transpose_torque(&gains, k))?;
                (self.with_gravity_compensation(tau, &s)?, Some(j), target)
            }
            ControlLaw::InverseDynamics(gains) => {
                let (tau, j, target) =
                    self.with_control_context(&s, given, true, |k| inverse_dynamics_torque(&gains, k))?;
                (self.with_gravity_compensation(tau, &s)?, Some(j), target)
            }
        };
        if !torque.iter().all(|v| v.is_finite()) {
            return Err(non_finite_torque(t_k));
        }
        let applied = self.saturated(&torque);
        let sample = ControlSample { torque: applied, commanded: torque, target, base_acceleration };
        Ok(keep(self, sample, j_star))
    }

    /// `torque` clipped to ±`<limit effort>` of the joints that give one, with
    /// `torqueSaturation`; else `torque`.
    pub(super) fn saturated(&self, torque: &VectorJ) -> VectorJ {
        if !self.params.torque_saturation {
            return *torque;
        }
        let joints = &self.plant.model().joints;
        VectorJ::from_fn(|i, _| {
            let limit = joints[i].effort;
            if limit > 0.0 {
                torque[i].clamp(-limit, limit)
            } else {
                torque[i]
            }
        })
    }

    /// A Cartesian law's torque `tau` with, on a prescribed base, g(q) for the arm on the current
    /// base attitude (RNEA) scaled by gravityCompensation (`docs/model.md` §8), on the forward
    /// kinematics of the sampled state `s` that [`Servicer::with_control_context`] computed (kept
    /// for the grid point).
    #[inline(always)]
    pub(super) fn with_gravity_compensation(&mut self, tau: VectorJ, s: &PlantState) -> Result<VectorJ> {
        match self.params.base {
            BaseMode::FreeFloating => Ok(tau),
            BaseMode::Prescribed => {
                let known = self.start.as_ref().and_then(|start| start.kinematics);
                let kinematics = self.plant.kinematics_of(s, known.as_ref());
                Ok(tau
                    + arm_gravity_at(&mut self.plant, &kinematics, &self.params.gravity)?
                        * self.params.gravity_compensation)
            }
        }
    }
}

#[cold]
fn non_finite_torque(t_k: f64) -> Error {
    Error::Numerical { context: "controller".into(), reason: format!("torque is not finite at t = {t_k} s").into() }
}

/// The error of a provisional sample that was not kept (not reached: it is kept just before).
#[cold]
fn not_kept() -> Error {
    Error::Numerical { context: "controller".into(), reason: "the provisional sample was not kept".into() }
}
