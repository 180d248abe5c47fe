//! `FreeFloatingServicer` as an FMU: its variable table and the `FmuModel` glue around
//! [`crate::servicer::Servicer`]. Names, causalities and start values are the contract of
//! `docs/model.md` §5.
//!
//! The table is the parameter and input rows ([`parameter_table`], [`input_table`]; one per
//! `servicer::Parameter` and `servicer::Input`) lifted into this model, the `urdf` parameter,
//! and the output rows (`outputs.rs`, one per `servicer::Output`). Each of those files writes
//! each variable's name once; `variable` reads them to name the quantities of an error.
//! Loading the robot and restoring the loop are shared with the base emulator
//! (`super::loop_model`).
//! One copy of every value: parameters live in [`ServicerFmu::params`] (as set, checked at
//! initialization), inputs in the loop itself.

use std::path::PathBuf;

use super::loop_model::{builtin_arm, load_robot, restore_loop, LoopModel, DEFAULT_URDF};
use super::names;
use super::outputs::{output_name, output_variables};
use crate::error::Quantity;
use crate::fmu::{
    DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, ModelLog, RestoreContext, StateReader,
    StateWriter, Var, VariableTable,
};
use crate::robot::arm::ARM;
use crate::robot::Model;
use crate::servicer::{Input, Outputs, Parameter, Servicer, ServicerInputs, ServicerParameters};

mod inputs;
mod outputs;
mod parameters;

use crate::Error;
use inputs::input_name;
pub use inputs::{capture_input_table, input_table};
use outputs::{CAPTURE_OUTPUTS, OUTPUTS, REPLAY_OUTPUTS};
use parameters::parameter_name;
pub use parameters::{capture_parameter_table, guard_parameter_table, parameter_table, torque_control_parameter_table};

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

/// The variable of each of the loop's quantities, from the one declaration of each name: its
/// parameters (and the lower layers' fields that they set, [`Parameter::of`]), inputs and
/// outputs.
fn variable(q: &dyn Quantity) -> Option<&'static str> {
    Parameter::of(q)
        .map(parameter_name)
        .or_else(|| q.downcast::<Input>().map(input_name))
        .or_else(|| output_name(OUTPUTS, q))
        .or_else(|| output_name(CAPTURE_OUTPUTS, q))
        .or_else(|| output_name(REPLAY_OUTPUTS, q))
}

/// The message of `e` at the boundary, naming the variables.
fn message(e: &Error) -> String {
    names::message(e, variable)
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
    vars.extend(torque_control_parameter_table().into_iter().map(lift_parameter));
    vars.extend(output_variables(REPLAY_OUTPUTS, |m: &M, output, i| m.out.get(output, i)));
    vars.extend(guard_parameter_table().into_iter().map(lift_parameter));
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
        Error::NonFiniteOutput { .. } => ModelError::Discard(format!(
            "{}: the state has diverged (the closed loop is unstable for these gains and torques, or {} is too \
             coarse for the joints)",
            message(&e),
            parameter_name(Parameter::IntegrationStep)
        )),
        Error::Numerical { .. } | Error::TooMuchWork(_) => ModelError::Discard(message(&e)),
        _ => ModelError::Error(message(&e)),
    }
}

/// An error of the loop's construction or of a parameter change, naming the variables.
fn fail(e: Error) -> ModelError {
    ModelError::error(message(&e))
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
        let params = ServicerParameters::for_arm(&ARM);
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
        Self::with_models(ctx, builtin_arm(), None)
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
        let done = self.servicer.advance_to_outputs_into(step, &mut self.out);
        self.log_messages(log);
        done.map_err(boundary_error)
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
    use crate::robot::VectorJ;
    use crate::servicer::{MotionInputs, Output, TARGET_INPUTS};

    /// Every quantity of the loop has a variable, and the errors a user can meet name it.
    #[test]
    fn errors_name_the_variables() {
        assert_eq!(
            OUTPUTS.iter().chain(CAPTURE_OUTPUTS).chain(REPLAY_OUTPUTS).map(|r| r.output).collect::<Vec<_>>(),
            Output::ALL
        );
        let quantities = Parameter::ALL
            .iter()
            .map(|p| p.to_static())
            .chain(Input::ALL.iter().map(|i| i.to_static()))
            .chain(Output::ALL.iter().map(|o| o.to_static()));
        names::assert_declared(&table().meta, variable, quantities);
        let default = ServicerParameters::for_arm(&ARM);
        let p = ServicerParameters { integration_step: 3e-4, ..default };
        assert_eq!(
            message(&p.validate().unwrap_err()),
            "invalid value for integrationStep: must divide controlPeriod = 0.001 s into a whole number of steps \
             (got 0.0003)"
        );
        let mut p = default;
        p.elasticity.stiffness[4] = 0.0;
        p.friction.smoothing_velocity = 0.0;
        let e = p.validate().unwrap_err();
        assert!(e.quantity().is_some_and(|q| q.is(Parameter::JointStiffness)), "{e:?}");
        assert_eq!(message(&e), "invalid value for joint.stiffness[5]: must be finite and > 0 (got 0)");
        p.elasticity = default.elasticity;
        let e = message(&p.validate().unwrap_err());
        assert_eq!(e, "invalid value for friction.smoothingVelocity: must be finite and > 0 (got 0)");
        let zero = MotionInputs { orientation: [0.0; 4], ..MotionInputs::default() };
        let e = message(&zero.to_motion(&TARGET_INPUTS).unwrap_err());
        assert!(e.starts_with("invalid value for target.orientation: quaternion"), "{e}");
        let e = Error::non_finite_input(Input::MotorTorqueCommand, 4, f64::INFINITY);
        assert_eq!(message(&e), "input tauCommand[4] = inf is not finite: expected a finite number");
        match boundary_error(Error::non_finite_output(Output::MountTorque, 2.0)) {
            ModelError::Discard(m) => {
                assert!(m.starts_with("outputs: baseWrench.torque is not finite at t = 2 s"), "{m}")
            }
            other => panic!("{other:?}"),
        }
        // A fixed parameter changed between steps is named.
        let mut s = Servicer::new(Model::built_arm(), default).unwrap();
        let e = s.set_parameters(&ServicerParameters { control_period: 2e-3, ..default }).unwrap_err();
        assert!(message(&e).starts_with("invalid value for controlPeriod: fixed parameter"), "{e}");
    }

    /// A step too coarse for stiff joints diverges, and the remedy names the variable.
    #[test]
    fn the_divergence_names_the_integration_step() {
        let mut p = ServicerParameters::for_arm(&ARM);
        p.elasticity.stiffness = VectorJ::repeat(1e8);
        p.maneuver.start = 0.0;
        p.maneuver.duration = 0.5;
        let mut s = Servicer::new(Model::built_arm(), p).unwrap();
        let e = s.advance(2.0).unwrap_err();
        assert!(e.to_string().contains("or the integration step (1e-3 s) is too coarse"), "{e}");
        match boundary_error(e) {
            ModelError::Discard(m) => assert!(m.contains("or integrationStep (1e-3 s) is too coarse"), "{m}"),
            other => panic!("{other:?}"),
        }
    }
}
