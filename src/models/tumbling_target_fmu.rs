//! `TumblingTarget` as an FMU: its variable table and the `FmuModel` glue around
//! [`crate::tumbling_target`]. Output names wire 1:1 to the servicer's `target.*` inputs.

use super::names;
use super::outputs::{output_name, output_variables, OutputRow};
use crate::error::Quantity;
use crate::fmu::{
    DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, ModelLog, RestoreContext, StateReader,
    StateWriter, Var, VariableTable,
};
use crate::tumbling_target::{Output, Outputs, Parameter, TumbleParams};

/// The FMU model: parameters, and the outputs at the current time.
#[derive(Debug, Clone, Default)]
pub struct TumblingTarget {
    params: TumbleParams,
    out: Outputs,
}

/// Every output, in value-reference order: the one declaration of each output's variable.
const OUTPUTS: &[OutputRow<Output>] = &[
    OutputRow {
        output: Output::GraspPosition,
        name: "grasp.position",
        unit: &["m"],
        description: "Grasp point position in the inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::GraspOrientation,
        name: "grasp.orientation",
        unit: &[],
        description: "Grasp frame attitude, unit quaternion (w, x, y, z), inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::GraspVelocity,
        name: "grasp.velocity",
        unit: &["m/s"],
        description: "Grasp point linear velocity in the inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::GraspAngularVelocity,
        name: "grasp.angularVelocity",
        unit: &["rad/s"],
        description: "Grasp frame angular velocity in the inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::GraspAcceleration,
        name: "grasp.acceleration",
        unit: &["m/s2"],
        description: "Grasp point linear acceleration in the inertial frame",
        depends_on: &[],
    },
    OutputRow {
        output: Output::GraspAngularAcceleration,
        name: "grasp.angularAcceleration",
        unit: &["rad/s2"],
        description: "Grasp frame angular acceleration in the inertial frame",
        depends_on: &[],
    },
];

/// The variable of each parameter: the one place its FMI name is written.
const fn parameter_name(p: Parameter) -> &'static str {
    match p {
        Parameter::TumbleAxis => "tumble.axis",
        Parameter::TumbleRate => "tumble.rate",
        Parameter::SpinAxis => "spin.axis",
        Parameter::SpinRate => "spin.rate",
        Parameter::Center => "center",
        Parameter::GraspOffset => "graspOffset",
        Parameter::GraspOrientation => "graspOrientation",
    }
}

/// The variable of each of the target's quantities: its parameters and outputs.
fn variable(q: &dyn Quantity) -> Option<&'static str> {
    q.downcast::<Parameter>().map(parameter_name).or_else(|| output_name(OUTPUTS, q))
}

/// The message of `e` at the boundary, naming the variables.
fn message(e: &crate::Error) -> String {
    names::message(e, variable)
}

fn table() -> VariableTable<TumblingTarget> {
    let d = TumbleParams::default();
    type M = TumblingTarget;
    let mut vars = vec![
        Var::real(parameter_name(Parameter::TumbleAxis), |m: &M, i| m.params.tumble_axis[i])
            .set_real(|m, i, x| m.params.tumble_axis[i] = x)
            .fixed()
            .array(3)
            .starts(&d.tumble_axis)
            .describe("Tumble axis in the inertial frame (normalized by the model)"),
        Var::real(parameter_name(Parameter::TumbleRate), |m: &M, _| m.params.tumble_rate)
            .set_real(|m, _, x| m.params.tumble_rate = x)
            .fixed()
            .start(d.tumble_rate)
            .unit("rad/s")
            .describe("Tumble rate about tumble.axis"),
        Var::real(parameter_name(Parameter::SpinAxis), |m: &M, i| m.params.spin_axis[i])
            .set_real(|m, i, x| m.params.spin_axis[i] = x)
            .fixed()
            .array(3)
            .starts(&d.spin_axis)
            .describe("Spin axis in the target body frame (normalized by the model)"),
        Var::real(parameter_name(Parameter::SpinRate), |m: &M, _| m.params.spin_rate)
            .set_real(|m, _, x| m.params.spin_rate = x)
            .fixed()
            .start(d.spin_rate)
            .unit("rad/s")
            .describe("Spin rate about spin.axis (0: rotation at constant angular velocity)"),
        Var::real(parameter_name(Parameter::Center), |m: &M, i| m.params.center[i])
            .set_real(|m, i, x| m.params.center[i] = x)
            .fixed()
            .array(3)
            .starts(&d.center)
            .unit("m")
            .describe("Centre of the target in the inertial frame"),
        Var::real(parameter_name(Parameter::GraspOffset), |m: &M, i| m.params.grasp_offset[i])
            .set_real(|m, i, x| m.params.grasp_offset[i] = x)
            .fixed()
            .array(3)
            .starts(&d.grasp_offset)
            .unit("m")
            .describe("Grasp point from the centre, in the target body frame"),
    ];
    vars.extend(output_variables(OUTPUTS, |m: &M, output, i| m.out.get(output, i)));
    // Added after the outputs, so that the value references of the earlier variables stay.
    vars.push(
        Var::real(parameter_name(Parameter::GraspOrientation), |m: &M, i| m.params.grasp_orientation[i])
            .set_real(|m, i, x| m.params.grasp_orientation[i] = x)
            .fixed()
            .array(4)
            .starts(&d.grasp_orientation)
            .describe("Attitude of the grasp frame in the target body frame, w x y z (normalized by the model): the grasp frame's attitude is the body's turned by it"),
    );
    let info = ModelInfo {
        name: "TumblingTarget",
        description: "Target satellite tumbling at constant rate (optionally spinning); closed-form pose, twist and acceleration of its grasp point",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 12.0, step_size: 0.01 },
        embedded: "",
    };
    VariableTable::new(info, vars).expect("the TumblingTarget table is valid (tested)")
}

impl TumblingTarget {
    fn compute(&mut self, time: f64) -> Result<(), ModelError> {
        self.out = self.params.outputs(time).map_err(|e| match e {
            crate::Error::NonFiniteOutput { .. } => {
                ModelError::error(format!("{} (parameters or time too large)", message(&e)))
            }
            _ => ModelError::error(message(&e)),
        })?;
        Ok(())
    }
}

impl FmuModel for TumblingTarget {
    fn variables() -> VariableTable<Self> {
        table()
    }

    fn instantiate(_ctx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(TumblingTarget::default())
    }

    fn exit_initialization(&mut self, time: f64, _log: &dyn ModelLog) -> Result<(), ModelError> {
        self.compute(time)
    }

    fn update_outputs(&mut self, time: f64, _log: &dyn ModelLog) -> Result<(), ModelError> {
        self.compute(time)
    }

    fn do_step(&mut self, time: f64, step: f64, _log: &dyn ModelLog) -> Result<(), ModelError> {
        self.compute(time + step)
    }

    /// Nothing beyond the parameters (which the layer saves): the outputs are a closed-form
    /// function of them and of the time, recomputed on the next read.
    fn save_state(&self, _out: &mut StateWriter) {}

    fn load_state(&mut self, _input: &mut StateReader<'_>, _ctx: &RestoreContext<'_>) -> Result<(), ModelError> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One row per output, in the physics' order; the errors of the physics name the variables.
    #[test]
    fn rows_follow_the_outputs_and_errors_name_the_variables() {
        assert_eq!(OUTPUTS.iter().map(|r| r.output).collect::<Vec<_>>(), Output::ALL);
        let quantities = Parameter::ALL.iter().map(|p| p.to_static()).chain(Output::ALL.iter().map(|o| o.to_static()));
        names::assert_declared(&table().meta, variable, quantities);
        let message = |p: TumbleParams| message(&p.outputs(0.0).unwrap_err());
        let d = TumbleParams::default();
        assert_eq!(
            message(TumbleParams { tumble_axis: [0.0; 3], ..d }),
            "invalid value for tumble.axis: must be a non-zero vector (got [0.0, 0.0, 0.0])"
        );
        assert_eq!(
            message(TumbleParams { spin_axis: [0.0; 3], spin_rate: 0.1, ..d }),
            "invalid value for spin.axis: must be a non-zero vector when spin.rate = 0.1 != 0 (got [0.0, 0.0, 0.0])"
        );
        assert_eq!(
            message(TumbleParams { grasp_orientation: [0.0; 4], ..d }),
            "invalid value for graspOrientation: must be a non-zero quaternion (got [0.0, 0.0, 0.0, 0.0])"
        );
        let e = message(TumbleParams { tumble_rate: 1e200, spin_rate: 1.0, ..d });
        assert!(e.starts_with("outputs: grasp.acceleration is not finite at t = 0 s"), "{e}");
    }
}
