//! `TumblingTarget` as an FMU: its variable table and the `FmuModel` glue around
//! [`crate::tumbling_target`]. Output names wire 1:1 to the servicer's `target.*` inputs.

use crate::fmu::{
    DefaultExperiment, FmuModel, InstantiateContext, ModelError, ModelInfo, ModelLog, StateReader, StateWriter, Var,
    VariableTable,
};
use crate::tumbling_target::{GraspState, TumbleParams};

/// The FMU model: parameters, current time and the grasp state at that time.
#[derive(Debug, Clone, Default)]
pub struct TumblingTarget {
    params: TumbleParams,
    out: GraspState,
}

const PARAMS: &[&str] = &["tumble.axis", "tumble.rate", "spin.axis", "spin.rate", "center", "graspOffset"];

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
            .depends_on(PARAMS)
            .describe("Grasp point position in the inertial frame"),
        Var::real("grasp.orientation", |m: &M, i| m.out.orientation[i])
            .output()
            .array(4)
            .depends_on(PARAMS)
            .describe("Grasp frame attitude, unit quaternion (w, x, y, z), inertial frame"),
        Var::real("grasp.velocity", |m: &M, i| m.out.velocity[i])
            .output()
            .array(3)
            .unit("m/s")
            .depends_on(PARAMS)
            .describe("Grasp point linear velocity in the inertial frame"),
        Var::real("grasp.angularVelocity", |m: &M, i| m.out.angular_velocity[i])
            .output()
            .array(3)
            .unit("rad/s")
            .depends_on(PARAMS)
            .describe("Grasp frame angular velocity in the inertial frame"),
        Var::real("grasp.acceleration", |m: &M, i| m.out.acceleration[i])
            .output()
            .array(3)
            .unit("m/s2")
            .depends_on(PARAMS)
            .describe("Grasp point linear acceleration in the inertial frame"),
        Var::real("grasp.angularAcceleration", |m: &M, i| m.out.angular_acceleration[i])
            .output()
            .array(3)
            .unit("rad/s2")
            .depends_on(PARAMS)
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

    fn save_state(&self, out: &mut StateWriter) {
        let p = &self.params;
        out.f64s(&p.tumble_axis);
        out.f64(p.tumble_rate);
        out.f64s(&p.spin_axis);
        out.f64(p.spin_rate);
        out.f64s(&p.center);
        out.f64s(&p.grasp_offset);
        // outputs are a function of the parameters and the layer's time, but saving them keeps
        // a restored instance bit-identical even before its next step
        let o = &self.out;
        for a in [
            &o.position[..],
            &o.orientation,
            &o.velocity,
            &o.angular_velocity,
            &o.acceleration,
            &o.angular_acceleration,
        ] {
            out.f64s(a);
        }
    }

    fn load_state(&mut self, input: &mut StateReader<'_>) -> Result<(), ModelError> {
        let e = ModelError::Error;
        let mut s = TumblingTarget::default();
        let p = &mut s.params;
        input.f64s_into(&mut p.tumble_axis).map_err(e)?;
        p.tumble_rate = input.f64().map_err(e)?;
        input.f64s_into(&mut p.spin_axis).map_err(e)?;
        p.spin_rate = input.f64().map_err(e)?;
        input.f64s_into(&mut p.center).map_err(e)?;
        input.f64s_into(&mut p.grasp_offset).map_err(e)?;
        let o = &mut s.out;
        for a in [
            &mut o.position[..],
            &mut o.orientation,
            &mut o.velocity,
            &mut o.angular_velocity,
            &mut o.acceleration,
            &mut o.angular_acceleration,
        ] {
            input.f64s_into(a).map_err(e)?;
        }
        *self = s;
        Ok(())
    }
}
