//! `fmi2Get*` and `fmi2Set*`: value-reference, type, causality/variability, range and
//! finiteness checks, then the values through the model's accessors.

use std::sync::Arc;

use super::states::{FmiState as S, GET, SET};
use super::{err, FmiResult, Instance};
use crate::fmu::model::ModelError;
use crate::fmu::variables::{Causality, Initial, ScalarVariable, Value, VarType, VarValue, Variability};

fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u', 'A', 'E', 'I', 'O', 'U']) {
        "an"
    } else {
        "a"
    }
}

impl Instance {
    /// The scalar behind `vr`, checked against the expected type.
    pub(super) fn scalar(&self, vr: u32, ty: VarType) -> FmiResult<(usize, &ScalarVariable)> {
        let meta = &*self.meta;
        match meta.by_vr(vr) {
            None => err(format!(
                "unknown value reference {vr}: {} has value references 0..{}",
                meta.info.name,
                meta.variables.len().saturating_sub(1)
            )),
            Some(v) if v.var_type != ty => err(format!(
                "value reference {vr} is `{}`, {} {}, not {} {}",
                v.name,
                article(v.var_type.as_str()),
                v.var_type.as_str(),
                article(ty.as_str()),
                ty.as_str()
            )),
            Some(v) => Ok((vr as usize, v)),
        }
    }

    pub(super) fn ensure_outputs(&mut self) -> FmiResult {
        if self.dirty && self.state != S::Error {
            let t = self.time;
            self.model.update_outputs(t, &self.logger)?;
            self.dirty = false;
        }
        Ok(())
    }

    fn check_lengths(nvr: usize, nvalues: usize) -> FmiResult {
        if nvr != nvalues {
            return err(format!("{nvr} value references but {nvalues} values"));
        }
        Ok(())
    }

    /// The typed getters: length, state and value-reference checks, then `get` per scalar.
    fn get_scalars<T: VarValue>(&mut self, function: &str, ty: VarType, vrs: &[u32], out: &mut [T]) -> FmiResult {
        self.call(function, GET, |s| {
            Self::check_lengths(vrs.len(), out.len())?;
            s.ensure_outputs()?;
            for (vr, o) in vrs.iter().zip(out.iter_mut()) {
                let (i, _) = s.scalar(*vr, ty)?;
                *o = s
                    .model
                    .get(i)
                    .as_ref()
                    .and_then(T::from_value)
                    .ok_or_else(|| ModelError::Fatal(format!("no {} getter for {vr} (table bug)", ty.as_str())))?;
            }
            Ok(())
        })
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        self.get_scalars("fmi2GetReal", VarType::Real, vrs, out)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        self.get_scalars("fmi2GetInteger", VarType::Integer, vrs, out)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> FmiResult {
        self.get_scalars("fmi2GetBoolean", VarType::Boolean, vrs, out)
    }

    /// Strings are appended to `out` (one per value reference).
    pub fn get_string(&mut self, vrs: &[u32], out: &mut Vec<String>) -> FmiResult {
        out.clear();
        let mut values = vec![String::new(); vrs.len()];
        self.get_scalars("fmi2GetString", VarType::String, vrs, &mut values)?;
        *out = values;
        Ok(())
    }

    /// May `v` be set in the current state? (FMI 2.0 §4.2.4, fmi2SetXXX rows.)
    pub(super) fn check_settable(&self, v: &ScalarVariable) -> FmiResult {
        let kind = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            c => {
                return err(format!(
                    "`{}` is {} {}; only parameters and inputs can be set",
                    v.name,
                    article(c.as_str()),
                    c.as_str()
                ));
            }
        };
        let ok = match (self.state, v.causality) {
            (S::Instantiated, _) => true,
            (S::InitializationMode, Causality::Input) => true,
            (S::InitializationMode, _) => v.initial == Some(Initial::Exact),
            (S::StepComplete, Causality::Input) => true,
            (S::StepComplete, _) => v.variability == Variability::Tunable,
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            err(format!(
                "{kind} `{}` is {}: it can be set before fmi2ExitInitializationMode only, the instance is in state {}",
                v.name,
                v.variability.as_str(),
                self.state
            ))
        }
    }

    /// The setters: every check (state, causality, type, finiteness, range) before any value
    /// is written; then the values through the model's setters. A setter that still refuses a
    /// value gets every value of the call written before it back, so a rejected call changes
    /// nothing.
    fn set_values(&mut self, function: &str, ty: VarType, vrs: &[u32], values: Vec<Value>) -> FmiResult {
        self.call(function, SET, |s| s.set_checked(ty, vrs, &values))
    }

    /// The body of [`Instance::set_values`] (state already checked), for FMI 3.0's setters too.
    pub(super) fn set_checked(&mut self, ty: VarType, vrs: &[u32], values: &[Value]) -> FmiResult {
        {
            let s = self;
            for vr in vrs {
                let (_, v) = s.scalar(*vr, ty)?;
                s.check_settable(v)?;
            }
            for (vr, x) in vrs.iter().zip(values) {
                let v = &s.meta.variables[*vr as usize];
                v.check(x).map_err(|e| ModelError::Error(format!("{e} (value reference {vr})")))?;
            }
            let meta = Arc::clone(&s.meta);
            let mut written: Vec<(usize, Value)> = Vec::with_capacity(vrs.len());
            for (vr, x) in vrs.iter().zip(values) {
                let i = *vr as usize;
                let old = s.model.get(i);
                match s.model.set(i, x) {
                    Some(Ok(())) => written.extend(old.map(|o| (i, o))),
                    refused => {
                        for (j, o) in written.iter().rev() {
                            let _ = s.model.set(*j, o);
                        }
                        return Err(match refused {
                            Some(Err(e)) => ModelError::Error(format!("`{}`: {e}", meta.variables[i].name)),
                            _ => ModelError::Fatal(format!("`{}` has no setter (table bug)", meta.variables[i].name)),
                        });
                    }
                }
            }
            s.dirty = true;
            Ok(())
        }
    }

    fn set_typed<T: VarValue + Clone>(&mut self, function: &str, vrs: &[u32], values: &[T]) -> FmiResult {
        if vrs.len() != values.len() {
            let e = ModelError::Error(format!("{} value references but {} values", vrs.len(), values.len()));
            return Err(self.fail(function, e));
        }
        self.set_values(function, T::TYPE, vrs, values.iter().cloned().map(T::into_value).collect())
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        self.set_typed("fmi2SetReal", vrs, values)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        self.set_typed("fmi2SetInteger", vrs, values)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> FmiResult {
        self.set_typed("fmi2SetBoolean", vrs, values)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> FmiResult {
        let owned: Vec<String> = values.iter().map(|v| v.to_string()).collect();
        self.set_typed("fmi2SetString", vrs, &owned)
    }
}
