//! Saving and restoring the emulator's dynamic state (the one state format of `crate::codec`).

use super::{BaseEmulator, EmulatorState};
use crate::codec::{StateReader, StateWriter};
use crate::dynamics::motion::{read_motion, write_motion};
use crate::error::{Error, Result};
use crate::robot::VectorJ;
use crate::sampling::ClockState;

impl BaseEmulator {
    /// Appends the dynamic state.
    pub fn save(&self, w: &mut StateWriter) {
        let s = &self.state;
        let ClockState { grid_index, time, sampled_index } = s.clock.saved();
        w.u64(grid_index);
        w.f64(time);
        w.u64(sampled_index);
        w.f64s(s.sampled_q.as_slice());
        w.f64s(s.sampled_q_dot.as_slice());
        w.f64s(s.previous_q_dot.as_slice());
        write_motion(w, &s.command);
        write_motion(w, &s.robot);
        w.u64(s.head as u64);
        w.u64(self.delay_line.len() as u64);
        self.delay_line.iter().for_each(|m| write_motion(w, m));
    }

    /// Restores what [`BaseEmulator::save`] wrote into an emulator built with the same
    /// parameters. Everything is checked (the bytes may be forged); on error nothing changes.
    pub fn load(&mut self, r: &mut StateReader<'_>) -> Result<()> {
        let bad = |m: String| Error::Snapshot(m);
        let grid_index = r.u64().map_err(bad)?;
        let time = r.f64().map_err(bad)?;
        let sampled_index = r.u64().map_err(bad)?;
        let (mut sampled_q, mut sampled_q_dot, mut previous_q_dot) =
            (VectorJ::zeros(), VectorJ::zeros(), VectorJ::zeros());
        r.f64s_into(sampled_q.as_mut_slice()).map_err(bad)?;
        r.f64s_into(sampled_q_dot.as_mut_slice()).map_err(bad)?;
        r.f64s_into(previous_q_dot.as_mut_slice()).map_err(bad)?;
        if !sampled_q.iter().chain(sampled_q_dot.iter()).chain(previous_q_dot.iter()).all(|v| v.is_finite()) {
            return Err(bad("the sampled joint values are not finite".into()));
        }
        let command = read_motion(r)?;
        let robot = read_motion(r)?;
        let head = r.u64().map_err(bad)? as usize;
        let n = r.u64().map_err(bad)? as usize;
        if n != self.delay_line.len() || head >= n {
            return Err(bad(format!(
                "delay line of {n} samples (head {head}) does not match the emulating robot's delay ({} samples)",
                self.delay_line.len()
            )));
        }
        let mut line = self.delay_line.clone();
        for m in line.iter_mut() {
            *m = read_motion(r)?;
        }
        let clock = self.state.clock.restored(ClockState { grid_index, time, sampled_index })?;
        self.state = EmulatorState { clock, sampled_q, sampled_q_dot, previous_q_dot, command, robot, head };
        self.delay_line.copy_from_slice(&line);
        Ok(())
    }
}
