//! The FMI 3.0 wrapper between the C ABI and the safe [`Instance`]: the pointer helpers, panic
//! containment and status mapping of the FMI 2.0 ABI (`crate::fmi2::guard`), with FMI 3.0's
//! arguments. `fmi3Boolean` is C `bool` (one byte): arrays of it are read and written as bytes,
//! so that a byte other than 0 or 1 from a C caller is defined behaviour (any non-zero is true).

use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi3 as sys;
use sys::{fmi3Boolean, fmi3Byte, fmi3FMUState, fmi3Float64, fmi3Instance, fmi3Status, fmi3String};

use super::callback::MessageSink;
use crate::fmi2::guard::{
    self as state_fns, c_str, c_strings, free_on, non_null, run_on, set_debug_logging_on, slice, slice_mut, Abi,
    Component,
};
use crate::fmu::instance::{FmiResult, Instance};
use crate::fmu::log::{LogCategory, LogLevel, LogSink, NullSink};
use crate::fmu::variables::FmiVersion;
use crate::models::MODELS;

const MAGIC: u64 = 0x4646_5346_4d55_3349; // "FFSFMU3I"

/// [`run_on`] for FMI 3.0 components.
///
/// # Safety
/// `c` is NULL or a pointer returned by `fmi3InstantiateCoSimulation` and not yet freed.
unsafe fn run(c: fmi3Instance, function: &str, f: impl FnOnce(&mut Component) -> FmiResult) -> fmi3Status {
    unsafe { run_on(c, MAGIC, function, f) }
}

pub(crate) fn get_version() -> *const c_char {
    sys::fmi3Version.as_ptr() as *const c_char
}

/// The arguments of `fmi3InstantiateCoSimulation` that choose how the instance runs.
pub(crate) struct CoSimulationOptions {
    pub(crate) visible: fmi3Boolean,
    pub(crate) logging_on: fmi3Boolean,
    pub(crate) event_mode_used: fmi3Boolean,
    pub(crate) early_return_allowed: fmi3Boolean,
    pub(crate) required_intermediate: *const u32,
    pub(crate) n_required_intermediate: usize,
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3InstantiateCoSimulation`.
pub(crate) unsafe fn instantiate(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    options: CoSimulationOptions,
    env: sys::fmi3InstanceEnvironment,
    log: sys::fmi3LogMessageCallback,
) -> fmi3Instance {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let sink: Box<dyn LogSink> = match log {
            Some(_) => Box::new(MessageSink::new(log, env)),
            None => Box::new(NullSink),
        };
        let fail = |msg: String| -> fmi3Instance {
            sink.emit(LogLevel::Error, LogCategory::Errors, &format!("fmi3InstantiateCoSimulation: {msg}"));
            std::ptr::null_mut()
        };
        // SAFETY: NULL or valid C strings per FMI 3.0.
        let name = match unsafe { c_str(instance_name) } {
            Ok("") => return fail("instanceName must not be empty".into()),
            Ok(n) => n,
            Err(why) => return fail(format!("instanceName must be a UTF-8 C string, received {why}")),
        };
        if options.event_mode_used {
            return fail(
                "eventModeUsed = true, but this FMU has no event mode (hasEventMode=\"false\"): instantiate with \
                 eventModeUsed = false"
                    .into(),
            );
        }
        if options.n_required_intermediate > 0 && options.required_intermediate.is_null() {
            return fail(format!(
                "requiredIntermediateVariables is NULL, but {} were announced",
                options.n_required_intermediate
            ));
        }
        // SAFETY: as above.
        let token = match unsafe { c_str(token) } {
            Ok(t) => t,
            Err(why) => return fail(format!("instantiationToken must be a UTF-8 C string, received {why}")),
        };
        // SAFETY: as above.
        let location = match unsafe { c_str(resource_path) } {
            Ok(l) => Some(l),
            Err("NULL") => None,
            Err(why) => {
                sink.emit(LogLevel::Warning, LogCategory::Warnings, &format!("resourcePath ignored: {why}"));
                None
            }
        };
        let logging_on = options.logging_on;
        let _ = options.visible;
        let instance_sink: Box<dyn LogSink> = Box::new(MessageSink::new(log, env));
        match Instance::matching_version(
            FmiVersion::Fmi3,
            MODELS,
            Some(token),
            name,
            location,
            instance_sink,
            logging_on,
        ) {
            Ok(instance) => {
                if options.n_required_intermediate > 0 || options.early_return_allowed {
                    instance.log().event(
                        "earlyReturnAllowed and requiredIntermediateVariables are not used: this FMU never returns \
                         early and provides no intermediate update (providesIntermediateUpdate=\"false\")",
                    );
                }
                Component::boxed(MAGIC, instance)
            }
            Err(msg) => fail(msg),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`: refused, with the
/// reason given to the importer's logger.
pub(crate) fn instantiate_other(
    function: &str,
    env: sys::fmi3InstanceEnvironment,
    log: sys::fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        MessageSink::new(log, env).emit(
            LogLevel::Error,
            LogCategory::Errors,
            &format!(
                "{function}: not supported: this FMU implements Co-Simulation only (modelDescription.xml has no \
                 <ModelExchange> or <ScheduledExecution>); use fmi3InstantiateCoSimulation"
            ),
        )
    }));
    std::ptr::null_mut()
}

/// # Safety
/// `c` is NULL or a live component; it is invalid afterwards.
pub(crate) unsafe fn free_instance(c: fmi3Instance) {
    unsafe { free_on(c, MAGIC, "fmi3FreeInstance") }
}

/// # Safety
/// FMI 3.0 `fmi3SetDebugLogging` arguments.
pub(crate) unsafe fn set_debug_logging(
    c: fmi3Instance,
    on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe { set_debug_logging_on(c, MAGIC, "fmi3SetDebugLogging", on, n, categories) }
}

/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn enter_initialization_mode(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start: fmi3Float64,
    stop_defined: fmi3Boolean,
    stop: fmi3Float64,
) -> fmi3Status {
    unsafe {
        run(c, "fmi3EnterInitializationMode", |comp| {
            comp.instance.enter_initialization_mode3(
                tolerance_defined.then_some(tolerance),
                start,
                stop_defined.then_some(stop),
            )
        })
    }
}

/// One of the functions without arguments (exit initialization, terminate, reset).
///
/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn simple(c: fmi3Instance, function: &str, f: fn(&mut Instance) -> FmiResult) -> fmi3Status {
    unsafe { run(c, function, |comp| f(&mut comp.instance)) }
}

// ----- getters and setters --------------------------------------------------------------------

/// A getter: `(value references, values)` checked, then `get` on the instance.
///
/// # Safety
/// FMI 3.0 `fmi3GetXxx` arguments (`value` of `n_values` elements of `T`).
pub(crate) unsafe fn get<T>(
    c: fmi3Instance,
    function: &str,
    vr: *const u32,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    get: impl FnOnce(&mut Instance, &[u32], &mut [T]) -> FmiResult,
) -> fmi3Status {
    unsafe {
        run(c, function, |comp| {
            let vrs = slice(&mut comp.instance, function, vr, nvr, "valueReferences")?;
            let out = slice_mut(&mut comp.instance, function, value, n_values, "values")?;
            get(&mut comp.instance, vrs, out)
        })
    }
}

/// A setter: `(value references, values)` checked, then `set` on the instance.
///
/// # Safety
/// FMI 3.0 `fmi3SetXxx` arguments (`value` of `n_values` elements of `T`).
pub(crate) unsafe fn set<T>(
    c: fmi3Instance,
    function: &str,
    vr: *const u32,
    nvr: usize,
    value: *const T,
    n_values: usize,
    set: impl FnOnce(&mut Instance, &[u32], &[T]) -> FmiResult,
) -> fmi3Status {
    unsafe {
        run(c, function, |comp| {
            let vrs = slice(&mut comp.instance, function, vr, nvr, "valueReferences")?;
            let vals = slice(&mut comp.instance, function, value, n_values, "values")?;
            set(&mut comp.instance, vrs, vals)
        })
    }
}

/// # Safety
/// FMI 3.0 `fmi3GetBoolean` arguments.
pub(crate) unsafe fn get_boolean(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    value: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // bytes, not `bool`s: see the module's documentation
    unsafe { get(c, "fmi3GetBoolean", vr, nvr, value as *mut u8, n_values, Instance::get_boolean3) }
}

/// # Safety
/// FMI 3.0 `fmi3SetBoolean` arguments.
pub(crate) unsafe fn set_boolean(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    value: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    unsafe { set(c, "fmi3SetBoolean", vr, nvr, value as *const u8, n_values, Instance::set_boolean3) }
}

/// # Safety
/// FMI 3.0 `fmi3GetString` arguments.
pub(crate) unsafe fn get_string(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    value: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetString";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, nvr, "valueReferences")?;
            let out = slice_mut(&mut comp.instance, F, value, n_values, "values")?;
            let mut values = std::mem::take(&mut comp.string_values);
            let r = comp.instance.get_string3(vrs, n_values, &mut values);
            if r.is_ok() {
                comp.hand_out_strings(&values, out);
            }
            comp.string_values = values;
            r
        })
    }
}

/// # Safety
/// FMI 3.0 `fmi3SetString` arguments.
pub(crate) unsafe fn set_string(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    value: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, nvr, "valueReferences")?;
            let vals = slice(&mut comp.instance, F, value, n_values, "values")?;
            let strs = c_strings(&mut comp.instance, F, vals, "values")?;
            comp.instance.set_string3(vrs, &strs)
        })
    }
}

/// A getter or setter of a type this FMU has no variable of (the value array is not read).
///
/// # Safety
/// `c` is NULL or a live component; `vr` points at `nvr` value references.
pub(crate) unsafe fn absent_type(
    c: fmi3Instance,
    function: &str,
    type_name: &str,
    vr: *const u32,
    nvr: usize,
) -> fmi3Status {
    unsafe {
        run(c, function, |comp| {
            let vrs = slice(&mut comp.instance, function, vr, nvr, "valueReferences")?;
            comp.instance.absent_type(function, type_name, vrs)
        })
    }
}

// ----- FMU state: the shared functions of crate::fmi2::guard ------------------------------------

const ABI3: Abi = Abi {
    magic: MAGIC,
    names: [
        "fmi3GetFMUState",
        "fmi3SetFMUState",
        "fmi3FreeFMUState",
        "fmi3SerializedFMUStateSize",
        "fmi3SerializeFMUState",
        "fmi3DeserializeFMUState",
    ],
};

/// # Safety
/// FMI 3.0 `fmi3GetFMUState` arguments.
pub(crate) unsafe fn get_fmu_state(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe { state_fns::get_fmu_state_on(ABI3, c, state) }
}

/// # Safety
/// `c` is NULL or a live component; `state` is opaque (never dereferenced).
pub(crate) unsafe fn set_fmu_state(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    unsafe { state_fns::set_fmu_state_on(ABI3, c, state) }
}

/// # Safety
/// FMI 3.0 `fmi3FreeFMUState` arguments.
pub(crate) unsafe fn free_fmu_state(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe { state_fns::free_fmu_state_on(ABI3, c, state) }
}

/// # Safety
/// FMI 3.0 `fmi3SerializedFMUStateSize` arguments.
pub(crate) unsafe fn serialized_size(c: fmi3Instance, state: fmi3FMUState, size: *mut usize) -> fmi3Status {
    unsafe { state_fns::serialized_size_on(ABI3, c, state, size) }
}

/// # Safety
/// FMI 3.0 `fmi3SerializeFMUState` arguments.
pub(crate) unsafe fn serialize_fmu_state(
    c: fmi3Instance,
    state: fmi3FMUState,
    out: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    unsafe { state_fns::serialize_fmu_state_on(ABI3, c, state, out, size) }
}

/// # Safety
/// FMI 3.0 `fmi3DeserializeFMUState` arguments.
pub(crate) unsafe fn deserialize_fmu_state(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe { state_fns::deserialize_fmu_state_on(ABI3, c, bytes, size, state) }
}

// ----- Co-Simulation --------------------------------------------------------------------------

/// The out-arguments of `fmi3DoStep`.
pub(crate) struct StepOut {
    pub(crate) event_handling_needed: *mut fmi3Boolean,
    pub(crate) terminate_simulation: *mut fmi3Boolean,
    pub(crate) early_return: *mut fmi3Boolean,
    pub(crate) last_successful_time: *mut fmi3Float64,
}

/// # Safety
/// `c` is NULL or a live component; the pointers of `out` are NULL or writable.
pub(crate) unsafe fn do_step(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    no_prior: fmi3Boolean,
    out: StepOut,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    unsafe {
        run(c, F, |comp| {
            let i = &mut comp.instance;
            non_null(i, F, out.event_handling_needed, "eventHandlingNeeded")?;
            non_null(i, F, out.terminate_simulation, "terminateSimulation")?;
            non_null(i, F, out.early_return, "earlyReturn")?;
            non_null(i, F, out.last_successful_time, "lastSuccessfulTime")?;
            let (r, o) = i.do_step3(t, h, no_prior);
            // SAFETY: each checked non-NULL above; writable per the contract.
            *out.event_handling_needed = o.event_handling_needed;
            *out.terminate_simulation = o.terminate_simulation;
            *out.early_return = o.early_return;
            *out.last_successful_time = o.last_successful_time;
            r
        })
    }
}

/// A function that does not apply to this FMU (another interface type, clocks, event mode,
/// derivatives, dependencies): fmi3Error, with a message saying why.
///
/// # Safety
/// `c` is NULL or a live component (no other argument is read).
pub(crate) unsafe fn not_applicable(c: fmi3Instance, function: &'static str, why: &'static str) -> fmi3Status {
    unsafe { run(c, function, |comp| comp.instance.not_applicable(function, why)) }
}
