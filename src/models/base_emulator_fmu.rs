//! `BaseEmulator` as an FMU: its variable table and the `FmuModel` glue around
//! [`crate::facility`] (`docs/model.md` §9). Inputs `q`, `qd` wire 1:1 to the servicer's
//! outputs of the same names; outputs `base.*` to its `baseMotion.*` inputs (`baseMode = 1`).

use std::path::PathBuf;

use super::loop_model::{builtin_arm, load_robot, restore_loop, LoopModel, DEFAULT_URDF};
use super::names;
use super::outputs::{output_name, output_variables, OutputRow};
use crate::error::Quantity;
use crate::facility::{BaseEmulator, EmulatorParameters, Input, Output, Outputs, Parameter};
use crate::fmu::{
    DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, ModelLog, RestoreContext, StateReader,
    StateWriter, Var, VariableTable,
};
use crate::models::joint_units;
use crate::robot::arm::ARM;
use crate::robot::NJ;
use crate::robot::{Model, VectorJ};
use crate::servicer::ServicerParameters;
use crate::Error;

/// The FMU model: parameters as set, and the emulator (with its inputs).
pub struct BaseEmulatorFmu {
    params: EmulatorParameters,
    /// A parameter was set since the emulator was last built.
    params_changed: bool,
    urdf: String,
    resource_dir: Option<PathBuf>,
    emulator: BaseEmulator,
    /// The emulating robot's motion and the free-floating command at the current time.
    out: Outputs,
    initialized: bool,
    /// The built-in copy of the shipped URDF, and the last URDF file read (by path).
    builtin: Model,
    loaded: Option<(PathBuf, Model)>,
}

/// Every output, in value-reference order: the one declaration of each output's variable.
const OUTPUTS: &[OutputRow<Output>] = &[
    OutputRow {
        output: Output::BasePosition,
        name: "base.position",
        unit: &["m"],
        description: "Base centre of mass imposed by the emulating robot, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BaseOrientation,
        name: "base.orientation",
        unit: &[],
        description: "Base attitude imposed by the emulating robot, quaternion (w, x, y, z), base to inertial",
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
        output: Output::BaseAcceleration,
        name: "base.acceleration",
        unit: &["m/s2"],
        description: "Base centre-of-mass acceleration, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::BaseAngularAcceleration,
        name: "base.angularAcceleration",
        unit: &["rad/s2"],
        description: "Base angular acceleration, inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::CommandPosition,
        name: "command.position",
        unit: &["m"],
        description: "Free-floating base centre of mass integrated from the joints (the command, before the robot's delay and tracking)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::CommandOrientation,
        name: "command.orientation",
        unit: &[],
        description: "Free-floating base attitude integrated from the joints, quaternion (w, x, y, z)",
        depends_on: &[],
    },
];

/// The variable of each parameter and input: the one place its FMI name is written.
const fn parameter_name(p: Parameter) -> &'static str {
    match p {
        Parameter::SamplePeriod => "samplePeriod",
        Parameter::InitialPosition => "initial.position",
        Parameter::InitialOrientation => "initial.orientation",
        Parameter::Delay => "tracking.delay",
        Parameter::Bandwidth => "tracking.bandwidth",
        Parameter::Damping => "tracking.damping",
    }
}

const fn input_name(i: Input) -> &'static str {
    match i {
        Input::JointAngles => "q",
        Input::JointRates => "qd",
    }
}

/// The variable of each of the emulator's quantities.
fn variable(q: &dyn Quantity) -> Option<&'static str> {
    q.downcast::<Parameter>()
        .map(parameter_name)
        .or_else(|| q.downcast::<Input>().map(input_name))
        .or_else(|| output_name(OUTPUTS, q))
}

/// The message of `e` at the boundary, naming the variables.
fn message(e: &Error) -> String {
    names::message(e, variable)
}

/// An error of the emulator where the user sees it, naming the variables: a step that could not
/// be completed although its arguments were valid is a Discard (the emulator is rolled back).
fn boundary_error(e: Error) -> ModelError {
    match e {
        Error::NonFiniteOutput { .. } | Error::Numerical { .. } | Error::TooMuchWork(_) => {
            ModelError::Discard(message(&e))
        }
        _ => ModelError::Error(message(&e)),
    }
}

/// An error of the emulator's construction or restore, naming the variables.
fn fail(e: Error) -> ModelError {
    ModelError::error(message(&e))
}

fn table() -> VariableTable<BaseEmulatorFmu> {
    type M = BaseEmulatorFmu;
    let d = EmulatorParameters::default();
    let q0 = ServicerParameters::for_arm(&ARM).q0;
    let mut vars = vec![
        Var::string("urdf", |m: &M, _| m.urdf.clone())
            .set_string(|m, _, v| {
                m.urdf = v.to_string();
                m.params_changed = true;
            })
            .fixed()
            .start(DEFAULT_URDF.to_string())
            .describe("Robot description of the servicer, relative to the FMU's resources/ folder (the same file as FreeFloatingServicer's)"),
        Var::real(parameter_name(Parameter::SamplePeriod), |m: &M, _| m.params.sample_period)
            .set_real(|m, _, v| {
                m.params.sample_period = v;
                m.params_changed = true;
            })
            .fixed()
            .start(d.sample_period)
            .range(1e-5, 1.0)
            .unit("s")
            .describe("Sampling period T of the joint measurements and of the base command (use it as the communication step)"),
        Var::real(parameter_name(Parameter::InitialPosition), |m: &M, i| m.params.initial_position[i])
            .set_real(|m, i, v| {
                m.params.initial_position[i] = v;
                m.params_changed = true;
            })
            .fixed()
            .array(3)
            .starts(d.initial_position.as_slice())
            .range(-1e6, 1e6)
            .unit("m")
            .describe("Base centre of mass at t = 0, inertial frame (FreeFloatingServicer starts at the origin)"),
        Var::real(parameter_name(Parameter::InitialOrientation), |m: &M, i| m.params.initial_orientation[i])
            .set_real(|m, i, v| {
                m.params.initial_orientation[i] = v;
                m.params_changed = true;
            })
            .fixed()
            .array(4)
            .starts(&d.initial_orientation)
            .range(-1.0, 1.0)
            .describe("Base attitude at t = 0, quaternion (w, x, y, z), normalized on use"),
        Var::real(parameter_name(Parameter::Delay), |m: &M, _| m.params.delay)
            .set_real(|m, _, v| {
                m.params.delay = v;
                m.params_changed = true;
            })
            .fixed()
            .start(d.delay)
            .range(0.0, 1.0)
            .unit("s")
            .describe("Pure delay of the emulating robot, a whole number of samplePeriod (0 = none)"),
        Var::real(parameter_name(Parameter::Bandwidth), |m: &M, _| m.params.bandwidth)
            .set_real(|m, _, v| {
                m.params.bandwidth = v;
                m.params_changed = true;
            })
            .fixed()
            .start(d.bandwidth)
            .range(0.0, 1e4)
            .unit("Hz")
            .describe("Bandwidth of the emulating robot's second-order position and attitude tracking (0 = ideal)"),
        Var::real(parameter_name(Parameter::Damping), |m: &M, _| m.params.damping)
            .set_real(|m, _, v| {
                m.params.damping = v;
                m.params_changed = true;
            })
            .fixed()
            .start(d.damping)
            .range(0.01, 10.0)
            .describe("Damping ratio of the emulating robot's second-order tracking"),
        Var::real(input_name(Input::JointAngles), |m: &M, i| m.emulator.joints().0[i])
            .set_real(|m, i, v| m.emulator.q_mut()[i] = v)
            .input()
            .array(NJ)
            .starts(q0.as_slice())
            .units(&joint_units::POSITION)
            .describe("Measured joint angles of the arm (link side), sampled every samplePeriod"),
        Var::real(input_name(Input::JointRates), |m: &M, i| m.emulator.joints().1[i])
            .set_real(|m, i, v| m.emulator.q_dot_mut()[i] = v)
            .input()
            .array(NJ)
            .start(0.0)
            .units(&joint_units::RATE)
            .describe("Measured joint rates of the arm (link side), sampled every samplePeriod"),
    ];
    vars.extend(output_variables(OUTPUTS, |m: &M, output, i| m.out.get(output, i)));
    let info = ModelInfo {
        name: "BaseEmulator",
        description: "Base emulator of the ground facility (De Stefano et al., Fig. 8): integrates the free-floating base motion of the servicer from its measured joint positions and rates (momentum conservation, same URDF) and models the emulating robot's delay and tracking bandwidth",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 12.0, step_size: 1e-3 },
        embedded: ARM.urdf,
    };
    VariableTable::new(info, vars).expect("the BaseEmulator table is valid (tested)")
}

impl BaseEmulatorFmu {
    fn refresh_outputs(&mut self) {
        self.out = self.emulator.outputs();
    }
}

impl FmuModel for BaseEmulatorFmu {
    fn variables() -> VariableTable<Self> {
        table()
    }

    fn instantiate(ctx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        let params = EmulatorParameters::default();
        let q0: VectorJ = ServicerParameters::for_arm(&ARM).q0;
        let builtin = builtin_arm();
        let emulator = BaseEmulator::new(builtin.clone(), params, q0).map_err(fail)?;
        let out = emulator.outputs();
        Ok(BaseEmulatorFmu {
            params,
            params_changed: false,
            urdf: DEFAULT_URDF.to_string(),
            resource_dir: ctx.resource_dir.map(PathBuf::from),
            emulator,
            out,
            initialized: false,
            builtin,
            loaded: None,
        })
    }

    /// A restore target that keeps the parsed models.
    fn fresh(&self, ctx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        let mut f = Self::instantiate(ctx)?;
        f.loaded = self.loaded.clone();
        Ok(f)
    }

    fn exit_initialization(&mut self, _time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        self.rebuild(log)?;
        self.initialized = true;
        self.refresh_outputs();
        Ok(())
    }

    /// Before initialization the outputs show the initial pose of the parameters as set.
    fn update_outputs(&mut self, _time: f64, log: &dyn ModelLog) -> Result<(), ModelError> {
        if !self.initialized && self.params_changed {
            self.rebuild(log)?;
        }
        self.refresh_outputs();
        Ok(())
    }

    fn do_step(&mut self, _time: f64, step: f64, _log: &dyn ModelLog) -> Result<(), ModelError> {
        self.emulator.advance(step).map_err(boundary_error)?;
        self.refresh_outputs();
        Ok(())
    }

    fn time_step(&self) -> Option<f64> {
        self.initialized.then(|| self.emulator.sample_period())
    }

    fn save_state(&self, out: &mut StateWriter) {
        if self.initialized {
            self.emulator.save(out);
        }
    }

    fn load_state(&mut self, input: &mut StateReader<'_>, ctx: &RestoreContext<'_>) -> Result<(), ModelError> {
        if restore_loop(self, input, ctx)? {
            self.emulator.check_outputs().map_err(fail)?;
            self.refresh_outputs();
        }
        Ok(())
    }
}

impl LoopModel for BaseEmulatorFmu {
    const CLOCK: &'static str = "the emulator's";

    /// Builds the emulator from the parameters as set (at t = 0), keeping the inputs.
    fn rebuild(&mut self, log: &dyn ModelLog) -> Result<(), ModelError> {
        let model = load_robot(self.resource_dir.as_deref(), &self.urdf, &self.builtin, &mut self.loaded, log)?;
        let (q, qd) = self.emulator.joints();
        let mut e = BaseEmulator::new(model, self.params, q).map_err(fail)?;
        e.set_joints(&q, &qd);
        self.emulator = e;
        self.params_changed = false;
        Ok(())
    }

    fn set_initialized(&mut self) {
        self.initialized = true;
    }

    fn read_loop(&mut self, input: &mut StateReader<'_>) -> crate::Result<(f64, f64)> {
        self.emulator.load(input)?;
        Ok((self.emulator.time(), self.emulator.sample_period()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    /// One row per output, in the physics' order; the errors of the physics name the variables.
    #[test]
    fn rows_follow_the_outputs_and_errors_name_the_variables() {
        assert_eq!(OUTPUTS.iter().map(|r| r.output).collect::<Vec<_>>(), Output::ALL);
        let quantities = Parameter::ALL
            .iter()
            .map(|p| p.to_static())
            .chain(Input::ALL.iter().map(|i| i.to_static()))
            .chain(Output::ALL.iter().map(|o| o.to_static()));
        names::assert_declared(&table().meta, variable, quantities);
        let d = EmulatorParameters::default();
        let message = |p: EmulatorParameters| message(&p.validate().unwrap_err());
        let cases = [
            (EmulatorParameters { sample_period: f64::NAN, ..d }, "invalid value for samplePeriod: must be finite"),
            (
                EmulatorParameters { delay: 1.5e-3, ..d },
                "invalid value for tracking.delay: must be >= 0 and a whole multiple of samplePeriod = 0.001 s",
            ),
            (EmulatorParameters { delay: 1.0, sample_period: 1e-5, ..d }, "tracking.delay: is 100000 sample periods"),
            (EmulatorParameters { bandwidth: -1.0, ..d }, "invalid value for tracking.bandwidth: must be finite"),
            (
                EmulatorParameters { bandwidth: 1e4, sample_period: 1.0, ..d },
                "tracking.bandwidth: needs more than 1000 filter steps in samplePeriod = 1 s",
            ),
            (EmulatorParameters { damping: 0.0, ..d }, "invalid value for tracking.damping:"),
            (
                EmulatorParameters { initial_orientation: [0.0; 4], ..d },
                "invalid value for initial.orientation: quaternion",
            ),
            (
                EmulatorParameters { initial_position: Vector3::new(f64::NAN, 0.0, 0.0), ..d },
                "for initial.position[1]:",
            ),
        ];
        for (p, needle) in cases {
            assert!(message(p).starts_with(needle) || message(p).contains(needle), "{}: {needle}", message(p));
        }
        let e = Error::non_finite_input(Input::JointRates, 3, f64::NAN);
        assert_eq!(super::message(&e), "input qd[3] = NaN is not finite: expected a finite number");
        let e = Error::non_finite_output(Output::CommandOrientation, 1.5);
        assert_eq!(super::message(&e), "outputs: command.orientation is not finite at t = 1.5 s");
    }
}
