//! `FreeFloatingServicer` as an FMU: its variable table and the `FmuModel` glue around
//! [`crate::servicer::Servicer`]. Names, causalities and start values are the contract of
//! `docs/model.md` §5.
//!
//! The table is the parameter and input rows ([`parameter_table`], [`input_table`]) lifted
//! into this model, the `urdf` parameter, and the outputs.
//! One copy of every value: parameters live in [`ServicerFmu::params`] (as set, checked at
//! initialization), inputs in the loop itself.

use std::path::PathBuf;

use super::joint_units;
use super::names::Names;
use super::outputs::{output_names, output_variables, OutputRow};
use crate::fmu::{
    DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, ModelLog, RestoreContext, StateReader,
    StateWriter, Var, VariableTable,
};
use crate::robot::arm::ARM;
use crate::robot::{JointKind, Model};
use crate::servicer::{Output, Outputs, Servicer, ServicerInputs, ServicerParameters};

mod inputs;
mod parameters;

use crate::Error;
pub use inputs::{capture_input_table, input_table};
use inputs::{CAPTURE_INPUTS, INPUTS};
use parameters::PARAMETER_NAMES;
pub use parameters::{capture_parameter_table, parameter_table};

/// The default URDF's file name in `resources/`: the arm this build is for.
pub const DEFAULT_URDF: &str = ARM.urdf_file;

/// The FMU model: parameters as the importer set them, and the closed loop (with its inputs).
pub struct ServicerFmu {
    params: ServicerParameters,
    /// A parameter was set since the loop last took them.
    params_changed: bool,
    urdf: String,
    resource_dir: Option<PathBuf>,
    servicer: Servicer,
    out: Outputs,
    initialized: bool,
    /// The built-in copy of the shipped URDF, parsed once per instance (used without a resources
    /// folder, and to recognize the shipped file), and the last model loaded, by file, so that a
    /// rebuild or a state restore does not parse it again.
    builtin: Model,
    loaded: Option<(PathBuf, Model)>,
}

/// Every input: the direct dependencies of the outputs that the control sample feeds (the
/// union over the modes: `tau` reads the targets with controllers 1 and 2, `tauCommand` with
/// controller 0, `Fe` with controller 2, the base motion with a prescribed base; `tauJoint` is
/// `tau` with rigid joints; `baseWrench` also depends on the held torque and base acceleration;
/// `grasp`: a pending grasp's sample is taken after it, docs/model.md §11). Not `actuation.*`: it
/// acts through the integration only.
const ALL_INPUTS: &[&str] = &{
    let mut names = [""; INPUTS.len() + 1];
    let mut i = 0;
    while i < INPUTS.len() {
        names[i] = INPUTS[i].1;
        i += 1;
    }
    names[i] = GRASP;
    names
};

/// The `grasp` input's variable.
const GRASP: &str = CAPTURE_INPUTS[2].1;

/// Every output, in value-reference order: the one declaration of each output's variable.
const OUTPUTS: &[OutputRow<Output>] = &[
    OutputRow {
        output: Output::MotorTorque,
        name: "tau",
        unit: &joint_units::TORQUE,
        description: "Commanded motor torque tau_m (held between control samples)",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::JointTorque,
        name: "tauJoint",
        unit: &joint_units::TORQUE,
        description: "Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::JointAngles,
        name: "q",
        unit: &joint_units::POSITION,
        description: "Joint angles (link side)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::JointRates,
        name: "qd",
        unit: &joint_units::RATE,
        description: "Joint rates (link side)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BasePosition,
        name: "base.position",
        unit: &["m"],
        description: "Base centre of mass, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BaseOrientation,
        name: "base.orientation",
        unit: &[],
        description: "Base attitude, quaternion (w, x, y, z), base to inertial",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BaseVelocity,
        name: "base.velocity",
        unit: &["m/s"],
        description: "Base centre-of-mass velocity, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BaseAngularVelocity,
        name: "base.angularVelocity",
        unit: &["rad/s"],
        description: "Base angular velocity, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::FlangePosition,
        name: "ee.position",
        unit: &["m"],
        description: "Flange position, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::FlangeOrientation,
        name: "ee.orientation",
        unit: &[],
        description: "Flange orientation, quaternion (w, x, y, z)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::PositionError,
        name: "error.position",
        unit: &["m"],
        description: "Position error p_c - p_t (eq. 6)",
        depends_on: &["target.position", GRASP],
    },
    OutputRow {
        output: Output::OrientationError,
        name: "error.orientation",
        unit: &["rad"],
        description: "Orientation error -2 eta e of R_t R_c^T (eq. 5, restoring sign)",
        depends_on: &["target.orientation", GRASP],
    },
    OutputRow {
        output: Output::LinearMomentum,
        name: "momentum.linear",
        unit: &["kg.m/s"],
        description: "Total linear momentum (with a prescribed base: of the arm and a base of the URDF's mass moving as prescribed; zero for a faithful emulation)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::AngularMomentum,
        name: "momentum.angular",
        unit: &["kg.m2/s"],
        description: "Total angular momentum about the inertial origin",
        depends_on: &[],
    },
    OutputRow {
        output: Output::ReferencePosition,
        name: "reference.position",
        unit: &["m"],
        description: "Target position actually tracked",
        depends_on: &["target.position", GRASP],
    },
    OutputRow {
        output: Output::ReferenceOrientation,
        name: "reference.orientation",
        unit: &[],
        description: "Target orientation actually tracked, quaternion (w, x, y, z)",
        depends_on: &["target.orientation", GRASP],
    },
    OutputRow {
        output: Output::SigmaMin,
        name: "singularity.sigmaMin",
        unit: &[],
        description: "Smallest singular value of the generalized Jacobian J*: distance to a dynamic singularity",
        depends_on: &[],
    },
    OutputRow {
        output: Output::MountForce,
        name: "baseWrench.force",
        unit: &["N"],
        description: "Force the arm exerts on its base at the arm mount, arm-mount frame (a force-torque sensor at the mount; docs/model.md section 8)",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::MountTorque,
        name: "baseWrench.torque",
        unit: &["N.m"],
        description: "Torque the arm exerts on its base about the arm-mount origin, arm-mount frame",
        depends_on: ALL_INPUTS,
    },
];

/// The capture's outputs (`docs/model.md` §11), declared after its parameters and inputs, which
/// follow the outputs above: the value references before them stay what they were.
const CAPTURE_OUTPUTS: &[OutputRow<Output>] = &[
    OutputRow {
        output: Output::AppliedTorque,
        name: "tauApplied",
        unit: &joint_units::TORQUE,
        description: "Motor torque applied: tau clipped to the URDF's effort limits with torqueSaturation, else tau",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::GraspForce,
        name: "graspWrench.force",
        unit: &["N"],
        description: "Force the flange exerts on the grasped target, flange frame (a wrist force-torque sensor; zero before the grasp)",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::GraspTorque,
        name: "graspWrench.torque",
        unit: &["N.m"],
        description: "Torque the flange exerts on the grasped target about the flange origin, flange frame",
        depends_on: ALL_INPUTS,
    },
    OutputRow {
        output: Output::CombinedLinearMomentum,
        name: "combinedMomentum.linear",
        unit: &["kg.m/s"],
        description: "Linear momentum of servicer and target: before the grasp the target's from target.* and payload.* (trajectory = 0; none with the built-in manoeuvre)",
        depends_on: &["target.position", "target.orientation", "target.velocity", "target.angularVelocity"],
    },
    OutputRow {
        output: Output::CombinedAngularMomentum,
        name: "combinedMomentum.angular",
        unit: &["kg.m2/s"],
        description: "Angular momentum of servicer and target about the inertial origin",
        depends_on: &["target.position", "target.orientation", "target.velocity", "target.angularVelocity"],
    },
    OutputRow {
        output: Output::ImpulseLinear,
        name: "impact.linear",
        unit: &["kg.m/s"],
        description: "Impulse the flange gave the target at the grasp, inertial frame: non-zero after the step that took the grasp only",
        depends_on: &[],
    },
    OutputRow {
        output: Output::ImpulseAngular,
        name: "impact.angular",
        unit: &["kg.m2/s"],
        description: "Angular impulse the flange gave the target at the grasp, about the flange origin, inertial frame",
        depends_on: &[],
    },
];

/// The loop's quantities by their variables: the parameters and inputs as the physics names
/// them, and the outputs.
fn names() -> Names {
    let inputs = INPUTS.iter().chain(&CAPTURE_INPUTS).map(|&(input, name)| (input.label(), name));
    Names::new(
        PARAMETER_NAMES.into_iter().chain(inputs).chain(output_names(OUTPUTS)).chain(output_names(CAPTURE_OUTPUTS)),
    )
}

fn table() -> VariableTable<ServicerFmu> {
    type M = ServicerFmu;
    let mut vars: Vec<Var<M>> = parameter_table()
        .into_iter()
        .map(|v| {
            v.lift(
                |m: &M| &m.params,
                |m: &mut M| {
                    m.params_changed = true;
                    &mut m.params
                },
            )
        })
        .collect();
    vars.push(
        Var::string("urdf", |m: &M, _| m.urdf.clone())
            .set_string(|m, _, v| {
                m.urdf = v.to_string();
                m.params_changed = true;
            })
            .fixed()
            .start(DEFAULT_URDF.to_string())
            .describe(
                "Robot description, relative to the FMU's resources/ folder. The shipped servicer.urdf keeps the \
                 paper's link-4 inertia, which violates the triangle inequality (positive definite, not physically \
                 realizable): accepted as documented, a user URDF doing the same gets a warning",
            ),
    );
    vars.extend(
        input_table().into_iter().map(|v| v.lift(|m: &M| m.servicer.inputs(), |m: &mut M| m.servicer.inputs_mut())),
    );
    vars.extend(output_variables(OUTPUTS, |m: &M, output, i| m.out.get(output, i)));
    let lift_parameter = |v: Var<ServicerParameters>| {
        v.lift(
            |m: &M| &m.params,
            |m: &mut M| {
                m.params_changed = true;
                &mut m.params
            },
        )
    };
    vars.extend(capture_parameter_table().into_iter().map(lift_parameter));
    vars.extend(
        capture_input_table()
            .into_iter()
            .map(|v| v.lift(|m: &M| m.servicer.inputs(), |m: &mut M| m.servicer.inputs_mut())),
    );
    vars.extend(output_variables(CAPTURE_OUTPUTS, |m: &M, output, i| m.out.get(output, i)));
    vars.push(
        Var::boolean("grasped", |m: &M, _| m.out.grasped)
            .output()
            .depends_on(&[])
            .describe("The target is fixed to the flange (after the step that took the grasp)"),
    );
    let info = ModelInfo {
        name: ARM.model_name,
        description: ARM.description,
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 12.0, step_size: 1e-3 },
        embedded: ARM.urdf,
    };
    VariableTable::new(info, vars).expect("the FreeFloatingServicer table is valid (tested)")
}

/// A failure of the loop at the boundary, naming the variables: a step that could not be
/// completed although its arguments were valid is a Discard (the loop is rolled back), anything
/// else an Error.
fn boundary_error(e: Error) -> ModelError {
    match e {
        Error::NonFiniteOutput { output, time } => ModelError::Discard(format!(
            "outputs: {} is not finite at t = {time} s: the state has diverged (the closed loop is unstable for \
                 these gains and torques, or integrationStep is too coarse for the joints)",
            names().variable(output).unwrap_or("an output")
        )),
        // A divergence's remedy names the integration step; its other words stay words.
        Error::Numerical { .. } => {
            ModelError::Discard(Names::new([("integration step", "integrationStep")]).rename(&e.to_string()))
        }
        Error::TooMuchWork(_) => ModelError::Discard(e.to_string()),
        _ => ModelError::Error(names().message(&e)),
    }
}

/// An error of the loop's construction or of a parameter change, naming the variables.
fn fail(e: Error) -> ModelError {
    ModelError::error(names().message(&e))
}

pub(crate) fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::error(e.to_string())
}

/// The robot model named by `urdf` in the resources folder `resource_dir`, cached by path in
/// `cache` (shared by the models that read the servicer's URDF). The shipped default's known
/// finding (link 4) is an event; a user URDF's findings are warnings.
pub(crate) fn load_robot(
    resource_dir: Option<&std::path::Path>,
    urdf: &str,
    builtin: &Model,
    cache: &mut Option<(PathBuf, Model)>,
    log: &dyn ModelLog,
) -> Result<Model, ModelError> {
    let path = match resource_dir {
        None if urdf == DEFAULT_URDF => {
            log.event(&format!("no fmuResourceLocation given: using the built-in copy of {DEFAULT_URDF}"));
            return Ok(builtin.clone());
        }
        // Which names may be opened: the one rule of crate::robot::urdf (README "URDF files").
        dir => crate::robot::urdf::resolve_urdf_path(dir, urdf).map_err(err)?,
    };
    if let Some((p, m)) = cache {
        if *p == path {
            return Ok(m.clone());
        }
    }
    let model = Model::from_arm_urdf_file(&path).map_err(err)?;
    let label = crate::robot::urdf::shown_path(&path.to_string_lossy());
    // The variable table declares each joint's units (rad and N·m, or m and N) for its kind.
    for (i, j) in model.joints.iter().enumerate() {
        let prismatic = j.kind == JointKind::Prismatic;
        if prismatic != ARM.prismatic[i] {
            let (is, built) = if prismatic { ("prismatic", "revolute") } else { ("revolute", "prismatic") };
            return Err(err(Error::urdf(
                &label,
                format!("joint '{}'", crate::robot::urdf::shown(&j.name)),
                format!(
                    "is {is}: this FMU is built for an arm whose joint {} is {built} (its variables carry that \
                     joint's units); an arm with other joint kinds needs an FMU built for it (fmu-build --urdf)",
                    i + 1
                ),
            )));
        }
    }
    let is_shipped = model.joints == builtin.joints
        && model.links == builtin.links
        && model.base == builtin.base
        && model.flange_translation == builtin.flange_translation;
    for w in &model.warnings {
        if is_shipped {
            log.event(&format!("{w} (the shipped paper data, accepted as documented)"));
        } else {
            log.warning(w);
        }
    }
    *cache = Some((path, model.clone()));
    Ok(model)
}

/// A model around a loop that it builds from its parameters (the servicer's closed loop, the
/// base emulator). The FMI layer saves and restores the parameters and inputs; the loop saves
/// what they do not determine, and [`restore_loop`] restores it.
pub(crate) trait LoopModel {
    /// Whose clock a mismatch names, e.g. "the loop's".
    const CLOCK: &'static str;
    /// Builds the loop from the parameters as set (at t = 0), keeping the inputs.
    fn rebuild(&mut self, log: &dyn ModelLog) -> Result<(), ModelError>;
    /// The loop runs from now on (initialization ended, or an initialized state is restored).
    fn set_initialized(&mut self);
    /// Reads what the loop saved; returns its clock: the time since the start and the grid step.
    fn read_loop(&mut self, input: &mut StateReader<'_>) -> crate::Result<(f64, f64)>;
}

/// The `FmuModel::load_state` of a [`LoopModel`]: nothing before initialization; after,
/// the loop rebuilt, its saved state read and its clock checked against the FMI state's.
/// Returns whether the loop was restored.
pub(crate) fn restore_loop<M: LoopModel>(
    m: &mut M,
    input: &mut StateReader<'_>,
    ctx: &RestoreContext<'_>,
) -> Result<bool, ModelError> {
    if !ctx.initialized {
        return Ok(false);
    }
    m.rebuild(ctx.log)?;
    m.set_initialized();
    let (time, step) = m.read_loop(input).map_err(err)?;
    check_restored_time(M::CLOCK, time, step, ctx)?;
    Ok(true)
}

/// A restored model's own clock (time since the start, `model_time`) must match the FMI
/// state's, to the communication-point tolerance of the grid `step`.
fn check_restored_time(what: &str, model_time: f64, step: f64, ctx: &RestoreContext<'_>) -> Result<(), ModelError> {
    let expected = ctx.time - ctx.start_time;
    let tol = 1e-6 * step + 16.0 * f64::EPSILON * ctx.time.abs().max(1.0);
    if (model_time - expected).abs() > tol {
        return Err(err(format!(
            "{what} time {model_time} s does not match the state's time {expected} s since the start"
        )));
    }
    Ok(())
}

impl ServicerFmu {
    /// The robot model named by `urdf` in the resources folder (cached by path).
    fn model(&mut self, log: &dyn ModelLog) -> Result<Model, ModelError> {
        load_robot(self.resource_dir.as_deref(), &self.urdf, &self.builtin, &mut self.loaded, log)
    }

    /// Hands parameters set since the last call to the loop: all of them before
    /// initialization (a rebuild), the gains after.
    fn sync_parameters(&mut self, log: &dyn ModelLog) -> Result<(), ModelError> {
        if !self.params_changed {
            return Ok(());
        }
        if self.initialized {
            self.servicer.set_parameters(&self.params).map_err(fail)?;
            self.params_changed = false;
            Ok(())
        } else {
            self.rebuild(log)
        }
    }

    fn refresh_outputs(&mut self, log: &dyn ModelLog) -> Result<(), ModelError> {
        let out = self.servicer.outputs();
        self.log_messages(log);
        self.out = out.map_err(boundary_error)?;
        Ok(())
    }

    fn log_messages(&mut self, log: &dyn ModelLog) {
        for m in self.servicer.take_messages() {
            log.warning(&m);
        }
    }
}

impl ServicerFmu {
    fn with_models(
        ctx: &InstantiateContext<'_>,
        builtin: Model,
        loaded: Option<(PathBuf, Model)>,
    ) -> Result<Self, ModelError> {
        let params = ServicerParameters::default();
        let mut servicer = Servicer::new(builtin.clone(), params).map_err(fail)?;
        let out = servicer.outputs().map_err(fail)?;
        Ok(ServicerFmu {
            params,
            params_changed: false,
            urdf: DEFAULT_URDF.to_string(),
            resource_dir: ctx.resource_dir.map(PathBuf::from),
            servicer,
            out,
            initialized: false,
            builtin,
            loaded,
        })
    }
}

impl FmuModel for ServicerFmu {
    fn variables() -> VariableTable<Self> {
        table()
    }

    fn instantiate(ctx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        Self::with_models(ctx, Model::servicer(), None)
    }

    fn fresh(&self, ctx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        Self::with_models(ctx, self.builtin.clone(), self.loaded.clone())
    }

    fn exit_initialization(&mut self, _time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.rebuild(log)?;
        self.initialized = true;
        self.refresh_outputs(log)
    }

    fn update_outputs(&mut self, _time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.sync_parameters(log)?;
        self.refresh_outputs(log)
    }

    fn do_step(&mut self, _time: f64, step: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.sync_parameters(log)?;
        let out = self.servicer.advance_to_outputs(step);
        self.log_messages(log);
        self.out = out.map_err(boundary_error)?;
        Ok(())
    }

    fn time_step(&self) -> Option<f64> {
        self.initialized.then(|| self.servicer.integration_step())
    }

    fn save_state(&self, out: &mut StateWriter) {
        if self.initialized {
            self.servicer.save_loop(out);
        }
    }

    fn load_state(&mut self, input: &mut StateReader<'_>, ctx: &RestoreContext<'_>) -> Result<(), ModelError> {
        restore_loop(self, input, ctx).map(|_| ())
    }
}

impl LoopModel for ServicerFmu {
    const CLOCK: &'static str = "the loop's";

    fn rebuild(&mut self, log: &dyn ModelLog) -> Result<(), ModelError> {
        let model = self.model(log)?;
        let mut s = Servicer::new(model, self.params).map_err(fail)?;
        let inputs: ServicerInputs = *self.servicer.inputs();
        s.set_inputs(inputs);
        self.servicer = s;
        self.params_changed = false;
        Ok(())
    }

    fn set_initialized(&mut self) {
        self.initialized = true;
    }

    fn read_loop(&mut self, input: &mut StateReader<'_>) -> crate::Result<(f64, f64)> {
        self.servicer.load_loop(input)?;
        Ok((self.servicer.time(), self.servicer.integration_step()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::servicer::{MotionInputs, TARGET_INPUTS};

    /// Every label the loop's physics uses has a variable, and the errors a user can meet name it.
    #[test]
    fn errors_name_the_variables() {
        assert_eq!(OUTPUTS.iter().chain(CAPTURE_OUTPUTS).map(|r| r.output).collect::<Vec<_>>(), Output::ALL);
        super::super::names::assert_declared(&table().meta, &names());
        let p = ServicerParameters { integration_step: 3e-4, ..ServicerParameters::default() };
        assert_eq!(
            names().message(&p.validate().unwrap_err()),
            "invalid value for integrationStep: must divide controlPeriod = 0.001 s into a whole number of steps \
             (got 0.0003)"
        );
        let mut p = ServicerParameters::default();
        p.elasticity.stiffness[4] = 0.0;
        p.friction.smoothing_velocity = 0.0;
        assert!(names().message(&p.validate().unwrap_err()).starts_with("invalid value for joint.stiffness[5]:"));
        p.elasticity = ServicerParameters::default().elasticity;
        assert!(names()
            .message(&p.validate().unwrap_err())
            .starts_with("invalid value for friction.smoothingVelocity:"));
        let zero = MotionInputs { orientation: [0.0; 4], ..MotionInputs::default() };
        let e = names().message(&zero.to_motion(&TARGET_INPUTS).unwrap_err());
        assert!(e.starts_with("invalid value for target.orientation: quaternion"), "{e}");
        let e = Error::NonFiniteInput {
            name: crate::servicer::Input::MotorTorqueCommand.label(),
            index: 4,
            value: f64::INFINITY,
        };
        assert_eq!(names().message(&e), "input tauCommand[4] = inf is not finite: expected a finite number");
        let e = Error::Numerical {
            context: "plant step".into(),
            reason: "or the integration step (1e-3 s) is too coarse for the joint stiffness/damping (reduce it)".into(),
        };
        match boundary_error(e) {
            ModelError::Discard(m) => assert!(
                m.ends_with("or integrationStep (1e-3 s) is too coarse for the joint stiffness/damping (reduce it)"),
                "{m}"
            ),
            other => panic!("{other:?}"),
        }
        match boundary_error(Error::NonFiniteOutput { output: Output::MountTorque.label(), time: 2.0 }) {
            ModelError::Discard(m) => {
                assert!(m.starts_with("outputs: baseWrench.torque is not finite at t = 2 s"), "{m}")
            }
            other => panic!("{other:?}"),
        }
    }

    /// The FMU's variables say rad and N·m for every joint: a 7-joint URDF with a prismatic joint
    /// is refused by name, which the model reader alone accepts.
    #[test]
    fn a_prismatic_joint_is_refused_by_this_fmu() {
        let dir = std::env::temp_dir().join(format!("ffs-prismatic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let text = ARM.urdf.replacen("name=\"joint3\" type=\"revolute\"", "name=\"joint3\" type=\"prismatic\"", 1);
        assert_ne!(text, ARM.urdf);
        std::fs::write(dir.join("rail.urdf"), &text).unwrap();
        assert!(Model::<7>::from_urdf_str(&text, "rail.urdf").is_ok());
        let e =
            load_robot(Some(&dir), "rail.urdf", &Model::servicer(), &mut None, &crate::fmu::log::NullLog).unwrap_err();
        std::fs::remove_dir_all(&dir).ok();
        let m = format!("{e:?}");
        assert!(m.contains("joint 'joint3'") && m.contains("is prismatic"), "{m}");
    }
}
