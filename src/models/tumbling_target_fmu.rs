//! `TumblingTarget` as an FMU: its variable table and the `FmuModel` glue around
//! [`crate::tumbling_target`]. Output names wire 1:1 to the servicer's `target.*` inputs.

use crate::dynamics::motion::Motion;
use crate::fmu::{
    DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, ModelLog, RestoreContext, StateReader,
    StateWriter, Var, VariableTable,
};
use crate::tumbling_target::TumbleParams;

/// The FMU model: parameters, current time and the grasp state at that time.
#[derive(Debug, Clone, Default)]
pub struct TumblingTarget {
    params: TumbleParams,
    out: Motion,
}

fn table() -> VariableTable<TumblingTarget> {
    let d = TumbleParams::default();
    type M = TumblingTarget;
    let vars = vec![
        Var::real("tumble.axis", |m: &M, i| m.params.tumble_axis[i])
            .set_real(|m, i, x| m.params.tumble_axis[i] = x)
            .fixed()
            .array(3)
            .starts(&d.tumble_axis)
            .describe("Tumble axis in the inertial frame (normalized by the model)"),
        Var::real("tumble.rate", |m: &M, _| m.params.tumble_rate)
            .set_real(|m, _, x| m.params.tumble_rate = x)
            .fixed()
            .start(d.tumble_rate)
            .unit("rad/s")
            .describe("Tumble rate about tumble.axis"),
        Var::real("spin.axis", |m: &M, i| m.params.spin_axis[i])
            .set_real(|m, i, x| m.params.spin_axis[i] = x)
            .fixed()
            .array(3)
            .starts(&d.spin_axis)
            .describe("Spin axis in the target body frame (normalized by the model)"),
        Var::real("spin.rate", |m: &M, _| m.params.spin_rate)
            .set_real(|m, _, x| m.params.spin_rate = x)
            .fixed()
            .start(d.spin_rate)
            .unit("rad/s")
            .describe("Spin rate about spin.axis (0: rotation at constant angular velocity)"),
        Var::real("center", |m: &M, i| m.params.center[i])
            .set_real(|m, i, x| m.params.center[i] = x)
            .fixed()
            .array(3)
            .starts(&d.center)
            .unit("m")
            .describe("Centre of the target in the inertial frame"),
        Var::real("graspOffset", |m: &M, i| m.params.grasp_offset[i])
            .set_real(|m, i, x| m.params.grasp_offset[i] = x)
            .fixed()
            .array(3)
            .starts(&d.grasp_offset)
            .unit("m")
            .describe("Grasp point from the centre, in the target body frame"),
        Var::real("grasp.position", |m: &M, i| m.out.position[i])
            .output()
            .array(3)
            .unit("m")
            .depends_on(&[])
            .describe("Grasp point position in the inertial frame"),
        Var::real("grasp.orientation", |m: &M, i| m.out.wxyz()[i])
            .output()
            .array(4)
            .depends_on(&[])
            .describe("Grasp frame attitude, unit quaternion (w, x, y, z), inertial frame"),
        Var::real("grasp.velocity", |m: &M, i| m.out.velocity[i])
            .output()
            .array(3)
            .unit("m/s")
            .depends_on(&[])
            .describe("Grasp point linear velocity in the inertial frame"),
        Var::real("grasp.angularVelocity", |m: &M, i| m.out.angular_velocity[i])
            .output()
            .array(3)
            .unit("rad/s")
            .depends_on(&[])
            .describe("Grasp frame angular velocity in the inertial frame"),
        Var::real("grasp.acceleration", |m: &M, i| m.out.acceleration[i])
            .output()
            .array(3)
            .unit("m/s2")
            .depends_on(&[])
            .describe("Grasp point linear acceleration in the inertial frame"),
        Var::real("grasp.angularAcceleration", |m: &M, i| m.out.angular_acceleration[i])
            .output()
            .array(3)
            .unit("rad/s2")
            .depends_on(&[])
            .describe("Grasp frame angular acceleration in the inertial frame"),
    ];
    let info = ModelInfo {
        name: "TumblingTarget",
        description: "Target satellite tumbling at constant rate (optionally spinning); closed-form pose, twist and acceleration of its grasp point",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 12.0, step_size: 0.01 },
    };
    VariableTable::new(info, vars).expect("the TumblingTarget table is valid (tested)")
}

impl TumblingTarget {
    fn compute(&mut self, time: f64) -> Result<(), ModelError> {
        self.out = self.params.grasp_state(time).map_err(|e| ModelError::error(e.to_string()))?;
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
