//! What an FMI 3.0 instance adds to the shared one: getters and setters by FMI 3.0 value
//! reference (an array variable is one value reference for all its elements, and `nValues` must
//! be the sum of their sizes, FMI 3.0 §2.2.6.1), the independent variable `time`, the outputs of
//! `fmi3DoStep`, and the FMI 3.0 names of the functions in messages. The checks of every value
//! are the FMI 2.0 ones ([`Instance::set_checked`]): a value FMI 2.0 refuses, FMI 3.0 refuses the
//! same way (docs/model.md §6).

use std::borrow::Cow;

use super::states::{FmiState as S, GET, SET};
use super::{err, FmiResult, Instance};
use crate::fmu::fmi3_layout::{Fmi3Layout, Fmi3Ref, TIME_VR};
use crate::fmu::model::ModelError;
use crate::fmu::variables::{FmiVersion, Value, VarType};

/// The FMI 2.0 names the shared code writes, and their FMI 3.0 counterparts (most specific
/// first: the replacements are applied in order to an error text of an FMI 3.0 instance).
const RENAMES: &[(&str, &str)] = &[
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2GetRealStatus", "fmi3DoStep"),
    ("fmi2GetBooleanStatus", "fmi3DoStep"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("FMUstate", "FMUState"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt64"),
    ("fmi2SetInteger", "fmi3SetInt64"),
    ("fmi2", "fmi3"),
];

/// What `fmi3DoStep` reports besides its status.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// Always false: the FMU has no event mode (`hasEventMode="false"`).
    pub event_handling_needed: bool,
    /// The FMU asks to end the simulation: after a step it had to discard, as FMI 2.0's
    /// `fmi2Terminated` status says.
    pub terminate_simulation: bool,
    /// Always false: `mightReturnEarlyFromDoStep="false"`.
    pub early_return: bool,
    /// The time the instance stands at (the end of the step, or its start after a discard).
    pub last_successful_time: f64,
}

impl Instance {
    /// An error text in the names of this instance's FMI version.
    pub(super) fn spell<'a>(&self, text: &'a str) -> Cow<'a, str> {
        if self.version == FmiVersion::Fmi2 || !text.contains("fmi2") && !text.contains("FMUstate") {
            return Cow::Borrowed(text);
        }
        let mut s = text.to_string();
        for (from, to) in RENAMES {
            s = s.replace(from, to);
        }
        Cow::Owned(s)
    }

    fn layout(&self) -> FmiResult<&Fmi3Layout> {
        match &self.fmi3 {
            Some(d) => Ok(&d.layout),
            None => Err(ModelError::Fatal("an FMI 3.0 function on an FMI 2.0 instance (C layer bug)".into())),
        }
    }

    /// Checks `vrs` (each an FMI 3.0 value reference of type `ty`) and returns the number of
    /// values they stand for, which must be `n_values`.
    fn count3(&self, ty: VarType, vrs: &[u32], n_values: usize) -> FmiResult<usize> {
        let layout = self.layout()?;
        let mut total = 0usize;
        for &vr in vrs {
            let n = match layout.lookup(vr) {
                Some(Fmi3Ref::Time) if ty == VarType::Real => 1,
                Some(Fmi3Ref::Time) => {
                    return err(format!(
                        "value reference {vr} is `time`, a {}, not {}",
                        VarType::Real.name_in(FmiVersion::Fmi3),
                        ty.name_in(FmiVersion::Fmi3)
                    ))
                }
                Some(Fmi3Ref::Variable(f)) => {
                    // the type of the variable is the type of its scalars
                    self.scalar(f.vr, ty).map_err(|e| ModelError::Error(self.spell_types(e.message())))?;
                    f.scalars.len()
                }
                None => {
                    return err(format!(
                        "unknown value reference {vr}: not a variable of the FMI 3.0 modelDescription.xml of {} \
                         (an array has the value reference of its first element only)",
                        self.meta.info.name
                    ))
                }
            };
            total += n;
        }
        if total != n_values {
            return err(format!(
                "{} value reference(s) stand for {total} values (arrays count their elements), but nValues = {n_values}",
                vrs.len()
            ));
        }
        Ok(total)
    }

    /// FMI 2.0 type names in a message replaced by the FMI 3.0 ones.
    fn spell_types(&self, text: &str) -> String {
        text.replace("a Real", "a Float64").replace("an Integer", "an Int64").replace(" Real", " Float64")
    }

    /// `fmi3GetFloat64` & co.: every value of `vrs`, arrays element by element, handed to `put`
    /// with its position in the output array.
    pub fn get_values3(
        &mut self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        n_values: usize,
        mut put: impl FnMut(usize, Value),
    ) -> FmiResult {
        self.call(function, GET, |s| {
            s.count3(ty, vrs, n_values)?;
            s.ensure_outputs()?;
            let mut k = 0;
            for &vr in vrs {
                let range = match s.layout()?.lookup(vr) {
                    Some(Fmi3Ref::Variable(f)) => f.scalars.clone(),
                    _ => {
                        put(k, Value::Real(s.time));
                        k += 1;
                        continue;
                    }
                };
                for i in range {
                    let v = s
                        .model
                        .get(i)
                        .ok_or_else(|| ModelError::Fatal(format!("no getter for scalar {i} (table bug)")))?;
                    put(k, v);
                    k += 1;
                }
            }
            Ok(())
        })
    }

    /// `fmi3SetFloat64` & co.: `values` (one per element) set with every FMI 2.0 check, all of
    /// them before any is written.
    pub fn set_values3(&mut self, function: &str, ty: VarType, vrs: &[u32], values: &[Value]) -> FmiResult {
        self.call(function, SET, |s| {
            s.count3(ty, vrs, values.len())?;
            let layout = s.layout()?;
            let mut scalars: Vec<u32> = Vec::with_capacity(values.len());
            for &vr in vrs {
                match layout.lookup(vr) {
                    Some(Fmi3Ref::Variable(f)) => scalars.extend(f.scalars.clone().map(|i| i as u32)),
                    _ => {
                        return err(format!(
                            "`time` (value reference {TIME_VR}) is the independent variable: it cannot be set"
                        ))
                    }
                }
            }
            s.set_checked(ty, &scalars, values).map_err(|e| match e {
                ModelError::Error(m) => ModelError::Error(s.spell_types(&m)),
                e => e,
            })
        })
    }

    /// `fmi3EnterInitializationMode(tolerance, startTime, stopTime)`: FMI 2.0's
    /// `fmi2SetupExperiment` and `fmi2EnterInitializationMode` in one call.
    pub fn enter_initialization_mode3(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> FmiResult {
        self.setup_experiment(tolerance, start, stop)?;
        self.enter_initialization_mode()
    }

    /// `fmi3DoStep`: the step, and what the function reports besides its status (set whatever
    /// the status, so that an importer reading them after a discard reads the truth).
    pub fn do_step3(&mut self, t: f64, h: f64, no_set_state_prior: bool) -> (FmiResult, StepOutcome) {
        let r = self.do_step(t, h, no_set_state_prior);
        let outcome = StepOutcome {
            event_handling_needed: false,
            terminate_simulation: self.state == S::StepFailed,
            early_return: false,
            last_successful_time: self.last_successful_time,
        };
        (r, outcome)
    }

    /// A function of another interface type or of a capability this FMU does not declare
    /// (Model Exchange, Scheduled Execution, clocks, event mode, directional derivatives, …):
    /// fmi3Error with a message saying why.
    pub fn not_applicable(&mut self, function: &str, why: &str) -> FmiResult {
        self.call(function, super::states::ANY_BUT_FATAL, |_| err(format!("not supported: {why}")))
    }

    /// `fmi3GetFloat64`.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        let n = out.len();
        self.get_values3("fmi3GetFloat64", VarType::Real, vrs, n, |k, v| {
            if let (Some(o), Value::Real(x)) = (out.get_mut(k), v) {
                *o = x;
            }
        })
    }

    /// `fmi3GetInt64`: the 32-bit integers of the table (and the enumerations), widened.
    pub fn get_int64(&mut self, vrs: &[u32], out: &mut [i64]) -> FmiResult {
        let n = out.len();
        self.get_values3("fmi3GetInt64", VarType::Integer, vrs, n, |k, v| {
            if let (Some(o), Value::Integer(x)) = (out.get_mut(k), v) {
                *o = i64::from(x);
            }
        })
    }

    /// `fmi3GetBoolean` into bytes: `fmi3Boolean` is C `bool`, one byte, written 0 or 1.
    pub fn get_boolean3(&mut self, vrs: &[u32], out: &mut [u8]) -> FmiResult {
        let n = out.len();
        self.get_values3("fmi3GetBoolean", VarType::Boolean, vrs, n, |k, v| {
            if let (Some(o), Value::Boolean(b)) = (out.get_mut(k), v) {
                *o = u8::from(b);
            }
        })
    }

    /// `fmi3GetString`: the strings, one per element, into `out` (replaced).
    pub fn get_string3(&mut self, vrs: &[u32], n_values: usize, out: &mut Vec<String>) -> FmiResult {
        out.clear();
        out.resize(n_values, String::new());
        self.get_values3("fmi3GetString", VarType::String, vrs, n_values, |k, v| {
            if let (Some(o), Value::String(s)) = (out.get_mut(k), v) {
                *o = s;
            }
        })
    }

    /// `fmi3SetFloat64`.
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        let v: Vec<Value> = values.iter().map(|x| Value::Real(*x)).collect();
        self.set_values3("fmi3SetFloat64", VarType::Real, vrs, &v)
    }

    /// `fmi3SetInt64`: the values must fit the 32-bit integers of the table (every Int64 of this
    /// FMU has a declared range inside them; a value outside is refused like one outside the range).
    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> FmiResult {
        let mut v = Vec::with_capacity(values.len());
        for (k, x) in values.iter().enumerate() {
            match i32::try_from(*x) {
                Ok(i) => v.push(Value::Integer(i)),
                Err(_) => {
                    let e = ModelError::Error(format!(
                        "values[{k}] = {x} is outside the range of every Int64 variable of this FMU (32-bit integers)"
                    ));
                    return Err(self.fail("fmi3SetInt64", e));
                }
            }
        }
        self.set_values3("fmi3SetInt64", VarType::Integer, vrs, &v)
    }

    /// `fmi3SetBoolean` from bytes: any byte other than 0 is true (a C caller may pass any byte
    /// in a `bool`; reading it as bytes keeps that defined).
    pub fn set_boolean3(&mut self, vrs: &[u32], values: &[u8]) -> FmiResult {
        let v: Vec<Value> = values.iter().map(|b| Value::Boolean(*b != 0)).collect();
        self.set_values3("fmi3SetBoolean", VarType::Boolean, vrs, &v)
    }

    /// `fmi3SetString`.
    pub fn set_string3(&mut self, vrs: &[u32], values: &[&str]) -> FmiResult {
        let v: Vec<Value> = values.iter().map(|s| Value::String(s.to_string())).collect();
        self.set_values3("fmi3SetString", VarType::String, vrs, &v)
    }

    /// The getters and setters of a type no variable of this FMU has (Float32, Int8, …, Binary):
    /// nothing to do for zero value references, an error naming the type otherwise.
    pub fn absent_type(&mut self, function: &str, type_name: &str, vrs: &[u32]) -> FmiResult {
        self.call(function, super::states::ANY_BUT_FATAL, |_| match vrs.first() {
            None => Ok(()),
            Some(vr) => err(format!(
                "modelDescription.xml declares no {type_name} variable (value reference {vr}); this FMU has \
                 Float64, Int64 (and Enumeration), Boolean and String variables"
            )),
        })
    }
}
