//! `AttitudeControl` as an FMU: its variable table and the `FmuModel` glue around
//! [`crate::attitude_control`]. Input names wire 1:1 from the servicer's `base.*` outputs and
//! the output `actuation.torque` to the servicer's input of the same name.

use super::names::Names;
use super::outputs::{output_names, output_variables, OutputRow};
use crate::attitude_control::{AttitudeControl, AttitudeControlParams, AttitudeOutputs, Output};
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

fn names() -> Names {
    let labels = [
        ("attitude gain", "kp"),
        ("attitude rate gain", "kd"),
        ("reference attitude", "referenceAttitude"),
        ("wheel torque limit", "wheel.maxTorque"),
        ("wheel momentum limit", "wheel.maxMomentum"),
        ("base attitude", "base.orientation"),
        ("base angular velocity", "base.angularVelocity"),
    ];
    Names::new(labels.into_iter().chain(output_names(OUTPUTS)))
}

fn fail(e: crate::Error) -> ModelError {
    ModelError::error(names().message(&e))
}

fn table() -> VariableTable<AttitudeControlFmu> {
    let d = AttitudeControlParams::default();
    type M = AttitudeControlFmu;
    let mut vars = vec![
        Var::real("kp", |m: &M, i| m.control.params.kp[i])
            .set_real(|m, i, x| m.control.params.kp[i] = x)
            .fixed()
            .array(3)
            .min(0.0)
            .unit("N.m/rad")
            .starts(&d.kp)
            .describe("Attitude gain per base axis"),
        Var::real("kd", |m: &M, i| m.control.params.kd[i])
            .set_real(|m, i, x| m.control.params.kd[i] = x)
            .fixed()
            .array(3)
            .min(0.0)
            .unit("N.m.s/rad")
            .starts(&d.kd)
            .describe("Rate gain per base axis"),
        Var::real("referenceAttitude", |m: &M, i| m.control.params.reference[i])
            .set_real(|m, i, x| m.control.params.reference[i] = x)
            .fixed()
            .array(4)
            .starts(&d.reference)
            .describe("Attitude to hold, quaternion (w, x, y, z), base to inertial, normalized on use"),
        Var::real("wheel.maxTorque", |m: &M, _| m.control.params.max_torque)
            .set_real(|m, _, x| m.control.params.max_torque = x)
            .fixed()
            .range(1e-9, 1e6)
            .unit("N.m")
            .start(d.max_torque)
            .describe("Torque limit of each wheel axis"),
        Var::real("wheel.maxMomentum", |m: &M, _| m.control.params.max_momentum)
            .set_real(|m, _, x| m.control.params.max_momentum = x)
            .fixed()
            .range(1e-9, 1e6)
            .unit("kg.m2/s")
            .start(d.max_momentum)
            .describe(
                "Momentum limit of each wheel axis: a saturated wheel takes no torque that would load it further",
            ),
        Var::real("base.orientation", |m: &M, i| m.control.inputs.orientation[i])
            .set_real(|m, i, x| m.control.inputs.orientation[i] = x)
            .input()
            .array(4)
            .starts(&[1.0, 0.0, 0.0, 0.0])
            .describe(
                "Measured base attitude, quaternion (w, x, y, z), base to inertial (the servicer's base.orientation)",
            ),
        Var::real("base.angularVelocity", |m: &M, i| m.control.inputs.angular_velocity[i])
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
        super::super::names::assert_declared(&table().meta, &names());
        let p = AttitudeControlParams { reference: [0.0; 4], ..AttitudeControlParams::default() };
        let e = names().message(&AttitudeControl::new(p).unwrap_err());
        assert!(e.contains("referenceAttitude"), "{e}");
    }
}
