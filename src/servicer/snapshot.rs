//! Saving and restoring the closed loop's dynamic part, in the primitives of the one state
//! format ([`crate::codec`]): what the parameters and inputs do not determine. A complete state
//! (every parameter and input as set, then this part) is the FMU's (`fmi2GetFMUstate`,
//! `fmi2SerializeFMUstate`), which Rust users get from the generic FMU instance.

use nalgebra::Vector6;

use super::{ControlSample, LoopState, Servicer};
use crate::codec::{checksum, StateReader, StateWriter};
use crate::dynamics::motion::{read_motion, write_motion};
use crate::error::{Error, Result};
use crate::plant::{PlantState, StateVector};
use crate::robot::{Body, Model, VectorJ};
use crate::sampling::{Clock, ClockState};

fn bad(reason: impl Into<String>) -> Error {
    Error::Snapshot(reason.into())
}

/// Identifies the robot a state belongs to: a checksum of the model's numbers.
fn model_fingerprint(model: &Model) -> u64 {
    let mut w = StateWriter::new();
    let body = |w: &mut StateWriter, b: &Body| {
        w.f64(b.mass);
        b.com.iter().chain(b.inertia().iter()).for_each(|v| w.f64(*v));
    };
    body(&mut w, &model.base);
    for (j, l) in model.joints.iter().zip(&model.links) {
        j.origin_rotation().iter().chain(j.origin_translation.iter()).chain(j.axis().iter()).for_each(|v| w.f64(*v));
        body(&mut w, l);
    }
    model.flange_rotation.iter().chain(model.flange_translation.iter()).for_each(|v| w.f64(*v));
    checksum(&w.into_bytes())
}

impl Servicer {
    /// Appends the loop's dynamic part: what the parameters and inputs do not determine.
    pub fn save_loop(&self, w: &mut StateWriter) {
        let LoopState {
            grid,
            clock,
            held: ControlSample { torque, commanded, target, base_acceleration },
            held_fe,
            held_actuation,
            warned_singular,
            grasped,
            hold,
            hold_com,
            impulse,
        } = &self.state;
        let ClockState { grid_index, time, sampled_index } = clock.saved();
        w.u64(model_fingerprint(self.arm_model()));
        w.f64s(grid.0.as_slice());
        w.u64(grid_index);
        w.f64(time);
        w.f64s(torque.as_slice());
        write_motion(w, target);
        w.f64s(base_acceleration.as_slice());
        w.f64s(held_fe.as_slice());
        w.u64(sampled_index);
        w.bool(*warned_singular);
        // docs/model.md §11: the capture's part.
        w.f64s(commanded.as_slice());
        w.f64s(held_actuation.as_slice());
        w.bool(*grasped);
        write_motion(w, hold);
        w.f64s(hold_com.as_slice());
        w.f64s(impulse.as_slice());
    }

    /// Restores what [`Servicer::save_loop`] wrote, into a loop built with the same model and
    /// parameters. Everything is checked (the bytes may be forged): the model, finiteness, a
    /// unit base quaternion, a time that lies on this loop's grid. On error nothing changes.
    pub fn load_loop(&mut self, r: &mut StateReader<'_>) -> Result<()> {
        if r.u64().map_err(bad)? != model_fingerprint(self.arm_model()) {
            return Err(bad("it was saved with a different robot model (URDF)"));
        }
        let mut grid = PlantState(StateVector::zeros());
        r.f64s_into(grid.0.as_mut_slice()).map_err(bad)?;
        let grid_index = r.u64().map_err(bad)?;
        let time = r.f64().map_err(bad)?;
        let mut torque = VectorJ::zeros();
        r.f64s_into(torque.as_mut_slice()).map_err(bad)?;
        let target = read_motion(r)?;
        let mut base_acceleration = Vector6::zeros();
        r.f64s_into(base_acceleration.as_mut_slice()).map_err(bad)?;
        let mut held_fe = Vector6::zeros();
        r.f64s_into(held_fe.as_mut_slice()).map_err(bad)?;
        let sampled_index = r.u64().map_err(bad)?;
        let warned_singular = r.bool().map_err(bad)?;
        let mut commanded = VectorJ::zeros();
        r.f64s_into(commanded.as_mut_slice()).map_err(bad)?;
        let mut held_actuation = Vector6::zeros();
        r.f64s_into(held_actuation.as_mut_slice()).map_err(bad)?;
        let grasped = r.bool().map_err(bad)?;
        let hold = read_motion(r)?;
        let mut hold_com = nalgebra::Vector3::zeros();
        r.f64s_into(hold_com.as_mut_slice()).map_err(bad)?;
        let mut impulse = Vector6::zeros();
        r.f64s_into(impulse.as_mut_slice()).map_err(bad)?;
        let held = ControlSample { torque, commanded, target, base_acceleration };
        let finite = commanded
            .iter()
            .chain(held_actuation.iter())
            .chain(hold_com.iter())
            .chain(impulse.iter())
            .all(|v| v.is_finite());
        if !finite {
            return Err(bad("state values are not finite"));
        }
        let clock = self.check_loop_state(&grid, &held, &held_fe, ClockState { grid_index, time, sampled_index })?;
        self.state =
            LoopState { grid, clock, held, held_fe, held_actuation, warned_singular, grasped, hold, hold_com, impulse };
        self.sync_model();
        self.provisional = None;
        self.start = None;
        Ok(())
    }

    /// The loop's clock at the restored numbers `saved`, once the restored values are checked.
    fn check_loop_state(
        &self,
        grid: &PlantState,
        held: &ControlSample,
        held_fe: &Vector6<f64>,
        saved: ClockState,
    ) -> Result<Clock> {
        let finite = grid
            .0
            .iter()
            .chain(held.torque.iter())
            .chain(held_fe.iter())
            .chain(held.base_acceleration.iter())
            .all(|v| v.is_finite());
        if !finite || !saved.time.is_finite() {
            return Err(bad("state values are not finite"));
        }
        let q = grid.0.fixed_rows::<4>(3);
        if (q.norm() - 1.0).abs() > 1e-9 {
            return Err(bad(format!("the base attitude is not a unit quaternion (norm {})", q.norm())));
        }
        self.state.clock.restored(saved)
    }
}
