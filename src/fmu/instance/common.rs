//! The FMI 2.0 common functions of an instance: debug logging, experiment set-up,
//! initialization, terminate and reset.

use super::states::{FmiState as S, ANY_BUT_FATAL, FREE_LIKE, TERMINATE};
use super::{err, FmiResult, Instance};
use crate::fmu::log::{LogCategory, LogLevel, ModelLog};

impl Instance {
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> FmiResult {
        self.call("fmi2SetDebugLogging", ANY_BUT_FATAL, |s| {
            if categories.is_empty() {
                s.logger.set_all(on);
            } else {
                for unknown in s.logger.set_categories(on, categories) {
                    s.logger.log(
                        LogLevel::Warning,
                        LogCategory::Warnings,
                        &format!(
                            "fmi2SetDebugLogging: unknown log category \"{unknown}\" ignored; the categories are {}",
                            LogCategory::ALL.map(|c| c.name()).join(", ")
                        ),
                    );
                }
            }
            Ok(())
        })
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> FmiResult {
        self.call("fmi2SetupExperiment", &[S::Instantiated], |s| {
            if !start.is_finite() {
                return err(format!("startTime must be finite, received {start}"));
            }
            if let Some(t) = tolerance {
                if !(t.is_finite() && t > 0.0) {
                    return err(format!("tolerance must be finite and > 0, received {t}"));
                }
            }
            if let Some(e) = stop {
                if !(e.is_finite() && e >= start) {
                    return err(format!("stopTime must be finite and >= startTime = {start}, received {e}"));
                }
            }
            s.start_time = start;
            s.time = start;
            s.last_successful_time = start;
            s.stop_time = stop;
            let stop = stop.map_or("none".to_string(), |e| e.to_string());
            let tolerance = tolerance.map_or("none".to_string(), |t| format!("{t} (unused: fixed-step model)"));
            s.event(&format!("setup experiment: start {start} s, stop {stop}, tolerance {tolerance}"));
            Ok(())
        })
    }

    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.call("fmi2EnterInitializationMode", &[S::Instantiated], |s| {
            let t = s.time;
            s.model.enter_initialization(t, &s.logger)?;
            s.state = S::InitializationMode;
            s.dirty = true;
            s.event("entered initialization mode");
            Ok(())
        })
    }

    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        self.call("fmi2ExitInitializationMode", &[S::InitializationMode], |s| {
            let t = s.time;
            s.model.exit_initialization(t, &s.logger)?;
            s.state = S::StepComplete;
            s.dirty = false;
            s.event(&format!("exited initialization mode at t = {t}"));
            Ok(())
        })
    }

    pub fn terminate(&mut self) -> FmiResult {
        self.call("fmi2Terminate", TERMINATE, |s| {
            s.state = S::Terminated;
            s.event(&format!("terminated at t = {}", s.time));
            Ok(())
        })
    }

    pub fn reset(&mut self) -> FmiResult {
        self.call("fmi2Reset", FREE_LIKE, |s| {
            // Anew (files are read again: fmi2Reset starts a new run).
            let model = s.recreate(None, &s.logger)?;
            s.model = model;
            s.state = S::Instantiated;
            s.before_error = S::Instantiated;
            s.time = 0.0;
            s.start_time = 0.0;
            s.stop_time = None;
            s.last_successful_time = 0.0;
            s.dirty = true;
            s.event("reset to the state after instantiation");
            Ok(())
        })
    }
}
