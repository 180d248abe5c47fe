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

mod checks;
mod context;
mod grasp;
mod inputs;
mod modes;
mod outputs;
mod parameter;
mod parameters;
mod plan;
mod reuse;
mod sample;
mod snapshot;
mod warnings;

pub use inputs::{
    initial_flange_pose, initial_flange_pose_at, Input, InputGroup, MotionInputs, ServicerInputs, BASE_MOTION_INPUTS,
    TARGET_INPUTS,
};
pub use modes::{ControllerKind, IntegratorChoice, TrajectoryMode};
use nalgebra::{Vector3, Vector6};
pub use outputs::{Output, Outputs};
pub use parameter::{Check, JointUnit, Kind, Parameter, Unit};
pub use parameters::{
    InitialMotion, ServicerParameters, AUTO_STEP, AUTO_STEP_RK4_FLEXIBLE, DEFAULT_PAYLOAD, MAX_SUBSTEPS,
};

use crate::control::trajectory::ReferenceTrajectory;
use crate::dynamics::motion::Motion;
use crate::error::{Error, Reason, Result};
use crate::plant::{BaseMode, FirstStage, Integrator, Plant, PlantState, StepStart};
use crate::robot::{Model, VectorJ, VectorV, NJ};
pub use crate::sampling::MAX_STEPS_PER_CALL;
use crate::sampling::{self, Clock, SampledSystem};
use plan::LoopPlan;
use reuse::GridStart;
use sample::{arm_gravity_torque, ControlSample, Provisional};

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
    /// Whether the error guard's warning was given for the current episode of steps that could
    /// not hold the tolerance (cleared by the next step that holds it; derived data, like the
    /// messages: not part of a saved state).
    guard_warned: bool,
}

impl Servicer {
    /// The loop at t = 0: base at the origin at rest, joints at q0 with θ = q0, inputs at their
    /// start values (target = initial flange pose, zero twist, torque and wrench). The first
    /// sample is taken with the inputs of the first step.
    pub fn new(model: Model, params: ServicerParameters) -> Result<Self> {
        // The parameters go down once: everything is derived from them first, the plant is built
        // from that in one call, and nothing after it reads them (docs/model.md §3).
        params.validate()?;
        let plan = LoopPlan::of(&params)?;
        let messages = warnings::construction_warnings(&model, &params, plan.step);
        let other_model = model.with_payload(&params.payload);
        let (p0, r0) =
            initial_flange_pose_at(&model, &plan.initial.base_position(), &plan.base_orientation, &plan.initial.q());
        let trajectory = ReferenceTrajectory::new(params.maneuver, p0, r0)?;
        let clock = Clock::new(plan.step, plan.substeps, "integration step");
        let mut plant = Plant::with_settings(model, plan.plant)?;
        let mut grid = plan.initial;
        let config = plant.config;
        match (plant.base_mode(), config.flexible) {
            // docs/model.md §8: on a held base the arm starts at rest in 1 g, its springs carrying
            // its weight, K(θ₀ − q₀) = g(q₀) (the first sample redoes this for the sampled attitude).
            (BaseMode::Prescribed, true) => {
                let load = arm_gravity_torque(&mut plant, &grid, &config.gravity)?;
                grid.set_theta(&(grid.q() + load.component_div(&config.elasticity.stiffness)), &VectorJ::zeros());
            }
            (BaseMode::Prescribed, false) | (BaseMode::FreeFloating, _) => {}
        }
        let target = Motion::at_rest(p0, r0);
        let state = LoopState {
            grid,
            clock,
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
            guard_warned: false,
        })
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
        if let Some(p) = self.params.changes_fixed(params) {
            return Err(Error::invalid(
                p,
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
        self.advance_then(step, |_| Ok(()))
    }

    /// [`Servicer::advance`], then the outputs at the new time, as one operation: if the outputs
    /// cannot be computed (a state that diverged without becoming non-finite), the step is
    /// rolled back too, and the error says the state diverged.
    pub fn advance_to_outputs(&mut self, step: f64) -> Result<Outputs> {
        self.advance_to(step, Servicer::outputs)
    }

    /// [`Servicer::advance_to_outputs`] written into `out` (unchanged on error), as the FMU keeps
    /// its outputs: they are not returned and copied.
    pub fn advance_to_outputs_into(&mut self, step: f64, out: &mut Outputs) -> Result<()> {
        self.advance_to(step, |s| s.outputs_into(out))
    }

    /// [`Servicer::advance`], then `outputs`: an error of `outputs` rolls the step back and
    /// says that the state diverged, of the rolled-back state as the other controller errors.
    fn advance_to<R>(&mut self, step: f64, outputs: impl FnOnce(&mut Self) -> Result<R>) -> Result<R> {
        let mut from_outputs = false;
        let result = self.advance_then(step, |s| outputs(s).inspect_err(|_| from_outputs = true));
        result.map_err(|e| if from_outputs { self.diverged(e) } else { e })
    }

    /// [`sampling::advance_then`] with the impulse output, which holds for the call in which the
    /// grasp is taken (zeroed at each call, restored if the call is rolled back).
    fn advance_then<R>(&mut self, step: f64, then: impl FnOnce(&mut Self) -> Result<R>) -> Result<R> {
        let impulse = std::mem::replace(&mut self.state.impulse, Vector6::zeros());
        let result = sampling::advance_then(self, step, then);
        if result.is_err() {
            self.state.impulse = impulse;
        }
        result
    }

    /// A numerical failure of the controller during a step means that the integrated state has
    /// diverged (the initial state is sound): say so, with the remedies.
    fn diverged(&self, e: Error) -> Error {
        match e {
            Error::Numerical { context, reason } => Error::Numerical {
                context: format!("controller at t = {} s", self.grid_time()),
                reason: Reason::new(format!("{context}: "))
                    .append(reason)
                    .then(
                        ". The state has diverged: either the closed loop is unstable for these gains, joint \
                         parameters and torques, or ",
                    )
                    .mention(Parameter::IntegrationStep)
                    .then(format!(
                        " ({:e} s) is too coarse for the joint stiffness/damping (reduce it)",
                        self.state.clock.h()
                    )),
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

    /// Plant state at the current time: the grid state, or a partial integration step from it
    /// with the held torque and wrench.
    pub fn current_state(&mut self) -> Result<PlantState> {
        let dt = self.state.clock.since_grid();
        let mut s = self.state.grid;
        if dt > 0.0 {
            let input = self.held_input();
            self.plant.step(&mut s, &input, dt)?;
        }
        Ok(s)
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
        // What was computed at the grid points of the call does not hold for the state restored.
        self.provisional = None;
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
        // Only integrator 5 reports on its substeps and guard: the others step directly.
        if self.plant.integrator() != Integrator::Rk4ExponentialModes {
            let end = self.plant.step_and_kinematics(&mut self.state.grid, &input, h, &start)?;
            // The next grid point's sample may start from the end state's kinematics.
            if end.is_some() {
                GridStart::at(&mut self.start, index + 1).kinematics = end;
            }
            return Ok(());
        }
        let report = self.plant.step_guarded(&mut self.state.grid, &input, h, &start)?;
        if report.held {
            self.guard_warned = false;
        } else if !self.guard_warned {
            // docs/model.md §3, *The error guard*: once per episode.
            self.guard_warned = true;
            let t = self.state.clock.grid_time();
            let tolerance = self.plant.tolerance();
            self.messages.push(if report.estimate > tolerance {
                format!(
                    "integration error guard: the step from t = {t} s has a local error estimate of {:.2e} (rad, \
                     rad/s) in {} substeps, above integrationTolerance = {tolerance:e}; the step was taken (bounded \
                     work per call): shorten integrationStep for this motion, or raise the tolerance",
                    report.estimate, report.pieces,
                )
            } else {
                format!(
                    "integration error guard: the step from t = {t} s is too long for the joint modes' exponential \
                     series even in {} substeps; the step was taken with the series truncated: shorten \
                     integrationStep",
                    report.pieces,
                )
            });
        }
        Ok(())
    }
}
