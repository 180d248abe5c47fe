//! Time bookkeeping and stepping: `fmi2DoStep` with its communication-point tolerance, the
//! status functions, and the capabilities that are not implemented.

use super::states::{FmiState as S, GET, GET_OUTPUT_DER, SET_INPUT_DER, STATUS};
use super::{err, FmiResult, Instance};
use crate::fmu::log::{LogCategory, LogLevel, ModelLog};
use crate::fmu::model::ModelError;

/// A communication point may be off the expected time by this many units in the last place
/// (masters compute times as t₀ + n·h or by accumulation; both round within a few ulps).
const TIME_ULPS: f64 = 16.0;
/// ... and by this fraction of the model's time step (or this many seconds for a closed-form
/// model), whichever is larger. A master whose times cannot resolve half a model step is refused.
const TIME_STEP_FRACTION: f64 = 1e-6;
const TIME_ABS: f64 = 1e-12;

impl Instance {
    pub fn do_step(&mut self, t: f64, h: f64, _no_set_state_prior: bool) -> FmiResult {
        self.call("fmi2DoStep", &[S::StepComplete], |s| {
            if !t.is_finite() || !h.is_finite() {
                return err(format!(
                    "currentCommunicationPoint and communicationStepSize must be finite, received {t} and {h}"
                ));
            }
            if h < 0.0 {
                return err(format!("communicationStepSize must be >= 0, received {h}"));
            }
            let tol = s.time_tolerance(t.abs().max((t + h).abs()))?;
            if (t - s.time).abs() > tol {
                return err(format!(
                    "currentCommunicationPoint must be the time reached by the last step, expected {}, received {t} \
                     ({:e} s off; at most {tol:e} s accepted)",
                    s.time,
                    (t - s.time).abs()
                ));
            }
            if let Some(stop) = s.stop_time {
                if t + h > stop + tol {
                    return err(format!("step to {} goes past stopTime = {stop} given in fmi2SetupExperiment", t + h));
                }
            }
            if s.logger.is_enabled(LogCategory::All) {
                s.logger.log(LogLevel::Ok, LogCategory::All, &format!("fmi2DoStep t = {t}, h = {h}"));
            }
            match s.model.do_step(t, h, &s.logger) {
                Ok(()) => {
                    s.time = t + h;
                    s.last_successful_time = s.time;
                    s.dirty = false;
                    Ok(())
                }
                Err(ModelError::Discard(m)) => {
                    s.state = S::StepFailed;
                    Err(ModelError::Discard(m))
                }
                Err(e) => Err(e),
            }
        })
    }

    /// How far a communication point may be off the expected time at magnitude `t`: a few ulps
    /// of `t`, at least a millionth of the model's time step. Refused when doubles at `t` are too
    /// coarse to resolve half a model step (e.g. a start time of 1e15 s, where they are 0.125 s
    /// apart).
    pub(super) fn time_tolerance(&self, t: f64) -> FmiResult<f64> {
        let ulps = TIME_ULPS * f64::EPSILON * t.max(1.0);
        match self.model.time_step() {
            Some(step) if ulps > 0.5 * step => err(format!(
                "at t = {t:e} s doubles are {:e} s apart, too coarse for this model's time step of {step:e} s; \
                 use a start time closer to 0 (the model's clock starts at startTime anyway)",
                ulps / TIME_ULPS
            )),
            Some(step) => Ok(ulps.max(TIME_STEP_FRACTION * step)),
            None => Ok(ulps.max(TIME_ABS)),
        }
    }

    pub fn cancel_step(&mut self) -> FmiResult {
        self.call("fmi2CancelStep", &[S::StepInProgress], |_| {
            err("no asynchronous step to cancel (canRunAsynchronuously=\"false\")".into())
        })
    }

    /// `fmi2GetStatus` / `fmi2GetIntegerStatus` / `fmi2GetStringStatus`: nothing to report,
    /// since fmi2DoStep never returns fmi2Pending. Answers fmi2Discard, as the standard says.
    pub fn status_unavailable(&mut self, function: &str, kind: &str) -> FmiResult {
        self.call(function, STATUS, |_| {
            Err(ModelError::Discard(format!(
                "status {kind} is not available: fmi2DoStep is synchronous and never returns fmi2Pending"
            )))
        })
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&mut self) -> FmiResult<f64> {
        self.call("fmi2GetRealStatus", STATUS, |s| Ok(s.last_successful_time))
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: whether the slave wants the simulation to end
    /// (after a step it had to discard).
    pub fn terminated_status(&mut self) -> FmiResult<bool> {
        self.call("fmi2GetBooleanStatus", STATUS, |s| Ok(s.state == S::StepFailed))
    }

    /// The three functions of unimplemented capabilities; each says which flag tells so.
    pub fn unsupported(&mut self, function: &str, flag: &str) -> FmiResult {
        let states = match function {
            "fmi2SetRealInputDerivatives" => SET_INPUT_DER,
            "fmi2GetRealOutputDerivatives" => GET_OUTPUT_DER,
            _ => GET,
        };
        self.call(function, states, |_| err(format!("not supported: modelDescription.xml declares {flag}")))
    }
}
