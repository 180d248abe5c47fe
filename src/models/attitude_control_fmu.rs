//! `AttitudeControl` as an FMU: its variable table and the `FmuModel` glue around
//! [`crate::attitude_control`]. Input names wire 1:1 from the servicer's `base.*` outputs and
//! the output `actuation.torque` to the servicer's input of the same name.

use super::names;
use super::outputs::{output_name, output_variables, OutputRow};
use crate::attitude_control::{AttitudeControl, AttitudeControlParams, AttitudeOutputs, Input, Output, Parameter};
use crate::error::Quantity;
use crate::fmu::{
    DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, ModelLog, RestoreContext, StateReader,
    StateWriter, Var, VariableTable,
};

/// The FMU model: the controller (parameters and inputs as set, its state), and its outputs.
#[derive(Debug, Clone)]
pub struct AttitudeControlFmu {
    control: AttitudeControl,
    initialized: bool,
    out: AttitudeOutputs,
}

/// Every output, in value-reference order.
const OUTPUTS: &[OutputRow<Output>] = &[
    OutputRow {
        output: Output::Torque,
        name: "actuation.torque",
        unit: &["N.m"],
        description: "Reaction-wheel torque on the base, base frame: the PD command of the previous step's sample, limited (one step of computation delay)",
        depends_on: &[],
    },
    OutputRow {
        output: Output::WheelMomentum,
        name: "wheel.momentum",
        unit: &["kg.m2/s"],
        description: "Angular momentum stored in the wheels, base frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::AttitudeError,
        name: "attitudeError",
        unit: &["rad"],
        description: "Rotation from the reference attitude to the base at the last sample, base frame",
        depends_on: &[],
    },
];

/// The variable of each parameter and input: the one place its FMI name is written.
const fn parameter_name(p: Parameter) -> &'static str {
    match p {
        Parameter::Kp => "kp",
        Parameter::Kd => "kd",
        Parameter::Reference => "referenceAttitude",
        Parameter::MaxTorque => "wheel.maxTorque",
        Parameter::MaxMomentum => "wheel.maxMomentum",
    }
}

const fn input_name(i: Input) -> &'static str {
    match i {
        Input::Orientation => "base.orientation",
        Input::AngularVelocity => "base.angularVelocity",
    }
}

/// The variable of each of the controller's quantities.
fn variable(q: &dyn Quantity) -> Option<&'static str> {
    q.downcast::<Parameter>()
        .map(parameter_name)
        .or_else(|| q.downcast::<Input>().map(input_name))
        .or_else(|| output_name(OUTPUTS, q))
}

fn fail(e: crate::Error) -> ModelError {
    ModelError::error(names::message(&e, variable))
}

fn table() -> VariableTable<AttitudeControlFmu> {
    let d = AttitudeControlParams::default();
    type M = AttitudeControlFmu;
    let mut vars = vec![
        Var::real(parameter_name(Parameter::Kp), |m: &M, i| m.control.params.kp[i])
            .set_real(|m, i, x| m.control.params.kp[i] = x)
            .fixed()
            .array(3)
            .min(0.0)
            .unit("N.m/rad")
            .starts(&d.kp)
            .describe("Attitude gain per base axis"),
        Var::real(parameter_name(Parameter::Kd), |m: &M, i| m.control.params.kd[i])
            .set_real(|m, i, x| m.control.params.kd[i] = x)
            .fixed()
            .array(3)
            .min(0.0)
            .unit("N.m.s/rad")
            .starts(&d.kd)
            .describe("Rate gain per base axis"),
        Var::real(parameter_name(Parameter::Reference), |m: &M, i| m.control.params.reference[i])
            .set_real(|m, i, x| m.control.params.reference[i] = x)
            .fixed()
            .array(4)
            .starts(&d.reference)
            .describe("Attitude to hold, quaternion (w, x, y, z), base to inertial, normalized on use"),
        Var::real(parameter_name(Parameter::MaxTorque), |m: &M, _| m.control.params.max_torque)
            .set_real(|m, _, x| m.control.params.max_torque = x)
            .fixed()
            .range(1e-9, 1e6)
            .unit("N.m")
            .start(d.max_torque)
            .describe("Torque limit of each wheel axis"),
        Var::real(parameter_name(Parameter::MaxMomentum), |m: &M, _| m.control.params.max_momentum)
            .set_real(|m, _, x| m.control.params.max_momentum = x)
            .fixed()
            .range(1e-9, 1e6)
            .unit("kg.m2/s")
            .start(d.max_momentum)
            .describe(
                "Momentum limit of each wheel axis: a saturated wheel takes no torque that would load it further",
            ),
        Var::real(input_name(Input::Orientation), |m: &M, i| m.control.inputs.orientation[i])
            .set_real(|m, i, x| m.control.inputs.orientation[i] = x)
            .input()
            .array(4)
            .starts(&[1.0, 0.0, 0.0, 0.0])
            .describe(
                "Measured base attitude, quaternion (w, x, y, z), base to inertial (the servicer's base.orientation)",
            ),
        Var::real(input_name(Input::AngularVelocity), |m: &M, i| m.control.inputs.angular_velocity[i])
            .set_real(|m, i, x| m.control.inputs.angular_velocity[i] = x)
            .input()
            .array(3)
            .unit("rad/s")
            .starts(&[0.0; 3])
            .describe("Measured base angular velocity, inertial frame (the servicer's base.angularVelocity)"),
    ];
    vars.extend(output_variables(OUTPUTS, |m: &M, output, i| m.out.get(output, i)));
    let info = ModelInfo {
        name: "AttitudeControl",
        description: "PD attitude control of the servicer's base by reaction wheels with torque and momentum limits (docs/model.md section 12)",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 60.0, step_size: 0.01 },
        embedded: "",
    };
    VariableTable::new(info, vars).expect("the AttitudeControl table is valid (tested)")
}

impl FmuModel for AttitudeControlFmu {
    fn variables() -> VariableTable<Self> {
        table()
    }

    fn instantiate(_ctx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        let control = AttitudeControl::new(AttitudeControlParams::default()).map_err(fail)?;
        Ok(AttitudeControlFmu { out: control.outputs(), control, initialized: false })
    }

    /// The parameters as set are checked, and the first sample gives the first step's torque.
    fn exit_initialization(&mut self, _time: f64, _log: &dyn ModelLog) -> Result<(), ModelError> {
        let mut control = AttitudeControl::new(self.control.params).map_err(fail)?;
        control.inputs = self.control.inputs;
        control.start().map_err(fail)?;
        self.control = control;
        self.initialized = true;
        self.out = self.control.outputs();
        Ok(())
    }

    fn do_step(&mut self, _time: f64, step: f64, _log: &dyn ModelLog) -> Result<(), ModelError> {
        self.control.step(step).map_err(fail)?;
        self.out = self.control.outputs();
        Ok(())
    }

    fn save_state(&self, out: &mut StateWriter) {
        if self.initialized {
            self.control.save(out);
        }
    }

    fn load_state(&mut self, input: &mut StateReader<'_>, ctx: &RestoreContext<'_>) -> Result<(), ModelError> {
        self.initialized = ctx.initialized;
        if ctx.initialized {
            self.control.params.validate().map_err(fail)?;
            self.control.load(input).map_err(fail)?;
        }
        self.out = self.control.outputs();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_follow_the_outputs_and_errors_name_the_variables() {
        assert_eq!(OUTPUTS.iter().map(|r| r.output).collect::<Vec<_>>(), Output::ALL);
        let quantities = Parameter::ALL
            .iter()
            .map(|p| p.to_static())
            .chain([Input::Orientation.to_static(), Input::AngularVelocity.to_static()])
            .chain(Output::ALL.iter().map(|o| o.to_static()));
        names::assert_declared(&table().meta, variable, quantities);
        let d = AttitudeControlParams::default();
        let message = |p: AttitudeControlParams| names::message(&AttitudeControl::new(p).unwrap_err(), variable);
        let e = message(AttitudeControlParams { reference: [0.0; 4], ..d });
        assert!(e.starts_with("invalid value for referenceAttitude: quaternion"), "{e}");
        let e = message(AttitudeControlParams { kd: [1.0, -1.0, 1.0], ..d });
        assert_eq!(e, "invalid value for kd[2]: must be finite and >= 0 (got -1)");
        let mut c = AttitudeControl::new(d).unwrap();
        c.inputs.angular_velocity[2] = f64::NAN;
        let e = names::message(&c.step(0.01).unwrap_err(), variable);
        assert_eq!(e, "input base.angularVelocity[3] = NaN is not finite: expected a finite number");
    }
}
