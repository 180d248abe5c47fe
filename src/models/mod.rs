//! The models this shared library exports. `fmi2Instantiate` picks one by the GUID of its
//! modelDescription.xml; `fmu-build` writes one .fmu per entry (same binary, renamed to the
//! model's identifier), and a test checks each checked-in modelDescription.xml.
//!
//! Adding a model is one line here (plus the model's own file implementing `FmuModel`).

use crate::fmu::ModelEntry;
use crate::robot::arm::ARM;

mod attitude_control_fmu;
mod base_emulator_fmu;
mod joint_units;
mod loop_model;
mod names;
mod outputs;
mod servicer;
mod tumbling_target_fmu;

pub use attitude_control_fmu::AttitudeControlFmu;
pub use base_emulator_fmu::BaseEmulatorFmu;
pub use servicer::{input_table, parameter_table, ServicerFmu};
pub use tumbling_target_fmu::TumblingTarget;

/// Every exported model.
pub static MODELS: &[ModelEntry] = &[
    ModelEntry::of::<ServicerFmu>(ARM.model_name, &[ARM.urdf_file], "modelDescription/modelDescription.xml"),
    ModelEntry::of::<TumblingTarget>("TumblingTarget", &[], "modelDescription/TumblingTarget/modelDescription.xml"),
    ModelEntry::of::<BaseEmulatorFmu>(
        "BaseEmulator",
        &[ARM.urdf_file],
        "modelDescription/BaseEmulator/modelDescription.xml",
    ),
    ModelEntry::of::<AttitudeControlFmu>(
        "AttitudeControl",
        &[],
        "modelDescription/AttitudeControl/modelDescription.xml",
    ),
];
