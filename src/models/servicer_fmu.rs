//! `FreeFloatingServicer` as an FMU: the one variable table of DESIGN §5 and the `FmuModel`
//! glue around [`crate::servicer::Servicer`]. Names, causalities and defaults are the contract.

use std::path::PathBuf;

use nalgebra::UnitQuaternion;

use crate::fmu::{
    DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, ModelLog, StateReader, StateWriter, Var,
    VariableTable,
};
use crate::multibody::Model;
use crate::servicer::{
    initial_flange_pose, ControllerKind, Outputs, Servicer, ServicerInputs, ServicerParameters, TrajectoryMode,
};
use crate::trajectory::{TargetInputs, TargetSample};

/// The default URDF's file name in `resources/`.
pub const DEFAULT_URDF: &str = "servicer.urdf";

/// The FMU model: parameters and inputs as the importer set them, and the closed loop.
pub struct ServicerFmu {
    params: ServicerParameters,
    /// `controller` and `trajectory` as set (checked when the loop is built).
    controller: i32,
    trajectory: i32,
    urdf: String,
    resource_dir: Option<PathBuf>,
    inputs: ServicerInputs,
    servicer: Option<Servicer>,
    out: Outputs,
    /// A parameter changed since the loop was built.
    dirty: bool,
    initialized: bool,
    /// The last model loaded, by file, so that a rebuild does not re-read it.
    loaded: Option<(String, Model)>,
}

fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::error(e.to_string())
}

fn wxyz(q: &UnitQuaternion<f64>, i: usize) -> f64 {
    [q.w, q.i, q.j, q.k][i]
}

/// Every parameter, for the dependencies of the initial outputs.
const PARAMETERS: &[&str] = &[
    "controller",
    "flexibleJoints",
    "trajectory",
    "controlPeriod",
    "jt.Kp",
    "jt.Kd",
    "id.Kp",
    "id.Kd",
    "id.M",
    "nullSpaceDamping",
    "joint.stiffness",
    "joint.damping",
    "motor.inertia",
    "q0",
    "gravity",
    "integrationStep",
    "maneuver.start",
    "maneuver.duration",
    "maneuver.displacement",
    "maneuver.rotation",
    "urdf",
];

fn table() -> VariableTable<ServicerFmu> {
    type M = ServicerFmu;
    let d = ServicerParameters::default();
    // Input start values: the initial flange pose of the default model, computed here.
    let (p0, r0) = initial_flange_pose(&Model::servicer(), &d.q0);
    let t0 = TargetInputs::from_sample(&TargetSample::at_rest(p0, r0));
    let out = |v: Var<M>| v.output().depends_on(PARAMETERS);
    let vars = vec![
        // Parameters.
        Var::integer("controller", |m: &M, _| m.controller).set_integer(|m, _, v| { m.controller = v; m.dirty = true; }).fixed().start(1)
            .describe("0: external torques tauCommand; 1: generalized Jacobian transpose (eq. 8-11); 2: inverse-dynamics linearization (eq. 12-16)"),
        Var::boolean("flexibleJoints", |m: &M, _| m.params.flexible_joints).set_boolean(|m, _, v| { m.params.flexible_joints = v; m.dirty = true; }).fixed().start(true)
            .describe("Flexible joints (motor inertia, joint stiffness and damping) or rigid joints"),
        Var::integer("trajectory", |m: &M, _| m.trajectory).set_integer(|m, _, v| { m.trajectory = v; m.dirty = true; }).fixed().start(1)
            .describe("0: the target comes from the target.* inputs; 1: built-in quintic manoeuvre from the initial flange pose"),
        Var::real("controlPeriod", |m: &M, _| m.params.control_period).set_real(|m, _, v| { m.params.control_period = v; m.dirty = true; }).fixed().start(d.control_period).unit("s")
            .describe("Sampling period of the controller (zero-order hold between samples)"),
        Var::real("jt.Kp", |m: &M, i| m.params.jt.kp[i]).set_real(|m, i, v| { m.params.jt.kp[i] = v; m.dirty = true; }).tunable().array(6).starts(d.jt.kp.as_slice())
            .describe("Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)"),
        Var::real("jt.Kd", |m: &M, i| m.params.jt.kd[i]).set_real(|m, i, v| { m.params.jt.kd[i] = v; m.dirty = true; }).tunable().array(6).starts(d.jt.kd.as_slice())
            .describe("Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)"),
        Var::real("id.Kp", |m: &M, i| m.params.id.kp[i]).set_real(|m, i, v| { m.params.id.kp[i] = v; m.dirty = true; }).tunable().array(6).starts(d.id.kp.as_slice())
            .describe("Inverse-dynamics stiffness per unit mass [1/s2] (eq. 15)"),
        Var::real("id.Kd", |m: &M, i| m.params.id.kd[i]).set_real(|m, i, v| { m.params.id.kd[i] = v; m.dirty = true; }).tunable().array(6).starts(d.id.kd.as_slice())
            .describe("Inverse-dynamics damping per unit mass [1/s] (eq. 15)"),
        Var::real("id.M", |m: &M, i| m.params.id.m[i]).set_real(|m, i, v| { m.params.id.m[i] = v; m.dirty = true; }).tunable().array(6).starts(d.id.m.as_slice())
            .describe("Inverse-dynamics target-acceleration weight M (eq. 15)"),
        Var::real("nullSpaceDamping", |m: &M, _| m.params.null_space_damping).set_real(|m, _, v| { m.params.null_space_damping = v; m.dirty = true; }).tunable().start(d.null_space_damping).unit("N.m.s/rad")
            .describe("D_n of the null-space damping torque Gamma = -D_n qd (eq. 8)"),
        Var::real("joint.stiffness", |m: &M, i| m.params.elasticity.stiffness[i]).set_real(|m, i, v| { m.params.elasticity.stiffness[i] = v; m.dirty = true; }).fixed().array(7).starts(d.elasticity.stiffness.as_slice()).unit("N.m/rad")
            .describe("Joint stiffness K of the flexible joints"),
        Var::real("joint.damping", |m: &M, i| m.params.elasticity.damping[i]).set_real(|m, i, v| { m.params.elasticity.damping[i] = v; m.dirty = true; }).fixed().array(7).starts(d.elasticity.damping.as_slice()).unit("N.m.s/rad")
            .describe("Joint damping D of the flexible joints"),
        Var::real("motor.inertia", |m: &M, i| m.params.elasticity.motor_inertia[i]).set_real(|m, i, v| { m.params.elasticity.motor_inertia[i] = v; m.dirty = true; }).fixed().array(7).starts(d.elasticity.motor_inertia.as_slice()).unit("kg.m2")
            .describe("Motor inertia B of the flexible joints"),
        Var::real("q0", |m: &M, i| m.params.q0[i]).set_real(|m, i, v| { m.params.q0[i] = v; m.dirty = true; }).fixed().array(7).starts(d.q0.as_slice()).unit("rad")
            .describe("Initial joint angles (motors start at the same angles, everything at rest)"),
        Var::real("gravity", |m: &M, i| m.params.gravity[i]).set_real(|m, i, v| { m.params.gravity[i] = v; m.dirty = true; }).fixed().array(3).starts(d.gravity.as_slice()).unit("m/s2")
            .describe("Uniform gravity in the inertial frame (0 in orbit)"),
        Var::real("integrationStep", |m: &M, _| m.params.integration_step).set_real(|m, _, v| { m.params.integration_step = v; m.dirty = true; }).fixed().start(d.integration_step).unit("s")
            .describe("RK4 step, a divisor of controlPeriod; 0 = automatic (1 ms rigid, 0.5 ms flexible)"),
        Var::real("maneuver.start", |m: &M, _| m.params.maneuver.start).set_real(|m, _, v| { m.params.maneuver.start = v; m.dirty = true; }).fixed().start(d.maneuver.start).unit("s")
            .describe("Start time of the built-in manoeuvre"),
        Var::real("maneuver.duration", |m: &M, _| m.params.maneuver.duration).set_real(|m, _, v| { m.params.maneuver.duration = v; m.dirty = true; }).fixed().start(d.maneuver.duration).unit("s")
            .describe("Duration of the built-in rest-to-rest quintic manoeuvre"),
        Var::real("maneuver.displacement", |m: &M, i| m.params.maneuver.displacement[i]).set_real(|m, i, v| { m.params.maneuver.displacement[i] = v; m.dirty = true; }).fixed().array(3).starts(d.maneuver.displacement.as_slice()).unit("m")
            .describe("Flange displacement of the built-in manoeuvre, inertial frame"),
        Var::real("maneuver.rotation", |m: &M, _| m.params.maneuver.rotation).set_real(|m, _, v| { m.params.maneuver.rotation = v; m.dirty = true; }).fixed().start(d.maneuver.rotation).unit("rad")
            .describe("Flange rotation of the built-in manoeuvre about the inertial y axis"),
        Var::string("urdf", |m: &M, _| m.urdf.clone()).set_string(|m, _, v| { m.urdf = v.to_string(); m.dirty = true; }).fixed().start(DEFAULT_URDF.to_string())
            .describe("Robot description, relative to the FMU's resources/ folder"),
        // Inputs.
        Var::real("target.position", |m: &M, i| m.inputs.target.position[i]).set_real(|m, i, v| m.inputs.target.position[i] = v).input().array(3).starts(&t0.position).unit("m")
            .describe("Target flange position, inertial frame (trajectory = 0)"),
        Var::real("target.orientation", |m: &M, i| m.inputs.target.orientation[i]).set_real(|m, i, v| m.inputs.target.orientation[i] = v).input().array(4).starts(&t0.orientation)
            .describe("Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)"),
        Var::real("target.velocity", |m: &M, i| m.inputs.target.velocity[i]).set_real(|m, i, v| m.inputs.target.velocity[i] = v).input().array(3).starts(&t0.velocity).unit("m/s")
            .describe("Target flange linear velocity, inertial frame (trajectory = 0)"),
        Var::real("target.angularVelocity", |m: &M, i| m.inputs.target.angular_velocity[i]).set_real(|m, i, v| m.inputs.target.angular_velocity[i] = v).input().array(3).starts(&t0.angular_velocity).unit("rad/s")
            .describe("Target flange angular velocity, inertial frame (trajectory = 0)"),
        Var::real("target.acceleration", |m: &M, i| m.inputs.target.acceleration[i]).set_real(|m, i, v| m.inputs.target.acceleration[i] = v).input().array(3).starts(&t0.acceleration).unit("m/s2")
            .describe("Target flange linear acceleration, inertial frame (trajectory = 0; used by controller 2)"),
        Var::real("target.angularAcceleration", |m: &M, i| m.inputs.target.angular_acceleration[i]).set_real(|m, i, v| m.inputs.target.angular_acceleration[i] = v).input().array(3).starts(&t0.angular_acceleration).unit("rad/s2")
            .describe("Target flange angular acceleration, inertial frame (trajectory = 0; used by controller 2)"),
        Var::real("tauCommand", |m: &M, i| m.inputs.tau_command[i]).set_real(|m, i, v| m.inputs.tau_command[i] = v).input().array(7).starts(&[0.0; 7]).unit("N.m")
            .describe("Motor torque command (controller = 0), sampled every controlPeriod"),
        Var::real("Fe", |m: &M, i| m.inputs.fe[i]).set_real(|m, i, v| m.inputs.fe[i] = v).input().array(6).starts(&[0.0; 6])
            .describe("External flange wrench [N x3; N.m x3 about the flange origin], inertial frame"),
        // Outputs.
        out(Var::real("tau", |m: &M, i| m.out.tau[i]).array(7).unit("N.m").describe("Commanded motor torque tau_m (held between control samples)")),
        out(Var::real("tauJoint", |m: &M, i| m.out.tau_joint[i]).array(7).unit("N.m").describe("Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints")),
        out(Var::real("q", |m: &M, i| m.out.q[i]).array(7).unit("rad").describe("Joint angles (link side)")),
        out(Var::real("qd", |m: &M, i| m.out.qd[i]).array(7).unit("rad/s").describe("Joint rates (link side)")),
        out(Var::real("base.position", |m: &M, i| m.out.base_position[i]).array(3).unit("m").describe("Base centre of mass, inertial frame")),
        out(Var::real("base.orientation", |m: &M, i| wxyz(&m.out.base_orientation, i)).array(4).describe("Base attitude, quaternion (w, x, y, z), base to inertial")),
        out(Var::real("base.velocity", |m: &M, i| m.out.base_velocity[i]).array(3).unit("m/s").describe("Base centre-of-mass velocity, inertial frame")),
        out(Var::real("base.angularVelocity", |m: &M, i| m.out.base_angular_velocity[i]).array(3).unit("rad/s").describe("Base angular velocity, inertial frame")),
        out(Var::real("ee.position", |m: &M, i| m.out.ee_position[i]).array(3).unit("m").describe("Flange position, inertial frame")),
        out(Var::real("ee.orientation", |m: &M, i| wxyz(&m.out.ee_orientation, i)).array(4).describe("Flange orientation, quaternion (w, x, y, z)")),
        out(Var::real("error.position", |m: &M, i| m.out.error_position[i]).array(3).unit("m").describe("Position error p_c - p_t (eq. 6)")),
        out(Var::real("error.orientation", |m: &M, i| m.out.error_orientation[i]).array(3).unit("rad").describe("Orientation error -2 eta e of R_t R_c^T (eq. 5, restoring sign)")),
        out(Var::real("momentum.linear", |m: &M, i| m.out.momentum_linear[i]).array(3).unit("kg.m/s").describe("Total linear momentum")),
        out(Var::real("momentum.angular", |m: &M, i| m.out.momentum_angular[i]).array(3).unit("kg.m2/s").describe("Total angular momentum about the inertial origin")),
        out(Var::real("reference.position", |m: &M, i| m.out.reference_position[i]).array(3).unit("m").describe("Target position actually tracked")),
        out(Var::real("reference.orientation", |m: &M, i| wxyz(&m.out.reference_orientation, i)).array(4).describe("Target orientation actually tracked, quaternion (w, x, y, z)")),
        out(Var::real("singularity.sigmaMin", |m: &M, _| m.out.sigma_min).describe("Smallest singular value of the generalized Jacobian J*: distance to a dynamic singularity")),
    ];
    let info = ModelInfo {
        name: "FreeFloatingServicer",
        description: "Free-floating servicer satellite with a 7-dof torque-controlled arm (flexible joints) and a Cartesian impedance controller, after De Stefano et al. (DLR)",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 12.0, step_size: 1e-3 },
    };
    VariableTable::new(info, vars).expect("the FreeFloatingServicer table is valid (tested)")
}

impl ServicerFmu {
    /// The parameters as set, with the Integer choices checked.
    fn checked_parameters(&self) -> Result<ServicerParameters, ModelError> {
        let mut p = self.params;
        p.controller = ControllerKind::from_index(self.controller.into()).map_err(err)?;
        p.trajectory = TrajectoryMode::from_index(self.trajectory.into()).map_err(err)?;
        Ok(p)
    }

    /// The robot model named by `urdf` in the resources folder (cached by path).
    fn model(&mut self, log: &dyn ModelLog) -> Result<Model, ModelError> {
        let path = match &self.resource_dir {
            None if self.urdf == DEFAULT_URDF => {
                log.event("no fmuResourceLocation given: using the built-in copy of servicer.urdf");
                return Ok(Model::servicer());
            }
            // Which names may be opened: the one rule of crate::multibody::urdf (README "URDF files").
            dir => crate::multibody::urdf::resolve_urdf_path(dir.as_deref(), &self.urdf).map_err(err)?,
        };
        let key = path.display().to_string();
        if let Some((k, m)) = &self.loaded {
            if *k == key {
                return Ok(m.clone());
            }
        }
        let model = Model::from_urdf_file(&path).map_err(err)?;
        for w in &model.warnings {
            log.warning(w);
        }
        self.loaded = Some((key, model.clone()));
        Ok(model)
    }

    /// Builds the loop from the current parameters (at t = 0).
    fn rebuild(&mut self, log: &dyn ModelLog) -> Result<(), ModelError> {
        let p = self.checked_parameters()?;
        let model = self.model(log)?;
        let mut s = Servicer::new(model, p).map_err(err)?;
        s.set_inputs(self.inputs);
        self.servicer = Some(s);
        self.dirty = false;
        Ok(())
    }

    fn refresh_outputs(&mut self, log: &dyn ModelLog) -> Result<(), ModelError> {
        let s = self.servicer.as_mut().ok_or_else(|| err("internal: the loop is not built"))?;
        s.set_inputs(self.inputs);
        self.out = s.outputs().map_err(err)?;
        for m in s.take_messages() {
            log.warning(&m);
        }
        Ok(())
    }
}

impl FmuModel for ServicerFmu {
    fn variables() -> VariableTable<Self> {
        table()
    }

    fn instantiate(ctx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        let model = Model::servicer();
        let params = ServicerParameters::default();
        let mut servicer = Servicer::new(model, params).map_err(err)?;
        let inputs = *servicer.inputs();
        let out = servicer.outputs().map_err(err)?;
        let mut s = ServicerFmu {
            params,
            controller: 1,
            trajectory: 1,
            urdf: DEFAULT_URDF.to_string(),
            resource_dir: ctx.resource_dir.map(PathBuf::from),
            inputs,
            servicer: None,
            out,
            dirty: true,
            initialized: false,
            loaded: None,
        };
        s.servicer = Some(servicer);
        Ok(s)
    }

    fn exit_initialization(&mut self, _time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.rebuild(log)?;
        self.initialized = true;
        self.refresh_outputs(log)
    }

    fn update_outputs(&mut self, _time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        if !self.initialized && self.dirty {
            self.rebuild(log)?;
        }
        if self.initialized && self.dirty {
            let s = self.servicer.as_mut().ok_or_else(|| err("internal: the loop is not built"))?;
            s.set_gains(self.params.jt, self.params.id, self.params.null_space_damping).map_err(err)?;
            self.dirty = false;
        }
        self.refresh_outputs(log)
    }

    fn do_step(&mut self, _time: f64, step: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        let s = self.servicer.as_mut().ok_or_else(|| err("internal: the loop is not built"))?;
        if self.dirty {
            s.set_gains(self.params.jt, self.params.id, self.params.null_space_damping).map_err(err)?;
            self.dirty = false;
        }
        s.set_inputs(self.inputs);
        s.advance(step).map_err(err)?;
        self.refresh_outputs(log)
    }

    fn save_state(&self, out: &mut StateWriter) {
        out.str(&self.urdf);
        out.i32(self.controller);
        out.i32(self.trajectory);
        out.bool(self.initialized);
        match &self.servicer {
            Some(s) => out.bytes(&s.to_bytes()),
            None => out.bytes(&[]),
        }
    }

    fn load_state(&mut self, input: &mut StateReader<'_>) -> Result<(), ModelError> {
        let e = ModelError::Error;
        let urdf = input.string().map_err(e)?;
        let controller = input.i32().map_err(e)?;
        let trajectory = input.i32().map_err(e)?;
        let initialized = input.bool().map_err(e)?;
        let bytes = input.bytes().map_err(e)?;
        // Load into a copy so that a failure changes nothing.
        let old_urdf = std::mem::replace(&mut self.urdf, urdf);
        let log = crate::fmu::NullLog;
        let model = match self.model(&log) {
            Ok(m) => m,
            Err(x) => {
                self.urdf = old_urdf;
                return Err(x);
            }
        };
        let mut s = match Servicer::new(model, ServicerParameters::default()) {
            Ok(s) => s,
            Err(x) => {
                self.urdf = old_urdf;
                return Err(err(x));
            }
        };
        if let Err(x) = s.restore_bytes(bytes) {
            self.urdf = old_urdf;
            return Err(err(x));
        }
        self.params = *s.parameters();
        self.controller = controller;
        self.trajectory = trajectory;
        self.inputs = *s.inputs();
        self.initialized = initialized;
        self.out = s.outputs().map_err(err)?;
        self.servicer = Some(s);
        self.dirty = false;
        Ok(())
    }
}
