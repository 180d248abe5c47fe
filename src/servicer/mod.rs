//! The closed loop: free-floating plant + sampled-data Cartesian impedance controller + target
//! (`docs/model.md` §3–5).
//!
//! Small API, wrapped one-to-one by the FMU: [`Servicer::new`] from parameters →
//! [`Servicer::set_inputs`] → [`Servicer::advance`] by any h ≥ 0 → [`Servicer::outputs`];
//! [`Servicer::clone`] copies the complete state, [`Servicer::save_loop`] / [`Servicer::load_loop`]
//! save and restore what the parameters and inputs do not determine.
//!
//! **Time grid.** The plant is integrated (RK4, RK5, the five-stage RK4 or RK4 with the joint-mode term, `docs/model.md` §3) on the grid t_j = j·h
//! from the start (h the integration step, a divisor of the control period T). The controller samples state and
//! inputs at t_k = k·T and holds its torque (zero-order hold) until t_{k+1}; the flange wrench
//! input `Fe` is sampled the same way at every grid point.
//!
//! **Sampling rule.** The sample at a grid point uses the state there and the inputs that hold
//! there: those of the call to [`Servicer::advance`] whose interval `[t, t + h)` contains it.
//! A grid point that is the end of a step is therefore *not* sampled by that step: its sample
//! waits for the inputs of the next step (in FMI terms: the values set before
//! `fmi2DoStep(t_c, h)` are the inputs at t_c). Until then [`Servicer::outputs`] shows the
//! sample the current inputs give (direct feedthrough of `tau`, `error.*`, `reference.*`).
//! A communication point between grid points is served by a partial step from the last grid
//! state that is not committed, so the trajectory is the same whatever the communication steps.
//!
//! **Prescribed base** (`baseMode = 1`, `docs/model.md` §8): a control sample also sets the base
//! state to the `baseMotion.*` inputs, whose acceleration the plant then holds like the torque; the
//! Cartesian laws add g(q) for the arm on the sampled base attitude.

mod inputs;
mod outputs;
mod parameters;
mod snapshot;

pub use inputs::{
    initial_flange_pose, initial_flange_pose_at, Input, InputGroup, MotionInputs, ServicerInputs, BASE_MOTION_INPUTS,
    TARGET_INPUTS,
};
pub use outputs::{Output, Outputs};
pub use parameters::{
    ControllerKind, InitialMotion, IntegratorChoice, ServicerParameters, TrajectoryMode, AUTO_STEP,
    AUTO_STEP_RK4_FLEXIBLE, DEFAULT_PAYLOAD, MAX_SUBSTEPS,
};

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use crate::control::trajectory::ReferenceTrajectory;
use crate::control::{
    drift_acceleration, inverse_dynamics_torque, jacobian_transpose_torque, pose_error, twist_error,
    wrench_acceleration, ControlContext, ControlLaw, OperationalSpace,
};
use crate::dynamics::centroidal::{center_of_mass, momentum};
use crate::dynamics::crba::crba;
use crate::dynamics::impact::grasp_impact;
use crate::dynamics::jacobian::flange_jacobian;
use crate::dynamics::kinematics::{flange_pose, flange_twist};
use crate::dynamics::motion::Motion;
use crate::dynamics::reduced::reduced_dynamics;
use crate::dynamics::rnea::rnea;
use crate::error::{Error, Result};
use crate::plant::{BaseMode, Derivative, FactoredInertia, FirstStage, Plant, PlantInput, PlantState, StepStart};
use crate::robot::{Matrix6xJ, Model, VectorJ, VectorV, NJ};
pub use crate::sampling::MAX_STEPS_PER_CALL;
use crate::sampling::{self, Clock, SampledSystem};

/// What the controller computed at one control instant, held until the next.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ControlSample {
    /// Motor torque τ_m applied: the controller's, clipped to the effort limits with
    /// `torqueSaturation`.
    torque: VectorJ,
    /// The controller's τ_m before any saturation.
    commanded: VectorJ,
    /// The target it tracked.
    target: Motion,
    /// The base acceleration ν̇_b sampled with a prescribed base (zero when free floating),
    /// held like the torque (`docs/model.md` §8).
    base_acceleration: Vector6<f64>,
}

/// The sample pending at grid point `index` with the current inputs, and the generalized
/// Jacobian of that state when the law computed it (the outputs reuse it for σ_min).
#[derive(Clone, Copy, Debug)]
struct Provisional {
    index: u64,
    sample: ControlSample,
    j_star: Option<Matrix6xJ>,
}

/// What was computed at grid point `index` for the plant step that starts there, handed to the
/// plant as a [`StepStart`] (derived data: never saved, dropped when the loop state is rolled
/// back or loaded). The control sample's H* factor, and the derivative that the outputs
/// computed there (the mount wrench), would otherwise be computed again by the step
/// (`docs/model.md` §3, *The first stage*).
#[derive(Clone, Copy, Debug)]
struct GridStart {
    index: u64,
    /// The plant's workspace holds the forward kinematics of the grid state: a control sample
    /// ran them at this grid point and nothing has used the workspace since (the outputs and
    /// [`Servicer::current_state`] clear it).
    kinematics: bool,
    factored: Option<FactoredInertia>,
    derivative: Option<Derivative>,
}

impl GridStart {
    /// The one of grid point `index` in `kept`, a new one if what is kept is of another point.
    fn at(kept: &mut Option<GridStart>, index: u64) -> &mut GridStart {
        if !matches!(kept, Some(start) if start.index == index) {
            *kept = None;
        }
        kept.get_or_insert_with(|| GridStart::new(index))
    }

    fn new(index: u64) -> Self {
        GridStart { index, kinematics: false, factored: None, derivative: None }
    }

    fn step_start(&self) -> StepStart<'_> {
        StepStart {
            kinematics: self.kinematics,
            factored: self.factored.as_ref(),
            derivative: self.derivative.as_ref(),
        }
    }
}

/// Everything that changes while the loop runs (a plain value: cheap to save and restore).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LoopState {
    /// Plant state at the clock's grid point.
    grid: PlantState,
    /// The integration grid, the current time and the sample taken.
    clock: Clock,
    /// The last control sample and the flange wrench sampled at the last grid point.
    held: ControlSample,
    held_fe: Vector6<f64>,
    /// The base actuation sampled at the last grid point, turned into the inertial frame there
    /// (`docs/model.md` §11).
    held_actuation: Vector6<f64>,
    /// Whether the singularity warning was given.
    warned_singular: bool,
    /// The target is fixed to the flange (the plant carries the combined body).
    grasped: bool,
    /// The flange pose at the grasp (inertial, at rest), held afterwards by the Cartesian laws
    /// in the frame of the system's centre of mass (`docs/model.md` §11).
    hold: Motion,
    /// The system's centre of mass at the grasp (m, inertial).
    hold_com: Vector3<f64>,
    /// The impulse of a grasp taken in the current call to `advance` (zero otherwise): what the
    /// flange gave the target, [N·s; N·m·s about the flange origin], inertial.
    impulse: Vector6<f64>,
}

/// The step that resolves friction on rigid joints: [`parameters::FRICTION_STEP_FRACTION`] of
/// m / (F_c/v_s + F_v)_max with m the smallest eigenvalue of H* at q0 (`docs/model.md` §7).
fn rigid_friction_step(plant: &Plant, params: &ServicerParameters) -> f64 {
    let mut data: crate::robot::Data = crate::robot::Data::default();
    crate::dynamics::kinematics::forward_kinematics(
        plant.model(),
        &mut data,
        &Vector3::zeros(),
        &UnitQuaternion::identity(),
        &params.q0,
    );
    let h = crba(&mut data);
    let jac = flange_jacobian(&data);
    match reduced_dynamics(&h, &jac) {
        Ok(r) => {
            parameters::FRICTION_STEP_FRACTION * r.h_star.symmetric_eigenvalues().min()
                / params.friction.max_slope().max()
        }
        Err(_) => f64::NAN,
    }
}

/// g(q): the joint torques that hold the arm still against `gravity` with its base held, at the
/// base attitude of `s` (joint rows of RNEA at zero velocity and acceleration, `docs/model.md` §8).
fn arm_gravity_torque(plant: &mut Plant, s: &PlantState, gravity: &Vector3<f64>) -> VectorJ {
    plant.forward_kinematics(s);
    arm_gravity_at_kinematics(plant, gravity)
}

/// [`arm_gravity_torque`] at the configuration whose forward kinematics the plant's workspace
/// holds (the RNEA sets its own, zero, velocities).
fn arm_gravity_at_kinematics(plant: &mut Plant, gravity: &Vector3<f64>) -> VectorJ {
    let g = rnea(&mut plant.data, &VectorV::zeros(), &VectorV::zeros(), gravity, &Vector6::zeros());
    g.fixed_rows::<NJ>(6).into_owned()
}

/// The closed-loop servicer.
#[derive(Clone, Debug)]
pub struct Servicer {
    params: ServicerParameters,
    plant: Plant,
    trajectory: ReferenceTrajectory,
    inputs: ServicerInputs,
    state: LoopState,
    /// The pending control sample with the current inputs, once computed (derived data: cleared
    /// when inputs or gains change, never saved).
    provisional: Option<Provisional>,
    /// What the step from the current grid point can take over (derived data, like
    /// `provisional`).
    start: Option<GridStart>,
    /// Messages for the importer's log (warnings), drained by [`Servicer::take_messages`].
    messages: Vec<String>,
    /// The model the plant does not carry: the arm with its payload before the grasp, the arm
    /// alone after it (swapped in and out, [`Servicer::sync_model`]).
    other_model: Model,
    /// Whether the plant carries the payload (follows `state.grasped`).
    plant_has_payload: bool,
}

impl Servicer {
    /// The loop at t = 0: base at the origin at rest, joints at q0 with θ = q0, inputs at their
    /// start values (target = initial flange pose, zero twist, torque and wrench). The first
    /// sample is taken with the inputs of the first step.
    pub fn new(model: Model, params: ServicerParameters) -> Result<Self> {
        params.validate()?;
        let other_model = model.with_payload(&params.payload);
        let initial = params.initial;
        let base_orientation = crate::control::unit_quaternion_from_wxyz(initial.base_orientation)?;
        let (p0, r0) = initial_flange_pose_at(&model, &initial.base_position, &base_orientation, &params.q0);
        let trajectory = ReferenceTrajectory::new(params.maneuver, p0, r0)?;
        // The Cartesian laws factor H* at every control instant, free floating the plant's own
        // (docs/model.md §3, *The first stage*): the first stage then starts from it. External
        // torques factor nothing, and on a prescribed base the plant's H_m is not the
        // controller's H*, so there the ABA is cheaper (flexible joints with the joint-mode term
        // start from the factor anyway).
        let first_stage = match (params.base, params.control_law()) {
            (BaseMode::FreeFloating, ControlLaw::JacobianTranspose(_) | ControlLaw::InverseDynamics(_)) => {
                FirstStage::FromFactor
            }
            (BaseMode::FreeFloating, ControlLaw::External) | (BaseMode::Prescribed, _) => FirstStage::Aba,
        };
        let mut plant = Plant::new(model, params.plant_config())?
            .with_integrator(params.effective_integrator())
            .with_first_stage(first_stage)
            .with_friction(params.friction)?
            .with_base(params.base);
        let target = Motion::at_rest(p0, r0);
        let mut grid = PlantState::at_rest(initial.base_position, base_orientation, params.q0);
        // docs/model.md §11: the base's twist and the joint rates; the motors move with the links.
        let mut nu = VectorV::zeros();
        nu.fixed_rows_mut::<3>(0).copy_from(&initial.base_velocity);
        nu.fixed_rows_mut::<3>(3).copy_from(&initial.base_angular_velocity);
        nu.fixed_rows_mut::<NJ>(6).copy_from(&initial.qd0);
        grid.set_nu(&nu);
        grid.set_theta(&params.q0, &initial.qd0);
        match (params.base, params.flexible_joints) {
            // docs/model.md §8: on a held base the arm starts at rest in 1 g, its springs carrying
            // its weight, K(θ₀ − q₀) = g(q₀) (the first sample redoes this for the sampled attitude).
            (BaseMode::Prescribed, true) => {
                let load = arm_gravity_torque(&mut plant, &grid, &params.gravity);
                grid.set_theta(&(params.q0 + load.component_div(&params.elasticity.stiffness)), &VectorJ::zeros());
            }
            (BaseMode::Prescribed, false) | (BaseMode::FreeFloating, _) => {}
        }
        let state = LoopState {
            grid,
            clock: Clock::new(params.effective_integration_step(), params.substeps()?, "integration step"),
            held: ControlSample {
                torque: VectorJ::zeros(),
                commanded: VectorJ::zeros(),
                target,
                base_acceleration: Vector6::zeros(),
            },
            held_fe: Vector6::zeros(),
            held_actuation: Vector6::zeros(),
            warned_singular: false,
            grasped: false,
            hold: target,
            hold_com: Vector3::zeros(),
            impulse: Vector6::zeros(),
        };
        let mut messages = Vec::new();
        // docs/model.md §7: with rigid joints the automatic step does not resolve friction.
        if !params.flexible_joints && params.friction.is_active() && params.integration_step == 0.0 {
            messages.push(format!(
                "friction on rigid joints: the automatic integration step ({} s) does not resolve it; set integrationStep \
                 <= {:.2e} s (0.25 x the smallest joint-space inertia at q0 x friction.smoothingVelocity / the largest \
                 friction slope, docs/model.md section 7)",
                params.effective_integration_step(),
                rigid_friction_step(&plant, &params)
            ));
        }
        if params.torque_saturation {
            let unlimited: Vec<String> = plant
                .model
                .joints
                .iter()
                .enumerate()
                .filter(|(_, j)| !(j.effort > 0.0))
                .map(|(i, _)| (i + 1).to_string())
                .collect();
            if !unlimited.is_empty() {
                messages.push(format!(
                    "torque saturation: the URDF gives no <limit effort> for joint(s) {}: their torque is not clipped",
                    unlimited.join(", ")
                ));
            }
        }
        Ok(Self {
            params,
            plant,
            trajectory,
            inputs: ServicerInputs::at_rest(p0, r0),
            state,
            provisional: None,
            start: None,
            messages,
            other_model,
            plant_has_payload: false,
        })
    }

    /// The arm's model (without a grasped payload).
    fn arm_model(&self) -> &Model {
        if self.plant_has_payload {
            &self.other_model
        } else {
            &self.plant.model
        }
    }

    /// Puts the model that `state.grasped` says into the plant (after the loop state was set
    /// back or loaded).
    fn sync_model(&mut self) {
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
    fn grasp_pending(&self) -> bool {
        self.inputs.grasp && !self.state.grasped
    }

    /// Takes the grasp at the current grid point (`docs/model.md` §11): the velocities jump by
    /// the momentum balance of [`grasp_impact`], the plant carries the combined body from now
    /// on, and the Cartesian laws hold the flange where it is.
    fn take_grasp(&mut self) -> Result<()> {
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
        let impact = grasp_impact(
            &self.plant.model,
            &self.other_model,
            &mut self.plant.data,
            &s.base_position(),
            &s.base_orientation(),
            &s.q(),
            &s.nu(),
            &self.params.payload,
            &twist,
        )?;
        // The workspace now holds the combined model's kinematics of the grid configuration.
        let pose = flange_pose(&self.plant.data);
        let (p, r) = (pose.translation.vector, pose.rotation);
        let com = center_of_mass(&self.plant.data);
        let f = impact.impulse.fixed_rows::<3>(0).into_owned();
        let n = impact.impulse.fixed_rows::<3>(3).into_owned() - p.cross(&f);
        let mut next = s;
        next.set_nu(&impact.nu);
        if !self.params.flexible_joints {
            // Rigid: the motor is the link.
            next.set_theta(&s.q(), &impact.nu.fixed_rows::<NJ>(6).into_owned());
        }
        self.state.grid = next;
        self.state.grasped = true;
        self.state.hold = Motion::at_rest(p, r);
        self.state.hold_com = com;
        self.state.impulse = Vector6::new(f.x, f.y, f.z, n.x, n.y, n.z);
        self.sync_model();
        self.start = None;
        self.provisional = None;
        Ok(())
    }

    pub fn parameters(&self) -> &ServicerParameters {
        &self.params
    }
    /// The arm's model (without a grasped payload).
    pub fn model(&self) -> &Model {
        self.arm_model()
    }
    pub fn time(&self) -> f64 {
        self.state.clock.time()
    }
    /// The integration step h (s).
    pub fn integration_step(&self) -> f64 {
        self.state.clock.h()
    }
    pub fn inputs(&self) -> &ServicerInputs {
        &self.inputs
    }
    /// The plant state on the integration grid (at or just before [`Servicer::time`]).
    pub fn grid_state(&self) -> &PlantState {
        &self.state.grid
    }

    /// Sets the inputs. Values are checked where they are used (when a sample is taken, before
    /// anything changes), because an importer may set a quaternion one component at a time.
    pub fn set_inputs(&mut self, inputs: ServicerInputs) {
        *self.inputs_mut() = inputs;
    }

    /// The inputs, for changing some of them.
    pub fn inputs_mut(&mut self) -> &mut ServicerInputs {
        self.provisional = None;
        &mut self.inputs
    }

    /// Changes the tunable parameters (the gains) between steps; a difference in any other
    /// parameter is refused, naming it. Validated first; on error nothing changes.
    pub fn set_parameters(&mut self, params: &ServicerParameters) -> Result<()> {
        if self.params.changes_fixed(params) {
            return Err(Error::invalid(
                "parameters",
                "a new value",
                "fixed parameter: set before initialization only (only the gains are tunable)",
            ));
        }
        params.validate()?;
        self.params = *params;
        self.provisional = None;
        Ok(())
    }

    /// Advances the loop by `step ≥ 0` seconds. On error nothing has changed. Errors:
    /// [`Error::Numerical`] when the integration diverges, [`Error::TooMuchWork`] for a step of
    /// more than [`MAX_STEPS_PER_CALL`] integration steps, others for bad inputs.
    pub fn advance(&mut self, step: f64) -> Result<()> {
        // The impulse output holds for the call in which the grasp is taken.
        let impulse = std::mem::replace(&mut self.state.impulse, Vector6::zeros());
        let result = sampling::advance(self, step);
        if result.is_err() {
            self.state.impulse = impulse;
        }
        result
    }

    /// [`Servicer::advance`], then the outputs at the new time, as one operation: if the outputs
    /// cannot be computed (a state that diverged without becoming non-finite), the step is
    /// rolled back too, and the error says the state diverged.
    pub fn advance_to_outputs(&mut self, step: f64) -> Result<Outputs> {
        let saved = self.state;
        self.advance(step)?;
        match self.outputs() {
            Ok(out) => Ok(out),
            Err(e) => {
                self.state = saved;
                self.sync_model();
                self.provisional = None;
                self.start = None;
                Err(self.diverged(e))
            }
        }
    }

    /// A numerical failure of the controller during a step means that the integrated state has
    /// diverged (the initial state is sound): say so, with the remedies.
    fn diverged(&self, e: Error) -> Error {
        match e {
            Error::Numerical { context, reason } => Error::Numerical {
                context: format!("controller at t = {} s", self.grid_time()),
                reason: format!(
                    "{context}: {reason}. The state has diverged: either the closed loop is unstable for these gains, \
                     joint parameters and torques, or the integration step ({:e} s) is too coarse for the joint \
                     stiffness/damping (reduce it)",
                    self.state.clock.h()
                ),
            },
            other => other,
        }
    }

    fn grid_time(&self) -> f64 {
        self.state.clock.grid_time()
    }

    /// The sample of the current grid point has not been taken.
    fn sample_pending(&self) -> bool {
        self.state.clock.sample_pending()
    }

    fn is_control_instant(&self) -> bool {
        self.state.clock.is_control_instant()
    }

    /// What the plant integrates over the next step: the held torque, flange wrench and base
    /// acceleration (the latter used with a prescribed base only).
    fn held_input(&self) -> PlantInput {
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
    fn take_sample(&mut self, j: u64, is_control_instant: bool) -> Result<()> {
        if self.grasp_pending() {
            self.take_grasp()?;
        }
        if is_control_instant {
            // The provisional sample is looked at before it is taken: taking moves the whole
            // option, present or not.
            let provisional = if self.provisional.is_some() { self.provisional.take() } else { None };
            let (sample, fresh) = match provisional {
                Some(p) if p.index == j => (p.sample, false),
                _ => (self.control_sample()?.0, true),
            };
            // A Cartesian law sampled just now ran the forward kinematics of the sampled state,
            // which the step starts from.
            let kinematics = fresh
                && match self.params.control_law() {
                    ControlLaw::External => false,
                    ControlLaw::JacobianTranspose(_) | ControlLaw::InverseDynamics(_) => true,
                };
            match self.params.base {
                // The sampled state is the grid state (no copy of it).
                BaseMode::FreeFloating => GridStart::at(&mut self.start, j).kinematics = kinematics,
                BaseMode::Prescribed => {
                    let grid = self.state.grid;
                    self.state.grid = self.sampled_state(&grid)?;
                    // The base was set to the inputs: what was computed at the grid state before
                    // does not hold.
                    self.start = Some(GridStart { kinematics, ..GridStart::new(j) });
                }
            }
            self.state.held = sample;
        }
        self.state.held_fe = self.inputs.fe;
        self.state.held_actuation = self.inertial_actuation();
        Ok(())
    }

    /// The `actuation.*` inputs turned from the base frame into the inertial one at the grid
    /// state's attitude (held over the integration step, so that the momentum gains exactly
    /// h·F in each step). Zero stays exactly zero.
    fn inertial_actuation(&self) -> Vector6<f64> {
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
    /// law computed it.
    fn provisional_sample(&mut self) -> Result<(ControlSample, Option<Matrix6xJ>)> {
        let index = self.state.clock.grid_index();
        match self.provisional {
            Some(p) if p.index == index => Ok((p.sample, p.j_star)),
            // The sample comes after the grasp these inputs ask for: taken on a copy (an
            // allocation, once, outside the step loop), its J* not that of the current state.
            _ if self.grasp_pending() => {
                let mut probe = self.clone();
                probe.take_grasp()?;
                let (sample, _) = probe.control_sample()?;
                self.provisional = Some(Provisional { index, sample, j_star: None });
                Ok((sample, None))
            }
            _ => {
                let (sample, j_star) = self.control_sample()?;
                self.provisional = Some(Provisional { index, sample, j_star });
                Ok((sample, j_star))
            }
        }
    }

    /// Checks the inputs that the next samples will use.
    fn check_inputs(&self) -> Result<()> {
        let finite = |input: Input, v: &[f64]| {
            v.iter().enumerate().try_for_each(|(i, &value)| {
                if value.is_finite() {
                    Ok(())
                } else {
                    Err(Error::NonFiniteInput { name: input.label(), index: i + 1, value })
                }
            })
        };
        finite(Input::FlangeWrench, self.inputs.fe.as_slice())?;
        finite(Input::ActuationForce, &self.inputs.actuation.as_slice()[..3])?;
        finite(Input::ActuationTorque, &self.inputs.actuation.as_slice()[3..])?;
        if self.state.grasped && !self.inputs.grasp {
            return Err(Error::invalid(
                Input::Grasp.label(),
                "false",
                "the target is grasped: releasing it is not supported (docs/model.md section 11)",
            ));
        }
        match self.params.base {
            BaseMode::Prescribed if self.inputs.actuation != Vector6::zeros() => {
                let input = if self.inputs.actuation.fixed_rows::<3>(0) != Vector3::zeros() {
                    Input::ActuationForce
                } else {
                    Input::ActuationTorque
                };
                return Err(Error::invalid(
                    input.label(),
                    "a non-zero value",
                    "with a prescribed base the base follows the baseMotion.* inputs: it takes no actuation",
                ));
            }
            BaseMode::Prescribed if self.grasp_pending() => {
                return Err(Error::invalid(
                    Input::Grasp.label(),
                    "true",
                    "a grasp needs a free-floating base: with a prescribed base the emulating robot's loads are not \
                     modelled",
                ));
            }
            BaseMode::Prescribed | BaseMode::FreeFloating => {}
        }
        if self.grasp_pending() {
            finite(Input::TargetVelocity, &self.inputs.target.velocity)?;
            finite(Input::TargetAngularVelocity, &self.inputs.target.angular_velocity)?;
        }
        match self.params.control_law() {
            ControlLaw::External => finite(Input::MotorTorqueCommand, self.inputs.tau_command.as_slice())?,
            ControlLaw::JacobianTranspose(_) | ControlLaw::InverseDynamics(_) => {}
        }
        match self.params.trajectory {
            TrajectoryMode::Inputs => self.inputs.target.to_motion(&TARGET_INPUTS).map(|_| ())?,
            TrajectoryMode::BuiltIn => {}
        }
        match self.params.base {
            BaseMode::Prescribed => self.inputs.base_motion.to_motion(&BASE_MOTION_INPUTS).map(|_| ())?,
            BaseMode::FreeFloating => {}
        }
        Ok(())
    }

    /// The plant state that a control sample at the current grid point sees, `docs/model.md` §8:
    /// with a prescribed base, `s` with the base pose and twist of the `baseMotion.*` inputs
    /// (and, at t = 0 with flexible joints, the motors where the springs carry the arm's weight,
    /// K(θ − q) = g(q)); free floating, `s` itself.
    fn sampled_state(&mut self, s: &PlantState) -> Result<PlantState> {
        match self.params.base {
            BaseMode::FreeFloating => Ok(*s),
            BaseMode::Prescribed => {
                let m = self.inputs.base_motion.to_motion(&BASE_MOTION_INPUTS)?;
                let mut out = *s;
                out.set_base(&m.position, &m.orientation, &m.twist());
                if self.state.clock.grid_index() == 0 && self.params.flexible_joints {
                    let load = self.arm_gravity(&out);
                    let theta = out.q() + load.component_div(&self.params.elasticity.stiffness);
                    out.set_theta(&theta, &out.q_dot());
                }
                Ok(out)
            }
        }
    }

    /// g(q) at the base attitude of `s` (see [`arm_gravity_torque`]).
    fn arm_gravity(&mut self, s: &PlantState) -> VectorJ {
        arm_gravity_torque(&mut self.plant, s, &self.params.gravity)
    }

    /// The target at time t: the built-in manoeuvre, or the inputs.
    fn target_at(&self, t: f64) -> Result<Motion> {
        match self.params.trajectory {
            TrajectoryMode::BuiltIn => self.trajectory.sample(t),
            TrajectoryMode::Inputs => self.inputs.target.to_motion(&TARGET_INPUTS),
        }
    }

    /// After the grasp, the reference (`docs/model.md` §11): the flange pose at the grasp, held
    /// in the frame of the system's centre of mass, which moves uniformly unless actuation acts
    /// (the momentum the target brought cannot be removed by the arm): the grasp position moved
    /// as the centre of mass moved since, at its velocity P/m, and the grasp attitude, at rest.
    /// The Cartesian laws then damp the target's motion; the angular momentum is the AOCS's to
    /// remove (`actuation.torque`). `data` holds the kinematics and twists of the sampled state.
    fn held_flange(&self, data: &crate::robot::Data) -> Motion {
        let com = center_of_mass(data);
        let velocity = momentum(data).fixed_rows::<3>(0) / self.plant.model.total_mass();
        let hold = &self.state.hold;
        Motion { position: hold.position + (com - self.state.hold_com), velocity: velocity.into_owned(), ..*hold }
    }

    /// The target of a control sample at the sampled state `s`: the held grasp pose once grasped
    /// (from kinematics computed here: the Cartesian laws compute them in their context and call
    /// [`Servicer::held_flange`] there instead), the built-in manoeuvre or the inputs before.
    fn sample_target(&mut self, s: &PlantState, t: f64) -> Result<Motion> {
        if self.state.grasped {
            self.plant.update_kinematics(s);
            Ok(self.held_flange(&self.plant.data))
        } else {
            self.target_at(t)
        }
    }

    /// The controller at the current grid point (a control instant) with the current inputs, and
    /// J* of the state when the law needed it.
    fn control_sample(&mut self) -> Result<(ControlSample, Option<Matrix6xJ>)> {
        let t_k = self.grid_time();
        let grid = self.state.grid;
        let s = self.sampled_state(&grid)?;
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
                (self.with_gravity_compensation(tau), Some(j), target)
            }
            ControlLaw::InverseDynamics(gains) => {
                let (tau, j, target) =
                    self.with_control_context(&s, given, true, |k| inverse_dynamics_torque(&gains, k))?;
                (self.with_gravity_compensation(tau), Some(j), target)
            }
        };
        if !torque.iter().all(|v| v.is_finite()) {
            return Err(Error::Numerical {
                context: "controller".into(),
                reason: format!("torque is not finite at t = {t_k} s"),
            });
        }
        let applied = self.saturated(&torque);
        Ok((ControlSample { torque: applied, commanded: torque, target, base_acceleration }, j_star))
    }

    /// `torque` clipped to ±`<limit effort>` of the joints that give one, with
    /// `torqueSaturation`; else `torque`.
    fn saturated(&self, torque: &VectorJ) -> VectorJ {
        if !self.params.torque_saturation {
            return *torque;
        }
        let joints = &self.plant.model.joints;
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
    /// base attitude (RNEA) scaled by gravityCompensation (`docs/model.md` §8). Called right after
    /// [`Servicer::with_control_context`], whose forward kinematics of the sampled state it uses.
    fn with_gravity_compensation(&mut self, tau: VectorJ) -> VectorJ {
        match self.params.base {
            BaseMode::FreeFloating => tau,
            BaseMode::Prescribed => {
                tau + arm_gravity_at_kinematics(&mut self.plant, &self.params.gravity)
                    * self.params.gravity_compensation
            }
        }
    }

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
    fn with_control_context(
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

    /// Plant state at the current time: the grid state, or a partial integration step from it
    /// with the held torque and wrench.
    pub fn current_state(&mut self) -> Result<PlantState> {
        self.workspace_used();
        let dt = self.state.clock.since_grid();
        let mut s = self.state.grid;
        if dt > 0.0 {
            let input = self.held_input();
            self.plant.step(&mut s, &input, dt)?;
        }
        Ok(s)
    }

    /// Notes that the plant's workspace is about to be used for something other than the next
    /// step: it will not hold the kinematics of the grid state.
    fn workspace_used(&mut self) {
        if let Some(start) = &mut self.start {
            start.kinematics = false;
        }
    }

    /// Warnings produced since the last call (e.g. the singularity warning, given once).
    pub fn take_messages(&mut self) -> Vec<String> {
        std::mem::take(&mut self.messages)
    }
}

/// The loop on its clock: a sample takes the controller (and the flange wrench), a step
/// integrates the plant with what is held.
impl SampledSystem for Servicer {
    type Checkpoint = LoopState;

    fn clock(&mut self) -> &mut Clock {
        &mut self.state.clock
    }

    fn check_inputs(&self) -> Result<()> {
        Servicer::check_inputs(self)
    }

    fn checkpoint(&mut self) -> LoopState {
        self.state
    }

    fn roll_back(&mut self, checkpoint: LoopState) {
        self.state = checkpoint;
        self.sync_model();
        self.start = None;
    }

    fn sample(&mut self, index: u64, is_control_instant: bool) -> Result<()> {
        self.take_sample(index, is_control_instant).map_err(|e| self.diverged(e))
    }

    fn step(&mut self, h: f64) -> Result<()> {
        let input = self.held_input();
        let index = self.state.clock.grid_index();
        let start = match &self.start {
            Some(start) if start.index == index => start.step_start(),
            _ => StepStart::default(),
        };
        self.plant.step_from(&mut self.state.grid, &input, h, &start)
    }
}
