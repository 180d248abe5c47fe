//! Saving and restoring the closed loop, in the one state format of the FMI layer
//! ([`StateWriter`] / [`StateReader`]): the loop's dynamic part alone (what the FMU saves beside
//! the values of its variables), or a complete snapshot (parameters and inputs from their rows,
//! then the loop) for users of the Rust API.

use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

use super::inputs::input_table;
use super::parameters::parameter_table;
use super::{ControlSample, LoopState, Servicer, ServicerParameters};
use crate::control::trajectory::TargetSample;
use crate::error::{Error, Result};
use crate::fmu::state::{checksum, open, seal, StateReader, StateWriter};
use crate::fmu::variables::Var;
use crate::plant::{PlantState, StateVector};
use crate::robot::{Body, Model, Vector7};
use crate::sampling::{Clock, ClockState};

/// Tag of a standalone snapshot in the envelope of `crate::fmu::state` (in the place of an
/// FMU's GUID: 38 bytes), so the same envelope, length and checksum guard both.
const SNAPSHOT_TAG: &str = "{FreeFloatingServicer-closed-loop-v03}";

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

fn write_target(w: &mut StateWriter, t: &TargetSample) {
    let TargetSample { position, orientation, velocity, angular_velocity, acceleration, angular_acceleration } = t;
    w.f64s(position.as_slice());
    w.f64s(&[orientation.w, orientation.i, orientation.j, orientation.k]);
    for v in [velocity, angular_velocity, acceleration, angular_acceleration] {
        w.f64s(v.as_slice());
    }
}

fn read_target(r: &mut StateReader<'_>) -> Result<TargetSample> {
    let position = read_vec3(r)?;
    let mut q = [0.0; 4];
    r.f64s_into(&mut q).map_err(bad)?;
    let (velocity, angular_velocity) = (read_vec3(r)?, read_vec3(r)?);
    let (acceleration, angular_acceleration) = (read_vec3(r)?, read_vec3(r)?);
    let quaternion = Quaternion::new(q[0], q[1], q[2], q[3]);
    let all = position.iter().chain(&q).chain(velocity.iter()).chain(angular_velocity.iter());
    if !all.chain(acceleration.iter()).chain(angular_acceleration.iter()).all(|v| v.is_finite())
        || (quaternion.norm() - 1.0).abs() > 1e-9
    {
        return Err(bad("the held target is not finite or its orientation is not a unit quaternion"));
    }
    Ok(TargetSample {
        position,
        orientation: UnitQuaternion::new_unchecked(quaternion),
        velocity,
        angular_velocity,
        acceleration,
        angular_acceleration,
    })
}

fn read_vec3(r: &mut StateReader<'_>) -> Result<Vector3<f64>> {
    let mut v = Vector3::zeros();
    r.f64s_into(v.as_mut_slice()).map_err(bad)?;
    Ok(v)
}

/// Writes the values of every row (each in its type's layout).
fn save_values<M: 'static>(rows: &[Var<M>], m: &M, w: &mut StateWriter) {
    for var in rows {
        (0..var.len()).for_each(|i| w.value(&var.value(m, i)));
    }
}

/// Reads what [`save_values`] wrote, through each row's checks (type, finite, range).
fn load_values<M: 'static>(rows: &[Var<M>], m: &mut M, r: &mut StateReader<'_>) -> Result<()> {
    for var in rows {
        for i in 0..var.len() {
            let value = var.value(m, i);
            let read = r.value(value.var_type()).map_err(bad)?;
            var.set_value(m, i, &read).map_err(Error::Declaration)?;
        }
    }
    Ok(())
}

impl Servicer {
    /// Appends the loop's dynamic part: what the parameters and inputs do not determine.
    pub fn save_loop(&self, w: &mut StateWriter) {
        let LoopState {
            grid,
            clock,
            held: ControlSample { torque, target, base_acceleration },
            held_fe,
            warned_singular,
        } = &self.state;
        let ClockState { grid_index, time, sampled_index } = clock.saved();
        w.u64(model_fingerprint(&self.plant.model));
        w.f64s(grid.0.as_slice());
        w.u64(grid_index);
        w.f64(time);
        w.f64s(torque.as_slice());
        write_target(w, target);
        w.f64s(base_acceleration.as_slice());
        w.f64s(held_fe.as_slice());
        w.u64(sampled_index);
        w.bool(*warned_singular);
    }

    /// Restores what [`Servicer::save_loop`] wrote, into a loop built with the same model and
    /// parameters. Everything is checked (the bytes may be forged): the model, finiteness, a
    /// unit base quaternion, a time that lies on this loop's grid. On error nothing changes.
    pub fn load_loop(&mut self, r: &mut StateReader<'_>) -> Result<()> {
        if r.u64().map_err(bad)? != model_fingerprint(&self.plant.model) {
            return Err(bad("it was saved with a different robot model (URDF)"));
        }
        let mut grid = PlantState(StateVector::zeros());
        r.f64s_into(grid.0.as_mut_slice()).map_err(bad)?;
        let grid_index = r.u64().map_err(bad)?;
        let time = r.f64().map_err(bad)?;
        let mut torque = Vector7::zeros();
        r.f64s_into(torque.as_mut_slice()).map_err(bad)?;
        let target = read_target(r)?;
        let mut base_acceleration = Vector6::zeros();
        r.f64s_into(base_acceleration.as_mut_slice()).map_err(bad)?;
        let mut held_fe = Vector6::zeros();
        r.f64s_into(held_fe.as_mut_slice()).map_err(bad)?;
        let sampled_index = r.u64().map_err(bad)?;
        let warned_singular = r.bool().map_err(bad)?;
        let held = ControlSample { torque, target, base_acceleration };
        let clock = self.check_loop_state(&grid, &held, &held_fe, ClockState { grid_index, time, sampled_index })?;
        self.state = LoopState { grid, clock, held, held_fe, warned_singular };
        self.provisional = None;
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

    /// Appends a complete snapshot: parameters and inputs (from their rows), then the loop.
    pub fn save(&self, w: &mut StateWriter) {
        save_values(&parameter_table(), &self.params, w);
        save_values(&input_table(), &self.inputs, w);
        self.save_loop(w);
    }

    /// A loop on `model` from a snapshot written by [`Servicer::save`] (possibly by another
    /// process). Every value goes through the checks of its row; a truncated, corrupted or
    /// foreign snapshot is rejected.
    pub fn load(model: Model, r: &mut StateReader<'_>) -> Result<Servicer> {
        let mut params = ServicerParameters::default();
        load_values(&parameter_table(), &mut params, r)?;
        let mut s = Servicer::new(model, params)?;
        let mut inputs = s.inputs;
        load_values(&input_table(), &mut inputs, r)?;
        s.set_inputs(inputs);
        s.load_loop(r)?;
        Ok(s)
    }

    /// The complete snapshot as bytes, in the envelope of FMU states (length and checksum).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = StateWriter::new();
        self.save(&mut w);
        seal(SNAPSHOT_TAG, &w.into_bytes())
    }

    /// Restores a snapshot written by [`Servicer::to_bytes`] (possibly by another process) on
    /// this loop's model. A truncated, corrupted or foreign byte string is rejected and nothing
    /// changes.
    pub fn restore_bytes(&mut self, bytes: &[u8]) -> Result<()> {
        let payload = open(SNAPSHOT_TAG, bytes).map_err(bad)?;
        let mut r = StateReader::new(payload);
        let mut restored = Servicer::load(self.plant.model.clone(), &mut r)?;
        r.finish().map_err(bad)?;
        restored.messages = std::mem::take(&mut self.messages);
        *self = restored;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_snapshot_tag_fills_the_guid_slot() {
        assert_eq!(super::SNAPSHOT_TAG.len(), 38);
    }
}
