//! The closed loop: free-floating plant + sampled-data Cartesian impedance controller + target.
//!
//! Small API, wrapped one-to-one by the FMU: [`Servicer::new`] from parameters →
//! [`Servicer::set_inputs`] → [`Servicer::advance`] by any h ≥ 0 → [`Servicer::outputs`];
//! [`Servicer::clone`] / [`Servicer::to_bytes`] / [`Servicer::restore_bytes`] save and restore the
//! complete state.
//!
//! Time grid: the plant is integrated with RK4 on the absolute grid t_j = j·h (h the
//! integration step, a divisor of the control period T). The controller samples state and
//! inputs at t_k = k·T and holds its torque (zero-order hold) until t_{k+1}. A communication
//! point between grid points is served by a partial step from the last grid state that is not
//! committed, so the trajectory is the same whatever the communication steps.

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use crate::centroidal::momentum;
use crate::control::{
    base_inverse_inertia, inverse_dynamics_torque, jacobian_transpose_torque, pose_error, sigma_min, twist_error,
    InverseDynamicsGains, JacobianTransposeGains, OperationalSpace,
};
use crate::crba::crba;
use crate::error::{Error, Result};
use crate::flexible_joint::JointElasticity;
use crate::jacobian::flange_jacobian;
use crate::kinematics::{flange_acceleration, flange_twist, forward_kinematics};
use crate::multibody::{Model, Vector13, Vector7};
use crate::plant::{Plant, PlantConfig, PlantInput, PlantState};
use crate::reduced::{base_momentum, reduced_dynamics, ReducedDynamics};
use crate::rnea::{nonlinear_effects, rnea};
use crate::trajectory::{ManeuverParameters, ReferenceTrajectory, TargetInputs, TargetSample};

/// Which torque reaches the motors (`controller` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerKind {
    /// 0: τ_m = `tauCommand`.
    External = 0,
    /// 1: generalized Jacobian transpose (eq. 8–11).
    JacobianTranspose = 1,
    /// 2: inverse-dynamics linearization (eq. 12–16).
    InverseDynamics = 2,
}

impl ControllerKind {
    pub fn from_index(i: i64) -> Result<Self> {
        match i {
            0 => Ok(Self::External),
            1 => Ok(Self::JacobianTranspose),
            2 => Ok(Self::InverseDynamics),
            other => Err(Error::invalid(
                "controller",
                other,
                "expected 0 (external), 1 (Jacobian transpose) or 2 (inverse dynamics)",
            )),
        }
    }
}

/// Where the target comes from (`trajectory` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrajectoryMode {
    /// 0: the `target.*` inputs.
    Inputs = 0,
    /// 1: the built-in quintic manoeuvre of DESIGN §4.
    BuiltIn = 1,
}

impl TrajectoryMode {
    pub fn from_index(i: i64) -> Result<Self> {
        match i {
            0 => Ok(Self::Inputs),
            1 => Ok(Self::BuiltIn),
            other => Err(Error::invalid("trajectory", other, "expected 0 (inputs) or 1 (built-in manoeuvre)")),
        }
    }
}

/// Every parameter of the closed loop (DESIGN §5), with the design's defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServicerParameters {
    pub controller: ControllerKind,
    pub flexible_joints: bool,
    pub trajectory: TrajectoryMode,
    /// Controller sampling period T (s).
    pub control_period: f64,
    pub jt: JacobianTransposeGains,
    pub id: InverseDynamicsGains,
    /// D_n of Γ = −D_n q̇ (N·m·s/rad).
    pub null_space_damping: f64,
    pub elasticity: JointElasticity,
    /// Initial joint angles (rad).
    pub q0: Vector7,
    /// Uniform gravity (m/s², inertial).
    pub gravity: Vector3<f64>,
    /// RK4 step (s), a divisor of the control period; 0 = automatic: 1 ms rigid, 0.5 ms
    /// flexible. Halving them changes every output of the default 12 s run by ≤ 1e-12 (rigid)
    /// and ≤ 1.5e-9 (flexible, ID), inside the design's 1e-8 (test
    /// `automatic_integration_step_is_converged`).
    pub integration_step: f64,
    pub maneuver: ManeuverParameters,
}

impl Default for ServicerParameters {
    fn default() -> Self {
        Self {
            controller: ControllerKind::JacobianTranspose,
            flexible_joints: true,
            trajectory: TrajectoryMode::BuiltIn,
            control_period: 1e-3,
            jt: JacobianTransposeGains::default(),
            id: InverseDynamicsGains::default(),
            null_space_damping: 1.0,
            elasticity: JointElasticity::default(),
            q0: Vector7::from([0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0]),
            gravity: Vector3::zeros(),
            integration_step: 0.0,
            maneuver: ManeuverParameters::default(),
        }
    }
}

/// Automatic integration steps (see [`ServicerParameters::integration_step`]).
pub const AUTO_STEP_RIGID: f64 = 1e-3;
pub const AUTO_STEP_FLEXIBLE: f64 = 5e-4;

impl ServicerParameters {
    /// The RK4 step actually used.
    pub fn effective_integration_step(&self) -> f64 {
        if self.integration_step > 0.0 {
            self.integration_step
        } else {
            let auto = if self.flexible_joints { AUTO_STEP_FLEXIBLE } else { AUTO_STEP_RIGID };
            // Never longer than the control period.
            auto.min(self.control_period)
        }
    }

    /// Number of integration steps per control period.
    pub fn substeps(&self) -> Result<u64> {
        let h = self.effective_integration_step();
        let n = (self.control_period / h).round();
        if !(n >= 1.0) || ((n * h - self.control_period).abs() > 1e-9 * self.control_period) {
            return Err(Error::invalid(
                "integrationStep",
                h,
                format!("must divide controlPeriod = {} s into a whole number of steps", self.control_period),
            ));
        }
        Ok(n as u64)
    }

    /// Checks every value; the error names the parameter as in the FMI interface.
    pub fn validate(&self) -> Result<()> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(name, v, "must be finite and > 0"))
            }
        };
        let non_negative = |name: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(name, v, "must be finite and >= 0"))
            }
        };
        positive("controlPeriod", self.control_period)?;
        non_negative("integrationStep", self.integration_step)?;
        non_negative("nullSpaceDamping", self.null_space_damping)?;
        for i in 0..6 {
            non_negative(&format!("jt.Kp[{}]", i + 1), self.jt.kp[i])?;
            non_negative(&format!("jt.Kd[{}]", i + 1), self.jt.kd[i])?;
            non_negative(&format!("id.Kp[{}]", i + 1), self.id.kp[i])?;
            non_negative(&format!("id.Kd[{}]", i + 1), self.id.kd[i])?;
            non_negative(&format!("id.M[{}]", i + 1), self.id.m[i])?;
        }
        for i in 0..7 {
            if !self.q0[i].is_finite() {
                return Err(Error::invalid(format!("q0[{}]", i + 1), self.q0[i], "must be finite"));
            }
        }
        for i in 0..3 {
            if !self.gravity[i].is_finite() {
                return Err(Error::invalid(format!("gravity[{}]", i + 1), self.gravity[i], "must be finite"));
            }
        }
        self.elasticity.validate()?;
        self.maneuver.validate()?;
        self.substeps()?;
        Ok(())
    }
}

/// Inputs of the closed loop (DESIGN §5), held between calls to [`Servicer::advance`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServicerInputs {
    pub target: TargetInputs,
    /// `tauCommand` (N·m), used by controller 0.
    pub tau_command: Vector7,
    /// `Fe` = [force; torque about the flange origin] applied to the flange (inertial).
    pub fe: Vector6<f64>,
}

/// Outputs of DESIGN §5 at the current time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// Commanded motor torque τ_m (held).
    pub tau: Vector7,
    /// Measured joint torque: spring torque K(θ − q) when flexible, τ_m when rigid.
    pub tau_joint: Vector7,
    pub q: Vector7,
    pub qd: Vector7,
    pub base_position: Vector3<f64>,
    pub base_orientation: UnitQuaternion<f64>,
    pub base_velocity: Vector3<f64>,
    pub base_angular_velocity: Vector3<f64>,
    pub ee_position: Vector3<f64>,
    pub ee_orientation: UnitQuaternion<f64>,
    /// Δp = p_c − p_t against the reference at the current time.
    pub error_position: Vector3<f64>,
    /// Δφ = −2ηê against the reference at the current time.
    pub error_orientation: Vector3<f64>,
    pub momentum_linear: Vector3<f64>,
    /// About the inertial origin.
    pub momentum_angular: Vector3<f64>,
    pub reference_position: Vector3<f64>,
    pub reference_orientation: UnitQuaternion<f64>,
    /// Smallest singular value of J*.
    pub sigma_min: f64,
}

/// Everything that changes while the loop runs (a plain value: cheap to save and restore).
#[derive(Clone, Copy, Debug, PartialEq)]
struct LoopState {
    /// Plant state at t = grid_index·h.
    grid: PlantState,
    grid_index: u64,
    /// Current communication time (≥ the grid time, by less than one step).
    time: f64,
    /// Torque being applied and the target the controller sampled with it.
    held_torque: Vector7,
    held_target: TargetSample,
    /// Grid index of the last control update.
    controlled_index: u64,
    /// Whether the singularity warning was given.
    warned_singular: bool,
}

/// The closed-loop servicer.
#[derive(Clone, Debug)]
pub struct Servicer {
    params: ServicerParameters,
    plant: Plant,
    trajectory: ReferenceTrajectory,
    h: f64,
    substeps: u64,
    inputs: ServicerInputs,
    state: LoopState,
    /// Messages for the importer's log (warnings), drained by [`Servicer::take_messages`].
    messages: Vec<String>,
}

/// Initial flange pose of `model` at joint angles `q0` with the base at the origin (identity).
pub fn initial_flange_pose(model: &Model, q0: &Vector7) -> (Vector3<f64>, UnitQuaternion<f64>) {
    let mut data = crate::multibody::Data::default();
    forward_kinematics(model, &mut data, &Vector3::zeros(), &UnitQuaternion::identity(), q0);
    let pose = crate::kinematics::flange_pose(&data);
    (pose.translation.vector, pose.rotation)
}

impl Servicer {
    /// The loop at t = 0: base at the origin at rest, joints at q0 with θ = q0, inputs at their
    /// start values (target = initial flange pose, zero twist, torque and wrench), and the first
    /// control sample taken.
    pub fn new(model: Model, params: ServicerParameters) -> Result<Self> {
        params.validate()?;
        let (p0, r0) = initial_flange_pose(&model, &params.q0);
        let trajectory = ReferenceTrajectory::new(params.maneuver, p0, r0)?;
        let config =
            PlantConfig { flexible: params.flexible_joints, elasticity: params.elasticity, gravity: params.gravity };
        let plant = Plant::new(model, config)?;
        let target = TargetSample::at_rest(p0, r0);
        let inputs = ServicerInputs {
            target: TargetInputs::from_sample(&target),
            tau_command: Vector7::zeros(),
            fe: Vector6::zeros(),
        };
        let state = LoopState {
            grid: PlantState::at_rest(Vector3::zeros(), UnitQuaternion::identity(), params.q0),
            grid_index: 0,
            time: 0.0,
            held_torque: Vector7::zeros(),
            held_target: target,
            controlled_index: u64::MAX,
            warned_singular: false,
        };
        let mut s = Self {
            h: params.effective_integration_step(),
            substeps: params.substeps()?,
            params,
            plant,
            trajectory,
            inputs,
            state,
            messages: Vec::new(),
        };
        s.control_update()?;
        Ok(s)
    }

    pub fn parameters(&self) -> &ServicerParameters {
        &self.params
    }
    pub fn model(&self) -> &Model {
        &self.plant.model
    }
    pub fn time(&self) -> f64 {
        self.state.time
    }
    pub fn inputs(&self) -> &ServicerInputs {
        &self.inputs
    }
    /// The plant state on the integration grid (at or just before [`Servicer::time`]).
    pub fn grid_state(&self) -> &PlantState {
        &self.state.grid
    }

    /// Sets the inputs. Values are checked where they are used (at a control instant, by
    /// [`Servicer::advance`], before anything changes), because an importer may set a
    /// quaternion one component at a time.
    pub fn set_inputs(&mut self, inputs: ServicerInputs) {
        self.inputs = inputs;
    }

    /// Changes the gains between steps (the tunable parameters of the FMU); validated first.
    pub fn set_gains(
        &mut self,
        jt: JacobianTransposeGains,
        id: InverseDynamicsGains,
        null_space_damping: f64,
    ) -> Result<()> {
        let p = ServicerParameters { jt, id, null_space_damping, ..self.params };
        p.validate()?;
        self.params = p;
        Ok(())
    }

    /// Checks the inputs that the next control sample and the plant will use.
    fn check_inputs(&self) -> Result<()> {
        let finite = |name: &'static str, v: &[f64]| {
            v.iter().enumerate().try_for_each(|(i, &value)| {
                if value.is_finite() {
                    Ok(())
                } else {
                    Err(Error::NonFiniteInput { name, index: i + 1, value })
                }
            })
        };
        finite("Fe", self.inputs.fe.as_slice())?;
        if self.params.controller == ControllerKind::External {
            finite("tauCommand", self.inputs.tau_command.as_slice())?;
        }
        if self.params.trajectory == TrajectoryMode::Inputs {
            self.inputs.target.to_sample()?;
        }
        Ok(())
    }

    /// Advances the loop by `h ≥ 0` seconds. On error nothing has changed.
    pub fn advance(&mut self, step: f64) -> Result<()> {
        if !(step.is_finite() && step >= 0.0) {
            return Err(Error::invalid("communication step size", step, "must be finite and >= 0"));
        }
        self.check_inputs()?;
        let saved = self.state;
        let result = self.advance_unchecked(step);
        if result.is_err() {
            self.state = saved;
        }
        result
    }

    fn advance_unchecked(&mut self, step: f64) -> Result<()> {
        let t_end = self.state.time + step;
        let tol = 1e-6 * self.h;
        let input =
            PlantInput { motor_torque: Vector7::zeros(), base_wrench: Vector6::zeros(), flange_wrench: self.inputs.fe };
        while (self.state.grid_index + 1) as f64 * self.h <= t_end + tol {
            if self.control_due() {
                self.control_update()?;
            }
            let input = PlantInput { motor_torque: self.state.held_torque, ..input };
            self.plant.step_rk4(&mut self.state.grid, &input, self.h)?;
            self.state.grid_index += 1;
        }
        if self.control_due() {
            self.control_update()?;
        }
        self.state.time = t_end;
        Ok(())
    }

    /// The current grid point is a control instant whose sample has not been taken yet.
    fn control_due(&self) -> bool {
        self.state.grid_index.is_multiple_of(self.substeps) && self.state.controlled_index != self.state.grid_index
    }

    /// The target at time t: the built-in manoeuvre, or the inputs.
    fn target_at(&self, t: f64) -> Result<TargetSample> {
        match self.params.trajectory {
            TrajectoryMode::BuiltIn => self.trajectory.sample(t),
            TrajectoryMode::Inputs => self.inputs.target.to_sample(),
        }
    }

    /// Samples state and inputs at the current grid point (a control instant) and computes the
    /// motor torque held until the next one.
    fn control_update(&mut self) -> Result<()> {
        let t_k = self.state.grid_index as f64 * self.h;
        let target = self.target_at(t_k)?;
        let torque = match self.params.controller {
            ControllerKind::External => self.inputs.tau_command,
            kind => self.impedance_torque(kind, &target)?,
        };
        if !torque.iter().all(|v| v.is_finite()) {
            return Err(Error::Numerical {
                context: "controller".into(),
                reason: format!("torque is not finite at t = {t_k} s"),
            });
        }
        self.state.held_torque = torque;
        self.state.held_target = target;
        self.state.controlled_index = self.state.grid_index;
        Ok(())
    }

    fn impedance_torque(&mut self, kind: ControllerKind, target: &TargetSample) -> Result<Vector7> {
        let s = self.state.grid;
        let nu = s.nu();
        let g = self.params.gravity;
        let plant = &mut self.plant;
        plant.update_kinematics(&s);
        let h = crba(&mut plant.data);
        let jac = flange_jacobian(&plant.data);
        let bias = nonlinear_effects(&mut plant.data, &nu, &g);
        let pb = base_momentum(&plant.data);
        let reduced: ReducedDynamics = reduced_dynamics(&h, &bias, &jac, &pb)?;
        let os = OperationalSpace::new(&reduced)?;
        if os.is_regularized() && !self.state.warned_singular {
            self.state.warned_singular = true;
            self.messages.push(format!(
                "near a dynamic singularity at t = {:.6} s: the operational-space inertia is regularized (Tikhonov {:.3e}); tracking degrades, torques stay finite",
                self.state.grid_index as f64 * self.h,
                os.regularization
            ));
        }
        let pose = crate::kinematics::flange_pose(&plant.data);
        let twist = flange_twist(&plant.data);
        let dx = pose_error(&pose.translation.vector, &pose.rotation, &target.position, &target.orientation);
        let dxd = twist_error(&twist, &target.twist());
        let q_dot = s.q_dot();
        Ok(match kind {
            ControllerKind::JacobianTranspose => {
                let gravity_torque =
                    if g == Vector3::zeros() { Vector7::zeros() } else { reduced_gravity_torque(plant, &s, &h, &g)? };
                jacobian_transpose_torque(
                    &self.params.jt,
                    self.params.null_space_damping,
                    &os,
                    &dx,
                    &dxd,
                    &q_dot,
                    &gravity_torque,
                )
            }
            _ => {
                // μ: flange acceleration of the current state with τ = 0 (and F_e = 0).
                let free = crate::aba::aba(&mut plant.data, &nu, &Vector13::zeros(), &g, &Vector6::zeros())?;
                let mu = flange_acceleration(&mut plant.data, &nu, &free);
                let fe = self.inputs.fe;
                let wrench_acc = if fe == Vector6::zeros() {
                    Vector6::zeros()
                } else {
                    let hb = h.fixed_view::<6, 6>(0, 0).into_owned();
                    let jb = jac.fixed_view::<6, 6>(0, 0).into_owned();
                    (os.lambda_inv + base_inverse_inertia(&hb, &jb)?) * fe
                };
                inverse_dynamics_torque(
                    &self.params.id,
                    self.params.null_space_damping,
                    &os,
                    &dx,
                    &dxd,
                    &target.twist_rate(),
                    &mu,
                    &wrench_acc,
                    &q_dot,
                )
            }
        })
    }

    /// Plant state at the current time: the grid state, or a partial RK4 step from it.
    pub fn current_state(&mut self) -> Result<PlantState> {
        let dt = self.state.time - self.state.grid_index as f64 * self.h;
        let mut s = self.state.grid;
        if dt > 1e-6 * self.h {
            let input = PlantInput {
                motor_torque: self.state.held_torque,
                base_wrench: Vector6::zeros(),
                flange_wrench: self.inputs.fe,
            };
            self.plant.step_rk4(&mut s, &input, dt)?;
        }
        Ok(s)
    }

    /// The outputs of DESIGN §5 at the current time.
    pub fn outputs(&mut self) -> Result<Outputs> {
        let s = self.current_state()?;
        let t = self.state.time;
        let reference = match self.params.trajectory {
            TrajectoryMode::BuiltIn => self.trajectory.sample(t)?,
            TrajectoryMode::Inputs => self.state.held_target,
        };
        let plant = &mut self.plant;
        plant.update_kinematics(&s);
        let h = momentum(&plant.data);
        let pose = crate::kinematics::flange_pose(&plant.data);
        let (p, r) = (pose.translation.vector, pose.rotation);
        let nu = s.nu();
        let mass = crba(&mut plant.data);
        let jac = flange_jacobian(&plant.data);
        let pb = base_momentum(&plant.data);
        let reduced = reduced_dynamics(&mass, &Vector13::zeros(), &jac, &pb)?;
        let tau = self.state.held_torque;
        let tau_joint =
            if self.params.flexible_joints { self.params.elasticity.spring_torque(&s.theta(), &s.q()) } else { tau };
        let e = pose_error(&p, &r, &reference.position, &reference.orientation);
        let out = Outputs {
            tau,
            tau_joint,
            q: s.q(),
            qd: s.q_dot(),
            base_position: s.base_position(),
            base_orientation: s.base_orientation(),
            base_velocity: Vector3::new(nu[0], nu[1], nu[2]),
            base_angular_velocity: Vector3::new(nu[3], nu[4], nu[5]),
            ee_position: p,
            ee_orientation: r,
            error_position: Vector3::new(e[0], e[1], e[2]),
            error_orientation: Vector3::new(e[3], e[4], e[5]),
            momentum_linear: Vector3::new(h[0], h[1], h[2]),
            momentum_angular: Vector3::new(h[3], h[4], h[5]),
            reference_position: reference.position,
            reference_orientation: reference.orientation,
            sigma_min: sigma_min(&reduced.j_star),
        };
        Ok(out)
    }

    /// Warnings produced since the last call (e.g. the singularity warning, given once).
    pub fn take_messages(&mut self) -> Vec<String> {
        std::mem::take(&mut self.messages)
    }

    /// Serializes the complete state (parameters, inputs, loop state) as a versioned byte string
    /// with no pointers: see [`Servicer::restore_bytes`].
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = bytes::Writer::new();
        w.raw(SNAPSHOT_MAGIC);
        w.u64(SNAPSHOT_VERSION);
        w.u64(model_fingerprint(&self.plant.model));
        let p = &self.params;
        w.u64(p.controller as u64);
        w.u64(p.flexible_joints as u64);
        w.u64(p.trajectory as u64);
        w.f64(p.control_period);
        w.slice(p.jt.kp.as_slice());
        w.slice(p.jt.kd.as_slice());
        w.slice(p.id.kp.as_slice());
        w.slice(p.id.kd.as_slice());
        w.slice(p.id.m.as_slice());
        w.f64(p.null_space_damping);
        w.slice(p.elasticity.stiffness.as_slice());
        w.slice(p.elasticity.damping.as_slice());
        w.slice(p.elasticity.motor_inertia.as_slice());
        w.slice(p.q0.as_slice());
        w.slice(p.gravity.as_slice());
        w.f64(p.integration_step);
        w.f64(p.maneuver.start);
        w.f64(p.maneuver.duration);
        w.slice(p.maneuver.displacement.as_slice());
        w.f64(p.maneuver.rotation);
        let i = &self.inputs;
        w.slice(&i.target.position);
        w.slice(&i.target.orientation);
        w.slice(&i.target.velocity);
        w.slice(&i.target.angular_velocity);
        w.slice(&i.target.acceleration);
        w.slice(&i.target.angular_acceleration);
        w.slice(i.tau_command.as_slice());
        w.slice(i.fe.as_slice());
        let s = &self.state;
        w.slice(s.grid.0.as_slice());
        w.u64(s.grid_index);
        w.f64(s.time);
        w.slice(s.held_torque.as_slice());
        let t = TargetInputs::from_sample(&s.held_target);
        w.slice(&t.position);
        w.slice(&t.orientation);
        w.slice(&t.velocity);
        w.slice(&t.angular_velocity);
        w.slice(&t.acceleration);
        w.slice(&t.angular_acceleration);
        w.u64(s.controlled_index);
        w.u64(s.warned_singular as u64);
        w.finish()
    }

    /// Restores a state written by [`Servicer::to_bytes`] (possibly by another process). The
    /// model must be the same (checked by fingerprint). A truncated, corrupted or foreign byte
    /// string is rejected and nothing changes.
    pub fn restore_bytes(&mut self, bytes: &[u8]) -> Result<()> {
        let bad = |reason: String| Error::invalid("serialized FMU state", format!("{} bytes", bytes.len()), reason);
        let mut r = bytes::Reader::new(bytes).map_err(bad)?;
        if r.raw(SNAPSHOT_MAGIC.len()).map_err(bad)? != SNAPSHOT_MAGIC {
            return Err(bad("not a FreeFloatingServicer state (wrong magic)".into()));
        }
        let version = r.u64().map_err(bad)?;
        if version != SNAPSHOT_VERSION {
            return Err(bad(format!("version {version}, this build reads version {SNAPSHOT_VERSION}")));
        }
        if r.u64().map_err(bad)? != model_fingerprint(&self.plant.model) {
            return Err(bad("it was saved with a different robot model (URDF)".into()));
        }
        let mut p = ServicerParameters {
            controller: ControllerKind::from_index(r.u64().map_err(bad)? as i64)?,
            flexible_joints: r.u64().map_err(bad)? != 0,
            trajectory: TrajectoryMode::from_index(r.u64().map_err(bad)? as i64)?,
            control_period: r.f64().map_err(bad)?,
            ..ServicerParameters::default()
        };
        r.fill(p.jt.kp.as_mut_slice()).map_err(bad)?;
        r.fill(p.jt.kd.as_mut_slice()).map_err(bad)?;
        r.fill(p.id.kp.as_mut_slice()).map_err(bad)?;
        r.fill(p.id.kd.as_mut_slice()).map_err(bad)?;
        r.fill(p.id.m.as_mut_slice()).map_err(bad)?;
        p.null_space_damping = r.f64().map_err(bad)?;
        r.fill(p.elasticity.stiffness.as_mut_slice()).map_err(bad)?;
        r.fill(p.elasticity.damping.as_mut_slice()).map_err(bad)?;
        r.fill(p.elasticity.motor_inertia.as_mut_slice()).map_err(bad)?;
        r.fill(p.q0.as_mut_slice()).map_err(bad)?;
        r.fill(p.gravity.as_mut_slice()).map_err(bad)?;
        p.integration_step = r.f64().map_err(bad)?;
        p.maneuver.start = r.f64().map_err(bad)?;
        p.maneuver.duration = r.f64().map_err(bad)?;
        r.fill(p.maneuver.displacement.as_mut_slice()).map_err(bad)?;
        p.maneuver.rotation = r.f64().map_err(bad)?;
        let mut inputs = self.inputs;
        let read_target = |r: &mut bytes::Reader, t: &mut TargetInputs| -> core::result::Result<(), String> {
            r.fill(&mut t.position)?;
            r.fill(&mut t.orientation)?;
            r.fill(&mut t.velocity)?;
            r.fill(&mut t.angular_velocity)?;
            r.fill(&mut t.acceleration)?;
            r.fill(&mut t.angular_acceleration)
        };
        read_target(&mut r, &mut inputs.target).map_err(bad)?;
        r.fill(inputs.tau_command.as_mut_slice()).map_err(bad)?;
        r.fill(inputs.fe.as_mut_slice()).map_err(bad)?;
        let mut grid = PlantState(crate::plant::StateVector::zeros());
        r.fill(grid.0.as_mut_slice()).map_err(bad)?;
        let grid_index = r.u64().map_err(bad)?;
        let time = r.f64().map_err(bad)?;
        let mut held_torque = Vector7::zeros();
        r.fill(held_torque.as_mut_slice()).map_err(bad)?;
        let mut held = TargetInputs::default();
        read_target(&mut r, &mut held).map_err(bad)?;
        let controlled_index = r.u64().map_err(bad)?;
        let warned_singular = r.u64().map_err(bad)? != 0;
        r.end().map_err(bad)?;
        // Rebuild what derives from the parameters; validate everything before committing.
        let mut restored = Servicer::new(self.plant.model.clone(), p)?;
        if !grid.0.iter().all(|v| v.is_finite()) || !time.is_finite() || time < 0.0 {
            return Err(bad("state values are not finite".into()));
        }
        restored.inputs = inputs;
        restored.state = LoopState {
            grid,
            grid_index,
            time,
            held_torque,
            held_target: held.to_sample()?,
            controlled_index,
            warned_singular,
        };
        restored.messages = std::mem::take(&mut self.messages);
        *self = restored;
        Ok(())
    }
}

/// The reduced gravity torque `g* = G_m − H_bmᵀ H_b⁻¹ G_b` with `G = rnea(q, 0, 0; g)`: what the
/// controllers add when gravity is non-zero (paper §5). For a free-floating robot in a uniform
/// field it vanishes (the whole system falls together); it is computed, not assumed.
fn reduced_gravity_torque(
    plant: &mut Plant,
    s: &PlantState,
    h: &crate::multibody::Matrix13,
    g: &Vector3<f64>,
) -> Result<Vector7> {
    plant.update_kinematics(s);
    let gen = rnea(&mut plant.data, &Vector13::zeros(), &Vector13::zeros(), g, &Vector6::zeros());
    let hb = h.fixed_view::<6, 6>(0, 0).into_owned();
    let hbm = h.fixed_view::<6, 7>(0, 6).into_owned();
    let gb: Vector6<f64> = gen.fixed_rows::<6>(0).into_owned();
    let gm: Vector7 = gen.fixed_rows::<7>(6).into_owned();
    let c = hb
        .cholesky()
        .ok_or_else(|| Error::Numerical { context: "gravity".into(), reason: "H_b not positive definite".into() })?;
    Ok(gm - hbm.transpose() * c.solve(&gb))
}

const SNAPSHOT_MAGIC: &[u8] = b"FFSERVICER-STATE";
const SNAPSHOT_VERSION: u64 = 1;

/// FNV-1a over the model's numbers: identifies the robot a snapshot belongs to.
fn model_fingerprint(model: &Model) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |v: f64| {
        for b in v.to_le_bytes() {
            hash ^= b as u64;
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
    };
    let body = |eat: &mut dyn FnMut(f64), b: &crate::multibody::Body| {
        eat(b.mass);
        b.com.iter().for_each(|v| eat(*v));
        b.inertia.iter().for_each(|v| eat(*v));
    };
    body(&mut eat, &model.base);
    for (j, l) in model.joints.iter().zip(&model.links) {
        j.origin_rotation.iter().chain(j.origin_translation.iter()).chain(j.axis.iter()).for_each(|v| eat(*v));
        body(&mut eat, l);
    }
    model.flange_rotation.iter().chain(model.flange_translation.iter()).for_each(|v| eat(*v));
    hash
}

/// Little-endian byte writer/reader with a trailing length and FNV-1a checksum.
mod bytes {
    pub struct Writer(Vec<u8>);

    impl Writer {
        pub fn new() -> Self {
            Writer(Vec::with_capacity(1024))
        }
        pub fn raw(&mut self, b: &[u8]) {
            self.0.extend_from_slice(b);
        }
        pub fn u64(&mut self, v: u64) {
            self.0.extend_from_slice(&v.to_le_bytes());
        }
        pub fn f64(&mut self, v: f64) {
            self.0.extend_from_slice(&v.to_le_bytes());
        }
        pub fn slice(&mut self, v: &[f64]) {
            v.iter().for_each(|x| self.f64(*x));
        }
        /// Appends the payload length and checksum.
        pub fn finish(mut self) -> Vec<u8> {
            let len = self.0.len() as u64;
            let sum = checksum(&self.0);
            self.u64(len);
            self.u64(sum);
            self.0
        }
    }

    pub fn checksum(b: &[u8]) -> u64 {
        b.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, x| (h ^ *x as u64).wrapping_mul(0x0100_0000_01b3))
    }

    pub struct Reader<'a> {
        data: &'a [u8],
        pos: usize,
    }

    impl<'a> Reader<'a> {
        /// Checks the trailer (length and checksum) and reads the payload.
        pub fn new(bytes: &'a [u8]) -> Result<Self, String> {
            if bytes.len() < 16 {
                return Err(format!("too short ({} bytes) to hold a state", bytes.len()));
            }
            let (payload, trailer) = bytes.split_at(bytes.len() - 16);
            let len = u64::from_le_bytes(trailer[..8].try_into().unwrap_or([0; 8]));
            let sum = u64::from_le_bytes(trailer[8..].try_into().unwrap_or([0; 8]));
            if len != payload.len() as u64 {
                return Err(format!("truncated or padded: payload of {} bytes, header says {len}", payload.len()));
            }
            if sum != checksum(payload) {
                return Err("checksum mismatch: the bytes were corrupted".into());
            }
            Ok(Reader { data: payload, pos: 0 })
        }
        pub fn raw(&mut self, n: usize) -> Result<&'a [u8], String> {
            let end =
                self.pos.checked_add(n).filter(|e| *e <= self.data.len()).ok_or_else(|| "ends early".to_string())?;
            let out = &self.data[self.pos..end];
            self.pos = end;
            Ok(out)
        }
        pub fn u64(&mut self) -> Result<u64, String> {
            let b = self.raw(8)?;
            Ok(u64::from_le_bytes(b.try_into().map_err(|_| "ends early".to_string())?))
        }
        pub fn f64(&mut self) -> Result<f64, String> {
            Ok(f64::from_bits(self.u64()?))
        }
        pub fn fill(&mut self, out: &mut [f64]) -> Result<(), String> {
            out.iter_mut().try_for_each(|v| {
                *v = self.f64()?;
                Ok(())
            })
        }
        pub fn end(&self) -> Result<(), String> {
            if self.pos == self.data.len() {
                Ok(())
            } else {
                Err(format!("{} unexpected trailing bytes", self.data.len() - self.pos))
            }
        }
    }
}
