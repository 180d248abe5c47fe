#![allow(non_snake_case)]
//! The exported FMI 3.0 functions: one line each, into `super::guard`. Every function of
//! `fmi3Functions.h` is exported, since importers (fmpy among them) bind all of them when they
//! load the library; those of interface types, modes and capabilities this FMU does not declare
//! (Model Exchange, Scheduled Execution, clocks, event and configuration mode, derivatives,
//! variable dependencies, types it has no variable of) answer fmi3Error and log why.
//!
//! Names and types are those of the official headers (`fmi3Functions.h`, via `fmi-sys`); the
//! `const` block at the end assigns every function to its official `fmi3XxxTYPE`, so a
//! signature mismatch does not compile.

use std::ffi::c_char;

use fmi_sys::fmi3 as sys;
use fmi_sys::fmi3::{
    fmi3Binary, fmi3Boolean, fmi3Byte, fmi3ClockUpdateCallback, fmi3FMUState, fmi3Float32, fmi3Float64, fmi3Instance,
    fmi3InstanceEnvironment, fmi3Int16, fmi3Int32, fmi3Int64, fmi3Int8, fmi3IntermediateUpdateCallback,
    fmi3LockPreemptionCallback, fmi3LogMessageCallback, fmi3Status, fmi3String, fmi3UInt16, fmi3UInt32, fmi3UInt64,
    fmi3UInt8, fmi3UnlockPreemptionCallback, fmi3ValueReference,
};

use super::guard as g;
#[allow(clippy::wildcard_imports)]
pub use super::not_provided::*;
use crate::fmu::instance::Instance;

/// Returns "3.0".
#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    g::get_version()
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe { g::set_debug_logging(instance, loggingOn, nCategories, categories) }
}

/// Not provided: returns NULL (Co-Simulation only) and logs why.
#[no_mangle]
pub extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = (instanceName, instantiationToken, resourcePath, visible, loggingOn);
    g::instantiate_other("fmi3InstantiateModelExchange", instanceEnvironment, logMessage)
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let _ = intermediateUpdate; // providesIntermediateUpdate="false": never called
    unsafe {
        g::instantiate(
            instanceName,
            instantiationToken,
            resourcePath,
            g::CoSimulationOptions {
                visible,
                logging_on: loggingOn,
                event_mode_used: eventModeUsed,
                early_return_allowed: earlyReturnAllowed,
                required_intermediate: requiredIntermediateVariables,
                n_required_intermediate: nRequiredIntermediateVariables,
            },
            instanceEnvironment,
            logMessage,
        )
    }
}

/// Not provided: returns NULL (Co-Simulation only) and logs why.
#[no_mangle]
pub extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    g::instantiate_other("fmi3InstantiateScheduledExecution", instanceEnvironment, logMessage)
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    unsafe { g::free_instance(instance) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    unsafe { g::enter_initialization_mode(instance, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    unsafe { g::simple(instance, "fmi3ExitInitializationMode", Instance::exit_initialization_mode) }
}

/// Not provided: answers fmi3Error (the FMU has no event mode (hasEventMode="false")).
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    unsafe { g::not_applicable(instance, "fmi3EnterEventMode", "the FMU has no event mode (hasEventMode=\"false\")") }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    unsafe { g::simple(instance, "fmi3Terminate", Instance::terminate) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    unsafe { g::simple(instance, "fmi3Reset", Instance::reset) }
}

/// No Float32 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetFloat32", "Float32", valueReferences, nValueReferences) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        g::get(instance, "fmi3GetFloat64", valueReferences, nValueReferences, values, nValues, Instance::get_float64)
    }
}

/// No Int8 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetInt8", "Int8", valueReferences, nValueReferences) }
}

/// No UInt8 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetUInt8", "UInt8", valueReferences, nValueReferences) }
}

/// No Int16 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetInt16", "Int16", valueReferences, nValueReferences) }
}

/// No UInt16 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetUInt16", "UInt16", valueReferences, nValueReferences) }
}

/// No Int32 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetInt32", "Int32", valueReferences, nValueReferences) }
}

/// No UInt32 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetUInt32", "UInt32", valueReferences, nValueReferences) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    unsafe { g::get(instance, "fmi3GetInt64", valueReferences, nValueReferences, values, nValues, Instance::get_int64) }
}

/// No UInt64 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetUInt64", "UInt64", valueReferences, nValueReferences) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    unsafe { g::get_boolean(instance, valueReferences, nValueReferences, values, nValues) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    unsafe { g::get_string(instance, valueReferences, nValueReferences, values, nValues) }
}

/// No Binary variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueSizes, values, nValues);
    unsafe { g::absent_type(instance, "fmi3GetBinary", "Binary", valueReferences, nValueReferences) }
}

/// No Float32 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetFloat32", "Float32", valueReferences, nValueReferences) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        g::set(instance, "fmi3SetFloat64", valueReferences, nValueReferences, values, nValues, Instance::set_float64)
    }
}

/// No Int8 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetInt8", "Int8", valueReferences, nValueReferences) }
}

/// No UInt8 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetUInt8", "UInt8", valueReferences, nValueReferences) }
}

/// No Int16 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetInt16", "Int16", valueReferences, nValueReferences) }
}

/// No UInt16 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetUInt16", "UInt16", valueReferences, nValueReferences) }
}

/// No Int32 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetInt32", "Int32", valueReferences, nValueReferences) }
}

/// No UInt32 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetUInt32", "UInt32", valueReferences, nValueReferences) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    unsafe { g::set(instance, "fmi3SetInt64", valueReferences, nValueReferences, values, nValues, Instance::set_int64) }
}

/// No UInt64 variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetUInt64", "UInt64", valueReferences, nValueReferences) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    unsafe { g::set_boolean(instance, valueReferences, nValueReferences, values, nValues) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    unsafe { g::set_string(instance, valueReferences, nValueReferences, values, nValues) }
}

/// No Binary variable: fmi3OK for no value reference, fmi3Error otherwise.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueSizes, values, nValues);
    unsafe { g::absent_type(instance, "fmi3SetBinary", "Binary", valueReferences, nValueReferences) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    unsafe { g::get_fmu_state(instance, FMUState) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    unsafe { g::set_fmu_state(instance, FMUState) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    unsafe { g::free_fmu_state(instance, FMUState) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    unsafe { g::serialized_size(instance, FMUState, size) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    unsafe { g::serialize_fmu_state(instance, FMUState, serializedState, size) }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe { g::deserialize_fmu_state(instance, serializedState, size, FMUState) }
}

/// Not provided: answers fmi3Error (the FMU has no structural parameters (no configuration mode)).
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        g::not_applicable(
            instance,
            "fmi3EnterConfigurationMode",
            "the FMU has no structural parameters (no configuration mode)",
        )
    }
}

/// Not provided: answers fmi3Error (the FMU has no structural parameters (no configuration mode)).
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        g::not_applicable(
            instance,
            "fmi3ExitConfigurationMode",
            "the FMU has no structural parameters (no configuration mode)",
        )
    }
}

/// Not provided: answers fmi3Error (Model Exchange is not implemented (no <ModelExchange>)).
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        g::not_applicable(
            instance,
            "fmi3EvaluateDiscreteStates",
            "Model Exchange is not implemented (no <ModelExchange>)",
        )
    }
}

/// Not provided: answers fmi3Error (Model Exchange is not implemented (no <ModelExchange>)).
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        g::not_applicable(
            instance,
            "fmi3EnterContinuousTimeMode",
            "Model Exchange is not implemented (no <ModelExchange>)",
        )
    }
}

/// Not provided: answers fmi3Error (Model Exchange is not implemented (no <ModelExchange>)).
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    let _ = (time,);
    unsafe { g::not_applicable(instance, "fmi3SetTime", "Model Exchange is not implemented (no <ModelExchange>)") }
}

/// Not provided: answers fmi3Error (the FMU has no event mode: it is in Step Mode after fmi3ExitInitializationMode (hasEventMode="false")).
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        g::not_applicable(
            instance,
            "fmi3EnterStepMode",
            "the FMU has no event mode: it is in Step Mode after fmi3ExitInitializationMode (hasEventMode=\"false\")",
        )
    }
}

/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        g::do_step(
            instance,
            currentCommunicationPoint,
            communicationStepSize,
            noSetFMUStatePriorToCurrentPoint,
            g::StepOut {
                event_handling_needed: eventHandlingNeeded,
                terminate_simulation: terminateSimulation,
                early_return: earlyReturn,
                last_successful_time: lastSuccessfulTime,
            },
        )
    }
}

// Every export has exactly the type of the official header's fmi3XxxTYPE.
const _: () = {
    let _: sys::fmi3GetVersionTYPE = Some(fmi3GetVersion);
    let _: sys::fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);
    let _: sys::fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
    let _: sys::fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
    let _: sys::fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);
    let _: sys::fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
    let _: sys::fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);
    let _: sys::fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
    let _: sys::fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);
    let _: sys::fmi3TerminateTYPE = Some(fmi3Terminate);
    let _: sys::fmi3ResetTYPE = Some(fmi3Reset);
    let _: sys::fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
    let _: sys::fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
    let _: sys::fmi3GetInt8TYPE = Some(fmi3GetInt8);
    let _: sys::fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
    let _: sys::fmi3GetInt16TYPE = Some(fmi3GetInt16);
    let _: sys::fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
    let _: sys::fmi3GetInt32TYPE = Some(fmi3GetInt32);
    let _: sys::fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
    let _: sys::fmi3GetInt64TYPE = Some(fmi3GetInt64);
    let _: sys::fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
    let _: sys::fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
    let _: sys::fmi3GetStringTYPE = Some(fmi3GetString);
    let _: sys::fmi3GetBinaryTYPE = Some(fmi3GetBinary);
    let _: sys::fmi3GetClockTYPE = Some(fmi3GetClock);
    let _: sys::fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
    let _: sys::fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
    let _: sys::fmi3SetInt8TYPE = Some(fmi3SetInt8);
    let _: sys::fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
    let _: sys::fmi3SetInt16TYPE = Some(fmi3SetInt16);
    let _: sys::fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
    let _: sys::fmi3SetInt32TYPE = Some(fmi3SetInt32);
    let _: sys::fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
    let _: sys::fmi3SetInt64TYPE = Some(fmi3SetInt64);
    let _: sys::fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
    let _: sys::fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
    let _: sys::fmi3SetStringTYPE = Some(fmi3SetString);
    let _: sys::fmi3SetBinaryTYPE = Some(fmi3SetBinary);
    let _: sys::fmi3SetClockTYPE = Some(fmi3SetClock);
    let _: sys::fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);
    let _: sys::fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
    let _: sys::fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
    let _: sys::fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
    let _: sys::fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
    let _: sys::fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
    let _: sys::fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
    let _: sys::fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
    let _: sys::fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
    let _: sys::fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);
    let _: sys::fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);
    let _: sys::fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);
    let _: sys::fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
    let _: sys::fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);
    let _: sys::fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);
    let _: sys::fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);
    let _: sys::fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);
    let _: sys::fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);
    let _: sys::fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);
    let _: sys::fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);
    let _: sys::fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);
    let _: sys::fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);
    let _: sys::fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
    let _: sys::fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);
    let _: sys::fmi3SetTimeTYPE = Some(fmi3SetTime);
    let _: sys::fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
    let _: sys::fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);
    let _: sys::fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
    let _: sys::fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
    let _: sys::fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);
    let _: sys::fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
    let _: sys::fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
    let _: sys::fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);
    let _: sys::fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);
    let _: sys::fmi3DoStepTYPE = Some(fmi3DoStep);
    let _: sys::fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
};
