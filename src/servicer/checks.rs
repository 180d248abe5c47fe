//! The checks of the inputs that the next samples will use.

use nalgebra::{Vector3, Vector6};

use super::*;
use crate::control::ControlLaw;
use crate::error::{Error, Result};
use crate::plant::BaseMode;

impl Servicer {
    /// Checks the inputs that the next samples will use.
    pub(super) fn check_inputs(&self) -> Result<()> {
        let finite = |input: Input, v: &[f64]| {
            v.iter().enumerate().try_for_each(|(i, &value)| {
                if value.is_finite() {
                    Ok(())
                } else {
                    Err(Error::non_finite_input(input, i + 1, value))
                }
            })
        };
        finite(Input::FlangeWrench, self.inputs.fe.as_slice())?;
        finite(Input::ActuationForce, &self.inputs.actuation.as_slice()[..3])?;
        finite(Input::ActuationTorque, &self.inputs.actuation.as_slice()[3..])?;
        if self.state.grasped && !self.inputs.grasp {
            return Err(Error::invalid(
                Input::Grasp,
                "false",
                "the target is grasped: releasing it is not supported (docs/model.md section 11)",
            ));
        }
        match self.params.base {
            BaseMode::Prescribed if self.inputs.actuation != Vector6::zeros() => {
                let input = if self.inputs.actuation.fixed_rows::<3>(0) != Vector3::zeros() {
                    Input::ActuationForce
                } else {
                    Input::ActuationTorque
                };
                return Err(Error::invalid(
                    input,
                    "a non-zero value",
                    "with a prescribed base the base follows the baseMotion.* inputs: it takes no actuation",
                ));
            }
            BaseMode::Prescribed if self.grasp_pending() => {
                return Err(Error::invalid(
                    Input::Grasp,
                    "true",
                    "a grasp needs a free-floating base: with a prescribed base the emulating robot's loads are not \
                     modelled",
                ));
            }
            BaseMode::Prescribed | BaseMode::FreeFloating => {}
        }
        if self.grasp_pending() {
            finite(Input::TargetVelocity, &self.inputs.target.velocity)?;
            finite(Input::TargetAngularVelocity, &self.inputs.target.angular_velocity)?;
        }
        match self.params.control_law() {
            ControlLaw::External => finite(Input::MotorTorqueCommand, self.inputs.tau_command.as_slice())?,
            ControlLaw::JacobianTranspose(_) | ControlLaw::InverseDynamics(_) => {}
        }
        match self.params.trajectory {
            TrajectoryMode::Inputs => self.inputs.target.to_motion(&TARGET_INPUTS).map(|_| ())?,
            TrajectoryMode::BuiltIn => {}
        }
        match self.params.base {
            BaseMode::Prescribed => self.inputs.base_motion.to_motion(&BASE_MOTION_INPUTS).map(|_| ())?,
            BaseMode::FreeFloating => {}
        }
        Ok(())
    }
}
