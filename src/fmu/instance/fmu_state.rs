//! FMU states: get, set, free, serialize and deserialize, with the layout of a saved state and
//! its checked restore.

use std::sync::Arc;

use super::states::{FmiState, FmiState as S, FREE_LIKE};
use super::{err, FmiResult, Instance};
use crate::fmu::log::NullLog;
use crate::fmu::model::{ModelError, RestoreContext};
use crate::fmu::state::{self, StateReader, StateWriter};

/// A saved FMU state (`fmi2FMUstate` points at one of these; only the instance dereferences it).
#[derive(Debug)]
pub struct Snapshot {
    bytes: Vec<u8>,
}

/// An opaque handle of a [`Snapshot`] owned by an instance (its address).
pub type StateHandle = usize;

impl Instance {
    /// The FMI states a saved state may hold (a state saved in `Error` records the state before
    /// the failing call, see [`Instance::fail`]).
    const RESTORABLE: &'static [FmiState] =
        &[S::Instantiated, S::InitializationMode, S::StepComplete, S::StepFailed, S::Terminated];

    /// Layout of the payload: the FMI state and times, then the value of every parameter and
    /// input in value-reference order (each in its type's layout), then the model's part.
    fn serialize_now(&self) -> Vec<u8> {
        let mut w = StateWriter::new();
        let st = if matches!(self.state, S::Error | S::Fatal) { self.before_error } else { self.state };
        w.u8(st.to_byte());
        w.f64(self.time);
        w.f64(self.start_time);
        w.bool(self.stop_time.is_some());
        w.f64(self.stop_time.unwrap_or(0.0));
        w.f64(self.last_successful_time);
        for (i, v) in self.meta.variables.iter().enumerate() {
            if v.settable {
                // A settable scalar always has a getter: `None` cannot happen for a valid table.
                if let Some(value) = self.model.get(i) {
                    state::write_value(&mut w, &value);
                }
            }
        }
        self.model.save_state(&mut w);
        state::seal(&self.meta.guid, &w.into_bytes())
    }

    /// Restores a state into a fresh model: the saved values go through the checks of
    /// `fmi2Set*` (type, finiteness, range, the model's own setter), the model checks its part,
    /// and only a state that passes everything replaces the current one. On error nothing changed.
    fn restore(&mut self, bytes: &[u8]) -> FmiResult {
        let payload = state::open(&self.meta.guid, bytes).map_err(ModelError::Error)?;
        let mut r = StateReader::new(payload);
        let e = |m: String| ModelError::Error(format!("saved FMU state: {m}"));
        let byte = r.u8().map_err(e)?;
        let st = FmiState::from_byte(byte).filter(|st| Self::RESTORABLE.contains(st)).ok_or_else(|| {
            e(format!("FMI state {byte} cannot be restored (expected one of {:?})", Self::RESTORABLE))
        })?;
        let time = r.f64().map_err(e)?;
        let start_time = r.f64().map_err(e)?;
        let has_stop = r.bool().map_err(e)?;
        let stop = r.f64().map_err(e)?;
        let last = r.f64().map_err(e)?;
        if !(time.is_finite() && start_time.is_finite() && last.is_finite() && stop.is_finite()) {
            return Err(e(format!(
                "times must be finite, found time {time}, start {start_time}, last successful {last}, stop {stop}"
            )));
        }
        if !(start_time <= time && start_time <= last && last <= time) || (has_stop && stop < time) {
            return Err(e(format!(
                "times out of order: start {start_time} <= last successful {last} <= time {time} <= stop {} expected",
                if has_stop { stop.to_string() } else { "none".to_string() }
            )));
        }
        if st == S::Instantiated && time != start_time {
            return Err(e(format!("an instantiated state is at its start time {start_time}, found {time}")));
        }
        let log = NullLog;
        let mut model = self.recreate(Some(&*self.model), &log)?;
        let meta = Arc::clone(&self.meta);
        for (i, v) in meta.variables.iter().enumerate().filter(|(_, v)| v.settable) {
            let value = state::read_value(&mut r, v.var_type).map_err(e)?;
            v.check(&value).map_err(e)?;
            match model.set(i, &value) {
                Some(Ok(())) => {}
                Some(Err(m)) => return Err(e(format!("`{}`: {m}", v.name))),
                None => return Err(ModelError::Fatal(format!("`{}` has no setter (table bug)", v.name))),
            }
        }
        let initialized = matches!(st, S::StepComplete | S::StepFailed | S::Terminated);
        let ctx = RestoreContext { initialized, time, start_time, log: &log };
        model.load_state(&mut r, &ctx).map_err(|x| e(x.message().to_string()))?;
        r.finish().map_err(e)?;
        if initialized {
            self.time_tolerance(time.abs())?;
        }
        self.model = model;
        self.state = st;
        self.before_error = st;
        self.time = time;
        self.start_time = start_time;
        self.stop_time = has_stop.then_some(stop);
        self.last_successful_time = last;
        self.dirty = true;
        Ok(())
    }

    fn snapshot(&self, handle: StateHandle) -> FmiResult<&Snapshot> {
        self.snapshots.get(&handle).map(|b| &**b).ok_or_else(|| {
            ModelError::Error(format!("FMU state {handle:#x} was not created by this instance or was freed"))
        })
    }

    /// `fmi2GetFMUstate`: overwrite `existing` (one of ours) or create a new state.
    pub fn get_fmu_state(&mut self, existing: Option<StateHandle>) -> FmiResult<StateHandle> {
        self.call("fmi2GetFMUstate", FREE_LIKE, |s| {
            let bytes = s.serialize_now();
            match existing {
                Some(h) => {
                    let snap = s.snapshots.get_mut(&h).ok_or_else(|| {
                        ModelError::Error(format!("FMU state {h:#x} was not created by this instance or was freed"))
                    })?;
                    snap.bytes = bytes;
                    Ok(h)
                }
                None => Ok(s.insert_snapshot(bytes)),
            }
        })
    }

    fn insert_snapshot(&mut self, bytes: Vec<u8>) -> StateHandle {
        let b = Box::new(Snapshot { bytes });
        let h = &*b as *const Snapshot as usize;
        self.snapshots.insert(h, b);
        h
    }

    pub fn set_fmu_state(&mut self, handle: StateHandle) -> FmiResult {
        self.call("fmi2SetFMUstate", FREE_LIKE, |s| {
            let bytes = s.snapshot(handle)?.bytes.clone();
            s.restore(&bytes)?;
            s.event(&format!("FMU state restored at t = {}", s.time));
            Ok(())
        })
    }

    pub fn free_fmu_state(&mut self, handle: StateHandle) -> FmiResult {
        self.call("fmi2FreeFMUstate", FREE_LIKE, |s| {
            s.snapshots.remove(&handle).map(|_| ()).ok_or_else(|| {
                ModelError::Error(format!(
                    "FMU state {handle:#x} was not created by this instance or was already freed"
                ))
            })
        })
    }

    pub fn serialized_size(&mut self, handle: StateHandle) -> FmiResult<usize> {
        self.call("fmi2SerializedFMUstateSize", FREE_LIKE, |s| Ok(s.snapshot(handle)?.bytes.len()))
    }

    pub fn serialize_fmu_state(&mut self, handle: StateHandle, out: &mut [u8]) -> FmiResult {
        self.call("fmi2SerializeFMUstate", FREE_LIKE, |s| {
            let b = &s.snapshot(handle)?.bytes;
            if out.len() != b.len() {
                return err(format!(
                    "buffer size must be fmi2SerializedFMUstateSize = {} bytes, received {}",
                    b.len(),
                    out.len()
                ));
            }
            out.copy_from_slice(b);
            Ok(())
        })
    }

    /// `fmi2DeSerializeFMUstate`: check the envelope and keep the bytes as a new state.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], existing: Option<StateHandle>) -> FmiResult<StateHandle> {
        self.call("fmi2DeSerializeFMUstate", FREE_LIKE, |s| {
            state::open(&s.meta.guid, bytes).map_err(ModelError::Error)?;
            match existing {
                Some(h) => {
                    let snap = s.snapshots.get_mut(&h).ok_or_else(|| {
                        ModelError::Error(format!("FMU state {h:#x} was not created by this instance or was freed"))
                    })?;
                    snap.bytes = bytes.to_vec();
                    Ok(h)
                }
                None => Ok(s.insert_snapshot(bytes.to_vec())),
            }
        })
    }

    /// Number of live FMU states (freed with the instance).
    pub fn live_states(&self) -> usize {
        self.snapshots.len()
    }
}
