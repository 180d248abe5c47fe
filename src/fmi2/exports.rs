#![allow(non_snake_case)]
//! The exported FMI 2.0 Co-Simulation functions: one line each, into `super::guard`.
//!
//! Names and types are those of the official headers (`fmi2Functions.h`, via `fmi-sys`);
//! the `const` block at the end assigns every function to its official `fmi2XxxTYPE`, so a
//! signature mismatch does not compile. cbindgen writes a C header of this file, which the C
//! ABI test compiles together with the official headers.

use std::ffi::c_char;

use fmi_sys::fmi2 as sys;
use fmi_sys::fmi2::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status,
    fmi2StatusKind, fmi2String, fmi2Type, fmi2ValueReference,
};

use super::guard as g;

/// Returns "default".
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    g::get_types_platform()
}

/// Returns "2.0".
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    g::get_version()
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe { g::set_debug_logging(c, loggingOn, nCategories, categories) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    unsafe { g::instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible, loggingOn) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    unsafe { g::free_instance(c) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    unsafe { g::setup_experiment(c, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { g::enter_initialization_mode(c) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { g::exit_initialization_mode(c) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe { g::terminate(c) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe { g::reset(c) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { g::get_real(c, vr, nvr, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { g::get_integer(c, vr, nvr, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe { g::get_boolean(c, vr, nvr, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe { g::get_string(c, vr, nvr, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe { g::set_real(c, vr, nvr, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe { g::set_integer(c, vr, nvr, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe { g::set_boolean(c, vr, nvr, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe { g::set_string(c, vr, nvr, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { g::get_fmu_state(c, FMUstate) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe { g::set_fmu_state(c, FMUstate) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { g::free_fmu_state(c, FMUstate) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe { g::serialized_size(c, FMUstate, size) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe { g::serialize_fmu_state(c, FMUstate, serializedState, size) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { g::deserialize_fmu_state(c, serializedState, size, FMUstate) }
}

/// Not provided: answers fmi2Error (providesDirectionalDerivative="false").
///
/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown);
    unsafe { g::unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\"") }
}

/// Not provided: answers fmi2Error (canInterpolateInputs="false").
///
/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    unsafe { g::unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\"") }
}

/// Not provided: answers fmi2Error (maxOutputDerivativeOrder="0").
///
/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    unsafe { g::unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"") }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe { g::do_step(c, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsafe { g::cancel_step(c) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    unsafe { g::get_status(c, s, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    unsafe { g::get_real_status(c, s, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { g::get_integer_status(c, s, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe { g::get_boolean_status(c, s, value) }
}

/// # Safety
/// FMI 2.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe { g::get_string_status(c, s, value) }
}

// Every export has exactly the type of the official header's fmi2XxxTYPE.
const _: () = {
    let _: sys::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    let _: sys::fmi2GetVersionTYPE = Some(fmi2GetVersion);
    let _: sys::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    let _: sys::fmi2InstantiateTYPE = Some(fmi2Instantiate);
    let _: sys::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    let _: sys::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    let _: sys::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    let _: sys::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    let _: sys::fmi2TerminateTYPE = Some(fmi2Terminate);
    let _: sys::fmi2ResetTYPE = Some(fmi2Reset);
    let _: sys::fmi2GetRealTYPE = Some(fmi2GetReal);
    let _: sys::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    let _: sys::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    let _: sys::fmi2GetStringTYPE = Some(fmi2GetString);
    let _: sys::fmi2SetRealTYPE = Some(fmi2SetReal);
    let _: sys::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    let _: sys::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    let _: sys::fmi2SetStringTYPE = Some(fmi2SetString);
    let _: sys::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    let _: sys::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    let _: sys::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    let _: sys::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    let _: sys::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    let _: sys::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    let _: sys::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    let _: sys::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    let _: sys::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    let _: sys::fmi2DoStepTYPE = Some(fmi2DoStep);
    let _: sys::fmi2CancelStepTYPE = Some(fmi2CancelStep);
    let _: sys::fmi2GetStatusTYPE = Some(fmi2GetStatus);
    let _: sys::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    let _: sys::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    let _: sys::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    let _: sys::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
};
